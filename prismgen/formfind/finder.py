"""Form-finding: an equilibrium a robot can stand in, found from a poor guess.

The runtime solver (prismgen.api) is Newton on the generated residual: fast, and it walks to
the equilibrium nearest its guess, stable or not. Form-finding has to *choose* the posture,
so it works on a model of its own, written here in node coordinates and independent of the
generated code (it doubles as a check of it):

- unknowns: the world positions of the bar-owned nodes and the pose of every free plate;
- potential V: gravity (node masses, half of each bar's mass at each end, plate masses at
  their centres of mass), t L for tension-law cables, k/2 (L - r)^2 for taut springs;
- constraints: every bar's length, every held cable length.

Three methods from the tensegrity form-finding literature, used in this order:

1. **Symmetric reduction** (the symmetry-adapted approach of Connelly and Terrell; see also
   Zhang and Ohsaki, *Tensegrity Structures*, ch. 5): a P-fold symmetric design is solved
   in its fixed-point subspace, one representative node per orbit plus each plate's height
   and twist (6 unknowns per module of the paper robot instead of 6 P + 6). By the principle
   of symmetric criticality an equilibrium there is an equilibrium of the whole robot.
2. **Energy descent** for the stable branch: a manifold Newton method on V restricted to the
   constraints, with the reduced Hessian shifted until it is positive definite (the inertia
   correction of interior-point/SQP solvers, Nocedal and Wright ch. 18-19). Every accepted
   step lowers V on the constraint manifold, so it cannot stop at a saddle: where the
   symmetric equilibrium is unstable it leaves along the unstable mode and settles in the
   nearest stable posture (what a dynamic-relaxation settle would do, without its damping
   parameters). Used under the actuation the robot is operated with (`actuation`).
3. **Continuation**: Newton steps on the equilibrium equations (saddles allowed) while a
   parameter moves from a design that works to the target (used for families, whose
   equilibrium is followed from the member's geometric guess).

`formfind(topology)` returns a FormFindResult; `with_posture(topology, posture)` writes a
posture into a topology's `initial_guess`; `check_posture` confirms it with the public
runtime (`Robot.solve`, its certificate when there is one, stability, clearance).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from prismgen.errors import PrismgenError
from prismgen.fast import kernels as fast
from prismgen.model.masses import lumped_masses
from prismgen.model.overrides import (
    ACTUATION_CHOICES,
    actuation_laws,
    classify_overrides,
    with_overrides,
)
from prismgen.model.quantities import LAW_FIELDS, law
from prismgen.model.rotations import euler_xyz, rot_z, rotation_vector_matrix, rotation_xyz
from prismgen.model.topology import Cable, Topology
from prismgen.statics import equilibrium
from prismgen.statics.clearance import clearance
from prismgen.statics.guess import Posture, guess_posture
from prismgen.statics.newton import (
    ARMIJO,
    converged,
    residual_norm,
    step_fraction,
    sufficient_decrease,
)
from prismgen.statics.slack import SLACK_LAWS, cannot_push
from prismgen.statics.solver import LENGTH_ROW_SCALE
from prismgen.statics.stability import Modes, classify, projected_modes, tangent_basis
from prismgen.statics.system import System
from prismgen.symbolic.codegen import load_generated

SYMMETRY_TOL_M = 1e-9


class FormFindError(PrismgenError):
    """Form-finding cannot start (a topology it cannot model, bad options)."""


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b over the last axis (broadcasting), without np.cross's overhead."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


# --------------------------------------------------------------------------- the model
class NodeModel:
    """Statics of a topology in node coordinates (see the module docstring).

    x = (bar-owned node positions, 3 each; then per free plate a translation and a rotation
    vector w, the plate's rotation being exp([w]x) R_ref). `rebase(x)` moves R_ref to the
    current rotation and zeroes w, so the rotation chart never degenerates.
    """

    def __init__(self, topology: Topology, cables: Mapping[str, Cable] | None = None):
        self.topology = topology
        self.cables = [(cables or {}).get(c.name, c) for c in topology.cables]
        body_of = topology.body_of_node()
        self.node_names = topology.node_names()
        self.index = {n: i for i, n in enumerate(self.node_names)}
        n_nodes = len(self.node_names)
        self.free_nodes = [n for n in self.node_names if n not in body_of]
        self.plates = [b for b in topology.bodies if b.kind == "free"]
        self.n = 3 * len(self.free_nodes) + 6 * len(self.plates)
        self.fixed_pos = np.zeros((n_nodes, 3))
        self.kind = np.zeros(n_nodes, dtype=int)  # 0 fixed, 1 free node, 2 plate node
        self.col = np.zeros(n_nodes, dtype=int)  # first column of a free node
        self.plate_of = np.full(n_nodes, -1)
        self.local = np.zeros((n_nodes, 3))
        for body in topology.bodies:
            if body.kind == "fixed":
                r = rotation_xyz(np.asarray(body.euler_xyz, dtype=float))
                for name, p in body.nodes.items():
                    self.fixed_pos[self.index[name]] = np.asarray(body.position) + r @ p
        for k, name in enumerate(self.free_nodes):
            i = self.index[name]
            self.kind[i], self.col[i] = 1, 3 * k
        self.plate_col = [3 * len(self.free_nodes) + 6 * j for j in range(len(self.plates))]
        for j, body in enumerate(self.plates):
            for name, p in body.nodes.items():
                i = self.index[name]
                self.kind[i], self.plate_of[i], self.local[i] = 2, j, p
        self.r_ref = [np.eye(3) for _ in self.plates]
        # masses where the statics core lumps them (prismgen.model.masses)
        g = np.asarray(topology.gravity, dtype=float)
        self.g = g
        lumped = lumped_masses(topology)
        self.mass = np.array([lumped[n] for n in self.node_names], dtype=float)
        self.plate_mass = np.array([lumped[f"{b.name}.com"] for b in self.plates])
        self.plate_com = np.array([b.com for b in self.plates], dtype=float).reshape(-1, 3)
        # bars and cable segments as index arrays
        self.bar_i = np.array([self.index[b.ends[0]] for b in topology.bars], dtype=int)
        self.bar_j = np.array([self.index[b.ends[1]] for b in topology.bars], dtype=int)
        self.bar_len = np.array([b.length_m for b in topology.bars], dtype=float)
        si, sj, sc = [], [], []
        for c, cab in enumerate(self.cables):
            for a, b in cab.segments():
                si.append(self.index[a])
                sj.append(self.index[b])
                sc.append(c)
        self.seg_i, self.seg_j, self.seg_c = (np.array(v, dtype=int) for v in (si, sj, sc))
        self.set_laws(self.cables)

    # -- laws ---------------------------------------------------------------------
    def set_laws(self, cables: list[Cable]) -> None:
        """The cables' laws (prismgen.model.quantities.LAW_TABLE): a law that prescribes
        the tension at a length gives it (springs slack rather than pushing,
        prismgen.statics.slack); a law that does not (a held length) is a constraint."""
        self.cables = list(cables)
        values = [
            [c.tension_n, c.stiffness_n_per_m, c.rest_length_m, c.length_m] for c in self.cables
        ]
        self.values = np.array(values, dtype=float).reshape(-1, 4)  # CABLE_QUANTITIES order
        self.values = np.nan_to_num(self.values)  # a quantity a law does not read: 0
        names = [c.law for c in self.cables]
        self.law_rows = {n: np.flatnonzero([m == n for m in names]) for n in dict.fromkeys(names)}
        held = {n for n in self.law_rows if law(n).fixed_tension(0.0, 0.0, 0.0, 0.0, 0.0) is None}
        self.held = [c for c, n in enumerate(names) if n in held]
        self.may_slack = np.array([n in SLACK_LAWS for n in names], dtype=bool)
        self.rest = self.values[:, 2]
        self.held_len = self.values[self.held, 3]
        self.m = len(self.bar_len) + len(self.held)

    def constraint_names(self) -> list[str]:
        return [f"{b.name}.length" for b in self.topology.bars] + [
            f"{self.cables[c].name}.length" for c in self.held
        ]

    # -- kinematics -----------------------------------------------------------------
    def plate_pose(self, x: np.ndarray, j: int) -> tuple[np.ndarray, np.ndarray]:
        c = self.plate_col[j]
        return x[c : c + 3].copy(), rotation_vector_matrix(x[c + 3 : c + 6]) @ self.r_ref[j]

    def rebase(self, x: np.ndarray) -> np.ndarray:
        x = x.copy()
        for j in range(len(self.plates)):
            _, r = self.plate_pose(x, j)
            self.r_ref[j] = r
            c = self.plate_col[j]
            x[c + 3 : c + 6] = 0.0
        return x

    def positions(self, x: np.ndarray) -> np.ndarray:
        pos = self.fixed_pos.copy()
        free = self.kind == 1
        cols = self.col[free][:, None] + np.arange(3)
        pos[free] = x[cols]
        for j in range(len(self.plates)):
            t, r = self.plate_pose(x, j)
            sel = self.plate_of == j
            pos[sel] = t + self.local[sel] @ r.T
        return pos

    def _pullback(self, x: np.ndarray, gp: np.ndarray, plate_force: np.ndarray) -> np.ndarray:
        """d/dx of a function whose gradient in the node positions is gp (N, 3), plus
        forces on the plates' centres of mass (gradient of a potential there)."""
        out = np.zeros(self.n)
        free = self.kind == 1
        cols = self.col[free][:, None] + np.arange(3)
        out[cols] = gp[free]
        for j in range(len(self.plates)):
            t, r = self.plate_pose(x, j)
            sel = self.plate_of == j
            arm = self.local[sel] @ r.T  # world-frame lever arms
            c = self.plate_col[j]
            f = gp[sel].sum(axis=0) + plate_force[j]
            mom = _cross(arm, gp[sel]).sum(axis=0) + _cross(r @ self.plate_com[j], plate_force[j])
            out[c : c + 3] = f
            out[c + 3 : c + 6] = mom  # d/dw of exp([w]x) R_ref at small w: moments
        return out

    # -- potential, constraints -------------------------------------------------------
    def cable_lengths(self, pos: np.ndarray) -> np.ndarray:
        d = pos[self.seg_j] - pos[self.seg_i]
        return np.bincount(self.seg_c, np.linalg.norm(d, axis=1), len(self.cables))

    def _law_tensions(self, lengths: np.ndarray) -> np.ndarray:
        """Tensions the laws prescribe at these lengths (0 for held lengths)."""
        t = np.zeros(len(self.cables))
        for name, rows in self.law_rows.items():
            fixed = law(name).fixed_tension(lengths[rows], *self.values[rows].T)
            if fixed is not None:
                t[rows] = fixed
        return cannot_push(t, self.may_slack)

    def tensions(self, pos: np.ndarray, lam: np.ndarray | None = None) -> np.ndarray:
        t = self._law_tensions(self.cable_lengths(pos))
        if lam is not None and self.held:
            t[self.held] = lam[len(self.bar_len) :]
        return t

    def potential(self, x: np.ndarray) -> float:
        """Gravity plus each cable's energy, the integral of its prescribed tension over
        its length from its rest length (exact by the trapezoid rule for tensions affine in
        the length on each side of the rest length, as every law of LAW_TABLE's is; up to
        a constant per cable, which no comparison of potentials sees)."""
        pos = self.positions(x)
        v = -float(self.mass @ (pos @ self.g))
        for j in range(len(self.plates)):
            t, r = self.plate_pose(x, j)
            v -= self.plate_mass[j] * float(self.g @ (t + r @ self.plate_com[j]))
        lengths = self.cable_lengths(pos)
        at_rest = self._law_tensions(self.rest)
        v += float(np.sum(0.5 * (at_rest + self._law_tensions(lengths)) * (lengths - self.rest)))
        return v

    def _length_grads(self, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = pos[self.seg_j] - pos[self.seg_i]
        length = np.linalg.norm(d, axis=1)
        u = d / np.maximum(length, 1e-15)[:, None]
        return u, length

    def gradient(self, x: np.ndarray, lam: np.ndarray | None = None) -> np.ndarray:
        """dV/dx, plus the constraint forces J^T lam when multipliers are given."""
        pos = self.positions(x)
        gp = -self.mass[:, None] * self.g[None, :]
        u, _ = self._length_grads(pos)
        t = self.tensions(pos, lam)
        f = t[self.seg_c][:, None] * u
        np.add.at(gp, self.seg_j, f)
        np.add.at(gp, self.seg_i, -f)
        if lam is not None:
            lb = lam[: len(self.bar_len)]
            d = pos[self.bar_j] - pos[self.bar_i]
            ub = d / np.maximum(np.linalg.norm(d, axis=1), 1e-15)[:, None]
            fb = lb[:, None] * ub
            np.add.at(gp, self.bar_j, fb)
            np.add.at(gp, self.bar_i, -fb)
        plate_force = -self.plate_mass[:, None] * self.g[None, :]
        return self._pullback(x, gp, plate_force)

    def constraints(self, x: np.ndarray) -> np.ndarray:
        pos = self.positions(x)
        bars = np.linalg.norm(pos[self.bar_j] - pos[self.bar_i], axis=1) - self.bar_len
        held = self.cable_lengths(pos)[self.held] - self.held_len if self.held else np.zeros(0)
        return np.concatenate([bars, held])

    def constraint_jacobian(self, x: np.ndarray) -> np.ndarray:
        pos = self.positions(x)
        n_nodes = len(self.node_names)
        jp = np.zeros((self.m, n_nodes, 3))
        d = pos[self.bar_j] - pos[self.bar_i]
        ub = d / np.maximum(np.linalg.norm(d, axis=1), 1e-15)[:, None]
        rows = np.arange(len(self.bar_len))
        np.add.at(jp, (rows, self.bar_j), ub)
        np.add.at(jp, (rows, self.bar_i), -ub)
        if self.held:
            u, _ = self._length_grads(pos)
            for r, c in enumerate(self.held):
                sel = self.seg_c == c
                row = len(self.bar_len) + r
                np.add.at(jp[row], self.seg_j[sel], u[sel])
                np.add.at(jp[row], self.seg_i[sel], -u[sel])
        out = np.zeros((self.m, self.n))
        free = np.flatnonzero(self.kind == 1)
        cols = (self.col[free][:, None] + np.arange(3)).ravel()
        out[:, cols] = jp[:, free, :].reshape(self.m, -1)
        for j in range(len(self.plates)):
            t, r = self.plate_pose(x, j)
            sel = np.flatnonzero(self.plate_of == j)
            arm = self.local[sel] @ r.T
            c = self.plate_col[j]
            out[:, c : c + 3] = jp[:, sel, :].sum(axis=1)
            out[:, c + 3 : c + 6] = _cross(arm[None, :, :], jp[:, sel, :]).sum(axis=1)
        return out

    def multipliers(self, x: np.ndarray) -> np.ndarray:
        """Least-squares constraint forces at x: min |dV/dx + J^T lam|."""
        a = self.constraint_jacobian(x)
        lam, *_ = np.linalg.lstsq(a.T, -self.gradient(x), rcond=None)
        return lam

    def hessian_along(
        self, x: np.ndarray, lam: np.ndarray, basis: np.ndarray, h: float = 1e-6
    ) -> np.ndarray:
        """H @ basis, H the Hessian of the Lagrangian in x (central differences of the
        exact gradient along the basis columns). Exact at equilibria (see `rebase`)."""
        out = np.empty((self.n, basis.shape[1]))
        for k in range(basis.shape[1]):
            e = h * basis[:, k]
            out[:, k] = (self.gradient(x + e, lam) - self.gradient(x - e, lam)) / (2 * h)
        return out

    # -- postures ---------------------------------------------------------------------
    def posture(self, x: np.ndarray) -> Posture:
        pos = self.positions(x)
        nodes = {n: pos[self.index[n]].copy() for n in self.free_nodes}
        plates = {b.name: self.plate_pose(x, j) for j, b in enumerate(self.plates)}
        return Posture(nodes, plates)

    def all_positions(self, x: np.ndarray) -> dict[str, np.ndarray]:
        pos = self.positions(x)
        return {n: pos[i].copy() for n, i in self.index.items()}

    def x_of(self, posture: Posture) -> np.ndarray:
        x = np.zeros(self.n)
        for name in self.free_nodes:
            c = self.col[self.index[name]]
            x[c : c + 3] = posture.nodes[name]
        for j, body in enumerate(self.plates):
            t, r = posture.plates[body.name]
            c = self.plate_col[j]
            x[c : c + 3] = t
            self.r_ref[j] = np.array(r, dtype=float)
        return x


# --------------------------------------------------------------------------- symmetry
@dataclass
class Symmetry:
    """A P-fold rotation about the world z axis that maps the design onto itself."""

    order: int
    node_map: dict[str, str]  # node -> its image under one rotation by 2 pi / order
    bar_orbits: list[list[int]]  # bar indices, each orbit in rotation order
    cable_orbits: list[list[int]]

    @property
    def angle(self) -> float:
        return 2 * math.pi / self.order


def _close(a, b, tol: float = 1e-7) -> bool:  # noqa: ANN001
    return bool(np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=tol))


def _same_cable(a: Cable, b: Cable) -> bool:
    fields = ("law", "closed", "tension_n", "stiffness_n_per_m", "rest_length_m", "length_m")
    for f in fields:
        va, vb = getattr(a, f), getattr(b, f)
        if isinstance(va, float) and isinstance(vb, float):
            if abs(va - vb) > 1e-9 * max(1.0, abs(va)):
                return False
        elif va != vb:
            return False
    return True


def _route_matches(image: tuple[str, ...], route: tuple[str, ...], closed: bool) -> bool:
    if len(image) != len(route):
        return False
    if not closed:
        return image == route or image == route[::-1]
    n = len(route)
    for k in range(n):
        shifted = route[k:] + route[:k]
        if image == shifted or image == tuple(reversed(shifted)):
            return True
    return False


def _try_symmetry(topology: Topology, order: int) -> Symmetry | None:  # noqa: C901
    rz = rot_z(2 * math.pi / order)
    node_map: dict[str, str] = {}
    for body in topology.bodies:
        if body.kind == "fixed":
            r = rotation_xyz(np.asarray(body.euler_xyz, dtype=float))
            world = {n: np.asarray(body.position) + r @ p for n, p in body.nodes.items()}
        else:
            if not _close(body.com[:2], (0.0, 0.0)):
                return None
            world = {n: np.asarray(p, dtype=float) for n, p in body.nodes.items()}
        for name, p in world.items():
            image = [m for m, q in world.items() if _close(rz @ p, q)]
            if len(image) != 1:
                return None
            node_map[name] = image[0]
    bars = list(topology.bars)
    by_ends = {}
    for k, bar in enumerate(bars):
        by_ends.setdefault(bar.ends[0], []).append(k)
    bar_map: dict[int, int] = {}
    pending = list(range(len(bars)))
    while pending:
        progressed = False
        for k in list(pending):
            bar = bars[k]
            a, b = bar.ends
            if a not in node_map:
                continue
            cands = [
                j
                for j in by_ends.get(node_map[a], [])
                if bars[j].joints == bar.joints
                and abs(bars[j].length_m - bar.length_m) < 1e-12
                and abs(bars[j].mass_kg - bar.mass_kg) < 1e-12
                and topology.diameter_of(bars[j]) == topology.diameter_of(bar)
                and (b not in node_map or node_map[b] == bars[j].ends[1])
            ]
            if b not in node_map and len(cands) == 1:
                node_map[b] = bars[cands[0]].ends[1]
            if b in node_map:
                cands = [j for j in cands if bars[j].ends[1] == node_map[b]]
            if len(cands) != 1:
                return None
            bar_map[k] = cands[0]
            pending.remove(k)
            progressed = True
        if not progressed:
            return None
    names = topology.node_names()
    if set(node_map) != set(names) or set(node_map.values()) != set(names):
        return None
    for n in names:
        if node_map[n] == n or abs(topology.node_mass(n) - topology.node_mass(node_map[n])) > 1e-12:
            return None
    cables = list(topology.cables)
    cable_map: dict[int, int] = {}
    for k, cab in enumerate(cables):
        image = tuple(node_map[n] for n in cab.route)
        cands = [
            j
            for j, other in enumerate(cables)
            if _same_cable(cab, other) and _route_matches(image, other.route, cab.closed)
        ]
        if len(cands) != 1:
            return None
        cable_map[k] = cands[0]
    g = topology.gravity
    if abs(g[0]) > 1e-12 or abs(g[1]) > 1e-12:
        return None

    def orbits(mapping: dict[int, int]) -> list[list[int]]:
        seen: set[int] = set()
        out = []
        for k in mapping:
            if k in seen:
                continue
            orbit = [k]
            while mapping[orbit[-1]] != k:
                orbit.append(mapping[orbit[-1]])
                if len(orbit) > order:
                    return []
            seen.update(orbit)
            out.append(orbit)
        return out

    # every bar-owned node must move (its orbit has `order` members)
    body_of = topology.body_of_node()
    for n in names:
        if n in body_of:
            continue
        m, steps = node_map[n], 1
        while m != n:
            m, steps = node_map[m], steps + 1
        if steps != order:
            return None
    bo, co = orbits(bar_map), orbits(cable_map)
    if (bars and not bo) or (cables and not co):
        return None
    return Symmetry(order, node_map, bo, co)


def detect_symmetry(topology: Topology) -> Symmetry | None:
    """The largest P-fold rotation about the z axis mapping the design onto itself, or None.

    Checked: fixed nodes (world positions), plate nodes (plate frame), bars (ends, joints,
    length, mass, diameter), cables (routes, law and values), node masses, gravity along z.
    """
    fixed = [n for b in topology.bodies if b.kind == "fixed" for n in b.nodes]
    for order in range(len(fixed), 1, -1):
        sym = _try_symmetry(topology, order)
        if sym is not None:
            return sym
    return None


def _orbits(model: NodeModel, sym: Symmetry) -> list[list[str]]:
    """The free nodes in orbits of the symmetry, each from its first node on."""
    out: list[list[str]] = []
    done: set[str] = set()
    for name in model.free_nodes:
        if name in done:
            continue
        orbit = [name]
        while sym.node_map[orbit[-1]] != name:
            orbit.append(sym.node_map[orbit[-1]])
        done.update(orbit)
        out.append(orbit)
    return out


def symmetrize(model: NodeModel, sym: Symmetry, x: np.ndarray) -> np.ndarray:
    """The symmetric posture nearest x: orbit averages, plates upright on the axis."""
    pos = model.positions(x)
    out = x.copy()
    for orbit in _orbits(model, sym):
        rep = np.mean(
            [rot_z(-k * sym.angle) @ pos[model.index[n]] for k, n in enumerate(orbit)], axis=0
        )
        for k, n in enumerate(orbit):
            c = model.col[model.index[n]]
            out[c : c + 3] = rot_z(k * sym.angle) @ rep
    for j in range(len(model.plates)):
        t, r = model.plate_pose(x, j)
        c = model.plate_col[j]
        out[c : c + 6] = (0.0, 0.0, t[2], 0.0, 0.0, 0.0)
        model.r_ref[j] = rot_z(math.atan2(r[1, 0] - r[0, 1], r[0, 0] + r[1, 1]))
    return out


def symmetric_basis(model: NodeModel, sym: Symmetry) -> tuple[np.ndarray, list[int], np.ndarray]:
    """(E, reps, K): x = x0 + E y spans the fixed-point subspace; `reps` are the constraint
    rows solved (one per orbit); lam = K mu spreads one multiplier per orbit."""
    cols = []
    for orbit in _orbits(model, sym):
        for axis in range(3):
            e = np.zeros(model.n)
            for k, n in enumerate(orbit):
                c = model.col[model.index[n]]
                e[c : c + 3] = rot_z(k * sym.angle)[:, axis]
            cols.append(e)
    for j in range(len(model.plates)):
        c = model.plate_col[j]
        for off in (2, 5):  # height, twist
            e = np.zeros(model.n)
            e[c + off] = 1.0
            cols.append(e)
    basis = np.array(cols).T
    n_bars = len(model.bar_len)
    held_row = {c: n_bars + r for r, c in enumerate(model.held)}
    reps, spread = [], []
    for orbit in sym.bar_orbits:
        reps.append(orbit[0])
        spread.append(orbit)
    for orbit in sym.cable_orbits:
        if orbit[0] in held_row:
            reps.append(held_row[orbit[0]])
            spread.append([held_row[c] for c in orbit])
    k_mat = np.zeros((model.m, len(reps)))
    for col, rows in enumerate(spread):
        k_mat[rows, col] = 1.0
    return basis, reps, k_mat


def symmetry_residual(model: NodeModel, sym: Symmetry, x: np.ndarray) -> float:
    """Largest distance (m) between a node's position rotated by 2 pi / P and its image."""
    pos = model.positions(x)
    rz = rot_z(sym.angle)
    worst = 0.0
    for n, m in sym.node_map.items():
        worst = max(worst, float(np.linalg.norm(rz @ pos[model.index[n]] - pos[model.index[m]])))
    return worst


# --------------------------------------------------------------------------- solvers
@dataclass
class Subspace:
    """x = x0 + E y; constraint rows `rows` are solved; lam = K mu."""

    basis: np.ndarray
    rows: list[int]
    spread: np.ndarray

    @classmethod
    def full(cls, model: NodeModel) -> Subspace:
        return cls(np.eye(model.n), list(range(model.m)), np.eye(model.m))


@dataclass
class Solve:
    x: np.ndarray
    lam: np.ndarray
    converged: bool
    iterations: int
    residual: float  # largest generalised force (N, N m) and constraint error (m, as mm)
    reason: str


FORCE_TOL = 1e-9  # N, N m: generalised-force residual accepted as an equilibrium
LENGTH_TOL = 1e-12  # m


def _kkt_residual(model: NodeModel, x: np.ndarray, lam: np.ndarray, sub: Subspace) -> np.ndarray:
    r = sub.basis.T @ model.gradient(x, lam)
    g = model.constraints(x)[sub.rows]
    return np.concatenate([r, LENGTH_ROW_SCALE * g])  # rows as forces, lengths in mm


def project(
    model: NodeModel, x: np.ndarray, sub: Subspace, iterations: int = 30
) -> tuple[np.ndarray, bool]:
    """Gauss-Newton onto the constraints within the subspace (minimum-norm steps)."""
    for _ in range(iterations):
        g = model.constraints(x)[sub.rows]
        if np.abs(g).max(initial=0.0) < LENGTH_TOL:
            return x, True
        a = model.constraint_jacobian(x)[sub.rows] @ sub.basis
        dy, *_ = np.linalg.lstsq(a, -g, rcond=None)
        x = x + sub.basis @ dy
    g = model.constraints(x)[sub.rows]
    return x, bool(np.abs(g).max(initial=0.0) < 1e-9)


def _multipliers(model: NodeModel, x: np.ndarray, sub: Subspace) -> np.ndarray:
    a = sub.basis.T @ model.constraint_jacobian(x).T @ sub.spread
    mu, *_ = np.linalg.lstsq(a, -sub.basis.T @ model.gradient(x), rcond=None)
    return sub.spread @ mu


def newton_kkt(
    model: NodeModel,
    x: np.ndarray,
    sub: Subspace,
    max_iter: int = 60,
    max_step: float = 0.1,
    equations: np.ndarray | None = None,
) -> Solve:
    """Newton on the equilibrium equations in the subspace (any equilibrium, saddles too),
    least-squares steps, a step cap and backtracking on the residual.

    `equations` (a basis, default the subspace's): the generalised forces that must vanish,
    when more than the unknowns move (a design solve: a coordinate held, a length freed)."""
    x = model.rebase(x)
    x, _ = project(model, x, sub)
    lam = _multipliers(model, x, sub)
    mu = np.linalg.lstsq(sub.spread, lam, rcond=None)[0]
    lam = sub.spread @ mu
    eq = sub.basis if equations is None else equations
    esub = Subspace(eq, sub.rows, sub.spread)
    norm = residual_norm(_kkt_residual(model, x, lam, esub))
    for it in range(1, max_iter + 1):
        if converged(norm, FORCE_TOL):
            return Solve(x, lam, True, it - 1, norm, "converged")
        jac_g = model.constraint_jacobian(x)
        a = jac_g[sub.rows] @ sub.basis
        h = eq.T @ model.hessian_along(x, lam, sub.basis)
        b = eq.T @ jac_g.T @ sub.spread
        ny, nm = h.shape[1], b.shape[1]
        kkt = np.block([[h, b], [LENGTH_ROW_SCALE * a, np.zeros((len(sub.rows), nm))]])
        f = _kkt_residual(model, x, lam, esub)
        step, *_ = np.linalg.lstsq(kkt, -f, rcond=None)
        dy, dmu = step[:ny], step[ny:]
        scale = step_fraction(sub.basis @ dy, max_step)
        accepted = False
        saved = [q.copy() for q in model.r_ref]  # rebase moves them: restore on rejection
        for _ in range(30):
            model.r_ref = [q.copy() for q in saved]
            xn = model.rebase(x + scale * (sub.basis @ dy))
            mun = mu + scale * dmu
            lamn = sub.spread @ mun
            nn = residual_norm(_kkt_residual(model, xn, lamn, esub))
            if sufficient_decrease(nn, norm, scale):
                accepted = True
                break
            scale *= 0.5
        if not accepted:
            model.r_ref = saved
            return Solve(x, lam, False, it, norm, "line search failed (no equilibrium nearby)")
        x, mu, lam, norm = xn, mun, lamn, nn
    ok = converged(norm, FORCE_TOL)
    return Solve(x, lam, ok, max_iter, norm, "converged" if ok else "iteration limit")


def reduced_hessian(model: NodeModel, x: np.ndarray, lam: np.ndarray, sub: Subspace) -> Modes:
    """Modes of Z^T H Z in the subspace (in y; Z the null space of all the constraints, not
    only the representatives; H applied along Z's columns only)."""
    z = tangent_basis(model.constraint_jacobian(x) @ sub.basis, sub.basis.shape[1])
    return projected_modes(z, sub.basis.T @ model.hessian_along(x, lam, sub.basis @ z))


def descend(
    model: NodeModel,
    x: np.ndarray,
    sub: Subspace,
    max_iter: int = 200,
    max_step: float = 0.05,
    kick: np.ndarray | None = None,
) -> Solve:
    """Energy descent on the constraint manifold (inertia-corrected manifold Newton).

    Each step minimises the quadratic model of V on the tangent space with the reduced
    Hessian shifted to be positive definite, is projected back onto the constraints, and is
    accepted only if V decreased. Ends at a point where the reduced gradient vanishes and the
    reduced Hessian is positive definite: a stable equilibrium. `kick` (a direction in x)
    starts the descent off a saddle.
    """
    x = model.rebase(x)
    x, ok = project(model, x, sub)
    if not ok:
        return Solve(x, np.zeros(model.m), False, 0, math.inf, "cannot meet the constraints")
    if kick is not None:
        saved = [q.copy() for q in model.r_ref]
        xk, ok = project(model, model.rebase(x + kick), sub)
        if ok:
            x = xk
        else:
            model.r_ref = saved
    v = model.potential(x)
    lam = _multipliers(model, x, sub)
    for it in range(1, max_iter + 1):
        lam = _multipliers(model, x, sub)
        grad = sub.basis.T @ model.gradient(x, lam)
        modes = reduced_hessian(model, x, lam, sub)
        eig, vec, z = modes.eigenvalues, modes.vectors, modes.basis
        gz = z.T @ grad if z.shape[1] else np.zeros(0)
        gnorm = float(np.abs(grad).max(initial=0.0))
        if gnorm < FORCE_TOL and (eig.size == 0 or eig[0] > 0):
            return Solve(x, lam, True, it - 1, gnorm, "converged")
        if eig.size == 0:
            return Solve(x, lam, gnorm < FORCE_TOL, it - 1, gnorm, "no free motion")
        scale_h = max(1.0, float(np.abs(eig).max()))
        shift = np.maximum(eig, 1e-6 * scale_h)
        # Newton step in the eigenbasis with the shifted spectrum; along a negative or
        # zero mode with no gradient, step along the mode itself (leave the saddle)
        proj = (z.T @ vec).T @ gz  # components of the reduced gradient along the modes
        d_modes = -proj / shift
        neg = eig < -1e-9 * scale_h
        if np.any(neg) and np.abs(d_modes).max(initial=0.0) < 1e-6:
            d_modes[np.argmin(eig)] = 1e-2
        dy = vec @ d_modes
        alpha = step_fraction(sub.basis @ dy, max_step)
        slope = float(grad @ dy)
        accepted = False
        saved = [q.copy() for q in model.r_ref]
        for _ in range(40):
            model.r_ref = [q.copy() for q in saved]
            xn, ok = project(model, model.rebase(x + alpha * (sub.basis @ dy)), sub)
            if ok:
                vn = model.potential(xn)
                if vn < v + ARMIJO * alpha * min(slope, 0.0) or (vn <= v and gnorm < 1e-6):
                    accepted = True
                    break
            alpha *= 0.5
        if not accepted:
            model.r_ref = saved
            # at a minimum within round-off: polish with Newton on the equations
            fin = newton_kkt(model, x, sub, max_iter=20)
            if fin.converged:
                return Solve(fin.x, fin.lam, True, it + fin.iterations, fin.residual, "converged")
            return Solve(x, lam, False, it, gnorm, "descent stalled")
        x, v = model.rebase(xn), vn
    lam = _multipliers(model, x, sub)
    gnorm = float(np.abs(sub.basis.T @ model.gradient(x, lam)).max())
    return Solve(x, lam, gnorm < FORCE_TOL, max_iter, gnorm, "iteration limit")


# --------------------------------------------------------------------------- actuation
def resolve_actuation(topology: Topology, actuation: str = "file") -> str:
    """The actuation a `--actuation` choice puts `topology` under, resolved: "tension" when
    it switches no law (the file's laws), else "rig" or "file" (the file's own cable -> law
    table); `actuation_laws(topology, result)` gives its laws."""
    if actuation not in ACTUATION_CHOICES:
        raise FormFindError(
            f"actuation must be one of {', '.join(ACTUATION_CHOICES)}, got {actuation!r}"
        )
    try:
        laws = actuation_laws(topology, actuation)
    except PrismgenError as exc:
        raise FormFindError(str(exc)) from None
    if not laws:
        return "tension"
    if actuation == "file" and isinstance(topology.actuation, str):
        return topology.actuation
    return actuation


def rig_cables(  # noqa: ANN201
    topology: Topology,
    lengths: Mapping[str, float],
    tensions: Mapping[str, float],
    actuation: str = "rig",
):
    """The cables switched by an actuation (model.overrides.actuation_laws) at a posture
    (lengths, tensions by cable name): held lengths and spring rest lengths from it."""
    laws = actuation_laws(topology, actuation)
    out = {}
    for cab in topology.cables:
        law = laws.get(f"{cab.name}.law")
        if law == "length":
            out[cab.name] = dataclasses.replace(
                cab, law="length", length_m=float(lengths[cab.name])
            )
        elif law == "spring":
            rest = float(lengths[cab.name]) - float(tensions[cab.name]) / cab.stiffness_n_per_m
            out[cab.name] = dataclasses.replace(cab, law="spring", rest_length_m=rest)
    return out


def stability_at(
    model: NodeModel, x: np.ndarray, lam: np.ndarray, actuation: str
) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (ascending) and modes (in x) of the reduced Hessian at an equilibrium
    of `model`, under an actuation (resolve_actuation: "tension" for the file's laws)."""
    if actuation != "tension":
        pos = model.positions(x)
        lengths = dict(zip([c.name for c in model.cables], model.cable_lengths(pos), strict=True))
        tens = dict(zip([c.name for c in model.cables], model.tensions(pos, lam), strict=True))
        rig = rig_cables(model.topology, lengths, tens, actuation)
        other = NodeModel(model.topology, {**{c.name: c for c in model.cables}, **rig})
        other.r_ref = [r.copy() for r in model.r_ref]
        lam2 = _multipliers(other, x, Subspace.full(other))
        modes = reduced_hessian(other, x, lam2, Subspace.full(other))
    else:
        modes = reduced_hessian(model, x, lam, Subspace.full(model))
    return modes.eigenvalues, modes.vectors


# --------------------------------------------------------------------------- postures in files
def _round(v: float) -> float:
    return round(float(v), 12) + 0.0


def with_posture(topology: Topology, posture: Posture) -> Topology:
    """The topology with `posture` as its initial guess (plates as x, y, z and x-y-z Euler
    angles phi_x, phi_y, phi_z; bar free ends as nodes)."""
    coords: dict[str, float] = {}
    for body in topology.free_plates():
        t, r = posture.plates[body.name]
        ang = euler_xyz(r)
        for c, v in zip("xyz", t, strict=True):
            if c == "z" or abs(v) > 1e-12:
                coords[f"{body.name}.{c}"] = _round(v)
        for c, v in zip("xyz", ang, strict=True):
            if c == "z" or abs(v) > 1e-12:
                coords[f"{body.name}.phi_{c}"] = _round(v)
    owned = {}
    for bar in topology.bars:
        for end, joint in zip(bar.ends, bar.joints, strict=True):
            if joint == "free":
                owned[end] = True
    nodes = {
        n: tuple(_round(v) for v in posture.nodes[n]) for n in topology.node_names() if n in owned
    }
    return dataclasses.replace(topology, initial_guess=coords, initial_nodes=nodes)


# --------------------------------------------------------------------------- form-finding
@dataclass
class FormFindResult:
    """What `formfind` found: the topology with the posture as its guess, and the checks."""

    topology: Topology
    converged: bool
    reason: str
    methods: list[str]
    actuation: str
    stable: bool
    eigenvalues: list[float]  # lowest reduced-Hessian eigenvalues (own model, actuation)
    clearance: dict
    feasible: bool  # no two bars closer than their diameter
    symmetry_order: int  # 1: none found
    symmetry_residual_m: float | None
    symmetry_note: str
    changed_inputs: dict[str, tuple[float, float]] = field(default_factory=dict)
    seconds: float = 0.0
    negative_tensions: list[str] = field(default_factory=list)

    def to_json(self) -> dict:
        return {
            "converged": self.converged,
            "reason": self.reason,
            "methods": self.methods,
            "actuation": self.actuation,
            "stable": self.stable,
            "eigenvalues": self.eigenvalues,
            "feasible": self.feasible,
            "collisions": self.clearance.get("collisions", []),
            "min_bar_bar_m": self.clearance.get("min_bar_bar_m"),
            "min_bar_wire_m": self.clearance.get("min_bar_wire_m"),
            "symmetry_order": self.symmetry_order,
            "symmetry_residual_m": self.symmetry_residual_m,
            "symmetry_note": self.symmetry_note,
            "changed_inputs": {k: list(v) for k, v in self.changed_inputs.items()},
            "negative_tensions": self.negative_tensions,
            "seconds": self.seconds,
        }


@dataclass
class _Candidate:
    x: np.ndarray
    lam: np.ndarray
    r_ref: list[np.ndarray]
    method: str


def _pushing_cables(model: NodeModel, x: np.ndarray, lam: np.ndarray) -> list[str]:
    t = model.tensions(model.positions(x), lam)
    return [c.name for c, v in zip(model.cables, t, strict=True) if v < -1e-9]


def _collisions(topology: Topology, model: NodeModel, x: np.ndarray, wires: bool = True) -> dict:
    """Clearance report at x; without `wires`, bars against bars only (faster, for search)."""
    if not wires:
        topology = dataclasses.replace(topology, cables=())
    return clearance(topology, model.all_positions(x))


def bar_collisions_of(report: dict) -> list[list[str]]:
    """The bar-against-bar pairs of a clearance report (its wire pairs left out)."""
    return [p for p in report["collisions"] if not any(":" in s for s in p)]


def twist_scan(
    model: NodeModel,
    x: np.ndarray,
    sub: Subspace,
    twist_cols: list[int],
    lo: float = -math.pi / 2,
    hi: float = math.pi / 2,
    steps: int = 19,
) -> list[_Candidate]:
    """Continuation in the plates' twist (symmetric subspace): hold every plate's twist at
    k phi relative to the base (k = 1, 2, ... up the stack), solve the rest, and where the
    twisting moment changes sign, solve freely from there. Returns the equilibria found."""
    keep = [c for c in range(sub.basis.shape[1]) if c not in twist_cols]
    held = Subspace(sub.basis[:, keep], sub.rows, sub.spread)
    out: list[_Candidate] = []
    prev = None
    for phi in np.linspace(lo, hi, steps):
        for j in range(len(model.plates)):
            c = model.plate_col[j]
            x[c + 3 : c + 6] = 0.0
            model.r_ref[j] = rot_z(phi * (j + 1))
        r = newton_kkt(model, x, held, max_iter=60)
        if not r.converged:
            prev = None
            continue
        x = r.x
        moment = float(np.sum((sub.basis.T @ model.gradient(r.x, r.lam))[twist_cols]))
        if prev is not None and prev[0] < 0 <= moment:
            start, refs = (x, None) if abs(moment) < abs(prev[0]) else (prev[1], prev[2])
            saved = [q.copy() for q in model.r_ref]
            if refs is not None:
                model.r_ref = [q.copy() for q in refs]
            free = newton_kkt(model, start.copy(), sub, max_iter=60, max_step=0.05)
            if free.converged:
                out.append(_Candidate(free.x, free.lam, [q.copy() for q in model.r_ref], "twist"))
            model.r_ref = saved
        prev = (moment, x.copy(), [q.copy() for q in model.r_ref])
    return out


def _lowest(eig: np.ndarray, k: int = 6) -> list[float]:
    return [float(v) for v in eig[:k]]


def _score(topology: Topology, model: NodeModel, cand: _Candidate, act: str, x0: np.ndarray):  # noqa: ANN202
    model.r_ref = [q.copy() for q in cand.r_ref]
    neg = _pushing_cables(model, cand.x, cand.lam)
    report = _collisions(topology, model, cand.x, wires=False)
    eig, _ = stability_at(model, cand.x, cand.lam, act)
    moved = float(np.abs(cand.x - x0).max())
    key = (bool(neg), len(bar_collisions_of(report)), not classify(eig)[0], moved)
    return key, neg, report, eig


def _newton_and_descent(
    model: NodeModel, x0: np.ndarray, sub: Subspace, refs: list[np.ndarray], act: str
) -> list[_Candidate]:
    """Candidates from x0 in the subspace: Newton on the equations (any equilibrium) and,
    under the file's own laws, energy descent (a stable one); each from the plates'
    reference rotations `refs`."""
    out = []
    model.r_ref = [q.copy() for q in refs]
    r = newton_kkt(model, x0.copy(), sub, max_iter=80, max_step=0.05)
    if r.converged:
        out.append(_Candidate(r.x, r.lam, [q.copy() for q in model.r_ref], "newton"))
    if act == "tension":
        model.r_ref = [q.copy() for q in refs]
        d = descend(model, x0.copy(), sub, max_iter=300)
        if d.converged:
            out.append(_Candidate(d.x, d.lam, [q.copy() for q in model.r_ref], "descent"))
    return out


def formfind(
    topology: Topology,
    actuation: str = "file",
    symmetric: bool = True,
    kick_m: float = 0.01,
    leave_unstable: bool = True,
    scan: bool = True,
) -> FormFindResult:
    """A stable, collision-free equilibrium near the topology's guess (see the module doc).

    The posture is written into the returned topology's initial_guess. Under the rig
    actuation a posture reached by leaving an unstable symmetric equilibrium has other
    cable tensions than the file's; those tension values are then changed in the topology
    (listed in `changed_inputs`) so that the posture is the file's own equilibrium.
    """
    start = time.perf_counter()
    act = resolve_actuation(topology, actuation)
    model = NodeModel(topology)
    x_guess = model.x_of(guess_posture(topology))
    refs_guess = [q.copy() for q in model.r_ref]
    methods: list[str] = []
    candidates: list[_Candidate] = []
    sym = detect_symmetry(topology) if symmetric else None
    full = Subspace.full(model)
    if sym is not None:
        xs = symmetrize(model, sym, x_guess)
        refs = [q.copy() for q in model.r_ref]
        e_mat, reps, k_mat = symmetric_basis(model, sym)
        sub = Subspace(e_mat, reps, k_mat)
        candidates += _newton_and_descent(model, xs, sub, refs, act)
        if (
            scan
            and model.plates
            and not any(
                _score(topology, model, c, act, x_guess)[0][:3] == (False, 0, False)
                for c in candidates
            )
        ):
            model.r_ref = [q.copy() for q in refs]
            twist_cols = [
                e_mat.shape[1] - 2 * len(model.plates) + 2 * j + 1 for j in range(len(model.plates))
            ]
            candidates += twist_scan(model, xs.copy(), sub, twist_cols)
    else:
        candidates += _newton_and_descent(model, x_guess, full, refs_guess, act)
    if not candidates:
        model.r_ref = refs_guess
        return _result(topology, model, x_guess, None, act, sym, ["none"], False,
                       "no equilibrium found (symmetric Newton, descent and twist continuation "
                       "all failed from this guess)", start, {})  # fmt: skip
    scored = sorted(
        ((_score(topology, model, c, act, x_guess), c) for c in candidates), key=lambda s: s[0][0]
    )
    (key, _, _, eig), best = scored[0]
    model.r_ref = [q.copy() for q in best.r_ref]
    x, lam = best.x, best.lam
    methods.append(("symmetric " if sym else "") + best.method)
    changed: dict[str, tuple[float, float]] = {}
    topo = topology
    if leave_unstable and not classify(eig)[0]:
        # leave the unstable equilibrium along its unstable mode, descending the energy of
        # the robot as it is operated
        _, modes = stability_at(model, x, lam, act)
        mode = modes[:, 0]
        kick = kick_m * mode / max(float(np.abs(mode).max()), 1e-15)
        if act != "tension":
            pos = model.positions(x)
            names = [c.name for c in model.cables]
            lengths = dict(zip(names, model.cable_lengths(pos), strict=True))
            tens = dict(zip(names, model.tensions(pos, lam), strict=True))
            rig = rig_cables(topology, lengths, tens, act)
            op = NodeModel(topology, {**{c.name: c for c in model.cables}, **rig})
        else:
            op = model
        op.r_ref = [q.copy() for q in model.r_ref]
        d = descend(op, x.copy(), Subspace.full(op), max_iter=300, kick=kick)
        if d.converged:
            methods.append(f"energy descent ({act} actuation) off the unstable mode")
            x = d.x
            if op is not model:
                pos = op.positions(x)
                t_new = op.tensions(pos, d.lam)
                cables = []
                for c, cab in enumerate(topology.cables):
                    if cab.law == "tension" and abs(t_new[c] - cab.tension_n) > 1e-12:
                        changed[f"{cab.name}.tension"] = (cab.tension_n, float(t_new[c]))
                        cables.append(cab.with_value("tension", float(t_new[c])))
                    else:
                        cables.append(cab)
                topo = dataclasses.replace(topology, cables=tuple(cables))
                model = NodeModel(topo)
                model.r_ref = [q.copy() for q in op.r_ref]
            lam = _multipliers(model, x, full)
    # polish in the full space under the file's (possibly updated) laws
    fin = newton_kkt(model, x.copy(), full, max_iter=30, max_step=0.05)
    if fin.converged:
        x, lam = fin.x, fin.lam
    return _result(topo, model, x, lam, act, sym, methods, fin.converged,
                   "converged" if fin.converged else f"not converged: {fin.reason}",
                   start, changed)  # fmt: skip


def _result(
    topology: Topology,
    model: NodeModel,
    x: np.ndarray,
    lam: np.ndarray | None,
    act: str,
    sym: Symmetry | None,
    methods: list[str],
    converged: bool,
    reason: str,
    start: float,
    changed: dict,
) -> FormFindResult:
    out_topology = with_posture(topology, model.posture(x))
    report = _collisions(topology, model, x)
    if lam is None:
        eig, neg = np.zeros(0), []
        stable = False
    else:
        eig, modes = stability_at(model, x, lam, act)
        stable = classify(eig)[0]
        neg = _pushing_cables(model, x, lam)
    residual, note = None, ""
    if sym is not None:
        residual = symmetry_residual(model, sym, x)
        if residual > SYMMETRY_TOL_M:
            note = (
                f"the {sym.order}-fold symmetric equilibrium is unstable in a symmetry-breaking "
                f"mode; the stable posture found breaks the symmetry by {residual:.3g} m"
            )
        else:
            note = f"{sym.order}-fold symmetric to {residual:.1e} m"
            if lam is not None and not stable:
                note += " (unstable)"
    return FormFindResult(
        topology=out_topology,
        converged=converged,
        reason=reason,
        methods=methods,
        actuation=act,
        stable=stable,
        eigenvalues=_lowest(eig),
        clearance=report,
        feasible=not bar_collisions_of(report),
        symmetry_order=sym.order if sym else 1,
        symmetry_residual_m=residual,
        symmetry_note=note,
        changed_inputs=changed,
        seconds=time.perf_counter() - start,
        negative_tensions=neg,
    )


# --------------------------------------------------------------------------- overrides
def apply_overrides(topology: Topology, overrides: Mapping[str, object]) -> Topology:
    """`--set` values applied to the topology itself (form-finding changes the design, so
    the result file keeps them): the keys of model.overrides.classify_overrides, bar
    lengths included; a switched law needs its values in the file or in the same --set."""
    out = with_overrides(topology, classify_overrides(topology, overrides, FormFindError))
    for cab in out.cables:
        missing = [q for q in LAW_FIELDS[cab.law] if cab.value(q) is None]
        if missing:
            raise FormFindError(
                f"--set: cable {cab.name} with law {cab.law} needs " + ", ".join(missing)
            )
    return out


# --------------------------------------------------------------------------- runtime check
@dataclass
class RuntimeCheck:
    """The posture confirmed with the public runtime (Robot.solve from the file's guess)."""

    converged: bool
    reason: str
    residual_norm: float
    moved_m: float  # largest node distance between the guess and the solved posture
    stable: bool | None
    min_eigenvalue: float | None
    eigenvalues: list[float]
    stability_laws: str
    bar_collisions: list[list[str]]
    min_bar_bar_m: float | None
    min_bar_wire_m: float | None
    slack: list[str]
    certificate: object | None
    feasible: object | None
    seconds: float

    @property
    def ok(self) -> bool:
        cert_ok = True
        if self.certificate is not None:
            cert_ok = bool(getattr(self.certificate, "passed", True))
        return bool(
            self.converged
            and self.stable
            and not self.bar_collisions
            and not self.slack
            and cert_ok
            and self.feasible is not False
        )

    def problems(self) -> list[str]:
        """One line per failed condition, for people."""
        out = []
        if not self.converged:
            out.append(f"no equilibrium found: {self.reason}")
            return out
        if self.certificate is not None and not getattr(self.certificate, "passed", True):
            out.append(f"the balance certificate failed: {self.reason}")
        if self.bar_collisions:
            shown = ", ".join(f"{a}/{b}" for a, b in self.bar_collisions[:6])
            more = len(self.bar_collisions) - 6
            out.append(
                f"bars collide at the bar diameter: {shown}"
                + (f" and {more} more" if more > 0 else "")
            )
        if self.stable is False:
            out.append(
                f"unstable under the {self.stability_laws}: smallest eigenvalue "
                f"{self.min_eigenvalue:.4g}"
            )
        if self.slack:
            out.append(f"slack cables at the equilibrium: {', '.join(self.slack)}")
        return out

    def to_json(self) -> dict:
        cert = self.certificate
        if cert is not None and hasattr(cert, "to_json"):
            cert = cert.to_json()
        elif cert is not None and dataclasses.is_dataclass(cert):
            cert = dataclasses.asdict(cert)
        return {
            "converged": self.converged,
            "reason": self.reason,
            "residual_norm": self.residual_norm,
            "moved_m": self.moved_m,
            "stable": self.stable,
            "min_eigenvalue": self.min_eigenvalue,
            "eigenvalues": self.eigenvalues,
            "stability_laws": self.stability_laws,
            "bar_collisions": self.bar_collisions,
            "min_bar_bar_m": self.min_bar_bar_m,
            "min_bar_wire_m": self.min_bar_wire_m,
            "slack": self.slack,
            "certificate": cert if isinstance(cert, (dict, type(None))) else str(cert),
            "feasible": self.feasible
            if isinstance(self.feasible, (bool, type(None)))
            else str(self.feasible),
            "ok": self.ok,
            "seconds": self.seconds,
        }


def check_posture(topology: Topology, actuation: str = "file") -> RuntimeCheck:
    """Solve the topology from its own guess with the runtime and check what it says:
    converged (and its certificate when the runtime gives one), the guess is the
    equilibrium, stability (under the rig actuation for tension-controlled designs),
    bar collisions at the bar diameter, slack cables."""

    start = time.perf_counter()
    act = resolve_actuation(topology, actuation)
    system = System(topology, fast.select(load_generated(topology, "general")))
    res = equilibrium.solve(system)
    guess = NodeModel(topology)
    gx = guess.x_of(guess_posture(topology))
    gpos = guess.all_positions(gx)
    moved = math.inf
    stable, min_eig, eigs = None, None, []
    laws = {
        "tension": "file's laws",
        "rig": "rig actuation (inputs held, passives springs)",
    }.get(act, "file's actuation")
    report = {"collisions": [], "min_bar_bar_m": None, "min_bar_wire_m": None}
    if res.converged:
        moved = max(float(np.linalg.norm(np.asarray(res.nodes[n]) - gpos[n])) for n in gpos)
        st = res.stability
        if act != "tension":
            rig = equilibrium.solve(system, overrides=actuation_laws(topology, act), guess=res)
            st = rig.stability if rig.converged else None
            if not rig.converged:
                laws += f" (its solve did not converge: {rig.reason})"
        if st is not None:
            stable, min_eig, eigs = (
                bool(st.stable),
                float(st.min_eigenvalue),
                list(st.eigenvalues[:6]),
            )
        report = clearance(topology, res.nodes)
    return RuntimeCheck(
        converged=bool(res.converged),
        reason=res.reason,
        residual_norm=float(res.residual_norm),
        moved_m=moved,
        stable=stable,
        min_eigenvalue=min_eig,
        eigenvalues=eigs,
        stability_laws=laws,
        bar_collisions=bar_collisions_of(report),
        min_bar_bar_m=report.get("min_bar_bar_m"),
        min_bar_wire_m=report.get("min_bar_wire_m"),
        slack=list(res.slack),
        certificate=getattr(res, "certificate", None),
        feasible=getattr(res, "feasible", None),
        seconds=time.perf_counter() - start,
    )


# --------------------------------------------------------------------------- continuation
def _blend(a: float | None, b: float | None, s: float) -> float | None:
    if a is None or b is None:
        return b
    return (1.0 - s) * a + s * b


def continue_to(
    start: FormFindResult, target: Topology, steps: int = 8, max_halvings: int = 6
) -> tuple[np.ndarray, np.ndarray, NodeModel] | None:
    """Newton continuation from a solved design (`start`) to `target`, the same structure
    with other cable values, laws, masses or gravity: the values move linearly from the
    start's to the target's; a law switched is switched at the first step with the value
    the start's posture gives (held length = its length, spring rest length = length -
    tension / stiffness, tension = its tension). Returns (x, lam, model) or None."""
    base = start.topology
    model0 = NodeModel(base)
    x = model0.x_of(guess_posture(base))
    refs = [q.copy() for q in model0.r_ref]
    lam0 = model0.multipliers(x)
    pos = model0.positions(x)
    lengths = model0.cable_lengths(pos)
    tens = model0.tensions(pos, lam0)
    first = []
    for c, (a, b) in enumerate(zip(base.cables, target.cables, strict=True)):
        if a.law != b.law:
            a = dataclasses.replace(a, law=b.law)
            if b.law == "length":
                a = a.with_value("length", float(lengths[c]))
            elif b.law == "spring":
                k = b.stiffness_n_per_m or a.stiffness_n_per_m
                a = dataclasses.replace(a, stiffness_n_per_m=k)
                a = a.with_value("rest_length", float(lengths[c] - tens[c] / k))
            else:
                a = a.with_value("tension", float(max(tens[c], 0.0)))
        first.append(a)

    def at(s: float) -> Topology:
        cables = tuple(
            dataclasses.replace(
                b,
                tension_n=_blend(a.tension_n, b.tension_n, s),
                stiffness_n_per_m=_blend(a.stiffness_n_per_m, b.stiffness_n_per_m, s),
                rest_length_m=_blend(a.rest_length_m, b.rest_length_m, s),
                length_m=_blend(a.length_m, b.length_m, s),
            )
            for a, b in zip(first, target.cables, strict=True)
        )
        gravity = tuple(
            (1 - s) * u + s * v for u, v in zip(base.gravity, target.gravity, strict=True)
        )
        return dataclasses.replace(target, cables=cables, gravity=gravity)

    s, ds = 0.0, 1.0 / steps
    model = model0
    lam = lam0
    halvings = 0
    while s < 1.0 - 1e-12:
        s_next = min(1.0, s + ds)
        trial = NodeModel(at(s_next))
        trial.r_ref = [q.copy() for q in refs]
        r = newton_kkt(trial, x.copy(), Subspace.full(trial), max_iter=30, max_step=0.05)
        if r.converged:
            x, lam, model, s = r.x, r.lam, trial, s_next
            refs = [q.copy() for q in trial.r_ref]
            ds = min(2 * ds, 1.0 / steps)
        else:
            halvings += 1
            if halvings > max_halvings * steps:
                return None
            ds /= 2
            if ds < 1e-4:
                return None
    return x, lam, model


def formfind_from(
    base: Topology, target: Topology, actuation: str = "file", symmetric: bool = True
) -> FormFindResult:
    """Form-find `target` by continuation from `base`'s form-found posture (the same design
    before `--set`): for changes that break the symmetry or move the posture far."""
    start = time.perf_counter()
    res0 = formfind(base, actuation=actuation, symmetric=symmetric)
    act = resolve_actuation(target, actuation)
    if not res0.converged:
        return res0
    out = continue_to(res0, target)
    model = NodeModel(target)
    if out is None:
        x = model.x_of(guess_posture(res0.topology))
        return _result(target, model, x, None, act, None, [*res0.methods, "continuation"],
                       False, "continuation from the unchanged design did not reach the "
                       "changed one (no equilibrium on the way)", start, {})  # fmt: skip
    x, lam, model = out
    sym = detect_symmetry(target) if symmetric else None
    return _result(target, model, x, lam, act, sym, [*res0.methods, "continuation"], True,
                   "converged", start, {})  # fmt: skip
