"""Motor backend "dynamixel": DYNAMIXEL PRO servos over Protocol 2.0 with dynamixel_sdk.

- The control table is chosen per motor from the model number ping returns
  (`control_tables.CONTROL_TABLES`); unknown models are refused.
- All port traffic goes through one lock, so a control thread and a monitor can share
  the bus.
- SDK result codes and the status packet's error byte become exceptions that name the
  wire and the motor id (`MotorCommError`, `MotorDeviceError`, `MotorHardwareError`).
- Goal positions go out in one GroupSyncWrite. States come from one SYNC_READ of the
  present position/velocity/current block (sent with GroupSyncRead); each status packet
  is received with the SDK's readRx so its error byte (hardware-alert bit) is not lost.

Note on dynamixel_sdk 4.1.0: Protocol2PacketHandler.txPacket calls addStuffing but drops
its result when stuffing was needed, so instruction packets go out un-stuffed. Servos
parse by length, so data containing FF FF FD still arrives intact (only FF FF FD FD in
outgoing data would be mangled). Status packets from servos are stuffed and the SDK
un-stuffs them correctly.
"""

from __future__ import annotations

import logging
import math
import os
import select
import termios
import threading
import time
from collections.abc import Mapping

from prismgen.hardware.config import MotorConfig
from prismgen.hardware.control_tables import (
    ControlTable,
    decode,
    describe_hardware_error,
    encode,
    table_for,
)
from prismgen.hardware.errors import (
    HardwareConfigError,
    MotorCommError,
    MotorDeviceError,
    MotorError,
    MotorHardwareError,
    UnknownModelError,
)
from prismgen.hardware.interfaces import MotorBus, MotorInfo, MotorState

log = logging.getLogger(__name__)

try:  # imported lazily so that prismgen works without the hardware extra
    import dynamixel_sdk as sdk
    import serial
except ImportError:  # pragma: no cover - exercised only without the extra
    sdk = None
    serial = None


def _port_handler_class():
    class LatencyPortHandler(sdk.PortHandler):
        """PortHandler whose status-packet timeout uses a configurable latency.

        The stock handler allows 2 x 16 ms (the FTDI latency timer) + 2 ms. An emulator
        on a loaded machine, or a USB hub, may need more; the rig config sets it.
        While waiting for bytes it blocks in select() for up to 1 ms instead of
        spinning, which keeps a loaded machine responsive.
        """

        latency_ms = 16.0

        def setPacketTimeout(self, packet_length):  # noqa: N802 - SDK API
            self.packet_start_time = self.getCurrentTime()
            self.packet_timeout = (
                self.tx_time_per_byte * packet_length + 2.0 * self.latency_ms + 2.0
            )

        def readPort(self, length):  # noqa: N802 - SDK API
            data = self.ser.read(length)
            if not data:
                try:
                    select.select([self.ser.fileno()], [], [], 0.001)
                except (OSError, ValueError):
                    pass
            return data

    return LatencyPortHandler


class DynamixelBus(MotorBus):
    """The active-wire motors on one Protocol 2.0 bus."""

    def __init__(self, config: MotorConfig, port: str | None = None) -> None:
        if sdk is None:
            raise HardwareConfigError(
                "the dynamixel backend needs dynamixel-sdk and pyserial: "
                "pip install 'prismgen[hardware]'"
            )
        if config.protocol != 2.0:
            raise HardwareConfigError(
                f"only Protocol 2.0 is supported, config says {config.protocol}"
            )
        self.config = config
        self.port_name = port or config.port
        self.wires = config.wire_names()
        self._ids = {w.wire: w.motor_id for w in config.motor_wires}
        self._lock = threading.RLock()
        self._port = None
        self._ph = None
        self.tables: dict[str, ControlTable] = {}
        self._infos: list[MotorInfo] = []
        self._goals: dict[str, float] = {}
        self.retries = 0  # status packets retried (missing or corrupt), for the run log

    @classmethod
    def from_config(cls, config: MotorConfig, port: str | None = None) -> DynamixelBus:
        return cls(config, port=port)

    # --- helpers ----------------------------------------------------------------------
    def _who(self, wire: str) -> dict:
        return {"wire": wire, "motor_id": self._ids[wire]}

    def _gone(self) -> bool:
        """The port's device node has disappeared (a pulled USB adapter)."""
        return not os.path.exists(self.port_name)

    def _check(self, wire: str, what: str, result: int, error: int = 0) -> None:
        if result != sdk.COMM_SUCCESS:
            if result == sdk.COMM_RX_TIMEOUT and self._gone():
                raise MotorCommError(
                    f"{what}: motor bus {self.port_name} unplugged / no device",
                    result=result,
                    unplugged=True,
                    **self._who(wire),
                )
            raise MotorCommError(
                f"{what} failed: {self._ph.getTxRxResult(result)} (result {result}) "
                f"on {self.port_name}",
                result=result,
                **self._who(wire),
            )
        if error & 0x80:
            bits = self._read_hw_error(wire)
            raise MotorHardwareError(
                f"{what}: hardware error alert, Hardware Error Status 0x{bits:02x} "
                f"({describe_hardware_error(bits)}); the servo turned torque off, "
                "power-cycle or reboot it after fixing the cause",
                bits=bits,
                **self._who(wire),
            )
        if error & 0x7F:
            raise MotorDeviceError(
                f"{what}: servo reported {self._ph.getRxPacketError(error)} (error {error & 0x7F})",
                **self._who(wire),
            )

    def _read_hw_error(self, wire: str) -> int:
        table = self.tables.get(wire)
        if table is None:
            return 0
        f = table["hardware_error_status"]
        try:
            value, result, _ = self._ph.read1ByteTxRx(self._port, self._ids[wire], f.address)
        except (OSError, serial.SerialException):
            return 0
        return value if result == sdk.COMM_SUCCESS else 0

    def _io(self, wire: str, what: str, fn, *args):
        """Run one SDK call under the lock, turning port exceptions into MotorCommError."""
        if self._port is None:
            raise MotorCommError(f"{what}: bus is not open", **self._who(wire))
        with self._lock:
            try:
                return fn(*args)
            except (OSError, termios.error, serial.SerialException) as exc:
                # the SDK marks the port busy for a transaction and does not clear it when
                # the transaction raises: clear it, or every later write (torque off
                # included) fails with "Port is in use"
                self._port.is_using = False
                raise MotorCommError(
                    f"{what}: motor bus {self.port_name} unplugged / no device ({exc})",
                    unplugged=True,
                    **self._who(wire),
                ) from exc

    def _retry(self, what: str, fn):
        """fn(), retried `status_retries` times (logged) when one status packet is missing
        or corrupt: on a loaded PC a single late packet must not stop a healthy run."""
        retries = int(self.config.status_retries)
        for attempt in range(retries + 1):
            try:
                return fn()
            except MotorCommError as exc:
                transient = exc.result in (sdk.COMM_RX_TIMEOUT, sdk.COMM_RX_CORRUPT)
                if not transient or exc.unplugged or attempt == retries:
                    raise
                self.retries += 1
                log.warning("%s: %s; retry %d of %d", what, exc, attempt + 1, retries)
                with self._lock:
                    try:
                        self._port.clearPort()  # drop a late packet before asking again
                    except (OSError, termios.error, serial.SerialException, AttributeError):
                        pass

    def _write(self, wire: str, name: str, value: int) -> None:
        self._retry(f"write {name}", lambda: self._write_once(wire, name, value))

    def _write_once(self, wire: str, name: str, value: int) -> None:
        f = self.tables[wire][name]
        mid = self._ids[wire]
        fn = {1: self._ph.write1ByteTxRx, 2: self._ph.write2ByteTxRx, 4: self._ph.write4ByteTxRx}[
            f.size
        ]
        raw = int.from_bytes(bytes(encode(f, value)), "little")
        result, error = self._io(wire, f"write {name}", fn, self._port, mid, f.address, raw)
        self._check(wire, f"write {name}={value}", result, error)

    def _read(self, wire: str, name: str) -> int:
        return self._retry(f"read {name}", lambda: self._read_once(wire, name))

    def _read_once(self, wire: str, name: str) -> int:
        f = self.tables[wire][name]
        data, result, error = self._io(
            wire, f"read {name}", self._ph.readTxRx, self._port, self._ids[wire], f.address, f.size
        )
        self._check(wire, f"read {name}", result, error)
        return decode(f, data)

    # --- MotorBus ---------------------------------------------------------------------
    def open(self) -> None:
        with self._lock:
            cls = _port_handler_class()
            port = cls(self.port_name)
            port.latency_ms = float(self.config.latency_ms)
            self._ph = sdk.PacketHandler(2.0)
            try:
                ok = port.openPort()
            except (OSError, serial.SerialException) as exc:
                raise MotorCommError(f"cannot open motor port {self.port_name}: {exc}") from exc
            if not ok or not port.setBaudRate(int(self.config.baudrate)):
                raise MotorCommError(
                    f"cannot open motor port {self.port_name} at {self.config.baudrate} baud"
                )
            self._port = port
        try:
            self.ping()
            self._configure()
        except Exception:
            self.close()
            raise

    def _configure(self) -> None:
        for wire in self.wires:
            table = self.tables[wire]
            self._write(wire, "torque_enable", 0)
            mode = (
                table.mode_extended_position
                if self.config.operating_mode == "extended_position"
                else table.mode_position
            )
            if self._read(wire, "operating_mode") != mode:
                self._write(wire, "operating_mode", mode)
            mv = table["move_velocity"]
            self._write(wire, "move_velocity", mv.from_si(abs(self.config.move_velocity_rad_s)))

    def close(self) -> None:
        with self._lock:
            if self._port is None:
                return
            try:
                if self.config.torque_off_on_close and self.tables:
                    self.torque_off_quietly()
            finally:
                try:
                    self._port.closePort()
                except Exception:  # noqa: BLE001 - port may already be gone
                    pass
                self._port = None

    def ping(self) -> list[MotorInfo]:
        infos = []
        for wire in self.wires:
            mid = self._ids[wire]
            model, result, error = self._io(wire, "ping", self._ph.ping, self._port, mid)
            self._check(wire, "ping", result, error & 0x7F)
            table = table_for(model)
            if table is None:
                raise UnknownModelError(
                    f"model number {model} has no control table in prismgen "
                    "(known: 54024 H54-200-S500-R, 54025 H54-200-S500-R(A), 2020 PH54-200-S500-R); "
                    "refusing to drive it",
                    **self._who(wire),
                )
            self.tables[wire] = table
            fw = self._read(wire, "firmware_version")
            infos.append(MotorInfo(wire, mid, model, table.model_name, fw))
        self._infos = infos
        return infos

    def set_torque(self, enabled: bool) -> None:
        errors = []
        if not enabled and self._port is not None:
            # a signal or an error may have cut a transaction short and left the SDK's
            # busy flag set: torque off must still go out
            self._port.is_using = False
        for wire in self.wires:
            try:
                if enabled:
                    # hold the present position: no jump when torque comes on
                    pos = self._read(wire, "present_position")
                    self._write(wire, "goal_position", pos)
                    self._goals[wire] = pos * self.tables[wire].rad_per_pulse
                self._write(wire, "torque_enable", 1 if enabled else 0)
            except MotorHardwareError as exc:
                if enabled:
                    raise
                # the write went through; the servo already holds torque off
                log.warning("torque off: %s", exc)
            except MotorError as exc:
                if enabled:
                    raise
                errors.append(exc)  # torque off: keep trying the other motors
        if errors:
            raise errors[0]

    def write_goal_positions(self, positions_rad: Mapping[str, float]) -> None:
        unknown = set(positions_rad) - set(self.wires)
        if unknown:
            raise HardwareConfigError(f"no motor for wires {sorted(unknown)}")
        tables = {self.tables[w]["goal_position"].address for w in positions_rad}
        if len(tables) != 1:
            raise HardwareConfigError("sync write needs motors with the same control table")
        first = next(iter(positions_rad))
        f = self.tables[first]["goal_position"]
        with self._lock:
            group = sdk.GroupSyncWrite(self._port, self._ph, f.address, f.size)
            for wire, rad in positions_rad.items():
                if not math.isfinite(rad):
                    raise HardwareConfigError(f"goal position for {wire} is {rad}")
                pulses = int(round(rad / self.tables[wire].rad_per_pulse))
                group.addParam(self._ids[wire], encode(f, pulses))
            result = self._io(first, "sync write goal position", group.txPacket)
        if result != sdk.COMM_SUCCESS:
            raise MotorCommError(
                f"sync write of goal positions failed: {self._ph.getTxRxResult(result)}",
                result=result,
            )
        self._goals.update(positions_rad)

    def read_states(self) -> dict[str, MotorState]:
        return self._retry("sync read of present state", self._read_states_once)

    def _read_states_once(self) -> dict[str, MotorState]:
        first = self.wires[0]
        table = self.tables[first]
        start, length = table.state_block()
        states: dict[str, MotorState] = {}
        with self._lock:
            group = sdk.GroupSyncRead(self._port, self._ph, start, length)
            for wire in self.wires:
                group.addParam(self._ids[wire])
            result = self._io(first, "sync read", group.txPacket)
            if result != sdk.COMM_SUCCESS:
                raise MotorCommError(
                    f"sync read request failed: {self._ph.getTxRxResult(result)}", result=result
                )
            received = {}
            for wire in self.wires:
                data, result, error = self._io(
                    wire, "sync read", self._ph.readRx, self._port, self._ids[wire], length
                )
                received[wire] = (data, result, error)
                if result != sdk.COMM_SUCCESS:
                    break
        for wire, (data, result, error) in received.items():
            self._check(wire, "sync read of present state", result, error)
            t = self.tables[wire]
            fp, fv, fc = t["present_position"], t["present_velocity"], t["present_current"]
            states[wire] = MotorState(
                wire=wire,
                motor_id=self._ids[wire],
                position_rad=fp.to_si(decode(fp, data, fp.address - start)),
                velocity_rad_s=fv.to_si(decode(fv, data, fv.address - start)),
                current_a=fc.to_si(decode(fc, data, fc.address - start)),
                hardware_error=0,
                goal_rad=self._goals.get(wire),
            )
        return states

    def reboot(self, wire: str) -> None:
        """Clear a latched hardware error (torque comes back off)."""
        result, error = self._io(wire, "reboot", self._ph.reboot, self._port, self._ids[wire])
        self._check(wire, "reboot", result, error & 0x7F)
        time.sleep(0.05)
