"""Generated modules cached by content, for many designs built in memory (`prismgen sweep`).

`prismgen.symbolic.codegen` keys a module by the topology's name and file; a design sweep builds
hundreds of topologies in memory, many differing only in numbers the generated code takes
as inputs (tensions, stiffness, masses' values are inputs; so are guesses). Here the key is
the *structure*: the topology with those numbers blanked, plus the generator's digest, so
designs that share a structure share one module, on whatever machine a task runs (each
machine keys its own cache the same way: a Dask worker elsewhere generates once per
structure). A module is written atomically and checked against its BODY_SHA256 when read.

One cache policy with prismgen.symbolic.codegen (which caches by path, for files): a
module is used only when its body is intact (`codegen.body_intact`) and it was written
by this generator (its digest is part of the key here, checked in the banner there).
"""

from __future__ import annotations

import dataclasses
import hashlib
import re
import threading
from pathlib import Path
from types import ModuleType

import prismgen
from prismgen import paths
from prismgen.model.topology import Topology
from prismgen.safeio import atomic_write_text
from prismgen.symbolic import codegen

_LOADED: dict[str, ModuleType] = {}
_LOCK = threading.Lock()


def structure_key(topology: Topology, formulation: str = "general") -> str:
    """SHA-256 of what the generated code depends on: the topology without its cable values,
    guesses, metadata, bar diameter and origin, with the generator's own digest."""
    cables = tuple(
        dataclasses.replace(
            c, tension_n=None, stiffness_n_per_m=None, rest_length_m=None, length_m=None
        )
        for c in topology.cables
    )
    bare = dataclasses.replace(
        topology,
        cables=cables,
        initial_guess={},
        initial_nodes={},
        metadata={},
        bar_diameter_m=0.0,
        actuation="tension",  # (laws are inputs of the generated code)
        source_path=None,
        source_sha256=None,
    )
    h = hashlib.sha256(repr(bare).encode())
    h.update(formulation.encode())
    h.update(codegen.generator_sha256(formulation).encode())
    h.update(prismgen.__version__.encode())
    return h.hexdigest()


def content_dir() -> Path:
    return paths.user_cache_dir() / "codegen" / "content"


def module_file(topology: Topology, formulation: str = "general") -> Path:
    safe = re.sub(r"[^A-Za-z0-9_]", "_", topology.name)[:60]
    return content_dir() / f"{safe}__{structure_key(topology, formulation)[:24]}__{formulation}.py"


def load(topology: Topology, formulation: str = "general") -> tuple[ModuleType, bool]:
    """(the generated module for this structure, whether it was generated now)."""
    path = module_file(topology, formulation)
    key = str(path)
    with _LOCK:
        if key in _LOADED:
            return _LOADED[key], False
        generated = False
        text = path.read_text() if path.exists() else None
        if text is None or not codegen.body_intact(text):
            text = codegen.render(topology, formulation)
            _write(path, text)
            generated = True
        module = codegen.import_module_file(path, f"prismgen_content_{path.stem}")
        _LOADED[key] = module
        return module, generated


def install(topology: Topology, text: str, formulation: str = "general") -> bool:
    """Put a module text shipped with a task into this machine's cache, if there is none yet
    and the text is intact and current for this prismgen (else it is ignored, and `load`
    generates). True if it was written."""
    path = module_file(topology, formulation)
    if path.exists():
        return False
    header = codegen.read_header(text)
    if not codegen.body_intact(text) or header.get("FORMULATION") != formulation:
        return False
    if header.get("PRISMGEN_VERSION") != prismgen.__version__:
        return False
    if header.get("GENERATOR_SHA256") != codegen.generator_sha256(formulation):
        return False
    _write(path, text)
    return True


def _write(path: Path, text: str) -> None:
    """Atomically (workers sharing a cache never read half a module)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, text, what="generated module")
