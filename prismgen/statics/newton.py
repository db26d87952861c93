"""The Newton step logic every Newton iteration of prismgen shares.

The scalar solver (prismgen.statics.solver.newton), the batched one
(prismgen.statics.batch.newton_batch_numpy) and form-finding's KKT Newton
(prismgen.formfind.finder.newton_kkt) take these from here:

- the residual is judged in the infinity norm of its scaled rows (`residual_norm`), and an
  iteration has converged when that is below the tolerance (`converged`);
- a step is capped so that no coordinate moves more than `max_step` (`step_fraction`, the
  largest fraction <= 1 of the step that does: Newton walks to the equilibrium nearest its
  guess instead of jumping basins);
- a trial point is accepted when its merit decreased by the Armijo fraction of the step
  taken (`sufficient_decrease`); otherwise the step is halved.

Every function works on one iterate (floats, 1-D arrays) and on a batch (the last axis is
the vector; the result has one entry per row). The compiled kernels (prismgen/fast/template.py)
implement the same rules in numba.
"""

from __future__ import annotations

import math

import numpy as np

MAX_STEP = 0.25  # largest Newton step, infinity norm of dx (rad, m, N are all O(1) here)
ARMIJO = 1e-4  # sufficient decrease: merit <= (1 - ARMIJO * alpha) * merit before


def residual_norm(f: np.ndarray) -> float | np.ndarray:
    """Infinity norm of scaled residuals over the last axis (nan or inf when an entry is
    not finite)."""
    if f.ndim == 1:  # one iterate: the cheapest route (every Newton iteration takes it)
        return float(np.abs(f).max()) if f.size else 0.0
    return np.abs(f).max(axis=-1, initial=0.0)


def converged(norm: float | np.ndarray, tol: float) -> bool | np.ndarray:
    """The convergence test on `residual_norm` (False for nan)."""
    return norm < tol


def step_fraction(dx: np.ndarray, max_step: float = MAX_STEP) -> float | np.ndarray:
    """The largest fraction <= 1 of each step dx (last axis) keeping every entry within
    max_step (1 for an empty or non-finite step: the caller's merit test rejects it)."""
    if dx.ndim == 1:
        big = float(np.abs(dx).max()) if dx.size else 0.0
        return max_step / big if big > max_step else 1.0
    big = np.abs(dx).max(axis=-1) if dx.shape[-1] else np.zeros(dx.shape[:-1])
    with np.errstate(all="ignore"):
        return np.where(big > max_step, max_step / big, 1.0)


def sufficient_decrease(
    new: float | np.ndarray, old: float | np.ndarray, alpha: float | np.ndarray
) -> bool | np.ndarray:
    """The acceptance rule: the merit fell by the Armijo fraction of the step fraction
    alpha taken (never for a nan or infinite merit)."""
    ok = new <= (1.0 - ARMIJO * alpha) * old
    if isinstance(ok, np.ndarray):
        return ok & np.isfinite(new)
    return bool(ok) and math.isfinite(new)
