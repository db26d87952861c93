"""Shared test set-up: a session that leaves no trace.

- Code generated for the tests' own files goes to a temporary cache ($PRISMGEN_CACHE_DIR, set
  here before any test runs, removed at the end), and HOME points to a temporary folder too,
  so that code which ignored the variable would write to a default cache there, not in the
  user's home; a caller's $PRISMGEN_CODEGEN_DIR, $PRISMGEN_TOPOLOGIES_DIR and
  $XDG_CACHE_HOME do not apply to the session.
- The test plugin (tests/plugin_pkg, broken on purpose) is visible to this session only: its
  package and a dist-info holding its entry points are copied into a temporary folder put
  first on sys.path. Nothing is installed.
- At the end the session fails if anything was written to the default prismgen cache of the
  temporary HOME, or if the environment's installed distributions differ from a snapshot
  taken here. The user's own prismgen cache is compared with a snapshot too; a change there
  is reported but does not fail the session (another process may share that cache).
"""

from __future__ import annotations

import importlib
import os
import shutil
import sys
import tempfile
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

from prismgen import paths
from prismgen.model.loader import load_topology
from prismgen.model.registry import shipped_topology_paths
from prismgen.symbolic import codegen

HERE = Path(__file__).resolve().parent
PLUGIN_SRC = HERE / "plugin_pkg"


def _files(root: Path) -> dict[str, tuple[int, int]]:
    """Relative path -> (size, mtime) of every file under root (empty if it does not exist)."""
    if not root.is_dir():
        return {}
    out = {}
    for p in sorted(root.rglob("*")):
        if p.is_file():
            st = p.stat()
            out[str(p.relative_to(root))] = (st.st_size, st.st_mtime_ns)
    return out


def _distributions(search_path: list[str]) -> set[tuple[str, str, str]]:
    """(name, version, location) of every distribution installed on search_path."""
    return {
        (dist.metadata["Name"], dist.version, str(dist.locate_file("")))
        for dist in metadata.distributions(path=search_path)
    }


def _provide_test_plugin(target: Path) -> None:
    """Make tests/plugin_pkg importable, with its entry points, for this process only."""
    pyproject = tomllib.loads((PLUGIN_SRC / "pyproject.toml").read_text())
    project = pyproject["project"]
    (package,) = pyproject["tool"]["setuptools"]["packages"]
    shutil.copytree(
        PLUGIN_SRC / package, target / package, ignore=shutil.ignore_patterns("__pycache__")
    )
    info = target / f"{project['name'].replace('-', '_')}-{project['version']}.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(
        f"Metadata-Version: 2.1\nName: {project['name']}\nVersion: {project['version']}\n"
    )
    lines = []
    for group, entries in project.get("entry-points", {}).items():
        lines += [f"[{group}]", *(f"{k} = {v}" for k, v in entries.items()), ""]
    (info / "entry_points.txt").write_text("\n".join(lines))
    (info / "top_level.txt").write_text(package + "\n")
    sys.path.insert(0, str(target))
    importlib.invalidate_caches()


# --- snapshot first, then redirect (this runs before any test module is imported) ---
USER_CACHE_DIR = paths.user_cache_dir()
_ORIGINAL_SYS_PATH = list(sys.path)
_USER_CACHE_BEFORE = _files(USER_CACHE_DIR)
_DISTRIBUTIONS_BEFORE = _distributions(_ORIGINAL_SYS_PATH)

SESSION_DIR = Path(tempfile.mkdtemp(prefix="prismgen-tests-"))
SESSION_CACHE_DIR = SESSION_DIR / "cache"
SESSION_HOME = SESSION_DIR / "home"
PLUGIN_DIR = SESSION_DIR / "plugin"
SESSION_HOME.mkdir()
for _name in ("PRISMGEN_CODEGEN_DIR", "PRISMGEN_TOPOLOGIES_DIR", "XDG_CACHE_HOME"):
    os.environ.pop(_name, None)
# subprocesses of tests inherit both
os.environ[paths.CACHE_ENV] = str(SESSION_CACHE_DIR)
os.environ["HOME"] = str(SESSION_HOME)
# NumPy kernels unless the caller asks (PRISMGEN_BACKEND=numba runs the suite compiled):
# compiling each test topology's kernels would cost minutes; tests/test_fast.py compares
# the compiled kernels with the NumPy ones explicitly
os.environ.setdefault("PRISMGEN_BACKEND", "numpy")
_provide_test_plugin(PLUGIN_DIR)


def _changes(root: Path, before: dict, after: dict) -> list[str]:
    out = []
    for rel in sorted(set(after) | set(before)):
        if after.get(rel) != before.get(rel):
            what = "removed" if rel not in after else "changed" if rel in before else "new"
            out.append(f"{what} {root / rel}")
    return out


def trace_problems() -> list[str]:
    """What the session left behind: files in the temporary HOME's default prismgen cache,
    installed or removed distributions."""
    default_cache = SESSION_HOME / ".cache" / "prismgen"
    problems = [f"default cache: {c}" for c in _changes(default_cache, {}, _files(default_cache))]
    dists = _distributions(_ORIGINAL_SYS_PATH)
    for name, version, where in sorted(dists ^ _DISTRIBUTIONS_BEFORE):
        what = "installed" if (name, version, where) in dists else "removed"
        problems.append(f"environment: {what} {name} {version} in {where}")
    return problems


def user_cache_changes() -> list[str]:
    """Changes to the user's own prismgen cache since the session started (by anyone)."""
    return _changes(USER_CACHE_DIR, _USER_CACHE_BEFORE, _files(USER_CACHE_DIR))


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    problems, changed = trace_problems(), user_cache_changes()
    shutil.rmtree(SESSION_DIR, ignore_errors=True)
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")

    def say(title: str, lines: list[str], **markup: bool) -> None:
        if reporter is None:
            print(title + ":", *lines, sep="\n  ", file=sys.stderr)
            return
        reporter.write_sep("=", title, **markup)
        for line in lines:
            reporter.write_line(line, **markup)

    if changed:
        say(
            f"{USER_CACHE_DIR} changed during the session (the tests write to "
            f"{SESSION_CACHE_DIR}; was another prismgen running?)",
            changed,
            yellow=True,
        )
    if problems:
        say("the test session left a trace", problems, red=True)
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


def _committed_module_problems() -> dict[str, str]:
    """Read before any test runs (tests regenerate stale modules as a side effect)."""
    out = {}
    for path in shipped_topology_paths():
        topology = load_topology(path)
        forms = ("general", "paper") if path.stem == "paper_triangular_2stage" else ("general",)
        for formulation in forms:
            module = codegen.module_path(topology, formulation)
            text = module.read_text() if module.exists() else None
            problem = (
                "missing"
                if text is None
                else codegen.check_module_text(text, topology, formulation)
            )
            if problem:
                out[f"{module.name}"] = problem
    return out


COMMITTED_MODULE_PROBLEMS = _committed_module_problems()
