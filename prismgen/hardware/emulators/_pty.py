"""A pseudo-terminal endpoint shared by the emulators."""

from __future__ import annotations

import errno
import logging
import os
import select
import threading
import tty

log = logging.getLogger(__name__)


class PtyEndpoint:
    """Owns the master side of a pty. The slave path is what clients open.

    The slave fd is closed right away, so `client_connected()` can tell from POLLHUP
    whether any client currently has the slave open (that is how the sensor-board
    emulator notices the "open" that resets a real Arduino).
    """

    def __init__(self) -> None:
        master, slave = os.openpty()
        tty.setraw(slave)
        self.path = os.ttyname(slave)
        os.close(slave)
        self.master = master
        # Non-blocking: if the client stops reading, output is dropped (like a UART
        # overrun) instead of blocking the emulator thread.
        os.set_blocking(master, False)
        self._poll = select.poll()
        self._poll.register(master, select.POLLIN)
        self._wlock = threading.Lock()
        self.closed = False

    def client_connected(self) -> bool:
        if self.closed:
            return False
        events = self._poll.poll(0)
        return not any(ev & select.POLLHUP for _, ev in events)

    def read(self, timeout_s: float) -> bytes | None:
        """Bytes from the client, b'' on timeout, None if no client has the port open."""
        if self.closed:
            return None
        events = self._poll.poll(int(timeout_s * 1000))
        if not events:
            return b""
        _, ev = events[0]
        if ev & select.POLLIN:
            try:
                return os.read(self.master, 4096)
            except BlockingIOError:
                return b""
            except OSError as exc:
                if exc.errno == errno.EIO:
                    return None
                raise
        if ev & select.POLLHUP:
            return None
        return b""

    def write(self, data: bytes) -> None:
        if self.closed or not data:
            return
        with self._wlock:
            try:
                view = memoryview(data)
                while view:
                    n = os.write(self.master, view)
                    view = view[n:]
            except BlockingIOError:
                log.debug("pty output buffer full; dropped %d bytes", len(view))
            except OSError as exc:
                log.debug("pty write failed: %s", exc)

    def close(self) -> None:
        """Close the master: clients see the device disappear (a pulled USB cable)."""
        if not self.closed:
            self.closed = True
            try:
                self._poll.unregister(self.master)
            except (KeyError, ValueError):
                pass
            os.close(self.master)


class ThreadedEmulator:
    """Start/stop and context-manager lifecycle shared by the emulators.

    Subclasses set `self._pty` (a PtyEndpoint), `self._stop` (an Event) and
    `self._thread = None` in __init__, define `_run()` and a `THREAD_NAME`.
    """

    THREAD_NAME = "emulator"
    _thread: threading.Thread | None
    _stop: threading.Event
    _pty: PtyEndpoint

    def start(self):
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name=self.THREAD_NAME, daemon=True)
            self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
            self._thread = None
        self._pty.close()

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()
        return False

    def _run(self) -> None:  # pragma: no cover - every subclass defines it
        raise NotImplementedError
