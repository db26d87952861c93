"""Rotations at run time (NumPy): the one definition of prismgen's rotation conventions.

Conventions (every module uses these; the symbolic model's sympy forms in
prismgen/symbolic/derive.py are the same formulas, checked against these in
tests/test_rotations.py):

- Rotations are active and act on column vectors: a body node p sits at t + R p in the world.
- **x-y-z Euler angles** (files, reports, fixed bodies' `euler_xyz`, guesses `phi_*`):
  R = Rx(a_x) Ry(a_y) Rz(a_z), each elementary rotation right-handed about its axis.
- **Modified Rodrigues parameters** sigma = n tan(angle/4) (free plates' coordinates are
  rho = 4 sigma, docs/formulation.md, "Coordinates"):
  R = I + (8 S^2 + 4 (1 - |sigma|^2) S) / (1 + |sigma|^2)^2, S = [sigma]x.
- **Rotation vectors** w (form-finding's chart): R = exp([w]x) (Rodrigues' formula).

The functions on single rotations take and return plain arrays; the `_batch` forms take
arrays with any leading shape (angles (..., 3), matrices (..., 3, 3)) for vectorised callers.
"""

from __future__ import annotations

import math

import numpy as np


def rot_x(a: float) -> np.ndarray:
    """Right-handed rotation by `a` (rad) about the x axis."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    """Right-handed rotation by `a` (rad) about the y axis."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    """Right-handed rotation by `a` (rad) about the z axis."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_xyz(angles) -> np.ndarray:  # noqa: ANN001 - any sequence of three numbers
    """R = Rx(a_x) Ry(a_y) Rz(a_z), the x-y-z Euler convention of files and reports."""
    ax, ay, az = (float(a) for a in angles)
    return rot_x(ax) @ rot_y(ay) @ rot_z(az)


def rot_z_batch(angles: np.ndarray) -> np.ndarray:
    """rot_z of each angle: shape (..., 3, 3)."""
    a = np.asarray(angles, dtype=float)
    c, s = np.cos(a), np.sin(a)
    zero, one = np.zeros_like(a), np.ones_like(a)
    rows = [[c, -s, zero], [s, c, zero], [zero, zero, one]]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def rotation_xyz_batch(angles: np.ndarray) -> np.ndarray:
    """rotation_xyz of each row of `angles` (shape (..., 3)): shape (..., 3, 3)."""
    a = np.asarray(angles, dtype=float)
    cx, sx = np.cos(a[..., 0]), np.sin(a[..., 0])
    cy, sy = np.cos(a[..., 1]), np.sin(a[..., 1])
    cz, sz = np.cos(a[..., 2]), np.sin(a[..., 2])
    # Rx Ry Rz multiplied out
    rows = [
        [cy * cz, -cy * sz, sy],
        [cx * sz + sx * sy * cz, cx * cz - sx * sy * sz, -sx * cy],
        [sx * sz - cx * sy * cz, sx * cz + cx * sy * sz, cx * cy],
    ]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def euler_xyz_batch(rot: np.ndarray) -> np.ndarray:
    """euler_xyz of rotation matrices (..., 3, 3): shape (..., 3)."""
    rot = np.asarray(rot, dtype=float)
    b = np.arcsin(np.clip(rot[..., 0, 2], -1.0, 1.0))
    a = np.arctan2(-rot[..., 1, 2], rot[..., 2, 2])
    c = np.arctan2(-rot[..., 0, 1], rot[..., 0, 0])
    return np.stack([a, b, c], axis=-1)


def mrp_matrix_batch(sigma: np.ndarray) -> np.ndarray:
    """mrp_matrix of modified Rodrigues parameters (..., 3): shape (..., 3, 3)."""
    s = np.asarray(sigma, dtype=float)
    zero = np.zeros(s.shape[:-1])
    sx, sy, sz = s[..., 0], s[..., 1], s[..., 2]
    rows = [[zero, -sz, sy], [sz, zero, -sx], [-sy, sx, zero]]
    k = np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)
    ss = (s * s).sum(axis=-1)[..., None, None]
    return np.eye(3) + (8.0 * k @ k + 4.0 * (1.0 - ss) * k) / (1.0 + ss) ** 2


def euler_xyz(rot: np.ndarray) -> np.ndarray:
    """x-y-z Euler angles of a rotation matrix (phi_y in [-pi/2, pi/2])."""
    b = math.asin(max(-1.0, min(1.0, float(rot[0, 2]))))
    a = math.atan2(-float(rot[1, 2]), float(rot[2, 2]))
    c = math.atan2(-float(rot[0, 1]), float(rot[0, 0]))
    return np.array([a, b, c])


def skew(w) -> np.ndarray:  # noqa: ANN001 - any sequence of three numbers
    """[w]x, the matrix with [w]x v = w x v."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def rotation_vector_matrix(w: np.ndarray) -> np.ndarray:
    """exp([w]x): the rotation by |w| about w / |w| (Rodrigues' formula)."""
    th = float(np.linalg.norm(w))
    k = skew(w)
    if th < 1e-12:
        return np.eye(3) + k
    return np.eye(3) + math.sin(th) / th * k + (1 - math.cos(th)) / th**2 * (k @ k)


def mrp_matrix(sigma) -> np.ndarray:  # noqa: ANN001 - any sequence of three numbers
    """The rotation matrix of modified Rodrigues parameters (the generated code's formula)."""
    s = np.asarray(sigma, dtype=float)
    k = skew(s)
    ss = float(s @ s)
    return np.eye(3) + (8.0 * k @ k + 4.0 * (1.0 - ss) * k) / (1.0 + ss) ** 2


def mrp_of(rot: np.ndarray) -> np.ndarray:
    """Modified Rodrigues parameters of a rotation matrix, |sigma| <= 1 (angle <= pi)."""
    r = np.asarray(rot, dtype=float)
    tr = float(np.trace(r))
    # quaternion (w, v) by Shepperd's method: divide by the largest of the four squares
    cands = [1.0 + tr, 1.0 + 2 * r[0, 0] - tr, 1.0 + 2 * r[1, 1] - tr, 1.0 + 2 * r[2, 2] - tr]
    k = int(np.argmax(cands))
    if k == 0:
        w = 0.5 * math.sqrt(cands[0])
        v = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / (4 * w)
    else:
        i = k - 1
        j, m = (i + 1) % 3, (i + 2) % 3
        vi = 0.5 * math.sqrt(cands[k])
        v = np.zeros(3)
        v[i] = vi
        v[j] = (r[j, i] + r[i, j]) / (4 * vi)
        v[m] = (r[m, i] + r[i, m]) / (4 * vi)
        w = (r[m, j] - r[j, m]) / (4 * vi)
    if w < 0:
        w, v = -w, -v
    return v / (1.0 + w)


def mrp_shadow(sigma) -> np.ndarray:  # noqa: ANN001 - any sequence of three numbers
    """The other MRP of the same rotation: -sigma / |sigma|^2 (use it when |sigma| > 1)."""
    s = np.asarray(sigma, dtype=float)
    return -s / float(s @ s)


def euler_of_rotation_parameters(rx: float, ry: float, rz: float) -> tuple[float, float, float]:
    """x-y-z Euler angles of a plate's rotation coordinates rho = 4 sigma (plain floats: the
    result of every solve needs this, and NumPy's per-call cost is larger than the sums)."""
    sx, sy, sz = 0.25 * rx, 0.25 * ry, 0.25 * rz
    ss = sx * sx + sy * sy + sz * sz
    d = 1.0 / (1.0 + ss) ** 2
    k = 4.0 * (1.0 - ss)
    # R = I + (8 S^2 + k S) d with S = [sigma]x; only the five entries Euler angles need
    r00 = 1.0 + 8.0 * d * (-(sy * sy + sz * sz))
    r01 = d * (8.0 * sx * sy - k * sz)
    r02 = d * (8.0 * sx * sz + k * sy)
    r12 = d * (8.0 * sy * sz - k * sx)
    r22 = 1.0 + 8.0 * d * (-(sx * sx + sy * sy))
    b = math.asin(max(-1.0, min(1.0, r02)))
    return math.atan2(-r12, r22), b, math.atan2(-r01, r00)
