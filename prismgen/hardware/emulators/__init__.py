"""Emulators of the rig's hardware on pseudo-terminals, for tests and `--emulate`.

- `DynamixelEmulator`: a Protocol 2.0 bus of servos (`prismgen.hardware.emulators.dynamixel`).
- `SensorBoardEmulator`: the tension-sensor board speaking the line protocol of
  docs/hardware.md (`prismgen.hardware.emulators.sensor_board`).

Both open a pty with `os.openpty()`; clients (pyserial, dynamixel_sdk) open `.port`,
the slave device path, exactly as they would open /dev/ttyUSB0.
"""

from prismgen.hardware.emulators.dynamixel import DynamixelEmulator, EmulatedServo, ServoSpec
from prismgen.hardware.emulators.sensor_board import SensorBoardEmulator

__all__ = ["DynamixelEmulator", "EmulatedServo", "ServoSpec", "SensorBoardEmulator"]
