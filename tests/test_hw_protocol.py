"""Pure pieces of the hardware layer: framing, line protocol, tables, calibration, config."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from prismgen.hardware import lineproto as lp
from prismgen.hardware import protocol2 as p2
from prismgen.hardware import registry
from prismgen.hardware.calibration import Calibration, ChannelCalibration, fit_gain, fit_line
from prismgen.hardware.config import load_rig_config, rig_config_from_dict
from prismgen.hardware.control_tables import CONTROL_TABLES, decode, encode, to_signed, to_unsigned
from prismgen.hardware.errors import BackendNotFoundError, HardwareConfigError
from prismgen.hardware.interfaces import SpoolTransmission

ROOT = Path(__file__).resolve().parents[1]
RIG = ROOT / "hardware" / "paper_rig.yaml"


def test_crc_matches_the_sdk():
    sdk = pytest.importorskip("dynamixel_sdk")
    ph = sdk.PacketHandler(2.0)
    data = os.urandom(300)
    assert p2.crc16(data) == ph.updateCRC(0, list(data), len(data))


def test_stuffing_round_trip_and_parser():
    params = bytes([0x54, 0x02, 0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFF, 0xFD, 0xFD])
    pkt = p2.build_packet(7, p2.INST_WRITE, params)
    assert pkt.count(b"\xff\xff\xfd\xfd") == 2  # both FF FF FD got a stuffing byte
    assert p2.unstuff(p2.stuff(params)) == params
    parser = p2.PacketParser()
    # noise before, and the packet split in two reads
    assert parser.feed(b"\x00\x12\xff" + pkt[:5]) == []
    (got,) = parser.feed(pkt[5:])
    assert got == (7, p2.INST_WRITE, params, True)
    bad = bytearray(pkt)
    bad[-1] ^= 1
    assert parser.feed(bytes(bad))[0][3] is False


def test_control_tables_from_the_emanual():
    old = CONTROL_TABLES[54024]
    assert old.model_name == "H54-200-S500-R"
    assert [
        old[n].address
        for n in (
            "torque_enable",
            "goal_position",
            "present_position",
            "present_current",
            "operating_mode",
        )
    ] == [562, 596, 611, 621, 11]
    assert old.pulses_per_rev / 2 == pytest.approx(250961.5)
    for model in (54025, 2020):
        t = CONTROL_TABLES[model]
        assert [
            t[n].address
            for n in (
                "torque_enable",
                "goal_position",
                "present_position",
                "present_current",
                "hardware_error_status",
            )
        ] == [512, 564, 580, 574, 518]
        assert t.pulses_per_rev == 1003846
    assert CONTROL_TABLES[2020].model_name == "PH54-200-S500-R"


def test_signed_four_byte_conversion():
    f = CONTROL_TABLES[54024]["present_position"]
    assert to_signed(0xFFFFFFFF, 4) == -1
    assert to_signed(0x80000000, 4) == -(2**31)
    assert decode(f, [0xFF, 0xFF, 0xFD, 0xFF]) == -131073
    assert encode(f, -131073) == [0xFF, 0xFF, 0xFD, 0xFF]
    assert decode(f, encode(f, 2**31 - 1)) == 2**31 - 1
    with pytest.raises(ValueError):
        to_unsigned(2**32, 4)


def test_line_protocol_round_trip_and_checksum():
    line = lp.sample_line(3, 65535, 2**32 - 1, [1, -2, 300000])
    assert line.endswith(b"\r\n")
    s = lp.parse_line(line)
    assert s == lp.Sample(3, 65535, 2**32 - 1, (1, -2, 300000))
    b = lp.parse_line(lp.banner_line(1, 7, 80))
    assert (b.board, b.channels, b.rate_hz, b.protocol) == (1, 7, 80.0, 2)
    assert lp.parse_line(lp.reply_line("RATE", False, "too fast")) == lp.Reply(
        False, "RATE", "too fast"
    )
    corrupted = line.replace(b"300000", b"300001")
    with pytest.raises(lp.LineError, match="CRC mismatch"):
        lp.parse_line(corrupted)
    for junk in (b"", b"12,34*0000", b"$T,1,2*GGGG", b"\xff\xfe", b"#HELLO,x*0000", b"$T,1*00"):
        with pytest.raises(lp.LineError):
            lp.parse_line(junk)


def test_crc16_ccitt_check_value_and_digit_swaps():
    assert lp.crc16_ccitt(b"123456789") == 0x29B1  # the CRC-16/CCITT-FALSE check value
    # the example: XOR accepted 72801 read as 78201 (5.4 N at 1000 counts/N)
    line = lp.sample_line(1, 17, 123456, [72801, 8000, 8000])
    swapped = line.replace(b"72801", b"78201")
    assert swapped != line
    with pytest.raises(lp.LineError, match="CRC mismatch"):
        lp.parse_line(swapped)
    # every swap of two different characters in the payload is rejected
    payload_start, star = 1, line.rindex(b"*")
    tried = 0
    for i in range(payload_start, star):
        for j in range(i + 1, star):
            if line[i] == line[j]:
                continue
            b = bytearray(line)
            b[i], b[j] = b[j], b[i]
            tried += 1
            try:
                got = lp.parse_line(bytes(b))
            except lp.LineError:
                continue
            raise AssertionError(f"swap {i},{j} accepted: {bytes(b)!r} -> {got}")
    assert tried > 300


def test_unwrapper_counts_lost_samples_across_the_wrap():
    u = lp.Unwrapper(lp.SEQ_MOD)
    assert u.update(65534) == (0, 0)
    assert u.update(65535) == (1, 0)
    assert u.update(2) == (4, 2)  # 0 and 1 were lost
    u.reset()  # board restarted
    assert u.update(0) == (5, 0)


def test_calibration_fits(tmp_path):
    loads = [0.0, 10.0, 20.0, 50.0]
    counts = [8000 + 1234.5 * L + e for L, e in zip(loads, [3, -2, 1, -1], strict=True)]
    g, rms = fit_gain(loads, counts, offset=8000.0)
    assert g == pytest.approx(1 / 1234.5, rel=1e-3) and rms < 0.01
    off, g2, rms2 = fit_line(loads, counts)
    assert off == pytest.approx(8000, abs=5) and g2 == pytest.approx(1 / 1234.5, rel=1e-3)
    cal = Calibration({"a1": ChannelCalibration()})
    cal.tare({"a1": 8000.0})
    cal.fit("a1", loads, counts)
    path = cal.save(tmp_path / "cal.yaml")
    back = Calibration.load(path)
    assert back.channels["a1"].tension(8000 + 1234.5 * 30) == pytest.approx(30, abs=0.01)
    with pytest.raises(HardwareConfigError):
        fit_gain([10.0], [8000.0], 8000.0)


def test_shipped_rig_config_and_errors():
    cfg = load_rig_config(RIG)
    assert cfg.active_wires == ("a1", "a2", "a3")
    assert cfg.sensor_wires == ("a1", "a2", "a3", "p1", "p2", "p3", "s")
    assert cfg.motors.baudrate == 57600
    assert cfg.sensors.calibration.exists() and cfg.topology.exists()
    Calibration.load(cfg.sensors.calibration)
    with pytest.raises(HardwareConfigError, match="spool_radius_m"):
        rig_config_from_dict({"motors": {"wires": {"a1": 1}}, "sensors": {"channels": {"a1": 0}}})
    with pytest.raises(HardwareConfigError, match="no tension sensor channel"):
        rig_config_from_dict(
            {
                "transmission": {"spool_radius_m": 0.02},
                "motors": {"wires": {"a1": 1}},
                "sensors": {"channels": {"p1": 0}},
            }
        )
    with pytest.raises(HardwareConfigError, match="unknown key .bogus."):
        rig_config_from_dict(
            {
                "transmission": {"spool_radius_m": 0.02},
                "motors": {"wires": {"a1": 1}, "bogus": 1},
                "sensors": {"channels": {"a1": 0}},
            }
        )


def test_backends_by_name():
    from prismgen.hardware.dynamixel import DynamixelBus
    from prismgen.hardware.sensors import SerialTensionSensors

    assert registry.motor_backend("dynamixel") is DynamixelBus
    assert registry.sensor_backend("serial") is SerialTensionSensors
    with pytest.raises(BackendNotFoundError, match="available: dynamixel"):
        registry.motor_backend("nope")


def test_transmission():
    t = SpoolTransmission(0.02, {"a1": 1.5}, {"a1": -1})
    assert t.length("a1", 1.0) == pytest.approx(1.52)
    assert t.angle("a1", t.length("a1", -0.7)) == pytest.approx(-0.7)
    with pytest.raises(ValueError):
        SpoolTransmission(0.0)


def test_firmware_crc_matches_the_host(tmp_path):
    """The sketch's crc16_ccitt, compiled for this machine, agrees with lineproto's."""
    import re
    import shutil
    import subprocess

    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    ino = Path(__file__).resolve().parents[1] / "hardware/firmware/prismgen_tension"
    text = (ino / "prismgen_tension.ino").read_text()
    fn = re.search(r"static uint16_t crc16_ccitt\(const char \*p\) \{.*?\n\}\n", text, re.S)
    assert fn, "crc16_ccitt not found in the sketch"
    payloads = ["123456789", "T,1,17,123456,72801,8000,8000", "HELLO,prismgen-tension,2,1,7,80,2.0"]
    src = tmp_path / "crc.c"
    src.write_text(
        "#include <stdint.h>\n#include <stdio.h>\n"
        + fn.group(0)
        + "int main(int argc, char **argv) {\n"
        + '  for (int i = 1; i < argc; ++i) printf("%04X\\n", crc16_ccitt(argv[i]));\n'
        + "  return 0;\n}\n"
    )
    exe = tmp_path / "crc"
    subprocess.run([cc, "-O1", "-o", str(exe), str(src)], check=True, capture_output=True)
    out = subprocess.run([str(exe), *payloads], check=True, capture_output=True, text=True)
    assert out.stdout.split() == [f"{lp.checksum(p):04X}" for p in payloads]
    # and the framing the sketch prints: "*%04X\r\n"
    assert '"*%04X\\r\\n"' in text
    assert lp.frame("$", payloads[1]).endswith(f"*{lp.checksum(payloads[1]):04X}\r\n".encode())
