"""The tension-sensor board's serial line protocol (documented in docs/hardware.md).

Board -> host, one ASCII line each, terminated by CR LF (LF alone is accepted):
    $T,<board>,<seq>,<ms>,<c0>,<c1>,...,<cN-1>*HH      a sample
    #HELLO,prismgen-tension,<proto>,<board>,<nch>,<rate_hz>,<fw>*HH   banner after reset
    #OK,<COMMAND>*HH  /  #ERR,<COMMAND>,<reason>*HH    command replies
seq: 0..65535, wraps; ms: the board's millis(), 0..2^32-1, wraps; c_i: signed raw counts.
HH: two upper-case hex digits, XOR of every byte between the leading '$'/'#' and '*'.

Host -> board, one line each, LF-terminated: START, STOP, RATE <hz>, INFO.
"""

from __future__ import annotations

from dataclasses import dataclass

PROTOCOL_VERSION = 1
SEQ_MOD = 1 << 16
MS_MOD = 1 << 32


class LineError(ValueError):
    """A line that is not a valid protocol line (bad framing, checksum or fields)."""


def checksum(payload: str) -> int:
    c = 0
    for ch in payload.encode("ascii", "replace"):
        c ^= ch
    return c


def frame(lead: str, payload: str) -> bytes:
    return f"{lead}{payload}*{checksum(payload):02X}\r\n".encode("ascii")


def sample_line(board: int, seq: int, ms: int, counts: list[int]) -> bytes:
    fields = ["T", str(board), str(seq % SEQ_MOD), str(ms % MS_MOD)] + [str(int(c)) for c in counts]
    return frame("$", ",".join(fields))


def banner_line(board: int, channels: int, rate_hz: float, firmware: str = "1.0") -> bytes:
    return frame(
        "#", f"HELLO,prismgen-tension,{PROTOCOL_VERSION},{board},{channels},{rate_hz:g},{firmware}"
    )


def reply_line(command: str, ok: bool = True, reason: str = "") -> bytes:
    return frame("#", f"OK,{command}" if ok else f"ERR,{command},{reason}")


@dataclass(frozen=True)
class Sample:
    board: int
    seq: int
    ms: int
    counts: tuple[int, ...]


@dataclass(frozen=True)
class Banner:
    protocol: int
    board: int
    channels: int
    rate_hz: float
    firmware: str


@dataclass(frozen=True)
class Reply:
    ok: bool
    command: str
    reason: str = ""


def parse_line(raw: bytes | str) -> Sample | Banner | Reply:
    """Parse one line (with or without its line ending). Raises LineError."""
    if isinstance(raw, bytes):
        try:
            line = raw.decode("ascii")
        except UnicodeDecodeError:
            raise LineError("non-ASCII bytes") from None
    else:
        line = raw
    line = line.strip("\r\n")
    if len(line) < 4 or line[0] not in "$#":
        raise LineError(f"does not start with $ or #: {line[:40]!r}")
    star = line.rfind("*")
    if star < 0 or len(line) - star != 3:
        raise LineError(f"no *HH checksum: {line[:40]!r}")
    payload, given = line[1:star], line[star + 1 :]
    try:
        want = int(given, 16)
    except ValueError:
        raise LineError(f"checksum {given!r} is not hex") from None
    if checksum(payload) != want:
        raise LineError(f"checksum mismatch (line says {given}, computed {checksum(payload):02X})")
    parts = payload.split(",")
    try:
        if line[0] == "$":
            if parts[0] != "T" or len(parts) < 5:
                raise LineError(f"unknown sample type {parts[0]!r}")
            board, seq, ms = int(parts[1]), int(parts[2]), int(parts[3])
            counts = tuple(int(p) for p in parts[4:])
            if not (0 <= seq < SEQ_MOD and 0 <= ms < MS_MOD):
                raise LineError("sequence or ms out of range")
            return Sample(board, seq, ms, counts)
        kind = parts[0]
        if kind == "HELLO":
            if len(parts) != 7 or parts[1] != "prismgen-tension":
                raise LineError(f"unknown banner {payload!r}")
            return Banner(int(parts[2]), int(parts[3]), int(parts[4]), float(parts[5]), parts[6])
        if kind == "OK" and len(parts) == 2:
            return Reply(True, parts[1])
        if kind == "ERR" and len(parts) >= 2:
            return Reply(False, parts[1], ",".join(parts[2:]))
    except ValueError as exc:
        raise LineError(f"bad field: {exc}") from None
    raise LineError(f"unknown message {payload[:40]!r}")


class Unwrapper:
    """Turns a wrapping counter into a monotonically increasing one."""

    def __init__(self, modulus: int, start_at_raw: bool = False) -> None:
        self.modulus = modulus
        self.start_at_raw = start_at_raw  # first value = raw (a clock) instead of +1
        self.last_raw: int | None = None
        self.value = -1

    def reset(self) -> None:
        """The board restarted its counter: keep increasing from where we are."""
        self.last_raw = None

    def update(self, raw: int) -> tuple[int, int]:
        """(unwrapped value, number of skipped values since the previous one)."""
        if self.last_raw is None:
            self.value = max(self.value + 1, raw) if self.start_at_raw else self.value + 1
            skipped = 0
        else:
            step = (raw - self.last_raw) % self.modulus
            self.value += step
            skipped = max(0, step - 1)
        self.last_raw = raw
        return self.value, skipped
