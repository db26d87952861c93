"""The slack rule of the statics core: a cable cannot push.

A cable under a law in SLACK_LAWS (a spring) whose tension would be negative is slack
instead: its tension is zero, exactly when it is no longer than its rest length. The
solvers treat this as a complementarity problem (`switches`: a spring that pushes is made
slack and the posture solved again; a slack spring stretched past its rest length is made
a spring again); form-finding's node model, which prescribes tensions directly, clamps
them (`cannot_push`). Both follow from the same rule and tolerances.
"""

from __future__ import annotations

import numpy as np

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
