"""Run a sweep spec on a distributed.LocalCluster (2 worker processes, 1 thread each).

    python benchmarks/dask_localcluster.py SPEC.yaml OUT_DIR

The same as `prismgen sweep SPEC.yaml -o OUT_DIR --scheduler ADDRESS` against a cluster
started here (benchmarks/results/sweep_families/ compares it with local processes).
"""

from __future__ import annotations

import os
import sys
import time

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ[_var] = "1"  # the workers inherit it: the processes are the parallelism

from distributed import LocalCluster  # noqa: E402

from prismgen.sweep import run as sweep  # noqa: E402


def main(argv: list[str]) -> int:
    spec, out = argv
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        start = time.perf_counter()
        summary = sweep.run_sweep(spec, out, scheduler=cluster.scheduler_address)
        print(summary, f"wall {time.perf_counter() - start:.1f} s")
    return summary.exit_code


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
