"""`prismgen generate FILE [--force]`: write (or check) the generated module."""

from __future__ import annotations

import argparse

from prismgen.model.registry import load_any
from prismgen.symbolic import codegen


def configure_generate(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen generate`."""
    p.description = (
        "Derive the statics with sympy and write the generated module to "
        "$PRISMGEN_CODEGEN_DIR if set; else a shipped topology's to the shipped codegen/ and "
        "your own file's to the per-user cache, $PRISMGEN_CACHE_DIR/codegen (default "
        "$XDG_CACHE_HOME/prismgen/codegen, else ~/.cache/prismgen/codegen). Prints the "
        "module's path."
    )
    p.add_argument(
        "file", metavar="FILE", help="topology YAML file or registered name (see prismgen list)"
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="regenerate even if the module is current (default: reuse it)",
    )
    p.add_argument(
        "--formulation",
        choices=("general", "paper"),
        default="general",
        help="which equations to generate: general (any topology) or paper (CE1-CE6, the "
        "paper's robot only) (default: general)",
    )
    p.set_defaults(func=cmd_generate)


def cmd_generate(args: argparse.Namespace) -> int:
    topology = load_any(args.file)
    report = codegen.generate(topology, args.formulation, force=args.force)
    state = f"generated ({report.reason})" if report.regenerated else "up to date"
    print(f"module:  {report.path}")
    print(f"sha256:  {report.sha256}")
    print(f"time:    {report.seconds:.3f} s ({state})")
    return 0
