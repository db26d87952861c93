"""The serial tension-sensor backend through real pyserial against the board emulator."""

from __future__ import annotations

import os

import pytest

pytest.importorskip("serial")

from prismgen.hardware.calibration import Calibration, ChannelCalibration  # noqa: E402
from prismgen.hardware.config import SensorConfig  # noqa: E402
from prismgen.hardware.emulators import SensorBoardEmulator  # noqa: E402
from prismgen.hardware.errors import SensorDisconnected, SensorError, SensorTimeout  # noqa: E402
from prismgen.hardware.sensors import SerialTensionSensors  # noqa: E402

WIRES = ["a1", "a2", "a3", "p1", "p2", "p3", "s"]
CHANNELS = {w: i for i, w in enumerate(WIRES)}
TRUE = [65.0, 66.0, 67.0, 90.0, 91.0, 92.0, 120.0]


def nominal_cal():
    return Calibration({w: ChannelCalibration(8000.0, 0.001) for w in WIRES})


def board(**kw):
    kw.setdefault("source", lambda: TRUE)
    kw.setdefault("reset_delay_s", 0.1)
    return SensorBoardEmulator(**kw).start()


def sensors(emu, **kw):
    cfg = SensorConfig(
        port=emu.port,
        channels=CHANNELS,
        rate_hz=kw.pop("rate_hz", 100),
        reset_wait_s=kw.pop("reset_wait_s", 2.0),
        **kw,
    )
    return SerialTensionSensors(cfg, calibration=nominal_cal())


@pytest.fixture
def pair():
    emu = board()
    s = sensors(emu)
    s.open()
    yield emu, s
    s.close()
    emu.stop()


def test_reset_on_open_banner_then_samples(pair):
    emu, s = pair
    assert s.banner.channels == 7 and s.banner.board == 1
    sample = s.latest(max_age_s=1.0)
    assert sample.tensions_n["a3"] == pytest.approx(67.0)
    assert sample.raw["s"] == 8000 + 120000
    # the host set the rate and started the stream
    assert emu.commands_received[:2] == ["RATE 100", "START"]
    nxt = s.wait_for_sample(sample.seq, 1.0)
    assert nxt.seq == sample.seq + 1 and nxt.board_ms >= sample.board_ms


def test_board_without_reset_partial_first_line():
    emu = board(reset_on_open=False, streaming=True, default_rate_hz=50)
    s = sensors(emu)
    try:
        s.open()  # joins mid-line, gets no banner, asks with STOP + INFO
        assert s.partial_lines >= 1
        assert "INFO" in emu.commands_received
        assert s.bad_lines == 0
        assert s.latest(max_age_s=1.0).tensions_n["a1"] == pytest.approx(65.0)
    finally:
        s.close()
        emu.stop()


def test_garbage_corrupt_and_dropped_lines_are_counted(pair):
    emu, s = pair
    first = s.latest().seq
    emu.inject_garbage_line()
    emu.corrupt_checksums(1)
    emu.drop_bytes(1)
    s.average(15)
    assert s.bad_lines == 3
    assert s.dropped_samples == 2  # the corrupted and the truncated sample
    assert s.latest().seq > first + 15


def test_many_bad_lines_are_a_fault(pair):
    emu, s = pair
    emu.corrupt_checksums(10)
    with pytest.raises(SensorError, match="consecutive bad lines"):
        s.average(20)


def test_silent_board_times_out(pair):
    emu, s = pair
    emu.go_silent()
    with pytest.raises(SensorTimeout, match="no new tension sample"):
        s.wait_for_sample(s.latest().seq + 2, 0.5)
    with pytest.raises(SensorTimeout, match="silent"):
        s.latest(max_age_s=0.2)
    emu.go_silent(False)
    assert s.latest(max_age_s=0.5, wait_s=2.0)


def test_disconnected_port(pair):
    emu, s = pair
    emu.disconnect()
    with pytest.raises(SensorDisconnected, match="unplugged"):
        s.wait_for_sample(s.latest().seq + 1000, 2.0)


def test_no_banner_is_a_clear_error():
    emu = board(reset_delay_s=30.0)  # never finishes "booting" within the wait
    s = sensors(emu, reset_wait_s=0.3)
    try:
        with pytest.raises(SensorError, match="no banner"):
            s.open()
    finally:
        emu.stop()


def test_wrong_board_id():
    emu = board(board_id=4)
    s = sensors(emu)
    try:
        with pytest.raises(SensorError, match="id 4, config expects 1"):
            s.open()
    finally:
        emu.stop()


def test_tare_and_gain_recover_the_board_truth():
    offsets = [8100.0 + 37 * i for i in range(7)]
    gains = [950.0 + 20 * i for i in range(7)]  # counts per N
    load = {"value": [0.0] * 7}
    emu = board(source=lambda: load["value"], offsets=offsets, counts_per_n=gains, noise_n=0.05)
    s = sensors(emu)
    try:
        s.open()
        s.tare(30)
        cal = s.calibration
        assert cal.channels["p2"].offset_counts == pytest.approx(offsets[4], abs=30)
        loads, counts = [10.0, 25.0, 50.0], []
        for L in loads:
            load["value"] = [L if i == 4 else 0.0 for i in range(7)]
            raw, _ = s.average(20, skip=10)
            counts.append(raw["p2"])
        ch = cal.fit("p2", loads, counts)
        assert 1.0 / ch.gain_n_per_count == pytest.approx(gains[4], rel=4e-3)
        assert ch.rms_residual_n < 0.1
        load["value"] = [0.0, 0, 0, 0, 40.0, 0, 0]
        _, ten = s.average(20, skip=10)
        assert ten["p2"] == pytest.approx(40.0, abs=0.1)
    finally:
        s.close()
        emu.stop()


@pytest.mark.rig
@pytest.mark.skipif(
    not os.environ.get("PRISMGEN_RIG_SENSOR_PORT"),
    reason="set PRISMGEN_RIG_SENSOR_PORT (and PRISMGEN_RIG_PORT) for the real board",
)
def test_real_sensor_board():
    cfg = SensorConfig(port=os.environ["PRISMGEN_RIG_SENSOR_PORT"], channels=CHANNELS, rate_hz=80)
    with SerialTensionSensors(cfg, calibration=nominal_cal()) as s:
        assert s.latest(max_age_s=0.5, wait_s=2.0).seq >= 0


class _LateSamples:
    """Samples already measured, received in a burst long after: a stand-in for a busy
    reader thread or full serial buffers. Board clock = host clock - 100 s."""

    def __init__(self, board_ms, arrival_s):
        from prismgen.hardware.interfaces import TensionSample

        self.samples = [
            TensionSample(i, ms, t, {}, {"a1": float(i)})
            for i, (ms, t) in enumerate(zip(board_ms, arrival_s, strict=True))
        ]
        self.received = 0

    def latest(self, max_age_s=None):
        return self.samples[self.received]

    def wait_for_sample(self, after_seq, timeout_s):
        self.received = after_seq + 1
        if self.received >= len(self.samples):
            raise SensorTimeout("no more")
        return self.samples[self.received]

    def recent_samples(self, n):
        return self.samples[: self.received + 1][-n:]


def test_measured_after_uses_the_board_clock_not_the_arrival_time():
    from prismgen.hardware.interfaces import TensionSensorArray

    # 12.5 ms period; samples 0-3 arrive 1 ms after they are measured, 4-9 in one burst
    # at host 100.120 s, then 1 ms late again
    board_ms = [12.5 * i for i in range(16)]
    arrival = [100.0 + ms / 1000 + 0.001 for ms in board_ms]
    for i in range(4, 10):
        arrival[i] = 100.120
    fake = _LateSamples([int(ms) for ms in board_ms], arrival)
    fake.received = 3
    # the motors settle at host 100.080 s: samples 4-6 (board 50-75 ms) were measured
    # before it although they arrive after it; sample 7 (87 ms) is the first after
    got = TensionSensorArray.wait_for_sample_measured_after(fake, 100.080, 1.0)
    assert got.seq == 7
    # the offset estimate is the least delayed arrival (1 ms): sample 7 counts as measured
    # at host 100.088 s, so a later settle time needs sample 8
    fake.received = 3
    assert TensionSensorArray.wait_for_sample_measured_after(fake, 100.0885, 1.0).seq == 8
