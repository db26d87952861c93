"""Shared helpers: side-by-side timing, medians, a plain table, the one target/verdict line,
and NumPy timed with its default threads and with one (the benchmark re-executed).

Nothing here imports NumPy: a benchmark imports this module first and may still choose
NumPy's threads (`one_thread_unless_child`) before NumPy is imported.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

BLOCK_S = 0.02  # each timed block repeats one callable for about this long


def interleaved(
    ours: Callable[[], object], baseline: Callable[[], object], repeats: int
) -> tuple[float, float]:
    """Median seconds per call of each, timed side by side (see side_by_side)."""
    a, b = side_by_side([ours, baseline], repeats)
    return a, b


def side_by_side(fns: list[Callable[[], object]], repeats: int) -> list[float]:
    """Median seconds per call of each callable, timed in alternating blocks in one process.

    Each block repeats one callable for about BLOCK_S (at least one call), so that noise
    hits all of them and the first, cold-cache call after a switch weighs little.
    """

    def block_size(fn):
        t = time.perf_counter()
        fn()
        fn()
        once = (time.perf_counter() - t) / 2
        return max(1, int(BLOCK_S / max(once, 1e-9)))

    sizes = [block_size(fn) for fn in fns]
    times: list[list[float]] = [[] for _ in fns]
    for _ in range(repeats):
        for fn, n, out in zip(fns, sizes, times):
            t = time.perf_counter()
            for _ in range(n):
                fn()
            out.append((time.perf_counter() - t) / n)
    return [statistics.median(t) for t in times]


def median_time(fn: Callable[[], object], repeats: int) -> float:
    """Median seconds of `repeats` calls of fn, each timed alone."""
    out = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return statistics.median(out)


def table(rows: list[list[object]], header: list[str]) -> str:
    """Right-aligned columns, floats to 4 significant digits."""
    cells = [header] + [[f"{c:.4g}" if isinstance(c, float) else str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
    lines = ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


# ------------------------------------------------------------------------- targets
VERDICTS: list[dict] = []  # every target_line of this process, in order
MET, MISSED = "met", "MISSED"


def target_line(
    label: str,
    value: float | bool | None,
    target: float | bool,
    unit: str = "",
    *,
    at_least: bool = False,
    fmt: str = ".3g",
    unmeasured: str = "not measured",
) -> str:
    """The one way a benchmark prints a target: its figure beside it and `met` or `MISSED`.

    A number meets `target` when it is at most (or, with at_least, at least) the target; a
    bool when it equals it; NaN never does. `value` None prints `unmeasured` instead of a
    verdict (e.g. "not measured (--quick)"). The verdict is also kept in VERDICTS.
    """
    if isinstance(target, bool):
        shown = "-" if value is None else ("yes" if value else "no")
        rule = f"target: {'yes' if target else 'no'}"
        ok = value is not None and bool(value) == target
    else:
        shown = "-" if value is None else f"{value:{fmt}} {unit}".rstrip()
        rule = f"target {'>=' if at_least else '<='} {target:g} {unit}".rstrip()
        v = float(value) if value is not None else math.nan
        ok = math.isfinite(v) and (v >= target if at_least else v <= target)
    verdict = unmeasured if value is None else (MET if ok else MISSED)
    VERDICTS.append(
        {
            "label": label,
            "value": value if isinstance(value, bool) or value is None else float(value),
            "target": target,
            "unit": unit,
            "at_least": at_least,
            "verdict": verdict,
        }
    )
    return f"{label:<72} {shown:>10}   {rule:<20} {verdict}"


def verdict_summary(verdicts: list[dict] | None = None) -> str:
    """One line: how many targets were met, missed and not measured (the lines above say
    which)."""
    verdicts = VERDICTS if verdicts is None else verdicts
    met = sum(v["verdict"] == MET for v in verdicts)
    missed = sum(v["verdict"] == MISSED for v in verdicts)
    other = len(verdicts) - met - missed
    return f"targets: {met} met, {missed} MISSED" + (f", {other} not measured" if other else "")


# ------------------------------------------------------------------------- NumPy's threads
THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
CHILD_FLAG = "--threads-child"
ONE, DEFAULT = "1 thread", "default threads"


def numpy_threads() -> str:
    """This process's NumPy (BLAS) threads as set before NumPy was imported: ONE when every
    THREAD_VARS is 1, else DEFAULT."""
    return ONE if all(os.environ.get(v) == "1" for v in THREAD_VARS) else DEFAULT


def is_threads_child(argv: list[str] | None = None) -> bool:
    """True in the subprocess that `rerun_other_threads` started."""
    return CHILD_FLAG in (sys.argv if argv is None else argv)


def one_thread_unless_child() -> None:
    """Set THREAD_VARS to 1 (call before NumPy is imported), except in the re-executed
    benchmark, which keeps the threads its parent gave it."""
    if not is_threads_child():
        for var in THREAD_VARS:
            os.environ.setdefault(var, "1")


def add_threads_child(ap: argparse.ArgumentParser) -> None:
    """The hidden option through which a benchmark runs as the other thread setting's child."""
    ap.add_argument(CHILD_FLAG, metavar="OUT", help=argparse.SUPPRESS)


def other_threads_env() -> dict[str, str]:
    """The environment for the other setting: ONE -> the variables removed, DEFAULT -> 1."""
    env = dict(os.environ)
    for var in THREAD_VARS:
        if numpy_threads() == ONE:
            env.pop(var, None)
        else:
            env[var] = "1"
    return env


def other_threads() -> str:
    return DEFAULT if numpy_threads() == ONE else ONE


def threads_note() -> str:
    """How the two settings are timed (printed by every benchmark that times NumPy)."""
    return (
        f"NumPy threads: this process runs with {numpy_threads()}; the figures with "
        f"{other_threads()} come from the same benchmark re-executed in a subprocess with "
        + "/".join(THREAD_VARS)
        + (" unset" if numpy_threads() == ONE else "=1")
        + " before NumPy is imported"
    )


def write_child_figures(path: str | os.PathLike[str], figures: dict) -> None:
    """In the child: its figures and verdicts, for the parent to read."""
    payload = {"threads": numpy_threads(), "figures": figures, "verdicts": VERDICTS}
    Path(path).write_text(json.dumps(payload, indent=1, default=float) + "\n")


def rerun_other_threads(
    script: str | os.PathLike[str], argv: list[str], timeout_s: float | None = None
) -> tuple[str, dict]:
    """Re-execute `script argv` with NumPy's other thread setting; returns its printed
    report and what it wrote with write_child_figures ({threads, figures, verdicts})."""
    with tempfile.TemporaryDirectory(prefix="prismgen_bench_threads_") as tmp:
        out = Path(tmp) / "figures.json"
        proc = subprocess.run(
            [sys.executable, str(script), *argv, CHILD_FLAG, str(out)],
            env=other_threads_env(),
            capture_output=True,
            text=True,
            timeout=timeout_s,
        )
        if not out.exists():
            raise RuntimeError(
                f"{Path(script).name} with {other_threads()} failed (exit {proc.returncode}):\n"
                + proc.stdout[-2000:]
                + proc.stderr[-4000:]
            )
        return proc.stdout, json.loads(out.read_text())


def faster(a: float, b: float) -> tuple[float, int]:
    """The smaller of two times and which (0 or 1); NaN loses."""
    if not math.isfinite(b) or (math.isfinite(a) and a <= b):
        return a, 0
    return b, 1
