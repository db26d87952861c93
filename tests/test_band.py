"""band_extreme's options (prismgen.statics.band): a minimax objective, a reach per
coordinate and a start point, on the paper robot with capstan friction at every contact."""

from __future__ import annotations

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.paper import data as paperdata
from prismgen.reference import friction as FR
from prismgen.statics.band import band_extreme


@pytest.fixture(scope="module")
def case():
    robot = Robot.load(paperdata.paper_topology_path(), actuation="tension")
    general = robot.solve()
    system = FR.with_model(robot.system, "capstan")
    return FR.make_case("load cells", system, general.x, "capstan", 0.3, "all")


def test_minimax_beats_the_mean_optimum_on_its_max(case):
    m = case.measures
    table = FR.table_array(paperdata.table2_as_read("simulation"))
    kw = {"reach": m.reach, "ftol": 1e-10, "max_iter": 100}
    mean = band_extreme(case.system, case.plan, case.p,
                        lambda q: float(np.mean(m.distances_mm(q, table))), case.x0, **kw)  # fmt: skip
    worst = band_extreme(case.system, case.plan, case.p, lambda q: m.distances_mm(q, table),
                         case.x0, minimax=True, **kw)  # fmt: skip
    assert mean.converged and worst.converged and worst.certificate.passed
    q = worst.x[: case.plan.nq]
    assert worst.value == pytest.approx(float(np.max(m.distances_mm(q, table))))
    assert worst.value < float(np.max(m.distances_mm(mean.x[: case.plan.nq], table))) - 1.0
    # started at its own answer, the search stays there
    again = band_extreme(case.system, case.plan, case.p, lambda q: m.distances_mm(q, table),
                         case.x0, minimax=True, start=(worst.x, worst.extra), **kw)  # fmt: skip
    assert again.converged and again.value == pytest.approx(worst.value, abs=1e-3)


def test_reach_per_coordinate_bounds_the_search(case):
    names = list(case.system.module.COORDINATE_NAMES)
    reach = case.measures.reach.copy()
    iz = names.index("plate.rot_z")
    reach[iz] = 0.01
    bp = band_extreme(case.system, case.plan, case.p, lambda q: -1e3 * case.measures.twist(q),
                      case.x0, reach=reach, ftol=1e-10)  # fmt: skip
    assert bp.converged
    # the twist presses against its coordinate's bound, and only there
    assert abs(bp.x[iz] - case.x0[iz]) == pytest.approx(0.01, abs=1e-7)
    assert np.all(np.abs(bp.x[: case.plan.nq] - case.x0[: case.plan.nq]) <= reach + 1e-9)
