"""A topology's initial guess, read once: the posture it describes and its coordinates.

A file's `initial_guess` gives free plates as x, y, z with either x-y-z Euler angles
phi_x/y/z or rotation parameters rot_x/y/z (4 x modified Rodrigues parameters; Euler angles
win when both are given), rooted bars' joint angles theta_x/theta_y, and `initial_guess.nodes`
the world positions of bar ends. What is not given: a rooted bar without angles is aimed at
its guessed tip (the tip then lies on that line, one bar length from the root), else it
stands at zero angles; a pointed or free bar's tip without a guess
lies straight along the bar's zero direction (world up or down) from its root; a free bar's
root without a guess lies one bar length from its guessed tip, else at the origin.

`guess_posture(topology)` is that posture in world terms (form-finding starts from it);
`guess_coordinates(topology, coordinate_names)` the same posture in a generated module's
coordinates (`Robot.initial_x` starts from it). Both read the guess through `_read`, so a
file is solved and form-found from one start.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from prismgen.model.rotations import mrp_matrix, mrp_of, rot_x, rot_y, rotation_xyz
from prismgen.model.topology import Topology


@dataclass
class Posture:
    """Where everything is: world positions of the bar-owned nodes, pose of each free plate."""

    nodes: dict[str, np.ndarray]
    plates: dict[str, tuple[np.ndarray, np.ndarray]]  # name -> (position, rotation matrix)


@dataclass
class _Guess:
    posture: Posture
    plate_euler: dict[str, list[float]]  # the plates whose guess gives Euler angles
    aimed: dict[str, tuple[float, float]]  # rooted bars aimed at a guessed tip: their angles


def joint_angles_toward(
    rot: np.ndarray, root: np.ndarray, tip: Sequence[float], sign: float
) -> tuple[float, float]:
    """(theta_x, theta_y) of a universal joint on a body of rotation `rot` that aims its bar
    from `root` at `tip`: the bar is rot Rx(theta_x) Ry(theta_y) (0, 0, sign l)."""
    d = np.asarray(tip, dtype=float) - np.asarray(root, dtype=float)
    d /= max(float(np.linalg.norm(d)), 1e-12)
    v = sign * (rot.T @ d)
    return math.atan2(-v[1], v[2]), math.asin(max(-1.0, min(1.0, v[0])))


def _read(topology: Topology) -> _Guess:
    g = topology.initial_guess
    plates: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    plate_euler: dict[str, list[float]] = {}
    for body in topology.free_plates():
        t = np.array([g.get(f"{body.name}.{c}", 0.0) for c in "xyz"], dtype=float)
        eul = [g.get(f"{body.name}.phi_{c}", 0.0) for c in "xyz"]
        if any(eul):
            plate_euler[body.name] = eul
            rot = rotation_xyz(eul)
        else:
            rho = np.array([g.get(f"{body.name}.rot_{c}", 0.0) for c in "xyz"], dtype=float)
            rot = mrp_matrix(0.25 * rho)
        plates[body.name] = (t, rot)
    world: dict[str, np.ndarray] = {}
    frame: dict[str, np.ndarray] = {}
    for body in topology.bodies:
        if body.kind == "fixed":
            t, rot = np.asarray(body.position, dtype=float), rotation_xyz(body.euler_xyz)
        else:
            t, rot = plates[body.name]
        for n, p in body.nodes.items():
            world[n] = t + rot @ np.asarray(p, dtype=float)
            frame[n] = rot
    given = topology.initial_nodes
    nodes: dict[str, np.ndarray] = {}
    aimed = {}
    pending = [b for b in topology.bars if topology.bar_kind(b) != "closure"]
    for _ in range(len(pending) + 1):  # bars rooted at other bars' tips after those bars
        rest = []
        for bar in pending:
            kind = topology.bar_kind(bar)
            root, tip = bar.ends
            sign = 1.0 if bar.zero_direction == "up" else -1.0
            axis = np.array([0.0, 0.0, sign * bar.length_m])
            if kind == "free" and root not in world:
                if root in given:
                    world[root] = np.asarray(given[root], dtype=float)
                elif tip in given:
                    world[root] = np.asarray(given[tip], dtype=float) - axis
                else:
                    world[root] = np.zeros(3)
                nodes[root] = world[root]
            if root not in world:
                rest.append(bar)
                continue
            angles = [f"{bar.name}.theta_{c}" for c in "xy"]
            if kind == "rooted":
                if tip in given and not any(a in g for a in angles):
                    tx, ty = joint_angles_toward(frame[root], world[root], given[tip], sign)
                    aimed[bar.name] = (tx, ty)
                else:
                    tx, ty = (g.get(a, 0.0) for a in angles)
                world[tip] = world[root] + frame[root] @ rot_x(tx) @ rot_y(ty) @ axis
            elif tip in given:
                world[tip] = np.asarray(given[tip], dtype=float)
            else:
                world[tip] = world[root] + axis
            nodes[tip] = world[tip]
        pending = rest
    return _Guess(Posture(nodes, plates), plate_euler, aimed)


def guess_posture(topology: Topology) -> Posture:
    """The posture a topology's initial guess describes (see the module docstring)."""
    return _read(topology).posture


def guess_coordinates(topology: Topology, coordinate_names: Sequence[str]) -> np.ndarray:
    """The initial guess as a generated module's coordinates q (names in its order)."""
    read = _read(topology)
    col = {n: i for i, n in enumerate(coordinate_names)}
    q = np.zeros(len(col))
    for key, v in topology.initial_guess.items():
        if key in col:
            q[col[key]] = v
    for name, eul in read.plate_euler.items():
        rho = 4.0 * mrp_of(rotation_xyz(eul))
        for c, v in zip("xyz", rho, strict=True):
            q[col[f"{name}.rot_{c}"]] = v
    for node, pos in read.posture.nodes.items():
        for c, v in zip("xyz", pos, strict=True):
            if f"{node}.{c}" in col:
                q[col[f"{node}.{c}"]] = v
    for bar, (tx, ty) in read.aimed.items():
        q[col[f"{bar}.theta_x"]], q[col[f"{bar}.theta_y"]] = tx, ty
    return q
