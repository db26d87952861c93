"""Mass lumping: where a topology's masses act.

Every node carries its own mass; a bar's mass acts at its midpoint, so half of it at each
end; a free plate's mass acts at its centre of mass ("{plate}.com"). The symbolic model
(prismgen/symbolic/derive.py, its POINT_MASS_MAP) and form-finding's node model lump the
same way; `mass_shares` is the rule, `lumped_masses` its values.
"""

from __future__ import annotations

from prismgen.model.topology import Topology

BAR_END_SHARE = 0.5  # of a bar's mass, at each of its two ends


def mass_shares(topology: Topology) -> dict[str, list[tuple[str, float]]]:
    """Per point (node name or "{plate}.com"): (mass input name, weight) pairs."""
    out: dict[str, list[tuple[str, float]]] = {
        n: [(f"{n}.mass", 1.0)] for n in topology.node_names()
    }
    for bar in topology.bars:
        for end in bar.ends:
            out[end].append((f"{bar.name}.mass", BAR_END_SHARE))
    for body in topology.bodies:
        if body.kind == "free":
            out[f"{body.name}.com"] = [(f"{body.name}.mass", 1.0)]
    return out


def mass_values(topology: Topology) -> dict[str, float]:
    """The mass inputs of a topology by name (kg): NODE.mass, BAR.mass, PLATE.mass."""
    out = {f"{n}.mass": topology.node_mass(n) for n in topology.node_names()}
    out.update({f"{b.name}.mass": b.mass_kg for b in topology.bars})
    out.update({f"{b.name}.mass": b.mass_kg for b in topology.bodies if b.kind == "free"})
    return out


def lumped_masses(topology: Topology) -> dict[str, float]:
    """Mass (kg) at each point of `mass_shares`."""
    values = mass_values(topology)
    return {
        point: sum(values[name] * w for name, w in shares)
        for point, shares in mass_shares(topology).items()
    }
