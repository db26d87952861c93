"""Friction at the pulleys everywhere the cable laws go (issue 22, item 7).

- the MJCF export: a tendon's frictionloss is the sum of its contacts' band half-widths at the
  exported posture (checked against the capstan's and the bearing's closed forms from the
  posture's own geometry), absent without friction and on a closed route; `export` and
  `simulate` take --friction and --set CABLE.mu;
- the batched solver refuses friction;
- the commands that cannot use friction refuse --friction (exit 2, saying why).
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.cli.app import main
from prismgen.errors import SolverInputError
from prismgen.model.friction import Friction
from prismgen.model.topology import Topology

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "topologies" / "paper_triangular_2stage.yaml")
MU = 0.1


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot.load(PAPER)


def with_friction(topology: Topology, friction: Friction) -> Topology:
    """Every cable with a contact given `friction`."""
    return dataclasses.replace(
        topology,
        cables=tuple(
            dataclasses.replace(c, friction=friction) if c.contacts() else c
            for c in topology.cables
        ),
    )


def wraps(cable, nodes) -> list[float]:
    """Each contact's wrap angle, arccos(-u_prev . u_next), from the posture's nodes."""
    out = []
    route = list(cable.route)
    for j in range(1, len(route) - 1):
        here = np.asarray(nodes[route[j]])
        u = [np.asarray(nodes[route[k]]) - here for k in (j - 1, j + 1)]
        u = [v / np.linalg.norm(v) for v in u]
        out.append(math.acos(-float(u[0] @ u[1])))
    return out


# ------------------------------------------------------------------------------- MJCF


def test_mjcf_frictionloss_is_the_capstan_band_at_the_posture(robot):
    mujoco = pytest.importorskip("mujoco")
    from prismgen.sim.mjcf import model_equilibrium, robot_mjcf

    topo = robot.effective_topology({"friction": MU})
    _, res = model_equilibrium(robot, topo)
    assert res.converged and res.friction is not None
    mj = robot_mjcf(robot, res, topology=topo)
    model = mj.compile()
    for i, cable in enumerate(topo.cables):
        loss = float(model.tendon_frictionloss[i])
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_TENDON, i)
        assert name == cable.name
        if cable.closed or not cable.contacts():  # the saddle loop: none (and a note)
            assert loss == 0.0 and cable.name not in mj.frictionloss
            continue
        t = res.cables[cable.name].tension_n
        expected = t * sum(math.exp(MU * theta) - 1.0 for theta in wraps(cable, res.nodes))
        assert expected > 1.0  # the paper robot: about 3 N
        assert loss == pytest.approx(expected, rel=1e-9)
        assert mj.frictionloss[cable.name] == pytest.approx(expected, rel=1e-9)
    assert "closed route" in " ".join(mj.notes)
    assert "MuJoCo cannot express" in mj.xml and "per-segment tensions" in mj.xml


def test_mjcf_frictionloss_of_a_bearing_pulley(robot):
    pytest.importorskip("mujoco")
    from prismgen.sim.mjcf import robot_mjcf

    bearing = Friction("bearing", 0.2, pulley_radius_m=0.01, bore_radius_m=0.003)
    topo = with_friction(robot.topology, bearing)
    res = robot.solve(topology=topo)
    assert res.converged
    mj = robot_mjcf(robot, res, topology=topo)
    for cable in topo.cables:
        if cable.closed or not cable.contacts():
            continue
        t = res.cables[cable.name].tension_n
        # the axle load of a pulley with T on both sides: 2 T sin(theta / 2)
        expected = sum(0.2 * 0.3 * 2 * t * math.sin(th / 2) for th in wraps(cable, res.nodes))
        assert mj.frictionloss[cable.name] == pytest.approx(expected, rel=1e-9)


def test_mjcf_has_no_frictionloss_without_friction(robot):
    pytest.importorskip("mujoco")
    from prismgen.sim.mjcf import robot_mjcf

    mj = robot_mjcf(robot, robot.solve())
    assert "frictionloss" not in mj.xml and not mj.frictionloss
    assert not np.any(mj.compile().tendon_frictionloss)
    # mu = 0 is no friction
    topo = robot.effective_topology({"friction": 0.0})
    mj0 = robot_mjcf(robot, robot.solve(topology=topo), topology=topo)
    assert "frictionloss" not in mj0.xml


def test_export_mjcf_takes_friction_and_a_cables_mu(tmp_path, capsys):
    pytest.importorskip("mujoco")
    out = tmp_path / "robot.xml"
    argv = ["export", PAPER, "--format", "mjcf", "-o", str(out)]
    assert main([*argv, "--set", "a1.mu=0.2"]) == 0
    err = capsys.readouterr().err
    assert "frictionloss" in err and "MuJoCo cannot express" in err
    xml = out.read_text()
    assert xml.count("frictionloss=") == 1 and 'name="a1"' in xml.split("frictionloss=")[0][-200:]
    assert main([*argv, "--friction", "0.1"]) == 0
    assert out.read_text().count("frictionloss=") == 6  # actives and passives, not the saddle
    capsys.readouterr()
    assert main(argv) == 0
    assert "frictionloss" not in out.read_text()
    assert "friction" not in capsys.readouterr().err


def test_simulate_settles_with_friction_and_says_so(tmp_path, capsys):
    pytest.importorskip("mujoco")
    out = tmp_path / "settle.json"
    code = main(
        ["simulate", PAPER, "--friction", "0.1", "--settle", "--json", str(out), "--max-time", "4"]
    )
    assert code == 0
    assert "frictionloss" in capsys.readouterr().out
    data = json.loads(out.read_text())
    fr = data["mujoco"]["friction"]
    assert set(fr["frictionloss_n"]) == {"a1", "a2", "a3", "p1", "p2", "p3"}
    assert "history" in fr["limits"]


# ------------------------------------------------------------------------ batched solver


def test_the_batched_solver_refuses_friction(robot):
    topo = with_friction(robot.design, Friction("capstan", MU))
    frictional = Robot(topo, robot.module)
    res = frictional.solve()
    assert res.converged and res.friction is not None
    with pytest.raises(SolverInputError, match="history"):
        frictional.solve_batch(np.tile(res.p, (3, 1)), res.x)
    # without friction the same rows solve
    x, conv, _ = robot.solve_batch(np.tile(res.p, (3, 1)), res.x)
    assert conv.all()


# --------------------------------------------------------------- commands that refuse it


def friction_file(tmp_path: Path) -> str:
    """The paper robot with capstan friction at every contact (defaults.friction)."""
    path = tmp_path / "paper_friction.yaml"
    path.write_text(Path(PAPER).read_text() + "defaults:\n  friction: {model: capstan, mu: 0.1}\n")
    return str(path)


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        (["formfind", PAPER, "--friction", "0.1"], "formfind --friction 0.1"),
        (["formfind", PAPER, "--set", "a1.mu=0.2"], "formfind --set a1.mu=0.2"),
        (["new", "prism", "--sides", "3", "--stages", "1", "--friction", "0.1"], "new prism"),
    ],
)
def test_form_finding_refuses_friction(argv, named, tmp_path, capsys):
    out = tmp_path / "out.yaml"
    assert main([*argv, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert named in err and "frictionless form" in err and "Traceback" not in err
    assert not out.exists()


def test_calibrate_refuses_friction_but_takes_friction_0(tmp_path, capsys):
    measured = str(ROOT / "examples" / "measured_nodes.csv")
    argv = ["calibrate", PAPER, "--measured", measured, "--params", "s.length"]
    for extra, named in (
        (["--friction", "0.1"], "--friction 0.1"),
        (["--set", "p1.mu=0.1"], "--set p1.mu=0.1"),
    ):
        assert main([*argv, *extra]) == 2
        err = capsys.readouterr().err
        assert named in err and "frictionless model" in err
    path = friction_file(tmp_path)
    argv[1] = path
    assert main(argv) == 2
    assert f"{path} gives friction" in capsys.readouterr().err
    assert main([*argv, "--friction", "0"]) == 0  # the file's robot with frictionless pulleys
    assert "calibration: converged" in capsys.readouterr().out


# ------------------------------------------------------------------------ plot and export


def test_plot_and_export_solve_with_friction(tmp_path, capsys):
    png = tmp_path / "posture.png"
    assert main(["plot", PAPER, "--friction", "0.1", "-o", str(png)]) == 0
    assert png.stat().st_size > 0
    assert "every contact sticks there" in capsys.readouterr().err
    assert main(["plot", PAPER, "--friction", "0.1", "--view", "topology", "-o", str(png)]) == 2
    assert "--friction does not change --view topology" in capsys.readouterr().err
    glb = tmp_path / "posture.glb"
    assert main(["export", PAPER, "--set", "a1.mu=0.2", "-o", str(glb)]) == 0
    assert glb.stat().st_size > 0


# ---------------------------------------------------------------------------- the viewer


def plate_distance(a, b, plate: str) -> float:
    return float(np.linalg.norm(np.asarray(a.plate_position(plate)) - b.plate_position(plate)))


def test_view_panel_shows_contacts_and_segment_tensions(robot):
    from prismgen.view.state import ViewState

    state = ViewState(robot, {"friction": 0.3})
    lines = state.status.lines()
    assert "pulleys: 12 contacts with friction, all sticking" in lines
    assert "a1: 65.00 [n12 stick] 65.00 N" in lines
    saddle = next(line for line in lines if line.startswith("s: "))
    assert saddle.count("stick") == 6 and saddle.count("94.29") == 6
    assert not ViewState(robot).status.friction_lines()  # none without friction


def test_view_re_solves_carry_the_contacts_state(robot):
    """A slider moved out and back: with friction the robot does not come back to where it
    started (the state carried from solve to solve), without it it does."""
    from prismgen.view.state import ViewState

    plate = robot.top_plate()
    for mu, comes_back in ((0.3, False), (0.0, True)):
        state = ViewState(robot, {"friction": mu})
        start = state.result
        a0 = state.inputs["a1.length"]
        slipped = False
        for d in (0.01, 0.02, 0.0):
            res = state.set_input("a1.length", a0 + d)
            assert res.converged and state.status.good
            slipped |= any(mode != "stick" for cs in state.status.contacts.values()
                           for _, mode in cs)  # fmt: skip
        moved = plate_distance(res, start, plate)
        if comes_back:
            assert moved < 1e-8 and res.friction is None
        else:
            assert slipped and res.friction is not None
            assert moved > 1e-4  # the hysteresis: 0.9 mm here
            assert any("slip" in line for line in state.status.friction_lines())


def test_view_refuses_dragging_with_friction(robot):
    from prismgen.view.state import ViewState

    state = ViewState(robot, {"friction": 0.1})
    with pytest.raises(SolverInputError, match="frictionless"):
        state.drag_target((0.0, 0.0, 1.59))
    assert "refused" in state.status.message


def test_view_saves_and_plays_back_the_contacts(robot, tmp_path):
    from prismgen.view.state import Playback, ViewState

    state = ViewState(robot, {"friction": 0.3})
    path = tmp_path / "view_motion.csv"
    state.save_motion_row(path)
    state.set_input("a1.length", state.inputs["a1.length"] + 0.01)
    state.save_motion_row(path)
    header = path.read_text().splitlines()[0].split(",")
    assert "a1.n12.contact" in header and "s.segment5.tension" in header
    playback = Playback.from_motion_csv(path, state.topology)
    assert [c["a3.n11.contact"] for c in playback.contacts] == ["stick", "slip-"]
    lines = state.show_frame(playback, 1).lines()
    assert "pulleys: 12 contacts with friction, slipping: a3@n11 slip-" in lines
    assert any(line.startswith("a3: ") and "[n11 slip-]" in line for line in lines)


def test_view_command_and_server_with_friction(robot, monkeypatch, tmp_path, capsys):
    """`prismgen view --friction` prints the contacts in its panel; the server builds its
    page with them (the plate's drag off) and logs each solve's slipping contacts."""
    pytest.importorskip("viser")
    from prismgen.view import server
    from prismgen.view.state import ViewState

    monkeypatch.setattr(server.ViewServer, "start", lambda self: 0)
    monkeypatch.setattr(server.ViewServer, "serve_forever", lambda self: None)
    assert main(["view", PAPER, "--friction", "0.1", "--out-dir", str(tmp_path)]) == 0
    assert "pulleys: 12 contacts with friction, all sticking" in capsys.readouterr().out
    monkeypatch.undo()

    logged: list[str] = []
    state = ViewState(robot, {"friction": 0.3})
    viewer = server.ViewServer(state, port=0, out_dir=tmp_path, log=logged.append)
    viewer.start()
    try:
        assert "pulleys: 12 contacts" in server.status_markdown(state.status)
        assert not hasattr(viewer, "ik_on")  # no drag with friction
        state.set_input("a1.length", state.inputs["a1.length"] + 0.01)
        viewer._show()
        assert "slipping=1" in logged[-1]
    finally:
        viewer.stop()


# ---------------------------------------------------------------------------- the sweep


def sweep_spec(tmp_path: Path, grid: str, workspace: str = "") -> Path:
    path = tmp_path / "spec.yaml"
    path.write_text(f"family: prism\npattern: paper\ngrid: {grid}\n{workspace}")
    return path


def test_sweep_takes_mu_as_a_grid_parameter(tmp_path, capsys):
    from prismgen.sweep import run as sweep

    spec = sweep.load_spec(sweep_spec(tmp_path, "{sides: [3], stages: [2], mu: [0, 0.1]}"))
    ds = sweep.designs(spec)
    assert [d["mu"] for d in ds] == [0.0, 0.1]
    # mu 0 is the frictionless design of a sweep without mu: the same id, the same record
    plain = sweep.designs(sweep.load_spec(sweep_spec(tmp_path, "{sides: [3], stages: [2]}")))
    assert ds[0]["design_id"] == plain[0]["design_id"] == "paper_p3_l2_b1_r0.2598076211353316_k1800"
    assert ds[1]["design_id"] == plain[0]["design_id"] + "_mu0.1"
    assert "mu" in sweep.CSV_COLUMNS and "friction_note" in sweep.CSV_COLUMNS
    for bad in ("[-0.1]", "[3]", "[]"):
        path = sweep_spec(tmp_path, f"{{sides: [3], stages: [2], mu: {bad}}}")
        assert main(["sweep", str(path), "-o", str(tmp_path / "out")]) == 2
        err = capsys.readouterr().err
        assert "spec.yaml:" in err and "grid.mu" in err and "Traceback" not in err


def test_a_designs_friction_band_and_its_frictionless_metrics():
    from prismgen.model import families
    from prismgen.sweep import run as sweep

    options = {"spec_version": 1, "prismgen": "x", "family": "prism", "actuation": "file",
               "workspace": None}  # fmt: skip
    rows = {}
    for mu in (0.0, 0.1):
        d = {"pattern": "paper", "sides": 3, "stages": 2, "bar_length": 1.0,
             "radius": families.DEFAULT_RADIUS_M, "stiffness": 1800.0, "mu": mu}  # fmt: skip
        d["design_id"] = sweep.design_id(d)
        rows[mu] = sweep.evaluate_design(d, options)
        assert rows[mu]["status"] == "ok", rows[mu]["reason"]
    plain, friction = rows[0.0], rows[0.1]
    assert "friction_note" not in plain and plain["mu"] == 0.0
    assert friction["friction_contacts"] == 12
    lo, hi, z = (
        friction["friction_band_z_min_m"],
        friction["friction_band_z_max_m"],
        plain["top_z_m"],
    )
    assert lo < z - 0.01 and z <= hi + 1e-9  # the frictionless posture is inside the band
    assert "frictionless design's" in friction["friction_note"]
    for key in ("stable", "min_eigenvalue", "top_z_m", "stiffness_z_n_per_m"):
        assert friction[key] == plain[key], key  # the frictionless evaluation, said so


def test_a_sweep_from_before_friction_resumes(tmp_path):
    """A designs.csv and records written before the friction columns: reused as they are
    (mu 0), the table rewritten with the new columns, nothing evaluated again."""
    import csv

    from prismgen.sweep import run as sweep

    spec = sweep_spec(tmp_path, "{sides: [3], stages: [1]}")
    out = tmp_path / "out"
    assert sweep.run_sweep(spec, out, workers=1, progress=False, plots=False).evaluated == 1
    record = next((out / "designs").glob("*.json"))
    row = json.loads(record.read_text())
    for key in ("mu", "row_hash"):
        row.pop(key)
    row["row_hash"] = sweep.row_hash(row)
    record.write_text(json.dumps(row))
    (out / "designs.csv").write_text(",".join(sweep.PRE_FRICTION_COLUMNS) + "\n")
    again = sweep.run_sweep(spec, out, workers=1, progress=False, plots=False)
    assert (again.evaluated, again.skipped) == (0, 1)
    with open(out / "designs.csv", newline="") as fh:
        (line,) = list(csv.DictReader(fh))
    assert line["mu"] == "0" and line["status"] == "ok"


# ----------------------------------------------------------------------- every command


def test_every_command_that_takes_set_takes_friction():
    from prismgen.cli.app import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    with_set = []
    for name, p in sub.choices.items():
        options = {o for a in p._actions for o in a.option_strings}
        if "--set" in options:
            with_set.append(name)
            assert "--friction" in options, name
    assert {"solve", "ik", "motion", "plot", "export", "simulate", "view", "formfind",
            "calibrate"} <= set(with_set)  # fmt: skip
    new = {o for a in sub.choices["new"]._actions for o in a.option_strings}
    assert "--friction" in new  # refused there, saying why
