"""The paper's own formulation: CE1-CE6 in the 22 unknowns of Section 3.3.

Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56, Sections 3.1-3.3 (Eqs. 2-29).
Selected with ``formulation: paper`` (``Robot.load(path, formulation="paper")``); the
generated module is ``codegen/<topology>__paper.py`` (``prismgen.symbolic.codegen``).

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

Kinematics use the same conventions as the general formulation (prismgen.symbolic.derive), so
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

import time
from dataclasses import dataclass

import sympy as sp

from prismgen.model.paper_names import (  # noqa: F401 - the names belong to this formulation
    BAR_ENDS,
    CABLE_NAMES,
    CE4_AS_PRINTED,
    COORDINATE_NAMES,
    EXTRA_UNKNOWNS,
    GENERAL_COORDINATE,
    GENERAL_LUMPING,
    INPUT_NAMES,
    INPUT_SYMBOLS,
    JOINT_BAR,
    LENGTH_ROW,
    LITERAL_NAMES,
    MOMENT_NAMES,
    RESIDUAL_NAMES,
    ROUTES,
    STABILITY_NOTE,
    TOP_BAR_FORCE,
    UNKNOWN_NAMES,
    check_paper_robot,
)
from prismgen.model.topology import Topology
from prismgen.symbolic import printer as C
from prismgen.symbolic.formulation import FORMULATION_SOURCES
from prismgen.symbolic.spec import layout_literal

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
    check_paper_robot(topology)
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


def render_body(topology: Topology, model: PaperModel | None = None) -> str:
    """The body of the generated module for formulation 'paper' (codegen adds the banner)."""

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
        f"UNKNOWN_NAMES = {C.fmt_list(list(UNKNOWN_NAMES))}",
        f"COORDINATE_NAMES = {C.fmt_list(list(COORDINATE_NAMES))}",
        "GENERAL_COORDINATE_NAMES = "
        + C.fmt_list([GENERAL_COORDINATE[n] for n in COORDINATE_NAMES]),
        f"INPUT_NAMES = {C.fmt_list(list(INPUT_NAMES))}",
        f"INPUT_SYMBOLS = {C.fmt_list(list(INPUT_SYMBOLS))}",
        f"RESIDUAL_NAMES = {C.fmt_list(list(RESIDUAL_NAMES))}",
        f"LITERAL_NAMES = {C.fmt_list(list(LITERAL_NAMES))}",
        f"MOMENT_NAMES = {C.fmt_list(list(MOMENT_NAMES))}",
        f"NODE_NAMES = {C.fmt_list(model.node_names)}",
        f"POINT_NAMES = {C.fmt_list(model.point_names)}",
        f"CABLE_NAMES = {C.fmt_list(list(CABLE_NAMES))}",
        f"CABLE_ROUTES = {C.fmt_list([ROUTES[c] for c in CABLE_NAMES])}",
        f"CABLE_CLOSED = {C.fmt_list([c == 's' for c in CABLE_NAMES])}",
        f"JOINT_BAR = {JOINT_BAR!r}",
        "PLATE_NAMES = ('plate',)",
        f"KIN_J = {C.fmt_list([(i, j) for i, j, _ in kin_j])}",
        f"RES_DX = {C.fmt_list([(i, j) for i, j, _ in dx])}",
        f"RES_DY = {C.fmt_list([(i, j) for i, j, _ in dy])}",
        f"RES_DP = {C.fmt_list([(i, j) for i, j, _ in dp])}",
        f"LIT_DX = {C.fmt_list([(i, j) for i, j, _ in lx])}",
        f"LIT_DY = {C.fmt_list([(i, j) for i, j, _ in ly])}",
        f"INPUT_LAYOUT = {input_layout()!r}",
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
    render_body.last_timing = {"derive_s": t_diff, "total_s": time.perf_counter() - t0}
    return body


def input_layout() -> dict:
    """The module's INPUT_LAYOUT (prismgen.symbolic.spec): tensions given, the saddle held
    at its length; no law selectors (the laws are the formulation's)."""
    laws = ["length" if c == "s" else "tension" for c in CABLE_NAMES]  # CE6 holds l_s
    return layout_literal(
        INPUT_NAMES, CABLE_NAMES, node_mass=["m_n"], body_mass=["m_tp", "m_L"], fixed_laws=laws
    )


def _docstring(model: PaperModel) -> str:
    def block(title, names):
        return f"{title}:\n" + "\n".join(f"    {i:3d}  {n}" for i, n in enumerate(names))

    gen = [f"{n} = {GENERAL_COORDINATE[n]}" for n in COORDINATE_NAMES]
    inputs = [f"{n}  ({s})" for n, s in zip(INPUT_NAMES, INPUT_SYMBOLS, strict=True)]
    return (
        '"""Generated statics of topology "'
        + model.topology.name
        + "\" under the paper's own formulation (CE1-CE6, Yeshmukhametov & Koganezawa 2023).\n\n"
        + "See prismgen/symbolic/paper.py for the reading of each equation.\n"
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


class PaperFormulation:
    """Formulation "paper": the paper's CE1-CE6 for its triangular two-stage robot."""

    name = "paper"
    sources = FORMULATION_SOURCES["paper"]

    def render_body(self, topology: Topology) -> str:
        return render_body(topology)


FORMULATION = PaperFormulation()
