"""Output files, checked before the work starts and written atomically.

Every command that writes a file checks its path first (`check_output_path`), so a bad path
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
import os
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO

from prismgen.errors import PrismgenError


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
