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

Compile time: the kernels of the paper robot and of the P = 8, L = 3 paper-family member
built from an empty cache in a fresh process (every kernel entry point compiled once:
numba's import, the kernel file and its machine code; generating the NumPy module first is
not counted), then loaded from that cache in another fresh process.

BLAS runs single-threaded in the main process (OPENBLAS_NUM_THREADS=1 and friends, set
before NumPy is imported): its idle threads spin and take the second core from numba's
threads. The NumPy figures are timed again with NumPy's default threads in a re-executed
subprocess (benchmarks/common.py); the faster of the two is the baseline of the ratios.

Targets, each printed with `met` or `MISSED`: at least 100,000 equilibria/s compiled and a
compiled warm single solve at most 0.1 ms (issue 17); a certified warm solve at most 0.25 ms
on NumPy and 0.1 ms on the kernels, compiling at most 10 s (paper robot) and 30 s
(P = 8, L = 3) (issue 23).

    python benchmarks/bench_batch.py --json OUT [--quick] [--repeats N] [--no-compile]

writes {numpy_per_s, compiled_per_s, warm_solve_ms_numpy, warm_solve_ms_compiled, ...}
(medians of the repeats; the NumPy keys: the faster thread setting, both kept beside) and
prints the ratios of the same run.
"""

from __future__ import annotations

import sys  # noqa: I001
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from common import one_thread_unless_child  # noqa: E402

one_thread_unless_child()  # before NumPy is imported

import argparse  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from common import (  # noqa: E402
    VERDICTS,
    add_threads_child,
    faster,
    numpy_threads,
    rerun_other_threads,
    target_line,
    threads_note,
    verdict_summary,
    write_child_figures,
)

from prismgen.api import Robot  # noqa: E402
from prismgen.fast import kernels as fast  # noqa: E402
from prismgen.model.overrides import rig_actuation  # noqa: E402

SERVOS = ("a1.length", "a2.length", "a3.length")
TARGETS = {
    "compiled_per_s": 100_000,  # issue 17
    "warm_solve_ms_compiled": 0.1,  # issue 17
    "certified_solve_ms_numpy": 0.25,  # issue 23
    "certified_solve_ms_compiled": 0.1,  # issue 23
    "compile_s_paper": 10.0,  # issue 23
    "compile_s_p8_l3": 30.0,  # issue 23
}
COMPILE_CASES = {"paper": "paper robot", "p8_l3": "P = 8, L = 3 paper-family member"}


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


def measure(n: int, repeats: int, quick: bool, numpy_only: bool) -> dict:
    """The sweep, the warm single solve and the certified solve, on NumPy (and on the
    kernels unless numpy_only, after checking that both agree)."""
    loaded = Robot.load("paper_triangular_2stage", actuation="tension")
    ref = fast.reference(loaded.module)
    robots = {"numpy": Robot(loaded.topology, ref, backend="numpy", actuation="tension")}
    if not numpy_only:
        robots["compiled"] = Robot(loaded.topology, ref, backend="numba", actuation="tension")
    rigs, load_s = {}, 0.0
    for name, robot in robots.items():
        t = time.perf_counter()
        base = robot.solve()
        rigs[name] = robot.solve(rig_laws(robot), guess=base)
        assert rigs[name].converged, rigs[name].reason
        if name == "compiled":  # compile (or load from the cache) before timing
            robot.solve_batch(servo_sweep(robot, rigs[name], 64), rigs[name].x)
            robot.solve_batch(servo_sweep(robot, rigs[name], 1), rigs[name].x)
            load_s = time.perf_counter() - t
    rig = rigs["numpy"]
    p_batch = servo_sweep(robots["numpy"], rig, n)

    out = {name: robot.solve_batch(p_batch, rig.x) for name, robot in robots.items()}
    xn, cn, _ = out["numpy"]
    fig: dict = {"threads": numpy_threads(), "configurations": n, "converged": int(cn.sum())}
    if not numpy_only:  # same answers first
        xc, cc, _ = out["compiled"]
        same_mask = bool(np.array_equal(cn, cc))
        both = cn & cc
        rel = np.abs(xn[both] - xc[both]) / np.maximum(1.0, np.abs(xn[both]))
        fig["max_relative_difference"] = float(rel.max()) if both.any() else float("nan")
        fig["same_converged"] = same_mask
        if not same_mask or not fig["max_relative_difference"] <= 1e-9:
            return fig

    for name, robot in robots.items():
        fig[f"{name}_per_s"] = n / median_time(
            lambda r=robot: r.solve_batch(p_batch, rig.x), repeats
        )

    # warm single solve: one servo step from the previous equilibrium
    over = dict(rig_laws(loaded), **{"a1.length": rig.cables["a1"].length_m + 1e-4})
    step_p = robots["numpy"].input_vector(robots["numpy"].effective_topology(over, rig))[None]
    n_warm = 300 if quick else 2000
    fig["warm_repeats"] = n_warm
    for name, robot in robots.items():
        x_prev = rigs[name].x
        xs, ok, _ = robot.solve_batch(step_p, x_prev)
        assert ok[0]
        warm = median_time(lambda r=robot, x=x_prev: r.solve_batch(step_p, x), n_warm)
        res = robot.solve(over, guess=rigs[name], stability=False)
        assert res.converged, res.reason
        assert np.allclose(res.x, xs[0], rtol=0, atol=1e-7), "the two routes disagree"
        certified = median_time(
            lambda r=robot, g=rigs[name]: r.solve(over, guess=g, stability=False), n_warm // 4
        )
        fig[f"warm_solve_ms_{name}"] = warm * 1e3
        fig[f"certified_solve_ms_{name}"] = certified * 1e3
    if not numpy_only:
        fig["compile_or_cache_load_s"] = load_s
    return fig


def report(fig: dict, repeats: int) -> str:
    """What one process measured, and its own targets."""
    t = fig["threads"]
    lines = [f"NumPy with {t}"]
    if "max_relative_difference" in fig:
        lines.append(
            f"paper robot servo sweep, {fig['configurations']} configurations "
            f"({fig['converged']} converged, backends agree to "
            f"{fig['max_relative_difference']:.1e}), median of {repeats}:"
        )
    else:
        lines.append(
            f"paper robot servo sweep, {fig['configurations']} configurations "
            f"({fig['converged']} converged), median of {repeats}:"
        )
    lines.append(f"  NumPy     {fig['numpy_per_s']:10.0f} equilibria/s")
    if "compiled_per_s" in fig:
        lines.append(f"  compiled  {fig['compiled_per_s']:10.0f} equilibria/s")
    lines.append(
        "warm single solve (one servo step, solve_batch on one configuration), median of "
        f"{fig['warm_repeats']}:"
    )
    lines.append(f"  NumPy     {fig['warm_solve_ms_numpy']:.4f} ms")
    if "warm_solve_ms_compiled" in fig:
        lines.append(f"  compiled  {fig['warm_solve_ms_compiled']:.4f} ms")
    lines.append("certified Robot.solve of the same step (certificate, result object):")
    lines.append(f"  NumPy     {fig['certified_solve_ms_numpy']:.4f} ms")
    if "certified_solve_ms_compiled" in fig:
        lines.append(f"  compiled  {fig['certified_solve_ms_compiled']:.4f} ms")
    lines.append(
        target_line(
            f"certified warm solve (servo step), NumPy, {t}",
            fig["certified_solve_ms_numpy"],
            TARGETS["certified_solve_ms_numpy"],
            "ms",
        )
    )
    if "compiled_per_s" in fig:
        lines += [
            target_line(
                f"certified warm solve (servo step), kernels, {t}",
                fig["certified_solve_ms_compiled"],
                TARGETS["certified_solve_ms_compiled"],
                "ms",
            ),
            target_line(
                f"servo sweep, kernels, {t}, equilibria per second",
                fig["compiled_per_s"],
                TARGETS["compiled_per_s"],
                at_least=True,
                fmt=".0f",
            ),
            target_line(
                f"warm single solve (solve_batch, one row), kernels, {t}",
                fig["warm_solve_ms_compiled"],
                TARGETS["warm_solve_ms_compiled"],
                "ms",
                fmt=".4f",
            ),
        ]
    return "\n".join(lines)


# ------------------------------------------------------------------------------ compile time
def compile_child(case: str, out: str) -> int:
    """In a fresh process (the cache folders set by the parent): build the case's module
    (not timed), then compile or load every kernel entry point (timed); write the seconds."""
    from prismgen.formfind.families import prism
    from prismgen.statics.batch import CHORD_RATE
    from prismgen.symbolic.codegen import load_generated

    if case == "paper":
        loaded = Robot.load("paper_triangular_2stage", actuation="tension")
        topo, ref = loaded.topology, fast.reference(loaded.module)
    else:
        topo = prism(8, 3, "paper")
        ref = load_generated(topo, "general")
    robot = Robot(topo, ref, backend="numpy", actuation="tension")
    x, p = robot.initial_x(), robot.input_vector()
    xb, pb = np.tile(x, (4, 1)), np.tile(p, (4, 1))
    t0, c0 = time.perf_counter(), time.process_time()
    view = fast.accelerate(ref)  # every function compiled
    view.residual(x, p)
    view.residual_and_jacobians(x, p, True)
    view.cable_lengths(x[: ref.NQ])
    view.residual_batch(xb, pb)
    view.residual_D_unknowns_batch(xb, pb)
    view.cable_lengths_batch(xb[:, : ref.NQ])
    view.newton_batch(xb, pb, 1e-8, 30, CHORD_RATE, None)
    view.get_kernels().anchor_data(xb, pb, np.array([0], dtype=np.intp))
    seconds, cpu = time.perf_counter() - t0, time.process_time() - c0
    Path(out).write_text(json.dumps({"seconds": seconds, "cpu_s": cpu, "NX": ref.NX}) + "\n")
    return 0


def compile_times(cases: list[str]) -> dict[str, dict]:
    """Each case compiled from an empty cache, then loaded from it, each in a fresh process."""
    out = {}
    for case in cases:
        with tempfile.TemporaryDirectory(prefix="prismgen_bench_compile_") as tmp:
            env = dict(os.environ, PRISMGEN_CACHE_DIR=tmp, PRISMGEN_CODEGEN_DIR=tmp)
            runs = []
            for _ in ("compile", "load"):
                path = Path(tmp) / "seconds.json"
                proc = subprocess.run(
                    [sys.executable, __file__, "--compile-child", case, str(path)],
                    env=env,
                    capture_output=True,
                    text=True,
                )
                if proc.returncode or not path.exists():
                    raise RuntimeError(f"compiling {case} failed:\n{proc.stderr[-4000:]}")
                runs.append(json.loads(path.read_text()))
            out[case] = {"compile_s": runs[0]["seconds"], "load_s": runs[1]["seconds"]}
            out[case]["compile_cpu_s"] = runs[0]["cpu_s"]  # CPU time: less sensitive to load
            out[case]["NX"] = runs[0]["NX"]
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="OUT", help="write the figures as JSON to OUT")
    ap.add_argument(
        "--quick",
        action="store_true",
        help="1,000 configurations, fewer repeats, the paper robot's compile time only",
    )
    ap.add_argument("--repeats", type=int, default=5, help="timed runs per case (median)")
    ap.add_argument("--no-compile", action="store_true", help="do not time compiling")
    ap.add_argument("--compile-child", nargs=2, metavar=("CASE", "OUT"), help=argparse.SUPPRESS)
    add_threads_child(ap)
    args = ap.parse_args(argv)
    if args.compile_child:
        return compile_child(*args.compile_child)
    n = 1000 if args.quick else 10000
    repeats = max(1, 3 if args.quick else args.repeats)
    if args.threads_child:  # NumPy only, with the other thread setting
        fig = measure(n, repeats, args.quick, numpy_only=True)
        print(report(fig, repeats))
        write_child_figures(args.threads_child, fig)
        return 0
    if fast.numba_version() is None:
        print("numba is not installed: pip install 'prismgen[fast]'", file=sys.stderr)
        return 2

    print(
        f"# {time.strftime('%Y-%m-%d %H:%M:%S %Z')}  Python {platform.python_version()}  "
        f"numpy {np.__version__}  numba {fast.numba_version()}  {platform.machine()}, "
        f"{os.cpu_count()} CPUs{'  (--quick)' if args.quick else ''}"
    )
    print(threads_note())
    fig = measure(n, repeats, args.quick, numpy_only=False)
    if "compiled_per_s" not in fig:
        print(
            f"backends disagree: same converged set {fig['same_converged']}, max rel diff "
            f"{fig['max_relative_difference']:.3g}"
        )
        return 1
    print(report(fig, repeats))
    argv_child = ["--repeats", str(args.repeats)] + (["--quick"] if args.quick else [])
    child_text, child = rerun_other_threads(__file__, argv_child)
    print(f"-- NumPy again with {child['threads']} (subprocess):")
    print(child_text.rstrip())
    other = child["figures"]

    # ratios against the faster NumPy setting
    result = dict(fig)
    settings = (fig["threads"], other["threads"])
    print("ratios, kernels against NumPy's faster thread setting:")
    for key, label, unit, higher in (
        ("numpy_per_s", "servo sweep", "equilibria/s", True),
        ("warm_solve_ms_numpy", "warm single solve", "ms", False),
        ("certified_solve_ms_numpy", "certified Robot.solve", "ms", False),
    ):
        mine, theirs = fig[key], other[key]
        if higher:  # a throughput: the larger
            best, which = (mine, 0) if mine >= theirs else (theirs, 1)
        else:
            best, which = faster(mine, theirs)
        compiled = fig[key.replace("numpy", "compiled")]
        ratio = compiled / best if higher else best / compiled
        result[key] = best
        result[f"{key}_by_threads"] = {settings[0]: mine, settings[1]: theirs}
        print(
            f"  {label:<22} NumPy {best:.4g} {unit} ({settings[which]}), kernels "
            f"{compiled:.4g} {unit}: ratio {ratio:.1f}x"
        )

    compile_fig: dict[str, dict] = {}
    if not args.no_compile:
        cases = ["paper"] if args.quick else list(COMPILE_CASES)
        compile_fig = compile_times(cases)
        print("compiling the kernels from an empty cache (fresh process), then loading them:")
        for case, c in compile_fig.items():
            print(
                f"  {COMPILE_CASES[case]} (NX = {c['NX']}): compile {c['compile_s']:.1f} s "
                f"({c['compile_cpu_s']:.1f} s CPU), load from the cache {c['load_s']:.2f} s"
            )
            result[f"compile_s_{case}"] = c["compile_s"]
            result[f"cache_load_s_{case}"] = c["load_s"]
            result[f"compile_cpu_s_{case}"] = c["compile_cpu_s"]
    why = "not measured (--no-compile)" if args.no_compile else "not measured (--quick)"
    for case, label in COMPILE_CASES.items():
        c = compile_fig.get(case)
        print(
            target_line(
                f"compile the kernels, {label}",
                None if c is None else c["compile_s"],
                TARGETS[f"compile_s_{case}"],
                "s",
                fmt=".1f",
                unmeasured=why,
            )
        )
    verdicts = child["verdicts"] + VERDICTS
    print(verdict_summary(verdicts))
    print(f"load average {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    result.update(
        repeats=repeats,
        numba=fast.numba_version(),
        numpy=np.__version__,
        python=platform.python_version(),
        machine=f"{platform.machine()}, {os.cpu_count()} CPUs",
        load_average=list(os.getloadavg()),
        other_threads=other,
        verdicts=verdicts,
    )
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
