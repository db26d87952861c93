"""The tension-sensor board's serial line protocol (documented in docs/hardware.md).

Board -> host, one ASCII line each, terminated by CR LF (LF alone is accepted):
    $T,<board>,<seq>,<ms>,<c0>,<c1>,...,<cN-1>*CCCC      a sample
    #HELLO,prismgen-tension,<proto>,<board>,<nch>,<rate_hz>,<fw>*CCCC   banner after reset
    #OK,<COMMAND>*CCCC  /  #ERR,<COMMAND>,<reason>*CCCC    command replies
seq: 0..65535, wraps; ms: the board's millis(), 0..2^32-1, wraps; c_i: signed raw counts.
CCCC: four upper-case hex digits, the CRC-16/CCITT-FALSE (polynomial 0x1021, initial
value 0xFFFF, no reflection, no final XOR; check value 0x29B1 for "123456789") of every
byte between the leading '$'/'#' and '*'. Unlike the XOR of protocol 1 it detects every
swap of two characters (digits in a count) within a line: e(x) = D(x) x^k (x^d + 1) is
not a multiple of the generator for any d below its period 32767.

Host -> board, one line each, LF-terminated: START, STOP, RATE <hz>, INFO.
"""

from __future__ import annotations

from dataclasses import dataclass

PROTOCOL_VERSION = 2  # 1 had an XOR checksum
SEQ_MOD = 1 << 16
MS_MOD = 1 << 32


class LineError(ValueError):
    """A line that is not a valid protocol line (bad framing, checksum or fields)."""


CRC_DIGITS = 4


def _crc_table() -> tuple[int, ...]:
    table = []
    for byte in range(256):
        c = byte << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x1021) if c & 0x8000 else c << 1
        table.append(c & 0xFFFF)
    return tuple(table)


_CRC_TABLE = _crc_table()


def crc16_ccitt(data: bytes, crc: int = 0xFFFF) -> int:
    """CRC-16/CCITT-FALSE of `data`."""
    for b in data:
        crc = ((crc << 8) & 0xFFFF) ^ _CRC_TABLE[((crc >> 8) ^ b) & 0xFF]
    return crc


def checksum(payload: str) -> int:
    return crc16_ccitt(payload.encode("ascii", "replace"))


def frame(lead: str, payload: str) -> bytes:
    return f"{lead}{payload}*{checksum(payload):04X}\r\n".encode("ascii")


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
    if star < 0 or len(line) - star != 1 + CRC_DIGITS:
        raise LineError(f"no *CCCC checksum: {line[:40]!r}")
    payload, given = line[1:star], line[star + 1 :]
    try:
        want = int(given, 16)
    except ValueError:
        raise LineError(f"checksum {given!r} is not hex") from None
    if checksum(payload) != want:
        raise LineError(f"CRC mismatch (line says {given}, computed {checksum(payload):04X})")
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
