"""Clearance: how close the bars come to each other and to the wires.

Bars are capsules of radius `bar_radius_m` (by default `Topology.clearance_radius_m()`,
half the largest bar diameter) around their centre segments, wire segments
capsules of radius `wire_radius_m`. The reported distances are *surface* distances:
centreline distance minus the radii; zero or negative means the parts touch or overlap.

Pairs that are joined are skipped: two bars sharing a node (a joint), and a bar with a
wire segment that ends at one of the bar's nodes (the wire is attached there).

    report = clearance(topology, result.nodes)  # bar_radius_m=0.01 to choose it
    report["closest"]  # {"pair": ["b21", "b22"], "kind": "bar-bar", "distance_m": ...}
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from prismgen.model.topology import Topology

DEFAULT_WIRE_RADIUS_M = 0.001
NEAR_MARGIN_M = 0.02  # pairs closer than this (surface distance) are listed in "near"

_EPS = 1e-15


@dataclass(frozen=True)
class SegmentDistance:
    """Closest points P = p0 + s (p1 - p0) and Q = q0 + t (q1 - q0), and |P - Q|."""

    distance: float
    s: float
    t: float
    point_a: np.ndarray
    point_b: np.ndarray


def _point_segment(p: np.ndarray, a: np.ndarray, d: np.ndarray, dd: float) -> tuple[float, float]:
    """Parameter u in [0, 1] of the point of segment a + u d closest to p, and the distance."""
    u = 0.0 if dd <= _EPS else min(1.0, max(0.0, float((p - a) @ d) / dd))
    return u, float(np.linalg.norm(a + u * d - p))


def segment_distance(p0, p1, q0, q1) -> SegmentDistance:
    """Minimum distance between the segments [p0, p1] and [q0, q1] in 3-D, closed form.

    The squared distance is a convex quadratic in (s, t) over the unit square. Its minimum
    is either the unconstrained critical point (when the segments are not parallel and it
    lies inside the square) or on an edge of the square, where the problem is a
    point-to-segment distance with a clamped closed-form solution. Taking the smallest of
    these five candidates is exact for parallel, collinear, crossing, touching and
    degenerate (zero-length) segments alike.
    """
    p0, p1, q0, q1 = (np.asarray(v, dtype=float).reshape(3) for v in (p0, p1, q0, q1))
    d1, d2 = p1 - p0, q1 - q0
    r = p0 - q0
    a, e, b = float(d1 @ d1), float(d2 @ d2), float(d1 @ d2)
    c, f = float(d1 @ r), float(d2 @ r)
    candidates: list[tuple[float, float, float]] = []  # (distance, s, t)
    denom = a * e - b * b
    # Non-parallel: the critical point of |r + s d1 - t d2|^2. The relative test keeps
    # nearly parallel segments on the (well-conditioned) edge candidates.
    if a > _EPS and e > _EPS and denom > 1e-12 * a * e:
        s = (b * f - c * e) / denom
        t = (a * f - b * c) / denom
        if 0.0 <= s <= 1.0 and 0.0 <= t <= 1.0:
            dist = float(np.linalg.norm(r + s * d1 - t * d2))
            candidates.append((dist, s, t))
    # Edges of the square: an end of one segment against the whole other segment.
    for s_end, point in ((0.0, p0), (1.0, p1)):
        t, dist = _point_segment(point, q0, d2, e)
        candidates.append((dist, s_end, t))
    for t_end, point in ((0.0, q0), (1.0, q1)):
        s, dist = _point_segment(point, p0, d1, a)
        candidates.append((dist, s, t_end))
    dist, s, t = min(candidates, key=lambda x: x[0])
    return SegmentDistance(dist, s, t, p0 + s * d1, q0 + t * d2)


def segment_distance_sampled(p0, p1, q0, q1, n: int = 201) -> float:
    """Brute-force check: the smallest distance over an n x n grid of points on both segments."""
    p0, p1, q0, q1 = (np.asarray(v, dtype=float) for v in (p0, p1, q0, q1))
    u = np.linspace(0.0, 1.0, n)[:, None]
    pa = p0 + u * (p1 - p0)
    pb = q0 + u * (q1 - q0)
    diff = pa[:, None, :] - pb[None, :, :]
    return float(np.sqrt(np.min(np.einsum("ijk,ijk->ij", diff, diff))))


def wire_segments(topology: Topology) -> list[tuple[str, str, str, str]]:
    """(segment name, cable name, from node, to node) for every straight wire run."""
    out = []
    for cable in topology.cables:
        for a, b in cable.segments():
            out.append((f"{cable.name}:{a}-{b}", cable.name, a, b))
    return out


def clearance(
    topology: Topology,
    nodes: Mapping[str, object],
    bar_radius_m: float | None = None,
    wire_radius_m: float = DEFAULT_WIRE_RADIUS_M,
    near_margin_m: float = NEAR_MARGIN_M,
) -> dict:
    """Clearance report for a posture (node name -> xyz in m), ready for the JSON.

    Keys: `closest` ({pair, kind, distance_m} or None when there is nothing to compare),
    `min_bar_bar_m`, `min_bar_wire_m` (None when there are no such pairs), `collisions`
    (pairs [a, b] with surface distance <= 0), `near` (every pair closer than
    `near_margin_m`, closest first, with kind, distance_m and centreline_m),
    `bar_radius_m`, `wire_radius_m`. Wire-segment names are "cable:from-to".
    `bar_radius_m` None: the topology's `clearance_radius_m()` (half its largest diameter).
    """
    if bar_radius_m is None:
        bar_radius_m = topology.clearance_radius_m()
    bars = [(bar.name, bar.ends[0], bar.ends[1]) for bar in topology.bars]
    wires = wire_segments(topology)
    needed = dict.fromkeys(n for _, a, b in bars for n in (a, b))
    needed.update(dict.fromkeys(n for _, _, a, b in wires for n in (a, b)))
    missing = [n for n in needed if n not in nodes]
    if missing:
        raise KeyError(f"clearance: no position for nodes {', '.join(missing)}")
    pos = {n: np.asarray(nodes[n], dtype=float).reshape(3) for n in needed}

    pairs: list[dict] = []
    for i, (name_i, a_i, b_i) in enumerate(bars):
        for name_j, a_j, b_j in bars[i + 1 :]:
            if {a_i, b_i} & {a_j, b_j}:
                continue  # jointed bars
            sd = segment_distance(pos[a_i], pos[b_i], pos[a_j], pos[b_j])
            pairs.append(_pair(name_i, name_j, "bar-bar", sd, 2 * bar_radius_m))
    for name_i, a_i, b_i in bars:
        for seg, _, a_w, b_w in wires:
            if {a_i, b_i} & {a_w, b_w}:
                continue  # the wire is attached to this bar
            sd = segment_distance(pos[a_i], pos[b_i], pos[a_w], pos[b_w])
            pairs.append(_pair(name_i, seg, "bar-wire", sd, bar_radius_m + wire_radius_m))

    pairs.sort(key=lambda p: p["distance_m"])
    bar_bar = [p["distance_m"] for p in pairs if p["kind"] == "bar-bar"]
    bar_wire = [p["distance_m"] for p in pairs if p["kind"] == "bar-wire"]
    closest = None
    if pairs:
        closest = {k: pairs[0][k] for k in ("pair", "kind", "distance_m", "points")}
    return {
        "closest": closest,
        "min_bar_bar_m": min(bar_bar) if bar_bar else None,
        "min_bar_wire_m": min(bar_wire) if bar_wire else None,
        "collisions": [list(p["pair"]) for p in pairs if p["distance_m"] <= 0.0],
        "near": [p for p in pairs if p["distance_m"] < near_margin_m],
        "pairs_checked": len(pairs),
        "bar_radius_m": float(bar_radius_m),
        "wire_radius_m": float(wire_radius_m),
    }


def _pair(a: str, b: str, kind: str, sd: SegmentDistance, radii: float) -> dict:
    surface = sd.distance - radii
    return {
        "pair": [a, b],
        "kind": kind,
        "distance_m": float(surface) if math.isfinite(surface) else surface,
        "centreline_m": float(sd.distance),
        "points": [[float(v) for v in sd.point_a], [float(v) for v in sd.point_b]],
    }


def summary(report: Mapping) -> str:
    """One line for people: the closest pair and any collisions."""
    closest = report.get("closest")
    if not closest:
        return "clearance: nothing to compare"
    a, b = closest["pair"]
    text = (
        f"clearance: closest {closest['kind']} {a} / {b} at {1000 * closest['distance_m']:.1f} mm"
    )
    if report.get("collisions"):
        shown = ", ".join(f"{x}/{y}" for x, y in report["collisions"][:5])
        more = len(report["collisions"]) - 5
        text += f"; COLLISIONS: {shown}" + (f" and {more} more" if more > 0 else "")
    return text


def bar_collisions(topology: Topology, nodes: Mapping[str, object]) -> list[dict]:
    """Pairs of bars closer than their diameters (surface distance < 0), closest first.

    Each bar is a capsule of its own diameter (`topology.diameter_of`); bars that share a
    node (a joint) are skipped. Entries: {pair: [a, b], distance_m, centreline_m}.
    """
    bars = topology.bars
    pos = {n: np.asarray(nodes[n], dtype=float).reshape(3) for b in bars for n in b.ends}
    out = []
    for i, bi in enumerate(bars):
        for bj in bars[i + 1 :]:
            if set(bi.ends) & set(bj.ends):
                continue
            sd = segment_distance(
                pos[bi.ends[0]], pos[bi.ends[1]], pos[bj.ends[0]], pos[bj.ends[1]]
            )
            radii = 0.5 * (topology.diameter_of(bi) + topology.diameter_of(bj))
            surface = sd.distance - radii
            if not surface >= 0.0:  # nan counts as a collision: the posture is not real
                out.append(
                    {
                        "pair": [bi.name, bj.name],
                        "distance_m": float(surface),
                        "centreline_m": float(sd.distance),
                    }
                )
    out.sort(key=lambda c: c["distance_m"])
    return out
