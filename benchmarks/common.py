"""Shared helpers: side-by-side timing of two callables, medians, a plain table."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable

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
    out = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return statistics.median(out)


def table(rows: list[list[object]], header: list[str]) -> str:
    cells = [header] + [[f"{c:.4g}" if isinstance(c, float) else str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
    lines = ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)
