"""Faults on the emulated rig: every one turns torque off (or says that it could not),
names its reason in the exception and in the run log, and exits 4; a target that cannot
be tracked stops the controller (exit 1) without winding a wire further than the config
allows; a loaded machine does not stop a healthy run.

The subprocess tests run `prismgen hw run` as a separate process against emulators that
live in this test process (the config's ports are the emulators' pseudo-terminals), so the
test can look at the emulated servos' torque after the process is gone.
"""

from __future__ import annotations

import csv
import multiprocessing
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("dynamixel_sdk")
pytest.importorskip("serial")

from prismgen.cli import app as cli  # noqa: E402
from prismgen.hardware.config import load_rig_config  # noqa: E402
from prismgen.hardware.control import Trajectory, run_trajectory  # noqa: E402
from prismgen.hardware.dynamixel import DynamixelBus  # noqa: E402
from prismgen.hardware.errors import MotorCommError, SafetyStop, TargetNotReached  # noqa: E402
from prismgen.hardware.rig import open_rig, start_emulators  # noqa: E402
from prismgen.hardware.simrig import LinearTensionModel  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RIG = ROOT / "hardware" / "paper_rig.yaml"
L0 = {"a1": 1.67, "a2": 1.67, "a3": 1.67}
T0 = {"a1": 65.0, "a2": 65.0, "a3": 65.0, "p1": 85.0, "p2": 90.0, "p3": 95.0, "s": 94.0}


def config(**limits):
    cfg = load_rig_config(RIG)
    cfg.topology = None
    cfg.emulator.sensor_reset_delay_s = 0.05
    cfg.emulator.noise_n = 0.1
    cfg.sensors.rate_hz = 100
    for k, v in limits.items():
        setattr(cfg.limits, k, v)
    return cfg


def torque(dxl):
    return [s.get("torque_enable") for s in dxl.servos.values()]


def angle_csv(path: Path, duration: float) -> Path:
    rows = ["t,a1.angle,a2.angle,a3.angle"]
    n = max(2, int(duration * 10))
    for k in range(n + 1):
        t = duration * k / n
        rows.append(f"{t:.3f},{0.1 * np.sin(t):.5f},{-0.1 * np.sin(t):.5f},{0.05 * t:.5f}")
    path.write_text("\n".join(rows) + "\n")
    return path


def rows_of(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# --- in-process rig --------------------------------------------------------------------------


@pytest.fixture
def rig():
    with open_rig(config(), emulate=True, model=LinearTensionModel(L0, T0)) as r:
        yield r


def test_failing_torque_off_says_servos_may_hold_torque(rig, monkeypatch):
    rig.config.limits.tension_max_n = 75.0  # p3 carries 95 N: the first check trips
    rig.bus.set_torque(True)
    real = rig.bus.set_torque

    def set_torque(enabled):
        if not enabled:
            raise MotorCommError("write torque_enable failed: There is no status packet!")
        real(enabled)

    monkeypatch.setattr(rig.bus, "set_torque", set_torque)
    with pytest.raises(SafetyStop) as info:
        rig.controller().run({"a1": 70.0, "a2": 70.0, "a3": 70.0})
    exc = info.value
    assert exc.exit_code == 4
    assert "exceeds 75 N" in str(exc)
    assert exc.torque_off_failed and "no status packet" in exc.torque_off_failed
    assert "servos may still hold torque" in str(exc)
    assert torque(rig.emulators[2]) == [1, 1, 1]  # true: nothing turned it off
    monkeypatch.undo()


def test_sensor_reset_is_named(rig, tmp_path):
    traj = Trajectory.load_csv(angle_csv(tmp_path / "t.csv", 5.0))
    timer = threading.Timer(0.6, rig.emulators[0].reset)
    timer.start()
    try:
        with pytest.raises(SafetyStop, match="reset during the run") as info:
            run_trajectory(rig.controller(), traj, tmp_path / "log.csv")
    finally:
        timer.cancel()
    assert info.value.exit_code == 4
    assert "silent" not in str(info.value)
    last = rows_of(tmp_path / "log.csv")[-1]
    assert "reset during the run" in last["event"] and last["event"].endswith("torque off")
    assert torque(rig.emulators[2]) == [0, 0, 0]


class FailingModel(LinearTensionModel):
    """The linear model, until the wires have been wound 0.01 rad: then no equilibrium."""

    def tensions(self, lengths):
        if any(abs(L - self.L0[a]) > 0.02 * 0.01 for a, L in lengths.items()):
            raise RuntimeError("Newton did not converge (test)")
        return super().tensions(lengths)


def test_model_failure_is_a_fault_not_stale_tensions(tmp_path):
    with open_rig(config(), emulate=True, model=FailingModel(L0, T0)) as r:
        board, sim = r.emulators[0], r.simulated
        traj = Trajectory.load_csv(angle_csv(tmp_path / "t.csv", 5.0))
        with pytest.raises(SafetyStop, match="statics model failed") as info:
            run_trajectory(r.controller(), traj, tmp_path / "log.csv")
        assert info.value.exit_code == 4
        assert sim.fault is not None and sim.model_errors >= 1
        sent = board.lines_sent
        time.sleep(0.3)
        assert board.lines_sent == sent  # nothing published after the failure
        last = rows_of(tmp_path / "log.csv")[-1]
        assert "statics model failed" in last["event"]
        assert torque(r.emulators[2]) == [0, 0, 0]


def test_any_exception_turns_torque_off(rig, tmp_path, monkeypatch):
    ctl = rig.controller()
    calls = {"n": 0}
    real = ctl.safety.check_states

    def flaky(states):
        calls["n"] += 1
        if calls["n"] == 5:
            raise ZeroDivisionError("a bug")
        real(states)

    monkeypatch.setattr(ctl.safety, "check_states", flaky)
    traj = Trajectory.load_csv(angle_csv(tmp_path / "t.csv", 5.0))
    with pytest.raises(SafetyStop, match="internal error: ZeroDivisionError: a bug"):
        run_trajectory(ctl, traj, tmp_path / "log.csv")
    assert torque(rig.emulators[2]) == [0, 0, 0]
    assert "ZeroDivisionError" in rows_of(tmp_path / "log.csv")[-1]["event"]


def test_controller_stops_at_the_travel_bound(rig):
    rig.config.control.max_travel_rad = 0.5
    rig.bus.set_torque(True)
    ctl = rig.controller()
    start = ctl.read_goals()
    # +100 N on every wire needs ~4 rad of winding at this model's ~23 N/rad
    res = ctl.run({"a1": 165.0, "a2": 165.0, "a3": 165.0}, tolerance_n=0.5)
    assert not res.converged
    assert res.reason.startswith("cannot track")
    assert all(abs(res.angles_rad[w] - start[w]) <= 0.5 + 1e-9 for w in start)
    states = rig.bus.read_states()
    assert all(abs(states[w].position_rad - start[w]) <= 0.5 + 1e-3 for w in start)


def test_constant_tension_trajectory_does_not_wind_up(tmp_path):
    # the paper robot with constant-tension passives: ~24 N/rad common, ~0.5 N/rad differential
    K = 400.0 * np.ones((3, 3)) + 25.0 * np.eye(3)
    cfg = config()
    cfg.control.max_travel_rad = 1.0
    with open_rig(cfg, emulate=True, model=LinearTensionModel(L0, T0, K)) as r:
        path = tmp_path / "t.csv"
        path.write_text("t,a1.tension,a2.tension,a3.tension\n0,68,66,64\n20,68,66,64\n")
        ctl = r.controller()
        start = ctl.read_goals()
        with pytest.raises(TargetNotReached, match="travel limit") as info:
            run_trajectory(ctl, Trajectory.load_csv(path), tmp_path / "log.csv")
        assert info.value.exit_code == 1
        pos = r.emulators[2].positions_rad()
        ids = {w.wire: w.motor_id for w in cfg.motors.motor_wires}
        assert all(abs(pos[ids[w]] - start[w]) <= 1.0 + 1e-3 for w in start)
        assert torque(r.emulators[2]) == [0, 0, 0]
        assert "cannot track" in rows_of(tmp_path / "log.csv")[-1]["event"]


def test_cli_torque_off_failure_exits_4(tmp_path, capsys, monkeypatch):
    text = RIG.read_text().replace("tension_max_n: 250", "tension_max_n: 80")
    text = text.replace("../topologies/", str(ROOT / "topologies") + "/")
    text = text.replace(
        "calibration: tension_calibration.yaml",
        f"calibration: {RIG.parent / 'tension_calibration.yaml'}",
    )
    cfg = tmp_path / "rig.yaml"
    cfg.write_text(text)
    real = DynamixelBus.set_torque

    def set_torque(self, enabled):
        if not enabled:
            raise MotorCommError("write torque_enable failed: There is no status packet!")
        real(self, enabled)

    monkeypatch.setattr(DynamixelBus, "set_torque", set_torque)
    code = cli.main(["hw", "tension", "--config", str(cfg), "--emulate", "--target", "a1=66"])
    err = capsys.readouterr().err
    assert code == 4, err
    assert "Traceback" not in err and len(err.strip().split("\n")) == 1, err
    assert "exceeds 80 N" in err and "TORQUE OFF FAILED" in err
    assert "servos may still hold torque" in err


def test_cli_target_not_reached_exits_1(tmp_path, capsys):
    text = RIG.read_text().replace("max_step_rad: 0.5 ", "max_step_rad: 0.05 ")
    text = text.replace("max_travel_rad: 5.0", "max_travel_rad: 0.1")
    text = text.replace("../topologies/", str(ROOT / "topologies") + "/")
    text = text.replace(
        "calibration: tension_calibration.yaml",
        f"calibration: {RIG.parent / 'tension_calibration.yaml'}",
    )
    cfg = tmp_path / "rig.yaml"
    cfg.write_text(text)
    args = ["hw", "tension", "--config", str(cfg), "--emulate"]
    code = cli.main(args + ["--target", "a1=120", "--target", "a2=120", "--target", "a3=120"])
    out = capsys.readouterr().out
    assert code == 1, out
    assert "# cannot track" in out


# --- a separate `prismgen hw run` process against emulators in this process ------------------


class ExternalRig:
    """Emulators + simulated rig here; a config whose ports are their pseudo-terminals."""

    def __init__(self, tmp_path: Path) -> None:
        cfg = config()
        self.emulators, _ = start_emulators(cfg, LinearTensionModel(L0, T0))
        self.board, self.sim, self.dxl = self.emulators
        text = RIG.read_text()
        text = text.replace("topology: ../topologies/paper_triangular_2stage.yaml\n", "")
        text = text.replace("/dev/ttyUSB0", self.dxl.port).replace("/dev/ttyACM0", self.board.port)
        text = text.replace("latency_ms: 16", "latency_ms: 150")
        text = text.replace("move_velocity_rad_s: 1.0", "move_velocity_rad_s: 6.0")
        text = text.replace("rate_hz: 80 ", "rate_hz: 100 ")
        text = text.replace(
            "calibration: tension_calibration.yaml",
            f"calibration: {RIG.parent / 'tension_calibration.yaml'}",
        )
        text = text.replace(
            "# zero_lengths_m: {a1: 1.6727, a2: 1.6727, a3: 1.6727}",
            "zero_lengths_m: {a1: 1.67, a2: 1.67, a3: 1.67}",
        )
        self.config = tmp_path / "rig.yaml"
        self.config.write_text(text)
        self.log = tmp_path / "log.csv"
        self.tmp = tmp_path

    def run(self, duration: float) -> subprocess.Popen:
        traj = angle_csv(self.tmp / "traj.csv", duration)
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        cmd = [sys.executable, "-m", "prismgen.cli.app", "hw", "run", "--config", str(self.config)]
        cmd += ["--trajectory", str(traj), "--log", str(self.log)]
        return subprocess.Popen(
            cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env
        )

    def wait_rows(self, proc, n: int, timeout: float = 60.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.log.exists() and len(rows_of(self.log)) >= n:
                return
            if proc.poll() is not None:
                raise AssertionError(f"hw run ended early: {proc.communicate()}")
            time.sleep(0.05)
        proc.kill()
        raise AssertionError(f"no {n} log rows within {timeout} s")

    def stop(self) -> None:
        for emu in self.emulators:
            emu.stop()


@pytest.fixture
def external(tmp_path):
    ext = ExternalRig(tmp_path)
    yield ext
    ext.stop()


@pytest.mark.parametrize("sig, name", [(signal.SIGTERM, "SIGTERM"), (signal.SIGINT, "SIGINT")])
def test_signal_during_run_turns_torque_off_and_logs_it(external, sig, name):
    proc = external.run(duration=30.0)
    try:
        external.wait_rows(proc, 5)
        assert torque(external.dxl) == [1, 1, 1]
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 4, err
    assert "Traceback" not in err, err
    assert err.strip().split("\n")[-1].startswith("prismgen: error: safety stop:"), err
    assert f"interrupted by {name}" in err
    assert torque(external.dxl) == [0, 0, 0]
    rows = rows_of(external.log)
    assert all(not r["event"] for r in rows[:-1])
    event = rows[-1]["event"]
    assert f"interrupted by {name}" in event and event.endswith("torque off"), event


def test_unplugged_bus_is_named_and_torque_off_attempted(external):
    proc = external.run(duration=30.0)
    try:
        external.wait_rows(proc, 5)
        external.dxl.disconnect()  # pull the USB adapter
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 4, err
    assert "Traceback" not in err, err
    last = err.strip().split("\n")[-1]
    assert "unplugged / no device" in last, err
    assert "TORQUE OFF FAILED" in last and "servos may still hold torque" in last, err
    event = rows_of(external.log)[-1]["event"]
    assert "unplugged / no device" in event and "TORQUE OFF FAILED" in event, event


def _spin(seconds: float) -> None:
    end = time.monotonic() + seconds
    x = 0
    while time.monotonic() < end:
        x += 1


def test_run_under_cpu_load_completes(external):
    duration = 4.0
    ctx = multiprocessing.get_context("spawn")
    busy = [ctx.Process(target=_spin, args=(600.0,)) for _ in range(3)]  # until terminated
    for p in busy:
        p.start()
    try:
        proc = external.run(duration=duration)
        out, err = proc.communicate(timeout=120)
        spinning = [p.is_alive() for p in busy]
    finally:
        for p in busy:
            p.terminate()
            p.join()
    assert spinning == [True] * len(busy)  # the load lasted the whole run
    assert proc.returncode == 0, err
    rows = rows_of(external.log)
    assert not any(r["event"] for r in rows), rows[-1]
    rate = load_rig_config(external.config).control.rate_hz
    assert len(rows) >= 0.5 * duration * rate, len(rows)
    assert f"{len(rows)} cycles" in out
