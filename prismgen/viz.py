"""Pictures of a robot with matplotlib (Agg, no pyplot state): postures, overlays,
node paths over a motion and a topology diagram (networkx).

    fig = plot_posture(robot.topology, result.nodes, tensions=tensions_of(result))
    save(fig, "posture.png")

Postures draw bars coloured by stage, wires styled by kind (Cable.kind) and coloured by
tension with a colour bar, bodies with 3 or more nodes as translucent polygons, with
equal scale on the three axes. Lengths are metres; axes are labelled in metres.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib
import networkx as nx
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from prismgen.export import (
    body_node_positions,
    body_polygon,
    complete_nodes,
    stage_colour,
    wire_colour,
)
from prismgen.topology import Topology

WIRE_STYLES = {"active": "-", "passive": "--", "saddle": "-.", "top": "-", "vertical": ":"}
WIRE_WIDTHS = {"active": 2.0, "passive": 1.6, "saddle": 1.6}
TENSION_CMAP = "viridis"
BODY_FACE = (0.6, 0.6, 0.65, 0.35)


def _rgb(c: Sequence[int]) -> tuple[float, float, float]:
    return (c[0] / 255.0, c[1] / 255.0, c[2] / 255.0)


def tensions_of(result) -> dict[str, float]:
    """Cable tensions (N) of an EquilibriumResult, for colouring wires."""
    return {name: float(state.tension_n) for name, state in result.cables.items()}


def new_figure(size=(8.0, 8.0)) -> Figure:
    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def save(fig: Figure, path: str | Path, dpi: int = 110) -> Path:
    path = Path(path)
    fig.savefig(path, dpi=dpi)
    return path


def set_equal_3d(ax, points: np.ndarray, pad: float = 0.05) -> None:
    """Cube limits around `points` so that a metre is a metre on every axis."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if not len(pts):
        return
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = 0.5 * (lo + hi)
    half = 0.5 * max(float(np.max(hi - lo)), 1e-3) * (1.0 + pad)
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")


def draw_posture(
    ax,
    topology: Topology,
    nodes: Mapping[str, object],
    tensions: Mapping[str, float] | None = None,
    norm: Normalize | None = None,
    labels: bool = False,
    ghost: bool = False,
    bodies: bool = True,
) -> ScalarMappable | None:
    """Draw one posture into a 3-D axes. Returns the tension colour mapping, if any.

    `ghost` draws a faint grey version (for the background of paths and overlays).
    """
    pos = complete_nodes(topology, nodes)
    alpha = 0.25 if ghost else 1.0
    mappable = None
    if tensions and not ghost:
        vals = [float(tensions[c.name]) for c in topology.cables if c.name in tensions]
        if vals and norm is None:
            lo, hi = min(vals), max(vals)
            if hi - lo < 1e-9:
                lo, hi = lo - 1.0, hi + 1.0
            norm = Normalize(lo, hi)
        if vals:
            mappable = ScalarMappable(norm=norm, cmap=TENSION_CMAP)
    if bodies:
        for body in topology.bodies:
            poly = body_polygon(body, pos)
            if poly is None:
                continue
            verts = [[pos[n] for n in poly[0]]]
            face = (0.8, 0.8, 0.8, 0.15) if ghost else BODY_FACE
            ax.add_collection3d(
                Poly3DCollection(
                    verts, facecolors=[face], edgecolors=[(0.3, 0.3, 0.3, alpha)], linewidths=0.8
                )
            )
    # wires, one collection per kind
    kinds: dict[str, list] = {}
    for cable in topology.cables:
        kinds.setdefault(cable.kind, []).append(cable)
    for kind, cables in kinds.items():
        segs, values, colours = [], [], []
        for cable in cables:
            for a, b in cable.segments():
                segs.append([pos[a], pos[b]])
                if mappable is not None and cable.name in tensions:
                    values.append(float(tensions[cable.name]))
                    colours.append(mappable.to_rgba(float(tensions[cable.name])))
                else:
                    colours.append((*_rgb(wire_colour(kind)), 1.0))
        if ghost:
            colours = [(0.5, 0.5, 0.5, alpha)] * len(segs)
        ax.add_collection3d(
            Line3DCollection(
                segs,
                colors=colours,
                linestyles=WIRE_STYLES.get(kind, "-"),
                linewidths=WIRE_WIDTHS.get(kind, 1.2) * (0.7 if ghost else 1.0),
            )
        )
    # bars
    for bar in topology.bars:
        a, b = (pos[n] for n in bar.ends)
        colour = (0.45, 0.45, 0.45) if ghost else _rgb(stage_colour(bar.stage))
        ax.plot(
            *np.array([a, b]).T,
            color=colour,
            linewidth=4.5 if not ghost else 2.5,
            alpha=alpha,
            solid_capstyle="round",
        )
    names = topology.node_names()
    pts = np.array([pos[n] for n in names])
    ax.scatter(*pts.T, s=10 if ghost else 16, color="k", alpha=alpha, depthshade=False)
    if labels and not ghost:
        for n, p in zip(names, pts, strict=True):
            ax.text(p[0], p[1], p[2], f" {n}", fontsize=7, color="k")
    return mappable


def _legend(ax, topology: Topology, extra: Sequence = ()) -> None:
    handles = []
    for stage in sorted({b.stage for b in topology.bars}):
        handles.append(
            Line2D([], [], color=_rgb(stage_colour(stage)), lw=4, label=f"bars, stage {stage}")
        )
    for kind in dict.fromkeys(c.kind for c in topology.cables):
        handles.append(
            Line2D(
                [],
                [],
                color="k",
                lw=WIRE_WIDTHS.get(kind, 1.2),
                ls=WIRE_STYLES.get(kind, "-"),
                label=f"{kind} wires",
            )
        )
    handles.extend(extra)
    ax.legend(handles=handles, loc="upper left", fontsize=8, framealpha=0.8)


def _all_points(topology: Topology, *postures: Mapping[str, object]) -> np.ndarray:
    pts = []
    for nodes in postures:
        pts.extend(complete_nodes(topology, nodes).values())
    return np.array(pts)


def plot_posture(
    topology: Topology,
    nodes: Mapping[str, object],
    tensions: Mapping[str, float] | None = None,
    labels: bool = False,
    title: str | None = None,
    note: str | None = None,
    note_colour: str = "0.3",
) -> Figure:
    """A posture in 3-D; wires coloured by tension (with a colour bar) when given."""
    fig = new_figure()
    ax = fig.add_subplot(projection="3d")
    mappable = draw_posture(ax, topology, nodes, tensions=tensions, labels=labels)
    set_equal_3d(ax, _all_points(topology, nodes))
    _legend(ax, topology)
    if mappable is not None:
        fig.colorbar(mappable, ax=ax, shrink=0.6, pad=0.08, label="wire tension (N)")
    ax.set_title(title or topology.name)
    if note:
        fig.text(0.02, 0.02, note, color=note_colour, fontsize=9)
    return fig


def plot_overlay(
    topology: Topology,
    model: Mapping[str, object],
    measured: Mapping[str, object],
    tensions: Mapping[str, float] | None = None,
    labels: bool = False,
    title: str | None = None,
) -> Figure:
    """Model posture (full colour) with a measured one (black, dashed) and error vectors.

    `measured` may hold any subset of the nodes; bars are drawn where both ends are
    measured and the title gives the RMS and largest node error over common nodes.
    """
    fig = new_figure()
    ax = fig.add_subplot(projection="3d")
    mappable = draw_posture(ax, topology, model, tensions=tensions, labels=labels)
    pos = complete_nodes(topology, model)
    meas = {k: np.asarray(v, dtype=float).reshape(3) for k, v in measured.items() if k in pos}
    for bar in topology.bars:
        if all(n in meas for n in bar.ends):
            ax.plot(*np.array([meas[n] for n in bar.ends]).T, color="k", lw=1.5, ls="--")
    errors = []
    for n, m in meas.items():
        ax.plot(*np.array([pos[n], m]).T, color="crimson", lw=1.2)
        errors.append(float(np.linalg.norm(pos[n] - m)))
    if meas:
        ax.scatter(*np.array(list(meas.values())).T, s=30, marker="x", color="k", depthshade=False)
    set_equal_3d(ax, np.vstack([_all_points(topology, model), *(list(meas.values()) or [])]))
    extra = [
        Line2D([], [], color="k", ls="--", marker="x", label="measured"),
        Line2D([], [], color="crimson", label="model - measured"),
    ]
    _legend(ax, topology, extra)
    if mappable is not None:
        fig.colorbar(mappable, ax=ax, shrink=0.6, pad=0.08, label="wire tension (N)")
    stats = ""
    if errors:
        rms = math.sqrt(sum(e * e for e in errors) / len(errors))
        stats = (
            f": {len(errors)} nodes, RMS error {1000 * rms:.1f} mm, max {1000 * max(errors):.1f} mm"
        )
    ax.set_title((title or f"{topology.name}, model vs measured") + stats)
    return fig


def plot_paths(
    topology: Topology,
    frames: Sequence[Mapping[str, object]],
    nodes: Sequence[str] | None = None,
    labels: bool = True,
    title: str | None = None,
) -> Figure:
    """Paths of nodes over a motion, over faint first and last postures.

    `nodes` defaults to every node that moves (all but the fixed bodies' nodes).
    """
    if not frames:
        raise ValueError("plot_paths needs at least one frame")
    fixed = {n for b in topology.bodies if b.kind == "fixed" for n in b.nodes}
    names = list(nodes) if nodes else [n for n in topology.node_names() if n not in fixed]
    full = [complete_nodes(topology, f) for f in frames]
    fig = new_figure()
    ax = fig.add_subplot(projection="3d")
    draw_posture(ax, topology, full[0], ghost=True)
    if len(full) > 1:
        draw_posture(ax, topology, full[-1], ghost=True, bodies=False)
    colours = matplotlib.colormaps["tab20"]
    for k, n in enumerate(names):
        path = np.array([f[n] for f in full])
        c = colours(k % 20)
        ax.plot(*path.T, color=c, lw=1.8)
        ax.scatter(*path[0], color=c, marker="o", s=18, depthshade=False)
        ax.scatter(*path[-1], color=c, marker="^", s=24, depthshade=False)
        if labels:
            ax.text(*path[-1], f" {n}", fontsize=7, color=c)
    set_equal_3d(ax, np.vstack([np.array(list(f.values())) for f in full]))
    travel = (
        max(
            float(np.max(np.linalg.norm(np.array([f[n] for f in full]) - full[0][n], axis=1)))
            for n in names
        )
        if names
        else 0.0
    )
    ax.set_title(
        title
        or f"{topology.name}: node paths over {len(full)} frames "
        f"(o start, ^ end; largest excursion {1000 * travel:.1f} mm)"
    )
    return fig


def topology_graph(topology: Topology) -> nx.MultiGraph:
    """Nodes of the robot, with one edge per bar and per wire segment."""
    g = nx.MultiGraph(name=topology.name)
    owner = topology.body_of_node()
    for n in topology.node_names():
        g.add_node(
            n,
            body=owner.get(n),
            fixed=owner.get(n) is not None and topology.body(owner[n]).kind == "fixed",
        )
    for bar in topology.bars:
        g.add_edge(*bar.ends, key=bar.name, element="bar", stage=bar.stage)
    for cable in topology.cables:
        for i, (a, b) in enumerate(cable.segments()):
            g.add_edge(
                a, b, key=f"{cable.name}:{i}", element="wire", kind=cable.kind, cable=cable.name
            )
    return g


def design_nodes(topology: Topology) -> dict[str, np.ndarray] | None:
    """Node positions of the file's own geometry: bodies placed at their guessed pose
    (initial_guess coordinates), bar tips at initial_nodes; None if some node has none."""
    out: dict[str, np.ndarray] = {}
    guess = topology.initial_guess
    tips = [v for v in topology.initial_nodes.values()]
    top = max((float(v[2]) for v in tips), default=0.0)
    for body in topology.bodies:
        if body.kind == "free":
            pose = [
                guess.get(f"{body.name}.{c}", d)
                for c, d in zip(
                    ("x", "y", "z", "phi_x", "phi_y", "phi_z"),
                    (*body.position[:2], body.position[2] or 1.5 * top, *body.euler_xyz),
                    strict=True,
                )
            ]
            out.update(body_node_positions(body, pose[:3], pose[3:]))
        else:
            out.update(body_node_positions(body))
    for n, v in topology.initial_nodes.items():
        out.setdefault(n, np.asarray(v, dtype=float))
    if not all(n in out for n in topology.node_names()):
        return None
    return out


def _diagram_layout(topology: Topology, g: nx.MultiGraph, nodes) -> dict[str, np.ndarray]:
    """Rings: a node's azimuth about the robot's axis; the higher, the further out."""
    geometry = design_nodes(topology) if nodes is None else complete_nodes(topology, nodes)
    if geometry is None:
        return {k: np.asarray(v) for k, v in nx.kamada_kawai_layout(g).items()}
    pts = np.array([geometry[n] for n in g.nodes])
    centre = pts.mean(axis=0)
    zlo, zhi = float(pts[:, 2].min()), float(pts[:, 2].max())
    out = {}
    for n, p in zip(g.nodes, pts, strict=True):
        r = 0.45 + 0.55 * ((p[2] - zlo) / (zhi - zlo) if zhi > zlo else 0.5)
        a = math.atan2(p[1] - centre[1], p[0] - centre[0])
        out[n] = np.array([r * math.cos(a), r * math.sin(a)])
    return out


def plot_topology(
    topology: Topology, nodes: Mapping[str, object] | None = None, title: str | None = None
) -> Figure:
    """Which node each bar and wire touches (networkx).

    Nodes sit at their azimuth in the file's own geometry (or in `nodes`, a posture, when
    given), further out the higher they are: the base inside, the top plate outside.
    """
    g = topology_graph(topology)
    pos = _diagram_layout(topology, g, nodes)
    fig = new_figure((8.5, 8.0))
    ax = fig.add_subplot()
    ax.set_aspect("equal")
    ax.axis("off")
    owner = topology.body_of_node()
    kinds = {b.name: b.kind for b in topology.bodies}
    colour = [
        "0.35"
        if kinds.get(owner.get(n)) == "fixed"
        else "lightsteelblue"
        if n in owner
        else "white"
        for n in g.nodes
    ]
    nx.draw_networkx_nodes(g, pos, ax=ax, node_color=colour, edgecolors="k", node_size=520)
    nx.draw_networkx_labels(g, pos, ax=ax, font_size=8)
    seen: dict[frozenset, int] = {}
    for u, v, key, data in g.edges(keys=True, data=True):
        pair = frozenset((u, v))
        k = seen.get(pair, 0)
        seen[pair] = k + 1
        rad = 0.0 if k == 0 else 0.15 * ((k + 1) // 2) * (1 if k % 2 else -1)
        if data["element"] == "bar":
            style = {"edge_color": [_rgb(stage_colour(data["stage"]))], "width": 5.0}
        else:
            style = {
                "edge_color": [_rgb(wire_colour(data["kind"]))],
                "width": 1.5,
                "style": WIRE_STYLES.get(data["kind"], "-"),
            }
        nx.draw_networkx_edges(
            g,
            pos,
            edgelist=[(u, v)],
            ax=ax,
            arrows=True,
            arrowstyle="-",
            node_size=520,
            connectionstyle=f"arc3,rad={rad}",
            **style,
        )
        if data["element"] == "bar":
            mid = 0.3 * pos[u] + 0.7 * pos[v]
            ax.text(
                *mid,
                key,
                fontsize=8,
                ha="center",
                va="center",
                bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8},
            )
    handles = [
        Line2D([], [], color=_rgb(stage_colour(s)), lw=5, label=f"bar, stage {s}")
        for s in sorted({b.stage for b in topology.bars})
    ]
    for kind in dict.fromkeys(c.kind for c in topology.cables):
        names = [c.name for c in topology.cables if c.kind == kind]
        shown = ", ".join(names[:6]) + (" ..." if len(names) > 6 else "")
        handles.append(
            Line2D(
                [],
                [],
                color=_rgb(wire_colour(kind)),
                lw=1.5,
                ls=WIRE_STYLES.get(kind, "-"),
                label=f"{kind}: {shown}",
            )
        )
    handles += [
        Line2D([], [], marker="o", ls="", mfc="0.35", mec="k", ms=9, label="fixed body node"),
        Line2D([], [], marker="o", ls="", mfc="lightsteelblue", mec="k", ms=9, label="plate node"),
        Line2D([], [], marker="o", ls="", mfc="white", mec="k", ms=9, label="bar tip"),
    ]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    ax.set_title(
        title
        or f"{topology.name}: {len(topology.bars)} bars, {len(topology.cables)} wires "
        "(inner ring low, outer ring high)"
    )
    return fig
