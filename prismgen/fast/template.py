"""The topology-independent half of the compiled kernels (see prismgen.fast.kernels).

prismgen.fast.kernels writes one kernel file per generated module: the topology's tables and its
point kinematics (the generated `_values`, `_values_nj` and `_positions`, rewritten to
fill an array), the cable laws of prismgen.model.quantities.LAW_TABLE (`_cable_law`,
kernels.law_source), followed by the text of this file below the placeholder block. The
functions here are the assembly of prismgen.symbolic.runtime and the batched Newton step of
prismgen.statics.batch, written as loops over segments, Jacobian entries and configurations so
that numba compiles them to machine code. They are also plain Python: with the
placeholders replaced and `_jit` the identity they run uncompiled (tests do this).

Conventions as in the generated module: x = (q, closure multipliers, tensions),
p = inputs, v = the flat kinematics values (N_N positions, N_J Jacobian entries, then
the Hessian entries); residual rows are generalized forces, closures, cable laws.
"""

# ruff: noqa: N806
# ---- placeholders: prismgen.fast.kernels replaces everything from here to the end marker ----
import math

import numpy as np


def _jit(f):  # numba.njit(cache=True, error_model="numpy", nogil=True) in a kernel file
    return f


NQ = NB = NC = NP = NX = NI = N_N = N_J = NV = NSEG = NSC = NH = NM = MAXM = G0 = NL = 0
HELD_LAW = 0  # the length law's selector column
SELECTED = 0.5  # prismgen.symbolic.spec.SELECTED
LENGTH_ROW_SCALE = 1.0e3  # prismgen.statics.solver.LENGTH_ROW_SCALE
MAX_STEP = 0.25  # prismgen.statics.newton.MAX_STEP
ARMIJO = 1e-4  # prismgen.statics.newton.ARMIJO
J_ROW = J_COL = H_ROW = H_A = H_B = H_SRC = SEG_A = SEG_B = SEG_CABLE = np.zeros(0, np.intp)
SEL = VAL = np.zeros((0, 0), np.intp)  # per cable: its law selectors' and values' indices in p
SEG_PTR = SEG_COLS = MASS_K = MASS_I = np.zeros(0, np.intp)
MASS_W = CLOSURE_LEN = np.zeros(0)


def values_full(q, out):  # the generated _values: positions, Jacobians, Hessians
    pass


def values_nj(q, out):  # the generated _values_nj: positions and Jacobians
    pass


def positions(q, out):  # the generated _positions
    pass


def _cable_law_residual(p, c, t, L):  # prismgen.fast.kernels.law_source: sum_k w_k r_k
    return 0.0


def _cable_law(p, c, t, L):  # (r, dr/dt, dr/dL)
    return 0.0, 0.0, 0.0


def _cable_law_inputs(p, c, t, L, jp, row):  # cable c's columns of d r / d p into jp[row]
    pass


# ---- end of placeholders ----


@_jit
def _segment(v, s):
    """Segment s from the point positions in v: (3 a, 3 b, d = N_a - N_b, |d|)."""
    a3 = 3 * SEG_A[s]
    b3 = 3 * SEG_B[s]
    d0 = v[a3] - v[b3]
    d1 = v[a3 + 1] - v[b3 + 1]
    d2 = v[a3 + 2] - v[b3 + 2]
    return a3, b3, d0, d1, d2, math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)


@_jit
def _residual_from(x, p, v, r, coef, length):
    """Residual r (NX) from the kinematics values v; leaves the point forces in coef
    (NP*3, the generalized-force coefficients) and the cable lengths in length (NC)."""
    t0 = NQ + NB
    for k in range(NP * 3):
        coef[k] = 0.0
    for c in range(NC):
        length[c] = 0.0
    g0 = p[G0]
    g1 = p[G0 + 1]
    g2 = p[G0 + 2]
    for m in range(NM):  # weights: mass lumped at each point
        k3 = 3 * MASS_K[m]
        mk = MASS_W[m] * p[MASS_I[m]]
        coef[k3] -= mk * g0
        coef[k3 + 1] -= mk * g1
        coef[k3 + 2] -= mk * g2
    for s in range(NSEG):
        a3, b3, d0, d1, d2, ls = _segment(v, s)
        if s < NSC:
            c = SEG_CABLE[s]
            w = x[t0 + c]
            length[c] += ls
        else:
            w = x[NQ + s - NSC]
            r[NQ + s - NSC] = ls - CLOSURE_LEN[s - NSC]
        f = w / ls
        coef[a3] += f * d0
        coef[a3 + 1] += f * d1
        coef[a3 + 2] += f * d2
        coef[b3] -= f * d0
        coef[b3 + 1] -= f * d1
        coef[b3 + 2] -= f * d2
    for i in range(NQ):
        r[i] = 0.0
    for j in range(N_J):
        r[J_COL[j]] += coef[J_ROW[j]] * v[N_N + j]
    for c in range(NC):  # the cable laws (prismgen.model.quantities.LAW_TABLE)
        r[t0 + c] = _cable_law_residual(p, c, x[t0 + c], length[c])


@_jit
def _dense_j(v, j3):
    """The point Jacobians, dense: j3[3 k + i, q] = d N_k,i / d q."""
    for k in range(NP * 3):
        for q in range(NQ):
            j3[k, q] = 0.0
    for j in range(N_J):
        j3[J_ROW[j], J_COL[j]] = v[N_N + j]


@_jit
def _jacobian_from(x, p, v, r, jx, coef, length, j3, gl, gs, grad):
    """Residual r and d r / d x (jx, NX x NX) from the full kinematics values v."""
    _residual_from(x, p, v, r, coef, length)
    _dense_j(v, j3)
    t0 = NQ + NB
    for i in range(NX):
        for j in range(NX):
            jx[i, j] = 0.0
    for c in range(NC):
        for q in range(NQ):
            gl[c, q] = 0.0
    for s in range(NSEG):
        a3, b3, d0, d1, d2, ls = _segment(v, s)
        e0 = d0 / ls
        e1 = d1 / ls
        e2 = d2 / ls
        w = x[t0 + SEG_CABLE[s]] if s < NSC else x[NQ + s - NSC]
        ratio = w / ls
        lo = SEG_PTR[s]
        m = SEG_PTR[s + 1] - lo
        for c in range(m):  # G = J_a - J_b on the segment's columns, and e . G
            q = SEG_COLS[lo + c]
            ga = j3[a3, q] - j3[b3, q]
            gb = j3[a3 + 1, q] - j3[b3 + 1, q]
            gc = j3[a3 + 2, q] - j3[b3 + 2, q]
            gs[0, c] = ga
            gs[1, c] = gb
            gs[2, c] = gc
            grad[c] = e0 * ga + e1 * gb + e2 * gc
        # (w / l) G^T (I - e e^T) G
        for c1 in range(m):
            q1 = SEG_COLS[lo + c1]
            for c2 in range(m):
                q2 = SEG_COLS[lo + c2]
                jx[q1, q2] += ratio * (
                    gs[0, c1] * gs[0, c2]
                    + gs[1, c1] * gs[1, c2]
                    + gs[2, c1] * gs[2, c2]
                    - grad[c1] * grad[c2]
                )
        if s < NSC:
            cab = SEG_CABLE[s]
            for c in range(m):
                gl[cab, SEG_COLS[lo + c]] += grad[c]
        else:
            row = NQ + s - NSC
            for c in range(m):
                q = SEG_COLS[lo + c]
                jx[row, q] = grad[c]
                jx[q, row] = grad[c]
    for h in range(NH):  # point Hessians weighted by the point forces
        jx[H_A[h], H_B[h]] += coef[H_ROW[h]] * v[H_SRC[h]]
    for c in range(NC):
        row = t0 + c
        _r, slope_t, slope = _cable_law(p, c, x[row], length[c])
        for q in range(NQ):
            jx[q, row] = gl[c, q]
            jx[row, q] = slope * gl[c, q]
        jx[row, row] = slope_t


@_jit
def _inputs_from(x, p, length, j3, jp, cables_only):
    """d r / d p (jp, NX x NI) after _residual_from and _dense_j at (x, p).
    With cables_only only the per-cable input columns are filled (the rest stay zero)."""
    for i in range(NX):
        for j in range(NI):
            jp[i, j] = 0.0
    if not cables_only:
        g0 = p[G0]
        g1 = p[G0 + 1]
        g2 = p[G0 + 2]
        for m in range(NM):
            k3 = 3 * MASS_K[m]
            w = MASS_W[m]
            mk = w * p[MASS_I[m]]
            col = MASS_I[m]
            for q in range(NQ):
                a0 = j3[k3, q]
                a1 = j3[k3 + 1, q]
                a2 = j3[k3 + 2, q]
                jp[q, G0] -= mk * a0
                jp[q, G0 + 1] -= mk * a1
                jp[q, G0 + 2] -= mk * a2
                jp[q, col] -= w * (g0 * a0 + g1 * a1 + g2 * a2)
    t0 = NQ + NB
    for c in range(NC):  # selector columns: each law's residual; values: weighted partials
        row = t0 + c
        _cable_law_inputs(p, c, x[row], length[c], jp, row)


# --------------------------------------------------------------------------- one configuration
@_jit
def residual(x, p):
    """The equilibrium residual (NX,) at one configuration."""
    v = np.empty(N_N + N_J)
    values_nj(x, v)
    r = np.empty(NX)
    _residual_from(x, p, v, r, np.empty(NP * 3), np.empty(NC))
    return r


@_jit
def residual_and_jacobians(x, p, inputs):
    """(residual, d/dx, d/dp) at one configuration; inputs: 0 no d/dp (an empty array),
    1 all of it, 2 the per-cable columns only."""
    v = np.empty(NV)
    values_full(x, v)
    r = np.empty(NX)
    jx = np.empty((NX, NX))
    coef = np.empty(NP * 3)
    length = np.empty(NC)
    j3 = np.empty((NP * 3, NQ))
    _jacobian_from(
        x, p, v, r, jx, coef, length, j3, np.empty((NC, NQ)), np.empty((3, MAXM)), np.empty(MAXM)
    )
    if inputs == 0:
        return r, jx, np.empty((0, 0))
    jp = np.empty((NX, NI))
    _inputs_from(x, p, length, j3, jp, inputs == 2)
    return r, jx, jp


@_jit
def _cable_lengths_into(q, v, length):
    positions(q, v)
    for c in range(NC):
        length[c] = 0.0
    for s in range(NSC):
        length[SEG_CABLE[s]] += _segment(v, s)[5]


@_jit
def cable_lengths(q):
    length = np.empty(NC)
    _cable_lengths_into(q, np.empty(NP * 3), length)
    return length


# --------------------------------------------------------------------------- batches
@_jit
def residual_batch(X, P):
    B = X.shape[0]
    R = np.empty((B, NX))
    for b in range(B):
        v = np.empty(N_N + N_J)
        values_nj(X[b], v)
        _residual_from(X[b], P[b], v, R[b], np.empty(NP * 3), np.empty(NC))
    return R


@_jit
def jacobians_batch(X, P, inputs):
    """d r / d x (inputs 0) or d r / d p (inputs 1) for each configuration."""
    B = X.shape[0]
    out = np.empty((B, NX, NI if inputs else NX))
    for b in range(B):
        v = np.empty(NV)
        values_full(X[b], v)
        r = np.empty(NX)
        # written in place: an array assignment out[b] = jx would compile numba's shape
        # checks and their error messages (seconds)
        jx = np.empty((NX, NX)) if inputs else out[b]
        length = np.empty(NC)
        j3 = np.empty((NP * 3, NQ))
        _jacobian_from(
            X[b],
            P[b],
            v,
            r,
            jx,
            np.empty(NP * 3),
            length,
            j3,
            np.empty((NC, NQ)),
            np.empty((3, MAXM)),
            np.empty(MAXM),
        )
        if inputs:
            _inputs_from(X[b], P[b], length, j3, out[b], inputs == 2)
    return out


@_jit
def cable_lengths_batch(Q):
    B = Q.shape[0]
    out = np.empty((B, NC))
    for b in range(B):
        _cable_lengths_into(Q[b], np.empty(NP * 3), out[b])
    return out


# --------------------------------------------------------------------------- Newton
@_jit
def _lu_factor(a, piv):
    """LU with partial pivoting of a in place, in LAPACK getrf's layout (0-based pivots, as
    scipy.linalg.lu_factor returns them); False if a is singular."""
    n = a.shape[0]
    for k in range(n):
        pk = k
        big = abs(a[k, k])
        for i in range(k + 1, n):
            v = abs(a[i, k])
            if v > big:
                big = v
                pk = i
        piv[k] = pk
        if not big > 0.0 or not math.isfinite(big):
            return False
        if pk != k:
            for j in range(n):
                tmp = a[k, j]
                a[k, j] = a[pk, j]
                a[pk, j] = tmp
        inv = 1.0 / a[k, k]
        for i in range(k + 1, n):
            f = a[i, k] * inv
            a[i, k] = f
            if f != 0.0:
                for j in range(k + 1, n):
                    a[i, j] -= f * a[k, j]
    return True


@_jit
def _lu_apply(lu, piv, b):
    """Solve with getrf factors (lu, piv) in place on b."""
    n = b.shape[0]
    for i in range(n):
        j = piv[i]
        if j != i:
            tmp = b[i]
            b[i] = b[j]
            b[j] = tmp
    for i in range(n):
        s = b[i]
        for j in range(i):
            s -= lu[i, j] * b[j]
        b[i] = s
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= lu[i, j] * b[j]
        b[i] = s / lu[i, i]


@_jit
def _row_scale(p, scale):
    """prismgen.statics.solver.row_scale: closure and held-length rows read in mm."""
    for i in range(NX):
        scale[i] = 1.0
    for i in range(NQ, NQ + NB):
        scale[i] = LENGTH_ROW_SCALE
    for c in range(NC):
        if p[SEL[c, HELD_LAW]] > SELECTED:
            scale[NQ + NB + c] = LENGTH_ROW_SCALE


@_jit
def _scaled_residual(x, p, scale, vnj, r, coef, length):
    values_nj(x, vnj)
    _residual_from(x, p, vnj, r, coef, length)
    norm = 0.0
    merit = 0.0
    finite = True
    for i in range(NX):
        r[i] *= scale[i]
        a = abs(r[i])
        if a > norm:
            norm = a
        elif a != a:
            finite = False
        merit += r[i] * r[i]
    if not finite:  # nan, as NumPy's max gives
        norm = math.nan
    return norm, merit


@_jit
def _workspace(nx_total):
    """Work arrays for newton1 (allocated once per block of configurations)."""
    return (
        np.empty(NX),  # scale
        np.empty(N_N + N_J),  # vnj
        np.empty(NV),  # v
        np.empty(NX),  # r
        np.empty(NX),  # rt
        np.empty(NX),  # dx
        np.empty(nx_total),  # xt
        np.empty(NP * 3),  # coef
        np.empty(NC),  # length
        np.empty((NP * 3, NQ)),  # j3
        np.empty((NC, NQ)),  # gl
        np.empty((3, MAXM)),  # gs
        np.empty(MAXM),  # grad
    )


@_jit
def _step_cap(dx):
    """The largest step fraction <= 1 that keeps every coordinate's change within MAX_STEP
    (solver.SolverOptions.max_step: Newton walks to the equilibrium nearest its start)."""
    big = 0.0
    for i in range(NQ):
        a = abs(dx[i])
        if a > big:
            big = a
    if big > MAX_STEP:
        return MAX_STEP / big
    return 1.0


@_jit
def newton1(x, p, tol, max_iter, rate, lu, piv, have_lu, x_alt, work):
    """Newton at one configuration, in place on x, as prismgen.statics.batch.newton_batch_numpy:

    - a Newton step, capped at MAX_STEP in every coordinate, is halved (at most 11 times)
      until the scaled merit decreases; chord steps are capped the same way;
    - after a full step that cut the scaled residual to `rate` or less, and from a given
      factorization (have_lu: lu, piv of a nearby Jacobian), the next steps are chord
      steps with that factorization while each cuts the residual to `rate` or less; the
      first that does not is discarded and a Newton step is taken from the same point.

    With x_alt non-empty it starts from whichever of x and x_alt has the lower scaled
    residual (x when tied). lu (NX, NX), piv (NX) and work (_workspace) are this
    configuration's own work arrays. Returns the scaled residual's infinity norm
    (converged when below tol; nan when not finite or singular).
    """
    scale, vnj, v, r, rt, dx, xt, coef, length, j3, gl, gs, grad = work
    _row_scale(p, scale)
    for i in range(x.shape[0]):
        xt[i] = x[i]
    norm, merit = _scaled_residual(x, p, scale, vnj, r, coef, length)
    if x_alt.shape[0]:  # a second start: the one with the lower scaled residual
        na, ma = _scaled_residual(x_alt, p, scale, vnj, rt, coef, length)
        if na < norm:
            for i in range(NX):
                x[i] = x_alt[i]
                r[i] = rt[i]
            norm = na
            merit = ma
    for _it in range(max_iter):
        if not norm >= tol:
            break
        if have_lu:
            for i in range(NX):
                dx[i] = -r[i] / scale[i]
            _lu_apply(lu, piv, dx)
            cap = _step_cap(dx)
            for i in range(NX):
                xt[i] = x[i] + cap * dx[i]
            nt, mt = _scaled_residual(xt, p, scale, vnj, rt, coef, length)
            if nt <= rate * norm:
                for i in range(NX):
                    x[i] = xt[i]
                    r[i] = rt[i]
                norm = nt
                merit = mt
                continue
            have_lu = False
        values_full(x, v)
        _jacobian_from(x, p, v, rt, lu, coef, length, j3, gl, gs, grad)
        if not _lu_factor(lu, piv):
            return math.nan
        for i in range(NX):
            dx[i] = -r[i] / scale[i]
        _lu_apply(lu, piv, dx)
        alpha = _step_cap(dx)
        mt = math.nan
        nt = math.nan
        for _h in range(12):
            for i in range(NX):
                xt[i] = x[i] + alpha * dx[i]
            nt, mt = _scaled_residual(xt, p, scale, vnj, rt, coef, length)
            if math.isfinite(mt) and mt <= merit * (1.0 - ARMIJO * alpha):
                break
            alpha *= 0.5
        have_lu = alpha == 1.0 and nt <= rate * norm
        for i in range(NX):
            x[i] = xt[i]
            r[i] = rt[i]
        norm = nt
        merit = mt
    return norm


BLOCK = 32  # configurations per block of newton_batch (work arrays are per block)


@_jit
def newton_batch(X, P, tol, max_iter, rate, a_lu, a_piv, a_x, a_p, a_tan, cols, inv_span):
    """newton1 on every row of X (in place). With anchors (a_x.shape[0] > 0: equilibria
    a_x at inputs a_p, their factorized Jacobians a_lu, a_piv and tangents a_tan =
    dx/dp[:, cols]), each row takes the anchor nearest in the varying inputs cols (scaled
    by inv_span; the first of equals), starts with its factorization, and has a second
    start, its tangent predictor a_x + a_tan (P[b, cols] - a_p[cols]).
    Returns the scaled residual norms."""
    B = X.shape[0]
    n_anchor = a_x.shape[0]
    nv = cols.shape[0]
    seeded = n_anchor > 0
    norms = np.empty(B)
    n_blocks = (B + BLOCK - 1) // BLOCK
    for blk in range(n_blocks):
        work = _workspace(X.shape[1])
        lu = np.empty((NX, NX))
        piv = np.empty(NX, np.intp)
        x_alt = np.empty(NX if seeded else 0)
        for b in range(blk * BLOCK, min(B, (blk + 1) * BLOCK)):
            if seeded:
                best = 0
                best_d = math.inf
                for a in range(n_anchor):
                    d = 0.0
                    for j in range(nv):
                        u = (P[b, cols[j]] - a_p[a, cols[j]]) * inv_span[j]
                        d += u * u
                    if d < best_d:
                        best_d = d
                        best = a
                for i in range(NX):
                    piv[i] = a_piv[best, i]
                    for j in range(NX):
                        lu[i, j] = a_lu[best, i, j]
                for i in range(NX):
                    acc = 0.0
                    for j in range(nv):
                        acc += a_tan[best, i, j] * (P[b, cols[j]] - a_p[best, cols[j]])
                    x_alt[i] = a_x[best, i] + acc
            norms[b] = newton1(X[b], P[b], tol, max_iter, rate, lu, piv, seeded, x_alt, work)
    return norms


@_jit
def anchor_data(XA, PA, cols):
    """For equilibria XA at inputs PA: factorized Jacobians (lu, piv), whether each is
    regular, and tangents dx/dp[:, cols] = -J^-1 dr/dp[:, cols]."""
    M = XA.shape[0]
    nv = cols.shape[0]
    a_lu = np.empty((M, NX, NX))
    a_piv = np.empty((M, NX), np.intp)
    a_tan = np.empty((M, NX, nv))
    ok = np.empty(M, np.bool_)
    for a in range(M):
        # np.intp(1), not 1: a constant would compile residual_and_jacobians a second time
        r, jx, jp = residual_and_jacobians(XA[a], PA[a], np.intp(1))
        for i in range(NX):
            for j in range(NX):
                a_lu[a, i, j] = jx[i, j]
        ok[a] = _lu_factor(a_lu[a], a_piv[a])
        col = np.empty(NX)
        for j in range(nv):
            for i in range(NX):
                col[i] = -jp[i, cols[j]]
            if ok[a]:
                _lu_apply(a_lu[a], a_piv[a], col)
            for i in range(NX):
                a_tan[a, i, j] = col[i]
    return a_lu, a_piv, a_tan, ok
