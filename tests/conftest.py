"""Shared test set-up."""

from __future__ import annotations

from prismgen import codegen
from prismgen.loader import load_topology
from prismgen.registry import shipped_topology_paths


def _committed_module_problems() -> dict[str, str]:
    """Read before any test runs (tests regenerate stale modules as a side effect)."""
    out = {}
    for path in shipped_topology_paths():
        topology = load_topology(path)
        forms = ("general", "paper") if path.stem == "paper_triangular_2stage" else ("general",)
        for formulation in forms:
            module = codegen.module_path(topology, formulation)
            text = module.read_text() if module.exists() else None
            problem = (
                "missing"
                if text is None
                else codegen.check_module_text(text, topology, formulation)
            )
            if problem:
                out[f"{module.name}"] = problem
    return out


COMMITTED_MODULE_PROBLEMS = _committed_module_problems()
