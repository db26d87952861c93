"""Dynamixel Protocol 2.0 framing, written from the ROBOTIS protocol description.

Packet: FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAMS... | CRC_L CRC_H, where LEN counts
INST..CRC after byte stuffing. Stuffing: wherever FF FF FD occurs from INST onwards, an
extra FD follows it. CRC-16 (polynomial 0x8005, initial value 0, MSB first, no final
xor) is computed over the stuffed packet up to the CRC. Used by the servo emulator; the
host side uses dynamixel_sdk itself.
"""

from __future__ import annotations

HEADER = bytes([0xFF, 0xFF, 0xFD, 0x00])
BROADCAST_ID = 0xFE

INST_PING = 0x01
INST_READ = 0x02
INST_WRITE = 0x03
INST_REBOOT = 0x08
INST_STATUS = 0x55
INST_SYNC_READ = 0x82
INST_SYNC_WRITE = 0x83
INST_BULK_READ = 0x92

ERR_RESULT_FAIL = 1
ERR_INSTRUCTION = 2
ERR_CRC = 3
ERR_DATA_RANGE = 4
ERR_DATA_LENGTH = 5
ERR_DATA_LIMIT = 6
ERR_ACCESS = 7
ERR_ALERT = 0x80


def _make_table() -> list[int]:
    table = []
    for byte in range(256):
        crc = byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x8005) if crc & 0x8000 else (crc << 1)
            crc &= 0xFFFF
        table.append(crc)
    return table


_TABLE = _make_table()


def crc16(data: bytes | bytearray, crc: int = 0) -> int:
    for b in data:
        crc = ((crc << 8) ^ _TABLE[((crc >> 8) ^ b) & 0xFF]) & 0xFFFF
    return crc


def stuff(body: bytes) -> bytes:
    """Insert FD after every FF FF FD in `body` (INST..PARAMS, without the header)."""
    out = bytearray()
    for b in body:
        out.append(b)
        if b == 0xFD and len(out) >= 3 and out[-3] == 0xFF and out[-2] == 0xFF:
            # Only count bytes that are not themselves stuffing: the check above looks
            # at the output, so "FF FF FD FD" is emitted once per original FD.
            out.append(0xFD)
    return bytes(out)


def unstuff(body: bytes) -> bytes:
    out = bytearray()
    i = 0
    while i < len(body):
        b = body[i]
        out.append(b)
        if (
            b == 0xFD
            and len(out) >= 3
            and out[-3] == 0xFF
            and out[-2] == 0xFF
            and i + 1 < len(body)
            and body[i + 1] == 0xFD
        ):
            i += 1  # skip the stuffing byte
        i += 1
    return bytes(out)


def build_packet(dxl_id: int, instruction: int, params: bytes = b"") -> bytes:
    """A complete packet; for a status packet pass INST_STATUS and params = ERR + data."""
    # The two length bytes precede INST; the FF FF FD rule also looks across them in
    # principle, but a length byte pair of FF FF would mean a >64 KiB packet.
    body = stuff(bytes([instruction]) + bytes(params))
    length = len(body) + 2
    pkt = HEADER + bytes([dxl_id, length & 0xFF, length >> 8]) + body
    crc = crc16(pkt)
    return pkt + bytes([crc & 0xFF, crc >> 8])


def status_packet(dxl_id: int, error: int, data: bytes = b"") -> bytes:
    return build_packet(dxl_id, INST_STATUS, bytes([error]) + bytes(data))


class PacketParser:
    """Incremental parser: feed bytes, get (id, instruction, params, crc_ok) tuples."""

    def __init__(self) -> None:
        self.buf = bytearray()

    def feed(self, data: bytes) -> list[tuple[int, int, bytes, bool]]:
        self.buf.extend(data)
        out = []
        while True:
            start = self.buf.find(HEADER[:3])
            if start < 0:
                # keep a possible partial header at the end
                del self.buf[: max(0, len(self.buf) - 2)]
                return out
            if start:
                del self.buf[:start]
            if len(self.buf) < 7:
                return out
            if self.buf[3] != 0x00:
                del self.buf[:1]
                continue
            length = self.buf[5] | (self.buf[6] << 8)
            total = 7 + length
            if length < 3 or length > 1024:
                del self.buf[:1]
                continue
            if len(self.buf) < total:
                return out
            pkt = bytes(self.buf[:total])
            del self.buf[:total]
            crc_ok = crc16(pkt[:-2]) == (pkt[-2] | (pkt[-1] << 8))
            body = unstuff(pkt[7:-2])
            out.append((pkt[4], body[0], body[1:], crc_ok))
