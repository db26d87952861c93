"""Many equilibria at once with the batched generated code (`Robot.solve_batch`)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from prismgen import solver as S

if TYPE_CHECKING:
    from prismgen.api import Robot


def solve_batch(
    robot, p_batch: np.ndarray, x0: np.ndarray, tol: float | None = None, max_iter: int = 30
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Newton on many input vectors at once (batched generated code).

    Returns (x of shape (B, NX), converged mask, scaled residual inf-norms).
    Steps are damped per configuration by halving until the residual decreases.
    Springs that would push are solved as slack (as in `solve`); the mask of slack
    springs, shape (B, NC), is left in `robot.last_batch_slack`.
    """
    mod = robot.module
    p_batch = np.array(np.atleast_2d(p_batch), dtype=float)
    orig = p_batch.copy()
    b = p_batch.shape[0]
    x = np.broadcast_to(x0, (b, mod.NX)).copy()
    x, conv, norm = _newton_batch(robot, p_batch, x, tol, max_iter)
    # springs as a complementarity problem, as in solve: slack exactly when L <= L0
    w0 = orig[:, mod._CP :].reshape(b, mod.NC, 7)
    springs = w0[:, :, 1] > 0.5
    slack = np.zeros((b, mod.NC), dtype=bool)
    for _ in range(2 * mod.NC + 2 if springs.any() else 0):
        t = x[:, mod.NQ + mod.NB :]
        lengths = mod.cable_lengths_batch(x[:, : mod.NQ])
        make_slack = conv[:, None] & springs & ~slack & (t < -1e-9)
        make_taut = conv[:, None] & slack & (lengths > w0[:, :, 5] + 1e-10)
        change = make_slack | make_taut
        rows = np.flatnonzero(change.any(axis=1))
        if not rows.size:
            break
        for r, c in zip(*np.nonzero(change)):
            base = mod._CP + 7 * c
            if make_slack[r, c]:
                p_batch[r, base : base + 4] = (1.0, 0.0, 0.0, 0.0)
            else:
                p_batch[r, base : base + 7] = orig[r, base : base + 7]
        slack = (slack | make_slack) & ~make_taut
        xr, cr, nr = _newton_batch(robot, p_batch[rows], x[rows], tol, max_iter)
        x[rows], conv[rows], norm[rows] = xr, cr, nr
    robot.last_batch_slack = slack
    return x, conv, norm


def _newton_batch(robot: Robot, p_batch: np.ndarray, x: np.ndarray, tol, max_iter: int):
    mod = robot.module
    tol = tol or robot.options.tol
    x = x.copy()
    scale = np.stack([S.row_scale(mod, pb) for pb in p_batch[:1]])[0]
    with np.errstate(all="ignore"):
        r = mod.residual_batch(x, p_batch) * scale
        norm = np.max(np.abs(r), axis=1)
        for _ in range(max_iter):
            active = norm >= tol
            if not active.any():
                break
            xa, pa = x[active], p_batch[active]
            jac = mod.residual_D_unknowns_batch(xa, pa)
            dx = np.linalg.solve(jac, -(r[active] / scale)[..., None])[..., 0]
            alpha = np.ones(xa.shape[0])
            merit = np.sum(r[active] ** 2, axis=1)
            for _h in range(12):
                xt = xa + alpha[:, None] * dx
                rt = mod.residual_batch(xt, pa) * scale
                mt = np.sum(rt**2, axis=1)
                ok = np.isfinite(mt) & (mt <= merit * (1 - 1e-4 * alpha))
                if ok.all():
                    break
                alpha = np.where(ok, alpha, 0.5 * alpha)
            x[active] = xt
            r[active] = rt
            norm = np.max(np.abs(r), axis=1)
    return x, norm < tol, norm
