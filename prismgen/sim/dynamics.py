"""Dynamics through MuJoCo: settle a robot, drive its inputs over time, compare with statics.

    sim = Simulation.from_robot(robot, overrides={"a1.law": "length"})
    settled = sim.settle()                       # SettleResult: nodes, tensions, converged
    frames = sim.run(times, rows, duration=35.0)  # rows of inputs (a1.length, ...)

The model is prismgen.sim.mjcf's; docs/dynamics.md describes it and what it leaves out. The
checks against prismgen's own statics are `settle_agreement`, `perturbation_return` and
`instability_directions` (tests/test_mujoco.py, benchmarks/check_dynamics.py).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import yaml

from prismgen.api import Robot
from prismgen.errors import EXIT_NOT_CONVERGED, PrismgenError, SolverInputError
from prismgen.hardware.control import Trajectory
from prismgen.model.overrides import rig_actuation
from prismgen.paper.data import ACTIVE, paper_topology_path
from prismgen.sim.mjcf import (
    MjcfModel,
    MjcfOptions,
    model_equilibrium,
    require_mujoco,
    robot_mjcf,
    servo_springs,
)
from prismgen.statics.stability import module_modes, unstable_modes

SETTLE_VELOCITY = 1e-7  # m/s and rad/s: every joint velocity below this ...
SETTLE_HOLD_S = 0.2  # ... for this long counts as settled
SETTLE_KICK_M = 1e-6  # a settle starts from the posture moved this much (an unstable
# equilibrium would otherwise sit still in round-off and look settled)
SETTLE_MAX_S = 60.0  # simulated seconds before a settle gives up
CHECK_EVERY_S = 0.01  # how often the settle criterion is evaluated
# Bounds of one settle or run, checked before anything is simulated (SimulationError, exit 2):
MAX_STEPS = 10_000_000  # MuJoCo steps: about 4 min for the paper robot at ~20 us a step
MAX_FRAMES = 1_000_000  # output rows of one run (--duration / --every); streamed, not kept
MIN_TIMESTEP_S = 1e-7  # s; below it the steps of any useful duration exceed MAX_STEPS
MIN_VELOCITY = 1e-12  # m/s, rad/s: a settled robot's joint velocities are round-off ~1e-11
CHUNK_STEPS = 100_000  # a run's interpolated inputs are made this many steps at a time


class SimulationError(PrismgenError):
    """A simulation that cannot run (bad inputs)."""


class SimulationDiverged(SimulationError):
    """The integration blew up (too large a time step for the stiffness): exit 1."""

    exit_code = EXIT_NOT_CONVERGED


def step_count(seconds: float, timestep_s: float, what: str) -> int:
    """The MuJoCo steps of timestep_s in `seconds`; SimulationError (exit 2) naming the
    option `what` and the bound when they are more than MAX_STEPS (or not a number)."""
    if not (math.isfinite(timestep_s) and timestep_s >= MIN_TIMESTEP_S):
        raise SimulationError(
            f"--timestep {timestep_s:g} s is below {MIN_TIMESTEP_S:g} s, the smallest allowed"
        )
    n = seconds / timestep_s
    if not (math.isfinite(n) and n <= MAX_STEPS):
        raise SimulationError(
            f"{what} {seconds:g} s at --timestep {timestep_s:g} s is {n:.3g} steps, more than "
            f"the {MAX_STEPS:.0e} allowed: at this time step at most {MAX_STEPS * timestep_s:.4g} s"
        )
    return max(1, round(n))


def frame_count(duration_s: float, every_s: float, timestep_s: float) -> int:
    """The output rows of a run; SimulationError (exit 2) when more than MAX_FRAMES."""
    every = max(1, round(every_s / timestep_s))
    n = step_count(duration_s, timestep_s, "--duration") // every + 1
    if n > MAX_FRAMES:
        raise SimulationError(
            f"--duration {duration_s:g} s every {every_s:g} s (--every) is {n} output rows, "
            f"more than the {MAX_FRAMES:.0e} allowed: give a larger --every "
            f"(at least {duration_s / MAX_FRAMES:.3g} s)"
        )
    return n


@dataclass
class SettleResult:
    """A settled (or not) state, in the shape of a solve result's JSON."""

    converged: bool
    reason: str
    time_s: float
    steps: int
    max_velocity: float
    nodes: dict[str, np.ndarray]
    cables: dict[str, dict]  # name -> {law, model, length, tension}

    def to_json(self) -> dict:
        return {
            "task": "settle",
            "converged": self.converged,
            "reason": self.reason,
            "time_s": self.time_s,
            "steps": self.steps,
            "max_velocity": self.max_velocity,
            "nodes": {k: [float(v) for v in vec] for k, vec in self.nodes.items()},
            "cables": self.cables,
        }


@dataclass
class Simulation:
    """A compiled MuJoCo model of a robot and its state (mujoco.MjModel / MjData)."""

    mj: MjcfModel
    model: object
    data: object
    node_names: list[str]
    _tendon: dict[str, int] = field(default_factory=dict)
    _actuator: dict[str, int] = field(default_factory=dict)

    @classmethod
    def from_mjcf(cls, mj: MjcfModel) -> Simulation:
        mujoco = require_mujoco()
        model = mj.compile()
        data = mujoco.MjData(model)
        sim = cls(mj, model, data, mj.topology.node_names())
        sim._tendon = {c.name: i for i, c in enumerate(mj.topology.cables)}
        sim._actuator = {n: i for i, n in enumerate(mj.actuators)}
        sim.reset()
        return sim

    @classmethod
    def from_robot(
        cls,
        robot,
        overrides: Mapping[str, object] | None = None,
        options: MjcfOptions | None = None,
        result=None,
    ) -> Simulation:
        """The model of `robot` with `overrides`, standing in `result`'s posture, by default
        the model's own equilibrium (prismgen.sim.mjcf.model_equilibrium; a result that did not
        converge is used as it is, and the MJCF comment says so)."""
        topo = robot.effective_topology(overrides)
        if result is None:
            result = model_equilibrium(robot, topo, options)[1]
        return cls.from_mjcf(robot_mjcf(robot, result, options, topology=topo))

    # -- state ------------------------------------------------------------------
    def reset(self) -> None:
        """Back to the exported posture at rest, with the controls that hold it."""
        mujoco = require_mujoco()
        mujoco.mj_resetDataKeyframe(self.model, self.data, 0)
        mujoco.mj_forward(self.model, self.data)

    @property
    def time(self) -> float:
        return float(self.data.time)

    def nodes(self) -> dict[str, np.ndarray]:
        return {n: self.data.site(n).xpos.copy() for n in self.node_names}

    def node_array(self) -> np.ndarray:
        return np.array([self.data.site(n).xpos for n in self.node_names])

    def tensions(self) -> dict[str, float]:
        """Every cable's tension (N) in the present state (after mj_forward or a step)."""
        mujoco = require_mujoco()
        d = self.data
        out = {}
        limit_force = {}
        for k in range(d.nefc):
            if d.efc_type[k] == mujoco.mjtConstraint.mjCNSTR_LIMIT_TENDON:
                limit_force[int(d.efc_id[k])] = float(d.efc_force[k])
        for name, cm in self.mj.cables.items():
            i = self._tendon[name]
            length = float(d.ten_length[i])
            if cm.kind == "motor":
                out[name] = float(d.actuator_force[self._actuator[name]])
            elif cm.kind in ("servo", "spring_actuator"):
                out[name] = -float(d.actuator_force[self._actuator[name]])
            elif cm.kind == "spring":
                out[name] = cm.stiffness * max(0.0, length - cm.rest_length)
            else:  # inextensible: the length limit's constraint force
                out[name] = limit_force.get(i, 0.0)
        return out

    def lengths(self) -> dict[str, float]:
        return {n: float(self.data.ten_length[i]) for n, i in self._tendon.items()}

    def cable_states(self) -> dict[str, dict]:
        t, lengths = self.tensions(), self.lengths()
        return {
            n: {
                "law": cm.law,
                "model": cm.kind,
                "length": lengths[n],
                "tension": t[n],
            }
            for n, cm in self.mj.cables.items()
        }

    # -- inputs -----------------------------------------------------------------
    def input_names(self) -> list[str]:
        """Inputs the simulation can drive: CABLE.tension (motors), CABLE.length (servos),
        CABLE.rest_length (actuated springs)."""
        qty = {"motor": "tension", "servo": "length", "spring_actuator": "rest_length"}
        return [f"{n}.{qty[self.mj.cables[n].kind]}" for n in self.mj.actuators]

    def set_inputs(self, row: Mapping[str, float]) -> None:
        allowed = set(self.input_names())
        for name, value in row.items():
            if name not in allowed:
                raise SimulationError(
                    f"input {name!r} cannot be driven in this model (it can drive: "
                    f"{', '.join(sorted(allowed)) or 'nothing'}); set the cable's law with --set"
                )
            cable = name.rpartition(".")[0]
            v = float(value)
            if not math.isfinite(v) or v < 0 or (v == 0 and not name.endswith(".tension")):
                raise SimulationError(f"input {name} = {value!r}: not a usable value")
            self.data.ctrl[self._actuator[cable]] = v - self._offset(name)

    def _offset(self, name: str) -> float:
        """Input minus control: a servo's length input is held by a control shorter by the
        stretch its stiffness gives at the exported tension (CableModel.stretch_m)."""
        cm = self.mj.cables[name.rpartition(".")[0]]
        return cm.stretch_m if cm.kind == "servo" else 0.0

    def perturb_nodes(self, displacement_m: float, rng: np.random.Generator) -> None:
        """Move the joints a small random amount so that the nodes move by about
        `displacement_m` at most (a random direction in joint space, scaled)."""
        mujoco = require_mujoco()
        m, d = self.model, self.data
        before = self.node_array()
        qpos0 = d.qpos.copy()
        dv = rng.normal(size=m.nv)
        moved = 0.0
        for _ in range(2):
            d.qpos[:] = qpos0
            mujoco.mj_integratePos(m, d.qpos, dv, 1.0)
            mujoco.mj_kinematics(m, d)
            moved = float(np.max(np.linalg.norm(self.node_array() - before, axis=1)))
            if moved <= 0:
                raise SimulationError("the random perturbation moved no node")
            dv *= displacement_m / moved
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)

    # -- time -------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        mujoco = require_mujoco()
        mujoco.mj_step(self.model, self.data, n)
        self._check_diverged()

    def _check_diverged(self) -> None:
        """MuJoCo resets a state whose accelerations blow up (and counts a warning)."""
        mujoco = require_mujoco()
        bad = self.data.warning[int(mujoco.mjtWarning.mjWARN_BADQACC)].number
        if bad or not np.all(np.isfinite(self.data.qpos)):
            raise SimulationDiverged(
                "the simulation diverged (MuJoCo found non-finite accelerations and reset the "
                "state); try a smaller --timestep or a softer --servo-kp"
            )

    def settle(
        self,
        velocity: float = SETTLE_VELOCITY,
        hold_s: float = SETTLE_HOLD_S,
        max_time_s: float = SETTLE_MAX_S,
        progress: Callable[[float, float], None] | None = None,
        kick_m: float = SETTLE_KICK_M,
        seed: int = 0,
    ) -> SettleResult:
        """Step until every joint velocity stays below `velocity` for `hold_s`, starting
        from the present state moved by `kick_m` (largest node move, random direction)."""
        mujoco = require_mujoco()
        if not (math.isfinite(velocity) and velocity >= MIN_VELOCITY):
            raise SimulationError(
                f"--velocity {velocity:g} is below {MIN_VELOCITY:g}, the smallest allowed "
                "(a settled robot's joint velocities are round-off, about 1e-11)"
            )
        dt = self.model.opt.timestep
        total = step_count(max_time_s, dt, "--max-time")
        if kick_m > 0 and self.model.nv:
            self.perturb_nodes(kick_m, np.random.default_rng(seed))
        every = max(1, min(round(CHECK_EVERY_S / dt), total))
        start, steps, calm = self.time, 0, 0.0
        vmax = float(np.abs(self.data.qvel).max()) if self.model.nv else 0.0
        converged = False
        while self.time - start < max_time_s:
            self.step(every)
            steps += every
            vmax = float(np.abs(self.data.qvel).max()) if self.model.nv else 0.0
            calm = calm + every * dt if vmax < velocity else 0.0
            if progress:
                progress(self.time - start, max_time_s)
            if calm >= hold_s:
                converged = True
                break
        mujoco.mj_forward(self.model, self.data)
        reason = (
            f"settled: joint velocities below {velocity:g} for {hold_s:g} s"
            if converged
            else f"did not settle in {max_time_s:g} s (largest joint velocity {vmax:.3g})"
        )
        return SettleResult(
            converged, reason, self.time - start, steps, vmax, self.nodes(), self.cable_states()
        )

    def run(
        self,
        times: Sequence[float],
        rows: Sequence[Mapping[str, float]],
        duration: float,
        every_s: float,
        progress: Callable[[float, float], None] | None = None,
        on_frame: Callable[[dict], None] | None = None,
    ) -> list[dict]:
        """Drive the inputs, linearly interpolated between rows at `times` (held after the
        last row), for `duration` seconds; one frame {time, inputs, nodes, tensions} every
        `every_s` seconds, the first at the start. With `on_frame`, each frame goes there
        as it is made and the list holds only the last one (memory stays flat). At most
        MAX_STEPS steps and MAX_FRAMES frames (SimulationError before the first step)."""
        if not rows:
            raise SimulationError("no input rows")
        if not (math.isfinite(duration) and duration > 0):
            raise SimulationError(
                f"--duration must be a positive number of seconds, not {duration}"
            )
        if not (math.isfinite(every_s) and every_s > 0):
            raise SimulationError(f"the output interval must be positive, not {every_s}")
        t = np.asarray(times, dtype=float)
        if np.any(np.diff(t) <= 0):
            raise SimulationError("input times must increase")
        names = list(rows[0])
        table = np.array([[float(r[n]) for n in names] for r in rows])
        self.set_inputs(dict(zip(names, table[0])))  # validates the names and values
        dt = self.model.opt.timestep
        frame_count(duration, every_s, dt)
        out_every = max(1, round(every_s / dt))
        total = step_count(duration, dt, "--duration")

        def inputs_at(first: int, last: int) -> np.ndarray:
            """The inputs at the end of steps first..last (a servo reference moves)."""
            at = np.arange(first, last + 1) * dt
            return np.column_stack([np.interp(at, t, table[:, j]) for j in range(len(names))])

        for first in range(1, total + 1, CHUNK_STEPS):
            low = inputs_at(first, min(total, first + CHUNK_STEPS - 1)).min(axis=0)
            for j, name in enumerate(names):
                if low[j] < 0 or (low[j] == 0 and not name.endswith(".tension")):
                    raise SimulationError(f"input {name} reaches {low[j]:g}: not a usable value")
        index = [self._actuator[n.rpartition(".")[0]] for n in names]
        offsets = np.array([self._offset(n) for n in names])
        start = self.time
        frames = [self._frame(start, names)]
        if on_frame is not None:
            on_frame(frames[0])
        mj_step, model, data = require_mujoco().mj_step, self.model, self.data
        for first in range(1, total + 1, CHUNK_STEPS):
            last = min(total, first + CHUNK_STEPS - 1)
            ctrl = inputs_at(first, last) - offsets
            for k in range(first, last + 1):
                data.ctrl[index] = ctrl[k - first]
                mj_step(model, data)
                if k % out_every == 0 or k == total:
                    self._check_diverged()
                    frame = self._frame(start, names)
                    if on_frame is not None:
                        on_frame(frame)
                        frames = [frame]
                    else:
                        frames.append(frame)
                    if progress:
                        progress(self.time - start, duration)
        return frames

    def _frame(self, start: float, names: list[str]) -> dict:
        require_mujoco().mj_forward(self.model, self.data)
        return {
            "time": self.time - start,
            "inputs": {
                n: float(self.data.ctrl[self._actuator[n.rpartition(".")[0]]]) + self._offset(n)
                for n in names
            },
            "nodes": self.nodes(),
            "tensions": self.tensions(),
        }


# ------------------------------------------------------------- statics checks


def _node_cable_differences(nodes, cables, result) -> tuple[float, float]:
    dn = max(float(np.linalg.norm(np.asarray(nodes[n]) - result.nodes[n])) for n in result.nodes)
    dt = max(abs(cables[c]["tension"] - result.cables[c].tension_n) for c in result.cables)
    return dn, dt


def settle_agreement(
    robot, overrides: Mapping[str, object] | None = None, options: MjcfOptions | None = None
) -> dict:
    """MuJoCo settled from prismgen's equilibrium vs prismgen's statics of the same model.

    `equivalent`: prismgen with servo-held lengths as springs of the servo stiffness (the
    statics MuJoCo has); `held`: prismgen with the lengths held exactly (what a servo of
    infinite stiffness would give). Differences: largest node distance (m) and largest
    cable-tension difference (N).
    """
    options = options or MjcfOptions()
    over = dict(overrides or {})
    topo = robot.effective_topology(over)
    held = robot.solve(topology=topo)
    if not held.converged:
        raise SimulationError(
            f"{robot.topology.name}: prismgen's solve did not converge: {held.reason}"
        )
    tensions = {name: c.tension_n for name, c in held.cables.items()}
    springs = servo_springs(topo, options, tensions=tensions)
    equivalent = held if springs is topo else robot.solve(topology=springs, guess=held)
    if not equivalent.converged:
        raise SimulationError(f"the servo-equivalent solve did not converge: {equivalent.reason}")
    sim = Simulation.from_mjcf(robot_mjcf(robot, held, options, topology=topo))
    settled = sim.settle()
    dn, dt = _node_cable_differences(settled.nodes, settled.cables, equivalent)
    hn, ht = _node_cable_differences(settled.nodes, settled.cables, held)
    return {
        "topology": robot.topology.name,
        "stable": bool(held.stability and held.stability.stable),
        "settled": settled.converged,
        "settle_time_s": settled.time_s,
        "node_difference_m": dn,
        "tension_difference_n": dt,
        "held_node_difference_m": hn,
        "held_tension_difference_n": ht,
        "servos": [n for n, c in sim.mj.cables.items() if c.kind == "servo"],
        "settled_result": settled,
    }


def perturbation_return(
    robot,
    overrides: Mapping[str, object] | None = None,
    options: MjcfOptions | None = None,
    displacement_m: float = 1e-3,
    seed: int = 0,
) -> dict:
    """Perturb the equilibrium by `displacement_m` (largest node move) and settle again:
    a stable equilibrium comes back. Differences of the settled nodes to the unperturbed
    settled ones (`node_difference_m`) and to prismgen's equilibrium of the model
    (`statics_node_difference_m`, `statics_tension_difference_n`)."""
    topo = robot.effective_topology(overrides)
    posture = model_equilibrium(robot, topo, options)[1]
    if not posture.converged:
        raise SimulationError(f"{robot.topology.name}: prismgen's solve did not converge")
    sim = Simulation.from_mjcf(robot_mjcf(robot, posture, options, topology=topo))
    reference = sim.settle()
    sim.perturb_nodes(displacement_m, np.random.default_rng(seed))
    moved = max(float(np.linalg.norm(sim.nodes()[n] - reference.nodes[n])) for n in sim.node_names)
    back = sim.settle(kick_m=0.0)
    after = max(float(np.linalg.norm(back.nodes[n] - reference.nodes[n])) for n in sim.node_names)
    dn, dt = _node_cable_differences(back.nodes, back.cables, posture)
    return {
        "perturbation_m": moved,
        "settled": back.converged,
        "return_time_s": back.time_s,
        "node_difference_m": after,
        "statics_node_difference_m": dn,
        "statics_tension_difference_n": dt,
    }


def natural_frequencies(
    robot, overrides: Mapping[str, object] | None = None, options: MjcfOptions | None = None
) -> np.ndarray:
    """Undamped natural frequencies (Hz, ascending) of the MuJoCo model about its settled
    equilibrium: settle, switch off joint and servo damping, linearize one time step
    (mujoco.mjd_transitionFD, centred differences) and take the eigenvalues' angles."""
    mujoco = require_mujoco()
    sim = Simulation.from_robot(robot, overrides, options)
    settled = sim.settle()
    if not settled.converged:
        raise SimulationError(f"no settled equilibrium to linearize about: {settled.reason}")
    m, d = sim.model, sim.data
    m.dof_damping[:] = 0.0
    m.actuator_biasprm[:, 2] = 0.0  # servo kv
    d.qvel[:] = 0.0
    mujoco.mj_forward(m, d)
    a = np.zeros((2 * m.nv + m.na, 2 * m.nv + m.na))
    mujoco.mjd_transitionFD(m, d, 1e-8, True, a, None, None, None)
    eig = np.linalg.eigvals(a)
    angle = np.abs(np.angle(eig))
    keep = (angle > 1e-9) & (angle < 0.5 * np.pi)  # oscillatory, resolved by the step
    return np.unique(np.round(angle[keep] / (2 * np.pi * m.opt.timestep), 6))


# ------------------------------------------------------------- instability


def reduced_hessian_modes(robot, result) -> dict:  # noqa: ANN001
    """Eigenvalues and eigenvectors of prismgen's stability matrix at `result`, the
    eigenvectors as node displacements (m per unit of the coordinate-space eigenvector).

    The reduced Hessian of prismgen.statics.stability.module_modes (the one behind
    result.stability); the eigenvalues are returned so that a caller can check them
    against result.stability.
    """
    mod = robot.module
    x, p = result.x, result.p
    nq = mod.NQ
    modes = module_modes(mod, x, p)
    eig, dq = modes.eigenvalues, modes.vectors  # coordinate-space eigenvectors
    q = x[:nq]
    h = 1e-7
    base = mod.node_positions(q)
    jn = np.empty((base.size, nq))
    for i in range(nq):
        qp, qm = q.copy(), q.copy()
        qp[i] += h
        qm[i] -= h
        jn[:, i] = (mod.node_positions(qp) - mod.node_positions(qm)).ravel() / (2 * h)
    return {
        "eigenvalues": eig,
        "node_modes": jn @ dq,  # column k: node displacements of mode k, flattened (N x 3)
        "node_names": list(mod.NODE_NAMES),
        "coordinate_modes": dq,
    }


def instability_directions(
    robot,
    overrides: Mapping[str, object] | None = None,
    options: MjcfOptions | None = None,
    seed: int = 0,
    kick_m: float = 1e-6,
    leave_m: float = 2e-3,
    max_time_s: float = 10.0,
) -> dict:
    """Release an unstable equilibrium (kicked by `kick_m`) and follow it until a node has
    moved `leave_m`; how much of the node displacement lies in the span of the modes that
    prismgen's stability report calls unstable (negative eigenvalues)."""
    topo = robot.effective_topology(overrides)
    result = robot.solve(topology=topo)
    if not result.converged or result.stability is None:
        raise SimulationError(f"no equilibrium to release: {result.reason}")
    modes = reduced_hessian_modes(robot, result)
    neg = unstable_modes(modes["eigenvalues"])
    sim = Simulation.from_mjcf(robot_mjcf(robot, result, options, topology=topo))
    start = sim.node_array()
    sim.perturb_nodes(kick_m, np.random.default_rng(seed))
    dt = sim.model.opt.timestep
    every = max(1, round(CHECK_EVERY_S / dt))
    moved = 0.0
    while sim.time < max_time_s:
        sim.step(every)
        moved = float(np.max(np.linalg.norm(sim.node_array() - start, axis=1)))
        if moved >= leave_m:
            break
    index = {n: i for i, n in enumerate(modes["node_names"])}
    order = [index[n] for n in sim.node_names]
    disp = (sim.node_array() - start).ravel()
    node_modes = modes["node_modes"].reshape(len(index), 3, -1)[order].reshape(disp.size, -1)

    def fraction(cols) -> float:
        if not len(cols):
            return 0.0
        span = node_modes[:, cols]
        coef, *_ = np.linalg.lstsq(span, disp, rcond=None)
        return float(np.linalg.norm(span @ coef) / np.linalg.norm(disp))

    # a baseline: as many of the softest stable modes
    stable = [i for i in range(modes["eigenvalues"].size) if i not in set(neg.tolist())]
    return {
        "unstable_eigenvalues": modes["eigenvalues"][neg].tolist(),
        "report_eigenvalues": list(result.stability.eigenvalues),
        "recomputed_eigenvalues": modes["eigenvalues"].tolist(),
        "left_m": moved,
        "time_s": sim.time,
        "fraction_in_unstable_span": fraction(neg),
        "fraction_in_softest_stable_span": fraction(stable[: neg.size]),
    }


# ------------------------------------------------------ the servo-driven motion


# Damping of the dynamic run: the rig's damping is not known. 0.4 /s (joint damping = 0.4 x
# the joint's mass-matrix entry, so roughly 0.4 / (2 omega) of critical) is about 8 % of
# critical in the softest mode of the rig model (a pair at 0.40 Hz: natural_frequencies) and
# less in the stiffer ones; the settle default (MjcfOptions.damping_rate_per_s) overdamps it.
MOTION_DAMPING_RATE_PER_S = 0.4


def servo_motion_comparison(
    trajectory_path: str | None = None,
    damping_rate_per_s: float = MOTION_DAMPING_RATE_PER_S,
    options: MjcfOptions | None = None,
    every_s: float = 0.25,
    robot=None,
) -> dict:
    """The servo-driven 35 s motion, dynamic (MuJoCo) beside quasi-static (prismgen).

    The held active lengths follow `trajectory_path` (default
    hardware/trajectories/paper_sine_35s.csv: motor angles relative to the start posture),
    L = L_zero - direction * r * angle with hardware/paper_rig.yaml's spool radius r and
    directions and L_zero the rig equilibrium's lengths, on the paper robot with the rig
    actuation (prismgen.model.overrides.rig_actuation: actives held, passives springs).

    Quasi-static: prismgen at every output time, (a) with the model's statics (the servos as
    springs of their stiffness, the statics MuJoCo has; warm-started frame by frame) and
    (b) with the lengths held exactly (Robot.motion, as the reference case runs its motion).
    Dynamic: MuJoCo from rest in the model's equilibrium, the servo controls following the
    same lengths, with joint damping `damping_rate_per_s` (see MOTION_DAMPING_RATE_PER_S).

    Returns the largest node distance between dynamic and quasi-static over the whole run
    and over its second half (after the start transient: the trajectory starts with a
    velocity step), the largest tension difference (t > 0: an inextensible wire carries its
    load only after the first step), and a sentence on the paper's quasi-static assumption.
    """

    root = paper_topology_path().parent.parent
    path = trajectory_path or str(root / "hardware" / "trajectories" / "paper_sine_35s.csv")
    traj = Trajectory.load_csv(path)
    if traj.kind != "angle" or set(traj.values) != set(ACTIVE):
        raise SolverInputError(f"{path}: expected motor angles a1.angle, a2.angle, a3.angle")
    rig = yaml.safe_load((root / "hardware" / "paper_rig.yaml").read_text())
    radius = float(rig["transmission"]["spool_radius_m"])
    direction = {w: int(rig["motors"]["wires"][w].get("direction", 1)) for w in ACTIVE}
    base = options or MjcfOptions()
    options = dataclasses.replace(base, damping_rate_per_s=damping_rate_per_s)
    robot = robot or Robot.load(paper_topology_path(), actuation="tension")
    rig_laws = rig_actuation(robot.topology)
    topo = robot.effective_topology(rig_laws)
    start, posture = model_equilibrium(robot, topo, options)
    if not (start.converged and posture.converged):
        raise SimulationError(f"the rig equilibrium did not converge: {posture.reason}")
    zero = {a: start.cables[a].length_m for a in ACTIVE}
    tensions = {name: c.tension_n for name, c in posture.cables.items()}

    def lengths_at(t: float) -> dict[str, float]:
        ang = traj.at(t)
        return {f"{a}.length": zero[a] - direction[a] * radius * ang[a] for a in ACTIVE}

    sim = Simulation.from_mjcf(robot_mjcf(robot, posture, options, topology=topo))
    times = list(traj.times)
    frames = sim.run(times, [lengths_at(t) for t in times], traj.duration, every_s)

    equivalent = []
    prev = posture
    for f in frames:
        springs = servo_springs(
            topo, options, {a: f["inputs"][f"{a}.length"] for a in ACTIVE}, tensions
        )
        res = robot.solve(topology=springs, guess=prev, stability=False)
        equivalent.append(res)
        if res.converged:
            prev = res
    held = robot.motion(
        [{f"{a}.length": f["inputs"][f"{a}.length"] for a in ACTIVE} for f in frames],
        "forward",
        overrides=rig_laws,
    )
    t = np.array([f["time"] for f in frames])

    def node_diff(results) -> np.ndarray:
        return np.array(
            [
                max(float(np.linalg.norm(f["nodes"][n] - r.nodes[n])) for n in r.nodes)
                if r.converged
                else math.nan
                for f, r in zip(frames, results)
            ]
        )

    def tension_diff(results) -> float:
        return float(
            max(
                max(abs(f["tensions"][c] - r.cables[c].tension_n) for c in r.cables)
                for f, r in zip(frames[1:], results[1:])
                if r.converged
            )
        )

    def travel(nodes_of) -> float:
        first = nodes_of(0)
        return max(
            float(np.linalg.norm(nodes_of(j)[n] - first[n]))
            for j in range(len(frames))
            for n in first
        )

    dn = node_diff(equivalent)
    if np.all(np.isnan(dn)):
        raise SimulationError("no quasi-static frame converged")
    k = int(np.nanargmax(dn))
    late = t >= 0.5 * traj.duration
    worst, worst_late = float(dn[k]), float(np.nanmax(dn[late]))
    dyn_travel = travel(lambda j: frames[j]["nodes"])
    qs_travel = travel(
        lambda j: equivalent[j].nodes if equivalent[j].converged else frames[j]["nodes"]
    )
    share = worst_late / qs_travel
    sentence = (
        f"Driven by the servos through the {traj.duration:g} s trajectory, the dynamic model "
        f"(MuJoCo, joint damping {damping_rate_per_s:g}/s) departs from the quasi-static "
        f"solution by up to {worst * 1e3:.3g} mm at t = {t[k]:.2f} s and by up to "
        f"{worst_late * 1e3:.3g} mm in the second half, against {qs_travel * 1e3:.3g} mm of "
        f"quasi-static node travel ({100 * share:.2g} %): "
        + (
            "inertia is negligible at this speed, and the paper's quasi-static assumption "
            "holds for this motion."
            if share < 0.02
            else "inertia (and damping) are not negligible at this speed, so the paper's "
            "quasi-static assumption is only approximate for this motion; the size of the "
            "difference depends on the rig's damping, which is not known."
        )
    )
    return {
        "trajectory": path,
        "spool_radius_m": radius,
        "frames": len(frames),
        "every_s": every_s,
        "quasi_static_converged": int(sum(r.converged for r in equivalent)),
        "held_converged": int(sum(r.converged for r in held)),
        "max_node_difference_m": worst,
        "time_of_max_s": float(t[k]),
        "max_node_difference_second_half_m": worst_late,
        "max_tension_difference_n": tension_diff(equivalent),
        "held_max_node_difference_m": float(np.nanmax(node_diff(held))),
        "held_max_tension_difference_n": tension_diff(held),
        "dynamic_node_travel_m": dyn_travel,
        "quasi_static_node_travel_m": qs_travel,
        "damping_rate_per_s": damping_rate_per_s,
        "servo_kp_n_per_m": options.servo_kp_n_per_m,
        "timestep_s": options.timestep_s,
        "sentence": sentence,
    }
