"""The balance certificate's straight-line kernel against a vectorized NumPy oracle.

prismgen.statics.certificate compiles, per topology, Newton-Euler statics body by body into
float code. The oracle below is the same check written independently with NumPy arrays over
the plan's index tables (the certificate's implementation before the kernel). Both must give
the same verdict, the same worst body and the same residuals, on solved postures and on
postures that are not equilibria (a node moved, a tension or bar force changed, a law
switched), for every kind of body: free plates, universal-jointed bars on fixed and free
bodies, free points, length-constrained bars, under every law.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.model.quantities import LAW_TABLE
from prismgen.model.registry import shipped_topology_paths
from prismgen.statics.certificate import (
    FORCE_RTOL,
    LENGTH_TOL_M,
    LOCK_SIN,
    Certificate,
    CertificatePlan,
    certify,
)
from prismgen.statics.slack import SLACK_LAWS
from prismgen.symbolic.spec import layout_of

SHIPPED = {p.stem: p for p in shipped_topology_paths()}


def _fit_rotation(local, world):
    lc, wc = local.mean(axis=0), world.mean(axis=0)
    h = (local - lc).T @ (world - wc)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rot = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return rot, wc - rot @ lc


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product (np.cross costs more than the arithmetic at these sizes)."""
    out = np.empty(a.shape if a.shape == b.shape else np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def _frame(fit, world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A plate's rotation and origin from its reported nodes (see CertificatePlan)."""
    pinv, mean_local, planar = fit
    if pinv is None:
        return _fit_rotation(*planar, world)
    wc = world.mean(axis=0)
    rt = pinv @ (world - wc)  # rows: R e_x, R e_y, R e_z (the last 0 for a flat plate)
    if planar:
        (a0, a1, a2), (b0, b1, b2) = rt[0].tolist(), rt[1].tolist()
        rt[2] = (a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0)
    rot = rt.T
    return rot, wc - rot @ mean_local


def oracle_certify(
    plan: CertificatePlan,
    nodes: np.ndarray,
    tensions: np.ndarray,
    bar_multipliers: np.ndarray,
    p: np.ndarray,
) -> Certificate:
    """Check a posture: `nodes` (n, 3) in the module's node order, `tensions` per cable,
    `bar_multipliers` (the constrained bars' lambda: tension positive), inputs `p`."""
    g = p[plan.layout.gravity]
    n = nodes
    d = n[plan.seg_b] - n[plan.seg_a]
    seg_len = np.sqrt((d * d).sum(axis=1))
    with np.errstate(all="ignore"):
        pull = (tensions[plan.seg_c] / seg_len)[:, None] * d
        force = plan.seg_inc @ pull
        force += np.outer(p[plan.node_mass_idx] + plan.bar_half @ p[plan.bar_mass_idx], g)
        con_len = np.zeros(0)
        if plan.con_names:
            e = n[plan.con_b] - n[plan.con_a]
            con_len = np.sqrt((e * e).sum(axis=1))
            force += plan.con_inc @ ((bar_multipliers / con_len)[:, None] * e)

    # the load scale that sets the tolerances
    scale = max(
        1.0,
        float(np.abs(tensions).max()) if tensions.size else 0.0,
        float(np.abs(p[plan.all_mass_idx]).sum()) * float(np.sqrt(g @ g)),
    )
    ftol = FORCE_RTOL * scale
    mtol = ftol * plan.length_ref
    # failing checks only, as (ratio, who, what); the text is made only for those
    fails: list[tuple[float, str, str]] = []

    def check(ratio: float, who, what) -> None:
        if not ratio <= 1.0:  # (nan fails too)
            fails.append((ratio if ratio == ratio else math.inf, who(), what()))

    max_f = max_m = max_l = 0.0

    # points of no body: net force
    if plan.free_points.size:
        res = np.sqrt((force[plan.free_points] ** 2).sum(axis=1))
        k = int(np.argmax(res))
        max_f = float(res[k])
        name = plan.node_names[plan.free_points[k]]
        check(max_f / ftol, lambda: f"node {name}", lambda: f"net force {max_f:.3g} N on {name}")

    # frames of the bodies (free plates fitted to their reported nodes)
    frames = dict(plan.fixed_frames)
    plate_fit = {}
    for (name, idx, _local, com, _), fit in zip(plan.plates, plan.plate_fits):
        rot, origin = _frame(fit, n[idx])
        frames[name] = rot
        plate_fit[name] = origin + rot @ com

    # universal-jointed bars: moments about the two free axes; pass the load to the parent
    locked: list[str] = []
    couples: dict[str, np.ndarray] = {}
    if plan.rooted:
        r_idx, t_idx = plan.rooted_root, plan.rooted_tip
        arm = n[t_idx] - n[r_idx]
        moment = _cross(arm, force[t_idx])
        a1 = np.stack([frames[b][:, 0] for b in plan.rooted_body])
        ax2 = _cross(a1, arm)
        s = np.sqrt((ax2 * ax2).sum(axis=1))
        lengths = np.sqrt((arm * arm).sum(axis=1))
        m1 = (moment * a1).sum(axis=1)
        is_locked = s < LOCK_SIN * lengths
        with np.errstate(all="ignore"):
            m2 = np.where(is_locked, 0.0, (moment * ax2).sum(axis=1) / np.where(is_locked, 1, s))
        free = np.hypot(m1, m2)
        k = int(np.argmax(free))
        max_m = float(free[k])
        bar = plan.rooted_names[k]
        check(
            max_m / mtol,
            lambda: f"bar {bar}",
            lambda: f"moment {max_m:.3g} N m about the free axes of {bar}",
        )
        locked = [plan.rooted_names[i] for i in np.flatnonzero(is_locked)]
        force[r_idx] += force[t_idx]  # (roots are body nodes: distinct from every tip)
        for i, body in enumerate(plan.rooted_body):
            couples[body] = couples.get(body, 0.0) + moment[i]

    # free plates: net force and moment about the centre of mass
    for name, idx, _local, _com, mass_idx in plan.plates:
        c = plate_fit[name]
        f_net = force[idx].sum(axis=0) + p[mass_idx] * g
        m_net = _cross(n[idx] - c, force[idx]).sum(axis=0) + couples.get(name, 0.0)
        fn, mn = float(np.sqrt(f_net @ f_net)), float(np.sqrt(m_net @ m_net))
        max_f, max_m = max(max_f, fn), max(max_m, mn)
        who = f"plate {name}"
        check(fn / ftol, lambda w=who: w, lambda f=fn, w=who: f"net force {f:.3g} N on {w}")
        check(mn / mtol, lambda w=who: w, lambda m=mn, w=who: f"net moment {m:.3g} N m on {w}")

    # laws, vectorized over the cables
    pushing: list[str] = []
    if plan.n_cables:
        length = plan.cable_inc @ seg_len
        # each cable's law from the rule book: the tension it prescribes at this length (a
        # spring's clipped at zero: slack, it cannot push), or the length it holds
        selected = plan.layout.selected(p)
        values = plan.layout.cable_values(p)
        columns = [values[:, j] for j in range(values.shape[1])]
        want = np.zeros(plan.n_cables)
        prescribed = np.zeros(plan.n_cables, dtype=bool)
        held = np.zeros(plan.n_cables, dtype=bool)
        lres = np.zeros(plan.n_cables)  # a held cable's length less the length it holds
        for k, name in enumerate(plan.layout.laws):
            obey = selected[:, k]
            if not obey.any():
                continue
            law = LAW_TABLE[name]
            if law.prescribes_tension:
                tk = np.asarray(law.fixed_tension(length, *columns), dtype=float)
                if name in SLACK_LAWS:
                    tk = np.maximum(tk, 0.0)
                want = np.where(obey, tk, want)
                prescribed |= obey
            else:
                res = np.asarray(law.residual(tensions, length, *columns), dtype=float)
                lres = np.where(obey, res, lres)
                held |= obey
        ferr = np.where(prescribed, np.abs(tensions - want), 0.0)
        ferr = np.maximum(ferr, np.where(~held, -tensions, 0.0))  # only held cables may push
        lerr = np.abs(lres)
        k = int(np.argmax(ferr))
        max_f = max(max_f, float(ferr[k]))
        cname = plan.cable_names[k]
        check(
            float(ferr[k]) / ftol,
            lambda: f"cable {cname}",
            lambda: (
                f"cable {cname}: tension {tensions[k]:.6g} N where its law gives {want[k]:.6g} N"
            ),
        )
        k = int(np.argmax(lerr))
        max_l = float(lerr[k])
        cname = plan.cable_names[k]
        check(
            max_l / LENGTH_TOL_M,
            lambda: f"cable {cname}",
            lambda: f"cable {cname}: length {length[k]:.9g} m, held at {length[k] - lres[k]:.9g} m",
        )
        pushing = [plan.cable_names[c] for c in np.flatnonzero(held & (tensions < -ftol))]
    if con_len.size:
        err = np.abs(con_len - plan.con_len)
        k = int(np.argmax(err))
        max_l = max(max_l, float(err[k]))
        bname = plan.con_names[k]
        check(
            float(err[k]) / LENGTH_TOL_M,
            lambda: f"bar {bname}",
            lambda: f"bar {bname} length off by {err[k]:.3g} m",
        )
    passed = not fails
    _, worst, detail = max(fails, key=lambda c: c[0]) if fails else (0.0, "", "")
    return Certificate(
        passed=passed,
        max_force_residual_n=max_f,
        max_moment_residual_nm=max_m,
        max_length_residual_m=max_l,
        worst=worst,
        worst_detail=detail,
        force_tol_n=ftol,
        moment_tol_nm=mtol,
        locked_joints=locked,
        pushing=pushing,
    )


def _robots():
    out = [(name, lambda p=path: Robot.load(p)) for name, path in sorted(SHIPPED.items())]
    from prismgen.formfind.families import prism

    for sides, stages, pattern in ((4, 3, "paper"), (6, 2, "snelson"), (5, 1, "snelson")):
        out.append(
            (
                f"{sides}-{stages}-{pattern}",
                lambda a=(sides, stages, pattern): Robot.from_topology(prism(*a)),
            )
        )
    return out


ROBOTS = _robots()


def _same(a: Certificate, b: Certificate) -> None:
    assert a.passed == b.passed
    for f in ("max_force_residual_n", "max_moment_residual_nm", "max_length_residual_m"):
        x, y = getattr(a, f), getattr(b, f)
        assert x == pytest.approx(y, rel=1e-7, abs=1e-12), f
    assert a.force_tol_n == pytest.approx(b.force_tol_n, rel=1e-12)
    assert a.moment_tol_nm == pytest.approx(b.moment_tol_nm, rel=1e-12)
    assert a.worst == b.worst
    assert a.locked_joints == b.locked_joints
    assert a.pushing == b.pushing


# the 4x3 paper member's module (seconds to generate) is the one tests/test_actuation.py's
# quad3 generates: one xdist worker runs both (--dist loadgroup, pyproject.toml), and the
# second finds it in the session's cache
SHARES_A_MODULE = {"4-3-paper": pytest.mark.xdist_group("paper_p4_l3")}


@pytest.mark.parametrize(
    "name, make",
    [pytest.param(n, m, id=n, marks=SHARES_A_MODULE.get(n, ())) for n, m in ROBOTS],
)
def test_kernel_agrees_with_the_numpy_oracle(name, make):
    rb = make()
    res = rb.solve()
    mod, plan = rb.module, rb.system.certificate_plan
    assert res.converged and res.certificate.passed, res.reason
    rng = np.random.default_rng(7)
    nq, nb = mod.NQ, mod.NB

    def both(x, p):
        args = (mod.node_positions(x[:nq]), x[nq + nb :], x[nq : nq + nb], p)
        a, b = certify(plan, *args), oracle_certify(plan, *args)
        _same(a, b)
        return a

    assert both(res.x, res.p).passed
    fails = 0
    for trial in range(24):
        x, p = res.x.copy(), res.p.copy()
        kind = trial % 4
        if kind == 0:  # the geometry moved
            x[:nq] += rng.normal(scale=10.0 ** rng.uniform(-9, -2), size=nq)
        elif kind == 1:  # a tension changed
            c = rng.integers(mod.NC)
            x[nq + nb + c] += rng.normal(scale=10.0 ** rng.uniform(-6, 1))
        elif kind == 2 and nb:  # a bar force changed
            x[nq + rng.integers(nb)] += rng.normal(scale=10.0 ** rng.uniform(-6, 1))
        else:  # a cable's inputs changed (its law, if the module has selectors)
            lay = layout_of(mod)
            c = int(rng.integers(mod.NC))
            if lay.has_selectors:
                lay.set_law(p, c, str(rng.choice(lay.laws)))
            for q in lay.quantities:
                try:
                    p[lay.value_index(c, q)] *= 1.0 + rng.normal(scale=1e-3)
                except KeyError:
                    pass
        fails += not both(x, p).passed
    assert fails >= 12  # the perturbations were large enough to be seen


def test_nan_and_zero_length_fail():
    rb = Robot.load(SHIPPED["paper_triangular_2stage"])
    res = rb.solve()
    mod, plan = rb.module, rb.system.certificate_plan
    nq, nb = mod.NQ, mod.NB
    nodes = mod.node_positions(res.x[:nq])
    t = res.x[nq + nb :].copy()
    t[0] = math.nan
    assert not certify(plan, nodes, t, res.x[nq : nq + nb], res.p).passed
    collapsed = np.zeros_like(nodes)
    cert = certify(plan, collapsed, res.x[nq + nb :], res.x[nq : nq + nb], res.p)
    assert not cert.passed and cert.worst == "geometry"
