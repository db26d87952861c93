"""`prismgen sweep`: many designs of a family, each form-found, generated, checked, mapped.

Exit codes: 0 every design evaluated (designs without an equilibrium, unstable or
colliding are results, recorded in designs.csv), 1 some designs failed (their reason is
in designs.csv; rerun with --retry-failed) or a --scheduler unreachable within
--connect-timeout or with no workers, 2 bad input (the spec, the folder or one in use by
another sweep, the options, a malformed --scheduler address).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable

from prismgen.cli.checks import in_open_closed, integer
from prismgen.model.overrides import ACTUATION_CHOICES, ACTUATION_HELP
from prismgen.sweep.run import CONNECT_TIMEOUT_S, run_sweep


def seconds(lo: float, hi: float, what: str) -> Callable[[str], float]:
    """An argparse type: a number of seconds in (lo, hi]."""
    return in_open_closed(lo, hi, what, "s")


def configure_sweep(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen sweep`."""
    p.description = (
        "Evaluate every design of a spec's grid: form-find it, generate its code (cached "
        "by structure), solve it under its actuation, and record the stability margin, "
        "the bars' clearance, the top point's stiffness and its workspace over the servo "
        "grid (and, for a grid's mu above 0, friction at every pulley, the friction band "
        "of the top point's height; the other metrics stay frictionless) in DIR/designs.csv "
        "(one row per design), with DIR/pareto.png and "
        "DIR/sweep.json. Resumable: designs already in DIR with the same options are "
        "skipped. Runs in local processes, or on a Dask cluster with --scheduler."
    )
    p.epilog = (
        "spec example:  family: prism  pattern: paper  "
        "grid: {sides: [3, 4], stages: [1, 2], bar_length: [0.9, 1.0], stiffness: [1800], "
        "mu: [0, 0.1]}  "
        "workspace: {servo_range_m: 0.004, steps: 5}. Exit codes: 0 all evaluated, "
        "1 some designs failed, 2 bad input."
    )
    p.add_argument("spec", metavar="SPEC.yaml", help="the sweep spec (YAML)")
    p.add_argument(
        "-o", "--output", metavar="DIR", required=True, help="folder for the results (created)"
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on the Dask distributed cluster at ADDRESS, e.g. tcp://10.0.0.5:8786 "
        "(default: local processes)",
    )
    p.add_argument(
        "--connect-timeout",
        type=seconds(0.0, 3600.0, "--connect-timeout"),
        default=CONNECT_TIMEOUT_S,
        metavar="S",
        help="seconds to reach the --scheduler and to see its first worker, else exit 1 "
        f"(default {CONNECT_TIMEOUT_S:g})",
    )
    p.add_argument(
        "--workers",
        type=integer(1, 256),
        metavar="N",
        help="local processes (default: the number of CPUs; 1 runs in this process)",
    )
    p.add_argument(
        "--backend",
        choices=("numpy", "numba"),
        default="numpy",
        help="kernels for each design's solves: numpy, or numba (compiled; a new design's "
        "compilation costs more than its workspace map saves unless the map is large) "
        "(default: numpy)",
    )
    p.add_argument(
        "--retry-failed",
        action="store_true",
        help="evaluate again the designs recorded as failed (default: skip them too)",
    )
    p.add_argument(
        "--no-plots", action="store_true", help="do not write DIR/pareto.png (default: write it)"
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar (default: one on stderr)")
    p.add_argument(
        "--force",
        action="store_true",
        help="replace a DIR/designs.csv that a sweep did not write (default: refuse, exit 2)",
    )
    p.add_argument(
        "--actuation",
        choices=ACTUATION_CHOICES,
        default=None,
        help=ACTUATION_HELP.replace("(default: file)", "(default: the spec's actuation:, file)"),
    )
    p.set_defaults(func=cmd_sweep)


def cmd_sweep(args: argparse.Namespace) -> int:
    summary = run_sweep(
        args.spec,
        args.output,
        scheduler=args.scheduler,
        workers=args.workers,
        backend=args.backend,
        retry_failed=args.retry_failed,
        progress=not args.quiet,
        plots=not args.no_plots,
        actuation=args.actuation,
        connect_timeout_s=args.connect_timeout,
        force=args.force,
    )
    rate = summary.evaluated / summary.seconds if summary.seconds > 0 else 0.0
    print(
        f"{summary.designs} designs: {summary.evaluated} evaluated in {summary.seconds:.1f} s "
        f"({rate:.2f} designs/s), {summary.skipped} already in {args.output}, "
        f"{summary.failed} failed; {summary.csv}" + (f", {summary.plot}" if summary.plot else "")
    )
    if summary.failed:
        print(
            f"prismgen: {summary.failed} design(s) failed: see the reason column of {summary.csv}",
            file=sys.stderr,
        )
    return summary.exit_code
