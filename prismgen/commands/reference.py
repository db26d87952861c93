"""`prismgen reference` and `prismgen calibrate`: the paper's case, and fitting a measured posture."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from prismgen.api import Robot, parse_set


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "reference",
        help="run the paper's reference case and write a report",
        description="Reproduce Section 4 of the paper against Tables 1-3: report.md, report.json, figures.",
    )
    p.add_argument(
        "--out",
        default="reference-report",
        metavar="DIR",
        help="output folder (default reference-report/)",
    )
    p.add_argument(
        "--no-leave-one-out", action="store_true", help="skip the leave-one-node-out fits (faster)"
    )
    p.set_defaults(func=cmd_reference)

    p = subparsers.add_parser(
        "calibrate",
        help="fit model parameters to a measured posture (CSV node,x,y,z in m)",
        description="Nonlinear least squares through the solver; prints fitted values with standard errors.",
    )
    p.add_argument("file", metavar="FILE", help="topology YAML file or registered name")
    p.add_argument("--measured", required=True, metavar="CSV", help="header node,x,y,z (m)")
    p.add_argument(
        "--params",
        required=True,
        metavar="A,B,...",
        help="input names to fit, e.g. s.length,p1.tension,a1.tension",
    )
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="set")
    p.add_argument(
        "--leave-one-out", action="store_true", help="also fit without each node and predict it"
    )
    p.add_argument("--json", metavar="OUT", help="write the result as JSON")
    p.set_defaults(func=cmd_calibrate)


def cmd_reference(args) -> int:
    from prismgen import reference

    report = reference.run(args.out, calibrate_leave_one_out=not args.no_leave_one_out)
    print(reference.summary(report))
    print(f"wrote {Path(args.out) / 'report.md'}, report.json and {len(report['figures'])} figures")
    return 0 if report["formulations"]["general"]["converged"] else 1


def cmd_calibrate(args) -> int:
    from prismgen.calibration import calibrate, read_nodes_csv
    from prismgen.errors import SolverInputError

    robot = Robot.load(args.file)
    overrides = parse_set(args.set)
    start = robot.solve(overrides)
    if not start.converged:
        raise SolverInputError(f"the starting equilibrium did not converge: {start.reason}")
    measured = read_nodes_csv(args.measured)
    params = [s.strip() for s in args.params.split(",") if s.strip()]
    res = calibrate(robot, measured, params, start, leave_one_out=args.leave_one_out)
    print(
        f"calibration: {'converged' if res.converged else 'NOT converged'} ({res.message}); "
        f"rms node error {1000 * res.rms_before_m:.2f} -> {1000 * res.rms_after_m:.2f} mm"
    )
    for k in params:
        ident = "" if res.identifiable[k] else "  (not identifiable)"
        print(
            f"  {k:20s} {res.nominal[k]:12.5g} -> {res.values[k]:12.5g} +- {res.standard_errors[k]:.3g}{ident}"
        )
    if args.json:
        Path(args.json).write_text(json.dumps(res.to_json(), indent=2) + "\n")
    return 0 if res.converged else 1
