"""`prismgen view`: the robot live in a web browser (prismgen.view, the `view` extra).

    prismgen view FILE [--set KEY=VALUE ...] [--actuation ...] [--port 8080] [--host 127.0.0.1]
                  [--motion motion.csv] [--simulate [--duration S]] [--out-dir DIR]

Everything is checked before the server starts (bad input exits 2); Ctrl-C stops it (exit 0).
"""

from __future__ import annotations

import argparse
import ipaddress
import math
import sys
from pathlib import Path

from prismgen.cli.commands.solve import add_file_and_set, load_robot
from prismgen.errors import EXIT_OK, PrismgenError, SolverInputError
from prismgen.sim.mjcf import require_mujoco
from prismgen.view.state import Playback, ViewState

LOOPBACK = ("localhost", "127.0.0.1", "::1")


class ViewerMissing(PrismgenError):
    """The `view` extra (viser) is not installed."""


def _port(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--port {text!r} is not a whole number") from None
    if not 0 <= v <= 65535:
        raise argparse.ArgumentTypeError(f"--port {text!r} must be in [0, 65535]")
    return v


def _seconds(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--duration {text!r} is not a number") from None
    if not (math.isfinite(v) and 0 < v <= 600):
        raise argparse.ArgumentTypeError(f"--duration {text!r} must be in (0, 600] s")
    return v


def configure_view(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen view`."""
    p.description = (
        "Serve the robot to a web browser: a slider per actuated input re-solves the "
        "equilibrium as it moves (tensions coloured, slack wires grey, stability and "
        "clearance in a panel); drag the top plate for inverse kinematics; play back a "
        "motion or a MuJoCo run; save the inputs, the posture and a screenshot. "
        "Needs the view extra: pip install 'prismgen[view]'."
    )
    p.epilog = "exit codes: 0 stopped with Ctrl-C, 2 bad input (before any server starts)"
    add_file_and_set(p)
    p.add_argument(
        "--port",
        type=_port,
        default=8080,
        help="TCP port to serve on; the next free one if taken, 0 for any (default: 8080)",
    )
    p.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on; anything but this machine's loopback shares the viewer "
        "on the network and prints a warning (default: 127.0.0.1)",
    )
    p.add_argument(
        "--motion",
        metavar="CSV",
        help="a motion written by `prismgen motion` to play back with a time slider "
        "(default: none)",
    )
    p.add_argument(
        "--simulate",
        action="store_true",
        help="also run the robot in MuJoCo (the mujoco extra) and play the run back: driven "
        "by the --motion's inputs, else released 5 mm from the equilibrium (default: off)",
    )
    p.add_argument(
        "--duration",
        type=_seconds,
        default=None,
        metavar="S",
        help="seconds of --simulate, in (0, 600] (default: the motion's span plus 1 s, else 3 s)",
    )
    p.add_argument(
        "--out-dir",
        default=".",
        metavar="DIR",
        help="folder the Save buttons write into (default: the current folder)",
    )
    p.set_defaults(func=cmd_view)


def _check_host(host: str) -> bool:
    """True for this machine's loopback; a bad address is refused (exit 2)."""
    if host in LOOPBACK:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        if not host or any(c.isspace() for c in host) or len(host) > 253:
            raise SolverInputError(f"--host {host!r} is not an address or host name") from None
        return False


def _out_dir(text: str) -> Path:
    out = Path(text)
    if not out.is_dir():
        raise SolverInputError(f"--out-dir {text!r} is not an existing folder")
    probe = out / ".prismgen-view-probe"
    try:
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise SolverInputError(f"--out-dir {text!r} is not writable ({exc.strerror})") from None
    return out


def _viewer():
    try:
        from prismgen.view.server import ViewServer
    except ImportError as exc:
        raise ViewerMissing(
            f"the viewer needs {exc.name or 'viser'}: pip install 'prismgen[view]' "
            "(or pip install viser)"
        ) from None
    return ViewServer


def cmd_view(args) -> int:
    loopback = _check_host(args.host)
    out_dir = _out_dir(args.out_dir)
    if args.duration is not None and not args.simulate:
        raise SolverInputError("--duration is for --simulate")
    if args.simulate:
        require_mujoco()
    server_class = _viewer()
    robot, overrides = load_robot(args)
    playback = None
    motion = None
    if args.motion:
        motion = Playback.from_motion_csv(args.motion, robot.effective_topology(overrides))
        playback = motion
    state = ViewState(robot, overrides)
    if args.simulate:
        rows = times = None
        duration = args.duration or 3.0
        if motion is not None:
            rows, times = motion.inputs, motion.times
            duration = args.duration or (motion.times[-1] - motion.times[0] + 1.0)
        print(f"prismgen view: simulating {duration:g} s in MuJoCo ...", flush=True)
        playback = Playback.from_simulation(
            robot, overrides, state.file_result, rows, times, duration_s=duration
        )
    if not loopback:
        print(
            f"prismgen: warning: --host {args.host} shares the viewer on the network: anyone "
            f"who reaches this machine can drive the model and write files into {out_dir}",
            file=sys.stderr,
        )
    stem = Path(args.file).stem if Path(args.file).suffix else args.file
    viewer = server_class(
        state,
        host=args.host,
        port=args.port,
        out_dir=out_dir,
        stem=stem,
        source=args.file,
        playback=playback,
    )
    try:
        try:
            port = viewer.start()
        except OSError as exc:
            raise SolverInputError(
                f"cannot listen on {args.host}:{args.port}: {exc.strerror}"
            ) from None
        shown = f"[{args.host}]" if ":" in args.host else args.host
        print(
            f"prismgen view: {state.topology.name} at http://{shown}:{port}/ (Ctrl-C stops)",
            flush=True,
        )
        print("\n".join("  " + line for line in state.status.lines()), flush=True)
        viewer.serve_forever()
    except KeyboardInterrupt:  # Ctrl-C while the page was still being built: a clean stop too
        viewer.stop()
    print("prismgen view: stopped", flush=True)
    return EXIT_OK
