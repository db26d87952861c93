"""Many equilibria at once with the batched generated code (`Robot.solve_batch`).

The functions take the statics model value (prismgen.statics.system.System).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from prismgen.errors import SolverInputError
from prismgen.statics import solver as S
from prismgen.statics.newton import converged, residual_norm, step_fraction, sufficient_decrease
from prismgen.statics.slack import switches
from prismgen.statics.system import System
from prismgen.symbolic.spec import layout_of

PREDICTOR_MIN_BATCH = 8
CHORD_RATE = 0.25  # a chord step must cut the scaled residual to this fraction or less
BATCH_FRICTION_REFUSAL = (
    "the batched solver has frictionless pulleys: with friction an equilibrium depends on the "
    "cables' history (which contacts stick, how much wire lies in each segment), which "
    "independent batch rows do not have; solve the rows in order with Robot.motion (prismgen "
    "motion) or one by one with Robot.solve, or give --friction 0"
)


def solve_batch(
    system: System,
    p_batch: np.ndarray,
    x0: np.ndarray,
    tol: float | None = None,
    max_iter: int = 30,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Newton on many input vectors at once (batched generated code).

    Returns (x of shape (B, NX), converged mask, scaled residual inf-norms).
    Steps are damped per configuration by halving until the residual decreases.
    With one start x0 for a batch of PREDICTOR_MIN_BATCH or more, some configurations
    (anchors) are solved first; their equilibria, tangents and factorized Jacobians seed
    the rest (`_anchored_batch`). Convergence is judged on the residual alone in every case.
    Springs that would push are solved as slack (as in `solve`); the mask of slack
    springs, shape (B, NC), is left in `system.last_batch_slack`.

    Friction at the pulleys is refused (SolverInputError): its equilibrium depends on each
    row's history (the cables' state), which a batch of independent rows does not have.
    """
    if system.topology.has_friction:
        raise SolverInputError(BATCH_FRICTION_REFUSAL)
    mod = system.module
    p_batch = np.array(np.atleast_2d(p_batch), dtype=float)
    orig = p_batch.copy()
    b = p_batch.shape[0]
    _compiled(mod, b)  # decides the backend for this batch (prismgen.fast.kernels, "auto")
    x0 = np.asarray(x0, dtype=float)
    if x0.ndim == 1 and b >= PREDICTOR_MIN_BATCH:
        x, conv, norm = _anchored_batch(system, p_batch, x0, tol, max_iter)
    else:
        x = np.broadcast_to(x0, (b, mod.NX)).copy()
        x, conv, norm = _newton_batch(system, p_batch, x, tol, max_iter)
    # springs as a complementarity problem, as in solve: slack exactly when L <= L0
    layout = layout_of(mod)
    springs = layout.has_law(orig, "spring")
    rest = layout.value(orig, "rest_length")
    slack = np.zeros((b, mod.NC), dtype=bool)
    for _ in range(2 * mod.NC + 2 if springs.any() else 0):
        t = x[:, mod.NQ + mod.NB :]
        lengths = mod.cable_lengths_batch(x[:, : mod.NQ])
        make_slack, make_taut = switches(springs, slack, t, lengths, rest)
        make_slack &= conv[:, None]
        make_taut &= conv[:, None]
        change = make_slack | make_taut
        rows = np.flatnonzero(change.any(axis=1))
        if not rows.size:
            break
        for r, c in zip(*np.nonzero(change)):
            if make_slack[r, c]:  # a slack spring: zero tension
                layout.set_tension(p_batch[r], c, 0.0)
            else:
                layout.copy_cable(p_batch[r], orig[r], c)
        slack = (slack | make_slack) & ~make_taut
        xr, cr, nr = _newton_batch(system, p_batch[rows], x[rows], tol, max_iter)
        x[rows], conv[rows], norm[rows] = xr, cr, nr
    system.last_batch_slack = slack
    return x, conv, norm


def _newton_batch(
    system: System, p_batch: np.ndarray, x: np.ndarray, tol, max_iter: int, anchors=None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    mod = system.module
    tol = tol or system.options.tol
    if _compiled(mod, x.shape[0]):  # compiled kernels (prismgen.fast.kernels): the same iteration
        x, norm = mod.newton_batch(x, p_batch, tol, max_iter, CHORD_RATE, anchors)
        return x, converged(norm, tol), norm
    return newton_batch_numpy(getattr(mod, "reference", mod), p_batch, x, tol, max_iter, anchors)


def _compiled(mod, rows: int) -> bool:  # noqa: ANN001
    """Whether a batch of `rows` runs on compiled kernels (prismgen.fast.kernels's view decides)."""
    decide = getattr(mod, "compiled_for", None)
    return bool(decide is not None and decide(rows))


ANCHOR_EVERY = 32  # one anchor per this many configurations of a batch from one start
MAX_ANCHORS = 256


@dataclass
class Anchors:
    """Solved configurations of a batch that seed the others (see _anchored_batch)."""

    x: np.ndarray  # (M, NX) equilibria
    p: np.ndarray  # (M, NI) their inputs
    lu: np.ndarray  # (M, NX, NX) factorized Jacobians (LAPACK getrf layout)
    piv: np.ndarray  # (M, NX) their pivots (0-based)
    tangent: np.ndarray  # (M, NX, d) dx/dp on the varying inputs
    cols: np.ndarray  # (d,) the inputs that vary across the batch
    inv_span: np.ndarray  # (d,) 1 / their range (0 where constant): the distance's scale

    def nearest(self, p_batch: np.ndarray) -> np.ndarray:
        """Index of each row's nearest anchor in the scaled varying inputs (first of equals)."""
        out = np.empty(p_batch.shape[0], dtype=np.intp)
        for s in range(0, p_batch.shape[0], NUMPY_CHUNK):
            u = (p_batch[s : s + NUMPY_CHUNK, None, self.cols] - self.p[None, :, self.cols]) * (
                self.inv_span
            )
            out[s : s + NUMPY_CHUNK] = np.argmin((u * u).sum(axis=2), axis=1)
        return out


def _anchors(system: System, p_batch: np.ndarray, x: np.ndarray, tol, max_iter: int):
    """Anchors for a batch from one start: rows spread evenly through the batch (one per
    ANCHOR_EVERY, at most MAX_ANCHORS, the first row always), solved by Newton from the
    start, with their factorized Jacobians and tangents; None if none converged."""
    mod = system.module
    b = p_batch.shape[0]
    m = min(MAX_ANCHORS, max(1, b // ANCHOR_EVERY))
    idx = np.unique(np.linspace(0, b - 1, m).round().astype(np.intp))
    xa, ca, _na = _newton_batch(system, p_batch[idx], x[idx], tol, max_iter)
    cols = np.flatnonzero(np.any(p_batch != p_batch[0], axis=0))
    span = np.ptp(p_batch[:, cols], axis=0)
    inv_span = np.where(span > 0, 1.0 / np.where(span > 0, span, 1.0), 0.0)
    xa, pa = np.ascontiguousarray(xa[ca]), np.ascontiguousarray(p_batch[idx][ca])
    if not xa.shape[0]:
        return None
    kernels = mod.get_kernels() if _compiled(mod, x.shape[0]) else None
    mod = getattr(mod, "reference", mod) if kernels is None else mod
    with np.errstate(all="ignore"):
        if kernels is not None:  # compiled: no LAPACK (its threads would contend with numba's)
            lu, piv, tangent, ok = kernels.anchor_data(xa, pa, cols)
        else:
            lu = np.empty((xa.shape[0], mod.NX, mod.NX))
            piv = np.empty((xa.shape[0], mod.NX), dtype=np.intp)
            tangent = np.empty((xa.shape[0], mod.NX, cols.size))
            ok = np.zeros(xa.shape[0], dtype=bool)
            for a in range(xa.shape[0]):
                _r, jx, jp = mod.residual_and_jacobians(xa[a], pa[a], True)
                if not np.all(np.isfinite(jx)):
                    continue
                lu[a], piv[a] = scipy.linalg.lu_factor(jx, check_finite=False)
                ok[a] = bool(np.all(np.diag(lu[a]) != 0.0))
                if ok[a]:
                    tangent[a] = -scipy.linalg.lu_solve((lu[a], piv[a]), jp[:, cols])
    if not ok.any():
        return None
    return Anchors(xa[ok], pa[ok], lu[ok], piv[ok], tangent[ok], cols, inv_span)


def _anchored_batch(system: System, p_batch: np.ndarray, x0: np.ndarray, tol, max_iter: int):
    """A batch from one start: anchors (`_anchors`) are solved first; every configuration
    then starts from its nearest anchor's tangent predictor x_a + dx/dp (p - p_a) where
    that has a lower residual than x0, with the anchor's factorized Jacobian for its
    first (chord) steps. Without anchors, plain Newton from x0 for all."""
    mod = system.module
    tol = tol or system.options.tol
    x = np.broadcast_to(x0, (p_batch.shape[0], mod.NX)).copy()
    anchors = _anchors(system, p_batch, x, tol, max_iter)
    return _newton_batch(system, p_batch, x, tol, max_iter, anchors)


NUMPY_CHUNK = 1024  # rows per block in the NumPy iteration (it keeps an NX x NX matrix per row)


def newton_batch_numpy(
    mod, p_batch: np.ndarray, x: np.ndarray, tol: float, max_iter: int, anchors=None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The NumPy batched Newton iteration, the reference for the compiled kernels
    (prismgen/fast/template.py, newton1 and newton_batch), row by row the same steps:

    - with `anchors`, a row starts from its nearest anchor's tangent predictor where that
      has a lower scaled residual than its x, and from the anchor's factorization;
    - a Newton step, capped at statics.newton.MAX_STEP in every coordinate (the scalar
      solver's rules, statics.newton), is halved (at most 11 times) until the scaled merit
      decreases by the Armijo rule; chord steps are capped too;
    - after a full step that cut a row's scaled residual to CHORD_RATE or less (and from
      an anchor's factorization), the next steps are chord steps with that factorization
      while each cuts the residual to CHORD_RATE or less; the first that does not is
      discarded for a Newton step from the same point.
    """
    x = np.array(x, dtype=float)
    conv = np.zeros(x.shape[0], dtype=bool)
    norm = np.zeros(x.shape[0])
    best = anchor_inv = None
    if anchors is not None:
        best = anchors.nearest(p_batch)
        eye = np.eye(mod.NX)
        anchor_inv = np.stack(
            [scipy.linalg.lu_solve((lu, pv), eye) for lu, pv in zip(anchors.lu, anchors.piv)]
        )
    for s in range(0, x.shape[0], NUMPY_CHUNK):
        rows = slice(s, s + NUMPY_CHUNK)
        seed = None
        if anchors is not None:
            a = best[rows]
            dp = p_batch[rows][:, anchors.cols] - anchors.p[a][:, anchors.cols]
            pred = anchors.x[a] + np.einsum("bij,bj->bi", anchors.tangent[a], dp)
            seed = (anchor_inv[a], pred)
        x[rows], conv[rows], norm[rows] = _newton_block(
            mod, p_batch[rows], x[rows], tol, max_iter, seed
        )
    return x, conv, norm


def _newton_block(mod, p_batch, x, tol, max_iter, seed):  # noqa: ANN001, ANN202
    b = x.shape[0]
    scale = S.row_scale(mod, p_batch)
    inv = np.empty((b, mod.NX, mod.NX))
    have = np.zeros(b, dtype=bool)
    with np.errstate(all="ignore"):
        r = mod.residual_batch(x, p_batch) * scale
        norm = residual_norm(r)
        merit = np.sum(r**2, axis=1)
        if seed is not None:  # (row inverses, predicted starts) from the anchors
            inv[:], pred = seed
            have[:] = True
            rp = mod.residual_batch(pred, p_batch) * scale
            np_ = residual_norm(rp)
            better = np_ < norm  # (nan never is)
            x[better], r[better], norm[better] = pred[better], rp[better], np_[better]
            merit[better] = np.sum(rp[better] ** 2, axis=1)
        for _ in range(max_iter):
            active = ~(converged(norm, tol) | np.isnan(norm))  # a nan row stops where it is
            if not active.any():
                break
            newton = active & ~have
            ch = np.flatnonzero(active & have)
            if ch.size:  # chord steps
                dx = -np.einsum("bij,bj->bi", inv[ch], r[ch] / scale[ch])
                xt = x[ch] + step_fraction(dx[:, : mod.NQ])[:, None] * dx
                rt = mod.residual_batch(xt, p_batch[ch]) * scale[ch]
                nt = residual_norm(rt)
                ok = nt <= CHORD_RATE * norm[ch]
                u = ch[ok]
                x[u], r[u], norm[u], merit[u] = xt[ok], rt[ok], nt[ok], np.sum(rt[ok] ** 2, axis=1)
                have[ch[~ok]] = False
                newton[ch[~ok]] = True
            rows = np.flatnonzero(newton)
            if not rows.size:
                continue
            jac = mod.residual_D_unknowns_batch(x[rows], p_batch[rows])
            inv_rows, singular = _inverses(jac)
            dx = -np.einsum("bij,bj->bi", inv_rows, r[rows] / scale[rows])
            alpha = step_fraction(dx[:, : mod.NQ])
            xa, pa, sa, ma = x[rows], p_batch[rows], scale[rows], merit[rows]
            for _h in range(12):
                xt = xa + alpha[:, None] * dx
                rt = mod.residual_batch(xt, pa) * sa
                mt = np.sum(rt**2, axis=1)
                ok = sufficient_decrease(mt, ma, alpha)
                if ok.all():
                    break
                alpha = np.where(ok, alpha, 0.5 * alpha)
            nt = residual_norm(rt)
            xt[singular], nt[singular] = xa[singular], np.nan  # a singular row stops where it is
            have[rows] = (alpha == 1.0) & (nt <= CHORD_RATE * norm[rows])
            inv[rows] = inv_rows
            x[rows], r[rows], norm[rows], merit[rows] = xt, rt, nt, mt
    return x, converged(norm, tol), norm


def _inverses(jac: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverses of a stack of matrices, and which were singular (their inverse is nan)."""
    try:
        return np.linalg.inv(jac), np.zeros(jac.shape[0], dtype=bool)
    except np.linalg.LinAlgError:
        out = np.full_like(jac, np.nan)
        singular = np.ones(jac.shape[0], dtype=bool)
        for i, m in enumerate(jac):
            try:
                out[i] = np.linalg.inv(m)
                singular[i] = False
            except np.linalg.LinAlgError:
                pass
        return out, singular
