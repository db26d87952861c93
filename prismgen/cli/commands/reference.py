"""`prismgen reference` and `prismgen calibrate`: the paper's case, and fitting a measured posture."""

from __future__ import annotations

import argparse
import json
import math

import numpy as np

from prismgen.api import Robot
from prismgen.cli import checks as C
from prismgen.cli.commands.solve import SET_HELP, load_robot
from prismgen.errors import SolverInputError
from prismgen.model.quantities import MAX_COORDINATE_M, Bound
from prismgen.reference import report as reference
from prismgen.reference.text import summary
from prismgen.safeio import (
    InputFileError,
    atomic_write_text,
    check_output_path,
    output_folder,
    read_csv,
)
from prismgen.statics.calibration import calibrate, tie_parameters

REPORT_FILES = ("report.md", "report.json")
CALIBRATE_FRICTION_WHY = (
    "the calibration fits a frictionless model: each of its evaluations is a frictionless "
    "warm solve, and with friction a measured posture is one of a band of equilibria, which "
    "one set by a history the measurement does not record; give --friction 0 to fit this "
    "robot with frictionless pulleys"
)
CALIBRATE_FRICTION_HELP = (
    "0 only: frictionless pulleys, also for a file that gives friction (a value above 0 is "
    "refused, exit 2: the calibration fits a frictionless model) (default: the file's)"
)


def configure_reference(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen reference`."""
    p.description = (
        "Reproduce Section 4 of the paper against Tables 1-3: report.md, "
        "report.json, figures. Exit 0 done, 1 the reference solve did not converge, "
        "2 bad output folder."
    )
    p.add_argument(
        "--out",
        "--outdir",
        dest="out",
        default="reference-report",
        metavar="DIR",
        help="output folder, created if missing (default: reference-report/)",
    )
    p.add_argument(
        "--no-leave-one-out",
        action="store_true",
        help="skip the leave-one-node-out fits (faster; default: run them)",
    )
    p.set_defaults(func=cmd_reference)


def configure_calibrate(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen calibrate`."""
    p.description = (
        "Nonlinear least squares through the solver; prints fitted values with "
        "standard errors. Exit 0 converged, 1 not converged, 2 bad input."
    )
    p.add_argument("file", metavar="FILE", help="topology YAML file or registered name")
    p.add_argument(
        "--measured",
        required=True,
        metavar="CSV",
        help="measured posture: header node,x,y,z, one row per node, metres (required)",
    )
    p.add_argument(
        "--params",
        required=True,
        metavar="A,B,...",
        help="inputs to fit (required): cable values their law reads (a1.tension in N, "
        "s.length or p1.rest_length in m, p1.stiffness in N/m) or masses (n21.mass, kg)",
    )
    p.add_argument(
        "--tie",
        action="append",
        default=[],
        metavar="A,B,...",
        help="fit these parameters (of --params, one quantity) as one shared value, e.g. "
        "--tie p1.tension,p2.tension,p3.tension; repeatable, one group each (default: none)",
    )
    p.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", dest="set", help=SET_HELP
    )
    C.add_actuation(p)
    C.add_friction(p, refused=CALIBRATE_FRICTION_HELP)
    p.add_argument(
        "--leave-one-out",
        action="store_true",
        help="also fit without each node and predict it (default: off)",
    )
    p.add_argument(
        "--json",
        metavar="OUT",
        help="also write the result as JSON to OUT, '-' for stdout (default: none)",
    )
    p.set_defaults(func=cmd_calibrate)


def cmd_reference(args) -> int:

    out = output_folder(args.out, "--out")
    for name in REPORT_FILES:
        if (out / name).exists() or (out / name).is_symlink():
            check_output_path(out / name, "--out")
    report = reference.run(out, calibrate_leave_one_out=not args.no_leave_one_out)
    print(summary(report))
    print(f"wrote {out / 'report.md'}, report.json and {len(report['figures'])} figures")
    return 0 if report["formulations"]["general"]["converged"] else 1


def read_measured_csv(path: str) -> dict[str, np.ndarray]:
    """A measured posture: CSV `node,x,y,z` (m); every coordinate finite and within
    +-MAX_COORDINATE_M; each node once."""
    table = read_csv(path, "--measured", first=("node", "x", "y", "z"))
    if len(table.header) != 4:
        raise InputFileError(f"{path}:1: the header must be node,x,y,z (metres)")
    out: dict[str, np.ndarray] = {}
    lim = MAX_COORDINATE_M
    for line, (node, *xyz) in table.rows:
        node = node.strip()
        if not node:
            raise InputFileError(f"{path}:{line}: no node name")
        if node in out:
            raise InputFileError(f"{path}:{line}: node {node!r} is listed twice")
        out[node] = np.array(
            [table.number(line, c, v, Bound(-lim, lim, "m").problem) for c, v in zip("xyz", xyz)]
        )
    return out


def check_params(robot: Robot, topo, params: list[str], what: str = "--params") -> None:
    """Only cable values their law reads and masses can be fitted."""
    for name in params:
        problem = C.input_problem(topo, name)
        if problem is None and name.startswith("gravity."):
            problem = f"{name!r}: gravity is not fitted (fit cable values or masses)"
        if problem is None and name not in robot.module.INPUT_NAMES:
            problem = f"{name!r} is not an input of the generated model"
        if problem:
            raise SolverInputError(f"{what}: {problem}")


def check_measured_nodes(
    robot: Robot, measured: dict[str, np.ndarray], path: str, n_params: int, leave_one_out: bool
) -> None:
    """Nodes of the topology, and enough free ones (3 coordinates each) for the parameters,
    also with one left out when --leave-one-out."""
    known = set(robot.module.NODE_NAMES)
    unknown = [n for n in measured if n not in known]
    if unknown:
        raise SolverInputError(
            f"{path}: nodes {', '.join(unknown)} are not in {robot.topology.name}"
        )
    fixed = {n for b in robot.topology.bodies if b.kind == "fixed" for n in b.nodes}
    free = [n for n in measured if n not in fixed]
    usable = len(free) - (1 if leave_one_out else 0)
    if 3 * usable < n_params or usable < 1:
        extra = " with one left out (--leave-one-out)" if leave_one_out else ""
        raise SolverInputError(
            f"{path}: {len(free)} measured nodes off the fixed base{extra} cannot determine "
            f"{n_params} parameters (3 coordinates per node)"
        )


def check_measured(robot: Robot, measured: dict[str, np.ndarray], start, path: str) -> None:
    """No measured node absurdly far from the model's (a file in mm, a wrong robot)."""
    pts = np.array([start.nodes[n] for n in robot.module.NODE_NAMES])
    span = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
    for n, xyz in measured.items():
        d = float(np.linalg.norm(xyz - start.nodes[n]))
        if not math.isfinite(d) or d > 2 * span:
            raise SolverInputError(
                f"{path}: node {n} is {d:.3g} m from the model's (the robot spans {span:.3g} m): "
                "not a measurement of this robot (metres expected)"
            )


def cmd_calibrate(args) -> int:
    inputs = [args.file, args.measured]
    out = None if args.json in (None, "-") else C.output_file(args.json, "--json", inputs)
    params = C.names(args.params, "--params")
    groups = [C.names(text, "--tie") for text in args.tie]
    measured = read_measured_csv(args.measured)
    robot, overrides = load_robot(args)
    topology = robot.effective_topology(overrides)
    if topology.has_friction:  # the file's, a --set CABLE.mu or --friction above 0
        given = [f"--set {k}={v}" for k, v in overrides.items() if str(k).endswith(".mu") and v]
        if args.friction:
            given.insert(0, f"--friction {args.friction:g}")
        where = ", ".join(given) if given else f"{args.file} gives friction at the pulleys"
        raise SolverInputError(f"calibrate: {where}: {CALIBRATE_FRICTION_WHY}")
    check_params(robot, topology, params)
    for group in groups:
        check_params(robot, topology, group, "--tie")
    try:
        fitted, tied = tie_parameters(params, groups)
    except SolverInputError as exc:
        raise SolverInputError(f"--tie: {exc}") from None
    check_measured_nodes(robot, measured, args.measured, len(fitted), args.leave_one_out)
    start = robot.solve(overrides)
    if not start.converged:
        raise SolverInputError(f"the starting equilibrium did not converge: {start.reason}")
    check_measured(robot, measured, start, args.measured)
    res = calibrate(
        robot.system, measured, fitted, start, leave_one_out=args.leave_one_out, tied=tied
    )
    text = json.dumps(res.to_json(), indent=2) + "\n"
    if args.json == "-":
        print(text, end="")
        return 0 if res.converged else 1
    print(
        f"calibration: {'converged' if res.converged else 'NOT converged'} ({res.message}); "
        f"mean node distance {1000 * res.mean_before_m:.2f} -> {1000 * res.mean_after_m:.2f} mm "
        f"(max {1000 * res.max_after_m:.2f} mm)"
    )
    width = max(20, *(len(k) for k in fitted))
    for k in fitted:
        ident = "" if res.identifiable[k] else "  (not identifiable)"
        print(
            f"  {k:{width}s} {res.nominal[k]:12.5g} -> {res.values[k]:12.5g} "
            f"+- {res.standard_errors[k]:.3g}{ident}"
        )
    if out is not None:
        atomic_write_text(out, text, "--json")
        print(f"wrote {out}")
    return 0 if res.converged else 1
