"""The cables' friction state from a file (`solve --history FILE`, `motion --history FILE`).

Two forms:

- a motion CSV written by `prismgen motion` (prismgen.io.motion_table): its last row's node
  positions give the segment lengths, its `CABLE.NODE.contact` columns each contact's mode
  (`stick`, or `slip+` / `slip-`: the direction the wire slid, toward the route's end or
  its start; a plain `slip` counts as sticking, the direction being unknown);
- JSON: `solve --json` output (its `friction_state`) or that object itself:
  `{"segment_lengths_m": {cable: [m, ...]}, "modes": {cable: [0|1|-1, ...]}}`.

Every friction cable of the topology must be given, with one length per segment (positive,
finite, m) and one mode per contact; anything else is refused naming the file and the place.
"""

from __future__ import annotations

import json
import math
import os

import numpy as np

from prismgen.model.topology import Topology
from prismgen.safeio import InputFileError, read_csv, read_input_text
from prismgen.statics.friction import FrictionPlan, FrictionState, state_from_nodes

MODE_WORDS = {"stick": 0, "slip": 0, "slip+": 1, "slip-": -1}


def contact_column(cable: str, node: str) -> str:
    """The motion CSV's column of one contact's state."""
    return f"{cable}.{node}.contact"


def mode_word(state: str, direction: int) -> str:
    """stick, slip+ or slip- (the CSV's words for a contact's mode)."""
    if state == "stick":
        return "stick"
    return "slip+" if direction > 0 else "slip-"


def friction_history(path: str, plan: FrictionPlan, topology: Topology) -> FrictionState:
    """A FrictionState for `plan`'s cables from a motion CSV or a JSON state (see above)."""
    name = os.fspath(path)
    text = read_input_text(name, "--history")
    if text.lstrip().startswith("{"):
        return _from_json(name, text, plan)
    return _from_csv(name, plan, topology)


def _from_json(name: str, text: str, plan: FrictionPlan) -> FrictionState:
    try:
        data = json.loads(text)
    except (ValueError, RecursionError) as exc:
        raise InputFileError(f"--history {name}: not valid JSON ({exc})") from None
    if isinstance(data, dict) and isinstance(data.get("friction_state"), dict):
        data = data["friction_state"]
    if not isinstance(data, dict) or not isinstance(data.get("segment_lengths_m"), dict):
        raise InputFileError(
            f"--history {name}: expected a friction state (segment_lengths_m, modes) or "
            "`prismgen solve --json` output with friction_state"
        )
    lengths, modes = data["segment_lengths_m"], data.get("modes") or {}
    if not isinstance(modes, dict):
        raise InputFileError(f"--history {name}: modes must map cable -> list of 0, 1 or -1")
    out_l, out_m, out_t = {}, {}, {}
    for fc in plan.cables:
        seg = lengths.get(fc.name)
        where = f"--history {name}: segment_lengths_m.{fc.name}"
        if not isinstance(seg, list) or len(seg) != fc.m:
            raise InputFileError(f"{where}: expected a list of {fc.m} lengths (m), got {seg!r}")
        for k, v in enumerate(seg):
            if (
                isinstance(v, bool)
                or not isinstance(v, int | float)
                or not (math.isfinite(v) and 0.0 < v <= 100.0)
            ):
                raise InputFileError(f"{where}[{k}]: {v!r} is not a length in (0, 100] m")
        md = modes.get(fc.name, [0] * len(fc.contacts))
        if (
            not isinstance(md, list)
            or len(md) != len(fc.contacts)
            or any(v not in (0, 1, -1) or isinstance(v, bool) for v in md)
        ):
            raise InputFileError(
                f"--history {name}: modes.{fc.name}: expected {len(fc.contacts)} of 0, 1, -1"
            )
        out_l[fc.name], out_m[fc.name] = [float(v) for v in seg], [int(v) for v in md]
        out_t[fc.name] = [math.nan] * fc.m
    return FrictionState(out_l, out_m, out_t)


def _from_csv(name: str, plan: FrictionPlan, topology: Topology) -> FrictionState:
    table = read_csv(name, "--history", first=("time",))
    line, cells = table.rows[-1]
    row = dict(zip(table.header, cells))
    nodes = {}
    need = {n for fc in plan.cables for n in fc.nodes}
    for n in sorted(need):
        cols = [f"{n}.{c}" for c in "xyz"]
        missing = [c for c in cols if c not in row]
        if missing:
            raise InputFileError(
                f"--history {name}:1: no column {missing[0]!r}: a motion CSV of "
                f"{topology.name} (prismgen motion -o) has every node's x, y, z"
            )
        nodes[n] = np.array([table.number(line, c, row[c]) for c in cols])
    modes = {}
    for fc in plan.cables:
        md = []
        for j, _, _, _ in fc.contacts:
            col = contact_column(fc.name, fc.nodes[j])
            word = row.get(col, "stick").strip()
            if word not in MODE_WORDS:
                raise InputFileError(
                    f"--history {table.where(line, col)}: {word!r} is not one of "
                    f"{', '.join(MODE_WORDS)}"
                )
            md.append(MODE_WORDS[word])
        modes[fc.name] = md
    state = state_from_nodes(plan, topology, nodes, modes)
    for fc in plan.cables:
        if not all(v > 0.0 for v in state.segment_lengths_m[fc.name]):
            raise InputFileError(
                f"--history {name}:{line}: cable {fc.name} has a zero-length segment"
            )
    return state
