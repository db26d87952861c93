"""The dynamixel backend through the real dynamixel_sdk against the Protocol 2.0 emulator."""

from __future__ import annotations

import os
import time

import pytest

pytest.importorskip("dynamixel_sdk")
pytest.importorskip("serial")

from prismgen.hardware.config import MotorConfig, MotorWire  # noqa: E402
from prismgen.hardware.dynamixel import DynamixelBus  # noqa: E402
from prismgen.hardware.emulators import DynamixelEmulator, ServoSpec  # noqa: E402
from prismgen.hardware.emulators.dynamixel import (  # noqa: E402
    VELOCITY_WINDOW_S,
    EmulatedServo,
)
from prismgen.hardware.errors import (  # noqa: E402
    MotorCommError,
    MotorDeviceError,
    MotorHardwareError,
    UnknownModelError,
)

# Generous latency allowance: the emulator shares a possibly loaded 2-core machine.
LATENCY_MS = 150.0
WIRES = [MotorWire("a1", 1), MotorWire("a2", 2), MotorWire("a3", 3)]


def make(models=(54024, 54024, 54024), velocity=40.0, mode="extended_position"):
    emu = DynamixelEmulator([ServoSpec(w.motor_id, m) for w, m in zip(WIRES, models, strict=True)])
    emu.start()
    cfg = MotorConfig(
        port=emu.port,
        latency_ms=LATENCY_MS,
        wires={w.wire: w.motor_id for w in WIRES},
        move_velocity_rad_s=velocity,
        operating_mode=mode,
    )
    for s in emu.servos.values():
        s._put("velocity_limit", s.table["velocity_limit"].from_si(velocity))
    return emu, DynamixelBus(cfg)


@pytest.fixture
def rig():
    emu, bus = make()
    bus.open()
    yield emu, bus
    bus.close()
    emu.stop()


def wait_until_reached(bus, goals, timeout=10.0):
    deadline = time.monotonic() + timeout
    while True:
        states = bus.read_states()
        if all(abs(states[w].position_rad - g) < 1e-5 for w, g in goals.items()):
            return states
        assert time.monotonic() < deadline, f"motors did not reach {goals}: {states}"
        time.sleep(0.02)


def test_ping_reports_model_and_firmware(rig):
    emu, bus = rig
    infos = bus.ping()
    assert [(i.wire, i.motor_id, i.model_number, i.model_name, i.firmware) for i in infos] == [
        ("a1", 1, 54024, "H54-200-S500-R", 38),
        ("a2", 2, 54024, "H54-200-S500-R", 38),
        ("a3", 3, 54024, "H54-200-S500-R", 38),
    ]
    # open() configured the servos through WRITE
    assert all(s.get("operating_mode") == 4 for s in emu.servos.values())


def test_unknown_model_is_refused():
    emu, bus = make(models=(54024, 1020, 54024))  # 1020: an XM430, no table in prismgen
    try:
        with pytest.raises(UnknownModelError, match=r"motor a2 \(id 2\).*1020"):
            bus.open()
    finally:
        emu.stop()


def test_sync_write_read_negative_and_stuffed_round_trip(rig):
    emu, bus = rig
    bus.set_torque(True)
    rad = bus.tables["a1"].rad_per_pulse
    # -131073 pulses = bytes FF FF FD FF: the status packet needs byte stuffing
    stuffed = -131073 * rad
    goals = {"a1": -1.25, "a2": stuffed, "a3": 0.5}
    bus.write_goal_positions(goals)
    states = wait_until_reached(bus, goals)
    assert emu.servo(2).get("present_position") == -131073
    assert states["a2"].position_rad == pytest.approx(stuffed, abs=1e-9)
    assert states["a1"].position_rad == pytest.approx(-1.25, abs=rad)
    assert emu.servo(1).get("present_position") < 0
    time.sleep(VELOCITY_WINDOW_S)  # the measured velocity: the motion's, over its window
    assert all(s.velocity_rad_s == 0 for s in bus.read_states().values())


def test_motion_is_velocity_limited():
    emu, bus = make(velocity=2.0)
    try:
        bus.open()
        bus.set_torque(True)
        t0 = time.monotonic()
        bus.write_goal_positions({"a1": 1.0, "a2": 0.0, "a3": 0.0})
        first = bus.read_states()["a1"]
        elapsed = time.monotonic() - t0
        # never faster than 2 rad/s (plus one read's worth of slack)
        assert first.position_rad <= 2.0 * (elapsed + 0.05)
        # mid-move (0.5 s in all), a whole velocity window into it: 2 rad/s measured
        time.sleep(max(0.0, t0 + VELOCITY_WINDOW_S + 0.08 - time.monotonic()))
        mid = bus.read_states()["a1"]
        assert mid.position_rad < 1.0
        assert mid.velocity_rad_s == pytest.approx(2.0, rel=0.01)
        wait_until_reached(bus, {"a1": 1.0})
        assert time.monotonic() - t0 >= 0.45
    finally:
        bus.close()
        emu.stop()


def test_a_stepped_slow_motion_reads_its_own_velocity_not_the_bursts():
    """A goal stepped every 50 ms along a 0.05 rad/s ramp is reached each time in a burst
    at the 6 rad/s speed limit; Present Velocity reads 0.05 rad/s, whatever the phase and
    jitter of the reads (it read 6 rad/s in the bursts before)."""
    import random

    clock = [0.0]
    servo = EmulatedServo(ServoSpec(1), clock=lambda: clock[0])
    t = servo.table
    servo._put("move_velocity", t["move_velocity"].from_si(6.0))
    servo._put("torque_enable", 1)
    rng = random.Random(1)
    rate, period, readings = 0.05, 0.05, []
    for k in range(1, 61):
        clock[0] = k * period + rng.uniform(-0.004, 0.004)  # the controller's jitter
        servo.advance()  # as a WRITE does, up to now with the old goal
        servo._put("goal_position", int(round(rate * k * period / t.rad_per_pulse)))
        clock[0] += rng.uniform(0.0002, 0.03)  # a read, at any phase of the cycle
        servo.advance()
        v = t["present_velocity"].to_si(servo.get("present_velocity"))
        if clock[0] > VELOCITY_WINDOW_S + period:
            readings.append(v)
    assert min(readings) == pytest.approx(rate, rel=0.1)
    assert max(readings) == pytest.approx(rate, rel=0.1)
    assert sum(readings) / len(readings) == pytest.approx(rate, rel=0.02)


def test_newer_tables_and_device_errors():
    emu, bus = make(models=(2020, 2020, 2020), mode="position")
    try:
        bus.open()
        assert bus.ping()[0].model_name == "PH54-200-S500-R"
        bus.set_torque(True)
        bus.write_goal_positions({"a1": -0.75, "a2": 0.25, "a3": 0.0})
        states = wait_until_reached(bus, {"a1": -0.75, "a2": 0.25})
        assert emu.servo(1).get("present_position") == round(-0.75 / bus.tables["a1"].rad_per_pulse)
        assert states["a1"].current_a == 0.0
        # an EEPROM write with torque on: the servo answers with the access error
        with pytest.raises(MotorDeviceError, match=r"motor a3 \(id 3\).*not available"):
            bus._write("a3", "operating_mode", 3)
    finally:
        bus.close()
        emu.stop()


def test_bulk_read_through_the_sdk(rig):
    import dynamixel_sdk as sdk

    emu, bus = rig
    f = bus.tables["a1"]["present_position"]
    emu.servo(3)._pos = -5000.0
    group = sdk.GroupBulkRead(bus._port, bus._ph)
    for mid in (1, 3):
        assert group.addParam(mid, f.address, f.size)
    with bus._lock:
        assert group.txRxPacket() == sdk.COMM_SUCCESS
    raw = group.getData(3, f.address, f.size)
    assert raw == 2**32 - 5000  # the SDK hands back unsigned; DynamixelBus converts


@pytest.mark.parametrize(
    "fault, message",
    [
        ("corrupt_crc", r"motor a1 \(id 1\).*Incorrect status packet"),
        ("drop_bytes", r"motor a1 \(id 1\).*Incorrect status packet"),
        ("no_response", r"motor a2 \(id 2\).*There is no status packet"),
    ],
)
def test_packet_faults_name_the_motor(rig, fault, message):
    emu, bus = rig
    assert bus.config.status_retries == 1
    # one bad status packet is retried (logged, counted) and the read succeeds
    with emu.faults.lock:
        if fault == "no_response":
            emu.faults.motor_id = 2
        setattr(emu.faults, fault, 1)
    assert set(bus.read_states()) == {"a1", "a2", "a3"}
    assert bus.retries == 1
    # bad packets on the retry too (a sync read gets one packet per servo: 2 x 3) exceed
    # the one retry: a fault that names the motor
    with emu.faults.lock:
        if fault == "no_response":
            emu.faults.motor_id = 2
        setattr(emu.faults, fault, 6)
    with pytest.raises(MotorCommError, match=message):
        bus.read_states()
    assert bus.retries == 2
    emu.faults.clear()
    time.sleep(0.05)
    # the bus recovers
    assert set(bus.read_states()) == {"a1", "a2", "a3"}


def test_hardware_error_bit(rig):
    emu, bus = rig
    bus.set_torque(True)
    emu.inject_hardware_error(3, 0x20)
    with pytest.raises(MotorHardwareError, match=r"motor a3 \(id 3\).*0x20 \(overload\)") as info:
        bus.read_states()
    assert info.value.bits == 0x20
    assert emu.servo(3).get("torque_enable") == 0
    bus.reboot("a3")
    assert bus.read_states()["a3"].hardware_error == 0


def test_disconnected_port(rig):
    emu, bus = rig
    emu.disconnect()
    with pytest.raises(MotorCommError, match="unplugged"):
        bus.read_states()


def test_missing_port_is_a_clear_error():
    cfg = MotorConfig(
        port="/dev/does-not-exist-prismgen", wires={w.wire: w.motor_id for w in WIRES}
    )
    with pytest.raises(MotorCommError, match="cannot open motor port"):
        DynamixelBus(cfg).open()


@pytest.mark.rig
@pytest.mark.skipif(
    not os.environ.get("PRISMGEN_RIG_PORT"), reason="set PRISMGEN_RIG_PORT to a motor bus"
)
def test_real_rig_ping():
    cfg = MotorConfig(
        port=os.environ["PRISMGEN_RIG_PORT"], wires={w.wire: w.motor_id for w in WIRES}
    )
    with DynamixelBus(cfg) as bus:
        infos = bus.ping()
        assert {i.model_number for i in infos} <= {54024, 54025, 2020}
        states = bus.read_states()
        assert set(states) == {"a1", "a2", "a3"}
