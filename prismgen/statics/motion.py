"""Motions: warm-started sequences of forward solves or inverse solves (`Robot.motion`).

`motion` takes the statics model value (prismgen.statics.system.System).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.statics import equilibrium, friction, ik
from prismgen.statics import solver as S
from prismgen.statics.slack import settle_springs
from prismgen.statics.system import System

Step = Callable[[S.EquilibriumResult, Mapping[str, float]], S.EquilibriumResult]


def motion(
    system: System,
    rows: list[dict[str, float]],
    mode: str,
    overrides: Mapping[str, object] | None = None,
    progress: Callable[[int, int], None] | None = None,
    max_depth: int = 4,
    stability: bool = False,
    history: friction.FrictionState | None = None,
) -> list[S.EquilibriumResult]:
    """Solve a sequence: mode "forward" (rows of input values) or "inverse" (rows of targets).

    With `stability` every row's equilibrium gets its stability report (the CLI asks for
    it: an unstable row is not a posture the robot can hold). An inverse motion of a robot
    with more actuated inputs than targets moves the inputs `ik.choose_inputs` picks at the
    start.

    Each step is warm-started from the last solved one; a failed step is split in
    halves (up to 2**max_depth substeps) between the previous and the current row.
    A step that still fails is returned with converged False and the motion goes on
    from the last good posture.

    With friction at the pulleys (forward motions) the cables carry their state from row
    to row, so that a loading and unloading run traces a hysteresis loop; it starts from
    `history` or the frictionless equilibrium of the file's inputs.
    """
    topo = equilibrium.effective_topology(system, overrides)
    if topo.has_friction and mode == "inverse":
        raise SolverInputError(
            "an inverse motion (--targets) with friction at the pulleys is not supported: the "
            "inverse solver is frictionless; drive the inputs (--inputs) instead"
        )
    prev = equilibrium.solve(system, topology=topo, stability=False, history=history)
    if not prev.converged:
        raise PrismgenError(f"the motion's starting equilibrium did not converge: {prev.reason}")
    if mode == "forward":
        names = list(rows[0]) if rows else []
        for name in names:
            if name not in system.module.INPUT_NAMES:
                raise SolverInputError(f"motion column {name!r} is not an input of {topo.name}")
        idx = [system.module.INPUT_NAMES.index(n) for n in names]
        base_p = system.input_vector(topo)

        def resolve(p_new: np.ndarray, last: S.NewtonResult) -> S.NewtonResult:
            return equilibrium.solve_inputs(system, p_new, last.x)

        def step(guess: S.EquilibriumResult, row: Mapping[str, float]) -> S.EquilibriumResult:
            p = base_p.copy()
            p[idx] = [row[n] for n in names]
            if guess.friction is not None:  # the cables' state from the last row
                return equilibrium.solve_friction_from(system, topo, p, guess, stability)
            res, p, slack = settle_springs(
                system.module, equilibrium.solve_warm(system, guess, p), p, resolve
            )
            return equilibrium.build_result(
                system, res, p, topo, stability=stability, extra_slack=slack
            )
    elif mode == "inverse":
        first = ik.ik_targets(system, rows[0]) if rows else {}
        keys = list(first)
        free = system.actuated_inputs(topo)
        if rows and len(free) != len(keys):
            free, _ = ik.choose_inputs(system, prev, first, free)
        kernel = ik.IKKernel(system, topo, keys, free)
        if kernel.error:
            raise SolverInputError(kernel.error)

        def step(guess: S.EquilibriumResult, row: Mapping[str, float]) -> S.EquilibriumResult:
            vals = ik.ik_targets(system, row)
            target = np.array([vals[k] for k in keys])
            return kernel.solve_settled(guess, target, 1.0, stability=stability)
    else:
        raise SolverInputError(f"motion mode must be forward or inverse, not {mode!r}")

    # the first row is split from the start posture like any other step
    if mode == "forward":
        prev_row = {n: float(base_p[i]) for n, i in zip(names, idx)}
    else:
        prev_row = {k: float(prev.x[system.module.UNKNOWN_NAMES.index(k)]) for k in keys}
        prev_row = _row_like(rows[0], prev_row, system) if rows else prev_row
    results: list[S.EquilibriumResult] = []
    for k, row in enumerate(rows):
        res = _motion_step(step, prev, prev_row, row, max_depth)
        results.append(res)
        if res.converged:
            prev, prev_row = res, row
        if progress:
            progress(k + 1, len(rows))
    return results


def _row_like(row: Mapping[str, float], values: dict[str, float], system: System) -> dict | None:
    """`values` (by coordinate name) keyed like a targets row (x, y, z or full names)."""
    plate = ik.top_plate(system)
    out = {}
    for key in row:
        full = key if "." in key else f"{plate}.{key}"
        if full not in values:
            return None
        out[key] = values[full]
    return out


def _motion_step(
    step: Step,
    prev: S.EquilibriumResult,
    prev_row: Mapping[str, float] | None,
    row: Mapping[str, float],
    depth: int,
) -> S.EquilibriumResult:
    res = step(prev, row)
    if res.converged or prev_row is None or depth == 0:
        return res
    mid = {k: 0.5 * (prev_row[k] + row[k]) for k in row}
    half = _motion_step(step, prev, prev_row, mid, depth - 1)
    if not half.converged:
        return res
    return _motion_step(step, half, mid, row, depth - 1)
