"""`prismgen solve`, `prismgen ik`, `prismgen motion`: the solver from the shell.

Exit codes: 0 converged (every motion row), 1 not converged or the target not reached,
2 bad input, 3 converged but not a posture the robot can hold (bars collide, a held cable
would push, unstable; ik: a singular configuration); --allow-unstable makes unstable and
singular postures exit 0.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys

from prismgen.api import Robot, RobotLike, load
from prismgen.cli import checks as C
from prismgen.errors import EXIT_INFEASIBLE, EXIT_NOT_CONVERGED, EXIT_OK, SolverInputError
from prismgen.io.friction_state import friction_history
from prismgen.io.motion_table import motion_header, motion_row
from prismgen.model.overrides import parse_set
from prismgen.model.quantities import INPUT_BOUNDS, MAX_COORDINATE_M, Bound, input_quantity
from prismgen.safeio import InputFileError, atomic_output, atomic_write_text, read_csv
from prismgen.statics.clearance import clearance
from prismgen.statics.solver import EquilibriumResult

FILE_HELP = "topology YAML file or registered topology name (see `prismgen list`)"
SET_HELP = (
    "override a value for this run, SI units: a1.tension=70 (N), a1.law=length, "
    "a1.length=1.6 (m), p1.stiffness=1800 (N/m), n21.mass=0.1 (kg), gravity=0 (m/s^2), "
    "b11.length=1.2 (m, regenerates the model); repeatable (default: none)"
)
BAR_RADIUS = C.number(C.MIN_SIZE_M, 1.0, unit="m")


def add_file_and_set(p: argparse.ArgumentParser) -> None:
    """FILE, --set and --actuation, as every solving command takes them."""
    p.add_argument("file", metavar="FILE", help=FILE_HELP)
    p.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", dest="set", help=SET_HELP
    )
    C.add_actuation(p)
    C.add_friction(p)


def add_history(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--history",
        metavar="FILE",
        help="with friction at the pulleys: the cables' state to start from, a motion CSV "
        "(its last row) or a JSON state (`solve --json` output or its friction_state) "
        "(default: the frictionless equilibrium of the same inputs, every contact sticking)",
    )


def add_bar_radius(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument(
        "--bar-radius",
        type=BAR_RADIUS,
        default=None,
        metavar="M",
        help=f"bar radius for {what}, m, in [1e-5, 1] (default: half the topology's "
        "largest bar diameter, 0.01 m unless the file sets one)",
    )


def bar_radius(args, topology) -> float:
    """--bar-radius, or the topology's clearance radius (half its largest bar diameter)."""
    return args.bar_radius if args.bar_radius is not None else topology.clearance_radius_m()


def add_allow_unstable(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--allow-unstable",
        action="store_true",
        help="exit 0 for a converged posture that is unstable or (ik) at a singular "
        "configuration; without it those exit 3, as colliding bars and pushing cables do "
        "(default: off)",
    )


def _common(p: argparse.ArgumentParser) -> None:
    add_file_and_set(p)
    add_allow_unstable(p)
    p.add_argument(
        "--json",
        metavar="OUT",
        help="also write the full result as JSON to OUT, '-' for stdout (default: none)",
    )
    add_bar_radius(p, "the clearance check")


def configure_solve(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen solve`."""
    p.description = (
        "Solve the equilibrium posture. Exit 0 converged, 1 not converged, "
        "2 bad input, 3 converged but not a posture the robot can hold (bars collide, a "
        "held cable would push, unstable)."
    )
    _common(p)
    p.add_argument(
        "--formulation",
        choices=("general", "paper"),
        default="general",
        help="general: the framework's equations for any topology; paper: the paper's "
        "CE1-CE6 (its triangular 2-stage robot only) (default: general)",
    )
    add_history(p)
    p.add_argument(
        "--friction-band",
        action="store_true",
        help="with friction at the pulleys: also find the extremes of the top plate's height "
        "and twist over every equilibrium friction allows for these inputs (JSON key "
        "friction_band) (default: off)",
    )
    p.set_defaults(func=cmd_solve)


def configure_ik(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen ik`."""
    p.description = (
        "Inverse kinematics (the paper's Eqs. 27-29, nonlinear). Exit 0 target "
        "reached, 1 not reached, 2 bad input, 3 reached but not a posture the robot can "
        "hold (bars collide, a held cable would push, unstable, a singular configuration)."
    )
    _common(p)
    p.add_argument(
        "--target",
        required=True,
        metavar="X,Y,Z",
        help=f"plate centre to reach, m, each within +-{MAX_COORDINATE_M:g} (required; "
        "a negative first value: --target=-0.1,0,1.6)",
    )
    p.add_argument(
        "--orientation",
        metavar="PX,PY,PZ",
        help="also target the plate's x-y-z Euler angles, rad, all three, each within +-2 pi "
        "(default: orientation free)",
    )
    p.add_argument("--plate", help="free plate to target (default: the top one)")
    p.add_argument(
        "--free-inputs",
        metavar="A,B,C",
        help="inputs solved for, one per targeted coordinate (default: the actuated inputs "
        "with the quantity each cable's law controls, e.g. a1.tension,a2.tension,a3.tension; "
        "when there are more than targets, the best-conditioned choice at the start, printed)",
    )
    p.set_defaults(func=cmd_ik)


def configure_motion(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen motion`."""
    p.description = (
        "Solve a motion: rows of inputs (forward) or plate targets (inverse). "
        "Exit 0 every row converged, 1 some did not, 2 bad input, 3 a row is not a posture "
        "the robot can hold (bars collide, a held cable would push, unstable)."
    )
    add_file_and_set(p)
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument(
        "--inputs",
        metavar="CSV",
        help="forward: columns time (s), then inputs the cables' laws read, SI units "
        "(a1.tension in N, a1.length in m, ...), masses (kg) or gravity.x|y|z (m/s^2); "
        "this or --targets is required",
    )
    g.add_argument(
        "--targets",
        metavar="CSV",
        help="inverse: columns time (s), then x, y, z of the top plate (m) or other "
        "coordinate names of the model; this or --inputs is required",
    )
    p.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="OUT.csv",
        help="CSV to write: time, inputs, plate poses, nodes (m), tensions (N), converged, "
        "residual_norm (required; replaced atomically)",
    )
    p.add_argument(
        "--quiet", action="store_true", help="no progress bar (default: shown on a terminal)"
    )
    add_history(p)
    add_allow_unstable(p)
    p.set_defaults(func=cmd_motion)


def _json_out(args):
    """--json checked before the work: None (none or stdout) or the path."""
    if args.json in (None, "-"):
        return None
    return C.output_file(args.json, "--json", [args.file])


def load_robot(args: argparse.Namespace) -> tuple[Robot, dict]:
    """The robot for FILE under --actuation with --set bar lengths applied, and the other
    overrides."""
    robot = Robot.load(args.file, actuation=getattr(args, "actuation", "file"))
    return robot.with_geometry(overrides_of(args))


def overrides_of(args) -> dict:
    """--set as a mapping (model.overrides.parse_set: a key given twice is refused), with
    --friction (key `friction`) where given."""
    return C.with_friction(args, parse_set(args.set))


def result_json(robot: RobotLike, res: EquilibriumResult, bar_radius: float | None = None) -> dict:
    out = res.to_json()
    out["topology"] = robot.topology.name
    out["actuation"] = getattr(robot, "actuation", "tension")
    out["formulation"] = robot.formulation

    out["clearance"] = clearance(robot.topology, res.nodes, bar_radius_m=bar_radius)
    return out


def exit_code(results: list[EquilibriumResult], allow_unstable: bool = False) -> int:
    """1 if any result did not converge, else 3 if any posture is not one the robot can hold
    (EquilibriumResult.not_holdable), else 0."""
    codes = {r.status_allowing(allow_unstable) for r in results}
    for code in (EXIT_NOT_CONVERGED, EXIT_INFEASIBLE):
        if code in codes:
            return code
    return EXIT_OK


def _emit(robot: RobotLike, res: EquilibriumResult, args, out, band=None) -> int:  # noqa: ANN001
    data = result_json(robot, res, args.bar_radius)
    allow = getattr(args, "allow_unstable", False)
    data["not_holdable"] = res.not_holdable(allow) if res.converged else []
    if band is not None:
        data["friction_band"] = band.to_json()
    if args.json:
        text = json.dumps(data, indent=2, allow_nan=True)
        if out is None:
            print(text)
        else:
            atomic_write_text(out, text + "\n", "--json")
    if args.json != "-":
        print(summary(res, data))
        if out is not None:
            print(f"wrote {out}")
    code = exit_code([res], allow)
    if band is not None and args.json != "-":
        print(band_summary(band))
    if band is not None and not band.converged and code == EXIT_OK:
        code = EXIT_NOT_CONVERGED
    if code == EXIT_INFEASIBLE:
        print(
            "prismgen: not a posture the robot can hold: " + "; ".join(data["not_holdable"]),
            file=sys.stderr,
        )
    return code


def summary(res: EquilibriumResult, data: dict | None = None) -> str:
    """The result in a few lines; a failed solve's last iterate is printed under a heading
    that says it is not an equilibrium."""
    state = "converged" if res.converged else "NOT converged"
    head = [
        f"{res.task}: {state} after {res.iterations} iterations ({res.method}), "
        f"residual {res.residual_norm:.3g}: {res.reason}"
    ]
    if data and data.get("actuation"):
        head.append(f"actuation: {data['actuation']}")
    body = _details(res, data)
    if res.converged:
        return "\n".join(head + body)
    return "\n".join(
        head
        + ["last iterate, NOT an equilibrium (where the solver stopped, for diagnosis only):"]
        + ["  " + line for line in body]
    )


def _details(res: EquilibriumResult, data: dict | None) -> list[str]:
    lines: list[str] = []
    if res.inputs:
        lines.append("inputs: " + ", ".join(f"{k}={v:.4g}" for k, v in res.inputs.items()))
    plate = [
        k
        for k in res.coordinates
        if k.endswith(".z") and k.replace(".z", ".phi_z") in res.coordinates
    ]
    for k in plate:
        pl = k[:-2]
        pos = res.plate_position(pl)
        lines.append(
            f"{pl}: x={pos[0]:.4f} y={pos[1]:.4f} z={pos[2]:.4f} m, "
            f"phi_z={res.coordinates[pl + '.phi_z']:.4f} rad"
        )
    lines.append(
        "cables: " + ", ".join(f"{c} {s.tension_n:.2f} N ({s.law})" for c, s in res.cables.items())
    )
    if res.stability:
        st = res.stability
        lines.append(
            f"stability: {'stable' if st.stable else 'UNSTABLE'} "
            f"(smallest eigenvalue {st.min_eigenvalue:.4g}, {st.dof} free directions) {st.note}"
        )
    if res.slack:
        lines.append("slack cables: " + ", ".join(res.slack))
    if res.friction is not None:
        slip = [f"{p.cable}@{p.node}" for p in res.friction.pulleys if p.state == "slip"]
        lines.append(
            f"pulleys: {len(res.friction.pulleys)} contacts with friction, "
            + (f"slipping: {', '.join(slip)}" if slip else "all sticking")
        )
    if res.ik and res.ik.get("chosen"):
        ch = res.ik["chosen"]
        lines.append(f"ik: chose {', '.join(ch['inputs'])}: {ch['why']}")
    if res.ik:
        sv = ", ".join(f"{s:.3g}" for s in res.ik.get("singular_values", []))
        lines.append(
            f"ik: singular values of d(targets)/d(inputs): [{sv}]"
            + (" SINGULAR" if res.ik.get("singular") else "")
        )
    if data and data.get("clearance"):
        c = data["clearance"]
        closest = c.get("closest") or {}
        if closest:
            lines.append(
                f"clearance: closest {closest.get('pair')} "
                f"{closest.get('distance_m', float('nan')):.4f} m"
                + (f"; {len(c.get('collisions', []))} collisions" if c.get("collisions") else "")
            )
    return lines


def cmd_solve(args) -> int:
    out = _json_out(args)
    robot = load(args.file, formulation=args.formulation, actuation=args.actuation)
    overrides = overrides_of(args)
    if isinstance(robot, Robot):  # (the paper formulation has no geometry overrides)
        robot, overrides = robot.with_geometry(overrides)
    elif "friction" in overrides or any(k.endswith(".mu") for k in overrides):
        raise SolverInputError(
            "--formulation paper has frictionless pulleys (the paper's CE1-CE6); friction "
            "is solved by the general formulation"
        )
    history = band = None
    if args.history is not None or args.friction_band:
        topo = robot.effective_topology(overrides)
        if not topo.has_friction:
            flag = "--history" if args.history is not None else "--friction-band"
            raise SolverInputError(
                f"{flag} needs friction at the pulleys: give --friction MU, "
                "--set CABLE.mu=MU or a cable's friction: in the file"
            )
        if args.history is not None:
            history = read_history(args.history, robot, topo)
    res = robot.solve(overrides=overrides, history=history)
    if args.friction_band:
        band = robot.friction_band(overrides)
    return _emit(robot, res, args, out, band)


def band_summary(band) -> str:  # noqa: ANN001
    """The friction band in two lines (solve --friction-band)."""
    z, phi = band.ranges["z"], band.ranges["phi_z"]
    head = "friction band" + ("" if band.converged else " (NOT converged: " + "; ".join(
        f"{k}: {bp.reason}" for k, bp in band.points.items() if not bp.converged) + ")")  # fmt: skip
    edge = [k for k, v in band.search_limit.items() if v]
    return (
        f"{head}: {band.plate} height {z[0]:.4f} to {z[1]:.4f} m "
        f"(frictionless {band.start['z']:.4f}), twist {phi[0]:.4f} to {phi[1]:.4f} rad "
        f"(frictionless {band.start['phi_z']:.4f})"
        + (
            f"; at the search region's edge (0.2 m or rad from the frictionless posture; "
            f"the band reaches further): {', '.join(edge)}"
            if edge
            else ""
        )
    )


def read_history(path: str, robot: Robot, topo) -> object:  # noqa: ANN001
    """--history FILE as a FrictionState (prismgen.io.friction_state): errors name the file."""
    return friction_history(path, robot.system.friction_plan(topo), topo)


def cmd_ik(args) -> int:
    out = _json_out(args)
    target = C.floats(args.target, "--target", 3, bound=MAX_COORDINATE_M, unit="m")
    orientation = (
        C.floats(args.orientation, "--orientation", 3, bound=C.MAX_ANGLE_RAD, unit="rad")
        if args.orientation is not None
        else None
    )
    free = C.names(args.free_inputs, "--free-inputs") if args.free_inputs is not None else None
    robot, overrides = load_robot(args)
    plates = list(robot.module.PLATE_NAMES)
    if args.plate is not None and args.plate not in plates:
        raise SolverInputError(
            f"--plate {args.plate!r}: {robot.topology.name} has free plates "
            f"{', '.join(plates) or '(none)'}"
        )
    topo = robot.effective_topology(overrides)
    n_targets = 6 if orientation else 3  # the plate's position, and its rotation if given
    if free is not None:
        for name in free:
            problem = C.input_problem(topo, name)
            if problem:
                raise SolverInputError(f"--free-inputs: {problem}")
    if free is not None and len(free) != n_targets:
        raise SolverInputError(
            f"{n_targets} targeted coordinates but --free-inputs gives {len(free)} free inputs: "
            "the inverse problem needs one free input per target"
        )
    res = robot.ik(
        target=target,
        overrides=overrides,
        plate=args.plate,
        orientation=orientation,
        free_inputs=free,
    )
    return _emit(robot, res, args, out)


def read_table(path: str) -> tuple[list[float], list[dict[str, float]]]:
    """A motion CSV: header `time,<columns>`, then numbers (finite; time in s).

    Errors name the file, line and column; see `prismgen.safeio.read_csv` for the limits.
    """
    table = read_csv(path, "motion file", first=("time",))
    if len(table.header) < 2:
        raise InputFileError(f"{path}:1: the header must name at least one column after time")
    times, rows = [], []
    for line, cells in table.rows:
        vals = [table.number(line, col, cell) for col, cell in zip(table.header, cells)]
        times.append(vals[0])
        rows.append(dict(zip(table.header[1:], vals[1:])))
    return times, rows


def check_motion_table(
    robot: Robot, topo, mode: str, path: str, rows: list[dict[str, float]]
) -> list[dict[str, float]]:
    """Refuse columns a motion cannot use and values out of range; prefix bare x, y, z."""
    columns = list(rows[0])
    if mode == "forward":
        for col in columns:
            problem = C.input_problem(topo, col)
            if problem:
                raise SolverInputError(f"{path}:1: column {col!r}: {problem}")
        bounds = {col: INPUT_BOUNDS[input_quantity(col)] for col in columns}
        out = rows
    else:
        plate = robot.top_plate()
        coords = set(robot.module.COORDINATE_NAMES)
        rename = {col: col if "." in col else f"{plate}.{col}" for col in columns}
        for col, key in rename.items():
            if key not in coords:
                raise SolverInputError(
                    f"{path}:1: column {col!r} is not a coordinate of {topo.name} "
                    f"(use x, y, z or {plate}.phi_z, ...)"
                )
        if len(set(rename.values())) != len(rename):
            raise SolverInputError(f"{path}:1: a coordinate is given twice ({', '.join(columns)})")
        bounds = {}
        for col, key in rename.items():
            field = key.rpartition(".")[2]
            if field.startswith("phi_"):  # an angle
                bounds[col] = Bound(-C.MAX_ANGLE_RAD, C.MAX_ANGLE_RAD, "rad")
            else:  # a position (m) or a rotation parameter
                unit = "m" if field in ("x", "y", "z") else ""
                bounds[col] = Bound(-MAX_COORDINATE_M, MAX_COORDINATE_M, unit)
        out = [{rename[k]: v for k, v in row.items()} for row in rows]
    for k, row in enumerate(rows):
        for col, v in row.items():
            problem = bounds[col].problem(v)
            if problem:
                raise SolverInputError(f"{path}: data row {k + 1}: column {col!r}: {v:g} {problem}")
    return out


class Progress:
    """A plain progress bar on stderr (no dependency), only on a terminal or when asked."""

    def __init__(self, total: int, enabled: bool):
        self.total, self.enabled, self.last = total, enabled, -1

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled:
            return
        pct = int(100 * done / max(total, 1))
        if pct != self.last:
            bar = "#" * (pct // 4)
            sys.stderr.write(f"\r[{bar:<25}] {pct:3d}% {done}/{total}")
            sys.stderr.flush()
            self.last = pct
        if done == total:
            sys.stderr.write("\n")


def cmd_motion(args) -> int:
    path = args.inputs or args.targets
    out = C.output_file(args.output, "-o", [args.file, path])
    mode = "forward" if args.inputs else "inverse"
    times, table = read_table(path)
    robot, overrides = load_robot(args)
    topo = robot.effective_topology(overrides)
    table = check_motion_table(robot, topo, mode, path, table)
    if mode == "inverse":
        input_names = robot.actuated_inputs(topo)
    else:
        input_names = list(table[0])
    history = None
    if args.history is not None:
        if not topo.has_friction:
            raise SolverInputError(
                "--history needs friction at the pulleys: give --friction MU, "
                "--set CABLE.mu=MU or a cable's friction: in the file"
            )
        history = read_history(args.history, robot, topo)
    progress = Progress(len(table), enabled=not args.quiet and sys.stderr.isatty())
    results = robot.motion(
        table, mode, overrides=overrides, progress=progress, stability=True, history=history
    )
    first = next((r for r in results if r.friction is not None), None)
    with atomic_output(out, "w", "-o", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(motion_header(robot, input_names, first))
        for t, res in zip(times, results):
            w.writerow(motion_row(robot, t, res, input_names, first))
    failed = sum(not r.converged for r in results)
    infeasible = sum(r.converged and bool(r.not_holdable(args.allow_unstable)) for r in results)
    print(
        f"motion ({mode}): {len(results)} steps, {failed} not converged"
        + (f", {infeasible} not a posture the robot can hold" if infeasible else "")
        + f"; wrote {out}"
    )
    if failed:
        first = next(i for i, r in enumerate(results) if not r.converged)
        print(f"first failure at time {times[first]}: {results[first].reason}", file=sys.stderr)
    elif infeasible:
        first = next(i for i, r in enumerate(results) if r.not_holdable(args.allow_unstable))
        why = "; ".join(results[first].not_holdable(args.allow_unstable))
        print(
            f"first posture the robot cannot hold at time {times[first]}: {why}",
            file=sys.stderr,
        )
    return exit_code(results, args.allow_unstable)
