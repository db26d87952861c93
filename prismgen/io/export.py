"""3-D export of a posture with trimesh: GLB, STL, OBJ and PLY.

Every element is one named part: bars "bar.<name>" (cylinders of `bar_radius_m`), wires
"wire.<name>" (thin tubes along the route, one part per cable) and bodies
"body.<name>" (thin prisms over the polygon of the body's nodes). Positions are metres
inside; a file is written in metres or millimetres (`units`): by default millimetres for
STL, OBJ and PLY (CAD tools read STL as millimetres) and metres for GLB (glTF's unit).
Each file says which (`read_units`): STL an empty first solid `solid prismgen units mm`
(ASCII STL has no comments), OBJ a comment `# prismgen units mm`, PLY a header comment
`comment prismgen units mm`, GLB `asset.extras.units`. `load_parts` returns metres.

How the part names survive in each format (`load_parts` reads all four back):
- GLB: scene nodes and geometries carry the names (`trimesh.load` gives a Scene).
- OBJ: one `o <name>` object per part (`trimesh.load(path, split_objects=True)`).
- STL: ASCII STL with one `solid <name>` per part (trimesh loads it as a Scene).
- PLY: one mesh (the format has no parts) with an integer face property `part` and header
  comments `comment prismgen part <index> <name>`.

A motion exports as one file per frame: `<stem>_0000.<ext>`, `<stem>_0001.<ext>`, ...
Every file is written atomically (a temporary file renamed over the target).

A new format is an encoder `(parts, units) -> bytes` in ENCODERS and its default unit in
DEFAULT_UNITS.
"""

from __future__ import annotations

import json
import struct
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh

from prismgen.cli import checks as C
from prismgen.errors import PrismgenError, SolverInputError
from prismgen.model.rotations import rotation_xyz
from prismgen.model.topology import Body, Topology
from prismgen.safeio import atomic_write_bytes, check_output_path

UNITS = {"m": 1.0, "mm": 1000.0}  # file units per metre
DEFAULT_UNITS = {"glb": "m", "stl": "mm", "obj": "mm", "ply": "mm"}
FORMATS = tuple(DEFAULT_UNITS)
UNITS_MARK = "prismgen units"
DEFAULT_BAR_RADIUS_M = 0.01  # half the default bar diameter (topology.DEFAULT_BAR_DIAMETER_M)
DEFAULT_WIRE_RADIUS_M = 0.002
DEFAULT_PLATE_THICKNESS_M = 0.01
PLY_PART_COMMENT = "prismgen part"

# Colours shared with prismgen.io.plots (RGBA 0-255).
STAGE_COLOURS = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
    (188, 189, 34),
    (23, 190, 207),
]
WIRE_KIND_COLOURS = {
    "active": (200, 30, 30),
    "passive": (30, 90, 200),
    "saddle": (20, 150, 60),
    "top": (150, 60, 170),
    "vertical": (230, 140, 20),
}
OTHER_WIRE_COLOUR = (60, 60, 60)
BODY_COLOUR = (170, 170, 175)


class ExportError(PrismgenError):
    """An export that cannot be written (format, path, posture)."""


def stage_colour(stage: int) -> tuple[int, int, int]:
    return STAGE_COLOURS[(int(stage) - 1) % len(STAGE_COLOURS)]


def wire_colour(kind: str) -> tuple[int, int, int]:
    return WIRE_KIND_COLOURS.get(kind, OTHER_WIRE_COLOUR)


# ----------------------------------------------------------------- posture geometry


def body_node_positions(body: Body, position=None, euler_xyz=None) -> dict[str, np.ndarray]:
    """World positions of a body's nodes: position + R(euler) @ node."""
    pos = np.asarray(body.position if position is None else position, dtype=float)
    rot = rotation_xyz(body.euler_xyz if euler_xyz is None else euler_xyz)
    return {n: pos + rot @ np.asarray(v, dtype=float) for n, v in body.nodes.items()}


def as_nodes(nodes: Mapping[str, object]) -> dict[str, np.ndarray]:
    return {k: np.asarray(v, dtype=float).reshape(3) for k, v in nodes.items()}


def complete_nodes(topology: Topology, nodes: Mapping[str, object]) -> dict[str, np.ndarray]:
    """`nodes` plus the fixed bodies' nodes it lacks; raises if a moving node is missing."""
    out = as_nodes(nodes)
    for body in topology.bodies:
        if body.kind == "fixed":
            for n, v in body_node_positions(body).items():
                out.setdefault(n, v)
    missing = [n for n in topology.node_names() if n not in out]
    if missing:
        raise SolverInputError(f"the posture has no position for nodes {', '.join(missing)}")
    return out


def body_polygon(
    body: Body, nodes: Mapping[str, np.ndarray]
) -> tuple[list[str], np.ndarray] | None:
    """The body's nodes ordered around their centroid in their best-fit plane, and the
    unit normal; None when the nodes do not span a polygon (fewer than 3 or collinear)."""
    names = [n for n in body.nodes if n in nodes]
    if len(names) < 3:
        return None
    pts = np.array([nodes[n] for n in names])
    centre = pts.mean(axis=0)
    _, sv, vt = np.linalg.svd(pts - centre)
    if sv[1] <= 1e-9 * max(1.0, sv[0]):
        return None
    u, v, normal = vt[0], vt[1], vt[2]
    if normal[2] < 0:  # a consistent orientation: normal up where it can be
        normal, v = -normal, -v
    angle = np.arctan2((pts - centre) @ v, (pts - centre) @ u)
    order = np.argsort(angle)
    return [names[i] for i in order], normal


# --------------------------------------------------------------------- meshes


def _cylinder(
    p0: np.ndarray, p1: np.ndarray, radius: float, sections: int
) -> trimesh.Trimesh | None:
    if np.linalg.norm(p1 - p0) <= 1e-12:
        return None
    return trimesh.creation.cylinder(radius=radius, segment=np.array([p0, p1]), sections=sections)


def _coloured(mesh: trimesh.Trimesh, rgb: Sequence[int]) -> trimesh.Trimesh:
    mesh.visual.face_colors = np.tile([*rgb, 255], (len(mesh.faces), 1)).astype(np.uint8)
    return mesh


def posture_meshes(
    topology: Topology,
    nodes: Mapping[str, object],
    bar_radius_m: float | None = None,
    wire_radius_m: float = DEFAULT_WIRE_RADIUS_M,
    plate_thickness_m: float = DEFAULT_PLATE_THICKNESS_M,
    sections: int = 16,
    wires: bool = True,
) -> dict[str, trimesh.Trimesh]:
    """One coloured mesh per element, keyed by part name (bodies, bars, then wires).

    Bars are cylinders of `bar_radius_m`, or of half each bar's diameter when None.
    """
    sizes = (wire_radius_m, plate_thickness_m) + (() if bar_radius_m is None else (bar_radius_m,))
    if not all(np.isfinite(v) and v > 0 for v in sizes):
        raise ExportError("bar radius, wire radius and plate thickness must be positive")
    pos = complete_nodes(topology, nodes)
    parts: dict[str, trimesh.Trimesh] = {}
    for body in topology.bodies:
        poly = body_polygon(body, pos)
        if poly is None:
            continue
        names, normal = poly
        pts = np.array([pos[n] for n in names])
        half = 0.5 * plate_thickness_m * normal
        hull = trimesh.convex.convex_hull(np.vstack([pts - half, pts + half]))
        parts[f"body.{body.name}"] = _coloured(hull, BODY_COLOUR)
    for bar in topology.bars:
        a, b = bar.ends
        radius = 0.5 * topology.diameter_of(bar) if bar_radius_m is None else bar_radius_m
        mesh = _cylinder(pos[a], pos[b], radius, sections)
        if mesh is not None:
            parts[f"bar.{bar.name}"] = _coloured(mesh, stage_colour(bar.stage))
    if wires:
        for cable in topology.cables:
            tubes = [
                _cylinder(pos[a], pos[b], wire_radius_m, max(6, sections // 2))
                for a, b in cable.segments()
            ]
            tubes = [t for t in tubes if t is not None]
            if tubes:
                mesh = trimesh.util.concatenate(tubes)
                parts[f"wire.{cable.name}"] = _coloured(mesh, wire_colour(cable.kind))
    return parts


def posture_scene(topology: Topology, nodes: Mapping[str, object], **kwargs) -> trimesh.Scene:
    """A trimesh Scene with one named node (and geometry) per element."""
    scene = trimesh.Scene()
    for name, mesh in posture_meshes(topology, nodes, **kwargs).items():
        scene.add_geometry(mesh, node_name=name, geom_name=name)
    scene.metadata["prismgen_topology"] = topology.name
    return scene


# --------------------------------------------------------------------- writing


def format_for(path: str | Path, file_format: str | None) -> str:
    fmt = (file_format or Path(path).suffix.lstrip(".")).lower()
    if fmt not in FORMATS:
        raise ExportError(
            f"cannot tell the export format of {str(path)!r}: use --format "
            f"{'|'.join(FORMATS)} or an output name ending .glb, .stl, .obj or .ply"
        )
    return fmt


def units_for(file_format: str, units: str | None) -> str:
    """`units`, or the format's default (mm for STL, OBJ, PLY; m for GLB)."""
    units = units or DEFAULT_UNITS[file_format]
    if units not in UNITS:
        raise ExportError(f"units must be {' or '.join(UNITS)}, not {units!r}")
    return units


def _stl(parts: Mapping[str, trimesh.Trimesh], units: str) -> bytes:
    # ASCII STL has no comments: an empty first solid carries the units
    chunks = [f"solid {UNITS_MARK} {units}\nendsolid {UNITS_MARK} {units}"]
    for name, mesh in parts.items():
        text = trimesh.exchange.stl.export_stl_ascii(mesh)
        _, _, rest = text.partition("\n")
        chunks.append(f"solid {name}\n{rest.rstrip()}".replace("\nendsolid", f"\nendsolid {name}"))
    return ("\n".join(chunks) + "\n").encode()


def _ply(parts: Mapping[str, trimesh.Trimesh], units: str) -> bytes:
    names = list(parts)
    mesh = trimesh.util.concatenate([parts[n] for n in names])
    mesh.face_attributes["part"] = np.concatenate(
        [np.full(len(parts[n].faces), i, dtype=np.int32) for i, n in enumerate(names)]
    )
    raw = trimesh.exchange.ply.export_ply(mesh, encoding="binary", include_attributes=True)
    at = raw.index(b"\n", raw.index(b"format ")) + 1
    comments = f"comment {UNITS_MARK} {units}\n"
    comments += "".join(f"comment {PLY_PART_COMMENT} {i} {n}\n" for i, n in enumerate(names))
    return raw[:at] + comments.encode() + raw[at:]


def _scene(parts: Mapping[str, trimesh.Trimesh]) -> trimesh.Scene:
    scene = trimesh.Scene()
    for name, mesh in parts.items():
        scene.add_geometry(mesh, node_name=name, geom_name=name)
    return scene


def _obj(parts: Mapping[str, trimesh.Trimesh], units: str) -> bytes:
    # geometry and vertex colours, no material library
    text = trimesh.exchange.obj.export_obj(_scene(parts), include_texture=False, include_color=True)
    return f"# {UNITS_MARK} {units}\n{text}".encode()


def _glb(parts: Mapping[str, trimesh.Trimesh], units: str) -> bytes:
    def mark(tree: dict) -> None:
        tree["asset"]["extras"] = {"units": units, "generator": "prismgen"}

    return _scene(parts).export(file_type="glb", tree_postprocessor=mark)


# format -> encoder(parts in the file's units, units) -> the file's bytes
ENCODERS: dict[str, Callable[[Mapping[str, trimesh.Trimesh], str], bytes]] = {
    "stl": _stl,
    "ply": _ply,
    "obj": _obj,
    "glb": _glb,
}


def write_parts(
    parts: Mapping[str, trimesh.Trimesh],
    path: str | Path,
    file_format: str,
    units: str | None = None,
) -> Path:
    """Write `parts` (positions in m) to `path` in `units`, atomically; return the path."""
    path = check_output_path(path, "export")
    fmt = format_for(path, file_format)
    units = units_for(fmt, units)
    if not parts:
        raise ExportError("nothing to export: the posture has no bars, wires or plates")
    scale = UNITS[units]
    if scale != 1.0:
        parts = {n: m.copy().apply_scale(scale) for n, m in parts.items()}
    atomic_write_bytes(path, ENCODERS[fmt](parts, units), "export")
    return path


def export_posture(
    topology: Topology,
    nodes: Mapping[str, object],
    path: str | Path,
    file_format: str | None = None,
    units: str | None = None,
    **kwargs,
) -> Path:
    """Write one posture to `path` (format from `file_format` or the file name; units
    `units` or the format's default)."""
    fmt = format_for(path, file_format)
    out = check_output_path(path, "export")
    units = units_for(fmt, units)
    return write_parts(posture_meshes(topology, nodes, **kwargs), out, fmt, units)


def frame_paths(path: str | Path, count: int, file_format: str | None = None) -> list[Path]:
    """`<stem>_0000.<ext>` ... next to `path` (or inside it, when it is a directory)."""
    path = Path(path)
    fmt = file_format or path.suffix.lstrip(".")
    if path.is_dir():
        stem, parent = "frame", path
    else:
        stem, parent = path.stem if path.suffix else path.name, path.parent
    fmt = format_for(f"x.{fmt}", fmt)
    width = max(4, len(str(max(count - 1, 0))))
    return [parent / f"{stem}_{k:0{width}d}.{fmt}" for k in range(count)]


def export_frames(
    topology: Topology,
    frames: Sequence[Mapping[str, object]],
    path: str | Path,
    file_format: str | None = None,
    indices: Sequence[int] | None = None,
    units: str | None = None,
    **kwargs,
) -> list[Path]:
    """A motion as one file per frame (see `frame_paths` for the names).

    `indices` numbers the files (e.g. the motion's row numbers when unconverged rows are
    left out); by default 0, 1, 2, ...
    """
    fmt = format_for(path if Path(path).suffix else f"x.{file_format}", file_format)
    indices = list(range(len(frames)) if indices is None else indices)
    if len(indices) != len(frames):
        raise ExportError("export_frames: one index per frame")
    names = frame_paths(path, max(indices, default=-1) + 1, fmt)
    units = units_for(fmt, units)
    for k in indices:  # every name checked before the first file is written
        check_output_path(names[k], "export")
    out = []
    for k, frame in zip(indices, frames, strict=True):
        out.append(write_parts(posture_meshes(topology, frame, **kwargs), names[k], fmt, units))
    return out


# --------------------------------------------------------------------- reading back


def read_units(path: str | Path) -> str | None:
    """The units an exported file says it is in ("m" or "mm"), None if it does not say."""
    path = Path(path)
    fmt = format_for(path, None)
    with path.open("rb") as fh:
        head = fh.read(1 << 16)
    if fmt == "glb":
        if len(head) < 20 or head[:4] != b"glTF":
            return None
        (length,) = struct.unpack_from("<I", head, 12)
        with path.open("rb") as fh:
            fh.seek(20)
            tree = json.loads(fh.read(length))
        extras = tree.get("asset", {}).get("extras", {})
        units = extras.get("units") if isinstance(extras, dict) else None
        return units if units in UNITS else None
    prefix = {"stl": "solid ", "obj": "# ", "ply": "comment "}[fmt] + UNITS_MARK + " "
    for raw in head.split(b"\n")[:64]:
        line = raw.decode("ascii", "replace").strip()
        if line.startswith(prefix) and line[len(prefix) :] in UNITS:
            return line[len(prefix) :]
    return None


def load_parts(path: str | Path, metres: bool = True) -> dict[str, trimesh.Trimesh]:
    """Read an exported file back into {part name: mesh} (any of the four formats).

    With `metres` (the default) the meshes are scaled from the file's units to metres.
    """
    parts = _load_parts(Path(path))
    units = read_units(path)
    if metres and units and UNITS[units] != 1.0:
        parts = {n: m.copy().apply_scale(1.0 / UNITS[units]) for n, m in parts.items()}
    return parts


def _load_parts(path: Path) -> dict[str, trimesh.Trimesh]:
    fmt = format_for(path, None)
    if fmt == "ply":
        names = {}
        with path.open("rb") as fh:
            for line in fh:
                text = line.decode("ascii", "replace").strip()
                if text == "end_header":
                    break
                prefix = f"comment {PLY_PART_COMMENT} "
                if text.startswith(prefix):
                    idx, _, name = text[len(prefix) :].partition(" ")
                    names[int(idx)] = name
        mesh = trimesh.load(path, process=False)
        part = mesh.metadata["_ply_raw"]["face"]["data"]["part"]
        out = {}
        for idx, name in sorted(names.items()):
            sub = mesh.submesh([np.flatnonzero(part == idx)], append=True)
            out[name] = sub
        return out
    kwargs = {"split_objects": True, "group_material": False} if fmt == "obj" else {}
    loaded = trimesh.load(path, force="scene", **kwargs)
    return {name: geom for name, geom in loaded.geometry.items()}


# --------------------------------------------------------------------- motion CSV


@dataclass
class MotionFrames:
    """Node positions over a motion read from `prismgen motion`'s CSV."""

    times: list[float]
    frames: list[dict[str, np.ndarray]]
    converged: list[bool]
    inputs: list[dict[str, float]] = field(default_factory=list)

    def converged_frames(self) -> list[dict[str, np.ndarray]]:
        return [f for f, ok in zip(self.frames, self.converged, strict=True) if ok]


def _truth(text: str) -> bool:
    return text.strip().lower() in ("1", "true", "yes", "y", "t", "1.0")


def read_motion_csv(path: str | Path, topology: Topology) -> MotionFrames:
    """Read `time,<inputs...>,<plate>.x..phi_z,<node>.x,.y,.z,...,converged`.

    Node columns are matched by the topology's node names; nodes of fixed bodies may be
    absent, and a free plate's nodes are placed from its pose columns when absent. The
    file is read with `cli_checks.read_csv`'s limits; a row with a non-finite position
    counts as not converged, a finite one beyond MAX_COORDINATE_M is an error.
    """
    path = Path(path)
    table = C.read_csv(path, "motion file")
    header = table.header
    node_names = topology.node_names()
    have = [n for n in node_names if all(f"{n}.{c}" in header for c in "xyz")]
    pose = ("x", "y", "z", "phi_x", "phi_y", "phi_z")
    plates = [b for b in topology.free_plates() if all(f"{b.name}.{c}" in header for c in pose)]
    if not have and not plates:
        raise SolverInputError(
            f"motion file {path}: no node columns (<node>.x, <node>.y, <node>.z) for the nodes "
            f"of {topology.name} ({', '.join(node_names[:6])}, ...)"
        )
    known = {f"{n}.{c}" for n in have for c in "xyz"}
    known |= {f"{b.name}.{c}" for b in plates for c in pose}
    bookkeeping = ("time", "converged", "slack", "feasible", "residual_norm")
    input_cols = [h for h in header if h not in known and h not in bookkeeping]
    times, frames, ok, inputs = [], [], [], []
    lim = C.MAX_COORDINATE_M
    for k, (line, cells) in enumerate(table.rows):
        row = dict(zip(header, cells))

        def num(col: str, line: int = line, row: dict = row) -> float:
            try:
                v = C.parse_number(row[col])
            except ValueError:
                raise SolverInputError(
                    f"motion file {path}, line {line}: column {col!r}: {row[col]!r} is not a number"
                ) from None
            if np.isfinite(v) and abs(v) > lim:
                raise SolverInputError(
                    f"motion file {path}, line {line}: column {col!r}: {v:g} is beyond "
                    f"+-{lim:g} (m or rad)"
                )
            return v

        nodes = {n: np.array([num(f"{n}.{c}") for c in "xyz"]) for n in have}
        for b in plates:
            p = [num(f"{b.name}.{c}") for c in pose]
            for n, v in body_node_positions(b, p[:3], p[3:]).items():
                nodes.setdefault(n, v)
        t = num("time") if row.get("time", "").strip() else float(k)
        if not np.isfinite(t):
            raise SolverInputError(f"motion file {path}, line {line}: time {t} is not finite")
        vals = {}
        for h in input_cols:
            try:
                vals[h] = C.parse_number(row[h])
            except ValueError:
                pass
        conv = _truth(row["converged"]) if "converged" in row else True
        if conv and not all(np.all(np.isfinite(v)) for v in nodes.values()):
            conv = False
        times.append(t)
        frames.append(complete_nodes(topology, nodes))
        ok.append(conv)
        inputs.append(vals)
    return MotionFrames(times, frames, ok, inputs)
