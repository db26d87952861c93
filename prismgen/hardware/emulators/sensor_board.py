"""An emulator of the tension-sensor board (Arduino sketch hardware/firmware/prismgen_tension).

Speaks the line protocol of `prismgen.hardware.lineproto` on a pty. Like an Uno, it
resets when a client opens the port (detected from the pty hang-up state): after
`reset_delay_s` it prints the banner and waits for START. With `reset_on_open=False` it
behaves like a board that keeps streaming across opens, so the client starts reading
in the middle of a line.

Tensions come from `source()` (N per channel, e.g. the simulated rig); counts are
`offset + counts_per_n * tension + noise`. Fault injection: a garbage line, corrupted
checksums, dropped bytes, silence (timeout), a reset, and a disconnected port.
"""

from __future__ import annotations

import logging
import random
import threading
import time
from collections.abc import Callable, Sequence

from prismgen.hardware import lineproto as lp
from prismgen.hardware.emulators._pty import PtyEndpoint, ThreadedEmulator

log = logging.getLogger(__name__)


class SensorBoardEmulator(ThreadedEmulator):
    THREAD_NAME = "sensor-emulator"

    def __init__(
        self,
        channels: int = 7,
        board_id: int = 1,
        source: Callable[[], Sequence[float]] | None = None,
        offsets: Sequence[float] | None = None,
        counts_per_n: Sequence[float] | float = 1000.0,
        noise_n: float = 0.0,
        reset_on_open: bool = True,
        reset_delay_s: float = 0.3,
        default_rate_hz: float = 10.0,
        max_rate_hz: float = 1000.0,
        seed: int = 1,
        streaming: bool = False,
    ) -> None:
        self.channels = channels
        self.board_id = board_id
        self.source = source or (lambda: [0.0] * channels)
        self.offsets = list(offsets) if offsets is not None else [8000.0] * channels
        if isinstance(counts_per_n, (int, float)):
            counts_per_n = [float(counts_per_n)] * channels
        self.counts_per_n = list(counts_per_n)
        self.noise_n = noise_n
        self.reset_on_open = reset_on_open
        self.reset_delay_s = reset_delay_s
        self.rate_hz = default_rate_hz
        self.default_rate_hz = default_rate_hz
        self.max_rate_hz = max_rate_hz
        self.streaming = streaming
        self._rng = random.Random(seed)
        self._pty = PtyEndpoint()
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._seq = 0
        self._t0 = time.monotonic()
        self._banner_at: float | None = None
        self._connected = False
        self._cmd_buf = bytearray()
        # faults
        self.garbage_pending = 0
        self.corrupt_pending = 0
        self.drop_pending = 0
        self.silent = False
        self.lines_sent = 0
        self.commands_received: list[str] = []

    @property
    def port(self) -> str:
        return self._pty.path

    # --- lifecycle --------------------------------------------------------------------
    # --- fault injection ---------------------------------------------------------------
    def inject_garbage_line(self, n: int = 1) -> None:
        with self._lock:
            self.garbage_pending += n

    def corrupt_checksums(self, n: int = 1) -> None:
        with self._lock:
            self.corrupt_pending += n

    def drop_bytes(self, n: int = 1) -> None:
        with self._lock:
            self.drop_pending += n

    def go_silent(self, silent: bool = True) -> None:
        self.silent = silent

    def reset(self) -> None:
        """Reset the board as if its reset button were pressed."""
        with self._lock:
            self._do_reset(time.monotonic())

    def disconnect(self) -> None:
        self._pty.close()

    # --- firmware behaviour --------------------------------------------------------------
    def _do_reset(self, now: float) -> None:
        self.streaming = False
        self.rate_hz = self.default_rate_hz
        self._seq = 0
        self._t0 = now
        self._banner_at = now + self.reset_delay_s
        self._cmd_buf.clear()

    def _millis(self, now: float) -> int:
        return int((now - self._t0) * 1000) % lp.MS_MOD

    def _counts(self) -> list[int]:
        tensions = list(self.source())
        out = []
        for i in range(self.channels):
            t = tensions[i] if i < len(tensions) else 0.0
            if self.noise_n:
                t += self._rng.gauss(0.0, self.noise_n)
            out.append(int(round(self.offsets[i] + self.counts_per_n[i] * t)))
        return out

    def _emit(self, data: bytes) -> None:
        if self.silent:
            return
        self._pty.write(data)
        self.lines_sent += 1

    def _handle_command(self, text: str, now: float) -> None:
        self.commands_received.append(text)
        parts = text.strip().split()
        if not parts:
            return
        cmd = parts[0].upper()
        if cmd == "START":
            self.streaming = True
            self._emit(lp.reply_line("START"))
        elif cmd == "STOP":
            self.streaming = False
            self._emit(lp.reply_line("STOP"))
        elif cmd == "INFO":
            self._emit(lp.banner_line(self.board_id, self.channels, self.rate_hz))
        elif cmd == "RATE":
            try:
                rate = float(parts[1])
                if not 0 < rate <= self.max_rate_hz:
                    raise ValueError
            except (IndexError, ValueError):
                self._emit(
                    lp.reply_line("RATE", False, f"rate must be in (0, {self.max_rate_hz:g}]")
                )
                return
            self.rate_hz = rate
            self._emit(lp.reply_line("RATE"))
        else:
            self._emit(lp.reply_line(cmd, False, "unknown command"))

    def _sample_bytes(self, now: float) -> bytes:
        line = lp.sample_line(self.board_id, self._seq, self._millis(now), self._counts())
        self._seq = (self._seq + 1) % lp.SEQ_MOD
        if self.corrupt_pending:
            self.corrupt_pending -= 1
            line = line[:-6] + (b"0000" if line[-6:-2] != b"0000" else b"1111") + b"\r\n"
        elif self.drop_pending:
            self.drop_pending -= 1
            mid = len(line) // 2
            line = line[:mid] + line[mid + 4 :]
        return line

    def _run(self) -> None:
        next_sample = time.monotonic()
        while not self._stop.is_set():
            if self._pty.closed:
                return
            now = time.monotonic()
            connected = self._pty.client_connected()
            with self._lock:
                if connected and not self._connected:
                    log.debug("sensor emulator: client opened the port")
                    if self.reset_on_open:
                        self._do_reset(now)
                    elif self.streaming:
                        # the client joins in the middle of a line
                        self._emit(self._sample_bytes(now)[7:])
                self._connected = connected
            if not connected:
                self._stop.wait(0.01)
                continue
            wait = 0.02
            if self.streaming:
                wait = max(0.0, min(wait, next_sample - now))
            data = self._pty.read(wait)
            now = time.monotonic()
            with self._lock:
                if self._banner_at is not None and now >= self._banner_at:
                    self._banner_at = None
                    self._emit(lp.banner_line(self.board_id, self.channels, self.rate_hz))
                resetting = self._banner_at is not None
                if data and not resetting:
                    self._cmd_buf.extend(data)
                    while b"\n" in self._cmd_buf:
                        i = self._cmd_buf.index(b"\n")
                        text = self._cmd_buf[:i].decode("ascii", "replace").strip("\r")
                        del self._cmd_buf[: i + 1]
                        self._handle_command(text, now)
                if self.garbage_pending and not resetting:
                    self.garbage_pending -= 1
                    self._emit(b"\x00\xffgarbage*ZZ,,#\r\n")
                if self.streaming and not resetting and now >= next_sample:
                    self._emit(self._sample_bytes(now))
                    period = 1.0 / self.rate_hz
                    next_sample = max(next_sample + period, now - period)
                elif not self.streaming:
                    next_sample = now
