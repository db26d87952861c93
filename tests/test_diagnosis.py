"""The diagnosis of Table 2: scans find a ratio the model itself produced, the symmetric floor
of a symmetric posture is zero, the mirrored wirings are what they say."""

from __future__ import annotations

import math

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.model.rotations import rot_z
from prismgen.paper import data as paperdata
from prismgen.reference import diagnosis as D
from prismgen.reference import report as reference


@pytest.fixture(scope="module")
def paper():
    robot = Robot.load(paperdata.paper_topology_path(), actuation="tension")
    return robot, robot.solve()


@pytest.mark.parametrize("vary", ["passive", "active"])
def test_scan_finds_the_ratio_of_a_synthetic_table(paper, vary):
    robot, base = paper
    truth = 0.6  # passive / active, far from Table 1's 1.385
    a, p = (65.0, truth * 65.0) if vary == "passive" else (90.0 / truth, 90.0)
    over = {**{f"a{i}.tension": a for i in (1, 2, 3)}, **{f"p{i}.tension": p for i in (1, 2, 3)}}
    synthetic = robot.solve(over, guess=base)
    assert synthetic.converged
    scan = D.ratio_scan(robot, base.x, {"synthetic": synthetic.nodes}, vary, 65.0, 90.0)
    best = scan["best"]["synthetic"]
    assert best["ratio"] == pytest.approx(truth, rel=1e-3)
    assert best["mean_m"] < 1e-4
    assert best["active_n"] == pytest.approx(a, rel=1e-3)
    assert best["passive_n"] == pytest.approx(p, rel=1e-3)
    assert best["saddle_n"] == pytest.approx(synthetic.cables["s"].tension_n, rel=1e-3)
    assert scan["solver"]["points"] == len(D.RATIO_GRID)


def test_scan_points_are_independently_checked_equilibria(paper):
    robot, base = paper
    p0 = robot.input_vector()
    names = list(robot.module.INPUT_NAMES)
    rows = []
    for t in np.linspace(50.0, 130.0, 9):
        p = p0.copy()
        for w in ("p1", "p2", "p3"):
            p[names.index(f"{w}.tension")] = t
        rows.append(p)
    rows = np.array(rows)
    xs, ok, stats = D.scan_equilibria(robot, rows, 4, base.x)
    assert ok.all() and stats["batched_calls"] >= 1
    assert np.max(D.check_equilibria(robot, xs, rows)) < D.RESIDUAL_CHECK
    # the same points by the serial solver
    for k in (0, 8):
        res = robot.solve(
            {f"p{i}.tension": float(rows[k][names.index("p1.tension")]) for i in (1, 2, 3)},
            guess=base,
        )
        assert np.max(np.abs(res.x - xs[k])) < 1e-6


def test_sign_change_interpolates_between_neighbours():
    pts = [
        {"ratio": 1.0, "converged": True, "twist_rad": 0.2},
        {"ratio": 2.0, "converged": False, "twist_rad": math.nan},
        {"ratio": 3.0, "converged": True, "twist_rad": -0.6},
    ]
    (c,) = D.sign_changes(pts)
    assert c["ratio"] == pytest.approx(1.5) and c["between"] == [1.0, 3.0]
    assert D.sign_changes(pts[:1]) == []


def test_symmetric_floor_of_a_symmetric_posture_is_zero(paper):
    robot, base = paper
    fit = D.symmetric_floor(robot.topology, base.nodes, paperdata.MOVING_NODES)
    assert fit.mean_m < 1e-6 and fit.max_m < 1e-6
    assert fit.parameters["plate_twist_rad"] == pytest.approx(
        D.plate_twist(base.nodes, robot.topology), abs=1e-6
    )
    # an asymmetric table has a floor above zero, and no symmetric posture beats it
    table = paperdata.table2_as_read("simulation")
    floor = D.symmetric_floor(robot.topology, table, paperdata.MOVING_NODES)
    assert floor.mean_m > 0.005
    err = paperdata.node_error(base.nodes, table)
    assert floor.mean_m <= err["mean_m"]
    for bar in robot.topology.bars:  # a posture of bars of their length
        a, b = bar.ends
        assert np.linalg.norm(floor.nodes[a] - floor.nodes[b]) == pytest.approx(bar.length_m)


def test_plate_twist_and_symmetry_map(paper):
    robot, base = paper
    topo = robot.topology
    plate = topo.body("plate")
    for angle in (-0.7, 0.0, 0.41):
        rot = rot_z(angle)
        nodes = {n: rot @ np.asarray(v) + [0.01, -0.02, 1.6] for n, v in plate.nodes.items()}
        assert D.plate_twist(nodes, topo) == pytest.approx(angle, abs=1e-12)
    sigma = D.symmetry_map(topo)
    assert sorted(sigma) == sorted(topo.node_names()) == sorted(sigma.values())
    for n in sigma:  # order 3
        assert sigma[sigma[sigma[n]]] == n and sigma[n] != n
    # the symmetry maps bars onto bars, and the model's own equilibrium onto itself
    ends = {frozenset(b.ends) for b in topo.bars}
    assert {frozenset(sigma[n] for n in e) for e in ends} == ends
    rot = rot_z(2 * math.pi / 3)
    for n, v in base.nodes.items():
        assert np.allclose(rot @ v, base.nodes[sigma[n]], atol=1e-8)


def test_wiring_variants(paper):
    robot, _ = paper
    topo = robot.topology
    variants = D.wiring_variants(topo)
    assert len(variants) == 11
    routes = {tag: D.describe_wiring(t) for tag, t in variants}
    assert len({tuple(sorted(r.items())) for r in routes.values()}) == 11
    assert D.describe_wiring(topo) not in routes.values()
    # a1 n02-n12-n22 goes to the other plate node next to n02: n23
    assert routes["actives"]["a1"] == "n02-n12-n23"
    assert routes["actives"]["p1"] == D.describe_wiring(topo)["p1"]
    plate = set(topo.body("plate").nodes)
    for _tag, t in variants:
        cab = {c.name: c for c in t.cables}
        # each plate node keeps one active and one passive wire
        for group in (paperdata.ACTIVE, paperdata.PASSIVE):
            assert {cab[w].route[-1] for w in group} == plate
        # the saddle still alternates bottom and top tips, each on two segments
        degree: dict[str, int] = {}
        for a, b in cab["s"].segments():
            degree[a] = degree.get(a, 0) + 1
            degree[b] = degree.get(b, 0) + 1
        assert set(degree.values()) == {2} and len(degree) == 6
        assert t.source_path is None and t.name.startswith(topo.name + "__mirror_")


def test_describe_direction():
    words = reference.describe_direction(
        {"s.length": 0.001, "p1.tension": 0.4, "p2.tension": 0.41, "a1.tension": 0.4}
    )
    assert "common tension scale" in words
    assert "every direction" in reference.describe_direction({"s.length": 0.01})
    assert "s.length" in reference.describe_direction({"s.length": 0.7, "p1.tension": -0.7})
