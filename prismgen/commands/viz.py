"""`prismgen plot` and `prismgen export`: pictures and 3-D files of a posture or a motion.

    prismgen plot FILE [--set KEY=VALUE ...] [--motion CSV] [--measured JSON] -o OUT.png
    prismgen export FILE [--set KEY=VALUE ...] --format glb|stl|obj|ply -o OUT [--motion CSV]

FILE is a topology file or a shipped topology's name. Without --motion the posture is the
equilibrium for the file's inputs with the --set overrides applied; with --motion it is the
node positions of each row of a `prismgen motion` CSV (rows that did not converge are
left out). Exit status: 0 written, 1 written but the posture is not a valid equilibrium
(did not converge, or a motion row did not), 2 bad input.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

from prismgen.errors import PrismgenError, SolverInputError

VIEWS = ("auto", "posture", "topology", "overlay", "paths")


def _add_common(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", metavar="FILE", help="topology YAML file or shipped topology name")
    p.add_argument(
        "--set",
        dest="set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a field for this run: a1.tension=70, a1.law=length, gravity=0 (repeatable)",
    )
    p.add_argument("--motion", metavar="CSV", help="a `prismgen motion` CSV: use its frames")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="file to write")


def register(subparsers) -> None:
    plot = subparsers.add_parser(
        "plot",
        help="draw a posture, a model-vs-measured overlay, motion paths or the topology",
        description=(
            "Draw a PNG (or any format matplotlib writes, by the output's extension). "
            "--view auto: paths with --motion, overlay with --measured, else the posture."
        ),
    )
    _add_common(plot)
    plot.add_argument("--view", choices=VIEWS, default="auto", help="what to draw")
    plot.add_argument(
        "--measured",
        metavar="FILE",
        help="measured nodes for an overlay: JSON {node: [x, y, z]} or a result JSON with "
        "'nodes', or CSV with columns node,x,y,z (metres)",
    )
    plot.add_argument("--labels", action="store_true", help="label the nodes")
    plot.add_argument(
        "--nodes", metavar="N1,N2,...", help="nodes whose paths to draw (default: all moving)"
    )
    plot.add_argument(
        "--bar-radius",
        type=float,
        default=0.01,
        metavar="M",
        help="bar radius for the clearance note (m)",
    )
    plot.add_argument("--dpi", type=int, default=110)
    plot.set_defaults(func=run_plot)

    export = subparsers.add_parser(
        "export",
        help="write the posture (or each motion frame) as GLB, STL, OBJ or PLY",
        description=(
            "Bars as cylinders, wires as thin tubes, plates as thin prisms; one named part per "
            "element. With --motion, one file per frame: OUT_0000.ext, OUT_0001.ext, ..."
        ),
    )
    _add_common(export)
    export.add_argument(
        "--format",
        choices=("glb", "stl", "obj", "ply"),
        help="file format (default: from the output's extension)",
    )
    export.add_argument("--bar-radius", type=float, default=0.01, metavar="M")
    export.add_argument("--wire-radius", type=float, default=0.002, metavar="M")
    export.add_argument("--plate-thickness", type=float, default=0.01, metavar="M")
    export.add_argument("--no-wires", action="store_true", help="bars and plates only")
    export.set_defaults(func=run_export)


# ----------------------------------------------------------------------- helpers


def _overrides(args) -> dict[str, str]:
    from prismgen.api import parse_set

    return parse_set(args.set)


def _topology(args):
    from prismgen.api import _load_topology

    return _load_topology(args.file)


def _solve(args):
    from prismgen.api import Robot

    robot = Robot.load(args.file)
    result = robot.solve(overrides=_overrides(args))
    return robot, result


def _motion(args, topology):
    from prismgen.export import read_motion_csv

    motion = read_motion_csv(args.motion, topology)
    keep = [k for k, ok in enumerate(motion.converged) if ok]
    if not keep:
        raise SolverInputError(f"motion file {args.motion}: no converged rows to draw")
    skipped = len(motion.frames) - len(keep)
    if skipped:
        print(
            f"prismgen: warning: {skipped} motion rows did not converge; left out", file=sys.stderr
        )
    return motion, keep, skipped


def read_measured(path: str | Path) -> dict[str, list[float]]:
    """Measured node positions (m) from JSON ({node: xyz} or {"nodes": {...}}) or CSV."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise SolverInputError(f"measured file {path}: {exc.strerror or exc}") from None
    try:
        if path.suffix.lower() == ".csv":
            rows = list(csv.DictReader(text.splitlines()))
            data = {r["node"]: [float(r[c]) for c in "xyz"] for r in rows}
        else:
            raw = json.loads(text)
            raw = raw.get("nodes", raw) if isinstance(raw, dict) else raw
            data = {str(k): [float(x) for x in v] for k, v in raw.items()}
    except (ValueError, KeyError, TypeError, AttributeError) as exc:
        raise SolverInputError(
            f"measured file {path}: expected JSON {{node: [x, y, z]}} or CSV node,x,y,z ({exc})"
        ) from None
    bad = [k for k, v in data.items() if len(v) != 3]
    if bad:
        raise SolverInputError(f"measured file {path}: nodes {', '.join(bad)} need 3 coordinates")
    return data


# ----------------------------------------------------------------------- commands


def run_plot(args) -> int:
    from prismgen import viz
    from prismgen.clearance import clearance, summary

    view = args.view
    if view == "auto":
        view = "paths" if args.motion else "overlay" if args.measured else "posture"
    if view == "paths" and not args.motion:
        raise SolverInputError("--view paths needs --motion CSV")
    if view == "overlay" and not args.measured:
        raise SolverInputError("--view overlay needs --measured FILE")
    status = 0
    if view == "topology":
        fig = viz.plot_topology(_topology(args))
    elif view == "paths":
        topology = _topology(args)
        motion, keep, skipped = _motion(args, topology)
        names = [n.strip() for n in args.nodes.split(",")] if args.nodes else None
        if names:
            unknown = [n for n in names if n not in topology.node_names()]
            if unknown:
                raise SolverInputError(f"--nodes: no nodes {', '.join(unknown)} in {topology.name}")
        fig = viz.plot_paths(
            topology,
            [motion.frames[k] for k in keep],
            nodes=names,
            labels=args.labels or names is not None,
        )
        status = 1 if skipped else 0
    else:
        robot, result = _solve(args)
        topology = robot.topology  # names and kinds do not change with --set
        report = clearance(topology, result.nodes, bar_radius_m=args.bar_radius)
        note = summary(report)
        if not result.converged:
            note = f"NOT AN EQUILIBRIUM: {result.reason}\n{note}"
            status = 1
        elif result.slack:
            note = f"slack cables: {', '.join(result.slack)}\n{note}"
        tensions = viz.tensions_of(result)
        if view == "overlay":
            measured = read_measured(args.measured)
            unknown = [n for n in measured if n not in result.nodes]
            if unknown:
                raise SolverInputError(
                    f"measured file {args.measured}: no nodes {', '.join(unknown)} in "
                    f"{topology.name}"
                )
            fig = viz.plot_overlay(topology, result.nodes, measured, tensions, labels=args.labels)
        colour = "firebrick" if status or result.slack or report["collisions"] else "0.3"
        if view == "overlay":
            fig.text(0.02, 0.02, note, color=colour, fontsize=9)
        else:
            fig = viz.plot_posture(
                topology, result.nodes, tensions, labels=args.labels, note=note, note_colour=colour
            )
        if status:
            print(
                f"prismgen: warning: the solve did not converge ({result.reason}); "
                "the picture is not an equilibrium",
                file=sys.stderr,
            )
    try:
        viz.save(fig, args.output, dpi=args.dpi)
    except (OSError, ValueError) as exc:
        raise PrismgenError(f"cannot write {args.output}: {exc}") from None
    print(args.output)
    return status


def run_export(args) -> int:
    from prismgen import export as X

    options = {
        "bar_radius_m": args.bar_radius,
        "wire_radius_m": args.wire_radius,
        "plate_thickness_m": args.plate_thickness,
        "wires": not args.no_wires,
    }
    fmt = args.format or X.format_for(args.output, None)
    if args.motion:
        topology = _topology(args)
        motion, keep, skipped = _motion(args, topology)
        paths = X.export_frames(
            topology, [motion.frames[k] for k in keep], args.output, fmt, indices=keep, **options
        )
        print(f"{len(paths)} frames: {paths[0]} ... {paths[-1]}" if len(paths) > 1 else paths[0])
        return 1 if skipped else 0
    robot, result = _solve(args)
    topology = robot.topology  # names and kinds do not change with --set
    try:
        path = X.export_posture(topology, result.nodes, args.output, fmt, **options)
    except OSError as exc:
        raise PrismgenError(f"cannot write {args.output}: {exc}") from None
    print(path)
    if not result.converged:
        print(
            f"prismgen: warning: the solve did not converge ({result.reason}); "
            "the exported posture is not an equilibrium",
            file=sys.stderr,
        )
        return 1
    return 0
