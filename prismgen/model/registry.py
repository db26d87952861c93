"""Shipped and plugin topologies and families.

Shipped topologies are the YAML files in the repository's `topologies/` folder, which a
wheel carries as `prismgen/data/topologies` (see prismgen.paths: the package's copy first,
then a checkout's; $PRISMGEN_TOPOLOGIES_DIR before both). Other packages add topologies and families through the entry
point group ``prismgen.topologies``; each entry point loads either

- a callable returning a mapping name -> path | Topology | callable returning a Topology, or
- a module/object with ``TOPOLOGIES`` (that mapping) and/or ``FAMILIES``
  (name -> generator callable returning a Topology).

The shipped family `prism` form-finds its members, so it lives in prismgen.formfind, above
this layer: the registry loads it by name, like a plugin (entry point `shipped_families`),
when a family is first asked for.

A plugin that fails to load is logged, listed by `broken_plugins()` (and `prismgen list`)
and does not stop the others.
"""

from __future__ import annotations

import functools
import logging
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

from prismgen import paths
from prismgen.errors import PrismgenError
from prismgen.model.loader import load_topology
from prismgen.model.topology import Topology

log = logging.getLogger(__name__)

GROUP = "prismgen.topologies"
SHIPPED_VALUE = "prismgen.model.registry:shipped_topologies"
# The shipped family `prism` form-finds its members: it lives above this layer, in
# prismgen.formfind, and is reached by name, like a plugin (entry point `shipped_families`).
SHIPPED_FAMILIES_VALUE = "prismgen.formfind.families"
# prismgen's own entry points (pyproject.toml), read directly: never loaded as plugins
OWN_ENTRY_POINTS = frozenset({SHIPPED_VALUE, SHIPPED_FAMILIES_VALUE})
SHIPPED_SOURCE = "shipped"
ENV_DIR = "PRISMGEN_TOPOLOGIES_DIR"


@dataclass(frozen=True)
class TopologyEntry:
    """A named topology: `source` says where it comes from ("shipped" or "plugin NAME (dist)")."""

    name: str
    source: str
    path_or_factory: Path | Topology | Callable[[], Any]

    def load(self) -> Topology:
        return _materialise(self.name, self.path_or_factory)


@dataclass(frozen=True)
class FamilyEntry:
    name: str
    source: str
    factory: Callable[..., Topology]


@dataclass(frozen=True)
class BrokenPlugin:
    name: str
    value: str
    error: str


# ---------------------------------------------------------------------------
# Shipped
# ---------------------------------------------------------------------------
def shipped_dir() -> Path:
    """The folder holding the shipped topology files."""
    candidates = [Path(os.environ[ENV_DIR])] if os.environ.get(ENV_DIR) else []
    candidates += paths.shipped_candidates("topologies")
    for candidate in candidates:
        if (candidate / "paper_triangular_2stage.yaml").is_file():
            return candidate
    raise PrismgenError(
        "cannot find the shipped topologies: looked in "
        + ", ".join(str(c) for c in candidates)
        + ". Reinstall prismgen (a wheel carries them in prismgen/data/topologies), install a "
        f"checkout with `pip install -e .`, or set {ENV_DIR} to a folder holding them."
    )


def shipped_topology_paths() -> list[Path]:
    """All shipped topology files, sorted by name."""
    return sorted(shipped_dir().glob("*.yaml"))


def shipped_topologies() -> dict[str, Path]:
    """Entry point `shipped`: name (file stem) -> path of each shipped topology."""
    return {path.stem: path for path in shipped_topology_paths()}


def shipped_families() -> dict[str, Callable[..., Topology]]:
    """Entry point `shipped_families`: name -> generator of each shipped family, loaded by
    name also when prismgen is not installed."""
    entry = metadata.EntryPoint("shipped_families", SHIPPED_FAMILIES_VALUE, GROUP)
    return dict(_read_plugin(entry.load())[1])


# ---------------------------------------------------------------------------
# Plugins
# ---------------------------------------------------------------------------
@dataclass
class _Catalogue:
    topologies: dict[str, TopologyEntry]
    families: dict[str, FamilyEntry]
    broken: list[BrokenPlugin]


def _entry_points() -> list[metadata.EntryPoint]:
    return sorted(metadata.entry_points(group=GROUP), key=lambda ep: ep.name)


def _plugin_source(ep: metadata.EntryPoint) -> str:
    dist = getattr(ep, "dist", None)
    dist_name = f" from {dist.name} {dist.version}" if dist is not None else ""
    return f"plugin {ep.name}{dist_name}"


def _read_plugin(obj: Any) -> tuple[Mapping[str, Any], Mapping[str, Any]]:
    topologies = getattr(obj, "TOPOLOGIES", None)
    families = getattr(obj, "FAMILIES", None)
    if topologies is None and families is None:
        if not callable(obj):
            raise TypeError(
                f"entry point object {obj!r} is neither callable nor has TOPOLOGIES/FAMILIES"
            )
        topologies = obj()
    topologies = topologies if topologies is not None else {}
    families = families if families is not None else {}
    for label, value in (("TOPOLOGIES", topologies), ("FAMILIES", families)):
        if not isinstance(value, Mapping):
            raise TypeError(f"{label} must be a mapping name -> ..., got {type(value).__name__}")
    for name, value in topologies.items():
        if not isinstance(name, str):
            raise TypeError(f"topology name {name!r} is not a string")
        if not isinstance(value, str | os.PathLike | Topology) and not callable(value):
            raise TypeError(f"topology {name!r}: expected a path, Topology or callable")
    for name, value in families.items():
        if not isinstance(name, str) or not callable(value):
            raise TypeError(f"family {name!r}: expected a name -> callable")
    return topologies, families


@functools.lru_cache(maxsize=1)
def _catalogue() -> _Catalogue:
    cat = _Catalogue({}, {}, [])
    try:
        for name, path in shipped_topologies().items():
            cat.topologies[name] = TopologyEntry(name, SHIPPED_SOURCE, path)
    except PrismgenError as exc:
        log.warning("%s", exc)
        cat.broken.append(BrokenPlugin("shipped", SHIPPED_VALUE, str(exc)))
    for ep in _entry_points():
        if ep.value in OWN_ENTRY_POINTS:
            continue  # added above (families: by _families), also when prismgen is not installed
        source = _plugin_source(ep)
        try:
            topologies, families = _read_plugin(ep.load())
        except Exception as exc:  # a broken plugin must not stop the others
            message = f"{type(exc).__name__}: {exc}"
            log.warning("topology plugin %r (%s) failed to load: %s", ep.name, ep.value, message)
            cat.broken.append(BrokenPlugin(ep.name, ep.value, message))
            continue
        for name, value in topologies.items():
            if name in cat.topologies:
                log.warning(
                    "plugin %r: topology %r already comes from %s; ignored",
                    ep.name,
                    name,
                    cat.topologies[name].source,
                )
                continue
            if isinstance(value, str | os.PathLike):
                value = Path(value)
            cat.topologies[name] = TopologyEntry(name, source, value)
        for name, factory in families.items():
            if name in cat.families:
                log.warning(
                    "plugin %r: family %r already comes from %s; ignored",
                    ep.name,
                    name,
                    cat.families[name].source,
                )
                continue
            cat.families[name] = FamilyEntry(name, source, factory)
    return cat


@functools.lru_cache(maxsize=1)
def _families() -> dict[str, FamilyEntry]:
    """The shipped families, then the plugins'. Loaded when a family is asked for, not with
    the topologies: the shipped ones bring the form-finding."""
    out: dict[str, FamilyEntry] = {}
    try:
        shipped = shipped_families()
    except Exception as exc:  # reported like a broken plugin: the topologies still load
        message = f"{type(exc).__name__}: {exc}"
        log.warning("the shipped families (%s) failed to load: %s", SHIPPED_FAMILIES_VALUE, message)
        _catalogue().broken.append(
            BrokenPlugin("shipped_families", SHIPPED_FAMILIES_VALUE, message)
        )
        shipped = {}
    for name, factory in shipped.items():
        out[name] = FamilyEntry(name, SHIPPED_SOURCE, factory)
    for name, entry in _catalogue().families.items():
        if name in out:
            log.warning("%s: family %r is a shipped one; ignored", entry.source, name)
            continue
        out[name] = entry
    return out


def refresh() -> None:
    """Forget the cached catalogue (after installing a plugin, in tests)."""
    _catalogue.cache_clear()
    _families.cache_clear()


# ---------------------------------------------------------------------------
# Public API
# ---------------------------------------------------------------------------
def list_topologies() -> list[TopologyEntry]:
    return list(_catalogue().topologies.values())


def list_families() -> list[FamilyEntry]:
    return list(_families().values())


def broken_plugins() -> list[BrokenPlugin]:
    _families()  # a broken shipped family is listed too
    return list(_catalogue().broken)


def get_family(name: str) -> FamilyEntry:
    families = _families()
    if name not in families:
        known = ", ".join(sorted(families)) or "none"
        raise PrismgenError(f"unknown topology family {name!r} (known: {known})")
    return families[name]


def _materialise(name: str, value: Any) -> Topology:
    if isinstance(value, Topology):
        return value
    if isinstance(value, str | os.PathLike):
        return load_topology(value)
    try:
        result = value()
    except PrismgenError:
        raise
    except Exception as exc:
        raise PrismgenError(
            f"topology {name!r}: its factory failed ({type(exc).__name__}: {exc})"
        ) from exc
    if isinstance(result, str | os.PathLike):
        return load_topology(result)
    if not isinstance(result, Topology):
        raise PrismgenError(
            f"topology {name!r}: factory returned {type(result).__name__}, not a Topology"
        )
    return result


def get_topology(name: str) -> Topology:
    """The topology registered under `name` (shipped or plugin)."""
    topologies = _catalogue().topologies
    if name not in topologies:
        known = ", ".join(sorted(topologies)) or "none"
        raise PrismgenError(f"unknown topology {name!r} (known: {known})")
    return topologies[name].load()


def load_any(name_or_path: str | os.PathLike[str]) -> Topology:
    """Load a file if `name_or_path` is (or looks like) a path, else a registered topology."""
    text = str(name_or_path)
    looks_like_path = (
        isinstance(name_or_path, os.PathLike)
        or text.endswith((".yaml", ".yml"))
        or os.sep in text
        or "/" in text
    )
    if looks_like_path or Path(text).exists():
        return load_topology(text)
    topologies = _catalogue().topologies
    if text in topologies:
        return topologies[text].load()
    known = ", ".join(sorted(topologies)) or "none"
    raise PrismgenError(f"{text!r} is neither a file nor a registered topology (known: {known})")
