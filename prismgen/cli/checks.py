"""Checks shared by the CLI commands: numbers, lists, model inputs, output paths.

Everything a command is given is checked before the work starts, with a one-line message
that names the option or the file, line and column:

- `number`, `integer`: argparse types that refuse nan, inf and values out of range;
- `floats`, `names`: comma-separated lists (`--target X,Y,Z`, `--params A,B`);
- input files (`read_input_text`, `read_csv`) are read by `prismgen.safeio`;
- `input_problem`: whether a name such as `a1.tension` is a value the user may give (not an
  internal law selector such as `a1.w_tension`, not a quantity the cable's law does not
  use); its range is `prismgen.model.quantities.INPUT_BOUNDS`;
- `output_file` (`prismgen.safeio.check_output_path`, not one of the inputs); folders are
  `prismgen.safeio.output_folder`.
"""

from __future__ import annotations

import argparse
import math
import os
from collections.abc import Callable, Sequence
from pathlib import Path

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.model.friction import MU_MAX
from prismgen.model.overrides import ACTUATION_CHOICES, ACTUATION_HELP
from prismgen.model.quantities import CABLE_QUANTITIES, Bound, unread_value_problem
from prismgen.safeio import OutputPathError, check_output_path, parse_number


def add_actuation(p: argparse.ArgumentParser) -> None:
    """--actuation (model.overrides.ACTUATION_CHOICES), as every command that models the
    robot takes it."""
    p.add_argument("--actuation", choices=ACTUATION_CHOICES, default="file", help=ACTUATION_HELP)


def add_friction(p: argparse.ArgumentParser, refused: str | None = None) -> None:
    """--friction MU (every pulley contact; a --set CABLE.mu wins for its cable), as every
    command that takes --set takes it; `refused`: the help of a command that refuses it
    (refuse_friction at run time, saying why)."""
    p.add_argument(
        "--friction",
        type=number(0.0, MU_MAX),
        default=None,
        metavar="MU",
        help=refused
        if refused
        else "friction coefficient at every pulley contact, in [0, 2] (each cable's own model, "
        "capstan where it has none; --set CABLE.mu=MU for one cable; docs/friction.md) "
        "(default: the file's, frictionless where it gives none)",
    )


FORMFIND_FRICTION_WHY = (
    "form-finding finds the frictionless form (one tension per cable; with friction every "
    "posture inside the friction band is an equilibrium, so there is no one form to find), "
    "and that form is an equilibrium with friction too, every contact sticking; give the "
    "friction to the commands that solve the form (solve, motion, view, simulate: "
    "--friction MU, --set CABLE.mu=MU) or put it in the file (defaults: {friction: {model: "
    "capstan, mu: MU}})"
)
FORMFIND_FRICTION_HELP = (
    "refused (exit 2): form-finding finds the frictionless form, an equilibrium with friction "
    "too (every contact sticking); give --friction to solve, motion, view or simulate "
    "(default: none)"
)


def refuse_friction(command: str, args: argparse.Namespace, overrides: dict, why: str) -> None:
    """SolverInputError (exit 2) naming --friction or the --set CABLE.mu keys, if given, and
    `why` the command cannot use them."""
    given = [f"--set {k}={v}" for k, v in overrides.items() if str(k).endswith(".mu")]
    if getattr(args, "friction", None) is not None:
        given.insert(0, f"--friction {args.friction:g}")
    if given:
        raise SolverInputError(f"{command} {', '.join(given)}: {why}")


def with_friction(args: argparse.Namespace, overrides: dict) -> dict:
    """The --set overrides with --friction added (key `friction`, model.overrides)."""
    mu = getattr(args, "friction", None)
    return overrides if mu is None else {**overrides, "friction": mu}


MAX_ANGLE_RAD = 2 * math.pi  # an orientation target: at most one full turn
MIN_SIZE_M = 1e-5  # the smallest radius or thickness drawn or checked (0.01 mm)


class UsageError(PrismgenError):
    """A bad command line (argparse's own errors, reported on one line, exit 2)."""


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors raised as UsageError (the CLI prints them, exit 2)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        message = " ".join(message.split())
        if "expected one argument" in message:
            message += " (a value that starts with '-' is written --option=VALUE)"
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")

    def _get_values(self, action, arg_strings):  # noqa: ANN001, ANN202 - argparse's hook
        # argparse drops a lone '--' value (`--target=--`) and hands the option an empty list
        if action.nargs is None and action.option_strings and arg_strings == ["--"]:
            self.error(f"argument {'/'.join(action.option_strings)}: '--' is not a value")
        return super()._get_values(action, arg_strings)


# ------------------------------------------------------------------ numbers and lists


def check_number(
    value: float,
    lo: float | None = None,
    hi: float | None = None,
    lo_open: bool = False,
    unit: str = "",
) -> str | None:
    """Why `value` is not a finite number in the range, or None when it is."""
    return Bound(lo, hi, unit, lo_open).problem(value)


def number(
    lo: float | None = None,
    hi: float | None = None,
    *,
    lo_open: bool = False,
    unit: str = "",
) -> Callable[[str], float]:
    """An argparse type: a finite float in [lo, hi] (or (lo, hi] with lo_open)."""

    def parse(text: str) -> float:
        try:
            v = parse_number(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        problem = check_number(v, lo, hi, lo_open, unit)
        if problem:
            raise argparse.ArgumentTypeError(f"{text!r} {problem}")
        return v

    parse.__name__ = "number"
    return parse


def in_open_closed(lo: float, hi: float, what: str, unit: str = "") -> Callable[[str], float]:
    """An argparse type: a finite float in (lo, hi], its errors naming the option `what`."""
    suffix = f" {unit}" if unit else ""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{what} {text!r} is not a number") from None
        if not (math.isfinite(v) and lo < v <= hi):
            raise argparse.ArgumentTypeError(f"{what} {text!r} must be in ({lo:g}, {hi:g}]{suffix}")
        return v

    return parse


def integer(lo: int, hi: int) -> Callable[[str], int]:
    """An argparse type: an integer in lo..hi."""

    def parse(text: str) -> int:
        try:
            v = int(text.strip()) if len(text) <= 32 and "_" not in text else None
        except ValueError:
            v = None
        if v is None:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer")
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"{text!r} must be in {lo}..{hi}")
        return v

    parse.__name__ = "integer"
    return parse


def floats(
    text: str,
    what: str,
    n: int | None = None,
    bound: float | None = None,
    unit: str = "",
) -> list[float]:
    """Comma-separated finite numbers, each within +-bound when given."""
    out: list[float] = []
    for part in text.split(","):
        part = part.strip()
        try:
            v = parse_number(part)
        except ValueError:
            raise UsageError(f"{what} {text!r}: {part!r} is not a number") from None
        problem = check_number(v, -bound if bound else None, bound, unit=unit)
        if problem:
            raise UsageError(f"{what} {text!r}: {part!r} {problem}")
        out.append(v)
    if n is not None and len(out) != n:
        raise UsageError(f"{what} {text!r}: expected {n} comma-separated numbers, got {len(out)}")
    return out


def names(text: str, what: str) -> list[str]:
    """Comma-separated names: none empty, none repeated, at least one."""
    items = [s.strip() for s in text.split(",")]
    if not text.strip():
        raise UsageError(f"{what}: empty; give comma-separated names")
    if any(not s for s in items):
        raise UsageError(f"{what} {text!r}: an empty name (two commas, or a comma at an end)")
    seen = set()
    for s in items:
        if s in seen:
            raise UsageError(f"{what} {text!r}: {s!r} is given twice")
        seen.add(s)
    return items


# ------------------------------------------------------------------ model inputs


def input_problem(topology, name: str) -> str | None:
    """Why `name` is not a model input a user may set (None when it is one).

    Users give cable values their law reads (a tension-controlled cable's tension, a held
    cable's length, a spring's rest length and stiffness), masses and gravity. The law
    selectors `CABLE.w_LAW` are internal: a law is switched with --set CABLE.law=LAW.
    """
    owner, dot, field = name.rpartition(".")
    if not dot or not owner:
        return f"{name!r} is not an input name (CABLE.tension, NODE.mass, gravity.z, ...)"
    if owner == "gravity":
        return None if field in ("x", "y", "z") else f"{name!r}: gravity has x, y and z"
    cables = {c.name: c for c in topology.cables}
    if owner in cables:
        law = cables[owner].law
        if field.startswith("w_"):
            return (
                f"{name!r} is an internal law selector; switch the law with "
                f"--set {owner}.law={field[2:]}"
            )
        if field not in CABLE_QUANTITIES:
            return f"cable {owner} has no input {field!r} ({', '.join(CABLE_QUANTITIES)})"
        return unread_value_problem(owner, law, field)
    if field == "mass":
        known = set(topology.node_names()) | {b.name for b in topology.bars}
        known |= {b.name for b in topology.bodies}
        if owner in known:
            return None
    return f"{name!r} is not an input of {topology.name} (no cable, node, bar or plate {owner!r})"


# ------------------------------------------------------------------ outputs


def output_file(path: str | os.PathLike[str], what: str, inputs: Sequence[str | None] = ()) -> Path:
    """`check_output_path`, and refuse a path that is one of the command's `inputs`."""
    out = check_output_path(path, what)
    if out.exists():
        for src in inputs:
            if src and os.path.exists(src) and os.path.samefile(out, src):
                raise OutputPathError(
                    f"{what}: {os.fspath(path)!r} is also an input of this command; "
                    "writing it would replace the input"
                )
    return out
