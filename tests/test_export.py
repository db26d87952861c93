"""3-D export: files load back with trimesh, one named part per element, right bounds."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import trimesh

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.io import export as X

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"

TIPS_MM = {  # Table 2's bar tips (n1b with the symmetric reading, as in the topology file)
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


def posture(topology, dz: float = 0.0):
    nodes = {k: np.array(v, dtype=float) / 1000 + (0, 0, dz) for k, v in TIPS_MM.items()}
    plate = topology.body("plate")
    nodes.update(X.body_node_positions(plate, (0.0, 0.0, 1.6 + dz), (0.0, 0.0, 0.45)))
    return X.complete_nodes(topology, nodes)  # adds the base's nodes


def expected_parts(topology) -> set[str]:
    return (
        {f"bar.{b.name}" for b in topology.bars}
        | {f"wire.{c.name}" for c in topology.cables}
        | {f"body.{b.name}" for b in topology.bodies}
    )


def node_bounds(nodes) -> np.ndarray:
    pts = np.array(list(nodes.values()))
    return np.array([pts.min(axis=0), pts.max(axis=0)])


def check_bounds(bounds, nodes, pad: float) -> None:
    nb = node_bounds(nodes)
    assert np.all(bounds[0] <= nb[0] + 1e-6) and np.all(bounds[1] >= nb[1] - 1e-6)
    assert np.all(bounds[0] >= nb[0] - pad - 1e-6) and np.all(bounds[1] <= nb[1] + pad + 1e-6)


def test_rotation_matches_the_symbolic_convention():
    from prismgen.symbolic.derive import euler_xyz

    angles = (0.3, -0.2, 1.1)
    expected = np.array(euler_xyz(angles).evalf(), dtype=float)
    np.testing.assert_allclose(X.rotation_xyz(angles), expected, atol=1e-12)


def test_meshes_one_per_element(paper):
    parts = X.posture_meshes(paper, posture(paper))
    assert set(parts) == expected_parts(paper)
    assert all(m.is_watertight for n, m in parts.items() if n.startswith(("bar.", "body.")))
    bar = parts["bar.b11"]
    # a cylinder of the bar's length and radius
    assert bar.volume == pytest.approx(np.pi * 0.01**2 * 1.0, rel=0.05)
    assert "wire.s" in parts and len(parts["wire.s"].faces) > 0


@pytest.mark.parametrize("fmt", X.FORMATS)
def test_round_trip(paper, tmp_path, fmt):
    nodes = posture(paper)
    path = X.export_posture(paper, nodes, tmp_path / f"robot.{fmt}", bar_radius_m=0.012)
    assert path.stat().st_size > 1000
    parts = X.load_parts(path)
    assert set(parts) == expected_parts(paper)
    # with trimesh directly: a Scene with the named parts (PLY: one mesh with a part index)
    if fmt == "ply":
        mesh = trimesh.load(path, process=False)
        part = mesh.metadata["_ply_raw"]["face"]["data"]["part"]
        assert len(np.unique(part)) == len(expected_parts(paper))
        bounds = mesh.bounds
    else:
        kwargs = {"split_objects": True, "group_material": False} if fmt == "obj" else {}
        scene = trimesh.load(path, force="scene", **kwargs)
        assert set(scene.geometry) == expected_parts(paper)
        bounds = scene.bounds
        if fmt == "glb":
            assert set(scene.graph.nodes_geometry) == expected_parts(paper)
    # the file is in its format's default units (mm for STL, OBJ, PLY; m for GLB)
    assert X.read_units(path) == X.DEFAULT_UNITS[fmt]
    check_bounds(bounds / X.UNITS[X.DEFAULT_UNITS[fmt]], nodes, pad=0.012)
    # each bar's part spans its two nodes
    for bar in paper.bars:
        got = parts[f"bar.{bar.name}"].bounds
        ends = np.array([nodes[n] for n in bar.ends])
        assert np.all(got[0] <= ends.min(axis=0) + 1e-5)
        assert np.all(got[1] >= ends.max(axis=0) - 1e-5)
        assert np.all(got[1] - got[0] <= np.ptp(ends, axis=0) + 2 * 0.012 + 1e-5)


def test_no_wires_and_format_errors(paper, tmp_path):
    parts = X.posture_meshes(paper, posture(paper), wires=False)
    assert not any(n.startswith("wire.") for n in parts)
    with pytest.raises(PrismgenError, match="format"):
        X.export_posture(paper, posture(paper), tmp_path / "robot.xyz")
    with pytest.raises(PrismgenError, match="does not exist"):
        X.export_posture(paper, posture(paper), tmp_path / "nowhere" / "robot.glb")
    with pytest.raises(PrismgenError, match="positive"):
        X.posture_meshes(paper, posture(paper), bar_radius_m=0)
    with pytest.raises(SolverInputError, match="n1a"):
        X.posture_meshes(paper, {k: v for k, v in posture(paper).items() if k != "n1a"})


def write_motion_csv(path: Path, topology, frames, converged) -> None:
    """A CSV in `prismgen motion`'s layout (plate pose columns, node columns, converged)."""
    nodes = topology.node_names()
    header = [
        "time",
        "a1.tension",
        *[f"plate.{c}" for c in ("x", "y", "z", "phi_x", "phi_y", "phi_z")],
    ]
    header += [f"{n}.{c}" for n in nodes for c in "xyz"] + [
        "s.tension",
        "converged",
        "residual_norm",
    ]
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for k, (frame, ok) in enumerate(zip(frames, converged, strict=True)):
            row = [0.5 * k, 65 + k, 0.0, 0.0, 1.6 + 0.01 * k, 0.0, 0.0, 0.45]
            row += [float(v) for n in nodes for v in frame[n]]
            w.writerow(row + [90.0, int(ok), 1e-10])


def test_motion_csv_and_frames(paper, tmp_path):
    frames = [posture(paper, dz=0.01 * k) for k in range(4)]
    csv_path = tmp_path / "motion.csv"
    write_motion_csv(csv_path, paper, frames, [True, True, False, True])
    motion = X.read_motion_csv(csv_path, paper)
    assert motion.times == [0.0, 0.5, 1.0, 1.5]
    assert motion.converged == [True, True, False, True]
    assert motion.inputs[1]["a1.tension"] == 66.0
    np.testing.assert_allclose(motion.frames[3]["n1a"], frames[3]["n1a"])
    keep = [k for k, ok in enumerate(motion.converged) if ok]
    paths = X.export_frames(
        paper, [motion.frames[k] for k in keep], tmp_path / "walk.stl", indices=keep
    )
    assert [p.name for p in paths] == ["walk_0000.stl", "walk_0001.stl", "walk_0003.stl"]
    last = X.load_parts(paths[-1])
    assert set(last) == expected_parts(paper)
    z_top = max(m.bounds[1][2] for m in last.values())
    assert z_top == pytest.approx(node_bounds(frames[3])[1][2], abs=0.011)


def test_motion_csv_only_pose_columns_places_plate_nodes(paper, tmp_path):
    # without node columns for the plate, its nodes come from the plate's pose columns
    nodes = posture(paper)
    tips = list(TIPS_MM)
    path = tmp_path / "m.csv"
    header = ["time"] + [f"plate.{c}" for c in ("x", "y", "z", "phi_x", "phi_y", "phi_z")]
    header += [f"{n}.{c}" for n in tips for c in "xyz"] + ["converged"]
    row = [0, 0, 0, 1.6, 0, 0, 0.45] + [float(v) for n in tips for v in nodes[n]] + ["1"]
    path.write_text(",".join(header) + "\n" + ",".join(map(str, row)) + "\n")
    frame = X.read_motion_csv(path, paper).frames[0]
    for n in ("n21", "n01"):
        np.testing.assert_allclose(frame[n], nodes[n], atol=1e-12)


def test_motion_csv_errors(paper, tmp_path):
    with pytest.raises(SolverInputError, match="motion file"):
        X.read_motion_csv(tmp_path / "missing.csv", paper)
    bad = tmp_path / "bad.csv"
    bad.write_text("time,foo\n0,1\n")
    with pytest.raises(SolverInputError, match="no node columns"):
        X.read_motion_csv(bad, paper)
    bad.write_text("time,n11.x,n11.y,n11.z\n0,1,2,zz\n")
    with pytest.raises(SolverInputError, match="line 2"):
        X.read_motion_csv(bad, paper)
