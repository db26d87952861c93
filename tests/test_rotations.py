"""Rotation helpers: Euler angles and rotation parameters (rho = 4 x modified Rodrigues)."""

from __future__ import annotations

import numpy as np

from prismgen.model import rotations as R


def test_round_trips_and_the_shadow_set():
    rng = np.random.default_rng(0)
    for _ in range(500):
        angles = rng.uniform(-3, 3, 3)
        angles[1] = rng.uniform(-1.5, 1.5)
        rot = R.rotation_xyz(angles)
        sigma = R.mrp_of(rot)
        assert np.linalg.norm(sigma) <= 1 + 1e-12
        np.testing.assert_allclose(R.mrp_matrix(sigma), rot, atol=1e-12)
        np.testing.assert_allclose(R.mrp_matrix(R.mrp_shadow(sigma)), rot, atol=1e-12)
        np.testing.assert_allclose(R.euler_xyz(rot), angles, atol=1e-12)


def test_float_euler_angles_match_the_matrix_route():
    rng = np.random.default_rng(1)
    for _ in range(500):
        rho = rng.normal(0, 2, 3)
        expected = R.euler_xyz(R.mrp_matrix(rho / 4))
        np.testing.assert_allclose(R.euler_of_rotation_parameters(*rho), expected, atol=1e-12)


def test_small_parameters_are_the_rotation_vector():
    rho = np.array([1e-5, -2e-5, 3e-5])
    rot = R.mrp_matrix(rho / 4)
    skew = np.array([[0, -rho[2], rho[1]], [rho[2], 0, -rho[0]], [-rho[1], rho[0], 0]])
    np.testing.assert_allclose(rot, np.eye(3) + skew, atol=1e-9)
