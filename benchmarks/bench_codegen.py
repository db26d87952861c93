"""Code generation benchmarks: for every shipped topology, the time to generate its module
(forced, into a temporary directory: the committed codegen/ is not touched), its size, and
the evaluation time of the generated functions, one configuration at a time and batched
(B configurations per call, reported per configuration). The paper robot is also generated
in the `paper` formulation, and the P = 6, L = 3 member of the `paper` family is generated
to show that it finishes (issue 3, item 5: the target, printed with `met` or `MISSED`).
Prints medians in tables. The evaluation runs with NumPy's default threads and again with
one, in a re-executed subprocess that loads the modules generated here (benchmarks/common.py).

    python benchmarks/bench_codegen.py [--quick]
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import sys
import tempfile
import time
from pathlib import Path

# nothing may be written to the repository: any implicit load goes to a temporary folder too
TMP = Path(tempfile.mkdtemp(prefix="prismgen_bench_codegen_"))
os.environ["PRISMGEN_CODEGEN_DIR"] = str(TMP)

import numpy as np  # noqa: E402
import sympy  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import (  # noqa: E402
    add_threads_child,
    median_time,
    numpy_threads,
    other_threads,
    rerun_other_threads,
    table,
    target_line,
    threads_note,
    verdict_summary,
    write_child_figures,
)

from prismgen.api import Robot  # noqa: E402
from prismgen.formfind.families import prism  # noqa: E402
from prismgen.model.loader import load_topology  # noqa: E402
from prismgen.model.registry import shipped_topology_paths  # noqa: E402
from prismgen.paper.robot import PaperRobot  # noqa: E402
from prismgen.symbolic.codegen import generate, load_generated  # noqa: E402

PAPER_NAME = "paper_triangular_2stage"
B = 1000


def header() -> str:
    return (
        f"# {time.strftime('%Y-%m-%d %H:%M:%S %Z')}  Python {platform.python_version()}  "
        f"numpy {np.__version__}  sympy {sympy.__version__}  {platform.machine()}, "
        f"{os.cpu_count()} CPUs"
    )


def module_lines(path: Path) -> tuple[int, float]:
    text = path.read_text()
    return text.count("\n"), len(text.encode()) / 1024


def operating_point(robot, mod) -> tuple[np.ndarray, np.ndarray, str]:
    """x, p where the functions are timed: the equilibrium if it solves, else the guess."""
    p = robot.input_vector()
    if isinstance(robot, PaperRobot):
        res = robot.solve()
    else:
        res = robot.solve(stability=False)
    if res.converged:
        return res.x.copy(), p, "equilibrium"
    return robot.initial_x(), p, "initial guess"


def eval_rows(
    label: str, mod, x: np.ndarray, p: np.ndarray, reps: int, reps_batch: int
) -> list[list[object]]:
    """Scalar and batched evaluation times (us) of the generated functions."""
    rng = np.random.default_rng(0)
    xb = x + 1e-4 * rng.standard_normal((B, x.size))
    xb[0] = x
    cases = [
        ("residual", lambda: mod.residual(x, p), getattr(mod, "residual_batch", None)),
    ]
    if hasattr(mod, "_residual_numpy"):  # the general formulation: the vectorized form too
        cases.append(("_residual_numpy", lambda: mod._residual_numpy(x, p), None))
    cases += [
        (
            "residual_D_unknowns",
            lambda: mod.residual_D_unknowns(x, p),
            getattr(mod, "residual_D_unknowns_batch", None),
        ),
        (
            "residual_D_inputs",
            lambda: mod.residual_D_inputs(x, p),
            getattr(mod, "residual_D_inputs_batch", None),
        ),
        (
            "residual_and_jacobians",
            lambda: mod.residual_and_jacobians(x, p),
            getattr(mod, "residual_and_jacobians_batch", None),
        ),
        (
            "residual_and_jacobians(inputs=True)",
            lambda: mod.residual_and_jacobians(x, p, True),
            None,
        ),
    ]
    rows = []
    for name, scalar, batch in cases:
        scalar()  # warm up
        t_s = median_time(scalar, reps)
        if batch is None:
            rows.append([label, name, t_s * 1e6, "-", "-", "no batched form"])
            continue
        out_b = batch(xb, p)
        out_b = out_b[1] if isinstance(out_b, tuple) else out_b
        ref = scalar()
        ref = ref[1] if isinstance(ref, tuple) else ref
        agree = float(np.max(np.abs(out_b[0] - ref)))
        t_b = median_time(lambda batch=batch: batch(xb, p), reps_batch) / B
        rows.append([label, name, t_s * 1e6, t_b * 1e6, t_s / t_b, f"{agree:.1e}"])
    return rows


EVAL_HEADER = [
    "topology",
    "function",
    "scalar us",
    "batched us/config",
    "scalar/batched",
    "|batch[0]-scalar|",
]


def evaluation(directory: Path, reps: int, reps_batch: int) -> list[list[object]]:
    """The evaluation rows of every shipped module generated into `directory`."""
    rows: list[list[object]] = []
    for path in shipped_topology_paths():
        topo = load_topology(str(path))
        for form in ["general"] + (["paper"] if topo.name == PAPER_NAME else []):
            mod = load_generated(topo, form, regenerate=False, directory=directory)
            robot = PaperRobot(topo, mod) if form == "paper" else Robot(topo, mod, backend="numpy")
            x, p, _where = operating_point(robot, mod)
            rows += eval_rows(f"{path.stem} ({form})", mod, x, p, reps, reps_batch)
    return rows


def eval_table(rows: list[list[object]]) -> str:
    return (
        f"Evaluation, NumPy with {numpy_threads()}, median us per configuration (batched: "
        f"one call on B = {B}, divided by B)\n" + table(rows, EVAL_HEADER)
    )


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer repeats (for CI smoke runs)")
    ap.add_argument("--eval-dir", type=Path, help=argparse.SUPPRESS)  # the threads child's
    add_threads_child(ap)
    args = ap.parse_args()
    reps = 200 if args.quick else 2000
    reps_batch = 5 if args.quick else 31
    if args.threads_child:  # evaluation only, of the modules the parent generated
        try:
            print(eval_table(evaluation(args.eval_dir, reps, reps_batch)))
        finally:
            shutil.rmtree(TMP, ignore_errors=True)
        write_child_figures(args.threads_child, {})
        return 0
    print(header())
    print(threads_note())
    print(
        f"generated into {TMP} (removed at exit); scalar medians over {reps} calls, "
        f"batched medians over {reps_batch} calls of B = {B} configurations"
    )
    try:
        # the first sympy run in a process pays one-off costs: pay them before timing
        generate(prism(3, 1, "snelson"), force=True, directory=TMP / "warmup")

        gen_rows: list[list[object]] = []
        for path in shipped_topology_paths():
            topo = load_topology(str(path))
            formulations = ["general"] + (["paper"] if topo.name == PAPER_NAME else [])
            for form in formulations:
                rep = generate(topo, form, force=True, directory=TMP)
                mod = load_generated(topo, form, regenerate=False, directory=TMP)
                robot = PaperRobot(topo, mod) if form == "paper" else Robot(topo, mod)
                lines, kib = module_lines(rep.path)
                _x, _p, where = operating_point(robot, mod)
                gen_rows.append(
                    [path.stem, form, mod.NX, mod.NI, mod.NQ, rep.seconds, lines, kib, where]
                )
                print(f"  done {path.stem} ({form}): generated in {rep.seconds:.2f} s", flush=True)
        ev_rows = evaluation(TMP, reps, reps_batch)
        child_text, _child = rerun_other_threads(
            __file__, ["--eval-dir", str(TMP)] + (["--quick"] if args.quick else [])
        )

        # issue 3, item 5: the P = 6, L = 3 member of the paper family must finish
        fam = prism(6, 3, "paper")
        try:
            rep = generate(fam, force=True, directory=TMP)
        except Exception as exc:  # a generation that fails is a missed target, not a crash
            print(f"P = 6, L = 3: generation failed: {type(exc).__name__}: {exc}")
            rep = None
        if rep is not None:
            mod = load_generated(fam, regenerate=False, directory=TMP)
            lines, kib = module_lines(rep.path)
            gen_rows.append(
                [
                    f"{fam.name} (family)",
                    "general",
                    mod.NX,
                    mod.NI,
                    mod.NQ,
                    rep.seconds,
                    lines,
                    kib,
                    "-",
                ]
            )

        print()
        print("Generation (forced, sympy -> NumPy module; wall time of generate())")
        print(
            table(
                gen_rows,
                [
                    "topology",
                    "formulation",
                    "NX unknowns",
                    "NI inputs",
                    "NQ coords",
                    "generate s",
                    "lines",
                    "KiB",
                    "timed at",
                ],
            )
        )
        print()
        print(eval_table(ev_rows))
        print()
        print(f"the same with {other_threads()} (subprocess):")
        print(child_text.rstrip())
        print()
        if rep is not None:
            print(
                f"paper family P=6, L=3: generated in {rep.seconds:.2f} s "
                f"(NX = {mod.NX}, {lines} lines)"
            )
        print(
            target_line(
                "paper family P = 6, L = 3: generation finishes (issue 3)", rep is not None, True
            )
        )
        print(verdict_summary())
    finally:
        shutil.rmtree(TMP, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
