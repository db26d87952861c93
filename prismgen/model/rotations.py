"""Rotations at run time (NumPy): x-y-z Euler angles and modified Rodrigues parameters.

Free plates are parametrized by modified Rodrigues parameters (MRP) sigma = n tan(angle/4)
(docs/formulation.md, "Coordinates"); files and reports speak x-y-z Euler angles
(R = Rx Ry Rz). These convert between the two.
"""

from __future__ import annotations

import math

import numpy as np


def rotation_xyz(angles) -> np.ndarray:
    """R = Rx(a_x) Ry(a_y) Rz(a_z), the x-y-z Euler convention of files and reports."""
    ax, ay, az = (float(a) for a in angles)
    cx, sx, cy, sy, cz, sz = (
        math.cos(ax),
        math.sin(ax),
        math.cos(ay),
        math.sin(ay),
        math.cos(az),
        math.sin(az),
    )
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rx @ ry @ rz


def euler_xyz(rot: np.ndarray) -> np.ndarray:
    """x-y-z Euler angles of a rotation matrix (phi_y in [-pi/2, pi/2])."""
    b = math.asin(max(-1.0, min(1.0, float(rot[0, 2]))))
    a = math.atan2(-float(rot[1, 2]), float(rot[2, 2]))
    c = math.atan2(-float(rot[0, 1]), float(rot[0, 0]))
    return np.array([a, b, c])


def mrp_matrix(sigma) -> np.ndarray:
    """The rotation matrix of modified Rodrigues parameters (the generated code's formula)."""
    s = np.asarray(sigma, dtype=float)
    skew = np.array([[0.0, -s[2], s[1]], [s[2], 0.0, -s[0]], [-s[1], s[0], 0.0]])
    ss = float(s @ s)
    return np.eye(3) + (8.0 * skew @ skew + 4.0 * (1.0 - ss) * skew) / (1.0 + ss) ** 2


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


def mrp_shadow(sigma) -> np.ndarray:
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
