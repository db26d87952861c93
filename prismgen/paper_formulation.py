"""The paper's own formulation: CE1-CE6 in the 22 unknowns of Section 3.3.

Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56, Sections 3.1-3.3 (Eqs. 2-29).
Selected with ``formulation: paper`` (``Robot.load(path, formulation="paper")``); the
generated module is ``codegen/<topology>__paper.py`` (``prismgen.codegen``).

Unknowns (Section 3.3, in the paper's order; the paper lists 21 names and omits
``phi_px``, which Section 3.2 (b) and Eq. 5 use, so it is inserted before ``phi_py``)::

    q = (theta_01x, theta_01y, theta_02x, theta_02y, theta_03x, theta_03y,
         theta_21x, theta_21y, theta_22x, theta_22y, theta_23x, theta_23y,
         u_px, u_py, u_pz, phi_px, phi_py, phi_pz, f21, f22, f23, s_s)

Joint angles and bars: theta_0<i> is the universal joint at base node n0<i> (Eq. 4 with
<1>=2, <2>=3, <3>=1): theta_01 -> b13 (n01->n13), theta_02 -> b11 (n02->n11),
theta_03 -> b12 (n03->n12); theta_2<rho> is the joint at plate node n2<rho> (Eq. 6 with
<a>=2, <b>=1, <c>=3): theta_21 -> b21 (n21->n1b), theta_22 -> b22 (n22->n1a),
theta_23 -> b23 (n23->n1c). f2<rho> is the axial force of the top bar at n2<rho>
(positive = compression), s_s the saddle tension.

Kinematics use the same conventions as the general formulation (prismgen.symbolic), so
the two are comparable node by node: standard right-handed Rx, Ry, Rz (Eq. 2 with its
z-rotation transposed), plate nodes u_p + Rx(phi_px) Ry(phi_py) Rz(phi_pz) r_i with the
topology's plate-frame r_i (Eq. 5 with rp_i = +60, 180, -60 deg), bar tips
root + R_parent Rx(theta_x) Ry(theta_y) (0, 0, +-l) (Eq. 4 "up", Eq. 6 "down").

Inputs (Eq. 18 with Eq. 17 substituted reduces s_p to the constant k_p l_pi, so the
passive tensions are inputs like the active ones)::

    gravity.x/.y/.z   g (m/s^2), Table 1: (0, 0, -9.80665)
    m_tp, m_L, m_n    plate, bar and node masses (kg)
    a1..a3.tension    s_a1..s_a3 (N)        p1..p3.tension   s_p1..s_p3 (N)
    s.length          l_s (m), the saddle length of CE6 (not printed in the paper)
    ce3.top_bar_weight_share  w3: CE3 carries (m_tp + 3 m_n + 3 w3 m_L) g; Eq. 15 as
                      printed is w3 = 0 (default); w3 = 1/2 adds the plate-side half of
                      each top bar's weight, which Eq. 15 omits and the general model has
    ce4.node_weight_factor, ce4.bar_weight_factor  (a, b): CE4 carries (a m_n + b m_L) g;
                      default (1, 1/2) is CE2's term, Eq. 19-21 as printed is (-1, -1)

Residual rows (22 equations in the 22 unknowns):

    1-3    CE1, Eqs. 7-10: T_0<i> . e_x'   (e_x', e_y' = the bar's own x and y axes,
    4-6    CE1:            T_0<i> . e_y'    R_base Rx(theta_x) Ry(theta_y) x, y)
    7-9    CE3, Eq. 15: plate force balance
    10-18  CE4, Eqs. 19-21: force balance of n1a, n1b, n1c
    19-21  CE5, Eq. 22: plate moment about u_p
    22     CE6, Eq. 23: saddle length

Choices, with the equations they concern (docs/formulation.md, "The paper's formulation"):

- CE1/CE2 (Eqs. 10, 14) set |T| = 0. T = r x F is perpendicular to the bar r, so
  |T| = sqrt((T.e_x')^2 + (T.e_y')^2) exactly, and |T| = 0 is two conditions per
  universal joint; as a scalar equation its gradient does not exist at the solution and
  Newton's Jacobian is singular there. We write the two components whose norm Eq. 10
  takes (rows 1-6).
- CE2 (Eqs. 11-14) is the moment about the plate joint of the forces in CE4
  (Eqs. 19-21): r x (f e) = 0, so CE4 implies CE2 whenever both use the same gravity
  term. Its three rows are therefore replaced by the second components of CE1 (rows
  4-6), which keeps 22 equations in 22 unknowns with a non-singular Jacobian; CE2 is
  evaluated at the solution as a check (``joint_moments``). The count of conditions is
  the paper's: 6 (CE1) + 3 (CE3) + 9 (CE4) + 3 (CE5) + 1 (CE6) = 22.
- Gravity in CE4: Eq. 19-21 print -(m_n + m_L) g, CE2 prints +m_L g/2 + m_n g. With
  g = (0, 0, -9.81) the printed CE4 term pushes the nodes up, and the two contradict
  each other for any tilted bar (their difference has a moment r x g != 0). We use CE2's
  term in CE4 (node weight plus the half bar weight lumped at the tip; f is then the
  mid-bar axial force); the printed term is available through the two ce4 inputs.
- CE3 (Eq. 15) as printed omits the plate-side halves of the top bars' weight
  (3 x m_L/2); kept as printed by default, switchable by ce3.top_bar_weight_share.
- CE5 (Eq. 22) has no gravity terms: exact for the paper's robot, whose plate nodes
  (carrying m_n and, with w3 > 0, w3 m_L) sum to the plate centre (sum r_i = 0) and
  whose plate mass sits at u_p. The topology is checked for both.
- Eq. 16 is the initial guess for f21..f23 (k_p l_pi = s_p by Eq. 18), paired with the
  wires that actually end at n2<rho> (a2/p2 at n21, a1/p1 at n22, a3/p3 at n23; the
  printed pairing f21 <-> s_a1, l_p1i differs, and is the same number for Table 1).
- The literal system (norms, CE2 rows, CE4 as printed) is generated too
  (``residual_literal``) so it can be evaluated and its singular Jacobian shown.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import sympy as sp

from prismgen import solver as S
from prismgen.errors import PrismgenError, SolverInputError
from prismgen.topology import Topology

# ----------------------------------------------------------------- names and maps

COORDINATE_NAMES = (
    "theta_01x", "theta_01y", "theta_02x", "theta_02y", "theta_03x", "theta_03y",
    "theta_21x", "theta_21y", "theta_22x", "theta_22y", "theta_23x", "theta_23y",
    "u_px", "u_py", "u_pz", "phi_px", "phi_py", "phi_pz",
)  # fmt: skip
EXTRA_UNKNOWNS = ("f21", "f22", "f23", "s_s")
UNKNOWN_NAMES = COORDINATE_NAMES + EXTRA_UNKNOWNS

# joint (paper index) -> bar of the topology (Eq. 4: <1>=2, <2>=3, <3>=1; Eq. 6)
JOINT_BAR = {"01": "b13", "02": "b11", "03": "b12", "21": "b21", "22": "b22", "23": "b23"}
BAR_ENDS = {
    "b13": ("n01", "n13"), "b11": ("n02", "n11"), "b12": ("n03", "n12"),
    "b21": ("n21", "n1b"), "b22": ("n22", "n1a"), "b23": ("n23", "n1c"),
}  # fmt: skip
TOP_BAR_FORCE = {"b21": "f21", "b22": "f22", "b23": "f23"}
ROUTES = {
    "a1": ("n02", "n12", "n22"), "a2": ("n03", "n13", "n21"), "a3": ("n01", "n11", "n23"),
    "p1": ("n03", "n1b", "n22"), "p2": ("n01", "n1c", "n21"), "p3": ("n02", "n1a", "n23"),
    "s": ("n11", "n1c", "n13", "n1b", "n12", "n1a"),
}  # fmt: skip

GENERAL_COORDINATE = {}
for _j, _b in JOINT_BAR.items():
    GENERAL_COORDINATE[f"theta_{_j}x"] = f"{_b}.theta_x"
    GENERAL_COORDINATE[f"theta_{_j}y"] = f"{_b}.theta_y"
for _c in "xyz":
    GENERAL_COORDINATE[f"u_p{_c}"] = f"plate.{_c}"
    GENERAL_COORDINATE[f"phi_p{_c}"] = f"plate.phi_{_c}"

INPUT_NAMES = (
    "gravity.x", "gravity.y", "gravity.z", "m_tp", "m_L", "m_n",
    "a1.tension", "a2.tension", "a3.tension", "p1.tension", "p2.tension", "p3.tension",
    "s.length", "ce3.top_bar_weight_share", "ce4.node_weight_factor", "ce4.bar_weight_factor",
)  # fmt: skip
INPUT_SYMBOLS = (
    "g_x", "g_y", "g_z", "m_tp", "m_L", "m_n", "s_a1", "s_a2", "s_a3", "s_p1", "s_p2", "s_p3",
    "l_s", "w3", "a4", "b4",
)  # fmt: skip
# Eq. 19-21 as printed: -(m_n + m_L) g
CE4_AS_PRINTED = {"ce4.node_weight_factor": -1.0, "ce4.bar_weight_factor": -1.0}
# the general model's lumping (half of every bar's weight at each end)
GENERAL_LUMPING = {"ce3.top_bar_weight_share": 0.5}

RESIDUAL_NAMES = (
    "CE1 T01.ex' (Eq. 7)", "CE1 T02.ex' (Eq. 8)", "CE1 T03.ex' (Eq. 9)",
    "CE1 T01.ey' (Eq. 7)", "CE1 T02.ey' (Eq. 8)", "CE1 T03.ey' (Eq. 9)",
    "CE3 x (Eq. 15)", "CE3 y (Eq. 15)", "CE3 z (Eq. 15)",
    "CE4 n1a x (Eq. 19)", "CE4 n1a y (Eq. 19)", "CE4 n1a z (Eq. 19)",
    "CE4 n1b x (Eq. 20)", "CE4 n1b y (Eq. 20)", "CE4 n1b z (Eq. 20)",
    "CE4 n1c x (Eq. 21)", "CE4 n1c y (Eq. 21)", "CE4 n1c z (Eq. 21)",
    "CE5 x (Eq. 22)", "CE5 y (Eq. 22)", "CE5 z (Eq. 22)",
    "CE6 (Eq. 23)",
)  # fmt: skip
LITERAL_NAMES = (
    "c1 |T01|", "c2 |T02|", "c3 |T03|", "c4 |T21|", "c5 |T22|", "c6 |T23|",
    "c7 CE3 x", "c8 CE3 y", "c9 CE3 z",
    "c10 CE4 n1a x", "c11 CE4 n1a y", "c12 CE4 n1a z",
    "c13 CE4 n1b x", "c14 CE4 n1b y", "c15 CE4 n1b z",
    "c16 CE4 n1c x", "c17 CE4 n1c y", "c18 CE4 n1c z",
    "c19 CE5 x", "c20 CE5 y", "c21 CE5 z", "c22 CE6",
)  # fmt: skip
MOMENT_NAMES = ("T01", "T02", "T03", "T21", "T22", "T23")
CABLE_NAMES = tuple(ROUTES)
LENGTH_ROW = 21  # CE6, in m: scaled to mm like the general solver's length rows

STABILITY_NOTE = (
    "stability not assessed under formulation 'paper': CE1-CE6 are force and moment "
    "balances, not the gradient of a potential; use the general formulation's report"
)


def _check(topology: Topology) -> None:
    """The paper's formulation is written for the paper's robot: check its structure."""

    def fail(msg: str) -> None:
        raise PrismgenError(
            f"topology {topology.name!r} cannot use formulation 'paper' (the paper's CE1-CE6 "
            f"are written for its triangular 2-stage robot): {msg}"
        )

    names = {b.name for b in topology.bodies}
    if names != {"base", "plate"}:
        fail(f"needs bodies base and plate, has {sorted(names)}")
    base, plate = topology.body("base"), topology.body("plate")
    if base.kind != "fixed" or plate.kind != "free":
        fail("base must be fixed and plate free")
    if set(base.nodes) != {"n01", "n02", "n03"} or set(plate.nodes) != {"n21", "n22", "n23"}:
        fail("base nodes must be n01..n03 and plate nodes n21..n23")
    bars = {b.name: b for b in topology.bars}
    if set(bars) != set(BAR_ENDS):
        fail(f"needs bars {sorted(BAR_ENDS)}, has {sorted(bars)}")
    for name, ends in BAR_ENDS.items():
        bar = bars[name]
        if tuple(bar.ends) != ends or topology.bar_kind(bar) != "rooted":
            fail(f"bar {name} must be rooted at {ends[0]} with tip {ends[1]}")
        want = "up" if ends[0].startswith("n0") else "down"
        if bar.zero_direction != want:
            fail(f"bar {name} must have zero_direction {want} (Eq. 4 / Eq. 6)")
    cables = {c.name: c for c in topology.cables}
    if set(cables) != set(ROUTES):
        fail(f"needs cables {sorted(ROUTES)}, has {sorted(cables)}")
    for name, route in ROUTES.items():
        c = cables[name]
        if tuple(c.route) != route or c.closed != (name == "s"):
            fail(f"cable {name} must run {' -> '.join(route)}{' (closed)' if name == 's' else ''}")
    r = np.array(list(plate.nodes.values()))
    if np.max(np.abs(r.sum(axis=0))) > 1e-5 or np.max(np.abs(plate.com)) > 1e-9:
        fail("Eq. 22 has no gravity moments: plate nodes must sum to its centre, com at 0")


# ------------------------------------------------------------------ the model


def _rx(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _euler(a):
    return _rx(a[0]) * _ry(a[1]) * _rz(a[2])


@dataclass
class PaperModel:
    """Symbols and expressions of the paper's formulation for one topology.

    Kinematic points (moving nodes, u_p, the bottom bars' x' and y' axes) are functions
    of q; the equations are written in point symbols X, the extra unknowns y = (f, s_s)
    and the inputs p, so that Jacobians follow by the chain rule dR/dX dX/dq.
    """

    topology: Topology
    q: list[sp.Symbol]
    y: list[sp.Symbol]
    p: list[sp.Symbol]
    point_names: list[str]
    point_exprs: list[sp.Matrix]  # in q
    point_symbols: list[sp.Matrix]  # X
    node_names: list[str]
    node_exprs: list[sp.Matrix]  # every node in q (base nodes constant)
    rows: list[sp.Expr]  # the 22 equations solved (in X, y, p)
    literal_rows: list[sp.Expr]  # c1..c22 as printed (norms, CE2, CE4 printed gravity)
    moments: list[sp.Expr]  # T01, T02, T03, T21, T22, T23 (18 components)

    @property
    def x_symbols(self) -> list[sp.Symbol]:
        return list(self.q) + list(self.y)

    def substitution(self) -> dict:
        sub = {}
        for sym, expr in zip(self.point_symbols, self.point_exprs, strict=True):
            for i in range(3):
                sub[sym[i]] = expr[i]
        return sub

    def full(self, exprs: list[sp.Expr]) -> list[sp.Expr]:
        """Expressions in (q, y, p) only: point symbols replaced by their kinematics."""
        sub = self.substitution()
        return [sp.sympify(e).xreplace(sub) for e in exprs]


def build_model(topology: Topology) -> PaperModel:
    _check(topology)
    q = [sp.Symbol(n, real=True) for n in COORDINATE_NAMES]
    y = [sp.Symbol(n, real=True) for n in EXTRA_UNKNOWNS]
    p = [sp.Symbol(n, real=True) for n in INPUT_SYMBOLS]
    qd = dict(zip(COORDINATE_NAMES, q, strict=True))
    base, plate = topology.body("base"), topology.body("plate")
    r0 = _euler([sp.Float(a) for a in base.euler_xyz])
    o0 = sp.Matrix([sp.Float(v) for v in base.position])
    u = sp.Matrix([qd["u_px"], qd["u_py"], qd["u_pz"]])
    rp = _euler([qd["phi_px"], qd["phi_py"], qd["phi_pz"]])

    pos: dict[str, sp.Matrix] = {}
    for n, r in base.nodes.items():  # Eq. 3 (positions as in the topology, Table 2)
        pos[n] = o0 + r0 * sp.Matrix([sp.Float(v) for v in r])
    for n, r in plate.nodes.items():  # Eq. 5
        pos[n] = u + rp * sp.Matrix([sp.Float(v) for v in r])
    axes: dict[str, sp.Matrix] = {}
    for joint, bname in JOINT_BAR.items():  # Eqs. 4 and 6
        bar = topology.bar(bname)
        root, tip = bar.ends
        parent = r0 if root in base.nodes else rp
        rb = parent * _rx(qd[f"theta_{joint}x"]) * _ry(qd[f"theta_{joint}y"])
        sign = 1 if bar.zero_direction == "up" else -1
        pos[tip] = pos[root] + rb * sp.Matrix([0, 0, sign * sp.Float(bar.length_m)])
        if joint.startswith("0"):
            axes[bname + ".ex"] = rb[:, 0]
            axes[bname + ".ey"] = rb[:, 1]

    moving = list(plate.nodes) + [
        BAR_ENDS[b][1] for b in ("b11", "b12", "b13", "b21", "b22", "b23")
    ]
    point_names = moving + ["u_p"] + list(axes)
    point_exprs = [pos[n] for n in moving] + [u] + [axes[a] for a in axes]
    point_symbols = [
        sp.Matrix([sp.Symbol(f"X_{n.replace('.', '_')}_{c}", real=True) for c in "xyz"])
        for n in point_names
    ]
    P = dict(zip(point_names, point_symbols, strict=True))
    for n in base.nodes:
        P[n] = pos[n]

    def hat(a: str, b: str) -> sp.Matrix:
        """The unit vector of (a - b), Eq. 7's footnote."""
        d = P[a] - P[b]
        return d / sp.sqrt(d.dot(d))

    def dist(a: str, b: str) -> sp.Expr:
        d = P[a] - P[b]
        return sp.sqrt(d.dot(d))

    g = sp.Matrix(p[0:3])
    m_tp, m_L, m_n = p[3:6]
    sa1, sa2, sa3, sp1, sp2, sp3, l_s, w3, a4, b4 = p[6:16]
    f21, f22, f23, s_s = y
    half = sp.Rational(1, 2)
    g_tip = (half * m_L + m_n) * g  # Eqs. 7-9 and 11-13

    # CE1, Eqs. 7-9
    F13 = sa2 * (hat("n21", "n13") + hat("n03", "n13")) + s_s * (
        hat("n1c", "n13") + hat("n1b", "n13")
    )
    F11 = sa3 * (hat("n23", "n11") + hat("n01", "n11")) + s_s * (
        hat("n1c", "n11") + hat("n1a", "n11")
    )
    F12 = sa1 * (hat("n22", "n12") + hat("n02", "n12")) + s_s * (
        hat("n1b", "n12") + hat("n1a", "n12")
    )
    T01 = (P["n13"] - P["n01"]).cross(F13 + g_tip)
    T02 = (P["n11"] - P["n02"]).cross(F11 + g_tip)
    T03 = (P["n12"] - P["n03"]).cross(F12 + g_tip)
    # wire forces on the top bars' tips (Eqs. 11-13 and 19-21)
    C1b = sp1 * (hat("n22", "n1b") + hat("n03", "n1b")) + s_s * (
        hat("n13", "n1b") + hat("n12", "n1b")
    )
    C1a = sp3 * (hat("n23", "n1a") + hat("n02", "n1a")) + s_s * (
        hat("n11", "n1a") + hat("n12", "n1a")
    )
    C1c = sp2 * (hat("n21", "n1c") + hat("n01", "n1c")) + s_s * (
        hat("n11", "n1c") + hat("n13", "n1c")
    )
    # CE2, Eqs. 11-13 (a consequence of CE4 with the same gravity term)
    T21 = (P["n1b"] - P["n21"]).cross(C1b + g_tip)
    T22 = (P["n1a"] - P["n22"]).cross(C1a + g_tip)
    T23 = (P["n1c"] - P["n23"]).cross(C1c + g_tip)
    # CE3, Eq. 15 (plate forces)
    wires_21 = -sa2 * hat("n21", "n13") - sp2 * hat("n21", "n1c")
    wires_22 = -sa1 * hat("n22", "n12") - sp1 * hat("n22", "n1b")
    wires_23 = -sa3 * hat("n23", "n11") - sp3 * hat("n23", "n1a")
    on_21 = f21 * hat("n21", "n1b") + wires_21
    on_22 = f22 * hat("n22", "n1a") + wires_22
    on_23 = f23 * hat("n23", "n1c") + wires_23

    def ce3(w):
        return on_21 + on_22 + on_23 + (m_tp + 3 * m_n + 3 * w * m_L) * g

    # CE4, Eqs. 19-21 (tip node balance)
    def ce4(gt):
        return [
            f22 * hat("n1a", "n22") + C1a + gt,
            f21 * hat("n1b", "n21") + C1b + gt,
            f23 * hat("n1c", "n23") + C1c + gt,
        ]

    # CE5, Eq. 22 (plate moment about u_p)
    M = (
        (P["n21"] - P["u_p"]).cross(on_21)
        + (P["n22"] - P["u_p"]).cross(on_22)
        + (P["n23"] - P["u_p"]).cross(on_23)
    )
    # CE6, Eq. 23
    route = ROUTES["s"]
    c22 = sum(dist(route[k], route[(k + 1) % len(route)]) for k in range(len(route))) - l_s

    ex = [P[f"{b}.ex"] for b in ("b13", "b11", "b12")]
    ey = [P[f"{b}.ey"] for b in ("b13", "b11", "b12")]
    Ts = [T01, T02, T03]
    rows = [T.dot(e) for T, e in zip(Ts, ex, strict=True)] + [
        T.dot(e) for T, e in zip(Ts, ey, strict=True)
    ]
    rows += list(ce3(w3))
    for v in ce4((a4 * m_n + b4 * m_L) * g):
        rows += list(v)
    rows += list(M)
    rows.append(c22)

    def norm(v):
        return sp.sqrt(v.dot(v))

    literal = [norm(T) for T in (T01, T02, T03, T21, T22, T23)]
    literal += list(ce3(0))
    for v in ce4(-(m_n + m_L) * g):
        literal += list(v)
    literal += list(M)
    literal.append(c22)
    moments = [c for T in (T01, T02, T03, T21, T22, T23) for c in T]

    node_names = topology.node_names()
    return PaperModel(
        topology=topology,
        q=q,
        y=y,
        p=p,
        point_names=point_names,
        point_exprs=point_exprs,
        point_symbols=point_symbols,
        node_names=node_names,
        node_exprs=[pos[n] for n in node_names],
        rows=rows,
        literal_rows=literal,
        moments=moments,
    )


# --------------------------------------------------------------- code generation


def _derivative_entries(exprs, symbols):
    """Non-zero partial derivatives: (row, column, expression)."""
    out = []
    for i, e in enumerate(exprs):
        free = e.free_symbols
        for j, s in enumerate(symbols):
            if s in free:
                d = sp.diff(e, s)
                if d != 0:
                    out.append((i, j, d))
    return out


def render_module(topology: Topology, model: PaperModel | None = None) -> str:
    """The full text of the generated module for formulation 'paper'."""
    from prismgen import codegen as C

    t0 = time.perf_counter()
    model = model or build_model(topology)
    qs = model.q
    xsyms = [s for m in model.point_symbols for s in m]
    ys, ps = model.y, model.p

    def func(name: str, args: list[sp.Symbol], exprs: list[sp.Expr], batch: bool) -> str:
        return C.print_function(name, args, exprs, batch)

    def both(name, args, exprs):
        return [func(name, args, exprs, False), "", func(name + "_batch", args, exprs, True), ""]

    # kinematics: point positions and their non-zero Jacobian entries
    pt_flat = [e for m in model.point_exprs for e in m]
    kin_j = _derivative_entries(pt_flat, qs)
    node_flat = [sp.sympify(e) for m in model.node_exprs for e in m]
    # equations: values and non-zero partials w.r.t. points, (f, s_s) and inputs
    local_args = xsyms + ys + ps
    dx = _derivative_entries(model.rows, xsyms)
    dy = _derivative_entries(model.rows, ys)
    dp = _derivative_entries(model.rows, ps)
    lx = _derivative_entries(model.literal_rows, xsyms)
    ly = _derivative_entries(model.literal_rows, ys)
    t_diff = time.perf_counter() - t0

    consts = [
        f"UNKNOWN_NAMES = {C._fmt_list(list(UNKNOWN_NAMES))}",
        f"COORDINATE_NAMES = {C._fmt_list(list(COORDINATE_NAMES))}",
        "GENERAL_COORDINATE_NAMES = "
        + C._fmt_list([GENERAL_COORDINATE[n] for n in COORDINATE_NAMES]),
        f"INPUT_NAMES = {C._fmt_list(list(INPUT_NAMES))}",
        f"INPUT_SYMBOLS = {C._fmt_list(list(INPUT_SYMBOLS))}",
        f"RESIDUAL_NAMES = {C._fmt_list(list(RESIDUAL_NAMES))}",
        f"LITERAL_NAMES = {C._fmt_list(list(LITERAL_NAMES))}",
        f"MOMENT_NAMES = {C._fmt_list(list(MOMENT_NAMES))}",
        f"NODE_NAMES = {C._fmt_list(model.node_names)}",
        f"POINT_NAMES = {C._fmt_list(model.point_names)}",
        f"CABLE_NAMES = {C._fmt_list(list(CABLE_NAMES))}",
        f"CABLE_ROUTES = {C._fmt_list([ROUTES[c] for c in CABLE_NAMES])}",
        f"CABLE_CLOSED = {C._fmt_list([c == 's' for c in CABLE_NAMES])}",
        f"JOINT_BAR = {JOINT_BAR!r}",
        "PLATE_NAMES = ('plate',)",
        f"KIN_J = {C._fmt_list([(i, j) for i, j, _ in kin_j])}",
        f"RES_DX = {C._fmt_list([(i, j) for i, j, _ in dx])}",
        f"RES_DY = {C._fmt_list([(i, j) for i, j, _ in dy])}",
        f"RES_DP = {C._fmt_list([(i, j) for i, j, _ in dp])}",
        f"LIT_DX = {C._fmt_list([(i, j) for i, j, _ in lx])}",
        f"LIT_DY = {C._fmt_list([(i, j) for i, j, _ in ly])}",
    ]
    parts = [
        _docstring(model),
        "import math",
        "",
        "import numpy",
        "",
        "\n".join(consts),
        "",
        "",
    ]
    parts += both("_kinematics", qs, pt_flat + [e for _, _, e in kin_j])
    parts += both("_points", qs, pt_flat)
    parts += both("_nodes", qs, node_flat)
    parts += both("_equations", local_args, list(model.rows))
    parts += both(
        "_equations_d",
        local_args,
        list(model.rows) + [e for *_, e in dx] + [e for *_, e in dy] + [e for *_, e in dp],
    )
    parts += both("_literal", local_args, list(model.literal_rows))
    parts += both(
        "_literal_d",
        local_args,
        list(model.literal_rows) + [e for *_, e in lx] + [e for *_, e in ly],
    )
    parts += both("_moments", local_args, list(model.moments))
    parts.append(RUNTIME)
    body = "\n".join(parts)
    text = C._banner(topology, "paper", body) + body
    render_module.last_timing = {"derive_s": t_diff, "total_s": time.perf_counter() - t0}
    return text


def _docstring(model: PaperModel) -> str:
    def block(title, names):
        return f"{title}:\n" + "\n".join(f"    {i:3d}  {n}" for i, n in enumerate(names))

    gen = [f"{n} = {GENERAL_COORDINATE[n]}" for n in COORDINATE_NAMES]
    inputs = [f"{n}  ({s})" for n, s in zip(INPUT_NAMES, INPUT_SYMBOLS, strict=True)]
    return (
        '"""Generated statics of topology "'
        + model.topology.name
        + "\" under the paper's own formulation (CE1-CE6, Yeshmukhametov & Koganezawa 2023).\n\n"
        + "See prismgen/paper_formulation.py for the reading of each equation.\n"
        + "Functions: residual(x, p), residual_D_unknowns(x, p), residual_D_inputs(x, p),\n"
        + "residual_and_jacobians(x, p, inputs=False), residual_literal(x, p),\n"
        + "residual_literal_D_unknowns(x, p), joint_moments(x, p), node_positions(q),\n"
        + "cable_lengths(q), plate_pose(q), and *_batch forms taking a leading axis of\n"
        + "configurations. x has NX = 22 entries (q = x[:18], then f21, f22, f23, s_s).\n\n"
        + block("Unknowns", list(UNKNOWN_NAMES))
        + "\n\n"
        + block("Coordinates as named by the general formulation", gen)
        + "\n\n"
        + block("Inputs", inputs)
        + "\n\n"
        + block("Residual rows", list(RESIDUAL_NAMES))
        + "\n\n"
        + block("Literal rows (residual_literal, as printed)", list(LITERAL_NAMES))
        + "\n\n"
        + block("Nodes", model.node_names)
        + '\n"""\n'
    )


RUNTIME = '''
NQ = len(COORDINATE_NAMES)
NY = NX_EXTRA = len(UNKNOWN_NAMES) - NQ
NX = len(UNKNOWN_NAMES)
NI = len(INPUT_NAMES)
NR = len(RESIDUAL_NAMES)
NPT = len(POINT_NAMES)
NC = len(CABLE_NAMES)
_BATCH_CHUNK = 256


def _idx(pairs, ncol):
    pairs = numpy.array(pairs, dtype=numpy.intp).reshape(-1, 2)
    return pairs[:, 0] * ncol + pairs[:, 1]


_KIN_J = _idx(KIN_J, NQ)
_RES_DX = _idx(RES_DX, 3 * NPT)
_RES_DY = _idx(RES_DY, NY)
_RES_DP = _idx(RES_DP, NI)
_LIT_DX = _idx(LIT_DX, 3 * NPT)
_LIT_DY = _idx(LIT_DY, NY)


def _dense(values, idx, shape, lead):
    out = numpy.zeros(lead + (shape[0] * shape[1],))
    out[..., idx] = values
    return out.reshape(lead + shape)


def _split(values, sizes):
    out, k = [], 0
    for n in sizes:
        out.append(values[..., k : k + n])
        k += n
    return out


def _kin(q, batch):
    """Point coordinates (..., 3 NPT) and their Jacobian (..., 3 NPT, NQ)."""
    if batch:
        v = _kinematics_batch(q.T).T
    else:
        v = numpy.array(_kinematics(*q.tolist()))
    lead = q.shape[:-1]
    pts, jv = _split(v, (3 * NPT, len(KIN_J)))
    return pts, _dense(jv, _KIN_J, (3 * NPT, NQ), lead)


def _args(pts, x, p):
    pb = numpy.broadcast_to(p, x.shape[:-1] + (NI,))
    return numpy.concatenate([pts, x[..., NQ:], pb], axis=-1)


def _call(fn, fn_batch, a, batch):
    if batch:
        return fn_batch(a.T).T
    return numpy.array(fn(*a.tolist()))


def _assemble(x, p, jac_x, jac_p, batch, literal=False):
    lead = x.shape[:-1]
    q = x[..., :NQ]
    if not (jac_x or jac_p):
        if batch:
            pts = _points_batch(q.T).T
        else:
            pts = numpy.array(_points(*q.tolist()))
        a = _args(pts, x, p)
        if literal:
            return _call(_literal, _literal_batch, a, batch)
        return _call(_equations, _equations_batch, a, batch)
    pts, kj = _kin(q, batch)
    a = _args(pts, x, p)
    if literal:
        v = _call(_literal_d, _literal_d_batch, a, batch)
        r, vx, vy = _split(v, (NR, len(LIT_DX), len(LIT_DY)))
        dx, dy, dp = _LIT_DX, _LIT_DY, None
    else:
        v = _call(_equations_d, _equations_d_batch, a, batch)
        r, vx, vy, vp = _split(v, (NR, len(RES_DX), len(RES_DY), len(RES_DP)))
        dx, dy, dp = _RES_DX, _RES_DY, _RES_DP
    out = [r]
    if jac_x:
        jx = numpy.empty(lead + (NR, NX))
        jx[..., :NQ] = _dense(vx, dx, (NR, 3 * NPT), lead) @ kj
        jx[..., NQ:] = _dense(vy, dy, (NR, NY), lead)
        out.append(jx)
    if jac_p:
        out.append(_dense(vp, dp, (NR, NI), lead))
    return tuple(out)


def _prep(x, p):
    return numpy.asarray(x, dtype=float), numpy.asarray(p, dtype=float)


def residual(x, p):
    """The 22 equations solved (RESIDUAL_NAMES): N m (rows 0-5, 18-20), N (6-17), m (21)."""
    x, p = _prep(x, p)
    return _assemble(x, p, False, False, False)


def residual_D_unknowns(x, p):
    """d residual / d x, shape (22, 22)."""
    x, p = _prep(x, p)
    return _assemble(x, p, True, False, False)[1]


def residual_D_inputs(x, p):
    """d residual / d p, shape (22, NI)."""
    x, p = _prep(x, p)
    return _assemble(x, p, False, True, False)[1]


def residual_and_jacobians(x, p, inputs=False):
    """(residual, d/dx[, d/dp]) from one evaluation (what the solver calls)."""
    x, p = _prep(x, p)
    return _assemble(x, p, True, inputs, False)


def residual_literal(x, p):
    """c1..c22 exactly as printed (LITERAL_NAMES): norms |T| and Eq. 19-21's gravity term."""
    x, p = _prep(x, p)
    return _assemble(x, p, False, False, False, literal=True)


def residual_literal_D_unknowns(x, p):
    """d c / d x of the literal system (undefined where a |T| is zero)."""
    x, p = _prep(x, p)
    return _assemble(x, p, True, False, False, literal=True)[1]


def joint_moments(x, p):
    """T01, T02, T03 (Eqs. 7-9) and T21, T22, T23 (Eqs. 11-13), shape (6, 3), N m."""
    x, p = _prep(x, p)
    pts = numpy.array(_points(*x[:NQ].tolist()))
    return numpy.array(_moments(*_args(pts, x, p).tolist())).reshape(6, 3)


def node_positions(q):
    """Node positions, shape (len(NODE_NAMES), 3), in m."""
    q = numpy.asarray(q, dtype=float)[:NQ]
    return numpy.array(_nodes(*q.tolist())).reshape(len(NODE_NAMES), 3)


def _lengths(nodes):
    index = {n: i for i, n in enumerate(NODE_NAMES)}
    out = []
    for route, closed in zip(CABLE_ROUTES, CABLE_CLOSED):
        ids = [index[n] for n in route] + ([index[route[0]]] if closed else [])
        d = nodes[..., ids[1:], :] - nodes[..., ids[:-1], :]
        out.append(numpy.sqrt(numpy.einsum("...si,...si->...s", d, d)).sum(axis=-1))
    return numpy.stack(out, axis=-1)


def cable_lengths(q):
    """Length of every cable along its route (CABLE_NAMES), in m."""
    return _lengths(node_positions(q))


def plate_pose(q):
    """u_px, u_py, u_pz (m), phi_px, phi_py, phi_pz (rad), shape (1, 6)."""
    q = numpy.asarray(q, dtype=float)
    return q[..., None, 12:18]


def _batched(x, p, jac_x, jac_p, pick, literal=False):
    x = numpy.atleast_2d(numpy.asarray(x, dtype=float))
    p = numpy.broadcast_to(numpy.asarray(p, dtype=float), x.shape[:1] + (NI,))
    parts = []
    for s in range(0, x.shape[0], _BATCH_CHUNK):
        xs, ps = x[s : s + _BATCH_CHUNK], p[s : s + _BATCH_CHUNK]
        res = _assemble(xs, ps, jac_x, jac_p, True, literal)
        parts.append(res if pick is None else res[pick])
    return numpy.concatenate(parts, axis=0)


def residual_batch(x, p):
    """residual for x of shape (B, 22); p of shape (NI,) or (B, NI)."""
    return _batched(x, p, False, False, None)


def residual_D_unknowns_batch(x, p):
    return _batched(x, p, True, False, 1)


def residual_D_inputs_batch(x, p):
    return _batched(x, p, False, True, 1)


def residual_literal_batch(x, p):
    return _batched(x, p, False, False, None, literal=True)


def node_positions_batch(q):
    q = numpy.atleast_2d(numpy.asarray(q, dtype=float))[:, :NQ]
    return _nodes_batch(q.T).T.reshape(q.shape[:1] + (len(NODE_NAMES), 3))


def cable_lengths_batch(q):
    return _lengths(node_positions_batch(q))


plate_pose_batch = plate_pose
'''


# ------------------------------------------------------------------ the robot


def _rot_np(angles) -> np.ndarray:
    ax, ay, az = angles
    cx, sx, cy, sy = math.cos(ax), math.sin(ax), math.cos(ay), math.sin(ay)
    cz, sz = math.cos(az), math.sin(az)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rx @ ry @ rz


def _unique(values: list[float], what: str) -> float:
    if max(values) - min(values) > 1e-12:
        raise PrismgenError(f"formulation 'paper' has one {what} for all (Table 1); got {values}")
    return float(values[0])


class PaperRobot:
    """The paper's robot solved with the paper's own equations (CE1-CE6).

    Same solver (prismgen.solver.newton, with its Levenberg-Marquardt fallback) and the
    same result objects as prismgen.api.Robot; `x` of a result is the paper's q.
    """

    formulation = "paper"

    def __init__(self, topology: Topology, module) -> None:
        self.topology = topology
        self.module = module
        self.options = S.SolverOptions()

    @classmethod
    def from_topology(cls, topology: Topology, regenerate: bool = True) -> PaperRobot:
        from prismgen.codegen import load_generated

        _check(topology)
        return cls(topology, load_generated(topology, "paper", regenerate=regenerate))

    @classmethod
    def load(cls, path: str, regenerate: bool = True) -> PaperRobot:
        from prismgen.loader import load_topology

        return cls.from_topology(load_topology(str(path)), regenerate=regenerate)

    def top_plate(self) -> str:
        return "plate"

    # -- inputs ---------------------------------------------------------------
    def default_inputs(self) -> dict[str, float]:
        topo = self.topology
        vals = {f"gravity.{c}": float(v) for c, v in zip("xyz", topo.gravity, strict=True)}
        vals["m_tp"] = topo.body("plate").mass_kg
        vals["m_L"] = _unique([b.mass_kg for b in topo.bars], "bar mass m_L")
        tips = [BAR_ENDS[b][1] for b in BAR_ENDS] + list(topo.body("plate").nodes)
        vals["m_n"] = _unique([topo.node_mass(n) for n in tips], "node mass m_n")
        for c in ("a1", "a2", "a3", "p1", "p2", "p3"):
            cab = topo.cable(c)
            if cab.law != "tension" or cab.tension_n is None:
                raise PrismgenError(
                    f"formulation 'paper' takes cable {c} as a given tension (Section 3.2); "
                    f"the topology has law {cab.law}"
                )
            vals[f"{c}.tension"] = float(cab.tension_n)
        s = topo.cable("s")
        if s.law != "length" or s.length_m is None:
            raise PrismgenError("formulation 'paper' holds the saddle length l_s (CE6, Eq. 23)")
        vals["s.length"] = float(s.length_m)
        vals["ce3.top_bar_weight_share"] = 0.0
        vals["ce4.node_weight_factor"] = 1.0
        vals["ce4.bar_weight_factor"] = 0.5
        return vals

    def input_vector(self, overrides: Mapping[str, object] | None = None) -> np.ndarray:
        """p for the topology's values with overrides (keys of INPUT_NAMES, aliases, gravity)."""
        vals = self.default_inputs()
        for key, value in (overrides or {}).items():
            if key == "gravity":
                parts = list(value) if isinstance(value, (list, tuple)) else str(value).split(",")
                nums = [_num(key, v) for v in parts]
                if len(nums) == 1:
                    nums = [0.0, 0.0, -abs(nums[0])]
                if len(nums) != 3:
                    raise SolverInputError(f"--set gravity={value!r}: give one number or x,y,z")
                for c, v in zip("xyz", nums, strict=True):
                    vals[f"gravity.{c}"] = v
                continue
            name = {"plate.mass": "m_tp", "node_masses.default": "m_n"}.get(key, key)
            if name.endswith(".law"):
                cable = name.rpartition(".")[0]
                want = "length" if cable == "s" else "tension"
                if str(value) != want:
                    raise SolverInputError(
                        f"--set {key}={value}: formulation 'paper' fixes {cable}'s law to {want} "
                        "(Section 3.2); use the general formulation to switch laws"
                    )
                continue
            if name not in vals:
                raise SolverInputError(
                    f"--set {key}: not an input of formulation 'paper' (inputs: "
                    + ", ".join(INPUT_NAMES)
                    + ", gravity)"
                )
            vals[name] = _num(key, value)
        return np.array([vals[n] for n in INPUT_NAMES])

    # -- guesses ---------------------------------------------------------------
    def initial_x(self, p: np.ndarray | None = None) -> np.ndarray:
        """Table 2 guess (the topology's initial_guess / initial_nodes), Eq. 16, s_s = 120 N."""
        topo = self.topology
        p = self.input_vector() if p is None else p
        x = np.zeros(len(UNKNOWN_NAMES))
        guess = topo.initial_guess
        for n in ("u_px", "u_py", "u_pz", "phi_px", "phi_py", "phi_pz"):
            x[UNKNOWN_NAMES.index(n)] = guess.get(GENERAL_COORDINATE[n], 0.0)
        u = x[12:15]
        rp = _rot_np(x[15:18])
        for joint, bname in JOINT_BAR.items():
            bar = topo.bar(bname)
            root, tip = bar.ends
            if tip not in topo.initial_nodes:
                continue
            if joint.startswith("0"):
                base = topo.body("base")
                parent = _rot_np(base.euler_xyz)
                rpos = np.array(base.position) + parent @ np.array(base.nodes[root])
            else:
                parent = rp
                rpos = u + rp @ np.array(topo.body("plate").nodes[root])
            d = np.asarray(topo.initial_nodes[tip], dtype=float) - rpos
            v = parent.T @ (d / max(np.linalg.norm(d), 1e-12))
            v = v if bar.zero_direction == "up" else -v
            x[UNKNOWN_NAMES.index(f"theta_{joint}y")] = math.asin(max(-1.0, min(1.0, v[0])))
            x[UNKNOWN_NAMES.index(f"theta_{joint}x")] = math.atan2(-v[1], v[2])
        x[18:21] = self.eq16(p)
        x[21] = 120.0  # Table 1's saddle tension
        return x

    @staticmethod
    def eq16(p: np.ndarray) -> np.ndarray:
        """Eq. 16: f = s_a + k_p l_pi + (m_tp/3 + m_L + m_n)|g|, with k_p l_pi = s_p (Eq. 18).

        Wires paired with the plate node they end at: f21 <- a2, p2; f22 <- a1, p1;
        f23 <- a3, p3 (the printed f21 <- s_a1, l_p1i gives the same for Table 1).
        """
        v = dict(zip(INPUT_NAMES, p, strict=True))
        gn = math.sqrt(v["gravity.x"] ** 2 + v["gravity.y"] ** 2 + v["gravity.z"] ** 2)
        w = (v["m_tp"] / 3 + v["m_L"] + v["m_n"]) * gn
        pairs = (("a2", "p2"), ("a1", "p1"), ("a3", "p3"))
        return np.array([v[f"{a}.tension"] + v[f"{b}.tension"] + w for a, b in pairs])

    def x_from_result(self, result: S.EquilibriumResult) -> np.ndarray:
        """The paper's q from any result (general or paper) via coordinates and bar forces."""
        x = np.zeros(len(UNKNOWN_NAMES))
        for i, n in enumerate(COORDINATE_NAMES):
            x[i] = result.coordinates[GENERAL_COORDINATE[n]]
        for k, b in enumerate(("b21", "b22", "b23")):
            x[18 + k] = result.bars[b].force_n
        x[21] = result.cables["s"].tension_n
        return x

    # -- solving ---------------------------------------------------------------
    def scale(self) -> np.ndarray:
        s = np.ones(len(RESIDUAL_NAMES))
        s[LENGTH_ROW] = S.LENGTH_ROW_SCALE
        return s

    def _newton(self, p: np.ndarray, x0: np.ndarray, literal: bool = False) -> S.NewtonResult:
        mod = self.module
        if literal:

            def fun(x):
                return mod.residual_literal(x, p), mod.residual_literal_D_unknowns(x, p)
        else:

            def fun(x):
                return mod.residual_and_jacobians(x, p)

        # the general Robot's sequence: Newton, Newton homotopy from the guess, then LM
        return S.solve_robust(fun, x0, self.scale(), self.options, len(COORDINATE_NAMES))

    def solve(
        self,
        overrides: Mapping[str, object] | None = None,
        guess: S.EquilibriumResult | np.ndarray | None = None,
        literal: bool = False,
    ) -> S.EquilibriumResult:
        """Solve CE1-CE6 for the topology's inputs with `overrides` applied.

        `guess`: a result of either formulation or a paper-ordered x; default
        `initial_x()` (Table 2, Eq. 16, s_s = 120 N). A failed solve from a converged
        result is retried by continuation in the inputs. `literal=True` solves the
        printed c1..c22 (norms, CE4's printed gravity) instead: expect no convergence.
        """
        p = self.input_vector(overrides)
        if isinstance(guess, S.EquilibriumResult):
            own = guess.x.size == len(UNKNOWN_NAMES) and guess.task == "paper"
            x0 = guess.x.copy() if own else self.x_from_result(guess)
        elif guess is not None:
            x0 = np.asarray(guess, dtype=float).copy()
        else:
            x0 = self.initial_x(p)
        res = self._newton(p, x0, literal)
        warm = isinstance(guess, S.EquilibriumResult) and guess.converged and not literal
        if not res.converged and warm and guess.task == "paper":
            res = self._continuation(x0, guess.p, p)
        return self._result(res, p, literal)

    def _continuation(self, x0: np.ndarray, p0: np.ndarray, p1: np.ndarray) -> S.NewtonResult:
        mod = self.module

        def fun_for(p):
            return lambda x: mod.residual_and_jacobians(x, p)

        return S.continuation(
            fun_for, lambda p: self.scale(), x0, p0, p1, self.options, len(COORDINATE_NAMES)
        )

    def _result(
        self, res: S.NewtonResult, p: np.ndarray, literal: bool = False
    ) -> S.EquilibriumResult:
        mod, topo = self.module, self.topology
        x = res.x
        q = x[:18]
        arr = mod.node_positions(q)
        nodes = {n: arr[i].copy() for i, n in enumerate(mod.NODE_NAMES)}
        lengths = mod.cable_lengths(q)
        v = dict(zip(INPUT_NAMES, p, strict=True))
        tension = {c: v[f"{c}.tension"] for c in ("a1", "a2", "a3", "p1", "p2", "p3")}
        tension["s"] = float(x[21])
        cables = {
            c: S.CableState(topo.cable(c).law, float(lengths[i]), float(tension[c]))
            for i, c in enumerate(CABLE_NAMES)
        }
        bars = {}
        g = p[0:3]
        tip_weight = (v["m_n"] + 0.5 * v["m_L"]) * g
        for bname, (root, tip) in BAR_ENDS.items():
            if bname in TOP_BAR_FORCE:
                force = float(x[UNKNOWN_NAMES.index(TOP_BAR_FORCE[bname])])
            else:  # mid-bar axial force from the tip's loads (CE1's forces, Eqs. 7-9)
                load = tip_weight.copy()
                for c, route in ROUTES.items():
                    nxt = route[1:] + (route[:1] if c == "s" else ())
                    segs = list(zip(route[: len(nxt)], nxt, strict=True))
                    for a, b in segs:
                        for here, there in ((a, b), (b, a)):
                            if here == tip:
                                d = nodes[there] - nodes[here]
                                load += tension[c] * d / np.linalg.norm(d)
                e = nodes[tip] - nodes[root]
                force = float(-load @ (e / np.linalg.norm(e)))
            bars[bname] = S.BarState((root, tip), force)
        slack = sorted(c for c, st in cables.items() if st.tension_n < -1e-9)
        reason = res.reason
        if res.converged:
            reason = f"{res.reason}; {STABILITY_NOTE}"
            if slack:
                reason = "converged, but cables " + ", ".join(slack) + " are slack (tension <= 0); "
                reason += STABILITY_NOTE
        coords = {
            GENERAL_COORDINATE[n]: float(val) for n, val in zip(COORDINATE_NAMES, q, strict=True)
        }
        return S.EquilibriumResult(
            converged=res.converged,
            iterations=res.iterations,
            residual_norm=res.residual_norm,
            reason=reason,
            x=x.copy(),
            p=p.copy(),
            coordinates=coords,
            kinematics_fn=lambda: (nodes, cables),
            bars_fn=lambda: bars,
            stability=None,
            slack=slack,
            method=res.method,
            task="paper-literal" if literal else "paper",
            inputs={n: float(v[n]) for n in ("a1.tension", "a2.tension", "a3.tension")},
        )

    def paper_coordinates(self, result: S.EquilibriumResult) -> dict[str, float]:
        """The result's unknowns under the paper's names (Section 3.3)."""
        return {n: float(val) for n, val in zip(UNKNOWN_NAMES, result.x, strict=True)}

    def ce2_moments(self, result: S.EquilibriumResult) -> dict[str, float]:
        """|T21|, |T22|, |T23| (Eqs. 11-13) and |T01..03| at a result: CE2 as a check."""
        m = self.module.joint_moments(result.x, result.p)
        return {n: float(np.linalg.norm(m[i])) for i, n in enumerate(MOMENT_NAMES)}


def _num(key: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise SolverInputError(f"--set {key}={value!r}: not a number") from None
    if not math.isfinite(v):
        raise SolverInputError(f"--set {key}={value!r}: not a finite number")
    return v


# ------------------------------------------------------------------ comparison


def _node_diff_mm(a: S.EquilibriumResult, b: S.EquilibriumResult) -> dict:
    per = {n: 1e3 * (a.nodes[n] - b.nodes[n]) for n in a.nodes}
    dist = np.array([np.linalg.norm(v) for v in per.values()])
    return {
        "per_node_mm": {n: [float(c) for c in v] for n, v in per.items()},
        "max_mm": float(dist.max()),
        "rms_mm": float(np.sqrt(np.mean(dist**2))),
    }


def _summary(res: S.EquilibriumResult) -> dict:
    z = {n: float(v[2]) for n, v in res.nodes.items()}
    return {
        "converged": res.converged,
        "iterations": res.iterations,
        "residual_norm": res.residual_norm,
        "method": res.method,
        "plate_z_m": res.coordinates["plate.z"],
        "phi_z_rad": res.coordinates["plate.phi_z"],
        "bottom_tip_z_mm": 1e3 * float(np.mean([z["n11"], z["n12"], z["n13"]])),
        "top_tip_z_mm": 1e3 * float(np.mean([z["n1a"], z["n1b"], z["n1c"]])),
        "saddle_tension_n": res.cables["s"].tension_n,
        "bar_force_n": {b: st.force_n for b, st in res.bars.items()},
    }


def compare(topology: Topology, regenerate: bool = True) -> dict:
    """Solve the robot under both formulations with the topology's (Table 1) inputs.

    Variants of the paper's formulation, each solved from the Table 2 guess:
    "paper" (Eq. 15 as printed, CE4 with CE2's gravity term: the default),
    "paper+bar_weight" (Eq. 15 with the top bars' plate-side half weight: the general
    model's loads, so the two must agree to solver precision), "paper_ce4_as_printed"
    (Eqs. 19-21's -(m_n + m_L) g; CE2 then fails), and the literal system c1..c22.
    Node differences are paper minus general, in mm.
    """
    from prismgen.api import Robot

    general = Robot.from_topology(topology, regenerate=regenerate).solve()
    robot = PaperRobot.from_topology(topology, regenerate=regenerate)
    out: dict = {"general": _summary(general), "variants": {}}
    variants = {
        "paper": {},
        "paper+bar_weight": dict(GENERAL_LUMPING),
        "paper_ce4_as_printed": dict(CE4_AS_PRINTED),
    }
    solved = {}
    for name, ov in variants.items():
        res = robot.solve(overrides=ov)
        solved[name] = res
        entry = _summary(res)
        entry["overrides"] = ov
        entry["vs_general"] = _node_diff_mm(res, general)
        entry["ce2_moment_norms_nm"] = robot.ce2_moments(res)
        jac = robot.module.residual_D_unknowns(res.x, res.p)
        entry["jacobian_cond"] = float(np.linalg.cond(jac * robot.scale()[:, None]))
        out["variants"][name] = entry
    # the literal system: its residual and Jacobian at the default solution, and an LM try
    base = solved["paper"]
    lit = robot.module.residual_literal(base.x, base.p)
    jl = robot.module.residual_literal_D_unknowns(base.x, base.p) * robot.scale()[:, None]
    sv = np.linalg.svd(jl, compute_uv=False)
    lit_solve = robot.solve(literal=True)
    out["literal"] = {
        "residual_at_paper_solution": dict(
            zip(LITERAL_NAMES, (float(v) for v in lit), strict=True)
        ),
        "jacobian_singular_values_at_paper_solution": [float(s) for s in sv],
        "solve_from_table2": {
            "converged": lit_solve.converged,
            "residual_norm": lit_solve.residual_norm,
            "reason": lit_solve.reason,
            "method": lit_solve.method,
            "vs_general": _node_diff_mm(lit_solve, general),
        },
    }
    return out


def format_comparison(result: dict) -> str:
    """A short text report of compare()."""
    lines = []
    g = result["general"]
    lines.append(
        f"general: plate z {g['plate_z_m']:.4f} m, phi_z {g['phi_z_rad']:+.4f} rad, "
        f"tips {g['bottom_tip_z_mm']:.1f} / {g['top_tip_z_mm']:.1f} mm, "
        f"s_s {g['saddle_tension_n']:.2f} N"
    )
    for name, v in result["variants"].items():
        d = v["vs_general"]
        lines.append(
            f"{name}: converged {v['converged']} in {v['iterations']} ({v['method']}), plate z "
            f"{v['plate_z_m']:.4f} m, phi_z {v['phi_z_rad']:+.4f} rad, "
            f"tips {v['bottom_tip_z_mm']:.1f} / {v['top_tip_z_mm']:.1f} mm, "
            f"s_s {v['saddle_tension_n']:.2f} N, f2 {v['bar_force_n']['b21']:.2f} N; "
            f"vs general max {d['max_mm']:.4g} mm rms {d['rms_mm']:.4g} mm; "
            f"max |T2x| {max(v['ce2_moment_norms_nm'][k] for k in ('T21', 'T22', 'T23')):.3g} N m"
        )
        for n, vec in d["per_node_mm"].items():
            if not n.startswith("n0"):
                lines.append(f"    {n}: " + " ".join(f"{c:+8.3f}" for c in vec))
    lit = result["literal"]
    sv = lit["jacobian_singular_values_at_paper_solution"]
    worst = max(abs(v) for v in lit["residual_at_paper_solution"].values())
    ls = lit["solve_from_table2"]
    lines.append(
        f"literal c1..c22 at the paper solution: max |c| {worst:.3g}; "
        f"Jacobian singular values min {sv[-1]:.3g} max {sv[0]:.3g}; solve from Table 2: "
        f"converged {ls['converged']}, residual {ls['residual_norm']:.3g}"
    )
    return "\n".join(lines)


if __name__ == "__main__":  # pragma: no cover - `python -m prismgen.paper_formulation [FILE]`
    import sys

    from prismgen.loader import load_topology

    path = sys.argv[1] if len(sys.argv) > 1 else "topologies/paper_triangular_2stage.yaml"
    print(format_comparison(compare(load_topology(path))))
