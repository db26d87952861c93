"""`prismgen hw ping|read|tension|calibrate|run`: the rig, or its emulation with --emulate.

Everything a command is given - the rig config, every number, the target wires, the
trajectory, the output paths - is checked before any device opens. Exit codes: 0 done,
1 a tension target not reached, 2 bad input, 3 an IK posture the rig cannot hold,
4 a hardware fault or safety stop (torque was turned off; the message says if that failed).
"""

from __future__ import annotations

import argparse
import functools
import logging
import math
from pathlib import Path

from prismgen.cli.checks import integer
from prismgen.errors import EXIT_INFEASIBLE, EXIT_NOT_CONVERGED, PrismgenError
from prismgen.hardware.config import load_rig_config
from prismgen.hardware.control import (
    Trajectory,
    guarded,
    posture_calibration,
    run_trajectory,
    stop_signals,
)
from prismgen.hardware.rig import open_rig, tension_model
from prismgen.safeio import check_output_path

log = logging.getLogger(__name__)

MAX_SAMPLES = 100_000  # --samples: at 80 Hz this is 20 minutes of averaging
MAX_LOAD_N = 10_000.0  # --loads: a calibration weight above a tonne is a typo
MAX_TOLERANCE_N = 1000.0
MAX_POSITION_M = 100.0  # --ik X,Y,Z


class HwUsageError(PrismgenError):
    """A bad hw option value (exit 2)."""


class IKNotConverged(PrismgenError):
    """The rig model's IK found no posture for --ik (exit 1)."""

    exit_code = EXIT_NOT_CONVERGED


class InfeasibleTarget(PrismgenError):
    """The IK posture exists but the rig cannot hold it (exit 3)."""

    exit_code = EXIT_INFEASIBLE


def _number(text: str) -> float | None:
    text = text.strip()
    if not text or len(text) > 64 or "_" in text:
        return None
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def _tolerance(text: str) -> float:
    v = _number(text)
    if v is None or not 0 < v <= MAX_TOLERANCE_N:
        raise argparse.ArgumentTypeError(
            f"{text!r} must be a finite number > 0 and <= {MAX_TOLERANCE_N:g} N"
        )
    return v


_tolerance.__name__ = "tolerance"


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--config",
        required=True,
        metavar="FILE",
        help="rig YAML file: motors, sensors, limits, control, or a shipped rig's name "
        "(required; the paper's rig: paper_rig, the file hardware/paper_rig.yaml)",
    )
    p.add_argument(
        "--emulate",
        action="store_true",
        help="start the servo and sensor emulators and the simulated rig instead of the "
        "hardware (default: the real rig on the config's ports)",
    )


SAMPLES_HELP = (
    "tension samples averaged per reading, an integer in 1..{max} (at the sensors' "
    "sensors.rate_hz, 80 Hz on the paper rig) (default: {default})"
)


def configure_hw(hw: argparse.ArgumentParser) -> None:
    """The options of `prismgen hw`."""
    hw.description = (
        "Rig commands, on the real rig or its emulation (--emulate). Every input is checked "
        "before a device opens. Exit 0 done, 1 target not reached, 2 bad input, 3 a posture "
        "the rig cannot hold, 4 a hardware fault or safety stop (torque off)."
    )
    sub = hw.add_subparsers(dest="hw_command", metavar="HWCOMMAND")
    sub.required = True
    samples = integer(1, MAX_SAMPLES)

    p = sub.add_parser("ping", help="ping every motor: wire, id, model number, model, firmware")
    p.description = (
        "Ping every motor of the config and print its wire, id, model number, model and "
        "firmware version. Exit 0 all answered, 2 bad config, 4 a motor did not answer."
    )
    _common(p)
    p.set_defaults(func=cmd_ping)

    p = sub.add_parser("read", help="print motor states and wire tensions")
    p.description = (
        "Print every motor's position (rad), velocity (rad/s), current (A) and hardware "
        "error bits, and every wire's tension (N, the mean of --samples readings). Moves "
        "nothing. Exit 0 done, 2 bad input, 4 a hardware fault."
    )
    _common(p)
    p.add_argument(
        "--samples",
        type=samples,
        default=10,
        metavar="N",
        help=SAMPLES_HELP.format(max=MAX_SAMPLES, default=10),
    )
    p.set_defaults(func=cmd_read)

    p = sub.add_parser("tension", help="drive the motors until the active tensions reach targets")
    p.description = (
        "Drive the active wires' motors until their tensions are within --tolerance of the "
        "targets (given, or from the rig model's IK for a plate position), within the "
        "config's limits. Exit 0 reached, 1 not reached (or no IK posture), 2 bad input, "
        "3 the IK posture cannot be held, 4 a hardware fault or safety stop."
    )
    _common(p)
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument(
        "--target",
        action="append",
        metavar="WIRE=N",
        help="tension target of an active wire in N, within the config's limits.tension_min_n"
        "..tension_max_n, e.g. a1=70; repeatable, each wire once (this or --ik is required)",
    )
    g.add_argument(
        "--ik",
        metavar="X,Y,Z",
        help="plate position in m, each within +-100 m: targets from the rig model's IK "
        "(actives held at their lengths, passives as configured, springs) (this or --target "
        "is required)",
    )
    p.add_argument(
        "--tolerance",
        type=_tolerance,
        metavar="N",
        help=f"stop when every target is within this many N, a number in (0, "
        f"{MAX_TOLERANCE_N:g}] N (default: the config's control.tolerance_n, 1 N on the "
        "paper rig)",
    )
    p.set_defaults(func=cmd_tension)

    p = sub.add_parser("calibrate", help="sensor tare / gain, or the paper's posture calibration")
    p.description = (
        "tare: with the wires slack, store each sensor's mean raw counts as its zero; gain: "
        "fit one sensor's counts to known loads hung on it (--wire, --loads); posture: the "
        "paper's posture calibration (condition 2, Eq. 1's sums agree), which prints the wire "
        "lengths there and writes no file. tare and gain write the calibration file "
        "(--output, else the config's sensors.calibration; with --emulate only --output). "
        "Exit 0 done, 1 posture not reached, 2 bad input, 4 a hardware fault."
    )
    p.add_argument(
        "what",
        choices=("tare", "gain", "posture"),
        help="tare (zero offsets), gain (counts per N of one sensor) or posture",
    )
    _common(p)
    p.add_argument(
        "--samples",
        type=samples,
        default=50,
        metavar="N",
        help=SAMPLES_HELP.format(max=MAX_SAMPLES, default=50),
    )
    p.add_argument(
        "--wire",
        help="gain: the wire whose sensor is calibrated, e.g. p2 (required for gain; "
        "default: none)",
    )
    p.add_argument(
        "--loads",
        metavar="N,N,...",
        help=f"gain: the known loads hung on it in N, each in [0, {MAX_LOAD_N:g}] N, at least "
        "one positive, e.g. 0,49.03,98.07 (required for gain; default: none)",
    )
    p.add_argument(
        "--output",
        metavar="FILE",
        help="calibration file to write (default: the config's sensors.calibration; with "
        "--emulate: none)",
    )
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("run", help="follow a trajectory CSV, logging every cycle to CSV")
    p.description = (
        "Follow a trajectory of motor angles or active tensions at the config's "
        "control.rate_hz, logging every cycle (time, commands, motor states, all tensions) "
        "to --log as it goes; a stop adds a last row naming why. Exit 0 done, 1 a tension "
        "could not be tracked, 2 bad input, 4 a hardware fault or safety stop."
    )
    _common(p)
    p.add_argument(
        "--trajectory",
        required=True,
        metavar="CSV",
        help="columns time (s; also read as t or time_s), then <wire>.angle (rad, relative "
        "to the start) or <wire>.tension (N) (required)",
    )
    p.add_argument(
        "--log",
        required=True,
        metavar="CSV",
        help="log to write, one row per cycle, SI units (rad, rad/s, A, N, s) (required)",
    )
    p.set_defaults(func=cmd_run)


# --- checks before any device opens --------------------------------------------------------


def _config(args):
    return load_rig_config(args.config)


def parse_targets(items: list[str], cfg) -> dict[str, float]:
    """--target WIRE=N ...: known active wires, each once, finite N within the limits."""
    lim = cfg.limits
    targets: dict[str, float] = {}
    for item in items:
        w, sep, v = item.partition("=")
        w = w.strip()
        if not sep or not w:
            raise HwUsageError(f"--target {item!r}: expected WIRE=N, e.g. a1=70")
        if w not in cfg.active_wires:
            raise HwUsageError(
                f"--target {item!r}: {w!r} is not an active wire of the rig "
                f"({', '.join(cfg.active_wires)})"
            )
        if w in targets:
            raise HwUsageError(f"--target {item!r}: {w} is given twice")
        t = _number(v)
        if t is None:
            raise HwUsageError(f"--target {item!r}: {v.strip()!r} is not a finite number of N")
        if not lim.tension_min_n <= t <= lim.tension_max_n:
            raise HwUsageError(
                f"--target {item!r}: outside the rig's limits "
                f"[{lim.tension_min_n:g}, {lim.tension_max_n:g}] N"
            )
        targets[w] = t
    return targets


def parse_xyz(text: str) -> tuple[float, float, float]:
    parts = text.split(",")
    if len(parts) != 3:
        raise HwUsageError(f"--ik {text!r}: expected X,Y,Z (three numbers in m)")
    xyz = tuple(_number(p) for p in parts)
    if any(v is None or abs(v) > MAX_POSITION_M for v in xyz):
        raise HwUsageError(
            f"--ik {text!r}: every coordinate must be a finite number within +-{MAX_POSITION_M:g} m"
        )
    return xyz  # type: ignore[return-value]


def parse_loads(text: str) -> list[float]:
    loads = [_number(p) for p in text.split(",")]
    if any(v is None or not 0 <= v <= MAX_LOAD_N for v in loads):
        raise HwUsageError(
            f"--loads {text!r}: loads must be finite numbers in [0, {MAX_LOAD_N:g}] N"
        )
    if not any(v > 0 for v in loads):
        raise HwUsageError(f"--loads {text!r}: at least one load must be positive")
    return loads  # type: ignore[return-value]


def targets_from_ik(model, cfg, xyz) -> dict[str, float]:
    """Active tensions at the IK posture of the rig as actuated: the actives held at the
    lengths IK solves for, the passives as configured (springs by default)."""
    robot = model.robot
    lengths = model.initial_lengths()
    ov = model.overrides_for(lengths)
    ik = robot.ik(
        target=xyz,
        overrides=ov,
        guess=model.last,
        free_inputs=[f"{a}.length" for a in model.active],
    )
    if not ik.converged:
        raise IKNotConverged(f"--ik {xyz}: the rig model's IK did not converge: {ik.reason}")
    stab = getattr(ik, "stability", None)
    if stab is not None and not stab.stable:
        raise InfeasibleTarget(f"--ik {xyz}: the IK posture is not stable ({stab.note})")
    slack = list(getattr(ik, "slack", None) or [])
    if slack:
        raise InfeasibleTarget(f"--ik {xyz}: wires {slack} would be slack at that posture")
    targets = {a: float(ik.cables[a].tension_n) for a in model.active}
    lim = cfg.limits
    out = {w: t for w, t in targets.items() if not lim.tension_min_n <= t <= lim.tension_max_n}
    if out:
        raise InfeasibleTarget(
            f"--ik {xyz}: tensions {{{', '.join(f'{w}: {t:.1f}' for w, t in out.items())}}} N "
            f"are outside the rig's limits [{lim.tension_min_n:g}, {lim.tension_max_n:g}] N"
        )
    return targets


# --- commands ------------------------------------------------------------------------------


def _hw(fn):
    """SIGINT and SIGTERM become a guarded stop while the command runs."""

    @functools.wraps(fn)
    def wrapped(args):
        with stop_signals():
            return fn(args)

    return wrapped


def _open(cfg, args, **kw):
    return open_rig(cfg, emulate=args.emulate, **kw)


@_hw
def cmd_ping(args) -> int:
    cfg = _config(args)
    with _open(cfg, args) as rig, guarded(rig.bus, "hw ping"):
        for m in rig.bus.ping():
            print(
                f"{m.wire}\tid={m.motor_id}\tmodel={m.model_number}\t{m.model_name}"
                f"\tfirmware={m.firmware}"
            )
    return 0


@_hw
def cmd_read(args) -> int:
    cfg = _config(args)
    with _open(cfg, args) as rig, guarded(rig.bus, "hw read"):
        states = rig.bus.read_states()
        for w, s in states.items():
            L = (
                rig.transmission.length(w, s.position_rad)
                if w in rig.transmission.zero_length_m
                else float("nan")
            )
            print(
                f"{w}\tid={s.motor_id}\tposition={s.position_rad:+.5f} rad"
                f"\tvelocity={s.velocity_rad_s:+.4f} rad/s\tcurrent={s.current_a:+.3f} A"
                f"\thw_error=0x{s.hardware_error:02x}\tlength={L:.4f} m"
            )
        raw, ten = rig.sensors.average(args.samples)
        seq = rig.sensors.latest().seq
        for w in rig.sensors.wires:
            print(f"{w}\ttension={ten[w]:8.2f} N\traw={raw[w]:10.1f}")
        print(f"# mean of {args.samples} samples, last seq {seq}")
    return 0


@_hw
def cmd_tension(args) -> int:
    cfg = _config(args)
    model = None
    if args.ik is not None:
        xyz = parse_xyz(args.ik)
        if cfg.topology is None:
            raise HwUsageError("--ik needs 'topology:' in the rig config")
        model = tension_model(cfg)
        targets = targets_from_ik(model, cfg, xyz)
    else:
        targets = parse_targets(args.target, cfg)
    with _open(cfg, args, model=model) as rig, guarded(rig.bus, "hw tension"):
        ctl = rig.controller()
        missing = [w for w in ctl.active if w not in targets]
        if missing:  # hold the others where they are
            now = rig.sensors.latest().tensions_n
            targets.update({w: now[w] for w in missing})
        rig.bus.set_torque(True)
        res = ctl.run(targets, tolerance_n=args.tolerance)
        for w in ctl.active:
            print(
                f"{w}\ttarget={targets[w]:.2f} N\tmeasured={res.tensions_n[w]:.2f} N"
                f"\tangle={res.angles_rad[w]:+.4f} rad"
            )
        print(f"# {res.reason} ({res.iterations} steps)")
        return 0 if res.converged else EXIT_NOT_CONVERGED


@_hw
def cmd_calibrate(args) -> int:
    cfg = _config(args)
    out: Path | None
    if args.output is not None:
        out = check_output_path(args.output, "--output")
    elif args.emulate or args.what == "posture":
        out = None
    else:
        if cfg.sensors.calibration is None:
            raise HwUsageError(
                "no calibration file to write: give --output FILE or sensors.calibration"
            )
        out = check_output_path(cfg.sensors.calibration, "sensors.calibration")
    loads: list[float] = []
    if args.what == "gain":
        if args.wire is None or args.loads is None:
            raise HwUsageError("calibrate gain needs --wire and --loads")
        if args.wire not in cfg.sensor_wires:
            raise HwUsageError(
                f"--wire {args.wire!r}: no such sensor ({', '.join(cfg.sensor_wires)})"
            )
        loads = parse_loads(args.loads)
    elif args.wire is not None or args.loads is not None:
        raise HwUsageError(f"--wire and --loads belong to 'calibrate gain', not {args.what!r}")
    if args.what == "posture" and args.output is not None:
        raise HwUsageError("calibrate posture writes no file; --output is for tare and gain")

    with _open(cfg, args) as rig, guarded(rig.bus, f"hw calibrate {args.what}"):
        sim = rig.simulated
        cal = rig.sensors.calibration
        if args.what == "tare":
            if sim is not None:
                sim.load_override = {}  # emulation: the wires are unloaded
            else:
                input("Unload all wires (slack), then press Enter to tare... ")
            raw = rig.sensors.tare(args.samples)
            for w, c in raw.items():
                print(f"{w}\toffset={c:.1f} counts")
        elif args.what == "gain":
            counts = []
            for L in loads:
                if sim is not None:
                    sim.load_override = {args.wire: L}
                else:
                    input(f"Hang {L:g} N on the {args.wire} sensor, then press Enter... ")
                raw, _ = rig.sensors.average(args.samples, skip=5)
                counts.append(raw[args.wire])
                print(f"{args.wire}\tload={L:g} N\traw={raw[args.wire]:.1f}")
            has_zero = any(L == 0 for L in loads)
            ch = cal.fit(args.wire, loads, counts, use_tare=not has_zero)
            print(
                f"{args.wire}\toffset={ch.offset_counts:.1f}"
                f"\tgain={ch.gain_n_per_count:.6g} N/count"
                f"\trms residual={ch.rms_residual_n:.3f} N"
            )
        else:
            ctl = rig.controller()
            rig.bus.set_torque(True)
            res = posture_calibration(ctl, cfg.control)
            for a, p in cfg.control.posture_pairs.items():
                print(
                    f"{a}+{p}\t= {res.sums_n[a]:.2f} N\t({a} {res.tensions_n[a]:.2f} N, "
                    f"{p} {res.tensions_n[p]:.2f} N)"
                )
            lengths = {w: rig.transmission.length(w, res.angles_rad[w]) for w in ctl.active}
            print(f"# {res.reason}; Eq. 1 spread {res.residual_n:.2f} N after {res.rounds} rounds")
            print(
                "# wire lengths now (zero_lengths_m if you re-zero the motors here): "
                + ", ".join(f"{w}: {L:.5f}" for w, L in lengths.items())
            )
            print(
                "# condition 1 (plate level, centre line vertical): check with a level on the rig"
            )
            return 0 if res.converged else EXIT_NOT_CONVERGED
        if out is not None:
            path = cal.save(out)
            print(f"# wrote {path}")
        else:
            print("# --emulate: calibration not written (pass --output FILE to save it)")
    return 0


@_hw
def cmd_run(args) -> int:
    cfg = _config(args)
    log_path = check_output_path(args.log, "--log")
    traj = Trajectory.load_csv(args.trajectory)
    unknown = sorted(set(traj.values) - set(cfg.active_wires))
    if unknown:
        raise HwUsageError(
            f"--trajectory {args.trajectory}: columns for wires without motors {unknown} "
            f"(active: {', '.join(cfg.active_wires)})"
        )
    lim = cfg.limits
    if traj.kind == "tension":
        for w, v in traj.values.items():
            if v.min() < lim.tension_min_n or v.max() > lim.tension_max_n:
                raise HwUsageError(
                    f"--trajectory {args.trajectory}: {w}.tension leaves the rig's limits "
                    f"[{lim.tension_min_n:g}, {lim.tension_max_n:g}] N"
                )
    else:
        span = lim.position_max_rad - lim.position_min_rad
        for w, v in traj.values.items():
            if float(abs(v).max()) > span:
                raise HwUsageError(
                    f"--trajectory {args.trajectory}: {w}.angle moves {float(abs(v).max()):g} rad, "
                    f"more than the position range ({span:g} rad)"
                )
    with _open(cfg, args) as rig, guarded(rig.bus, "hw run"):
        ctl = rig.controller()
        n = run_trajectory(ctl, traj, log_path)
        retried = getattr(rig.bus, "retries", 0)
        note = f"; {retried} status packets retried" if retried else ""
        print(f"# {n} cycles over {traj.duration:g} s logged to {log_path}{note}")
    return 0
