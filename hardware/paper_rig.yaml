# The rig of Yeshmukhametov & Koganezawa (Robotics 2023, 12, 56), Section 2:
# three Dynamixel PRO H54-200-S500-R servos wind the active wires a1 a2 a3; seven
# Flintec Y1 load cells (one per wire) are read by an Arduino Uno that streams samples
# over USB serial (protocol: docs/hardware.md). SI units: m, rad, N, A, s.
name: paper_rig
topology: ../topologies/paper_triangular_2stage.yaml

transmission:
  # PLACEHOLDER: the paper gives no spool size. 20 mm is a plausible winch radius;
  # replace it with the lab's measured value (effective radius at the wire's centre).
  spool_radius_m: 0.02

motors:
  backend: dynamixel           # entry point in group prismgen.motor_backends
  port: /dev/ttyUSB0           # U2D2 / USB-RS485 adapter
  baudrate: 57600              # the servos' factory default (Baud Rate register = 1)
  protocol: 2.0
  latency_ms: 16               # FTDI latency timer; raise it on a busy PC or a hub
  status_retries: 1            # a single missing/corrupt status packet is retried (logged)
  operating_mode: extended_position   # multi-turn: a spool turns more than +-180 deg
  move_velocity_rad_s: 1.0     # speed limit of position moves
  torque_off_on_close: true
  wires:                       # wire -> servo id; direction +1: positive angle shortens it
    a1: {id: 1, direction: 1}
    a2: {id: 2, direction: 1}
    a3: {id: 3, direction: 1}

sensors:
  backend: serial              # entry point in group prismgen.sensor_backends
  port: /dev/ttyACM0           # Arduino Uno
  baudrate: 115200
  board_id: 1
  rate_hz: 80                  # HX711 at 80 SPS (RATE pin high)
  channels: {a1: 0, a2: 1, a3: 2, p1: 3, p2: 4, p3: 5, s: 6}
  calibration: tension_calibration.yaml
  timeout_s: 0.5
  reset_wait_s: 3.0            # the Uno's bootloader runs ~1.6 s after the open resets it
  max_bad_lines: 5

limits:
  tension_max_n: 250           # Flintec Y1 capacity is higher; this protects the wires
  tension_min_n: 5             # an active wire below this is slack: stop
  current_max_a: 6.0           # H54-200 continuous current is 9.3 A
  position_min_rad: -40.0      # +-40 rad of spool = +-0.8 m of wire at r = 0.02 m
  position_max_rad: 40.0
  sensor_timeout_s: 0.5

control:
  rate_hz: 20                  # trajectory runner cycle rate
  gain_rad_per_n: 0.01         # used only without a model Jacobian
  max_step_rad: 0.5            # largest motor step per controller step
  max_travel_rad: 5.0          # anti-windup: no wire moves further from where a run started
  stall_steps: 8               # stop ("cannot track") after this many steps without progress
  tolerance_n: 1.0
  relax: 0.7
  samples_per_step: 4
  settle_position_rad: 0.002
  settle_timeout_s: 10.0
  max_iterations: 40
  posture_active_n: 65.0       # Table 1: s_a = 65 N
  posture_tolerance_n: 1.0
  posture_pairs: {a1: p1, a2: p2, a3: p3}   # same top-plate node (n22, n21, n23)

# How the model (hw tension --ik, the simulated rig) actuates the wires: the actives are
# held at their lengths by the servos; the passives are springs with the topology's
# stiffness (1800 N/m) and the rest length at which each carries its nominal 90 N at the
# nominal posture. Per wire: passives: {p1: {stiffness_n_per_m: ..., rest_length_m: ...}}.
actuation:
  passive_law: spring

# Wire lengths at motor angle 0, written by 'prismgen hw calibrate posture'. Absent:
# taken from the model's default equilibrium (a1 = a2 = a3 = 65 N).
# zero_lengths_m: {a1: 1.6727, a2: 1.6727, a3: 1.6727}

emulator:                      # used by --emulate only
  model_number: 54024          # H54-200-S500-R
  noise_n: 0.2                 # sensor noise, N (1 sigma)
  motor_velocity_rad_s: 6.0
  sensor_reset_delay_s: 0.3
  counts_per_n: 1000.0
  offset_counts: 8000
  seed: 1
