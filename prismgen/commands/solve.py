"""`prismgen solve`, `prismgen ik`, `prismgen motion`: the solver from the shell."""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

from prismgen.api import Robot, parse_set
from prismgen.errors import SolverInputError
from prismgen.solver import EquilibriumResult


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", metavar="FILE", help="topology YAML file or registered name")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        dest="set",
        help="override a field for this run: a1.tension=70, a1.law=length, gravity=0 (repeatable)",
    )
    p.add_argument("--json", metavar="OUT", help="write the full result as JSON ('-': stdout)")
    p.add_argument(
        "--bar-radius",
        type=float,
        default=0.01,
        metavar="M",
        help="bar radius for the clearance check (m, default 0.01)",
    )


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "solve",
        help="forward equilibrium for the file's inputs",
        description="Solve the equilibrium posture; exit 0 only if converged.",
    )
    _common(p)
    p.add_argument("--formulation", choices=("general", "paper"), default="general")
    p.set_defaults(func=cmd_solve)

    p = subparsers.add_parser(
        "ik",
        help="inputs that put the top plate at a target",
        description="Inverse kinematics (the paper's Eqs. 27-29, nonlinear).",
    )
    _common(p)
    p.add_argument("--target", required=True, metavar="X,Y,Z", help="top-plate centre in m")
    p.add_argument(
        "--orientation",
        metavar="PX,PY,PZ",
        help="also target the plate's Euler angles in rad (use '_' to leave one free)",
    )
    p.add_argument("--plate", help="which plate to target (default: the top one)")
    p.add_argument(
        "--free-inputs",
        metavar="A,B,C",
        help="inputs solved for (default: the file's inputs, e.g. a1.tension,...)",
    )
    p.set_defaults(func=cmd_ik)

    p = subparsers.add_parser(
        "motion",
        help="a warm-started sequence of solves, to CSV",
        description="Solve a motion: rows of inputs (forward) or plate targets (inverse).",
    )
    p.add_argument("file", metavar="FILE")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument(
        "--inputs", metavar="CSV", help="columns: time, then input names (a1.tension, ...)"
    )
    g.add_argument(
        "--targets", metavar="CSV", help="columns: time, x, y, z (m) or coordinate names"
    )
    p.add_argument("-o", "--output", required=True, metavar="OUT.csv")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="set")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_motion)


def _floats(text: str, what: str, n: int | None = None, allow_blank: bool = False) -> list:
    out = []
    for part in text.split(","):
        part = part.strip()
        if allow_blank and part in ("_", ""):
            out.append(None)
            continue
        try:
            v = float(part)
        except ValueError:
            raise SolverInputError(f"{what} {text!r}: {part!r} is not a number") from None
        if not math.isfinite(v):
            raise SolverInputError(f"{what} {text!r}: {part!r} is not finite")
        out.append(v)
    if n is not None and len(out) != n:
        raise SolverInputError(f"{what} {text!r}: expected {n} comma-separated numbers")
    return out


def result_json(robot: Robot, res: EquilibriumResult, bar_radius: float = 0.01) -> dict:
    out = res.to_json()
    out["topology"] = robot.topology.name
    out["formulation"] = robot.formulation
    from prismgen.clearance import clearance

    out["clearance"] = clearance(robot.topology, res.nodes, bar_radius_m=bar_radius)
    return out


def _emit(robot: Robot, res: EquilibriumResult, args) -> int:
    data = result_json(robot, res, args.bar_radius)
    if args.json:
        text = json.dumps(data, indent=2, allow_nan=True)
        if args.json == "-":
            print(text)
        else:
            Path(args.json).write_text(text + "\n")
    if args.json != "-":
        print(summary(res, data))
    return 0 if res.converged else 1


def summary(res: EquilibriumResult, data: dict | None = None) -> str:
    state = "converged" if res.converged else "NOT converged"
    lines = [
        f"{res.task}: {state} after {res.iterations} iterations ({res.method}), "
        f"residual {res.residual_norm:.3g}: {res.reason}"
    ]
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
                f"clearance: closest {closest.get('pair')} {closest.get('distance_m', float('nan')):.4f} m"
                + (f"; {len(c.get('collisions', []))} collisions" if c.get("collisions") else "")
            )
    return "\n".join(lines)


def cmd_solve(args) -> int:
    robot = Robot.load(args.file, formulation=args.formulation)
    overrides = parse_set(args.set)
    if args.formulation == "general":
        robot, overrides = robot.with_geometry(overrides)
    res = robot.solve(overrides=overrides)
    return _emit(robot, res, args)


def cmd_ik(args) -> int:
    robot, overrides = Robot.load(args.file).with_geometry(parse_set(args.set))
    target = _floats(args.target, "--target", 3)
    orientation = (
        _floats(args.orientation, "--orientation", 3, allow_blank=True)
        if args.orientation
        else None
    )
    free = [s.strip() for s in args.free_inputs.split(",")] if args.free_inputs else None
    res = robot.ik(
        target=target,
        overrides=parse_set(args.set),
        plate=args.plate,
        orientation=orientation,
        free_inputs=free,
    )
    return _emit(robot, res, args)


def read_table(path: str) -> tuple[list[float], list[dict[str, float]]]:
    """A CSV with a header; first column `time` (s). Clear errors name file, line, column."""
    try:
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError) as exc:
        raise SolverInputError(f"{path}: cannot read: {exc}") from None
    if not rows:
        raise SolverInputError(f"{path}: empty file (expected a header: time,<columns>)")
    header = [h.strip() for h in rows[0]]
    if len(header) < 2 or header[0] != "time":
        raise SolverInputError(
            f"{path}:1: header must start with 'time' and name at least one column"
        )
    times, table = [], []
    for ln, row in enumerate(rows[1:], start=2):
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise SolverInputError(f"{path}:{ln}: {len(row)} values, header has {len(header)}")
        vals = []
        for col, cell in zip(header, row):
            try:
                v = float(cell)
            except ValueError:
                raise SolverInputError(
                    f"{path}:{ln}: column {col!r}: {cell!r} is not a number"
                ) from None
            if not math.isfinite(v):
                raise SolverInputError(f"{path}:{ln}: column {col!r}: {cell!r} is not finite")
            vals.append(v)
        times.append(vals[0])
        table.append(dict(zip(header[1:], vals[1:])))
    if not table:
        raise SolverInputError(f"{path}: no data rows")
    return times, table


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


def motion_header(robot: Robot, input_names: list[str]) -> list[str]:
    mod = robot.module
    cols = ["time"] + input_names
    for pl in mod.PLATE_NAMES:
        cols += [f"{pl}.{c}" for c in ("x", "y", "z", "phi_x", "phi_y", "phi_z")]
    for n in mod.NODE_NAMES:
        cols += [f"{n}.x", f"{n}.y", f"{n}.z"]
    cols += [f"{c}.tension" for c in mod.CABLE_NAMES if f"{c}.tension" not in input_names]
    return cols + ["converged", "residual_norm"]


def motion_row(robot: Robot, t: float, res: EquilibriumResult, input_names: list[str]) -> list:
    mod = robot.module
    inputs = dict(res.inputs)
    row = [t]
    for name in input_names:
        cable, _, qty = name.rpartition(".")
        if name in inputs:
            row.append(inputs[name])
        elif qty == "tension":
            row.append(res.cables[cable].tension_n)
        elif qty == "length":
            row.append(res.cables[cable].length_m)
        else:
            row.append(float(res.p[mod.INPUT_NAMES.index(name)]))
    for pl in mod.PLATE_NAMES:
        row += [res.coordinates[f"{pl}.{c}"] for c in ("x", "y", "z", "phi_x", "phi_y", "phi_z")]
    for n in mod.NODE_NAMES:
        row += [float(v) for v in res.nodes[n]]
    row += [res.cables[c].tension_n for c in mod.CABLE_NAMES if f"{c}.tension" not in input_names]
    return row + [int(res.converged), res.residual_norm]


def cmd_motion(args) -> int:
    robot = Robot.load(args.file)
    overrides = parse_set(args.set)
    mode = "forward" if args.inputs else "inverse"
    times, table = read_table(args.inputs or args.targets)
    if mode == "inverse":
        plate = robot.top_plate()
        table = [{(k if "." in k else f"{plate}.{k}"): v for k, v in row.items()} for row in table]
        input_names = robot.actuated_inputs(robot.effective_topology(overrides))
    else:
        input_names = list(table[0])
    progress = Progress(len(table), enabled=not args.quiet and sys.stderr.isatty())
    results = robot.motion(table, mode, overrides=overrides, progress=progress)
    out = Path(args.output)
    tmp = out.with_name(out.name + ".partial")
    with open(tmp, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(motion_header(robot, input_names))
        for t, res in zip(times, results):
            w.writerow(motion_row(robot, t, res, input_names))
    tmp.replace(out)
    failed = sum(not r.converged for r in results)
    print(f"motion ({mode}): {len(results)} steps, {failed} not converged; wrote {out}")
    if failed:
        first = next(i for i, r in enumerate(results) if not r.converged)
        print(f"first failure at time {times[first]}: {results[first].reason}", file=sys.stderr)
    return 0 if failed == 0 else 1
