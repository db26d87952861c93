"""The rig configuration (hardware/paper_rig.yaml): what is connected where, and limits.

All lengths in m, angles in rad, tensions in N, currents in A, times in s. Relative paths
in the file (topology, calibration) are resolved against the file's directory.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from prismgen.hardware.errors import HardwareConfigError


@dataclass
class MotorWire:
    wire: str
    motor_id: int
    direction: int = 1  # +1: positive angle winds the wire in (shortens it)


@dataclass
class MotorConfig:
    backend: str = "dynamixel"
    port: str = "/dev/ttyUSB0"
    baudrate: int = 57600
    protocol: float = 2.0
    # USB-serial latency allowance per packet (the FTDI latency timer is 16 ms by
    # default); the SDK waits 2 x this plus transfer time for a status packet.
    latency_ms: float = 16.0
    operating_mode: str = "extended_position"  # or "position"
    move_velocity_rad_s: float = 1.0  # speed limit for position moves
    wires: list[MotorWire] = field(default_factory=list)
    torque_off_on_close: bool = True
    options: dict[str, Any] = field(default_factory=dict)

    def wire_names(self) -> tuple[str, ...]:
        return tuple(w.wire for w in self.wires)


@dataclass
class SensorConfig:
    backend: str = "serial"
    port: str = "/dev/ttyACM0"
    baudrate: int = 115200
    board_id: int = 1
    rate_hz: float = 100.0
    channels: dict[str, int] = field(default_factory=dict)  # wire -> channel index
    calibration: Path | None = None
    timeout_s: float = 0.5  # a sample older than this is a sensor fault
    reset_wait_s: float = 3.0  # how long to wait for the banner after open
    max_bad_lines: int = 5  # this many consecutive bad lines is a fault
    options: dict[str, Any] = field(default_factory=dict)

    def wire_names(self) -> tuple[str, ...]:
        return tuple(sorted(self.channels, key=self.channels.get))


@dataclass
class Limits:
    tension_max_n: float = 250.0
    tension_min_n: float = 0.0  # below this on an active wire: slack, stop
    current_max_a: float = 6.0
    position_min_rad: float = -30.0
    position_max_rad: float = 30.0
    sensor_timeout_s: float = 0.5


@dataclass
class ControlConfig:
    rate_hz: float = 20.0
    gain_rad_per_n: float = 0.01  # position step per N of tension error
    max_step_rad: float = 0.1
    tolerance_n: float = 1.0
    settle_position_rad: float = 0.002
    settle_timeout_s: float = 5.0
    samples_per_step: int = 3
    max_iterations: int = 200
    posture_tolerance_n: float = 1.0
    posture_active_n: float = 65.0  # s_a^init the posture calibration aims for
    # Eq. 1 pairs each active wire with the passive wire on the same top-plate node
    posture_pairs: dict[str, str] = field(
        default_factory=lambda: {"a1": "p1", "a2": "p2", "a3": "p3"}
    )
    posture_max_rounds: int = 10
    relax: float = 0.7  # fraction of the Newton step taken when a Jacobian is known
    use_model_jacobian: bool = True
    fsync_log: bool = False


@dataclass
class EmulatorConfig:
    model_number: int = 54024
    noise_n: float = 0.2
    motor_velocity_rad_s: float = 3.0
    sensor_reset_delay_s: float = 0.3
    counts_per_n: float = 1000.0  # emulated load cell + ADC sensitivity
    offset_counts: int = 8000
    seed: int = 1


@dataclass
class RigConfig:
    name: str
    path: Path | None
    topology: Path | None
    spool_radius_m: float
    motors: MotorConfig
    sensors: SensorConfig
    limits: Limits
    control: ControlConfig
    emulator: EmulatorConfig
    zero_lengths_m: dict[str, float] = field(default_factory=dict)

    @property
    def active_wires(self) -> tuple[str, ...]:
        return self.motors.wire_names()

    @property
    def sensor_wires(self) -> tuple[str, ...]:
        return self.sensors.wire_names()


def _dataclass_from(cls, data: dict, where: str):
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise HardwareConfigError(f"{where}: expected a mapping, got {type(data).__name__}")
    known = set(cls.__dataclass_fields__)
    unknown = set(data) - known
    if unknown:
        raise HardwareConfigError(
            f"{where}: unknown keys {sorted(unknown)}; known: {sorted(known)}"
        )
    try:
        return cls(**data)
    except TypeError as exc:
        raise HardwareConfigError(f"{where}: {exc}") from None


def load_rig_config(path: str | Path) -> RigConfig:
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise HardwareConfigError(f"{path}: cannot read rig config: {exc.strerror}") from None
    try:
        doc = yaml.safe_load(text) or {}
    except yaml.YAMLError as exc:
        raise HardwareConfigError(f"{path}: not valid YAML: {exc}") from None
    return rig_config_from_dict(doc, base=path.parent, path=path)


def rig_config_from_dict(
    doc: dict, base: Path | None = None, path: Path | None = None
) -> RigConfig:
    where = str(path or "<rig config>")
    base = base or Path.cwd()
    if not isinstance(doc, dict):
        raise HardwareConfigError(f"{where}: top level must be a mapping")
    allowed = {
        "name",
        "topology",
        "transmission",
        "motors",
        "sensors",
        "limits",
        "control",
        "emulator",
        "zero_lengths_m",
    }
    unknown = set(doc) - allowed
    if unknown:
        raise HardwareConfigError(f"{where}: unknown keys {sorted(unknown)}")

    m = dict(doc.get("motors") or {})
    wires_doc = m.pop("wires", None) or {}
    if not isinstance(wires_doc, dict) or not wires_doc:
        raise HardwareConfigError(f"{where}: motors.wires must map wire names to {{id: N}}")
    wires = []
    for wname, wd in wires_doc.items():
        if isinstance(wd, int):
            wd = {"id": wd}
        if not isinstance(wd, dict) or "id" not in wd:
            raise HardwareConfigError(f"{where}: motors.wires.{wname} needs an id")
        direction = int(wd.get("direction", 1))
        if direction not in (1, -1):
            raise HardwareConfigError(f"{where}: motors.wires.{wname}.direction must be 1 or -1")
        wires.append(MotorWire(str(wname), int(wd["id"]), direction))
    ids = [w.motor_id for w in wires]
    if len(set(ids)) != len(ids):
        raise HardwareConfigError(f"{where}: motors.wires: duplicate motor ids {ids}")
    motors = _dataclass_from(MotorConfig, m, f"{where}: motors")
    motors.wires = wires
    if motors.operating_mode not in ("position", "extended_position"):
        raise HardwareConfigError(
            f"{where}: motors.operating_mode must be position or extended_position"
        )

    s = dict(doc.get("sensors") or {})
    sensors = _dataclass_from(SensorConfig, s, f"{where}: sensors")
    if not sensors.channels:
        raise HardwareConfigError(
            f"{where}: sensors.channels must map wire names to channel numbers"
        )
    chans = list(sensors.channels.values())
    if len(set(chans)) != len(chans) or any(not isinstance(c, int) or c < 0 for c in chans):
        raise HardwareConfigError(
            f"{where}: sensors.channels must be distinct non-negative integers"
        )
    if sensors.calibration is not None:
        sensors.calibration = (base / str(sensors.calibration)).resolve()
    missing = [w.wire for w in wires if w.wire not in sensors.channels]
    if missing:
        raise HardwareConfigError(f"{where}: active wires {missing} have no tension sensor channel")

    tr = doc.get("transmission") or {}
    radius = tr.get("spool_radius_m")
    if not isinstance(radius, (int, float)) or not radius > 0 or not math.isfinite(radius):
        raise HardwareConfigError(f"{where}: transmission.spool_radius_m must be a positive number")

    topo = doc.get("topology")
    return RigConfig(
        name=str(doc.get("name", path.stem if path else "rig")),
        path=path,
        topology=(base / topo).resolve() if topo else None,
        spool_radius_m=float(radius),
        motors=motors,
        sensors=sensors,
        limits=_dataclass_from(Limits, doc.get("limits"), f"{where}: limits"),
        control=_dataclass_from(ControlConfig, doc.get("control"), f"{where}: control"),
        emulator=_dataclass_from(EmulatorConfig, doc.get("emulator"), f"{where}: emulator"),
        zero_lengths_m={str(k): float(v) for k, v in (doc.get("zero_lengths_m") or {}).items()},
    )
