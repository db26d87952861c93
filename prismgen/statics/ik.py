"""Inverse kinematics: chosen inputs become unknowns, targeted coordinates become fixed.

The functions take the statics model value (prismgen.statics.system.System); `Robot.ik`
is the face. `IKKernel` holds one inverse problem (targets, free inputs) and is reused
along motions. Springs are handled as a complementarity problem as in `solve`.

"Free" means three different things in prismgen, never more than one here:
- free inputs (`free_inputs`, the CLI's --free-inputs): the inputs an IK solve moves into
  the unknowns, one per targeted coordinate (default: the actuated inputs);
- free plates (`Body.kind == "free"`, `Topology.free_plates()`): plates with a pose of
  their own (6 coordinates), as opposed to fixed bodies; the plates IK can target;
- free bars (`Topology.bar_kind(bar) == "free"`): bars held by cables only, both end
  points coordinates.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Iterable, Mapping

import numpy as np
from scipy.linalg.lapack import dgesdd, dgesv

from prismgen.errors import SolverInputError
from prismgen.model.quantities import INPUT_BOUNDS, input_quantity
from prismgen.model.rotations import mrp_of, rotation_xyz
from prismgen.model.topology import Topology
from prismgen.statics import equilibrium
from prismgen.statics import solver as S
from prismgen.statics.slack import settle_springs
from prismgen.statics.system import System
from prismgen.symbolic.spec import SELECTED, layout_of

# d(targets)/d(inputs) counts as singular below this ratio of its singular values: a
# direction that moves the plate 10^4 times less than the best one is not controllable.
SINGULAR_RATIO = 1e-4


def top_plate(system: System) -> str:
    """The free plate an IK targets by default: the only one, else the highest in the guess."""
    plates = system.module.PLATE_NAMES
    if not plates:
        raise SolverInputError(f"{system.topology.name} has no free plate to target")
    if len(plates) == 1:
        return plates[0]
    names = list(system.module.COORDINATE_NAMES)
    x0 = system.initial_x()
    return max(plates, key=lambda pl: x0[names.index(f"{pl}.z")])


def ik_targets(
    system: System,
    target: Mapping[str, float] | Iterable[float],
    plate: str | None = None,
    orientation: Iterable[float] | None = None,
) -> dict[str, float]:
    """Coordinate name -> value of an IK target: X,Y,Z of `plate` (default: the top one)
    or a mapping by name, and the plate's rotation when `orientation` (x-y-z Euler) is given."""
    plate = plate or top_plate(system)
    if isinstance(target, Mapping):
        targets = {k if "." in k else f"{plate}.{k}": float(v) for k, v in target.items()}
    else:
        vals = list(target)
        if len(vals) != 3:
            raise SolverInputError(f"--target needs X,Y,Z (got {len(vals)} numbers)")
        targets = {f"{plate}.{c}": float(v) for c, v in zip("xyz", vals)}
    if orientation is not None:
        angles = list(orientation)
        if len(angles) != 3 or any(v is None for v in angles):
            raise SolverInputError("an orientation target needs all three x-y-z Euler angles (rad)")
        rho = 4.0 * mrp_of(rotation_xyz([float(v) for v in angles]))
        for c, v in zip("xyz", rho):
            targets[f"{plate}.rot_{c}"] = float(v)
    for k in targets:
        if k not in system.module.COORDINATE_NAMES:
            raise SolverInputError(f"IK target {k!r} is not a coordinate of {system.topology.name}")
    return targets


def ik(
    system: System,
    target: Mapping[str, float] | Iterable[float],
    overrides: Mapping[str, object] | None = None,
    guess: S.EquilibriumResult | None = None,
    plate: str | None = None,
    orientation: Iterable[float] | None = None,
    free_inputs: list[str] | None = None,
    first_step: float = 0.25,
) -> S.EquilibriumResult:
    """Inputs and posture that put the plate at `target` (the paper's Eqs. 27-29, nonlinear).

    The chosen inputs move into the unknowns and the targeted coordinates out; the
    target is approached by continuation from the guess's pose (first step
    `first_step` of the way, halving on failure). The result's `ik` dict carries the
    targets, the free inputs, the singular values of d(targets)/d(inputs) along the
    equilibrium manifold and whether that map is singular.
    """
    topo = equilibrium.effective_topology(system, overrides, guess)
    if topo.has_friction:
        raise SolverInputError(
            "inverse kinematics with friction at the pulleys is not supported (the inverse "
            "solver is frictionless): solve it without --friction, or drive the inputs with "
            "solve/motion --friction"
        )
    targets = ik_targets(system, target, plate, orientation)
    chosen = None
    if free_inputs is None:
        free_inputs = system.actuated_inputs(topo)
        if len(free_inputs) != len(targets) and guess is None:
            guess = equilibrium.solve(system, topology=topo, stability=False)
        if len(free_inputs) != len(targets) and guess is not None and guess.converged:
            free_inputs, chosen = choose_inputs(system, guess, targets, free_inputs)
    free_inputs = list(free_inputs)
    if guess is None:
        guess = equilibrium.solve(system, topology=topo, stability=False)
    if not guess.converged:
        return _ik_fail(guess, targets, free_inputs, f"no starting equilibrium: {guess.reason}")
    if len(free_inputs) != len(targets):
        raise SolverInputError(
            f"{len(targets)} targeted coordinates but {len(free_inputs)} free inputs: the "
            "inverse problem needs one free input per target (set --free-inputs A,B,...)"
        )
    kernel = IKKernel(system, topo, list(targets), free_inputs)
    if kernel.error:
        raise SolverInputError(kernel.error)
    res = kernel.solve_settled(guess, np.array(list(targets.values())), first_step)
    if res.ik is not None and chosen is not None:
        res.ik["chosen"] = chosen
    if not res.converged:
        causes = unreachable_causes(system, guess, targets, free_inputs)
        if causes:
            res.reason += "; from the start, by the linear estimate: " + "; ".join(causes)
    return res


# at most this many input subsets are compared by choose_inputs (then greedy)
MAX_SUBSETS = 5000


def choose_inputs(
    system: System,
    start: S.EquilibriumResult,
    targets: Mapping[str, float],
    candidates: list[str],
) -> tuple[list[str], dict]:
    """One input per target, the best conditioned among `candidates` at the start: the
    subset whose d(targets)/d(inputs) (along the equilibrium manifold, SI units) has the
    largest smallest singular value. Returns the inputs and a record of the choice."""
    n = len(targets)
    if len(candidates) < n:
        raise SolverInputError(
            f"{n} targeted coordinates but the robot has only {len(candidates)} actuated "
            f"inputs ({', '.join(candidates)}): the inverse problem needs one per target"
        )
    locked = self_stressed_inputs(system, start, candidates)
    free = [c for c in candidates if c not in locked]
    if len(free) < n:
        raise SolverInputError(
            f"{n} targeted coordinates, but of the actuated inputs only {len(free)} can move "
            f"on their own ({', '.join(free) or 'none'}): " + _grouped(locked)
        )
    sens = sensitivity(system, start, list(targets), free)
    subsets = list(itertools.islice(itertools.combinations(range(len(free)), n), MAX_SUBSETS))

    def smallest(cols: tuple[int, ...]) -> float:
        sv = np.linalg.svd(sens[:, list(cols)], compute_uv=False)
        return float(sv[-1]) if np.all(np.isfinite(sv)) else 0.0

    scores = [smallest(c) for c in subsets]
    best = int(np.argmax(scores))
    inputs = [free[i] for i in subsets[best]]
    ranked = sorted(scores, reverse=True)
    why = (
        f"of {len(subsets)} choices of {n} among {', '.join(free)}, the best "
        f"conditioned at the start: smallest singular value {ranked[0]:.3g} of "
        "d(target)/d(inputs)"
    )
    if locked:
        why += "; left out: " + _grouped(locked)
    return inputs, {
        "inputs": inputs,
        "smallest_singular_value": ranked[0],
        "next_best": ranked[1] if len(ranked) > 1 else None,
        "compared": len(subsets),
        "left_out": locked,
        "why": why,
    }


def _grouped(reasons: Mapping[str, str]) -> str:
    """'a, b: why; c: other' from name -> why."""
    by: dict[str, list[str]] = {}
    for name, why in reasons.items():
        by.setdefault(why, []).append(name)
    return "; ".join(f"{', '.join(names)} ({why})" for why, names in by.items())


def _left_null(jac: np.ndarray) -> np.ndarray:
    """Columns spanning the left null space of a (row-scaled) Jacobian: its singular values
    at most MIN_NORM_RCOND of the largest (a self-stress, for the statics' Jacobians)."""
    u, sv, _ = np.linalg.svd(jac)
    if not sv.size:
        return u[:, :0]
    return u[:, sv <= S.MIN_NORM_RCOND * sv[0]]


def self_stressed_inputs(
    system: System, start: S.EquilibriumResult, candidates: list[str]
) -> dict[str, str]:
    """The candidates a rigid model cannot change alone, with why: held lengths in a
    self-stress (lengths and bars that are not independent: changing one alone leaves no
    posture that keeps the others; on the robot the wires would stretch instead)."""
    mod = system.module
    _, jx, jp = mod.residual_and_jacobians(start.x, start.p, True)
    scale = S.row_scale(mod, start.p)
    left = _left_null(jx * scale[:, None])
    if not left.shape[1]:
        return {}
    out = {}
    for name in candidates:
        col = scale * jp[:, mod.INPUT_NAMES.index(name)]
        if np.linalg.norm(left.T @ col) > 1e-6 * max(float(np.linalg.norm(col)), 1e-300):
            out[name] = (
                "tied in a self-stress with other held lengths and bars: the rigid model "
                "cannot change one alone"
            )
    return out


def unreachable_causes(
    system: System, start: S.EquilibriumResult, targets: Mapping[str, float], inputs: list[str]
) -> list[str]:
    """What the linearization at the start says about a target IK did not reach: the input
    changes it needs, inputs past their bounds, cables it would slacken or make push, the
    direction the inputs cannot move the plate in."""
    mod = system.module
    locked = self_stressed_inputs(system, start, inputs)
    if locked:
        return ["the free inputs " + _grouped(locked)]
    names = list(targets)
    have = np.array([start.coordinates[k] for k in names])
    want = np.array([targets[k] for k in names])
    cables = [f"{c}.tension" for c in mod.CABLE_NAMES]
    sens = sensitivity(system, start, names + cables, inputs)
    st, sc = sens[: len(names)], sens[len(names) :]
    if not np.all(np.isfinite(st)):
        return ["the start is at a degenerate posture (no finite sensitivity)"]
    u, sv, vt = np.linalg.svd(st)
    out = []
    if sv.size and sv[-1] <= SINGULAR_RATIO * sv[0]:
        d = ", ".join(f"{k} {v:+.2f}" for k, v in zip(names, u[:, -1]))
        out.append(f"the inputs cannot move the plate along ({d}) (singular direction)")
        return out
    du = np.linalg.solve(st, want - have)
    p_index = {n: i for i, n in enumerate(mod.INPUT_NAMES)}
    moves = []
    for name, d in zip(inputs, du.tolist()):
        qty = input_quantity(name)
        now = float(start.p[p_index[name]]) if name in p_index else math.nan
        unit, shown = ("mm", d * 1e3) if qty in ("length", "rest_length") else ("N", d)
        moves.append(f"{name} {shown:+.3g} {unit}")
        bound = INPUT_BOUNDS.get(qty) if qty else None
        if bound is not None and math.isfinite(now) and bound.problem(now + d):
            out.append(f"{name} would have to go to {now + d:.4g} ({bound.problem(now + d)})")
    out.insert(0, "the target needs " + ", ".join(moves))
    t_now = np.array([start.cables[c].tension_n for c in mod.CABLE_NAMES])
    t_end = t_now + sc @ du
    laws = {c: start.cables[c].law for c in mod.CABLE_NAMES}
    for c, t0, t1 in zip(mod.CABLE_NAMES, t_now.tolist(), t_end.tolist()):
        if t1 < 0 <= t0:
            what = "push" if laws[c] == "length" else "go slack"
            out.append(f"cable {c} would {what} on the way ({t0:.3g} N now, {t1:.3g} N there)")
    return out


def _ik_fail(
    guess: S.EquilibriumResult, targets: dict, free_inputs: list[str], reason: str
) -> S.EquilibriumResult:
    res = dataclasses.replace(guess, converged=False, reason=reason, task="ik")
    res.ik = {
        "targets": targets,
        "free_inputs": free_inputs,
        "singular_values": [],
        "singular": None,
        "note": reason,
    }
    return res


def sensitivity(
    system: System, result: S.EquilibriumResult, outputs: list[str], inputs: list[str]
) -> np.ndarray:
    """d outputs / d inputs along the equilibrium manifold (Eq. 26 restricted)."""
    mod = system.module
    _, jx, jp = mod.residual_and_jacobians(result.x, result.p, True)
    ii = [mod.INPUT_NAMES.index(n) for n in inputs]
    dx = -np.linalg.lstsq(jx, jp[:, ii], rcond=None)[0]
    oi = [mod.UNKNOWN_NAMES.index(n) for n in outputs]
    return dx[oi]


def _ik_report(
    system: System,
    res: S.EquilibriumResult,
    targets: dict[str, float],
    free_inputs: list[str],
    sens: np.ndarray | None = None,
) -> dict:
    if sens is None:
        sens = sensitivity(system, res, list(targets), free_inputs)
    sv = _singular_values(sens) if sens.size else np.array([])
    singular = bool(sv.size == 0 or sv[-1] <= SINGULAR_RATIO * sv[0])
    cond = float(sv[0] / sv[-1]) if sv.size and sv[-1] > 0 else math.inf
    note = (
        "d(targets)/d(inputs) is rank deficient: some target directions cannot be moved by these inputs"
        if singular
        else ""
    )
    return {
        "targets": targets,
        "free_inputs": free_inputs,
        "achieved": {k: res.coordinates[k] for k in targets},
        "singular_values": [float(s) for s in sv],
        "condition_number": cond,
        "singular": singular,
        "note": note,
    }


def differential_ik(
    system: System,
    result: S.EquilibriumResult,
    delta_targets: Mapping[str, float] | Iterable[float],
    free_inputs: list[str] | None = None,
    plate: str | None = None,
) -> dict[str, float]:
    """The paper's Eq. 29: Delta-inputs for a Delta plate position, at an equilibrium."""
    mod = system.module
    plate = plate or top_plate(system)
    if not isinstance(delta_targets, Mapping):
        delta_targets = {f"{plate}.{c}": float(v) for c, v in zip("xyz", delta_targets)}
    free_inputs = list(free_inputs or system.actuated_inputs(p=result.p))
    _, jx, jp = mod.residual_and_jacobians(result.x, result.p, True)
    tidx = [mod.UNKNOWN_NAMES.index(k) for k in delta_targets]
    keep = [i for i in range(mod.NX) if i not in tidx]
    ii = [mod.INPUT_NAMES.index(n) for n in free_inputs]
    a = np.hstack([jx[:, keep], jp[:, ii]])
    b = -jx[:, tidx] @ np.array(list(delta_targets.values()))
    if a.shape[0] != a.shape[1]:
        raise SolverInputError("Eq. 29 needs as many free inputs as targeted coordinates")
    sol = np.linalg.solve(a, b)
    return dict(zip(free_inputs, (float(v) for v in sol[len(keep) :])))


class IKKernel:
    """The inverse problem for fixed targeted coordinates and free inputs, reused per step."""

    def __init__(
        self, system: System, topo: Topology, target_keys: list[str], free_inputs: list[str]
    ) -> None:
        mod = system.module
        self.system, self.topo, self.mod = system, topo, mod
        self.keys, self.free_inputs = target_keys, free_inputs
        self.error = ""
        for name in free_inputs:
            if name not in mod.INPUT_NAMES:
                raise SolverInputError(f"IK input {name!r} is not an input of {topo.name}")
        if len(free_inputs) != len(target_keys):
            self.error = (
                f"{len(target_keys)} targets but {len(free_inputs)} free inputs: the inverse problem is "
                "not square (choose as many free inputs as targeted coordinates)"
            )
        self.tidx = np.array([mod.UNKNOWN_NAMES.index(k) for k in target_keys], dtype=int)
        self.keep = np.array(
            [i for i in range(mod.NX) if i not in set(self.tidx.tolist())], dtype=int
        )
        self.ii = np.array([mod.INPUT_NAMES.index(n) for n in free_inputs], dtype=int)
        self.p_base = system.input_vector(topo)
        # only per-cable inputs free: the gravity and mass columns of d/dp are not needed
        self.jp_mode = "cables" if layout_of(mod).is_cable_input(self.ii) else True
        self.scale = S.row_scale(mod, self.p_base)
        self.n_geom = self.keep.size - mod.NB - mod.NC
        self.self_stressed: bool | None = None  # found at the first solve (self_stress)
        # free held lengths: (position among the free inputs, cable, its "length" selector
        # in p), looked up once (solve starts each from the guess's length)
        lay = layout_of(mod)
        self.free_lengths = [
            (k, name.rpartition(".")[0], lay.selector_index(name.rpartition(".")[0], "length"))
            for k, name in enumerate(free_inputs)
            if name.endswith(".length") and lay.has_selectors
        ]
        self.free_lengths_fixed = [  # (a formulation with fixed laws: no selectors to read)
            (k, name.rpartition(".")[0])
            for k, name in enumerate(free_inputs)
            if name.endswith(".length") and not lay.has_selectors
        ]

    def self_stress(self, guess: S.EquilibriumResult) -> bool:
        """Whether the equilibrium's Jacobian is singular along a self-stress (tensions and
        bar forces that balance themselves, left free by held lengths): then every IK
        Jacobian is too, whatever the free inputs, and Newton takes least-norm steps."""
        jx = guess.jacobian
        if jx is None:
            jx = self.mod.residual_D_unknowns(guess.x, guess.p)
        return bool(_left_null(jx * S.row_scale(self.mod, guess.p)[:, None]).shape[1])

    def solve(
        self,
        guess: S.EquilibriumResult,
        target: np.ndarray,
        first_step: float,
        stability: bool = True,
    ) -> S.EquilibriumResult:
        mod, keep, tidx, ii = self.mod, self.keep, self.tidx, self.ii
        p = self.p_base.copy()
        if guess.p.shape == p.shape:
            p[ii] = guess.p[ii]
        same_inputs = guess.p.shape == p.shape
        for k, cable, sel in self.free_lengths:  # held lengths start at the guess's lengths
            if not (same_inputs and guess.p[sel] > SELECTED):
                # (a guess that held this length already has it in p, to 1e-11 m)
                p[ii[k]] = guess.cables[cable].length_m
        for k, cable in self.free_lengths_fixed:
            c = mod.CABLE_NAMES.index(cable)
            if not (same_inputs and layout_of(mod).has_law(guess.p, "length")[c]):
                p[ii[k]] = guess.cables[cable].length_m
        state = {"t": target, "last": None}

        def unpack(z):
            x = np.empty(mod.NX)
            x[keep] = z[: keep.size]
            x[tidx] = state["t"]
            pp = p.copy()
            pp[ii] = z[keep.size :]
            return x, pp

        def fun(z):
            x, pp = unpack(z)
            r, jx, jp = mod.residual_and_jacobians(x, pp, self.jp_mode)
            state["last"] = (jx, jp)
            return r, np.hstack([jx[:, keep], jp[:, ii]])

        def residual(z):
            return mod.residual(*unpack(z))

        fun_uncounted = fun
        # one evaluation budget for both: bounded time for hopeless targets
        fun = S.counted(fun, self.system.options.max_evaluations)
        residual = S.counted(residual, self.system.options.max_evaluations, fun.calls)
        z = np.concatenate([guess.x[keep], p[ii]])
        start = guess.x[tidx]
        a = None
        opts = self.system.options
        if self.self_stressed is None:
            self.self_stressed = self.self_stress(guess)
        if self.self_stressed:
            opts = dataclasses.replace(opts, min_norm_steps=True)
        if first_step >= 1.0 and guess.ik_jacobians is not None and not self.self_stressed:
            # predictor: the tangent of the solution path at the guess (Eq. 29 itself); its
            # matrix also serves Newton's first (chord) step
            jx, jp = guess.ik_jacobians
            a = np.hstack([jx[:, keep], jp[:, ii]])
            try:
                z = z - _solve(a, jx[:, tidx] @ (target - start))
            except np.linalg.LinAlgError:
                a = None
        frac, step, it_total, nr = 0.0, first_step, 0, None
        while frac < 1.0 - 1e-12:
            nxt = min(1.0, frac + step)
            state["t"] = start + nxt * (target - start)
            try:
                with np.errstate(all="ignore"):
                    nr = S.newton(
                        fun,
                        z,
                        self.scale,
                        opts,
                        n_coordinates=self.n_geom,
                        residual=residual,
                        jac0=a,
                    )
                    a = None  # only for the first attempt
                    if nr.converged and nr.jac is None and nxt >= 1.0:
                        # the report and the next step's predictor need the Jacobians at
                        # the solution itself, not at the last iterate before it
                        state["t"] = target
                        fun_uncounted(nr.x)  # (outside the budget: the solve is done)
            except S.BudgetExceeded as exc:
                nr = S.NewtonResult(z, False, fun.calls["n"], math.inf, str(exc))
                break
            it_total += nr.iterations
            if nr.converged:
                z, frac = nr.x, nxt
                step = min(2 * step, 1.0)
            else:
                step *= 0.5
                if step < 1.0 / 256:
                    break
        converged = bool(nr is not None and nr.converged and frac >= 1.0 - 1e-12)
        if converged:
            state["t"] = target
            reason, norm = "converged", nr.residual_norm
        else:
            state["t"] = start + frac * (target - start)
            norm = nr.residual_norm if nr else math.inf
            reason = (
                f"target unreachable from this posture: continuation reached {100 * frac:.0f}% of the way "
                f"({nr.reason if nr else 'no step'})"
            )
        x, pp = unpack(z)
        res = equilibrium.build_result(
            self.system,
            S.NewtonResult(x, converged, it_total, norm, reason, nfev=fun.calls["n"]),
            pp,
            self.topo,
            task="ik",
            stability=stability and converged,
        )
        sens = None
        if converged and state["last"] is not None:
            jx, jp = state["last"]  # evaluated at the solution (see above)
            try:
                sens = -_solve(jx, jp[:, ii])[tidx]
            except np.linalg.LinAlgError:
                sens = None
        res.ik = _ik_report(
            self.system, res, dict(zip(self.keys, target.tolist())), self.free_inputs, sens
        )
        if converged and state["last"] is not None:
            res.ik_jacobians = state["last"]
        if converged and res.ik["singular"]:
            res.reason = "converged at a singular configuration: " + res.ik["note"]
        return res

    def solve_settled(
        self,
        guess: S.EquilibriumResult,
        target: np.ndarray,
        first_step: float,
        stability: bool = True,
    ) -> S.EquilibriumResult:
        """`solve` with springs as a complementarity problem (as in equilibrium.solve)."""
        res = self.solve(guess, target, first_step, stability)
        orig = self.p_base.copy()

        def resolve(p_new: np.ndarray, last: S.EquilibriumResult) -> S.EquilibriumResult:
            self.p_base[:] = p_new
            return self.solve(last, target, 1.0, stability)

        try:
            res, _p, slack = settle_springs(self.mod, res, orig, resolve)
        finally:
            self.p_base[:] = orig
        if res.converged:
            res.slack = slack
        return res


def _singular_values(a: np.ndarray) -> np.ndarray:
    """np.linalg.svd(a, compute_uv=False) (the same LAPACK routine, gesdd, with less
    overhead per call: every IK step reports them); NumPy's when LAPACK reports trouble."""
    sv, info = dgesdd(a, compute_uv=0)[1::2]
    if info != 0 or not np.isfinite(sv).all():
        return np.linalg.svd(a, compute_uv=False)
    return sv


def _solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a^-1 b by LAPACK dgesv (np.linalg.solve's answer, with less overhead per call)."""
    x, info = dgesv(a, b)[2:]
    if info != 0:
        raise np.linalg.LinAlgError("singular matrix")
    return x
