"""Packaging: the wheel carries the shipped data, prismgen finds it, and tests leave no trace.

The wheel is built in-process with hatchling (the build backend) and unpacked into a
temporary folder that stands in for site-packages; .ci/run also installs it with pip into a
fresh venv and runs the CLI from a temporary folder.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

from prismgen import paths
from prismgen.errors import PrismgenError
from prismgen.model.loader import load_topology
from prismgen.symbolic import codegen

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
LEAK_ENV = "PRISMGEN_TEST_DELIBERATE_LEAK"


def _tree(folder: Path) -> set[str]:
    """Files under folder, relative, without bytecode (what git and the wheel hold)."""
    return {
        str(p.relative_to(folder))
        for p in folder.rglob("*")
        if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".pyc"
    }


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    builders = pytest.importorskip("hatchling.builders.wheel", reason="needs the test extra")
    out = tmp_path_factory.mktemp("wheel")
    (artifact,) = builders.WheelBuilder(str(ROOT)).build(directory=str(out), versions=["standard"])
    return Path(artifact)


def test_pyproject_maps_each_shipped_folder_into_the_package():
    wheel_cfg = PYPROJECT["tool"]["hatch"]["build"]["targets"]["wheel"]
    assert wheel_cfg["sources"] == {name: f"prismgen/data/{name}" for name in paths.SHIPPED}
    assert set(wheel_cfg["only-include"]) == {"prismgen", *paths.SHIPPED}


def test_wheel_carries_every_shipped_file_once(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    assert len(names) == len(set(names))
    tops = {n.split("/")[0] for n in names}
    assert tops == {"prismgen", "prismgen-0.1.0.dist-info"}, tops
    for name in (*paths.SHIPPED, "paper"):
        prefix = f"prismgen/data/{name}/"
        source = ROOT / name if name != "paper" else ROOT / "prismgen" / "data" / "paper"
        in_wheel = {n[len(prefix) :] for n in names if n.startswith(prefix)}
        assert in_wheel == _tree(source), name
        assert in_wheel, name
    assert "prismgen/data/codegen/paper_triangular_2stage__paper.py" in names
    assert "prismgen/data/hardware/firmware/prismgen_tension/prismgen_tension.ino" in names


def test_wheel_entry_points(wheel):
    text = zipfile.ZipFile(wheel).read("prismgen-0.1.0.dist-info/entry_points.txt").decode()
    for line in (
        "[console_scripts]",
        "prismgen = prismgen.cli.app:main",
        "[prismgen.topologies]",
        "shipped = prismgen.model.registry:shipped_topologies",
        "shipped_families = prismgen.formfind.families",
        "[prismgen.motor_backends]",
        "dynamixel = prismgen.hardware.dynamixel:DynamixelBus",
        "[prismgen.sensor_backends]",
        "serial = prismgen.hardware.sensors:SerialTensionSensors",
    ):
        assert line in text.splitlines(), line


INSTALLED_CHECK = r"""
import sys
from pathlib import Path

site, out = Path(sys.argv[1]), sys.argv[2]
import prismgen
from prismgen import paths
from prismgen.cli import app as cli
from prismgen.symbolic import codegen
from prismgen.model import registry
from prismgen.hardware.config import load_rig_config

data = site / "prismgen" / "data"
assert Path(prismgen.__file__).parent == site / "prismgen", prismgen.__file__
for name in paths.SHIPPED:
    assert paths.shipped_dir(name) == data / name, (name, paths.shipped_dir(name))
assert registry.shipped_dir() == data / "topologies"
paper = registry.get_topology("paper_triangular_2stage")
for formulation in ("general", "paper"):
    assert codegen.module_path(paper, formulation).parent == data / "codegen"
    codegen.load_generated(paper, formulation, regenerate=False)  # raises if unusable
rig = load_rig_config(data / "hardware" / "paper_rig.yaml")
assert rig.topology.resolve() == (data / "topologies" / "paper_triangular_2stage.yaml").resolve()
assert cli.main(["list"]) == 0
# the README's lines that read examples/ work after `prismgen examples examples`
assert cli.main(["examples", "examples"]) == 0
from prismgen.sweep import run as sweep
assert len(sweep.designs(sweep.load_spec("examples/sweep_small.yaml"))) == 8
assert cli.main(["examples", "examples"]) == 2  # refuses to replace them without --force
sys.exit(cli.main(["solve", "paper_triangular_2stage", "--json", out]))
"""


def test_unpacked_wheel_finds_its_data_from_any_folder(wheel, tmp_path):
    site, elsewhere, cache = tmp_path / "site", tmp_path / "elsewhere", tmp_path / "cache"
    zipfile.ZipFile(wheel).extractall(site)
    elsewhere.mkdir()
    env = {**os.environ, "PYTHONPATH": str(site), paths.CACHE_ENV: str(cache)}
    out = elsewhere / "out.json"
    proc = subprocess.run(
        [sys.executable, "-c", INSTALLED_CHECK, str(site), str(out)],
        cwd=elsewhere,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "paper_triangular_2stage" in proc.stdout and str(site) in proc.stdout
    assert json.loads(out.read_text())["converged"] is True
    assert _tree(elsewhere / "examples") == _tree(ROOT / "examples")
    assert not cache.exists(), "the shipped modules were regenerated"
    assert "regenerating" not in proc.stderr


# --- where the data is found -------------------------------------------------------------


def _fake_install(monkeypatch, root: Path, *, packaged: bool, checkout: bool) -> None:
    package = root / "prismgen"
    package.mkdir(parents=True)
    for name in paths.SHIPPED:
        if packaged:
            (package / "data" / name).mkdir(parents=True)
        if checkout:
            (root / name).mkdir()
    if checkout:
        (root / "pyproject.toml").write_text("")
    monkeypatch.setattr(paths, "PACKAGE_DIR", package)
    monkeypatch.setattr(paths, "CHECKOUT_DIR", root)


def test_package_data_comes_before_the_checkout(monkeypatch, tmp_path):
    _fake_install(monkeypatch, tmp_path, packaged=True, checkout=True)
    for name in paths.SHIPPED:
        assert paths.shipped_dir(name) == tmp_path / "prismgen" / "data" / name


def test_checkout_folders_without_package_data(monkeypatch, tmp_path):
    _fake_install(monkeypatch, tmp_path, packaged=False, checkout=True)
    assert paths.shipped_dir("codegen") == tmp_path / "codegen"


def test_site_packages_neighbours_are_not_a_checkout(monkeypatch, tmp_path):
    _fake_install(monkeypatch, tmp_path, packaged=False, checkout=True)
    (tmp_path / "pyproject.toml").unlink()  # e.g. another distribution's `codegen` package
    with pytest.raises(PrismgenError, match="cannot find prismgen's shipped codegen/"):
        paths.shipped_dir("codegen")
    assert not paths.is_shipped_topology(tmp_path / "topologies" / "x.yaml")
    assert not paths.is_shipped_codegen_dir(tmp_path / "codegen")
    with pytest.raises(ValueError, match="unknown shipped folder"):
        paths.shipped_candidates("benchmarks")


def test_user_cache_dir_precedence(monkeypatch, tmp_path):
    monkeypatch.setenv(paths.CACHE_ENV, str(tmp_path / "mine"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert paths.user_cache_dir() == tmp_path / "mine"
    monkeypatch.delenv(paths.CACHE_ENV)
    assert paths.user_cache_dir() == tmp_path / "xdg" / "prismgen"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert paths.user_cache_dir() == tmp_path / "home" / ".cache" / "prismgen"


def test_user_files_generate_into_the_session_cache(tmp_path):
    import conftest

    shipped = paths.shipped_dir("topologies") / "snelson_p3.yaml"
    assert codegen.module_path(load_topology(shipped)).parent == paths.shipped_dir("codegen")
    mine = tmp_path / "mine.yaml"
    mine.write_bytes(shipped.read_bytes())
    report = codegen.generate(load_topology(mine))
    assert report.regenerated
    assert report.path.parent == conftest.SESSION_CACHE_DIR / "codegen"
    assert paths.user_cache_dir() == conftest.SESSION_CACHE_DIR != conftest.USER_CACHE_DIR
    assert Path.home() == conftest.SESSION_HOME  # code that ignores the variable writes there


# --- the suite leaves no trace -----------------------------------------------------------


def _child_pytest(tmp_path: Path, *args: str, extra_env: dict[str, str] | None = None):
    """Run pytest on a few tests with HOME (and so the default user cache) in tmp_path."""
    home, tmp = tmp_path / "home", tmp_path / "tmp"
    home.mkdir()
    tmp.mkdir()
    env = {
        k: v
        for k, v in os.environ.items()
        if k not in (paths.CACHE_ENV, "XDG_CACHE_HOME", "PRISMGEN_CODEGEN_DIR")
    }
    env.update(HOME=str(home), TMPDIR=str(tmp), **(extra_env or {}))
    proc = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider", *args],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    return proc, home / ".cache" / "prismgen", tmp


def test_session_leaves_no_trace(tmp_path):
    """Tests that generate code and load the test plugin, run with HOME in a temp folder."""
    import conftest

    before = conftest._distributions(conftest._ORIGINAL_SYS_PATH)
    proc, user_cache, tmp = _child_pytest(
        tmp_path,
        "tests/test_registry.py",
        "tests/test_packaging.py::test_user_files_generate_into_the_session_cache",
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "skipped" not in out and "left a trace" not in out, out
    assert "changed during the session" not in out, out
    assert not user_cache.exists(), sorted(user_cache.rglob("*"))
    assert not list(tmp.glob("prismgen-tests-*")), "the session folder was not removed"
    assert conftest._distributions(conftest._ORIGINAL_SYS_PATH) == before


if os.environ.get(LEAK_ENV):  # only in the child session of test_a_trace_fails_the_session

    def test_deliberate_leak():
        """Writes where a test must not (the user's default cache): the session must fail."""
        target = Path.home() / ".cache" / "prismgen" / "codegen" / "leak.py"
        target.parent.mkdir(parents=True)
        target.write_text("# left behind by a test\n")


def test_a_trace_fails_the_session(tmp_path):
    proc, user_cache, _ = _child_pytest(
        tmp_path,
        "tests/test_packaging.py::test_deliberate_leak",
        extra_env={LEAK_ENV: "1"},
    )
    out = proc.stdout + proc.stderr
    assert "1 passed" in out, out
    assert proc.returncode == pytest.ExitCode.TESTS_FAILED, out
    assert "the test session left a trace" in out
    line = next(x for x in out.splitlines() if x.startswith("default cache: new "))
    assert line.endswith("/home/.cache/prismgen/codegen/leak.py"), line
    assert not user_cache.exists()  # the leak went to the session's HOME, now removed


def test_readme_test_command_is_what_ci_runs():
    readme = (ROOT / "README.md").read_text().splitlines()
    commands = [line.strip() for line in readme if "pytest" in line and "pip" in line]
    assert commands, "README has no test command"
    ci = (ROOT / ".ci" / "run").read_text()
    for command in commands:
        assert "plugin_pkg" not in command
        assert command in ci, command
