"""Batched equilibria, NumPy against the compiled kernels (prismgen[fast]), side by side.

The case is the paper robot's servo sweep: the rig actuation (actives held at their
lengths, passives springs, the saddle held), 10,000 configurations with the three active
lengths each offset uniformly within +-2 mm of the rig equilibrium (seeded), solved by
`Robot.solve_batch` from that equilibrium. Both backends run the same iteration
(prismgen.statics.batch.newton_batch_numpy and the kernel's newton1); the run checks that they
converge on the same configurations and agree to 1e-9 (relative) before timing.

Warm single solve: one servo step (a1 +0.1 mm) from the previous equilibrium, the way a
control loop asks for it: `Robot.solve_batch` on one configuration (Newton with the
residual test and the slack rule). The certified `Robot.solve` of the same step (result
object, balance certificate, minimum-norm forces) is timed beside it as
`certified_solve_ms_*`.

BLAS runs single-threaded in this process (OPENBLAS_NUM_THREADS=1 and friends, set before
NumPy is imported): its idle threads spin and take the second core from numba's threads,
and the NumPy path's small matrices gain nothing from them (measured: 7.4k/s against
8.2k/s with them, within the noise of this shared machine).

    python benchmarks/bench_batch.py --json OUT [--quick] [--repeats N]

writes {numpy_per_s, compiled_per_s, warm_solve_ms_numpy, warm_solve_ms_compiled, ...}
(medians of the repeats) and prints the ratios of the same run.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from prismgen.api import Robot  # noqa: E402
from prismgen.fast import kernels as fast  # noqa: E402
from prismgen.model.overrides import rig_actuation  # noqa: E402

SERVOS = ("a1.length", "a2.length", "a3.length")


def servo_sweep(robot: Robot, rig, n: int, seed: int = 0) -> np.ndarray:
    mod = robot.module
    p_rig = robot.input_vector(robot.effective_topology(rig_laws(robot), rig))
    rng = np.random.default_rng(seed)
    p_batch = np.tile(p_rig, (n, 1))
    for name in SERVOS:
        p_batch[:, mod.INPUT_NAMES.index(name)] += rng.uniform(-0.002, 0.002, n)
    return p_batch


def rig_laws(robot: Robot) -> dict[str, str]:
    """The rig actuation: actives held at their lengths, passives springs."""
    return rig_actuation(robot.topology)


def median_time(fn, repeats: int) -> float:
    runs = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - t)
    return statistics.median(runs)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="OUT", help="write the figures as JSON to OUT")
    ap.add_argument("--quick", action="store_true", help="1,000 configurations, fewer repeats")
    ap.add_argument("--repeats", type=int, default=5, help="timed runs per case (median)")
    args = ap.parse_args(argv)
    if fast.numba_version() is None:
        print("numba is not installed: pip install 'prismgen[fast]'", file=sys.stderr)
        return 2
    n = 1000 if args.quick else 10000
    repeats = max(1, 3 if args.quick else args.repeats)

    loaded = Robot.load("paper_triangular_2stage", actuation="tension")
    robots = {
        "numpy": Robot(
            loaded.topology, fast.reference(loaded.module), backend="numpy", actuation="tension"
        ),
        "compiled": Robot(
            loaded.topology, fast.reference(loaded.module), backend="numba", actuation="tension"
        ),
    }
    rigs, compile_s = {}, 0.0
    for name, robot in robots.items():
        t = time.perf_counter()
        base = robot.solve()
        rigs[name] = robot.solve(rig_laws(robot), guess=base)
        assert rigs[name].converged, rigs[name].reason
        if name == "compiled":  # compile (or load from the cache) before timing
            robot.solve_batch(servo_sweep(robot, rigs[name], 64), rigs[name].x)
            robot.solve_batch(servo_sweep(robot, rigs[name], 1), rigs[name].x)
            compile_s = time.perf_counter() - t
    rig = rigs["numpy"]
    p_batch = servo_sweep(robots["numpy"], rig, n)

    # same answers first
    out = {name: robot.solve_batch(p_batch, rig.x) for name, robot in robots.items()}
    (xn, cn, _), (xc, cc, _) = out["numpy"], out["compiled"]
    same_mask = bool(np.array_equal(cn, cc))
    both = cn & cc
    rel = np.abs(xn[both] - xc[both]) / np.maximum(1.0, np.abs(xn[both]))
    agreement = float(rel.max()) if both.any() else float("nan")
    if not same_mask or not agreement <= 1e-9:
        print(f"backends disagree: same mask {same_mask}, max rel diff {agreement:.3g}")
        return 1

    times = {
        name: median_time(lambda r=robot: r.solve_batch(p_batch, rig.x), repeats)
        for name, robot in robots.items()
    }

    # warm single solve: one servo step from the previous equilibrium
    over = dict(rig_laws(loaded), **{"a1.length": rig.cables["a1"].length_m + 1e-4})
    step_p = robots["numpy"].input_vector(robots["numpy"].effective_topology(over, rig))[None]
    n_warm = 300 if args.quick else 2000
    warm, certified = {}, {}
    for name, robot in robots.items():
        x_prev = rigs[name].x
        xs, ok, _ = robot.solve_batch(step_p, x_prev)
        assert ok[0]
        warm[name] = median_time(lambda r=robot, x=x_prev: r.solve_batch(step_p, x), n_warm)
        res = robot.solve(over, guess=rigs[name], stability=False)
        assert res.converged, res.reason
        assert np.allclose(res.x, xs[0], rtol=0, atol=1e-7), "the two routes disagree"
        certified[name] = median_time(
            lambda r=robot, g=rigs[name]: r.solve(over, guess=g, stability=False), n_warm // 4
        )

    result = {
        "numpy_per_s": n / times["numpy"],
        "compiled_per_s": n / times["compiled"],
        "warm_solve_ms_numpy": warm["numpy"] * 1e3,
        "warm_solve_ms_compiled": warm["compiled"] * 1e3,
        "certified_solve_ms_numpy": certified["numpy"] * 1e3,
        "certified_solve_ms_compiled": certified["compiled"] * 1e3,
        "configurations": n,
        "converged": int(cn.sum()),
        "max_relative_difference": agreement,
        "repeats": repeats,
        "compile_or_cache_load_s": compile_s,
        "numba": fast.numba_version(),
        "numpy": np.__version__,
        "python": platform.python_version(),
        "machine": f"{platform.machine()}, {os.cpu_count()} CPUs",
        "load_average": list(os.getloadavg()),
    }
    print(
        f"paper robot servo sweep, {n} configurations ({int(cn.sum())} converged, "
        f"backends agree to {agreement:.1e}), median of {repeats}:"
    )
    print(
        f"  NumPy     {result['numpy_per_s']:10.0f} equilibria/s\n"
        f"  compiled  {result['compiled_per_s']:10.0f} equilibria/s   "
        f"ratio {result['compiled_per_s'] / result['numpy_per_s']:.1f}x"
    )
    print(
        f"warm single solve (one servo step, solve_batch on one configuration), median of "
        f"{n_warm}:\n"
        f"  NumPy     {result['warm_solve_ms_numpy']:.4f} ms\n"
        f"  compiled  {result['warm_solve_ms_compiled']:.4f} ms   "
        f"ratio {warm['numpy'] / warm['compiled']:.1f}x"
    )
    print(
        "certified Robot.solve of the same step (certificate, result object):\n"
        f"  NumPy     {result['certified_solve_ms_numpy']:.4f} ms\n"
        f"  compiled  {result['certified_solve_ms_compiled']:.4f} ms   "
        f"ratio {certified['numpy'] / certified['compiled']:.1f}x"
    )
    print(f"load average {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
