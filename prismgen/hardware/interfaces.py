"""The hardware interfaces every backend implements. SI units throughout.

- `MotorBus`: a set of position servos, one per active wire, addressed by wire name.
- `TensionSensorArray`: one load cell per wire, sampled together.
- `SpoolTransmission`: motor angle <-> wire length.

Backends are looked up by name (see `prismgen.hardware.registry`), so a lab can ship its
own driver as a separate package with an entry point and select it in the rig YAML.
"""

from __future__ import annotations

import abc
import math
import time
from collections import deque
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field

from prismgen.hardware.errors import SensorTimeout


@dataclass(frozen=True)
class MotorInfo:
    """What `ping` learns about one motor."""

    wire: str
    motor_id: int
    model_number: int
    model_name: str
    firmware: int


@dataclass(frozen=True)
class MotorState:
    """One motor's state from one sync read.

    position_rad is the output-shaft angle (after the servo's gearbox), velocity in rad/s,
    current in A; hardware_error is the raw Hardware Error Status (0 = healthy).
    """

    wire: str
    motor_id: int
    position_rad: float
    velocity_rad_s: float
    current_a: float
    hardware_error: int = 0
    goal_rad: float | None = None


@dataclass(frozen=True)
class TensionSample:
    """One sample of all tension sensors.

    seq: the board's sequence number, unwrapped to a monotonically increasing integer.
    board_ms: the board's millisecond clock (wraps on the board; unwrapped here).
    t_monotonic: host `time.monotonic()` when the line was received.
    raw: raw ADC counts per wire; tensions_n: calibrated tension per wire.
    """

    seq: int
    board_ms: int
    t_monotonic: float
    raw: dict[str, int]
    tensions_n: dict[str, float]


class MotorBus(abc.ABC):
    """Position servos winding the active wires. Use as a context manager."""

    #: wire names in bus order
    wires: tuple[str, ...] = ()

    @abc.abstractmethod
    def open(self) -> None: ...

    @abc.abstractmethod
    def close(self) -> None: ...

    @abc.abstractmethod
    def ping(self) -> list[MotorInfo]: ...

    @abc.abstractmethod
    def set_torque(self, enabled: bool) -> None:
        """Torque on or off for all motors."""

    @abc.abstractmethod
    def write_goal_positions(self, positions_rad: Mapping[str, float]) -> None:
        """Goal positions for all motors in one sync write."""

    @abc.abstractmethod
    def read_states(self) -> dict[str, MotorState]:
        """States of all motors in one sync read."""

    def torque_off_quietly(self) -> None:
        """Best-effort torque off used on the way out of an error; never raises."""
        self.torque_off_checked()

    def torque_off_checked(self) -> str | None:
        """Torque off on every motor; None if it worked, else what failed (never raises)."""
        try:
            self.set_torque(False)
        except Exception as exc:  # noqa: BLE001 - this runs while another error propagates
            return str(exc) or type(exc).__name__
        return None

    def __enter__(self):
        self.open()
        return self

    def __exit__(self, exc_type, exc, tb):
        self.close()
        return False


class TensionSensorArray(abc.ABC):
    """Load cells on all wires, read as one sample at a time. Use as a context manager."""

    wires: tuple[str, ...] = ()

    @abc.abstractmethod
    def open(self) -> None: ...

    @abc.abstractmethod
    def close(self) -> None: ...

    @abc.abstractmethod
    def latest(self, max_age_s: float | None = None) -> TensionSample:
        """The most recent sample; raises SensorTimeout if none is younger than max_age_s."""

    @abc.abstractmethod
    def wait_for_sample(self, after_seq: int, timeout_s: float) -> TensionSample:
        """The first sample with seq > after_seq; raises SensorTimeout after timeout_s."""

    def wait_for_sample_measured_after(
        self, t_host: float, timeout_s: float, window: int = 200
    ) -> TensionSample:
        """The first sample the board measured after host time `t_host`.

        Samples reach the host late (serial buffers, a busy reader thread), so the newest
        one received is not the newest one measured: several received after `t_host` can
        have been measured before it. The board stamps each sample with its own clock;
        its offset to the host clock is estimated as the smallest (host arrival - board
        stamp) over the last `window` samples, the least delayed of them. A sample counts
        as measured after `t_host` when its board stamp, on that estimate, is later.
        """
        deadline = time.monotonic() + timeout_s
        s = self.latest(max_age_s=None)
        offsets: deque[float] = deque(maxlen=window)
        for h in self.recent_samples(window):
            offsets.append(h.t_monotonic - h.board_ms / 1000.0)
        while True:
            offsets.append(s.t_monotonic - s.board_ms / 1000.0)
            if s.board_ms / 1000.0 + min(offsets) > t_host:
                return s
            left = deadline - time.monotonic()
            if left <= 0:
                raise SensorTimeout(
                    f"no tension sample measured after the motors settled within {timeout_s:g} s"
                )
            s = self.wait_for_sample(s.seq, left)

    def recent_samples(self, n: int) -> list[TensionSample]:
        """Up to the last n samples received, oldest first (none if not kept)."""
        return []

    @abc.abstractmethod
    def set_rate(self, rate_hz: float) -> None: ...

    @abc.abstractmethod
    def start(self) -> None: ...

    @abc.abstractmethod
    def stop(self) -> None: ...

    def stream(self, timeout_s: float = 1.0) -> Iterator[TensionSample]:
        """Every sample in order (skipping none that the backend kept), forever."""
        last = self.latest(max_age_s=None).seq if self.has_sample() else -1
        while True:
            s = self.wait_for_sample(last, timeout_s)
            last = s.seq
            yield s

    def has_sample(self) -> bool:
        try:
            self.latest(max_age_s=None)
            return True
        except Exception:  # noqa: BLE001
            return False

    def average(
        self, n: int, timeout_s: float = 2.0, skip: int = 0
    ) -> tuple[dict[str, float], dict[str, float]]:
        """Mean raw counts and mean tensions over the next n samples (after `skip` more)."""
        last = self.latest(max_age_s=None).seq if self.has_sample() else -1
        for _ in range(skip):
            last = self.wait_for_sample(last, timeout_s).seq
        raw_sum = {w: 0.0 for w in self.wires}
        ten_sum = {w: 0.0 for w in self.wires}
        for _ in range(n):
            s = self.wait_for_sample(last, timeout_s)
            last = s.seq
            for w in self.wires:
                raw_sum[w] += s.raw[w]
                ten_sum[w] += s.tensions_n[w]
        return ({w: v / n for w, v in raw_sum.items()}, {w: v / n for w, v in ten_sum.items()})

    def __enter__(self):
        self.open()
        return self

    def __exit__(self, exc_type, exc, tb):
        self.close()
        return False


@dataclass
class SpoolTransmission:
    """Wire length from motor angle: L = zero_length - direction * radius * angle.

    A positive angle with direction +1 winds wire onto the spool (shorter wire, more
    tension). `zero_length_m[w]` is the wire length at motor angle 0.
    """

    radius_m: float
    zero_length_m: dict[str, float] = field(default_factory=dict)
    direction: dict[str, int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not (self.radius_m > 0 and math.isfinite(self.radius_m)):
            raise ValueError(f"spool radius must be positive, got {self.radius_m}")

    def _dir(self, wire: str) -> int:
        return int(self.direction.get(wire, 1))

    def length(self, wire: str, angle_rad: float) -> float:
        return self.zero_length_m[wire] - self._dir(wire) * self.radius_m * angle_rad

    def angle(self, wire: str, length_m: float) -> float:
        return (self.zero_length_m[wire] - length_m) / (self._dir(wire) * self.radius_m)

    def lengths(self, angles: Mapping[str, float]) -> dict[str, float]:
        return {w: self.length(w, a) for w, a in angles.items()}

    def angles(self, lengths: Mapping[str, float]) -> dict[str, float]:
        return {w: self.angle(w, L) for w, L in lengths.items()}
