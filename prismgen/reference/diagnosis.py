"""Why Table 2 comes out as it does: tension-ratio scans, permuted inputs, mirrored wirings,
and the best 3-fold symmetric posture (the floor any model with symmetric inputs can reach).

The scans solve many equilibria at once with `Robot.solve_batch`, in waves that start next
to a solved point and move outward along the scan, each point warm-started from its nearest
solved neighbour (a continuation along the scan). Points the batch leaves unconverged go to
`Robot.solve` from the nearest solved neighbour. Every equilibrium is checked independently
by evaluating the generated residual at it.

Angles: the plate twist is measured from the nodes (not from a solver coordinate), as the
mean rotation about z of the plate nodes about their centroid relative to the plate's own
frame, so that it reads the same for the model and for a table.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import time
from collections.abc import Callable, Mapping, Sequence

import numpy as np
from scipy.optimize import least_squares, minimize, minimize_scalar

from prismgen.api import Robot
from prismgen.model.registry import load_any
from prismgen.model.rotations import rot_z
from prismgen.model.topology import Cable, Topology
from prismgen.paper import data as paperdata
from prismgen.paper.data import ACTIVE, PASSIVE
from prismgen.statics import equilibrium
from prismgen.symbolic.codegen import ship_module

SADDLE = "s"
RESIDUAL_CHECK = 1e-6  # largest |residual| (N, N m, m) accepted as an equilibrium
WAVE = 3  # scan points per direction per batched call
FALLBACK_EVALUATIONS = 300  # budget of a serial fallback solve for a scan point
WIRING_EVALUATIONS = 1000  # budget of a mirrored wiring's solve at Table 1's inputs
WIRING_MAX_ITER = 12  # batched Newton iterations per wave for a mirrored wiring's scan


# ------------------------------------------------------------------------- geometry


def plate_twist(nodes: Mapping[str, np.ndarray], topology: Topology, plate: str = "plate") -> float:
    """Rotation (rad, right-handed about +z) of a plate's nodes about their centroid,
    relative to the plate's own frame: the circular mean over its nodes."""
    body = topology.body(plate)
    names = list(body.nodes)
    pts = np.array([np.asarray(nodes[n], dtype=float)[:2] for n in names])
    loc = np.array([np.asarray(body.nodes[n], dtype=float)[:2] for n in names])
    a = pts - pts.mean(axis=0)
    b = loc - loc.mean(axis=0)
    d = np.arctan2(a[:, 1], a[:, 0]) - np.arctan2(b[:, 1], b[:, 0])
    return float(math.atan2(np.mean(np.sin(d)), np.mean(np.cos(d))))


def symmetry_map(topology: Topology, order: int = 3) -> dict[str, str]:
    """The node permutation of a rotation by 2 pi / order about z that maps the design
    (base nodes, plate nodes in the plate frame, bars by their held ends) onto itself."""
    rot = rot_z(2 * math.pi / order)
    out: dict[str, str] = {}
    for body in topology.bodies:
        pos = {n: np.asarray(v, dtype=float) for n, v in body.nodes.items()}
        for n, v in pos.items():
            w = rot @ v
            match = [m for m, u in pos.items() if np.linalg.norm(u - w) < 1e-6]
            if len(match) != 1:
                raise ValueError(f"{topology.name}: body {body.name} is not {order}-fold symmetric")
            out[n] = match[0]
    held = {n for b in topology.bodies for n in b.nodes}
    by_anchor = {}
    for bar in topology.bars:
        anchor, tip = bar.ends if bar.ends[0] in held else bar.ends[::-1]
        by_anchor[anchor] = tip
    for anchor, tip in by_anchor.items():
        out[tip] = by_anchor[out[anchor]]
    return out


@dataclasses.dataclass
class SymmetricFit:
    nodes: dict[str, np.ndarray]
    distances_m: dict[str, float]
    mean_m: float
    max_m: float
    parameters: dict[str, float]


def symmetric_floor(
    topology: Topology, table: Mapping[str, np.ndarray], nodes: Sequence[str]
) -> SymmetricFit:
    """The 3-fold symmetric posture of the robot's kinematics closest to `table`.

    Parameters: plate height and twist, and for each stage one bar direction (polar and
    azimuth angles in the frame of its held end, rotated with the symmetry); the other bars
    follow by the symmetry, every bar keeps its length. Least squares over the coordinates
    first, then the mean node distance itself is minimised from there (the report's
    statistic), so no symmetric posture of this kinematics is closer on average (locally).
    """
    sigma = symmetry_map(topology)
    plate = next(b for b in topology.bodies if b.kind == "free")
    fixed = {
        n: np.asarray(v, float)
        for b in topology.bodies
        if b.kind == "fixed"
        for n, v in b.nodes.items()
    }
    held = set(fixed) | set(plate.nodes)
    bars = []  # one representative bar per orbit: (anchor, tip, length)
    seen: set[str] = set()
    for bar in topology.bars:
        anchor, tip = bar.ends if bar.ends[0] in held else bar.ends[::-1]
        if tip in seen:
            continue
        orbit = {tip, sigma[tip], sigma[sigma[tip]]}
        seen |= orbit
        bars.append((anchor, tip, bar.length_m))
    if len(bars) * 3 != len(topology.bars):
        raise ValueError(f"{topology.name}: bars do not form 3-fold orbits")
    # each node as the k-th image of a representative
    rep_of: dict[str, tuple[str, int]] = {}
    reps = list(fixed)[:1] + list(plate.nodes)[:1] + [t for _, t, _ in bars]
    for r in reps:
        n = r
        for k in range(3):
            rep_of.setdefault(n, (r, k))
            n = sigma[n]
    rot = rot_z(2 * math.pi / 3)
    rots = [np.eye(3), rot, rot @ rot]
    local = {n: np.asarray(v, float) for n, v in plate.nodes.items()}
    zmean = np.mean([table[n][2] for n in plate.nodes])

    def posture(v: np.ndarray) -> dict[str, np.ndarray]:
        h, psi = v[0], v[1]
        pos: dict[str, np.ndarray] = {}
        for n in plate.nodes:
            pos[n] = rot_z(psi) @ local[n] + np.array([0.0, 0.0, h])
        pos.update(fixed)
        for i, (anchor, tip, length) in enumerate(bars):
            pol, az = v[2 + 2 * i], v[3 + 2 * i]
            base_az = math.atan2(pos[anchor][1], pos[anchor][0])
            d = np.array(
                [
                    math.sin(pol) * math.cos(az + base_az),
                    math.sin(pol) * math.sin(az + base_az),
                    math.cos(pol),
                ]
            )
            rep_tip = pos[anchor] + length * d
            for k in range(3):
                n = tip
                for _ in range(k):
                    n = sigma[n]
                pos[n] = rots[k] @ rep_tip
        # plate nodes and base nodes are already symmetric by construction
        return pos

    target = np.concatenate([np.asarray(table[n], float) for n in nodes])

    def resid(v):
        p = posture(v)
        return np.concatenate([p[n] for n in nodes]) - target

    best = None
    for psi0 in np.linspace(-math.pi / 3, math.pi / 3, 5):
        v0 = [zmean, psi0]
        for anchor, tip, _ in bars:
            up = np.mean([table[n][2] for n in (tip, sigma[tip], sigma[sigma[tip]])]) > zmean / 2
            # start upward from the base, downward from the plate
            v0 += [0.3 if up and anchor in fixed else math.pi - 0.3, 0.0]
        for az0 in (-1.0, 1.0):
            v0s = np.array(v0, float)
            v0s[3::2] = az0
            sol = least_squares(resid, v0s, xtol=1e-12, ftol=1e-12)
            if best is None or sol.cost < best.cost:
                best = sol

    def mean_dist(v):
        return float(np.mean(np.linalg.norm(resid(v).reshape(-1, 3), axis=1)))

    refined = minimize(
        mean_dist,
        best.x,
        method="Nelder-Mead",
        options={"xatol": 1e-9, "fatol": 1e-12, "maxiter": 4000},
    )
    v = refined.x if refined.fun < mean_dist(best.x) else best.x
    p = posture(v)
    dist = {n: float(np.linalg.norm(p[n] - np.asarray(table[n], float))) for n in nodes}
    names = ["plate_height_m", "plate_twist_rad"]
    for anchor, tip, _ in bars:
        names += [f"{anchor}-{tip}.polar_rad", f"{anchor}-{tip}.azimuth_rad"]
    return SymmetricFit(
        p,
        dist,
        float(np.mean(list(dist.values()))),
        float(max(dist.values())),
        dict(zip(names, map(float, v))),
    )


# ---------------------------------------------------------------------- equilibria


def _input_setter(robot: Robot) -> Callable[[np.ndarray, Mapping[str, float]], np.ndarray]:
    names = list(robot.module.INPUT_NAMES)
    idx = {n: names.index(n) for n in names}

    def setter(p: np.ndarray, values: Mapping[str, float]) -> np.ndarray:
        q = p.copy()
        for k, v in values.items():
            q[idx[k]] = v
        return q

    return setter


def _group(values: Mapping[str, float]) -> dict[str, float]:
    """{'active': 65, 'passive': 90} -> the cable inputs of the paper robot's wire groups."""
    out = {}
    for wires, key in ((ACTIVE, "active"), (PASSIVE, "passive")):
        if key in values:
            out.update({f"{w}.tension": float(values[key]) for w in wires})
    return out


def check_equilibria(robot: Robot, x: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Independent check: the largest |residual| of each (x, p) row."""
    with np.errstate(all="ignore"):
        r = robot.module.residual_batch(np.atleast_2d(x), np.atleast_2d(p))
    m = np.max(np.abs(r), axis=1)
    return np.where(np.isfinite(m), m, np.inf)


def scan_equilibria(
    robot: Robot,
    p_rows: np.ndarray,
    start: int,
    x_start: np.ndarray,
    fallback_evaluations: int = FALLBACK_EVALUATIONS,
    max_iter: int = 30,
    waves: bool = True,
) -> tuple[np.ndarray, np.ndarray, dict]:
    """Equilibria for the rows of `p_rows` (a path through input space), batched.

    Waves of WAVE points on each side of row `start` are solved in one `solve_batch` call,
    each point starting from the solution at the nearest already solved point (for the
    first wave, `x_start`; `waves=False` skips this and starts every point there).
    Unconverged points are retried once from their nearest solved
    neighbour, then by the full solver (Newton, homotopy, LM, then continuation from the
    neighbour) under a budget of `fallback_evaluations` evaluations. Returns x (N, NX), a mask of
    independently checked equilibria and counts of what was needed.
    """
    n = len(p_rows)
    nx = robot.module.NX
    xs = np.full((n, nx), np.nan)
    ok = np.zeros(n, bool)
    stats = {"points": n, "batched_calls": 0, "batched_converged": 0, "serial": 0}
    left, right = start, start + 1  # next unsolved on each side: left goes down, right up
    if not waves:
        left, right = -1, n  # no continuation: one batched pass from x_start below
    first = True
    while left >= 0 or right < n:
        idx, x0 = [], []
        lo = list(range(left, max(left - WAVE, -1), -1))
        hi = list(range(right, min(right + WAVE, n)))
        for side, seq in ((-1, lo), (1, hi)):
            if not seq:
                continue
            anchor = seq[0] - side  # the solved neighbour the wave grows from
            if first or anchor < 0 or anchor >= n or not ok[anchor]:
                anchor = _nearest_ok(ok, seq[0])
            guess = x_start if anchor is None else xs[anchor]
            idx += seq
            x0 += [guess] * len(seq)
        first = False
        left -= len(lo)
        right += len(hi)
        x, conv, _ = robot.solve_batch(p_rows[idx], np.array(x0), max_iter=max_iter)
        stats["batched_calls"] += 1
        good = conv & (check_equilibria(robot, x, p_rows[idx]) < RESIDUAL_CHECK)
        for k, i in enumerate(idx):
            if good[k]:
                xs[i], ok[i] = x[k], True
    # a second batched pass for the points left over, from their nearest solved neighbour
    # (from x_start if nothing converged yet)
    todo = [i for i in range(n) if not ok[i]]
    if todo:
        x0 = np.array([x_start if not ok.any() else xs[_nearest_ok(ok, i)] for i in todo])
        x, conv, _ = robot.solve_batch(p_rows[todo], x0, max_iter=max_iter)
        stats["batched_calls"] += 1
        good = conv & (check_equilibria(robot, x, p_rows[todo]) < RESIDUAL_CHECK)
        for k, i in enumerate(todo):
            if good[k]:
                xs[i], ok[i] = x[k], True
    stats["batched_converged"] = int(ok.sum())
    saved = robot.options
    robot.options = dataclasses.replace(saved, max_evaluations=fallback_evaluations)
    try:
        for i in range(n):
            if ok[i] or fallback_evaluations <= 0:
                continue
            j = _nearest_ok(ok, i)
            stats["serial"] += 1
            res = equilibrium.solve_inputs(
                robot.system, p_rows[i].copy(), (x_start if j is None else xs[j]).copy()
            )
            if not res.converged and j is not None:
                res = equilibrium.continuation(robot.system, xs[j], p_rows[j], p_rows[i].copy())
            if res.converged and check_equilibria(robot, res.x, p_rows[i])[0] < RESIDUAL_CHECK:
                xs[i], ok[i] = res.x, True
    finally:
        robot.options = saved
    stats["serial_converged"] = int(ok.sum()) - stats["batched_converged"]
    return xs, ok, stats


def _nearest_ok(ok: np.ndarray, i: int) -> int | None:
    good = np.flatnonzero(ok)
    if not good.size:
        return None
    return int(good[np.argmin(np.abs(good - i))])


@dataclasses.dataclass
class Posture:
    """What the diagnosis needs of one equilibrium."""

    converged: bool
    nodes: dict[str, np.ndarray] | None
    twist_rad: float
    saddle_n: float
    saddle_length_m: float
    x: np.ndarray | None = None


def posture_of(robot: Robot, x: np.ndarray | None, p: np.ndarray, ok: bool) -> Posture:
    mod = robot.module
    if not ok or x is None:
        return Posture(False, None, math.nan, math.nan, math.nan)
    pos = mod.node_positions(x[: mod.NQ])
    nodes = {n: np.asarray(pos[i]) for i, n in enumerate(mod.NODE_NAMES)}
    s = list(mod.CABLE_NAMES).index(SADDLE)
    lengths = mod.cable_lengths(x[: mod.NQ])
    return Posture(
        True,
        nodes,
        plate_twist(nodes, robot.topology),
        float(x[mod.NQ + mod.NB + s]),
        float(np.asarray(lengths).ravel()[s]),
        x,
    )


# ------------------------------------------------------------------------- diagnosis


RATIO_GRID = np.geomspace(0.1, 10.0, 81)
WIRING_GRID = np.geomspace(0.1, 10.0, 25)


def ratio_scan(
    robot: Robot,
    base_x: np.ndarray,
    tables: Mapping[str, Mapping[str, np.ndarray]],
    vary: str,
    active_n: float,
    passive_n: float,
    ratios: np.ndarray = RATIO_GRID,
    fallback_evaluations: int = FALLBACK_EVALUATIONS,
    max_iter: int = 30,
    waves: bool = True,
) -> dict:
    """Scan the passive/active tension ratio by changing one wire group's tension.

    vary="passive": the actives stay at `active_n`, the passives go to ratio * active_n;
    vary="active": the passives stay at `passive_n`, the actives go to passive_n / ratio.
    The saddle keeps its law (held at l_s for the paper robot).
    """
    setp = _input_setter(robot)
    p0 = robot.input_vector()
    ratios = np.asarray(ratios, float)
    if vary == "passive":
        tens = [(active_n, r * active_n) for r in ratios]
    else:
        tens = [(passive_n / r, passive_n) for r in ratios]
    p_rows = np.array([setp(p0, _group({"active": a, "passive": q})) for a, q in tens])
    start = int(np.argmin(np.abs(np.log(ratios / (passive_n / active_n)))))
    xs, ok, stats = scan_equilibria(
        robot, p_rows, start, base_x, fallback_evaluations, max_iter, waves
    )
    points = []
    for k, r in enumerate(ratios):
        post = posture_of(robot, xs[k], p_rows[k], bool(ok[k]))
        row = {
            "ratio": float(r),
            "active_n": tens[k][0],
            "passive_n": tens[k][1],
            "converged": post.converged,
            "twist_rad": post.twist_rad,
            "saddle_n": post.saddle_n,
        }
        for col, table in tables.items():
            err = paperdata.node_error(post.nodes, table) if post.converged else None
            row[f"{col}_mean_m"] = err["mean_m"] if err else math.nan
            row[f"{col}_max_m"] = err["max_m"] if err else math.nan
        points.append(row)
    out = {
        "vary": vary,
        "held_n": active_n if vary == "passive" else passive_n,
        "points": points,
        "solver": stats,
        "twist_sign_change": sign_changes(points),
        "best": {},
    }
    for col, table in tables.items():
        out["best"][col] = refine_best(
            robot, p0, xs, ok, points, col, table, vary, active_n, passive_n
        )
    return out


def sign_changes(points: Sequence[Mapping]) -> list[dict]:
    """Ratios where the twist changes sign: linear interpolation of the twist in the ratio
    between two neighbouring converged scan points of opposite sign."""
    out = []
    conv = [p for p in points if p["converged"]]
    for a, b in zip(conv, conv[1:]):
        ta, tb = a["twist_rad"], b["twist_rad"]
        if ta == 0.0:
            out.append({"ratio": a["ratio"], "between": [a["ratio"], a["ratio"]]})
        elif ta * tb < 0:
            r = a["ratio"] + (b["ratio"] - a["ratio"]) * ta / (ta - tb)
            out.append({"ratio": float(r), "between": [a["ratio"], b["ratio"]]})
    return out


def refine_best(robot, p0, xs, ok, points, col, table, vary, active_n, passive_n) -> dict:
    """The scan's best ratio for one column, refined by a bounded 1-D search between the
    grid point's neighbours (warm-started solves)."""
    key = f"{col}_mean_m"
    vals = np.array([p[key] if p["converged"] else np.inf for p in points])
    if not np.isfinite(vals).any():
        return {"converged": False}
    k = int(np.argmin(vals))
    ratios = [p["ratio"] for p in points]
    lo, hi = ratios[max(k - 1, 0)], ratios[min(k + 1, len(ratios) - 1)]
    setp = _input_setter(robot)
    cache: dict[float, tuple] = {}

    def tensions(r):
        return (active_n, r * active_n) if vary == "passive" else (passive_n / r, passive_n)

    def solve(r):
        a, q = tensions(r)
        p = setp(p0, _group({"active": a, "passive": q}))
        res = equilibrium.solve_inputs(robot.system, p, xs[k].copy())
        good = res.converged and check_equilibria(robot, res.x, p)[0] < RESIDUAL_CHECK
        post = posture_of(robot, res.x if good else None, p, good)
        cache[r] = post
        return post

    def f(r):
        post = solve(r)
        return paperdata.node_error(post.nodes, table)["mean_m"] if post.converged else 1.0

    opt = minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": 1e-5})
    r = float(opt.x)
    post = cache.get(r) or solve(r)
    if not post.converged or f(r) > vals[k]:
        r = ratios[k]
        post = solve(r)
    err = paperdata.node_error(post.nodes, table)
    a, q = tensions(r)
    return {
        "converged": True,
        "ratio": r,
        "active_n": a,
        "passive_n": q,
        "saddle_n": post.saddle_n,
        "twist_rad": post.twist_rad,
        "mean_m": err["mean_m"],
        "max_m": err["max_m"],
    }


def permutations(
    robot: Robot,
    base_x: np.ndarray,
    tables: Mapping[str, Mapping[str, np.ndarray]],
    values: Mapping[str, float],
) -> list[dict]:
    """Table 1's active, passive and saddle values permuted among the three wire groups.

    Each assignment is solved twice: with the saddle held at l_s (its assigned value
    unused; the saddle tension is then solved), and with the saddle at the assigned tension
    (law `tension`; its length is then free).
    """
    setp = _input_setter(robot)
    p0 = robot.input_vector()
    names = list(robot.module.INPUT_NAMES)
    keys = ("active", "passive", "saddle")
    rows, p_rows = [], []
    for perm in itertools.permutations([values[k] for k in keys]):
        assign = dict(zip(keys, perm))
        for held in (True, False):
            p = setp(p0, _group(assign))
            if not held:
                w = names.index(f"{SADDLE}.w_tension")
                p[w : w + 3] = (1.0, 0.0, 0.0)
                p[names.index(f"{SADDLE}.tension")] = assign["saddle"]
            rows.append({**{f"{k}_n": assign[k] for k in keys}, "saddle_held": held})
            p_rows.append(p)
    p_rows = np.array(p_rows)
    x, conv, _ = robot.solve_batch(p_rows, base_x)
    good = conv & (check_equilibria(robot, x, p_rows) < RESIDUAL_CHECK)
    saved = robot.options
    robot.options = dataclasses.replace(saved, max_evaluations=FALLBACK_EVALUATIONS)
    try:
        for k in range(len(rows)):
            if not good[k]:  # the batch has no LM or homotopy: give the full solver a go
                res = equilibrium.solve_inputs(robot.system, p_rows[k].copy(), base_x.copy())
                ok = res.converged
                if ok and check_equilibria(robot, res.x, p_rows[k])[0] < RESIDUAL_CHECK:
                    x[k], good[k] = res.x, True
    finally:
        robot.options = saved
    for k, row in enumerate(rows):
        post = posture_of(robot, x[k], p_rows[k], bool(good[k]))
        row.update(
            converged=post.converged,
            twist_rad=post.twist_rad,
            saddle_tension_n=post.saddle_n,
            saddle_length_m=post.saddle_length_m,
            ratio=row["passive_n"] / row["active_n"],
        )
        for col, table in tables.items():
            err = paperdata.node_error(post.nodes, table) if post.converged else None
            row[f"{col}_mean_m"] = err["mean_m"] if err else math.nan
            row[f"{col}_max_m"] = err["max_m"] if err else math.nan
    return rows


# --------------------------------------------------------------------- wirings


def _design_azimuths(topology: Topology) -> dict[str, float]:
    out = {}
    for body in topology.bodies:
        for n, v in body.nodes.items():
            out[n] = math.atan2(v[1], v[0])
    return out


def plate_neighbours(topology: Topology, plate: str = "plate") -> dict[str, tuple[str, str]]:
    """For each base node, the two plate nodes next to it in azimuth (design frames)."""
    az = _design_azimuths(topology)
    plate_nodes = list(topology.body(plate).nodes)
    out = {}
    for body in topology.bodies:
        if body.kind != "fixed":
            continue
        for n in body.nodes:
            gap = sorted(plate_nodes, key=lambda m: abs(math.remainder(az[m] - az[n], 2 * math.pi)))
            out[n] = (gap[0], gap[1])
    return out


def mirrored_wire(cable: Cable, neighbours: Mapping[str, tuple[str, str]]) -> Cable:
    """The wire led to the other plate node next to its base node (pulley unchanged)."""
    first, last = cable.route[0], cable.route[-1]
    pair = neighbours[first]
    if last not in pair:
        raise ValueError(f"wire {cable.name} does not end next to its base node {first}")
    other = pair[1] if last == pair[0] else pair[0]
    return dataclasses.replace(cable, route=(*cable.route[:-1], other))


def rerouted_saddle(cable: Cable, sigma: Mapping[str, str], step: int) -> Cable:
    """The saddle loop with each bottom tip joined to the top-tip pair `step` places on
    along the symmetry (step 1 or 2; 0 is the loop itself). The loop stays 3-fold symmetric
    and alternates bottom and top tips; each top tip still carries two segments."""
    route = list(cable.route)
    pairs = cable.segments()
    bottoms, tops = route[0::2], route[1::2]
    link = {b: {a for s in pairs for a in s if b in s and a != b} for b in bottoms}
    omit = {b: next(t for t in tops if t not in link[b]) for b in bottoms}
    for b in bottoms:
        t = omit[b]
        for _ in range(step):
            t = sigma[t]
        link[b] = set(tops) - {t}
    # walk the 2-regular bipartite graph from the first bottom tip
    loop, prev, cur = [bottoms[0]], None, bottoms[0]
    while True:
        options = sorted(link[cur]) if cur in link else sorted(b for b in bottoms if cur in link[b])
        nxt = next(o for o in options if o != prev)
        if nxt == loop[0]:
            break
        loop.append(nxt)
        prev, cur = cur, nxt
        if len(loop) > len(route):
            raise ValueError("saddle rerouting did not close")
    if len(loop) != len(route):
        raise ValueError("the rerouted saddle is not one loop")
    return dataclasses.replace(cable, route=tuple(loop))


def wiring_variants(topology: Topology) -> list[tuple[str, Topology]]:
    """The paper topology with its actives and/or passives led to the other neighbouring
    plate node and/or the saddle rerouted (both symmetric ways): every combination but the
    paper's own. Each is a new topology (named by its change, hashed by content)."""
    neigh = plate_neighbours(topology)
    sigma = symmetry_map(topology)
    out = []
    for act, pas, sad in itertools.product((False, True), (False, True), (0, 1, 2)):
        if not (act or pas or sad):
            continue
        cables = []
        for c in topology.cables:
            if (act and c.name in ACTIVE) or (pas and c.name in PASSIVE):
                c = mirrored_wire(c, neigh)
            elif sad and c.name == SADDLE:
                c = rerouted_saddle(c, sigma, sad)
            cables.append(c)
        tag = "_".join(
            t for t, on in (("actives", act), ("passives", pas), (f"saddle{sad}", sad)) if on
        )
        topo = dataclasses.replace(
            topology,
            name=f"{topology.name}__mirror_{tag}",
            cables=tuple(cables),
            source_sha256=None,
            source_path=None,
            actuation="tension",  # the paper's model, as Table 2's simulation column
        )
        out.append((tag, topo))
    return out


def describe_wiring(topology: Topology) -> dict[str, str]:
    return {
        c.name: "-".join(c.route) + ("-" + c.route[0] if c.closed else "") for c in topology.cables
    }


def wiring_study(
    base_robot: Robot,
    base_x: np.ndarray,
    tables: Mapping[str, Mapping[str, np.ndarray]],
    active_n: float,
    passive_n: float,
    ratios: np.ndarray = WIRING_GRID,
) -> list[dict]:
    """Each mirrored wiring at Table 1's inputs and along the passive-tension scan.

    The scans are batched only (no serial fallback), and the solve at Table 1's inputs has
    WIRING_EVALUATIONS evaluations from the paper wiring's equilibrium and from the file's
    initial guess: a wiring that has no equilibrium near there is reported as such.
    """
    out = []
    for tag, topo in wiring_variants(base_robot.topology):
        t0, c0 = time.perf_counter(), time.process_time()
        robot = Robot.from_topology(topo, actuation="tension")  # generated once, then cached
        t1, c1 = time.perf_counter(), time.process_time()
        robot.options = dataclasses.replace(robot.options, max_evaluations=WIRING_EVALUATIONS)
        p = robot.input_vector()
        res = equilibrium.solve_inputs(robot.system, p.copy(), base_x.copy())
        if not res.converged:
            res = equilibrium.solve_inputs(robot.system, p.copy(), robot.initial_x())
        good = res.converged and check_equilibria(robot, res.x, p)[0] < RESIDUAL_CHECK
        post = posture_of(robot, res.x if good else None, p, good)
        entry = {
            "wiring": tag,
            "routes": describe_wiring(topo),
            "table1": {"converged": post.converged, "twist_rad": post.twist_rad},
        }
        for col, table in tables.items():
            err = paperdata.node_error(post.nodes, table) if post.converged else None
            entry["table1"][f"{col}_mean_m"] = err["mean_m"] if err else math.nan
            entry["table1"][f"{col}_max_m"] = err["max_m"] if err else math.nan
        # from Table 1's equilibrium along the scan; without one, every point from the
        # file's initial guess (Table 2's posture) in one batched pass
        start_x = res.x if good else robot.initial_x()
        scan = ratio_scan(
            robot,
            start_x,
            tables,
            "passive",
            active_n,
            passive_n,
            ratios,
            0,
            WIRING_MAX_ITER,
            waves=good,
        )
        entry["scan_converged"] = sum(pt["converged"] for pt in scan["points"])
        entry["scan_points"] = len(scan["points"])
        entry["best"] = scan["best"]
        entry["twist_sign_change"] = scan["twist_sign_change"]
        entry["seconds"] = {
            "module_wall": t1 - t0,
            "module_cpu": c1 - c0,
            "solve_wall": time.perf_counter() - t1,
            "solve_cpu": time.process_time() - c1,
        }
        out.append(entry)
    return out


def ship_wiring_modules() -> list[str]:
    """(Re)generate the mirrored wirings' modules into the shipped codegen/ (maintainers: run
    `python -m prismgen.reference.diagnosis` after a generator change; tests/test_codegen.py checks)."""

    paper = load_any("paper_triangular_2stage")
    return [str(ship_module(topo)) for _, topo in wiring_variants(paper)]


if __name__ == "__main__":  # pragma: no cover
    for written in ship_wiring_modules():
        print(written)
