"""The user-facing model: load a topology, solve equilibria, inverse kinematics, motions.

    robot = Robot.load("topologies/paper_triangular_2stage.yaml")
    res = robot.solve(overrides={"a1.tension": 70})
    ik = robot.ik(target=(0.0, 0.0, 1.55))

`Robot` is the thin face: it loads, applies --set overrides and builds input vectors and
guesses; the work lives in a module each: prismgen.statics.equilibrium (solve and results),
prismgen.statics.ik, prismgen.statics.motion, prismgen.statics.batch. Runs only generated code; sympy is imported
only when a module must be (re)generated.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from types import ModuleType

import numpy as np

from prismgen.errors import SolverInputError
from prismgen.model.rotations import mrp_of, rotation_xyz
from prismgen.model.topology import CABLE_QUANTITIES, LAWS, Topology
from prismgen.statics import batch, equilibrium, ik, motion
from prismgen.statics import solver as S
from prismgen.statics.certificate import CertificatePlan
from prismgen.statics.equilibrium import (  # noqa: F401 - part of the public namespace
    INDETERMINATE_RCOND,
    LAW_INPUT_QUANTITY,
    _as_float,
    checked_value,
)
from prismgen.statics.ik import SINGULAR_RATIO  # noqa: F401 - part of the public namespace
from prismgen.symbolic.spec import layout_of

GEOMETRY_FIELDS = ("length",)


def parse_set(items: Iterable[str]) -> dict[str, str]:
    """KEY=VALUE strings (the CLI's --set) into a mapping, with clear errors."""
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise SolverInputError(f"--set {item!r}: expected KEY=VALUE, e.g. a1.tension=70")
        out[key.strip()] = value.strip()
    return out


class Robot:
    """A topology with its generated code, ready to solve."""

    def __init__(
        self,
        topology: Topology,
        module: ModuleType,
        formulation: str = "general",
        backend: str | None = None,
    ):
        from prismgen.fast import kernels as fast

        self.topology = topology
        # compiled kernels when numba is installed (backend, else $PRISMGEN_BACKEND: auto,
        # numpy or numba; see prismgen.fast.kernels); the NumPy module stays at fast.reference(...)
        self.module = fast.select(module, backend)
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
        from prismgen.symbolic.codegen import load_generated

        topology = _load_topology(path_or_name)
        if formulation != "general":
            from prismgen.paper.robot import PaperRobot

            return PaperRobot.from_topology(topology, regenerate=regenerate)
        return cls(
            topology, load_generated(topology, "general", regenerate=regenerate), formulation
        )

    @classmethod
    def from_topology(cls, topology: Topology, regenerate: bool = True) -> Robot:
        from prismgen.symbolic.codegen import load_generated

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
                v = checked_value(key, rest.pop(key), "length")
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
                    mag = checked_value(key, parts[0], "gravity")
                    gravity = (0.0, 0.0, -abs(mag)) if mag else (0.0, 0.0, 0.0)
                elif len(parts) == 3:
                    gravity = tuple(checked_value(key, v, "gravity") for v in parts)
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
                    v = checked_value(key, value, field)
                    cables[name] = cables[name].with_value(field, v)
                else:
                    raise SolverInputError(
                        f"--set {key}: cable {name} has no field {field!r} "
                        f"(law, {', '.join(CABLE_QUANTITIES)})"
                    )
            elif field == "mass" and (
                name in nodes or name in bars or name in bodies or name == "node_masses"
            ):
                v = checked_value(key, value, "mass")
                if name in bars:
                    bars[name] = dataclasses.replace(bars[name], mass_kg=v)
                elif name in bodies:
                    bodies[name] = dataclasses.replace(bodies[name], mass_kg=v)
                else:
                    masses[name] = v
            elif name == "node_masses" and field == "default":
                default_mass = checked_value(key, value, "mass")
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
        laws = (
            dict(zip(self.module.CABLE_NAMES, equilibrium._laws(self, p)))
            if p is not None
            else None
        )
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
        layout = layout_of(mod)
        x[mod.NQ + mod.NB :] = layout.prescribed_tensions(p, mod.cable_lengths(q))
        held = np.flatnonzero(layout.has_law(p, "length"))
        unknown = [mod.NQ + i for i in range(mod.NB)] + (mod.NQ + mod.NB + held).tolist()
        if unknown:
            r, jx = mod.residual_and_jacobians(x, p)
            a = jx[: mod.NQ][:, unknown]
            sol, *_ = np.linalg.lstsq(a, -r[: mod.NQ], rcond=None)
            x[unknown] += sol
        return x

    # -- forward equilibrium ----------------------------------------------------
    def default_equilibrium(self) -> S.EquilibriumResult:
        return equilibrium.default_equilibrium(self)

    def solve(
        self,
        overrides: Mapping[str, object] | None = None,
        guess: S.EquilibriumResult | np.ndarray | None = None,
        topology: Topology | None = None,
        stability: bool = True,
    ) -> S.EquilibriumResult:
        """Forward equilibrium for the file's inputs with `overrides` applied.

        The work is done by prismgen.statics.equilibrium.solve.
        """
        return equilibrium.solve(self, overrides, guess, topology, stability)

    @functools.cached_property
    def _input_index(self) -> dict[str, int]:
        return {n: i for i, n in enumerate(self.module.INPUT_NAMES)}

    def _solve_warm(self, guess: S.EquilibriumResult, p: np.ndarray) -> S.NewtonResult:
        return equilibrium._solve_warm(self, guess, p)

    @functools.cached_property
    def _law_selectors(self) -> np.ndarray:
        """Indices in p of every cable's law selectors (one per law)."""
        return layout_of(self.module).law_selectors

    def _solve_p(
        self, p: np.ndarray, x0: np.ndarray, jac0: np.ndarray | None = None
    ) -> S.NewtonResult:
        return equilibrium._solve_p(self, p, x0, jac0)

    def _continuation(
        self, x_start: np.ndarray, p_start: np.ndarray, p_end: np.ndarray
    ) -> S.NewtonResult:
        return equilibrium._continuation(self, x_start, p_start, p_end)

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
        return equilibrium._result(self, res, p, topo, stability, extra_slack, task)

    @functools.cached_property
    def _certificate_plan(self) -> CertificatePlan:
        return CertificatePlan(self.topology, self.module)

    @functools.cached_property
    def _rotation_columns(self) -> list[int]:
        """Index in x of each free plate's first rotation parameter."""
        names = list(self.module.COORDINATE_NAMES)
        return [names.index(f"{pl}.rot_x") for pl in self.module.PLATE_NAMES]

    def _actuated_inputs_cached(self, topo: Topology) -> list[str]:
        """actuated_inputs(topo), remembered for the last topology object (topologies are
        immutable; a motion or IK kernel passes the same one at every step)."""
        if self._actuated_cache is None or self._actuated_cache[0] is not topo:
            self._actuated_cache = (topo, self.actuated_inputs(topo))
        return self._actuated_cache[1]

    # -- inverse kinematics -----------------------------------------------------
    def top_plate(self) -> str:
        return ik.top_plate(self)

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

        The work is done by prismgen.statics.ik.ik.
        """
        return ik.ik(self, target, overrides, guess, plate, orientation, free_inputs, first_step)

    def sensitivity(
        self, result: S.EquilibriumResult, outputs: list[str], inputs: list[str]
    ) -> np.ndarray:
        """d outputs / d inputs along the equilibrium manifold (Eq. 26 restricted).

        The work is done by prismgen.statics.ik.sensitivity.
        """
        return ik.sensitivity(self, result, outputs, inputs)

    def differential_ik(
        self,
        result: S.EquilibriumResult,
        delta_targets: Mapping[str, float] | Iterable[float],
        free_inputs: list[str] | None = None,
        plate: str | None = None,
    ) -> dict[str, float]:
        """The paper's Eq. 29: Delta-inputs for a Delta plate position, at an equilibrium.

        The work is done by prismgen.statics.ik.differential_ik.
        """
        return ik.differential_ik(self, result, delta_targets, free_inputs, plate)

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

        The work is done by prismgen.statics.motion.motion.
        """
        return motion.motion(self, rows, mode, overrides, progress, max_depth)

    # -- batched equilibria -------------------------------------------------------
    def solve_batch(
        self, p_batch: np.ndarray, x0: np.ndarray, tol: float | None = None, max_iter: int = 30
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Newton on many input vectors at once (batched generated code).

        The work is done by prismgen.statics.batch.solve_batch.
        """
        return batch.solve_batch(self, p_batch, x0, tol, max_iter)


def _load_topology(path_or_name: str | Path) -> Topology:
    from prismgen.model.registry import load_any

    return load_any(str(path_or_name))
