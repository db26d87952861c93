"""`prismgen view`'s interactive speed: a slider change to a new equilibrium, on the server.

The viewer's state (prismgen.view.state.ViewState, no browser) for the paper robot under
its file's actuation (the rig: servos hold the active wires' lengths): a random walk of one
slider at a time in steps of up to +-0.5 mm (a hand dragging a slider sends about one value
per 0.1-1 mm), each a warm re-solve from the last good equilibrium with the certificate and
the stability check, as the panel shows them; then plate drags of 0.5 mm through inverse
kinematics. The target (issue 24) is a median of at most 5 ms for the slider. The backend is
the viewer's own ($PRISMGEN_BACKEND, "auto" when unset; printed). NumPy runs with its
default threads here and with one thread in a re-executed subprocess (benchmarks/common.py).

    python benchmarks/bench_view.py [--steps 400] [--quick] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from common import (  # noqa: E402
    VERDICTS,
    add_threads_child,
    numpy_threads,
    rerun_other_threads,
    target_line,
    threads_note,
    verdict_summary,
    write_child_figures,
)

from prismgen.api import Robot  # noqa: E402
from prismgen.fast import kernels as fast  # noqa: E402
from prismgen.view.state import ViewState  # noqa: E402

TARGET_MS = 5.0


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(values, q))


def measure(steps: int, ik_steps: int) -> dict:
    """The slider walk and the plate drags; their figures."""
    state = ViewState(Robot.load(ROOT / "topologies" / "paper_triangular_2stage.yaml"))
    rng = np.random.default_rng(24)
    names = list(state.sliders)
    for _ in range(20):  # warm up (first calls build caches)
        state.set_input(names[0], state.inputs[names[0]])
    slider_ms, failed = [], 0
    for _ in range(steps):
        name = names[int(rng.integers(len(names)))]
        s = state.sliders[name]
        v = float(
            np.clip(
                state.inputs[name] + rng.uniform(-5e-4, 5e-4),
                s.file_value - 0.02,
                s.file_value + 0.02,
            )
        )
        t0 = time.perf_counter()
        res = state.set_input(name, v)
        slider_ms.append(1000 * (time.perf_counter() - t0))
        failed += not (res.converged and res.stability.stable)
    state.reset()
    ik_ms, missed = [], 0
    start = state.plate_position()
    for k in range(ik_steps):
        angle = 2 * np.pi * k / ik_steps
        target = start + 0.005 * np.array([np.cos(angle) - 1.0, np.sin(angle), 0.0])
        t0 = time.perf_counter()
        state.drag_target(target)
        ik_ms.append(1000 * (time.perf_counter() - t0))
        missed += not state.status.reached
    return {
        "machine": f"{platform.machine()}, {platform.python_implementation()} {platform.python_version()}",
        "actuation": state.robot.actuation,
        "backend": fast.backend_name(state.robot.module),
        "threads": numpy_threads(),
        "slider_steps": len(slider_ms),
        "slider_median_ms": statistics.median(slider_ms),
        "slider_p90_ms": percentile(slider_ms, 90),
        "slider_max_ms": max(slider_ms),
        "slider_not_good": failed,
        "ik_steps": len(ik_ms),
        "ik_median_ms": statistics.median(ik_ms),
        "ik_p90_ms": percentile(ik_ms, 90),
        "ik_not_reached": missed,
        "target_median_ms": TARGET_MS,
    }


def report(out: dict) -> str:
    return "\n".join(
        [
            f"prismgen view, paper robot ({out['actuation']} actuation), {out['machine']}, "
            f"backend {out['backend']}, NumPy with {out['threads']}",
            f"slider -> equilibrium: median {out['slider_median_ms']:.2f} ms, p90 "
            f"{out['slider_p90_ms']:.2f} ms, max {out['slider_max_ms']:.2f} ms over "
            f"{out['slider_steps']} changes ({out['slider_not_good']} not converged or unstable)",
            f"plate drag -> ik: median {out['ik_median_ms']:.2f} ms, p90 {out['ik_p90_ms']:.2f} "
            f"ms over {out['ik_steps']} steps of 0.5 mm ({out['ik_not_reached']} not reached)",
            target_line(
                f"slider -> equilibrium, median ({out['threads']})",
                out["slider_median_ms"],
                TARGET_MS,
                "ms",
                fmt=".2f",
            ),
        ]
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=400, help="slider changes (default 400)")
    ap.add_argument("--quick", action="store_true", help="100 slider changes, 20 plate drags")
    ap.add_argument("--json", metavar="OUT", help="also write the numbers as JSON")
    add_threads_child(ap)
    args = ap.parse_args(argv)
    steps = min(args.steps, 100) if args.quick else args.steps
    ik_steps = 20 if args.quick else 60

    out = measure(steps, ik_steps)
    if args.threads_child:
        print(report(out))
        write_child_figures(args.threads_child, out)
        return 0
    print(threads_note())
    print(report(out))
    child_text, child = rerun_other_threads(
        __file__, ["--steps", str(steps)] + (["--quick"] if args.quick else [])
    )
    print(f"-- the same with {child['threads']} (subprocess):")
    print(child_text.rstrip())
    verdicts = VERDICTS + child["verdicts"]
    print(verdict_summary(verdicts))
    if args.json:
        payload = dict(out, other_threads=child["figures"], verdicts=verdicts)
        Path(args.json).write_text(json.dumps(payload, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
