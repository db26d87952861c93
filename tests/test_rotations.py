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


def test_the_sympy_forms_are_the_same_definition():
    """prismgen.symbolic.derive prints its own expressions: the same conventions."""
    import sympy as sp

    from prismgen.symbolic import derive

    a = sp.symbols("a0:3", real=True)
    rng = np.random.default_rng(2)
    euler = sp.lambdify(a, derive.euler_xyz(a), "numpy")
    mrp = sp.lambdify(a, derive.rotation_mrp(a), "numpy")
    elementary = [sp.lambdify(a[0], f(a[0]), "numpy") for f in (derive.rot_x, derive.rot_y)]
    for _ in range(50):
        v = rng.uniform(-3, 3, 3)
        np.testing.assert_allclose(np.array(euler(*v), float), R.rotation_xyz(v), atol=1e-14)
        np.testing.assert_allclose(np.array(mrp(*v), float), R.mrp_matrix(v), atol=1e-14)
        for f, g in zip(elementary, (R.rot_x, R.rot_y), strict=True):
            np.testing.assert_allclose(np.array(f(v[0]), float), g(v[0]), atol=1e-14)
        rz = sp.lambdify(a[0], derive.rot_z(a[0]), "numpy")
        np.testing.assert_allclose(np.array(rz(v[2]), float), R.rot_z(v[2]), atol=1e-14)


def test_elementary_rotations_compose_to_the_euler_convention():
    rng = np.random.default_rng(3)
    for _ in range(50):
        v = rng.uniform(-3, 3, 3)
        np.testing.assert_allclose(
            R.rotation_xyz(v), R.rot_x(v[0]) @ R.rot_y(v[1]) @ R.rot_z(v[2]), atol=1e-15
        )
        # right-handed: a quarter turn about z takes x to y
    np.testing.assert_allclose(R.rot_z(np.pi / 2) @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(R.rot_x(np.pi / 2) @ [0, 1, 0], [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(R.rot_y(np.pi / 2) @ [0, 0, 1], [1, 0, 0], atol=1e-15)


def test_batched_forms_match_the_single_ones():
    rng = np.random.default_rng(4)
    angles = rng.uniform(-3, 3, (7, 5, 3))
    batch = R.rotation_xyz_batch(angles)
    assert batch.shape == (7, 5, 3, 3)
    for i in range(7):
        for j in range(5):
            np.testing.assert_allclose(batch[i, j], R.rotation_xyz(angles[i, j]), atol=1e-14)
    z = R.rot_z_batch(angles[..., 2])
    np.testing.assert_allclose(z[3, 2], R.rot_z(angles[3, 2, 2]), atol=1e-15)
    sigma = rng.normal(0, 1, (4, 6, 3))
    mats = R.mrp_matrix_batch(sigma)
    eul = R.euler_xyz_batch(mats)
    for i in range(4):
        for j in range(6):
            np.testing.assert_allclose(mats[i, j], R.mrp_matrix(sigma[i, j]), atol=1e-14)
            np.testing.assert_allclose(eul[i, j], R.euler_xyz(mats[i, j]), atol=1e-14)


def test_rotation_vectors_and_skew():
    rng = np.random.default_rng(5)
    for _ in range(50):
        w, v = rng.normal(0, 1, 3), rng.normal(0, 1, 3)
        np.testing.assert_allclose(R.skew(w) @ v, np.cross(w, v), atol=1e-14)
        rot = R.rotation_vector_matrix(w)
        np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-13)
        np.testing.assert_allclose(rot @ w, w, atol=1e-13)  # the axis stays
        # the same rotation as the MRP sigma = n tan(angle / 4)
        th = np.linalg.norm(w)
        np.testing.assert_allclose(R.mrp_matrix(w / th * np.tan(th / 4)), rot, atol=1e-12)
