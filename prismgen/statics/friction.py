"""Statics with friction at the pulleys: segment tensions, stick and slip (docs/friction.md).

Without friction a cable has one tension. With it (a cable's `friction`, prismgen.model
.friction), every segment between two contacts has its own, and the cable has a state: how
much of it lies in each segment (`FrictionState.segment_lengths_m`, the lengths at the last
equilibrium). The cable's law acts at its first segment (the motor or spring side, where a
load cell reads): the law row of the generated module, t_0 and the route's whole length L,
is unchanged. The wire itself is inextensible past that law.

Given a state and new inputs, the equilibrium is a complementarity problem per contact
(stick: the wire does not move over it, its band holds; slip: at the band's edge, the wire
moving the way the tensions pull). It is solved by an active set:

- the contacts that stick split the route into spans; a span that does not hold the first
  segment keeps its stored length (a length row); the span that holds it is the law's;
- a contact that slips in direction s has the row g_s = 0 (prismgen.model.friction);
- Newton solves the module's rows (the generalized forces corrected by each segment's own
  tension) with these rows; then a stuck contact outside its band slips toward it, a
  slipping contact whose wire would have to move against its direction sticks; repeat.

The unknowns are the module's x (its cable tension is t_0 of each cable) followed by the
other segments' tensions (`FrictionPlan.n_extra`). Stability is judged with every contact
held (a small disturbance sticks): the segments past the first are constraints.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from types import ModuleType

import numpy as np

from prismgen.errors import SolverInputError
from prismgen.model.friction import (
    Friction,
    band_excess,
    contact_terms,
    edge_residual,
    wrap_angle,
)
from prismgen.model.topology import Topology
from prismgen.statics import solver as S
from prismgen.statics.certificate import certify
from prismgen.statics.stability import classify, module_stiffness, reduced_modes

STICK, SLIP = "stick", "slip"
SWITCH_TOL_REL = 1e-9  # a band exceeded by this fraction of the load scale slips
BACKSLIP_TOL_M = 1e-10  # a slipping contact whose wire moved back by more than this sticks


@dataclass(frozen=True)
class FrictionCable:
    """One cable with friction: its module index, model, segments (module indices in route
    order) and contacts (route node index, node's point index, segment before, after)."""

    index: int
    name: str
    friction: Friction
    closed: bool
    segments: tuple[int, ...]
    nodes: tuple[str, ...]  # route
    contacts: tuple[tuple[int, int, int, int], ...]
    extra0: int  # where its segments 1..m-1 tensions start among the extra unknowns

    @property
    def m(self) -> int:
        return len(self.segments)


class FrictionPlan:
    """Which cables have friction in `topology`, and their tables in `mod`'s order."""

    def __init__(self, topology: Topology, mod: ModuleType) -> None:
        points = {n: i for i, n in enumerate(mod.POINT_NAMES)}
        seg_cable = list(mod.SEGMENT_CABLE)
        segs = list(mod.SEGMENTS)
        self.cables: list[FrictionCable] = []
        extra = 0
        for c, cable in enumerate(topology.cables):
            if not cable.has_friction:
                continue
            mine = [s for s, k in enumerate(seg_cable) if k == c]
            want = [(points[a], points[b]) for a, b in cable.segments()]
            if [tuple(segs[s]) for s in mine] != want:
                raise SolverInputError(
                    f"cable {cable.name}: the generated module's segments do not follow its "
                    "route; regenerate the module (prismgen generate --force)"
                )
            contacts = tuple(
                (j, points[cable.route[j]], prev, nxt) for j, prev, nxt in cable.contacts()
            )
            fc = FrictionCable(
                c, cable.name, cable.friction, cable.closed, tuple(mine), cable.route,
                contacts, extra,
            )  # fmt: skip
            self.cables.append(fc)
            extra += fc.m - 1
        self.n_extra = extra
        self.topology = topology
        self.nq, self.nb, self.nx = mod.NQ, mod.NB, mod.NX
        self.seg_index = np.array([s for fc in self.cables for s in fc.segments], dtype=np.intp)
        self.seg_pos = {seg: k for k, seg in enumerate(self.seg_index.tolist())}
        self.last_geometry: tuple | None = None  # (q bytes, Geometry): reused at the same q
        self.last_contacts: tuple | None = None  # (x and extra bytes, contact_table)
        self.n_contacts = sum(len(fc.contacts) for fc in self.cables)
        # where each friction segment's tension sits in (module tensions, extra unknowns)
        nc = len(mod.CABLE_NAMES)
        src, slices, at = [], [], 0
        for fc in self.cables:
            src += [fc.index] + [nc + fc.extra0 + k for k in range(fc.m - 1)]
            slices.append((at, at + fc.m))
            at += fc.m
        self.t_source = np.array(src, dtype=np.intp)
        self.cable_slices = slices
        self.t0_source = np.array(
            [fc.index for fc in self.cables for _ in fc.segments], dtype=np.intp
        )

    def __bool__(self) -> bool:
        return bool(self.cables)

    def segment_tensions(self, x: np.ndarray, extra: np.ndarray) -> list[np.ndarray]:
        """Per friction cable, its segments' tensions in route order (N)."""
        flat = self.all_segment_tensions(x, extra)
        return [flat[a:b] for a, b in self.cable_slices]

    def all_segment_tensions(self, x: np.ndarray, extra: np.ndarray) -> np.ndarray:
        """Every friction segment's tension, in seg_index order (N)."""
        return np.concatenate((x[self.nq + self.nb :], extra))[self.t_source]


@dataclass
class FrictionState:
    """What a friction solve carries to the next: per friction cable the segment lengths
    (m, route order) at the last equilibrium, each contact's mode (0 stick, +1 slipping
    toward the route's end, -1 toward its start) and the segment tensions (N)."""

    segment_lengths_m: dict[str, list[float]]
    modes: dict[str, list[int]]
    segment_tensions_n: dict[str, list[float]]

    def to_json(self) -> dict:
        return {
            "segment_lengths_m": self.segment_lengths_m,
            "modes": self.modes,
            "segment_tensions_n": self.segment_tensions_n,
        }


@dataclass
class Pulley:
    """One contact at an answer (the JSON's `pulleys` entries)."""

    cable: str
    node: str
    wrap_rad: float
    tension_in_n: float  # the segment before it (the route's start side)
    tension_out_n: float
    state: str  # stick | slip
    direction: int  # slip direction: +1 toward the route's end, -1 toward its start, 0 stick
    band_excess_n: float  # max(g+, g-): <= 0 inside the band

    def to_json(self) -> dict:
        return dataclasses.asdict(self)


@dataclass
class FrictionReport:
    """The friction part of an EquilibriumResult."""

    state: FrictionState
    pulleys: list[Pulley]
    extra: np.ndarray = field(repr=False)  # the extra unknowns (segment tensions 1..m-1)
    outer_iterations: int = 0
    # the friction rows' Jacobian at (or near) the answer, for its modes: the next warm
    # start's predictor only
    predictor_jacobian: np.ndarray | None = field(default=None, repr=False)

    @property
    def segment_tensions_n(self) -> dict[str, list[float]]:
        return self.state.segment_tensions_n

    def to_json(self) -> dict:
        return {
            "segment_tensions_n": self.segment_tensions_n,
            "pulleys": [p.to_json() for p in self.pulleys],
            "friction_state": self.state.to_json(),
        }


# ------------------------------------------------------------------ geometry


class Geometry:
    """Every friction segment's length and direction; with `derivatives`, their gradients
    in q and d e / d q (the point Hessians, for `weighted_hessian`, made dense on demand)."""

    def __init__(
        self, plan: FrictionPlan, mod: ModuleType, q: np.ndarray, derivatives: bool = True
    ) -> None:
        asm = mod.ASSEMBLY
        self.asm = asm
        s = plan.seg_index
        a, b = asm.seg_a[s], asm.seg_b[s]
        self.derivatives = derivatives
        if derivatives:
            n, j, self.hv = asm.split(np.array(asm._values(*q.tolist())))
        else:
            n = asm.points(q)
        d = n[a] - n[b]
        self.length = np.sqrt((d * d).sum(axis=1))
        self.e = d / self.length[:, None]
        self.pos = plan.seg_pos
        self.ab = (a, b)
        self._h = None
        if not derivatives:
            return
        self.g = j[a] - j[b]  # (S, 3, NQ)
        self.grad = np.einsum("si,siq->sq", self.e, self.g)
        self._de = None

    @property
    def de(self) -> np.ndarray:
        """d e / d q = (I - e e^T) G / l, (S, 3, NQ)."""
        if self._de is None:
            self._de = (self.g - self.e[:, :, None] * self.grad[:, None, :]) / self.length[
                :, None, None
            ]
        return self._de

    def weighted_hessian(self, w: np.ndarray) -> np.ndarray:
        """sum_s w_s Hess(l_s) (NQ, NQ)."""
        a, b = self.ab
        if self._h is None:
            self._h = self.asm.hessians_dense(self.hv)
        h = self._h
        r = w / self.length
        k = np.einsum("sip,siq->pq", self.g * r[:, None, None], self.g)
        k -= (self.grad * r[:, None]).T @ self.grad
        k += np.einsum("si,sipq->pq", self.e * w[:, None], h[a] - h[b])
        return k


def geometry(
    plan: FrictionPlan, mod: ModuleType, q: np.ndarray, derivatives: bool = True
) -> Geometry:
    """Geometry at q, the last one of this plan reused when q is the same."""
    key = q.tobytes()
    last = plan.last_geometry
    if last is not None and last[0] == key and (last[1].derivatives or not derivatives):
        return last[1]
    geo = Geometry(plan, mod, q, derivatives)
    plan.last_geometry = (key, geo)
    return geo


# ------------------------------------------------------------------ the rows


def _spans(fc: FrictionCable, modes: list[int]) -> list[list[int]]:
    """The route's spans (lists of local segment indices) between stuck contacts, the one
    holding segment 0 first."""
    m = fc.m
    cuts = sorted(fc.contacts[k][3] for k, md in enumerate(modes) if md == 0)  # next segment
    if not fc.closed:
        bounds = [0, *cuts, m]
        return [list(range(bounds[i], bounds[i + 1])) for i in range(len(bounds) - 1)]
    if not cuts:
        return [list(range(m))]
    spans = []
    for i, c0 in enumerate(cuts):
        c1 = cuts[(i + 1) % len(cuts)]
        span, s = [], c0
        while True:
            span.append(s)
            s = (s + 1) % m
            if s == c1:
                break
        spans.append(span)
    first = next(i for i, sp in enumerate(spans) if 0 in sp)
    return spans[first:] + spans[:first]


def contact_vectors(geo: Geometry, fc: FrictionCable, k: int):  # noqa: ANN202
    """(u_prev, u_next, du_prev/dq, du_next/dq) at contact k of cable fc."""
    _, _, prev, nxt = fc.contacts[k]
    ip, inx = geo.pos[fc.segments[prev]], geo.pos[fc.segments[nxt]]
    if not geo.derivatives:
        return geo.e[ip], -geo.e[inx], None, None
    return geo.e[ip], -geo.e[inx], geo.de[ip], -geo.de[inx]


class Problem:
    """The friction equations at inputs p for one active set (modes) and state."""

    def __init__(self, system, plan: FrictionPlan, p: np.ndarray, state: FrictionState | None,
                 modes: dict[str, list[int]] | None) -> None:  # fmt: skip
        """With state and modes None: the balance and law rows only (the band's equalities)."""
        self.system, self.plan, self.p = system, plan, p
        self.mod = system.module
        self.state, self.modes = state, modes
        self.balance_only = modes is None
        if self.balance_only:
            self.spans, self.scale = {}, S.row_scale(self.mod, p)
            return
        self.spans = {fc.name: _spans(fc, modes[fc.name]) for fc in plan.cables}
        nx = plan.nx
        scale = S.row_scale(self.mod, p)
        extra = []
        for fc in plan.cables:
            extra += [S.LENGTH_ROW_SCALE] * (len(self.spans[fc.name]) - 1)
            extra += [1.0] * sum(1 for md in modes[fc.name] if md != 0)
        self.scale = np.concatenate([scale, extra]) if plan.n_extra else scale
        assert self.scale.size == nx + plan.n_extra, "friction rows do not match its unknowns"

    def fun(self, xf: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The residual and its Jacobian (square in the module's and the extra unknowns)."""
        return self._rows(xf, True)

    def residual(self, xf: np.ndarray) -> np.ndarray:
        """The residual alone (Newton's trial points and chord steps)."""
        return self._rows(xf, False)[0]

    def _rows(self, xf: np.ndarray, jac: bool):  # noqa: ANN202
        plan, mod = self.plan, self.mod
        nq, nx, ne = plan.nq, plan.nx, plan.n_extra
        x, extra = xf[:nx], xf[nx:]
        geo = geometry(plan, mod, x[:nq])
        ft = np.zeros(nx + ne)
        jf = None
        if jac:
            f, jx = mod.residual_and_jacobians(x, self.p)
            jf = np.zeros((nx + ne, nx + ne))
            jf[:nx, :nx] = jx
        else:
            f = mod.residual(x, self.p)
        ft[:nx] = f
        flat = plan.all_segment_tensions(x, extra)
        tens = [flat[a:b] for a, b in plan.cable_slices]
        # the generalized forces with each segment's own tension: + (t_s - t_0) grad l_s
        w = flat - x[nq + plan.nb :][plan.t0_source]  # in geo's order (plan.seg_index)
        ft[:nq] += w @ geo.grad
        if jac:
            jf[:nq, :nq] += geo.weighted_hessian(w)
        c0 = nq + plan.nb
        row = nx
        for fc, t in zip(plan.cables, tens):
            rows = [geo.pos[s] for s in fc.segments]
            grads = geo.grad[rows]
            if jac:
                jf[:nq, c0 + fc.index] -= grads[1:].sum(axis=0)
                jf[:nq, nx + fc.extra0 : nx + fc.extra0 + fc.m - 1] += grads[1:].T
            if self.balance_only:
                continue
            # spans past the law's keep their stored length
            stored = self.state.segment_lengths_m[fc.name]
            lengths = geo.length[rows]
            for span in self.spans[fc.name][1:]:
                ft[row] = float(lengths[span].sum() - sum(stored[i] for i in span))
                if jac:
                    jf[row, :nq] = grads[span].sum(axis=0)
                row += 1
            # slipping contacts at their band's edge
            for k, md in enumerate(self.modes[fc.name]):
                if md == 0:
                    continue
                _, _, prev, nxt = fc.contacts[k]
                up, un, dup, dun = contact_vectors(geo, fc, k)
                if not jac:
                    ft[row] = edge_residual(fc.friction, md, t[prev], t[nxt], up, un)
                    row += 1
                    continue
                g, gp, gn, gup, gun = contact_terms(fc.friction, md, t[prev], t[nxt], up, un)
                ft[row] = g
                jf[row, :nq] = np.asarray(gup) @ dup + np.asarray(gun) @ dun
                for local, dg in ((prev, gp), (nxt, gn)):
                    col = c0 + fc.index if local == 0 else nx + fc.extra0 + local - 1
                    jf[row, col] += dg
                row += 1
        if self.balance_only:
            return ft[:nx], (jf[:nx] if jac else None)
        return ft, jf


# ------------------------------------------------------------------ state


def initial_state(plan: FrictionPlan, mod: ModuleType, x: np.ndarray) -> FrictionState:
    """Every contact sticking, the segments as they lie at x (a frictionless equilibrium:
    all its segments at the cable's one tension)."""
    geo = geometry(plan, mod, x[: plan.nq], derivatives=False)
    t = x[plan.nq + plan.nb :]
    lengths, modes, tens = {}, {}, {}
    for fc in plan.cables:
        lengths[fc.name] = [float(geo.length[geo.pos[s]]) for s in fc.segments]
        modes[fc.name] = [0] * len(fc.contacts)
        tens[fc.name] = [float(t[fc.index])] * fc.m
    return FrictionState(lengths, modes, tens)


def state_from_nodes(
    plan: FrictionPlan, topology: Topology, nodes: dict[str, np.ndarray], modes: dict | None = None
) -> FrictionState:
    """A state from node positions (a motion CSV's last row): segment lengths from the
    nodes, the contacts' modes as given (default stick), tensions unknown (nan)."""
    lengths, mm, tens = {}, {}, {}
    for fc in plan.cables:
        cable = topology.cable(fc.name)
        lengths[fc.name] = [
            float(np.linalg.norm(np.asarray(nodes[a]) - np.asarray(nodes[b])))
            for a, b in cable.segments()
        ]
        mm[fc.name] = list((modes or {}).get(fc.name, [0] * len(fc.contacts)))
        tens[fc.name] = [math.nan] * fc.m
    return FrictionState(lengths, mm, tens)


def slips(geo: Geometry, state: FrictionState, fc: FrictionCable, modes: list[int]) -> list[float]:
    """Per contact, the wire that passed over it since `state` toward the route's end (m),
    under the contacts' `modes` (a stuck contact has not moved)."""
    delta = [
        float(geo.length[geo.pos[s]]) - a
        for s, a in zip(fc.segments, state.segment_lengths_m[fc.name])
    ]
    if not fc.closed:
        # segment s gains what enters over contact s and loses nothing past the fixed end:
        # u_j = the growth of every segment after contact j
        return [sum(delta[nxt:]) for _, _, _, nxt in fc.contacts]
    # a loop: l_s - a_s = u_s - u_{s+1}, with the held length's change entering segment 0;
    # measured from a stuck contact
    m, total = fc.m, sum(delta)
    u = [0.0] * m
    for s in range(m - 1):
        u[s + 1] = u[s] - (delta[s] - (total if s == 0 else 0.0))
    stuck = [k for k, md in enumerate(modes) if md == 0]
    base = u[fc.contacts[stuck[0]][0]] if stuck else 0.0
    return [u[j] - base for j, _, _, _ in fc.contacts]


# ------------------------------------------------------------------ solve


@dataclass
class FrictionSolution:
    res: S.NewtonResult  # x: the module's unknowns
    extra: np.ndarray
    modes: dict[str, list[int]]
    state: FrictionState  # the new state (at this answer)
    jac: np.ndarray | None
    outer_iterations: int
    reason: str = ""


def solve(
    system,
    plan: FrictionPlan,
    p: np.ndarray,
    state: FrictionState,
    x0: np.ndarray,
    extra0: np.ndarray | None = None,
    max_outer: int | None = None,
    jac0: np.ndarray | None = None,
) -> FrictionSolution:
    """The equilibrium at inputs p from `state` (the active-set iteration above), starting
    at x0 (module unknowns) and extra0 (the other segments' tensions)."""
    mod = system.module
    nx = plan.nx
    if extra0 is None or extra0.size != plan.n_extra:
        t = x0[plan.nq + plan.nb :]
        extra0 = np.concatenate([np.full(fc.m - 1, t[fc.index]) for fc in plan.cables])
    modes = {k: list(v) for k, v in state.modes.items()}
    modes0 = {k: list(v) for k, v in modes.items()}
    for fc in plan.cables:
        if fc.closed and all(md != 0 for md in modes[fc.name]):
            modes[fc.name][0] = 0  # a loop cannot slip everywhere at once
    xf = np.concatenate([x0, extra0])
    seen = {_key(modes)}
    max_outer = max_outer or 2 * plan.n_contacts + 6
    for it in range(1, max_outer + 1):
        prob = Problem(system, plan, p, state, modes)
        # a previous Jacobian of the same rows predicts the first step (a warm start)
        j0 = jac0 if jac0 is not None and jac0.shape[0] == xf.size and modes == modes0 else None
        res = S.solve_robust(prob.fun, xf, prob.scale, system.options, plan.nq,
                             residual=prob.residual, jac0=j0)  # fmt: skip
        if not res.converged:
            return _failed(res, nx, modes, state, it, f"friction: {res.reason}")
        xf = res.x
        switched = _switches(system, plan, p, state, modes, xf)
        if not switched:
            break
        new = _apply(modes, switched)
        if _key(new) in seen:  # cycling: switch only the worst contact
            name, worst = max(switched.items(), key=lambda kv: kv[1][1])
            new = _apply(modes, {name: worst})
            if _key(new) in seen:
                return _failed(
                    dataclasses.replace(res, converged=False), nx, modes, state, it,
                    "friction: the stick/slip set cycles (a contact at its band's edge); "
                    "take smaller input steps",
                )  # fmt: skip
        seen.add(_key(new))
        modes = new
    else:
        return _failed(
            dataclasses.replace(res, converged=False), nx, modes, state, max_outer,
            f"friction: the stick/slip set did not settle in {max_outer} rounds",
        )  # fmt: skip
    x, extra = xf[:nx], xf[nx:]
    geo = geometry(plan, mod, x[: plan.nq], derivatives=False)
    tens = plan.segment_tensions(x, extra)
    new = FrictionState(
        {fc.name: [float(geo.length[geo.pos[s]]) for s in fc.segments] for fc in plan.cables},
        {k: list(v) for k, v in modes.items()},
        {fc.name: [float(v) for v in t] for fc, t in zip(plan.cables, tens)},
    )
    return FrictionSolution(
        dataclasses.replace(res, x=x, jac=None, near_jac=None), extra, modes, new,
        res.jac if res.jac is not None else res.near_jac, it,
    )  # fmt: skip


def _key(modes: dict[str, list[int]]) -> tuple:
    return tuple((k, tuple(v)) for k, v in sorted(modes.items()))


def _apply(modes: dict[str, list[int]], switched: dict) -> dict[str, list[int]]:
    new = {k: list(v) for k, v in modes.items()}
    for name, (k, _measure, mode) in switched.items():
        new[name][k] = mode
    return new


def _failed(res, nx, modes, state, it, reason) -> FrictionSolution:  # noqa: ANN001
    why = f"{reason} (contacts: {describe_modes(modes)})"
    out = dataclasses.replace(res, x=res.x[:nx], converged=False, reason=why)
    return FrictionSolution(out, res.x[nx:], modes, state, None, it, why)


def contact_table(plan: FrictionPlan, mod: ModuleType, x: np.ndarray, extra: np.ndarray) -> list:
    """Per contact in plan order: (u_prev, u_next, t_prev, t_next, band excess, its
    direction), computed once per posture and tensions (the last one reused)."""
    key = x.tobytes() + extra.tobytes()
    if plan.last_contacts is not None and plan.last_contacts[0] == key:
        return plan.last_contacts[1]
    geo = geometry(plan, mod, x[: plan.nq], derivatives=False)
    out = []
    for fc, t in zip(plan.cables, plan.segment_tensions(x, extra)):
        for k, (_, _, prev, nxt) in enumerate(fc.contacts):
            up, un, _, _ = contact_vectors(geo, fc, k)
            tp, tn = float(t[prev]), float(t[nxt])
            out.append((up, un, tp, tn, *band_excess(fc.friction, tp, tn, up, un)))
    plan.last_contacts = (key, out)
    return out


def _switches(system, plan, p, state, modes, xf) -> dict:  # noqa: ANN001
    """Contacts whose mode is wrong at xf: name -> (contact, measure, new mode); one per
    cable (the worst), so that a cable's spans change one contact at a time."""
    mod = system.module
    nx = plan.nx
    x, extra = xf[:nx], xf[nx:]
    geo = geometry(plan, mod, x[: plan.nq], derivatives=False)
    table = iter(contact_table(plan, mod, x, extra))
    scale = max(1.0, float(np.max(np.abs(plan.all_segment_tensions(x, extra)))))
    out = {}
    for fc in plan.cables:
        u = slips(geo, state, fc, modes[fc.name])
        worst = None
        for k, md in enumerate(modes[fc.name]):
            *_, excess, direction = next(table)
            if md == 0:
                if excess > SWITCH_TOL_REL * scale:
                    cand = (k, excess / scale, direction)
                    if worst is None or cand[1] > worst[1]:
                        worst = cand
            elif md * u[k] < -BACKSLIP_TOL_M:
                cand = (k, -md * u[k], 0)
                if worst is None or cand[1] > worst[1]:
                    worst = cand
        if worst is not None:
            if fc.closed and worst[2] != 0 and sum(1 for v in modes[fc.name] if v == 0) <= 1:
                continue  # the last stuck contact of a loop stays (it cannot all slip)
            out[fc.name] = worst
    return out


def describe_modes(modes: dict[str, list[int]]) -> str:
    slipping = [f"{c}[{k}]{'+' if md > 0 else '-'}" for c, v in modes.items()
                for k, md in enumerate(v) if md]  # fmt: skip
    return "all stick" if not slipping else "slipping: " + ", ".join(slipping)


# ------------------------------------------------------------------ results


def pulleys(system, plan: FrictionPlan, x: np.ndarray, extra: np.ndarray,
            modes: dict[str, list[int]]) -> list[Pulley]:  # fmt: skip
    """Every contact at an answer: wrap angle, tensions in and out, stick or slip."""
    table = iter(contact_table(plan, system.module, x, extra))
    out = []
    for fc in plan.cables:
        for k, (j, _, _, _) in enumerate(fc.contacts):
            up, un, tp, tn, excess, _ = next(table)
            md = modes[fc.name][k]
            out.append(
                Pulley(fc.name, fc.nodes[j], wrap_angle(up, un), tp, tn,
                       SLIP if md else STICK, int(md), float(excess))
            )  # fmt: skip
    return out


def contact_checks(system, plan: FrictionPlan, x: np.ndarray, extra: np.ndarray,
                   found: list[Pulley] | None = None) -> list:  # fmt: skip
    """(name, band excess N) per contact, for the certificate (<= 0: inside the band);
    from `found` (pulleys at this x) when given."""
    if found is None:
        found = pulleys(system, plan, x, extra, {fc.name: [0] * len(fc.contacts)
                                                 for fc in plan.cables})  # fmt: skip
    return [(f"pulley {p.cable}@{p.node}", p.band_excess_n) for p in found]


def certificate_tensions(plan: FrictionPlan, topology: Topology, x: np.ndarray,
                         extra: np.ndarray) -> list[float]:  # fmt: skip
    """Every segment's tension in the certificate's order (cable by cable, route order;
    a frictionless cable's one tension on each of its segments)."""
    t = x[plan.nq + plan.nb :].tolist()
    own = {fc.index: ts.tolist() for fc, ts in zip(plan.cables, plan.segment_tensions(x, extra))}
    out: list[float] = []
    for c, cable in enumerate(topology.cables):
        out += own.get(c, [t[c]] * len(cable.segments()))
    return out


def report(system, plan: FrictionPlan, x: np.ndarray, sol: FrictionSolution) -> FrictionReport:  # noqa: ANN001
    """The result's friction part: the new state (at x), the contacts, the extra unknowns."""
    return FrictionReport(
        sol.state, pulleys(system, plan, x, sol.extra, sol.modes), sol.extra.copy(),
        sol.outer_iterations, sol.jac,
    )  # fmt: skip


def stability(system, plan: FrictionPlan, x: np.ndarray, p: np.ndarray, extra: np.ndarray,
              jac_mod: np.ndarray | None = None) -> S.Stability:  # fmt: skip
    """The reduced Hessian with every contact held: the generalized-force Jacobian with the
    segment tensions, the laws' stiffness, and as constraints the closure bars, the held
    cables and every friction cable's segments past its first."""
    mod = system.module
    nq = plan.nq
    jac = mod.residual_D_unknowns(x, p) if jac_mod is None else jac_mod.copy()
    geo = geometry(plan, mod, x[:nq])
    tens = plan.segment_tensions(x, extra)
    w = np.concatenate([t - t[0] for t in tens])
    jac[:nq, :nq] = jac[:nq, :nq] + geo.weighted_hessian(w)
    k, c = module_stiffness(mod, x, p, jac)
    held = [geo.grad[geo.pos[s]] for fc in plan.cables for s in fc.segments[1:]]
    if held:
        c = np.vstack([c, np.array(held)])
    eig = reduced_modes(k, c, vectors=False).eigenvalues
    stable, note = classify(eig)
    note = (note + "; " if note else "") + "contacts held (a small disturbance sticks)"
    if not eig.size:
        return S.Stability(stable, math.inf, [], 0, note)
    return S.Stability(stable, float(eig[0]), eig.tolist(), int(eig.size), note)


def certify_posture(system, plan: FrictionPlan, x: np.ndarray, p: np.ndarray, extra: np.ndarray):  # noqa: ANN001, ANN201
    """The balance certificate of a friction posture (prismgen.statics.certificate.certify
    with the segment tensions and every contact's band)."""
    mod = system.module
    return certify(
        system.certificate_plan,
        mod.node_positions(x[: plan.nq]),
        x[plan.nq + plan.nb :],
        x[plan.nq : plan.nq + plan.nb],
        p,
        certificate_tensions(plan, plan.topology, x, extra),
        contact_checks(system, plan, x, extra),
    )
