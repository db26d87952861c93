"""The benchmarks' hand-written baseline (benchmarks/handwritten.py) solves the same problem.

Its Newton-Euler rows differ from prismgen's generalized forces, so the checks are on
what must agree: node positions, zeros at prismgen's equilibria, and the posture that
scipy.optimize.root finds from it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import approx_fprime, root

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from handwritten import PaperRobotByHand  # noqa: E402

from prismgen.api import Robot  # noqa: E402

PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"
RIG = {
    "a1.law": "length",
    "a2.law": "length",
    "a3.law": "length",
    "p1.law": "spring",
    "p2.law": "spring",
    "p3.law": "spring",
}


@pytest.fixture(scope="module")
def robot():
    return Robot.load(PAPER, actuation="tension")


def test_unknowns_are_prismgens_coordinates(robot):
    names = robot.module.COORDINATE_NAMES
    assert list(names[:6]) == [f"plate.{c}" for c in ("x", "y", "z", "rot_x", "rot_y", "rot_z")]
    assert list(names[6:]) == [
        f"{b}.{a}"
        for b in ("b11", "b12", "b13", "b21", "b22", "b23")
        for a in ("theta_x", "theta_y")
    ]


def test_node_positions_match_generated_kinematics(robot):
    hand = PaperRobotByHand(robot.topology)
    rng = np.random.default_rng(3)
    base = robot.initial_x()[:18]
    for k in range(20):
        q = base + rng.normal(0.0, 0.3, 18)
        if k % 2:  # large plate turns too (past phi_y = 90 deg, where Euler angles fail)
            q[3:6] = rng.normal(0.0, 2.0, 3)
        pos, *_ = hand.nodes(np.concatenate([q, [0.0]]))
        assert np.max(np.abs(pos - robot.module.node_positions(q))) < 1e-12


@pytest.mark.parametrize("actuation", ["file", "rig"])
def test_zero_at_prismgens_equilibrium_and_not_elsewhere(robot, actuation):
    over = RIG if actuation == "rig" else {}
    res = robot.solve(over, guess=robot.solve() if over else None)
    assert res.converged
    hand = PaperRobotByHand(robot.effective_topology(over, res))
    z = np.concatenate([res.x[:18], res.x[18:][hand.held]])
    assert np.max(np.abs(hand(z))) < 1e-9
    inline = PaperRobotByHand(robot.effective_topology(over, res), inline_cross=True)
    np.testing.assert_allclose(inline(z + 0.01), hand(z + 0.01), rtol=1e-12, atol=1e-12)
    z_off = z.copy()
    z_off[2] += 1e-3  # plate 1 mm higher: no longer in equilibrium
    assert np.max(np.abs(hand(z_off))) > 1e-3


def test_scipy_root_on_it_finds_prismgens_warm_solution(robot):
    """The benchmark's warm case: a1 +0.1 N from the file's equilibrium."""
    base = robot.solve()
    over = {"a1.tension": 65.1}
    ours = robot.solve(over, guess=base)
    hand = PaperRobotByHand(robot.effective_topology(over))
    z0 = np.concatenate([base.x[:18], base.x[18:][hand.held]])
    sol = root(hand, z0, jac=lambda z: approx_fprime(z, hand), method="hybr")
    assert sol.success
    assert np.max(np.abs(sol.x[:18] - ours.x[:18])) < 1e-8
    assert np.max(np.abs(sol.x[18:] - ours.x[18:][hand.held])) < 1e-6


def test_friction_equilibrium_meets_the_hand_balance_with_segment_tensions(robot):
    """The paper's own balance (its CE rows written by hand), with each segment's own
    tension, holds at a friction equilibrium where contacts slip; with one tension per
    wire (the motor side's) it does not."""
    rig = robot.solve(RIG)
    start = robot.solve({**RIG, "friction": 0.1}, guess=rig)
    res = robot.solve(
        {**RIG, "friction": 0.1, "a1.length": rig.cables["a1"].length_m - 0.006}, guess=start
    )
    assert res.converged and any(p.state == "slip" for p in res.friction.pulleys)
    hand = PaperRobotByHand(res.topology)
    mod = robot.module
    held = [c for c in mod.CABLE_NAMES if res.cables[c].law == "length"]
    z = np.concatenate([res.x[: mod.NQ], [res.cables[c].tension_n for c in held]])
    seg = np.concatenate([res.friction.segment_tensions_n[c.name] for c in res.topology.cables])
    with_segments = hand(z, segment_tensions=seg)
    assert np.max(np.abs(with_segments[: -len(held)])) < 1e-7  # moments (N m) and forces (N)
    assert np.max(np.abs(with_segments[-len(held) :])) < 1e-9  # held lengths (m)
    assert np.max(np.abs(hand(z)[: -len(held)])) > 0.1  # one tension per wire: off balance
