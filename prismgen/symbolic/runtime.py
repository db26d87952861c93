"""The runtime of a general-formulation module: everything that is not printed per topology.

A generated module (codegen/<topology>__general.py) holds its tables (names, segments,
the mass lumping, the Jacobian and Hessian index lists, `INPUT_LAYOUT`) and its printed
kinematics (`_values`, `_positions`, ... and the unrolled scalar `residual`). It ends with

    ASSEMBLY = GeneralAssembly(globals())

and binds its public functions to that object: the residual and its Jacobians in x and p
(scalar and batched), positions, cable lengths, plate poses. The assembly is the chain
rule through segment lengths: generalized forces sum_s w_s e_s . (J_a - J_b) minus the
weights, closure rows |d| - l, and the cable rows sum_k w_k r_k(t, L; values) over the
laws of prismgen.model.quantities.LAW_TABLE (`law_terms`): a law added to that table reaches
the residual, both Jacobians and the batched forms here, with no edit.

This module imports numpy and the model's rule book only (never sympy).
"""

from __future__ import annotations

import numpy

from prismgen.model.quantities import CABLE_QUANTITIES, LAW_TABLE, LAWS
from prismgen.model.rotations import euler_xyz_batch, mrp_matrix_batch
from prismgen.symbolic.spec import InputLayout

BATCH_CHUNK = 256  # configurations per block of a batched evaluation (bounds the memory)

_LAW_RECORDS = tuple(LAW_TABLE[name] for name in LAWS)
_NQTY = len(CABLE_QUANTITIES)


def _is_zero(v: object) -> bool:
    """A partial that is the constant 0 (skipped: no array operation for it)."""
    return isinstance(v, float | int) and v == 0


def law_terms(
    t: numpy.ndarray, length: numpy.ndarray, w: numpy.ndarray, v: numpy.ndarray, partials: bool
) -> tuple:
    """The cable-law rows and their partials, for any leading shape (...).

    t, length: (..., NC) tensions and lengths; w: (..., NC, n_laws) selectors; v:
    (..., NC, n_quantities) values. Returns (r, per_law, dr_dt, dr_dL, dr_dv) where
    r = sum_k w_k r_k, per_law[k] = r_k (= dr/dw_k), dr_dv[j] = dr / d value j; the
    partials are None unless `partials`. A partial may be a scalar (broadcast).
    """
    vals = [v[..., j] for j in range(_NQTY)]
    r = None
    per_law = []
    dt = dl = 0.0
    dv: list = [0.0] * _NQTY
    for k, rec in enumerate(_LAW_RECORDS):
        wk = w[..., k]
        rk = rec.residual(t, length, *vals)
        per_law.append(rk)
        r = wk * rk if r is None else r + wk * rk
        if partials:
            pt, pl, pv = rec.partials(t, length, *vals)
            if not _is_zero(pt):
                dt = dt + wk * pt
            if not _is_zero(pl):
                dl = dl + wk * pl
            for j, d in enumerate(pv):
                if not _is_zero(d):
                    dv[j] = dv[j] + wk * d
    if not partials:
        return r, per_law, None, None, None
    return r, per_law, dt, dl, dv


class GeneralAssembly:
    """The tables and functions of one general-formulation module, built from its globals.

    `namespace` must hold the printed tables (COORDINATE_NAMES, ..., H_SRC, INPUT_LAYOUT)
    and functions (_values, _values_batch, _positions, _positions_batch, _values_nj).
    """

    def __init__(self, namespace: dict) -> None:
        ns = namespace
        self.NQ = NQ = len(ns["COORDINATE_NAMES"])
        self.NB = len(ns["CLOSURE_NAMES"])
        self.NC = NC = len(ns["CABLE_NAMES"])
        self.NP = NP = len(ns["POINT_NAMES"])
        self.NX = len(ns["UNKNOWN_NAMES"])
        self.NI = NI = len(ns["INPUT_NAMES"])
        self.n_nodes = len(ns["NODE_NAMES"])
        self.N_N = N_N = ns["N_N"]
        self.N_J = N_J = ns["N_J"]
        self.layout = layout = InputLayout.from_literal(ns["INPUT_LAYOUT"])
        if layout.size != NI or layout.cables != tuple(ns["CABLE_NAMES"]):
            raise ValueError("INPUT_LAYOUT does not match INPUT_NAMES / CABLE_NAMES")
        self.plate_coord_index = tuple(ns["PLATE_COORD_INDEX"])
        self._values = ns["_values"]
        self._values_batch = ns["_values_batch"]
        self._positions = ns["_positions"]
        self._positions_batch = ns["_positions_batch"]
        self._values_nj = ns["_values_nj"]
        self.j_idx = numpy.array(ns["J_IDX"], dtype=numpy.intp)
        self.h_idx = numpy.array(ns["H_IDX"], dtype=numpy.intp)
        self.h_src = numpy.array(ns["H_SRC"], dtype=numpy.intp) + N_N + N_J
        segs, clos = ns["SEGMENTS"], ns["CLOSURE_SEGMENTS"]
        self.seg_a = numpy.array([s[0] for s in segs] + [s[0] for s in clos], dtype=numpy.intp)
        self.seg_b = numpy.array([s[1] for s in segs] + [s[1] for s in clos], dtype=numpy.intp)
        self.nsc = nsc = len(segs)
        self.seg_cable = numpy.array(ns["SEGMENT_CABLE"], dtype=numpy.intp)
        self.cable_inc = numpy.zeros((NC, nsc))
        self.cable_inc[self.seg_cable, numpy.arange(nsc)] = 1.0
        self.closure_len = numpy.array(ns["CLOSURE_LENGTHS"], dtype=float)
        nseg = len(self.seg_a)
        self.seg_sign = numpy.zeros((NP, nseg))
        self.seg_sign[self.seg_a, numpy.arange(nseg)] += 1.0
        self.seg_sign[self.seg_b, numpy.arange(nseg)] -= 1.0
        self.seg_sign_t = numpy.ascontiguousarray(self.seg_sign.T)
        self.point_mass_map = tuple(ns["POINT_MASS_MAP"])
        self.mass_map = numpy.zeros((NP, NI))
        for k, entries in enumerate(self.point_mass_map):
            for j, w in entries:
                self.mass_map[k, j] += w
        self.h_row = self.h_idx // (NQ * NQ)  # flat point-component index of each entry
        self.h_ab = self.h_idx % (NQ * NQ)  # flat (a, b) index into the NQ x NQ block
        self.rows_c = numpy.arange(NC) + NQ + self.NB
        self.rows_c_list = self.rows_c.tolist()
        self.gravity = layout.gravity
        self.sel = layout.selectors  # (NC, n_laws)
        self.val = layout.values  # (NC, n_quantities)
        self.law_residuals = tuple(rec.residual for rec in _LAW_RECORDS)  # the printed residual's
        # per cable: ((residual, partials, selector index) per law, value indices), for the
        # single-configuration forms, which loop in floats (fewer calls than NumPy's)
        self.cable_laws = tuple(
            (
                tuple(
                    (rec.residual, rec.partials, int(si))
                    for rec, si in zip(_LAW_RECORDS, self.sel[c], strict=True)
                ),
                tuple(int(i) for i in self.val[c]),
            )
            for c in range(NC)
        )

    # ------------------------------------------------------------------ kinematics
    def split(self, values: numpy.ndarray) -> tuple:
        """Positions N, dense Jacobians J and the Hessian value list from the flat values."""
        lead = values.shape[:-1]
        n = values[..., : self.N_N].reshape(lead + (self.NP, 3))
        j = numpy.zeros(lead + (self.NP * 3 * self.NQ,))
        j[..., self.j_idx] = values[..., self.N_N : self.N_N + self.N_J]
        return n, j.reshape(lead + (self.NP, 3, self.NQ)), values[..., self.h_src]

    def hessians_dense(self, hv: numpy.ndarray) -> numpy.ndarray:
        lead = hv.shape[:-1]
        h = numpy.zeros(lead + (self.NP * 3 * self.NQ * self.NQ,))
        h[..., self.h_idx] = hv
        return h.reshape(lead + (self.NP, 3, self.NQ, self.NQ))

    def kinematics(self, q):  # noqa: ANN001, ANN201
        """Point positions N (NP, 3), Jacobians J (NP, 3, NQ), Hessians H (NP, 3, NQ, NQ)."""
        n, j, hv = self.split(numpy.array(self._values(*numpy.asarray(q, dtype=float).tolist())))
        return n, j, self.hessians_dense(hv)

    def kinematics_batch(self, q):  # noqa: ANN001, ANN201
        """kinematics for q of shape (B, NQ): arrays with a leading batch axis."""
        q = numpy.asarray(q, dtype=float)
        n, j, hv = self.split(self._values_batch(q.T).T)
        return n, j, self.hessians_dense(hv)

    def points(self, q):  # noqa: ANN001, ANN201
        return numpy.array(self._positions(*numpy.asarray(q, dtype=float).tolist())).reshape(
            self.NP, 3
        )

    def points_batch(self, q):  # noqa: ANN001, ANN201
        q = numpy.asarray(q, dtype=float)
        return self._positions_batch(q.T).T.reshape(q.shape[:1] + (self.NP, 3))

    def node_positions(self, q):  # noqa: ANN001, ANN201
        """Node positions, shape (len(NODE_NAMES), 3), in m."""
        return self.points(q)[: self.n_nodes]

    def node_positions_batch(self, q):  # noqa: ANN001, ANN201
        return self.points_batch(q)[:, : self.n_nodes]

    def lengths(self, points: numpy.ndarray) -> tuple:
        """(cable lengths (..., NC), closure gaps |d| - l (..., NB)) of point positions."""
        d = points[..., self.seg_a, :] - points[..., self.seg_b, :]
        seg = numpy.sqrt(numpy.einsum("...si,...si->...s", d, d))
        return seg[..., : self.nsc] @ self.cable_inc.T, seg[..., self.nsc :] - self.closure_len

    def node_positions_and_cable_lengths(self, q):  # noqa: ANN001, ANN201
        """(node_positions(q), cable_lengths(q)) from one kinematics evaluation."""
        pts = self.points(q)
        return pts[: self.n_nodes], self.lengths(pts)[0]

    def cable_lengths(self, q):  # noqa: ANN001, ANN201
        """Length of every cable along its route, in m, order CABLE_NAMES."""
        return self.lengths(self.points(q))[0]

    def cable_lengths_batch(self, q):  # noqa: ANN001, ANN201
        return self.lengths(self.points_batch(q))[0]

    def plate_pose(self, q):  # noqa: ANN001, ANN201
        """Per free plate (PLATE_NAMES): x, y, z (m), phi_x, phi_y, phi_z (rad; x-y-z Euler
        angles derived from the plate's rotation parameters), shape (..., n, 6)."""
        q = numpy.asarray(q, dtype=float)
        if not self.plate_coord_index:
            return numpy.zeros(q.shape[:-1] + (0, 6))
        raw = numpy.stack([q[..., i : i + 6] for i in self.plate_coord_index], axis=-2)
        angles = euler_xyz_batch(mrp_matrix_batch(0.25 * raw[..., 3:]))
        return numpy.concatenate([raw[..., :3], angles], axis=-1)

    # ------------------------------------------------------------------ the cable laws
    def law_rows(self, t: numpy.ndarray, length: numpy.ndarray, p: numpy.ndarray):  # noqa: ANN201
        """The cable rows sum_k w_k r_k (..., NC) at tensions t and lengths `length`."""
        return law_terms(t, length, p[..., self.sel], p[..., self.val], False)[0]

    def _law_jacobians1(self, t, length, p, grad_len, jx, jp):  # noqa: ANN001, ANN202
        """_law_jacobians for one configuration, in floats."""
        ps = p.tolist()
        if jp is None:  # the Newton step's case: only the selected laws, no p-columns
            rc, dts, dls = [], [], []
            for tc, lc, (laws, vidx) in zip(t.tolist(), length.tolist(), self.cable_laws):
                r = dt = dl = 0.0
                vals = None
                for res, par, si in laws:
                    w = ps[si]
                    if w:
                        if vals is None:
                            vals = [ps[i] for i in vidx]
                        pt, pl, _ = par(tc, lc, *vals)
                        r += w * res(tc, lc, *vals)
                        dt += w * pt
                        dl += w * pl
                rc.append(r)
                dts.append(dt)
                dls.append(dl)
            rows_c = self.rows_c
            jx[rows_c, : self.NQ] = numpy.array(dls)[:, None] * grad_len
            jx[rows_c, rows_c] = dts
            return numpy.array(rc)
        rc, dts, dls = [], [], []
        cols: list[int] = []
        entries: list[float] = []
        rows: list[int] = []
        for row, tc, lc, (laws, vidx) in zip(
            self.rows_c_list, t.tolist(), length.tolist(), self.cable_laws
        ):
            vals = [ps[i] for i in vidx]
            r = dt = dl = 0.0
            dv = [0.0] * len(vidx)
            for res, par, si in laws:  # every law: its selector's column of d/dp is r_k
                w = ps[si]
                rk = res(tc, lc, *vals)
                pt, pl, pv = par(tc, lc, *vals)
                r += w * rk
                dt += w * pt
                dl += w * pl
                rows.append(row)
                cols.append(si)
                entries.append(rk)
                for j, d in enumerate(pv):
                    dv[j] += w * d
            rc.append(r)
            dts.append(dt)
            dls.append(dl)
            rows += [row] * len(vidx)
            cols += vidx
            entries += dv
        rows_c = self.rows_c
        jx[rows_c, : self.NQ] = numpy.array(dls)[:, None] * grad_len
        jx[rows_c, rows_c] = dts
        jp[rows, cols] = entries
        return numpy.array(rc)

    def _law_jacobians(self, t, length, p, grad_len, jx, jp):  # noqa: ANN001, ANN202
        """The cable rows r, and their columns of jx (t and q) and of jp (when not None)."""
        r, per_law, dt, dl, dv = law_terms(t, length, p[..., self.sel], p[..., self.val], True)
        rows = self.rows_c
        if jx is not None:
            jx[..., rows, : self.NQ] = numpy.asarray(dl)[..., None] * grad_len
            jx[..., rows, rows] = dt
        if jp is not None:
            for k in range(len(per_law)):
                jp[..., rows, self.sel[:, k]] = per_law[k]
            for j in range(_NQTY):
                jp[..., rows, self.val[:, j]] = dv[j]
        return r

    # ------------------------------------------------------------------ assembly
    def assemble(self, x, p, values, jac_x, jac_p):  # noqa: ANN001, ANN201
        """Residual and Jacobians; x, p, values may carry one leading batch axis."""
        NQ, NB, NX, NI = self.NQ, self.NB, self.NX, self.NI
        N, J, hv = self.split(values)
        batch = x.ndim == 2
        lead = x.shape[:-1]
        lam = x[..., NQ : NQ + NB]
        t = x[..., NQ + NB :]
        g = p[..., self.gravity]
        mass = p @ self.mass_map.T  # (..., NP) mass lumped at each point
        d = N[..., self.seg_a, :] - N[..., self.seg_b, :]
        seg = numpy.sqrt(numpy.einsum("...si,...si->...s", d, d))
        e = d / seg[..., None]
        length = seg[..., : self.nsc] @ self.cable_inc.T
        gb = seg[..., self.nsc :] - self.closure_len
        # per-segment multiplier: the cable's tension or the closure bar's multiplier
        w = numpy.concatenate([t[..., self.seg_cable], lam], axis=-1)
        we = w[..., None] * e
        # generalized-force coefficient per point: signed segment pulls minus weight
        coef = (
            numpy.einsum("ks,...si->...ki", self.seg_sign, we) - mass[..., None] * g[..., None, :]
        )
        cflat = coef.reshape(lead + (self.NP * 3,))
        jflat = J.reshape(lead + (self.NP * 3, NQ))
        rq = numpy.einsum("...k,...kq->...q", cflat, jflat)
        if not (jac_x or jac_p):
            return numpy.concatenate([rq, gb, self.law_rows(t, length, p)], axis=-1)
        G = J[..., self.seg_a, :, :] - J[..., self.seg_b, :, :]
        grad = numpy.einsum("...si,...siq->...sq", e, G)
        grad_len = numpy.einsum("cs,...sq->...cq", self.cable_inc, grad[..., : self.nsc, :])
        grad_clo = grad[..., self.nsc :, :]
        jx = jp = None
        if jac_x:
            pg = G - e[..., :, None] * grad[..., None, :]
            gw = G * (w / seg)[..., None, None]
            weights = cflat[..., self.h_row] * hv
            if batch:
                kqq = numpy.einsum("bsip,bsiq->bpq", gw, pg)
                b = x.shape[0]
                idx = (numpy.arange(b)[:, None] * (NQ * NQ) + self.h_ab).ravel()
                kqq += numpy.bincount(idx, weights.ravel(), b * NQ * NQ).reshape(b, NQ, NQ)
            else:
                kqq = numpy.tensordot(gw, pg, axes=([0, 1], [0, 1]))
                kqq += numpy.bincount(self.h_ab, weights, NQ * NQ).reshape(NQ, NQ)
            jx = numpy.zeros(lead + (NX, NX))
            jx[..., :NQ, :NQ] = kqq
            jx[..., :NQ, NQ : NQ + NB] = numpy.swapaxes(grad_clo, -1, -2)
            jx[..., :NQ, NQ + NB :] = numpy.swapaxes(grad_len, -1, -2)
            jx[..., NQ : NQ + NB, :NQ] = grad_clo
        if jac_p:
            jp = numpy.zeros(lead + (NX, NI))
            if jac_p != "cables":
                # gravity columns: d rq / d g_i = -sum_k m_k J_k[i]
                jp[..., :NQ, self.gravity] = -numpy.einsum("...k,...kiq->...qi", mass, J)
                # mass columns through the lumping map
                jg = -numpy.einsum("...kiq,...i->...qk", J, g)
                jp[..., :NQ, :] += jg @ self.mass_map
        rc = self._law_jacobians(t, length, p, grad_len, jx, jp)
        out = [numpy.concatenate([rq, gb, rc], axis=-1)]
        if jac_x:
            out.append(jx)
        if jac_p:
            out.append(jp)
        return tuple(out)

    def residual_numpy(self, x, p):  # noqa: ANN001, ANN201
        """residual(x, p) in vectorized NumPy (tests compare the scalar residual with it)."""
        NQ, NB, NP = self.NQ, self.NB, self.NP
        x = numpy.asarray(x, dtype=float)
        p = numpy.asarray(p, dtype=float)
        values = numpy.array(self._values_nj(*x[:NQ].tolist()))
        n = values[: self.N_N].reshape(NP, 3)
        j = numpy.zeros(NP * 3 * NQ)
        j[self.j_idx] = values[self.N_N :]
        d = n[self.seg_a] - n[self.seg_b]
        seg = numpy.sqrt((d * d).sum(axis=1))
        t = x[NQ + NB :]
        w = numpy.concatenate((t[self.seg_cable], x[NQ : NQ + NB]))
        coef = self.seg_sign @ (d * (w / seg)[:, None]) - numpy.outer(
            self.mass_map @ p, p[self.gravity]
        )
        rq = coef.reshape(-1) @ j.reshape(NP * 3, NQ)
        length = self.cable_inc @ seg[: self.nsc]
        rc = self.law_rows(t, length, p)
        return numpy.concatenate((rq, seg[self.nsc :] - self.closure_len, rc))

    def jacobians1(self, x, p, jac_p):  # noqa: ANN001, ANN201
        """assemble for one configuration with fewer NumPy calls (the solver's hot path)."""
        NQ, NB, NP, NX = self.NQ, self.NB, self.NP, self.NX
        N_N = self.N_N
        values = numpy.array(self._values(*x[:NQ].tolist()))
        n = values[:N_N].reshape(NP, 3)
        jf = numpy.zeros(NP * 3 * NQ)
        jf[self.j_idx] = values[N_N : N_N + self.N_J]
        t = x[NQ + NB :]
        g = p[self.gravity]
        mass = self.mass_map @ p
        d = self.seg_sign_t @ n
        seg = numpy.sqrt((d * d).sum(axis=1))
        e = d / seg[:, None]
        w = numpy.concatenate((t[self.seg_cable], x[NQ : NQ + NB]))
        cflat = (self.seg_sign @ (e * w[:, None]) - numpy.outer(mass, g)).reshape(-1)
        nsc = self.nsc
        length = self.cable_inc @ seg[:nsc]
        G = (self.seg_sign_t @ jf.reshape(NP, 3 * NQ)).reshape(-1, 3, NQ)  # J_a - J_b
        grad = (e[:, :, None] * G).sum(axis=1)
        ratio = w / seg
        # sum over segments of (w / l) G^T (I - e e^T) G, then the point Hessians
        kqq = (G * ratio[:, None, None]).reshape(-1, NQ).T @ G.reshape(-1, NQ)
        kqq -= (grad * ratio[:, None]).T @ grad
        kqq += numpy.bincount(self.h_ab, cflat[self.h_row] * values[self.h_src], NQ * NQ).reshape(
            NQ, NQ
        )
        grad_len = self.cable_inc @ grad[:nsc]
        grad_clo = grad[nsc:]
        jx = numpy.zeros((NX, NX))
        jx[:NQ, :NQ] = kqq
        jx[:NQ, NQ : NQ + NB] = grad_clo.T
        jx[:NQ, NQ + NB :] = grad_len.T
        jx[NQ : NQ + NB, :NQ] = grad_clo
        jp = None
        if jac_p:
            jp = numpy.zeros((NX, self.NI))
            if jac_p != "cables":
                j3 = jf.reshape(NP, 3, NQ)
                jp[:NQ, self.gravity] = -numpy.tensordot(mass, j3, axes=(0, 0)).T
                jp[:NQ] -= numpy.tensordot(g, j3, axes=(0, 1)).T @ self.mass_map
        rc = self._law_jacobians1(t, length, p, grad_len, jx, jp)
        r = numpy.concatenate((cflat @ jf.reshape(NP * 3, NQ), seg[nsc:] - self.closure_len, rc))
        return (r, jx) if not jac_p else (r, jx, jp)

    def residual_D_unknowns(self, x, p):  # noqa: ANN001, ANN201, N802
        """d residual / d x, shape (NX, NX)."""
        return self.jacobians1(numpy.asarray(x, dtype=float), numpy.asarray(p, dtype=float), False)[
            1
        ]

    def residual_D_inputs(self, x, p):  # noqa: ANN001, ANN201, N802
        """d residual / d p, shape (NX, NI)."""
        return self.jacobians1(numpy.asarray(x, dtype=float), numpy.asarray(p, dtype=float), True)[
            2
        ]

    def residual_and_jacobians(self, x, p, inputs=False):  # noqa: ANN001, ANN201
        """(residual, d/dx[, d/dp]) sharing one kinematics evaluation (what the solver calls).

        inputs="cables" fills only the per-cable input columns of d/dp (the rest stay zero).
        """
        return self.jacobians1(numpy.asarray(x, dtype=float), numpy.asarray(p, dtype=float), inputs)

    # ------------------------------------------------------------------ batches
    def batched(self, fn_index, x, p, jac_x, jac_p):  # noqa: ANN001, ANN201
        x = numpy.atleast_2d(numpy.asarray(x, dtype=float))
        p = numpy.broadcast_to(numpy.asarray(p, dtype=float), x.shape[:1] + (self.NI,))
        parts = []
        for s in range(0, x.shape[0], BATCH_CHUNK):
            xs, ps = x[s : s + BATCH_CHUNK], p[s : s + BATCH_CHUNK]
            res = self.assemble(xs, ps, self._values_batch(xs[:, : self.NQ].T).T, jac_x, jac_p)
            parts.append(res if fn_index is None else res[fn_index])
        return numpy.concatenate(parts, axis=0)

    def residual_batch(self, x, p):  # noqa: ANN001, ANN201
        """residual for x of shape (B, NX); p of shape (NI,) or (B, NI)."""
        return self.batched(None, x, p, False, False)

    def residual_D_unknowns_batch(self, x, p):  # noqa: ANN001, ANN201, N802
        return self.batched(1, x, p, True, False)

    def residual_D_inputs_batch(self, x, p):  # noqa: ANN001, ANN201, N802
        return self.batched(1, x, p, False, True)
