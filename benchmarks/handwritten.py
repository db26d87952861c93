"""The paper robot's statics written by hand in NumPy, as a researcher would without prismgen.

This is the benchmarks' baseline residual (issue 4: "scipy.optimize.root with
finite-difference Jacobians on a NumPy residual" that "a user would write by hand").
It is Newton-Euler statics in Cartesian form, not prismgen's generalized forces:

- each bar: the moment about its joint of the loads on the bar (cable pulls at the tip,
  the tip's and the bar's weight), along the joint's two axes          (2 rows per bar)
- the top plate with the three bars hanging from it: total force and the total moment
  about the plate's origin                                             (6 rows)
- each length-held wire (the saddle; the actives on the rig): route length minus the
  held length                                                          (1 row each, in m)

Tension-law wires pull with their given tension, spring-law wires with k (L - L0).
Unknowns z = (plate x, y, z, rot_x, rot_y, rot_z, then theta_x, theta_y of b11, b12,
b13, b21, b22, b23, then the tension of each length-held wire in file order), the same
coordinates prismgen uses (docs/formulation.md): rot = 4 sigma, sigma the modified Rodrigues
parameters of the plate's rotation, so that both can start from the same posture. The numbers (nodes,
lengths, masses, routes, tensions) are read from the topology file rather than typed in.
tests/test_handwritten_baseline.py checks that its zeros are prismgen's equilibria.
"""

from __future__ import annotations

import numpy as np

from prismgen.model.topology import Topology

BOTTOM = ("b11", "b12", "b13")
TOP = ("b21", "b22", "b23")


def rotation_mrp(rot: np.ndarray) -> np.ndarray:
    """R of the plate's rot = 4 sigma: I + (8 S^2 + 4 (1 - s) S) / (1 + s)^2, with
    S = [sigma]x and s = |sigma|^2 (the modified Rodrigues parameters' textbook formula)."""
    x, y, z = 0.25 * rot[0], 0.25 * rot[1], 0.25 * rot[2]
    skew = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    s = x * x + y * y + z * z
    return np.eye(3) + (8.0 * (skew @ skew) + 4.0 * (1.0 - s) * skew) / (1.0 + s) ** 2


def cross_by_components(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b for arrays of 3-vectors (last axis), written out: np.cross without its overhead."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


class PaperRobotByHand:
    """Residual of the paper robot for the wire laws of `topology` (tension, spring or
    held length per wire; the values from the file and its overrides)."""

    def __init__(self, topology: Topology, gravity_z: float = -9.80665, inline_cross: bool = False):
        # np.cross is what most would write; inline_cross=True writes it out by components
        # (about 15 us less per call each here), for a reader who wants the faster baseline
        self.cross = cross_by_components if inline_cross else np.cross
        base = topology.body("base")
        plate = topology.body("plate")
        bars = {b.name: b for b in topology.bars}
        self.node_names = list(topology.node_names())
        idx = {n: i for i, n in enumerate(self.node_names)}
        self.idx = idx
        self.base_pos = {n: np.array(v) for n, v in base.nodes.items()}
        self.plate_local = {n: np.array(v) for n, v in plate.nodes.items()}
        self.plate_mass = plate.mass_kg
        self.g = np.array([0.0, 0.0, gravity_z])
        self.node_mass = np.array([topology.node_mass(n) for n in self.node_names])
        self.bars = [bars[n] for n in BOTTOM + TOP]
        self.bar_root = [b.ends[0] for b in self.bars]
        self.bar_tip = [b.ends[1] for b in self.bars]
        # every route segment as (node a, node b, cable), and the given tensions
        self.seg_a, self.seg_b, self.seg_cable = [], [], []
        n_c = len(topology.cables)
        self.tension = np.zeros(n_c)
        self.stiffness = np.zeros(n_c)
        self.rest_length = np.zeros(n_c)
        self.held, self.held_length = [], []
        for c, cable in enumerate(topology.cables):
            route = list(cable.route) + ([cable.route[0]] if cable.closed else [])
            for a, b in zip(route[:-1], route[1:]):
                self.seg_a.append(idx[a])
                self.seg_b.append(idx[b])
                self.seg_cable.append(c)
            if cable.law == "length":
                self.held.append(c)
                self.held_length.append(cable.length_m)
            elif cable.law == "spring":
                self.stiffness[c] = cable.stiffness_n_per_m
                self.rest_length[c] = cable.rest_length_m
            else:
                self.tension[c] = cable.tension_n
        self.spring = self.stiffness > 0
        self.held_length = np.array(self.held_length)
        self.seg_a = np.array(self.seg_a)
        self.seg_b = np.array(self.seg_b)
        self.seg_cable = np.array(self.seg_cable)
        self.n_cables = n_c
        self.hanging = [idx[n] for n in self.plate_local] + [idx[t] for t in self.bar_tip[3:]]
        self.pos0 = np.zeros((len(self.node_names), 3))
        for n, v in self.base_pos.items():
            self.pos0[idx[n]] = v
        self.plate_idx = np.array([idx[n] for n in self.plate_local])
        self.plate_local_arr = np.array(list(self.plate_local.values()))
        self.root_idx = np.array([idx[n] for n in self.bar_root])
        self.tip_idx = np.array([idx[n] for n in self.bar_tip])
        self.signed_length = np.array([b.length_m for b in self.bars]) * [1, 1, 1, -1, -1, -1]
        self.bar_mass = np.array([b.mass_kg for b in self.bars])
        self.hanging_mass = self.plate_mass + self.bar_mass[3:].sum()

    def nodes(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Node positions (n, 3), each bar's tip vector (6, 3) and its two joint axes."""
        c = z[0:3]
        rp = rotation_mrp(z[3:6])
        pos = self.pos0.copy()
        pos[self.plate_idx] = c + self.plate_local_arr @ rp.T
        tx, ty = z[6:18:2], z[7:18:2]
        cx, sx, cy, sy = np.cos(tx), np.sin(tx), np.cos(ty), np.sin(ty)
        # Rx(tx) Ry(ty) (0, 0, +-l) and Rx(tx) (0, 1, 0), in the parent's frame
        u = np.stack([sy, -sx * cy, cx * cy], axis=1) * self.signed_length[:, None]
        axis_y = np.stack([np.zeros(6), cx, sx], axis=1)
        u[3:] = u[3:] @ rp.T  # the top bars' parent is the plate
        axis_y[3:] = axis_y[3:] @ rp.T
        axis_x = np.array([[1.0, 0.0, 0.0]] * 3 + [rp[:, 0]] * 3)
        pos[self.tip_idx] = pos[self.root_idx] + u
        return pos, u, axis_x, axis_y

    def __call__(
        self,
        z: np.ndarray,
        held_length: np.ndarray | None = None,
        segment_tensions: np.ndarray | None = None,
    ) -> np.ndarray:
        """Residual at z; `held_length` overrides the held wires' lengths (m);
        `segment_tensions` (one per route segment, cable by cable in route order, N) pull
        the nodes instead of one tension per wire (friction at the pulleys: the paper's
        balance with each segment's own tension)."""
        pos, u, axis_x, axis_y = self.nodes(z)
        c = z[0:3]
        # cable lengths along their routes, then tensions by each wire's law
        d = pos[self.seg_b] - pos[self.seg_a]
        seg_length = np.sqrt((d * d).sum(axis=1))
        length = np.bincount(self.seg_cable, seg_length, self.n_cables)
        t = self.tension.copy()
        t[self.spring] = self.stiffness[self.spring] * (
            length[self.spring] - self.rest_length[self.spring]
        )
        t[self.held] = z[18:]
        # cable pulls on every node: each segment pulls both its ends towards each other
        ts = t[self.seg_cable] if segment_tensions is None else np.asarray(segment_tensions)
        f = (ts / seg_length)[:, None] * d
        force = np.zeros_like(pos)
        np.add.at(force, self.seg_a, f)
        np.add.at(force, self.seg_b, -f)
        force += self.node_mass[:, None] * self.g  # node weights
        # each bar: moment about its joint (tip loads, and its weight at mid-bar) along
        # the joint's two axes
        m = self.cross(u, force[self.tip_idx] + 0.5 * self.bar_mass[:, None] * self.g)
        bar_rows = np.stack([(m * axis_x).sum(axis=1), (m * axis_y).sum(axis=1)], axis=1)
        # plate with its hanging bars: force and moment about the plate origin
        h = self.hanging
        f_total = force[h].sum(axis=0) + self.hanging_mass * self.g
        mid = pos[self.root_idx[3:]] + 0.5 * u[3:]
        m_total = self.cross(pos[h] - c, force[h]).sum(axis=0) + self.cross(
            mid - c, self.bar_mass[3:, None] * self.g
        ).sum(axis=0)
        held = self.held_length if held_length is None else held_length
        return np.concatenate((bar_rows.ravel(), f_total, m_total, length[self.held] - held))
