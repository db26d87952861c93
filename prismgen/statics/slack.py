"""The slack rule of the statics core: a cable cannot push.

A cable under a law in SLACK_LAWS (a spring) whose tension would be negative is slack
instead: its tension is zero, exactly when it is no longer than its rest length. The
solvers treat this as a complementarity problem (`switches`: a spring that pushes is made
slack and the posture solved again; a slack spring stretched past its rest length is made
a spring again); form-finding's node model, which prescribes tensions directly, clamps
them (`cannot_push`). Both follow from the same rule and tolerances.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from types import ModuleType
from typing import Any

import numpy as np

from prismgen.symbolic.spec import layout_of

SLACK_LAWS = frozenset({"spring"})
PUSH_TOL_N = 1e-9  # a spring tension below -this pushes: make it slack
STRETCH_TOL_M = 1e-10  # a slack spring longer than its rest length by this is taut again


def switches(
    springs: np.ndarray,
    slack: np.ndarray,
    tension: np.ndarray,
    length: np.ndarray,
    rest: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """(make slack, make taut) masks, any shape (broadcast): springs that push, and slack
    springs stretched past their rest lengths."""
    make_slack = springs & ~slack & (tension < -PUSH_TOL_N)
    make_taut = slack & (length > rest + STRETCH_TOL_M)
    return make_slack, make_taut


def cannot_push(tension: np.ndarray, may_slack: np.ndarray) -> np.ndarray:
    """Prescribed tensions with the cables that may go slack clamped at zero."""
    return np.where(may_slack, np.maximum(tension, 0.0), tension)


def settle_springs(
    mod: ModuleType, res: Any, p: np.ndarray, resolve: Callable[[np.ndarray, Any], Any]
) -> tuple[Any, np.ndarray, list[str]]:
    """Springs as a complementarity problem, for one configuration: slack exactly when
    L <= L0.

    A spring whose tension would be negative is made slack (zero tension, through the input
    layout) and the posture solved again with `resolve(p, res) -> result` (any result with
    `converged`, `x`, `reason`); a slack spring that the new posture stretches past its rest
    length is made a spring again. Repeats until no spring changes, or says it gave up.
    Returns the result, the inputs it was solved at and the slack cables' names.
    """
    layout = layout_of(mod)
    springs = np.zeros(mod.NC, dtype=bool)
    for law in SLACK_LAWS & set(layout.laws):
        springs |= layout.has_law(p, law)
    if not springs.any():
        return res, p.copy(), []
    if res.converged and not (springs & (res.x[mod.NQ + mod.NB :] < -PUSH_TOL_N)).any():
        # (the loop's first pass: none slack yet, none pushes: nothing switches)
        return res, p.copy(), []
    orig = p.copy()
    p = p.copy()
    rest = layout.value(orig, "rest_length")
    slack = np.zeros(mod.NC, dtype=bool)
    for _ in range(2 * mod.NC + 2):
        if not res.converged:
            break
        t = res.x[mod.NQ + mod.NB :]
        # the lengths matter only to slack springs (make_taut); none slack: skip the kinematics
        lengths = mod.cable_lengths(res.x[: mod.NQ]) if slack.any() else rest
        make_slack, make_taut = switches(springs, slack, t, lengths, rest)
        if not (make_slack.any() or make_taut.any()):
            return res, p, [mod.CABLE_NAMES[c] for c in np.flatnonzero(slack)]
        for c in np.flatnonzero(make_slack | make_taut):
            if make_slack[c]:  # a slack spring: zero tension
                layout.set_tension(p, c, 0.0)
            else:
                layout.copy_cable(p, orig, c)
        slack = (slack | make_slack) & ~make_taut
        res = resolve(p, res)
    else:
        res = dataclasses.replace(
            res,
            converged=False,
            reason="the set of slack springs did not settle (a spring keeps switching "
            "between slack and taut)",
        )
    return res, p, [mod.CABLE_NAMES[c] for c in np.flatnonzero(slack)]
