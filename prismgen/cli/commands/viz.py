"""`prismgen plot` and `prismgen export`: pictures and 3-D files of a posture or a motion.

    prismgen plot FILE [--set KEY=VALUE ...] [--motion CSV] [--measured JSON] -o OUT.png
    prismgen export FILE [--set KEY=VALUE ...] --format glb|stl|obj|ply -o OUT [--motion CSV]

FILE is a topology file or a shipped topology's name. Without --motion the posture is the
equilibrium for the file's inputs with the --set overrides applied; with --motion it is the
node positions of each row of a `prismgen motion` CSV (rows that did not converge are
left out). Exit status: 0 written, 1 written but the posture is not a valid equilibrium
(did not converge, or a motion row did not), 2 bad input, 3 written but the posture is
infeasible (bars collide). Every output name is checked before the work and written
atomically; the name printed is the name written.
"""

from __future__ import annotations

import argparse
import io
import json
import sys
from pathlib import Path

from prismgen.cli import checks as C
from prismgen.cli.commands.solve import (
    add_bar_radius,
    add_file_and_set,
    bar_radius,
    exit_code,
    load_robot,
    overrides_of,
)
from prismgen.errors import SolverInputError
from prismgen.io import export as X
from prismgen.model.quantities import MAX_COORDINATE_M, Bound
from prismgen.model.registry import load_any
from prismgen.safeio import atomic_write_bytes, check_output_path, read_csv, read_input_text
from prismgen.sim.mjcf import run_export_mjcf
from prismgen.statics.clearance import clearance, summary

VIEWS = ("auto", "posture", "topology", "overlay", "paths")
PLOT_FORMATS = ("png", "pdf", "svg", "svgz", "eps", "ps", "jpg", "jpeg", "tif", "tiff", "webp")
DPI = C.integer(20, 600)


def _add_common(p: argparse.ArgumentParser, output_help: str) -> None:
    add_file_and_set(p)
    p.add_argument(
        "--motion",
        metavar="CSV",
        help="a `prismgen motion` CSV: use its frames' node positions (m) instead of a solve "
        "(default: solve FILE)",
    )
    p.add_argument("-o", "--output", required=True, metavar="OUT", help=output_help)


def configure_plot(plot: argparse.ArgumentParser) -> None:
    """The options of `prismgen plot`."""
    plot.description = (
        "Draw a PNG (or any format matplotlib writes, by the output's extension). "
        "--view auto: paths with --motion, overlay with --measured, else the posture."
    )
    _add_common(
        plot,
        "image to write (required); its extension picks the format: "
        f"{', '.join(PLOT_FORMATS)}; a name without one gets .png (the name written is printed)",
    )
    plot.add_argument(
        "--view",
        choices=VIEWS,
        default="auto",
        help="what to draw (default: auto: paths with --motion, overlay with --measured, "
        "else the posture)",
    )
    plot.add_argument(
        "--measured",
        metavar="FILE",
        help="measured nodes for an overlay: JSON {node: [x, y, z]} or a result JSON with "
        "'nodes', or CSV with columns node,x,y,z (metres) (default: none)",
    )
    plot.add_argument("--labels", action="store_true", help="label the nodes (default: off)")
    plot.add_argument(
        "--nodes",
        metavar="N1,N2,...",
        help="nodes whose paths to draw, with --motion (default: all moving)",
    )
    add_bar_radius(plot, "the clearance note")
    plot.add_argument(
        "--dpi",
        type=DPI,
        default=110,
        metavar="N",
        help="resolution in dots per inch, 20..600, of the 8 x 8 inch figure (default: 110)",
    )
    plot.set_defaults(func=run_plot)


def configure_export(export: argparse.ArgumentParser) -> None:
    """The options of `prismgen export`."""
    export.description = (
        "Bars as cylinders, wires as thin tubes, plates as thin prisms; one named part per "
        "element. With --motion, one file per frame: OUT_0000.ext, OUT_0001.ext, ..."
    )
    _add_common(
        export,
        "file to write (required); with --motion, frames OUT_0000.ext, ... beside it "
        "(or frame_0000.ext, ... inside it when OUT is a folder)",
    )
    export.add_argument(
        "--format",
        choices=(*X.FORMATS, "mjcf"),
        help="file format (default: from the output's extension)",
    )
    export.add_argument(
        "--units",
        choices=tuple(X.UNITS),
        help="length unit of the file's coordinates (default: "
        + "; ".join(
            f"{u} for {', '.join(f.upper() for f, v in X.DEFAULT_UNITS.items() if v == u)}"
            for u in sorted(set(X.DEFAULT_UNITS.values()), reverse=True)
        )
        + ": CAD tools read STL as mm, glTF is metres by definition); the file records it",
    )
    add_bar_radius(export, "the bar cylinders")
    export.add_argument(
        "--wire-radius",
        type=C.number(C.MIN_SIZE_M, 0.1, unit="m"),
        default=X.DEFAULT_WIRE_RADIUS_M,
        metavar="M",
        help=f"wire tube radius, m, in [1e-5, 0.1] (default: {X.DEFAULT_WIRE_RADIUS_M})",
    )
    export.add_argument(
        "--plate-thickness",
        type=C.number(C.MIN_SIZE_M, 1.0, unit="m"),
        default=X.DEFAULT_PLATE_THICKNESS_M,
        metavar="M",
        help=f"plate thickness, m, in [1e-5, 1] (default: {X.DEFAULT_PLATE_THICKNESS_M})",
    )
    export.add_argument(
        "--no-wires", action="store_true", help="bars and plates only (default: with wires)"
    )
    export.set_defaults(func=run_export)


# ----------------------------------------------------------------------- helpers


def _topology(args):
    return load_any(args.file)


def _solve(args):
    robot, overrides = load_robot(args)
    result = robot.solve(overrides=overrides)
    if result.friction is not None:
        slipping = sum(p.state == "slip" for p in result.friction.pulleys)
        print(
            "prismgen: note: friction at the pulleys: the posture drawn is the equilibrium "
            "reached from the frictionless one of the same inputs "
            + (
                "(every contact sticks there: the same posture)"
                if not slipping
                else f"({slipping} contacts slip)"
            )
            + "; solve --friction-band gives the range friction allows",
            file=sys.stderr,
        )
    return robot, result


def _changes(args) -> str | None:
    """The option that changes the solved posture (--set or --friction), if given."""
    if args.set:
        return "--set"
    return "--friction" if getattr(args, "friction", None) is not None else None


def plot_output(text: str, inputs: list) -> tuple[Path, str]:
    """-o of `plot`: the path to write (.png added when it has no extension) and the format."""
    out = Path(text)
    ext = out.suffix.lstrip(".").lower()
    if not out.name or text.endswith(("/", ".")):
        raise SolverInputError(f"-o {text!r}: give a file name such as posture.png")
    if not ext:
        out = out.with_name(out.name + ".png")
        ext = "png"
    if ext not in PLOT_FORMATS:
        raise SolverInputError(
            f"-o {text!r}: cannot write .{ext} images; use one of {', '.join(PLOT_FORMATS)}"
        )
    return C.output_file(out, "-o", inputs), ext


def _motion(args, topology):
    motion = X.read_motion_csv(args.motion, topology)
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
    """Measured node positions (m) from JSON ({node: xyz} or {"nodes": {...}}) or CSV.

    Every coordinate finite and within +-MAX_COORDINATE_M; errors name the file.
    """
    path = Path(path)
    what = f"measured file {path}"
    lim = MAX_COORDINATE_M
    if path.suffix.lower() == ".csv":
        table = read_csv(path, "measured file", first=("node", "x", "y", "z"))
        data: dict[str, list[float]] = {}
        for line, cells in table.rows:
            node = cells[0].strip()
            if node in data:
                raise SolverInputError(f"{what}:{line}: node {node!r} is listed twice")
            data[node] = [
                table.number(line, c, v, Bound(-lim, lim, "m").problem)
                for c, v in zip("xyz", cells[1:4])
            ]
        return data
    text = read_input_text(path, "measured file")
    try:
        raw = json.loads(text)
        raw = raw.get("nodes", raw) if isinstance(raw, dict) else raw
        data = {str(k): [float(x) for x in v] for k, v in raw.items()}
    except (ValueError, KeyError, TypeError, AttributeError, RecursionError) as exc:
        raise SolverInputError(
            f"{what}: expected JSON {{node: [x, y, z]}} or CSV node,x,y,z "
            f"({type(exc).__name__}: {' '.join(str(exc).split())[:200]})"
        ) from None
    if not data:
        raise SolverInputError(f"{what}: no nodes")
    bad = [k for k, v in data.items() if len(v) != 3]
    if bad:
        raise SolverInputError(f"{what}: nodes {', '.join(bad[:10])} need 3 coordinates")
    for k, v in data.items():
        for c, x in zip("xyz", v):
            problem = C.check_number(x, -lim, lim, unit="m")
            if problem:
                raise SolverInputError(f"{what}: node {k!r} {c}={x:g} {problem}")
    return data


# ----------------------------------------------------------------------- commands


def run_plot(args) -> int:
    from prismgen.io import plots as viz  # matplotlib: heavy, and `export` does not draw

    out, fmt = plot_output(args.output, [args.file, args.motion, args.measured])
    view = args.view
    if view == "auto":
        view = "paths" if args.motion else "overlay" if args.measured else "posture"
    if view == "paths" and not args.motion:
        raise SolverInputError("--view paths needs --motion CSV")
    if view == "overlay" and not args.measured:
        raise SolverInputError("--view overlay needs --measured FILE")
    for option, given, used_by in (
        ("--motion", args.motion, "paths"),
        ("--measured", args.measured, "overlay"),
        ("--nodes", args.nodes, "paths"),
    ):
        if given is not None and view != used_by:
            raise SolverInputError(f"{option} is drawn by --view {used_by} only, not {view}")
    if _changes(args) and view in ("topology", "paths"):
        raise SolverInputError(
            f"{_changes(args)} does not change --view {view} (it draws "
            + ("the file's topology" if view == "topology" else "the motion file's frames")
            + ")"
        )
    names = C.names(args.nodes, "--nodes") if args.nodes is not None else None
    measured = read_measured(args.measured) if view == "overlay" else None
    status = 0
    if view == "topology":
        fig = viz.plot_topology(_topology(args))
    elif view == "paths":
        topology = _topology(args)
        if names:
            unknown = [n for n in names if n not in topology.node_names()]
            if unknown:
                raise SolverInputError(f"--nodes: no nodes {', '.join(unknown)} in {topology.name}")
        motion, keep, skipped = _motion(args, topology)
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
        if measured is not None:
            unknown = [n for n in measured if n not in result.nodes]
            if unknown:
                raise SolverInputError(
                    f"measured file {args.measured}: no nodes {', '.join(unknown)} in "
                    f"{topology.name}"
                )
        report = clearance(topology, result.nodes, bar_radius_m=bar_radius(args, topology))
        note = summary(report)
        status = exit_code([result])
        if not result.converged:
            note = f"NOT AN EQUILIBRIUM: {result.reason}\n{note}"
        elif status:
            note = f"INFEASIBLE POSTURE\n{note}"
        elif result.slack:
            note = f"slack cables: {', '.join(result.slack)}\n{note}"
        tensions = viz.tensions_of(result)
        colour = "firebrick" if status or result.slack or report["collisions"] else "0.3"
        actuation = viz.describe_actuation(topology, result)
        if measured is not None:
            fig = viz.plot_overlay(
                topology,
                result.nodes,
                measured,
                tensions,
                labels=args.labels,
                actuation=actuation,
                note=note,
                note_colour=colour,
            )
        else:
            fig = viz.plot_posture(
                topology,
                result.nodes,
                tensions,
                labels=args.labels,
                note=note,
                note_colour=colour,
                actuation=actuation,
            )
        _warn(result, status, "picture")
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=args.dpi)
    atomic_write_bytes(out, buf.getvalue(), "-o")
    print(out)
    return status


def _warn(result, status: int, what: str) -> None:
    if not result.converged:
        print(
            f"prismgen: warning: the solve did not converge ({result.reason}); "
            f"the {what} is not an equilibrium",
            file=sys.stderr,
        )
    elif status:
        print(f"prismgen: warning: the {what} shows an infeasible posture", file=sys.stderr)


def run_export(args) -> int:
    if (args.format or Path(args.output).suffix.lstrip(".").lower()) in ("mjcf", "xml"):
        return run_export_mjcf(args, overrides_of(args))
    options = {
        "bar_radius_m": args.bar_radius,
        "wire_radius_m": args.wire_radius,
        "plate_thickness_m": args.plate_thickness,
        "wires": not args.no_wires,
    }
    if args.motion:
        if _changes(args):
            raise SolverInputError(
                f"{_changes(args)} does not change --motion frames (they are the file's)"
            )
        fmt = X.format_for(args.output, args.format)
        units = X.units_for(fmt, args.units)
        check_output_path(X.frame_paths(args.output, 1, fmt)[0], "-o")  # the folder
        topology = _topology(args)
        motion, keep, skipped = _motion(args, topology)
        paths = X.export_frames(
            topology,
            [motion.frames[k] for k in keep],
            args.output,
            fmt,
            indices=keep,
            units=units,
            **options,
        )
        print(f"{len(paths)} frames: {paths[0]} ... {paths[-1]}" if len(paths) > 1 else paths[0])
        return 1 if skipped else 0
    out = C.output_file(args.output, "-o", [args.file])
    fmt = X.format_for(args.output, args.format)
    units = X.units_for(fmt, args.units)
    robot, result = _solve(args)
    topology = robot.topology  # names and kinds do not change with --set
    path = X.export_posture(topology, result.nodes, out, fmt, units=units, **options)
    print(path)
    status = exit_code([result])
    _warn(result, status, "exported posture")
    return status
