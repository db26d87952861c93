"""Where prismgen's own files are: the shipped data, and the per-user cache.

The repository keeps the shipped topologies, their generated modules, the rig files and the
examples in its top-level `topologies/`, `codegen/`, `hardware/` and `examples/` folders. A
wheel carries the same folders as `prismgen/data/<name>/` (pyproject.toml maps them there), so
that an installed
package finds them without a checkout. The package's copy comes first; a checkout (or an
editable install, which imports the package from the checkout) falls back to the top level.
"""

from __future__ import annotations

import os
from pathlib import Path

from prismgen.errors import PrismgenError

PACKAGE_DIR = Path(__file__).resolve().parent
CHECKOUT_DIR = PACKAGE_DIR.parent
SHIPPED = ("topologies", "codegen", "hardware", "examples")
CACHE_ENV = "PRISMGEN_CACHE_DIR"


def shipped_candidates(name: str) -> list[Path]:
    """Where the shipped folder `name` may be, in the order they are tried."""
    if name not in SHIPPED:
        raise ValueError(f"unknown shipped folder {name!r} (known: {', '.join(SHIPPED)})")
    out = [PACKAGE_DIR / "data" / name]
    # the package's parent is a checkout only if it holds the project file (in an installed
    # wheel it is site-packages, where another distribution may own a `codegen` folder)
    if (CHECKOUT_DIR / "pyproject.toml").is_file():
        out.append(CHECKOUT_DIR / name)
    return out


def shipped_dir(name: str) -> Path:
    """The folder holding the shipped `name` (one of SHIPPED): in the package, else the checkout."""
    candidates = shipped_candidates(name)
    for candidate in candidates:
        if candidate.is_dir():
            return candidate
    raise PrismgenError(
        f"cannot find prismgen's shipped {name}/: looked in "
        + ", ".join(str(c) for c in candidates)
        + ". Reinstall prismgen (a wheel carries it in prismgen/data/), or install a checkout "
        "with `pip install -e .`."
    )


def is_shipped_topology(path: str | os.PathLike[str]) -> bool:
    """True if `path` lies in the shipped topologies folder (its module is shipped too)."""
    try:
        shipped = shipped_dir("topologies").resolve()
    except PrismgenError:
        return False
    return Path(path).resolve().is_relative_to(shipped)


def is_shipped_codegen_dir(directory: str | os.PathLike[str]) -> bool:
    """True if `directory` is the shipped codegen folder (modules there are named plainly)."""
    try:
        return Path(directory).resolve() == shipped_dir("codegen").resolve()
    except PrismgenError:
        return False


def user_cache_dir() -> Path:
    """The per-user cache: $PRISMGEN_CACHE_DIR, else $XDG_CACHE_HOME/prismgen, else
    ~/.cache/prismgen. Modules generated for the user's own files go to its codegen/."""
    env = os.environ.get(CACHE_ENV)
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "prismgen"
