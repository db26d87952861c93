"""Print, cache and load one importable NumPy module per topology and formulation.

A formulation (prismgen.symbolic.formulation) renders a module's body; this module adds the banner
(generator, topology hash, versions, "do not edit"), writes it where it belongs (the
shipped codegen/ or the user's cache), checks it on load and regenerates it when stale.
The printed modules import numpy, math and their runtime (prismgen.symbolic.runtime).
See docs/formulation.md.

Deciding whether a module is current (`check_module_text`, `generator_sha256`) and
loading it import no sympy: only rendering does (through the formulation, imported by
name on first use). This module caches modules by path (the topology's file);
prismgen.symbolic.modcache caches them by structure (designs built in memory) with the
public helpers here (`read_header`, `body_intact`, `import_module_file`): one policy,
a module is used only when its body matches BODY_SHA256 and its banner this generator.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import importlib.util
import logging
import os
import re
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

import prismgen
from prismgen import paths
from prismgen.errors import GeneratedCodeError
from prismgen.model.quantities import CABLE_QUANTITIES, LAWS
from prismgen.model.topology import Topology
from prismgen.paths import PACKAGE_DIR
from prismgen.symbolic.formulation import formulation_sources, get_formulation

log = logging.getLogger(__name__)

GENERATOR = "prismgen.symbolic.codegen"
BODY_MARKER = "# ---- generated body below; its SHA-256 is BODY_SHA256 above ----\n"


def codegen_dir(topology: Topology | None = None) -> Path:
    """Where a topology's generated module lives.

    $PRISMGEN_CODEGEN_DIR if set; the shipped codegen/ for the shipped topologies (in the
    installed package or the checkout, see prismgen.paths: those modules ship with them);
    otherwise the per-user cache, so that solving your own YAML file never writes into the
    package.
    """
    env = os.environ.get("PRISMGEN_CODEGEN_DIR")
    if env:
        return Path(env)
    if topology is not None and topology.source_path:
        if paths.is_shipped_topology(topology.source_path):
            return paths.shipped_dir("codegen")
    return paths.user_cache_dir() / "codegen"


def module_path(
    topology: Topology, formulation: str = "general", directory: Path | None = None
) -> Path:
    safe = re.sub(r"[^A-Za-z0-9_]", "_", topology.name)
    directory = directory or codegen_dir(topology)
    if not paths.is_shipped_codegen_dir(directory):
        # different files may share a topology name: key the cache on where it came from
        origin = str(Path(topology.source_path).resolve()) if topology.source_path else "<memory>"
        safe += "_" + hashlib.sha256(origin.encode()).hexdigest()[:8]
    return directory / f"{safe}__{formulation}.py"


def shipped_variant_path(topology: Topology, formulation: str = "general") -> Path | None:
    """Where a ready-made module for a topology built in memory would ship, or None.

    Variants that a shipped command builds from a shipped topology (the reference case's
    mirrored wirings) ship in codegen/ under their name and content hash, so an installed
    package runs them without generating. `ship_module` writes one there.
    """
    if topology.source_path is not None:
        return None
    try:
        folder = paths.shipped_dir("codegen")
    except GeneratedCodeError:
        return None
    except Exception:  # no shipped folder at all (a broken install): nothing ships
        return None
    safe = re.sub(r"[^A-Za-z0-9_]", "_", topology.name)
    digest = topology_sha256(topology).removeprefix("memory-")[:12]
    return folder / f"{safe}__{digest}__{formulation}.py"


def ship_module(topology: Topology, formulation: str = "general") -> Path:
    """Generate a built-in-memory topology's module into the shipped codegen/ (maintainers)."""
    path = shipped_variant_path(topology, formulation)
    if path is None:
        raise GeneratedCodeError(f"{topology.name} comes from a file: use `prismgen generate`")
    path.write_text(render(topology, formulation))
    return path


def topology_sha256(topology: Topology) -> str:
    """The SHA-256 of the topology file's bytes; for a topology built in memory, of its repr."""
    if topology.source_sha256:
        return topology.source_sha256
    return "memory-" + hashlib.sha256(repr(topology).encode()).hexdigest()


@functools.cache
def generator_sha256(formulation: str) -> str:
    """Digest of the generator's own source: a changed generator makes old modules stale
    (read once per process; no formulation is imported)."""
    h = hashlib.sha256()
    for name in (*formulation_sources(formulation), "symbolic/codegen.py"):
        h.update((PACKAGE_DIR / name).read_bytes())
    # the input layout has one selector per law and one value per quantity: a law added to
    # the rule book makes every module stale (the laws' arithmetic is runtime, not printed)
    h.update(repr((LAWS, CABLE_QUANTITIES)).encode())
    return h.hexdigest()


def _sympy_version() -> str:
    try:
        return importlib.metadata.version("sympy")
    except importlib.metadata.PackageNotFoundError:
        return "unknown"


def _banner(topology: Topology, formulation: str, body: str) -> str:
    body_hash = hashlib.sha256(body.encode()).hexdigest()
    return (
        f"# Generated by {GENERATOR} (prismgen {prismgen.__version__}, sympy {_sympy_version()}).\n"
        "# Do NOT edit by hand: edit the topology and run `prismgen generate FILE --force`.\n"
        f"# topology: {topology.name} from {Path(topology.source_path).name if topology.source_path else '<memory>'}\n"
        f"TOPOLOGY_SHA256 = {topology_sha256(topology)!r}\n"
        f"FORMULATION = {formulation!r}\n"
        f"PRISMGEN_VERSION = {prismgen.__version__!r}\n"
        f"SYMPY_VERSION = {_sympy_version()!r}\n"
        f"GENERATOR_SHA256 = {generator_sha256(formulation)!r}\n"
        f"BODY_SHA256 = {body_hash!r}\n" + BODY_MARKER
    )


# --------------------------------------------------------------------- load/cache


def read_header(text: str) -> dict[str, str]:
    """The banner's NAME = 'value' lines of a module text ({} when it has no banner)."""
    head, sep, _ = text.partition(BODY_MARKER)
    if not sep:
        return {}
    out = {}
    for line in head.splitlines():
        m = re.match(r"^([A-Z_0-9]+) = '(.*)'$", line)
        if m:
            out[m.group(1)] = m.group(2)
    return out


def check_module_text(text: str, topology: Topology, formulation: str) -> str | None:
    """None if the text is a valid, current module for this topology, else why not."""
    header = read_header(text)
    if not header:
        return "it has no prismgen banner"
    if not body_intact(text):
        return "it was edited by hand (its body does not match BODY_SHA256)"
    if header.get("TOPOLOGY_SHA256") != topology_sha256(topology):
        return "it is stale (generated from a different version of the topology file)"
    if header.get("FORMULATION") != formulation:
        return f"it is for formulation {header.get('FORMULATION')!r}"
    if header.get("PRISMGEN_VERSION") != prismgen.__version__:
        return f"it was generated by prismgen {header.get('PRISMGEN_VERSION')}"
    if header.get("GENERATOR_SHA256") != generator_sha256(formulation):
        return "it is stale (the generator's source changed since it was written)"
    return None


def body_intact(text: str) -> bool:
    """True when a module text has a banner and its body matches the banner's BODY_SHA256."""
    header = read_header(text)
    body = text.partition(BODY_MARKER)[2]
    return bool(header) and hashlib.sha256(body.encode()).hexdigest() == header.get("BODY_SHA256")


def import_module_file(path: Path, name: str) -> ModuleType:
    """Import the module file at `path` under `name` (not left in sys.modules)."""
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@dataclass
class GenerationReport:
    path: Path
    sha256: str | None
    seconds: float
    regenerated: bool
    reason: str | None


def render(topology: Topology, formulation: str) -> str:
    """The full text of a generated module: the banner, then the formulation's body."""
    body = get_formulation(formulation).render_body(topology)
    return _banner(topology, formulation, body) + body


def generate(
    topology: Topology,
    formulation: str = "general",
    force: bool = False,
    directory: Path | None = None,
) -> GenerationReport:
    """Write the module if it is missing, stale, hand-edited or `force`; report what happened."""
    path = module_path(topology, formulation, directory)
    reason = "forced" if force else None
    if path.exists() and not force:
        reason = check_module_text(path.read_text(), topology, formulation)
        if reason is None:
            return GenerationReport(path, topology_sha256(topology), 0.0, False, None)
        log.warning("regenerating %s: %s", path, reason)
    start = time.perf_counter()
    text = render(topology, formulation)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
    return GenerationReport(
        path, topology_sha256(topology), time.perf_counter() - start, True, reason or "missing"
    )


_LOADED: dict[tuple[str, str], ModuleType] = {}


def load_generated(
    topology: Topology,
    formulation: str = "general",
    regenerate: bool = True,
    directory: Path | None = None,
) -> ModuleType:
    """Import the generated module for a topology, regenerating it if needed.

    With regenerate=False a missing, stale or edited module raises GeneratedCodeError.
    """
    path = module_path(topology, formulation, directory)
    shipped = shipped_variant_path(topology, formulation) if directory is None else None
    if shipped is not None and shipped.exists() and not os.environ.get("PRISMGEN_CODEGEN_DIR"):
        if check_module_text(shipped.read_text(), topology, formulation) is None:
            path = shipped  # a variant that ships ready-made (read only, never regenerated)
    key = (str(path), topology_sha256(topology))
    cached = _LOADED.get(key)
    if cached is not None and path.exists():
        if path.stat().st_mtime_ns == getattr(cached, "_PRISMGEN_MTIME", None):
            return cached
    text = path.read_text() if path.exists() else None
    problem = "it is missing" if text is None else check_module_text(text, topology, formulation)
    if problem is not None:
        if not regenerate:
            raise GeneratedCodeError(f"generated module {path} cannot be used: {problem}")
        generate(topology, formulation, force=True, directory=directory)
    name = f"prismgen_generated_{path.stem}"
    module = import_module_file(path, name)
    module._PRISMGEN_MTIME = path.stat().st_mtime_ns
    sys.modules.pop(name, None)
    _LOADED[key] = module
    return module
