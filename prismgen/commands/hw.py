"""`prismgen hw ping|read|tension|calibrate|run`: the rig, or its emulation with --emulate."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from prismgen.errors import PrismgenError

log = logging.getLogger(__name__)

EXIT_FAILED = 1


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--config", required=True, metavar="FILE", help="rig YAML, e.g. hardware/paper_rig.yaml"
    )
    p.add_argument(
        "--emulate",
        action="store_true",
        help="start the servo and sensor emulators and the simulated rig instead of hardware",
    )


def register(subparsers: argparse._SubParsersAction) -> None:
    hw = subparsers.add_parser(
        "hw",
        help="talk to the robot rig (motors, tension sensors)",
        description="Rig commands. A safety stop or a fault exits 1.",
    )
    sub = hw.add_subparsers(dest="hw_command", metavar="HWCOMMAND")
    sub.required = True

    p = sub.add_parser("ping", help="ping every motor: wire, id, model number, model, firmware")
    _common(p)
    p.set_defaults(func=cmd_ping)

    p = sub.add_parser("read", help="print motor states and wire tensions")
    _common(p)
    p.add_argument("--samples", type=int, default=10, metavar="N", help="average N tension samples")
    p.set_defaults(func=cmd_read)

    p = sub.add_parser("tension", help="drive the motors until the active tensions reach targets")
    _common(p)
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--target", action="append", metavar="WIRE=N", help="tension target, repeatable")
    g.add_argument(
        "--ik", metavar="X,Y,Z", help="targets from the model's IK for this plate position (m)"
    )
    p.add_argument("--tolerance", type=float, metavar="N", help="stop when within this many N")
    p.set_defaults(func=cmd_tension)

    p = sub.add_parser("calibrate", help="sensor tare / gain, or the paper's posture calibration")
    p.add_argument("what", choices=("tare", "gain", "posture"))
    _common(p)
    p.add_argument(
        "--samples", type=int, default=50, metavar="N", help="samples averaged per reading"
    )
    p.add_argument("--wire", help="gain: the sensor being calibrated")
    p.add_argument("--loads", metavar="N,N,...", help="gain: known loads in N, e.g. 0,49.03,98.07")
    p.add_argument(
        "--output",
        metavar="FILE",
        help="calibration file to write (default: the config's; with --emulate: none)",
    )
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("run", help="follow a trajectory CSV, logging every cycle to CSV")
    _common(p)
    p.add_argument(
        "--trajectory",
        required=True,
        metavar="CSV",
        help="columns t,<wire>.angle (rad, relative to the start) or t,<wire>.tension (N)",
    )
    p.add_argument("--log", required=True, metavar="CSV", help="output log, one row per cycle")
    p.set_defaults(func=cmd_run)


def _open(args, **kw):
    from prismgen.hardware.config import load_rig_config
    from prismgen.hardware.rig import open_rig

    cfg = load_rig_config(args.config)
    return cfg, open_rig(cfg, emulate=args.emulate, **kw)


def _safety(fn):
    """Run fn(); a SafetyStop prints its reason and exits 1."""
    from prismgen.hardware.errors import SafetyStop

    def wrapped(args):
        try:
            return fn(args)
        except SafetyStop as exc:
            print(f"prismgen: {exc}", file=sys.stderr)
            return EXIT_FAILED

    return wrapped


@_safety
def cmd_ping(args) -> int:
    _, rig = _open(args)
    with rig:
        for m in rig.bus.ping():
            print(
                f"{m.wire}\tid={m.motor_id}\tmodel={m.model_number}\t{m.model_name}\tfirmware={m.firmware}"
            )
    return 0


@_safety
def cmd_read(args) -> int:
    _, rig = _open(args)
    with rig:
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
        raw, ten = rig.sensors.average(max(1, args.samples))
        seq = rig.sensors.latest().seq
        for w in rig.sensors.wires:
            print(f"{w}\ttension={ten[w]:8.2f} N\traw={raw[w]:10.1f}")
        print(f"# mean of {args.samples} samples, last seq {seq}")
    return 0


def _targets_from_ik(rig, text: str) -> dict[str, float]:
    try:
        xyz = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise PrismgenError(f"--ik {text!r}: expected X,Y,Z in m") from None
    if len(xyz) != 3:
        raise PrismgenError(f"--ik {text!r}: expected three numbers")
    if rig.model is None:
        raise PrismgenError("--ik needs 'topology:' in the rig config")
    robot = rig.model.robot
    ik = robot.ik(target=xyz, guess=robot.solve())
    if not ik.converged:
        raise PrismgenError(f"IK for {xyz} did not converge: {ik.reason}")
    return {k.partition(".")[0]: float(v) for k, v in ik.inputs.items() if k.endswith(".tension")}


@_safety
def cmd_tension(args) -> int:
    _, rig = _open(args)
    with rig:
        if args.ik:
            targets = _targets_from_ik(rig, args.ik)
        else:
            targets = {}
            for item in args.target:
                w, sep, v = item.partition("=")
                try:
                    targets[w.strip()] = float(v)
                except ValueError:
                    raise PrismgenError(f"--target {item!r}: expected WIRE=N") from None
                if not sep:
                    raise PrismgenError(f"--target {item!r}: expected WIRE=N")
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
        return 0 if res.converged else EXIT_FAILED


@_safety
def cmd_calibrate(args) -> int:
    cfg, rig = _open(args)
    with rig:
        sim = rig.simulated
        out = (
            Path(args.output)
            if args.output
            else (None if args.emulate else cfg.sensors.calibration)
        )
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
            if not args.wire or not args.loads:
                raise PrismgenError("calibrate gain needs --wire and --loads")
            if args.wire not in rig.sensors.wires:
                raise PrismgenError(
                    f"--wire {args.wire!r}: no such sensor ({', '.join(rig.sensors.wires)})"
                )
            try:
                loads = [float(v) for v in args.loads.split(",")]
            except ValueError:
                raise PrismgenError(f"--loads {args.loads!r}: expected numbers in N") from None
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
            from prismgen.hardware.control import posture_calibration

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
            return 0 if res.converged else EXIT_FAILED
        if out is not None:
            path = cal.save(out)
            print(f"# wrote {path}")
        else:
            print("# --emulate: calibration not written (pass --output FILE to save it)")
    return 0


@_safety
def cmd_run(args) -> int:
    from prismgen.hardware.control import Trajectory, run_trajectory

    traj = Trajectory.load_csv(args.trajectory)
    _, rig = _open(args)
    with rig:
        ctl = rig.controller()
        n = run_trajectory(ctl, traj, args.log)
        print(f"# {n} cycles over {traj.duration:g} s logged to {args.log}")
    return 0
