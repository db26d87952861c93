"""The rows of `prismgen motion`'s CSV: one header, one row per solved posture.

    header = motion_header(robot, input_names)
    row = motion_row(robot, time_s, result, input_names)

Columns: time (s), the inputs (SI), each free plate's x, y, z (m) and phi_x, phi_y, phi_z
(rad), every node's x, y, z (m), the tensions of the cables that are not inputs (N), with
friction at the pulleys each contact's state and the segments' tensions, then slack
(space-separated names), feasible, stable (empty when not converged), converged and
residual_norm. `prismgen.io.export.read_motion_csv` reads it back. `prismgen motion` and
`prismgen view`'s Save write it.
"""

from __future__ import annotations

from prismgen.api import RobotLike
from prismgen.io.friction_state import contact_column, mode_word
from prismgen.statics.solver import EquilibriumResult


def friction_columns(res: EquilibriumResult | None) -> list[str]:
    """With friction: per contact `CABLE.NODE.contact` (stick, slip+ or slip-), then per
    friction cable its segments' tensions `CABLE.segmentK.tension` (N, route order)."""
    if res is None or res.friction is None:
        return []
    cols = [contact_column(p.cable, p.node) for p in res.friction.pulleys]
    for cable, ts in res.friction.segment_tensions_n.items():
        cols += [f"{cable}.segment{k}.tension" for k in range(len(ts))]
    return cols


def motion_header(
    robot: RobotLike, input_names: list[str], first: EquilibriumResult | None = None
) -> list[str]:
    """The CSV header for a motion over `input_names` (`first`: a result of the motion, for
    the friction columns)."""
    mod = robot.module
    cols = ["time"] + input_names
    for pl in mod.PLATE_NAMES:
        cols += [f"{pl}.{c}" for c in ("x", "y", "z", "phi_x", "phi_y", "phi_z")]
    for n in mod.NODE_NAMES:
        cols += [f"{n}.x", f"{n}.y", f"{n}.z"]
    cols += [f"{c}.tension" for c in mod.CABLE_NAMES if f"{c}.tension" not in input_names]
    # slack: the springs solved slack (zero tension) in that row, space-separated; stable:
    # the row's equilibrium is stable (empty when it did not converge)
    return cols + friction_columns(first) + [
        "slack", "feasible", "stable", "converged", "residual_norm",
    ]  # fmt: skip


def motion_row(
    robot: RobotLike,
    t: float,
    res: EquilibriumResult,
    input_names: list[str],
    first: EquilibriumResult | None = None,
) -> list:
    """One CSV row (in motion_header's order, with the same `first`) for the result at
    time `t` (s)."""
    mod = robot.module
    inputs = dict(res.inputs)
    row: list = [t]
    for name in input_names:
        cable, _, qty = name.rpartition(".")
        if name in inputs:
            row.append(inputs[name])
        elif qty == "tension":
            row.append(res.cables[cable].tension_n)
        elif qty == "length":
            row.append(res.cables[cable].length_m)
        else:
            row.append(float(res.p[mod.INPUT_NAMES.index(name)]))
    for pl in mod.PLATE_NAMES:
        row += [res.coordinates[f"{pl}.{c}"] for c in ("x", "y", "z", "phi_x", "phi_y", "phi_z")]
    for n in mod.NODE_NAMES:
        row += [float(v) for v in res.nodes[n]]
    row += [res.cables[c].tension_n for c in mod.CABLE_NAMES if f"{c}.tension" not in input_names]
    if first is not None and first.friction is not None:
        if res.friction is None:  # (a row that did not converge keeps the columns)
            row += [""] * len(friction_columns(first))
        else:
            row += [mode_word(p.state, p.direction) for p in res.friction.pulleys]
            for ts in res.friction.segment_tensions_n.values():
                row += list(ts)
    stable = "" if res.stability is None else int(res.stability.stable)
    return row + [
        " ".join(res.slack),
        int(res.feasible),
        stable,
        int(res.converged),
        res.residual_norm,
    ]
