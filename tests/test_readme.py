"""Every command line of the README's "What it does" block runs and exits 0, from an empty
folder: with this checkout's code (in process), and from a wheel installed with pip (both
marked slow: `-m slow`, CI's second step)."""

from __future__ import annotations

import os
import re
import shlex
import signal
import socket
import subprocess
import sys
import time
import urllib.request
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


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def serve_then_stop(argv: list[str], env: dict | None, cwd: Path, timeout_s: float = 120.0) -> int:
    """A command that serves (`prismgen view`): run it on a free port (its README line's
    own flags, then --port), wait until the page answers, stop it with Ctrl-C (SIGINT); its
    exit code. -1 if it never answered."""
    port = free_port()
    proc = subprocess.Popen(
        [*argv, "--port", str(port)], env=env, cwd=cwd,
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    end = time.monotonic() + timeout_s
    answered = False
    while time.monotonic() < end and proc.poll() is None:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=2) as r:
                answered = r.status == 200
                break
        except OSError:
            time.sleep(0.5)
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        code = proc.wait(30)
    except subprocess.TimeoutExpired:
        proc.kill()
        code = proc.wait()
    return code if answered else -1


def run_line(command: str, env: dict | None, cwd: Path) -> tuple[int, str]:
    """One README line in a subprocess (the package on `env`'s path): exit code, stderr."""
    argv = [
        sys.executable, "-c",
        "import sys; from prismgen.cli.app import main; sys.exit(main(sys.argv[1:]))",
        *shlex.split(command)[1:],
    ]  # fmt: skip
    if argv[3] == "view":
        return serve_then_stop(argv, env, cwd), ""
    done = subprocess.run(argv, env=env, cwd=cwd, capture_output=True, text=True, timeout=900)
    return done.returncode, done.stderr


def test_the_readme_block_has_the_commands():
    assert len(COMMANDS) >= 12 and all(c.startswith("prismgen ") for c in COMMANDS)


@pytest.mark.slow  # every line end to end (a sweep, form-finding, generating, a server)
def test_every_readme_command_exits_0(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)  # an empty folder: names and `prismgen examples` only
    failures = []
    for command in COMMANDS:  # in order: later lines use what earlier ones wrote
        argv = shlex.split(command)[1:]
        if argv[0] == "view":  # a server: in a process of its own, stopped with Ctrl-C
            code, err = run_line(command, None, tmp_path)
            if code != 0:
                failures.append(f"{command}: exit {code}: {err[-300:]}")
            continue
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


@pytest.mark.slow
def test_every_readme_command_exits_0_from_an_installed_wheel(tmp_path):
    """The wheel built by hatchling, installed by pip (no dependencies, no index: they are
    this environment's), each line run by its console script in an empty folder."""
    builders = pytest.importorskip("hatchling.builders.wheel", reason="needs the test extra")
    dist = tmp_path / "dist"
    (wheel,) = builders.WheelBuilder(str(ROOT)).build(directory=str(dist), versions=["standard"])
    site = tmp_path / "site"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-index",
         "--target", str(site), str(wheel)],
        check=True, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    work = tmp_path / "work"
    work.mkdir()
    env = {
        **os.environ,
        "PYTHONPATH": str(site),
        "PRISMGEN_CACHE_DIR": str(tmp_path / "cache"),
        "PYTHONDONTWRITEBYTECODE": "1",
    }
    where = subprocess.run(
        [sys.executable, "-c", "import prismgen; print(prismgen.__file__)"],
        env=env, cwd=work, capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    assert where.startswith(str(site)), where  # the installed package, not the checkout
    failures = []
    for command in COMMANDS:
        code, err = run_line(command, env, work)
        if code != 0:
            failures.append(f"{command}: exit {code}: {err.strip()[-300:]}")
    assert not failures, "\n".join(failures)
    assert (work / "examples" / "sweep_small.yaml").is_file()
