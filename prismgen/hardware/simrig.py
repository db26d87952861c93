"""The simulated rig: emulated servos and sensor board driven by a statics model.

    motor angles (from the servo emulator) -> wire lengths (SpoolTransmission)
    -> the model's equilibrium with the active wires held at those lengths and the
       passive wires as springs (the rig's actuation, `passive_overrides`)
    -> wire tensions -> counts on the sensor-board emulator (with noise)

A model that fails (no equilibrium for the commanded lengths) is a fault: the sensor
board goes silent and every later check raises ModelError (a HardwareError, exit 4);
stale tensions are never published.

The model is injected: any object with `tensions(lengths: dict[str, float]) -> dict[str,
float]` (N per wire name). `SolverTensionModel` is the real one, on `prismgen.api.Robot`.
Tensions are computed in the sensor-board thread when a sample is due, from the motor
positions at that moment, so every sample reflects the present posture.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Mapping, Sequence
from typing import Protocol

import numpy as np

from prismgen.api import Robot
from prismgen.hardware.config import Actuation, PassiveSpec
from prismgen.hardware.errors import HardwareConfigError, HardwareError
from prismgen.hardware.interfaces import SpoolTransmission
from prismgen.model.overrides import rig_actuation

log = logging.getLogger(__name__)

# H54-200-S500-R: 44.7 N m continuous torque at 9.3 A -> about 4.8 N m/A at the output.
TORQUE_CONSTANT_NM_PER_A = 44.7 / 9.3


class TensionModel(Protocol):
    def tensions(self, lengths: dict[str, float]) -> dict[str, float]: ...


class ModelError(HardwareError):
    """The statics model could not produce tensions for the commanded lengths."""


def passive_overrides(robot, actuation, active: Sequence[str]) -> dict[str, object]:
    """--set-style overrides that make `robot`'s passive wires the rig's, as configured
    (`Actuation`).

    Passive wires (the springs of the rig's actuation, prismgen.model.overrides.rig_actuation,
    with `active` held, and any named in actuation.passives) become
    springs with the configured stiffness (else the topology's), their rest length the
    configured one or the one at which each carries its nominal tension at the nominal
    posture (the file's own equilibrium). `law: tension` keeps an ideal constant tension.
    The active wires are not included: callers hold them with `<wire>.law=length`.
    """

    topo = robot.topology
    names = {c.name for c in topo.cables}
    rig = rig_actuation(topo, active)
    passives = [c.name for c in topo.cables if rig.get(f"{c.name}.law") == "spring"]
    for p in actuation.passives:
        if p not in names:
            raise HardwareConfigError(
                f"actuation.passives.{p}: the topology has no cable {p!r} ({', '.join(sorted(names))})"
            )
        if p not in passives:
            passives.append(p)
    base = None
    ov: dict[str, object] = {}
    for p in passives:
        spec = actuation.passives.get(p) or PassiveSpec(law=actuation.passive_law)
        cable = topo.cable(p)
        if base is None:
            base = robot.default_equilibrium()
            if not base.converged:
                raise ModelError(f"the nominal equilibrium did not converge: {base.reason}")
        if spec.law == "tension":
            ov[f"{p}.law"] = "tension"
            ov[f"{p}.tension"] = float(
                cable.tension_n if cable.tension_n is not None else base.cables[p].tension_n
            )
            continue
        k = spec.stiffness_n_per_m or cable.stiffness_n_per_m
        if not k:
            raise HardwareConfigError(
                f"passive wire {p} has no stiffness: give actuation.passives.{p}.stiffness_n_per_m"
            )
        rest = spec.rest_length_m
        if rest is None:
            st = base.cables[p]
            rest = float(st.length_m - st.tension_n / k)
        ov.update({f"{p}.law": "spring", f"{p}.stiffness": float(k), f"{p}.rest_length": rest})
    return ov


class SolverTensionModel:
    """Tensions from `prismgen.api.Robot` with the rig's actuation: the active wires held
    at given lengths, the passive wires as configured (springs by default)."""

    def __init__(
        self, topology: str, active: Sequence[str] = ("a1", "a2", "a3"), actuation=None
    ) -> None:

        # the design as written: the rig config's `actuation:` (Actuation) drives it, the
        # motors holding the active wires (the topology's own actuation is not applied twice)
        self.robot = Robot.load(str(topology), actuation="tension")
        self.active = tuple(active)
        missing = [a for a in self.active if a not in {c.name for c in self.robot.topology.cables}]
        if missing:
            raise HardwareConfigError(f"the topology has no cables {missing} for the motors")
        self.actuation = actuation if actuation is not None else Actuation()
        self.overrides = passive_overrides(self.robot, self.actuation, self.active)
        self._guess = None
        self.last = None

    def overrides_for(self, lengths: Mapping[str, float] | None = None) -> dict[str, object]:
        """The rig's overrides, actives held (at `lengths` if given, else at their posture)."""
        ov: dict[str, object] = dict(self.overrides)
        for a in self.active:
            ov[f"{a}.law"] = "length"
            if lengths is not None:
                ov[f"{a}.length"] = float(lengths[a])
        return ov

    def initial_lengths(self) -> dict[str, float]:
        """Lengths of the active wires at the nominal posture (the file's equilibrium)."""
        res = self.robot.default_equilibrium()
        if not res.converged:
            raise ModelError(f"default equilibrium did not converge: {res.reason}")
        lengths = {a: float(res.cables[a].length_m) for a in self.active}
        self._guess = res
        self.solve_lengths(lengths)  # the rig's own model at that posture: the warm start
        return lengths

    def solve_lengths(self, lengths: Mapping[str, float]):
        ov: dict[str, object] = dict(self.overrides)
        for a, L in lengths.items():
            ov[f"{a}.law"] = "length"
            ov[f"{a}.length"] = float(L)
        res = self.robot.solve(overrides=ov, guess=self._guess)
        if not res.converged:
            raise ModelError(
                f"equilibrium for lengths {dict(lengths)} did not converge: {res.reason}"
            )
        self._guess = res
        self.last = res
        return res

    def tensions(self, lengths: dict[str, float]) -> dict[str, float]:
        res = self.solve_lengths(lengths)
        return {name: float(c.tension_n) for name, c in res.cables.items()}

    def tension_jacobian(self, lengths: Mapping[str, float], step_m: float = 1e-4) -> np.ndarray:
        """d(active tensions)/d(active lengths), N/m, by central differences."""
        n = len(self.active)
        J = np.zeros((n, n))
        saved = self._guess
        for j, a in enumerate(self.active):
            plus = dict(lengths)
            plus[a] += step_m
            minus = dict(lengths)
            minus[a] -= step_m
            tp = self.tensions(plus)
            self._guess = saved
            tm = self.tensions(minus)
            self._guess = saved
            for i, b in enumerate(self.active):
                J[i, j] = (tp[b] - tm[b]) / (2 * step_m)
        return J


class SimulatedRig:
    """Couples a DynamixelEmulator and a SensorBoardEmulator through a TensionModel.

    A worker thread re-solves the model whenever the motors have moved (so the warm
    start is always close) and publishes the tensions; the sensor board emits the latest
    published tensions and never waits for the model. `wait_fresh()` blocks until the
    published tensions belong to the present motor positions - the simulated rig's one
    concession to a model that is slower than physics (a real wire responds at once).
    """

    def __init__(
        self,
        model: TensionModel,
        transmission: SpoolTransmission,
        motor_ids: Mapping[str, int],
        sensor_channels: Mapping[str, int],
        dxl_emulator,
        sensor_emulator,
        initial_tensions: Mapping[str, float] | None = None,
        poll_s: float = 0.005,
    ) -> None:
        self.model = model
        self.transmission = transmission
        self.motor_ids = dict(motor_ids)
        self.channels = dict(sensor_channels)
        self.dxl = dxl_emulator
        self.board = sensor_emulator
        self.poll_s = poll_s
        self._cond = threading.Condition()
        self._solved_lengths: dict[str, float] | None = None
        self._tensions: dict[str, float] = dict(initial_tensions or {})
        self.model_errors = 0
        self.last_error: str | None = None
        self.fault: ModelError | None = None
        self.solves = 0
        self.load_override: dict[str, float] | None = None  # known loads, for calibration
        self._nch = max(self.channels.values()) + 1
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        sensor_emulator.source = self.channel_tensions

    def start(self) -> SimulatedRig:
        self.update()  # tensions for the start posture before any sample goes out
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name="simulated-rig", daemon=True)
            self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
            self._thread = None

    def lengths(self) -> dict[str, float]:
        pos = self.dxl.positions_rad()
        return {w: self.transmission.length(w, pos[i]) for w, i in self.motor_ids.items()}

    @staticmethod
    def _same(a, b, tol=1e-7) -> bool:
        return a is not None and b is not None and all(abs(a[w] - b[w]) <= tol for w in a)

    def update(self) -> bool:
        """Solve for the present motor positions if they changed; True if it solved."""
        lengths = self.lengths()
        with self._cond:
            if self._same(lengths, self._solved_lengths):
                return False
        try:
            t = self.model.tensions(dict(lengths))
            bad = {w: v for w, v in t.items() if not np.isfinite(v)}
            if bad:
                raise ModelError(f"non-finite tensions {bad}")
        except Exception as exc:  # noqa: BLE001 - any model failure is a rig fault
            self.model_errors += 1
            self.last_error = str(exc)
            shown = {w: round(v, 5) for w, v in lengths.items()}
            fault = ModelError(
                f"simulated rig: the statics model failed for wire lengths {shown} m ({exc}); "
                "the emulated sensors stopped"
            )
            log.info("%s", fault)  # raised (and printed) on the next check
            self.board.go_silent()  # never publish tensions that belong to another posture
            with self._cond:
                self.fault = fault
                self._solved_lengths = lengths
                self._cond.notify_all()
            return False
        r = self.transmission.radius_m
        with self._cond:
            self.solves += 1
            self._tensions = {w: max(0.0, v) for w, v in t.items()}  # wires cannot push
            self._solved_lengths = lengths
            self._cond.notify_all()
        self.dxl.set_load_currents(
            {
                i: self._tensions.get(w, 0.0) * r / TORQUE_CONSTANT_NM_PER_A
                for w, i in self.motor_ids.items()
            }
        )
        return True

    def _run(self) -> None:
        while not self._stop.is_set():
            if self.fault is not None or not self.update():
                self._stop.wait(self.poll_s)

    def check(self) -> None:
        """Raise the model fault, if there was one."""
        if self.fault is not None:
            raise self.fault

    def wait_fresh(self, timeout_s: float = 30.0) -> None:
        """Block until the published tensions are for the present motor positions."""
        deadline = time.monotonic() + timeout_s
        with self._cond:
            while True:
                self.check()
                if self._same(self.lengths(), self._solved_lengths):
                    return
                left = deadline - time.monotonic()
                if left <= 0:
                    raise ModelError(
                        f"simulated rig: no equilibrium for the commanded lengths within "
                        f"{timeout_s:g} s (last model error: {self.last_error})"
                    )
                self._cond.wait(min(left, 0.05))

    def current_tensions(self) -> dict[str, float]:
        with self._cond:
            return dict(self._tensions)

    def channel_tensions(self) -> list[float]:
        t = self.load_override if self.load_override is not None else self.current_tensions()
        out = [0.0] * self._nch
        for w, ch in self.channels.items():
            out[ch] = float(t.get(w, 0.0))
        return out


class LinearTensionModel:
    """A stand-in model without the solver: T = T0 + K (L0 - L) on the active wires.

    Passive wires keep their T0; the saddle follows the mean active change. Useful to
    exercise the rig and the controller when prismgen.api is not wanted (tests, demos).
    K defaults to a coupled stiffness like the paper robot's (N/m).
    """

    def __init__(
        self,
        zero_lengths: Mapping[str, float],
        t0: Mapping[str, float],
        stiffness: np.ndarray | None = None,
    ) -> None:
        self.active = tuple(zero_lengths)
        self.L0 = dict(zero_lengths)
        self.t0 = dict(t0)
        n = len(self.active)
        self.K = (
            np.asarray(stiffness, float)
            if stiffness is not None
            else (400.0 * np.eye(n) + 380.0 * (np.ones((n, n)) - np.eye(n)))
        )
        self.calls = 0

    def initial_lengths(self) -> dict[str, float]:
        return dict(self.L0)

    def tensions(self, lengths: dict[str, float]) -> dict[str, float]:
        self.calls += 1
        d = np.array([self.L0[a] - lengths[a] for a in self.active])
        dt = self.K @ d
        out = dict(self.t0)
        for i, a in enumerate(self.active):
            out[a] = self.t0[a] + float(dt[i])
        if "s" in out:
            out["s"] = self.t0["s"] + float(np.mean(dt))
        return out

    def tension_jacobian(self, lengths: Mapping[str, float]) -> np.ndarray:
        return -self.K.copy()
