"""Closing the loop: safety limits, the tension controller, posture calibration, trajectories.

The motors are position servos, so tension is controlled by moving them: each step reads
the (averaged) active-wire tensions after the motors have settled and moves the motors by
    d_theta = relax * J^-1 (T_target - T_measured)      with a tension Jacobian J (N/rad),
or by gain * (T_target - T_measured) without one, each step clamped to max_step_rad.
J comes from the statics model (d tension / d length times the spool radius); on the
paper's robot the three active tensions respond almost equally to any one motor, so a
diagonal gain converges slowly in the differential directions, and the Jacobian matters.

Each controller run bounds every step (max_step_rad, the largest motor step) and every
wire's total travel from where the run started (max_travel_rad: anti-windup); a run whose
largest error has not shrunk for stall_steps steps stops ("cannot track").

Safety: every state read and every sample is checked against the limits (tension max,
active-wire slack, motor current, position range, hardware-error bits, sensor age).
Any violation, fault, error of any kind, SIGINT or SIGTERM inside `guarded()` turns
torque off (signals held off meanwhile) and raises SafetyStop with the reason; if the
torque-off itself fails the SafetyStop says so (the servos may still hold torque).
"""

from __future__ import annotations

import contextlib
import csv
import logging
import math
import os
import signal
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from prismgen.errors import EXIT_HARDWARE, PrismgenError
from prismgen.hardware.config import ControlConfig, Limits
from prismgen.hardware.errors import (
    HardwareConfigError,
    HardwareError,
    RigConfigError,
    SafetyStop,
    TargetNotReached,
)
from prismgen.hardware.interfaces import MotorBus, MotorState, TensionSample, TensionSensorArray
from prismgen.model.schema import read_text
from prismgen.safeio import check_output_path, is_time_column, time_column_words

log = logging.getLogger(__name__)

MAX_TRAJECTORY_BYTES = 64 << 20  # 64 MiB: a 1 kHz trajectory of an hour is ~50 MB


class SafetyMonitor:
    def __init__(self, limits: Limits, active: tuple[str, ...]) -> None:
        self.limits = limits
        self.active = active

    def check_goals(self, goals: Mapping[str, float]) -> None:
        lim = self.limits
        for w, g in goals.items():
            if not (math.isfinite(g) and lim.position_min_rad <= g <= lim.position_max_rad):
                raise SafetyStop(
                    f"commanded position of {w} {g:.3f} rad is outside "
                    f"[{lim.position_min_rad:g}, {lim.position_max_rad:g}] rad"
                )

    def check_states(self, states: Mapping[str, MotorState]) -> None:
        lim = self.limits
        for w, s in states.items():
            if s.hardware_error:
                raise SafetyStop(
                    f"motor {w} (id {s.motor_id}) reports hardware error 0x{s.hardware_error:02x}"
                )
            if abs(s.current_a) > lim.current_max_a:
                raise SafetyStop(
                    f"motor {w} current {s.current_a:.2f} A exceeds {lim.current_max_a:g} A"
                )
            if not lim.position_min_rad <= s.position_rad <= lim.position_max_rad:
                raise SafetyStop(
                    f"motor {w} position {s.position_rad:.3f} rad is outside "
                    f"[{lim.position_min_rad:g}, {lim.position_max_rad:g}] rad"
                )

    def check_sample(self, sample: TensionSample) -> None:
        lim = self.limits
        age = time.monotonic() - sample.t_monotonic
        if age > lim.sensor_timeout_s:
            raise SafetyStop(
                f"tension sensors silent for {age:.2f} s (limit {lim.sensor_timeout_s:g} s)"
            )
        for w, t in sample.tensions_n.items():
            if not math.isfinite(t):
                raise SafetyStop(
                    f"tension of {w} is not a number (sensor fault or missing calibration)"
                )
            if t > lim.tension_max_n:
                raise SafetyStop(f"tension of {w} {t:.1f} N exceeds {lim.tension_max_n:g} N")
            if w in self.active and t < lim.tension_min_n:
                raise SafetyStop(f"active wire {w} went slack: {t:.1f} N < {lim.tension_min_n:g} N")


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM arrived while `stop_signals()` was active."""

    def __init__(self, signame: str) -> None:
        self.signame = signame
        super().__init__(f"interrupted by {signame}")

    def __str__(self) -> str:
        return f"interrupted by {self.signame}"


_SIGNAL_NAMES = {signal.SIGINT: "SIGINT (Ctrl-C)", signal.SIGTERM: "SIGTERM"}
_stopping = threading.Event()  # a guarded stop is under way: later signals only log


@contextlib.contextmanager
def stop_signals():
    """While inside, SIGINT and SIGTERM raise Interrupted in the main thread (once)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    fired: list[int] = []

    def handler(signum, frame):
        name = _SIGNAL_NAMES.get(signum, str(signum))
        if fired or _stopping.is_set():
            log.warning("%s received while already stopping; ignored", name)
            return
        fired.append(signum)
        raise Interrupted(name)

    old = {sig: signal.signal(sig, handler) for sig in _SIGNAL_NAMES}
    try:
        yield
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


def _torque_off(bus: MotorBus) -> str | None:
    """Torque off with SIGINT/SIGTERM held back; None if done, else what failed."""
    masked = hasattr(signal, "pthread_sigmask") and (
        threading.current_thread() is threading.main_thread()
    )
    old = signal.pthread_sigmask(signal.SIG_BLOCK, set(_SIGNAL_NAMES)) if masked else None
    try:
        return bus.torque_off_checked()
    finally:
        if masked:
            signal.pthread_sigmask(signal.SIG_SETMASK, old)


def stop_reason(exc: BaseException, what: str) -> str:
    """One line naming why `what` stopped."""
    if isinstance(exc, SafetyStop):
        return exc.reason
    if isinstance(exc, Interrupted):
        return f"{what} {exc}"
    if isinstance(exc, KeyboardInterrupt):
        return f"{what} interrupted by SIGINT (Ctrl-C)"
    if isinstance(exc, PrismgenError) and exc.exit_code != EXIT_HARDWARE:
        return f"{what}: {exc}"  # target not reached, bad input found during the run
    if isinstance(exc, HardwareError):
        return f"{what} stopped by a fault: {exc}"
    if isinstance(exc, SystemExit):
        return f"{what} stopped by exit({exc.code})"
    return f"{what} stopped by an internal error: {type(exc).__name__}: {exc}"


@contextlib.contextmanager
def guarded(bus: MotorBus, what: str = "run", on_stop=None):
    """Torque off on ANY exception, SIGINT or SIGTERM; then SafetyStop naming the reason.

    `on_stop(reason, torque_failure)` runs after the torque-off attempt (the trajectory
    runner writes its event row there). A SafetyStop, and an error with its own exit
    code (TargetNotReached 1, bad input 2), passes through unchanged after the torque-off;
    everything else becomes a SafetyStop (exit 4), and so does anything whose torque-off
    failed.
    """
    try:
        yield
    except BaseException as exc:
        _stopping.set()
        try:
            reason = stop_reason(exc, what)
            # the CLI prints the resulting SafetyStop; -v adds these lines and tracebacks
            if not isinstance(exc, (HardwareError, KeyboardInterrupt)):
                log.debug("%s", reason, exc_info=exc)
            failed = _torque_off(bus)
            if failed:
                log.info("torque off FAILED after %s: %s", reason, failed)
            else:
                log.info("%s; torque off", reason)
            if on_stop is not None:
                try:
                    on_stop(reason, failed)
                except Exception:  # noqa: BLE001 - the stop itself must go on
                    log.exception("could not record the stop")
        finally:
            _stopping.clear()
        if isinstance(exc, (SafetyStop, PrismgenError)) and not failed:
            if isinstance(exc, SafetyStop) or exc.exit_code != EXIT_HARDWARE:
                raise  # a safety stop, or bad input / target not reached: its own exit code
        cause = exc.cause if isinstance(exc, SafetyStop) else exc
        raise SafetyStop(reason, cause=cause, torque_off_failed=failed) from exc


class CsvLog:
    """A CSV log that writes and flushes every row, so nothing is lost on exit or error."""

    def __init__(self, path: str | Path, columns: list[str], fsync: bool = False) -> None:

        self.path = check_output_path(path, "run log")
        self.columns = columns
        self.fsync = fsync
        self._f = open(self.path, "w", newline="", buffering=1)  # noqa: SIM115
        self._w = csv.DictWriter(self._f, fieldnames=columns, extrasaction="ignore")
        self._w.writeheader()
        self._f.flush()
        self.rows = 0

    def write(self, row: Mapping[str, object]) -> None:
        self._w.writerow(row)
        self._f.flush()
        if self.fsync:
            os.fsync(self._f.fileno())
        self.rows += 1

    def close(self) -> None:
        if not self._f.closed:
            self._f.flush()
            self._f.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


@dataclass
class ControlResult:
    converged: bool
    iterations: int
    tensions_n: dict[str, float]
    errors_n: dict[str, float]
    angles_rad: dict[str, float]
    reason: str = ""
    history: list[dict] = field(default_factory=list)


class TensionController:
    """Drives the motors until the measured active-wire tensions reach targets."""

    def __init__(
        self,
        bus: MotorBus,
        sensors: TensionSensorArray,
        config: ControlConfig,
        limits: Limits,
        jacobian_n_per_rad: np.ndarray | None = None,
        log_to: CsvLog | None = None,
        fresh_hook=None,
        health_hook=None,
    ) -> None:
        self.bus = bus
        self.sensors = sensors
        self.config = config
        self.limits = limits
        self.active = tuple(bus.wires)
        self.safety = SafetyMonitor(limits, self.active)
        self.J = None if jacobian_n_per_rad is None else np.asarray(jacobian_n_per_rad, float)
        if self.J is not None and self.J.shape != (len(self.active),) * 2:
            raise HardwareConfigError(
                f"tension Jacobian must be {len(self.active)}x{len(self.active)}"
            )
        self.log = log_to
        self.fresh_hook = fresh_hook  # the simulated rig's wait_fresh; None on hardware
        self.health_hook = health_hook  # the simulated rig's check (model faults)
        self.goals: dict[str, float] = {}
        self.origin: dict[str, float] = {}  # where travel is measured from (anti-windup)
        self.at_travel_limit: list[str] = []  # wires the last step_from clamped

    def check_health(self) -> None:
        if self.health_hook is not None:
            self.health_hook()

    # --- pieces ---------------------------------------------------------------------
    def read_goals(self) -> dict[str, float]:
        states = self.bus.read_states()
        self.safety.check_states(states)
        if not self.goals:
            self.goals = {
                w: (s.goal_rad if s.goal_rad is not None else s.position_rad)
                for w, s in states.items()
            }
        return dict(self.goals)

    def wait_settled(self) -> dict[str, MotorState]:
        cfg = self.config
        deadline = time.monotonic() + cfg.settle_timeout_s
        while True:
            self.check_health()
            states = self.bus.read_states()
            self.safety.check_states(states)
            self.safety.check_sample(self.sensors.latest(max_age_s=None))
            if all(
                abs(s.position_rad - self.goals.get(w, s.position_rad)) <= cfg.settle_position_rad
                for w, s in states.items()
            ):
                return states
            if time.monotonic() > deadline:
                far = {w: round(s.position_rad - self.goals[w], 4) for w, s in states.items()}
                raise SafetyStop(
                    f"motors did not reach their goals within {cfg.settle_timeout_s:g} s "
                    f"(position errors {far} rad)"
                )
            time.sleep(0.01)

    def measure(self) -> tuple[dict[str, float], TensionSample]:
        """Mean tensions over samples taken after the motors settled (one is skipped)."""
        n = max(1, self.config.samples_per_step)
        timeout = self.limits.sensor_timeout_s
        if self.fresh_hook is not None:
            self.fresh_hook()
        self.sensors.latest(max_age_s=timeout)  # the sensors are alive
        # the first sample measured after this moment, not the first one received after
        # it: received samples can be several board periods old (serial buffers)
        s = self.sensors.wait_for_sample_measured_after(time.monotonic(), timeout)
        s = self.sensors.wait_for_sample(s.seq, timeout)  # one more: a conversion in flight
        sums = dict.fromkeys(s.tensions_n, 0.0)
        for i in range(n):
            if i:
                s = self.sensors.wait_for_sample(s.seq, timeout)
            self.safety.check_sample(s)
            for w, t in s.tensions_n.items():
                sums[w] += t
        return {w: v / n for w, v in sums.items()}, s

    def step_from(
        self, targets: Mapping[str, float], tensions: Mapping[str, float]
    ) -> dict[str, float]:
        e = np.array([targets[w] - tensions[w] for w in self.active])
        if self.J is not None:
            d = self.config.relax * np.linalg.solve(self.J, e)
        else:
            d = self.config.gain_rad_per_n * e
        m = self.config.max_step_rad
        if not np.all(np.isfinite(d)):
            raise SafetyStop(f"tension controller step is not finite ({d}); check the sensors")
        scale = max(1.0, float(np.max(np.abs(d))) / m)
        d = d / scale  # keep the direction, limit the largest motor step
        goals = {w: self.goals[w] + float(d[i]) for i, w in enumerate(self.active)}
        # anti-windup: no wire further than max_travel_rad from where the run started it
        travel = self.config.max_travel_rad
        self.at_travel_limit = []
        for w in self.active:
            o = self.origin.get(w, self.goals[w])
            lo, hi = o - travel, o + travel
            if not lo <= goals[w] <= hi:
                goals[w] = min(max(goals[w], lo), hi)
                self.at_travel_limit.append(w)
        return goals

    def command(self, goals: Mapping[str, float]) -> None:
        self.safety.check_goals(goals)
        self.bus.write_goal_positions(goals)
        self.goals.update(goals)

    # --- the loop -------------------------------------------------------------------
    def run(
        self,
        targets: Mapping[str, float],
        tolerance_n: float | None = None,
        max_iterations: int | None = None,
        start_goals: Mapping[str, float] | None = None,
    ) -> ControlResult:
        cfg = self.config
        tol = cfg.tolerance_n if tolerance_n is None else tolerance_n
        iters = cfg.max_iterations if max_iterations is None else max_iterations
        missing = [w for w in self.active if w not in targets]
        if missing:
            raise HardwareConfigError(f"tension targets missing for {missing}")
        bad = {w: v for w, v in targets.items() if not math.isfinite(v)}
        if bad:
            raise HardwareConfigError(f"tension targets must be finite numbers, got {bad}")
        history = []
        best, since_best, limited = math.inf, 0, 0
        reason = f"not within {tol:g} N after {iters} iterations"
        with guarded(self.bus, "tension control"):
            self.read_goals()
            if start_goals:
                self.command(dict(start_goals))
            self.origin = dict(self.goals)
            t0 = time.monotonic()
            for k in range(iters + 1):
                self.wait_settled()
                tensions, sample = self.measure()
                err = {w: targets[w] - tensions[w] for w in self.active}
                row = {
                    "t": time.monotonic() - t0,
                    "iteration": k,
                    "seq": sample.seq,
                    **{f"goal_{w}": self.goals[w] for w in self.active},
                    **{f"target_{w}": targets[w] for w in self.active},
                    **{f"T_{w}": v for w, v in tensions.items()},
                }
                history.append(row)
                if self.log:
                    self.log.write(row)
                log.info(
                    "tension control %d: errors %s N", k, {w: round(v, 2) for w, v in err.items()}
                )
                emax = max(abs(v) for v in err.values())
                if emax <= tol:
                    return ControlResult(
                        True, k, tensions, err, dict(self.goals), "within tolerance", history
                    )
                if emax < best - 0.1 * tol:
                    best, since_best = emax, 0
                else:
                    since_best += 1
                if since_best >= cfg.stall_steps:
                    reason = (
                        f"cannot track: the largest error ({emax:.2f} N) has not shrunk "
                        f"in {since_best} steps"
                    )
                    break
                if k == iters:
                    break
                goals = self.step_from(targets, tensions)
                limited = limited + 1 if self.at_travel_limit else 0
                if limited > cfg.stall_steps:
                    reason = (
                        f"cannot track: {', '.join(self.at_travel_limit)} held at the travel "
                        f"limit ({cfg.max_travel_rad:g} rad from the start) for {limited} steps"
                    )
                    break
                self.command(goals)
        return ControlResult(False, k, tensions, err, dict(self.goals), reason, history)


@dataclass
class PostureResult:
    converged: bool
    rounds: int
    sums_n: dict[str, float]  # s_a_i + s_p_i per pair (Eq. 1)
    residual_n: float
    tensions_n: dict[str, float]
    angles_rad: dict[str, float]
    reason: str = ""


def posture_calibration(controller: TensionController, config: ControlConfig) -> PostureResult:
    """The paper's initial posture calibration (Section 2), condition 2 / Eq. 1:
    s_a1 + s_p1 = s_a2 + s_p2 = s_a3 + s_p3, with the active tensions near s_a^init.

    Each round measures the passive tensions p_i, sets the active targets to
    C - p_i with C = s_a^init + mean(p), and runs the tension controller. The passive
    wires are springs on the rig, so p_i change as the posture does; rounds repeat until
    the Eq. 1 sums agree within posture_tolerance_n. Condition 1 (plate level, centre
    line vertical) is not observable from tensions alone: with equal Eq. 1 sums on a
    symmetric robot it follows, but check it with a level on the real rig.
    """
    pairs = config.posture_pairs
    missing = [a for a in pairs if a not in controller.active]
    if missing:
        raise HardwareConfigError(f"posture_pairs names wires without motors: {missing}")
    last = None
    for rnd in range(1, config.posture_max_rounds + 1):
        controller.read_goals()
        controller.wait_settled()
        tensions, _ = controller.measure()
        p = {a: tensions[pw] for a, pw in pairs.items()}
        C = config.posture_active_n + sum(p.values()) / len(p)
        targets = {a: C - p[a] for a in pairs}
        res = controller.run(targets, tolerance_n=config.posture_tolerance_n / 2)
        sums = {a: res.tensions_n[a] + res.tensions_n[pairs[a]] for a in pairs}
        resid = max(sums.values()) - min(sums.values())
        last = (sums, resid, res)
        log.info("posture round %d: Eq. 1 sums %s, spread %.2f N", rnd, sums, resid)
        if res.converged and resid <= config.posture_tolerance_n:
            return PostureResult(
                True, rnd, sums, resid, res.tensions_n, res.angles_rad, "Eq. 1 satisfied"
            )
    sums, resid, res = last
    return PostureResult(
        False,
        config.posture_max_rounds,
        sums,
        resid,
        res.tensions_n,
        res.angles_rad,
        f"Eq. 1 spread {resid:.2f} N after {config.posture_max_rounds} rounds",
    )


@dataclass
class Trajectory:
    """Time series of per-wire references: kind "angle" (rad) or "tension" (N)."""

    times: np.ndarray
    values: dict[str, np.ndarray]
    kind: str

    @classmethod
    def load_csv(cls, path: str | Path) -> Trajectory:
        """Read and check a trajectory CSV (RigConfigError naming file:line, exit 2)."""

        name = str(path)
        text = read_text(
            path, "trajectory CSV", max_bytes=MAX_TRAJECTORY_BYTES, error=RigConfigError
        )

        def fail(line: int | None, msg: str, col: int | None = None):
            raise RigConfigError(msg, name, line, col)

        rows: list[tuple[int, list[str]]] = []  # (line number, cells)
        for i, ln in enumerate(text.splitlines(), 1):
            if ln.strip() and not ln.lstrip().startswith("#"):
                try:
                    rows.append((i, next(csv.reader([ln]))))
                except csv.Error as exc:
                    fail(i, f"not a CSV line: {exc}")
        if len(rows) < 2 or not is_time_column(rows[0][1][0]):
            fail(
                rows[0][0] if rows else None,
                f"trajectory CSV needs a header 'time,<wire>.angle,...' or "
                f"'time,<wire>.tension,...' (the time column in s: {time_column_words()}) "
                "and at least one row",
            )
        hline, header = rows[0][0], [h.strip() for h in rows[0][1]]
        if len(header) < 2:
            fail(hline, f"no wire columns after {header[0]!r}")
        if len(set(header)) != len(header):
            dup = next(h for h in header if header.count(h) > 1)
            fail(hline, f"column {dup!r} appears twice")
        kinds = {h.rpartition(".")[2] for h in header[1:]}
        if (
            len(kinds) != 1
            or not kinds <= {"angle", "tension"}
            or any(not h.rpartition(".")[0] for h in header[1:])
        ):
            fail(hline, "columns must all be <wire>.angle or all <wire>.tension")
        data = np.empty((len(rows) - 1, len(header)))
        for k, (line, r) in enumerate(rows[1:]):
            if len(r) != len(header):
                fail(line, f"{len(r)} values; the header has {len(header)}")
            for j, cell in enumerate(r):
                try:
                    v = float(cell) if len(cell) <= 64 and "_" not in cell else None
                except ValueError:
                    v = None
                if v is None or not math.isfinite(v):
                    fail(line, f"column {header[j]!r}: {cell[:40]!r} is not a finite number")
                data[k, j] = v
        if data[0, 0] < 0:
            fail(rows[1][0], "times must start at 0 or later")
        back = np.flatnonzero(np.diff(data[:, 0]) <= 0)
        if back.size:
            fail(rows[int(back[0]) + 2][0], "times must increase")
        kind = kinds.pop()
        if kind == "tension" and np.any(data[:, 1:] < 0):
            fail(None, "tensions must not be negative (a wire cannot push)")
        return cls(
            data[:, 0],
            {h.rpartition(".")[0]: data[:, i + 1] for i, h in enumerate(header[1:])},
            kind,
        )

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def at(self, t: float) -> dict[str, float]:
        return {w: float(np.interp(t, self.times, v)) for w, v in self.values.items()}


def run_trajectory(
    controller: TensionController,
    trajectory: Trajectory,
    log_path: str | Path,
    offsets_rad: Mapping[str, float] | None = None,
) -> int:
    """Follow `trajectory` at the control rate, logging every cycle; returns cycles run.

    Angle trajectories are motor references relative to `offsets_rad` (default: where the
    motors are at the start). Tension trajectories take one controller step per cycle,
    each wire kept within max_travel_rad of its start; a wire held at that bound for more
    than stall_steps cycles stops the run (TargetNotReached, exit 1). The CSV is flushed
    after every row and closed on any exit; any fault, error, SIGINT or SIGTERM turns
    torque off and writes a last row whose `event` names the reason and says whether the
    torque-off worked, then raises (SafetyStop, exit 4).
    """
    bus, sensors, cfg = controller.bus, controller.sensors, controller.config
    active = controller.active
    unknown = set(trajectory.values) - set(active)
    if unknown:
        raise HardwareConfigError(
            f"trajectory has columns for wires without motors: {sorted(unknown)}"
        )
    sensor_wires = list(sensors.wires)
    cols = (
        ["t", "cycle", "seq"]
        + [f"cmd_{w}" for w in active]
        + [f"pos_{w}" for w in active]
        + [f"vel_{w}" for w in active]
        + [f"cur_{w}" for w in active]
        + [f"hwerr_{w}" for w in active]
        + [f"T_{w}" for w in sensor_wires]
        + ["retries", "event"]
    )
    period = 1.0 / cfg.rate_hz
    cycles = 0
    row: dict[str, object] = {}
    t0 = time.monotonic()

    def retries() -> int:
        return int(getattr(bus, "retries", 0))

    with CsvLog(log_path, cols, fsync=cfg.fsync_log) as out:

        def on_stop(reason: str, torque_failure: str | None) -> None:
            last = dict(row) if row else {"t": round(time.monotonic() - t0, 4), "cycle": cycles}
            last["retries"] = retries()
            done = (
                f"TORQUE OFF FAILED ({torque_failure}): servos may still hold torque"
                if torque_failure
                else "torque off"
            )
            last["event"] = " ".join(f"stopped: {reason}; {done}".split())[:400]
            out.write(last)

        with guarded(bus, "trajectory", on_stop=on_stop):
            base = controller.read_goals()
            if offsets_rad:
                base.update(offsets_rad)
            controller.origin = dict(base)
            bus.set_torque(True)
            t0 = time.monotonic()
            next_t = t0
            limited = 0
            while True:
                t = time.monotonic() - t0
                if t > trajectory.duration:
                    break
                ref = trajectory.at(t)
                controller.check_health()
                sample = sensors.latest(max_age_s=controller.limits.sensor_timeout_s)
                if trajectory.kind == "angle":
                    goals = {w: base[w] + ref.get(w, 0.0) for w in active}
                else:
                    full = {w: ref.get(w, sample.tensions_n[w]) for w in active}
                    goals = controller.step_from(full, sample.tensions_n)
                    limited = limited + 1 if controller.at_travel_limit else 0
                    if limited > cfg.stall_steps:
                        raise TargetNotReached(
                            f"cannot track the tension trajectory: "
                            f"{', '.join(controller.at_travel_limit)} held at the travel limit "
                            f"({cfg.max_travel_rad:g} rad from the start) for {limited} cycles"
                        )
                row = {
                    "t": round(t, 4),
                    "cycle": cycles,
                    "seq": sample.seq,
                    **{f"cmd_{w}": goals[w] for w in active},
                    **{f"T_{w}": sample.tensions_n[w] for w in sensor_wires},
                }
                controller.command(goals)
                states = bus.read_states()
                row.update({f"pos_{w}": s.position_rad for w, s in states.items()})
                row.update({f"vel_{w}": s.velocity_rad_s for w, s in states.items()})
                row.update({f"cur_{w}": s.current_a for w, s in states.items()})
                row.update({f"hwerr_{w}": s.hardware_error for w, s in states.items()})
                row["retries"] = retries()
                controller.safety.check_states(states)
                controller.safety.check_sample(sample)
                out.write(row)
                row = {}
                cycles += 1
                next_t += period
                delay = next_t - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
                else:
                    next_t = time.monotonic()  # overrun: do not try to catch up
    return cycles
