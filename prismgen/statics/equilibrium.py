"""Forward equilibrium: one solve, its warm start, continuation, slack springs and the result.

The functions take the statics model value (prismgen.statics.system.System) as first
argument; `prismgen.api.Robot.solve` is the face. A result is built once here
(`build_result`): the balance certificate (prismgen.statics.certificate), the
minimum-norm forces of statically indeterminate bars, stability, slack; its nodes,
cables, bars and collisions are lazy views computed by the System.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Mapping

import numpy as np

from prismgen.errors import SolverInputError
from prismgen.model.overrides import actuation_laws, classify_overrides, with_overrides
from prismgen.model.quantities import checked_value, unread_value_problem
from prismgen.model.rotations import euler_of_rotation_parameters
from prismgen.model.topology import Topology
from prismgen.statics import friction
from prismgen.statics import solver as S
from prismgen.statics.certificate import certify
from prismgen.statics.slack import settle_springs
from prismgen.statics.system import System, read_values_of
from prismgen.symbolic.spec import layout_of

GEOMETRY_FIELDS = ("length",)  # bar fields compiled into the generated code (--set BAR.length)
# bar-force patterns whose loads are below this fraction of the largest count as self-stress
INDETERMINATE_RCOND = 1e-7


def default_equilibrium(system: System) -> S.EquilibriumResult:
    """The equilibrium of the file's own inputs (solved once, then remembered)."""
    if system.default_result is None:
        system.default_result = solve(system)
    return system.default_result


def effective_topology(
    system: System,
    overrides: Mapping[str, object] | None,
    reference: S.EquilibriumResult | None = None,
) -> Topology:
    """The topology with --set overrides applied (laws, values, masses, gravity; parsed by
    prismgen.model.overrides).

    A law switched without its value takes it from `reference` (or the file's own
    equilibrium): `a1.law=length` holds a1 at its current length, `p1.law=spring`
    sets the rest length that reproduces its current tension.
    """
    return _effective_topology(system, overrides, reference)[0]


def _effective_topology(
    system: System,
    overrides: Mapping[str, object] | None,
    reference: S.EquilibriumResult | None = None,
) -> tuple[Topology, bool]:
    """effective_topology, and the result a held value was taken from (`reference` or the
    file's own equilibrium), None when every value came from the overrides and the file."""
    topo = system.topology
    if not overrides:
        return topo, None
    used_reference = False
    items = classify_overrides(topo, overrides)
    for o in items:
        if o.kind == "bar_length":
            raise SolverInputError(
                f"--set {o.key}: bar lengths are geometry compiled into the generated code; "
                "apply them with Robot.with_geometry (the CLI's --set does)"
            )
    laws_set = {o.name: o.value for o in items if o.kind == "law"}
    topo = with_overrides(topo, items)
    cables = {c.name: c for c in topo.cables}
    if laws_set:
        need_ref = any(
            (law == "length" and cables[c].length_m is None)
            or (
                law == "spring"
                and (cables[c].rest_length_m is None or cables[c].stiffness_n_per_m is None)
            )
            for c, law in laws_set.items()
        )
        # values given explicitly in the same --set win; missing ones come from a posture
        explicit = {
            k.rpartition(".")[0] for k in overrides if k.endswith((".length", ".rest_length"))
        }
        need_ref = need_ref or any(
            c not in explicit
            and law in ("length", "spring")
            and system.topology.cable(c).law != law
            for c, law in laws_set.items()
        )
        ref = reference
        if need_ref and ref is None:
            ref = default_equilibrium(system)
            if not ref.converged:
                raise SolverInputError(
                    "cannot take the held value of a switched law from the file's own equilibrium: "
                    f"it did not converge ({ref.reason}); give the value with --set"
                )
        for c, law in laws_set.items():
            cab = dataclasses.replace(cables[c], law=law)
            if law == "length" and (
                c not in explicit
                and (cab.length_m is None or system.topology.cable(c).law != "length")
            ):
                cab = cab.with_value("length", ref.cables[c].length_m)
                used_reference = True
            if law == "spring":
                if cab.stiffness_n_per_m is None:
                    raise SolverInputError(f"--set {c}.law=spring needs {c}.stiffness")
                if c not in explicit and (
                    cab.rest_length_m is None or system.topology.cable(c).law != "spring"
                ):
                    st = ref.cables[c]
                    cab = cab.with_value(
                        "rest_length", st.length_m - st.tension_n / cab.stiffness_n_per_m
                    )
                    used_reference = True
            if law == "tension" and cab.tension_n is None:
                if ref is None:
                    ref = reference or default_equilibrium(system)
                cab = cab.with_value("tension", max(ref.cables[c].tension_n, 0.0))
                used_reference = True
            cables[c] = cab
    for o in items:  # a value the cable's law does not read would be silently ignored
        if o.kind == "cable":
            problem = unread_value_problem(
                o.name, cables[o.name].law, o.field, " (or --actuation tension: the file's laws)"
            )
            if problem:
                raise SolverInputError(f"--set {o.key}: {problem}")
    return (
        dataclasses.replace(topo, cables=tuple(cables[c.name] for c in topo.cables)),
        ref if used_reference else None,
    )


def actuated(system: System, choice: str = "file") -> System:
    """The system driven as `choice` says (model.overrides.actuation_laws): the design's
    cables under the actuation's laws, each switched law's held value (a servo's length, a
    spring's rest length) from the design's own equilibrium. Its topology's `actuation` is
    "tension" (its cables' laws are the actuation's)."""
    laws = actuation_laws(system.topology, choice)
    topo = effective_topology(system, laws) if laws else system.topology
    # its cables now carry the actuation's laws: as written ("tension"), so that a System
    # or Robot made from this topology again does not apply an actuation twice
    if topo.actuation == "tension" and not laws:
        return system
    return System(dataclasses.replace(topo, actuation="tension"), system.module, system.options)


def solve(
    system: System,
    overrides: Mapping[str, object] | None = None,
    guess: S.EquilibriumResult | np.ndarray | None = None,
    topology: Topology | None = None,
    stability: bool = True,
    history: friction.FrictionState | None = None,
) -> S.EquilibriumResult:
    """Forward equilibrium for the file's inputs with `overrides` applied.

    Newton with line search, Levenberg-Marquardt fallback, then continuation in the
    inputs from `guess` (a previous result) when given. Slack springs are re-solved
    as slack (zero tension) and listed in `slack`.

    With friction at the pulleys (prismgen.statics.friction) the answer depends on the
    cables' state: `history` (a FrictionState), else a friction `guess`'s, else the
    frictionless equilibrium of the same inputs (every contact sticking there).
    """
    fast = topology is None and _fast_inputs(system, overrides)
    fric = None
    if fast is False and topology is None:
        # friction keys are the topology's (one per set of them, remembered), the rest
        # cable values: the fast path for those
        fric = {k: v for k, v in overrides.items() if k == "friction" or k.endswith(".mu")}
        if fric and len(fric) < len(overrides):
            fast = _fast_inputs(system, {k: v for k, v in overrides.items() if k not in fric})
        elif fric:
            fast = system.base_inputs.copy()
    switched = None
    if fast is False and topology is None and not fric:
        switched = _switched_inputs(
            system, overrides, guess if isinstance(guess, S.EquilibriumResult) else None
        )
    if fast is not None and fast is not False and fric:
        topo, p = system.friction_topology(fric, effective_topology), fast
    elif fast is not None and fast is not False:
        topo, p = system.topology, fast
    elif switched is not None:
        topo, p = switched
    else:
        ref = guess if isinstance(guess, S.EquilibriumResult) else None
        topo = topology or effective_topology(system, overrides, ref)
        p = system.input_vector(topo)
    if topo.has_friction:
        carried = history
        if carried is None and isinstance(guess, S.EquilibriumResult) and guess.friction:
            carried = guess.friction.state
        if carried is not None:
            start = guess if isinstance(guess, S.EquilibriumResult) else None
            x0 = start.x if start is not None else None
            if x0 is None or x0.size != system.module.NX:
                base = solve(system, topology=frictionless(topo), stability=False)
                x0 = base.x
            fr = start.friction if start is not None else None
            extra0 = fr.extra if fr is not None else None
            jac0 = fr.predictor_jacobian if fr is not None and carried is fr.state else None
            return _solve_friction(system, topo, p, x0, extra0, carried, stability, jac0)
    jac0 = None
    if isinstance(guess, S.EquilibriumResult):
        x0, jac0 = _warm_start(system, guess, p)
    elif guess is not None:
        x0 = np.asarray(guess, dtype=float)
    else:
        x0 = system.initial_x(topo)
    res = None
    if guess is None and topology is None and overrides and _switches_laws(overrides):
        # a law switched to the value it has at the file's own equilibrium: that
        # equilibrium solves the switched problem; start there
        base = default_equilibrium(system)
        if base.converged and base.p.shape == p.shape:
            res = solve_inputs(system, p, base.x.copy())
            if not res.converged:
                res = None
    if res is None:
        res = solve_inputs(system, p, x0, jac0)
    if not res.converged and isinstance(guess, S.EquilibriumResult) and guess.converged:
        res = continuation(system, guess.x, guess.p, p)
    elif not res.converged and guess is None and overrides:
        # a cold start for changed inputs: continue from the file's own equilibrium
        base = default_equilibrium(system)
        if base.converged and base.p.shape == p.shape:
            cont = _continuation_laws(system, base.x, base.p, p)
            if cont.converged:
                res = cont
            else:
                res.reason += f"; from the file's own equilibrium: {cont.reason}"
    p_file = p
    res, p, slack = settle_springs(
        system.module, res, p, lambda p_new, last: solve_inputs(system, p_new, last.x)
    )
    if topo.has_friction:
        if not res.converged:
            # no frictionless equilibrium at these inputs (friction may still hold the robot,
            # e.g. a load held by a counterweight that is off balance): the cables' state is
            # the file's own frictionless equilibrium's, the robot at rest there before the
            # inputs changed
            base = solve(system, topology=frictionless(system.topology), stability=False)
            if not base.converged:
                return build_result(system, res, p, topo, stability=stability, extra_slack=slack)
            res = base
        plan = system.friction_plan(topo)
        state = friction.initial_state(plan, system.module, res.x)
        return _solve_friction(system, topo, p_file, res.x, None, state, stability)
    return build_result(system, res, p, topo, stability=stability, extra_slack=slack)


def frictionless(topo: Topology) -> Topology:
    """`topo` with frictionless pulleys (the same generated module)."""
    return dataclasses.replace(
        topo, cables=tuple(dataclasses.replace(c, friction=None) for c in topo.cables)
    )


def solve_friction_from(
    system: System,
    topo: Topology,
    p: np.ndarray,
    guess: S.EquilibriumResult,
    stability: bool = True,
) -> S.EquilibriumResult:
    """The friction equilibrium at inputs p from a friction result's posture and state (a
    motion's next row: the cables carry their state from row to row)."""
    return _solve_friction(
        system, topo, p, guess.x, guess.friction.extra, guess.friction.state, stability,
        guess.friction.predictor_jacobian,
    )  # fmt: skip


def _solve_friction(
    system: System,
    topo: Topology,
    p: np.ndarray,
    x0: np.ndarray,
    extra0: np.ndarray | None,
    state: friction.FrictionState,
    stability: bool,
    jac0: np.ndarray | None = None,
) -> S.EquilibriumResult:
    """The friction equilibrium at inputs p from the cables' `state` (springs that would
    push made slack, as without friction), its result with the friction report; `jac0`, a
    previous friction Jacobian, predicts the first step."""
    plan = system.friction_plan(topo)
    last: dict = {}

    def run(p_new: np.ndarray, x_start: np.ndarray, extra_start, j0=None) -> S.NewtonResult:  # noqa: ANN001
        sol = friction.solve(system, plan, p_new, state, x_start, extra_start, jac0=j0)
        last["sol"] = sol
        return sol.res

    first = run(p, x0, extra0, jac0)
    res, p, slack = settle_springs(
        system.module, first, p, lambda p_new, r: run(p_new, r.x, last["sol"].extra)
    )
    return build_result(
        system,
        res,
        p,
        topo,
        stability=stability,
        extra_slack=slack,
        friction_of=(plan, last["sol"]),
    )


def _switches_laws(overrides: Mapping[str, object]) -> bool:
    return any(str(k).endswith(".law") for k in overrides)


def _continuation_laws(
    system: System, x_start: np.ndarray, p_start: np.ndarray, p_end: np.ndarray
) -> S.NewtonResult:
    """Continuation from a solved point to new inputs, laws switched first.

    The law selectors are not interpolated (a blend of two laws is no law): they are
    switched at the start, with each switched cable's value set to what it has at the
    start posture, so the start still solves the switched problem; then the values
    move to p_end's.
    """
    mod = system.module
    sel = system.law_selectors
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
    first = solve_inputs(system, p_mid, x0)
    if not first.converged:
        first.reason = f"switching the laws at the start posture: {first.reason}"
        return first
    if np.array_equal(p_mid, p_end):
        return first
    return continuation(system, first.x, p_mid, p_end)


def _fast_inputs(
    system: System, overrides: Mapping[str, object] | None
) -> np.ndarray | bool | None:
    """p for overrides that only change cable values of the file's laws (no copies)."""
    if not overrides:
        return system.base_inputs.copy()
    p = system.base_inputs.copy()
    read = system.read_values
    for key, value in overrides.items():
        idx = system.input_index.get(key)
        if idx is None or key not in read:  # (a law, another kind, a value not read)
            return False
        p[idx] = _cable_value(key, value)
    return p


def _cable_value(key: str, value: object) -> float:
    """A --set CABLE.QUANTITY value, checked against its quantity's bounds."""
    return checked_value(key, value, key.rpartition(".")[2])


SWITCHED_MEMO_SIZE = 64  # law-switch patterns remembered per System


def _switched_inputs(
    system: System,
    overrides: Mapping[str, object],
    reference: S.EquilibriumResult | None,
) -> tuple[Topology, np.ndarray] | None:
    """(topology, p) for overrides that switch cable laws and set cable values (a servo
    loop's `a1.law=length, a1.length=...` at every step), None for any other kind.

    The topology depends only on the laws, on which values are given (not on the values)
    and on the posture the other held values come from (the same result object): it is
    built once per such pattern and remembered; each call then writes its values into a
    copy of that topology's p, checked as effective_topology checks them.
    """
    laws, values = [], []
    for key, value in overrides.items():
        if key.endswith(".law"):
            laws.append((key, str(value)))
        else:
            values.append(key)
    if not laws:
        return None
    memo_key = (tuple(sorted(laws)), tuple(sorted(values)))
    memo = system.switched_topologies
    hit = memo.get(memo_key)
    if hit is not None and (
        hit[2] is None
        or hit[2] is reference
        or (reference is None and hit[2] is system.default_result)
    ):
        topo, base, _ = hit
        p = base.copy()
        index = system.input_index
        for key in values:
            p[index[key]] = _cable_value(key, overrides[key])
        return topo, p
    topo, source = _effective_topology(system, overrides, reference)
    p = system.input_vector(topo)
    read = read_values_of(topo)
    if all(k in system.input_index and k in read for k in values):
        if len(memo) >= SWITCHED_MEMO_SIZE:
            memo.clear()
        base = p.copy()
        base.flags.writeable = False
        memo[memo_key] = (topo, base, source)  # (source: kept alive, compared by identity)
    return topo, p


def _warm_start(
    system: System, guess: S.EquilibriumResult, p: np.ndarray
) -> tuple[np.ndarray, np.ndarray | None]:
    """Start from a previous solution; with its Jacobian when the laws are the same
    (the first Newton step is then a chord step with it: a tangent predictor)."""
    x = guess.x.copy()
    sel = system.law_selectors
    if (
        guess.predictor_jacobian is not None
        and guess.p.shape == p.shape
        and bool((guess.p[sel] == p[sel]).all())
    ):
        return x, guess.predictor_jacobian
    # tensions fixed by the new law values start at those values
    mod = system.module
    layout = layout_of(mod)
    t = x[mod.NQ + mod.NB :]
    fixed = layout.has_law(p, "tension")
    t[fixed] = layout.value(p, "tension")[fixed]
    return x, None


def solve_warm(system: System, guess: S.EquilibriumResult, p: np.ndarray) -> S.NewtonResult:
    """Newton at inputs p from a previous result (with its Jacobian as the predictor when
    the laws are the same)."""
    return solve_inputs(system, p, *_warm_start(system, guess, p))


def _fun(system: System, p: np.ndarray) -> Callable:
    mod = system.module

    def fun(x):
        return mod.residual_and_jacobians(x, p)

    return fun


def solve_inputs(
    system: System, p: np.ndarray, x0: np.ndarray, jac0: np.ndarray | None = None
) -> S.NewtonResult:
    """Newton at inputs p from x0, then homotopy from the guess, then LM, under one
    evaluation budget (prismgen.statics.solver.solve_robust). No slack springs, no result."""
    mod = system.module
    return S.solve_robust(
        _fun(system, p),
        x0,
        S.row_scale(mod, p),
        system.options,
        mod.NQ,
        residual=lambda x: mod.residual(x, p),
        jac0=jac0,
    )


def continuation(
    system: System, x_start: np.ndarray, p_start: np.ndarray, p_end: np.ndarray
) -> S.NewtonResult:
    """Step the inputs from a solved point to the target (prismgen.statics.solver.continuation)."""
    return S.continuation(
        functools.partial(_fun, system),
        functools.partial(S.row_scale, system.module),
        x_start,
        p_start,
        p_end,
        system.options,
        system.module.NQ,
    )


def failure_causes(system: System, x: np.ndarray, p: np.ndarray) -> list[str]:
    """What a failed solve's last iterate shows, in a roboticist's words: the equations it
    could not meet (the largest residual rows, as forces in N and lengths in mm), held
    cables that would have to push, a degenerate geometry."""
    mod = system.module
    nq, nb = mod.NQ, mod.NB
    if not np.all(np.isfinite(x)):
        return ["the iterate left the model's range (non-finite coordinates or tensions)"]
    f = mod.residual(x, p)
    if not np.all(np.isfinite(f)):
        return ["the geometry degenerated (a cable segment or bar of zero length)"]
    scaled = np.abs(f * S.row_scale(mod, p))
    names = list(mod.UNKNOWN_NAMES)
    layout = layout_of(mod)
    holds = layout.holds_length(p)
    laws = layout.laws_of(p)
    out = []
    for i in np.argsort(-scaled)[:3].tolist():
        if not scaled[i] > 10 * system.options.tol:
            break
        if i < nq and names[i].endswith((".x", ".y", ".z")):
            out.append(f"the force balance along {names[i]} is off by {scaled[i]:.3g} N")
        elif i < nq:  # a rotation parameter or joint angle: a moment
            out.append(f"the moment balance about {names[i]} is off by {scaled[i]:.3g} N m")
        elif i < nq + nb:
            bar = mod.CLOSURE_NAMES[i - nq]
            out.append(f"bar {bar}'s length is off by {abs(f[i]) * 1e3:.3g} mm")
        else:
            c = i - nq - nb
            cable = mod.CABLE_NAMES[c]
            if holds[c]:
                out.append(f"cable {cable}'s held length is off by {abs(f[i]) * 1e3:.3g} mm")
            else:
                out.append(f"cable {cable}'s {laws[c]} law is off by {abs(f[i]):.3g} N")
    t = x[nq + nb :]
    pushing = [
        f"{mod.CABLE_NAMES[c]} ({t[c]:.3g} N)"
        for c in np.flatnonzero(holds & (t < -10 * system.options.tol)).tolist()
    ]
    if pushing:
        out.append("held cables would have to push to keep their lengths: " + ", ".join(pushing))
    return out


def build_result(
    system: System,
    res: S.NewtonResult,
    p: np.ndarray,
    topo: Topology,
    stability: bool = True,
    extra_slack: list[str] | None = None,
    task: str = "solve",
    friction_of: tuple | None = None,
) -> S.EquilibriumResult:
    """The EquilibriumResult of a Newton result at inputs p for topology `topo`: rotations
    made canonical, minimum-norm bar forces, the balance certificate, stability (when
    asked), the actuated inputs, plate Euler angles and the reason in words."""
    mod = system.module
    indeterminate, n_selfstress = "", 0
    if res.converged:
        res = _canonical_rotations(system, res)
    if res.converged and mod.NB and friction_of is None:
        res, indeterminate, n_selfstress = _minimum_norm_forces(system, res, p)
    x = res.x
    q = x[: mod.NQ]
    t = x[mod.NQ + mod.NB :]
    cert = report = None
    converged, reason = res.converged, res.reason
    if converged and res.residual_norm >= system.options.tol:
        converged = False
        reason = f"residual {res.residual_norm:.3g} above the tolerance {system.options.tol:g}"
    if converged:
        nodes_arr = mod.node_positions(q)
        seg_t = contacts = None
        if friction_of is not None:
            fplan, fsol = friction_of
            report = friction.report(system, fplan, x, fsol)
            seg_t = friction.certificate_tensions(fplan, topo, x, fsol.extra)
            contacts = friction.contact_checks(system, fplan, x, fsol.extra, report.pulleys)
        cert = certify(
            system.certificate_plan, nodes_arr, t, x[mod.NQ : mod.NQ + mod.NB], p, seg_t, contacts
        )
        if not cert.passed:
            converged = False
            reason = (
                f"not an equilibrium (balance certificate failed at {cert.worst}: "
                f"{cert.worst_detail}); the solver's residual was {res.residual_norm:.3g}"
            )
    if not converged and res.converged:
        res = dataclasses.replace(res, converged=False, reason=reason)
    if not res.converged and "at the last iterate" not in res.reason:
        causes = failure_causes(system, x, p)
        if causes:
            res = dataclasses.replace(
                res, reason=f"{res.reason}; at the last iterate: {'; '.join(causes)}"
            )
    stab = None
    jac = res.jac
    if friction_of is not None:
        fplan, fsol = friction_of
        if report is None:
            report = friction.report(system, fplan, x, fsol)
        jac = None  # the module's Jacobian is not the friction problem's
    if stability and res.converged:
        if friction_of is not None:
            stab = friction.stability(system, fplan, x, p, fsol.extra)
        else:
            if jac is None:
                jac = mod.residual_D_unknowns(x, p)
            stab = S.stability(mod, x, p, jac=jac)
    slack = sorted(set(extra_slack or []))
    inputs = {}
    held_lengths = None
    for name in system.actuated_inputs(topo):
        cable, _, qty = name.rpartition(".")
        i = system.input_index.get(name)
        inputs[name] = float(p[i]) if i is not None else float("nan")
        if qty == "length" and not res.converged:
            # at an equilibrium the route length equals the held length (to the
            # tolerance); elsewhere report where the wire actually is
            if held_lengths is None:
                lengths = mod.node_positions_and_cable_lengths(q)[1]
                held_lengths = dict(zip(mod.CABLE_NAMES, lengths.tolist()))
            inputs[name] = held_lengths[cable]
    pushing = list(cert.pushing) if cert is not None else []
    coords = dict(zip(mod.COORDINATE_NAMES, q.tolist()))
    if mod.PLATE_NAMES:  # the plates' x-y-z Euler angles, derived from their rotations
        for pl, col in zip(mod.PLATE_NAMES, system.rotation_columns):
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
    return S.EquilibriumResult(
        x=x.copy(),
        p=p.copy(),
        converged=res.converged,
        iterations=res.iterations,
        residual_norm=res.residual_norm,
        reason=reason,
        coordinates=coords,
        certificate=cert,
        stability=stab,
        nfev=res.nfev,
        slack=slack,
        method=res.method,
        task=task,
        inputs=inputs,
        indeterminate=n_selfstress,
        pushing=pushing,
        model=system,
        topology=topo,
        jacobian=jac,
        predictor_jacobian=jac if jac is not None else res.near_jac,
        friction=report,
    )


def _canonical_rotations(system: System, res: S.NewtonResult) -> S.NewtonResult:
    """Rotation parameters past a half turn (|rho| > 4) to their shadow set (same rotation).

    The chart is singular only at a full turn; keeping |rho| <= 4 keeps every stored
    posture (and every warm start from it) far from that.
    """
    cols = system.rotation_columns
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
    system: System, res: S.NewtonResult, p: np.ndarray
) -> tuple[S.NewtonResult, str, int]:
    """Remove a self-stress among the loop-closing bars from a converged solution.

    When the closure bars' length constraints are dependent (e.g. four bars between two
    plates), the posture is determined but the bar forces are not: the Jacobian is
    singular along a pattern of bar forces that balances itself. Newton then returns
    forces of arbitrary size. Keep the minimum-norm forces and say so.
    """
    mod = system.module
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
    if not norm < system.options.tol:
        return (
            res,
            (
                f"the bar forces are nearly statically indeterminate ({k} near self-stress "
                f"pattern{plural}): the forces reported are ill-conditioned"
            ),
            k,
        )
    out = dataclasses.replace(res, x=x, jac=None, residual_norm=norm)
    return (
        out,
        (
            f"the bar forces are statically indeterminate ({k} self-stress pattern{plural}): "
            "the minimum-norm forces are reported, and the stability report assumes no such "
            "prestress"
        ),
        k,
    )
