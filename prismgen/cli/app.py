"""The `prismgen` command line. Each command group lives in prismgen/cli/commands/."""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import sys

from prismgen import __version__
from prismgen.cli.checks import Parser
from prismgen.errors import PrismgenError

# Modules under prismgen.cli.commands that define register(subparsers).
COMMAND_MODULES = (
    "topology",  # validate, new, list
    "codegen",  # generate
    "solve",  # solve, ik, motion
    "reference",  # reference, calibrate
    "hw",  # hw ping, read, tension, calibrate, run
    "viz",  # plot, export
    "simulate",  # simulate (MuJoCo dynamics)
    "formfind",  # formfind (stable equilibria from poor guesses)
    "sweep",  # sweep (many designs, locally or on Dask)
)

from prismgen.errors import (  # noqa: E402,F401
    EXIT_BAD_INPUT,
    EXIT_HARDWARE,
    EXIT_INFEASIBLE,
    EXIT_NOT_CONVERGED,
    EXIT_OK,
)

EXIT_FAILED = EXIT_NOT_CONVERGED
EXIT_USAGE = EXIT_BAD_INPUT
EXIT_INTERNAL = 70  # a bug in prismgen (sysexits' EX_SOFTWARE), never a user's fault
EPILOG = (
    "exit codes: 0 ok, 1 not converged or target not reached, 2 bad input, "
    "3 infeasible posture, 4 hardware fault"
)


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(prog="prismgen", description=__doc__, epilog=EPILOG)
    parser.add_argument("--version", action="version", version=f"prismgen {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug messages")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMAND_MODULES:
        module = importlib.import_module(f"prismgen.cli.commands.{name}")
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run one command; return its exit code. Errors are one line on stderr, never a traceback."""
    verbose = "-v" in (sys.argv[1:] if argv is None else argv)
    try:
        args = build_parser().parse_args(argv)
        verbose = args.verbose
        logging.basicConfig(
            level=logging.DEBUG if args.verbose else logging.WARNING,
            format="%(levelname)s %(name)s: %(message)s",
        )
        return int(args.func(args) or 0)
    except PrismgenError as exc:
        print(f"prismgen: error: {_one_line(exc)}", file=sys.stderr)
        return int(getattr(exc, "exit_code", EXIT_USAGE))
    except SystemExit as exc:  # --help, --version
        if exc.code is None or isinstance(exc.code, int):
            return int(exc.code or 0)
        print(f"prismgen: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except MemoryError:
        print("prismgen: error: out of memory (an input or an option too large?)", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("prismgen: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly
        try:
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - silence the flush at exit
        except OSError:
            pass
        return 0
    except OSError as exc:  # a file or device the system refused (disk full, permissions)
        where = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
        print(f"prismgen: error: {where}{exc.strerror or _one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except Exception as exc:  # a bug: say so on one line (-v shows the traceback)
        if verbose:
            logging.getLogger("prismgen").exception("internal error")
        print(
            f"prismgen: internal error: {type(exc).__name__}: {_one_line(exc)} "
            "(a bug in prismgen; rerun with -v for the traceback)",
            file=sys.stderr,
        )
        return EXIT_INTERNAL


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


if __name__ == "__main__":
    sys.exit(main())
