"""Input and output files: inputs read with limits, outputs checked first and written atomically.

Inputs (`read_input_text`, `read_csv`): a regular file (or a pipe) bounded in size, UTF-8,
no NUL bytes, no device files; CSV cells of at most `MAX_CELL_CHARS` characters, no repeated
column names; every error names the file, line and column (`InputFileError`, exit 2).

Every command that writes a file checks its path first (`check_output_path`; a folder of
outputs: `output_folder`), so a bad path
fails in a second with exit 2 instead of after a long solve or a calibration that would then
be lost. Writes go to a temporary file in the same folder and are renamed over the target
only when complete (`atomic_output`, `atomic_write_text`, `atomic_write_bytes`): a failure
leaves no partial file, and the target is never a device, a folder or a symlink's target.

    out = check_output_path(args.json, "--json")       # before the solve
    ...
    atomic_write_text(out, text)                        # after it
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import os
import stat
import tempfile
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from prismgen.errors import PrismgenError, SolverInputError

MAX_INPUT_BYTES = 16 * 1024 * 1024  # the largest CSV or JSON input read
MAX_CELL_CHARS = 256  # a number or a name; nothing longer belongs in one cell
# A time-series CSV's first column (s): `time`, what prismgen writes (motion, simulate); read
# also as `t` (the rig's trajectories) or `time_s`. `read_csv(first=(TIME_COLUMN, ...))` and
# the rig's trajectory reader both ask `is_time_column`.
TIME_COLUMN = "time"
TIME_ALIASES = ("t", "time_s")


class InputFileError(SolverInputError):
    """An input file that cannot be read as what it should be."""


class OutputPathError(PrismgenError):
    """An output path that cannot or must not be written."""


def check_output_path(path: str | os.PathLike[str], what: str = "output") -> Path:
    """Return `path` as a Path if a regular file may be written there, else raise.

    Refused: an empty name, a missing or non-writable folder, an existing folder, a symlink
    (its target would be replaced), and anything that exists and is not a regular file
    (a device, a FIFO, a socket). An existing regular file is replaced only if writable.
    """
    text = os.fspath(path)
    if not text or "\x00" in text:
        raise OutputPathError(f"{what}: {text!r} is not a usable file name")
    out = Path(text)
    folder = out.parent if str(out.parent) else Path(".")
    if not folder.exists():
        raise OutputPathError(f"{what}: folder {str(folder)!r} does not exist (for {text!r})")
    if not folder.is_dir():
        raise OutputPathError(f"{what}: {str(folder)!r} is not a folder (for {text!r})")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise OutputPathError(f"{what}: folder {str(folder)!r} is not writable (for {text!r})")
    try:
        st = out.lstat()
    except FileNotFoundError:
        return out
    except OSError as exc:
        raise OutputPathError(f"{what}: cannot inspect {text!r}: {exc.strerror}") from None
    if stat.S_ISLNK(st.st_mode):
        raise OutputPathError(f"{what}: {text!r} is a symbolic link; give the real file name")
    if stat.S_ISDIR(st.st_mode):
        raise OutputPathError(f"{what}: {text!r} is a folder, not a file")
    if not stat.S_ISREG(st.st_mode):
        raise OutputPathError(
            f"{what}: {text!r} exists and is not a regular file (a device, FIFO or socket); "
            "it will not be replaced"
        )
    if not os.access(out, os.W_OK):
        raise OutputPathError(f"{what}: {text!r} is not writable")
    return out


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


@contextlib.contextmanager
def atomic_output(
    path: str | os.PathLike[str],
    mode: str = "w",
    what: str = "output",
    encoding: str | None = "utf-8",
    newline: str | None = None,
) -> Iterator[IO]:
    """Open a temporary file beside `path`; on success rename it over `path`.

    On any exception the temporary file is removed and the target is left as it was.
    """
    out = check_output_path(path, what)
    folder = out.parent if str(out.parent) else Path(".")
    fd, tmp_name = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp", dir=folder)
    binary = "b" in mode
    try:
        with os.fdopen(
            fd,
            mode,
            encoding=None if binary else encoding,
            newline=None if binary else newline,
        ) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        check_output_path(out, what)  # the target may have changed during the work
        os.chmod(tmp_name, 0o666 & ~_umask())
        os.replace(tmp_name, out)
    except OSError as exc:  # disk full, a quota, an I/O error: name the file, keep the old one
        with contextlib.suppress(OSError):
            os.unlink(tmp_name)
        if isinstance(exc, PrismgenError) or getattr(exc, "filename", None):
            raise
        raise OutputPathError(
            f"{what}: cannot write {os.fspath(out)}: {exc.strerror or exc} (it was left as it was)"
        ) from None
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp_name)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path: str | os.PathLike[str], text: str, what: str = "output") -> Path:
    """Write `text` (UTF-8) to `path` atomically; return the path written."""
    with atomic_output(path, "w", what) as fh:
        fh.write(text)
    return Path(path)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes, what: str = "output") -> Path:
    """Write `data` to `path` atomically; return the path written."""
    with atomic_output(path, "wb", what) as fh:
        fh.write(data)
    return Path(path)


# --------------------------------------------------------------------------- input files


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


def is_time_column(name: str) -> bool:
    """Whether a header cell names the time column (s): TIME_COLUMN or one of TIME_ALIASES."""
    return name.strip() in (TIME_COLUMN, *TIME_ALIASES)


def time_column_words() -> str:
    """How a message names the time column: `time` (or t, time_s)."""
    return f"{TIME_COLUMN} (or {', '.join(TIME_ALIASES)})"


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
        problem: Callable[[float], str | None] | None = None,
    ) -> float:
        """A cell as a finite number, else an error naming file, line and column; `problem`
        (e.g. a rule-book `Bound(...).problem`) says what else is wrong with a value."""
        try:
            v = parse_number(cell)
        except ValueError:
            raise InputFileError(f"{self.where(line, column)}: {cell!r} is not a number") from None
        why = "is not a finite number" if not math.isfinite(v) else problem(v) if problem else None
        if why:
            raise InputFileError(f"{self.where(line, column)}: {cell!r} {why}")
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
    `first`: the header must start with these names (e.g. ("time",)); TIME_COLUMN there
    also matches its aliases (`is_time_column`), and the table's header then says TIME_COLUMN.
    """
    name = os.fspath(path)
    text = read_input_text(name, what, max_bytes)
    # strict: an unterminated quote or a quote inside a bare cell is an error, not a cell
    reader = csv.reader(io.StringIO(text, newline=""), strict=True)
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
    if first:
        got = [
            TIME_COLUMN if want == TIME_COLUMN and is_time_column(h) else h
            for want, h in zip(first, header)
        ]
        if got != list(first):
            words = [time_column_words() if f == TIME_COLUMN else f for f in first]
            raise InputFileError(
                f"{what} {name}:{line}: the header must start with {','.join(words)} "
                f"(got {','.join(header[: len(first)])!r})"
            )
        header[: len(first)] = got
        if len(set(header)) != len(header):
            raise InputFileError(f"{what} {name}:{line}: two time columns ({','.join(header)})")
    rows = records[1:]
    for ln, row in rows:
        if len(row) != len(header):
            raise InputFileError(
                f"{what} {name}:{ln}: {len(row)} values, the header has {len(header)}"
            )
    if not rows:
        raise InputFileError(f"{what} {name}: no data rows after the header")
    return CsvTable(name, header, rows)


def parse_number(text: str) -> float:
    """float(text), refusing text that only Python reads as a number ('1_000', ' 1 ')."""
    text = text.strip()
    if "_" in text or len(text) > MAX_CELL_CHARS:
        raise ValueError(text)
    return float(text)
