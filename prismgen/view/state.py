"""The viewer's state and actions, without a browser (tests drive it directly).

    state = ViewState(Robot.load("topologies/paper_triangular_2stage.yaml"))
    res = state.set_input("a1.length", 1.66)      # a warm re-solve from the last good posture
    res = state.drag_target((0.01, 0.0, 1.596))   # inverse kinematics: the sliders follow
    state.save_motion_row("view_motion.csv"); state.save_topology("view.yaml")

Every change re-solves with `Robot.solve(..., guess=<the last good result>)`; a result is
good when it converged and is stable. A posture that did not converge leaves the last good
one drawn (`drawn`); a converged one that is unstable is drawn with the last good one beside
it (`ghost`). `status` is what the panel shows. Inputs are SI inside (m, N); `Slider`
converts for display (mm, N).

With friction at the pulleys (the file's, --friction or --set CABLE.mu) the guess carries
the cables' state (which contacts stick, how much wire lies in each segment), so moving a
slider and back traces the robot's hysteresis; the panel shows each contact's stick or slip
and every segment's tension. Dragging the plate is refused then: the inverse solver is
frictionless.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from prismgen.api import Robot
from prismgen.errors import PrismgenError, SolverInputError
from prismgen.formfind.finder import with_posture
from prismgen.io.export import read_motion_csv
from prismgen.io.friction_state import mode_word
from prismgen.io.motion_table import motion_header, motion_row
from prismgen.model.loader import dump_topology
from prismgen.model.quantities import INPUT_BOUNDS, input_quantity
from prismgen.model.rotations import rotation_xyz
from prismgen.model.topology import Topology
from prismgen.safeio import atomic_write_text, check_output_path, read_csv
from prismgen.sim.dynamics import Simulation
from prismgen.statics.guess import Posture
from prismgen.statics.solver import EquilibriumResult

# How far a slider reaches from the file's value: lengths +-SPAN_M, tensions 0..SPAN_TENSION x
SPAN_M = 0.2
SPAN_TENSION = 2.5
DISPLAY = {"length": ("mm", 1000.0), "rest_length": ("mm", 1000.0), "tension": ("N", 1.0)}
REACHED_TOL_M = 1e-4  # an IK target counts as reached within 0.1 mm


@dataclass(frozen=True)
class Slider:
    """One actuated input: its name (e.g. a1.length), the range and the file's value (SI),
    and the display unit (mm for lengths, N for tensions) with `scale` = display / SI."""

    name: str
    quantity: str
    file_value: float
    low: float
    high: float
    step: float
    unit: str
    scale: float

    @property
    def label(self) -> str:
        return f"{self.name} ({self.unit})"

    def shown(self, value: float) -> float:
        """SI -> display units."""
        return float(value) * self.scale

    def from_shown(self, shown: float) -> float:
        """Display units -> SI."""
        return float(shown) / self.scale


def slider_for(name: str, value: float) -> Slider:
    """The slider of input `name` starting at `value` (SI)."""
    qty = input_quantity(name) or "tension"
    unit, scale = DISPLAY.get(qty, ("", 1.0))
    bound = INPUT_BOUNDS.get(qty)
    if qty == "tension":
        low, high, step = 0.0, max(10.0, SPAN_TENSION * value), 0.1
    else:
        low, high, step = max(1e-3, value - SPAN_M), value + SPAN_M, 1e-4
    if bound is not None:
        low, high = max(low, bound.low), min(high, bound.high)
    return Slider(name, qty, float(value), float(low), float(high), step, unit, scale)


@dataclass
class Status:
    """What the panel shows about the current posture."""

    action: str  # "file", "input", "ik", "playback"
    converged: bool
    reason: str
    certified: bool | None
    stable: bool | None
    min_eigenvalue: float | None
    slack: list[str]
    feasible: bool | None
    collisions: list[str]
    not_holdable: list[str]
    plate: str | None
    plate_position: tuple[float, float, float] | None
    plate_angles: tuple[float, float, float] | None
    solve_ms: float
    reached: bool | None = None  # ik: the target reached within REACHED_TOL_M
    target: tuple[float, float, float] | None = None
    miss_m: float | None = None
    message: str = ""  # why the drawn posture is not the one asked for, if it is not
    # friction at the pulleys: per cable, its segments' tensions (N, route order) and its
    # contacts in route order as (node, stick | slip+ | slip-); empty without friction
    segment_tensions: dict[str, list[float]] = field(default_factory=dict)
    contacts: dict[str, list[tuple[str, str]]] = field(default_factory=dict)

    @property
    def good(self) -> bool:
        return self.converged and self.stable is not False

    def lines(self) -> list[str]:
        """The panel as text lines."""

        def yes(v: bool | None, true: str = "yes", false: str = "NO") -> str:
            return "n/a" if v is None else (true if v else false)

        out = [
            f"converged: {yes(self.converged)}" + ("" if self.converged else f" ({self.reason})")
        ]
        if self.converged:
            eig = (
                ""
                if self.min_eigenvalue is None
                else f" (smallest eigenvalue {self.min_eigenvalue:.4g})"
            )
            out += [
                f"certificate: {yes(self.certified, 'passed', 'FAILED')}",
                f"stable: {yes(self.stable)}{eig}",
                "slack: " + (", ".join(self.slack) or "none"),
                f"feasible: {yes(self.feasible)}"
                + (f" (bars collide: {', '.join(self.collisions)})" if self.collisions else ""),
            ]
            if self.plate_position is not None and self.plate_angles is not None:
                x, y, z = (1000 * v for v in self.plate_position)
                a, b, c = (math.degrees(v) for v in self.plate_angles)
                out.append(
                    f"{self.plate}: x {x:.2f} y {y:.2f} z {z:.2f} mm, "
                    f"phi {a:.2f} {b:.2f} {c:.2f} deg"
                )
        if self.target is not None:
            miss = "" if self.miss_m is None else f", off by {1000 * self.miss_m:.4f} mm"
            out.append(f"ik target: {yes(self.reached, 'reached', 'NOT reached')}{miss}")
        out += self.friction_lines()
        out.append(f"solve time: {self.solve_ms:.2f} ms")
        if self.message:
            out.append(self.message)
        return out

    def friction_lines(self) -> list[str]:
        """With friction at the pulleys: a summary, then per cable its segments' tensions
        with its contacts' states between them, in route order (a closed route's first
        contact last, where the route returns)."""
        if not self.contacts:
            return []
        slipping = [
            f"{c}@{node} {mode}" for c, cs in self.contacts.items() for node, mode in cs
            if mode != "stick"
        ]  # fmt: skip
        n = sum(len(cs) for cs in self.contacts.values())
        out = [
            f"pulleys: {n} contacts with friction, "
            + (f"slipping: {', '.join(slipping)}" if slipping else "all sticking")
        ]
        for cable, contacts in self.contacts.items():
            ts = self.segment_tensions.get(cable, [])
            marks = [f"[{node} {mode}]" for node, mode in contacts]
            if len(ts) != len(marks) and len(ts) != len(marks) + 1:  # tensions not known
                out.append(f"{cable}: " + " ".join(marks))
                continue
            if len(marks) == len(ts):  # closed: contact j before segment j, the first last
                marks = marks[1:] + marks[:1]
            parts = []
            for k, t in enumerate(ts):
                parts.append(f"{t:.2f}")
                if k < len(marks):
                    parts.append(marks[k])
            out.append(f"{cable}: " + " ".join(parts) + " N")
        return out


def _pose(res: EquilibriumResult, plate: str | None):
    if plate is None or f"{plate}.x" not in res.coordinates:
        return None, None
    pos = tuple(float(v) for v in res.plate_position(plate))
    ang = tuple(float(res.coordinates.get(f"{plate}.phi_{c}", 0.0)) for c in "xyz")
    return pos, ang


def status_of(res: EquilibriumResult, action: str, seconds: float, plate: str | None) -> Status:
    """The panel's Status of a result."""
    st = res.stability
    pos, ang = _pose(res, plate) if res.converged else (None, None)
    cert = getattr(res.certificate, "passed", None) if res.certificate is not None else None
    segments, contacts = friction_of(res)
    collisions = [
        "-".join(c) if isinstance(c, (tuple, list)) else str(c) for c in (res.collisions or [])
    ]
    return Status(
        action=action,
        converged=bool(res.converged),
        reason=str(res.reason),
        certified=cert,
        stable=None if st is None else bool(st.stable),
        min_eigenvalue=None if st is None else float(st.min_eigenvalue),
        slack=list(res.slack),
        feasible=bool(res.feasible) if res.converged else None,
        collisions=collisions,
        not_holdable=res.not_holdable() if res.converged else [],
        plate=plate,
        plate_position=pos,
        plate_angles=ang,
        solve_ms=1000.0 * seconds,
        segment_tensions=segments,
        contacts=contacts,
    )


def friction_of(
    res: EquilibriumResult,
) -> tuple[dict[str, list[float]], dict[str, list[tuple[str, str]]]]:
    """A result's segment tensions (N) and contacts' states per cable, empty without
    friction (or for a result that did not converge)."""
    if res.friction is None or not res.converged:
        return {}, {}
    contacts: dict[str, list[tuple[str, str]]] = {}
    for p in res.friction.pulleys:
        contacts.setdefault(p.cable, []).append((p.node, mode_word(p.state, p.direction)))
    segments = {c: [float(t) for t in ts] for c, ts in res.friction.segment_tensions_n.items()}
    return segments, contacts


def posture_of(topology: Topology, res: EquilibriumResult) -> Posture:
    """A result's posture in world terms (nodes; free plates' position and rotation)."""
    plates = {}
    for body in topology.free_plates():
        pos = np.asarray(res.plate_position(body.name), dtype=float)
        ang = [res.coordinates.get(f"{body.name}.phi_{c}", 0.0) for c in "xyz"]
        plates[body.name] = (pos, rotation_xyz(ang))
    return Posture({n: np.asarray(v, dtype=float) for n, v in res.nodes.items()}, plates)


@dataclass
class Playback:
    """Frames to play back with a time slider: a prismgen motion or a MuJoCo run."""

    source: str  # "motion FILE" or "MuJoCo ..."
    times: list[float]
    nodes: list[dict[str, np.ndarray]]
    tensions: list[dict[str, float]]
    converged: list[bool]
    inputs: list[dict[str, float]] = field(default_factory=list)
    # a motion with friction at the pulleys: per frame, each contact's state (column
    # CABLE.NODE.contact -> stick, slip+ or slip-); empty without
    contacts: list[dict[str, str]] = field(default_factory=list)
    # and its segments' tensions (cable -> N in route order, columns CABLE.segmentK.tension)
    segments: list[dict[str, list[float]]] = field(default_factory=list)

    def index_at(self, t: float) -> int:
        """The frame shown at time `t` (s): the last one at or before it."""
        k = int(np.searchsorted(np.asarray(self.times), float(t), side="right")) - 1
        return min(max(k, 0), len(self.times) - 1)

    @classmethod
    def from_motion_csv(cls, path: str | Path, topology: Topology) -> Playback:
        """A `prismgen motion` CSV (io.export.read_motion_csv; errors name file and line)."""
        frames = read_motion_csv(path, topology)
        if not frames.times:
            raise SolverInputError(f"motion file {path}: no rows to play")
        names = [c.name for c in topology.cables]
        tensions, inputs, segments = [], [], []
        for row in frames.inputs:
            tensions.append({c: row[f"{c}.tension"] for c in names if f"{c}.tension" in row})
            inputs.append({k: v for k, v in row.items() if ".segment" not in k})
            segs: dict[str, list[float]] = {}
            for c in names:
                k = 0
                while f"{c}.segment{k}.tension" in row:
                    segs.setdefault(c, []).append(row[f"{c}.segment{k}.tension"])
                    k += 1
            segments.append(segs)
        contacts = _contact_columns(path)
        return cls(
            f"motion {path}", frames.times, frames.frames, tensions, frames.converged, inputs,
            contacts, segments if contacts else [],
        )  # fmt: skip

    @classmethod
    def from_simulation(
        cls,
        robot: Robot,
        overrides: Mapping[str, object],
        start: EquilibriumResult,
        rows: Sequence[Mapping[str, float]] | None = None,
        times: Sequence[float] | None = None,
        duration_s: float = 3.0,
        every_s: float = 0.02,
        nudge_m: float = 0.005,
    ) -> Playback:
        """A MuJoCo run (prismgen.sim.dynamics, the mujoco extra) from `start`: driven by
        `rows` of inputs at `times` (the columns the model can drive), else released from
        `start` nudged by about `nudge_m` and left to settle for `duration_s`."""
        sim = Simulation.from_robot(robot, overrides, result=start)
        drivable = set(sim.input_names())
        if rows:
            table = [{k: v for k, v in r.items() if k in drivable} for r in rows]
            if not table[0]:
                raise SolverInputError(
                    "--simulate: the motion has no input this model can drive in MuJoCo "
                    f"({', '.join(sorted(drivable)) or 'none'})"
                )
            frames = sim.run(list(times or range(len(table))), table, duration_s, every_s)
            what = f"MuJoCo, driven by the motion's inputs for {duration_s:g} s"
        else:
            sim.perturb_nodes(nudge_m, np.random.default_rng(0))
            const = {k: start.inputs[k] for k in sim.input_names() if k in start.inputs}
            frames = sim.run([0.0], [const] if const else [{}], duration_s, every_s)
            what = f"MuJoCo, released {1000 * nudge_m:g} mm from the equilibrium, {duration_s:g} s"
        return cls(
            what,
            [float(f["time"]) for f in frames],
            [dict(f["nodes"]) for f in frames],
            [dict(f["tensions"]) for f in frames],
            [True] * len(frames),
            [dict(f["inputs"]) for f in frames],
        )


def _contact_columns(path: str | Path) -> list[dict[str, str]]:
    """A motion CSV's contact states per row (columns CABLE.NODE.contact), [] without."""
    table = read_csv(path, "motion file")
    cols = [k for k, h in enumerate(table.header) if h.endswith(".contact")]
    if not cols:
        return []
    return [{table.header[k]: cells[k].strip() for k in cols} for _, cells in table.rows]


class ViewState:
    """The robot under the viewer: inputs, the latest and the last good result, the panel.

    `overrides` are the --set values (not bar lengths: apply those with
    Robot.with_geometry first). The sliders start at, and mark, the values of the file's
    own equilibrium (under its actuation, with the overrides).
    """

    def __init__(self, robot: Robot, overrides: Mapping[str, object] | None = None):
        self.robot = robot
        self.overrides = dict(overrides or {})
        self.topology = robot.effective_topology(self.overrides)
        self.plate: str | None = robot.top_plate() if robot.module.PLATE_NAMES else None
        names = robot.actuated_inputs(self.topology)
        t0 = time.perf_counter()
        first = robot.solve(self.overrides)
        seconds = time.perf_counter() - t0
        self.file_result = first
        self.sliders = {n: slider_for(n, self._value(first, n)) for n in names}
        self.inputs = {n: s.file_value for n, s in self.sliders.items()}
        self.result = first
        self.good: EquilibriumResult | None = None
        self.status = self._after(first, "file", seconds)
        self.motion_time = 0.0

    # -- reading -----------------------------------------------------------------
    def _value(self, res: EquilibriumResult, name: str) -> float:
        if name in res.inputs:
            return float(res.inputs[name])
        cable, _, qty = name.rpartition(".")
        value = self.topology.cable(cable).value(qty)
        if value is None:
            value = res.cables[cable].tension_n if qty == "tension" else res.cables[cable].length_m
        return float(value)

    @property
    def drawn(self) -> EquilibriumResult:
        """The posture drawn solid: the latest result if it converged, else the last good."""
        if self.result.converged or self.good is None:
            return self.result
        return self.good

    @property
    def ghost(self) -> EquilibriumResult | None:
        """The last good posture, drawn beside a drawn one that is not good."""
        if self.good is None or self.drawn is self.good:
            return None
        return self.good

    def plate_position(self) -> np.ndarray | None:
        """The top plate's position in the drawn posture (m)."""
        if self.plate is None:
            return None
        return np.asarray(self.drawn.plate_position(self.plate), dtype=float)

    # -- acting ------------------------------------------------------------------
    def _after(self, res: EquilibriumResult, action: str, seconds: float) -> Status:
        self.result = res
        status = status_of(res, action, seconds, self.plate)
        if status.good:
            self.good = res
        elif not res.converged:
            status.message = (
                "NO EQUILIBRIUM for these inputs: the last good posture stays drawn"
                if self.good is not None
                else "NO EQUILIBRIUM for these inputs"
            )
        else:
            status.message = (
                "UNSTABLE posture: drawn, with the last good one beside it (grey)"
                if self.good is not None
                else "UNSTABLE posture"
            )
        if res.converged and status.not_holdable and status.stable is not False:
            status.message = "not a posture the robot can hold: " + "; ".join(status.not_holdable)
        self.status = status
        return status

    def check_input(self, name: str, value: float) -> float:
        """`value` (SI) for input `name`, or SolverInputError naming what is wrong."""
        if name not in self.sliders:
            raise SolverInputError(
                f"{name!r} is not an actuated input of {self.topology.name} "
                f"({', '.join(self.sliders)})"
            )
        v = float(value)
        qty = self.sliders[name].quantity
        problem = INPUT_BOUNDS[qty].problem(v) if qty in INPUT_BOUNDS else None
        if not math.isfinite(v) or problem:
            raise SolverInputError(f"{name} = {value!r}: {problem or 'not a finite number'}")
        return v

    def solve(self, action: str = "input") -> EquilibriumResult:
        """Re-solve at the current inputs, warm from the last good result."""
        t0 = time.perf_counter()
        try:
            res = self.robot.solve({**self.overrides, **self.inputs}, guess=self.good)
        except PrismgenError as exc:  # an input the model refuses: not an equilibrium
            self.status = dataclasses.replace(
                self.status, converged=False, reason=str(exc), message=f"refused: {exc}"
            )
            raise
        self._after(res, action, time.perf_counter() - t0)
        return res

    def set_input(self, name: str, value: float) -> EquilibriumResult:
        """Move one input to `value` (SI: m or N) and re-solve warm."""
        return self.set_inputs({name: value})

    def set_inputs(self, values: Mapping[str, float]) -> EquilibriumResult:
        """Move several inputs at once (SI) and re-solve warm (one solve)."""
        checked = {n: self.check_input(n, v) for n, v in values.items()}
        self.inputs.update(checked)
        return self.solve("input")

    def reset(self) -> EquilibriumResult:
        """Back to the file's values."""
        self.inputs = {n: s.file_value for n, s in self.sliders.items()}
        return self.solve("input")

    def drag_target(
        self, xyz: Sequence[float], orientation: Sequence[float] | None = None
    ) -> EquilibriumResult:
        """Inverse kinematics: the inputs that put the top plate at `xyz` (m), warm from the
        last good posture; the sliders take its inputs when it converged."""
        if self.plate is None:
            raise SolverInputError(f"{self.topology.name} has no free plate to drag")
        if self.topology.has_friction:
            why = (
                "dragging the plate is inverse kinematics, which is frictionless; with friction "
                "at the pulleys move the sliders (each re-solve carries the contacts' state)"
            )
            self.status = dataclasses.replace(self.status, message=f"refused: {why}")
            raise SolverInputError(why)
        target = tuple(float(v) for v in xyz)
        if len(target) != 3 or not all(math.isfinite(v) for v in target):
            raise SolverInputError(f"a plate target is three finite numbers (m), not {xyz!r}")
        t0 = time.perf_counter()
        res = self.robot.ik(
            target=target,
            overrides=self.overrides,
            guess=self.good,
            orientation=None if orientation is None else [float(v) for v in orientation],
        )
        seconds = time.perf_counter() - t0
        if res.converged:
            for n in self.sliders:
                self.inputs[n] = self._value(res, n)
        status = self._after(res, "ik", seconds)
        status.target = target
        if res.converged:
            status.miss_m = float(
                np.linalg.norm(np.asarray(res.plate_position(self.plate)) - np.asarray(target))
            )
        status.reached = bool(res.converged and (status.miss_m or 0.0) <= REACHED_TOL_M)
        if not status.reached:
            kept = "" if res.converged else "; the last good posture stays drawn"
            status.message = f"target NOT reached ({res.reason}){kept}"
        return res

    # -- saving ------------------------------------------------------------------
    def _saved(self) -> EquilibriumResult:
        if not self.result.converged:
            raise SolverInputError(
                "nothing to save: the current inputs have no equilibrium (move a slider back)"
            )
        return self.result

    def save_motion_row(self, path: str | Path) -> Path:
        """Append the current inputs and posture as one row of a `prismgen motion` CSV
        (a new file gets the header; a row's time is the previous row's + 1 s)."""
        res = self._saved()
        out = check_output_path(path, "save")
        names = list(self.sliders)
        header = motion_header(self.robot, names, res)  # (with friction: its columns)
        text, t = "", 0.0
        if out.exists():
            text = out.read_text(encoding="utf-8")
            rows = list(csv.reader(io.StringIO(text)))
            if not rows or rows[0] != header:
                raise SolverInputError(
                    f"save: {out} is not a motion of {self.topology.name} with these inputs; "
                    "give another file"
                )
            if len(rows) > 1:
                t = float(rows[-1][0]) + 1.0
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        if not text:
            w.writerow(header)
        w.writerow(motion_row(self.robot, t, res, names, res))
        if text and not text.endswith("\n"):
            text += "\n"
        atomic_write_text(out, text + buf.getvalue(), "save")
        return out

    def saved_topology(self, source: str | None = None) -> Topology:
        """The topology as the viewer stands: the cables under the actuation with the
        current inputs, the current posture as its initial guess."""
        res = self._saved()
        topo = self.robot.effective_topology({**self.overrides, **self.inputs})
        note = (
            f"written by prismgen view{f' from {source}' if source else ''}: the cables' laws "
            f"and values as the viewer drove them ({self.robot.actuation} actuation), the "
            "initial guess its posture"
        )
        topo = dataclasses.replace(topo, metadata={**topo.metadata, "saved_by": note})
        return with_posture(topo, posture_of(topo, res))

    def save_topology(self, path: str | Path, source: str | None = None) -> Path:
        """Write `saved_topology` as a topology file (model.loader.dump_topology)."""
        out = check_output_path(path, "save")
        atomic_write_text(out, dump_topology(self.saved_topology(source)), "save")
        return out

    # -- playback ----------------------------------------------------------------
    def show_frame(self, playback: Playback, index: int) -> Status:
        """The panel for a playback frame (no solve)."""
        k = min(max(int(index), 0), len(playback.times) - 1)
        ok = playback.converged[k]
        st = Status(
            action="playback",
            converged=ok,
            reason="" if ok else "this row did not converge",
            certified=None,
            stable=None,
            min_eigenvalue=None,
            slack=[c for c, t in playback.tensions[k].items() if t <= 0.0],
            feasible=None,
            collisions=[],
            not_holdable=[],
            plate=None,
            plate_position=None,
            plate_angles=None,
            solve_ms=0.0,
            message=f"playback: {playback.source}, t = {playback.times[k]:.3f} s",
        )
        if playback.contacts and k < len(playback.contacts):
            for col, mode in playback.contacts[k].items():
                cable, node, _ = col.rsplit(".", 2)
                st.contacts.setdefault(cable, []).append((node, mode or "?"))
            if k < len(playback.segments):
                st.segment_tensions = dict(playback.segments[k])
        return st
