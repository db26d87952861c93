"""The law-switch memo of equilibrium.solve (equilibrium._switched_inputs): a servo loop's
`a1.law=length, a1.length=...` at every step builds its topology once, and the memo never
changes an answer or hides an input error."""

from __future__ import annotations

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.errors import SolverInputError
from prismgen.model.overrides import rig_actuation
from prismgen.statics import equilibrium as E


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot.load("paper_triangular_2stage", actuation="tension", regenerate=False)


@pytest.fixture(scope="module")
def rig(robot):  # noqa: ANN001, ANN201
    res = robot.solve(rig_actuation(robot.topology), guess=robot.solve())
    assert res.converged, res.reason
    return res


def _unmemoized(robot: Robot, over: dict, guess) -> np.ndarray:  # noqa: ANN001
    """The same solve through effective_topology, the path without the memo."""
    topo = E.effective_topology(robot.system, over, guess)
    return E.solve(robot.system, guess=guess, topology=topo, stability=False)


def test_memo_hits_and_answers_as_without_it(robot, rig):  # noqa: ANN001
    laws = rig_actuation(robot.topology)
    robot.system.switched_topologies.clear()
    topologies = []
    for step in (1e-4, -2e-4, 3e-4):
        over = dict(laws, **{"a1.length": rig.cables["a1"].length_m + step})
        res = robot.solve(over, guess=rig, stability=False)
        ref = _unmemoized(robot, over, rig)
        assert res.converged and ref.converged
        np.testing.assert_allclose(res.x, ref.x, rtol=0, atol=1e-12)
        np.testing.assert_array_equal(res.p, ref.p)
        assert res.cables["a1"].length_m == pytest.approx(over["a1.length"], abs=1e-9)
        assert len(robot.system.switched_topologies) == 1  # one pattern, built once
        topologies.append(res.topology)
    assert all(t is topologies[0] for t in topologies)  # hits: the remembered object


def test_values_from_a_posture_follow_that_posture(robot, rig):  # noqa: ANN001
    """p1.law=spring without a rest length takes it from the guess: another guess, another
    rest length (the memo is keyed by the posture the value came from)."""
    over = {"p1.law": "spring"}
    a = robot.solve(over, guess=rig, stability=False)
    moved = robot.solve({"a1.tension": rig.cables["a1"].tension_n + 2.0}, stability=False)
    assert moved.converged
    b = robot.solve(over, guess=moved, stability=False)
    idx = robot.system.input_index["p1.rest_length"]
    for res, src in ((a, rig), (b, moved)):
        k = robot.topology.cable("p1").stiffness_n_per_m
        want = src.cables["p1"].length_m - src.cables["p1"].tension_n / k
        assert res.p[idx] == pytest.approx(want, abs=1e-12)
    assert a.p[idx] != pytest.approx(b.p[idx], abs=1e-9)


@pytest.mark.parametrize("bad", ["-0.1", "nan", "x"])
def test_a_bad_value_is_refused_on_a_hit(robot, rig, bad):  # noqa: ANN001
    laws = rig_actuation(robot.topology)
    good = dict(laws, **{"a1.length": rig.cables["a1"].length_m})
    assert robot.solve(good, guess=rig, stability=False).converged  # the pattern is remembered
    with pytest.raises(SolverInputError, match="a1.length"):
        robot.solve(dict(laws, **{"a1.length": bad}), guess=rig, stability=False)


def test_a_value_the_law_does_not_read_is_refused_every_time(robot, rig):  # noqa: ANN001
    over = {"a1.law": "length", "a1.length": rig.cables["a1"].length_m, "a1.tension": 5.0}
    for _ in range(2):
        with pytest.raises(SolverInputError, match="a1.tension"):
            robot.solve(over, guess=rig, stability=False)
