"""Motions: warm-started sequences of forward solves or inverse solves (`Robot.motion`)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING

import numpy as np

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.model.topology import CABLE_QUANTITIES, Topology
from prismgen.statics import solver as S

if TYPE_CHECKING:
    from prismgen.api import Robot

from prismgen.statics import equilibrium, ik


def motion(
    robot,
    rows: list[dict[str, float]],
    mode: str,
    overrides: Mapping[str, object] | None = None,
    progress: Callable[[int, int], None] | None = None,
    max_depth: int = 4,
) -> list[S.EquilibriumResult]:
    """Solve a sequence: mode "forward" (rows of input values) or "inverse" (rows of targets).

    Each step is warm-started from the last solved one; a failed step is split in
    halves (up to 2**max_depth substeps) between the previous and the current row.
    A step that still fails is returned with converged False and the motion goes on
    from the last good posture.
    """
    topo = robot.effective_topology(overrides)
    prev = robot.solve(topology=topo, stability=False)
    if not prev.converged:
        raise PrismgenError(f"the motion's starting equilibrium did not converge: {prev.reason}")
    if mode == "forward":
        names = list(rows[0]) if rows else []
        for name in names:
            if name not in robot.module.INPUT_NAMES:
                raise SolverInputError(f"motion column {name!r} is not an input of {topo.name}")
        idx = [robot.module.INPUT_NAMES.index(n) for n in names]
        base_p = robot.input_vector(topo)

        def step(guess, row):
            p = base_p.copy()
            p[idx] = [row[n] for n in names]
            res, p, slack = equilibrium._settle_slack(
                robot,
                equilibrium._solve_warm(robot, guess, p),
                p,
                lambda pp, xx: equilibrium._solve_p(robot, pp, xx),
            )
            return equilibrium._result(robot, res, p, topo, stability=False, extra_slack=slack)
    elif mode == "inverse":
        keys = list(ik._ik_targets(robot, rows[0], None, None)) if rows else []
        kernel = ik.IKKernel(robot, topo, keys, robot.actuated_inputs(topo))
        if kernel.error:
            raise SolverInputError(kernel.error)

        def step(guess, row):
            vals = ik._ik_targets(robot, row, None, None)
            target = np.array([vals[k] for k in keys])
            return ik._ik_slack(robot, kernel, guess, target, 1.0, stability=False)
    else:
        raise SolverInputError(f"motion mode must be forward or inverse, not {mode!r}")

    # the first row is split from the start posture like any other step
    if mode == "forward":
        prev_row = {n: float(base_p[i]) for n, i in zip(names, idx)}
    else:
        prev_row = {k: float(prev.x[robot.module.UNKNOWN_NAMES.index(k)]) for k in keys}
        prev_row = _row_like(rows[0], prev_row, robot) if rows else prev_row
    results: list[S.EquilibriumResult] = []
    for k, row in enumerate(rows):
        res = _motion_step(robot, step, prev, prev_row, row, max_depth)
        results.append(res)
        if res.converged:
            prev, prev_row = res, row
        if progress:
            progress(k + 1, len(rows))
    return results


def _row_like(row: Mapping[str, float], values: dict[str, float], robot) -> dict | None:
    """`values` (by coordinate name) keyed like a targets row (x, y, z or full names)."""
    plate = ik.top_plate(robot)
    out = {}
    for key in row:
        full = key if "." in key else f"{plate}.{key}"
        if full not in values:
            return None
        out[key] = values[full]
    return out


def _motion_step(robot: Robot, step, prev, prev_row, row, depth):
    res = step(prev, row)
    if res.converged or prev_row is None or depth == 0:
        return res
    mid = {k: 0.5 * (prev_row[k] + row[k]) for k in row}
    half = _motion_step(robot, step, prev, prev_row, mid, depth - 1)
    if not half.converged:
        return res
    return _motion_step(robot, step, half, mid, row, depth - 1)


def _apply_inputs(robot: Robot, topo: Topology, row: Mapping[str, float]) -> Topology:
    out = topo
    for name, v in row.items():
        cable, _, qty = name.rpartition(".")
        try:
            cab = out.cable(cable)
        except StopIteration:
            raise SolverInputError(f"motion column {name!r}: no cable {cable!r}") from None
        if qty not in CABLE_QUANTITIES:
            raise SolverInputError(f"motion column {name!r}: {qty!r} is not a cable quantity")
        out = out.replace_cable(cab.with_value(qty, v))
    return out
