"""Every command line of the README's "What it does" block runs and exits 0."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from prismgen.cli.app import main

ROOT = Path(__file__).resolve().parent.parent


def readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    block = text.split("## What it does", 1)[1]
    block = re.search(r"```\n(.*?)```", block, re.S).group(1)
    out = []
    for line in block.splitlines():
        line = line.split("  #", 1)[0].strip()
        out += [part.strip() for part in line.split(";") if part.strip()]
    return out


COMMANDS = readme_commands()


def test_the_readme_block_has_the_commands():
    assert len(COMMANDS) >= 12 and all(c.startswith("prismgen ") for c in COMMANDS)


def test_every_readme_command_exits_0(tmp_path, monkeypatch, capsys):
    for name in ("topologies", "examples", "hardware"):
        (tmp_path / name).symlink_to(ROOT / name)
    monkeypatch.chdir(tmp_path)
    failures = []
    for command in COMMANDS:  # in order: later lines use what earlier ones wrote
        argv = shlex.split(command)[1:]
        try:
            code = main(argv)
        except SystemExit as exc:
            code = exc.code
        if code != 0:
            failures.append(f"{command}: exit {code}: {capsys.readouterr().err.strip()[-300:]}")
    assert not failures, "\n".join(failures)
    for written in ("quad2.yaml", "out.json", "motion.csv", "calibration.json", "robot.glb"):
        assert (tmp_path / written).stat().st_size > 0


@pytest.mark.parametrize("name", ["inputs.csv", "targets.csv", "measured_nodes.csv"])
def test_example_tables_exist(name):
    assert (ROOT / "examples" / name).read_text().count("\n") >= 9
