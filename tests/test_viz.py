"""Plots: each produces a non-empty, non-blank image; the plot and export commands."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

from prismgen.io import plots as viz
from prismgen.io.export import body_node_positions, complete_nodes, load_parts
from prismgen.model.rotations import rot_z

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"

TIPS_MM = {
    "n11": (144, 50, 920),
    "n12": (-50, -150, 920),
    "n13": (-130, 110, 910),
    "n1a": (125, -70, 673),
    "n1b": (-135, -70, 662),
    "n1c": (-14, 150, 671),
}


@pytest.fixture(scope="module")
def paper():
    from prismgen.model.loader import load_topology

    return load_topology(str(PAPER))


def posture(topology, dz=0.0, dx=0.0):
    nodes = {k: np.array(v, dtype=float) / 1000 + (dx, 0, dz) for k, v in TIPS_MM.items()}
    nodes.update(body_node_positions(topology.body("plate"), (dx, 0.0, 1.6 + dz), (0, 0, 0.45)))
    return complete_nodes(topology, nodes)


def assert_real_image(path: Path, min_bytes: int = 20_000) -> np.ndarray:
    """A PNG of some size that is not one flat colour: enough drawn, varied pixels."""
    path = Path(path)
    assert path.exists() and path.stat().st_size > min_bytes, path
    img = imread(path)[..., :3]
    assert img.shape[0] > 300 and img.shape[1] > 300
    background = np.median(img.reshape(-1, 3), axis=0)
    drawn = np.any(np.abs(img - background) > 0.1, axis=2)
    assert drawn.mean() > 0.02, f"{path}: only {100 * drawn.mean():.2f}% of pixels drawn"
    rgb = (img.reshape(-1, 3) * 255).astype(np.uint32)
    assert len(np.unique(rgb[:, 0] << 16 | rgb[:, 1] << 8 | rgb[:, 2])) > 20
    return img


def test_blank_image_is_rejected(tmp_path):
    fig = viz.new_figure((5, 5))
    fig.savefig(tmp_path / "blank.png")
    with pytest.raises(AssertionError):
        assert_real_image(tmp_path / "blank.png", min_bytes=0)


def test_posture_with_tensions_labels_and_colour_bar(paper, tmp_path):
    tensions = {c.name: 60.0 + 5 * i for i, c in enumerate(paper.cables)}
    fig = viz.plot_posture(paper, posture(paper), tensions=tensions, labels=True, note="a note")
    assert len(fig.axes) == 2  # the 3-D axes and the colour bar
    ax = fig.axes[0]
    # equal scale: the three axis ranges are the same
    spans = [np.ptp(lim) for lim in (ax.get_xlim(), ax.get_ylim(), ax.get_zlim())]
    assert spans == pytest.approx([spans[0]] * 3)
    assert any(t.get_text().strip() == "n1a" for t in ax.texts)
    img = assert_real_image(viz.save(fig, tmp_path / "posture.png"))
    # the colour bar is drawn in viridis: some pixels are near its yellow end
    assert np.any(np.all(np.abs(img - (0.99, 0.91, 0.14)) < 0.08, axis=2))


def test_posture_without_tensions_has_no_colour_bar(paper, tmp_path):
    fig = viz.plot_posture(paper, posture(paper))
    assert len(fig.axes) == 1
    assert_real_image(viz.save(fig, tmp_path / "p.png"))


def test_overlay(paper, tmp_path):
    model = posture(paper)
    measured = {n: v + 0.005 for n, v in model.items() if n.startswith("n1")}
    measured["n01"] = model["n01"] + 0.1  # a fixed node: drawn, but not in the statistic
    fig = viz.plot_overlay(paper, model, measured, actuation="active: tension 65 N")
    title = fig._suptitle.get_text().replace("\n", " ")
    assert "6 moving nodes" in title and "mean 8.7 mm, max 8.7 mm" in title  # 5 mm per axis
    assert "active: tension 65 N" in title
    assert_real_image(viz.save(fig, tmp_path / "overlay.png"))


def test_long_titles_and_footers_stay_inside_the_figure(paper, tmp_path):
    long = "a long title about the posture, its inputs and the table column it shows " * 3
    fig = viz.plot_overlay(paper, posture(paper), {"n11": [0.1, 0.0, 0.9]}, title=long)
    fig.text(0.02, 0.02, "clearance: COLLISIONS: " + "b11/b22, " * 30)  # as `plot` adds it
    viz.save(fig, tmp_path / "long.png")
    renderer = fig.canvas.get_renderer()
    width, height = fig.bbox.width, fig.bbox.height
    for text in [fig._suptitle, *fig.texts]:
        box = text.get_window_extent(renderer)
        assert box.x0 >= -1 and box.x1 <= width + 1 and box.y0 >= -1 and box.y1 <= height + 1


def test_wire_legend_swatches_carry_the_tension_colours(paper):
    tensions = {c.name: (65.0 if c.kind == "active" else 90.0) for c in paper.cables}
    fig = viz.plot_posture(paper, posture(paper), tensions=tensions)
    ax = fig.axes[0]
    handles = {h.get_label(): h for h in ax.get_legend().legend_handles}
    active = next(h for k, h in handles.items() if k.startswith("active wires"))
    passive = next(h for k, h in handles.items() if k.startswith("passive wires"))
    assert active.get_color() != passive.get_color()
    assert np.sum(active.get_color()[:3]) > 0  # not black
    assert "65 N" in active.get_label()


def test_describe_actuation(paper):
    from prismgen.statics.solver import CableState

    class R:
        cables = {
            c.name: CableState(
                "length" if c.kind == "saddle" else "tension",
                1.758,
                65.0 if c.kind == "active" else 90.0,
            )
            for c in paper.cables
        }

    text = viz.describe_actuation(paper, R())
    assert "active: tension 65 N" in text and "saddle: length held at 1.758 m" in text


def test_paths(paper, tmp_path):
    frames = [posture(paper, dz=0.02 * np.sin(k / 3), dx=0.01 * k) for k in range(8)]
    fig = viz.plot_paths(paper, frames, actuation="servo-driven")
    assert "8 frames" in fig._suptitle.get_text() and "servo-driven" in fig._suptitle.get_text()
    legend = fig.axes[0].get_legend()
    assert {t.get_text() for t in legend.get_texts()} == set(viz.moving_nodes(paper))
    assert len(fig.axes) == 2  # the 3-D view and the magnified x-y panel
    assert_real_image(viz.save(fig, tmp_path / "paths.png"))
    fig = viz.plot_paths(paper, frames, nodes=["n21"], labels=False)
    assert_real_image(viz.save(fig, tmp_path / "paths1.png"))
    with pytest.raises(ValueError):
        viz.plot_paths(paper, [])


def test_paths_seen_from_above(paper, tmp_path):
    """Without the 3-D view: one x-y panel, each path with its start (o) and end (^)."""
    frames = [posture(paper, dz=0.02 * np.sin(k / 3), dx=0.01 * k) for k in range(8)]
    fig = viz.plot_paths(paper, frames, three_d=False, title="paths")
    (ax,) = fig.axes
    assert ax.name != "3d" and "o start, ^ end" in fig._suptitle.get_text()
    markers = [line.get_marker() for line in ax.get_lines()]
    n = len(viz.moving_nodes(paper))
    assert markers.count("o") == n and markers.count("^") == n
    ends = [line for line in ax.get_lines() if line.get_marker() == "^"]
    plate = np.array([f["n21"][:2] for f in frames])
    end = 1000 * (plate[-1] - plate.mean(axis=0))
    assert any(np.allclose(line.get_xydata()[0], end) for line in ends)
    assert {t.get_text().split()[0] for t in ax.get_legend().get_texts()} == set(
        viz.moving_nodes(paper)
    )
    assert_real_image(viz.save(fig, tmp_path / "paths_xy.png"))


def test_top_view(paper, tmp_path):
    """Model and two measured postures from above, with their twists in the legend."""
    model = posture(paper)
    turned = complete_nodes(paper, {n: p @ rot_z(0.6).T for n, p in model.items()})
    columns = {"column A": turned, "column B": posture(paper, dx=0.02)}
    fig = viz.plot_top_view(
        paper, model, columns, twists={"model": 0.45, "column A": 1.05}, three_d="column A"
    )
    top, three = fig.axes[:2]
    assert top.name != "3d" and three.name == "3d"
    labels = [t.get_text() for t in top.get_legend().get_texts()]
    assert any(t.startswith("model: plate turned 25.8 deg anticlockwise") for t in labels)
    assert any(t.startswith("column A: plate turned 60.2 deg anticlockwise") for t in labels)
    assert "column B" in labels and "model -> column A, per node" in labels
    text = fig._suptitle.get_text().replace("\n", " ")
    assert "column A: mean" in text and "column B: mean" in text
    # the plate's node names are written where the nodes are, in mm (the model's in bold)
    names = [(t.get_text(), t.get_fontweight(), t.xy) for t in top.texts if t.get_text()]
    assert {n for n, _, _ in names} == set(paper.body("plate").nodes)
    for n, weight, xy in names:
        posture_ = model if weight == "bold" else turned
        assert np.allclose(xy, 1000 * posture_[n][:2])
    assert_real_image(viz.save(fig, tmp_path / "top.png"))
    fig = viz.plot_top_view(paper, model, {"column A": turned})
    assert len(fig.axes) == 1
    with pytest.raises(ValueError):
        viz.plot_top_view(paper, model, {str(k): turned for k in range(4)})


def test_topology_graph_and_diagram(paper, tmp_path):
    g = viz.topology_graph(paper)
    assert set(g.nodes) == set(paper.node_names())
    bars = [k for _, _, k, d in g.edges(keys=True, data=True) if d["element"] == "bar"]
    assert sorted(bars) == sorted(b.name for b in paper.bars)
    n_segments = sum(len(c.segments()) for c in paper.cables)
    assert g.number_of_edges() == len(paper.bars) + n_segments
    assert g.has_edge("n02", "n11")  # b11
    fig = viz.plot_topology(paper)
    assert_real_image(viz.save(fig, tmp_path / "topology.png"))
    # no bar label sits on a node: each label is farther from every node than a node's radius
    ax = fig.axes[0]
    pos = viz._diagram_layout(paper, g, None)
    centres = np.array(list(pos.values()))
    bar_names = {b.name for b in paper.bars}
    labels = [t for t in ax.texts if t.get_text() in bar_names]
    assert len(labels) == len(paper.bars)
    for t in labels:
        gap = np.min(np.linalg.norm(centres - np.array(t.get_position()), axis=1))
        assert gap > 0.06, (t.get_text(), gap)


# ---------------------------------------------------------------- the commands


def write_motion_csv(path: Path, topology, frames, converged) -> None:
    """`prismgen motion`'s layout: time, inputs, plate pose, node columns, converged."""
    nodes = topology.node_names()
    header = ["time", "a1.tension"] + [f"{n}.{c}" for n in nodes for c in "xyz"]
    lines = [",".join(header + ["converged", "residual_norm"])]
    for k, (frame, ok) in enumerate(zip(frames, converged, strict=True)):
        row = [0.5 * k, 65 + k] + [float(v) for n in nodes for v in frame[n]] + [int(ok), 1e-10]
        lines.append(",".join(map(str, row)))
    path.write_text("\n".join(lines) + "\n")


def cli(*argv) -> int:
    from prismgen.cli.app import main

    return main([str(a) for a in argv])


def test_plot_command_posture_and_topology(tmp_path, capsys):
    out = tmp_path / "robot.png"
    assert cli("plot", PAPER, "--labels", "-o", out) == 0
    assert_real_image(out)
    assert str(out) in capsys.readouterr().out
    # with an override: the picture is written whether or not the solve converges (exit 1
    # and a warning when it does not: the picture is then not an equilibrium)
    out = tmp_path / "pulled.png"
    status = cli("plot", PAPER, "--set", "a1.length=1.674", "-o", out)  # a servo 1.3 mm out
    assert status in (0, 1)
    assert_real_image(out)
    assert ("not converge" in capsys.readouterr().err) == (status == 1)
    assert cli("plot", PAPER, "--set", "a1.length=lots", "-o", out) == 2
    out = tmp_path / "topo.png"
    assert cli("plot", PAPER, "--view", "topology", "-o", out) == 0
    assert_real_image(out)


def test_plot_command_overlay_and_paths(paper, tmp_path):
    measured = {n: [float(x) + 0.01 for x in v] for n, v in posture(paper).items()}
    meas = tmp_path / "measured.json"
    meas.write_text(json.dumps({"nodes": measured}))
    out = tmp_path / "overlay.png"
    assert cli("plot", PAPER, "--measured", meas, "-o", out) == 0
    assert_real_image(out)

    frames = [posture(paper, dz=0.01 * k) for k in range(5)]
    motion = tmp_path / "motion.csv"
    write_motion_csv(motion, paper, frames, [True] * 5)
    out = tmp_path / "paths.png"
    assert cli("plot", PAPER, "--motion", motion, "--nodes", "n21,n1a", "-o", out) == 0
    assert_real_image(out)
    # frames that did not converge are left out, and the exit status says so
    write_motion_csv(motion, paper, frames, [True, False, True, True, True])
    assert cli("plot", PAPER, "--motion", motion, "-o", out) == 1
    assert_real_image(out)
    # export of the same motion: one file per converged frame
    assert cli("export", PAPER, "--motion", motion, "--format", "obj", "-o", tmp_path / "m") == 1
    written = sorted(p.name for p in tmp_path.glob("m_*.obj"))
    assert written == ["m_0000.obj", "m_0002.obj", "m_0003.obj", "m_0004.obj"]


def test_export_command(paper, tmp_path):
    out = tmp_path / "robot.glb"
    assert cli("export", PAPER, "--bar-radius", "0.015", "-o", out) == 0
    parts = load_parts(out)
    assert len([p for p in parts if p.startswith("bar.")]) == len(paper.bars)
    assert len(parts) == len(paper.bars) + len(paper.cables) + len(paper.bodies)
    out = tmp_path / "robot.data"
    assert cli("export", PAPER, "--format", "ply", "--no-wires", "-o", out) == 0
    assert len(load_parts_as(out, "ply")) == len(paper.bars) + len(paper.bodies)


def load_parts_as(path: Path, fmt: str):
    target = path.with_suffix(f".{fmt}")
    target.write_bytes(path.read_bytes())
    return load_parts(target)


def test_command_errors_exit_2(tmp_path, capsys):
    assert cli("plot", PAPER, "--view", "paths", "-o", tmp_path / "x.png") == 2
    assert "needs --motion" in capsys.readouterr().err
    assert cli("export", PAPER, "-o", tmp_path / "x.step") == 2
    assert "format" in capsys.readouterr().err
    bad = tmp_path / "measured.json"
    bad.write_text("[1, 2")
    assert cli("plot", PAPER, "--measured", bad, "-o", tmp_path / "x.png") == 2
    assert "measured file" in capsys.readouterr().err
    assert cli("plot", PAPER, "--motion", tmp_path / "none.csv", "-o", tmp_path / "x.png") == 2
