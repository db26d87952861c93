"""Generated code against the sympy expressions it came from, and Jacobians against
central finite differences, for every shipped topology; the cache's hash checks."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import sympy as sp

from prismgen.api import Robot
from prismgen.errors import GeneratedCodeError
from prismgen.model import rotations
from prismgen.model.loader import load_topology
from prismgen.model.registry import shipped_topology_paths
from prismgen.symbolic import codegen
from prismgen.symbolic.derive import build_model

SHIPPED = shipped_topology_paths()
IDS = [p.stem for p in SHIPPED]


@pytest.fixture(scope="module", params=SHIPPED, ids=IDS)
def generated(request):
    topology = load_topology(request.param)
    module = codegen.load_generated(topology, regenerate=False)  # committed modules must be current
    model = build_model(topology)
    return topology, module, model


def _random_point(module, model, rng):
    x = rng.normal(scale=0.4, size=module.NX)
    x[module.NQ :] = rng.uniform(1.0, 100.0, size=module.NX - module.NQ)
    p = Robot(model.topology, module).input_vector() + rng.normal(scale=0.1, size=module.NI)
    return x, p


def test_shipped_modules_are_current(generated):
    topology, module, _ = generated
    path = codegen.module_path(topology)
    assert codegen.check_module_text(path.read_text(), topology, "general") is None
    assert module.TOPOLOGY_SHA256 == topology.source_sha256
    src = path.read_text()
    assert "Do NOT edit by hand" in src
    imports = {ln.split()[1] for ln in src.splitlines() if ln.startswith(("import ", "from "))}
    assert imports <= {"math", "numpy", "prismgen.symbolic.runtime"}  # the runtime: no sympy


def test_against_sympy(generated):
    topology, module, model = generated
    rng = np.random.default_rng(1)
    xs = model.unknown_symbols()
    ps = model.input_symbols()
    # cse=True: sympy's own CSE (canonical order) prints the reference ~4x faster than the
    # bare expressions; the generator's CSE (order="none", with intermediate defs) and its
    # printer are still a different path to the same values
    residual = sp.lambdify([xs, ps], model.residual_exprs(), "numpy", cse=True)
    positions = sp.lambdify([model.q], [list(pt.position) for pt in model.points], "numpy")
    lengths = sp.lambdify([model.q], model.cable_length_exprs(), "numpy")
    for _ in range(3):
        x, p = _random_point(module, model, rng)
        q = x[: module.NQ]
        ref = np.array(residual(x, p), dtype=float)
        np.testing.assert_allclose(module.residual(x, p), ref, rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(module._residual_numpy(x, p), ref, rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(
            module.residual_and_jacobians(x, p)[0], ref, rtol=1e-10, atol=1e-9
        )
        pts = np.array(positions(q), dtype=float)
        np.testing.assert_allclose(
            module.node_positions(q), pts[: len(module.NODE_NAMES)], atol=1e-12
        )
        np.testing.assert_allclose(
            module.cable_lengths(q), np.array(lengths(q), dtype=float), atol=1e-12
        )
        pose = module.plate_pose(q)
        assert pose.shape == (len(module.PLATE_NAMES), 6)
        for k, i in enumerate(module.PLATE_COORD_INDEX):
            np.testing.assert_array_equal(pose[k][:3], q[i : i + 3])
            rot = rotations.mrp_matrix(0.25 * q[i + 3 : i + 6])
            np.testing.assert_allclose(pose[k][3:], rotations.euler_xyz(rot), atol=1e-12)
            np.testing.assert_allclose(rotations.rotation_xyz(pose[k][3:]), rot, atol=1e-12)


def test_jacobians_against_finite_differences(generated):
    _, module, model = generated
    rng = np.random.default_rng(2)
    x, p = _random_point(module, model, rng)
    h = 1e-6
    jx = module.residual_D_unknowns(x, p)
    fd = np.array(
        [
            (module.residual(x + h * e, p) - module.residual(x - h * e, p)) / (2 * h)
            for e in np.eye(module.NX)
        ]
    ).T
    np.testing.assert_allclose(jx, fd, rtol=1e-6, atol=1e-5 * max(1.0, np.abs(jx).max()) * 1e-2)
    jp = module.residual_D_inputs(x, p)
    fd = np.array(
        [
            (module.residual(x, p + h * e) - module.residual(x, p - h * e)) / (2 * h)
            for e in np.eye(module.NI)
        ]
    ).T
    np.testing.assert_allclose(jp, fd, rtol=1e-6, atol=1e-5 * max(1.0, np.abs(jp).max()) * 1e-2)
    # the kinematic Jacobians too (node positions w.r.t. q)
    n, j, hh = module.kinematics(x[: module.NQ])
    q = x[: module.NQ]
    fdj = np.stack(
        [
            (module.kinematics(q + h * e)[0] - module.kinematics(q - h * e)[0]) / (2 * h)
            for e in np.eye(module.NQ)
        ],
        axis=-1,
    )
    np.testing.assert_allclose(j, fdj, atol=1e-7)
    fdh = np.stack(
        [
            (module.kinematics(q + h * e)[1] - module.kinematics(q - h * e)[1]) / (2 * h)
            for e in np.eye(module.NQ)
        ],
        axis=-1,
    )
    np.testing.assert_allclose(hh, fdh, atol=1e-6)


def test_batched_forms_match_scalar(generated):
    _, module, model = generated
    rng = np.random.default_rng(3)
    pts = [_random_point(module, model, rng) for _ in range(5)]
    x = np.stack([a for a, _ in pts])
    p = np.stack([b for _, b in pts])
    rb = module.residual_batch(x, p)
    jb = module.residual_D_unknowns_batch(x, p)
    pb = module.residual_D_inputs_batch(x, p)
    for k in range(5):
        np.testing.assert_allclose(rb[k], module.residual(x[k], p[k]), atol=1e-10)
        np.testing.assert_allclose(jb[k], module.residual_D_unknowns(x[k], p[k]), atol=1e-9)
        np.testing.assert_allclose(pb[k], module.residual_D_inputs(x[k], p[k]), atol=1e-9)
    q = x[:, : module.NQ]
    np.testing.assert_allclose(
        module.node_positions_batch(q)[2], module.node_positions(q[2]), atol=1e-12
    )
    np.testing.assert_allclose(
        module.cable_lengths_batch(q)[4], module.cable_lengths(q[4]), atol=1e-12
    )


@pytest.fixture()
def tmp_topology(tmp_path, monkeypatch):
    src = next(p for p in SHIPPED if p.stem == "snelson_p3")
    dst = tmp_path / "robot.yaml"
    shutil.copy(src, dst)
    monkeypatch.setenv("PRISMGEN_CODEGEN_DIR", str(tmp_path / "gen"))
    return dst


def test_cache_reuses_and_regenerates_when_topology_changes(tmp_topology):
    topo = load_topology(tmp_topology)
    first = codegen.generate(topo)
    assert first.regenerated and first.reason == "missing"
    again = codegen.generate(load_topology(tmp_topology))
    assert not again.regenerated
    text = tmp_topology.read_text().replace("stiffness: 1800.0", "stiffness: 1700.0", 1)
    assert text != tmp_topology.read_text()
    tmp_topology.write_text(text)
    edited = load_topology(tmp_topology)
    with pytest.raises(GeneratedCodeError, match="stale"):
        codegen.load_generated(edited, regenerate=False)
    redo = codegen.generate(edited)
    assert redo.regenerated and "stale" in redo.reason
    module = codegen.load_generated(edited, regenerate=False)
    assert module.TOPOLOGY_SHA256 == edited.source_sha256


def test_cache_detects_hand_edit(tmp_topology):
    topo = load_topology(tmp_topology)
    report = codegen.generate(topo)
    path = report.path
    path.write_text(path.read_text().replace("return out", "return out  # tweak", 1))
    with pytest.raises(GeneratedCodeError, match="edited by hand"):
        codegen.load_generated(topo, regenerate=False)
    module = codegen.load_generated(topo)  # regenerates
    assert "tweak" not in path.read_text()
    assert module.BODY_SHA256


def test_cache_detects_missing_module(tmp_topology):
    topo = load_topology(tmp_topology)
    with pytest.raises(GeneratedCodeError, match="missing"):
        codegen.load_generated(topo, regenerate=False)


def test_committed_modules_were_current_before_the_tests_ran():
    from conftest import COMMITTED_MODULE_PROBLEMS

    assert COMMITTED_MODULE_PROBLEMS == {}, "regenerate and commit: " + "; ".join(
        f"{k}: {v}" for k, v in COMMITTED_MODULE_PROBLEMS.items()
    )


def test_degenerate_or_non_finite_input_gives_nan_not_an_exception(generated, monkeypatch):
    """The scalar code uses math, which raises where NumPy returns nan; the generated
    functions return nan instead, so that the solver rejects the point and goes on."""
    topology, module, model = generated
    x, p = _random_point(module, model, np.random.default_rng(5))
    bad = x.copy()
    bad[: module.NQ] = np.inf  # math.cos(inf) raises
    assert np.all(np.isnan(module.residual(bad, p)))
    r, jx = module.residual_and_jacobians(bad, p)
    assert not np.all(np.isfinite(r)) and not np.all(np.isfinite(jx))
    # every node that moves is nan (the fixed base's nodes do not depend on q)
    fixed = {n for b in topology.bodies if b.kind == "fixed" for n in b.nodes}
    moving = [i for i, n in enumerate(module.NODE_NAMES) if n not in fixed]
    assert np.all(np.isnan(module.node_positions(bad[: module.NQ])[moving]))
    # a zero-length segment: put the second point of the first segment onto the first
    a, b = module.SEGMENTS[0]
    values_nj = module._values_nj

    def coincident(*q):
        v = list(values_nj(*q))
        v[3 * b : 3 * b + 3] = v[3 * a : 3 * a + 3]
        return v

    monkeypatch.setattr(module, "_values_nj", coincident)  # the printed scalar residual's
    monkeypatch.setattr(module.ASSEMBLY, "_values_nj", coincident)  # the runtime's
    assert np.all(np.isnan(module.residual(x, p)))
    with np.errstate(all="ignore"):
        assert not np.all(np.isfinite(module._residual_numpy(x, p)))  # the NumPy form agrees


def test_shipped_wiring_variants_are_current():
    """The reference's mirrored wirings ship ready-made modules (regenerate them with
    `python -m prismgen.reference.diagnosis` after a generator change)."""
    from prismgen.reference.diagnosis import wiring_variants

    paper = load_topology(shipped_topology_paths()[0].parent / "paper_triangular_2stage.yaml")
    variants = wiring_variants(paper)
    assert len(variants) == 11
    for _, topo in variants:
        path = codegen.shipped_variant_path(topo)
        assert path is not None and path.exists(), f"missing {path}"
        assert codegen.check_module_text(path.read_text(), topo, "general") is None, path
        module = codegen.load_generated(topo, regenerate=False)
        assert module.__file__ == str(path)
