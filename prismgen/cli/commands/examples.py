"""`prismgen examples DIR [--force]`: copy the shipped examples into a folder."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from prismgen import paths
from prismgen.safeio import OutputPathError, atomic_write_bytes, check_output_path, output_folder


def configure_examples(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen examples`."""
    p.description = (
        "Copy the shipped examples (the sweep specs, the motion tables, the measured posture "
        "and the example scripts) into DIR, so that commands such as `prismgen sweep "
        "examples/sweep_small.yaml` run without a checkout: `prismgen examples examples`. "
        "Exit 0 copied, 2 a file would be replaced (without --force) or DIR is unusable."
    )
    p.add_argument("folder", metavar="DIR", help="folder to copy into, created if missing")
    p.add_argument(
        "--force",
        action="store_true",
        help="replace files of the same names in DIR (default: refuse, copy nothing)",
    )
    p.set_defaults(func=cmd_examples)


def example_files() -> list[Path]:
    """The shipped example files, relative to the shipped examples folder."""
    source = paths.shipped_dir("examples")
    return sorted(
        f.relative_to(source)
        for f in source.rglob("*")
        if f.is_file() and "__pycache__" not in f.parts and f.suffix != ".pyc"
    )


def cmd_examples(args: argparse.Namespace) -> int:
    source = paths.shipped_dir("examples")
    out = output_folder(args.folder, "DIR")
    if out.exists() and os.path.samefile(out, source):
        raise OutputPathError(f"DIR: {args.folder!r} is the shipped examples folder itself")
    files = example_files()
    existing = [f for f in files if (out / f).exists() or (out / f).is_symlink()]
    if existing and not args.force:
        names = ", ".join(str(f) for f in existing)
        raise OutputPathError(
            f"DIR: {args.folder!r} already has {names}; nothing copied (--force replaces them)"
        )
    for f in existing:
        check_output_path(out / f, "DIR")  # never through a symlink, onto a folder or a device
    for f in files:
        (out / f).parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(out / f, (source / f).read_bytes(), "DIR")
    print(f"copied {len(files)} example files into {out}: {', '.join(str(f) for f in files)}")
    return 0
