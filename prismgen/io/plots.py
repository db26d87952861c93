"""Pictures of a robot with matplotlib (Agg, no pyplot state): postures, overlays,
node paths over a motion and a topology diagram (networkx).

    fig = plot_posture(robot.topology, result.nodes, tensions=tensions_of(result))
    save(fig, "posture.png")

Postures draw bars coloured by stage, wires styled by kind (Cable.kind) and coloured by
tension with a colour bar, bodies with 3 or more nodes as translucent polygons, with
equal scale on the three axes. Lengths are metres; axes are labelled in metres.

Titles are figure titles wrapped to the figure's width (a 3-D axes title is not made room
for by the layout), and every figure text is wrapped when saved, so nothing is cut off.
Node errors are distances, summarised as mean and max over the nodes that move (nodes of
fixed bodies are left out): the same statistic as the reference report.
"""

from __future__ import annotations

import math
import textwrap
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

from prismgen.io.export import (
    body_node_positions,
    body_polygon,
    complete_nodes,
    stage_colour,
    wire_colour,
)
from prismgen.model.topology import Topology

WIRE_STYLES = {"active": "-", "passive": "--", "saddle": "-.", "top": "-", "vertical": ":"}
WIRE_WIDTHS = {"active": 2.0, "passive": 1.6, "saddle": 1.6}
TENSION_CMAP = "viridis"
BODY_FACE = (0.6, 0.6, 0.65, 0.35)
MEASURED_STYLE = {"color": (0.25, 0.25, 0.25, 0.55), "lw": 3.0, "ls": "-"}
ERROR_COLOUR = "crimson"
PATH_COLOURS = "tab10"
PATH_DASHES = ("-", (0, (6, 4)), (0, (1.5, 3)))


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
    """Write the figure; every figure text is wrapped to the figure's width first."""
    path = Path(path)
    for text in fig.texts:
        text.set_wrap(True)
    fig.savefig(path, dpi=dpi)
    return path


def _wrap(text: str, fig: Figure, fontsize: float) -> str:
    """Wrap at the figure's width (about 0.55 em per character)."""
    width = max(int(fig.get_figwidth() * 72 / (0.55 * fontsize)) - 4, 20)
    return "\n".join(textwrap.fill(line, width) for line in text.split("\n"))


def set_title(fig: Figure, text: str, fontsize: float = 11.0) -> None:
    """A figure title, wrapped so that it fits the figure (the layout makes room for it)."""
    fig.suptitle(_wrap(text, fig, fontsize), fontsize=fontsize)


def footer(fig: Figure, text: str, colour: str = "0.3", fontsize: float = 9.0) -> None:
    """A note along the bottom edge, wrapped to the figure's width."""
    fig.text(0.02, 0.01, _wrap(text, fig, fontsize), color=colour, fontsize=fontsize, va="bottom")


def describe_actuation(topology: Topology, result) -> str:
    """Which law holds each wire group, with its value: 'active: tension 65 N; ...'."""
    groups: dict[str, list[str]] = {}
    for cable in topology.cables:
        state = result.cables.get(cable.name) if hasattr(result, "cables") else None
        if state is None:
            continue
        if state.law == "tension":
            text = f"tension {state.tension_n:.4g} N"
        elif state.law == "length":
            text = f"length held at {state.length_m:.4g} m"
        else:
            text = f"spring ({state.tension_n:.4g} N here)"
        groups.setdefault(cable.kind, []).append(text)
    parts = []
    for kind, texts in groups.items():
        same = len(set(texts)) == 1
        parts.append(f"{kind}: " + (texts[0] if same else ", ".join(texts)))
    return "; ".join(parts)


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


def _legend(
    ax,
    topology: Topology,
    extra: Sequence = (),
    tensions: Mapping[str, float] | None = None,
    mappable: ScalarMappable | None = None,
) -> None:
    """Bars by stage, wires by kind; with tension colouring, each wire swatch has the
    colour of its kind's mean tension (the colour bar gives the scale)."""
    handles = []
    for stage in sorted({b.stage for b in topology.bars}):
        handles.append(
            Line2D([], [], color=_rgb(stage_colour(stage)), lw=4, label=f"bars, stage {stage}")
        )
    for kind in dict.fromkeys(c.kind for c in topology.cables):
        vals = [
            float(tensions[c.name])
            for c in topology.cables
            if c.kind == kind and tensions and c.name in tensions
        ]
        if mappable is not None and vals:
            colour = mappable.to_rgba(float(np.mean(vals)))
            label = f"{kind} wires ({np.mean(vals):.0f} N)"
        else:
            colour, label = _rgb(wire_colour(kind)), f"{kind} wires"
        handles.append(
            Line2D(
                [],
                [],
                color=colour,
                lw=WIRE_WIDTHS.get(kind, 1.2) + 0.6,
                ls=WIRE_STYLES.get(kind, "-"),
                label=label,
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
    actuation: str | None = None,
) -> Figure:
    """A posture in 3-D; wires coloured by tension (with a colour bar) when given.

    `actuation` (describe_actuation) is printed under the title; `note` along the bottom.
    """
    fig = new_figure()
    ax = fig.add_subplot(projection="3d")
    mappable = draw_posture(ax, topology, nodes, tensions=tensions, labels=labels)
    set_equal_3d(ax, _all_points(topology, nodes))
    _legend(ax, topology, tensions=tensions, mappable=mappable)
    if mappable is not None:
        fig.colorbar(mappable, ax=ax, shrink=0.6, pad=0.08, label="wire tension (N)")
    head = title or topology.name
    set_title(fig, head + (f"\n{actuation}" if actuation else ""))
    if note:
        footer(fig, note, note_colour)
    return fig


def moving_nodes(topology: Topology) -> list[str]:
    """Every node that is not on a fixed body."""
    fixed = {n for b in topology.bodies if b.kind == "fixed" for n in b.nodes}
    return [n for n in topology.node_names() if n not in fixed]


def _overlay_3d(
    fig: Figure,
    ax,
    topology: Topology,
    model: Mapping[str, object],
    measured: Mapping[str, object],
    tensions: Mapping[str, float] | None,
    labels: bool,
) -> tuple[ScalarMappable | None, list[float]]:
    """The 3-D panel of an overlay; returns the tension colours and the moving nodes' errors."""
    mappable = draw_posture(ax, topology, model, tensions=tensions, labels=labels)
    pos = complete_nodes(topology, model)
    meas = {k: np.asarray(v, dtype=float).reshape(3) for k, v in measured.items() if k in pos}
    for bar in topology.bars:
        if all(n in meas for n in bar.ends):
            ax.plot(*np.array([meas[n] for n in bar.ends]).T, **MEASURED_STYLE)
    moving = set(moving_nodes(topology))
    errors = []
    for n, m in meas.items():
        ax.plot(*np.array([pos[n], m]).T, color=ERROR_COLOUR, lw=1.2)
        if n in moving:
            errors.append(float(np.linalg.norm(pos[n] - m)))
    if meas:
        ax.scatter(
            *np.array(list(meas.values())).T, s=34, marker="X", color="0.15", depthshade=False
        )
    set_equal_3d(ax, np.vstack([_all_points(topology, model), *(list(meas.values()) or [])]))
    extra = [
        Line2D(
            [], [], marker="X", ms=7, mfc="0.15", mec="0.15", label="measured", **MEASURED_STYLE
        ),
        Line2D([], [], color=ERROR_COLOUR, label="model - measured"),
    ]
    _legend(ax, topology, extra, tensions=tensions, mappable=mappable)
    if mappable is not None:
        fig.colorbar(mappable, ax=ax, shrink=0.6, pad=0.08, label="wire tension (N)")
    return mappable, errors


def plot_overlay(
    topology: Topology,
    model: Mapping[str, object],
    measured: Mapping[str, object],
    tensions: Mapping[str, float] | None = None,
    labels: bool = False,
    title: str | None = None,
    actuation: str | None = None,
    note: str | None = None,
    note_colour: str = "0.3",
) -> Figure:
    """Model posture (full colour) with a measured one (thick grey) and error vectors.

    `measured` may hold any subset of the nodes; bars are drawn where both ends are
    measured, and the title gives the mean and max node distance over the measured nodes
    that move (nodes of fixed bodies do not count).
    """
    fig = new_figure()
    ax = fig.add_subplot(projection="3d")
    _, errors = _overlay_3d(fig, ax, topology, model, measured, tensions, labels)
    stats = ""
    if errors:
        stats = (
            f"\nnode distance over {len(errors)} moving nodes: mean "
            f"{1000 * float(np.mean(errors)):.1f} mm, max {1000 * max(errors):.1f} mm"
        )
    head = title or f"{topology.name}, model vs measured"
    set_title(fig, head + (f"\n{actuation}" if actuation else "") + stats)
    if note:
        footer(fig, note, note_colour)
    return fig


# the postures of a top view after the model's: (colour, line style, line width, marker)
TOP_VIEW_STYLES = (
    ((0.3, 0.3, 0.3, 0.6), "-", 2.4, "X"),
    ((0.05, 0.05, 0.05, 0.9), (0, (4, 2.5)), 1.3, "P"),
    ((0.55, 0.2, 0.6, 0.8), (0, (1, 2)), 1.5, "D"),
)
TOP_VIEW_MODEL_EDGE = (0.1, 0.1, 0.1)


def draw_top_view(
    ax,
    topology: Topology,
    nodes: Mapping[str, object],
    colour: object | None = None,
    ls: object = "-",
    lw: float = 3.0,
    marker: str = "o",
    label_bodies: bool = True,
) -> None:
    """One posture seen from above (x-y in mm): bars (stage colours unless `colour` is
    given), each moving body with 3 or more nodes as a tinted polygon with a heavy outline
    and its node names (with `label_bodies`), so that a rotation about z reads off the
    picture; fixed bodies as a faint dotted outline; the moving nodes as markers."""
    pos = complete_nodes(topology, nodes)
    xy = {n: 1000 * np.asarray(p, dtype=float)[:2] for n, p in pos.items()}
    edge = colour if colour is not None else TOP_VIEW_MODEL_EDGE
    for bar in topology.bars:
        seg = np.array([xy[n] for n in bar.ends])
        c = colour if colour is not None else _rgb(stage_colour(bar.stage))
        ax.plot(*seg.T, color=c, ls=ls, lw=lw, solid_capstyle="round", alpha=0.9)
    for body in topology.bodies:
        poly = body_polygon(body, pos)
        if poly is None:
            continue
        ring = np.array([xy[n] for n in [*poly[0], poly[0][0]]])
        if body.kind == "fixed":
            if colour is None:
                ax.plot(*ring.T, color="0.6", ls=":", lw=1.0)
            continue
        tint = (*_rgb(stage_colour(max(b.stage for b in topology.bars))), 0.22)
        if colour is not None:
            tint = (*matplotlib.colors.to_rgb(colour), 0.10)
        ax.fill(*ring.T, color=tint, lw=0)
        ax.plot(*ring.T, color=edge, ls=ls, lw=lw + 0.8)
        if label_bodies:
            centre = ring[:-1].mean(axis=0)
            for n in poly[0]:
                away = xy[n] - centre
                away = away / max(float(np.linalg.norm(away)), 1e-9)
                ax.annotate(
                    n,
                    xy[n],
                    xytext=tuple(12 * away),
                    textcoords="offset points",
                    ha="center",
                    va="center",
                    fontsize=8.5,
                    color=edge,
                    fontweight="bold" if colour is None else "normal",
                )
    pts = np.array([xy[n] for n in moving_nodes(topology)])
    ax.plot(*pts.T, ls="none", marker=marker, ms=6 if colour is not None else 4, color=edge)


def plot_top_view(
    topology: Topology,
    model: Mapping[str, object],
    columns: Mapping[str, Mapping[str, object]],
    tensions: Mapping[str, float] | None = None,
    twists: Mapping[str, float] | None = None,
    three_d: str | None = None,
    title: str | None = None,
    actuation: str | None = None,
) -> Figure:
    """The model and up to three measured postures (`columns`, by name) seen from above,
    with the model-to-first-column error vectors; `twists` (rad about +z, keyed by
    "model" and the column names) go into the legend. With `three_d` (a column name) a
    3-D overlay of the model on that column stands beside the top view.

    Every posture must give every moving node. The title gives the mean and max node
    distance of the moving nodes to each column."""
    if len(columns) > len(TOP_VIEW_STYLES):
        raise ValueError(f"plot_top_view draws at most {len(TOP_VIEW_STYLES)} columns")
    twists = twists or {}
    fig = new_figure((15.5, 8.0) if three_d else (8.5, 8.0))
    ax = fig.add_subplot(1, 2, 1) if three_d else fig.add_subplot()

    def angle(key: str) -> str:
        if key not in twists:
            return ""
        t = float(twists[key])
        turn = "anticlockwise" if t > 0 else "clockwise"
        return f": plate turned {abs(math.degrees(t)):.1f} deg {turn} ({t:+.3f} rad)"

    handles = [
        Line2D(
            [],
            [],
            color=TOP_VIEW_MODEL_EDGE,
            lw=3.8,
            marker="o",
            ms=4,
            label="model" + angle("model"),
        )
    ]
    handles += [
        Line2D([], [], color=_rgb(stage_colour(s)), lw=3, label=f"model, bars of stage {s}")
        for s in sorted({b.stage for b in topology.bars})
    ]
    draw_top_view(ax, topology, model)
    pos = complete_nodes(topology, model)
    moving = moving_nodes(topology)
    stats = []
    for k, (name, nodes) in enumerate(columns.items()):
        colour, ls, lw, marker = TOP_VIEW_STYLES[k]
        # node names on the model and the first column only: more would overlap
        draw_top_view(
            ax, topology, nodes, colour=colour, ls=ls, lw=lw, marker=marker, label_bodies=k == 0
        )
        meas = complete_nodes(topology, nodes)
        d = [float(np.linalg.norm(pos[n] - meas[n])) for n in moving]
        stats.append(f"{name}: mean {1000 * np.mean(d):.1f} mm, max {1000 * max(d):.1f} mm")
        handles.append(
            Line2D([], [], color=colour, ls=ls, lw=lw, marker=marker, label=name + angle(name))
        )
        if k == 0:
            for n in moving:
                seg = 1000 * np.array([pos[n][:2], meas[n][:2]])
                ax.annotate(
                    "",
                    seg[1],
                    seg[0],
                    arrowprops={"arrowstyle": "->", "color": ERROR_COLOUR, "lw": 1.1},
                )
            handles.append(
                Line2D([], [], color=ERROR_COLOUR, lw=1.1, label=f"model -> {name}, per node")
            )
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.grid(alpha=0.3)
    ax.set_title("top view, looking down z (anticlockwise = positive twist)", fontsize=10)
    ax.legend(handles=handles, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.08))
    if three_d:
        ax3 = fig.add_subplot(1, 2, 2, projection="3d")
        _overlay_3d(fig, ax3, topology, model, columns[three_d], tensions, False)
        ax3.set_title(f"3-D view; measured (grey): {three_d}", fontsize=10)
    head = title or f"{topology.name}, model vs measured, seen from above"
    stats_text = "node distance over the moving nodes: " + "; ".join(stats)
    set_title(fig, head + (f"\n{actuation}" if actuation else "") + "\n" + stats_text)
    return fig


def plot_paths(
    topology: Topology,
    frames: Sequence[Mapping[str, object]],
    nodes: Sequence[str] | None = None,
    labels: bool = False,
    title: str | None = None,
    actuation: str | None = None,
    detail: bool = True,
    three_d: bool = True,
) -> Figure:
    """Paths of nodes over a motion, with a legend; o marks each path's start, ^ its end.

    `nodes` defaults to every node that moves (all but the fixed bodies' nodes). The 3-D
    view draws the paths over faint first and last postures. With `detail` a panel draws
    each path's x-y excursion about its mean in mm, where millimetre paths are visible (in
    the 3-D view they are dots), with an arrow in the direction of travel. `three_d=False`
    leaves the 3-D view out (then the x-y panel is drawn whatever `detail` says). `labels`
    also writes the node names at the path ends.
    """
    if not frames:
        raise ValueError("plot_paths needs at least one frame")
    names = list(nodes) if nodes else moving_nodes(topology)
    full = [complete_nodes(topology, f) for f in frames]
    paths = {n: np.array([f[n] for f in full]) for n in names}
    cmap = matplotlib.colormaps[PATH_COLOURS]
    detail = detail or not three_d
    if three_d:
        fig = new_figure((13.0, 7.0) if detail else (8.0, 8.0))
        ax = (
            fig.add_subplot(1, 2, 1, projection="3d")
            if detail
            else fig.add_subplot(projection="3d")
        )
        draw_posture(ax, topology, full[0], ghost=True)
        if len(full) > 1:
            draw_posture(ax, topology, full[-1], ghost=True, bodies=False)
        handles = []
        for k, n in enumerate(names):
            path = paths[n]
            c = cmap(k % cmap.N)
            ax.plot(*path.T, color=c, lw=2.0)
            ax.scatter(*path[0], color=c, marker="o", s=18, depthshade=False)
            ax.scatter(*path[-1], color=c, marker="^", s=24, depthshade=False)
            if labels:
                ax.text(*path[-1], f"  {n}", fontsize=8, color="k")
            handles.append(Line2D([], [], color=c, lw=2.0, label=n))
        set_equal_3d(ax, np.vstack([np.array(list(f.values())) for f in full]))
        ax.legend(handles=handles, loc="upper left", fontsize=8, ncols=2, title="node")
    else:
        fig = new_figure((10.0, 7.6))
    travel = max(
        (float(np.max(np.linalg.norm(p - p[0], axis=1))) for p in paths.values()), default=0.0
    )
    if detail:
        ax2 = fig.add_subplot(1, 2, 2) if three_d else fig.add_subplot()
        for k, n in enumerate(names):
            d = 1000 * (paths[n][:, :2] - paths[n][:, :2].mean(axis=0))
            c = cmap(k % cmap.N)
            # dashes differ from node to node, so paths that coincide (a plate's nodes when
            # the plate translates) stay visible
            ax2.plot(
                d[:, 0],
                d[:, 1],
                color=c,
                lw=1.8,
                ls=PATH_DASHES[k % len(PATH_DASHES)],
                label=f"{n} (z {paths[n][0, 2]:.2f} m)",
            )
            ax2.plot(*d[0], "o", color=c, ms=5)
            # the end hollow and larger, so that it shows on a closed path's start
            ax2.plot(*d[-1], "^", mec=c, mfc="none", mew=1.5, ms=10)
            if len(d) > 2:
                k0 = len(d) // 8
                k1 = min(k0 + 1, len(d) - 1)
                ax2.annotate(
                    "",
                    d[k1],
                    d[k0],
                    arrowprops={"arrowstyle": "-|>", "color": c, "lw": 1.2, "mutation_scale": 14},
                )
            if labels:
                ax2.annotate(
                    n, d[-1], xytext=(6, 6), textcoords="offset points", fontsize=8, color=c
                )
        ax2.set_aspect("equal", adjustable="datalim")
        ax2.set_xlabel("x about the path's mean (mm)")
        ax2.set_ylabel("y about the path's mean (mm)")
        ax2.set_title(
            "x-y paths" + (", magnified" if three_d else "") + " (o start, ^ end, arrow: travel)",
            fontsize=10,
        )
        ax2.grid(alpha=0.3)
        ax2.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.02, 0.5), title="node")
    head = title or f"{topology.name}: node paths over {len(full)} frames"
    head += f" (o start, ^ end; largest excursion {1000 * travel:.1f} mm)"
    set_title(fig, head + (f"\n{actuation}" if actuation else ""))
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
    seen: dict[frozenset, int] = {}
    centres = np.array([pos[n] for n in g.nodes])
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
            mid = _label_spot(pos[u], pos[v], centres)
            ax.text(
                *mid,
                key,
                fontsize=8,
                ha="center",
                va="center",
                bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8},
            )
    # nodes and their names on top of the edges
    nodes_drawn = nx.draw_networkx_nodes(
        g, pos, ax=ax, node_color=colour, edgecolors="k", node_size=520
    )
    nodes_drawn.set_zorder(3)
    for text in nx.draw_networkx_labels(g, pos, ax=ax, font_size=8).values():
        text.set_zorder(4)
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
    set_title(
        fig,
        title
        or f"{topology.name}: {len(topology.bars)} bars, {len(topology.cables)} wires "
        "(inner ring low, outer ring high)",
    )
    return fig


def _label_spot(a: np.ndarray, b: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """The point between 20% and 80% along a-b farthest from every node centre."""
    ts = np.linspace(0.2, 0.8, 25)
    pts = a[None, :] * (1 - ts[:, None]) + b[None, :] * ts[:, None]
    clear = np.min(np.linalg.norm(pts[:, None, :] - centres[None, :, :], axis=2), axis=1)
    return pts[int(np.argmax(clear))]
