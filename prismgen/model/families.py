"""Prism robot families, their geometry: a Topology for P sides and L stages.

`prism(sides, stages, pattern)` with pattern
- "paper": the paper's wiring generalised to P sides and stacked in modules of two
  stages (docs/topology-format.md, "Families"); P = 3, L = 2 is the paper's robot with
  the paper's names.
- "snelson": the classic tensegrity prism per stage, stacked as a class-2 tower.

Masses and tensions default to the paper's Table 1. The `initial_guess` here is geometric
(bar lengths exact, nothing else); prismgen.formfind.families.prism, the shipped family
`prism`, form-finds it into the member's equilibrium (P-fold symmetric, stable, free of bar
collisions; the rules, plate twist, stacked modules, prestress ladder, snelson stiffness x L,
are in docs/topology-format.md, "Families").
"""

from __future__ import annotations

import dataclasses
import math

from prismgen.errors import PrismgenError
from prismgen.model.topology import Bar, Body, Cable, Topology

BAR_MASS_KG = 0.18
NODE_MASS_KG = 0.1
PLATE_MASS_KG = 0.86
ACTIVE_TENSION_N = 65.0
PASSIVE_TENSION_N = 90.0
SPRING_STIFFNESS_N_PER_M = 1800.0  # snelson: times L (each stage's springs carry the tower above)
BAR_DIAMETER_M = 0.02
DEFAULT_BAR_LENGTH_M = 1.0
DEFAULT_RADIUS_M = 0.45 / math.sqrt(3)  # circumradius of the paper's 450 mm triangle
RADIUS_PER_BAR_LENGTH = DEFAULT_RADIUS_M / DEFAULT_BAR_LENGTH_M  # the default member's shape

PATTERNS = ("paper", "snelson")
SIDES_RANGE = (3, 12)
STAGES_RANGE = (1, 6)
LETTERS = "abcdefghijkl"

MODULE_HEIGHT = 1.6  # plate height of a module, in bar lengths
ODD_TIP_RADIUS = 0.6  # tip radii, in R
ODD_TIP_TURN = 1.15  # tip angle past the root, in omega
EVEN_TIP_TURN = 1.04
PLATE_TWIST_P3 = 0.45  # plate twist per module for P = 3 (rad); scaled by 3/P


def _idx(k: int, p: int) -> int:
    """Index k mod p written 1..p (0 -> p)."""
    return (k - 1) % p + 1


def _num_node(layer: int, i: int, p: int) -> str:
    return f"n{layer}{i}" if p <= 9 else f"n{layer}_{i}"


def _let_node(layer: int, i: int, p: int) -> str:
    letter = LETTERS[i - 1]
    return f"n{layer}{letter}" if p <= 9 else f"n{layer}_{letter}"


def _bar_name(layer: int, i: int, p: int) -> str:
    return f"b{layer}{i}" if p <= 9 else f"b{layer}_{i}"


def _clean(x: float) -> float:
    return round(x, 12) + 0.0  # drop 1e-17 round-off and -0.0 so files read well


def _polar(r: float, angle: float, z: float = 0.0) -> tuple[float, float, float]:
    return (_clean(r * math.cos(angle)), _clean(r * math.sin(angle)), _clean(z))


def _tip(root, root_angle: float, r: float, turn: float, l: float, up: bool):  # noqa: ANN001, ANN202
    """A tip at radius r, angle root_angle + turn, with |tip - root| = l exactly."""
    x, y = r * math.cos(root_angle + turn), r * math.sin(root_angle + turn)
    d = math.hypot(x - root[0], y - root[1])
    if d >= l:
        raise PrismgenError(
            f"radius too large for the bar length: tips would be {d:.3f} m sideways from their "
            f"roots, more than the bar length {l} m"
        )
    h = math.sqrt(l * l - d * d)
    return (_clean(x), _clean(y), _clean(root[2] + h if up else root[2] - h))


def _route_length(points: list[tuple[float, float, float]], closed: bool) -> float:
    pairs = list(zip(points[:-1], points[1:], strict=True))
    if closed:
        pairs.append((points[-1], points[0]))
    return sum(math.dist(a, b) for a, b in pairs)


def _check_args(
    sides: int, stages: int, pattern: str, bar_length_m: float, radius_m: float
) -> None:
    for label, value, (lo, hi) in (("sides", sides, SIDES_RANGE), ("stages", stages, STAGES_RANGE)):
        if isinstance(value, bool) or not isinstance(value, int):
            raise PrismgenError(f"{label} must be an integer, got {value!r}")
        if not lo <= value <= hi:
            raise PrismgenError(f"{label} must be in {lo}..{hi}, got {value}")
    if pattern not in PATTERNS:
        raise PrismgenError(f"pattern must be one of {', '.join(PATTERNS)}, got {pattern!r}")
    for label, value in (("bar length", bar_length_m), ("radius", radius_m)):
        try:
            ok = math.isfinite(float(value)) and float(value) > 0
        except (TypeError, ValueError):
            ok = False
        if not ok:
            raise PrismgenError(f"{label} must be a positive number of metres, got {value!r}")


def default_radius(bar_length_m: float) -> float:
    """The node circle radius (m) of a member with bars `bar_length_m` long when none is
    given: the default member's shape scaled, RADIUS_PER_BAR_LENGTH (0.2598) times the bar
    length (the paper's 0.2598 m for 1 m bars)."""
    return RADIUS_PER_BAR_LENGTH * float(bar_length_m)


def prism(
    sides: int,
    stages: int,
    pattern: str = "paper",
    bar_length_m: float = DEFAULT_BAR_LENGTH_M,
    radius_m: float | None = None,
    *,
    name: str | None = None,
) -> Topology:
    """A prism robot with `sides` = P in 3..12 and `stages` = L in 1..6 bar layers, with
    its geometric guess (prismgen.formfind.families.prism form-finds it). `radius_m` None:
    `default_radius(bar_length_m)`."""
    _check_args(sides, stages, pattern, bar_length_m, 1.0 if radius_m is None else radius_m)
    if radius_m is None:
        radius_m = default_radius(bar_length_m)
    l, r = float(bar_length_m), float(radius_m)
    if pattern == "paper":
        return _paper(sides, stages, l, r, name or f"paper_p{sides}_l{stages}")
    return _snelson(sides, stages, l, r, name or f"snelson_p{sides}_l{stages}")


GEOMETRIC_NOTE = " initial_guess is a geometric guess (bar lengths exact), not an equilibrium."


def scaled_prestress(topology: Topology, scale: float) -> Topology:
    """Active and passive tensions at `scale` times Table 1's (65 N, 90 N)."""
    base = {"active": ACTIVE_TENSION_N, "passive": PASSIVE_TENSION_N}
    cables = tuple(
        c.with_value("tension", base[c.kind] * scale) if c.kind in base else c
        for c in topology.cables
    )
    return dataclasses.replace(topology, cables=cables)


def stacked_guess(  # noqa: N803
    topology: Topology, p: int, L: int, module: Topology, single: Topology | None
) -> Topology:
    """Guess for a tall paper member (L >= 3) from its units' equilibria: each module in its
    lower body's frame as `module` (the one-module member, L = 2, with its equilibrium as
    guess), the final single stage (odd L) as `single` (the single-stage member, L = 1)."""
    coords = dict(topology.initial_guess)
    nodes = dict(topology.initial_nodes)
    n_plates = L // 2 + L % 2
    zm, phim = module.initial_guess["plate.z"], module.initial_guess["plate.phi_z"]
    z0, psi = 0.0, 0.0
    for m in range(1, L // 2 + 1):
        pname = "plate" if n_plates == 1 else f"plate{m}"
        c, s = math.cos(psi), math.sin(psi)
        for i in range(1, p + 1):
            for fn in (_num_node, _let_node):
                x, y, z = module.initial_nodes[fn(1, i, p)]
                nodes[fn(2 * m - 1, i, p)] = (c * x - s * y, s * x + c * y, z0 + z)
        z0, psi = z0 + zm, psi + phim
        coords[f"{pname}.z"], coords[f"{pname}.phi_z"] = z0, psi
    if single is not None:
        pname = "plate" if n_plates == 1 else f"plate{n_plates}"
        coords[f"{pname}.z"] = z0 + single.initial_guess["plate.z"]
        coords[f"{pname}.phi_z"] = psi + single.initial_guess["plate.phi_z"]
    return dataclasses.replace(topology, initial_guess=coords, initial_nodes=nodes)


def _metadata(sides: int, stages: int, pattern: str, l: float, r: float) -> dict[str, str]:
    return {
        "source": (
            f"prismgen.model.families.prism(sides={sides}, stages={stages}, pattern={pattern!r}, "
            f"bar_length_m={l!r}, radius_m={r!r})"
        ),
        "notes": (
            "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & "
            "Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'."
            + GEOMETRIC_NOTE
        ),
    }


# ---------------------------------------------------------------------------
# pattern "paper"
# ---------------------------------------------------------------------------
def _paper(p: int, L: int, l: float, R: float, name: str) -> Topology:  # noqa: N803, C901
    omega = 2 * math.pi / p
    n_modules, final = L // 2, L % 2 == 1
    n_plates = n_modules + (1 if final else 0)
    many = L >= 3

    def plate_name(k: int) -> str:
        return "plate" if n_plates == 1 else f"plate{k}"

    bodies: list[Body] = []
    bars: list[Bar] = []
    cables: list[Cable] = []
    inputs: list[str] = []
    coords: dict[str, float] = {}
    guess: dict[str, tuple[float, float, float]] = {}

    # lower-body nodes B_i (name, body-frame angle) and the lower body's world pose
    base_nodes = {i: _num_node(0, i, p) for i in range(1, p + 1)}
    bodies.append(
        Body(
            name="base",
            kind="fixed",
            nodes={base_nodes[i]: _polar(R, -(i - 1) * omega) for i in range(1, p + 1)},
        )
    )
    lower = base_nodes
    psi, z_low = 0.0, 0.0  # world twist and height of the lower body
    world: dict[str, tuple[float, float, float]] = {}
    for i in range(1, p + 1):
        world[base_nodes[i]] = _polar(R, -(i - 1) * omega)

    def lower_angle(i: int) -> float:
        return psi - (i - 1) * omega

    for m in range(1, n_modules + 1):
        tip_layer, plate_layer = 2 * m - 1, 2 * m
        pname = plate_name(m)
        z_plate = z_low + MODULE_HEIGHT * l
        phi = psi + PLATE_TWIST_P3 * 3 / p
        # plate: lower side T_j (numbers) and, if something sits on it, upper side B_i (letters)
        top = {j: _num_node(plate_layer, j, p) for j in range(1, p + 1)}
        nodes = {top[j]: _polar(R, omega / 2 + (j - 1) * omega) for j in range(1, p + 1)}
        upper: dict[int, str] = {}
        if m < n_modules or final:
            upper = {i: _let_node(plate_layer, i, p) for i in range(1, p + 1)}
            nodes.update({upper[i]: _polar(R, -(i - 1) * omega) for i in range(1, p + 1)})
        bodies.append(Body(name=pname, kind="free", nodes=nodes, mass_kg=PLATE_MASS_KG))
        coords[f"{pname}.z"] = z_plate
        coords[f"{pname}.phi_z"] = phi
        for j in range(1, p + 1):
            world[top[j]] = _polar(R, phi + omega / 2 + (j - 1) * omega, z_plate)
        for i, nname in upper.items():
            world[nname] = _polar(R, phi - (i - 1) * omega, z_plate)

        mid = {i: _num_node(tip_layer, i, p) for i in range(1, p + 1)}  # M_i
        let = {i: _let_node(tip_layer, i, p) for i in range(1, p + 1)}  # U_i
        for i in range(1, p + 1):  # odd stage: M_i rooted at B_{i+1}, pointing up
            root = lower[_idx(i + 1, p)]
            world[mid[i]] = _tip(
                world[root], lower_angle(_idx(i + 1, p)), ODD_TIP_RADIUS * R,
                ODD_TIP_TURN * omega, l, up=True,
            )  # fmt: skip
            guess[mid[i]] = world[mid[i]]
            bars.append(
                Bar(_bar_name(tip_layer, i, p), (root, mid[i]), l, BAR_MASS_KG, stage=tip_layer)
            )
        for j in range(1, p + 1):  # even stage: rooted at T_j, tip U_{-j}, pointing down
            u = _idx(-j, p)
            root_angle = phi + omega / 2 + (j - 1) * omega
            world[let[u]] = _tip(
                world[top[j]], root_angle, ODD_TIP_RADIUS * R, EVEN_TIP_TURN * omega, l, up=False
            )
            bars.append(
                Bar(
                    _bar_name(plate_layer, j, p),
                    (top[j], let[u]),
                    l,
                    BAR_MASS_KG,
                    zero_direction="down",
                    stage=plate_layer,
                )
            )
        for u in range(1, p + 1):
            guess[let[u]] = world[let[u]]

        def suffix(i: int, m: int = m) -> str:
            return f"{m}_{i}" if many else f"{i}"

        for i in range(1, p + 1):
            route = (lower[_idx(i + 1, p)], mid[_idx(i + 1, p)], top[_idx(-i, p)])
            cables.append(
                Cable(f"a{suffix(i)}", route, "tension", tension_n=ACTIVE_TENSION_N, kind="active")
            )
            inputs.append(f"a{suffix(i)}.tension")
        for i in range(1, p + 1):
            route = (lower[_idx(i + 2, p)], let[_idx(i + 1, p)], top[_idx(-i, p)])
            cables.append(
                Cable(
                    f"p{suffix(i)}",
                    route,
                    "tension",
                    tension_n=PASSIVE_TENSION_N,
                    stiffness_n_per_m=SPRING_STIFFNESS_N_PER_M,
                    kind="passive",
                )
            )
        saddle = [mid[1]]
        for k in range(p, 1, -1):
            saddle += [let[k], mid[k]]
        saddle.append(let[1])
        length = _route_length([world[n] for n in saddle], closed=True)
        cables.append(
            Cable(
                f"s{m}" if many else "s",
                tuple(saddle),
                "length",
                closed=True,
                length_m=length,
                kind="saddle",
            )
        )
        lower, psi, z_low = upper, phi, z_plate

    if final:  # single-stage prism on top: closure bars B_i -> F_{i+1}, actives B_i -> F_i
        pname = plate_name(n_plates)
        twist = -(math.pi / 2 - math.pi / p)
        phi = psi + twist
        chord = 2 * R * math.sin((math.pi / 2 + math.pi / p) / 2)
        if chord >= l:
            raise PrismgenError(
                f"radius too large for the bar length: the closing bars would need {chord:.3f} m "
                f"sideways, more than the bar length {l} m"
            )
        z_plate = z_low + math.sqrt(l * l - chord * chord)
        fnode = {i: _num_node(L, i, p) for i in range(1, p + 1)}
        bodies.append(
            Body(
                name=pname,
                kind="free",
                nodes={fnode[i]: _polar(R, -(i - 1) * omega) for i in range(1, p + 1)},
                mass_kg=PLATE_MASS_KG,
            )
        )
        coords[f"{pname}.z"] = z_plate
        coords[f"{pname}.phi_z"] = phi
        for i in range(1, p + 1):
            bars.append(
                Bar(
                    _bar_name(L, i, p),
                    (lower[i], fnode[_idx(i + 1, p)]),
                    l,
                    BAR_MASS_KG,
                    joints=("universal", "universal"),
                    stage=L,
                )
            )
        for i in range(1, p + 1):
            cname = f"a{L}_{i}" if many else f"a{i}"
            cables.append(
                Cable(
                    cname,
                    (lower[i], fnode[i]),
                    "tension",
                    tension_n=ACTIVE_TENSION_N,
                    kind="active",
                )
            )
            inputs.append(f"{cname}.tension")

    return Topology(
        name=name,
        bodies=tuple(bodies),
        bars=tuple(bars),
        cables=tuple(cables),
        inputs=tuple(inputs),
        default_node_mass_kg=NODE_MASS_KG,
        bar_diameter_m=BAR_DIAMETER_M,
        actuation="rig",  # checked, written and operated as the rig drives it
        metadata=_metadata(p, L, "paper", l, R),
        initial_guess=coords,
        initial_nodes=guess,
    )


# ---------------------------------------------------------------------------
# pattern "snelson"
# ---------------------------------------------------------------------------
def _snelson(p: int, L: int, l: float, R: float, name: str) -> Topology:  # noqa: N803
    omega = 2 * math.pi / p
    # Bar twist -(pi/2 + pi/p): with the verticals to the previous node i-1 this is the
    # classic prism's equilibrium twist (verticals then span pi/2 - pi/p).
    beta = -(math.pi / 2 + math.pi / p)
    layer = [{i: _num_node(0, i, p) for i in range(1, p + 1)}]
    world = {layer[0][i]: _polar(R, (i - 1) * omega) for i in range(1, p + 1)}
    base = Body(name="base", kind="fixed", nodes=dict(world))
    bars: list[Bar] = []
    cables: list[Cable] = []
    inputs: list[str] = []
    guess: dict[str, tuple[float, float, float]] = {}
    for k in range(1, L + 1):
        tips = {i: _num_node(k, i, p) for i in range(1, p + 1)}
        layer.append(tips)
        for i in range(1, p + 1):
            root = layer[k - 1][i]
            angle = (i - 1) * omega + (k - 1) * beta
            world[tips[i]] = _tip(world[root], angle, R, beta, l, up=True)
            guess[tips[i]] = world[tips[i]]
            bars.append(Bar(_bar_name(k, i, p), (root, tips[i]), l, BAR_MASS_KG, stage=k))
        for kind, letter, other in (
            ("top", "t", lambda i, tips=tips: tips[_idx(i + 1, p)]),
            ("vertical", "v", lambda i, low=layer[k - 1]: low[_idx(i - 1, p)]),
        ):
            for i in range(1, p + 1):
                route = (tips[i], other(i))
                rest = 0.8 * math.dist(world[route[0]], world[route[1]])
                cname = f"{letter}{k}_{i}"
                cables.append(
                    Cable(
                        cname,
                        route,
                        "spring",
                        stiffness_n_per_m=SPRING_STIFFNESS_N_PER_M * L,
                        rest_length_m=rest,
                        kind=kind,
                    )
                )
                if kind == "vertical":
                    inputs.append(f"{cname}.rest_length")
    return Topology(
        name=name,
        bodies=(base,),
        bars=tuple(bars),
        cables=tuple(cables),
        inputs=tuple(inputs),
        default_node_mass_kg=NODE_MASS_KG,
        bar_diameter_m=BAR_DIAMETER_M,
        actuation="rig",  # checked, written and operated as the rig drives it
        metadata=_metadata(p, L, "snelson", l, R),
        initial_nodes=guess,
    )
