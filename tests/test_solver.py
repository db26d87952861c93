"""Solver checks against closed forms, round trips and honest failures."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.cli.app import main
from prismgen.formfind.families import prism
from prismgen.model.loader import load_topology_text
from prismgen.model.registry import shipped_topology_paths

PAPER = "topologies/paper_triangular_2stage.yaml"
RIG = {
    "a1.law": "length",
    "a2.law": "length",
    "a3.law": "length",
    "p1.law": "spring",
    "p2.law": "spring",
    "p3.law": "spring",
}


@pytest.fixture(scope="module")
def paper():
    """The paper's model: every wire tension-controlled (the file's own actuation is the
    rig's; tests/test_actuation.py checks that one)."""
    return Robot.load(PAPER, actuation="tension")


@pytest.fixture(scope="module")
def paper_eq(paper):
    res = paper.solve()
    assert res.converged, res.reason
    return res


def _snelson_twists(res, p):
    """Angle of tip i relative to the base node its vertical cable goes to (n0{i-1})."""
    omega = 2 * math.pi / p
    out = []
    for i in range(1, p + 1):
        tip = res.nodes[f"n1{i}" if p <= 9 else f"n1_{i}"]
        base_angle = (i - 2) * omega
        a = math.atan2(tip[1], tip[0]) - base_angle
        out.append((a + math.pi) % (2 * math.pi) - math.pi)
    return np.array(out)


@pytest.mark.parametrize("p", [3, 4, 5, 6, 8])
def test_snelson_prism_settles_at_kenner_twist(p):
    topo = prism(p, 1, pattern="snelson")
    robot = Robot.from_topology(topo)
    omega = 2 * math.pi / p
    radius = math.hypot(*topo.body("base").nodes["n01"][:2])
    for offset in (-0.3, 0.0, 0.25):
        # start each solve from a symmetric prism with a different bar twist
        twist = -(math.pi / 2 + math.pi / p) + offset
        guess = {}
        for i in range(1, p + 1):
            a = (i - 1) * omega + twist
            chord = 2 * radius * abs(math.sin(twist / 2))
            h = math.sqrt(1.0 - chord**2)
            guess[f"n1{i}"] = (radius * math.cos(a), radius * math.sin(a), h)
        t = robot.effective_topology({"gravity": 0})
        res = robot.solve(topology=dataclasses.replace(t, initial_nodes=guess))
        assert res.converged, res.reason
        np.testing.assert_allclose(
            np.abs(_snelson_twists(res, p)), math.pi / 2 - math.pi / p, atol=1e-8
        )
        assert res.stability.stable
        assert not res.slack


SINGLE_BAR = """
name: single_bar
gravity: [0.0, 0.0, -9.80665]
node_masses: {default: 0.1}
bodies:
  base:
    kind: fixed
    nodes:
      root: [0.0, 0.0, 0.0]
      anchor: [0.6, 0.0, 0.0]
bars:
  bar: {ends: [root, tip], length: 1.0, mass: 0.18, zero_direction: down}
cables:
  c: {route: [tip, anchor], law: length, length: 0.9}
initial_guess:
  nodes:
    tip: [0.3, 0.1, -0.9]
"""


def test_single_bar_on_a_joint_under_gravity():
    """A bar hanging from a universal joint, its tip held by a fixed-length cable.

    Closed form: the tip lies on the circle |tip| = l, |tip - A| = L_c and gravity puts
    it at the circle's lowest point; the tension follows from the moment about the joint.
    """
    robot = Robot.from_topology(load_topology_text(SINGLE_BAR))
    res = robot.solve()
    assert res.converged, res.reason
    l, lc, a = 1.0, 0.9, 0.6
    x_t = (l**2 - lc**2 + a**2) / (2 * a)
    rho = math.sqrt(l**2 - x_t**2)
    tip = np.array([x_t, 0.0, -rho])
    np.testing.assert_allclose(res.nodes["tip"], tip, atol=1e-9)
    g = 9.80665
    # moment about the joint (y component): gravity at the tip (node) and mid-bar, cable at tip
    w_tip, w_bar = 0.1 * g, 0.18 * g
    u = (np.array([a, 0, 0]) - tip) / lc
    m_grav = tip[2] * 0 - tip[0] * (-w_tip) - 0.5 * tip[0] * (-w_bar)  # r_z F_x - r_x F_z
    m_cable_per_t = tip[2] * u[0] - tip[0] * u[2]
    tension = -m_grav / m_cable_per_t
    assert res.cables["c"].tension_n == pytest.approx(tension, rel=1e-9)
    assert res.stability.stable


def _rot120(v):
    c, s = math.cos(-2 * math.pi / 3), math.sin(-2 * math.pi / 3)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]])


def test_symmetric_robot_stays_symmetric(paper_eq):
    # rotation by -120 deg maps the paper robot onto itself with this node permutation
    perm = {
        "n01": "n02",
        "n02": "n03",
        "n03": "n01",
        "n11": "n12",
        "n12": "n13",
        "n13": "n11",
        "n21": "n23",
        "n23": "n22",
        "n22": "n21",
        "n1a": "n1b",
        "n1b": "n1c",
        "n1c": "n1a",
    }
    for a, b in perm.items():
        np.testing.assert_allclose(_rot120(paper_eq.nodes[a]), paper_eq.nodes[b], atol=1e-8)
    t = [paper_eq.cables[c].length_m for c in ("a1", "a2", "a3")]
    assert max(t) - min(t) < 1e-8


def test_paper_robot_stability_depends_on_actuation(paper, paper_eq):
    """Tension-controlled (the paper's model): unstable. Position-held with springs (the rig): stable."""
    assert not paper_eq.stability.stable
    assert paper_eq.stability.min_eigenvalue < 0
    rig = paper.solve(RIG, guess=paper_eq)
    assert rig.converged
    np.testing.assert_allclose(rig.nodes["n21"], paper_eq.nodes["n21"], atol=1e-8)
    assert rig.stability.stable and rig.stability.min_eigenvalue > 0


def test_equilibrium_is_stationary_for_the_energy(paper, paper_eq):
    """Independent check: the Lagrangian, built here from node positions only (tension x
    length + weight x height, the saddle's tension as its multiplier), is stationary."""
    mod, topo, res = paper.module, paper.topology, paper_eq
    g = 9.80665
    names = list(mod.NODE_NAMES)
    tension = {c: res.cables[c].tension_n for c in mod.CABLE_NAMES}

    def lagrangian(q):
        pos = dict(zip(names, mod.node_positions(q)))
        value = 0.0
        for cable in topo.cables:
            length = sum(np.linalg.norm(pos[a] - pos[b]) for a, b in cable.segments())
            value += tension[cable.name] * length
        for n in names:
            value += topo.node_mass(n) * g * pos[n][2]
        for bar in topo.bars:
            value += bar.mass_kg * g * 0.5 * (pos[bar.ends[0]][2] + pos[bar.ends[1]][2])
        plate = topo.body("plate")
        value += plate.mass_kg * g * q[mod.COORDINATE_NAMES.index("plate.z")]
        return value

    q = res.x[: mod.NQ]
    h = 1e-6
    grad = np.array(
        [(lagrangian(q + h * e) - lagrangian(q - h * e)) / (2 * h) for e in np.eye(mod.NQ)]
    )
    assert np.max(np.abs(grad)) < 1e-6
    # and the check has teeth: a perturbed posture is not stationary
    q2 = q.copy()
    q2[mod.COORDINATE_NAMES.index("plate.rot_z")] += 0.05
    grad2 = np.array(
        [(lagrangian(q2 + h * e) - lagrangian(q2 - h * e)) / (2 * h) for e in np.eye(mod.NQ)]
    )
    assert np.max(np.abs(grad2)) > 1e-2


def test_ik_round_trip_recovers_inputs(paper, paper_eq):
    rig = paper.solve(RIG, guess=paper_eq)
    moved = paper.solve(
        {
            **RIG,
            "a1.length": rig.inputs["a1.length"] - 0.004,
            "a2.length": rig.inputs["a2.length"] + 0.002,
        },
        guess=rig,
    )
    assert moved.converged
    # x, y and the twist: the targets the three actuators control well (see the next tests
    # for the height, which the held saddle makes nearly uncontrollable)
    target = {k: moved.coordinates[k] for k in ("plate.x", "plate.y", "plate.rot_z")}
    ik = paper.ik(target=target, overrides=RIG, guess=rig)
    assert ik.converged, ik.reason
    for k in ("a1.length", "a2.length", "a3.length"):
        assert ik.inputs[k] == pytest.approx(moved.inputs[k], abs=1e-8)
    assert not ik.ik["singular"]


def test_eq29_matches_nonlinear_inverse_to_first_order(paper, paper_eq):
    rig = paper.solve(RIG, guess=paper_eq)
    keys = ("plate.x", "plate.y", "plate.rot_z")
    u0 = np.array([rig.coordinates[k] for k in keys])
    direction = np.array([1.0, -0.5, 2.0])
    errs = []
    for h in (2e-3, 1e-3):
        lin = paper.differential_ik(rig, dict(zip(keys, h * direction)))
        ik = paper.ik(target=dict(zip(keys, u0 + h * direction)), overrides=RIG, guess=rig)
        assert ik.converged, ik.reason
        nl = {k: ik.inputs[k] - rig.inputs[k] for k in lin}
        errs.append(max(abs(lin[k] - nl[k]) for k in lin))
        assert errs[-1] < 0.05 * max(abs(v) for v in nl.values())
    # the linearization error shrinks quadratically with the step
    assert errs[1] < 0.35 * errs[0]


def test_tension_ik_of_plate_height_is_nearly_singular(paper, paper_eq):
    """With the saddle held, raising all active tensions mostly adds self-stress."""
    s = paper.sensitivity(
        paper_eq, ["plate.x", "plate.y", "plate.z"], ["a1.tension", "a2.tension", "a3.tension"]
    )
    sv = np.linalg.svd(s, compute_uv=False)
    assert sv[-1] < 1e-3 * sv[0]


def test_unreachable_target_is_reported(paper, paper_eq):
    ik = paper.ik(target=(0.0, 0.0, 2.5), overrides=RIG, guess=paper.solve(RIG, guess=paper_eq))
    assert not ik.converged
    assert "unreachable" in ik.reason


def test_contradictory_inputs_do_not_converge(paper):
    res = paper.solve({"s.length": 20.0})  # a saddle loop longer than the tips can span
    assert not res.converged
    assert res.reason
    assert res.stability is None


def test_iteration_limit_is_reported(paper):
    robot = Robot(paper.topology, paper.module)
    robot.options = dataclasses.replace(robot.options, max_iter=1, lm_max_iter=1)
    res = robot.solve()
    assert not res.converged
    assert "limit" in res.reason or "stalled" in res.reason or "failed" in res.reason


def test_cli_solve_json_and_exit_codes(tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["solve", PAPER, "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    for key in (
        "converged",
        "iterations",
        "residual_norm",
        "reason",
        "nodes",
        "bars",
        "cables",
        "coordinates",
        "stability",
        "slack",
        "clearance",
    ):
        assert key in data
    assert set(data["stability"]) >= {"stable", "min_eigenvalue", "eigenvalues"}
    assert data["cables"]["s"]["law"] == "length"
    assert len(data["nodes"]["n21"]) == 3
    assert data["bars"]["b11"]["nodes"] == ["n02", "n11"]
    assert main(["solve", PAPER, "--set", "s.length=20"]) == 1
    assert main(["solve", PAPER, "--set", "a1.tension=abc"]) == 2
    assert main(["solve", PAPER, "--set", "nosuch.tension=3"]) == 2
    assert main(["solve", PAPER, "--set", "a1.law=rope"]) == 2
    err = capsys.readouterr().err
    assert "a1.law=rope" in err and "nosuch" in err


def test_cli_set_examples(tmp_path):
    out = tmp_path / "r.json"
    args = [
        "solve",
        PAPER,
        "--json",
        str(out),
        "--set",
        "a1.law=length",
        "--set",
        "a1.length=1.67",
        "--set",
        "p1.law=spring",
        "--set",
        "p1.stiffness=1800",
        "--set",
        "p1.rest_length=1.58",
    ]
    rc = main(args)
    data = json.loads(out.read_text())
    assert data["cables"]["a1"]["law"] == "length"
    assert data["cables"]["a1"]["length"] == pytest.approx(1.67, abs=1e-9) or rc == 1
    assert data["cables"]["p1"]["law"] == "spring"


def test_motion_forward_and_inverse(tmp_path, paper):
    inputs = tmp_path / "in.csv"
    rows = ["time,a1.tension,a2.tension,a3.tension"]
    for k in range(6):
        t = 0.1 * k
        rows.append(
            f"{t},{65 + 0.5 * math.sin(t)},{65 + 0.5 * math.sin(t + 2.1)},{65 + 0.5 * math.sin(t + 4.2)}"
        )
    inputs.write_text("\n".join(rows) + "\n")
    out = tmp_path / "out.csv"
    assert (
        main(
            [
                "motion",
                PAPER,
                "--actuation",
                "tension",
                "--allow-unstable",  # the paper's model stands on unstable equilibria
                "--inputs",
                str(inputs),
                "-o",
                str(out),
                "--quiet",
            ]
        )
        == 0
    )
    lines = out.read_text().splitlines()
    header = lines[0].split(",")
    assert header[:4] == ["time", "a1.tension", "a2.tension", "a3.tension"]
    assert "plate.x" in header and "n21.z" in header and header[-2] == "converged"
    assert len(lines) == 7
    # inverse: the plate positions of the forward run as targets
    ix = [header.index(f"plate.{c}") for c in "xyz"]
    targets = tmp_path / "targets.csv"
    t_rows = ["time,x,y,z"] + [
        ",".join([ln.split(",")[0]] + [ln.split(",")[i] for i in ix]) for ln in lines[1:]
    ]
    targets.write_text("\n".join(t_rows) + "\n")
    out2 = tmp_path / "out2.csv"
    rc = main(
        [
            "motion",
            PAPER,
            "--targets",
            str(targets),
            "-o",
            str(out2),
            "--quiet",
        ]
    )
    assert rc == 0
    back = out2.read_text().splitlines()
    assert len(back) == 7
    # the plate reaches the forward run's positions (the tensions need not come back: under
    # tension control a common tension change moves the plate hardly at all, see ik notes)
    h2 = back[0].split(",")
    for fwd, inv in zip(lines[1:], back[1:]):
        f, b = fwd.split(","), inv.split(",")
        for c in "xyz":
            name = f"plate.{c}"
            assert float(b[h2.index(name)]) == pytest.approx(float(f[header.index(name)]), abs=1e-7)


def test_motion_bad_csv_is_a_clear_error(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("time,a1.tension\n0,65\n0.1,sixty\n")
    assert (
        main(
            [
                "motion",
                PAPER,
                "--actuation",
                "tension",
                "--inputs",
                str(bad),
                "-o",
                str(tmp_path / "o.csv"),
            ]
        )
        == 2
    )
    assert "bad.csv:3" in capsys.readouterr().err


@pytest.mark.parametrize("path", shipped_topology_paths(), ids=lambda p: p.stem)
def test_every_shipped_topology_solves_from_its_default_guess(path):
    robot = Robot.load(path)
    res = robot.solve()
    assert res.converged, res.reason
    again = robot.solve()
    np.testing.assert_array_equal(res.x, again.x)  # deterministic
    assert all(np.all(np.isfinite(v)) for v in res.nodes.values())


def test_statically_indeterminate_bar_forces_are_reported_not_invented():
    """Four bars between two plates: the posture is determined, the bar forces are not
    (one self-stress). Newton alone returns forces of arbitrary size; the result keeps the
    minimum-norm forces, says so, and they are the symmetric ones."""
    robot = Robot.load("topologies/prism_p4_l1_plate.yaml")
    res = robot.solve()
    assert res.converged
    assert "statically indeterminate" in res.reason
    forces = [b.force_n for b in res.bars.values()]
    assert max(forces) - min(forces) < 1e-6 * max(abs(f) for f in forces)
    assert 10.0 < forces[0] < 500.0
    assert np.max(np.abs(robot.module.residual(res.x, res.p))) < 1e-7
    assert res.stability.stable
    # a determinate single stage (three bars) is not flagged
    assert "indeterminate" not in Robot.load("topologies/prism_p3_l1_plate.yaml").solve().reason


def test_set_bar_length_regenerates_for_the_changed_geometry(tmp_path, monkeypatch):
    monkeypatch.setenv("PRISMGEN_CODEGEN_DIR", str(tmp_path))
    robot = Robot.load("topologies/snelson_p4.yaml")
    changed, rest = robot.with_geometry({"b11.length": "1.1", "gravity": "0"})
    assert rest == {"gravity": "0"} and changed is not robot
    res = changed.solve(rest)
    assert res.converged
    length = np.linalg.norm(res.nodes["n11"] - res.nodes["n01"])
    assert length == pytest.approx(1.1, abs=1e-12)
    assert robot.with_geometry({"a1.tension": 3})[0] is robot
    with pytest.raises(Exception, match="positive"):
        robot.with_geometry({"b11.length": "-1"})


def _scaled_norm(robot, res):
    from prismgen.statics import solver as S

    mod = robot.module
    return float(np.max(np.abs(mod.residual(res.x, res.p) * S.row_scale(mod, res.p))))


@pytest.mark.parametrize(
    "over",
    [{"a1.tension": 65.1}, {"a1.tension": 66.0}, {"s.length": 1.70}, {"a2.tension": 64.5}],
    ids=["a1+0.1N", "a1+1N", "saddle-58mm", "a2-0.5N"],
)
def test_warm_solve_is_the_cold_solves_equilibrium(paper, paper_eq, over):
    """Chord steps and the Jacobian predictor change the path, not the answer: the warm
    result's residual is re-checked here and its posture equals a cold solve's."""
    warm = paper.solve(over, guess=paper_eq)
    cold = paper.solve(over)
    assert warm.converged and cold.converged
    assert _scaled_norm(paper, warm) < paper.options.tol
    assert warm.residual_norm == pytest.approx(_scaled_norm(paper, warm), rel=1e-6, abs=1e-12)
    assert np.max(np.abs(warm.x[:18] - cold.x[:18])) < 1e-7
    # the Jacobian kept with the result (and used for its stability report) is the
    # derivative at the answer, not at an iterate before it: central differences there
    mod, h = paper.module, 1e-6
    fd = np.column_stack(
        [
            (mod.residual(warm.x + h * e, warm.p) - mod.residual(warm.x - h * e, warm.p)) / (2 * h)
            for e in np.eye(mod.NX)
        ]
    )
    np.testing.assert_allclose(warm.jacobian, fd, atol=2e-4)
    assert warm.stability is not None


@pytest.mark.parametrize("bad", ["zeros", "identity", "far"])
def test_warm_solve_survives_a_useless_predictor_jacobian(paper, paper_eq, bad):
    """A singular, meaningless or distant Jacobian as the predictor costs steps, not the answer."""
    over = {"a1.tension": 65.5}
    ref = paper.solve(over, guess=paper_eq)
    nx = paper.module.NX
    if bad == "zeros":
        jac = np.zeros((nx, nx))
    elif bad == "identity":
        jac = np.eye(nx)
    else:
        far = paper.solve({"a1.tension": 60.0, "a2.tension": 60.0, "a3.tension": 60.0})
        assert far.converged
        jac = far.jacobian
    guess = dataclasses.replace(paper_eq, predictor_jacobian=jac, jacobian=None)
    res = paper.solve(over, guess=guess)
    assert res.converged, res.reason
    assert _scaled_norm(paper, res) < paper.options.tol
    assert np.max(np.abs(res.x[:18] - ref.x[:18])) < 1e-7


def test_result_kinematics_are_computed_on_demand_and_match_the_module(
    paper, paper_eq, monkeypatch
):
    mod = paper.module
    calls = []
    real = mod.node_positions_and_cable_lengths

    def spy(q):
        calls.append(1)
        return real(q)

    monkeypatch.setattr(mod, "node_positions_and_cable_lengths", spy)
    res = paper.solve({"a1.tension": 65.2}, guess=paper_eq, stability=False)
    assert res.converged and not calls  # nothing computed yet
    x_solved = res.x.copy()
    res.x[:] = 0.0  # changing the result's arrays does not change what is computed later
    res.p[:] = 0.0
    pos = real(x_solved[: mod.NQ])[0]
    assert np.array_equal(res.nodes["n21"], pos[mod.NODE_NAMES.index("n21")])
    res.cables, res.nodes, res.to_json()
    assert len(calls) == 1  # computed once
    res.x[:] = x_solved
    q = res.x[: mod.NQ]
    pos = mod.node_positions(q)
    for i, name in enumerate(mod.NODE_NAMES):
        np.testing.assert_allclose(res.nodes[name], pos[i], atol=1e-15)
    lengths = mod.cable_lengths(q)
    for i, name in enumerate(mod.CABLE_NAMES):
        assert res.cables[name].length_m == pytest.approx(lengths[i], abs=1e-15)
        assert res.cables[name].tension_n == res.x[mod.NQ + mod.NB + i]
    assert res.to_json()["nodes"]["n21"] == [float(v) for v in pos[mod.NODE_NAMES.index("n21")]]


@pytest.mark.parametrize("actuation", ["tension", "rig"])
def test_ik_reports_the_sensitivity_at_the_solution(paper, paper_eq, actuation):
    """Every IK result's singular values are those of d(targets)/d(inputs) at its own
    posture (recomputed here from scratch), also in warm-started motion steps that end
    with chord steps; in the near-singular tension case an iterate's are far off."""
    over = RIG if actuation == "rig" else {}
    start = paper.solve(over, guess=paper_eq) if over else paper_eq
    u0 = start.plate_position("plate")
    rows = [
        {"x": u0[0] + 1e-3 * math.sin(k / 5), "y": u0[1] + 1e-3 * (1 - math.cos(k / 5)), "z": u0[2]}
        for k in range(12)
    ]
    results = paper.motion(rows, "inverse", overrides=over)
    assert all(r.converged for r in results)
    for res in results[1::3] + [paper.ik(rows[-1], overrides=over, guess=start)]:
        exact = np.linalg.svd(
            paper.sensitivity(res, list(res.ik["targets"]), res.ik["free_inputs"]),
            compute_uv=False,
        )
        np.testing.assert_allclose(res.ik["singular_values"], exact, rtol=1e-8)


def test_result_has_the_shape_of_scipys_optimize_result(paper, paper_eq):
    """x, success/converged, an exit-code status, message, nit, nfev; the certificate and
    stability as fields; no callables among the constructor's fields."""
    import dataclasses

    from prismgen.errors import EXIT_INFEASIBLE, EXIT_NOT_CONVERGED, EXIT_OK

    res = paper_eq
    assert res.success is res.converged is True
    # the paper's tension-controlled equilibrium is unstable: a posture the robot cannot hold
    assert res.stability.stable is False and res.status == EXIT_INFEASIBLE
    assert res.status_allowing(unstable=True) == EXIT_OK
    assert res.message == res.reason and res.nit == res.iterations
    assert res.nfev >= res.nit > 0
    assert res.certificate.passed and res.stability is not None
    for f in dataclasses.fields(res):
        assert not callable(getattr(res, f.name)) or f.name == "model", f.name
    data = res.to_json()
    assert data["status"] == EXIT_INFEASIBLE and data["nfev"] == res.nfev
    failed = paper.solve({"s.length": 20})
    assert not failed.success and failed.status == EXIT_NOT_CONVERGED
    pushing = dataclasses.replace(res, pushing=["a1"])
    assert pushing.status == EXIT_INFEASIBLE and not pushing.feasible
    assert pushing.nodes.keys() == res.nodes.keys()  # the views, computed again by its model
