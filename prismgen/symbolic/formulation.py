"""The formulation interface: what sits between a topology and its printed module.

A formulation turns a topology into the body of a generated module (straight-line NumPy
code printed with prismgen.symbolic.printer) and names the source files whose digest makes old
modules stale. prismgen.symbolic.codegen prints, caches and loads modules of any formulation; the
runtime (prismgen.api, prismgen.paper.robot) only loads printed modules. Arrows point one
way: topology -> formulation -> printer -> generated module <- runtime. No formulation
imports the runtime.

    class MyFormulation:
        name = "mine"
        sources = FORMULATION_SOURCES["mine"]  # registered below, with FORMULATION_MODULES
        def render_body(self, topology) -> str: ...
"""

from __future__ import annotations

import importlib
from typing import Protocol

from prismgen.errors import GeneratedCodeError
from prismgen.model.topology import Topology


class Formulation(Protocol):
    name: str
    sources: tuple[
        str, ...
    ]  # files (relative to the prismgen package) whose digest goes in the banner

    def render_body(self, topology: Topology) -> str:
        """The module body (everything after the banner); imports only numpy and math."""
        ...


# name -> module that defines FORMULATION (imported on first use: sympy is slow to load)
FORMULATION_MODULES = {
    "general": "prismgen.symbolic.general",
    "paper": "prismgen.symbolic.paper",
}

# name -> the files (relative to the prismgen package) whose digest goes in a module's
# banner; here, not on the formulation objects, so that checking whether a module is
# current imports no formulation (and no sympy). Each formulation's `sources` is this entry.
FORMULATION_SOURCES = {
    "general": (
        "model/topology.py",
        "symbolic/derive.py",
        "symbolic/printer.py",
        "symbolic/general.py",
        "symbolic/runtime.py",
        "symbolic/spec.py",
    ),
    "paper": (
        "symbolic/paper.py",
        "model/paper_names.py",
        "symbolic/printer.py",
        "symbolic/spec.py",
    ),
}


def formulation_sources(name: str) -> tuple[str, ...]:
    """The source files of formulation `name` (GeneratedCodeError for an unknown name)."""
    try:
        return FORMULATION_SOURCES[name]
    except KeyError:
        known = ", ".join(FORMULATION_MODULES)
        raise GeneratedCodeError(f"unknown formulation {name!r} (use {known})") from None


def get_formulation(name: str) -> Formulation:
    try:
        module = FORMULATION_MODULES[name]
    except KeyError:
        known = ", ".join(FORMULATION_MODULES)
        raise GeneratedCodeError(f"unknown formulation {name!r} (use {known})") from None
    return importlib.import_module(module).FORMULATION
