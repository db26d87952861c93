"""Errors raised by the hardware layer. All are PrismgenError, so the CLI prints them.

Exit codes (`exit_code`, returned by the CLI): a hardware fault or a safety stop is 4
(EXIT_HARDWARE); a bad rig config, calibration file or backend name is 2 (bad input); a
tension target that was not reached is 1. `SafetyStop` means "the rig was stopped on
purpose": torque-off was attempted and `reason` says why; if torque-off itself failed,
`torque_off_failed` is set and the message says the servos may still hold torque.
"""

from __future__ import annotations

from prismgen.errors import (
    EXIT_BAD_INPUT,
    EXIT_HARDWARE,
    EXIT_NOT_CONVERGED,
    PrismgenError,
    SchemaError,
)


class HardwareError(PrismgenError):
    """Anything that went wrong talking to the rig (exit 4)."""

    exit_code = EXIT_HARDWARE


class HardwareConfigError(HardwareError):
    """A rig configuration file or calibration file is malformed or inconsistent (exit 2)."""

    exit_code = EXIT_BAD_INPUT


class RigConfigError(HardwareConfigError, SchemaError):
    """A rig config value that is wrong, with file:line:col and the field path."""


class TargetNotReached(HardwareError):
    """The controller stopped without reaching its target (cannot track; exit 1)."""

    exit_code = EXIT_NOT_CONVERGED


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
    """No status packet, a corrupt one, or the port failed (the SDK's COMM_* results).

    `result` is the SDK's COMM_* code when there is one; `unplugged` is set when the
    port itself failed (the adapter or its cable is gone)."""

    def __init__(self, message: str, wire=None, motor_id=None, result=None, unplugged=False):
        self.result = result
        self.unplugged = unplugged
        super().__init__(message, wire, motor_id)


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


class SensorReset(SensorError):
    """The tension-sensor board restarted (banner again) while it was in use."""


class SafetyStop(HardwareError):
    """The rig was stopped (torque off) because a limit or a fault tripped (exit 4)."""

    def __init__(
        self,
        reason: str,
        cause: BaseException | None = None,
        torque_off_failed: str | None = None,
    ):
        self.reason = reason
        self.cause = cause
        self.torque_off_failed = torque_off_failed
        msg = f"safety stop: {reason}"
        if torque_off_failed:
            msg += (
                f"; TORQUE OFF FAILED ({torque_off_failed}): the servos may still hold torque, "
                "switch off the motor power"
            )
        super().__init__(msg)
