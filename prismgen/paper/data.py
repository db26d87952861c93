"""The paper's published numbers (Tables 1-3), read from prismgen/data/paper/*.csv.

This is the only place they are read; nothing else in prismgen retypes them.
"""

from __future__ import annotations

import csv
import functools
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from prismgen.model.registry import shipped_topology_paths

# The paper robot's wires (topologies/paper_triangular_2stage.yaml): the actives, which the
# rig's motors drive, and the passives, springs on the rig.
ACTIVE = ("a1", "a2", "a3")
PASSIVE = ("p1", "p2", "p3")
NODE_ORDER = ("n01", "n02", "n03", "n11", "n12", "n13", "n1a", "n1b", "n1c", "n21", "n22", "n23")


def paper_topology_path() -> Path:
    """The shipped topology file of the paper's robot."""
    return next(p for p in shipped_topology_paths() if p.stem == "paper_triangular_2stage")


def _rows(name: str) -> list[dict[str, str]]:
    text = resources.files("prismgen").joinpath("data", "paper", name).read_text()
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.startswith("#")]
    return list(csv.DictReader(lines))


def source(name: str) -> str:
    """The header comment of a data file (table number, section, caveats)."""
    text = resources.files("prismgen").joinpath("data", "paper", name).read_text()
    return " ".join(ln.lstrip("# ").strip() for ln in text.splitlines() if ln.startswith("#"))


@functools.cache
def table1() -> dict[str, float]:
    """Table 1 parameters in SI: symbol -> value."""
    return {r["symbol"]: float(r["value"]) for r in _rows("table1.csv")}


@dataclass(frozen=True)
class Table2:
    simulation: dict[str, np.ndarray]  # node -> xyz in m
    experiment: dict[str, np.ndarray]
    groups: dict[str, str]

    def column(self, name: str) -> dict[str, np.ndarray]:
        return {"simulation": self.simulation, "experiment": self.experiment}[name]


@functools.cache
def table2() -> Table2:
    """Table 2 node positions in m, both columns, exactly as printed (n1b included)."""
    sim, exp, groups = {}, {}, {}
    for r in _rows("table2.csv"):
        n = r["node"]
        sim[n] = np.array([float(r[f"sim_{c}"]) for c in "xyz"]) / 1000.0
        exp[n] = np.array([float(r[f"exp_{c}"]) for c in "xyz"]) / 1000.0
        groups[n] = r["group"]
    return Table2(sim, exp, groups)


def table2_as_read(column: str = "simulation") -> dict[str, np.ndarray]:
    """Table 2 with the one reading we change: n1b's x taken as negative, in both columns.

    The robot's 3-fold symmetry puts n1b near x = -123 mm (from n1a and n1c, in either
    column); the printed +135 (simulation) and +122 (experiment) place it 13-15 mm from
    n1a, and the printed Difference column (13 mm in x) is consistent with both having
    lost the same sign.
    """
    nodes = {k: v.copy() for k, v in table2().column(column).items()}
    nodes["n1b"][0] = -abs(nodes["n1b"][0])
    return nodes


@functools.cache
def table3() -> dict[str, float]:
    """Table 3 average node errors over the motion, in m."""
    return {r["node"]: float(r["average_error_mm"]) / 1000.0 for r in _rows("table3.csv")}


# The report's one error statistic: the distance between model and table node, averaged over
# the nine nodes that move (the base nodes are fixed by the geometry), with the largest.
MOVING_NODES = ("n11", "n12", "n13", "n1a", "n1b", "n1c", "n21", "n22", "n23")


def node_error(
    model: dict[str, np.ndarray], table: dict[str, np.ndarray], nodes=MOVING_NODES
) -> dict:
    """Mean and max node distance (m) over `nodes` (default: the nine moving nodes)."""
    dist = {n: float(np.linalg.norm(np.asarray(model[n]) - np.asarray(table[n]))) for n in nodes}
    return {
        "mean_m": float(np.mean(list(dist.values()))),
        "max_m": float(max(dist.values())),
        "distance_m": dist,
    }
