"""Forward equilibrium: one solve, its warm start, continuation, slack springs and the result.

The functions take the `Robot` (prismgen.api) as first argument; `Robot.solve` is the face.
A result is built once here (`_result`): the balance certificate (prismgen.statics.certificate), the
minimum-norm forces of statically indeterminate bars, stability, slack and collisions.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING

import numpy as np

from prismgen.errors import SolverInputError
from prismgen.model.topology import CABLE_QUANTITIES, Topology
from prismgen.statics import solver as S

if TYPE_CHECKING:
    from prismgen.api import Robot

from prismgen.model.rotations import euler_of_rotation_parameters
from prismgen.statics.certificate import certify
from prismgen.statics.clearance import bar_collisions
from prismgen.symbolic.spec import layout_of

LAW_INPUT_QUANTITY = {"tension": "tension", "length": "length", "spring": "rest_length"}
# bar-force patterns whose loads are below this fraction of the largest count as self-stress
INDETERMINATE_RCOND = 1e-7


def _as_float(key: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise SolverInputError(f"--set {key}={value!r}: not a number") from None
    if not math.isfinite(v):
        raise SolverInputError(f"--set {key}={value!r}: not a finite number")
    return v


# Plausible ranges of --set values (SI): beyond them a robot of this kind does not exist,
# and the solver would only report a failure that is really bad input.
OVERRIDE_LIMITS = {
    "tension": (0.0, 1e5, "N", False),  # (low, high, unit, low excluded)
    "stiffness": (0.0, 1e8, "N/m", True),
    "rest_length": (0.0, 100.0, "m", True),
    "length": (0.0, 100.0, "m", True),
    "mass": (0.0, 1e4, "kg", False),
    "gravity": (-1e3, 1e3, "m/s^2", False),
}


def checked_value(key: str, value, kind: str) -> float:
    """A --set value as a float within OVERRIDE_LIMITS[kind], else a clear error (exit 2)."""
    v = _as_float(key, value)
    lo, hi, unit, open_low = OVERRIDE_LIMITS[kind]
    if v < lo or (open_low and v == lo):
        why = {"tension": "a cable cannot push", "mass": "a mass cannot be negative"}
        raise SolverInputError(f"--set {key}={value}: {why.get(kind, 'must be positive')}")
    if v > hi or v < -hi:
        raise SolverInputError(
            f"--set {key}={value}: beyond the plausible range (|value| <= {hi:g} {unit})"
        )
    return v


def default_equilibrium(robot: Robot) -> S.EquilibriumResult:
    if robot._default is None:
        robot._default = robot.solve()
    return robot._default


def solve(
    robot,
    overrides: Mapping[str, object] | None = None,
    guess: S.EquilibriumResult | np.ndarray | None = None,
    topology: Topology | None = None,
    stability: bool = True,
) -> S.EquilibriumResult:
    """Forward equilibrium for the file's inputs with `overrides` applied.

    Newton with line search, Levenberg-Marquardt fallback, then continuation in the
    inputs from `guess` (a previous result) when given. Slack springs are re-solved
    as slack (zero tension) and listed in `slack`.
    """
    fast = topology is None and _fast_inputs(robot, overrides)
    if fast is not None and fast is not False:
        topo, p = robot.topology, fast
    else:
        ref = guess if isinstance(guess, S.EquilibriumResult) else None
        topo = topology or robot.effective_topology(overrides, ref)
        p = robot.input_vector(topo)
    jac0 = None
    if isinstance(guess, S.EquilibriumResult):
        x0, jac0 = _warm_start(robot, guess, p)
    elif guess is not None:
        x0 = np.asarray(guess, dtype=float)
    else:
        x0 = robot.initial_x(topo)
    res = None
    if guess is None and topology is None and overrides and _switches_laws(overrides):
        # a law switched to the value it has at the file's own equilibrium: that
        # equilibrium solves the switched problem; start there
        base = robot.default_equilibrium()
        if base.converged and base.p.shape == p.shape:
            res = _solve_p(robot, p, base.x.copy())
            if not res.converged:
                res = None
    if res is None:
        res = _solve_p(robot, p, x0, jac0)
    if not res.converged and isinstance(guess, S.EquilibriumResult) and guess.converged:
        res = _continuation(robot, guess.x, guess.p, p)
    elif not res.converged and guess is None and overrides:
        # a cold start for changed inputs: continue from the file's own equilibrium
        base = robot.default_equilibrium()
        if base.converged and base.p.shape == p.shape:
            cont = _continuation_laws(robot, base.x, base.p, p)
            if cont.converged:
                res = cont
            else:
                res.reason += f"; from the file's own equilibrium: {cont.reason}"
    res, p, slack = _settle_slack(robot, res, p, lambda pp, xx: _solve_p(robot, pp, xx))
    return _result(robot, res, p, topo, stability=stability, extra_slack=slack)


def _switches_laws(overrides: Mapping[str, object]) -> bool:
    return any(str(k).endswith(".law") for k in overrides)


def _continuation_laws(
    robot, x_start: np.ndarray, p_start: np.ndarray, p_end: np.ndarray
) -> S.NewtonResult:
    """Continuation from a solved point to new inputs, laws switched first.

    The law selectors are not interpolated (a blend of two laws is no law): they are
    switched at the start, with each switched cable's value set to what it has at the
    start posture, so the start still solves the switched problem; then the values
    move to p_end's.
    """
    mod = robot.module
    sel = robot._law_selectors
    p_mid = p_start.copy()
    p_mid[sel] = p_end[sel]
    layout = layout_of(mod)
    w_old, w_new = layout.weights(p_start), layout.weights(p_end)
    new_law = {law: layout.has_law(p_end, law) for law in layout.laws}
    k_new = layout.value(p_end, "stiffness")
    lengths = mod.cable_lengths(x_start[: mod.NQ])
    t_start = x_start[mod.NQ + mod.NB :]
    for c in range(mod.NC):
        if np.array_equal(w_old[c], w_new[c]):
            continue
        if new_law["tension"][c]:
            p_mid[layout.value_index(c, "tension")] = max(float(t_start[c]), 0.0)
        elif new_law["length"][c]:
            p_mid[layout.value_index(c, "length")] = lengths[c]
        elif new_law["spring"][c] and k_new[c] > 0:
            p_mid[layout.value_index(c, "stiffness")] = k_new[c]
            p_mid[layout.value_index(c, "rest_length")] = lengths[c] - t_start[c] / k_new[c]
    x0 = x_start.copy()
    first = _solve_p(robot, p_mid, x0)
    if not first.converged:
        first.reason = f"switching the laws at the start posture: {first.reason}"
        return first
    if np.array_equal(p_mid, p_end):
        return first
    return _continuation(robot, first.x, p_mid, p_end)


def _settle_slack(
    robot, res: S.NewtonResult, p: np.ndarray, resolve: Callable
) -> tuple[S.NewtonResult, np.ndarray, list[str]]:
    """Springs as a complementarity problem: slack exactly when L <= L0.

    A spring with negative tension is made slack (zero tension) and the posture solved
    again; a slack spring that the new posture stretches past its rest length is made a
    spring again. Repeats until no spring changes (or gives up, saying so).
    `resolve(p, x0) -> NewtonResult`. Returns the result, its inputs and the slack list.
    """
    mod = robot.module
    orig = p.copy()
    p = p.copy()
    layout = layout_of(mod)
    springs = layout.has_law(orig, "spring")
    rest = layout.value(orig, "rest_length")
    if not springs.any():
        return res, p, []
    slack = np.zeros(mod.NC, dtype=bool)
    tol_t, tol_l = 1e-9, 1e-10
    for _ in range(2 * mod.NC + 2):
        if not res.converged:
            break
        t = res.x[mod.NQ + mod.NB :]
        lengths = mod.cable_lengths(res.x[: mod.NQ])
        make_slack = springs & ~slack & (t < -tol_t)
        make_taut = slack & (lengths > rest + tol_l)
        if not (make_slack.any() or make_taut.any()):
            return res, p, [mod.CABLE_NAMES[c] for c in np.flatnonzero(slack)]
        for c in np.flatnonzero(make_slack | make_taut):
            if make_slack[c]:  # a slack spring: zero tension
                layout.set_tension(p, c, 0.0)
            else:
                layout.copy_cable(p, orig, c)
        slack = (slack | make_slack) & ~make_taut
        res = resolve(p, res.x)
    else:
        res = dataclasses.replace(
            res,
            converged=False,
            reason="the set of slack springs did not settle (a spring keeps switching "
            "between slack and taut)",
        )
    return res, p, [mod.CABLE_NAMES[c] for c in np.flatnonzero(slack)]


def _fast_inputs(robot: Robot, overrides) -> np.ndarray | bool | None:
    """p for overrides that only change cable values of the file's laws (no copies)."""
    if robot._p0 is None:
        robot._p0 = robot.input_vector(robot.topology)
    if not overrides:
        return robot._p0.copy()
    p = robot._p0.copy()
    for key, value in overrides.items():
        idx = robot._input_index.get(key)
        if idx is None or key.endswith(".law") or key.rpartition(".")[2] not in CABLE_QUANTITIES:
            return False
        p[idx] = checked_value(key, value, key.rpartition(".")[2])
    return p


def _warm_start(
    robot, guess: S.EquilibriumResult, p: np.ndarray
) -> tuple[np.ndarray, np.ndarray | None]:
    """Start from a previous solution; with its Jacobian when the laws are the same
    (the first Newton step is then a chord step with it: a tangent predictor)."""
    x = guess.x.copy()
    if (
        guess.predictor_jacobian is not None
        and guess.p.shape == p.shape
        and np.array_equal(guess.p[robot._law_selectors], p[robot._law_selectors])
    ):
        return x, guess.predictor_jacobian
    # tensions fixed by the new law values start at those values
    mod = robot.module
    layout = layout_of(mod)
    t = x[mod.NQ + mod.NB :]
    fixed = layout.has_law(p, "tension")
    t[fixed] = layout.value(p, "tension")[fixed]
    return x, None


def _solve_warm(robot: Robot, guess: S.EquilibriumResult, p: np.ndarray) -> S.NewtonResult:
    return _solve_p(robot, p, *_warm_start(robot, guess, p))


def _fun(robot: Robot, p: np.ndarray) -> Callable:
    mod = robot.module

    def fun(x):
        return mod.residual_and_jacobians(x, p)

    return fun


def _solve_p(
    robot, p: np.ndarray, x0: np.ndarray, jac0: np.ndarray | None = None
) -> S.NewtonResult:
    """Newton, then homotopy from the guess, then LM, under one evaluation budget."""
    mod = robot.module
    return S.solve_robust(
        _fun(robot, p),
        x0,
        S.row_scale(mod, p),
        robot.options,
        mod.NQ,
        residual=lambda x: mod.residual(x, p),
        jac0=jac0,
    )


def _continuation(
    robot, x_start: np.ndarray, p_start: np.ndarray, p_end: np.ndarray
) -> S.NewtonResult:
    """Step the inputs from a solved point to the target (prismgen.statics.solver.continuation)."""
    return S.continuation(
        functools.partial(_fun, robot),
        lambda p: S.row_scale(robot.module, p),
        x_start,
        p_start,
        p_end,
        robot.options,
        robot.module.NQ,
    )


def _result(
    robot,
    res: S.NewtonResult,
    p: np.ndarray,
    topo: Topology,
    stability: bool = True,
    extra_slack: list[str] | None = None,
    task: str = "solve",
) -> S.EquilibriumResult:
    mod = robot.module
    indeterminate, n_selfstress = "", 0
    if res.converged:
        res = _canonical_rotations(robot, res)
    if res.converged and mod.NB:
        res, indeterminate, n_selfstress = _minimum_norm_forces(robot, res, p)
    x = res.x.copy()
    xk = x.copy()  # the lazy parts below keep their own copy (result.x may be changed)
    q = xk[: mod.NQ]
    t = xk[mod.NQ + mod.NB :]
    laws = _laws(robot, p)

    @functools.cache
    def kinematics():
        nodes_arr, lengths = mod.node_positions_and_cable_lengths(q)
        nodes = dict(zip(mod.NODE_NAMES, nodes_arr))
        cables = {
            c: S.CableState(law, length, tension)
            for c, law, length, tension in zip(mod.CABLE_NAMES, laws, lengths.tolist(), t.tolist())
        }
        return nodes, cables

    lam = xk[mod.NQ : mod.NQ + mod.NB]
    p_copy = p.copy()

    def bars():
        return _bar_forces(robot, kinematics()[0], t, lam, p_copy, topo)

    cert = None
    converged, reason = res.converged, res.reason
    if converged and res.residual_norm >= robot.options.tol:
        converged = False
        reason = f"residual {res.residual_norm:.3g} above the tolerance {robot.options.tol:g}"
    if converged:
        nodes_arr = mod.node_positions(q)
        cert = certify(robot._certificate_plan, nodes_arr, t, xk[mod.NQ : mod.NQ + mod.NB], p)
        if not cert.passed:
            converged = False
            reason = (
                f"not an equilibrium (balance certificate failed at {cert.worst}: "
                f"{cert.worst_detail}); the solver's residual was {res.residual_norm:.3g}"
            )
    if not converged and res.converged:
        res = dataclasses.replace(res, converged=False, reason=reason)
    stab = None
    jac = res.jac
    if stability and res.converged:
        if jac is None:
            jac = mod.residual_D_unknowns(x, p)
        stab = S.stability(mod, x, p, jac=jac)
    slack = sorted(set(extra_slack or []))
    inputs = {}
    actuated = robot._actuated_inputs_cached(topo)
    for name in actuated:
        cable, _, qty = name.rpartition(".")
        i = robot._input_index.get(name)
        inputs[name] = float(p[i]) if i is not None else float("nan")
        if qty == "length" and not res.converged:
            # at an equilibrium the route length equals the held length (to the
            # tolerance); elsewhere report where the wire actually is
            inputs[name] = kinematics()[1][cable].length_m
    pushing = list(cert.pushing) if cert is not None else []
    coords = dict(zip(mod.COORDINATE_NAMES, q.tolist()))
    if mod.PLATE_NAMES:  # the plates' x-y-z Euler angles, derived from their rotations
        for pl, col in zip(mod.PLATE_NAMES, robot._rotation_columns):
            angles = euler_of_rotation_parameters(*q[col : col + 3].tolist())
            for c, v in zip("xyz", angles):
                coords[f"{pl}.phi_{c}"] = v
    reason = res.reason
    if res.converged and pushing:
        reason = (
            "converged, but held-length cables "
            + ", ".join(pushing)
            + " would have to push (negative tension): not a posture wires can hold"
        )
    elif res.converged and slack:
        reason = "converged; slack (zero tension): " + ", ".join(slack)
    if cert is not None and cert.locked_joints:
        reason += (
            "; universal joints at their lock posture (bar along the first joint axis): "
            + ", ".join(cert.locked_joints)
        )
    if indeterminate:
        reason += "; " + indeterminate
    topo_ref = topo

    def collisions():
        return bar_collisions(topo_ref, kinematics()[0])

    return S.EquilibriumResult(
        converged=res.converged,
        iterations=res.iterations,
        residual_norm=res.residual_norm,
        reason=reason,
        x=x,
        p=p.copy(),
        coordinates=coords,
        kinematics_fn=kinematics,
        bars_fn=bars,
        stability=stab,
        slack=slack,
        method=res.method,
        task=task,
        inputs=inputs,
        jacobian=jac,
        predictor_jacobian=jac if jac is not None else res.near_jac,
        certificate=cert,
        indeterminate=n_selfstress,
        pushing=pushing,
        collisions_fn=collisions,
    )


def _canonical_rotations(robot: Robot, res: S.NewtonResult) -> S.NewtonResult:
    """Rotation parameters past a half turn (|rho| > 4) to their shadow set (same rotation).

    The chart is singular only at a full turn; keeping |rho| <= 4 keeps every stored
    posture (and every warm start from it) far from that.
    """
    cols = robot._rotation_columns
    if not cols or all(float(res.x[i : i + 3] @ res.x[i : i + 3]) <= 16.0 for i in cols):
        return res
    x = res.x.copy()
    for i in cols:
        rho = x[i : i + 3]
        ss = float(rho @ rho)
        if ss > 16.0:
            x[i : i + 3] = -16.0 * rho / ss
    return dataclasses.replace(res, x=x, jac=None, near_jac=None)


def _minimum_norm_forces(
    robot, res: S.NewtonResult, p: np.ndarray
) -> tuple[S.NewtonResult, str, int]:
    """Remove a robot-stress among the loop-closing bars from a converged solution.

    When the closure bars' length constraints are dependent (e.g. four bars between two
    plates), the posture is determined but the bar forces are not: the Jacobian is
    singular along a pattern of bar forces that balances itself. Newton then returns
    forces of arbitrary size. Keep the minimum-norm forces and say so.
    """
    mod = robot.module
    jac = res.jac if res.jac is not None else mod.residual_D_unknowns(res.x, p)
    forces = slice(mod.NQ, mod.NQ + mod.NB)
    a = jac[: mod.NQ, forces]  # generalized forces per unit bar force (linear in them)
    sv = np.linalg.svd(a, compute_uv=False)
    rank = int(np.sum(sv > INDETERMINATE_RCOND * max(sv[0], 1e-300))) if sv.size else 0
    k = mod.NB - rank
    if k <= 0:
        return res, "", 0
    # the bar forces of least norm that balance the same loads: one answer for a
    # posture, however Newton reached it (cold or warm)
    # the loads without the bar forces, evaluated as such (not as r - a lambda: with a near
    # self-stress lambda can be of order MN, and the difference would lose the loads)
    x = res.x.copy()
    x[forces] = 0.0
    loads = mod.residual(x, p)[: mod.NQ]
    lam, *_ = np.linalg.lstsq(a, -loads, rcond=INDETERMINATE_RCOND)
    x[forces] = lam
    norm = float(np.max(np.abs(mod.residual(x, p) * S.row_scale(mod, p))))
    plural = "s" if k > 1 else ""
    if not norm < robot.options.tol:
        return (
            res,
            (
                f"the bar forces are nearly statically indeterminate ({k} near robot-stress "
                f"pattern{plural}): the forces reported are ill-conditioned"
            ),
            k,
        )
    out = dataclasses.replace(res, x=x, jac=None, residual_norm=norm)
    return (
        out,
        (
            f"the bar forces are statically indeterminate ({k} robot-stress pattern{plural}): "
            "the minimum-norm forces are reported, and the stability report assumes no such "
            "prestress"
        ),
        k,
    )


def _laws(robot: Robot, p: np.ndarray) -> list[str]:
    return layout_of(robot.module).laws_of(p)


def _bar_forces(robot: Robot, nodes, t, lam, p, topo: Topology) -> dict[str, S.BarState]:
    """Axial force at mid-bar (positive = compression), from node equilibrium."""
    mod = robot.module
    g = p[layout_of(mod).gravity]
    masses = dict(zip(mod.INPUT_NAMES, p))
    force = {n: masses[f"{n}.mass"] * g for n in mod.NODE_NAMES}
    for c, cable in enumerate(topo.cables):
        for a, b in cable.segments():
            d = nodes[b] - nodes[a]
            u = d / max(np.linalg.norm(d), 1e-15)
            force[a] = force[a] + t[c] * u
            force[b] = force[b] - t[c] * u
    out: dict[str, S.BarState] = {}
    closure = {b: i for i, b in enumerate(mod.CLOSURE_NAMES)}
    children: dict[str, list] = {}
    for bar in topo.bars:
        if topo.bar_kind(bar) == "rooted":
            children.setdefault(bar.ends[0], []).append(bar)
    load: dict[str, np.ndarray] = {}

    def tip_load(bar) -> np.ndarray:
        """External force on the bar through its tip node (incl. bars hanging from it)."""
        if bar.name in load:
            return load[bar.name]
        tip = bar.ends[1]
        f = force[tip].copy()
        for child in children.get(tip, []):
            f = f + tip_load(child) + bar_weight(child)
        load[bar.name] = f
        return f

    def bar_weight(bar) -> np.ndarray:
        return masses[f"{bar.name}.mass"] * g

    for bar in topo.bars:
        a, b = bar.ends
        e = nodes[b] - nodes[a]
        e = e / max(np.linalg.norm(e), 1e-15)
        if bar.name in closure:
            f = -float(lam[closure[bar.name]])
        else:
            f = -float((tip_load(bar) + 0.5 * bar_weight(bar)) @ e)
        out[bar.name] = S.BarState((a, b), f)
    return out
