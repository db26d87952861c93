"""The user-facing model: load a topology, solve equilibria, inverse kinematics, motions.

    robot = Robot.load("topologies/paper_triangular_2stage.yaml")
    res = robot.solve(overrides={"a1.tension": 70})
    ik = robot.ik(target=(0.0, 0.0, 1.55))

`Robot` is the thin face: it loads a topology with its generated module into a
`prismgen.statics.system.System` (the statics model value, `robot.system`) and delegates
every method to the statics functions: prismgen.statics.equilibrium (solve, --set
overrides, results), .ik, .motion, .batch. `load` returns a `Robot` or, for formulation
"paper", a `prismgen.paper.robot.PaperRobot`; both offer `RobotLike`. Runs only generated
code; sympy is imported only when a module must be (re)generated.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from types import ModuleType
from typing import Protocol

import numpy as np

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.fast import kernels as fast
from prismgen.model.overrides import actuation_laws, actuation_name
from prismgen.model.quantities import checked_value
from prismgen.model.registry import load_any
from prismgen.model.topology import Topology
from prismgen.paper.robot import PaperRobot
from prismgen.statics import batch, equilibrium, friction, ik, motion
from prismgen.statics import solver as S
from prismgen.statics.equilibrium import GEOMETRY_FIELDS
from prismgen.statics.system import System
from prismgen.symbolic.codegen import load_generated


class RobotLike(Protocol):
    """What a loaded robot of either formulation offers (`load` returns one)."""

    formulation: str
    options: S.SolverOptions

    @property
    def topology(self) -> Topology: ...

    @property
    def module(self) -> ModuleType: ...

    def solve(
        self,
        overrides: Mapping[str, object] | None = None,
        guess: S.EquilibriumResult | np.ndarray | None = None,
    ) -> S.EquilibriumResult: ...

    def top_plate(self) -> str: ...


def load(
    path_or_name: str | Path,
    formulation: str = "general",
    regenerate: bool = True,
    actuation: str = "file",
) -> Robot | PaperRobot:
    """A topology file or registered name, with its generated module for `formulation`:
    "general" (any topology: a Robot) or "paper" (the paper's CE1-CE6: a PaperRobot, whose
    laws are fixed: tension-controlled only). `actuation`: see Robot."""
    if formulation == "general":
        return Robot.load(path_or_name, regenerate=regenerate, actuation=actuation)
    if formulation == "paper":
        topology = load_any(str(path_or_name))
        # the paper's formulation is the tension-controlled model: "file" means it too
        if actuation != "file" and actuation_laws(topology, actuation):
            raise SolverInputError(
                f"--actuation {actuation}: the paper's formulation models the robot "
                "tension-controlled only (its CE1-CE6 fix the laws); use --formulation general"
            )
        return PaperRobot.from_topology(topology, regenerate=regenerate)
    raise SolverInputError(f"formulation must be general or paper, not {formulation!r}")


class Robot:
    """A topology with its generated code, ready to solve (the face of prismgen.statics).

    `actuation` says how the robot is driven (model.overrides.actuation_laws): "file" (the
    topology's own `actuation:`), "tension" (the laws the file writes) or "rig". The
    robot's `topology` is the design under that actuation; `design` is the file's.
    """

    formulation = "general"

    def __init__(
        self,
        topology: Topology,
        module: ModuleType,
        backend: str | None = None,
        actuation: str = "file",
    ):
        # compiled kernels when numba is installed (backend, else $PRISMGEN_BACKEND: auto,
        # numpy or numba; see prismgen.fast.kernels); the NumPy module stays at fast.reference(...)
        self.design = topology
        self.actuation_choice = actuation
        self.actuation = actuation_name(topology, actuation)
        self.system = equilibrium.actuated(
            System(topology, fast.select(module, backend)), actuation
        )

    @property
    def topology(self) -> Topology:
        return self.system.topology

    @property
    def module(self) -> ModuleType:
        return self.system.module

    @property
    def options(self) -> S.SolverOptions:
        return self.system.options

    @options.setter
    def options(self, value: S.SolverOptions) -> None:
        self.system.options = value

    @property
    def last_batch_slack(self) -> np.ndarray | None:
        """The slack-spring mask of the last solve_batch, shape (B, NC)."""
        return self.system.last_batch_slack

    # -- construction ---------------------------------------------------------
    @classmethod
    def load(
        cls, path_or_name: str | Path, regenerate: bool = True, actuation: str = "file"
    ) -> Robot:
        """A topology file or registered name with its general module (`load` also
        offers the paper's formulation)."""
        return cls.from_topology(
            load_any(str(path_or_name)), regenerate=regenerate, actuation=actuation
        )

    @classmethod
    def from_topology(
        cls, topology: Topology, regenerate: bool = True, actuation: str = "file"
    ) -> Robot:
        return cls(
            topology,
            load_generated(topology, "general", regenerate=regenerate),
            actuation=actuation,
        )

    def with_geometry(self, overrides: Mapping[str, object] | None) -> tuple[Robot, dict]:
        """Apply `--set BAR.length=...` (geometry compiled into the generated code).

        Returns a Robot for the changed topology (its module generated and cached under a
        hash of the changed topology, not of the file) and the remaining overrides.
        """
        rest = dict(overrides or {})
        bars = {b.name: b for b in self.design.bars}
        changed = {}
        for key in list(rest):
            name, _, field = key.rpartition(".")
            if name in bars and field in GEOMETRY_FIELDS:
                v = checked_value(key, rest.pop(key), "length")
                changed[name] = dataclasses.replace(bars[name], length_m=v)
        if not changed:
            return self, rest
        topo = dataclasses.replace(
            self.design,
            name=self.design.name + "__set",
            bars=tuple(changed.get(b.name, b) for b in self.design.bars),
            source_sha256=None,  # hashed by content: the file no longer describes it
            source_path=None,
        )
        # the actuation again on the changed design: its held values from its own equilibrium
        return Robot.from_topology(topo, actuation=self.actuation_choice), rest

    # -- inputs and guesses (prismgen.statics.system.System) -----------------------
    def effective_topology(
        self, overrides: Mapping[str, object] | None, reference: S.EquilibriumResult | None = None
    ) -> Topology:
        """The topology with --set overrides applied (prismgen.statics.equilibrium)."""
        return equilibrium.effective_topology(self.system, overrides, reference)

    def input_vector(self, topology: Topology | None = None) -> np.ndarray:
        """The generated module's input vector p for a (possibly overridden) topology."""
        return self.system.input_vector(topology)

    def actuated_inputs(
        self, topology: Topology | None = None, p: np.ndarray | None = None
    ) -> list[str]:
        """Input names of the actuated cables, with the quantity their law controls."""
        return self.system.actuated_inputs(topology, p)

    def initial_x(self, topology: Topology | None = None) -> np.ndarray:
        """Unknowns from the topology's initial guess; multipliers by least squares."""
        return self.system.initial_x(topology)

    def multipliers_for(self, q: np.ndarray, p: np.ndarray) -> np.ndarray:
        """x for coordinates q: given tensions where the law fixes them, the rest by least squares."""
        return self.system.multipliers_for(q, p)

    # -- forward equilibrium ----------------------------------------------------
    def default_equilibrium(self) -> S.EquilibriumResult:
        return equilibrium.default_equilibrium(self.system)

    def solve(
        self,
        overrides: Mapping[str, object] | None = None,
        guess: S.EquilibriumResult | np.ndarray | None = None,
        topology: Topology | None = None,
        stability: bool = True,
        history: friction.FrictionState | None = None,
    ) -> S.EquilibriumResult:
        """Forward equilibrium for the file's inputs with `overrides` applied; with friction
        at the pulleys, from the cables' state `history` (default: see equilibrium.solve).

        The work is done by prismgen.statics.equilibrium.solve.
        """
        return equilibrium.solve(self.system, overrides, guess, topology, stability, history)

    def friction_band(self, overrides: Mapping[str, object] | None = None):  # noqa: ANN201
        """The range of the top plate's height and twist that friction at the pulleys allows
        for these inputs (prismgen.statics.band.Band), around the frictionless equilibrium
        of the same inputs."""
        import prismgen.statics.band as band  # noqa: PLC0415 - scipy.optimize, only for this

        topo = self.effective_topology(overrides)
        if not topo.has_friction:
            raise SolverInputError(
                "the friction band needs friction at the pulleys: give --friction MU, "
                "--set CABLE.mu=MU or a cable's friction: in the file"
            )
        start = equilibrium.solve(
            self.system, topology=equilibrium.frictionless(topo), stability=False
        )
        if not start.converged:
            raise PrismgenError(f"the frictionless equilibrium did not converge: {start.reason}")
        plan = self.system.friction_plan(topo)
        return band.band(self.system, plan, start.p, start.x, self.top_plate())

    # -- inverse kinematics -----------------------------------------------------
    def top_plate(self) -> str:
        return ik.top_plate(self.system)

    def ik(
        self,
        target: Mapping[str, float] | Iterable[float],
        overrides: Mapping[str, object] | None = None,
        guess: S.EquilibriumResult | None = None,
        plate: str | None = None,
        orientation: Iterable[float] | None = None,
        free_inputs: list[str] | None = None,
        first_step: float = 0.25,
    ) -> S.EquilibriumResult:
        """Inputs and posture that put the plate at `target` (the paper's Eqs. 27-29, nonlinear).

        The work is done by prismgen.statics.ik.ik.
        """
        return ik.ik(
            self.system, target, overrides, guess, plate, orientation, free_inputs, first_step
        )

    def sensitivity(
        self, result: S.EquilibriumResult, outputs: list[str], inputs: list[str]
    ) -> np.ndarray:
        """d outputs / d inputs along the equilibrium manifold (Eq. 26 restricted).

        The work is done by prismgen.statics.ik.sensitivity.
        """
        return ik.sensitivity(self.system, result, outputs, inputs)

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
        return ik.differential_ik(self.system, result, delta_targets, free_inputs, plate)

    # -- motions ------------------------------------------------------------------
    def motion(
        self,
        rows: list[dict[str, float]],
        mode: str,
        overrides: Mapping[str, object] | None = None,
        progress: Callable[[int, int], None] | None = None,
        max_depth: int = 4,
        stability: bool = False,
        history: friction.FrictionState | None = None,
    ) -> list[S.EquilibriumResult]:
        """Solve a sequence: mode "forward" (rows of input values) or "inverse" (rows of
        targets); with friction, from the cables' state `history` (default: frictionless).

        The work is done by prismgen.statics.motion.motion.
        """
        return motion.motion(
            self.system, rows, mode, overrides, progress, max_depth, stability, history
        )

    # -- batched equilibria -------------------------------------------------------
    def solve_batch(
        self, p_batch: np.ndarray, x0: np.ndarray, tol: float | None = None, max_iter: int = 30
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Newton on many input vectors at once (batched generated code).

        The work is done by prismgen.statics.batch.solve_batch.
        """
        return batch.solve_batch(self.system, p_batch, x0, tol, max_iter)
