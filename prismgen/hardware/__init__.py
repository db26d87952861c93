"""The rig: motors winding the active wires, tension sensors, control, and emulators.

Interfaces (`interfaces`), backends found by name (`registry`: "dynamixel", "serial"),
configuration (`config`), calibration (`calibration`), control (`control`), emulators
(`emulators`), the simulated rig (`simrig`) and `open_rig` (`rig`). See docs/hardware.md.
"""

from prismgen.hardware.config import RigConfig, load_rig_config
from prismgen.hardware.errors import (
    HardwareConfigError,
    HardwareError,
    MotorCommError,
    MotorDeviceError,
    MotorError,
    MotorHardwareError,
    RigConfigError,
    SafetyStop,
    SensorDisconnected,
    SensorError,
    SensorReset,
    SensorTimeout,
    TargetNotReached,
    UnknownModelError,
)
from prismgen.hardware.interfaces import (
    MotorBus,
    MotorInfo,
    MotorState,
    SpoolTransmission,
    TensionSample,
    TensionSensorArray,
)

__all__ = [
    "HardwareConfigError",
    "HardwareError",
    "MotorBus",
    "MotorCommError",
    "MotorDeviceError",
    "MotorError",
    "MotorHardwareError",
    "MotorInfo",
    "MotorState",
    "RigConfig",
    "RigConfigError",
    "SafetyStop",
    "SensorDisconnected",
    "SensorError",
    "SensorReset",
    "SensorTimeout",
    "SpoolTransmission",
    "TensionSample",
    "TargetNotReached",
    "TensionSensorArray",
    "UnknownModelError",
    "load_rig_config",
]
