"""The friction band: the extremes of a posture over every equilibrium friction allows.

For given inputs, friction at the pulleys allows a set of equilibria (any cable state whose
contacts all sit inside their bands). `band_extreme` minimises an objective of the posture
over that set: the balance and law rows of prismgen.statics.friction as equalities, both
slip directions' g <= 0 at every contact as inequalities, the segment tensions free. The
frictionless equilibrium of the same inputs is inside the set (equal tensions), and SLSQP
starts there. Each answer is re-checked by the balance certificate.

Imported only when a band is asked for (scipy.optimize costs about 0.26 s at start-up).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize

from prismgen.model.friction import contact_terms
from prismgen.model.rotations import euler_of_rotation_parameters
from prismgen.statics.friction import (
    FrictionPlan,
    Problem,
    certify_posture,
    contact_vectors,
    geometry,
)

BAND_BALANCE_TOL = 1e-6  # a band extreme's balance rows (scaled: N, N m, mm)
BAND_EXCESS_RTOL = 1e-6  # and its contacts' band excess, relative to the load


@dataclass
class BandPoint:
    """One extreme of the friction band: the equilibrium (module x, extra tensions) that
    minimises an objective among those friction allows, and whether it was found."""

    value: float
    x: np.ndarray
    extra: np.ndarray
    converged: bool
    reason: str
    max_equation_residual: float  # the scaled balance/law rows at the answer
    max_band_excess_n: float  # the worst contact's excess (<= ~0: inside its band)
    certificate: object = None  # the balance certificate of the answer (segment tensions)
    iterations: int = 0  # SLSQP's


def _band_rows(system, plan: FrictionPlan, xf: np.ndarray):  # noqa: ANN001, ANN202
    """Both slip directions' g at every contact (<= 0 inside the band) and d g / d xf."""
    mod = system.module
    nq, nx, nb = plan.nq, plan.nx, plan.nb
    x, extra = xf[:nx], xf[nx:]
    geo = geometry(plan, mod, x[:nq])
    tens = plan.segment_tensions(x, extra)
    c0 = nq + nb
    g, dg = [], []
    for fc, t in zip(plan.cables, tens):
        for k, (_, _, prev, nxt) in enumerate(fc.contacts):
            up, un, dup, dun = contact_vectors(geo, fc, k)
            for sign in (1, -1):
                v, gp, gn, gup, gun = contact_terms(fc.friction, sign, t[prev], t[nxt], up, un)
                row = np.zeros(nx + plan.n_extra)
                row[:nq] = np.asarray(gup) @ dup + np.asarray(gun) @ dun
                for local, d in ((prev, gp), (nxt, gn)):
                    row[c0 + fc.index if local == 0 else nx + fc.extra0 + local - 1] += d
                g.append(v)
                dg.append(row)
    return np.array(g), np.array(dg)


def band_extreme(
    system,
    plan: FrictionPlan,
    p: np.ndarray,
    objective,
    x0: np.ndarray,
    extra0: np.ndarray | None = None,
    max_iter: int = 300,
    reach: float | np.ndarray = 0.2,
    minimax: bool = False,
    start: tuple[np.ndarray, np.ndarray] | None = None,
    ftol: float = 1e-14,
) -> BandPoint:
    """Minimise `objective(q) -> float` over the equilibria that friction allows at inputs
    p: the balance and law rows hold, every contact's tensions inside its band, the segment
    tensions free (any cable state), no tension negative, every coordinate within `reach`
    (m or rad; a number, or one per coordinate) of x0's. SLSQP from x0 (a frictionless
    equilibrium is inside the band: equal tensions); the objective's gradient in q by
    central differences.

    minimax: `objective(q)` returns a vector and its largest entry is minimised (an
    epigraph variable s >= every entry: a smooth problem for a non-smooth max).
    start: (x, extra) of a point to start from instead of x0 (another band point; the
    search region stays centred on x0). ftol: SLSQP's stopping tolerance on the objective."""
    nq, nx = plan.nq, plan.nx
    if extra0 is None:
        t = x0[nq + plan.nb :]
        extra0 = np.concatenate([np.full(fc.m - 1, t[fc.index]) for fc in plan.cables])
    prob = Problem(system, plan, p, None, None)  # the balance rows only
    row_scale = prob.scale
    # variables scaled to O(1): coordinates as they are, forces in units of the load
    load = max(1.0, float(np.max(np.abs(x0[nq:]))) if x0.size > nq else 1.0)
    vs = np.concatenate([np.ones(nq), np.full(nx - nq + plan.n_extra, load)])
    nv = vs.size  # the equilibrium's variables; with minimax one more (the epigraph s)

    def full(y):  # noqa: ANN001, ANN202
        return y[:nv] * vs

    # SLSQP asks for a function and its Jacobian at the same point one after the other:
    # each evaluation (balance rows with their Jacobian, band rows with theirs) done once
    cache: dict[str, tuple[bytes, object]] = {}

    def once(name, y, compute):  # noqa: ANN001, ANN202
        key = y[:nv].tobytes()
        hit = cache.get(name)
        if hit is None or hit[0] != key:
            hit = (key, compute(full(y)))
            cache[name] = hit
        return hit[1]

    pad = 1 if minimax else 0

    def eq(y):  # noqa: ANN001, ANN202
        f, _ = once("balance", y, prob.fun)
        return f[:nx] * row_scale / load

    def eq_jac(y):  # noqa: ANN001, ANN202
        _, j = once("balance", y, prob.fun)
        out = (j[:nx] * row_scale[:, None] / load) * vs[None, :]
        return np.hstack([out, np.zeros((nx, pad))]) if pad else out

    def rows(xf):  # noqa: ANN001, ANN202
        return _band_rows(system, plan, xf)

    def ineq(y):  # noqa: ANN001, ANN202
        g = -once("band", y, rows)[0] / load
        if not minimax:
            return g
        return np.concatenate([g, y[nv] - np.atleast_1d(objective(y[:nq]))])

    h = 1e-7

    def terms_jac(q):  # noqa: ANN001, ANN202
        cols = []
        for i in range(nq):
            d = np.zeros(nq)
            d[i] = h
            cols.append(
                (np.atleast_1d(objective(q + d)) - np.atleast_1d(objective(q - d))) / (2 * h)
            )
        return np.array(cols).T  # (terms, nq)

    def ineq_jac(y):  # noqa: ANN001, ANN202
        out = -once("band", y, rows)[1] / load * vs[None, :]
        if not minimax:
            return out
        out = np.hstack([out, np.zeros((out.shape[0], 1))])
        tj = terms_jac(y[:nq])
        extra_rows = np.zeros((tj.shape[0], nv + 1))
        extra_rows[:, :nq] = -tj
        extra_rows[:, nv] = 1.0
        return np.vstack([out, extra_rows])

    def obj(y):  # noqa: ANN001, ANN202
        return float(y[nv]) if minimax else objective(y[:nq])

    def obj_jac(y):  # noqa: ANN001, ANN202
        grad = np.zeros_like(y)
        if minimax:
            grad[nv] = 1.0
            return grad
        for i in range(nq):
            d = np.zeros(nq)
            d[i] = h
            grad[i] = (objective(y[:nq] + d) - objective(y[:nq] - d)) / (2 * h)
        return grad

    xs, es = start if start is not None else (x0, extra0)
    y0 = np.concatenate([xs, es]) / vs
    if minimax:
        y0 = np.append(y0, float(np.max(objective(xs[:nq]))))
    # a neighbourhood of the start (the band around this posture, not another branch of
    # equilibria far away) and wires that do not push
    r = np.broadcast_to(np.asarray(reach, dtype=float), (nq,))
    bounds = [(v - dv, v + dv) for v, dv in zip(x0[:nq], r)]
    bounds += [(None, None)] * plan.nb  # bar forces
    bounds += [(0.0, None)] * (nx - nq - plan.nb + plan.n_extra)
    bounds += [(None, None)] * pad
    with np.errstate(all="ignore"):
        out = minimize(
            obj, y0, jac=obj_jac, method="SLSQP", bounds=bounds,
            constraints=[{"type": "eq", "fun": eq, "jac": eq_jac},
                         {"type": "ineq", "fun": ineq, "jac": ineq_jac}],
            options={"maxiter": max_iter, "ftol": ftol},
        )  # fmt: skip
    xf = full(out.x)
    eq_res = float(np.max(np.abs(eq(out.x) * load))) if nx else 0.0
    g = _band_rows(system, plan, xf)[0]
    worst = float(np.max(g)) if g.size else -math.inf
    # status 8 (a line search that cannot improve) is SLSQP at its precision at an optimum;
    # either way the answer counts only where it is an equilibrium inside every band
    feasible = eq_res < BAND_BALANCE_TOL and worst < BAND_EXCESS_RTOL * load
    ok = out.status in (0, 8) and feasible
    reason = "found" if ok else f"SLSQP: {out.message} (balance {eq_res:.3g}, band {worst:.3g} N)"
    cert = certify_posture(system, plan, xf[:nx], p, xf[nx:])
    if ok and not cert.passed:
        ok, reason = False, f"balance certificate failed at {cert.worst}: {cert.worst_detail}"
    q = xf[:nq]
    value = float(np.max(objective(q))) if minimax else float(objective(q))
    return BandPoint(value, xf[:nx], xf[nx:], ok, reason, eq_res, worst, cert, int(out.nit))


BAND_QUANTITIES = ("z", "phi_z")  # the top plate's height (m) and twist (rad)


@dataclass
class Band:
    """The extremes of a plate's height and twist over the equilibria friction allows."""

    plate: str
    ranges: dict[str, tuple[float, float]]  # quantity -> (min, max)
    points: dict[str, BandPoint]  # "z.min", "z.max", "phi_z.min", "phi_z.max"
    start: dict[str, float]  # the frictionless equilibrium's values
    # per extreme: the answer is at the search region's edge (the band reaches further)
    search_limit: dict[str, bool] = field(default_factory=dict)

    @property
    def converged(self) -> bool:
        return all(bp.converged for bp in self.points.values())

    def to_json(self) -> dict:
        return {
            "plate": self.plate,
            "converged": self.converged,
            "frictionless": self.start,
            **{q: {"min": lo, "max": hi} for q, (lo, hi) in self.ranges.items()},
            "extremes": {k: {"value": bp.value, "converged": bp.converged, "reason": bp.reason,
                             "at_search_limit": self.search_limit.get(k, False),
                             "max_band_excess_n": bp.max_band_excess_n,
                             "certificate": bp.certificate.to_json() if bp.certificate else None}
                         for k, bp in self.points.items()},
        }  # fmt: skip


def plate_quantity(system, plate: str, quantity: str):  # noqa: ANN001, ANN201
    """q -> the plate's z (m) or twist phi_z (rad: x-y-z Euler angles of its rotation)."""
    names = list(system.module.COORDINATE_NAMES)
    if quantity == "z":
        iz = names.index(f"{plate}.z")
        return lambda q: float(q[iz])
    ir = names.index(f"{plate}.rot_x")
    return lambda q: float(euler_of_rotation_parameters(*q[ir : ir + 3])[2])


CONTINUATION_LEVELS = (0.5, 1.0)  # mu as these fractions of the file's, each from the last


def _scaled_plan(system, plan: FrictionPlan, level: float) -> FrictionPlan:  # noqa: ANN001
    """The plan with every contact's mu times `level` (same cables, same order)."""
    topo = plan.topology
    cables = tuple(
        dataclasses.replace(c, friction=c.friction.with_mu(c.friction.mu * level))
        if c.has_friction else c
        for c in topo.cables
    )  # fmt: skip
    return system.friction_plan(dataclasses.replace(topo, cables=cables))


def at_search_limit(point: BandPoint, x0: np.ndarray, nq: int, reach: float = 0.2) -> bool:
    """The answer has a coordinate at the search region's edge: the band reaches further."""
    return bool(np.any(np.abs(point.x[:nq] - x0[:nq]) >= reach * (1 - 1e-6)))


def band(system, plan: FrictionPlan, p: np.ndarray, x0: np.ndarray, plate: str) -> Band:  # noqa: ANN001
    """The band of the plate's height and twist at inputs p, objectives in mm and mrad.

    Each extreme is the better of two local searches (band_extreme): one from the
    frictionless equilibrium x0 at the full mu, one continued in mu (half of it, then all
    of it, each from the last answer: a band point at a smaller mu is inside the band at a
    larger one, so the continued search never ends short of the smaller mu's extreme)."""
    points, ranges, start, limits = {}, {}, {}, {}
    plans = [_scaled_plan(system, plan, lv) if lv != 1.0 else plan for lv in CONTINUATION_LEVELS]
    for qty in BAND_QUANTITIES:
        f = plate_quantity(system, plate, qty)
        start[qty] = f(x0[: plan.nq])
        for side, sign in (("min", 1.0), ("max", -1.0)):
            obj = lambda q, f=f, sign=sign: sign * 1e3 * f(q)  # noqa: E731
            best = band_extreme(system, plan, p, obj, x0)
            prev = None
            for lp in plans:
                st = None if prev is None or not prev.converged else (prev.x, prev.extra)
                prev = band_extreme(system, lp, p, obj, x0, start=st)
            if prev.converged and (not best.converged or prev.value < best.value):
                best = prev
            points[f"{qty}.{side}"] = best
            limits[f"{qty}.{side}"] = at_search_limit(best, x0, plan.nq)
        ranges[qty] = (
            f(points[f"{qty}.min"].x[: plan.nq]),
            f(points[f"{qty}.max"].x[: plan.nq]),
        )
    out = Band(plate, ranges, points, start)
    out.search_limit = limits
    return out
