"""Bad rig configs: each is refused before any device opens, with exit 2 and one line that
names the file, line and column of the bad value (prismgen/model/schema.py, hardware/config.py).

Every case edits the shipped hardware/paper_rig.yaml in one place; the expected line is the
line of the edit unless the case says otherwise.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from prismgen.cli import app as cli
from prismgen.hardware.config import load_rig_config
from prismgen.hardware.errors import RigConfigError

ROOT = Path(__file__).resolve().parents[1]
RIG = ROOT / "hardware" / "paper_rig.yaml"


def base_text() -> str:
    text = RIG.read_text()
    text = text.replace("../topologies/", str(ROOT / "topologies") + "/")
    return text.replace(
        "calibration: tension_calibration.yaml",
        f"calibration: {RIG.parent / 'tension_calibration.yaml'}",
    )


EOF = object()  # "append at the end of the file"
ACTUATION = "actuation:\n  passive_law: spring"
TOPOLOGY_LINE = f"topology: {ROOT / 'topologies' / 'paper_triangular_2stage.yaml'}"

# (id, old text, new text, message regex, line: None = the edit's line, a number, or text
# that marks the expected line in the edited file)
CASES = [
    ("id-text", "a1: {id: 1, direction: 1}", "a1: {id: one, direction: 1}", "valid integer", None),
    ("id-negative", "a1: {id: 1,", "a1: {id: -1,", "greater than or equal to 0", None),
    ("id-range", "a3: {id: 3,", "a3: {id: 300,", "less than or equal to 252", None),
    ("id-bool", "a2: {id: 2,", "a2: {id: true,", "valid integer", None),
    ("id-float", "a2: {id: 2,", "a2: {id: 2.5,", "valid integer", None),
    ("id-duplicate", "a2: {id: 2,", "a2: {id: 1,", "also used by a1", None),
    ("id-missing", "a3: {id: 3, direction: 1}", "a3: {direction: 1}", "required", None),
    ("direction-up", "a1: {id: 1, direction: 1}", "a1: {id: 1, direction: up}", "1 or -1", None),
    ("direction-0", "a2: {id: 2, direction: 1}", "a2: {id: 2, direction: 0}", "1 or -1", None),
    ("wire-bool", "a3: {id: 3, direction: 1}", "a3: true", "valid dictionary", None),
    (
        "wires-empty",
        "  wires:                       #",
        "  wires: {}\n  old_wires:  #",
        "at least 1",
        None,
    ),
    ("baud-text", "baudrate: 57600", "baudrate: fast", "valid integer", None),
    ("baud-zero", "baudrate: 57600", "baudrate: 0", "greater than 0", None),
    ("baud-float", "baudrate: 115200", "baudrate: 115200.5", "valid integer", None),
    ("latency-text", "latency_ms: 16", "latency_ms: slow", "valid number", None),
    ("latency-negative", "latency_ms: 16", "latency_ms: -16", "greater than 0", None),
    ("protocol-1", "protocol: 2.0", "protocol: 1.0", "only Protocol 2.0", None),
    (
        "mode-velocity",
        "operating_mode: extended_position",
        "operating_mode: velocity",
        "'position' or 'extended_position'",
        None,
    ),
    ("move-velocity-inf", "move_velocity_rad_s: 1.0", "move_velocity_rad_s: .inf", "finite", None),
    (
        "retries-negative",
        "status_retries: 1 ",
        "status_retries: -1 ",
        "greater than or equal to 0",
        None,
    ),
    (
        "torque-off-text",
        "torque_off_on_close: true",
        "torque_off_on_close: maybe",
        "valid boolean",
        None,
    ),
    ("sensor-rate-zero", "rate_hz: 80 ", "rate_hz: 0 ", "greater than 0", None),
    ("control-rate-zero", "rate_hz: 20 ", "rate_hz: 0 ", "greater than 0", None),
    ("board-id-range", "board_id: 1", "board_id: 256", "less than or equal to 255", None),
    (
        "channels-list",
        "channels: {a1: 0, a2: 1, a3: 2, p1: 3, p2: 4, p3: 5, s: 6}",
        "channels: [0, 1, 2, 3, 4, 5, 6]",
        "valid dictionary",
        None,
    ),
    ("channels-text", "channels: {a1: 0,", "channels: {a1: x,", "valid integer", None),
    ("channels-duplicate", "a2: 1, a3: 2,", "a2: 0, a3: 2,", "distinct", None),
    ("channels-negative", "p1: 3,", "p1: -3,", "0..63", None),
    (
        "channel-missing-active",
        "channels: {a1: 0, a2: 1, a3: 2,",
        "channels: {a1: 0, a2: 1,",
        "no tension sensor channel",
        None,
    ),
    ("bad-lines-zero", "max_bad_lines: 5", "max_bad_lines: 0", "greater than or equal to 1", None),
    ("timeout-text", "  timeout_s: 0.5", "  timeout_s: half", "valid number", None),
    ("limits-text", "tension_max_n: 250", "tension_max_n: lots", "valid number", None),
    (
        "limits-order",
        "position_max_rad: 40.0",
        "position_max_rad: -50.0",
        "greater than position_min_rad",
        None,
    ),
    ("limits-nan", "current_max_a: 6.0", "current_max_a: .nan", "finite", None),
    ("limits-list", "limits:\n", "limits: [1, 2]\nlimits_was:\n", "valid dictionary", None),
    (
        "tension-min-order",
        "tension_min_n: 5 ",
        "tension_min_n: 300 ",
        "greater than tension_min_n",
        "tension_max_n:",
    ),
    (
        "samples-zero",
        "samples_per_step: 4",
        "samples_per_step: 0",
        "greater than or equal to 1",
        None,
    ),
    ("relax-2", "relax: 0.7", "relax: 2", "less than or equal to 1", None),
    (
        "travel-zero",
        "max_travel_rad: 5.0",
        "max_travel_rad: 0",
        "greater than 0",
        None,
    ),
    (
        "posture-pair-unknown",
        "posture_pairs: {a1: p1,",
        "posture_pairs: {a1: zz,",
        "'zz' has no tension sensor channel",
        None,
    ),
    ("spool-true", "spool_radius_m: 0.02", "spool_radius_m: true", "valid number", None),
    ("spool-zero", "spool_radius_m: 0.02", "spool_radius_m: 0", "greater than 0", None),
    ("spool-negative", "spool_radius_m: 0.02", "spool_radius_m: -0.02", "greater than 0", None),
    ("spool-nan", "spool_radius_m: 0.02", "spool_radius_m: .nan", "finite", None),
    ("spool-quoted", "spool_radius_m: 0.02", "spool_radius_m: '0.02'", "valid number", None),
    (
        "spool-missing",
        "  spool_radius_m: 0.02",
        "  spool_diameter_m: 0.04",
        r"unknown key 'spool_diameter_m'; did you mean 'spool_radius_m' \(required, not given\)",
        11,
    ),
    (
        "transmission-list",
        "transmission:\n",
        "transmission: []\nold_transmission:\n",
        "valid dictionary",
        None,
    ),
    (
        "transmission-scalar",
        "transmission:\n",
        "transmission: 0.02\nold_transmission:\n",
        "valid dictionary",
        None,
    ),
    ("motors-list", "motors:\n", "motors: [a1, a2]\nold_motors:\n", "valid dictionary", None),
    ("topology-int", TOPOLOGY_LINE, "topology: 5", "", None),
    ("topology-missing", TOPOLOGY_LINE, "topology: nowhere.yaml", "not found", None),
    ("counts-per-n-zero", "counts_per_n: 1000.0", "counts_per_n: 0", "must not be 0", None),
    ("noise-negative", "noise_n: 0.2", "noise_n: -0.2", "greater than or equal to 0", None),
    ("zero-lengths-list", EOF, "zero_lengths_m: [1.67, 1.67, 1.67]", "valid dictionary", None),
    (
        "zero-lengths-missing-wire",
        EOF,
        "zero_lengths_m: {a1: 1.67, a2: 1.67}",
        r"missing active wires \['a3'\]",
        None,
    ),
    (
        "zero-lengths-negative",
        EOF,
        "zero_lengths_m: {a1: 1.67, a2: 1.67, a3: -1}",
        "positive",
        None,
    ),
    (
        "zero-lengths-unknown",
        EOF,
        "zero_lengths_m: {a1: 1.6, a2: 1.6, a3: 1.6, zz: 1.6}",
        "not an active wire",
        None,
    ),
    (
        "zero-lengths-text",
        EOF,
        "zero_lengths_m: {a1: 1.6, a2: long, a3: 1.6}",
        "valid number",
        None,
    ),
    ("unknown-top-key", EOF, "bogus: 1", "unknown key 'bogus'; known: name, topology", None),
    (
        "unknown-motor-key",
        "  torque_off_on_close: true",
        "  torque_of_on_close: true",
        "unknown key 'torque_of_on_close'; did you mean 'torque_off_on_close'\\?",
        None,
    ),
    (
        "misspelt-required-key",
        "  spool_radius_m: 0.02",
        "  spool_radus_m: 0.02",
        r"\[transmission.spool_radus_m\] unknown key 'spool_radus_m'; did you mean "
        r"'spool_radius_m' \(required, not given\)\?$",
        None,
    ),
    (
        "passive-is-active",
        ACTUATION,
        "actuation: {passives: {a1: {law: spring}}}",
        "is an active wire",
        None,
    ),
    ("passive-law", ACTUATION, "actuation: {passive_law: rubber}", "'spring' or 'tension'", None),
    (
        "passive-stiffness",
        ACTUATION,
        "actuation: {passives: {p1: {stiffness_n_per_m: 0}}}",
        "greater than 0",
        None,
    ),
    (
        "duplicate-key",
        "name: paper_rig",
        "name: paper_rig\nname: other",
        "duplicate key 'name'",
        "name: other",
    ),
    ("yaml-syntax", "  board_id: 1", "  board_id: [1", "YAML syntax error", "rate_hz: 80 "),
    ("yaml-tab", "  board_id: 1", "\tboard_id: 1", "YAML syntax error", None),
    ("top-level-list", None, "- a\n- b\n", "valid dictionary", 1),
    ("alias-self", EOF, "x: &a [*a]", "", None),
    ("deep-nesting", EOF, "x: " + "[" * 70 + "]" * 70, "nesting deeper than 64 levels", None),
    (
        "alias-bomb",
        EOF,
        "a: &a [1,1,1,1,1,1,1,1,1,1]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a,*a]\n"
        "c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b,*b]\nd: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c,*c]\n"
        "e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d,*d]\nf: [*e,*e,*e,*e,*e,*e,*e,*e,*e,*e]",
        r"YAML aliases \(\*a\) are not allowed",
        "b: &b [*a",  # the first alias, refused before any expansion
    ),
]


def edited(old, new) -> tuple[str, int]:
    """The edited config text and the 1-based line where the edit starts."""
    text = base_text()
    if old is None:
        return new, 1
    if old is EOF:
        text = text.rstrip("\n") + "\n"
        return text + new + "\n", text.count("\n") + 1
    assert text.count(old) == 1, f"case text {old!r} must occur exactly once"
    i = text.index(old)
    line = text[:i].count("\n") + 1 + (1 if old.startswith("\n") else 0)
    return text.replace(old, new), line


def one_line_error(capsys) -> str:
    captured = capsys.readouterr()
    err = captured.err
    assert "Traceback" not in err, err
    lines = err.strip("\n").split("\n")
    assert len(lines) == 1, err
    assert lines[0].startswith("prismgen: error: "), err
    return lines[0]


def test_the_base_config_is_valid(tmp_path):
    path = tmp_path / "rig.yaml"
    path.write_text(base_text())
    cfg = load_rig_config(path)
    assert cfg.active_wires == ("a1", "a2", "a3")
    assert cfg.spool_radius_m == 0.02


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_rig_config(case, tmp_path, capsys):
    name, old, new, pattern, want_line = case
    text, line = edited(old, new)
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    code = cli.main(["hw", "ping", "--config", str(path), "--emulate"])
    msg = one_line_error(capsys)
    assert code == 2, msg
    m = re.match(rf"prismgen: error: {re.escape(str(path))}:(\d+):(\d+): ", msg)
    assert m, f"no file:line:col in {msg!r}"
    if isinstance(want_line, str):
        line = next(i for i, ln in enumerate(text.split("\n"), 1) if want_line in ln)
    elif want_line is not None:
        line = want_line
    assert int(m.group(1)) == line, msg
    assert re.search(pattern, msg), msg


def test_corpus_size():
    assert len(CASES) >= 40


def test_every_problem_of_a_rig_config_is_listed(tmp_path, capsys):
    """Each with its file:line:col and a did-you-mean for an unknown key, in the file's order."""
    text = base_text().replace("  spool_radius_m: 0.02", "  spool_radus_m: 0.02")
    text = text.replace("  baudrate: 115200", "  baudrat: 115200")
    text = text.replace("  rate_hz: 80 ", "  rate_hz: -80 ")
    path = tmp_path / "rig.yaml"
    path.write_text(text)
    lines = text.split("\n")

    def at(fragment: str) -> str:
        n = next(i for i, ln in enumerate(lines, 1) if fragment in ln)
        return f"{path}:{n}:"

    assert cli.main(["hw", "ping", "--config", str(path), "--emulate"]) == 2
    msg = one_line_error(capsys)
    first = f"prismgen: error: {at('spool_radus_m')}3: [transmission.spool_radus_m] unknown key"
    assert msg.startswith(first), msg
    assert "did you mean 'spool_radius_m' (required, not given)? (problem 1 of 3)" in msg
    assert f"problem 2 of 3: {at('baudrat:')}3: [sensors.baudrat] unknown key 'baudrat'; " in msg
    assert "did you mean 'baudrate'?" in msg
    assert f"problem 3 of 3: {at('rate_hz: -80')}" in msg and "[sensors.rate_hz]" in msg
    assert "more problem" not in msg


def test_spool_radius_true_is_not_one_metre(tmp_path):
    path = tmp_path / "rig.yaml"
    path.write_text(base_text().replace("spool_radius_m: 0.02", "spool_radius_m: true"))
    with pytest.raises(RigConfigError, match=r"\[transmission.spool_radius_m\].*got True"):
        load_rig_config(path)


# Files that cannot be read as a rig config at all: named, never read, exit 2.
def _fifo(tmp_path):
    p = tmp_path / "fifo.yaml"
    os.mkfifo(p)
    return p


def _dev_zero_link(tmp_path):
    p = tmp_path / "zero.yaml"
    p.symlink_to("/dev/zero")  # only stat()ed: a character device is refused unread
    return p


def _big(tmp_path):
    p = tmp_path / "big.yaml"
    p.write_text("# " + "x" * (1 << 20) + "\n")
    return p


def _not_utf8(tmp_path):
    p = tmp_path / "latin1.yaml"
    p.write_bytes(base_text().replace("paper_rig", "r\xe9g").encode("latin-1"))
    return p


def _folder(tmp_path):
    return tmp_path


def _missing(tmp_path):
    return tmp_path / "nope.yaml"


def _empty(tmp_path):
    p = tmp_path / "empty.yaml"
    p.write_text("")
    return p


FILES = [
    (_fifo, "not a regular file"),
    (_dev_zero_link, "not a regular file"),
    (_big, "limited to 1 MB"),
    (_not_utf8, r":5:8: not UTF-8 text \(byte 0xe9"),
    (_folder, "is a directory"),
    (_missing, "cannot read rig config: no such file"),
    (_empty, r"\[transmission\] required section missing \(it needs spool_radius_m\)"),
]


@pytest.mark.parametrize("make, pattern", FILES, ids=[f[0].__name__.strip("_") for f in FILES])
def test_unreadable_rig_config(make, pattern, tmp_path, capsys):
    path = make(tmp_path)
    code = cli.main(["hw", "read", "--config", str(path), "--emulate"])
    msg = one_line_error(capsys)
    assert code == 2, msg
    assert msg.startswith(f"prismgen: error: {path}:"), msg
    assert re.search(pattern, msg), msg


def test_bad_calibration_file_names_its_line(tmp_path, capsys):
    cal = tmp_path / "cal.yaml"
    cal.write_text(
        (RIG.parent / "tension_calibration.yaml")
        .read_text()
        .replace(
            "p2: {offset_counts: 8000.0, gain_n_per_count: 0.001}",
            "p2: {offset_counts: 8000.0, gain_n_per_count: 0}",
        )
    )
    path = tmp_path / "rig.yaml"
    text = base_text().replace(str(RIG.parent / "tension_calibration.yaml"), str(cal))
    text = text.replace("/dev/ttyUSB0", str(tmp_path / "no-motor-port"))
    text = text.replace("/dev/ttyACM0", str(tmp_path / "no-sensor-port"))
    path.write_text(text)
    code = cli.main(["hw", "read", "--config", str(path)])  # hardware mode: fails before opening
    msg = one_line_error(capsys)
    assert code == 2, msg
    line = (
        cal.read_text().split("\n").index("  p2: {offset_counts: 8000.0, gain_n_per_count: 0}") + 1
    )
    assert re.match(rf"prismgen: error: {re.escape(str(cal))}:{line}:\d+: ", msg), msg
    assert "must not be 0" in msg
