"""Sensor backend "serial": the tension-sensor board over USB serial (pyserial).

Opening the port resets an Arduino Uno (DTR), so after open we wait for the banner
line; bytes before it - the tail of a line sent before the reset, bootloader noise - are
dropped. If samples arrive without a banner (a board that does not reset on open), we
send STOP and INFO to get one. Then RATE and START, and a reader thread keeps the latest
sample. Lines that fail to parse are counted; `max_bad_lines` consecutive bad lines, a
silent board or a vanished port become exceptions on the next `latest()`/`wait_for_sample()`.
"""

from __future__ import annotations

import logging
import threading
import time
from collections import deque

from prismgen.hardware import lineproto as lp
from prismgen.hardware.calibration import Calibration
from prismgen.hardware.config import SensorConfig
from prismgen.hardware.errors import (
    HardwareConfigError,
    SensorDisconnected,
    SensorError,
    SensorReset,
    SensorTimeout,
)
from prismgen.hardware.interfaces import TensionSample, TensionSensorArray

log = logging.getLogger(__name__)

try:
    import serial
except ImportError:  # pragma: no cover
    serial = None


class SerialTensionSensors(TensionSensorArray):
    def __init__(
        self, config: SensorConfig, port: str | None = None, calibration: Calibration | None = None
    ) -> None:
        if serial is None:
            raise HardwareConfigError(
                "the serial sensor backend needs pyserial: pip install pyserial"
            )
        self.config = config
        self.port_name = port or config.port
        self.wires = config.wire_names()
        self.channels = dict(config.channels)
        if calibration is None:
            if config.calibration is not None and config.calibration.exists():
                calibration = Calibration.load(config.calibration)
            else:
                log.warning("no tension calibration file; using gain 1 N/count")
                calibration = Calibration.default(self.wires)
        missing = [w for w in self.wires if w not in calibration.channels]
        if missing:
            raise HardwareConfigError(f"calibration has no entry for sensor channels {missing}")
        self.calibration = calibration
        self._ser = None
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._cond = threading.Condition()
        self._latest: TensionSample | None = None
        self._history: deque[TensionSample] = deque(maxlen=1000)
        self._replies: deque[lp.Reply] = deque(maxlen=20)
        self._fault: SensorError | None = None
        self._seq = lp.Unwrapper(lp.SEQ_MOD)
        self._ms = lp.Unwrapper(lp.MS_MOD, start_at_raw=True)
        self.banner: lp.Banner | None = None
        self._seen_valid = False
        self.bad_lines = 0
        self.consecutive_bad = 0
        self.dropped_samples = 0
        self.partial_lines = 0
        self._samples_without_banner = 0
        self._running = False  # handshake done: a banner from now on means a reset

    @classmethod
    def from_config(
        cls, config: SensorConfig, port: str | None = None, calibration: Calibration | None = None
    ) -> SerialTensionSensors:
        return cls(config, port=port, calibration=calibration)

    # --- lifecycle ------------------------------------------------------------------
    def open(self) -> None:
        try:
            self._ser = serial.Serial(self.port_name, self.config.baudrate, timeout=0.05)
        except (OSError, serial.SerialException) as exc:
            raise SensorError(f"cannot open tension-sensor port {self.port_name}: {exc}") from exc
        self._stop.clear()
        self._thread = threading.Thread(target=self._reader, name="tension-reader", daemon=True)
        self._thread.start()
        try:
            self._handshake()
        except Exception:
            self.close()
            raise

    def _handshake(self) -> None:
        cfg = self.config
        deadline = time.monotonic() + cfg.reset_wait_s
        asked = False
        with self._cond:
            while self.banner is None:
                self._raise_fault()
                left = deadline - time.monotonic()
                if not asked and (self._samples_without_banner >= 3 or left <= 0):
                    # no reset on open (or the banner was missed): ask for it
                    asked = True
                    self._cond.release()
                    try:
                        self._send("STOP")
                        self._send("INFO")
                    finally:
                        self._cond.acquire()
                    deadline = time.monotonic() + max(1.0, cfg.reset_wait_s / 2)
                    continue
                if left <= 0:
                    raise SensorError(
                        f"no banner from the tension-sensor board on {self.port_name} within "
                        f"{cfg.reset_wait_s:g} s (is the prismgen_tension sketch of protocol "
                        f"{lp.PROTOCOL_VERSION} (CRC-16) flashed, {cfg.baudrate} baud?)"
                    )
                self._cond.wait(min(left, 0.1))
        b = self.banner
        if b.protocol != lp.PROTOCOL_VERSION:
            raise SensorError(
                f"tension board speaks protocol {b.protocol}, prismgen speaks {lp.PROTOCOL_VERSION}"
            )
        if b.board != cfg.board_id:
            raise SensorError(
                f"tension board on {self.port_name} has id {b.board}, config expects {cfg.board_id}"
            )
        need = max(self.channels.values()) + 1
        if b.channels < need:
            raise SensorError(f"tension board has {b.channels} channels, config uses {need}")
        log.info("tension board %d: %d channels, fw %s", b.board, b.channels, b.firmware)
        self.set_rate(cfg.rate_hz)
        self.start()
        self.latest(max_age_s=None, wait_s=max(cfg.timeout_s, 5.0 / cfg.rate_hz, 1.0))
        self._running = True

    def close(self) -> None:
        self._stop.set()
        if self._ser is not None:
            try:
                self._ser.write(b"STOP\n")
            except Exception:  # noqa: BLE001 - port may be gone
                pass
        if self._thread is not None:
            self._thread.join(timeout=1.0)
            self._thread = None
        if self._ser is not None:
            try:
                self._ser.close()
            except Exception:  # noqa: BLE001
                pass
            self._ser = None

    # --- commands --------------------------------------------------------------------
    def _send(self, line: str) -> None:
        try:
            self._ser.write((line + "\n").encode("ascii"))
            self._ser.flush()
        except (OSError, serial.SerialException) as exc:
            self._set_fault(
                SensorDisconnected(f"tension-sensor port {self.port_name} failed: {exc}")
            )
            self._raise_fault()

    def command(self, line: str, timeout_s: float = 1.0) -> lp.Reply:
        name = line.split()[0].upper()
        with self._cond:
            self._replies.clear()
        self._send(line)
        deadline = time.monotonic() + timeout_s
        with self._cond:
            while True:
                self._raise_fault()
                for r in self._replies:
                    if r.command == name:
                        if not r.ok:
                            raise SensorError(f"tension board refused {line!r}: {r.reason}")
                        return r
                left = deadline - time.monotonic()
                if left <= 0:
                    raise SensorTimeout(
                        f"tension board did not acknowledge {line!r} within {timeout_s:g} s"
                    )
                self._cond.wait(min(left, 0.1))

    def set_rate(self, rate_hz: float) -> None:
        self.command(f"RATE {rate_hz:g}")

    def start(self) -> None:
        self.command("START")

    def stop(self) -> None:
        self.command("STOP")

    # --- reading ---------------------------------------------------------------------
    def _set_fault(self, fault: SensorError) -> None:
        with self._cond:
            if self._fault is None:
                self._fault = fault
                log.info("%s", fault)  # raised (and printed) on the next read
            self._cond.notify_all()

    def _raise_fault(self) -> None:
        if self._fault is not None:
            raise self._fault

    def _reader(self) -> None:
        buf = bytearray()
        while not self._stop.is_set():
            try:
                chunk = self._ser.read(256)
            except (OSError, serial.SerialException, TypeError, AttributeError) as exc:
                if not self._stop.is_set():
                    self._set_fault(
                        SensorDisconnected(
                            f"tension-sensor port {self.port_name} failed ({exc}); "
                            "is the board unplugged?"
                        )
                    )
                return
            if not chunk:
                continue
            buf.extend(chunk)
            while True:
                nl = buf.find(b"\n")
                if nl < 0:
                    if len(buf) > 4096:  # no line ending for ages: garbage
                        buf.clear()
                        self._bad_line(b"<4 KiB without newline>", "no line ending")
                    break
                line = bytes(buf[:nl])
                del buf[: nl + 1]
                self._handle_line(line)

    def _bad_line(self, line: bytes, why: str) -> None:
        if not self._seen_valid:
            self.partial_lines += 1
            log.debug("dropped line before the first valid one (%s): %r", why, line[:60])
            return
        self.bad_lines += 1
        self.consecutive_bad += 1
        log.warning("bad line from tension board (%s): %r", why, line[:60])
        if self.consecutive_bad >= self.config.max_bad_lines:
            self._set_fault(
                SensorError(
                    f"{self.consecutive_bad} consecutive bad lines from the tension board on "
                    f"{self.port_name} (last: {why}); check the baud rate and cable"
                )
            )

    def _handle_line(self, line: bytes) -> None:
        t = time.monotonic()
        if not line.strip():
            return
        try:
            msg = lp.parse_line(line)
        except lp.LineError as exc:
            self._bad_line(line, str(exc))
            return
        self._seen_valid = True
        self.consecutive_bad = 0
        with self._cond:
            if isinstance(msg, lp.Banner):
                if self._running:
                    self._set_fault(
                        SensorReset(
                            f"tension-sensor board on {self.port_name} reset during the run "
                            "(its start-up banner arrived again; it stopped streaming): "
                            "check its power supply and USB cable"
                        )
                    )
                elif self.banner is not None:
                    log.warning("tension board reset (banner received again)")
                self.banner = msg
                self._seq.reset()
                self._ms.reset()
            elif isinstance(msg, lp.Reply):
                self._replies.append(msg)
            elif isinstance(msg, lp.Sample):
                if self.banner is None:
                    self._samples_without_banner += 1
                    self._cond.notify_all()
                    return
                if msg.board != self.config.board_id:
                    self._bad_line(line, f"board id {msg.board}")
                    return
                if len(msg.counts) < len(self.wires):
                    self._bad_line(line, f"{len(msg.counts)} channels")
                    return
                if self._seq.last_raw == msg.seq:
                    log.debug("duplicate tension sample seq %d ignored", msg.seq)
                    return
                seq, skipped = self._seq.update(msg.seq)
                ms, _ = self._ms.update(msg.ms)
                if skipped:
                    self.dropped_samples += skipped
                    log.debug("%d tension samples lost before seq %d", skipped, seq)
                raw = {w: msg.counts[self.channels[w]] for w in self.wires}
                sample = TensionSample(seq, ms, t, raw, self.calibration.tensions(raw))
                self._latest = sample
                self._history.append(sample)
            self._cond.notify_all()

    def latest(self, max_age_s: float | None = None, wait_s: float = 0.0) -> TensionSample:
        deadline = time.monotonic() + wait_s
        with self._cond:
            while True:
                self._raise_fault()
                s = self._latest
                if s is not None and (
                    max_age_s is None or time.monotonic() - s.t_monotonic <= max_age_s
                ):
                    return s
                left = deadline - time.monotonic()
                if left <= 0:
                    if s is None:
                        raise SensorTimeout(f"no tension sample received from {self.port_name}")
                    raise SensorTimeout(
                        f"tension sensors silent: last sample is "
                        f"{time.monotonic() - s.t_monotonic:.2f} s old (limit {max_age_s:g} s)"
                    )
                self._cond.wait(min(left, 0.1))

    def recent_samples(self, n: int) -> list[TensionSample]:
        with self._cond:
            return list(self._history)[-n:]

    def wait_for_sample(self, after_seq: int, timeout_s: float) -> TensionSample:
        deadline = time.monotonic() + timeout_s
        with self._cond:
            while True:
                self._raise_fault()
                for s in self._history:
                    if s.seq > after_seq:
                        return s
                left = deadline - time.monotonic()
                if left <= 0:
                    raise SensorTimeout(
                        f"no new tension sample within {timeout_s:g} s on {self.port_name}"
                    )
                self._cond.wait(min(left, 0.1))

    def has_sample(self) -> bool:
        return self._latest is not None

    def tare(self, n_samples: int = 50) -> dict[str, float]:
        """Average raw counts with the wires unloaded and store them as offsets."""
        raw, _ = self.average(n_samples, timeout_s=max(1.0, 10.0 / self.config.rate_hz), skip=2)
        self.calibration.tare(raw)
        return raw
