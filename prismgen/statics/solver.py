"""One Newton solver for forward equilibrium, inverse kinematics and motions.

Runs only generated code (prismgen.symbolic.codegen); never imports sympy. The unknown
vector is x = (q, closure multipliers, cable tensions) of the generated module;
an IK solve moves chosen inputs into the unknowns and fixes chosen coordinates.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any, Protocol

import numpy as np
from scipy.linalg.lapack import dgetrf, dgetrs

from prismgen.errors import EXIT_INFEASIBLE, EXIT_NOT_CONVERGED, EXIT_OK
from prismgen.model.topology import Topology
from prismgen.statics.certificate import Certificate
from prismgen.statics.newton import (
    MAX_STEP,
    converged,
    residual_norm,
    step_fraction,
    sufficient_decrease,
)
from prismgen.statics.stability import classify, module_eigenvalues
from prismgen.symbolic.spec import layout_of

LENGTH_ROW_SCALE = 1.0e3  # length rows read in mm beside force rows in N (N m for angles)


@dataclass
class NewtonResult:
    x: np.ndarray
    converged: bool
    iterations: int
    residual_norm: float
    reason: str
    method: str = "newton"
    jac: np.ndarray | None = None  # unscaled Jacobian at x, when the last evaluation was there
    # the last evaluated (unscaled) Jacobian, or the jac0 given when none was evaluated:
    # at x or at an earlier point, possibly of an earlier solve. Every chord step with it
    # cut the residual to 1/10 or less, so it still predicts well; never used for stability
    near_jac: np.ndarray | None = None
    nfev: int = 0  # residual evaluations (with or without the Jacobian), counted by solve_robust


# singular values below this fraction of the largest are a null space (min_norm_steps)
MIN_NORM_RCOND = 1e-10


@dataclass
class SolverOptions:
    tol: float = 1e-8  # on the scaled residual, infinity norm (N, N m, mm)
    max_iter: int = 60
    lm_max_iter: int = 200
    max_step_halvings: int = 30
    continuation_steps: int = 8
    max_continuation_depth: int = 8
    watchdog_steps: int = 2  # full steps accepted although the merit rose (non-monotone)
    max_evaluations: int = 4000  # residual+Jacobian evaluations per solve, all phases together
    max_step: float = MAX_STEP  # largest Newton step, infinity norm of dx (statics.newton)
    # with residual-only trials: after a full step that cut the residual to this fraction or
    # less, the next steps reuse the Jacobian's factorization while they keep doing so
    chord_contraction: float = 0.1
    # Newton steps of least norm (an SVD, no chord steps): for a Jacobian that is singular
    # along a self-stress (held lengths and bars whose tensions the geometry does not fix),
    # where an LU step would add tensions of any size along it
    min_norm_steps: bool = False
    # a warm start's first (chord) step from jac0: from a scaled residual below this it
    # usually finishes, so trial points are checked with the residual alone; from above
    # it, the Jacobian is evaluated at the predicted point at once
    predictor_check_below: float = 1e-3


def row_scale(mod: ModuleType, p: np.ndarray) -> np.ndarray:
    """Scale so that every row reads as a force: closure and held-length rows in mm.

    p of shape (NI,) or (B, NI) (a batch: rows may hold lengths under different laws).
    For one configuration the answer depends only on the laws its selectors choose: it is
    remembered per module and selector pattern, and returned read-only."""
    layout = layout_of(mod)
    key = None
    if p.ndim == 1:
        key = (id(mod), p[layout.selectors[layout.selectors >= 0]].tobytes())
        hit = _ROW_SCALES.get(key)
        if hit is not None and hit[0] is mod:
            return hit[1]
    s = np.ones((*p.shape[:-1], mod.NX))
    nq, nb = mod.NQ, mod.NB
    s[..., nq : nq + nb] = LENGTH_ROW_SCALE
    s[..., nq + nb :] = np.where(layout.holds_length(p), LENGTH_ROW_SCALE, 1.0)
    if key is not None:
        s.flags.writeable = False
        if len(_ROW_SCALES) > 4096:  # (selector patterns are few; bounded all the same)
            _ROW_SCALES.clear()
        _ROW_SCALES[key] = (mod, s)
    return s


# row_scale's answers for one configuration: (id(module), selector bytes) -> (module, scale)
_ROW_SCALES: dict[tuple[int, bytes], tuple[ModuleType, np.ndarray]] = {}


def newton(
    fun,
    x0: np.ndarray,
    scale: np.ndarray,
    options: SolverOptions,
    solved: np.ndarray | None = None,
    n_coordinates: int | None = None,
    lm_fallback: bool = True,
    residual=None,
    jac0: np.ndarray | None = None,
) -> NewtonResult:
    """Damped Newton with a backtracking line search, then Levenberg-Marquardt.

    With `residual(x) -> F` given, trial points are checked with the residual alone and
    the Jacobian is evaluated only where the iteration continues; while a full step cuts
    the residual to `options.chord_contraction` or less, the next steps reuse its
    factorization (chord steps) instead of evaluating a new Jacobian. `jac0`, an
    approximate unscaled Jacobian at x0 (a previous solution's, for a warm start), makes
    the first step a chord step with it (requires `residual`).

    `fun(x) -> (F, J)` with J square in the unknowns solved for (the `solved` mask selects
    those columns; the rest stay at x0). The step is capped at
    `options.max_step` in the first `n_coordinates` unknowns (the geometry), so that
    Newton walks to the equilibrium nearest the guess instead of jumping basins.
    """
    x = np.array(x0, dtype=float)
    cols = slice(None) if solved is None else np.flatnonzero(solved)
    n_geom = x.size if n_coordinates is None else n_coordinates
    scale_col = scale[:, None]

    # the last evaluated Jacobian and where; jac0 counts as one near x0 (a predictor only)
    last = {"x": None, "jac": jac0}

    def evaluate(xv):
        f, jac = fun(xv)
        last["x"], last["jac"] = xv, jac
        return f * scale, (jac if solved is None else jac[:, cols]) * scale_col

    def done(xv, iterations, norm):
        jac = last["jac"] if last["x"] is xv else None
        return NewtonResult(xv, True, iterations, norm, "converged", jac=jac, near_jac=last["jac"])

    lu = None  # factorization of the last (scaled) Jacobian, reused for chord steps
    if jac0 is not None and residual is not None and not options.min_norm_steps:
        f, jac = residual(x) * scale, None
        lu = dgetrf(jac0[:, cols] * scale_col)
        if lu[2] != 0:
            f, jac = evaluate(x)
    else:
        f, jac = evaluate(x)
    norm = residual_norm(f)  # nan or inf when any entry is not finite
    predictor = jac is None and not norm < options.predictor_check_below
    if not math.isfinite(norm):
        return NewtonResult(x, False, 0, math.inf, "residual is not finite at the initial guess")
    merit = None  # 0.5 |f|^2, computed when a line search needs it
    it = 0
    reason = ""
    watchdog = options.watchdog_steps
    for it in range(1, options.max_iter + 1):
        if converged(norm, options.tol):
            return done(x, it - 1, norm)
        if jac is None:
            # chord step: the last factorization while Newton contracts fast (modified Newton)
            dx = dgetrs(lu[0], lu[1], -f)[0]
            if np.isfinite(dx).all():
                dx *= step_fraction(dx[:n_geom], options.max_step)  # as Newton steps
            else:  # a non-finite step becomes no step: the residual test below fails
                dx = np.zeros_like(dx)
            if solved is None:
                xt = x + dx
            else:
                xt = x.copy()
                xt[cols] += dx
            if predictor:
                # from jac0, the step usually lands where Newton continues: evaluate the
                # Jacobian there at once (one residual fewer than checking first)
                predictor = False
                ft, jt = evaluate(xt)
            else:
                ft, jt = residual(xt) * scale, None
            nt = residual_norm(ft)  # nan or inf when any entry is not finite
            merit = None
            if nt <= options.chord_contraction * norm and jt is None:
                x, f, norm = xt, ft, nt
                continue
            if nt < norm:  # progress, but slow: keep the point, with a new Jacobian there
                x, f, norm = xt, ft, nt
                jac = jt if jt is not None else evaluate(x)[1]
            else:
                f, jac = evaluate(x)
            if converged(norm, options.tol):
                return done(x, it, norm)
        if merit is None:
            merit = 0.5 * float(f @ f)
        try:
            if options.min_norm_steps:
                dx = np.linalg.lstsq(jac, -f, rcond=MIN_NORM_RCOND)[0]
                lu = None
            elif residual is not None:
                lu = dgetrf(jac)  # (LU, pivots, info); info > 0: exactly singular
                if lu[2] != 0:
                    raise np.linalg.LinAlgError("singular")
                dx = dgetrs(lu[0], lu[1], -f)[0]
            else:
                dx = np.linalg.solve(jac, -f)
        except np.linalg.LinAlgError:
            reason = "singular Jacobian in Newton"
            break
        adx = np.abs(dx)
        if not math.isfinite(float(adx.max())):
            reason = "singular Jacobian in Newton"
            break
        alpha = step_fraction(dx[:n_geom], options.max_step)
        accepted = False
        for _ in range(options.max_step_halvings):
            if solved is None:
                xt = x + alpha * dx if alpha != 1.0 else x + dx
            else:
                xt = x.copy()
                xt[cols] += alpha * dx
            if residual is not None:
                ft, jt = residual(xt) * scale, None
            else:
                ft, jt = evaluate(xt)
            mt = 0.5 * float(ft @ ft)  # nan or inf when any entry is not finite
            if math.isfinite(mt):
                if sufficient_decrease(mt, merit, alpha) or mt < 0.5 * options.tol**2:
                    accepted = True
                    break
                if alpha == 1.0 and watchdog > 0 and mt < 100.0 * merit:
                    watchdog -= 1  # a full Newton step may raise the merit once near the answer
                    accepted = True
                    break
            alpha *= 0.5
        if not accepted:
            reason = "line search failed in Newton"
            break
        norm_before = norm
        x, f, jac, merit = xt, ft, jt, mt
        norm = residual_norm(f)
        if jac is None:
            if converged(norm, options.tol):
                return NewtonResult(x, True, it, norm, "converged", near_jac=last["jac"])
            if lu is not None and alpha == 1.0 and norm <= options.chord_contraction * norm_before:
                merit = None  # Newton is contracting fast: the next step reuses `lu`
            else:
                f, jac = evaluate(x)
    else:
        if converged(norm, options.tol):
            return done(x, it, norm)
        reason = "Newton reached the iteration limit"

    if converged(norm, options.tol):
        return done(x, it, norm)
    if not lm_fallback:
        return NewtonResult(x, False, it, norm, reason)
    lm = levenberg_marquardt(evaluate, x, cols, options)
    lm.iterations += it
    if not lm.converged:
        lm.reason = f"{reason}; Levenberg-Marquardt fallback: {lm.reason}"
    return lm


def levenberg_marquardt(evaluate, x0, cols, options: SolverOptions) -> NewtonResult:
    x = x0.copy()
    f, jac = evaluate(x)
    merit = 0.5 * float(f @ f)
    mu = 1e-3
    for it in range(1, options.lm_max_iter + 1):
        norm = residual_norm(f)
        if converged(norm, options.tol):
            return NewtonResult(x, True, it - 1, norm, "converged", "levenberg-marquardt")
        jtj = jac.T @ jac
        g = jac.T @ f
        d = np.diag(jtj).copy()
        d[d < 1e-12] = 1e-12
        improved = False
        for _ in range(20):
            try:
                dx = np.linalg.solve(jtj + mu * np.diag(d), -g)
            except np.linalg.LinAlgError:
                mu *= 10
                continue
            xt = x.copy()
            xt[cols] += dx
            ft, jt = evaluate(xt)
            if np.all(np.isfinite(ft)):
                mt = 0.5 * float(ft @ ft)
                if mt < merit:
                    x, f, jac, merit = xt, ft, jt, mt
                    mu = max(mu / 3.0, 1e-12)
                    improved = True
                    break
            mu *= 4.0
        if not improved:
            norm = residual_norm(f)
            return NewtonResult(
                x,
                False,
                it,
                norm,
                f"no descent (stalled at scaled residual {norm:.3g}; "
                "a local minimum of the residual: no equilibrium near the guess)",
                "levenberg-marquardt",
            )
    norm = residual_norm(f)
    return NewtonResult(
        x,
        converged(norm, options.tol),
        options.lm_max_iter,
        norm,
        "converged"
        if converged(norm, options.tol)
        else "Levenberg-Marquardt reached the iteration limit",
        "levenberg-marquardt",
    )


def newton_homotopy(
    fun,
    x0: np.ndarray,
    scale: np.ndarray,
    options: SolverOptions,
    n_coordinates: int | None = None,
) -> NewtonResult:
    """Follow H(x, s) = F(x) - (1 - s) F(x0) from s = 0 (solved by x0) to s = 1.

    The path leaves the guess continuously, so it reaches the equilibrium connected
    to the guess (keeping its symmetry) rather than whatever a long jump finds.
    """
    f0, _ = fun(x0)
    x = np.array(x0, dtype=float)
    s, step, total = 0.0, 0.125, 0
    last = None
    while s < 1.0 - 1e-12:
        s_next = min(1.0, s + step)
        offset = (1.0 - s_next) * f0

        def h(xv, offset=offset):
            f, jac = fun(xv)
            return f - offset, jac

        r = newton(h, x, scale, options, n_coordinates=n_coordinates, lm_fallback=False)
        total += r.iterations
        if r.converged:
            x, s, last = r.x, s_next, r
            step = min(2.0 * step, 0.5)
        else:
            step *= 0.5
            if step < 1.0 / 1024:
                return NewtonResult(
                    x,
                    False,
                    total,
                    r.residual_norm,
                    f"homotopy from the guess stalled at s = {s:.3f} ({r.reason})",
                    "homotopy",
                )
    assert last is not None
    return NewtonResult(last.x, True, total, last.residual_norm, "converged", "homotopy")


class BudgetExceeded(Exception):
    """Raised by a counted function when a solve used up its evaluation budget."""


def counted(fun, budget: int, calls: dict | None = None):
    """Wrap fun so that it raises BudgetExceeded after `budget` calls (keeps solves bounded).

    Functions wrapped with the same `calls` dict share one budget (a residual and its
    residual-and-Jacobian count together)."""
    calls = {"n": 0} if calls is None else calls

    def wrapped(x):
        calls["n"] += 1
        if calls["n"] > budget:
            raise BudgetExceeded(f"gave up after {budget} evaluations")
        return fun(x)

    wrapped.calls = calls
    return wrapped


def solve_robust(
    fun,
    x0: np.ndarray,
    scale: np.ndarray,
    options: SolverOptions,
    n_coordinates: int | None = None,
    residual=None,
    jac0: np.ndarray | None = None,
) -> NewtonResult:
    """Newton; if it fails, Newton homotopy from the guess; then Levenberg-Marquardt.

    All phases share one budget of `options.max_evaluations`, so a hopeless case ends
    in bounded time and says which phases failed and why. `residual(x) -> F`, when given,
    lets the first Newton phase check trial points without a Jacobian and take chord steps;
    `jac0` (an approximate Jacobian at x0) makes its first step a chord step (see newton).
    """
    fun = counted(fun, options.max_evaluations)
    if residual is not None:
        residual = counted(residual, options.max_evaluations, fun.calls)
    first = hom = None
    with np.errstate(all="ignore"):
        try:
            first = newton(
                fun,
                x0,
                scale,
                options,
                n_coordinates=n_coordinates,
                lm_fallback=False,
                residual=residual,
                jac0=jac0,
            )
            if first.converged:
                first.nfev = fun.calls["n"]
                return first
            hom = newton_homotopy(fun, x0, scale, options, n_coordinates=n_coordinates)
            if hom.converged:
                hom.iterations += first.iterations
                hom.nfev = fun.calls["n"]
                return hom
            lm = newton(fun, x0, scale, options, n_coordinates=n_coordinates)
        except BudgetExceeded as exc:
            done = [r for r in (first, hom) if r is not None]
            best = min(done, key=lambda r: r.residual_norm) if done else None
            x = best.x if best is not None else x0
            norm = best.residual_norm if best is not None else math.inf
            why = "; ".join(r.reason for r in done)
            return NewtonResult(
                x,
                False,
                fun.calls["n"],
                norm,
                f"{exc} ({why})" if why else str(exc),
                nfev=fun.calls["n"],
            )
    lm.iterations += first.iterations + hom.iterations
    lm.nfev = fun.calls["n"]
    if not lm.converged:
        lm.reason = f"Newton: {first.reason}; {hom.reason}; {lm.reason}"
    return lm


def continuation(
    fun_for,
    scale_for,
    x_start: np.ndarray,
    p_start: np.ndarray,
    p_end: np.ndarray,
    options: SolverOptions,
    n_coordinates: int | None = None,
) -> NewtonResult:
    """Step the inputs from a solved point (x_start at p_start) to p_end, halving steps that fail.

    `fun_for(p)` gives the (F, J) function at inputs p, `scale_for(p)` its row scale. Each
    step is a plain Newton solve from the last point (a step that needs more is halved),
    and all steps share one evaluation budget.
    """
    x = x_start.copy()
    s, step = 0.0, 1.0 / options.continuation_steps
    total_it = halvings = 0
    last = None
    left = options.max_evaluations
    while s < 1.0 - 1e-12:
        s_next = min(1.0, s + step)
        p = p_start + s_next * (p_end - p_start)
        fun = counted(fun_for(p), max(left, 0))
        try:
            with np.errstate(all="ignore"):
                r = newton(
                    fun, x, scale_for(p), options, n_coordinates=n_coordinates, lm_fallback=False
                )
        except BudgetExceeded:
            return NewtonResult(
                x,
                False,
                total_it,
                math.inf,
                f"continuation used its {options.max_evaluations} evaluations and stalled at "
                f"{100 * s:.1f}% of the way to the inputs",
                "continuation",
                nfev=options.max_evaluations,
            )
        left -= fun.calls["n"]
        total_it += r.iterations
        if r.converged:
            x, s, last = r.x, s_next, r
            step = min(step * 1.5, 1.0 - s) if s < 1 else step
            continue
        step *= 0.5
        halvings += 1
        if halvings > options.max_continuation_depth * 4 or step < 1e-6:
            return NewtonResult(
                x,
                False,
                total_it,
                r.residual_norm,
                f"continuation stalled at {100 * s:.1f}% of the way to the inputs ({r.reason})",
                "continuation",
                nfev=options.max_evaluations - left,
            )
    assert last is not None
    return NewtonResult(
        last.x,
        True,
        total_it,
        last.residual_norm,
        "converged",
        "continuation",
        jac=last.jac,
        nfev=options.max_evaluations - left,
    )


# ------------------------------------------------------------------ stability


@dataclass
class Stability:
    stable: bool
    min_eigenvalue: float
    eigenvalues: list[float]
    dof: int  # dimension of the constraint null space
    note: str = ""

    def to_json(self) -> dict:
        return {
            "stable": self.stable,
            "min_eigenvalue": self.min_eigenvalue,
            "eigenvalues": self.eigenvalues,
            "dof": self.dof,
            "note": self.note,
        }


def stability(
    mod: ModuleType, x: np.ndarray, p: np.ndarray, jac: np.ndarray | None = None
) -> Stability:
    """Reduced Hessian of the Lagrangian on the null space of the active constraints
    (prismgen.statics.stability.module_modes: closure bars and length-held cables are the
    constraints; springs add k grad L grad L^T, tension-controlled cables only t Hess L)."""
    eig = module_eigenvalues(mod, x, p, jac)
    stable, note = classify(eig)
    if not eig.size:
        return Stability(stable, math.inf, [], 0, note)
    return Stability(stable, float(eig[0]), eig.tolist(), int(eig.size), note)


# ------------------------------------------------------------ results objects


@dataclass
class CableState:
    law: str
    length_m: float
    tension_n: float

    def to_json(self) -> dict:
        return {"law": self.law, "length": self.length_m, "tension": self.tension_n}


@dataclass
class BarState:
    nodes: tuple[str, str]
    force_n: float  # axial force, positive = compression

    def to_json(self) -> dict:
        return {"nodes": list(self.nodes), "force": self.force_n}


class PostureModel(Protocol):
    """What a result's lazy views are computed from: the model that solved it
    (prismgen.statics.system.System; prismgen.paper.robot.PaperRobot for its own results)."""

    def posture(
        self, x: np.ndarray, p: np.ndarray
    ) -> tuple[dict[str, np.ndarray], dict[str, CableState]]: ...

    def bar_forces(
        self,
        x: np.ndarray,
        p: np.ndarray,
        nodes: dict[str, np.ndarray],
        topology: Topology,
        segment_tensions: dict[str, list[float]] | None = None,
    ) -> dict[str, BarState]: ...

    def collisions(self, nodes: dict[str, np.ndarray], topology: Topology) -> list[dict]: ...


@dataclass(eq=False)
class EquilibriumResult:
    """A solve's answer, shaped like scipy.optimize.OptimizeResult.

    `x`, `success` (= `converged`: False means the posture is NOT an equilibrium),
    `status` (an exit code of prismgen.errors: 0 converged and feasible, 1 not converged,
    3 converged but infeasible), `message` (= `reason`), `nit` (= `iterations`), `nfev`
    (residual evaluations of the solver run that returned x). The certificate and the
    stability report are fields; nodes, cables, bars and collisions are lazy views,
    computed on first access by `model` (the System that solved it) from the solved x and
    p (copies kept apart from `x` and `p`, which a caller may change).
    """

    x: np.ndarray
    p: np.ndarray
    converged: bool
    iterations: int
    residual_norm: float
    reason: str
    coordinates: dict[str, float]
    certificate: Certificate | None = None  # the balance certificate, for converged solves
    stability: Stability | None = None
    nfev: int = 0
    slack: list[str] = field(default_factory=list)
    method: str = "newton"
    task: str = "solve"
    inputs: dict[str, float] = field(default_factory=dict)
    ik: dict | None = None
    clearance: dict | None = None
    indeterminate: int = 0  # self-stress patterns among the constrained bars (forces not unique)
    pushing: list[str] = field(default_factory=list)  # held-length cables that would push
    model: PostureModel | None = field(default=None, repr=False)
    topology: Topology | None = field(default=None, repr=False)  # the (effective) topology solved
    ik_jacobians: tuple | None = field(default=None, repr=False)  # (J_x, J_p) at the solution
    jacobian: np.ndarray | None = field(default=None, repr=False)  # d residual / d x at x
    # d residual / d x at x, or an older one that still made chord steps contract (see
    # NewtonResult.near_jac): the next warm start's predictor only
    predictor_jacobian: np.ndarray | None = field(default=None, repr=False)
    # friction at the pulleys (prismgen.statics.friction.FrictionReport): segment tensions,
    # the contacts' stick/slip and the state the next solve starts from; None without
    friction: Any = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self._solved = (self.x.copy(), self.p.copy())  # what the lazy views are computed from

    # -- scipy.optimize.OptimizeResult's names ---------------------------------
    @property
    def success(self) -> bool:
        return self.converged

    @property
    def message(self) -> str:
        return self.reason

    @property
    def nit(self) -> int:
        return self.iterations

    @property
    def status(self) -> int:
        """The exit code of this answer: 0 a posture the robot can hold, 1 not converged,
        3 converged but not a posture the robot can hold (`not_holdable`)."""
        return self.status_allowing(unstable=False)

    def status_allowing(self, unstable: bool) -> int:
        """`status`, with unstable and singular postures counted as held when `unstable`
        (the CLI's --allow-unstable, for those who study such postures)."""
        if not self.converged:
            return EXIT_NOT_CONVERGED
        return EXIT_INFEASIBLE if self.not_holdable(unstable) else EXIT_OK

    def not_holdable(self, allow_unstable: bool = False) -> list[str]:
        """Why a converged posture is not one the robot can hold, a phrase each (empty when
        it can): bars through each other, held cables that would have to push, an unstable
        equilibrium, a singular configuration where a target was asked."""
        why = []
        if not self.feasible:
            pairs = ["-".join(map(str, c.get("pair", ()))) for c in self.collisions]
            if pairs:
                more = f" and {len(pairs) - 6} more" if len(pairs) > 6 else ""
                why.append(f"infeasible: bars collide ({', '.join(pairs[:6])}{more})")
            if self.pushing:
                why.append(f"infeasible: cables would have to push ({', '.join(self.pushing)})")
            if not why:
                why.append("infeasible")
        if not allow_unstable:
            st = self.stability
            if st is not None and not st.stable:
                why.append(f"unstable (smallest eigenvalue {st.min_eigenvalue:.4g})")
            if self.ik and self.ik.get("singular"):
                sv = self.ik.get("singular_values") or []
                why.append(
                    "at a singular configuration (the inputs cannot move the target "
                    f"in every direction: singular values {', '.join(f'{v:.3g}' for v in sv)})"
                )
        return why

    # -- lazy views ---------------------------------------------------------------
    @functools.cached_property
    def _posture(self) -> tuple[dict[str, np.ndarray], dict[str, CableState]]:
        return self.model.posture(*self._solved) if self.model is not None else ({}, {})

    @property
    def nodes(self) -> dict[str, np.ndarray]:
        """Every node's position, name -> [x, y, z] in m (computed on first access)."""
        return self._posture[0]

    @property
    def cables(self) -> dict[str, CableState]:
        """Every cable's law, route length and tension (computed on first access)."""
        return self._posture[1]

    @functools.cached_property
    def bars(self) -> dict[str, BarState]:
        """Axial bar forces (computed on first access; positive = compression)."""
        if self.model is None:
            return {}
        if self.friction is not None:  # each segment pulls with its own tension
            return self.model.bar_forces(
                *self._solved, self.nodes, self.topology, self.friction.segment_tensions_n
            )
        return self.model.bar_forces(*self._solved, self.nodes, self.topology)

    @functools.cached_property
    def collisions(self) -> list[dict]:
        """Bar pairs closer than their diameters (computed on first access)."""
        if self.model is None:
            return []
        return self.model.collisions(self.nodes, self.topology)

    @property
    def feasible(self) -> bool:
        """A posture the robot can have: no two bars through each other, no cable pushing."""
        return not self.collisions and not self.pushing

    @property
    def valid(self) -> bool:
        """Converged, no cable pushing, stable and feasible."""
        return bool(
            self.converged
            and not self.pushing
            and self.stability
            and self.stability.stable
            and self.feasible
        )

    def plate_position(self, plate: str) -> np.ndarray:
        return np.array([self.coordinates[f"{plate}.{c}"] for c in ("x", "y", "z")])

    def to_json(self) -> dict:
        out = {
            "task": self.task,
            "converged": self.converged,
            "iterations": self.iterations,
            "residual_norm": self.residual_norm,
            "reason": self.reason,
            "method": self.method,
            "valid": self.valid,
            "inputs": self.inputs,
            "coordinates": self.coordinates,
            "nodes": {k: [float(v) for v in vec] for k, vec in self.nodes.items()},
            "bars": {k: b.to_json() for k, b in self.bars.items()},
            "cables": {k: c.to_json() for k, c in self.cables.items()},
            "stability": self.stability.to_json() if self.stability else None,
            "slack": self.slack,
            "pushing": self.pushing,
            "feasible": self.feasible,
            "collisions": self.collisions,
            "indeterminate": self.indeterminate,
            "certificate": self.certificate.to_json() if self.certificate is not None else None,
            "status": self.status,
            "nfev": self.nfev,
        }
        if self.ik is not None:
            out["ik"] = self.ik
        if self.clearance is not None:
            out["clearance"] = self.clearance
        if self.friction is not None:
            out.update(self.friction.to_json())
        return out
