"""What the "auto" backend chooses on a machine with an empty kernel cache (docs/fast.md).

$PRISMGEN_CACHE_DIR points to an empty folder and building the kernels is replaced by a
stub that records the request and refuses, so nothing is compiled: single configurations
stay NumPy's, a batch below fast.AUTO_MIN_BATCH runs on NumPy, a batch of AUTO_MIN_BATCH
rows asks for the kernels (and that Robot's later batches too), a new Robot starts over.
The slow test compiles for real and checks what fills the cache.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.errors import PrismgenError
from prismgen.fast import kernels as fast

ROOT = Path(__file__).resolve().parent.parent
needs_numba = pytest.mark.skipif(fast.numba_version() is None, reason="numba not installed")


@pytest.fixture
def empty_cache(tmp_path, monkeypatch):
    """An empty cache, "auto", and a kernel builder that refuses (its requests listed)."""
    monkeypatch.setenv("PRISMGEN_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv(fast.BACKEND_ENV, "auto")
    requests: list[str] = []

    def refuse(mod):
        requests.append(mod.__name__)
        raise RuntimeError("auto asked for the compiled kernels")

    monkeypatch.setattr(fast, "kernels", refuse)
    return requests


def _sweep(robot: Robot, base, rows: int) -> np.ndarray:
    """`rows` input vectors around base's, one tension varied by up to 1 %."""
    p = np.tile(base.p, (rows, 1))
    col = robot.module.INPUT_NAMES.index(
        next(n for n in robot.module.INPUT_NAMES if "tension" in n)
    )
    p[:, col] *= np.linspace(0.99, 1.01, rows)
    return p


def test_auto_single_configurations_stay_numpy(empty_cache):
    robot = Robot.load("snelson_p3")
    ref = fast.reference(robot.module)
    assert not fast.compiled_before(ref)
    assert not fast.compiled_before(ref, fast.BATCH_KERNELS)
    if fast.numba_version() is None:
        assert robot.module is ref  # without numba "auto" is NumPy
    else:
        assert fast.backend_name(robot.module) == "numba-batch"
        for name in fast.SCALAR_FUNCTIONS:
            assert getattr(robot.module, name) is getattr(ref, name), name
    res = robot.solve()
    assert res.converged and res.certificate.passed
    assert empty_cache == [] and not fast.kernel_path(ref).exists()


def test_auto_batch_below_the_threshold_runs_on_numpy(empty_cache):
    robot = Robot.load("snelson_p3")
    base = robot.solve(stability=False)
    x, ok, _ = robot.solve_batch(_sweep(robot, base, 64), base.x)  # anchored, slack rule
    assert ok.all()
    assert empty_cache == []
    if fast.numba_version() is not None:
        assert not robot.module.compiled_for(fast.AUTO_MIN_BATCH - 1)
        assert empty_cache == []


@needs_numba
def test_auto_batch_at_the_threshold_asks_for_the_kernels(empty_cache):
    robot = Robot.load("snelson_p3")
    base = robot.solve(stability=False)
    with pytest.raises(PrismgenError, match="auto asked for the compiled kernels"):
        robot.solve_batch(_sweep(robot, base, fast.AUTO_MIN_BATCH), base.x)
    assert len(empty_cache) == 1
    # from then on this Robot's batches, however small, use the kernels
    assert robot.module.compiled_for(1)
    with pytest.raises(PrismgenError, match="auto asked"):
        robot.solve_batch(_sweep(robot, base, 4), base.x)
    # a new Robot on the same (still empty) cache starts on NumPy again
    again = Robot.load("snelson_p3")
    assert not again.module.compiled_for(1)
    assert again.solve_batch(_sweep(again, base, 4), base.x)[1].all()
    assert len(empty_cache) == 2


def test_docs_give_the_threshold():
    text = (ROOT / "docs" / "fast.md").read_text()
    m = re.search(r"`fast\.AUTO_MIN_BATCH` = ([\d,]+)", text)
    assert m and int(m[1].replace(",", "")) == fast.AUTO_MIN_BATCH
    assert f"{fast.AUTO_MIN_BATCH:,}" in (ROOT / "README.md").read_text()
    for name in (*fast.SCALAR_KERNELS, *fast.BATCH_KERNELS):
        assert f"`{name}`" in text, name


@pytest.mark.slow
@needs_numba
def test_what_fills_the_cache(tmp_path, monkeypatch):
    """Compiles for real: a solve_batch compiles newton_batch (BATCH_KERNELS), from then on
    "auto" Robots batch on the kernels; a solve with "numba" compiles the
    single-configuration kernels, then "auto" is "numba"."""
    monkeypatch.setenv("PRISMGEN_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv(fast.BACKEND_ENV, "auto")
    loaded = Robot.load("snelson_p3")
    ref = fast.reference(loaded.module)
    base = loaded.solve(stability=False)
    compiled = Robot(loaded.topology, ref, backend="numba")
    assert compiled.solve_batch(_sweep(compiled, base, 64), base.x)[1].all()
    assert fast.compiled_before(ref, fast.BATCH_KERNELS)
    assert not fast.compiled_before(ref, ("residual_batch",))  # solve_batch does not use it
    assert not fast.compiled_before(ref)  # residual not compiled
    later = Robot.load("snelson_p3")
    assert fast.backend_name(later.module) == "numba-batch"
    assert later.module.compiled_for(1)  # auto remembers: batches use the kernels
    assert later.module.residual is ref.residual  # single configurations stay NumPy's
    assert later.solve_batch(_sweep(later, base, 4), base.x)[1].all()
    assert compiled.solve(stability=False).converged
    assert fast.compiled_before(ref)
    assert fast.backend_name(Robot.load("snelson_p3").module) == "numba"
