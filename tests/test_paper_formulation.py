"""The paper's own formulation (CE1-CE6, prismgen.symbolic.paper) and its generated code.

Pinned numbers come from the Table 1 inputs of topologies/paper_triangular_2stage.yaml
(l_s = 1.758 m); see docs/formulation.md, "The paper's formulation (CE1-CE6)".
"""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from prismgen.api import Robot, load
from prismgen.errors import PrismgenError, SolverInputError
from prismgen.model.loader import load_topology
from prismgen.paper import robot as PR
from prismgen.symbolic import codegen
from prismgen.symbolic import paper as PF

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"


@pytest.fixture(scope="module")
def topology():
    return load_topology(str(PAPER))


@pytest.fixture(scope="module")
def model(topology):
    return PF.build_model(topology)


@pytest.fixture(scope="module")
def robot(topology):
    return PR.PaperRobot.from_topology(topology)


@pytest.fixture(scope="module")
def mod(robot):
    return robot.module


@pytest.fixture(scope="module")
def solved(robot):
    return robot.solve()


@pytest.fixture(scope="module")
def general(topology):
    return Robot.from_topology(topology, actuation="tension").solve()


def random_points(robot, n=6, seed=7):
    """Seeded configurations around the Table 2 guess, with perturbed inputs."""
    rng = np.random.default_rng(seed)
    x0, p0 = robot.initial_x(), robot.input_vector()
    xs, ps = [], []
    for _ in range(n):
        x = x0.copy()
        x[:18] += rng.normal(0.0, 0.05, 18)
        x[18:21] += rng.normal(0.0, 10.0, 3)
        x[21] = rng.uniform(60.0, 140.0)
        p = p0 * rng.uniform(0.8, 1.2, p0.size)
        p[13:16] = rng.uniform(-1.0, 1.0, 3)  # weight shares/factors, any value
        xs.append(x)
        ps.append(p)
    return xs, ps


@pytest.fixture(scope="module")
def lambdified(model):
    args = model.x_symbols + list(model.p)
    # cse=True: sympy's own CSE (canonical order) prints these ~4x faster than the bare
    # expressions; the generated module's CSE (order="none") and printer are a different path
    return {
        "rows": sp.lambdify(args, model.full(model.rows), "numpy", cse=True),
        "literal": sp.lambdify(args, model.full(model.literal_rows), "numpy", cse=True),
        "moments": sp.lambdify(args, model.full(model.moments), "numpy", cse=True),
        "nodes": sp.lambdify(model.q, [e for m in model.node_exprs for e in m], "numpy"),
    }


# ------------------------------------------------------------- generated code


def test_generated_module_imports_only_numpy_and_math():
    path = ROOT / "codegen" / "paper_triangular_2stage__paper.py"
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            names.add((node.module or "").split(".")[0])
    assert names == {"numpy", "math"}


def test_committed_module_is_current(topology):
    path = codegen.module_path(topology, "paper")
    assert codegen.check_module_text(path.read_text(), topology, "paper") is None


def test_module_constants(mod):
    assert mod.UNKNOWN_NAMES == PF.UNKNOWN_NAMES and mod.NX == 22 and len(mod.RESIDUAL_NAMES) == 22
    assert "phi_px" in mod.UNKNOWN_NAMES  # missing from Section 3.3's list
    assert mod.INPUT_NAMES == PF.INPUT_NAMES
    assert mod.NODE_NAMES[:3] == ("n01", "n02", "n03")
    assert mod.GENERAL_COORDINATE_NAMES[0] == "b13.theta_x"  # theta_01 is the joint at n01


def test_generated_vs_lambdify(robot, mod, lambdified):
    for x, p in zip(*random_points(robot), strict=True):
        args = list(x) + list(p)
        np.testing.assert_allclose(
            mod.residual(x, p), lambdified["rows"](*args), rtol=1e-10, atol=1e-9
        )
        np.testing.assert_allclose(
            mod.residual_literal(x, p), lambdified["literal"](*args), rtol=1e-10, atol=1e-9
        )
        np.testing.assert_allclose(
            mod.joint_moments(x, p).ravel(), lambdified["moments"](*args), rtol=1e-10, atol=1e-9
        )
        np.testing.assert_allclose(
            mod.node_positions(x[:18]).ravel(), lambdified["nodes"](*x[:18]), atol=1e-12
        )


def _fd(fun, v, h):
    cols = []
    for j in range(v.size):
        e = np.zeros_like(v)
        e[j] = h
        cols.append((fun(v + e) - fun(v - e)) / (2 * h))
    return np.array(cols).T


def test_jacobians_vs_central_differences(robot, mod):
    for x, p in zip(*random_points(robot, n=4, seed=11), strict=True):
        jx = mod.residual_D_unknowns(x, p)
        fd = _fd(lambda v, p=p: mod.residual(v, p), x, 1e-6)
        np.testing.assert_allclose(jx, fd, rtol=1e-6, atol=1e-5)
        jp = mod.residual_D_inputs(x, p)
        fd = _fd(lambda v, x=x: mod.residual(x, v), p, 1e-6)
        np.testing.assert_allclose(jp, fd, rtol=1e-6, atol=1e-5)
        r, jx2, jp2 = mod.residual_and_jacobians(x, p, True)
        np.testing.assert_array_equal(jx2, jx)
        np.testing.assert_array_equal(jp2, jp)
        # the literal system away from |T| = 0 (random points have every |T| > 0)
        assert np.min(np.linalg.norm(mod.joint_moments(x, p), axis=1)) > 1e-3
        jl = mod.residual_literal_D_unknowns(x, p)
        fd = _fd(lambda v, p=p: mod.residual_literal(v, p), x, 1e-6)
        np.testing.assert_allclose(jl, fd, rtol=1e-6, atol=1e-5)


def test_batched_forms_match_scalar(robot, mod):
    xs, ps = random_points(robot, n=5, seed=3)
    X, P = np.array(xs), np.array(ps)
    np.testing.assert_allclose(
        mod.residual_batch(X, P),
        [mod.residual(x, p) for x, p in zip(xs, ps, strict=True)],
        rtol=1e-12,
        atol=1e-12,
    )
    np.testing.assert_allclose(
        mod.residual_D_unknowns_batch(X, P),
        [mod.residual_D_unknowns(x, p) for x, p in zip(xs, ps, strict=True)],
        rtol=1e-12,
        atol=1e-10,
    )
    np.testing.assert_allclose(
        mod.residual_D_inputs_batch(X, P),
        [mod.residual_D_inputs(x, p) for x, p in zip(xs, ps, strict=True)],
        rtol=1e-12,
        atol=1e-10,
    )
    np.testing.assert_allclose(
        mod.residual_literal_batch(X, P),
        [mod.residual_literal(x, p) for x, p in zip(xs, ps, strict=True)],
        rtol=1e-12,
        atol=1e-10,
    )
    np.testing.assert_allclose(
        mod.node_positions_batch(X[:, :18]), [mod.node_positions(x[:18]) for x in xs], atol=1e-14
    )
    np.testing.assert_allclose(
        mod.cable_lengths_batch(X[:, :18]), [mod.cable_lengths(x[:18]) for x in xs], atol=1e-14
    )


def test_same_kinematics_as_general_formulation(robot, mod, general):
    """Feeding the general equilibrium's coordinates gives the same nodes."""
    x = robot.x_from_result(general)
    pos = mod.node_positions(x[:18])
    for i, n in enumerate(mod.NODE_NAMES):
        np.testing.assert_allclose(pos[i], general.nodes[n], atol=1e-12)


def test_general_equilibrium_solves_the_paper_equations_with_its_loads(robot, mod, general):
    """With the general model's lumping the paper's 22 equations hold at its equilibrium."""
    x = robot.x_from_result(general)
    p = robot.input_vector(PF.GENERAL_LUMPING)
    assert np.max(np.abs(mod.residual(x, p) * robot.scale())) < 1e-7


def test_rejects_other_topologies(topology):
    import dataclasses

    bad = dataclasses.replace(topology, cables=topology.cables[:-1])
    with pytest.raises(PrismgenError, match="formulation 'paper'"):
        PF.build_model(bad)


# ------------------------------------------------------------------- solving


def test_solve_from_table2_guess_converges(robot, solved):
    assert solved.converged, solved.reason
    assert solved.iterations <= 12 and solved.method == "newton"
    assert solved.residual_norm < 1e-8
    assert solved.stability is None and "stability not assessed" in solved.reason
    assert solved.slack == []
    # the posture (pinned; the general model's is plate z 1.5964 m, phi_z -0.3805 rad)
    c = solved.coordinates
    assert c["plate.z"] == pytest.approx(1.59659, abs=2e-5)
    assert c["plate.phi_z"] == pytest.approx(-0.38067, abs=2e-4)
    assert solved.nodes["n11"][2] == pytest.approx(0.92030, abs=1e-4)
    assert solved.nodes["n1a"][2] == pytest.approx(0.68712, abs=1e-4)
    assert solved.cables["s"].tension_n == pytest.approx(93.747, abs=0.01)
    assert solved.bars["b21"].force_n == pytest.approx(167.200, abs=0.01)
    # CE2 follows from CE4 (same gravity term): it holds at the solution
    assert max(robot.ce2_moments(solved).values()) < 1e-8
    # the 22 x 22 Jacobian is regular at the solution
    jac = robot.module.residual_D_unknowns(solved.x, solved.p) * robot.scale()[:, None]
    assert np.linalg.cond(jac) < 1e6


def test_result_structure(robot, solved):
    assert len(solved.nodes) == 12 and all(v.shape == (3,) for v in solved.nodes.values())
    assert set(solved.cables) == {"a1", "a2", "a3", "p1", "p2", "p3", "s"}
    assert solved.cables["s"].law == "length"
    assert solved.cables["s"].length_m == pytest.approx(1.758, abs=1e-9)
    assert solved.cables["a1"].tension_n == 65.0 and solved.cables["p3"].tension_n == 90.0
    assert solved.bars["b22"].nodes == ("n22", "n1a")
    assert solved.bars["b22"].force_n == solved.x[PF.UNKNOWN_NAMES.index("f22")]
    pc = robot.paper_coordinates(solved)
    assert pc["u_pz"] == solved.coordinates["plate.z"]
    assert pc["theta_02x"] == solved.coordinates["b11.theta_x"]
    assert solved.to_json()["converged"] is True


def test_robot_load_dispatches_to_paper_formulation():
    r = load(str(PAPER), formulation="paper", regenerate=False)
    assert isinstance(r, PR.PaperRobot)


def test_overrides(robot, solved):
    res = robot.solve(overrides={"a1.tension": 66.0})
    assert res.converged and res.cables["a1"].tension_n == 66.0
    assert np.linalg.norm(res.nodes["n21"] - solved.nodes["n21"]) > 1e-3
    warm = robot.solve(overrides={"a1.tension": 66.0}, guess=solved)
    assert warm.converged
    np.testing.assert_allclose(warm.x, res.x, atol=1e-7)
    assert robot.solve(overrides={"s.length": 1.76}).converged
    assert robot.solve(overrides={"gravity": 9.80665, "m_n": 0.12}).converged
    assert robot.input_vector({"gravity": "0,0,-1"})[2] == -1.0
    assert robot.input_vector({"a1.law": "tension"})[6] == 65.0
    with pytest.raises(SolverInputError):
        robot.input_vector({"a1.law": "length"})
    with pytest.raises(SolverInputError):
        robot.input_vector({"s.tension": 100})
    with pytest.raises(SolverInputError):
        robot.input_vector({"a1.tension": "lots"})


def test_eq16_guess(robot):
    f = robot.eq16(robot.input_vector())
    assert f == pytest.approx([65 + 90 + (0.86 / 3 + 0.18 + 0.1) * 9.80665] * 3)


# ------------------------------------------------- the two formulations compared


def test_paper_vs_general_postures(robot, solved, general):
    """Eq. 15 as printed omits 3 x m_L/2 of plate load: 0.58 mm at most (measured)."""
    d = np.array([np.linalg.norm(solved.nodes[n] - general.nodes[n]) for n in general.nodes])
    assert 0.4e-3 < d.max() < 0.7e-3
    # with the general model's loads the two agree to solver precision
    same = robot.solve(overrides=PF.GENERAL_LUMPING)
    d = np.array([np.linalg.norm(same.nodes[n] - general.nodes[n]) for n in general.nodes])
    assert same.converged and d.max() < 1e-9
    assert same.cables["s"].tension_n == pytest.approx(general.cables["s"].tension_n, abs=1e-6)
    for b in general.bars:  # mid-bar axial forces agree, top (f2x) and bottom bars
        assert same.bars[b].force_n == pytest.approx(general.bars[b].force_n, abs=1e-6)


def test_ce4_as_printed(robot, general):
    """Eqs. 19-21's -(m_n + m_L) g: solvable, ~10 mm from the general posture, CE2 fails."""
    res = robot.solve(overrides=PF.CE4_AS_PRINTED)
    assert res.converged
    d = np.array([np.linalg.norm(res.nodes[n] - general.nodes[n]) for n in general.nodes])
    assert 9e-3 < d.max() < 12e-3
    m = robot.ce2_moments(res)
    assert min(m["T21"], m["T22"], m["T23"]) > 1.0  # N m: CE2 contradicts printed CE4


def test_literal_system(robot, mod, solved):
    """c1..c22 as printed: norms give a singular Jacobian, CE4's gravity leaves no root."""
    lit = mod.residual_literal(solved.x, solved.p)
    assert np.max(np.abs(lit[:6])) < 1e-8  # |T| = 0 holds at the solution
    gz = -9.80665
    # printed CE4 differs by (2 m_n + 3/2 m_L) g in z at each tip
    np.testing.assert_allclose(lit[[11, 14, 17]], -(0.2 + 0.27) * gz * np.ones(3), rtol=1e-9)
    jl = mod.residual_literal_D_unknowns(solved.x, solved.p)
    sv = np.linalg.svd(jl, compute_uv=False)
    assert sv[-1] < 1e-9 * sv[0]
    res = robot.solve(literal=True)
    assert not res.converged and res.reason


def test_asymmetric_inputs_agree_with_general_under_its_loads(robot, general, topology):
    """a1 = 70 N: same loads -> same equilibrium; Eq. 15's missing 2.6 N moves it ~4 cm."""
    gen = Robot.from_topology(topology, actuation="tension").solve(
        overrides={"a1.tension": 70.0}, guess=general
    )
    assert gen.converged
    same = robot.solve(overrides={"a1.tension": 70.0, **PF.GENERAL_LUMPING}, guess=gen)
    assert same.converged
    d = max(np.linalg.norm(same.nodes[n] - gen.nodes[n]) for n in gen.nodes)
    assert d < 1e-8
    printed = robot.solve(overrides={"a1.tension": 70.0}, guess=same)
    assert printed.converged
    d = max(np.linalg.norm(printed.nodes[n] - gen.nodes[n]) for n in gen.nodes)
    assert 0.03 < d < 0.06  # measured 43 mm: the near-mechanism amplifies the load difference


def test_cache_detects_edits_and_stale_topology(topology, tmp_path):
    import dataclasses

    text = codegen.module_path(topology, "paper").read_text()
    edited = text.replace("NQ = len(COORDINATE_NAMES)", "NQ = 17", 1)
    assert "edited by hand" in codegen.check_module_text(edited, topology, "paper")
    other = dataclasses.replace(topology, source_sha256="0" * 64)
    assert "stale" in codegen.check_module_text(text, other, "paper")
    assert "formulation" in codegen.check_module_text(text, topology, "general")
    codegen.module_path(topology, "paper", tmp_path).write_text(edited)
    with pytest.raises(PrismgenError, match="edited by hand"):
        codegen.load_generated(topology, "paper", regenerate=False, directory=tmp_path)


def test_one_load_for_both_formulations():
    """api.load returns a Robot or a PaperRobot, both offering RobotLike."""
    general = load(str(PAPER), regenerate=False)
    paper = load(str(PAPER), formulation="paper", regenerate=False)
    assert isinstance(general, Robot) and isinstance(paper, PR.PaperRobot)
    for robot in (general, paper):
        for name in ("formulation", "options", "topology", "module", "solve", "top_plate"):
            assert hasattr(robot, name), (robot, name)
        assert robot.formulation in ("general", "paper")
    with pytest.raises(SolverInputError):
        load(str(PAPER), formulation="nonsense")
