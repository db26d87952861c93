"""The rig configuration (hardware/paper_rig.yaml): what is connected where, and limits.

All lengths in m, angles in rad, tensions in N, currents in A, times in s. Relative paths
in the file (topology, calibration) are resolved against the file's directory.

The sections are pydantic models (`prismgen.model.schema`): every value is type- and
range-checked before any device opens, and a bad one is reported as
`file:line:col: [motors.wires.a1.id] ...`. Checks that span sections (a sensor channel
for every motor, distinct ids, zero lengths for every active wire) follow the same form.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, Field, PrivateAttr, field_validator, model_validator

from prismgen.hardware.calibration import Calibration
from prismgen.hardware.errors import RigConfigError
from prismgen.model import schema
from prismgen.paths import shipped_dir


def _f(default: float, **bounds) -> Any:
    return Field(default, **bounds)


class _Section(BaseModel):
    model_config = schema.STRICT


@dataclass(frozen=True)
class MotorWire:
    """One motor on the bus and the wire it winds."""

    wire: str
    motor_id: int
    direction: int = 1  # +1: positive angle winds the wire in (shortens it)


class WireSpec(_Section):
    """`a1: {id: 1, direction: 1}` or the shorthand `a1: 1`."""

    id: int = Field(ge=0, le=252)  # 253-255 are reserved / broadcast in Protocol 2.0
    direction: Literal[1, -1] = 1

    @model_validator(mode="before")
    @classmethod
    def _shorthand(cls, v: Any) -> Any:
        if isinstance(v, int) and not isinstance(v, bool):
            return {"id": v}
        return v


class MotorConfig(_Section):
    backend: str = Field("dynamixel", min_length=1)
    port: str = Field("/dev/ttyUSB0", min_length=1)
    baudrate: int = Field(57600, gt=0, le=10_500_000)
    protocol: float = 2.0
    # USB-serial latency allowance per packet (the FTDI latency timer is 16 ms by
    # default); the SDK waits 2 x this plus transfer time for a status packet.
    latency_ms: float = _f(16.0, gt=0, le=1000)
    # A single missing status packet is retried this many times (logged) before it is a
    # fault: on a loaded PC one late packet alone must not stop a healthy run.
    status_retries: int = Field(1, ge=0, le=10)
    operating_mode: Literal["position", "extended_position"] = "extended_position"
    move_velocity_rad_s: float = _f(1.0, gt=0, le=100)  # speed limit for position moves
    wires: dict[str, WireSpec] = Field(default_factory=dict, min_length=1)
    torque_off_on_close: bool = True
    options: dict[str, Any] = Field(default_factory=dict)

    @field_validator("protocol")
    @classmethod
    def _protocol(cls, v: float) -> float:
        if v != 2.0:
            raise ValueError(f"only Protocol 2.0 is supported, got {v:g}")
        return v

    @property
    def motor_wires(self) -> list[MotorWire]:
        return [MotorWire(w, s.id, s.direction) for w, s in self.wires.items()]

    def wire_names(self) -> tuple[str, ...]:
        return tuple(self.wires)


class SensorConfig(_Section):
    backend: str = Field("serial", min_length=1)
    port: str = Field("/dev/ttyACM0", min_length=1)
    baudrate: int = Field(115200, gt=0, le=4_000_000)
    board_id: int = Field(1, ge=0, le=255)
    rate_hz: float = _f(100.0, gt=0, le=1000)
    channels: dict[str, int] = Field(default_factory=dict, min_length=1)  # wire -> channel
    calibration: Path | None = Field(None, strict=False)
    timeout_s: float = _f(0.5, gt=0, le=60)  # a sample older than this is a sensor fault
    reset_wait_s: float = _f(3.0, ge=0, le=60)  # how long to wait for the banner after open
    max_bad_lines: int = Field(5, ge=1, le=10_000)  # this many consecutive bad lines: fault
    options: dict[str, Any] = Field(default_factory=dict)

    @field_validator("channels")
    @classmethod
    def _channels(cls, v: dict[str, int]) -> dict[str, int]:
        bad = {w: c for w, c in v.items() if not 0 <= c <= 63}
        if bad:
            raise ValueError(f"channel numbers must be in 0..63, got {bad}")
        if len(set(v.values())) != len(v):
            raise ValueError(f"channel numbers must be distinct, got {v}")
        return v

    def wire_names(self) -> tuple[str, ...]:
        return tuple(sorted(self.channels, key=self.channels.get))


class Limits(_Section):
    tension_max_n: float = _f(250.0, gt=0)
    tension_min_n: float = _f(0.0, ge=0)  # below this on an active wire: slack, stop
    current_max_a: float = _f(6.0, gt=0)
    position_min_rad: float = -30.0
    position_max_rad: float = 30.0
    sensor_timeout_s: float = _f(0.5, gt=0, le=60)


class ControlConfig(_Section):
    rate_hz: float = _f(20.0, gt=0, le=1000)
    gain_rad_per_n: float = _f(0.01, gt=0)  # position step per N of tension error
    max_step_rad: float = _f(0.1, gt=0)
    # anti-windup: no wire moves further than this from where a controller run (or a
    # tension trajectory) started it
    max_travel_rad: float = _f(5.0, gt=0)
    # a controller that has not reduced its largest error for this many steps stops
    stall_steps: int = Field(8, ge=1, le=10_000)
    tolerance_n: float = _f(1.0, gt=0)
    settle_position_rad: float = _f(0.002, gt=0)
    settle_timeout_s: float = _f(5.0, gt=0)
    samples_per_step: int = Field(3, ge=1, le=10_000)
    max_iterations: int = Field(200, ge=0, le=100_000)
    posture_tolerance_n: float = _f(1.0, gt=0)
    posture_active_n: float = _f(65.0, gt=0)  # s_a^init the posture calibration aims for
    # Eq. 1 pairs each active wire with the passive wire on the same top-plate node
    posture_pairs: dict[str, str] = Field(
        default_factory=lambda: {"a1": "p1", "a2": "p2", "a3": "p3"}
    )
    posture_max_rounds: int = Field(10, ge=1, le=1000)
    relax: float = _f(0.7, gt=0, le=1)  # fraction of the Newton step taken with a Jacobian
    use_model_jacobian: bool = True
    fsync_log: bool = False


class EmulatorConfig(_Section):
    model_number: int = Field(54024, ge=0, le=65535)
    noise_n: float = _f(0.2, ge=0)
    motor_velocity_rad_s: float = _f(3.0, gt=0, le=100)
    sensor_reset_delay_s: float = _f(0.3, ge=0, le=60)
    counts_per_n: float = 1000.0  # emulated load cell + ADC sensitivity
    offset_counts: int = 8000
    seed: int = 1

    @field_validator("counts_per_n")
    @classmethod
    def _nonzero(cls, v: float) -> float:
        if v == 0:
            raise ValueError("must not be 0 (counts per newton)")
        return v


class Transmission(_Section):
    spool_radius_m: float = Field(gt=0, le=1.0)


class PassiveSpec(_Section):
    """A passive wire on the rig: a spring (law: spring) or an ideal constant tension."""

    law: Literal["spring", "tension"] = "spring"
    stiffness_n_per_m: float | None = _f(None, gt=0)  # None: the topology's stiffness
    rest_length_m: float | None = _f(None, gt=0)  # None: nominal tension at nominal posture


class Actuation(_Section):
    """How the rig actuates its wires, for the model (`hw tension --ik`, the simulated rig).

    Active wires are held at their lengths by the servos (law: length). Passive wires
    default to springs with the topology's stiffness, the rest length chosen so that each
    carries the topology's nominal tension at the nominal (default) equilibrium.
    """

    passive_law: Literal["spring", "tension"] = "spring"
    passives: dict[str, PassiveSpec] = Field(default_factory=dict)


class RigConfig(_Section):
    name: str = Field("rig", min_length=1)
    topology: Path | None = Field(None, strict=False)
    transmission: Transmission
    motors: MotorConfig
    sensors: SensorConfig
    limits: Limits = Field(default_factory=Limits)
    control: ControlConfig = Field(default_factory=ControlConfig)
    emulator: EmulatorConfig = Field(default_factory=EmulatorConfig)
    actuation: Actuation = Field(default_factory=Actuation)
    zero_lengths_m: dict[str, float] = Field(default_factory=dict)
    _path: Path | None = PrivateAttr(None)

    @field_validator("zero_lengths_m")
    @classmethod
    def _lengths(cls, v: dict[str, float]) -> dict[str, float]:
        bad = {w: L for w, L in v.items() if not L > 0}
        if bad:
            raise ValueError(f"wire lengths must be positive, got {bad}")
        return v

    @property
    def path(self) -> Path | None:
        return self._path

    @property
    def spool_radius_m(self) -> float:
        return self.transmission.spool_radius_m

    @property
    def active_wires(self) -> tuple[str, ...]:
        return self.motors.wire_names()

    @property
    def sensor_wires(self) -> tuple[str, ...]:
        return self.sensors.wire_names()


def _cross_checks(cfg: RigConfig, doc: schema.Located) -> None:
    """Checks that span sections, each reported at the value it is about."""

    def fail(loc, msg, key=False):
        raise doc.error(loc, msg, RigConfigError, key=key)

    seen: dict[int, str] = {}
    for w, spec in cfg.motors.wires.items():
        if spec.id in seen:
            fail(
                ("motors", "wires", w, "id"), f"motor id {spec.id} is also used by {seen[spec.id]}"
            )
        seen[spec.id] = w
    missing = [w for w in cfg.motors.wires if w not in cfg.sensors.channels]
    if missing:
        fail(("sensors", "channels"), f"active wires {missing} have no tension sensor channel")
    lim = cfg.limits
    if not lim.position_min_rad < lim.position_max_rad:
        fail(("limits", "position_max_rad"), "must be greater than position_min_rad")
    if not lim.tension_min_n < lim.tension_max_n:
        fail(("limits", "tension_max_n"), "must be greater than tension_min_n")
    if cfg.zero_lengths_m:
        for w in cfg.zero_lengths_m:
            if w not in cfg.motors.wires:
                fail(("zero_lengths_m", w), f"{w!r} is not an active wire (motors.wires)", True)
        absent = [w for w in cfg.motors.wires if w not in cfg.zero_lengths_m]
        if absent:
            fail(("zero_lengths_m",), f"missing active wires {absent}; give every one or none")
    for a, p in cfg.control.posture_pairs.items():
        if a not in cfg.motors.wires:
            fail(("control", "posture_pairs", a), f"{a!r} is not an active wire", True)
        if p not in cfg.sensors.channels:
            fail(("control", "posture_pairs", a), f"{p!r} has no tension sensor channel")
    for p in cfg.actuation.passives:
        if p in cfg.motors.wires:
            fail(("actuation", "passives", p), f"{p!r} is an active wire (it has a motor)", True)
    if cfg.topology is not None and not cfg.topology.is_file():
        fail(("topology",), f"topology file {str(cfg.topology)!r} not found")
    cal = cfg.sensors.calibration
    if cal is not None and cal.exists():
        Calibration.load(cal)  # a malformed calibration file is bad input, found now


def rig_config_from_located(doc: schema.Located, base: Path | None = None) -> RigConfig:
    """Validate located YAML data as a rig config; relative paths against `base`."""
    cfg = schema.validate(RigConfig, doc, RigConfigError)
    base = base or Path.cwd()
    path = Path(doc.path) if doc.path and not doc.path.startswith("<") else None
    if cfg.topology is not None:
        cfg.topology = (base / cfg.topology).resolve()
    if cfg.sensors.calibration is not None:
        cfg.sensors.calibration = (base / cfg.sensors.calibration).resolve()
    if "name" not in (doc.data or {}) and path is not None:
        cfg.name = path.stem
    cfg._path = path
    _cross_checks(cfg, doc)
    return cfg


def rig_config_from_dict(
    doc: dict, base: Path | None = None, path: Path | None = None
) -> RigConfig:
    """A rig config from plain data (no positions; messages name the field path)."""
    return rig_config_from_located(schema.Located(doc, str(path) if path else "<rig config>"), base)


def rig_config_path(path_or_name: str | os.PathLike[str]) -> Path:
    """A rig config file, or the name of a shipped one (`paper_rig`: hardware/paper_rig.yaml
    of the installed package) when no file of that name exists here."""
    path = Path(path_or_name)
    if path.exists() or path.parent != Path(".") or path.suffix:
        return path
    shipped = shipped_dir("hardware") / f"{path.name}.yaml"
    return shipped if shipped.is_file() else path


def load_rig_config(path: str | os.PathLike[str]) -> RigConfig:
    """Read and check a rig config file, or a shipped one by name (rig_config_path);
    RigConfigError, one line, exit 2."""
    path = rig_config_path(path)
    doc = schema.load_yaml(path, "rig config", error=RigConfigError)
    return rig_config_from_located(doc, path.parent)
