"""The shipped family `prism`: a member's geometry (prismgen.model.families) form-found into
its equilibrium.

`prism(sides, stages, pattern, ...)` writes the equilibrium it found as the member's
`initial_guess` and says in the file's notes what the form-finding did. Every default
member is P-fold symmetric, stable (paper: under the rig actuation) and free of bar
collisions; the rules that make it so are in docs/topology-format.md, "Families".

The registry reaches `FAMILIES` through the entry point `shipped_families` of the group
`prismgen.topologies` (pyproject.toml), as it reaches a plugin's.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable
from pathlib import Path

from prismgen.errors import PrismgenError
from prismgen.formfind import finder
from prismgen.formfind.finder import FormFindResult
from prismgen.model import families
from prismgen.model.families import (
    ACTIVE_TENSION_N,
    DEFAULT_BAR_LENGTH_M,
    GEOMETRIC_NOTE,
    PASSIVE_TENSION_N,
    scaled_prestress,
    stacked_guess,
)
from prismgen.model.loader import dump_topology
from prismgen.model.topology import Topology
from prismgen.safeio import atomic_write_text, check_output_path

PRESTRESS_LADDER = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 16.0)


def prism(
    sides: int,
    stages: int,
    pattern: str = "paper",
    bar_length_m: float = DEFAULT_BAR_LENGTH_M,
    radius_m: float | None = None,
    *,
    name: str | None = None,
) -> Topology:
    """The prism member with `sides` = P in 3..12 and `stages` = L in 1..6 bar layers, its
    initial guess its form-found equilibrium (`settle`); prismgen.model.families.prism with
    the same arguments gives the geometric guess it starts from. `radius_m` None: the
    default member's shape scaled to the bar length (`families.default_radius`)."""
    topology = families.prism(sides, stages, pattern, bar_length_m, radius_m, name=name)
    if radius_m is None:
        radius_m = families.default_radius(bar_length_m)
    res = settle(topology, sides, stages, pattern, float(bar_length_m), float(radius_m))
    topology = res.topology
    notes = topology.metadata["notes"].replace(GEOMETRIC_NOTE, "")
    notes += _equilibrium_note(topology, res)
    return dataclasses.replace(topology, metadata={**topology.metadata, "notes": notes})


def write_prism(path: str | Path, *args: object, force: bool = False, **kwargs: object) -> Topology:
    """Generate `prism(*args, **kwargs)` and write it as YAML to `path`."""
    path = check_output_path(path, "output")
    if path.exists() and not force:
        raise PrismgenError(f"{path} exists; pass force=True (--force) to overwrite it")
    topology = prism(*args, **kwargs)
    atomic_write_text(path, dump_topology(topology))
    return topology


FAMILIES: dict[str, Callable[..., Topology]] = {"prism": prism}


def settle(topology: Topology, p: int, L: int, pattern: str, l: float, r: float) -> FormFindResult:  # noqa: N803
    """Form-find a member (prismgen.formfind.finder): a FormFindResult whose topology has the
    equilibrium as its guess. Paper members of more than one module start from their
    modules' own equilibria stacked (continuation from a design that works)."""
    if pattern == "snelson":
        return finder.formfind(topology)
    first = last = None
    for scale in PRESTRESS_LADDER:
        if last is None:  # no posture yet: start from the modules' own equilibria
            trial = scaled_prestress(topology, scale)
            if L >= 3:
                trial = _stacked(trial, p, L, l, r, scale)
        else:  # continuation in the prestress from the last posture
            trial = scaled_prestress(last.topology, scale)
        res = finder.formfind(trial, leave_unstable=False, scan=L <= 2 or last is None)
        first = first or res
        if res.converged:
            last = res
            if res.stable and res.feasible and not res.negative_tensions:
                return res
    if last is None:
        return first
    # no symmetric posture stands: the nearest stable one at the default prestress
    return finder.formfind(scaled_prestress(last.topology, 1.0))


@functools.lru_cache(maxsize=64)
def _unit_equilibrium(p: int, L: int, l: float, r: float, scale: float) -> Topology | None:  # noqa: N803
    """The one-module (L = 2) or single-stage (L = 1) paper member at `scale` times the
    default prestress, its guess its equilibrium; None when none is found."""
    unit = families.prism(p, L, "paper", l, r, name=f"unit_p{p}_l{L}")
    res = finder.formfind(scaled_prestress(unit, scale), leave_unstable=False)
    return res.topology if res.converged else None


def _stacked(topology: Topology, p: int, L: int, l: float, r: float, scale: float) -> Topology:  # noqa: N803
    """A tall paper member's guess from its units' equilibria (unchanged if one is missing)."""
    module = _unit_equilibrium(p, 2, l, r, scale)
    single = _unit_equilibrium(p, 1, l, r, scale) if L % 2 else None
    if module is None or (L % 2 and single is None):
        return topology
    return stacked_guess(topology, p, L, module, single)


def _equilibrium_note(topology: Topology, res: FormFindResult) -> str:
    """What the form-finding did, for the file's notes."""
    scales = {
        c.tension_n / {"active": ACTIVE_TENSION_N, "passive": PASSIVE_TENSION_N}[c.kind]
        for c in topology.cables
        if c.kind in ("active", "passive") and c.law == "tension"
    }
    text = (
        f" initial_guess is the form-found equilibrium ({', '.join(res.methods)}; "
        f"{res.actuation} actuation: {'stable' if res.stable else 'NOT stable'}, "
        f"{'no' if res.feasible else 'WITH'} bar collisions; {res.symmetry_note})."
    )
    if len(scales) == 1 and next(iter(scales)) != 1.0:
        text += f" Prestress scaled by {next(iter(scales)):g} (rule: docs, 'Families')."
    elif len(scales) > 1:
        text += " Tensions changed per cable by the form-finding (see changed inputs)."
    return text
