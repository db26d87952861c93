"""`prismgen simulate` bounded (issue 26): time step, duration, settle time, output rows and
velocity tolerance are refused (exit 2, one line naming the option and the bound) before
MuJoCo is loaded; a run streams its frames and makes its inputs in chunks."""

from __future__ import annotations

from pathlib import Path

import pytest

from prismgen.cli import app as cli
from prismgen.cli.commands import simulate as simulate_cmd
from prismgen.sim import dynamics as D

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "topologies" / "paper_triangular_2stage.yaml")


@pytest.mark.parametrize(
    "extra, needles",
    [
        (["--settle", "--timestep", "1e-300"], ["--timestep 1e-300 s is below 1e-07 s"]),
        (
            ["--inputs", "IN", "--duration", "1", "-o", "x.csv", "--timestep", "1e-300"],
            ["--timestep 1e-300 s is below 1e-07 s"],
        ),
        (
            ["--inputs", "IN", "--duration", "1e5", "-o", "x.csv"],
            ["--duration 100000 s at --timestep 0.0002 s is 5e+08 steps", "1e+07 allowed"],
        ),
        (
            ["--settle", "--max-time", "1e4", "--velocity", "1e-300"],
            ["--max-time 10000 s at --timestep 0.0002 s is 5e+07 steps", "at most 2000 s"],
        ),
        (["--settle", "--velocity", "1e-300"], ["--velocity 1e-300 is below 1e-12"]),
        (
            ["--inputs", "IN", "--duration", "1000", "--every", "0.0002", "-o", "x.csv"],
            ["5000001 output rows", "1e+06 allowed", "larger --every (at least 0.001 s)"],
        ),
    ],
)
def test_out_of_bounds_is_refused_before_mujoco(extra, needles, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "IN").write_text("time,a1.tension\n0,65\n1,66\n")

    def no_mujoco():
        raise AssertionError("MuJoCo was reached")

    monkeypatch.setattr(simulate_cmd, "require_mujoco", no_mujoco)
    rc = cli.main(["simulate", PAPER, "--actuation", "tension", "--quiet", *extra])
    err = capsys.readouterr().err.strip()
    assert rc == 2, err
    assert err.startswith("prismgen: error:") and "\n" not in err
    for needle in needles:
        assert needle in err
    assert not (tmp_path / "x.csv").exists()


def test_the_bounds_themselves():
    assert D.step_count(60.0, 2e-4, "--max-time") == 300_000
    assert D.step_count(D.MAX_STEPS * 1e-4, 1e-4, "--duration") == D.MAX_STEPS
    with pytest.raises(D.SimulationError, match="--duration"):
        D.step_count(D.MAX_STEPS * 1e-4 * 1.001, 1e-4, "--duration")
    with pytest.raises(D.SimulationError, match="--timestep"):
        D.step_count(1.0, float("nan"), "--duration")
    assert D.frame_count(1.0, 0.01, 2e-4) == 101


def test_a_run_streams_in_chunks_and_matches_the_kept_frames(monkeypatch):
    pytest.importorskip("mujoco")
    from prismgen.api import Robot
    from prismgen.sim.mjcf import MjcfOptions, model_equilibrium, robot_mjcf

    robot = Robot.load(PAPER, actuation="tension")
    topo = robot.effective_topology({})
    options = MjcfOptions()
    _, start = model_equilibrium(robot, topo, options)
    times, rows = [0.0, 0.05], [{"a1.tension": 65.0}, {"a1.tension": 67.0}]

    def run(**kw):
        sim = D.Simulation.from_mjcf(robot_mjcf(robot, start, options, topology=topo))
        return sim.run(times, rows, 0.1, 0.01, **kw)

    kept = run()
    monkeypatch.setattr(D, "CHUNK_STEPS", 37)  # chunk edges inside and across frames
    streamed: list[dict] = []
    last = run(on_frame=streamed.append)
    assert len(kept) == len(streamed) == 11 and last == [streamed[-1]]
    for a, b in zip(kept, streamed):
        assert a["time"] == b["time"] and a["inputs"] == b["inputs"]
        assert a["tensions"] == b["tensions"]
        assert all((a["nodes"][n] == b["nodes"][n]).all() for n in a["nodes"])


@pytest.mark.parametrize(
    "column, value, needle",
    [
        ("a1.tension", "1e6", "1e+06 is beyond the plausible range; must be >= 0 and <= 100000 N"),
        ("a1.tension", "-1", "-1 is negative: a cable cannot push"),
    ],
)
def test_input_values_have_the_bounds_of_set(column, value, needle, tmp_path, capsys):
    pytest.importorskip("mujoco")
    (tmp_path / "in.csv").write_text(f"time,{column}\n0,65\n1,{value}\n")
    args = ["simulate", PAPER, "--actuation", "tension", "--inputs", str(tmp_path / "in.csv")]
    rc = cli.main([*args, "--duration", "0.01", "-o", str(tmp_path / "x.csv"), "--quiet"])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and "\n" not in err
    assert f"in.csv: row 2, column {column}: {needle}" in err
    assert not (tmp_path / "x.csv").exists()
