"""Opening a whole rig from its configuration, on hardware or on the emulators.

    with open_rig(load_rig_config("hardware/paper_rig.yaml"), emulate=True) as rig:
        rig.bus.read_states(); rig.sensors.latest()

With emulate=True the Dynamixel and sensor-board emulators start on pseudo-terminals,
the simulated rig couples them through the statics model, and the real backends
(dynamixel_sdk, pyserial) are opened on the pty paths.
"""

from __future__ import annotations

import copy
import logging
from dataclasses import dataclass, field

import numpy as np

from prismgen.hardware import registry
from prismgen.hardware.calibration import Calibration, ChannelCalibration
from prismgen.hardware.config import RigConfig
from prismgen.hardware.control import TensionController
from prismgen.hardware.emulators import DynamixelEmulator, SensorBoardEmulator, ServoSpec
from prismgen.hardware.errors import HardwareConfigError
from prismgen.hardware.interfaces import MotorBus, SpoolTransmission, TensionSensorArray
from prismgen.hardware.simrig import SimulatedRig, SolverTensionModel

log = logging.getLogger(__name__)

EMULATOR_LATENCY_MS = 150.0  # generous: the emulator shares a possibly loaded machine


@dataclass
class Rig:
    config: RigConfig
    bus: MotorBus
    sensors: TensionSensorArray
    transmission: SpoolTransmission
    simulated: object | None = None
    model: object | None = None
    emulators: list = field(default_factory=list)

    def controller(self, jacobian: bool | None = None, log_to=None):
        """A TensionController for this rig (model Jacobian if configured and available)."""

        use = self.config.control.use_model_jacobian if jacobian is None else jacobian
        J = self.tension_jacobian() if use else None
        sim = self.simulated
        hook = sim.wait_fresh if sim is not None else None
        return TensionController(
            self.bus,
            self.sensors,
            self.config.control,
            self.config.limits,
            J,
            log_to=log_to,
            fresh_hook=hook,
            health_hook=sim.check if sim is not None else None,
        )

    def tension_jacobian(self) -> np.ndarray | None:
        """d(active tension)/d(motor angle) in N/rad from the statics model, if known."""
        if self.model is None or not hasattr(self.model, "tension_jacobian"):
            return None
        if self.simulated is not None:
            self.simulated.wait_fresh()
        states = self.bus.read_states()
        lengths = {w: self.transmission.length(w, s.position_rad) for w, s in states.items()}
        dT_dL = self.model.tension_jacobian(lengths)
        r = self.transmission.radius_m
        dirs = np.array([self.transmission.direction.get(w, 1) for w in self.bus.wires], float)
        return -dT_dL * r * dirs[np.newaxis, :]

    def close(self) -> None:
        try:
            self.sensors.close()
        finally:
            try:
                self.bus.close()
            finally:
                for emu in self.emulators:
                    emu.stop()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def tension_model(config: RigConfig) -> SolverTensionModel | None:
    """The rig model that turns wire tensions into a posture: the solver on the config's
    topology, or None when the config names none."""
    if config.topology is None:
        return None
    return SolverTensionModel(
        str(config.topology), active=config.active_wires, actuation=config.actuation
    )


def start_emulators(config: RigConfig, model, started: list | None = None):
    """Start the servo and sensor-board emulators and the simulated rig for `config`.

    Returns ([board, simulated rig, servo bus], transmission); clients open `.port` of
    the board and the servo bus. `started` (a list) collects what is running, so a
    caller can stop it if a later step fails.
    """

    started = [] if started is None else started
    wires = config.motors.motor_wires
    zero = dict(config.zero_lengths_m) or model.initial_lengths()
    dirs = {w.wire: w.direction for w in wires}
    transmission = SpoolTransmission(config.spool_radius_m, zero, dirs)
    e = config.emulator
    channels = config.sensors.channels
    dxl = DynamixelEmulator([ServoSpec(w.motor_id, e.model_number) for w in wires])
    for w in wires:
        s = dxl.servo(w.motor_id)
        vl = s.table["velocity_limit"]
        s._put("velocity_limit", vl.from_si(e.motor_velocity_rad_s))
    nch = max(channels.values()) + 1
    board = SensorBoardEmulator(
        channels=nch,
        board_id=config.sensors.board_id,
        offsets=[float(e.offset_counts)] * nch,
        counts_per_n=e.counts_per_n,
        noise_n=e.noise_n,
        reset_delay_s=e.sensor_reset_delay_s,
        seed=e.seed,
    )
    sim = SimulatedRig(
        model, transmission, {w.wire: w.motor_id for w in wires}, channels, dxl, board
    )
    for emu in (dxl, sim, board):
        emu.start()
        started.append(emu)
    return [board, sim, dxl], transmission


def open_rig(
    config: RigConfig, emulate: bool = False, model=None, calibration: Calibration | None = None
) -> Rig:
    """Open motors and sensors (and, with emulate, the emulators first)."""
    emulators = []
    sim = None
    mcfg = copy.deepcopy(config.motors)
    scfg = copy.deepcopy(config.sensors)
    dirs = {w.wire: w.direction for w in config.motors.motor_wires}
    try:
        if emulate:
            if model is None:
                model = tension_model(config)
                if model is None:
                    raise HardwareConfigError("--emulate needs 'topology:' in the rig config")
            emulators, transmission = start_emulators(config, model, emulators)
            board, sim, dxl = emulators
            e = config.emulator
            mcfg.port = dxl.port
            mcfg.latency_ms = max(mcfg.latency_ms, EMULATOR_LATENCY_MS)
            mcfg.move_velocity_rad_s = e.motor_velocity_rad_s
            scfg.port = board.port
            if calibration is None:
                calibration = Calibration(
                    {
                        w: ChannelCalibration(
                            float(e.offset_counts), 1.0 / e.counts_per_n, note="emulator truth"
                        )
                        for w in scfg.channels
                    },
                    scfg.board_id,
                    comment="emulated board",
                )
        else:
            if model is None and not config.zero_lengths_m:
                model = tension_model(config)
            zero = dict(config.zero_lengths_m)
            if not zero and model is not None:
                log.warning(
                    "no zero_lengths_m in %s; taking motor zero = the model's default "
                    "equilibrium lengths (run 'prismgen hw calibrate posture')",
                    config.path,
                )
                zero = model.initial_lengths()
            transmission = SpoolTransmission(config.spool_radius_m, zero, dirs)

        bus_cls = registry.motor_backend(mcfg.backend)
        sen_cls = registry.sensor_backend(scfg.backend)
        bus = bus_cls.from_config(mcfg)
        sensors = (
            sen_cls.from_config(scfg, calibration=calibration)
            if calibration
            else sen_cls.from_config(scfg)
        )
        bus.open()
        try:
            sensors.open()
        except BaseException:
            bus.close()
            raise
    except BaseException:  # also Ctrl-C / SIGTERM while opening
        for emu in emulators:
            emu.stop()
        raise
    return Rig(config, bus, sensors, transmission, sim, model, emulators)
