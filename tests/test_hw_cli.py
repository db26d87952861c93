"""Bad `prismgen hw` invocations: the exit code and one line on stderr, no traceback, and
nothing opened or written. The rig config points its ports at paths in tmp_path that do
not exist, so a command that opened a device before checking its input would fail with
"cannot open motor port" (exit 4) instead of the expected message.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from prismgen.cli import app as cli

ROOT = Path(__file__).resolve().parents[1]
RIG = ROOT / "hardware" / "paper_rig.yaml"


@pytest.fixture
def rig(tmp_path) -> Path:
    text = RIG.read_text()
    text = text.replace("../topologies/", str(ROOT / "topologies") + "/")
    text = text.replace(
        "calibration: tension_calibration.yaml",
        f"calibration: {RIG.parent / 'tension_calibration.yaml'}",
    )
    text = text.replace("/dev/ttyUSB0", str(tmp_path / "no-motor-port"))
    text = text.replace("/dev/ttyACM0", str(tmp_path / "no-sensor-port"))
    path = tmp_path / "rig.yaml"
    path.write_text(text)
    return path


def traj(tmp_path, text: str | bytes, name="traj.csv") -> str:
    p = tmp_path / name
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text)
    return str(p)


GOOD_TRAJ = "t,a1.angle,a2.angle,a3.angle\n0,0,0,0\n1,0.1,0.1,0.1\n"

# (id, argv after "hw" with {cfg}/{tmp} placeholders, exit code, message regex)
CASES = [
    ("read-samples-0", "read --config {cfg} --samples 0", 2, r"must be in 1\.\.100000"),
    ("read-samples-neg", "read --config {cfg} --samples=-1", 2, r"must be in 1\.\.100000"),
    ("read-samples-huge", "read --config {cfg} --samples 100000000", 2, r"1\.\.100000"),
    ("read-samples-text", "read --config {cfg} --samples many", 2, "not an integer"),
    ("read-samples-float", "read --config {cfg} --samples 1.5", 2, "not an integer"),
    ("read-unknown-option", "read --config {cfg} --bogus", 2, "unrecognized"),
    ("tare-samples-0", "calibrate tare --config {cfg} --samples 0", 2, r"1\.\.100000"),
    ("tare-samples-neg", "calibrate tare --config {cfg} --samples=-3", 2, r"1\.\.100000"),
    ("gain-loads-nan", "calibrate gain --config {cfg} --wire p2 --loads nan,inf", 2, "finite"),
    ("gain-loads-text", "calibrate gain --config {cfg} --wire p2 --loads 1,two", 2, "finite"),
    ("gain-loads-empty-item", "calibrate gain --config {cfg} --wire p2 --loads 1,,2", 2, "finite"),
    ("gain-loads-zero", "calibrate gain --config {cfg} --wire p2 --loads 0,0", 2, "positive"),
    ("gain-loads-negative", "calibrate gain --config {cfg} --wire p2 --loads=-5,10", 2, "finite"),
    ("gain-loads-huge", "calibrate gain --config {cfg} --wire p2 --loads 1e9", 2, r"\[0, 10000\]"),
    (
        "gain-wire-unknown",
        "calibrate gain --config {cfg} --wire zz --loads 10",
        2,
        "no such sensor",
    ),
    ("gain-no-wire", "calibrate gain --config {cfg} --loads 10", 2, "needs --wire and --loads"),
    ("gain-no-loads", "calibrate gain --config {cfg} --wire p2", 2, "needs --wire and --loads"),
    (
        "tare-with-loads",
        "calibrate tare --config {cfg} --loads 10",
        2,
        "belong to 'calibrate gain'",
    ),
    (
        "posture-output",
        "calibrate posture --config {cfg} --output {tmp}/c.yaml",
        2,
        "writes no file",
    ),
    ("calibrate-what", "calibrate everything --config {cfg}", 2, "invalid choice"),
    (
        "output-no-folder",
        "calibrate tare --config {cfg} --output {tmp}/nope/c.yaml",
        2,
        "does not exist",
    ),
    ("output-folder", "calibrate tare --config {cfg} --output {tmp}", 2, "is a folder"),
    ("output-fifo", "calibrate tare --config {cfg} --output {tmp}/fifo", 2, "not a regular file"),
    ("output-symlink", "calibrate tare --config {cfg} --output {tmp}/link", 2, "symbolic link"),
    ("output-empty", "calibrate tare --config {cfg} --output=", 2, "not a usable file name"),
    ("target-unknown", "tension --config {cfg} --target zz=70", 2, "'zz' is not an active wire"),
    ("target-sensor-only", "tension --config {cfg} --target s=70", 2, "not an active wire"),
    ("target-no-name", "tension --config {cfg} --target =70", 2, "expected WIRE=N"),
    ("target-no-value", "tension --config {cfg} --target a1", 2, "expected WIRE=N"),
    ("target-nan", "tension --config {cfg} --target a1=nan", 2, "not a finite number"),
    ("target-inf", "tension --config {cfg} --target a1=inf", 2, "not a finite number"),
    ("target-text", "tension --config {cfg} --target a1=lots", 2, "not a finite number"),
    ("target-huge", "tension --config {cfg} --target a1=1e9", 2, r"limits \[5, 250\] N"),
    ("target-negative", "tension --config {cfg} --target a1=-5", 2, r"limits \[5, 250\] N"),
    ("target-slack", "tension --config {cfg} --target a1=3", 2, r"limits \[5, 250\] N"),
    ("target-twice", "tension --config {cfg} --target a1=70 --target a1=71", 2, "given twice"),
    ("tolerance-nan", "tension --config {cfg} --target a1=70 --tolerance nan", 2, "finite"),
    ("tolerance-neg", "tension --config {cfg} --target a1=70 --tolerance=-1", 2, "> 0"),
    ("tolerance-zero", "tension --config {cfg} --target a1=70 --tolerance 0", 2, "> 0"),
    ("tolerance-inf", "tension --config {cfg} --target a1=70 --tolerance inf", 2, "finite"),
    ("tolerance-huge", "tension --config {cfg} --target a1=70 --tolerance 1e9", 2, "<= 1000"),
    ("ik-nan", "tension --config {cfg} --ik nan,0,1.6", 2, "finite number"),
    ("ik-two", "tension --config {cfg} --ik 1,2", 2, "three numbers"),
    ("ik-four", "tension --config {cfg} --ik 0,0,1.6,1", 2, "three numbers"),
    ("ik-text", "tension --config {cfg} --ik a,b,c", 2, "finite number"),
    ("ik-huge", "tension --config {cfg} --ik 1e300,0,0", 2, r"within \+-100 m"),
    ("ik-empty", "tension --config {cfg} --ik=", 2, "three numbers"),
    ("tension-nothing", "tension --config {cfg}", 2, "one of the arguments"),
    ("tension-both", "tension --config {cfg} --target a1=70 --ik 0,0,1", 2, "not allowed with"),
    (
        "log-no-folder",
        "run --config {cfg} --trajectory {good} --log {tmp}/nope/log.csv",
        2,
        "does not exist",
    ),
    ("log-folder", "run --config {cfg} --trajectory {good} --log {tmp}", 2, "is a folder"),
    (
        "log-fifo",
        "run --config {cfg} --trajectory {good} --log {tmp}/fifo",
        2,
        "not a regular file",
    ),
    ("log-symlink", "run --config {cfg} --trajectory {good} --log {tmp}/link", 2, "symbolic link"),
    (
        "traj-missing",
        "run --config {cfg} --trajectory {tmp}/none.csv --log {tmp}/l.csv",
        2,
        "cannot read trajectory CSV: no such file",
    ),
    (
        "traj-dev",
        "run --config {cfg} --trajectory {tmp}/devnull --log {tmp}/l.csv",
        2,
        "not a regular file",
    ),
    ("config-missing", "ping --config {tmp}/none.yaml", 2, "cannot read rig config: no such file"),
    ("config-none", "ping", 2, "required: --config"),
    ("hw-bogus", "bogus --config {cfg}", 2, "invalid choice"),
]

# trajectories: (id, CSV text, message regex incl. the line where it applies)
TRAJECTORIES = [
    ("nan-cell", GOOD_TRAJ + "2,nan,0,0\n", r":4: \[?.*'a1.angle': 'nan' is not a finite number"),
    ("text-cell", GOOD_TRAJ + "2,0,x,0\n", r":4: .*'a2.angle': 'x' is not a finite number"),
    ("huge-cell", GOOD_TRAJ + "2,0," + "9" * 200_000 + ",0\n", r":4: not a CSV line: field larger"),
    ("times-back", GOOD_TRAJ + "0.5,0,0,0\n", r":4: times must increase"),
    ("times-negative", "t,a1.angle\n-1,0\n0,0\n", r":2: times must start at 0"),
    ("unknown-wire", "t,a1.angle,zz.angle\n0,0,0\n1,0,0\n", r"wires without motors \['zz'\]"),
    ("duplicate-column", "t,a1.angle,a1.angle\n0,0,0\n1,0,0\n", r":1: column 'a1.angle' appears"),
    ("mixed-kinds", "t,a1.angle,a2.tension\n0,0,60\n1,0,60\n", r":1: columns must all be"),
    ("other-kind", "t,a1.speed\n0,0\n1,0\n", r":1: columns must all be"),
    ("header-only", "t,a1.angle\n", "at least one row"),
    ("no-header", "0,0\n1,0\n", "needs a header"),
    ("short-row", GOOD_TRAJ + "2,0,0\n", r":4: 3 values; the header has 4"),
    ("tension-over", "t,a1.tension\n0,60\n1,400\n", r"a1.tension leaves the rig's limits"),
    ("tension-negative", "t,a1.tension\n0,60\n1,-4\n", "must not be negative"),
    ("angle-huge", "t,a1.angle\n0,0\n1,1000\n", "more than the position range"),
    ("not-utf8", b"t,a1.angle\n0,0\n1,0\xff\n", r":3:\d+: not UTF-8"),
    ("empty", "", "needs a header"),
]


def one_line_error(capsys) -> str:
    err = capsys.readouterr().err
    assert "Traceback" not in err, err
    lines = err.strip("\n").split("\n")
    assert len(lines) == 1, err
    assert lines[0].startswith("prismgen: error: "), err
    return lines[0]


def _specials(tmp_path):
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "target.txt").write_text("keep me\n")
    (tmp_path / "link").symlink_to(tmp_path / "target.txt")
    (tmp_path / "devnull").symlink_to("/dev/null")  # only stat()ed, never opened


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_hw_invocation(case, rig, tmp_path, capsys):
    name, argv, code, pattern = case
    _specials(tmp_path)
    good = traj(tmp_path, GOOD_TRAJ, "good.csv")
    before = sorted(os.listdir(tmp_path))
    args = ["hw"] + [a.format(cfg=rig, tmp=tmp_path, good=good) for a in argv.split(" ") if a]
    got = cli.main(args)
    msg = one_line_error(capsys)
    assert got == code, msg
    assert re.search(pattern, msg), msg
    assert sorted(os.listdir(tmp_path)) == before  # nothing written, no log, no calibration
    assert (tmp_path / "target.txt").read_text() == "keep me\n"


@pytest.mark.parametrize("case", TRAJECTORIES, ids=[c[0] for c in TRAJECTORIES])
def test_bad_trajectory(case, rig, tmp_path, capsys):
    name, text, pattern = case
    path = traj(tmp_path, text)
    log = tmp_path / "log.csv"
    got = cli.main(["hw", "run", "--config", str(rig), "--trajectory", path, "--log", str(log)])
    msg = one_line_error(capsys)
    assert got == 2, msg
    assert re.search(pattern, msg), msg
    assert msg.startswith(f"prismgen: error: {path}") or "--trajectory" in msg, msg
    assert not log.exists()


def test_corpus_size():
    assert len(CASES) + len(TRAJECTORIES) >= 70


def test_every_hw_command_and_option_is_described():
    """Each hw subcommand has a description; each option a help that gives its unit and,
    when it takes a value and is not required, its default."""
    import argparse

    parser = cli.build_parser(("hw",))
    hw = next(a for a in parser._actions if a.dest == "command").choices["hw"]
    sub = next(a for a in hw._actions if isinstance(a, argparse._SubParsersAction))
    assert set(sub.choices) == {"ping", "read", "tension", "calibrate", "run"}
    missing = []
    for name, p in sub.choices.items():
        if not (p.description or "").strip():
            missing.append(f"hw {name}: no description")
        for action in p._actions:
            if action.dest == "help":
                continue
            text = " ".join((action.help or "").split())
            if not text:
                missing.append(f"hw {name} {action.dest}: no help")
            elif action.option_strings and not action.required and "default" not in text:
                if "required" not in text:
                    missing.append(f"hw {name} {'/'.join(action.option_strings)}: no default")
    assert not missing, missing
    units = {
        ("read", "--samples"): ("1..100000", "80 Hz", "(default: 10)"),
        ("calibrate", "--samples"): ("1..100000", "(default: 50)"),
        ("tension", "--tolerance"): ("(0, 1000] N", "control.tolerance_n", "1 N"),
        ("tension", "--target"): (" N,", "limits"),
        ("tension", "--ik"): (" m",),
        ("calibrate", "--loads"): (" N",),
        ("run", "--trajectory"): ("(s;", "(rad", "(N)"),
    }
    for (name, option), words in units.items():
        action = next(a for a in sub.choices[name]._actions if option in a.option_strings)
        text = " ".join(action.help.split())
        for word in words:
            assert word in text, (name, option, word, text)


def test_emulated_run_logs_the_commanded_velocity(tmp_path, capsys):
    """`hw run --emulate` of a 0.05 rad/s ramp logs about 0.05 rad/s for every motor (not
    bursts at the emulated servos' 6 rad/s speed limit)."""
    import csv

    rows = ["time,a1.angle,a2.angle,a3.angle"]
    rows += [f"{k * 0.05:.2f},{0.0025 * k},{0.0025 * k},{-0.0025 * k}" for k in range(41)]
    path = tmp_path / "ramp.csv"
    path.write_text("\n".join(rows) + "\n")
    log = tmp_path / "log.csv"
    argv = ["hw", "run", "--config", str(RIG), "--emulate", "--trajectory", str(path)]
    assert cli.main([*argv, "--log", str(log)]) == 0, capsys.readouterr().err
    logged = [r for r in csv.DictReader(log.open()) if r["vel_a1"] and float(r["t"]) > 0.3]
    assert len(logged) > 20
    for wire, sign in (("a1", 1), ("a2", 1), ("a3", -1)):
        v = [sign * float(r[f"vel_{wire}"]) for r in logged]
        assert max(v) < 0.06 and min(v) > 0.04, (wire, min(v), max(v))
