"""The balance certificate: is a reported posture an equilibrium, checked without coordinates.

The solver works in generalized coordinates (plate rotation parameters, joint angles, points);
a bug or a chart degeneracy there can drop a balance equation without the residual noticing.
The certificate re-checks the answer from what a result reports: node positions, cable
tensions, the axial forces of the length-constrained bars, masses and gravity, and the laws.
It does Newton-Euler statics body by body:

- every bar's weight acts at its midpoint, i.e. half at each end (exact for the balance);
- a point that is no body's (the tip of a pointed bar, the ends of a free bar) balances its
  cable forces, node weight and bar end forces: 3 components each;
- a bar on a universal joint at a body node: the moment about the joint centre of everything
  acting on the bar and its tip has no component along the joint's two free axes (the first
  axis is the parent's x axis, the second is perpendicular to it and to the bar); the force
  and the moment along the locked axis pass into the parent body;
- every free plate: net force and net moment (3 components each);
- every law: tension t = T; spring t = k (L - L0) above its rest length, t = 0 at or below;
  held length L = l; every constrained bar's length; no cable pushes (t >= 0).

Tolerances scale with the loads: a force residual passes below 1e-6 of the load scale (the
largest of 1 N, the largest cable tension and the total weight; not the bar forces, which
a near self-stress can make arbitrarily large), a moment
below that times the longest bar, a length below 1e-7 m. Newton's own tolerance is 1e-8 N
(and mm), so a converged answer passes by two orders of magnitude; the failures this is built
to catch (a moment dropped at a chart singularity, a slack spring that is stretched) are
larger than the load scale times 1e-4.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from types import ModuleType

import numpy as np

from prismgen.model.quantities import LAW_TABLE
from prismgen.model.rotations import rotation_xyz
from prismgen.model.topology import Topology
from prismgen.statics.slack import SLACK_LAWS
from prismgen.symbolic.spec import SELECTED, layout_of

FORCE_RTOL = 1e-6
LENGTH_TOL_M = 1e-7
LOCK_SIN = 1e-6  # |sin| of the bar's angle to the joint's first axis below which it is locked


@dataclass
class Certificate:
    passed: bool
    max_force_residual_n: float
    max_moment_residual_nm: float
    max_length_residual_m: float
    worst: str  # the body, node, bar or cable with the largest relative residual
    worst_detail: str = ""
    force_tol_n: float = 0.0
    moment_tol_nm: float = 0.0
    locked_joints: list[str] = field(default_factory=list)
    pushing: list[str] = field(default_factory=list)  # held-length cables in compression

    def to_json(self) -> dict:
        return {
            "passed": self.passed,
            "max_force_residual_n": self.max_force_residual_n,
            "max_moment_residual_nm": self.max_moment_residual_nm,
            "max_length_residual_m": self.max_length_residual_m,
            "worst": self.worst,
            "worst_detail": self.worst_detail,
            "force_tol_n": self.force_tol_n,
            "moment_tol_nm": self.moment_tol_nm,
            "locked_joints": self.locked_joints,
            "pushing": self.pushing,
        }


class CertificatePlan:
    """Index tables for one topology and its generated module (built once per robot)."""

    def __init__(self, topology: Topology, mod: ModuleType) -> None:
        self.topology = topology
        names = list(mod.NODE_NAMES)
        self.node_names = names
        ni = {n: i for i, n in enumerate(names)}
        inputs = {n: i for i, n in enumerate(mod.INPUT_NAMES)}
        self.node_mass_idx = np.array([inputs[f"{n}.mass"] for n in names], dtype=int)
        seg_a, seg_b, seg_c = [], [], []
        for c, cable in enumerate(topology.cables):
            for a, b in cable.segments():
                seg_a.append(ni[a])
                seg_b.append(ni[b])
                seg_c.append(c)
        self.seg_a = np.array(seg_a, dtype=int)
        self.seg_b = np.array(seg_b, dtype=int)
        self.seg_c = np.array(seg_c, dtype=int)
        self.n_cables = len(topology.cables)
        self.cable_names = [c.name for c in topology.cables]
        self.layout = layout_of(mod)
        # every bar: ends, half weight at each end
        self.bar_a = np.array([ni[b.ends[0]] for b in topology.bars], dtype=int)
        self.bar_b = np.array([ni[b.ends[1]] for b in topology.bars], dtype=int)
        self.bar_mass_idx = np.array([inputs[f"{b.name}.mass"] for b in topology.bars], dtype=int)
        self.bar_names = [b.name for b in topology.bars]
        self.bar_length = np.array([b.length_m for b in topology.bars])
        # length-constrained bars, in the module's multiplier order
        closure = {b.name: b for b in topology.length_constrained_bars()}
        self.con_names = list(mod.CLOSURE_NAMES)
        self.con_a = np.array([ni[closure[n].ends[0]] for n in self.con_names], dtype=int)
        self.con_b = np.array([ni[closure[n].ends[1]] for n in self.con_names], dtype=int)
        self.con_len = np.array([closure[n].length_m for n in self.con_names])
        # universal-jointed bars on bodies
        body_of = topology.body_of_node()
        self.rooted = []  # (bar name, root idx, tip idx, body name)
        for bar in topology.bars:
            if topology.bar_kind(bar) == "rooted":
                root, tip = bar.ends
                self.rooted.append((bar.name, ni[root], ni[tip], body_of[root]))
        # points that belong to no body and no universal-jointed bar: tips of pointed bars,
        # both ends of free bars
        owned = set(body_of) | {names[t] for _, _, t, _ in self.rooted}
        self.free_points = np.array([i for i, n in enumerate(names) if n not in owned], dtype=int)
        # free plates: node indices, body-frame node positions (centred), com, mass input
        self.plates = []
        for body in topology.free_plates():
            idx = np.array([ni[n] for n in body.nodes], dtype=int)
            local = np.array([body.nodes[n] for n in body.nodes], dtype=float)
            self.plates.append(
                (
                    body.name,
                    idx,
                    local,
                    np.asarray(body.com, dtype=float),
                    inputs[f"{body.name}.mass"],
                )
            )
        self.fixed_frames = {
            b.name: rotation_xyz(b.euler_xyz) for b in topology.bodies if b.kind == "fixed"
        }
        self.length_ref = max(1.0, float(self.bar_length.max()) if self.bar_length.size else 1.0)
        nn = len(names)
        self.seg_inc = np.zeros((nn, len(seg_a)))
        self.seg_inc[self.seg_a, np.arange(len(seg_a))] += 1.0
        self.seg_inc[self.seg_b, np.arange(len(seg_a))] -= 1.0
        self.con_inc = np.zeros((nn, len(self.con_names)))
        self.con_inc[self.con_a, np.arange(len(self.con_names))] += 1.0
        self.con_inc[self.con_b, np.arange(len(self.con_names))] -= 1.0
        self.bar_half = np.zeros((nn, len(topology.bars)))
        self.bar_half[self.bar_a, np.arange(len(topology.bars))] += 0.5
        self.bar_half[self.bar_b, np.arange(len(topology.bars))] += 0.5
        self.cable_inc = np.zeros((self.n_cables, len(seg_a)))
        self.cable_inc[self.seg_c, np.arange(len(seg_a))] = 1.0
        self.all_mass_idx = np.concatenate(
            [self.node_mass_idx, self.bar_mass_idx, [pl[4] for pl in self.plates]]
        ).astype(int)
        self.rooted_names = [r[0] for r in self.rooted]
        self.rooted_root = np.array([r[1] for r in self.rooted], dtype=int)
        self.rooted_tip = np.array([r[2] for r in self.rooted], dtype=int)
        self.rooted_body = [r[3] for r in self.rooted]
        # per plate: a least-squares map from its nodes to its rotation (exact for a rigid
        # posture); flat plates (all nodes at z = 0 in the plate frame) complete R e_z as
        # R e_x x R e_y; anything else falls back to an SVD fit
        self.plate_fits = []
        self._kernel_constants: dict[str, np.ndarray] = {}
        for _name, _idx, local, _com, _ in self.plates:
            centred = local - local.mean(axis=0)
            rank = np.linalg.matrix_rank(centred, tol=1e-9) if len(local) else 0
            if rank == 3:
                self.plate_fits.append((np.linalg.pinv(centred), local.mean(axis=0), False))
            elif rank == 2 and np.allclose(local[:, 2], local[0, 2], atol=1e-12):
                self.plate_fits.append((np.linalg.pinv(centred), local.mean(axis=0), True))
            else:
                self.plate_fits.append((None, None, (local,)))
        # per cable: its laws as (record, selector index in p or None when fixed by the
        # formulation) and its values' indices in p (-1: not an input, read as 0.0)
        lay = self.layout
        self.law_rows = []
        for c in range(self.n_cables):
            if lay.has_selectors:
                laws = [
                    (LAW_TABLE[law], int(lay.selectors[c, k]), law in SLACK_LAWS)
                    for k, law in enumerate(lay.laws)
                ]
            else:
                law = lay.fixed_laws[c]
                laws = [(LAW_TABLE[law], None, law in SLACK_LAWS)]
            self.law_rows.append((laws, [int(i) for i in lay.values[c]]))
        # the same as plain functions for certify's loop: (fixed_tension or None, residual,
        # selector index or None, may go slack)
        self.law_checks = [
            (
                [
                    (law.fixed_tension if law.prescribes_tension else None, law.residual, si, sl)
                    for law, si, sl in laws
                ],
                vidx,
            )
            for laws, vidx in self.law_rows
        ]
        self.con_len_list = self.con_len.tolist()

    @functools.cached_property
    def kernel(self):  # noqa: ANN201
        """The body-by-body balance as straight-line float code for this topology
        (see _kernel_source), compiled on first use."""
        return self._compiled(False)

    @functools.cached_property
    def segment_kernel(self):  # noqa: ANN201
        """`kernel` with a tension per cable segment (friction at the pulleys)."""
        return self._compiled(True)

    def _compiled(self, per_segment: bool):  # noqa: ANN202
        source = _kernel_source(self, per_segment)
        namespace = {"math": math, "np": np, "_fit_rotation": _fit_rotation}
        namespace.update(self._kernel_constants)
        exec(compile(source, f"<certificate kernel of {self.topology.name}>", "exec"), namespace)
        return namespace["kernel"]


def _fit_rotation(local: np.ndarray, world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Best rotation R and translation u with world ~ u + R local (Kabsch)."""
    lc, wc = local.mean(axis=0), world.mean(axis=0)
    h = (local - lc).T @ (world - wc)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rot = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return rot, wc - rot @ lc


def _kernel_source(plan: CertificatePlan, per_segment: bool = False) -> str:
    """Python source of `kernel(nl, tl, ll, ps)` for one topology: straight-line float code
    (at these sizes NumPy's per-call cost is most of the time).

    nl: node coordinates, flat in the module's node order; tl: tensions per cable (per
    segment, in the plan's segment order, with `per_segment`: friction); ll: the
    constrained bars' multipliers; ps: the inputs p as a list. Returns (free, moments,
    locked, plates, lengths, bar_lengths, load): per free point its net force (N); per
    universal-jointed bar the moment about its free axes (N m) and whether the joint is at
    its lock posture; per free plate (net force, net moment); per cable its route length;
    per constrained bar its length; the sum of |masses| times |g| (N).
    """
    names = plan.node_names
    lines: list[str] = ["def kernel(nl, tl, ll, ps):"]

    def emit(s: str) -> None:
        lines.append("    " + s)

    def unpack(prefix_list: list[str], source: str) -> None:
        if prefix_list:
            emit(
                "("
                + ", ".join(prefix_list)
                + (",) = " if len(prefix_list) == 1 else ") = ")
                + source
            )

    unpack([f"n{i}_{k}" for i in range(len(names)) for k in range(3)], "nl")
    if per_segment:
        unpack([f"ts{k}" for k in range(len(plan.seg_c))], "tl")
    else:
        unpack([f"t{c}" for c in range(plan.n_cables)], "tl")
    unpack([f"lam{j}" for j in range(len(plan.con_names))], "ll")
    g0 = plan.layout.gravity.start
    emit(f"g0, g1, g2 = ps[{g0}], ps[{g0 + 1}], ps[{g0 + 2}]")

    plate_of = {}
    for pi, (_name, idx, _local, _com, _mass) in enumerate(plan.plates):
        for i in idx.tolist():
            plate_of[i] = pi
    tips = {t for _, _, t, _ in plan.rooted}
    needed = sorted(set(plan.free_points.tolist()) | tips | set(plate_of))

    # weights: the node's own mass and half of every bar that ends there
    half: dict[int, list[int]] = {}
    for a, b, m in zip(plan.bar_a.tolist(), plan.bar_b.tolist(), plan.bar_mass_idx.tolist()):
        if a != b:
            half.setdefault(a, []).append(m)
            half.setdefault(b, []).append(m)
    for i in needed:
        terms = [f"ps[{int(plan.node_mass_idx[i])}]"]
        bars = half.get(i, [])
        if bars:
            terms.append("0.5 * (" + " + ".join(f"ps[{m}]" for m in bars) + ")")
        emit(f"w = {' + '.join(terms)}")
        emit(f"f{i}_0 = w * g0; f{i}_1 = w * g1; f{i}_2 = w * g2")
    need = set(needed)

    def pull(a: int, b: int, length: str, force: str) -> None:
        """a pulled toward b and b toward a by `force` along the line a-b of `length`."""
        if a in need or b in need:
            emit(f"k = {force} / {length}")
            for k in range(3):
                if a in need:
                    emit(f"f{a}_{k} += k * d{k}")
                if b in need:
                    emit(f"f{b}_{k} -= k * d{k}")

    for s, (a, b, c) in enumerate(
        zip(plan.seg_a.tolist(), plan.seg_b.tolist(), plan.seg_c.tolist())
    ):
        emit(f"d0 = n{b}_0 - n{a}_0; d1 = n{b}_1 - n{a}_1; d2 = n{b}_2 - n{a}_2")
        emit(f"s{s} = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)")
        pull(a, b, f"s{s}", f"ts{s}" if per_segment else f"t{c}")
    for j, (a, b) in enumerate(zip(plan.con_a.tolist(), plan.con_b.tolist())):
        emit(f"d0 = n{b}_0 - n{a}_0; d1 = n{b}_1 - n{a}_1; d2 = n{b}_2 - n{a}_2")
        emit(f"b{j} = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)")
        pull(a, b, f"b{j}", f"lam{j}")

    def norm(v: str) -> str:
        return f"math.sqrt({v}0 * {v}0 + {v}1 * {v}1 + {v}2 * {v}2)"

    free = [
        f"math.sqrt(f{i}_0 * f{i}_0 + f{i}_1 * f{i}_1 + f{i}_2 * f{i}_2)"
        for i in plan.free_points.tolist()
    ]
    emit("free = [" + ", ".join(free) + "]")

    # free plates' frames, fitted to their reported nodes: R e_x, R e_y, R e_z as rows r0..r2
    for pi, ((_name, idx, _local, com, _mass), fit) in enumerate(zip(plan.plates, plan.plate_fits)):
        pinv, mean_local, planar = fit
        idx = idx.tolist()
        if pinv is None:
            plan._kernel_constants[f"_LOCAL{pi}"] = planar[0]
            rows = ", ".join(f"(n{i}_0, n{i}_1, n{i}_2)" for i in idx)
            emit(f"rot, origin = _fit_rotation(_LOCAL{pi}, np.array([{rows}]))")
            emit(
                f"(P{pi}r0_0, P{pi}r1_0, P{pi}r2_0), (P{pi}r0_1, P{pi}r1_1, P{pi}r2_1), "
                f"(P{pi}r0_2, P{pi}r1_2, P{pi}r2_2) = rot.tolist()"
            )
            emit(f"P{pi}o0, P{pi}o1, P{pi}o2 = origin.tolist()")
        else:
            inv = 1.0 / len(idx)
            for k in range(3):
                emit(f"P{pi}w{k} = ({' + '.join(f'n{i}_{k}' for i in idx)}) * {inv!r}")
            for r in range(2 if planar else 3):
                for k in range(3):
                    terms = " + ".join(
                        f"{float(pinv[r, j])!r} * (n{i}_{k} - P{pi}w{k})" for j, i in enumerate(idx)
                    )
                    emit(f"P{pi}r{r}_{k} = {terms}")
            if planar:  # R e_z = R e_x x R e_y
                a, b = f"P{pi}r0_", f"P{pi}r1_"
                emit(f"P{pi}r2_0 = {a}1 * {b}2 - {a}2 * {b}1")
                emit(f"P{pi}r2_1 = {a}2 * {b}0 - {a}0 * {b}2")
                emit(f"P{pi}r2_2 = {a}0 * {b}1 - {a}1 * {b}0")
            ml = [float(v) for v in mean_local]
            for k in range(3):
                emit(
                    f"P{pi}o{k} = P{pi}w{k} - ({' + '.join(f'P{pi}r{r}_{k} * {ml[r]!r}' for r in range(3))})"
                )
        cm = [float(v) for v in com]
        for k in range(3):
            emit(
                f"P{pi}c{k} = P{pi}o{k} + {' + '.join(f'P{pi}r{r}_{k} * {cm[r]!r}' for r in range(3))}"
            )
        emit(f"P{pi}m0 = P{pi}m1 = P{pi}m2 = 0.0")  # couples of the bars jointed to it

    # universal-jointed bars: moment about the joint of what acts on the tip, its components
    # along the two free axes; then the tip's load passes to the parent
    moments, locks = [], []
    for k, (_bar, r, tip, body) in enumerate(plan.rooted):
        pi = next((j for j, pl in enumerate(plan.plates) if pl[0] == body), None)
        if pi is None:
            ax = [float(v) for v in plan.fixed_frames[body][:, 0]]
            emit(f"a0, a1, a2 = {ax[0]!r}, {ax[1]!r}, {ax[2]!r}")
        else:
            emit(f"a0, a1, a2 = P{pi}r0_0, P{pi}r0_1, P{pi}r0_2")
        emit(f"e0 = n{tip}_0 - n{r}_0; e1 = n{tip}_1 - n{r}_1; e2 = n{tip}_2 - n{r}_2")
        emit(f"m0 = e1 * f{tip}_2 - e2 * f{tip}_1")
        emit(f"m1 = e2 * f{tip}_0 - e0 * f{tip}_2")
        emit(f"m2 = e0 * f{tip}_1 - e1 * f{tip}_0")
        emit("c0 = a1 * e2 - a2 * e1; c1 = a2 * e0 - a0 * e2; c2 = a0 * e1 - a1 * e0")
        emit(f"sn = {norm('c')}")
        emit(f"lock{k} = sn < {LOCK_SIN!r} * {norm('e')}")
        emit(
            f"mr{k} = math.hypot(m0 * a0 + m1 * a1 + m2 * a2, "
            f"0.0 if lock{k} else (m0 * c0 + m1 * c1 + m2 * c2) / sn)"
        )
        moments.append(f"mr{k}")
        locks.append(f"lock{k}")
        if r in need:
            for j in range(3):
                emit(f"f{r}_{j} += f{tip}_{j}")
        if pi is not None:
            emit(f"P{pi}m0 += m0; P{pi}m1 += m1; P{pi}m2 += m2")

    # free plates: net force, and net moment about the centre of mass
    plates = []
    for pi, (_name, idx, _local, _com, mass) in enumerate(plan.plates):
        idx = idx.tolist()
        for k in range(3):
            emit(f"F{k} = {' + '.join(f'f{i}_{k}' for i in idx)} + ps[{mass}] * g{k}")
        for k in range(3):
            emit(f"M{k} = P{pi}m{k}")
        for i in idx:
            emit(f"r0 = n{i}_0 - P{pi}c0; r1 = n{i}_1 - P{pi}c1; r2 = n{i}_2 - P{pi}c2")
            emit(f"M0 += r1 * f{i}_2 - r2 * f{i}_1")
            emit(f"M1 += r2 * f{i}_0 - r0 * f{i}_2")
            emit(f"M2 += r0 * f{i}_1 - r1 * f{i}_0")
        emit(f"pl{pi} = ({norm('F')}, {norm('M')})")
        plates.append(f"pl{pi}")

    by_cable: dict[int, list[str]] = {}
    for s, c in enumerate(plan.seg_c.tolist()):
        by_cable.setdefault(c, []).append(f"s{s}")
    lengths = [" + ".join(by_cable.get(c, ["0.0"])) for c in range(plan.n_cables)]
    masses = " + ".join(f"abs(ps[{int(i)}])" for i in plan.all_mass_idx.tolist()) or "0.0"
    emit(f"load = ({masses}) * math.sqrt(g0 * g0 + g1 * g1 + g2 * g2)")
    emit(
        f"return free, [{', '.join(moments)}], "
        f"[{', '.join(locks)}], [{', '.join(plates)}], [{', '.join(lengths)}], "
        f"[{', '.join(f'b{j}' for j in range(len(plan.con_names)))}], load"
    )
    return "\n".join(lines) + "\n"


def _worst(values: list[float]) -> int:
    """Index of the largest value, a nan counting as the largest (the first of them)."""
    k, best = 0, -math.inf
    for i, v in enumerate(values):
        if v != v:
            return i
        if v > best:
            k, best = i, v
    return k


def certify(
    plan: CertificatePlan,
    nodes: np.ndarray,
    tensions: np.ndarray,
    bar_multipliers: np.ndarray,
    p: np.ndarray,
    segment_tensions: np.ndarray | None = None,
    contacts: list[tuple[str, float]] | None = None,
) -> Certificate:
    """Check a posture: `nodes` (n, 3) in the module's node order, `tensions` per cable,
    `bar_multipliers` (the constrained bars' lambda: tension positive), inputs `p`.

    With friction at the pulleys: `segment_tensions` (per segment, the plan's order) pull
    the nodes instead, each cable's law is checked at its first segment (`tensions`), and
    `contacts` gives every contact's band excess (N, <= 0 inside its band,
    prismgen.model.friction.band_excess), checked against the force tolerance."""
    tl = np.asarray(tensions, dtype=float).tolist()
    ps = np.asarray(p, dtype=float).tolist()
    seg = None if segment_tensions is None else np.asarray(segment_tensions, float).tolist()
    try:
        free, moments, locks, plates, length, con_len, load = (
            plan.kernel if seg is None else plan.segment_kernel
        )(
            np.asarray(nodes, dtype=float).ravel().tolist(),
            tl if seg is None else seg,
            np.asarray(bar_multipliers, dtype=float).tolist(),
            ps,
        )
    except ZeroDivisionError:  # a segment, bar or joint of zero length: no posture
        return Certificate(
            passed=False,
            max_force_residual_n=math.inf,
            max_moment_residual_nm=math.inf,
            max_length_residual_m=math.inf,
            worst="geometry",
            worst_detail="a cable segment or bar of zero length",
        )

    # the load scale that sets the tolerances (nan anywhere fails the checks below)
    scale = max(1.0, max(map(abs, tl)) if tl else 0.0, max(map(abs, seg)) if seg else 0.0, load)
    ftol = FORCE_RTOL * scale
    mtol = ftol * plan.length_ref
    # failing checks only, as (ratio, who, what); the text is made only for those (a
    # passing check costs one comparison: this runs after every converged solve)
    fails: list[tuple[float, str, str]] = []

    def fail(ratio: float, who: str, what: str) -> None:
        fails.append((ratio if ratio == ratio else math.inf, who, what))

    max_f = max_m = max_l = 0.0

    # points of no body: net force
    if free:
        k = _worst(free)
        max_f = free[k]
        if not max_f <= ftol:  # (nan fails too)
            name = plan.node_names[int(plan.free_points[k])]
            fail(max_f / ftol, f"node {name}", f"net force {max_f:.3g} N on {name}")

    # universal-jointed bars: moments about the two free axes
    locked: list[str] = []
    if moments:
        k = _worst(moments)
        max_m = moments[k]
        if not max_m <= mtol:
            bar = plan.rooted_names[k]
            fail(max_m / mtol, f"bar {bar}", f"moment {max_m:.3g} N m about the free axes of {bar}")
        if any(locks):
            locked = [plan.rooted_names[i] for i, lk in enumerate(locks) if lk]

    # free plates: net force and moment about the centre of mass
    for (name, *_), (fn, mn) in zip(plan.plates, plates):
        max_f, max_m = max(max_f, fn), max(max_m, mn)
        if not fn <= ftol:
            fail(fn / ftol, f"plate {name}", f"net force {fn:.3g} N on plate {name}")
        if not mn <= mtol:
            fail(mn / mtol, f"plate {name}", f"net moment {mn:.3g} N m on plate {name}")

    # each cable's law from the rule book: the tension it prescribes at this length (a
    # spring's clipped at zero: slack, it cannot push), or the length it holds
    pushing: list[str] = []
    if plan.n_cables:
        pz = ps + [0.0]  # a value index of -1 (not an input) reads 0.0
        ferr, want, lres = [], [], []
        for c, (laws, vidx) in enumerate(plan.law_checks):
            vals = [pz[i] for i in vidx]
            t, lc = tl[c], length[c]
            wc = res = 0.0
            prescribed = held = False
            for fixed, resid, si, slack in laws:
                if si is not None and not pz[si] > SELECTED:
                    continue
                if fixed is not None:
                    wc = fixed(lc, *vals)
                    if slack and wc < 0.0:
                        wc = 0.0
                    prescribed = True
                else:
                    res = resid(t, lc, *vals)
                    held = True
            e = abs(t - wc) if prescribed else 0.0
            if not held and not -t <= e:  # only held cables may push (nan fails)
                e = -t
            ferr.append(e)
            want.append(wc)
            lres.append(res)
            if held and t < -ftol:
                pushing.append(plan.cable_names[c])
        k = _worst(ferr)
        max_f = max(max_f, ferr[k])
        if not ferr[k] <= ftol:
            cname = plan.cable_names[k]
            fail(
                ferr[k] / ftol,
                f"cable {cname}",
                f"cable {cname}: tension {tl[k]:.6g} N where its law gives {want[k]:.6g} N",
            )
        lerr = [abs(r) for r in lres]
        j = _worst(lerr)
        max_l = lerr[j]
        if not max_l <= LENGTH_TOL_M:
            lname = plan.cable_names[j]
            fail(
                max_l / LENGTH_TOL_M,
                f"cable {lname}",
                f"cable {lname}: length {length[j]:.9g} m, held at {length[j] - lres[j]:.9g} m",
            )
    if contacts:  # friction: every contact inside its band (stick) or on its edge (slip)
        k = _worst([e for _, e in contacts])
        cname, ce = contacts[k]
        max_f = max(max_f, ce)
        if not ce <= ftol:
            fail(ce / ftol, cname, f"{cname}: tensions {ce:.3g} N outside its friction band")
    if con_len:
        err = [abs(a - b) for a, b in zip(con_len, plan.con_len_list)]
        k = _worst(err)
        max_l = max(max_l, err[k])
        if not err[k] <= LENGTH_TOL_M:
            bname = plan.con_names[k]
            fail(err[k] / LENGTH_TOL_M, f"bar {bname}", f"bar {bname} length off by {err[k]:.3g} m")
    passed = not fails
    _, worst, detail = max(fails, key=lambda c: c[0]) if fails else (0.0, "", "")
    return Certificate(
        passed=passed,
        max_force_residual_n=max_f,
        max_moment_residual_nm=max_m,
        max_length_residual_m=max_l,
        worst=worst,
        worst_detail=detail,
        force_tol_n=ftol,
        moment_tol_nm=mtol,
        locked_joints=locked,
        pushing=pushing,
    )
