"""A Dynamixel Protocol 2.0 bus emulator on a pseudo-terminal.

Servos keep a byte-addressed control table built from `prismgen.hardware.control_tables`
(the same data the driver uses). Implemented instructions: PING, READ, WRITE, SYNC_READ,
SYNC_WRITE, BULK_READ and REBOOT (clears a hardware error); anything else is answered
with the instruction error. Incoming packets are checked with CRC-16 and un-stuffed;
status packets are byte-stuffed. In position modes the present position moves toward
the goal no faster than the velocity limit (or the move-velocity register when that is
lower and non-zero); it is advanced from elapsed time on every access. Present Velocity is
what the servo measures, its position differentiated over the last VELOCITY_WINDOW_S (a
filtered encoder velocity, as a real servo's): a goal stepped every control cycle is reached
in a short burst at the speed limit, and the reading is the motion's velocity, not the
burst's.

Fault injection (`DynamixelEmulator.faults`): corrupted CRC, dropped bytes, no response
(timeout), a hardware-error bit, and a disconnected port (`disconnect()`).
"""

from __future__ import annotations

import collections
import itertools
import logging
import math
import threading
import time
from dataclasses import dataclass, field

from prismgen.hardware import protocol2 as p2
from prismgen.hardware.control_tables import (
    DEFAULT_VELOCITY_LIMIT_RAD_S,
    ControlTable,
    decode,
    encode,
    table_for,
)
from prismgen.hardware.emulators._pty import PtyEndpoint, ThreadedEmulator

log = logging.getLogger(__name__)

MEMORY_SIZE = 1024
# Present Velocity is measured over this window (s), a difference of the mean positions of
# its two halves: exact for a goal stepped at a control rate whose period divides the half
# (0.1 s: the rigs' 20 Hz, 10, 50, 100 Hz), smooth otherwise.
VELOCITY_WINDOW_S = 0.2


@dataclass
class ServoSpec:
    motor_id: int
    model_number: int = 54024
    firmware: int | None = None
    initial_position_rad: float = 0.0


class EmulatedServo:
    """One servo: a control table in memory plus a velocity-limited position."""

    def __init__(self, spec: ServoSpec, clock=time.monotonic) -> None:
        table = table_for(spec.model_number)
        if table is None:
            # The emulator may pretend to be a model the driver does not know, to test
            # that the driver refuses it; give it the old PRO layout.
            table = table_for(54024)
        self.spec = spec
        self.table: ControlTable = table
        self.clock = clock
        self.mem = bytearray(MEMORY_SIZE)
        self.load_current_a = 0.0  # set by the simulated rig
        self._pos = spec.initial_position_rad / table.rad_per_pulse  # pulses, float
        self._vel = 0.0  # pulses/s, the instantaneous speed (Moving)
        self._t = clock()
        # (time, position in pulses) at every change of speed: the exact path over the
        # velocity window, piecewise linear
        self._path: collections.deque[tuple[float, float]] = collections.deque(
            [(self._t, self._pos)]
        )
        self._put("model_number", spec.model_number)
        self._put("firmware_version", spec.firmware or table.firmware_default)
        self._put("id", spec.motor_id)
        self._put("baud_rate", 1)  # 57600, the factory default
        self._put("operating_mode", table.mode_position)
        vlim = DEFAULT_VELOCITY_LIMIT_RAD_S.get(spec.model_number, 3.0)
        self._put("velocity_limit", table["velocity_limit"].from_si(vlim))
        half = int(table.pulses_per_rev // 2)
        self._put("max_position_limit", half)
        self._put("min_position_limit", -half)
        self._put("goal_position", int(round(self._pos)))
        self._refresh()

    # --- raw register access -------------------------------------------------------
    def _put(self, name: str, value: int) -> None:
        f = self.table[name]
        self.mem[f.address : f.address + f.size] = bytes(encode(f, value))

    def get(self, name: str) -> int:
        return decode(self.table[name], self.mem, self.table[name].address)

    @property
    def motor_id(self) -> int:
        return self.get("id")

    @property
    def hardware_error(self) -> int:
        return self.get("hardware_error_status")

    def set_hardware_error(self, bits: int) -> None:
        """Latch Hardware Error Status; like the real servo, torque goes off."""
        self.advance()
        self._put("hardware_error_status", bits)
        if bits:
            self._put("torque_enable", 0)
            self._vel = 0.0

    # --- motion ---------------------------------------------------------------------
    def _speed_limit(self) -> float:
        """Pulses/s."""
        t = self.table
        vmax = abs(t["velocity_limit"].to_si(self.get("velocity_limit")))
        mv = abs(t["move_velocity"].to_si(self.get("move_velocity")))
        if mv > 0:
            vmax = min(vmax, mv) if vmax > 0 else mv
        return vmax / t.rad_per_pulse

    def advance(self) -> None:
        now = self.clock()
        start = self._t
        dt = max(0.0, now - start)
        self._t = now
        if self.get("torque_enable"):
            goal = float(self.get("goal_position"))
            err = goal - self._pos
            speed = self._speed_limit()
            step = speed * dt
            if abs(err) <= step:
                if err and speed > 0:  # reached before now: the path stops there
                    self._path.append((start + abs(err) / speed, goal))
                self._pos = goal
                self._vel = 0.0
            else:
                self._pos += math.copysign(step, err)
                self._vel = math.copysign(speed, err)
        else:
            self._vel = 0.0
        self._path.append((now, self._pos))
        while len(self._path) > 2 and self._path[1][0] <= now - VELOCITY_WINDOW_S:
            self._path.popleft()
        self._refresh()

    def measured_velocity(self) -> float:
        """Pulses/s, what Present Velocity reads: the mean position over the last half of
        VELOCITY_WINDOW_S less that over the half before, over half the window (a smoothed
        derivative; for a goal stepped every control cycle it is the stepping's velocity
        whatever the phase of the steps, exactly when half the window is whole cycles).
        Before its path begins the servo was where the path begins."""
        half = VELOCITY_WINDOW_S / 2
        now = self._t
        recent = self._mean_position(now - half, now)
        earlier = self._mean_position(now - 2 * half, now - half)
        return (recent - earlier) / half

    def _mean_position(self, a: float, b: float) -> float:
        """The mean of the piecewise-linear path over [a, b] (pulses)."""
        path = self._path
        total = 0.0
        first_t, first_p = path[0]
        if a < first_t:
            total += first_p * (min(b, first_t) - a)
        for (t0, p0), (t1, p1) in itertools.pairwise(path):
            lo, hi = max(a, t0), min(b, t1)
            if hi <= lo:
                continue
            slope = (p1 - p0) / (t1 - t0)
            total += (p0 + slope * ((lo + hi) / 2 - t0)) * (hi - lo)
        return total / (b - a)

    def _refresh(self) -> None:
        t = self.table
        self._put("present_position", int(round(self._pos)))
        self._put(
            "present_velocity",
            int(round(self.measured_velocity() * t.rad_per_pulse / t["present_velocity"].unit)),
        )
        cur = self.load_current_a if self.get("torque_enable") else 0.0
        self._put("present_current", t["present_current"].from_si(cur))
        self._put("moving", 1 if self._vel else 0)
        self._put("present_input_voltage", 240)
        self._put("present_temperature", 30)

    @property
    def position_rad(self) -> float:
        return self._pos * self.table.rad_per_pulse

    # --- instruction handlers ---------------------------------------------------------
    def alert(self) -> int:
        return p2.ERR_ALERT if self.hardware_error else 0

    def read(self, address: int, length: int) -> tuple[int, bytes]:
        if address < 0 or length < 0 or address + length > MEMORY_SIZE:
            return p2.ERR_ACCESS | self.alert(), b""
        self.advance()
        return self.alert(), bytes(self.mem[address : address + length])

    def write(self, address: int, data: bytes) -> int:
        if address < 0 or address + len(data) > MEMORY_SIZE:
            return p2.ERR_ACCESS
        self.advance()
        torque_on = bool(self.get("torque_enable"))
        for f in self.table.fields.values():
            overlaps = address < f.address + f.size and f.address < address + len(data)
            if not overlaps:
                continue
            if f.access == "R":
                return p2.ERR_ACCESS | self.alert()
            if f.eeprom and torque_on:
                return p2.ERR_ACCESS | self.alert()
        new = bytearray(self.mem)
        new[address : address + len(data)] = data
        t = self.table
        gp = t["goal_position"]
        if address < gp.address + gp.size and gp.address < address + len(data):
            goal = decode(gp, new, gp.address)
            mode = decode(t["operating_mode"], new, t["operating_mode"].address)
            if mode == t.mode_position:
                lo = decode(t["min_position_limit"], new, t["min_position_limit"].address)
                hi = decode(t["max_position_limit"], new, t["max_position_limit"].address)
                if not lo <= goal <= hi:
                    return p2.ERR_DATA_LIMIT | self.alert()
        te = t["torque_enable"]
        if address <= te.address < address + len(data) and new[te.address] and self.hardware_error:
            # a latched hardware error keeps torque off until REBOOT
            new[te.address] = 0
        self.mem[:] = new
        self._refresh()
        return self.alert()

    def reboot(self) -> None:
        self._put("hardware_error_status", 0)
        self._put("torque_enable", 0)
        self._vel = 0.0
        self._refresh()


@dataclass
class Faults:
    """Pending faults; counts are numbers of status packets (None = until cleared)."""

    corrupt_crc: int = 0
    drop_bytes: int = 0
    drop_count: int = 3
    no_response: int | None = 0
    motor_id: int | None = None  # restrict packet faults to one servo
    lock: threading.Lock = field(default_factory=threading.Lock)

    def clear(self) -> None:
        with self.lock:
            self.corrupt_crc = 0
            self.drop_bytes = 0
            self.no_response = 0
            self.motor_id = None


class DynamixelEmulator(ThreadedEmulator):
    """A bus of emulated servos on one pty. Use as a context manager or start()/stop()."""

    THREAD_NAME = "dxl-emulator"

    def __init__(self, servos: list[ServoSpec], response_delay_s: float = 0.0) -> None:
        self.servos: dict[int, EmulatedServo] = {s.motor_id: EmulatedServo(s) for s in servos}
        self.response_delay_s = response_delay_s
        self.faults = Faults()
        self._pty = PtyEndpoint()
        self._parser = p2.PacketParser()
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self.lock = threading.RLock()  # guards servo state (the rig reads it too)
        self.packets_handled = 0

    @property
    def port(self) -> str:
        return self._pty.path

    def servo(self, motor_id: int) -> EmulatedServo:
        return self.servos[motor_id]

    # --- lifecycle --------------------------------------------------------------------
    def disconnect(self) -> None:
        """Pull the cable: close the pty master so the client's port fails."""
        self._pty.close()

    def inject_hardware_error(self, motor_id: int, bits: int = 0x20) -> None:
        with self.lock:
            self.servos[motor_id].set_hardware_error(bits)

    def positions_rad(self) -> dict[int, float]:
        with self.lock:
            for s in self.servos.values():
                s.advance()
            return {i: s.position_rad for i, s in self.servos.items()}

    def set_load_currents(self, currents_a: dict[int, float]) -> None:
        with self.lock:
            for i, c in currents_a.items():
                self.servos[i].load_current_a = c

    # --- the bus --------------------------------------------------------------------
    def _run(self) -> None:
        while not self._stop.is_set():
            data = self._pty.read(0.05)
            if data is None:
                if self._pty.closed:
                    return
                self._stop.wait(0.01)  # no client has the port open
                continue
            if not data:
                continue
            for dxl_id, inst, params, crc_ok in self._parser.feed(data):
                try:
                    self._handle(dxl_id, inst, params, crc_ok)
                except Exception:  # noqa: BLE001 - keep the bus alive, like firmware
                    log.exception("emulator failed on instruction 0x%02x", inst)

    def _send(self, motor_id: int, error: int, data: bytes = b"") -> None:
        pkt = bytearray(p2.status_packet(motor_id, error, data))
        f = self.faults
        with f.lock:
            applies = f.motor_id is None or f.motor_id == motor_id
            if applies and (f.no_response is None or f.no_response > 0):
                if f.no_response is not None:
                    f.no_response -= 1
                log.debug("fault: no response from id %d", motor_id)
                return
            if applies and f.corrupt_crc > 0:
                f.corrupt_crc -= 1
                pkt[-1] ^= 0x5A
                log.debug("fault: corrupted CRC from id %d", motor_id)
            elif applies and f.drop_bytes > 0:
                f.drop_bytes -= 1
                mid = len(pkt) // 2
                del pkt[mid : mid + f.drop_count]
                log.debug("fault: dropped %d bytes from id %d", f.drop_count, motor_id)
        if self.response_delay_s:
            time.sleep(self.response_delay_s)
        self._pty.write(bytes(pkt))

    def _handle(self, dxl_id: int, inst: int, params: bytes, crc_ok: bool) -> None:
        self.packets_handled += 1
        with self.lock:
            if not crc_ok:
                if dxl_id in self.servos:
                    self._send(dxl_id, p2.ERR_CRC | self.servos[dxl_id].alert())
                return
            if inst == p2.INST_PING:
                targets = (
                    self.servos.values()
                    if dxl_id == p2.BROADCAST_ID
                    else ([self.servos[dxl_id]] if dxl_id in self.servos else [])
                )
                for s in targets:
                    data = bytes(encode(s.table["model_number"], s.get("model_number")))
                    self._send(s.motor_id, s.alert(), data + bytes([s.get("firmware_version")]))
            elif inst == p2.INST_READ:
                if dxl_id not in self.servos:
                    return
                if len(params) != 4:
                    self._send(dxl_id, p2.ERR_DATA_LENGTH)
                    return
                addr = params[0] | params[1] << 8
                length = params[2] | params[3] << 8
                err, data = self.servos[dxl_id].read(addr, length)
                self._send(dxl_id, err, data)
            elif inst == p2.INST_WRITE:
                if dxl_id not in self.servos and dxl_id != p2.BROADCAST_ID:
                    return
                addr = params[0] | params[1] << 8
                targets = (
                    self.servos.values() if dxl_id == p2.BROADCAST_ID else [self.servos[dxl_id]]
                )
                for s in targets:
                    err = s.write(addr, params[2:])
                    if dxl_id != p2.BROADCAST_ID:
                        self._send(dxl_id, err)
            elif inst == p2.INST_SYNC_WRITE:
                addr = params[0] | params[1] << 8
                length = params[2] | params[3] << 8
                body = params[4:]
                for i in range(0, len(body) - length, length + 1):
                    sid = body[i]
                    if sid in self.servos:
                        self.servos[sid].write(addr, body[i + 1 : i + 1 + length])
            elif inst == p2.INST_SYNC_READ:
                addr = params[0] | params[1] << 8
                length = params[2] | params[3] << 8
                for sid in params[4:]:
                    if sid in self.servos:
                        err, data = self.servos[sid].read(addr, length)
                        self._send(sid, err, data)
            elif inst == p2.INST_BULK_READ:
                for i in range(0, len(params) - 4, 5):
                    sid = params[i]
                    addr = params[i + 1] | params[i + 2] << 8
                    length = params[i + 3] | params[i + 4] << 8
                    if sid in self.servos:
                        err, data = self.servos[sid].read(addr, length)
                        self._send(sid, err, data)
            elif inst == p2.INST_REBOOT:
                if dxl_id in self.servos:
                    self._send(dxl_id, 0)
                    self.servos[dxl_id].reboot()
            else:
                if dxl_id in self.servos:
                    self._send(dxl_id, p2.ERR_INSTRUCTION | self.servos[dxl_id].alert())
