"""Symbolic model of a topology: minimal coordinates, node kinematics, cable lengths.

The general formulation (docs/formulation.md):

- coordinates q: per free plate its position u and rho = 4 sigma, sigma its modified
  Rodrigues parameters (rho is in rad near zero, like a rotation vector), nodes at
  u + R(rho / 4) r; per rooted bar (universal joint on a body) two joint angles,
  tip = root + R_parent Rx(theta_x) Ry(theta_y) (0, 0, +-l); per pointed bar (ball
  joint, or a joint on another bar's tip) its tip point, per free bar both end points,
  with the bar's length a constraint (its multiplier is the bar's axial force). No chart
  singularity where an orientation is free.
- unknowns x = (q, lambda for each loop-closing bar, t for every cable);
- inputs p = (gravity, masses, and per cable: one selector per law and one value per
  quantity, prismgen.symbolic.spec), so that one generated module serves every law.
- residual:  grad V_grav + sum_c t_c grad L_c + sum_b lambda_b grad g_b   (n_q rows)
             g_b = |n_i - n_j| - l_b                                       (closure rows)
             sum_k w_k r_k(t, L; T, k, L0, l)                             (cable rows)
  with r_k the laws of prismgen.model.quantities.LAW_TABLE (t - T, t - k (L - L0), L - l).

sympy differentiates each kinematic point once (position, Jacobian, Hessian with
respect to the coordinates it depends on); the chain rule through segment lengths
is exact and evaluated by prismgen.symbolic.runtime.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from prismgen.errors import PrismgenError
from prismgen.model.topology import Bar, Topology
from prismgen.symbolic.spec import cable_input_names


def rot_x(a: sp.Expr) -> sp.Matrix:
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: sp.Expr) -> sp.Matrix:
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a: sp.Expr) -> sp.Matrix:
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def euler_xyz(angles) -> sp.Matrix:
    return rot_x(angles[0]) * rot_y(angles[1]) * rot_z(angles[2])


def rotation_mrp(sigma) -> sp.Matrix:
    """Rotation by modified Rodrigues parameters sigma = n tan(angle / 4) (active).

    R = I + (8 S^2 + 4 (1 - s) S) / (1 + s)^2 with S = [sigma]x, s = |sigma|^2: rational,
    with no removable singularity at zero and none short of a full turn (|sigma| -> inf).
    Near zero R = I + 4 [sigma]x, so d/d sigma at 0 are rotations about the body axes.
    """
    sx, sy, sz = sigma
    skew = sp.Matrix([[0, -sz, sy], [sz, 0, -sx], [-sy, sx, 0]])
    ss = sx**2 + sy**2 + sz**2
    return sp.eye(3) + (8 * skew * skew + 4 * (1 - ss) * skew) / (1 + ss) ** 2


@dataclass
class Point:
    """A kinematic point: a node, or a plate's centre of mass."""

    name: str
    position: sp.Matrix  # 3x1 in q symbols
    deps: list[int] = field(default_factory=list)  # coordinate indices it depends on
    # the same with each free plate's rotation matrix as placeholder symbols (see
    # SymbolicModel.rotations): linear in them, so derivatives take the chain rule
    local: sp.Matrix | None = None


@dataclass
class Rotation:
    """A free plate's rotation: placeholder symbols, the coordinates, the expressions."""

    placeholders: list[sp.Symbol]  # R[0,0], R[0,1], ... R[2,2]
    coordinates: list[int]  # indices of rot_x, rot_y, rot_z in q
    exprs: list[sp.Expr]  # the entries of rotation_mrp(rho / 4), same order


@dataclass
class SymbolicModel:
    """Everything the code generator and the tests need, in one place."""

    topology: Topology
    q: list[sp.Symbol]
    coordinate_names: list[str]
    points: list[Point]  # nodes first (topology.node_names() order), then plate COMs
    node_names: list[str]
    segments: list[tuple[int, int]]  # point index pairs, all cables' segments in order
    segment_cable: list[int]  # cable index of each segment
    closure_segments: list[tuple[int, int]]
    closure_lengths: list[float]
    cable_names: list[str]
    closure_names: list[str]
    input_names: list[str]
    unknown_names: list[str]
    point_mass_map: list[list[tuple[int, float]]]  # per point: (input index, weight)
    plate_names: list[str]
    plate_coordinate_index: dict[str, int]
    rotations: list[Rotation] = field(default_factory=list)

    @property
    def n_q(self) -> int:
        return len(self.q)

    def input_index(self, name: str) -> int:
        return self.input_names.index(name)

    # -- full symbolic expressions (used by tests as the reference) ----------
    def cable_length_exprs(self) -> list[sp.Expr]:
        lengths = [sp.Integer(0)] * len(self.cable_names)
        for (a, b), c in zip(self.segments, self.segment_cable):
            d = self.points[a].position - self.points[b].position
            lengths[c] = lengths[c] + sp.sqrt(d.dot(d))
        return lengths

    def closure_exprs(self) -> list[sp.Expr]:
        out = []
        for (a, b), length in zip(self.closure_segments, self.closure_lengths):
            d = self.points[a].position - self.points[b].position
            out.append(sp.sqrt(d.dot(d)) - length)
        return out

    def input_symbols(self) -> list[sp.Symbol]:
        return [sp.Symbol("p_" + n.replace(".", "_")) for n in self.input_names]

    def unknown_symbols(self) -> list[sp.Symbol]:
        extra = [sp.Symbol("x_" + n.replace(".", "_")) for n in self.unknown_names[self.n_q :]]
        return list(self.q) + extra

    def residual_exprs(self) -> list[sp.Expr]:
        """The full residual as one sympy expression per row (slow; for checking)."""
        p = self.input_symbols()
        x = self.unknown_symbols()
        g = sp.Matrix(p[0:3])
        potential = sp.Integer(0)
        for k, point in enumerate(self.points):
            mass = sum((p[i] * w for i, w in self.point_mass_map[k]), sp.Integer(0))
            potential -= mass * g.dot(point.position)
        lengths = self.cable_length_exprs()
        closures = self.closure_exprs()
        n_b = len(closures)
        lam = x[self.n_q : self.n_q + n_b]
        t = x[self.n_q + n_b :]
        lagrangian = potential
        lagrangian += sum((ti * li for ti, li in zip(t, lengths)), sp.Integer(0))
        lagrangian += sum((li * gi for li, gi in zip(lam, closures)), sp.Integer(0))
        rows = [sp.diff(lagrangian, qi) for qi in self.q]
        rows += closures
        for c, name in enumerate(self.cable_names):
            base = self.input_index(f"{name}.w_tension")
            wt, ws, wl, tt, k, l0, ll = p[base : base + 7]
            rows.append(
                wt * (t[c] - tt) + ws * (t[c] - k * (lengths[c] - l0)) + wl * (lengths[c] - ll)
            )
        return rows


def _bar_order(topology: Topology) -> list[Bar]:
    """Bars ordered so that a bar rooted at another bar's tip comes after it."""
    owner = {}
    for bar in topology.bars:
        for end, joint in zip(bar.ends, bar.joints):
            if joint == "free":
                owner[end] = bar.name
    done: list[Bar] = []
    names: set[str] = set()
    pending = list(topology.bars)
    while pending:
        progressed = False
        for bar in list(pending):
            root = bar.ends[0]
            parent = owner.get(root) if topology.bar_kind(bar) == "rooted" else None
            if parent is None or parent == bar.name or parent in names:
                if parent == bar.name:
                    raise PrismgenError(f"bar {bar.name} is rooted at its own tip")
                done.append(bar)
                names.add(bar.name)
                pending.remove(bar)
                progressed = True
        if not progressed:
            raise PrismgenError(
                "bars are rooted at each other's tips in a cycle: "
                + ", ".join(b.name for b in pending)
            )
    return done


def build_model(topology: Topology) -> SymbolicModel:
    """Build node kinematics and index tables for a topology (fast, no differentiation)."""
    coordinate_names = topology.coordinate_names()
    q = [sp.Symbol(f"q{i}", real=True) for i in range(len(coordinate_names))]
    qi = {n: i for i, n in enumerate(coordinate_names)}

    pos: dict[str, sp.Matrix] = {}
    deps: dict[str, set[int]] = {}
    frame: dict[str, sp.Matrix] = {}  # orientation of the frame a node belongs to
    frame_deps: dict[str, set[int]] = {}
    plate_com: list[Point] = []
    plate_names: list[str] = []
    rotations: list[Rotation] = []
    for body in topology.bodies:
        if body.kind == "fixed":
            rot = euler_xyz([sp.Float(a) for a in body.euler_xyz])
            origin = sp.Matrix([sp.Float(v) for v in body.position])
            dset: set[int] = set()
            angle_deps: set[int] = set()
        else:
            names = [f"{body.name}.{c}" for c in ("x", "y", "z", "rot_x", "rot_y", "rot_z")]
            idx = [qi[n] for n in names]
            origin = sp.Matrix([q[i] for i in idx[:3]])
            ph = [sp.Symbol(f"R_{body.name}_{k}", real=True) for k in range(9)]
            rot = sp.Matrix(3, 3, ph)
            full = rotation_mrp([q[i] / 4 for i in idx[3:]])
            rotations.append(Rotation(ph, idx[3:], [full[k] for k in range(9)]))
            dset = set(idx)
            angle_deps = set(idx[3:])  # a bar jointed on the plate turns with its angles only
            plate_names.append(body.name)
        for node, r in body.nodes.items():
            pos[node] = origin + rot * sp.Matrix([sp.Float(v) for v in r])
            deps[node] = set(dset)
            frame[node] = rot
            frame_deps[node] = angle_deps
        if body.kind == "free":
            com = origin + rot * sp.Matrix([sp.Float(v) for v in body.com])
            plate_com.append(Point(f"{body.name}.com", com, sorted(dset)))

    for bar in _bar_order(topology):
        kind = topology.bar_kind(bar)
        if kind == "rooted":
            sign = 1 if bar.zero_direction == "up" else -1
            axis = sp.Matrix([0, 0, sign * sp.Float(bar.length_m)])
            root, tip = bar.ends
            tx, ty = qi[f"{bar.name}.theta_x"], qi[f"{bar.name}.theta_y"]
            parent_rot = frame[root]
            pd = frame_deps[root]
            pos[tip] = pos[root] + parent_rot * rot_x(q[tx]) * rot_y(q[ty]) * axis
            deps[tip] = deps[root] | pd | {tx, ty}
        elif kind in ("pointed", "free"):
            ends = bar.ends if kind == "free" else bar.ends[1:]
            for end in ends:
                idx = [qi[f"{end}.{c}"] for c in "xyz"]
                pos[end] = sp.Matrix([q[i] for i in idx])
                deps[end] = set(idx)

    node_names = topology.node_names()
    points = [Point(n, pos[n], sorted(deps[n])) for n in node_names] + plate_com
    subs = {z: e for rot in rotations for z, e in zip(rot.placeholders, rot.exprs)}
    for point in points:
        point.local = point.position
        if subs:
            point.position = point.position.xreplace(subs)
    pindex = {p.name: i for i, p in enumerate(points)}

    segments: list[tuple[int, int]] = []
    segment_cable: list[int] = []
    for c, cable in enumerate(topology.cables):
        for a, b in cable.segments():
            segments.append((pindex[a], pindex[b]))
            segment_cable.append(c)
    closure = topology.length_constrained_bars()
    closure_segments = [(pindex[b.ends[0]], pindex[b.ends[1]]) for b in closure]

    # inputs: gravity, node masses, bar masses, plate masses, per-cable parameters
    input_names = ["gravity.x", "gravity.y", "gravity.z"]
    input_names += [f"{n}.mass" for n in node_names]
    input_names += [f"{b.name}.mass" for b in topology.bars]
    input_names += [f"{pl}.mass" for pl in plate_names]
    for cable in topology.cables:
        input_names += cable_input_names(cable.name)  # its law selectors, then its values
    iidx = {n: i for i, n in enumerate(input_names)}
    point_mass_map: list[list[tuple[int, float]]] = [[] for _ in points]
    for n in node_names:
        point_mass_map[pindex[n]].append((iidx[f"{n}.mass"], 1.0))
    for bar in topology.bars:  # a bar's weight acts at its midpoint = half on each end
        for end in bar.ends:
            point_mass_map[pindex[end]].append((iidx[f"{bar.name}.mass"], 0.5))
    for pl in plate_names:
        point_mass_map[pindex[f"{pl}.com"]].append((iidx[f"{pl}.mass"], 1.0))

    cable_names = [c.name for c in topology.cables]
    closure_names = [b.name for b in closure]
    unknown_names = list(coordinate_names)
    unknown_names += [f"{n}.lambda" for n in closure_names]
    unknown_names += [f"{n}.tension" for n in cable_names]
    return SymbolicModel(
        topology=topology,
        q=q,
        coordinate_names=coordinate_names,
        points=points,
        node_names=node_names,
        segments=segments,
        segment_cable=segment_cable,
        closure_segments=closure_segments,
        closure_lengths=[b.length_m for b in closure],
        cable_names=cable_names,
        closure_names=closure_names,
        input_names=input_names,
        unknown_names=unknown_names,
        point_mass_map=point_mass_map,
        plate_names=plate_names,
        plate_coordinate_index={pl: qi[f"{pl}.x"] for pl in plate_names},
        rotations=rotations,
    )
