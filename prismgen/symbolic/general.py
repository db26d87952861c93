"""The general formulation: any topology's statics as one law-generic residual.

Minimal coordinates and node kinematics come from prismgen.symbolic.derive; this module turns
them into the printed module: straight-line kinematics (sympy CSE) with first and second
derivatives, a fixed vectorized assembly (the chain rule through segment lengths) and an
unrolled scalar residual for the solver's hot path. See docs/formulation.md.

It implements the formulation interface of prismgen.symbolic.formulation (`FORMULATION`); it imports
the printer, never the runtime.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from prismgen.model.topology import Topology
from prismgen.symbolic.derive import SymbolicModel, build_model
from prismgen.symbolic.printer import _fmt_list, print_function


@dataclass
class KinematicSpec:
    """The expressions to print and where each value goes (flat array indices)."""

    exprs: list[sp.Expr]
    n_idx: list[int]  # value index -> flat index into N (n_points*3)
    j_idx: list[int]
    h_src: list[int]  # for H scatter: value index (duplicates for the mirrored half)
    h_idx: list[int]
    n_n: int
    n_j: int
    defs: list[tuple[sp.Symbol, sp.Expr]]  # intermediate symbols the exprs use, in order


def kinematic_spec(model: SymbolicModel) -> KinematicSpec:
    """Positions, Jacobians and Hessians of every point, with the chain rule through the
    plates' rotation matrices.

    A point is linear in its plate's rotation matrix R, and R is a rational function of the
    plate's three rotation coordinates: differentiating the composed expression with sympy
    is slow (quotients) and its trees are large. Instead each point is differentiated with
    R's nine entries as symbols, their first and second derivatives as further symbols
    (d/dq z = D1, d/dq D1 = D2); the printed code computes those once (`defs`) and the
    points from them.
    """
    nq = model.n_q
    q = model.q
    d1: dict[tuple[sp.Symbol, int], sp.Symbol] = {}
    d2: dict[tuple[sp.Symbol, int, int], sp.Symbol] = {}
    subs: dict[sp.Symbol, sp.Expr] = {}
    rot_of: dict[sp.Symbol, list[int]] = {}
    for rot in model.rotations:
        for z, e in zip(rot.placeholders, rot.exprs):
            subs[z] = e
            rot_of[z] = rot.coordinates
            for a in rot.coordinates:
                s1 = sp.Symbol(f"D1_{z.name}_{a}", real=True)
                d1[(z, a)] = s1
                ea = sp.diff(e, q[a])
                subs[s1] = ea
                for b in rot.coordinates:
                    if (z, min(a, b), max(a, b)) not in d2:
                        s2 = sp.Symbol(f"D2_{z.name}_{min(a, b)}_{max(a, b)}", real=True)
                        d2[(z, min(a, b), max(a, b))] = s2
                        subs[s2] = sp.diff(ea, q[b])
    d1_of = {s1: (z, a) for (z, a), s1 in d1.items()}

    def total(expr: sp.Expr, a: int) -> sp.Expr:
        """d expr / d q_a, through the placeholders."""
        out = sp.diff(expr, q[a])
        for sym in expr.free_symbols:
            if sym in rot_of and a in rot_of[sym]:
                out += sp.diff(expr, sym) * d1[(sym, a)]
            elif sym in d1_of:
                z, b = d1_of[sym]
                if a in rot_of[z]:
                    out += sp.diff(expr, sym) * d2[(z, min(a, b), max(a, b))]
        return out

    exprs: list[sp.Expr] = []
    n_idx: list[int] = []
    j_vals: list[tuple[sp.Expr, int]] = []
    h_vals: list[tuple[sp.Expr, list[int]]] = []
    for k, point in enumerate(model.points):
        local = point.local if point.local is not None else point.position
        for i in range(3):
            e = local[i]
            exprs.append(e)
            n_idx.append(k * 3 + i)
            for a_pos, a in enumerate(point.deps):
                da = total(e, a)
                if da == 0:
                    continue
                j_vals.append((da, (k * 3 + i) * nq + a))
                for b in point.deps[a_pos:]:
                    dab = total(da, b)
                    if dab == 0:
                        continue
                    base = (k * 3 + i) * nq * nq
                    targets = [base + a * nq + b]
                    if a != b:
                        targets.append(base + b * nq + a)
                    h_vals.append((dab, targets))
    defs = list(subs.items())  # R entries first, then their derivatives (in that order)
    n_n = len(exprs)
    j_idx = []
    for e, idx in j_vals:
        exprs.append(e)
        j_idx.append(idx)
    n_j = len(j_idx)
    h_src: list[int] = []
    h_idx: list[int] = []
    for e, targets in h_vals:
        exprs.append(e)
        for t in targets:
            h_src.append(len(exprs) - 1 - n_n - n_j)
            h_idx.append(t)
    return KinematicSpec(exprs, n_idx, j_idx, h_src, h_idx, n_n, n_j, defs)


ASSEMBLY = '''

NQ = len(COORDINATE_NAMES)
NB = len(CLOSURE_NAMES)
NC = len(CABLE_NAMES)
NP = len(POINT_NAMES)
NX = len(UNKNOWN_NAMES)
NI = len(INPUT_NAMES)
_N_IDX = numpy.array(N_IDX, dtype=numpy.intp)
_J_IDX = numpy.array(J_IDX, dtype=numpy.intp)
_H_IDX = numpy.array(H_IDX, dtype=numpy.intp)
_H_SRC = numpy.array(H_SRC, dtype=numpy.intp) + N_N + N_J
_SEG_A = numpy.array([s[0] for s in SEGMENTS] + [s[0] for s in CLOSURE_SEGMENTS], dtype=numpy.intp)
_SEG_B = numpy.array([s[1] for s in SEGMENTS] + [s[1] for s in CLOSURE_SEGMENTS], dtype=numpy.intp)
_NSC = len(SEGMENTS)
_SEG_CABLE = numpy.array(SEGMENT_CABLE, dtype=numpy.intp)
_CABLE_INC = numpy.zeros((NC, _NSC))
_CABLE_INC[_SEG_CABLE, numpy.arange(_NSC)] = 1.0
_CLOSURE_LEN = numpy.array(CLOSURE_LENGTHS, dtype=float)
_SEG_SIGN = numpy.zeros((NP, len(_SEG_A)))
_SEG_SIGN[_SEG_A, numpy.arange(len(_SEG_A))] += 1.0
_SEG_SIGN[_SEG_B, numpy.arange(len(_SEG_A))] -= 1.0
_MASS_MAP = numpy.zeros((NP, NI))
for _k, _entries in enumerate(POINT_MASS_MAP):
    for _j, _w in _entries:
        _MASS_MAP[_k, _j] += _w
_CP = 3 + len(NODE_NAMES) + NC_MASS_INPUTS  # first per-cable input
_CABLE_PARAM_IDX = _CP + 7 * numpy.arange(NC)
_NODE_POINTS = numpy.arange(len(NODE_NAMES))
_BATCH_CHUNK = 256


def _split(values):
    """Positions N, dense Jacobians J and the Hessian value list from the flat values."""
    lead = values.shape[:-1]
    n = values[..., :N_N].reshape(lead + (NP, 3))
    j = numpy.zeros(lead + (NP * 3 * NQ,))
    j[..., _J_IDX] = values[..., N_N : N_N + N_J]
    return n, j.reshape(lead + (NP, 3, NQ)), values[..., _H_SRC]


def _hessians_dense(hv):
    lead = hv.shape[:-1]
    h = numpy.zeros(lead + (NP * 3 * NQ * NQ,))
    h[..., _H_IDX] = hv
    return h.reshape(lead + (NP, 3, NQ, NQ))


def kinematics(q):
    """Point positions N (NP, 3), Jacobians J (NP, 3, NQ), Hessians H (NP, 3, NQ, NQ)."""
    n, j, hv = _split(numpy.array(_values(*numpy.asarray(q, dtype=float).tolist())))
    return n, j, _hessians_dense(hv)


def kinematics_batch(q):
    """kinematics for q of shape (B, NQ): arrays with a leading batch axis."""
    q = numpy.asarray(q, dtype=float)
    n, j, hv = _split(_values_batch(q.T).T)
    return n, j, _hessians_dense(hv)


def node_positions(q):
    """Node positions, shape (len(NODE_NAMES), 3), in m."""
    values = _positions(*numpy.asarray(q, dtype=float).tolist())
    return numpy.array(values).reshape(NP, 3)[: len(NODE_NAMES)]


def node_positions_batch(q):
    q = numpy.asarray(q, dtype=float)
    vals = _positions_batch(q.T).T
    return vals.reshape(q.shape[:1] + (NP, 3))[:, : len(NODE_NAMES)]


def _lengths(points):
    d = points[..., _SEG_A, :] - points[..., _SEG_B, :]
    seg = numpy.sqrt(numpy.einsum("...si,...si->...s", d, d))
    return seg[..., :_NSC] @ _CABLE_INC.T, seg[..., _NSC:] - _CLOSURE_LEN


def node_positions_and_cable_lengths(q):
    """(node_positions(q), cable_lengths(q)) from one kinematics evaluation."""
    pts = numpy.array(_positions(*numpy.asarray(q, dtype=float).tolist())).reshape(NP, 3)
    return pts[: len(NODE_NAMES)], _lengths(pts)[0]


def cable_lengths(q):
    """Length of every cable along its route, in m, order CABLE_NAMES."""
    pts = numpy.array(_positions(*numpy.asarray(q, dtype=float).tolist())).reshape(NP, 3)
    return _lengths(pts)[0]


def cable_lengths_batch(q):
    q = numpy.asarray(q, dtype=float)
    pts = _positions_batch(q.T).T.reshape(q.shape[:1] + (NP, 3))
    return _lengths(pts)[0]


def mrp_matrix(sigma):
    """Rotation matrices for modified Rodrigues parameters, shape (..., 3) -> (..., 3, 3)."""
    sigma = numpy.asarray(sigma, dtype=float)
    sx, sy, sz = sigma[..., 0], sigma[..., 1], sigma[..., 2]
    zero = numpy.zeros_like(sx)
    skew = numpy.stack(
        [
            numpy.stack([zero, -sz, sy], axis=-1),
            numpy.stack([sz, zero, -sx], axis=-1),
            numpy.stack([-sy, sx, zero], axis=-1),
        ],
        axis=-2,
    )
    ss = (sigma * sigma).sum(axis=-1)[..., None, None]
    return numpy.eye(3) + (8.0 * skew @ skew + 4.0 * (1.0 - ss) * skew) / (1.0 + ss) ** 2


def euler_xyz_of(rot):
    """x-y-z Euler angles (R = Rx Ry Rz) of rotation matrices (..., 3, 3), in rad."""
    rot = numpy.asarray(rot, dtype=float)
    b = numpy.arcsin(numpy.clip(rot[..., 0, 2], -1.0, 1.0))
    a = numpy.arctan2(-rot[..., 1, 2], rot[..., 2, 2])
    c = numpy.arctan2(-rot[..., 0, 1], rot[..., 0, 0])
    return numpy.stack([a, b, c], axis=-1)


def plate_pose(q):
    """Per free plate (PLATE_NAMES): x, y, z (m), phi_x, phi_y, phi_z (rad; x-y-z Euler
    angles derived from the plate's rotation parameters), shape (..., n, 6)."""
    q = numpy.asarray(q, dtype=float)
    if not PLATE_COORD_INDEX:
        return numpy.zeros(q.shape[:-1] + (0, 6))
    raw = numpy.stack([q[..., i : i + 6] for i in PLATE_COORD_INDEX], axis=-2)
    angles = euler_xyz_of(mrp_matrix(0.25 * raw[..., 3:]))
    return numpy.concatenate([raw[..., :3], angles], axis=-1)


plate_pose_batch = plate_pose

_H_ROW = _H_IDX // (NQ * NQ)  # flat point-component index of each Hessian entry
_H_AB = _H_IDX % (NQ * NQ)  # flat (a, b) index into the NQ x NQ block


def _assemble(x, p, values, jac_x, jac_p):
    """Residual and Jacobians; x, p, values may carry one leading batch axis."""
    N, J, hv = _split(values)
    batch = x.ndim == 2
    lead = x.shape[:-1]
    lam = x[..., NQ : NQ + NB]
    t = x[..., NQ + NB :]
    g = p[..., 0:3]
    mass = p @ _MASS_MAP.T  # (..., NP) mass lumped at each point
    cp = p[..., _CP:].reshape(lead + (NC, 7))
    wt, ws, wl, tt, kk, l0, ll = (cp[..., i] for i in range(7))
    d = N[..., _SEG_A, :] - N[..., _SEG_B, :]
    seg = numpy.sqrt(numpy.einsum("...si,...si->...s", d, d))
    e = d / seg[..., None]
    length = seg[..., :_NSC] @ _CABLE_INC.T
    gb = seg[..., _NSC:] - _CLOSURE_LEN
    # per-segment multiplier: the cable's tension or the closure bar's multiplier
    w = numpy.concatenate([t[..., _SEG_CABLE], lam], axis=-1)
    we = w[..., None] * e
    # generalized-force coefficient per point: signed segment pulls minus weight
    coef = numpy.einsum("ks,...si->...ki", _SEG_SIGN, we) - mass[..., None] * g[..., None, :]
    cflat = coef.reshape(lead + (NP * 3,))
    jflat = J.reshape(lead + (NP * 3, NQ))
    rq = numpy.einsum("...k,...kq->...q", cflat, jflat)
    rc = wt * (t - tt) + ws * (t - kk * (length - l0)) + wl * (length - ll)
    r = numpy.concatenate([rq, gb, rc], axis=-1)
    if not (jac_x or jac_p):
        return r
    G = J[..., _SEG_A, :, :] - J[..., _SEG_B, :, :]
    grad = numpy.einsum("...si,...siq->...sq", e, G)
    grad_len = numpy.einsum("cs,...sq->...cq", _CABLE_INC, grad[..., :_NSC, :])
    grad_clo = grad[..., _NSC:, :]
    out = [r]
    rows = numpy.arange(NC) + NQ + NB
    if jac_x:
        pg = G - e[..., :, None] * grad[..., None, :]
        gw = G * (w / seg)[..., None, None]
        weights = cflat[..., _H_ROW] * hv
        if batch:
            kqq = numpy.einsum("bsip,bsiq->bpq", gw, pg)
            b = x.shape[0]
            idx = (numpy.arange(b)[:, None] * (NQ * NQ) + _H_AB).ravel()
            kqq += numpy.bincount(idx, weights.ravel(), b * NQ * NQ).reshape(b, NQ, NQ)
        else:
            kqq = numpy.tensordot(gw, pg, axes=([0, 1], [0, 1]))
            kqq += numpy.bincount(_H_AB, weights, NQ * NQ).reshape(NQ, NQ)
        jx = numpy.zeros(lead + (NX, NX))
        jx[..., :NQ, :NQ] = kqq
        jx[..., :NQ, NQ : NQ + NB] = numpy.swapaxes(grad_clo, -1, -2)
        jx[..., :NQ, NQ + NB :] = numpy.swapaxes(grad_len, -1, -2)
        jx[..., NQ : NQ + NB, :NQ] = grad_clo
        jx[..., NQ + NB :, :NQ] = (wl - ws * kk)[..., None] * grad_len
        jx[..., rows, rows] = wt + ws
        out.append(jx)
    if jac_p:
        jp = numpy.zeros(lead + (NX, NI))
        if jac_p != "cables":
            # gravity columns: d rq / d g_i = -sum_k m_k J_k[i]
            jp[..., :NQ, 0:3] = -numpy.einsum("...k,...kiq->...qi", mass, J)
            # mass columns through the lumping map
            jg = -numpy.einsum("...kiq,...i->...qk", J, g)
            jp[..., :NQ, :] += jg @ _MASS_MAP
        base = _CABLE_PARAM_IDX
        jp[..., rows, base + 0] = t - tt
        jp[..., rows, base + 1] = t - kk * (length - l0)
        jp[..., rows, base + 2] = length - ll
        jp[..., rows, base + 3] = -wt
        jp[..., rows, base + 4] = -ws * (length - l0)
        jp[..., rows, base + 5] = ws * kk
        jp[..., rows, base + 6] = -wl
        out.append(jp)
    return tuple(out)


def _scalar_values(x):
    return numpy.array(_values(*x[:NQ].tolist()))


_SEG_A_N = _SEG_A[:_NSC]
_CP_END = _CP + 7 * NC


def _residual_numpy(x, p):
    """residual(x, p) in vectorized NumPy (tests compare the scalar residual with it)."""
    x = numpy.asarray(x, dtype=float)
    p = numpy.asarray(p, dtype=float)
    values = numpy.array(_values_nj(*x[:NQ].tolist()))
    n = values[:N_N].reshape(NP, 3)
    j = numpy.zeros(NP * 3 * NQ)
    j[_J_IDX] = values[N_N:]
    d = n[_SEG_A] - n[_SEG_B]
    seg = numpy.sqrt((d * d).sum(axis=1))
    t = x[NQ + NB :]
    w = numpy.concatenate((t[_SEG_CABLE], x[NQ : NQ + NB]))
    coef = _SEG_SIGN @ (d * (w / seg)[:, None]) - numpy.outer(_MASS_MAP @ p, p[0:3])
    rq = coef.reshape(-1) @ j.reshape(NP * 3, NQ)
    cp = p[_CP:_CP_END].reshape(NC, 7).T
    length = _CABLE_INC @ seg[:_NSC]
    rc = cp[0] * (t - cp[3]) + cp[1] * (t - cp[4] * (length - cp[5])) + cp[2] * (length - cp[6])
    return numpy.concatenate((rq, seg[_NSC:] - _CLOSURE_LEN, rc))


def residual_D_unknowns(x, p):
    """d residual / d x, shape (NX, NX)."""
    return _jacobians1(numpy.asarray(x, dtype=float), numpy.asarray(p, dtype=float), False)[1]


def residual_D_inputs(x, p):
    """d residual / d p, shape (NX, NI)."""
    return _jacobians1(numpy.asarray(x, dtype=float), numpy.asarray(p, dtype=float), True)[2]


_ROWS_C = numpy.arange(NC) + NQ + NB
_SEG_SIGN_T = numpy.ascontiguousarray(_SEG_SIGN.T)  # segment x point: +1 at a, -1 at b


def _jacobians1(x, p, jac_p):
    """_assemble for one configuration with fewer NumPy calls (the solver's hot path)."""
    values = _scalar_values(x)
    n = values[:N_N].reshape(NP, 3)
    jf = numpy.zeros(NP * 3 * NQ)
    jf[_J_IDX] = values[N_N : N_N + N_J]
    j3 = jf.reshape(NP, 3, NQ)
    t = x[NQ + NB :]
    g = p[0:3]
    mass = _MASS_MAP @ p
    wt, ws, wl, tt, kk, l0, ll = p[_CP:_CP_END].reshape(NC, 7).T
    d = _SEG_SIGN_T @ n
    seg = numpy.sqrt((d * d).sum(axis=1))
    e = d / seg[:, None]
    w = numpy.concatenate((t[_SEG_CABLE], x[NQ : NQ + NB]))
    cflat = (_SEG_SIGN @ (e * w[:, None]) - numpy.outer(mass, g)).reshape(-1)
    length = _CABLE_INC @ seg[:_NSC]
    rc = wt * (t - tt) + ws * (t - kk * (length - l0)) + wl * (length - ll)
    r = numpy.concatenate((cflat @ jf.reshape(NP * 3, NQ), seg[_NSC:] - _CLOSURE_LEN, rc))
    G = (_SEG_SIGN_T @ jf.reshape(NP, 3 * NQ)).reshape(-1, 3, NQ)  # J_a - J_b per segment
    grad = (e[:, :, None] * G).sum(axis=1)
    ratio = w / seg
    # sum over segments of (w / l) G^T (I - e e^T) G, then the point Hessians
    kqq = (G * ratio[:, None, None]).reshape(-1, NQ).T @ G.reshape(-1, NQ)
    kqq -= (grad * ratio[:, None]).T @ grad
    kqq += numpy.bincount(_H_AB, cflat[_H_ROW] * values[_H_SRC], NQ * NQ).reshape(NQ, NQ)
    grad_len = _CABLE_INC @ grad[:_NSC]
    grad_clo = grad[_NSC:]
    jx = numpy.zeros((NX, NX))
    jx[:NQ, :NQ] = kqq
    jx[:NQ, NQ : NQ + NB] = grad_clo.T
    jx[:NQ, NQ + NB :] = grad_len.T
    jx[NQ : NQ + NB, :NQ] = grad_clo
    jx[NQ + NB :, :NQ] = (wl - ws * kk)[:, None] * grad_len
    jx[_ROWS_C, _ROWS_C] = wt + ws
    if not jac_p:
        return r, jx
    jp = numpy.zeros((NX, NI))
    if jac_p != "cables":
        jp[:NQ, 0:3] = -numpy.tensordot(mass, j3, axes=(0, 0)).T
        jp[:NQ] -= numpy.tensordot(g, j3, axes=(0, 1)).T @ _MASS_MAP
    base = _CABLE_PARAM_IDX
    jp[_ROWS_C, base + 0] = t - tt
    jp[_ROWS_C, base + 1] = t - kk * (length - l0)
    jp[_ROWS_C, base + 2] = length - ll
    jp[_ROWS_C, base + 3] = -wt
    jp[_ROWS_C, base + 4] = -ws * (length - l0)
    jp[_ROWS_C, base + 5] = ws * kk
    jp[_ROWS_C, base + 6] = -wl
    return r, jx, jp


def residual_and_jacobians(x, p, inputs=False):
    """(residual, d/dx[, d/dp]) sharing one kinematics evaluation (what the solver calls).

    inputs="cables" fills only the per-cable input columns of d/dp (the rest stay zero).
    """
    return _jacobians1(numpy.asarray(x, dtype=float), numpy.asarray(p, dtype=float), inputs)


def _batched(fn_index, x, p, jac_x, jac_p):
    x = numpy.atleast_2d(numpy.asarray(x, dtype=float))
    p = numpy.broadcast_to(numpy.asarray(p, dtype=float), x.shape[:1] + (NI,))
    parts = []
    for s in range(0, x.shape[0], _BATCH_CHUNK):
        xs, ps = x[s : s + _BATCH_CHUNK], p[s : s + _BATCH_CHUNK]
        res = _assemble(xs, ps, _values_batch(xs[:, :NQ].T).T, jac_x, jac_p)
        parts.append(res if fn_index is None else res[fn_index])
    return numpy.concatenate(parts, axis=0)


def residual_batch(x, p):
    """residual for x of shape (B, NX); p of shape (NI,) or (B, NI)."""
    return _batched(None, x, p, False, False)


def residual_D_unknowns_batch(x, p):
    return _batched(1, x, p, True, False)


def residual_D_inputs_batch(x, p):
    return _batched(1, x, p, False, True)
'''


def scalar_residual_source(model: SymbolicModel, spec: KinematicSpec) -> str:
    """Straight-line float code for the residual of one configuration (the solver's hot path).

    The same equations as the vectorized assembly, unrolled over the topology's segments
    and the nonzero kinematic Jacobian entries: a dozen-odd NumPy calls per residual cost
    more than the arithmetic for robots of this size.
    """
    nq, nb, nc = model.n_q, len(model.closure_segments), len(model.cable_names)
    n_nodes = len(model.node_names)
    cp = 3 + n_nodes + len(model.topology.bars) + len(model.plate_names)
    n_vals = spec.n_n + spec.n_j
    segs = list(model.segments) + list(model.closure_segments)
    out = [
        "def residual(x, p):",
        '    """Equilibrium residual, shape (NX,): rows = generalized forces (NQ), closure (NB),',
        "    cables (NC). Unrolled scalar code; _residual_numpy is the same in NumPy.",
        '    """',
        "    xs = numpy.asarray(x, dtype=float).tolist()",
        "    ps = numpy.asarray(p, dtype=float).tolist()",
    ]
    names = [f"v{i}" for i in range(n_vals)]
    out.append("    try:")
    body_start = len(out)
    out.append(f"    ({', '.join(names)},) = _values_nj(*xs[:{nq}])")
    out.append("    g0, g1, g2 = ps[0], ps[1], ps[2]")
    for s, (a, b) in enumerate(segs):
        for i in range(3):
            out.append(f"    d{s}_{i} = v{3 * a + i} - v{3 * b + i}")
        out.append(f"    l{s} = math.sqrt(d{s}_0 * d{s}_0 + d{s}_1 * d{s}_1 + d{s}_2 * d{s}_2)")
        if s < len(model.segments):
            w = f"xs[{nq + nb + model.segment_cable[s]}]"
        else:
            w = f"xs[{nq + s - len(model.segments)}]"
        out.append(f"    f{s} = {w} / l{s}")
    # generalized-force coefficient of each point component that has Jacobian entries
    used = sorted({idx // nq for idx in spec.j_idx})
    for flat in used:
        k, i = divmod(flat, 3)
        terms = [f"f{s} * d{s}_{i}" for s, (a, _) in enumerate(segs) if a == k]
        terms += [f"-f{s} * d{s}_{i}" for s, (_, b) in enumerate(segs) if b == k]
        mass = [f"ps[{j}] * {w!r}" for j, w in model.point_mass_map[k]]
        if mass:
            terms.append(f"-({' + '.join(mass)}) * g{i}")
        expr = " + ".join(terms).replace("+ -", "- ") if terms else "0.0"
        out.append(f"    c{flat} = {expr}")
    rows = []
    for a in range(nq):
        terms = [
            f"c{idx // nq} * v{spec.n_n + j}" for j, idx in enumerate(spec.j_idx) if idx % nq == a
        ]
        rows.append(" + ".join(terms) if terms else "0.0")
    for b, length in enumerate(model.closure_lengths):
        rows.append(f"l{len(model.segments) + b} - {float(length)!r}")
    for c in range(nc):
        segs_c = [f"l{s}" for s, cc in enumerate(model.segment_cable) if cc == c]
        out.append(f"    L{c} = {' + '.join(segs_c) if segs_c else '0.0'}")
        base = cp + 7 * c
        t = f"xs[{nq + nb + c}]"
        rows.append(
            f"ps[{base}] * ({t} - ps[{base + 3}]) + ps[{base + 1}] * ({t} - ps[{base + 4}]"
            f" * (L{c} - ps[{base + 5}])) + ps[{base + 2}] * (L{c} - ps[{base + 6}])"
        )
    out.append("    return numpy.array([")
    out += [f"        {r}," for r in rows]
    out.append("    ])")
    out[body_start:] = ["    " + ln for ln in out[body_start:]]
    out += [
        "    except (ValueError, OverflowError, ZeroDivisionError):",
        "        # a zero-length segment or non-finite input: nan, as the NumPy form gives",
        "        return numpy.full(NX, numpy.nan)",
    ]
    return "\n".join(out) + "\n"


def render_body(topology: Topology, model: SymbolicModel | None = None) -> str:
    """The body of the generated module for the general formulation (codegen adds the banner)."""
    model = model or build_model(topology)
    spec = kinematic_spec(model)
    pos_exprs = spec.exprs[: spec.n_n]

    def func(name: str, exprs: list[sp.Expr], batch: bool) -> str:
        return print_function(name, model.q, exprs, batch, spec.defs)

    nodes_n = len(model.node_names)
    n_mass_inputs = len(topology.bars) + len(model.plate_names)
    consts = [
        f"COORDINATE_NAMES = {_fmt_list(model.coordinate_names)}",
        f"UNKNOWN_NAMES = {_fmt_list(model.unknown_names)}",
        f"INPUT_NAMES = {_fmt_list(model.input_names)}",
        f"NODE_NAMES = {_fmt_list(model.node_names)}",
        f"POINT_NAMES = {_fmt_list([p.name for p in model.points])}",
        f"CABLE_NAMES = {_fmt_list(model.cable_names)}",
        f"CLOSURE_NAMES = {_fmt_list(model.closure_names)}",
        f"PLATE_NAMES = {_fmt_list(model.plate_names)}",
        f"PLATE_COORD_INDEX = {_fmt_list([model.plate_coordinate_index[p] for p in model.plate_names])}",
        f"SEGMENTS = {_fmt_list(model.segments)}",
        f"SEGMENT_CABLE = {_fmt_list(model.segment_cable)}",
        f"CLOSURE_SEGMENTS = {_fmt_list(model.closure_segments)}",
        f"CLOSURE_LENGTHS = {_fmt_list(model.closure_lengths)}",
        f"POINT_MASS_MAP = {_fmt_list([tuple(m) for m in model.point_mass_map])}",
        f"NC_MASS_INPUTS = {n_mass_inputs}",
        f"N_N = {spec.n_n}",
        f"N_J = {spec.n_j}",
        f"N_IDX = {_fmt_list(spec.n_idx)}",
        f"J_IDX = {_fmt_list(spec.j_idx)}",
        f"H_IDX = {_fmt_list(spec.h_idx)}",
        f"H_SRC = {_fmt_list(spec.h_src)}",
    ]
    assert nodes_n == len(model.node_names)
    doc = _docstring(model)
    body = "\n".join(
        [
            doc,
            "import math",
            "",
            "import numpy",
            "",
            "\n".join(consts),
            "",
            "",
            func("_values", spec.exprs, False),
            "",
            func("_values_batch", spec.exprs, True),
            "",
            func("_positions", pos_exprs, False),
            "",
            func("_positions_batch", pos_exprs, True),
            "",
            func("_values_nj", spec.exprs[: spec.n_n + spec.n_j], False),
            ASSEMBLY,
            "",
            scalar_residual_source(model, spec),
        ]
    )
    return body


def _docstring(model: SymbolicModel) -> str:
    def block(title: str, names: list[str]) -> str:
        return f"{title}:\n" + "\n".join(f"    {i:3d}  {n}" for i, n in enumerate(names))

    return (
        '"""Generated statics of topology "'
        + model.topology.name
        + '" (general formulation).\n\n'
        + "Unknowns x = (coordinates, closure multipliers, cable tensions); inputs p as listed.\n"
        + "Functions: residual(x, p), residual_D_unknowns(x, p), residual_D_inputs(x, p),\n"
        + "node_positions(q), cable_lengths(q), plate_pose(q), kinematics(q), and *_batch forms\n"
        + "taking arrays with a leading axis of configurations.\n\n"
        + block("Unknowns", model.unknown_names)
        + "\n\n"
        + block("Inputs", model.input_names)
        + "\n\n"
        + block(
            "Residual rows",
            [f"force on {n}" for n in model.coordinate_names]
            + [f"closure {n}" for n in model.closure_names]
            + [f"law of cable {n}" for n in model.cable_names],
        )
        + '\n"""\n'
    )


class GeneralFormulation:
    """Formulation "general": every topology the format allows."""

    name = "general"
    sources = (
        "model/topology.py",
        "symbolic/derive.py",
        "symbolic/printer.py",
        "symbolic/general.py",
    )

    def render_body(self, topology: Topology) -> str:
        return render_body(topology)


FORMULATION = GeneralFormulation()
