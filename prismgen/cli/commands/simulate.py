"""`prismgen simulate`: the robot's dynamics in MuJoCo (prismgen.sim.dynamics, docs/dynamics.md).

    prismgen simulate FILE [--set KEY=VALUE ...] --settle [--json OUT]
    prismgen simulate FILE [--set ...] --inputs inputs.csv --duration S -o out.csv [--json OUT]

The simulation starts at rest in prismgen's equilibrium for the file's inputs with the --set
overrides. --settle runs until every joint velocity stays below --velocity and writes the
settled nodes and cable tensions in the shape of `solve --json` (`nodes`,
`cables.NAME.tension`). --inputs drives the inputs (columns `time`, then CABLE.tension for
tension-controlled cables, CABLE.length for held lengths (servos), CABLE.rest_length for
springs listed as inputs), linearly interpolated and held after the last row, and writes
one CSV row of node positions and tensions every --every seconds.
Exit status: 0 done (settled), 1 did not settle (or the start was not an equilibrium),
2 bad input.
"""

from __future__ import annotations

import argparse
import csv
import json
import logging
import math
import sys

from prismgen.api import Robot
from prismgen.cli import checks as C
from prismgen.cli.commands.solve import Progress, read_table
from prismgen.errors import EXIT_NOT_CONVERGED, EXIT_OK, SolverInputError
from prismgen.model.overrides import parse_set
from prismgen.model.quantities import INPUT_BOUNDS, input_quantity
from prismgen.safeio import atomic_output, atomic_write_text, check_output_path
from prismgen.sim import dynamics as D
from prismgen.sim.mjcf import (
    FRICTION_LIMITS,
    MjcfOptions,
    model_equilibrium,
    require_mujoco,
    robot_mjcf,
)


def _positive(lo: float, hi: float, what: str):  # noqa: ANN202
    return C.in_open_closed(lo, hi, what)


def _nonnegative(hi: float, what: str):
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{what} {text!r} is not a number") from None
        if not (math.isfinite(v) and 0 <= v <= hi):
            raise argparse.ArgumentTypeError(f"{what} {text!r} must be in [0, {hi:g}]")
        return v

    return parse


def configure_simulate(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen simulate`."""
    d = MjcfOptions()
    p.description = (
        "Simulate the robot in MuJoCo from prismgen's equilibrium (pip install "
        "'prismgen[mujoco]'). --settle: run to rest, write nodes and tensions like "
        "`solve --json`. --inputs CSV --duration S: drive the inputs, write a CSV."
    )
    p.epilog = "exit codes: 0 done, 1 did not settle or no starting equilibrium, 2 bad input"
    p.add_argument("file", metavar="FILE", help="topology YAML file or shipped topology name")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        dest="set",
        help="override a field for this run: a1.law=length, p1.law=spring, a1.tension=70, "
        "a1.mu=0.1 (friction at its pulleys, as the tendon's frictionloss) (repeatable)",
    )
    C.add_actuation(p)
    C.add_friction(p)
    mode = p.add_mutually_exclusive_group(required=True)
    mode.add_argument("--settle", action="store_true", help="run until the robot is at rest")
    mode.add_argument(
        "--inputs",
        metavar="CSV",
        help="columns: time (s; also read as t or time_s), then inputs: CABLE.tension, "
        "CABLE.length or CABLE.rest_length",
    )
    p.add_argument(
        "--duration", type=_positive(0, 1e5, "--duration"), metavar="S", help="seconds (--inputs)"
    )
    p.add_argument("-o", "--output", metavar="OUT.csv", help="CSV of the run (--inputs)")
    p.add_argument(
        "--json",
        metavar="OUT",
        help="settled (or final) state as JSON in the shape of `solve --json`; '-': stdout",
    )
    p.add_argument(
        "--every",
        type=_positive(0, 1e5, "--every"),
        default=0.01,
        metavar="S",
        help="output interval of --inputs, s (default 0.01)",
    )
    p.add_argument(
        "--timestep",
        type=_positive(0, 0.01, "--timestep"),
        default=d.timestep_s,
        metavar="S",
        help=f"MuJoCo time step, s (default {d.timestep_s:g})",
    )
    p.add_argument(
        "--servo-kp",
        type=_positive(0, 1e9, "--servo-kp"),
        default=d.servo_kp_n_per_m,
        metavar="N/M",
        help=f"stiffness of held (servo) lengths, N/m (default {d.servo_kp_n_per_m:g})",
    )
    p.add_argument(
        "--damping-rate",
        type=_nonnegative(1e4, "--damping-rate"),
        default=d.damping_rate_per_s,
        metavar="1/S",
        help="joint damping = rate x the joint's mass-matrix entry, 1/s "
        f"(default {d.damping_rate_per_s:g})",
    )
    p.add_argument("--contact", action="store_true", help="bar-bar contact (default: off)")
    p.add_argument(
        "--velocity",
        type=_positive(0, 1.0, "--velocity"),
        default=None,
        metavar="V",
        help="--settle: at rest when every joint velocity (m/s, rad/s) stays below this "
        "(default 1e-7)",
    )
    p.add_argument(
        "--max-time",
        type=_positive(0, 1e4, "--max-time"),
        default=None,
        metavar="S",
        help="--settle: give up after this many simulated seconds (default 60)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_simulate)


def _check_args(args) -> None:
    if args.settle:
        for flag, value in (("--duration", args.duration), ("-o/--output", args.output)):
            if value is not None:
                raise SolverInputError(f"{flag} is for --inputs; --settle writes --json")
    else:
        if args.duration is None:
            raise SolverInputError("--inputs needs --duration S (the simulated seconds)")
        if not args.output:
            raise SolverInputError("--inputs needs -o OUT.csv")
        if args.every > args.duration:
            raise SolverInputError(
                f"--every {args.every:g} is longer than --duration {args.duration:g}"
            )
        if args.velocity is not None or args.max_time is not None:
            raise SolverInputError("--velocity and --max-time are for --settle")
    _check_bounds(args)


def _check_bounds(args) -> None:  # noqa: ANN001
    """The step count, output rows and velocity tolerance within D's bounds (exit 2 naming
    the option and the bound), before MuJoCo is loaded or anything simulated."""
    if args.settle:
        D.step_count(args.max_time or D.SETTLE_MAX_S, args.timestep, "--max-time")
        velocity = args.velocity or D.SETTLE_VELOCITY
        if velocity < D.MIN_VELOCITY:
            raise SolverInputError(
                f"--velocity {velocity:g} is below {D.MIN_VELOCITY:g} m/s, the smallest allowed "
                "(a settled robot's joint velocities are round-off, about 1e-11)"
            )
    else:
        D.frame_count(args.duration, args.every, args.timestep)


class _Bar:
    """Progress on stderr over simulated time, only on a terminal."""

    def __init__(self, enabled: bool):
        self.bar = Progress(1000, enabled)

    def __call__(self, t: float, total: float) -> None:
        self.bar(min(999, int(1000 * t / total)), 1000)

    def finish(self) -> None:
        self.bar(1000, 1000)  # 100 % and the line's end


def cmd_simulate(args) -> int:
    _check_args(args)
    out_csv = check_output_path(args.output, "-o") if args.output else None
    out_json = check_output_path(args.json, "--json") if args.json and args.json != "-" else None
    mujoco = require_mujoco()
    # MuJoCo's own warnings (e.g. a diverging step) go to the log; the error says what happened
    log = logging.getLogger("prismgen.mujoco")
    mujoco.set_mju_user_warning(lambda message: log.debug("MuJoCo: %s", message))
    options = MjcfOptions(
        timestep_s=args.timestep,
        servo_kp_n_per_m=args.servo_kp,
        damping_rate_per_s=args.damping_rate,
        contact=args.contact,
    )
    table = None
    if args.inputs:
        table = read_table(args.inputs)
    robot, overrides = Robot.load(args.file, actuation=args.actuation).with_geometry(
        C.with_friction(args, parse_set(args.set))
    )
    topo = robot.effective_topology(overrides)
    _, start = model_equilibrium(robot, topo, options)
    if not start.converged:
        print(
            f"prismgen: warning: the starting equilibrium did not converge ({start.reason}); "
            "the simulation starts from that posture",
            file=sys.stderr,
        )
    mj = robot_mjcf(robot, start, options, topology=topo)
    sim = D.Simulation.from_mjcf(mj)
    friction = _friction_json(mj)
    if friction and args.json != "-":
        print(
            "friction at the pulleys as tendon frictionloss: "
            + ", ".join(f"{c} {v:.4g} N" for c, v in friction["frictionloss_n"].items())
            + " (a constant dry friction on each tendon's length: docs/dynamics.md)"
        )
    progress = _Bar(not args.quiet and sys.stderr.isatty())
    if args.settle:
        res = sim.settle(
            velocity=args.velocity or D.SETTLE_VELOCITY,
            max_time_s=args.max_time or D.SETTLE_MAX_S,
            progress=progress,
        )
        progress.finish()
        data = _json(robot, start, res.to_json(), options, friction)
        _write_json(args.json, out_json, data)
        if args.json != "-":
            print(
                f"settle: {'settled' if res.converged else 'NOT settled'} after "
                f"{res.time_s:.3f} s simulated ({res.steps} steps of {options.timestep_s:g} s): "
                f"{res.reason}"
            )
            print(
                "cables: "
                + ", ".join(
                    f"{c} {s['tension']:.2f} N ({s['model']})" for c, s in res.cables.items()
                )
            )
        ok = res.converged and start.converged
        return EXIT_OK if ok else EXIT_NOT_CONVERGED

    times, rows = table
    allowed = set(sim.input_names())
    unknown = [c for c in rows[0] if c not in allowed]
    if unknown:
        raise SolverInputError(
            f"{args.inputs}: columns {', '.join(unknown)} cannot be driven; this model drives "
            f"{', '.join(sorted(allowed)) or 'nothing'} (switch a cable's law with --set)"
        )
    for k, row in enumerate(rows):  # the bounds of --set (quantities.INPUT_BOUNDS)
        for name, v in row.items():
            quantity = input_quantity(name)
            problem = INPUT_BOUNDS[quantity].problem(v) if quantity else None
            if problem is None and (v < 0 or (v == 0 and not name.endswith(".tension"))):
                problem = "is not a usable value"
            if problem:
                raise SolverInputError(
                    f"{args.inputs}: row {k + 1}, column {name}: {v:g} {problem}"
                )
    names = list(rows[0])
    header = ["time"] + names
    for n in sim.node_names:
        header += [f"{n}.x", f"{n}.y", f"{n}.z"]
    cables = list(sim.mj.cables)
    header += [f"{c}.tension" for c in cables]
    count = 0
    with atomic_output(out_csv, "w", "-o", newline="") as fh:  # rows streamed as they come
        w = csv.writer(fh)
        w.writerow(header)

        def write_frame(f: dict) -> None:
            nonlocal count
            row = [f"{f['time']:.6f}"] + [repr(f["inputs"][n]) for n in names]
            for n in sim.node_names:
                row += [repr(float(v)) for v in f["nodes"][n]]
            row += [repr(f["tensions"][c]) for c in cables]
            w.writerow(row)
            count += 1

        frames = sim.run(
            times, rows, args.duration, args.every, progress=progress, on_frame=write_frame
        )
    progress.finish()
    if args.json:
        last = frames[-1]
        state = {
            "task": "simulate",
            "converged": True,
            "reason": f"simulated {last['time']:.6g} s",
            "time_s": last["time"],
            "nodes": {n: [float(v) for v in xyz] for n, xyz in last["nodes"].items()},
            "cables": sim.cable_states(),
        }
        _write_json(args.json, out_json, _json(robot, start, state, options, friction))
    if args.json != "-":
        print(f"simulate: {count} frames over {args.duration:g} s; wrote {out_csv}")
    return EXIT_OK if start.converged else EXIT_NOT_CONVERGED


def _friction_json(mj) -> dict | None:  # noqa: ANN001
    """The model's friction at the pulleys for the JSON: each tendon's frictionloss (N) and
    what MuJoCo cannot express (prismgen.sim.mjcf.FRICTION_LIMITS), or None without."""
    if not mj.frictionloss:
        return None
    return {"frictionloss_n": dict(mj.frictionloss), "limits": FRICTION_LIMITS}


def _json(robot, start, state: dict, options, friction: dict | None = None) -> dict:
    state["topology"] = robot.topology.name
    state["start"] = {
        "posture": "prismgen's equilibrium of the model (held lengths: servos of stiffness "
        "servo_kp, stretched by tension / servo_kp)",
        "converged": start.converged,
        "reason": start.reason,
    }
    state["mujoco"] = {
        "timestep_s": options.timestep_s,
        "servo_kp_n_per_m": options.servo_kp_n_per_m,
        "damping_rate_per_s": options.damping_rate_per_s,
        "contact": options.contact,
    }
    if friction is not None:
        state["mujoco"]["friction"] = friction
    return state


def _write_json(flag: str | None, path, data: dict) -> None:
    if not flag:
        return
    text = json.dumps(data, indent=2, allow_nan=True)
    if flag == "-":
        print(text)
    else:
        atomic_write_text(path, text + "\n", "--json")
