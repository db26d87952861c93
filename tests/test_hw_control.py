"""Control, safety and logging on the emulated rig with a stand-in linear model.

These use the real backends (dynamixel_sdk, pyserial) on the emulators; the statics
model is `LinearTensionModel`, so they do not depend on the solver.
"""

from __future__ import annotations

import csv
import threading
from pathlib import Path

import pytest

pytest.importorskip("dynamixel_sdk")
pytest.importorskip("serial")

from prismgen.hardware.config import load_rig_config  # noqa: E402
from prismgen.hardware.control import Trajectory, posture_calibration, run_trajectory  # noqa: E402
from prismgen.hardware.errors import SafetyStop  # noqa: E402
from prismgen.hardware.rig import open_rig  # noqa: E402
from prismgen.hardware.simrig import LinearTensionModel  # noqa: E402

RIG = Path(__file__).resolve().parents[1] / "hardware" / "paper_rig.yaml"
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


@pytest.fixture
def rig():
    cfg = config()
    with open_rig(cfg, emulate=True, model=LinearTensionModel(L0, T0)) as r:
        yield r


def torque(rig):
    return [s.get("torque_enable") for s in rig.emulators[2].servos.values()]


def test_controller_reaches_targets_with_model_jacobian(rig):
    rig.bus.set_torque(True)
    ctl = rig.controller()
    targets = {"a1": 70.0, "a2": 68.5, "a3": 69.0}
    res = ctl.run(targets, tolerance_n=0.5)
    assert res.converged, res.reason
    assert res.iterations <= 15
    assert all(abs(e) <= 0.5 for e in res.errors_n.values())
    truth = rig.simulated.current_tensions()
    assert all(abs(truth[w] - targets[w]) < 0.6 for w in targets)


def test_posture_calibration_equalises_eq1_sums(rig):
    cfg = rig.config
    rig.bus.set_torque(True)
    res = posture_calibration(rig.controller(), cfg.control)
    assert res.converged, res.reason
    assert res.residual_n <= cfg.control.posture_tolerance_n
    # a1 pairs with p1 (85 N) so it must carry more than a3 (paired with p3 at 95 N)
    assert res.tensions_n["a1"] > res.tensions_n["a3"] + 5


def test_tension_limit_stops_and_turns_torque_off():
    cfg = config(tension_max_n=75.0)
    with open_rig(cfg, emulate=True, model=LinearTensionModel(L0, T0)) as r:
        r.bus.set_torque(True)
        assert torque(r) == [1, 1, 1]
        with pytest.raises(SafetyStop, match="exceeds 75 N"):
            # sensors over the limit (p3 is 95 N): stops on the first check
            r.controller().run({"a1": 70.0, "a2": 70.0, "a3": 70.0})
        assert torque(r) == [0, 0, 0]


def test_position_limit_refuses_the_command(rig):
    rig.config.limits.position_max_rad = 0.05
    rig.bus.set_torque(True)
    with pytest.raises(SafetyStop, match="outside"):
        rig.controller().run({"a1": 90.0, "a2": 90.0, "a3": 90.0})
    assert torque(rig) == [0, 0, 0]
    assert all(abs(p) < 1e-6 for p in rig.emulators[2].positions_rad().values())


def test_sensor_silence_is_a_safety_stop(rig):
    rig.bus.set_torque(True)
    rig.emulators[0].go_silent()
    with pytest.raises(SafetyStop, match="silent|no new tension sample"):
        rig.controller().run({"a1": 66.0, "a2": 66.0, "a3": 66.0})
    assert torque(rig) == [0, 0, 0]


def write_traj(path, duration=1.5):
    rows = ["t,a1.angle,a2.angle,a3.angle"]
    n = 15
    for k in range(n + 1):
        t = duration * k / n
        rows.append(f"{t:.3f},{0.1 * t:.4f},{-0.1 * t:.4f},{0.05 * t:.4f}")
    path.write_text("\n".join(rows) + "\n")
    return Trajectory.load_csv(path)


def test_trajectory_logs_every_cycle(rig, tmp_path):
    traj = write_traj(tmp_path / "traj.csv")
    log = tmp_path / "log.csv"
    n = run_trajectory(rig.controller(), traj, log)
    rows = list(csv.DictReader(log.open()))
    assert len(rows) == n
    assert n >= 0.5 * traj.duration * rig.config.control.rate_hz
    assert [int(r["cycle"]) for r in rows] == list(range(n))
    assert not any(r["event"] for r in rows)
    last = rows[-1]
    assert float(last["pos_a1"]) == pytest.approx(float(last["cmd_a1"]), abs=0.05)
    assert float(last["T_p2"]) == pytest.approx(90.0, abs=1.0)


def test_trajectory_fault_stops_and_keeps_the_log(rig, tmp_path):
    traj = write_traj(tmp_path / "traj.csv", duration=5.0)
    log = tmp_path / "log.csv"
    dxl = rig.emulators[2]
    timer = threading.Timer(0.6, dxl.inject_hardware_error, args=(2, 0x04))
    timer.start()
    try:
        with pytest.raises(SafetyStop, match=r"motor a2 \(id 2\).*overheating"):
            run_trajectory(rig.controller(), traj, log)
    finally:
        timer.cancel()
    rows = list(csv.DictReader(log.open()))
    assert len(rows) >= 2
    assert rows[-1]["event"].startswith("stopped:")
    assert all(not r["event"] for r in rows[:-1])
    assert torque(rig) == [0, 0, 0]
