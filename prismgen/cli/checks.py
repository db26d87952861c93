"""Checks shared by the CLI commands: numbers, lists, input files, model inputs, output paths.

Everything a command is given is checked before the work starts, with a one-line message
that names the option or the file, line and column:

- `number`, `integer`: argparse types that refuse nan, inf and values out of range;
- `floats`, `names`: comma-separated lists (`--target X,Y,Z`, `--params A,B`);
- `read_input_text`, `read_csv`: input files bounded in size, UTF-8, no NUL bytes, no
  device files, cells of at most `MAX_CELL_CHARS` characters, no repeated column names;
- `input_problem`, `input_bounds`: whether a name such as `a1.tension` is a value the user
  may give (not an internal law selector such as `a1.w_tension`, not a quantity the cable's
  law does not use) and its allowed range;
- `output_folder` (and `prismgen.safeio.check_output_path` for files).
"""

from __future__ import annotations

import argparse
import csv
import io
import math
import os
import stat
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.safeio import OutputPathError, check_output_path

MAX_INPUT_BYTES = 16 * 1024 * 1024  # the largest CSV or JSON input read
MAX_CELL_CHARS = 256  # a number or a name; nothing longer belongs in one cell
MAX_COORDINATE_M = 1000.0  # |x|, |y|, |z| of a target or a measured node
MAX_ANGLE_RAD = 2 * math.pi  # an orientation target: at most one full turn
MIN_SIZE_M = 1e-5  # the smallest radius or thickness drawn or checked (0.01 mm)

# Values a user may give for a model input, by quantity: (low, low excluded, high, unit).
# The highs are sanity limits far beyond any tensegrity robot: they catch typos and
# overflow (1e300), not physics.
INPUT_BOUNDS: dict[str, tuple[float, bool, float, str]] = {
    "tension": (0.0, False, 1e6, "N"),
    "length": (0.0, True, MAX_COORDINATE_M, "m"),
    "rest_length": (0.0, True, MAX_COORDINATE_M, "m"),
    "stiffness": (0.0, True, 1e9, "N/m"),
    "mass": (0.0, False, 1e6, "kg"),
    "gravity": (-1000.0, False, 1000.0, "m/s^2"),
}
# The input each cable law reads (spring: rest length and stiffness).
LAW_QUANTITIES = {
    "tension": ("tension",),
    "length": ("length",),
    "spring": ("rest_length", "stiffness"),
}
LAW_WORDS = {"tension": "tension-controlled", "length": "held at a length", "spring": "a spring"}


class UsageError(PrismgenError):
    """A bad command line (argparse's own errors, reported on one line, exit 2)."""


class InputFileError(SolverInputError):
    """An input file that cannot be read as what it should be."""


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


def _range_text(lo: float | None, lo_open: bool, hi: float | None, unit: str) -> str:
    parts = []
    if lo is not None:
        parts.append(f"{'>' if lo_open else '>='} {lo:g}")
    if hi is not None:
        parts.append(f"<= {hi:g}")
    return " and ".join(parts) + (f" {unit}" if unit else "")


def check_number(
    value: float,
    lo: float | None = None,
    hi: float | None = None,
    lo_open: bool = False,
    unit: str = "",
) -> str | None:
    """Why `value` is not a finite number in the range, or None when it is."""
    if not math.isfinite(value):
        return "is not a finite number"
    if lo is not None and (value < lo or (lo_open and value == lo)):
        return f"must be {_range_text(lo, lo_open, hi, unit)}"
    if hi is not None and value > hi:
        return f"must be {_range_text(lo, lo_open, hi, unit)}"
    return None


def parse_number(text: str) -> float:
    """float(text), refusing text that only Python reads as a number ('1_000', ' 1 ')."""
    text = text.strip()
    if "_" in text or len(text) > MAX_CELL_CHARS:
        raise ValueError(text)
    return float(text)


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


# ------------------------------------------------------------------ input files


def read_input_text(
    path: str | os.PathLike[str], what: str, max_bytes: int = MAX_INPUT_BYTES
) -> str:
    """The text of an input file: a regular file (or a pipe) of at most `max_bytes`, UTF-8."""
    text = os.fspath(path)
    if not text or "\x00" in text:
        raise InputFileError(f"{what}: {text!r} is not a usable file name")
    try:
        st = os.stat(text)
    except FileNotFoundError:
        raise InputFileError(f"{what} {text}: no such file") from None
    except OSError as exc:
        raise InputFileError(f"{what} {text}: cannot read it: {exc.strerror}") from None
    if stat.S_ISDIR(st.st_mode):
        raise InputFileError(f"{what} {text}: is a folder, not a file")
    if not (stat.S_ISREG(st.st_mode) or stat.S_ISFIFO(st.st_mode)):
        raise InputFileError(f"{what} {text}: is a device or socket, not a file")
    limit = f"{max_bytes / 1024 / 1024:g} MiB"
    if st.st_size > max_bytes:
        raise InputFileError(f"{what} {text}: {st.st_size} bytes; the limit is {limit}")
    try:
        with open(text, "rb") as fh:
            raw = fh.read(max_bytes + 1)
    except OSError as exc:
        raise InputFileError(f"{what} {text}: cannot read it: {exc.strerror}") from None
    if len(raw) > max_bytes:
        raise InputFileError(f"{what} {text}: longer than the limit of {limit}")
    try:
        out = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise InputFileError(
            f"{what} {text}:{line}: not UTF-8 text (byte 0x{raw[exc.start]:02x} at offset "
            f"{exc.start})"
        ) from None
    if "\x00" in out:
        line = out[: out.index("\x00")].count("\n") + 1
        raise InputFileError(f"{what} {text}:{line}: a NUL byte; this is not a text file")
    return out


@dataclass
class CsvTable:
    """A CSV file's header and data rows, with each row's line number."""

    path: str
    header: list[str]
    rows: list[tuple[int, list[str]]]

    def where(self, line: int, column: str | None = None) -> str:
        return f"{self.path}:{line}" + (f": column {column!r}" if column else "")

    def number(
        self,
        line: int,
        column: str,
        cell: str,
        lo: float | None = None,
        hi: float | None = None,
        lo_open: bool = False,
        unit: str = "",
    ) -> float:
        """A cell as a finite number in range, or an error naming file, line and column."""
        try:
            v = parse_number(cell)
        except ValueError:
            raise InputFileError(f"{self.where(line, column)}: {cell!r} is not a number") from None
        problem = check_number(v, lo, hi, lo_open, unit)
        if problem:
            raise InputFileError(f"{self.where(line, column)}: {cell!r} {problem}")
        return v


def read_csv(
    path: str | os.PathLike[str],
    what: str,
    first: Sequence[str] | None = None,
    max_bytes: int = MAX_INPUT_BYTES,
) -> CsvTable:
    """A CSV with a header row. Blank lines and lines starting with '#' are skipped.

    Refused: an empty file, no data rows, an empty or repeated column name, a row with
    a different number of cells than the header, a cell over MAX_CELL_CHARS characters.
    `first`: the header must start with these names (e.g. ("time",)).
    """
    name = os.fspath(path)
    text = read_input_text(name, what, max_bytes)
    reader = csv.reader(io.StringIO(text, newline=""))
    records: list[tuple[int, list[str]]] = []
    try:
        start = 1
        for row in reader:
            line = start
            start = reader.line_num + 1
            if not row or all(not c.strip() for c in row) or row[0].lstrip().startswith("#"):
                continue
            for k, cell in enumerate(row):
                if len(cell) > MAX_CELL_CHARS:
                    raise InputFileError(
                        f"{what} {name}:{line}: cell {k + 1} has {len(cell)} characters "
                        f"(the limit is {MAX_CELL_CHARS})"
                    )
            records.append((line, row))
    except csv.Error as exc:
        raise InputFileError(f"{what} {name}:{reader.line_num}: not valid CSV: {exc}") from None
    if not records:
        raise InputFileError(f"{what} {name}: empty (no header row)")
    line, header = records[0]
    header = [h.strip() for h in header]
    for k, h in enumerate(header):
        if not h:
            raise InputFileError(f"{what} {name}:{line}: column {k + 1} has no name")
        if h in header[:k]:
            raise InputFileError(
                f"{what} {name}:{line}: column {h!r} appears twice "
                f"(columns {header.index(h) + 1} and {k + 1})"
            )
    if first and header[: len(first)] != list(first):
        raise InputFileError(
            f"{what} {name}:{line}: the header must start with {','.join(first)} "
            f"(got {','.join(header[: len(first)])!r})"
        )
    rows = records[1:]
    for ln, row in rows:
        if len(row) != len(header):
            raise InputFileError(
                f"{what} {name}:{ln}: {len(row)} values, the header has {len(header)}"
            )
    if not rows:
        raise InputFileError(f"{what} {name}: no data rows after the header")
    return CsvTable(name, header, rows)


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
        if field not in INPUT_BOUNDS or field in ("mass", "gravity"):
            return f"cable {owner} has no input {field!r} (tension, length, rest_length, stiffness)"
        if field not in LAW_QUANTITIES[law]:
            wanted = " and ".join(f"{owner}.{q}" for q in LAW_QUANTITIES[law])
            new_law = "spring" if field in ("rest_length", "stiffness") else field
            return (
                f"cable {owner} is {LAW_WORDS[law]} (law {law}), so {field} is not an input "
                f"it reads: give {wanted}, or switch the law with --set {owner}.law={new_law}"
            )
        return None
    if field == "mass":
        known = set(topology.node_names()) | {b.name for b in topology.bars}
        known |= {b.name for b in topology.bodies}
        if owner in known:
            return None
    return f"{name!r} is not an input of {topology.name} (no cable, node, bar or plate {owner!r})"


def input_bounds(name: str) -> tuple[float, bool, float, str]:
    """(low, low excluded, high, unit) of an input that passed `input_problem`."""
    owner, _, field = name.rpartition(".")
    return INPUT_BOUNDS["gravity" if owner == "gravity" else field]


# ------------------------------------------------------------------ outputs


def output_folder(path: str | os.PathLike[str], what: str) -> Path:
    """A folder that exists and is writable, or can be created (its nearest existing
    ancestor is a writable folder). Refused: a file, a dangling symlink, no permission."""
    text = os.fspath(path)
    if not text or "\x00" in text:
        raise OutputPathError(f"{what}: {text!r} is not a usable folder name")
    out = Path(text)
    if out.is_symlink() and not out.exists():
        raise OutputPathError(f"{what}: {text!r} is a symbolic link to nothing")
    if out.exists():
        if not out.is_dir():
            raise OutputPathError(f"{what}: {text!r} exists and is not a folder")
        if not os.access(out, os.W_OK | os.X_OK):
            raise OutputPathError(f"{what}: folder {text!r} is not writable")
        return out
    parent = out.absolute().parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise OutputPathError(f"{what}: {str(parent)!r} is not a folder (for {text!r})")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputPathError(f"{what}: cannot create {text!r}: {str(parent)!r} is not writable")
    return out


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


def set_items(items: Sequence[str]) -> list[str]:
    """--set KEY=VALUE items, refusing a key given twice (the last would win silently)."""
    seen: dict[str, str] = {}
    for item in items:
        key = item.partition("=")[0].strip()
        if key and key in seen:
            raise UsageError(f"--set {key} is given twice ({seen[key]!r} and {item!r})")
        seen[key] = item
    return list(items)
