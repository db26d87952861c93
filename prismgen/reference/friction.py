"""Friction at the pulleys in the reference case: the paper's own hypothesis, tested.

The paper ends its comparison with Table 2 by naming "neglected friction terms" as the
likely cause of the discrepancies. Its robot guides every wire over pulleys at the mid
nodes (3-D printed, ball bearings inside), and the saddle loop runs over all six of them.
With friction a cable's tension changes from one segment to the next and, for the same
inputs, the robot can stand anywhere in a band of equilibria (prismgen.statics.friction,
prismgen.statics.band). This module asks whether Table 2 lies in that band.

Where the load cells measure. The paper installs one tension sensor per wire (Section 2)
and does not say where on the wire; we take them at the motor (or spring) side, the route's
start, before the first pulley. prismgen's cable law acts at a cable's first segment, so
Table 1's 65 N (actives) and 90 N (passives) are that segment's tension.

Two rigs:

- "load cells" (the headline, report.json's `friction`): the rig as its posture calibration
  sets it (Section 2: the motors are turned until the sensors read Table 1's tensions), so
  the servo lengths and the springs' rest lengths are whatever gives those readings; for one
  posture that is the tension law at the first segment, which `Robot(actuation="tension")`
  solves. A posture counts where the servos could hold it: each one found is also checked
  for stability with the actives held at its own lengths, the passives as springs and every
  contact held (the rig's actuation at that posture).
- "servo lengths": the file's own `actuation: rig` with the active lengths the servos hold at
  the frictionless Table 1 posture; the load cells' readings then move across the band (they
  are reported).

Objectives are in mm and mrad; every band point is found by prismgen.statics.band
.band_extreme (SLSQP) and certified by the balance certificate; a point that does not
converge is reported as such.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Mapping, Sequence

import numpy as np

from prismgen.api import Robot
from prismgen.model.friction import Friction
from prismgen.model.topology import Topology
from prismgen.paper import data as paperdata
from prismgen.paper.data import ACTIVE, PASSIVE
from prismgen.reference import diagnosis as D
from prismgen.statics import equilibrium
from prismgen.statics import friction as F
from prismgen.statics import motion as M
from prismgen.statics.band import BandPoint, band_extreme
from prismgen.statics.system import System

SADDLE = "s"
# the contacts the robot has, by group (each cable's contacts: an open wire's mid node, every
# node of the saddle loop)
GROUPS: dict[str, tuple[str, ...]] = {
    "all": (*ACTIVE, *PASSIVE, SADDLE),
    "mid": (*ACTIVE, *PASSIVE),
    "saddle": (SADDLE,),
}
# assumptions for the bearing model (the paper gives no dimensions): a pulley of 10 mm radius
# on a ball bearing of 4 mm bore radius; a ball bearing's friction coefficient referred to
# its bore is about 0.001-0.005
PULLEY_RADIUS_M = 0.010
BORE_RADIUS_M = 0.004
BEARING_MU_RANGE = (0.001, 0.005)
CAPSTAN_MU_MAX = 0.3  # a wire sliding on a fixed plastic or metal guide: up to about 0.3
# the report's grid, (model, mu, the closest-distance statistics searched): few values, each
# band point costs about 0.3-2 s of CPU. The ends of the realistic ranges in full, capstan 0.1
# inside the range with the smallest mean distance only; the deeper study
# (benchmarks/friction_band_study.py) runs a finer grid
REPORT_CASES: tuple[tuple[str, float, tuple[str, ...]], ...] = (
    ("capstan", 0.1, ("mean",)),
    ("capstan", 0.3, ("mean", "max")),
    ("bearing", 0.005, ("mean", "max")),
)
# the search region around the frictionless posture: the plate's tilt within 0.1 rad (the
# posture calibration keeps the plate horizontal; Table 2's plates tilt by 0.02-0.04 rad),
# every other coordinate within 1 (m or rad); a band point on this edge is flagged
TILT_REACH_RAD = 0.1
REACH = 1.0
BAND_MAX_ITER = 100
BAND_FTOL = 1e-10  # SLSQP's stopping tolerance (objectives in mm, mrad: far below a micron)
# Table 2 is printed in whole mm: its plate height is known to about half a mm, its twist to
# half a mm over the plate's 260 mm radius; a table value this close to the band is inside it
TABLE_HEIGHT_TOL_M = 0.0005
TABLE_TWIST_TOL_RAD = 0.002
EDGE_TOL = 1e-6
SAME_MM = 0.05  # distances this close count as equal (mu_fit: the smallest such mu)
# the servo-driven motion up and down (Figure 10/11 analogue): all three active lengths
# shortened together by the synthetic motion's amplitude, then lengthened back
STROKE_M = 0.004
STROKE_STEPS = 8


# ----------------------------------------------------------------------- the robot


def with_model(system: System, model: str) -> System:
    """`system` with `model` friction at mu 0 on every cable: `--set CABLE.mu` then gives
    a group its mu and keeps the model (a bearing's radii: PULLEY_RADIUS_M, BORE_RADIUS_M)."""
    fr = (
        Friction("bearing", 0.0, PULLEY_RADIUS_M, BORE_RADIUS_M)
        if model == "bearing"
        else Friction("capstan", 0.0)
    )
    topo = system.topology
    topo = dataclasses.replace(
        topo, cables=tuple(dataclasses.replace(c, friction=fr) for c in topo.cables)
    )
    return System(topo, system.module, system.options)


def mu_overrides(group: str, mu: float) -> dict[str, float]:
    """`--set CABLE.mu=MU` for every cable of a contact group."""
    return {f"{c}.mu": mu for c in GROUPS[group]}


class Measures:
    """The quantities of a posture q the section reports: plate height (m), plate twist
    (rad, from the nodes as diagnosis.plate_twist reads a table) and node distances (mm)."""

    def __init__(self, system: System) -> None:
        mod = system.module
        self.mod, self.topology = mod, system.topology
        self.node_names = list(mod.NODE_NAMES)
        self.moving = [self.node_names.index(n) for n in paperdata.MOVING_NODES]
        self.iz = list(mod.COORDINATE_NAMES).index("plate.z")
        names = list(mod.COORDINATE_NAMES)
        # the plate's nodes and their angles in its own frame (diagnosis.plate_twist's
        # reading, vectorised: it runs inside every objective)
        body = system.topology.body("plate")
        self.plate = [self.node_names.index(n) for n in body.nodes]
        local = np.array([body.nodes[n][:2] for n in body.nodes], dtype=float)
        local -= local.mean(axis=0)
        self.plate_angles = np.arctan2(local[:, 1], local[:, 0])
        self.reach = np.full(mod.NQ, REACH)
        for k in ("plate.rot_x", "plate.rot_y"):
            self.reach[names.index(k)] = TILT_REACH_RAD

    def nodes(self, q: np.ndarray) -> dict[str, np.ndarray]:
        return dict(zip(self.node_names, self.mod.node_positions(q)))

    def height(self, q: np.ndarray) -> float:
        return float(q[self.iz])

    def twist(self, q: np.ndarray) -> float:
        """The plate's turn about z from its nodes (as diagnosis.plate_twist), rad."""
        pts = self.mod.node_positions(q)[self.plate, :2]
        a = pts - pts.mean(axis=0)
        d = np.arctan2(a[:, 1], a[:, 0]) - self.plate_angles
        return math.atan2(float(np.sin(d).sum()), float(np.cos(d).sum()))

    def distances_mm(self, q: np.ndarray, table: np.ndarray) -> np.ndarray:
        """Per moving node, its distance to `table` (rows in MOVING_NODES order), mm."""
        return 1e3 * np.linalg.norm(self.mod.node_positions(q)[self.moving] - table, axis=1)

    def at_edge(self, q: np.ndarray, q0: np.ndarray) -> list[str]:
        """The coordinates on the search region's edge."""
        names = self.mod.COORDINATE_NAMES
        return [names[i] for i in np.where(np.abs(q - q0) > self.reach - EDGE_TOL)[0]]


def table_array(nodes: Mapping[str, np.ndarray]) -> np.ndarray:
    return np.array([nodes[n] for n in paperdata.MOVING_NODES])


def table_plate(nodes: Mapping[str, np.ndarray], topology: Topology) -> dict[str, float]:
    """A table posture's plate height (mean z of its nodes, m) and twist (rad)."""
    plate = list(topology.body("plate").nodes)
    return {
        "height_m": float(np.mean([nodes[n][2] for n in plate])),
        "twist_rad": D.plate_twist(nodes, topology),
    }


# ------------------------------------------------------------------ band points


@dataclasses.dataclass
class Case:
    """One friction case: a model, a mu and a contact group on a rig, ready to search."""

    rig: str  # "load cells" or "servo lengths"
    model: str
    mu: float
    group: str
    system: System
    topology: Topology
    p: np.ndarray
    x0: np.ndarray  # the frictionless equilibrium of the same inputs
    measures: Measures

    @property
    def plan(self) -> F.FrictionPlan:
        return self.system.friction_plan(self.topology)

    def label(self) -> str:
        return f"{self.model} mu {self.mu:g}, {self.group}"


def make_case(rig: str, system: System, x0: np.ndarray, model: str, mu: float, group: str) -> Case:
    """A case on `system` (a rig's System with `model` on every cable, see with_model)."""
    topo = equilibrium.effective_topology(system, mu_overrides(group, mu))
    return Case(
        rig, model, mu, group, system, topo, system.input_vector(topo), x0, Measures(system)
    )


def search(
    case: Case,
    objective: Callable,
    minimax: bool = False,
    start: BandPoint | None = None,
    max_iter: int = BAND_MAX_ITER,
) -> BandPoint:
    """band_extreme of `objective` over the case's band, from its frictionless posture (or
    from `start`, another of its band points; the search region stays centred on x0)."""
    return band_extreme(
        case.system, case.plan, case.p, objective, case.x0,
        max_iter=max_iter, reach=case.measures.reach, minimax=minimax,
        start=(start.x, start.extra) if start is not None else None, ftol=BAND_FTOL,
    )  # fmt: skip


def load_cells(case: Case, x: np.ndarray, extra: np.ndarray) -> dict[str, dict[str, float]]:
    """Per active and passive wire, the tension at the motor (spring) side, what its load
    cell reads, and at the plate side (its first and last segment, N)."""
    plan = case.plan
    own = dict(zip([fc.name for fc in plan.cables], plan.segment_tensions(x, extra)))
    t = x[plan.nq + plan.nb :]
    names = list(case.system.module.CABLE_NAMES)
    out = {}
    for c in (*ACTIVE, *PASSIVE):
        seg = own.get(c, [t[names.index(c)]] * 2)
        out[c] = {"motor_side_n": float(seg[0]), "plate_side_n": float(seg[-1])}
    return out


def route_length(case: Case, q: np.ndarray, cable: str) -> float:
    """A cable's whole route length at posture q (m)."""
    nodes = case.measures.nodes(q)
    return float(
        sum(np.linalg.norm(nodes[a] - nodes[b]) for a, b in case.topology.cable(cable).segments())
    )


def servo_stability(case: Case, bp: BandPoint) -> dict:
    """Whether the servos could hold a band posture: its stability with the actives held
    at their lengths there, the passives springs at their tension there (the rig's
    actuation at that posture) and every contact held."""
    q = bp.x[: case.plan.nq]
    t = bp.x[case.plan.nq + case.plan.nb :]
    names = list(case.system.module.CABLE_NAMES)
    over: dict[str, object] = dict(mu_overrides(case.group, case.mu))
    for a in ACTIVE:
        over[f"{a}.law"], over[f"{a}.length"] = "length", route_length(case, q, a)
    for w in PASSIVE:
        k = case.topology.cable(w).stiffness_n_per_m
        over[f"{w}.law"] = "spring"
        over[f"{w}.rest_length"] = route_length(case, q, w) - t[names.index(w)] / k
    topo = equilibrium.effective_topology(case.system, over)
    p = case.system.input_vector(topo)
    plan = case.system.friction_plan(topo)
    # the posture is an equilibrium of the rig so set: its balance and law rows (the
    # generalized forces with the segment tensions) vanish there
    rows, _ = F.Problem(case.system, plan, p, None, None).fun(np.concatenate([bp.x, bp.extra]))
    res = float(np.max(np.abs(rows)))
    st = F.stability(case.system, plan, bp.x, p, bp.extra)
    return {
        "stable": bool(st.stable),
        "smallest_eigenvalue": st.min_eigenvalue,
        "note": st.note,
        "rig_residual": res,
    }


def point_json(case: Case, bp: BandPoint) -> dict:
    """What the section says about one band point."""
    q = bp.x[: case.plan.nq]
    m = case.measures
    return {
        "converged": bp.converged,
        "reason": bp.reason,
        "height_m": m.height(q),
        "twist_rad": m.twist(q),
        "at_search_edge": m.at_edge(q, case.x0[: case.plan.nq]),
        "certificate_passed": bool(bp.certificate.passed) if bp.certificate else None,
        "max_band_excess_n": bp.max_band_excess_n,
        "load_cells": load_cells(case, bp.x, bp.extra),
        "servos_hold_it": servo_stability(case, bp)
        if case.rig == "load cells" and bp.converged
        else None,
    }


def plate_band(
    case: Case, points: list[BandPoint], seeds: Mapping[str, BandPoint] | None = None
) -> dict:
    """The band of the plate's height and twist: four band extremes from the frictionless
    posture (or from `seeds[f"{qty}.{end}"]`). The band is not convex (SLSQP can stop at a
    local extreme) and an extreme may not converge, so each end is also the farthest any
    certified point of the case reaches (`reached`: the band extends at least that far)."""
    m = case.measures
    nq = case.plan.nq
    out: dict = {}
    for qty, f in (("height", m.height), ("twist", m.twist)):
        ends = {}
        for end, sign in (("min", 1.0), ("max", -1.0)):
            seed = (seeds or {}).get(f"{qty}.{end}")
            bp = search(case, lambda q, f=f, s=sign: s * 1e3 * f(q), start=seed)
            points.append(bp)
            ends[end] = point_json(case, bp)
            ends[end]["value"] = f(bp.x[:nq])
        out[qty] = ends
    reached(case, points, out)
    return out


def reached(case: Case, points: Sequence[BandPoint], band: dict) -> None:
    """Set each band quantity's `reached`: the range its certified points (and the
    frictionless posture) span."""
    m, nq = case.measures, case.plan.nq
    ok = [bp for bp in points if bp.converged]
    for qty, f in (("height", m.height), ("twist", m.twist)):
        vals = [f(bp.x[:nq]) for bp in ok] + [f(case.x0[:nq])]
        band[qty]["reached"] = {"min": min(vals), "max": max(vals)}


def target(
    case: Case, plate: Mapping[str, float], points: list[BandPoint], start: BandPoint | None
) -> dict:
    """Whether a table's plate twist and height lie inside the band together: the band
    point nearest to them, each measured in the table's own precision (TABLE_TWIST_TOL_RAD,
    TABLE_HEIGHT_TOL_M; inside within 1), searched from `start` (the column's closest
    posture: from the frictionless posture SLSQP can stop at a farther local minimum)."""
    m = case.measures

    def off(q):  # noqa: ANN001, ANN202
        return ((m.twist(q) - plate["twist_rad"]) / TABLE_TWIST_TOL_RAD) ** 2 + (
            (m.height(q) - plate["height_m"]) / TABLE_HEIGHT_TOL_M
        ) ** 2

    # scaled to O(1) near the answer (unscaled, SLSQP stops at once: its tolerances are absolute)
    bp = search(case, lambda q: 1e-3 * off(q), start=start if start and start.converged else None)
    points.append(bp)
    q = bp.x[: case.plan.nq]
    e = point_json(case, bp)
    e["distance"] = math.sqrt(max(0.0, off(q)))
    e["twist_off_rad"] = m.twist(q) - plate["twist_rad"]
    e["height_off_m"] = m.height(q) - plate["height_m"]
    e["table_twist_rad"], e["table_height_m"] = plate["twist_rad"], plate["height_m"]
    if not bp.converged:
        e["inside"] = None
    elif e["distance"] <= 1.0:
        e["inside"] = True
    else:  # a converged nearest point short of the table: outside, unless on the edge
        e["inside"] = None if search_edge(e["at_search_edge"]) else False
    return e


def inside(band: dict, qty: str, value: float) -> bool | None:
    """Whether a value lies inside the band of `qty`: True where certified points reach
    past it on both sides; False where a converged extreme inside the search region stops
    short of it; None (undetermined) where the extreme on its side did not converge or
    ended on the search region's edge."""
    b = band[qty]
    tol = TABLE_TWIST_TOL_RAD if qty == "twist" else TABLE_HEIGHT_TOL_M
    lo, hi = b["reached"]["min"] - tol, b["reached"]["max"] + tol
    if lo <= value <= hi:
        return True
    end, far = (b["min"], lo + tol) if value < lo else (b["max"], hi - tol)
    # a bound only where the extreme converged inside the region and is the farthest point
    # found (a certified point beyond it shows a local extreme)
    if (
        end["converged"]
        and not search_edge(end["at_search_edge"])
        and abs(end["value"] - far) < 1e-6
    ):
        return False
    return None


def search_edge(at_edge: Sequence[str]) -> bool:
    """Whether a point's coordinates on the region's edge make it a search artefact: the
    plate's tilt limit is part of the band's definition (a level plate, as the posture
    calibration sets it), every other coordinate's limit only bounds the search."""
    return any(c not in ("plate.rot_x", "plate.rot_y") for c in at_edge)


def closest(
    case: Case,
    table: np.ndarray,
    points: list[BandPoint],
    stats: Sequence[str] = ("mean", "max"),
    seeds: Mapping[str, BandPoint] | None = None,
    col: str = "",
) -> dict:
    """The smallest mean and (separately) max node distance to a table over the band (each
    search from `seeds[f"closest.{col}.{stat}"]` where given)."""
    m = case.measures
    out = {}
    for stat in stats:
        minimax = stat == "max"
        seed = (seeds or {}).get(f"closest.{col}.{stat}")
        if minimax:
            bp = search(case, lambda q: m.distances_mm(q, table), minimax=True, start=seed)
        else:
            bp = search(case, lambda q: float(np.mean(m.distances_mm(q, table))), start=seed)
        points.append(bp)
        d = m.distances_mm(bp.x[: case.plan.nq], table)
        e = point_json(case, bp)
        e.update({"mean_mm": float(np.mean(d)), "max_mm": float(np.max(d))})
        e["_point"] = bp
        out[stat] = e
    return out


def spread_share(case: Case, tables: Mapping[str, np.ndarray]) -> dict:
    """Which part of the spread between Table 2's columns friction can produce: the
    experiment's displacement from the paper's frictionless simulation, node by node,
    applied to this model's frictionless posture; the band's closest displacement to it
    (mean node distance, mm) against the spread's own mean size."""
    m = case.measures
    q0 = case.x0[: case.plan.nq]
    base = m.mod.node_positions(q0)[m.moving]
    delta = tables["experiment"] - tables["simulation"]
    target = base + delta
    size = 1e3 * float(np.mean(np.linalg.norm(delta, axis=1)))
    bp = search(case, lambda q: float(np.mean(m.distances_mm(q, target))))
    left = float(np.mean(m.distances_mm(bp.x[: case.plan.nq], target)))
    return {
        "spread_mean_mm": size,
        "left_mean_mm": left,
        "share": 1.0 - left / size if size else math.nan,
        "converged": bp.converged,
        "reason": bp.reason,
    }


# ----------------------------------------------------------------------- motion


def stroke_rows(start_inputs: Mapping[str, float]) -> tuple[list[float], list[dict[str, float]]]:
    """Down (actives shortened together by STROKE_M) and back up, STROKE_STEPS each way:
    (shortening per row, m) and the input rows."""
    levels = [STROKE_M * k / STROKE_STEPS for k in range(STROKE_STEPS + 1)]
    path = levels + levels[-2::-1]
    rows = [{f"{a}.length": start_inputs[f"{a}.length"] - d for a in ACTIVE} for d in path]
    return path, rows


def hysteresis(rig: Robot, model: str, mu: float, group: str = "all") -> dict:
    """The servo-driven motion up and down with friction (rig actuation): the loop's width
    (at each shortening visited both ways, the largest distance of a moving node between
    the two postures, mm), the plate's height on both ways, and what the load cells read
    against the plate side."""
    system = with_model(rig.system, model)
    start = rig.solve()
    path, rows = stroke_rows(start.inputs)
    res = M.motion(system, rows, "forward", overrides=mu_overrides(group, mu))
    free = M.motion(system, rows, "forward")  # frictionless: the same path both ways
    n = STROKE_STEPS
    ok = all(r.converged for r in res)
    widths, heights_down, heights_up = [], [], []
    for k in range(n + 1):
        down, up = res[k], res[2 * n - k]
        widths.append(
            1e3 * max(np.linalg.norm(down.nodes[v] - up.nodes[v]) for v in paperdata.MOVING_NODES)
            if down.converged and up.converged
            else math.nan
        )
        heights_down.append(float(down.coordinates["plate.z"]))
        heights_up.append(float(up.coordinates["plate.z"]))
    cells = []
    for r in res:
        seg = r.friction.segment_tensions_n if r.friction else {}
        cells.append(
            {
                a: {
                    "motor_side_n": float(seg[a][0]) if a in seg else r.cables[a].tension_n,
                    "plate_side_n": float(seg[a][-1]) if a in seg else r.cables[a].tension_n,
                }
                for a in ACTIVE
            }
        )
    gap = [abs(c[a]["motor_side_n"] - c[a]["plate_side_n"]) for c in cells for a in ACTIVE]
    slipped = sorted(
        {
            f"{p.cable}@{p.node}"
            for r in res
            if r.friction
            for p in r.friction.pulleys
            if p.state == F.SLIP
        }
    )
    finite = [w for w in widths if math.isfinite(w)]
    return {
        "model": model,
        "mu": mu,
        "group": group,
        "converged": ok,
        "steps": len(rows),
        "shortening_m": path,
        "loop_width_mm": widths,
        "hysteresis_mm": max(finite) if finite else math.nan,
        "closing_gap_mm": widths[0],  # back at the start: what the cycle leaves behind
        "plate_height_down_m": heights_down,
        "plate_height_up_m": heights_up,
        "plate_height_frictionless_m": [float(r.coordinates["plate.z"]) for r in free[: n + 1]],
        "plate_twist_rad": [D.plate_twist(r.nodes, system.topology) for r in res],
        "plate_twist_frictionless_rad": [D.plate_twist(r.nodes, system.topology) for r in free],
        "n21_m": [r.nodes["n21"].tolist() for r in res],
        "n21_frictionless_m": [r.nodes["n21"].tolist() for r in free],
        "load_cells": cells,
        "max_motor_minus_plate_n": max(gap) if gap else math.nan,
        "slipped": slipped,
    }


# ----------------------------------------------------------------------- the study


def nested_seeds(case: Case, previous: dict | None) -> dict[str, BandPoint]:
    """The band points of a previous case that lie in this case's band, to start from: the
    same rig, model and contacts at a mu no larger (a contact's allowance grows with mu, so
    the bands nest), each certified again here (segment tensions and every contact's band)."""
    if previous is None or previous["mu"] > case.mu:
        return {}
    if (previous["rig"], previous["model"], previous["group"]) != (
        case.rig,
        case.model,
        case.group,
    ):
        return {}
    return {
        key: bp
        for key, bp in previous["_points"].items()
        if bp.converged and F.certify_posture(case.system, case.plan, bp.x, case.p, bp.extra).passed
    }


def case_result(
    case: Case,
    tables: Mapping[str, np.ndarray],
    plates: Mapping[str, Mapping[str, float]],
    columns: Sequence[str] = ("simulation", "experiment"),
    band: bool = True,
    stats: Sequence[str] = ("mean", "max"),
    targets: bool = True,
    previous: dict | None = None,
) -> dict:
    """A case: per column the closest postures (smallest mean and smallest max node
    distance), the band of plate height and twist (`band`) and whether a column's twist and
    height lie inside it. With `previous` (the result of the same case at a smaller mu) each
    search starts from its answer, which lies inside this band too (nested_seeds), and the
    band reaches at least as far as those answers. `_points` (the band points by search)
    is for the next case; drop it before writing JSON."""
    t0 = time.process_time()
    seeds = nested_seeds(case, previous)
    points: list[BandPoint] = []
    found: dict[str, BandPoint] = {}
    out: dict = {"rig": case.rig, "model": case.model, "mu": case.mu, "group": case.group}
    out["closest"] = {col: closest(case, tables[col], points, stats, seeds, col) for col in columns}
    for col in columns:
        for stat, e in out["closest"][col].items():
            found[f"closest.{col}.{stat}"] = e["_point"]
    if band:
        n = len(points)
        out["band"] = plate_band(case, points, seeds)
        keys = [f"{q}.{e}" for q in ("height", "twist") for e in ("min", "max")]
        found.update(zip(keys, points[n:]))
        reached(case, [*points, *seeds.values()], out["band"])
    out["target"] = {}
    for col in columns if targets else ():
        pl = plates[col]
        if "band" in out and False in (
            inside(out["band"], "twist", pl["twist_rad"]),
            inside(out["band"], "height", pl["height_m"]),
        ):
            continue  # a converged end of the band already leaves the table outside
        out["target"][col] = target(case, pl, points, out["closest"][col]["mean"]["_point"])
    if band:  # every point found, the target tests' too, and those carried from `previous`
        reached(case, [*points, *seeds.values()], out["band"])
    for col in columns:
        for e in out["closest"][col].values():
            e.pop("_point")
    out["tables"] = {col: dict(plates[col]) for col in columns}
    out["cpu_s"] = time.process_time() - t0
    out["started_from_mu"] = previous["mu"] if seeds else None
    out["band_points"] = len(points)
    out["band_points_converged"] = sum(bp.converged for bp in points)
    out["band_points_held"] = [
        e["servos_hold_it"]["stable"]
        for e in _point_entries(out)
        if e.get("servos_hold_it") is not None
    ]
    out["_points"] = found
    return out


def _point_entries(result: dict) -> list[dict]:
    """Every band point's entry in a case result (closest, band ends, target tests)."""
    out = [e for col in result["closest"].values() for e in col.values()]
    out += [e for q in result.get("band", {}).values() for k, e in q.items() if k != "reached"]
    return out + list(result["target"].values())


def verdicts(result: dict) -> dict:
    """Per column: whether the plate's twist and height lie inside the band together (the
    target test, run where the band's ends do not already leave the table outside), each
    alone (the band's ends), and the closest distances."""
    out = {}
    for col, c in result["closest"].items():
        tg = result["target"].get(col)
        e = {
            "inside_band": tg["inside"] if tg else None,
            "mean_mm": c["mean"]["mean_mm"],
            "max_mm": c["max"]["max_mm"] if "max" in c else None,
            "nearest_twist_height_distance": tg["distance"] if tg else None,
        }
        if "band" in result:
            pl = result["tables"][col]
            e["twist_inside"] = inside(result["band"], "twist", pl["twist_rad"])
            e["height_inside"] = inside(result["band"], "height", pl["height_m"])
            if e["inside_band"] is None and False in (e["twist_inside"], e["height_inside"]):
                e["inside_band"] = False
        out[col] = e
    return out


def fit(results: Sequence[dict]) -> dict:
    """The (model, mu) of the smallest experiment mean distance among the cases with every
    contact (ties within SAME_MM: the smallest mu, capstan before bearing)."""
    cands = [
        r
        for r in results
        if r["group"] == "all" and r["closest"]["experiment"]["mean"]["converged"]
    ]
    best = min(r["closest"]["experiment"]["mean"]["mean_mm"] for r in cands)
    tied = [r for r in cands if r["closest"]["experiment"]["mean"]["mean_mm"] <= best + SAME_MM]
    return min(tied, key=lambda r: (r["mu"], r["model"] != "capstan"))


def study(
    tension_robot: Robot, rig: Robot, general, tables: Mapping[str, dict]
) -> tuple[dict, dict]:
    """The section: (report.json's `friction`, the details behind it)."""
    c0 = time.process_time()
    arrays = {col: table_array(t) for col, t in tables.items()}
    plates = {col: table_plate(t, tension_robot.topology) for col, t in tables.items()}
    systems = {m: with_model(tension_robot.system, m) for m in ("capstan", "bearing")}
    results: list[dict] = []
    for model, mu, stats in REPORT_CASES:  # each from the same model's last (nested bands)
        prev = next((r for r in reversed(results) if r["model"] == model), None)
        case = make_case("load cells", systems[model], general.x, model, mu, "all")
        results.append(case_result(case, arrays, plates, stats=stats, previous=prev))
    best = fit(results)
    groups = [
        case_result(
            make_case("load cells", systems["capstan"], general.x, "capstan", CAPSTAN_MU_MAX, g),
            arrays, plates, columns=("experiment",), band=False, stats=("mean",),
        )
        for g in ("mid", "saddle")
    ]  # fmt: skip
    head = make_case(
        "load cells", systems[best["model"]], general.x, best["model"], best["mu"], "all"
    )
    spread = spread_share(head, arrays)
    # the file's rig at the servo lengths of the frictionless posture
    rig_start = rig.solve()
    servo = case_result(
        make_case("servo lengths", with_model(rig.system, "capstan"), rig_start.x, "capstan",
                  CAPSTAN_MU_MAX, "all"),
        arrays, plates, band=False, stats=("mean",), targets=False,
    )  # fmt: skip
    motions = [hysteresis(rig, model, mu) for model, mu, _ in REPORT_CASES]
    fit_motion = next(m for m in motions if (m["model"], m["mu"]) == (best["model"], best["mu"]))
    v = verdicts(best)
    entry = {
        "model": best["model"],
        "mu_fit": best["mu"],
        "simulation": {k: v["simulation"][k] for k in ("mean_mm", "max_mm", "inside_band")},
        "experiment": {k: v["experiment"][k] for k in ("mean_mm", "max_mm", "inside_band")},
        "hysteresis_mm": fit_motion["hysteresis_mm"],
        "rig": "load cells",
    }
    m0 = Measures(systems["capstan"])
    q0 = general.x[: m0.mod.NQ]
    details = {
        "load_cells_at": "the motor (spring) side: the route's start, before the first pulley; "
        "prismgen's cable law acts at that first segment",
        "assumptions": {
            "pulley_radius_m": PULLEY_RADIUS_M,
            "bore_radius_m": BORE_RADIUS_M,
            "bearing_mu_range": BEARING_MU_RANGE,
            "capstan_mu_max": CAPSTAN_MU_MAX,
            "tilt_reach_rad": TILT_REACH_RAD,
            "reach": REACH,
            "band_max_iter": BAND_MAX_ITER,
            "table_height_tol_m": TABLE_HEIGHT_TOL_M,
            "table_twist_tol_rad": TABLE_TWIST_TOL_RAD,
            "stroke_m": STROKE_M,
            "stroke_steps": STROKE_STEPS,
        },
        "tables": plates,
        "frictionless": {
            "height_m": float(general.coordinates["plate.z"]),
            "twist_rad": D.plate_twist(general.nodes, tension_robot.topology),
            **{
                f"{col}_mean_mm": float(np.mean(m0.distances_mm(q0, arrays[col]))) for col in arrays
            },
        },
        "cases": results,
        "verdicts": {f"{r['model']} {r['mu']:g}": verdicts(r) for r in results},
        "groups": groups,
        "spread": spread,
        "servo_lengths": servo,
        "servo_lengths_verdicts": verdicts(servo),
        "motions": motions,
        "cpu_s": time.process_time() - c0,
    }
    for r in (*results, *groups, servo):
        r.pop("_points")
    return entry, details
