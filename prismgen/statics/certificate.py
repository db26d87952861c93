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

import math
from dataclasses import dataclass, field
from types import ModuleType

import numpy as np

from prismgen.model.quantities import LAW_TABLE
from prismgen.model.rotations import rotation_xyz
from prismgen.model.topology import Topology
from prismgen.statics.slack import SLACK_LAWS
from prismgen.symbolic.spec import layout_of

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
        for _name, _idx, local, _com, _ in self.plates:
            centred = local - local.mean(axis=0)
            rank = np.linalg.matrix_rank(centred, tol=1e-9) if len(local) else 0
            if rank == 3:
                self.plate_fits.append((np.linalg.pinv(centred), local.mean(axis=0), False))
            elif rank == 2 and np.allclose(local[:, 2], local[0, 2], atol=1e-12):
                self.plate_fits.append((np.linalg.pinv(centred), local.mean(axis=0), True))
            else:
                self.plate_fits.append((None, None, (local,)))


def _fit_rotation(local: np.ndarray, world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Best rotation R and translation u with world ~ u + R local (Kabsch)."""
    lc, wc = local.mean(axis=0), world.mean(axis=0)
    h = (local - lc).T @ (world - wc)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rot = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return rot, wc - rot @ lc


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product (np.cross costs more than the arithmetic at these sizes)."""
    out = np.empty(a.shape if a.shape == b.shape else np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def _frame(fit, world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A plate's rotation and origin from its reported nodes (see CertificatePlan)."""
    pinv, mean_local, planar = fit
    if pinv is None:
        return _fit_rotation(*planar, world)
    wc = world.mean(axis=0)
    rt = pinv @ (world - wc)  # rows: R e_x, R e_y, R e_z (the last 0 for a flat plate)
    if planar:
        (a0, a1, a2), (b0, b1, b2) = rt[0].tolist(), rt[1].tolist()
        rt[2] = (a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0)
    rot = rt.T
    return rot, wc - rot @ mean_local


def certify(
    plan: CertificatePlan,
    nodes: np.ndarray,
    tensions: np.ndarray,
    bar_multipliers: np.ndarray,
    p: np.ndarray,
) -> Certificate:
    """Check a posture: `nodes` (n, 3) in the module's node order, `tensions` per cable,
    `bar_multipliers` (the constrained bars' lambda: tension positive), inputs `p`."""
    g = p[plan.layout.gravity]
    n = nodes
    d = n[plan.seg_b] - n[plan.seg_a]
    seg_len = np.sqrt((d * d).sum(axis=1))
    with np.errstate(all="ignore"):
        pull = (tensions[plan.seg_c] / seg_len)[:, None] * d
        force = plan.seg_inc @ pull
        force += np.outer(p[plan.node_mass_idx] + plan.bar_half @ p[plan.bar_mass_idx], g)
        con_len = np.zeros(0)
        if plan.con_names:
            e = n[plan.con_b] - n[plan.con_a]
            con_len = np.sqrt((e * e).sum(axis=1))
            force += plan.con_inc @ ((bar_multipliers / con_len)[:, None] * e)

    # the load scale that sets the tolerances
    scale = max(
        1.0,
        float(np.abs(tensions).max()) if tensions.size else 0.0,
        float(np.abs(p[plan.all_mass_idx]).sum()) * float(np.sqrt(g @ g)),
    )
    ftol = FORCE_RTOL * scale
    mtol = ftol * plan.length_ref
    # failing checks only, as (ratio, who, what); the text is made only for those
    fails: list[tuple[float, str, str]] = []

    def check(ratio: float, who, what) -> None:
        if not ratio <= 1.0:  # (nan fails too)
            fails.append((ratio if ratio == ratio else math.inf, who(), what()))

    max_f = max_m = max_l = 0.0

    # points of no body: net force
    if plan.free_points.size:
        res = np.sqrt((force[plan.free_points] ** 2).sum(axis=1))
        k = int(np.argmax(res))
        max_f = float(res[k])
        name = plan.node_names[plan.free_points[k]]
        check(max_f / ftol, lambda: f"node {name}", lambda: f"net force {max_f:.3g} N on {name}")

    # frames of the bodies (free plates fitted to their reported nodes)
    frames = dict(plan.fixed_frames)
    plate_fit = {}
    for (name, idx, _local, com, _), fit in zip(plan.plates, plan.plate_fits):
        rot, origin = _frame(fit, n[idx])
        frames[name] = rot
        plate_fit[name] = origin + rot @ com

    # universal-jointed bars: moments about the two free axes; pass the load to the parent
    locked: list[str] = []
    couples: dict[str, np.ndarray] = {}
    if plan.rooted:
        r_idx, t_idx = plan.rooted_root, plan.rooted_tip
        arm = n[t_idx] - n[r_idx]
        moment = _cross(arm, force[t_idx])
        a1 = np.stack([frames[b][:, 0] for b in plan.rooted_body])
        ax2 = _cross(a1, arm)
        s = np.sqrt((ax2 * ax2).sum(axis=1))
        lengths = np.sqrt((arm * arm).sum(axis=1))
        m1 = (moment * a1).sum(axis=1)
        is_locked = s < LOCK_SIN * lengths
        with np.errstate(all="ignore"):
            m2 = np.where(is_locked, 0.0, (moment * ax2).sum(axis=1) / np.where(is_locked, 1, s))
        free = np.hypot(m1, m2)
        k = int(np.argmax(free))
        max_m = float(free[k])
        bar = plan.rooted_names[k]
        check(
            max_m / mtol,
            lambda: f"bar {bar}",
            lambda: f"moment {max_m:.3g} N m about the free axes of {bar}",
        )
        locked = [plan.rooted_names[i] for i in np.flatnonzero(is_locked)]
        force[r_idx] += force[t_idx]  # (roots are body nodes: distinct from every tip)
        for i, body in enumerate(plan.rooted_body):
            couples[body] = couples.get(body, 0.0) + moment[i]

    # free plates: net force and moment about the centre of mass
    for name, idx, _local, _com, mass_idx in plan.plates:
        c = plate_fit[name]
        f_net = force[idx].sum(axis=0) + p[mass_idx] * g
        m_net = _cross(n[idx] - c, force[idx]).sum(axis=0) + couples.get(name, 0.0)
        fn, mn = float(np.sqrt(f_net @ f_net)), float(np.sqrt(m_net @ m_net))
        max_f, max_m = max(max_f, fn), max(max_m, mn)
        who = f"plate {name}"
        check(fn / ftol, lambda w=who: w, lambda f=fn, w=who: f"net force {f:.3g} N on {w}")
        check(mn / mtol, lambda w=who: w, lambda m=mn, w=who: f"net moment {m:.3g} N m on {w}")

    # laws, vectorized over the cables
    pushing: list[str] = []
    if plan.n_cables:
        length = plan.cable_inc @ seg_len
        # each cable's law from the rule book: the tension it prescribes at this length (a
        # spring's clipped at zero: slack, it cannot push), or the length it holds
        selected = plan.layout.selected(p)
        values = plan.layout.cable_values(p)
        columns = [values[:, j] for j in range(values.shape[1])]
        want = np.zeros(plan.n_cables)
        prescribed = np.zeros(plan.n_cables, dtype=bool)
        held = np.zeros(plan.n_cables, dtype=bool)
        lres = np.zeros(plan.n_cables)  # a held cable's length less the length it holds
        for k, name in enumerate(plan.layout.laws):
            obey = selected[:, k]
            if not obey.any():
                continue
            law = LAW_TABLE[name]
            if law.prescribes_tension:
                tk = np.asarray(law.fixed_tension(length, *columns), dtype=float)
                if name in SLACK_LAWS:
                    tk = np.maximum(tk, 0.0)
                want = np.where(obey, tk, want)
                prescribed |= obey
            else:
                res = np.asarray(law.residual(tensions, length, *columns), dtype=float)
                lres = np.where(obey, res, lres)
                held |= obey
        ferr = np.where(prescribed, np.abs(tensions - want), 0.0)
        ferr = np.maximum(ferr, np.where(~held, -tensions, 0.0))  # only held cables may push
        lerr = np.abs(lres)
        k = int(np.argmax(ferr))
        max_f = max(max_f, float(ferr[k]))
        cname = plan.cable_names[k]
        check(
            float(ferr[k]) / ftol,
            lambda: f"cable {cname}",
            lambda: (
                f"cable {cname}: tension {tensions[k]:.6g} N where its law gives {want[k]:.6g} N"
            ),
        )
        k = int(np.argmax(lerr))
        max_l = float(lerr[k])
        cname = plan.cable_names[k]
        check(
            max_l / LENGTH_TOL_M,
            lambda: f"cable {cname}",
            lambda: f"cable {cname}: length {length[k]:.9g} m, held at {length[k] - lres[k]:.9g} m",
        )
        pushing = [plan.cable_names[c] for c in np.flatnonzero(held & (tensions < -ftol))]
    if con_len.size:
        err = np.abs(con_len - plan.con_len)
        k = int(np.argmax(err))
        max_l = max(max_l, float(err[k]))
        bname = plan.con_names[k]
        check(
            float(err[k]) / LENGTH_TOL_M,
            lambda: f"bar {bname}",
            lambda: f"bar {bname} length off by {err[k]:.3g} m",
        )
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
