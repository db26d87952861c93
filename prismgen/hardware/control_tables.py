"""Dynamixel control tables as data, chosen by the model number that ping returns.

Sources (checked against the ROBOTIS e-manual pages of each model):
- H54-200-S500-R, model 54024, the "old" DYNAMIXEL PRO table: Torque Enable 562,
  Goal Position 596, Goal Velocity 600, Present Position 611, Present Velocity 615,
  Present Current 621, Hardware Error Status 892; 501,923 pulses/rev (250,961.5 per half
  turn); velocity unit 0.00199234 rev/min; current unit 16.11328 mA.
- H54-200-S500-R(A), model 54025, and PH54-200-S500-R, model 2020, the newer PRO(A)/P
  table: Torque Enable 512, Hardware Error Status 518, Profile Velocity 560, Goal Position
  564, Present Current 574, Present Velocity 576, Present Position 580; 1,003,846
  pulses/rev (501,923 per half turn); velocity 0.01 rev/min; current 1 mA.

Every `Field` carries its SI scale: value_SI = raw * unit. `move_velocity` is the register
that limits the speed of a position move (Goal Velocity on the old table, Profile
Velocity on the new one).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

RPM = 2.0 * math.pi / 60.0  # rad/s per rev/min


@dataclass(frozen=True)
class Field:
    address: int
    size: int  # bytes: 1, 2 or 4
    signed: bool = False
    unit: float = 1.0  # SI per LSB
    access: str = "RW"  # "R" or "RW"
    eeprom: bool = False  # writable only with torque off

    def to_si(self, raw: int) -> float:
        return raw * self.unit

    def from_si(self, value: float) -> int:
        return int(round(value / self.unit))


@dataclass(frozen=True)
class ControlTable:
    model_number: int
    model_name: str
    pulses_per_rev: float
    fields: dict[str, Field]
    # Operating Mode register values
    mode_position: int = 3
    mode_extended_position: int = 4
    mode_current: int = 0
    mode_velocity: int = 1
    firmware_default: int = 0

    def __getitem__(self, name: str) -> Field:
        return self.fields[name]

    @property
    def rad_per_pulse(self) -> float:
        return 2.0 * math.pi / self.pulses_per_rev

    def state_block(self) -> tuple[int, int]:
        """(start address, length) covering present position, velocity and current."""
        names = ("present_position", "present_velocity", "present_current")
        start = min(self.fields[n].address for n in names)
        end = max(self.fields[n].address + self.fields[n].size for n in names)
        return start, end - start


# Hardware Error Status bits (same meaning on both PRO tables).
HARDWARE_ERROR_BITS = {
    0: "input voltage error",
    1: "motor hall sensor error",
    2: "overheating",
    3: "motor encoder error",
    4: "electrical shock",
    5: "overload",
}


def describe_hardware_error(bits: int) -> str:
    names = [text for bit, text in HARDWARE_ERROR_BITS.items() if bits & (1 << bit)]
    unknown = bits & ~sum(1 << b for b in HARDWARE_ERROR_BITS)
    if unknown:
        names.append(f"unknown bits 0x{unknown:02x}")
    return ", ".join(names) if names else "none"


def _old_pro(model_number: int, name: str) -> ControlTable:
    ppr = 501923.0
    rad = 2.0 * math.pi / ppr
    return ControlTable(
        model_number=model_number,
        model_name=name,
        pulses_per_rev=ppr,
        firmware_default=38,
        fields={
            "model_number": Field(0, 2, access="R", eeprom=True),
            "firmware_version": Field(6, 1, access="R", eeprom=True),
            "id": Field(7, 1, eeprom=True),
            "baud_rate": Field(8, 1, eeprom=True),
            "operating_mode": Field(11, 1, eeprom=True),
            "velocity_limit": Field(32, 4, unit=0.00199234 * RPM, eeprom=True),
            "max_position_limit": Field(36, 4, signed=True, unit=rad, eeprom=True),
            "min_position_limit": Field(40, 4, signed=True, unit=rad, eeprom=True),
            "torque_enable": Field(562, 1),
            "goal_position": Field(596, 4, signed=True, unit=rad),
            "move_velocity": Field(600, 4, signed=True, unit=0.00199234 * RPM),
            "moving": Field(610, 1, access="R"),
            "present_position": Field(611, 4, signed=True, unit=rad, access="R"),
            "present_velocity": Field(615, 4, signed=True, unit=0.00199234 * RPM, access="R"),
            "present_current": Field(621, 2, signed=True, unit=16.11328e-3, access="R"),
            "present_input_voltage": Field(623, 2, unit=0.1, access="R"),
            "present_temperature": Field(625, 1, access="R"),
            "hardware_error_status": Field(892, 1, access="R"),
        },
    )


def _pro_a(model_number: int, name: str) -> ControlTable:
    ppr = 1003846.0
    rad = 2.0 * math.pi / ppr
    return ControlTable(
        model_number=model_number,
        model_name=name,
        pulses_per_rev=ppr,
        firmware_default=10,
        fields={
            "model_number": Field(0, 2, access="R", eeprom=True),
            "firmware_version": Field(6, 1, access="R", eeprom=True),
            "id": Field(7, 1, eeprom=True),
            "baud_rate": Field(8, 1, eeprom=True),
            "operating_mode": Field(11, 1, eeprom=True),
            "velocity_limit": Field(44, 4, unit=0.01 * RPM, eeprom=True),
            "max_position_limit": Field(48, 4, signed=True, unit=rad, eeprom=True),
            "min_position_limit": Field(52, 4, signed=True, unit=rad, eeprom=True),
            "torque_enable": Field(512, 1),
            "hardware_error_status": Field(518, 1, access="R"),
            "move_velocity": Field(560, 4, unit=0.01 * RPM),
            "goal_position": Field(564, 4, signed=True, unit=rad),
            "moving": Field(570, 1, access="R"),
            "present_current": Field(574, 2, signed=True, unit=1e-3, access="R"),
            "present_velocity": Field(576, 4, signed=True, unit=0.01 * RPM, access="R"),
            "present_position": Field(580, 4, signed=True, unit=rad, access="R"),
            "present_input_voltage": Field(592, 2, unit=0.1, access="R"),
            "present_temperature": Field(594, 1, access="R"),
        },
    )


CONTROL_TABLES: dict[int, ControlTable] = {
    t.model_number: t
    for t in (
        _old_pro(54024, "H54-200-S500-R"),
        _pro_a(54025, "H54-200-S500-R(A)"),
        _pro_a(2020, "PH54-200-S500-R"),
    )
}

# Factory defaults the emulator starts with (velocity limit in SI = rad/s).
DEFAULT_VELOCITY_LIMIT_RAD_S = {
    54024: 17000 * 0.00199234 * RPM,
    54025: 2900 * 0.01 * RPM,
    2020: 2900 * 0.01 * RPM,
}

# The Baud Rate register's codes (PRO tables) -> bit/s.
BAUD_CODES = {
    0: 9600,
    1: 57600,
    2: 115200,
    3: 1000000,
    4: 2000000,
    5: 3000000,
    6: 4000000,
    7: 4500000,
    8: 6000000,
    9: 10500000,
}


def table_for(model_number: int) -> ControlTable | None:
    return CONTROL_TABLES.get(model_number)


def to_signed(value: int, size: int) -> int:
    """Interpret an unsigned little-endian register value of `size` bytes as signed."""
    bits = 8 * size
    value &= (1 << bits) - 1
    return value - (1 << bits) if value & (1 << (bits - 1)) else value


def to_unsigned(value: int, size: int) -> int:
    bits = 8 * size
    lo, hi = -(1 << (bits - 1)), (1 << bits) - 1
    if not lo <= value <= hi:
        raise ValueError(f"{value} does not fit in {size} bytes")
    return value & ((1 << bits) - 1)


def decode(field: Field, data: bytes | list[int], offset: int = 0) -> int:
    raw = int.from_bytes(bytes(data[offset : offset + field.size]), "little")
    return to_signed(raw, field.size) if field.signed else raw


def encode(field: Field, value: int) -> list[int]:
    return list(to_unsigned(value, field.size).to_bytes(field.size, "little"))
