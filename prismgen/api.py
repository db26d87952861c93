"""The user-facing model: load a topology, solve equilibria, inverse kinematics, motions.

    robot = Robot.load("topologies/paper_triangular_2stage.yaml")
    res = robot.solve(overrides={"a1.tension": 70})
    ik = robot.ik(target=(0.0, 0.0, 1.55))

Runs only generated code; sympy is imported only when a module must be (re)generated.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from types import ModuleType

import numpy as np
from scipy.linalg.lapack import dgesv

from prismgen import solver as S
from prismgen.certificate import CertificatePlan, certify
from prismgen.clearance import bar_collisions
from prismgen.errors import PrismgenError, SolverInputError
from prismgen.rotations import mrp_of, rotation_xyz
from prismgen.topology import CABLE_QUANTITIES, LAWS, Topology

LAW_INPUT_QUANTITY = {"tension": "tension", "length": "length", "spring": "rest_length"}
GEOMETRY_FIELDS = ("length",)
# d(targets)/d(inputs) counts as singular below this ratio of its singular values: a
# direction that moves the plate 10^4 times less than the best one is not controllable.
SINGULAR_RATIO = 1e-4
# bar-force patterns whose loads are below this fraction of the largest count as self-stress
INDETERMINATE_RCOND = 1e-7


def parse_set(items: Iterable[str]) -> dict[str, str]:
    """KEY=VALUE strings (the CLI's --set) into a mapping, with clear errors."""
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise SolverInputError(f"--set {item!r}: expected KEY=VALUE, e.g. a1.tension=70")
        out[key.strip()] = value.strip()
    return out


def _as_float(key: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise SolverInputError(f"--set {key}={value!r}: not a number") from None
    if not math.isfinite(v):
        raise SolverInputError(f"--set {key}={value!r}: not a finite number")
    return v


class Robot:
    """A topology with its generated code, ready to solve."""

    def __init__(self, topology: Topology, module: ModuleType, formulation: str = "general"):
        self.topology = topology
        self.module = module
        self.formulation = formulation
        self.options = S.SolverOptions()
        self._default: S.EquilibriumResult | None = None
        self._p0: np.ndarray | None = None
        self._actuated_cache: tuple[Topology, list[str]] | None = None

    # -- construction ---------------------------------------------------------
    @classmethod
    def load(
        cls, path_or_name: str | Path, formulation: str = "general", regenerate: bool = True
    ) -> Robot:
        from prismgen.codegen import load_generated

        topology = _load_topology(path_or_name)
        if formulation != "general":
            from prismgen.paper_robot import PaperRobot

            return PaperRobot.from_topology(topology, regenerate=regenerate)
        return cls(
            topology, load_generated(topology, "general", regenerate=regenerate), formulation
        )

    @classmethod
    def from_topology(cls, topology: Topology, regenerate: bool = True) -> Robot:
        from prismgen.codegen import load_generated

        return cls(topology, load_generated(topology, "general", regenerate=regenerate))

    def with_geometry(self, overrides: Mapping[str, object] | None) -> tuple[Robot, dict]:
        """Apply `--set BAR.length=...` (geometry compiled into the generated code).

        Returns a Robot for the changed topology (its module generated and cached under a
        hash of the changed topology, not of the file) and the remaining overrides.
        """
        rest = dict(overrides or {})
        bars = {b.name: b for b in self.topology.bars}
        changed = {}
        for key in list(rest):
            name, _, field = key.rpartition(".")
            if name in bars and field in GEOMETRY_FIELDS:
                v = _as_float(key, rest.pop(key))
                if v <= 0:
                    raise SolverInputError(f"--set {key}={v}: a bar length must be positive")
                changed[name] = dataclasses.replace(bars[name], length_m=v)
        if not changed:
            return self, rest
        topo = dataclasses.replace(
            self.topology,
            name=self.topology.name + "__set",
            bars=tuple(changed.get(b.name, b) for b in self.topology.bars),
            source_sha256=None,  # hashed by content: the file no longer describes it
            source_path=None,
        )
        return Robot.from_topology(topo), rest

    # -- inputs -----------------------------------------------------------------
    def effective_topology(
        self, overrides: Mapping[str, object] | None, reference: S.EquilibriumResult | None = None
    ) -> Topology:
        """The topology with --set overrides applied (laws, values, masses, gravity).

        A law switched without its value takes it from `reference` (or the file's own
        equilibrium): `a1.law=length` holds a1 at its current length, `p1.law=spring`
        sets the rest length that reproduces its current tension.
        """
        topo = self.topology
        if not overrides:
            return topo
        cables = {c.name: c for c in topo.cables}
        laws_set: dict[str, str] = {}
        masses = dict(topo.node_masses)
        default_mass = topo.default_node_mass_kg
        gravity = topo.gravity
        bars = {b.name: b for b in topo.bars}
        bodies = {b.name: b for b in topo.bodies}
        nodes = set(topo.node_names())
        for key, value in overrides.items():
            if key == "gravity":
                if isinstance(value, (tuple, list)):
                    parts = list(value)
                else:
                    parts = str(value).split(",")
                if len(parts) == 1:
                    mag = _as_float(key, parts[0])
                    gravity = (0.0, 0.0, -abs(mag)) if mag else (0.0, 0.0, 0.0)
                elif len(parts) == 3:
                    gravity = tuple(_as_float(key, v) for v in parts)
                else:
                    raise SolverInputError(f"--set gravity={value!r}: give one number or x,y,z")
                continue
            name, dot, field = key.rpartition(".")
            if not dot:
                raise SolverInputError(
                    f"--set {key}: unknown key (use CABLE.law, CABLE.tension, NODE.mass, gravity, ...)"
                )
            if name in cables:
                if field == "law":
                    if str(value) not in LAWS:
                        raise SolverInputError(
                            f"--set {key}={value}: law must be one of {', '.join(LAWS)}"
                        )
                    laws_set[name] = str(value)
                elif field in CABLE_QUANTITIES:
                    v = _as_float(key, value)
                    if field != "tension" and v <= 0:
                        raise SolverInputError(f"--set {key}={value}: must be positive")
                    if field == "tension" and v < 0:
                        raise SolverInputError(f"--set {key}={value}: a cable cannot push")
                    cables[name] = cables[name].with_value(field, v)
                else:
                    raise SolverInputError(
                        f"--set {key}: cable {name} has no field {field!r} "
                        f"(law, {', '.join(CABLE_QUANTITIES)})"
                    )
            elif field == "mass" and (
                name in nodes or name in bars or name in bodies or name == "node_masses"
            ):
                v = _as_float(key, value)
                if v < 0:
                    raise SolverInputError(f"--set {key}={value}: a mass cannot be negative")
                if name in bars:
                    bars[name] = dataclasses.replace(bars[name], mass_kg=v)
                elif name in bodies:
                    bodies[name] = dataclasses.replace(bodies[name], mass_kg=v)
                else:
                    masses[name] = v
            elif name == "node_masses" and field == "default":
                default_mass = _as_float(key, value)
            elif name in bars and field in GEOMETRY_FIELDS:
                raise SolverInputError(
                    f"--set {key}: bar lengths are geometry compiled into the generated code; "
                    "apply them with Robot.with_geometry (the CLI's --set does)"
                )
            else:
                raise SolverInputError(
                    f"--set {key}: no cable, node, bar or plate named {name!r} with field {field!r}"
                )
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
                and self.topology.cable(c).law != law
                for c, law in laws_set.items()
            )
            ref = reference
            if need_ref and ref is None:
                ref = self.default_equilibrium()
                if not ref.converged:
                    raise SolverInputError(
                        "cannot take the held value of a switched law from the file's own equilibrium: "
                        f"it did not converge ({ref.reason}); give the value with --set"
                    )
            for c, law in laws_set.items():
                cab = dataclasses.replace(cables[c], law=law)
                if law == "length" and (
                    c not in explicit
                    and (cab.length_m is None or self.topology.cable(c).law != "length")
                ):
                    cab = cab.with_value("length", ref.cables[c].length_m)
                if law == "spring":
                    if cab.stiffness_n_per_m is None:
                        raise SolverInputError(f"--set {c}.law=spring needs {c}.stiffness")
                    if c not in explicit and (
                        cab.rest_length_m is None or self.topology.cable(c).law != "spring"
                    ):
                        st = ref.cables[c]
                        cab = cab.with_value(
                            "rest_length", st.length_m - st.tension_n / cab.stiffness_n_per_m
                        )
                if law == "tension" and cab.tension_n is None:
                    if ref is None:
                        ref = reference or self.default_equilibrium()
                    cab = cab.with_value("tension", max(ref.cables[c].tension_n, 0.0))
                cables[c] = cab
        return dataclasses.replace(
            topo,
            cables=tuple(cables[c.name] for c in topo.cables),
            bars=tuple(bars[b.name] for b in topo.bars),
            bodies=tuple(bodies[b.name] for b in topo.bodies),
            node_masses=masses,
            default_node_mass_kg=default_mass,
            gravity=gravity,
        )

    def input_vector(self, topology: Topology | None = None) -> np.ndarray:
        """The generated module's input vector p for a (possibly overridden) topology."""
        topo = topology or self.topology
        mod = self.module
        values = dict.fromkeys(mod.INPUT_NAMES, 0.0)
        values["gravity.x"], values["gravity.y"], values["gravity.z"] = topo.gravity
        for n in mod.NODE_NAMES:
            values[f"{n}.mass"] = topo.node_mass(n)
        for bar in topo.bars:
            values[f"{bar.name}.mass"] = bar.mass_kg
        for pl in mod.PLATE_NAMES:
            values[f"{pl}.mass"] = topo.body(pl).mass_kg
        for cable in topo.cables:
            for law in LAWS:
                values[f"{cable.name}.w_{law}"] = 1.0 if cable.law == law else 0.0
            for qty in CABLE_QUANTITIES:
                v = cable.value(qty)
                if v is None and LAW_INPUT_QUANTITY[cable.law] == qty:
                    raise SolverInputError(
                        f"cable {cable.name}: law {cable.law} needs a value for {qty}"
                    )
                if cable.law == "spring" and qty == "stiffness" and v is None:
                    raise SolverInputError(f"cable {cable.name}: law spring needs a stiffness")
                values[f"{cable.name}.{qty}"] = 0.0 if v is None else float(v)
        return np.array([values[n] for n in mod.INPUT_NAMES])

    def actuated_inputs(
        self, topology: Topology | None = None, p: np.ndarray | None = None
    ) -> list[str]:
        """Input names of the actuated cables, with the quantity their law controls.

        The law is the topology's, or the one encoded in an input vector `p` (a result's).
        """
        topo = topology or self.topology
        laws = dict(zip(self.module.CABLE_NAMES, self._laws(p))) if p is not None else None
        names = []
        for item in topo.inputs:
            cable, _, qty = item.rpartition(".")
            law = laws[cable] if laws else topo.cable(cable).law
            names.append(f"{cable}.{LAW_INPUT_QUANTITY[law]}" if qty in CABLE_QUANTITIES else item)
        return names

    # -- guesses ----------------------------------------------------------------
    def initial_x(self, topology: Topology | None = None) -> np.ndarray:
        """Unknowns from the topology's initial guess; multipliers by least squares.

        Plates: position and x-y-z Euler angles from the guess (converted to rotation
        parameters). Rooted bars: joint angles from the guess, or aimed at the guessed tip.
        Pointed and free bars: end points from initial_guess.nodes, else straight along
        their zero direction from the root.
        """
        topo = topology or self.topology
        mod = self.module
        q = np.zeros(mod.NQ)
        col = {n: i for i, n in enumerate(mod.COORDINATE_NAMES)}
        guess = topo.initial_guess
        for key, v in guess.items():
            if key in col:
                q[col[key]] = v
        for body in topo.free_plates():
            angles = [guess.get(f"{body.name}.phi_{c}", 0.0) for c in "xyz"]
            if any(angles):
                rho = 4.0 * mrp_of(rotation_xyz(angles))
                for c, v in zip("xyz", rho):
                    q[col[f"{body.name}.rot_{c}"]] = v
        node_index = {n: i for i, n in enumerate(mod.NODE_NAMES)}
        body_of = topo.body_of_node()
        pending = [b for b in topo.bars if topo.bar_kind(b) != "closure"]
        for _ in range(len(pending) + 1):  # roots on other bars' tips are placed first
            if not pending:
                break
            pos = mod.node_positions(q)
            for bar in list(pending):
                kind = topo.bar_kind(bar)
                root, tip = bar.ends
                sign = 1.0 if bar.zero_direction == "up" else -1.0
                if kind == "free":
                    axis = sign * np.array([0.0, 0.0, bar.length_m])
                    r0 = topo.initial_nodes.get(root)
                    if r0 is None:
                        t0 = topo.initial_nodes.get(tip)
                        r0 = np.zeros(3) if t0 is None else np.asarray(t0) - axis
                    for c, v in zip("xyz", r0):
                        q[col[f"{root}.{c}"]] = v
                    pos = mod.node_positions(q)
                if kind in ("pointed", "free"):
                    t0 = topo.initial_nodes.get(tip)
                    if t0 is None:
                        if root not in body_of and any(root == b.ends[1] for b in pending):
                            continue  # its root is a tip still to be placed
                        t0 = pos[node_index[root]] + sign * np.array([0, 0, bar.length_m])
                    for c, v in zip("xyz", t0):
                        q[col[f"{tip}.{c}"]] = v
                    pending.remove(bar)
                    continue
                pending.remove(bar)
                if tip not in topo.initial_nodes or f"{bar.name}.theta_x" in guess:
                    continue
                d = np.asarray(topo.initial_nodes[tip], dtype=float) - pos[node_index[root]]
                d /= max(np.linalg.norm(d), 1e-12)
                b = topo.body(body_of[root])
                if b.kind == "free":
                    frame = mod.plate_pose(q)[mod.PLATE_NAMES.index(b.name)][3:]
                else:
                    frame = b.euler_xyz
                v = sign * (rotation_xyz(frame).T @ d)
                q[col[f"{bar.name}.theta_y"]] = math.asin(max(-1.0, min(1.0, v[0])))
                q[col[f"{bar.name}.theta_x"]] = math.atan2(-v[1], v[2])
        return self.multipliers_for(q, self.input_vector(topo))

    def multipliers_for(self, q: np.ndarray, p: np.ndarray) -> np.ndarray:
        """x for coordinates q: given tensions where the law fixes them, the rest by least squares."""
        mod = self.module
        x = np.zeros(mod.NX)
        x[: mod.NQ] = q
        w = p[mod._CP :].reshape(mod.NC, 7)
        lengths = mod.cable_lengths(q)
        t = w[:, 0] * w[:, 3] + w[:, 1] * w[:, 4] * (lengths - w[:, 5])
        x[mod.NQ + mod.NB :] = t
        unknown = [mod.NQ + i for i in range(mod.NB)] + [
            mod.NQ + mod.NB + c for c in range(mod.NC) if w[c, 2] > 0.5
        ]
        if unknown:
            r, jx = mod.residual_and_jacobians(x, p)
            a = jx[: mod.NQ][:, unknown]
            sol, *_ = np.linalg.lstsq(a, -r[: mod.NQ], rcond=None)
            x[unknown] += sol
        return x

    # -- forward equilibrium ----------------------------------------------------
    def default_equilibrium(self) -> S.EquilibriumResult:
        if self._default is None:
            self._default = self.solve()
        return self._default

    def solve(
        self,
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
        fast = topology is None and self._fast_inputs(overrides)
        if fast is not None and fast is not False:
            topo, p = self.topology, fast
        else:
            ref = guess if isinstance(guess, S.EquilibriumResult) else None
            topo = topology or self.effective_topology(overrides, ref)
            p = self.input_vector(topo)
        jac0 = None
        if isinstance(guess, S.EquilibriumResult):
            x0, jac0 = self._warm_start(guess, p)
        elif guess is not None:
            x0 = np.asarray(guess, dtype=float)
        else:
            x0 = self.initial_x(topo)
        res = None
        if guess is None and topology is None and overrides and self._switches_laws(overrides):
            # a law switched to the value it has at the file's own equilibrium: that
            # equilibrium solves the switched problem; start there
            base = self.default_equilibrium()
            if base.converged and base.p.shape == p.shape:
                res = self._solve_p(p, base.x.copy())
                if not res.converged:
                    res = None
        if res is None:
            res = self._solve_p(p, x0, jac0)
        if not res.converged and isinstance(guess, S.EquilibriumResult) and guess.converged:
            res = self._continuation(guess.x, guess.p, p)
        elif not res.converged and guess is None and overrides:
            # a cold start for changed inputs: continue from the file's own equilibrium
            base = self.default_equilibrium()
            if base.converged and base.p.shape == p.shape:
                cont = self._continuation_laws(base.x, base.p, p)
                if cont.converged:
                    res = cont
                else:
                    res.reason += f"; from the file's own equilibrium: {cont.reason}"
        res, p, slack = self._settle_slack(res, p, lambda pp, xx: self._solve_p(pp, xx))
        return self._result(res, p, topo, stability=stability, extra_slack=slack)

    @staticmethod
    def _switches_laws(overrides: Mapping[str, object]) -> bool:
        return any(str(k).endswith(".law") for k in overrides)

    def _continuation_laws(
        self, x_start: np.ndarray, p_start: np.ndarray, p_end: np.ndarray
    ) -> S.NewtonResult:
        """Continuation from a solved point to new inputs, laws switched first.

        The law selectors are not interpolated (a blend of two laws is no law): they are
        switched at the start, with each switched cable's value set to what it has at the
        start posture, so the start still solves the switched problem; then the values
        move to p_end's.
        """
        mod = self.module
        sel = self._law_selectors
        p_mid = p_start.copy()
        p_mid[sel] = p_end[sel]
        w_old = p_start[mod._CP :].reshape(mod.NC, 7)
        w_new = p_end[mod._CP :].reshape(mod.NC, 7)
        lengths = mod.cable_lengths(x_start[: mod.NQ])
        t_start = x_start[mod.NQ + mod.NB :]
        for c in range(mod.NC):
            if np.array_equal(w_old[c, :3], w_new[c, :3]):
                continue
            base = mod._CP + 7 * c
            if w_new[c, 0] > 0.5:
                p_mid[base + 3] = max(float(t_start[c]), 0.0)
            elif w_new[c, 2] > 0.5:
                p_mid[base + 6] = lengths[c]
            elif w_new[c, 1] > 0.5 and w_new[c, 4] > 0:
                p_mid[base + 4] = w_new[c, 4]
                p_mid[base + 5] = lengths[c] - t_start[c] / w_new[c, 4]
        x0 = x_start.copy()
        first = self._solve_p(p_mid, x0)
        if not first.converged:
            first.reason = f"switching the laws at the start posture: {first.reason}"
            return first
        if np.array_equal(p_mid, p_end):
            return first
        return self._continuation(first.x, p_mid, p_end)

    def _settle_slack(
        self, res: S.NewtonResult, p: np.ndarray, resolve: Callable
    ) -> tuple[S.NewtonResult, np.ndarray, list[str]]:
        """Springs as a complementarity problem: slack exactly when L <= L0.

        A spring with negative tension is made slack (zero tension) and the posture solved
        again; a slack spring that the new posture stretches past its rest length is made a
        spring again. Repeats until no spring changes (or gives up, saying so).
        `resolve(p, x0) -> NewtonResult`. Returns the result, its inputs and the slack list.
        """
        mod = self.module
        orig = p.copy()
        p = p.copy()
        w0 = orig[mod._CP :].reshape(mod.NC, 7)
        springs = w0[:, 1] > 0.5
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
            make_taut = slack & (lengths > w0[:, 5] + tol_l)
            if not (make_slack.any() or make_taut.any()):
                return res, p, [mod.CABLE_NAMES[c] for c in np.flatnonzero(slack)]
            for c in np.flatnonzero(make_slack | make_taut):
                base = mod._CP + 7 * c
                if make_slack[c]:
                    p[base : base + 4] = (1.0, 0.0, 0.0, 0.0)
                else:
                    p[base : base + 7] = orig[base : base + 7]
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

    @functools.cached_property
    def _input_index(self) -> dict[str, int]:
        return {n: i for i, n in enumerate(self.module.INPUT_NAMES)}

    def _fast_inputs(self, overrides) -> np.ndarray | bool | None:
        """p for overrides that only change cable values of the file's laws (no copies)."""
        if self._p0 is None:
            self._p0 = self.input_vector(self.topology)
        if not overrides:
            return self._p0.copy()
        p = self._p0.copy()
        for key, value in overrides.items():
            idx = self._input_index.get(key)
            if (
                idx is None
                or key.endswith(".law")
                or key.rpartition(".")[2] not in CABLE_QUANTITIES
            ):
                return False
            v = _as_float(key, value)
            if v < 0 or (v == 0 and not key.endswith(".tension")):
                return False  # let the slow path give the full message
            p[idx] = v
        return p

    def _warm_start(
        self, guess: S.EquilibriumResult, p: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """Start from a previous solution; with its Jacobian when the laws are the same
        (the first Newton step is then a chord step with it: a tangent predictor)."""
        x = guess.x.copy()
        if (
            guess.predictor_jacobian is not None
            and guess.p.shape == p.shape
            and np.array_equal(guess.p[self._law_selectors], p[self._law_selectors])
        ):
            return x, guess.predictor_jacobian
        # tensions fixed by the new law values start at those values
        mod = self.module
        w = p[mod._CP :].reshape(mod.NC, 7)
        t = x[mod.NQ + mod.NB :]
        fixed = w[:, 0] > 0.5
        t[fixed] = w[fixed, 3]
        return x, None

    def _solve_warm(self, guess: S.EquilibriumResult, p: np.ndarray) -> S.NewtonResult:
        return self._solve_p(p, *self._warm_start(guess, p))

    @functools.cached_property
    def _law_selectors(self) -> np.ndarray:
        """Indices in p of every cable's three law selectors (w_t, w_s, w_l)."""
        mod = self.module
        return (mod._CP + 7 * np.arange(mod.NC)[:, None] + np.arange(3)).ravel()

    def _fun(self, p: np.ndarray) -> Callable:
        mod = self.module

        def fun(x):
            return mod.residual_and_jacobians(x, p)

        return fun

    def _solve_p(
        self, p: np.ndarray, x0: np.ndarray, jac0: np.ndarray | None = None
    ) -> S.NewtonResult:
        """Newton, then homotopy from the guess, then LM, under one evaluation budget."""
        mod = self.module
        return S.solve_robust(
            self._fun(p),
            x0,
            S.row_scale(mod, p),
            self.options,
            mod.NQ,
            residual=lambda x: mod.residual(x, p),
            jac0=jac0,
        )

    def _continuation(
        self, x_start: np.ndarray, p_start: np.ndarray, p_end: np.ndarray
    ) -> S.NewtonResult:
        """Step the inputs from a solved point to the target (prismgen.solver.continuation)."""
        return S.continuation(
            self._fun,
            lambda p: S.row_scale(self.module, p),
            x_start,
            p_start,
            p_end,
            self.options,
            self.module.NQ,
        )

    # -- results ----------------------------------------------------------------
    def _result(
        self,
        res: S.NewtonResult,
        p: np.ndarray,
        topo: Topology,
        stability: bool = True,
        extra_slack: list[str] | None = None,
        task: str = "solve",
    ) -> S.EquilibriumResult:
        mod = self.module
        indeterminate, n_selfstress = "", 0
        if res.converged:
            res = self._canonical_rotations(res)
        if res.converged and mod.NB:
            res, indeterminate, n_selfstress = self._minimum_norm_forces(res, p)
        x = res.x.copy()
        xk = x.copy()  # the lazy parts below keep their own copy (result.x may be changed)
        q = xk[: mod.NQ]
        t = xk[mod.NQ + mod.NB :]
        laws = self._laws(p)

        @functools.cache
        def kinematics():
            nodes_arr, lengths = mod.node_positions_and_cable_lengths(q)
            nodes = dict(zip(mod.NODE_NAMES, nodes_arr))
            cables = {
                c: S.CableState(law, length, tension)
                for c, law, length, tension in zip(
                    mod.CABLE_NAMES, laws, lengths.tolist(), t.tolist()
                )
            }
            return nodes, cables

        lam = xk[mod.NQ : mod.NQ + mod.NB]
        p_copy = p.copy()

        def bars():
            return self._bar_forces(kinematics()[0], t, lam, p_copy, topo)

        cert = None
        converged, reason = res.converged, res.reason
        if converged and res.residual_norm >= self.options.tol:
            converged = False
            reason = f"residual {res.residual_norm:.3g} above the tolerance {self.options.tol:g}"
        if converged:
            nodes_arr = mod.node_positions(q)
            cert = certify(self._certificate_plan, nodes_arr, t, xk[mod.NQ : mod.NQ + mod.NB], p)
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
        actuated = self._actuated_inputs_cached(topo)
        for name in actuated:
            cable, _, qty = name.rpartition(".")
            i = self._input_index.get(name)
            inputs[name] = float(p[i]) if i is not None else float("nan")
            if qty == "length" and not res.converged:
                # at an equilibrium the route length equals the held length (to the
                # tolerance); elsewhere report where the wire actually is
                inputs[name] = kinematics()[1][cable].length_m
        pushing = list(cert.pushing) if cert is not None else []
        coords = dict(zip(mod.COORDINATE_NAMES, q.tolist()))
        if mod.PLATE_NAMES:  # the plates' x-y-z Euler angles, derived from their rotations
            for pl, pose in zip(mod.PLATE_NAMES, mod.plate_pose(q).tolist()):
                for c, v in zip("xyz", pose[3:]):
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

    @functools.cached_property
    def _certificate_plan(self) -> CertificatePlan:
        return CertificatePlan(self.topology, self.module)

    @functools.cached_property
    def _rotation_columns(self) -> list[int]:
        """Index in x of each free plate's first rotation parameter."""
        names = list(self.module.COORDINATE_NAMES)
        return [names.index(f"{pl}.rot_x") for pl in self.module.PLATE_NAMES]

    def _canonical_rotations(self, res: S.NewtonResult) -> S.NewtonResult:
        """Rotation parameters past a half turn (|rho| > 4) to their shadow set (same rotation).

        The chart is singular only at a full turn; keeping |rho| <= 4 keeps every stored
        posture (and every warm start from it) far from that.
        """
        cols = self._rotation_columns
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
        self, res: S.NewtonResult, p: np.ndarray
    ) -> tuple[S.NewtonResult, str, int]:
        """Remove a self-stress among the loop-closing bars from a converged solution.

        When the closure bars' length constraints are dependent (e.g. four bars between two
        plates), the posture is determined but the bar forces are not: the Jacobian is
        singular along a pattern of bar forces that balances itself. Newton then returns
        forces of arbitrary size. Keep the minimum-norm forces and say so.
        """
        mod = self.module
        r, jac = mod.residual_and_jacobians(res.x, p)
        forces = slice(mod.NQ, mod.NQ + mod.NB)
        a = jac[: mod.NQ, forces]  # generalized forces per unit bar force (linear in them)
        sv = np.linalg.svd(a, compute_uv=False)
        rank = int(np.sum(sv > INDETERMINATE_RCOND * max(sv[0], 1e-300))) if sv.size else 0
        k = mod.NB - rank
        if k <= 0:
            return res, "", 0
        # the bar forces of least norm that balance the same loads: one answer for a
        # posture, however Newton reached it (cold or warm)
        lam0 = res.x[forces]
        lam, *_ = np.linalg.lstsq(a, a @ lam0 - r[: mod.NQ], rcond=INDETERMINATE_RCOND)
        x = res.x.copy()
        x[forces] = lam
        norm = float(np.max(np.abs(mod.residual(x, p) * S.row_scale(mod, p))))
        plural = "s" if k > 1 else ""
        if not norm < self.options.tol:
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

    def _laws(self, p: np.ndarray) -> list[str]:
        w = p[self.module._CP :].reshape(self.module.NC, 7)
        return [LAWS[i] for i in np.argmax(w[:, :3], axis=1).tolist()]

    def _actuated_inputs_cached(self, topo: Topology) -> list[str]:
        """actuated_inputs(topo), remembered for the last topology object (topologies are
        immutable; a motion or IK kernel passes the same one at every step)."""
        if self._actuated_cache is None or self._actuated_cache[0] is not topo:
            self._actuated_cache = (topo, self.actuated_inputs(topo))
        return self._actuated_cache[1]

    def _bar_forces(self, nodes, t, lam, p, topo: Topology) -> dict[str, S.BarState]:
        """Axial force at mid-bar (positive = compression), from node equilibrium."""
        mod = self.module
        g = p[0:3]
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

    # -- inverse kinematics -----------------------------------------------------
    def top_plate(self) -> str:
        plates = self.module.PLATE_NAMES
        if not plates:
            raise SolverInputError(f"{self.topology.name} has no free plate to target")
        if len(plates) == 1:
            return plates[0]
        names = list(self.module.COORDINATE_NAMES)
        x0 = self.initial_x()
        return max(plates, key=lambda pl: x0[names.index(f"{pl}.z")])

    def _ik_targets(self, target, plate, orientation) -> dict[str, float]:
        plate = plate or self.top_plate()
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
                raise SolverInputError(
                    "an orientation target needs all three x-y-z Euler angles (rad)"
                )
            rho = 4.0 * mrp_of(rotation_xyz([float(v) for v in angles]))
            for c, v in zip("xyz", rho):
                targets[f"{plate}.rot_{c}"] = float(v)
        for k in targets:
            if k not in self.module.COORDINATE_NAMES:
                raise SolverInputError(
                    f"IK target {k!r} is not a coordinate of {self.topology.name}"
                )
        return targets

    def ik(
        self,
        target,
        overrides: Mapping[str, object] | None = None,
        guess: S.EquilibriumResult | None = None,
        plate: str | None = None,
        orientation=None,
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
        topo = self.effective_topology(overrides, guess)
        targets = self._ik_targets(target, plate, orientation)
        free_inputs = list(free_inputs or self.actuated_inputs(topo))
        if guess is None:
            guess = self.solve(topology=topo, stability=False)
            if not guess.converged:
                return self._ik_fail(
                    guess, targets, free_inputs, f"no starting equilibrium: {guess.reason}"
                )
        kernel = _IKKernel(self, topo, list(targets), free_inputs)
        if kernel.error:
            raise SolverInputError(kernel.error)
        return self._ik_slack(kernel, guess, np.array(list(targets.values())), first_step)

    def _ik_slack(self, kernel, guess, target: np.ndarray, first_step: float, **kw):
        """kernel.solve with springs as a complementarity problem (as in solve)."""
        mod = self.module
        res = kernel.solve(guess, target, first_step, **kw)
        w0 = kernel.p_base[mod._CP :].reshape(mod.NC, 7).copy()
        orig = kernel.p_base.copy()
        springs = w0[:, 1] > 0.5
        if not springs.any():
            return res
        slack = np.zeros(mod.NC, dtype=bool)
        try:
            for _ in range(2 * mod.NC + 2):
                if not res.converged:
                    return res
                t = res.x[mod.NQ + mod.NB :]
                lengths = mod.cable_lengths(res.x[: mod.NQ])
                l0 = w0[:, 5]
                make_slack = springs & ~slack & (t < -1e-9)
                make_taut = slack & (lengths > l0 + 1e-10)
                if not (make_slack.any() or make_taut.any()):
                    res.slack = [mod.CABLE_NAMES[c] for c in np.flatnonzero(slack)]
                    return res
                for c in np.flatnonzero(make_slack | make_taut):
                    base = mod._CP + 7 * c
                    if make_slack[c]:
                        kernel.p_base[base : base + 4] = (1.0, 0.0, 0.0, 0.0)
                    else:
                        kernel.p_base[base : base + 7] = orig[base : base + 7]
                slack = (slack | make_slack) & ~make_taut
                res = kernel.solve(res, target, 1.0, **kw)
            res = dataclasses.replace(
                res, converged=False, reason="the set of slack springs did not settle"
            )
            return res
        finally:
            kernel.p_base[:] = orig

    def _ik_fail(self, guess, targets, free_inputs, reason) -> S.EquilibriumResult:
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
        self, result: S.EquilibriumResult, outputs: list[str], inputs: list[str]
    ) -> np.ndarray:
        """d outputs / d inputs along the equilibrium manifold (Eq. 26 restricted)."""
        mod = self.module
        _, jx, jp = mod.residual_and_jacobians(result.x, result.p, True)
        ii = [mod.INPUT_NAMES.index(n) for n in inputs]
        dx = -np.linalg.lstsq(jx, jp[:, ii], rcond=None)[0]
        oi = [mod.UNKNOWN_NAMES.index(n) for n in outputs]
        return dx[oi]

    def _ik_report(self, res, targets, free_inputs, sens: np.ndarray | None = None) -> dict:
        if sens is None:
            sens = self.sensitivity(res, list(targets), free_inputs)
        sv = np.linalg.svd(sens, compute_uv=False) if sens.size else np.array([])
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
        self,
        result: S.EquilibriumResult,
        delta_targets: Mapping[str, float] | Iterable[float],
        free_inputs: list[str] | None = None,
        plate: str | None = None,
    ) -> dict[str, float]:
        """The paper's Eq. 29: Delta-inputs for a Delta plate position, at an equilibrium."""
        mod = self.module
        plate = plate or self.top_plate()
        if not isinstance(delta_targets, Mapping):
            delta_targets = {f"{plate}.{c}": float(v) for c, v in zip("xyz", delta_targets)}
        free_inputs = list(free_inputs or self.actuated_inputs(p=result.p))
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

    # -- motions ------------------------------------------------------------------
    def motion(
        self,
        rows: list[dict[str, float]],
        mode: str,
        overrides: Mapping[str, object] | None = None,
        progress: Callable[[int, int], None] | None = None,
        max_depth: int = 4,
    ) -> list[S.EquilibriumResult]:
        """Solve a sequence: mode "forward" (rows of input values) or "inverse" (rows of targets).

        Each step is warm-started from the last solved one; a failed step is split in
        halves (up to 2**max_depth substeps) between the previous and the current row.
        A step that still fails is returned with converged False and the motion goes on
        from the last good posture.
        """
        topo = self.effective_topology(overrides)
        prev = self.solve(topology=topo, stability=False)
        if not prev.converged:
            raise PrismgenError(
                f"the motion's starting equilibrium did not converge: {prev.reason}"
            )
        if mode == "forward":
            names = list(rows[0]) if rows else []
            for name in names:
                if name not in self.module.INPUT_NAMES:
                    raise SolverInputError(f"motion column {name!r} is not an input of {topo.name}")
            idx = [self.module.INPUT_NAMES.index(n) for n in names]
            base_p = self.input_vector(topo)

            def step(guess, row):
                p = base_p.copy()
                p[idx] = [row[n] for n in names]
                res, p, slack = self._settle_slack(
                    self._solve_warm(guess, p), p, lambda pp, xx: self._solve_p(pp, xx)
                )
                return self._result(res, p, topo, stability=False, extra_slack=slack)
        elif mode == "inverse":
            keys = list(self._ik_targets(rows[0], None, None)) if rows else []
            kernel = _IKKernel(self, topo, keys, self.actuated_inputs(topo))
            if kernel.error:
                raise SolverInputError(kernel.error)

            def step(guess, row):
                vals = self._ik_targets(row, None, None)
                target = np.array([vals[k] for k in keys])
                return self._ik_slack(kernel, guess, target, 1.0, stability=False)
        else:
            raise SolverInputError(f"motion mode must be forward or inverse, not {mode!r}")

        results: list[S.EquilibriumResult] = []
        prev_row = None
        for k, row in enumerate(rows):
            res = self._motion_step(step, prev, prev_row, row, max_depth)
            results.append(res)
            if res.converged:
                prev, prev_row = res, row
            if progress:
                progress(k + 1, len(rows))
        return results

    def _motion_step(self, step, prev, prev_row, row, depth):
        res = step(prev, row)
        if res.converged or prev_row is None or depth == 0:
            return res
        mid = {k: 0.5 * (prev_row[k] + row[k]) for k in row}
        half = self._motion_step(step, prev, prev_row, mid, depth - 1)
        if not half.converged:
            return res
        return self._motion_step(step, half, mid, row, depth - 1)

    def _apply_inputs(self, topo: Topology, row: Mapping[str, float]) -> Topology:
        out = topo
        for name, v in row.items():
            cable, _, qty = name.rpartition(".")
            try:
                cab = out.cable(cable)
            except StopIteration:
                raise SolverInputError(f"motion column {name!r}: no cable {cable!r}") from None
            if qty not in CABLE_QUANTITIES:
                raise SolverInputError(f"motion column {name!r}: {qty!r} is not a cable quantity")
            out = out.replace_cable(cab.with_value(qty, v))
        return out

    # -- batched equilibria -------------------------------------------------------
    def solve_batch(
        self, p_batch: np.ndarray, x0: np.ndarray, tol: float | None = None, max_iter: int = 30
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Newton on many input vectors at once (batched generated code).

        Returns (x of shape (B, NX), converged mask, scaled residual inf-norms).
        Steps are damped per configuration by halving until the residual decreases.
        Springs that would push are solved as slack (as in `solve`); the mask of slack
        springs, shape (B, NC), is left in `self.last_batch_slack`.
        """
        mod = self.module
        p_batch = np.array(np.atleast_2d(p_batch), dtype=float)
        orig = p_batch.copy()
        b = p_batch.shape[0]
        x = np.broadcast_to(x0, (b, mod.NX)).copy()
        x, conv, norm = self._newton_batch(p_batch, x, tol, max_iter)
        # springs as a complementarity problem, as in solve: slack exactly when L <= L0
        w0 = orig[:, mod._CP :].reshape(b, mod.NC, 7)
        springs = w0[:, :, 1] > 0.5
        slack = np.zeros((b, mod.NC), dtype=bool)
        for _ in range(2 * mod.NC + 2 if springs.any() else 0):
            t = x[:, mod.NQ + mod.NB :]
            lengths = mod.cable_lengths_batch(x[:, : mod.NQ])
            make_slack = conv[:, None] & springs & ~slack & (t < -1e-9)
            make_taut = conv[:, None] & slack & (lengths > w0[:, :, 5] + 1e-10)
            change = make_slack | make_taut
            rows = np.flatnonzero(change.any(axis=1))
            if not rows.size:
                break
            for r, c in zip(*np.nonzero(change)):
                base = mod._CP + 7 * c
                if make_slack[r, c]:
                    p_batch[r, base : base + 4] = (1.0, 0.0, 0.0, 0.0)
                else:
                    p_batch[r, base : base + 7] = orig[r, base : base + 7]
            slack = (slack | make_slack) & ~make_taut
            xr, cr, nr = self._newton_batch(p_batch[rows], x[rows], tol, max_iter)
            x[rows], conv[rows], norm[rows] = xr, cr, nr
        self.last_batch_slack = slack
        return x, conv, norm

    def _newton_batch(self, p_batch: np.ndarray, x: np.ndarray, tol, max_iter: int):
        mod = self.module
        tol = tol or self.options.tol
        x = x.copy()
        scale = np.stack([S.row_scale(mod, pb) for pb in p_batch[:1]])[0]
        with np.errstate(all="ignore"):
            r = mod.residual_batch(x, p_batch) * scale
            norm = np.max(np.abs(r), axis=1)
            for _ in range(max_iter):
                active = norm >= tol
                if not active.any():
                    break
                xa, pa = x[active], p_batch[active]
                jac = mod.residual_D_unknowns_batch(xa, pa)
                dx = np.linalg.solve(jac, -(r[active] / scale)[..., None])[..., 0]
                alpha = np.ones(xa.shape[0])
                merit = np.sum(r[active] ** 2, axis=1)
                for _h in range(12):
                    xt = xa + alpha[:, None] * dx
                    rt = mod.residual_batch(xt, pa) * scale
                    mt = np.sum(rt**2, axis=1)
                    ok = np.isfinite(mt) & (mt <= merit * (1 - 1e-4 * alpha))
                    if ok.all():
                        break
                    alpha = np.where(ok, alpha, 0.5 * alpha)
                x[active] = xt
                r[active] = rt
                norm = np.max(np.abs(r), axis=1)
        return x, norm < tol, norm


class _IKKernel:
    """The inverse problem for fixed targeted coordinates and free inputs, reused per step."""

    def __init__(
        self, robot: Robot, topo: Topology, target_keys: list[str], free_inputs: list[str]
    ):
        mod = robot.module
        self.robot, self.topo, self.mod = robot, topo, mod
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
        self.p_base = robot.input_vector(topo)
        # only per-cable inputs free: the gravity and mass columns of d/dp are not needed
        self.jp_mode = "cables" if all(i >= mod._CP for i in self.ii) else True
        self.scale = S.row_scale(mod, self.p_base)
        self.n_geom = self.keep.size - mod.NB - mod.NC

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
        for k, name in enumerate(self.free_inputs):  # held lengths start at the guess's lengths
            if name.endswith(".length"):
                cable = name.rpartition(".")[0]
                c = mod.CABLE_NAMES.index(cable)
                if not (guess.p.shape == p.shape and guess.p[mod._CP + 7 * c + 2] > 0.5):
                    # (a guess that held this length already has it in p, to 1e-11 m)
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
        fun = S.counted(fun, self.robot.options.max_evaluations)
        residual = S.counted(residual, self.robot.options.max_evaluations, fun.calls)
        z = np.concatenate([guess.x[keep], p[ii]])
        start = guess.x[tidx]
        a = None
        if first_step >= 1.0 and guess.ik_jacobians is not None:
            # predictor: the tangent of the solution path at the guess (Eq. 29 itself); its
            # matrix also serves Newton's first (chord) step
            jx, jp = guess.ik_jacobians
            a = np.hstack([jx[:, keep], jp[:, ii]])
            try:
                z = z - _solve(a, jx[:, tidx] @ (target - start))
            except np.linalg.LinAlgError:
                a = None
        frac, step, it_total, nr = 0.0, first_step, 0, None
        opts = self.robot.options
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
        res = self.robot._result(
            S.NewtonResult(x, converged, it_total, norm, reason),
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
        res.ik = self.robot._ik_report(
            res, dict(zip(self.keys, target.tolist())), self.free_inputs, sens
        )
        if converged and state["last"] is not None:
            res.ik_jacobians = state["last"]
        if converged and res.ik["singular"]:
            res.reason = "converged at a singular configuration: " + res.ik["note"]
        return res


def _solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a^-1 b by LAPACK dgesv (np.linalg.solve's answer, with less overhead per call)."""
    x, info = dgesv(a, b)[2:]
    if info != 0:
        raise np.linalg.LinAlgError("singular matrix")
    return x


def _load_topology(path_or_name: str | Path) -> Topology:
    from prismgen.registry import load_any

    return load_any(str(path_or_name))
