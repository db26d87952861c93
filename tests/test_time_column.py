"""One time column for every time series read: `time` (s), with `t` and `time_s` read as it,
in `hw run`'s trajectories, `simulate --inputs` and `motion --inputs` alike."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from prismgen.cli import app as cli
from prismgen.hardware.control import Trajectory
from prismgen.safeio import InputFileError, is_time_column, read_csv

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "topologies" / "paper_triangular_2stage.yaml")
RIG = ROOT / "hardware" / "paper_rig.yaml"
SPELLINGS = ["time", "t", "time_s"]


def test_the_rule():
    assert all(is_time_column(name) for name in SPELLINGS)
    assert not any(is_time_column(name) for name in ("T", "times", "a1.angle", ""))


@pytest.mark.parametrize("name", SPELLINGS)
def test_read_csv_reads_each_spelling_as_time(tmp_path, name):
    path = tmp_path / "in.csv"
    path.write_text(f"{name},a1.tension\n0,65\n")
    assert read_csv(path, "motion file", first=("time",)).header == ["time", "a1.tension"]


def test_read_csv_names_the_accepted_spellings(tmp_path):
    path = tmp_path / "in.csv"
    path.write_text("clock,a1.tension\n0,65\n")
    with pytest.raises(InputFileError, match=r"must start with time \(or t, time_s\)"):
        read_csv(path, "motion file", first=("time",))


@pytest.mark.parametrize("name", SPELLINGS)
def test_trajectory_reads_each_spelling(tmp_path, name):
    path = tmp_path / "tr.csv"
    path.write_text(f"{name},a1.angle\n0,0\n1,0.1\n")
    traj = Trajectory.load_csv(path)
    assert traj.duration == 1.0 and traj.at(0.5) == {"a1": pytest.approx(0.05)}


@pytest.mark.parametrize("name", ["time", "t"])
def test_hw_run_reads_both(tmp_path, capsys, name):
    path = tmp_path / "tr.csv"
    path.write_text(f"{name},a1.angle,a2.angle,a3.angle\n0,0,0,0\n0.2,0.01,0.01,0.01\n")
    log = tmp_path / "log.csv"
    argv = ["hw", "run", "--config", str(RIG), "--emulate", "--trajectory", str(path)]
    assert cli.main([*argv, "--log", str(log)]) == 0, capsys.readouterr().err
    assert len(log.read_text().splitlines()) >= 3


@pytest.mark.parametrize("name", ["time", "t"])
def test_motion_reads_both(tmp_path, capsys, name):
    path = tmp_path / "in.csv"
    path.write_text(f"{name},a1.tension\n0,65\n1,65.5\n")
    out = tmp_path / "m.csv"
    argv = ["motion", PAPER, "--actuation", "tension", "--inputs", str(path), "-o", str(out)]
    assert cli.main(argv) in (0, 3)
    rows = list(csv.DictReader(out.open()))
    assert [float(r["time"]) for r in rows] == [0.0, 1.0]  # written as `time`


@pytest.mark.parametrize("name", ["time", "t"])
def test_simulate_reads_both(tmp_path, capsys, name):
    pytest.importorskip("mujoco")
    path = tmp_path / "in.csv"
    path.write_text(f"{name},a1.tension\n0,65\n0.02,65.5\n")
    out = tmp_path / "out.csv"
    argv = ["simulate", PAPER, "--actuation", "tension", "--inputs", str(path)]
    argv += ["--duration", "0.04", "--every", "0.02"]
    assert cli.main([*argv, "-o", str(out)]) == 0, capsys.readouterr().err
    rows = list(csv.DictReader(out.open()))
    assert [round(float(r["time"]), 6) for r in rows] == [0.0, 0.02, 0.04]
    assert float(rows[-1]["a1.tension"]) == pytest.approx(65.5, abs=1e-9)
