"""MuJoCo bridge: MJCF export, `prismgen simulate`, and the checks against prismgen's statics.

The statics checks (docs/dynamics.md): for every shipped topology (the paper robot with the
rig actuation) MuJoCo settles where prismgen's solve of the same model says, to 0.01 mm and
0.01 N; a stable equilibrium perturbed by 1 mm returns; the paper robot under tension control
leaves its equilibrium along the modes prismgen's stability report calls unstable.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.cli import app as cli
from prismgen.model.loader import load_topology, load_topology_text
from prismgen.model.overrides import rig_actuation
from prismgen.model.registry import shipped_topology_paths
from prismgen.model.rotations import rot_x, rot_y
from prismgen.sim import dynamics as D
from prismgen.sim.mjcf import MjcfOptions, build_mjcf, cable_models, robot_mjcf

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "topologies" / "paper_triangular_2stage.yaml")
RIG = rig_actuation(load_topology(PAPER))  # actives held, passives springs
SHIPPED = sorted(shipped_topology_paths(), key=lambda p: p.stem)
NODE_TOL_M = 1e-5  # 0.01 mm
TENSION_TOL_N = 0.01

MIXED = """
name: mixed_joints
bodies:
  base:
    kind: fixed
    euler_xyz: [0.1, -0.2, 0.3]
    position: [0.0, 0.0, 0.05]
    nodes:
      n01: [0.3, 0.0, 0.0]
      n02: [-0.15, -0.26, 0.0]
      n03: [-0.15, 0.26, 0.0]
bars:
  b1: {ends: [n01, t1], length: 1.0, mass: 0.2}
  b2: {ends: [t1, t2], length: 0.8, mass: 0.1, zero_direction: down}
  b3: {ends: [n02, t3], length: 0.9, mass: 0.15, joints: [ball, free], diameter: 0.03}
  b4: {ends: [f1, f2], length: 0.7, mass: 0.12, joints: [free, free]}
cables:
  c1: {route: [t2, n03], law: spring, stiffness: 500.0, rest_length: 0.5}
  c2: {route: [t3, f1, n03], law: tension, tension: 10.0}
  c3: {route: [f2, n01], law: length, length: 0.8}
  c4: {route: [t1, n02, t3], law: spring, stiffness: 800.0, rest_length: 0.6}
  c5: {route: [f2, t2], law: tension, tension: 5.0}
  c6: {route: [n03, t1, f1], law: length, length: 1.9}
inputs: [c4.rest_length, c3.length]
"""


def _case(path: Path) -> tuple[Robot, dict]:
    return Robot.load(path, actuation="tension"), (
        RIG if path.stem == "paper_triangular_2stage" else {}
    )


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _mixed_posture(topo):
    """Node positions consistent with the mixed topology's bar lengths (not an equilibrium)."""
    from prismgen.io.export import body_node_positions

    nodes = body_node_positions(topo.body("base"))
    nodes["t1"] = nodes["n01"] + 1.0 * _unit([0.2, -0.1, 1.0])
    nodes["t2"] = nodes["t1"] + 0.8 * _unit([-0.5, 0.4, -0.3])
    nodes["t3"] = nodes["n02"] + 0.9 * _unit([0.3, 0.5, 0.8])
    nodes["f1"] = np.array([0.1, 0.2, 0.6])
    nodes["f2"] = nodes["f1"] + 0.7 * _unit([0.6, -0.2, 0.4])
    return nodes


# ----------------------------------------------------------------------- the export


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_export_loads_with_sites_tendons_and_the_posture(path, tmp_path, capsys):
    """`prismgen export --format mjcf` writes a file MuJoCo loads, standing in the posture."""
    robot, over = _case(path)
    out = tmp_path / "robot.xml"
    args = ["export", str(path), "--format", "mjcf", "-o", str(out)]
    args += [f"--set={k}={v}" for k, v in over.items()]
    assert cli.main(args) == 0
    assert capsys.readouterr().out.strip() == str(out)
    model = mujoco.MjModel.from_xml_path(str(out))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    topo = robot.effective_topology(over)
    _, posture = D.model_equilibrium(robot, topo, MjcfOptions())
    for node in topo.node_names():  # a site per node, named by the node, in the posture
        assert np.allclose(data.site(node).xpos, posture.nodes[node], atol=1e-9), node
    for cable in topo.cables:  # a tendon per cable through its route
        assert data.tendon(cable.name).length == pytest.approx(
            posture.cables[cable.name].length_m, abs=1e-9
        )
    total = sum(b.mass_kg for b in topo.bars) + sum(b.mass_kg for b in topo.free_plates())
    total += sum(topo.node_mass(n) for n in topo.node_names() if n not in _fixed_nodes(topo))
    assert sum(model.body_mass) == pytest.approx(total, rel=1e-9)


def _tendon_jacobian(model, data) -> np.ndarray:
    """Dense dL/dq of every tendon (MuJoCo >= 3.6 stores it sparse, with the pattern in
    the model)."""
    if np.ndim(data.ten_J) == 2:
        return np.array(data.ten_J)
    dense = np.zeros((model.ntendon, model.nv))
    mujoco.mju_sparse2dense(
        dense, data.ten_J, model.ten_J_rownnz, model.ten_J_rowadr, model.ten_J_colind
    )
    return dense


def _fixed_nodes(topo) -> set[str]:
    return {n for b in topo.bodies if b.kind == "fixed" for n in b.nodes}


def test_export_refuses_motion_and_other_units(tmp_path, capsys):
    out = tmp_path / "r.xml"
    assert cli.main(["export", PAPER, "-o", str(out), "--units", "mm"]) == 2
    assert "metres" in capsys.readouterr().err
    assert not out.exists()


def test_universal_joint_axes_are_prismgen_coordinates():
    """Hinge values theta_x, theta_y put the tip at root + R_parent Rx Ry (0, 0, +-l)."""
    robot = Robot.load(PAPER, actuation="tension")
    res = robot.solve()
    mj = robot_mjcf(robot, res)
    model = mj.compile()
    data = mujoco.MjData(model)
    rng = np.random.default_rng(3)
    plate = model.body("plate").id
    for bar in robot.topology.bars:
        jx, jy = model.joint(f"{bar.name}.theta_x"), model.joint(f"{bar.name}.theta_y")
        for _ in range(3):
            mujoco.mj_resetData(model, data)
            tx, ty = rng.uniform(-0.6, 0.6, 2)
            data.qpos[jx.qposadr[0]] = tx
            data.qpos[jy.qposadr[0]] = ty
            mujoco.mj_kinematics(model, data)
            root, tip = bar.ends
            parent = data.xmat[plate].reshape(3, 3) if bar.stage == 2 else np.eye(3)
            sign = 1 if bar.zero_direction == "up" else -1
            expect = data.site(root).xpos + parent @ rot_x(tx) @ rot_y(ty) @ [0, 0, sign * 1.0]
            assert np.allclose(data.site(tip).xpos, expect, atol=1e-12)


def test_ball_free_and_class2_bars_export_in_their_posture():
    """Ball ends and bars on another bar's tip get ball joints, free bars slides + ball;
    every site sits where the posture puts it, masses are the topology's."""
    topo = load_topology_text(MIXED, "mixed.yaml")
    nodes = _mixed_posture(topo)
    mj = build_mjcf(topo, nodes)
    model = mj.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    for n, xyz in nodes.items():
        assert np.allclose(data.site(n).xpos, xyz, atol=1e-12), n
    types = {model.joint(j).name: int(model.jnt_type[j]) for j in range(model.njnt)}
    ball, slide, hinge = (
        int(mujoco.mjtJoint.mjJNT_BALL),
        int(mujoco.mjtJoint.mjJNT_SLIDE),
        int(mujoco.mjtJoint.mjJNT_HINGE),
    )
    assert types == {
        "b1.theta_x": hinge,
        "b1.theta_y": hinge,
        "b2.ball": ball,
        "b3.ball": ball,
        "b4.x": slide,
        "b4.y": slide,
        "b4.z": slide,
        "b4.rotation": ball,
    }
    assert model.geom("b3").size[0] == pytest.approx(0.015)
    kinds = {n: c.kind for n, c in mj.cables.items()}
    assert kinds == {
        "c1": "spring",
        "c2": "motor",
        "c3": "servo",
        "c4": "spring_actuator",
        "c5": "motor",
        "c6": "inextensible",
    }
    # the node masses ride on the bar that owns the tip: b1 carries t1 (default node mass 0)
    assert model.body("b4").mass[0] == pytest.approx(0.12)


def test_spring_is_slack_below_its_rest_length_and_never_pushes():
    """springlength [0, L0]: no force when shorter than L0, a pull k (L - L0) when longer."""
    topo = load_topology_text(MIXED, "mixed.yaml")
    model = build_mjcf(topo, _mixed_posture(topo)).compile()
    data = mujoco.MjData(model)
    i = model.tendon("c1").id
    model.tendon_stiffness[:] = 0.0
    model.tendon_stiffness[i] = 500.0  # only c1's spring acts (at rest: no damping force)
    for rest in (5.0, 0.1):
        model.tendon_lengthspring[i] = [0.0, rest]
        mujoco.mj_forward(model, data)
        tension = 500.0 * max(0.0, data.ten_length[i] - rest)
        assert bool(tension == 0.0) == (rest == 5.0)
        jac = _tendon_jacobian(model, data)[i]
        assert np.allclose(data.qfrc_passive, -tension * jac, atol=1e-9)


def test_motor_control_is_the_tension():
    """gear -1: control T pulls the tendon with T (the generalized force is -T dL/dq)."""
    robot = Robot.load(PAPER, actuation="tension")
    mj = robot_mjcf(robot, robot.solve())
    model = mj.compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    a = model.actuator("a1").id
    t = model.tendon("a1").id
    data.ctrl[:] = 0.0
    data.ctrl[a] = 65.0
    mujoco.mj_forward(model, data)
    jac = _tendon_jacobian(model, data)[t]
    assert np.abs(jac).max() > 0.1
    assert np.allclose(data.qfrc_actuator, -65.0 * jac, atol=1e-9)


# ----------------------------------------------------------------------- statics checks


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_settle_agrees_with_solve(path):
    """MuJoCo settled from prismgen's equilibrium vs prismgen's solve of the same model."""
    robot, over = _case(path)
    a = D.settle_agreement(robot, over)
    assert a["settled"], a
    assert a["node_difference_m"] < NODE_TOL_M, a
    assert a["tension_difference_n"] < TENSION_TOL_N, a


@pytest.mark.parametrize("kp", [2e5, 1e6])
def test_compensated_servos_settle_where_solve_holds_the_lengths(kp):
    """Each servo's keyframe control is its held length less T / kp (the equilibrium's
    tension), so MuJoCo settles on the paper robot under the rig's actuation within 1 um and
    1e-3 N of `solve`'s perfectly held equilibrium, whatever the servo stiffness (without
    the compensation: 0.32 mm and 0.14 N at kp 1e6 N/m)."""
    robot = Robot.load(PAPER, actuation="tension")
    options = MjcfOptions(servo_kp_n_per_m=kp)
    agreement = D.settle_agreement(robot, RIG, options)
    assert agreement["servos"] == ["a1", "a2", "a3"]
    assert agreement["settled"], agreement
    assert agreement["held_node_difference_m"] < 1e-6, agreement
    assert agreement["held_tension_difference_n"] < 1e-3, agreement
    held = robot.solve(RIG)
    tensions = {name: c.tension_n for name, c in held.cables.items()}
    topo = robot.effective_topology(RIG)
    settled = agreement["settled_result"].cables
    for name, cm in cable_models(topo, options, tensions).items():
        if cm.kind == "servo":
            assert cm.ctrl == pytest.approx(held.cables[name].length_m - tensions[name] / kp)
            assert settled[name]["length"] == pytest.approx(held.cables[name].length_m, abs=1e-6)
    # the exported keyframe carries the compensated controls
    model = robot_mjcf(robot, held, options, topology=topo)
    key = model.xml.split('<key name="equilibrium" ctrl="', 1)[1].split('"', 1)[0]
    ctrl = dict(zip(model.actuators, (float(v) for v in key.split())))
    for name in ("a1", "a2", "a3"):
        assert ctrl[name] == pytest.approx(held.cables[name].length_m - tensions[name] / kp)


@pytest.mark.parametrize("name", ["paper_triangular_2stage", "snelson_p3", "prism_p3_l1_plate"])
def test_stable_equilibrium_perturbed_by_1mm_returns(name):
    path = next(p for p in SHIPPED if p.stem == name)
    robot, over = _case(path)
    r = D.perturbation_return(robot, over, displacement_m=1e-3)
    assert 0.9e-3 < r["perturbation_m"] < 1.5e-3
    assert r["settled"]
    assert r["node_difference_m"] < NODE_TOL_M
    assert r["statics_node_difference_m"] < NODE_TOL_M
    assert r["statics_tension_difference_n"] < TENSION_TOL_N


@pytest.mark.parametrize("variant", ["snelson_p3_l2", "snelson_p3_ball"])
def test_ball_joints_and_bars_on_bar_tips_settle_where_prismgen_says(variant):
    """Ball joints in an equilibrium: a two-stage Snelson tower (bars rooted on the first
    stage's tips) and the one-stage prism with ball joints at the base."""
    import dataclasses

    from prismgen.formfind.families import prism

    if variant == "snelson_p3_l2":
        topo = prism(3, 2, "snelson")
    else:
        topo = prism(3, 1, "snelson")
        bars = tuple(dataclasses.replace(b, joints=("ball", "free")) for b in topo.bars)
        topo = dataclasses.replace(topo, name=variant, bars=bars)
    robot = Robot.from_topology(topo)
    model = robot_mjcf(robot, robot.solve()).compile()
    balls = sorted(
        model.joint(j).name
        for j in range(model.njnt)
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_BALL
    )
    stage = "2" if variant.endswith("l2") else "1"
    assert balls == [f"b{stage}{i}.ball" for i in (1, 2, 3)]
    a = D.settle_agreement(robot)
    assert a["settled"]
    assert a["node_difference_m"] < NODE_TOL_M
    assert a["tension_difference_n"] < TENSION_TOL_N
    r = D.perturbation_return(robot, displacement_m=1e-3)
    assert r["settled"] and r["statics_node_difference_m"] < NODE_TOL_M


def test_unstable_equilibrium_leaves_along_the_reported_modes():
    """The paper robot under tension control (the file's own laws) is unstable; released
    from it, MuJoCo moves mostly within the span of the negative-eigenvalue modes."""
    robot = Robot.load(PAPER, actuation="tension")
    res = robot.solve()
    assert not res.stability.stable
    r = D.instability_directions(robot, leave_m=2e-3)
    n = len(r["unstable_eigenvalues"])
    assert n == sum(e < 0 for e in res.stability.eigenvalues) == 2
    assert np.allclose(r["recomputed_eigenvalues"], res.stability.eigenvalues, rtol=1e-6, atol=1e-9)
    assert r["left_m"] >= 2e-3
    assert r["fraction_in_unstable_span"] > 0.8
    assert r["fraction_in_unstable_span"] > r["fraction_in_softest_stable_span"] + 0.3


def test_tension_control_does_not_settle_on_the_unstable_equilibrium():
    robot = Robot.load(PAPER, actuation="tension")
    sim = D.Simulation.from_robot(robot)
    res = sim.settle(max_time_s=3.0)
    assert not res.converged
    assert "did not settle" in res.reason


def test_contact_when_asked_excludes_bars_that_share_a_node():
    robot = Robot.load(PAPER, actuation="tension")
    mj = robot_mjcf(robot, robot.solve(), MjcfOptions(contact=True))
    model = mj.compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    assert model.geom("b11").contype == 1 and model.geom("b11").conaffinity == 1
    assert data.ncon == 0  # in the equilibrium no bar touches another
    off = robot_mjcf(robot, robot.solve()).compile()
    assert off.geom("b11").contype == 0 and off.geom("b11").conaffinity == 0
    topo = load_topology_text(MIXED, "mixed.yaml")  # b1 and b2 share the node t1
    mixed = build_mjcf(topo, _mixed_posture(topo), options=MjcfOptions(contact=True)).compile()
    pairs = {
        tuple(sorted((mixed.body(int(a)).name, mixed.body(int(b)).name)))
        for a, b in zip(
            mixed.exclude_signature >> 16, mixed.exclude_signature & 0xFFFF, strict=True
        )
    }
    assert pairs == {("b1", "b2")}


# ----------------------------------------------------------------------- the CLI


def test_simulate_settle_json_has_the_shape_of_solve(tmp_path, capsys):
    out = tmp_path / "settled.json"
    args = ["simulate", PAPER, "--settle", "--json", str(out), "--quiet"]
    args += [f"--set={k}={v}" for k, v in RIG.items()]
    assert cli.main(args) == 0
    printed = capsys.readouterr()
    assert "settled" in printed.out
    assert printed.err == ""  # no progress bar off a terminal
    data = json.loads(out.read_text())
    assert data["converged"] is True
    robot = Robot.load(PAPER, actuation="tension")
    held = robot.solve(RIG)
    for node, xyz in data["nodes"].items():
        assert len(xyz) == 3 and np.linalg.norm(np.array(xyz) - held.nodes[node]) < 1e-3
    assert set(data["cables"]) == set(held.cables)
    for name, c in data["cables"].items():
        assert abs(c["tension"] - held.cables[name].tension_n) < 0.5


def test_simulate_inputs_writes_a_csv_that_follows_the_servo(tmp_path, capsys):
    robot = Robot.load(PAPER, actuation="tension")
    held = robot.solve(RIG)
    length = held.cables["a1"].length_m
    inputs = tmp_path / "in.csv"
    inputs.write_text(f"time,a1.length\n0,{length!r}\n0.1,{length - 0.001!r}\n")
    out = tmp_path / "out.csv"
    args = ["simulate", PAPER, "--inputs", str(inputs), "--duration", "0.2", "--every", "0.05"]
    args += ["-o", str(out)] + [f"--set={k}={v}" for k, v in RIG.items()]
    assert cli.main(args) == 0, capsys.readouterr().err
    rows = list(csv.DictReader(out.open()))
    assert [round(float(r["time"]), 6) for r in rows] == [0.0, 0.05, 0.1, 0.15, 0.2]
    assert float(rows[1]["a1.length"]) == pytest.approx(length - 0.0005, abs=1e-6)
    assert float(rows[-1]["a1.length"]) == pytest.approx(length - 0.001, abs=1e-12)
    assert {"n21.x", "n21.y", "n21.z", "s.tension", "a1.tension"} <= set(rows[0])
    # shortening a1 by 1 mm raises its tension (the servo pulls harder)
    assert float(rows[-1]["a1.tension"]) > float(rows[1]["a1.tension"]) + 1.0


@pytest.mark.parametrize(
    "extra, needle",
    [
        (["--settle", "--duration", "1"], "--duration is for --inputs"),
        (["--settle", "-o", "x.csv"], "-o/--output is for --inputs"),
        (["--inputs", "IN", "-o", "x.csv"], "needs --duration"),
        (["--inputs", "IN", "--duration", "1"], "needs -o"),
        (["--inputs", "IN", "--duration", "1", "-o", "x.csv", "--every", "2"], "longer than"),
        (["--settle", "--timestep", "0"], "--timestep"),
        (["--settle", "--servo-kp", "nan"], "--servo-kp"),
        (["--settle", "--damping-rate", "-1"], "--damping-rate"),
        (["--settle", "--json", "NOFOLDER/x.json"], "does not exist"),
        (["--inputs", "BAD", "--duration", "1", "-o", "x.csv"], "cannot be driven"),
    ],
)
def test_simulate_bad_input_exits_2_with_one_line(extra, needle, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "IN").write_text("time,a1.tension\n0,65\n1,66\n")
    (tmp_path / "BAD").write_text("time,a1.length\n0,1.6\n")  # a1 is tension-controlled
    assert cli.main(["simulate", PAPER, "--actuation", "tension", *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("prismgen: error:") and "\n" not in err and needle in err
    assert not (tmp_path / "x.csv").exists()


# ----------------------------------------------------------------------- the 35 s motion


def test_servo_motion_comparison_on_a_short_trajectory(tmp_path):
    """The dynamic-vs-quasi-static comparison on a short, slow trajectory (the 35 s one runs
    in benchmarks/check_dynamics.py): a slow, smooth motion (no velocity step at the start)
    stays close to quasi-static, a fast one does not."""
    slow = tmp_path / "slow.csv"
    fast = tmp_path / "fast.csv"
    lines_slow, lines_fast = ["t,a1.angle,a2.angle,a3.angle"], ["t,a1.angle,a2.angle,a3.angle"]
    for k in range(41):
        t = 0.1 * k
        s = 0.05 * (1 - math.cos(math.pi * t / 4.0))  # starts and ends at rest
        lines_slow.append(f"{t:.2f},{s:.6f},{-s:.6f},0")
        f = 0.05 * math.sin(2 * math.pi * t / 0.8)  # 1.25 Hz: above the softest mode
        lines_fast.append(f"{t:.2f},{f:.6f},{-f:.6f},0")
    slow.write_text("\n".join(lines_slow) + "\n")
    fast.write_text("\n".join(lines_fast) + "\n")
    a = D.servo_motion_comparison(str(slow), every_s=0.2)
    b = D.servo_motion_comparison(str(fast), every_s=0.2)
    assert a["quasi_static_converged"] == a["frames"] == 21
    assert a["max_node_difference_m"] < 0.1 * a["quasi_static_node_travel_m"]
    assert b["max_node_difference_m"] > 0.3 * b["quasi_static_node_travel_m"]
    assert (
        "quasi-static" in a["sentence"]
        and f"{a['max_node_difference_m'] * 1e3:.3g} mm" in (a["sentence"])
    )


def test_simulate_exit_1_when_it_does_not_settle_or_diverges(capsys):
    """Exit 1, one error line: the unstable paper robot does not settle; a time step far too
    large for a stiff servo diverges (MuJoCo resets the state; that is reported, not hidden)."""
    assert cli.main(["simulate", PAPER, "--settle", "--max-time", "1", "--quiet"]) == 1
    assert "NOT settled" in capsys.readouterr().out
    args = ["simulate", PAPER, "--settle", "--timestep", "0.01", "--servo-kp", "1e8"]
    assert cli.main([*args, "--set=a1.law=length"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("prismgen: error: the simulation diverged")


def test_natural_frequencies_of_the_rig_show_its_threefold_symmetry():
    """The rig model's lowest modes come in degenerate pairs (the robot's 3-fold symmetry
    makes its E-type modes double); the softest pair is well above the 35 s trajectory's
    0.1 Hz but close enough for inertia to show (docs/dynamics.md)."""
    f = D.natural_frequencies(Robot.load(PAPER, actuation="tension"), RIG)
    assert f[0] > 0.1
    assert f[1] == pytest.approx(f[0], rel=1e-3)
    assert f[2] > 2 * f[0]
