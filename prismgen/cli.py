"""The `prismgen` command line. Each command group lives in prismgen/commands/."""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import sys

from prismgen import __version__
from prismgen.errors import PrismgenError

# Modules under prismgen.commands that define register(subparsers).
COMMAND_MODULES = (
    "topology",  # validate, new, list
    "codegen",  # generate
    "solve",  # solve, ik, motion
    "reference",  # reference, calibrate
    "hw",  # hw ping, read, tension, calibrate, run
    "viz",  # plot, export
)

from prismgen.errors import EXIT_BAD_INPUT, EXIT_NOT_CONVERGED, EXIT_OK  # noqa: E402,F401

EXIT_FAILED = EXIT_NOT_CONVERGED
EXIT_USAGE = EXIT_BAD_INPUT


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="prismgen", description=__doc__)
    parser.add_argument("--version", action="version", version=f"prismgen {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug messages")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMAND_MODULES:
        module = importlib.import_module(f"prismgen.commands.{name}")
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
    )
    try:
        return int(args.func(args) or 0)
    except PrismgenError as exc:
        print(f"prismgen: error: {exc}", file=sys.stderr)
        return int(getattr(exc, "exit_code", EXIT_USAGE))
    except KeyboardInterrupt:
        print("prismgen: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly
        try:
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - silence the flush at exit
        except OSError:
            pass
        return 0


if __name__ == "__main__":
    sys.exit(main())
