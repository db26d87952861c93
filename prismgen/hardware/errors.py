"""Errors raised by the hardware layer. All are PrismgenError, so the CLI prints them.

`SafetyStop` is the one that means "the rig was stopped on purpose": the motors were
put torque-off and `reason` says why. The `prismgen hw` commands turn it into exit 1.
"""

from __future__ import annotations

from prismgen.errors import PrismgenError


class HardwareError(PrismgenError):
    """Anything that went wrong talking to, or configuring, the rig."""


class HardwareConfigError(HardwareError):
    """A rig configuration file or calibration file is malformed or inconsistent."""


class BackendNotFoundError(HardwareConfigError):
    """No motor or sensor backend is registered under the requested name."""


class MotorError(HardwareError):
    """A motor could not be reached or reported an error. Names the motor."""

    def __init__(self, message: str, wire: str | None = None, motor_id: int | None = None):
        self.wire = wire
        self.motor_id = motor_id
        who = ""
        if wire is not None or motor_id is not None:
            who = f"motor {wire or '?'} (id {motor_id if motor_id is not None else '?'}): "
        super().__init__(who + message)


class MotorCommError(MotorError):
    """No status packet, a corrupt one, or the port failed (the SDK's COMM_* results)."""


class MotorDeviceError(MotorError):
    """The servo answered with a non-zero error field (Protocol 2.0 error numbers 1-7)."""


class MotorHardwareError(MotorError):
    """The servo's hardware-error alert bit is set; `bits` is Hardware Error Status."""

    def __init__(self, message: str, wire=None, motor_id=None, bits: int = 0):
        self.bits = bits
        super().__init__(message, wire, motor_id)


class UnknownModelError(MotorError):
    """Ping returned a model number for which no control table is known."""


class SensorError(HardwareError):
    """The tension-sensor board misbehaved (no banner, bad lines, wrong board id)."""


class SensorTimeout(SensorError):
    """No fresh tension sample arrived in time."""


class SensorDisconnected(SensorError):
    """The sensor serial port went away."""


class SafetyStop(HardwareError):
    """The rig was stopped (torque off) because a limit or a fault tripped."""

    def __init__(self, reason: str, cause: BaseException | None = None):
        self.reason = reason
        self.cause = cause
        super().__init__(f"safety stop: {reason}")
