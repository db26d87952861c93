"""Segment-segment distance (hand cases and brute force) and the clearance report."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from prismgen.io.export import body_node_positions
from prismgen.model.topology import Bar, Body, Cable, Topology
from prismgen.statics.clearance import (
    clearance,
    segment_distance,
    segment_distance_sampled,
    summary,
)

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"


def d(p0, p1, q0, q1) -> float:
    return segment_distance(p0, p1, q0, q1).distance


# ---------------------------------------------------------------- hand cases


def test_crossing_segments_meet():
    r = segment_distance((-1, 0, 0), (1, 0, 0), (0, -1, 0), (0, 1, 0))
    assert r.distance == pytest.approx(0.0, abs=1e-15)
    assert (r.s, r.t) == pytest.approx((0.5, 0.5))


def test_skew_crossing_above():
    r = segment_distance((-1, 0, 0), (1, 0, 0), (0, -1, 0.3), (0, 1, 0.3))
    assert r.distance == pytest.approx(0.3)
    np.testing.assert_allclose(r.point_a, (0, 0, 0), atol=1e-15)
    np.testing.assert_allclose(r.point_b, (0, 0, 0.3), atol=1e-15)


def test_parallel_overlapping():
    assert d((0, 0, 0), (2, 0, 0), (1, 0.5, 0), (3, 0.5, 0)) == pytest.approx(0.5)


def test_parallel_disjoint_end_to_end_gap():
    # same line direction, offset sideways 0.3 and a 1.0 gap along the line
    assert d((0, 0, 0), (1, 0, 0), (2, 0.3, 0), (3, 0.3, 0)) == pytest.approx(math.hypot(1.0, 0.3))


def test_antiparallel_and_collinear():
    assert d((0, 0, 0), (1, 0, 0), (3, 0, 0), (2, 0, 0)) == pytest.approx(1.0)
    assert d((0, 0, 0), (2, 0, 0), (1, 0, 0), (3, 0, 0)) == pytest.approx(0.0)  # overlapping


def test_touching_end_to_end_and_end_on_interior():
    assert d((0, 0, 0), (1, 0, 0), (1, 0, 0), (1, 1, 1)) == pytest.approx(0.0)
    # T junction: the end of one touches the middle of the other
    r = segment_distance((0, 0, 0), (2, 0, 0), (1, 1, 0), (1, 0, 0))
    assert r.distance == pytest.approx(0.0)
    assert r.s == pytest.approx(0.5)


def test_closest_points_at_ends_not_interior():
    # the infinite lines cross at (5, 0, 0), beyond both segments
    r = segment_distance((0, 0, 0), (1, 0, 0), (5, 1, 0), (5, 2, 0))
    assert r.distance == pytest.approx(math.hypot(4, 1))
    assert (r.s, r.t) == pytest.approx((1.0, 0.0))


def test_degenerate_segments():
    assert d((1, 1, 1), (1, 1, 1), (0, 0, 0), (2, 0, 0)) == pytest.approx(math.sqrt(2))
    assert d((0, 0, 0), (2, 0, 0), (3, 4, 0), (3, 4, 0)) == pytest.approx(math.hypot(1, 4))
    assert d((0, 0, 0), (0, 0, 0), (0, 3, 4), (0, 3, 4)) == pytest.approx(5.0)


def test_nearly_parallel_is_stable():
    eps = 1e-10
    got = d((0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1 + eps, 0))
    assert got == pytest.approx(1.0, abs=1e-9)


def test_symmetric_in_the_segments():
    rng = np.random.default_rng(3)
    for _ in range(50):
        p = rng.normal(size=(4, 3))
        assert d(p[0], p[1], p[2], p[3]) == pytest.approx(d(p[2], p[3], p[0], p[1]), abs=1e-12)
        assert d(p[0], p[1], p[2], p[3]) == pytest.approx(d(p[1], p[0], p[3], p[2]), abs=1e-12)


# ---------------------------------------------------------------- brute force


def test_agrees_with_brute_force_sampling():
    rng = np.random.default_rng(7)
    n = 201
    for k in range(150):
        p = rng.normal(size=(4, 3))
        if k % 5 == 0:  # parallel pairs
            p[3] = p[2] + rng.uniform(-2, 2) * (p[1] - p[0])
        if k % 7 == 0:  # a degenerate segment
            p[1] = p[0]
        exact = d(*p)
        sampled = segment_distance_sampled(*p, n=n)
        # the grid can only overestimate, by at most half a grid step on each segment
        step = 0.5 * (np.linalg.norm(p[1] - p[0]) + np.linalg.norm(p[3] - p[2])) / (n - 1)
        assert exact <= sampled + 1e-12
        assert sampled - exact <= step + 1e-12


def test_closest_points_lie_on_segments_and_give_the_distance():
    rng = np.random.default_rng(11)
    for _ in range(50):
        p = rng.normal(size=(4, 3))
        r = segment_distance(*p)
        assert 0.0 <= r.s <= 1.0 and 0.0 <= r.t <= 1.0
        np.testing.assert_allclose(r.point_a, p[0] + r.s * (p[1] - p[0]))
        assert np.linalg.norm(r.point_a - r.point_b) == pytest.approx(r.distance)


# ---------------------------------------------------------------- report


def _toy() -> Topology:
    base = Body("base", "fixed", {"a": (0.0, 0.0, 0.0), "b": (0.1, 0.0, 0.0), "c": (0.0, 0.1, 0.0)})
    bars = (
        Bar("b1", ("a", "t1"), 1.0),
        Bar("b2", ("b", "t2"), 1.0),
        Bar("b3", ("c", "t3"), 1.0),
    )
    cables = (
        Cable("w1", ("t1", "t2"), "tension", tension_n=1.0, kind="top"),
        Cable("w2", ("t3", "c"), "tension", tension_n=1.0, kind="vertical"),
    )
    return Topology("toy", (base,), bars, cables)


def test_report_keys_closest_and_collisions():
    topo = _toy()
    nodes = {
        "a": (0, 0, 0),
        "b": (0.05, 0, 0),
        "c": (0.5, 0.5, 0),
        "t1": (0, 0, 1),
        "t2": (0.05, 0, 1),  # b2 parallel to b1, 50 mm apart
        "t3": (0.5, 0.5, 1),
    }
    rep = clearance(topo, nodes, bar_radius_m=0.01, wire_radius_m=0.001)
    assert set(rep) >= {
        "closest",
        "min_bar_bar_m",
        "min_bar_wire_m",
        "collisions",
        "bar_radius_m",
        "wire_radius_m",
    }
    assert rep["closest"]["pair"] == ["b1", "b2"]
    assert rep["closest"]["kind"] == "bar-bar"
    assert rep["closest"]["distance_m"] == pytest.approx(0.05 - 0.02)
    assert rep["min_bar_bar_m"] == pytest.approx(0.03)
    assert rep["collisions"] == []
    # w1 (t1-t2) is attached to b1 and b2, w2 (t3-c) to b3: bar-wire pairs left are
    # b1/w2, b2/w2 and b3/w1
    assert rep["pairs_checked"] == 3 + 3
    assert rep["min_bar_wire_m"] == pytest.approx(math.hypot(0.45, 0.5) - 0.011)
    # now bring b2 into contact with b1: a collision
    rep = clearance(topo, {**nodes, "b": (0.015, 0, 0), "t2": (0.015, 0, 1)}, bar_radius_m=0.01)
    assert ["b1", "b2"] in rep["collisions"]
    assert rep["closest"]["distance_m"] < 0
    assert "COLLISIONS" in summary(rep)


def test_jointed_bars_are_not_compared():
    base = Body("base", "fixed", {"a": (0.0, 0.0, 0.0)})
    bars = (Bar("b1", ("a", "t"), 1.0), Bar("b2", ("t", "u"), 1.0))
    topo = Topology("chain", (base,), bars, ())
    rep = clearance(topo, {"a": (0, 0, 0), "t": (0, 0, 1), "u": (0, 1, 1)})
    assert rep["closest"] is None and rep["collisions"] == [] and rep["min_bar_bar_m"] is None
    assert summary(rep) == "clearance: nothing to compare"


def test_missing_node_is_named():
    with pytest.raises(KeyError, match="t2, t3"):
        clearance(_toy(), {"a": (0, 0, 0), "b": (1, 0, 0), "c": (0, 1, 0), "t1": (0, 0, 1)})


# ---------------------------------------------------------------- the paper's Table 2

# Table 2 (simulation), bar tips as printed, mm. n1b is printed with x = +135; the
# 3-fold symmetry suggests -135 (see the topology file), but the printed value puts it
# 15 mm from n1a, and the clearance report must show that.
TABLE2_TIPS_MM = {
    "n11": (144, 50, 920),
    "n12": (-50, -150, 920),
    "n13": (-130, 110, 910),
    "n1a": (125, -70, 673),
    "n1b": (135, -70, 662),
    "n1c": (-14, 150, 671),
}


def _table2_posture(topology: Topology, n1b_x_mm: float = 135.0) -> dict[str, np.ndarray]:
    tips = dict(TABLE2_TIPS_MM, n1b=(n1b_x_mm, -70, 662))
    nodes = {k: np.array(v, dtype=float) / 1000 for k, v in tips.items()}
    for body in topology.bodies:
        if body.kind == "fixed":
            nodes.update(body_node_positions(body))
        else:  # the plate at the file's guessed pose: z = 1.6 m, phi_z = 0.45 rad
            guess = topology.initial_guess
            pose = (0.0, 0.0, guess["plate.z"], 0.0, 0.0, guess["plate.phi_z"])
            nodes.update(body_node_positions(body, pose[:3], pose[3:]))
    return nodes


@pytest.fixture(scope="module")
def paper():
    from prismgen.model.loader import load_topology

    return load_topology(str(PAPER))


def test_table2_printed_tips_are_in_near_contact(paper):
    nodes = _table2_posture(paper)
    # the printed posture is a posture of this robot: every bar within 1 % of 1 m
    for bar in paper.bars:
        length = np.linalg.norm(nodes[bar.ends[0]] - nodes[bar.ends[1]])
        assert length == pytest.approx(bar.length_m, rel=0.01), bar.name
    tip_gap = np.linalg.norm(nodes["n1a"] - nodes["n1b"])
    assert tip_gap == pytest.approx(0.0149, abs=2e-4)  # "15 mm apart"
    rep = clearance(paper, nodes, bar_radius_m=0.01)
    closest = rep["closest"]
    assert sorted(closest["pair"]) == ["b21", "b22"]  # the bars carrying n1b and n1a
    assert closest["kind"] == "bar-bar"
    centreline = closest["distance_m"] + 2 * rep["bar_radius_m"]
    assert centreline <= tip_gap + 1e-12  # the bars come closer than their tips
    assert closest["distance_m"] < 0  # 10 mm bars would overlap
    assert ["b21", "b22"] in rep["collisions"] or ["b22", "b21"] in rep["collisions"]
    assert "b21" in summary(rep) and "COLLISIONS" in summary(rep)
    # thin bars (2 mm radius) clear each other, but only just: it is listed as near
    thin = clearance(paper, nodes, bar_radius_m=0.002)
    assert 0 < thin["min_bar_bar_m"] < 0.01
    assert any(sorted(p["pair"]) == ["b21", "b22"] for p in thin["near"])


def test_table2_with_symmetric_reading_has_no_contact(paper):
    rep = clearance(paper, _table2_posture(paper, n1b_x_mm=-135.0), bar_radius_m=0.01)
    assert rep["collisions"] == []
    assert rep["min_bar_bar_m"] > 0.02
