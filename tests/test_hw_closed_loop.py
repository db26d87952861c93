"""The simulated rig on the real statics model (prismgen.api), and the hw CLI with --emulate.

Closed loop: motor angles -> wire lengths -> the model's equilibrium with length-held
active wires -> tensions -> emulated sensor counts (noise 0.2 N) -> pyserial -> the
tension controller -> dynamixel_sdk -> emulated servos. Target tensions come from the
model's IK for a top-plate position; the stated tolerance is 0.5 N on every active wire
(the mean of 4 samples at 0.2 N noise has a 0.1 N standard deviation).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("dynamixel_sdk")
pytest.importorskip("serial")
try:
    import prismgen.api  # noqa: F401

    HAVE_API = True
except ImportError:
    HAVE_API = False

from prismgen.cli import app as cli  # noqa: E402
from prismgen.hardware.config import load_rig_config  # noqa: E402
from prismgen.hardware.rig import open_rig  # noqa: E402

needs_api = pytest.mark.skipif(not HAVE_API, reason="prismgen.api not available")
RIG = Path(__file__).resolve().parents[1] / "hardware" / "paper_rig.yaml"
TOLERANCE_N = 0.5
PLATE = ("n21", "n22", "n23")


def fast_config():
    cfg = load_rig_config(RIG)
    cfg.emulator.sensor_reset_delay_s = 0.05
    return cfg


@needs_api
def test_tension_controller_reaches_ik_tensions():
    cfg = fast_config()
    with open_rig(cfg, emulate=True) as rig:
        model = rig.model
        robot = model.robot
        base = robot.solve()
        # a reachable plate position: the equilibrium a few mm of winding away
        zero = rig.transmission.zero_length_m
        probe = robot.solve(
            overrides={
                **{f"{a}.law": "length" for a in zero},
                "a1.length": zero["a1"] - 0.006,
                "a2.length": zero["a2"] - 0.004,
                "a3.length": zero["a3"] - 0.005,
            },
            guess=base,
        )
        assert probe.converged, probe.reason
        target = tuple(np.mean([probe.nodes[n] for n in PLATE], axis=0))
        ik = robot.ik(target=target, guess=base)
        assert ik.converged, ik.reason
        targets = {k.partition(".")[0]: v for k, v in ik.inputs.items()}
        assert set(targets) == {"a1", "a2", "a3"}

        rig.bus.set_torque(True)
        res = rig.controller().run(targets, tolerance_n=TOLERANCE_N)
        assert res.converged, res.reason
        assert all(abs(e) <= TOLERANCE_N for e in res.errors_n.values()), res.errors_n
        # the model's own tensions (no sensor noise) agree too, to the tolerance plus five
        # standard errors of a step's mean (the loop stops on a noisy reading; 3 sigma
        # failed about once in a few hundred runs)
        truth = rig.simulated.current_tensions()
        std_err = cfg.emulator.noise_n / np.sqrt(cfg.control.samples_per_step)
        off = {a: round(truth[a] - targets[a], 3) for a in targets}
        assert all(abs(v) < TOLERANCE_N + 5 * std_err for v in off.values()), off
        # and the plate went where IK put it (a few mm: the differential modes are soft)
        plate = np.mean([model.last.nodes[n] for n in PLATE], axis=0)
        assert np.linalg.norm(plate - np.array(target)) < 0.01
        assert rig.simulated.model_errors == 0


@needs_api
def test_cli_ping_and_read(capsys):
    args = ["--config", str(RIG), "--emulate"]
    assert cli.main(["hw", "ping", *args]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert [ln.split("\t")[:4] for ln in lines] == [
        [w, f"id={i}", "model=54024", "H54-200-S500-R"] for i, w in enumerate(("a1", "a2", "a3"), 1)
    ]
    assert all(ln.split("\t")[4].startswith("firmware=") for ln in lines)

    assert cli.main(["hw", "read", *args, "--samples", "5"]) == 0
    out = capsys.readouterr().out
    assert "a1\tid=1\tposition=" in out and "\ts\ttension=" not in out
    assert out.count("tension=") == 7


@needs_api
def test_cli_safety_stop_exits_4(tmp_path, capsys):
    # the same rig with a tension limit below the 90 N passive wires: stopped at once
    text = RIG.read_text().replace("tension_max_n: 250", "tension_max_n: 80")
    text = text.replace("../topologies/", str(RIG.parents[1] / "topologies") + "/")
    text = text.replace(
        "calibration: tension_calibration.yaml",
        f"calibration: {RIG.parent / 'tension_calibration.yaml'}",
    )
    cfg = tmp_path / "rig.yaml"
    cfg.write_text(text)
    code = cli.main(["hw", "tension", "--config", str(cfg), "--emulate", "--target", "a1=66"])
    err = capsys.readouterr().err
    assert code == 4, err
    assert "safety stop" in err and "exceeds 80 N" in err
    assert "Traceback" not in err and err.count("\n") == 1


def test_cli_bad_config_exits_2(tmp_path, capsys):
    bad = tmp_path / "rig.yaml"
    bad.write_text("motors: {wires: {a1: 1}}\nsensors: {channels: {a1: 0}}\n")
    assert cli.main(["hw", "ping", "--config", str(bad), "--emulate"]) == 2
    assert "spool_radius_m" in capsys.readouterr().err


def _rig_with(tmp_path, **replace) -> Path:
    text = RIG.read_text().replace("../topologies/", str(RIG.parents[1] / "topologies") + "/")
    text = text.replace(
        "calibration: tension_calibration.yaml",
        f"calibration: {RIG.parent / 'tension_calibration.yaml'}",
    )
    for old, new in replace.items():
        assert old in text
        text = text.replace(old, new)
    text = text.replace("/dev/ttyUSB0", str(tmp_path / "no-motor-port"))
    text = text.replace("/dev/ttyACM0", str(tmp_path / "no-sensor-port"))
    path = tmp_path / "rig.yaml"
    path.write_text(text)
    return path


@needs_api
def test_cli_ik_targets_outside_the_limits_exit_3(tmp_path, capsys):
    # 3 mm off-centre at the nominal height needs ~66.3 N on the actives (rig actuation);
    # with a 66 N limit the posture is refused before any device opens (the ports do not exist)
    cfg = _rig_with(tmp_path, **{"tension_max_n: 250": "tension_max_n: 66"})
    code = cli.main(["hw", "tension", "--config", str(cfg), "--ik", "0.003,0,1.5964"])
    err = capsys.readouterr().err
    assert code == 3, err
    assert "outside the rig's limits" in err and err.count("\n") == 1


@needs_api
def test_cli_ik_unreachable_exits_1(tmp_path, capsys):
    # 10 cm below the nominal plate: the held-length IK cannot get there
    cfg = _rig_with(tmp_path)
    code = cli.main(["hw", "tension", "--config", str(cfg), "--ik", "0,0,1.5"])
    err = capsys.readouterr().err
    assert code == 1, err
    assert "IK did not converge" in err and err.count("\n") == 1
