"""A tiny prismgen plugin used by prismgen's tests (tests/test_registry.py)."""

from __future__ import annotations

from pathlib import Path

from prismgen.formfind.families import prism

HERE = Path(__file__).resolve().parent


def pentagon_tower(stages: int = 2, **kwargs):
    """A plugin family: Snelson pentagonal towers of `stages` stages."""
    kwargs.setdefault("name", f"plugin_pentagon_tower_{stages}")
    return prism(5, stages, "snelson", **kwargs)


TOPOLOGIES = {"plugin_snelson_p5": HERE / "plugin_snelson_p5.yaml"}
FAMILIES = {"pentagon_tower": pentagon_tower}
