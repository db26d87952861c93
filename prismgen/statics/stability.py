"""The reduced Hessian: stiffness on the tangent space of the constraints, and its modes.

An equilibrium is stable when the Hessian K of the Lagrangian, restricted to the motions
that keep the constraints (the null space Z of their Jacobian C), is positive definite:
Z^T K Z > 0. This module is the one place that computes it:

- `tangent_basis(c, n)`: Z, an orthonormal basis of the null space of C (SVD, rank
  relative to the largest singular value);
- `reduced_modes(k, c)` / `projected_modes(z, kz)`: eigenvalues (ascending) and modes
  (in the coordinates of K) of Z^T K Z;
- `module_stiffness(mod, x, p)`: K and C of a generated module at an equilibrium (closure
  bars and held cable lengths are the constraints; springs add k grad L grad L^T since their
  tension follows the length; tension-law cables add only t Hess L); `module_modes` the
  two together; the `_batch` forms for many configurations at once;
- `classify(eig)`: stable or not, with the tolerance every caller uses.

Callers: prismgen.statics.solver.stability and prismgen.statics.batch.stability_batch
(eigenvalues), prismgen.sim.dynamics (modes as node displacements) and form-finding
(its own node model's Hessian, projected here).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType

import numpy as np

from prismgen.symbolic.spec import layout_of

RANK_TOL = 1e-9  # singular values below this times max(1, the largest) count as zero
EIG_TOL = 1e-9  # eigenvalues within this times max(1, |largest|) of zero count as zero


@dataclass
class Modes:
    """Eigen-decomposition of a reduced Hessian Z^T K Z."""

    eigenvalues: np.ndarray  # ascending
    vectors: np.ndarray  # column k: mode k in the coordinates of K (Z times the eigenvector)
    basis: np.ndarray  # Z, orthonormal columns spanning the constraints' null space


def tangent_basis(c: np.ndarray, n: int) -> np.ndarray:
    """Orthonormal basis (n, d) of the null space of the (m, n) constraint Jacobian c."""
    if not c.shape[0]:
        return np.eye(n)
    _, s, vt = np.linalg.svd(c)
    rank = int(np.sum(s > RANK_TOL * max(1.0, s.max(initial=0.0))))
    return vt[rank:].T


def projected_modes(z: np.ndarray, kz: np.ndarray, vectors: bool = True) -> Modes:
    """Modes of Z^T K Z given Z and K Z (K applied to Z's columns only, when K is costly).
    With vectors=False only the eigenvalues (`Modes.vectors` has no columns)."""
    if z.shape[1] == 0:
        return Modes(np.zeros(0), np.zeros((z.shape[0], 0)), z)
    red = z.T @ kz
    red = 0.5 * (red + red.T)
    if not vectors:
        return Modes(np.linalg.eigvalsh(red), np.zeros((z.shape[0], 0)), z)
    eig, vec = np.linalg.eigh(red)
    return Modes(eig, z @ vec, z)


def reduced_modes(k: np.ndarray, c: np.ndarray, vectors: bool = True) -> Modes:
    """Modes of the symmetric part of k on the null space of c (see projected_modes)."""
    z = tangent_basis(c, k.shape[0])
    return projected_modes(z, k @ z, vectors)


def classify(eig: np.ndarray) -> tuple[bool, str]:
    """(stable, note) from ascending eigenvalues; no free motion counts as stable."""
    if eig.size == 0:
        return True, "fully constrained: no free motion"
    tol = EIG_TOL * max(1.0, float(np.abs(eig).max()))
    if abs(eig[0]) <= tol:
        return False, "a zero eigenvalue: a mechanism (first-order flexible) or a neutral direction"
    if eig[0] < 0:
        return False, "a negative eigenvalue: the equilibrium is unstable"
    return True, ""


def unstable_modes(eig: np.ndarray) -> np.ndarray:
    """Indices of the negative eigenvalues (beyond classify's tolerance)."""
    if eig.size == 0:
        return np.zeros(0, dtype=np.intp)
    return np.flatnonzero(eig < -EIG_TOL * max(1.0, float(np.abs(eig).max())))


# ------------------------------------------------------------ generated modules


def _law_terms(mod: ModuleType, jac: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per cable (..., NC): the stiffness dT/dL its law adds, and whether it holds its length
    (a constraint row, from the input layout).

    The stiffness is read off the cable rows of the Jacobian, whatever the law: a row
    r(t, L) has d/dt on its diagonal and (dr/dL) grad L in q, with grad L the cable's column
    of the force rows; along the law dT/dL = -(dr/dL)/(dr/dt)."""
    c0 = mod.NQ + mod.NB
    grad_len = jac[..., : mod.NQ, c0:]  # (..., NQ, NC): column c is grad L_c
    if jac.ndim == 2:  # one configuration: the solver's hot path, in fewer NumPy calls
        dr_dl_norm2 = (jac[c0:, : mod.NQ] * grad_len.T).sum(axis=1)  # (dr/dL) |grad L|^2
        norm2 = (grad_len * grad_len).sum(axis=0)
        dr_dt = jac.diagonal()[c0:]
    else:
        dr_dl_norm2 = np.einsum("...cq,...qc->...c", jac[..., c0:, : mod.NQ], grad_len)
        norm2 = np.einsum("...qc,...qc->...c", grad_len, grad_len)
        dr_dt = np.diagonal(jac[..., c0:, c0:], axis1=-2, axis2=-1)
    held = layout_of(mod).holds_length(p)
    free = ~held & (dr_dt != 0.0) & (norm2 > 0.0)
    stiffness = np.zeros(free.shape)
    stiffness[free] = -dr_dl_norm2[free] / (norm2[free] * dr_dt[free])
    return stiffness, held


def module_stiffness(
    mod: ModuleType, x: np.ndarray, p: np.ndarray, jac: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """(K, C) of a generated module at (x, p): K (NQ, NQ) the symmetrised stiffness, springs
    included; C the Jacobian of the closure-bar and held-length constraints in q."""
    nq, nb = mod.NQ, mod.NB
    if jac is None:
        jac = mod.residual_D_unknowns(x, p)
    stiffness, held = _law_terms(mod, jac, p)
    k = jac[:nq, :nq]
    k = 0.5 * (k + k.T)
    grad_len = jac[:nq, nq + nb :].T  # (NC, NQ)
    k = k + (grad_len.T * stiffness) @ grad_len
    c = np.vstack([jac[nq : nq + nb, :nq], grad_len[held]])
    return k, c


def module_eigenvalues(
    mod: ModuleType, x: np.ndarray, p: np.ndarray, jac: np.ndarray | None = None
) -> np.ndarray:
    """The reduced Hessian's eigenvalues only, ascending (module_modes(..., vectors=False)'s,
    in fewer steps: what every certified solve computes)."""
    k, c = module_stiffness(mod, x, p, jac)
    z = tangent_basis(c, k.shape[0])
    if not z.shape[1]:
        return np.zeros(0)
    return np.linalg.eigvalsh(z.T @ k @ z)


def module_modes(
    mod: ModuleType,
    x: np.ndarray,
    p: np.ndarray,
    jac: np.ndarray | None = None,
    vectors: bool = True,
) -> Modes:
    """Modes of a generated module's reduced Hessian at (x, p), in its coordinates q
    (eigenvalues only with vectors=False)."""
    return reduced_modes(*module_stiffness(mod, x, p, jac), vectors)


def module_stability_batch(
    mod: ModuleType, x: np.ndarray, p: np.ndarray, jac: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """`classify` and the smallest reduced-Hessian eigenvalue for each configuration:
    (stable mask (B,), smallest eigenvalue (B,)); inf where nothing moves, nan (unstable)
    where x is not finite.

    Rows sharing a pattern of held cables with full-rank constraints go through one stacked
    SVD and eigendecomposition; the others (rank-deficient) through `module_modes`."""
    x, p = np.atleast_2d(x), np.atleast_2d(p)
    b = x.shape[0]
    nq, nb = mod.NQ, mod.NB
    stable = np.zeros(b, dtype=bool)
    min_eig = np.full(b, np.nan)
    if b == 0:
        return stable, min_eig
    if jac is None:
        jac = mod.residual_D_unknowns_batch(x, p)
    finite = np.all(np.isfinite(jac.reshape(b, -1)), axis=1) & np.all(np.isfinite(x), axis=1)
    stiffness, held = _law_terms(mod, np.where(np.isfinite(jac), jac, 0.0), p)
    single = []
    for pattern in np.unique(held[finite], axis=0):
        rows = np.flatnonzero(finite & np.all(held == pattern, axis=1))
        jr = jac[rows]
        k = jr[:, :nq, :nq]
        k = 0.5 * (k + np.swapaxes(k, 1, 2))
        grad_len = np.swapaxes(jr[:, :nq, nq + nb :], 1, 2)  # (R, NC, NQ)
        ws_k = stiffness[rows]
        k = k + np.einsum("rcq,rc,rcs->rqs", grad_len, ws_k, grad_len)
        c = np.concatenate([jr[:, nq : nq + nb, :nq], grad_len[:, pattern, :]], axis=1)
        m = c.shape[1]
        if m:
            _u, s, vt = np.linalg.svd(c)
            full = s[:, -1] > RANK_TOL * np.maximum(1.0, s[:, 0])
            z = np.swapaxes(vt[:, m:, :], 1, 2)  # (R, NQ, NQ - m)
        else:
            full = np.ones(rows.size, dtype=bool)
            z = np.broadcast_to(np.eye(nq), (rows.size, nq, nq))
        if z.shape[2]:
            red = np.swapaxes(z, 1, 2) @ k @ z
            eig = np.linalg.eigvalsh(0.5 * (red + np.swapaxes(red, 1, 2)))
            scale = np.maximum(1.0, np.abs(eig).max(axis=1))
            stable[rows] = eig[:, 0] > EIG_TOL * scale
            min_eig[rows] = eig[:, 0]
        else:
            stable[rows], min_eig[rows] = True, np.inf
        single += rows[~full].tolist()
    single += np.flatnonzero(~finite & np.all(np.isfinite(x), axis=1)).tolist()
    for i in single:
        eig = module_modes(mod, x[i], p[i], vectors=False).eigenvalues
        stable[i] = classify(eig)[0]
        min_eig[i] = eig[0] if eig.size else np.inf
    return stable, min_eig
