"""Typed objects for a prism robot topology (what a YAML file describes).

These are plain, immutable data. Loading and validation live in
`prismgen.model.loader`; the symbolic model in `prismgen.symbolic.derive` consumes these.
All quantities are SI (m, kg, N, N/m, rad).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Literal

from prismgen.model.friction import Friction
from prismgen.model.quantities import (  # noqa: F401 - the rule book
    CABLE_QUANTITIES,
    LAWS,
    QUANTITY_ATTRIBUTES,
)

Vec3 = tuple[float, float, float]

HELD_JOINTS = ("universal", "ball")  # joints that hold a bar end at a node
DEFAULT_BAR_DIAMETER_M = 0.02


@dataclass(frozen=True)
class Body:
    """A rigid body carrying nodes.

    kind "fixed": the base (or a plate fixed to the ground); its nodes are at
    `position + R(euler_xyz) @ node` and it has no coordinates.
    kind "free": a plate with a position and x-y-z Euler angles (6 coordinates).
    `nodes` are positions in the body frame, `com` the centre of mass there.
    """

    name: str
    kind: Literal["fixed", "free"]
    nodes: dict[str, Vec3]
    mass_kg: float = 0.0
    com: Vec3 = (0.0, 0.0, 0.0)
    position: Vec3 = (0.0, 0.0, 0.0)
    euler_xyz: Vec3 = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Bar:
    """A rigid bar between two nodes.

    `ends` = (first, second). `joints` says how each end is held:
    - ("universal", "free"): the first end sits on a universal joint at a node
      of a body (or at another bar's tip); the second end is this bar's tip.
      Two joint angles relative to the parent frame.
    - ("universal", "universal"): both ends on bodies; the bar closes a loop and
      its length is a holonomic constraint whose multiplier is its axial force.
    - ("free", "free"): held by cables only; five coordinates.
    `zero_direction` is the bar's direction at zero joint angles in the parent
    frame: "up" = +z, "down" = -z (the paper's Eq. 4 vs Eq. 6).
    A "ball" end is a spherical joint: like "universal" it holds the end at its node, but
    the bar's direction has no preferred axes (no Cardan lock posture).
    `diameter_m` is the bar's diameter for clearance, export and dynamics; None means the
    topology's `bar_diameter_m`.
    """

    name: str
    ends: tuple[str, str]
    length_m: float
    mass_kg: float = 0.0
    joints: tuple[str, str] = ("universal", "free")
    zero_direction: Literal["up", "down"] = "up"
    stage: int = 1
    diameter_m: float | None = None


@dataclass(frozen=True)
class Cable:
    """A wire routed through nodes; inner nodes are frictionless pulleys.

    law "tension": tension_n is given; "spring": t = stiffness (L - rest_length),
    slack below rest_length; "length": L is held at length_m, tension unknown.
    `closed` routes return from the last node to the first (the saddle loop).
    """

    name: str
    route: tuple[str, ...]
    law: Literal["tension", "spring", "length"]
    closed: bool = False
    tension_n: float | None = None
    stiffness_n_per_m: float | None = None
    rest_length_m: float | None = None
    length_m: float | None = None
    kind: str = "cable"
    # friction at its contacts (prismgen.model.friction); None: frictionless pulleys. Left
    # out of the repr: it changes no generated code (module digests of in-memory topologies)
    friction: Friction | None = field(default=None, repr=False)

    def contacts(self) -> list[tuple[int, int, int]]:
        """(node index in the route, segment before, segment after) per contact: the inner
        nodes of an open route, every node of a closed one (segments as in `segments`)."""
        m = len(self.route) if self.closed else len(self.route) - 1
        if self.closed:
            return [(j, (j - 1) % m, j) for j in range(m)]
        return [(j, j - 1, j) for j in range(1, m)]

    @property
    def has_friction(self) -> bool:
        return self.friction is not None and self.friction.active and bool(self.contacts())

    def segments(self) -> list[tuple[str, str]]:
        """Consecutive node pairs along the route (closing pair if closed)."""
        pairs = list(zip(self.route[:-1], self.route[1:]))
        if self.closed:
            pairs.append((self.route[-1], self.route[0]))
        return pairs

    def value(self, quantity: str) -> float | None:
        return getattr(self, QUANTITY_ATTRIBUTES[quantity])

    def with_value(self, quantity: str, value: float) -> Cable:
        return dataclasses.replace(self, **{QUANTITY_ATTRIBUTES[quantity]: float(value)})


@dataclass(frozen=True)
class Topology:
    """A whole robot: bodies, bars, cables, masses, gravity and inputs.

    `inputs` names the actuated cable quantities, e.g. ("a1.tension", ...).
    `initial_guess` maps coordinate names (see `prismgen.symbolic.derive`) to values;
    `initial_nodes` maps bar-tip node names to guessed positions (m).
    """

    name: str
    bodies: tuple[Body, ...]
    bars: tuple[Bar, ...]
    cables: tuple[Cable, ...]
    inputs: tuple[str, ...] = ()
    gravity: Vec3 = (0.0, 0.0, -9.80665)
    node_masses: dict[str, float] = field(default_factory=dict)
    default_node_mass_kg: float = 0.0
    metadata: dict[str, str] = field(default_factory=dict)
    initial_guess: dict[str, float] = field(default_factory=dict)
    initial_nodes: dict[str, Vec3] = field(default_factory=dict)
    formulation: str = "general"
    bar_diameter_m: float = DEFAULT_BAR_DIAMETER_M
    # how the robot is driven (model.overrides.actuation_laws): "tension" (the cables'
    # laws as written), "rig" (the rig's rule), or cable name -> law
    actuation: str | dict[str, str] = "tension"
    source_path: str | None = None
    source_sha256: str | None = None

    @property
    def has_friction(self) -> bool:
        """A cable has friction at a pulley contact (prismgen.statics.friction solves it)."""
        return any(c.has_friction for c in self.cables)

    # -- lookups -----------------------------------------------------------
    def body(self, name: str) -> Body:
        return next(b for b in self.bodies if b.name == name)

    def bar(self, name: str) -> Bar:
        return next(b for b in self.bars if b.name == name)

    def cable(self, name: str) -> Cable:
        return next(c for c in self.cables if c.name == name)

    def diameter_of(self, bar: Bar) -> float:
        """The bar's diameter (m): its own, else the topology's default."""
        return self.bar_diameter_m if bar.diameter_m is None else bar.diameter_m

    def clearance_radius_m(self) -> float:
        """The bar radius of the clearance check (m): half the largest bar diameter.

        The check gives every bar this radius, so no bar is drawn thinner than it is."""
        return 0.5 * max((self.diameter_of(b) for b in self.bars), default=self.bar_diameter_m)

    def node_mass(self, node: str) -> float:
        return self.node_masses.get(node, self.default_node_mass_kg)

    def node_names(self) -> list[str]:
        """Body nodes in body order, then bar tips in bar order."""
        names: list[str] = []
        for b in self.bodies:
            names.extend(b.nodes)
        for bar in self.bars:
            for end, joint in zip(bar.ends, bar.joints):
                if joint == "free" and end not in names:
                    names.append(end)
        return names

    def body_of_node(self) -> dict[str, str]:
        return {n: b.name for b in self.bodies for n in b.nodes}

    def free_plates(self) -> list[Body]:
        return [b for b in self.bodies if b.kind == "free"]

    def replace_cable(self, cable: Cable) -> Topology:
        cables = tuple(cable if c.name == cable.name else c for c in self.cables)
        return dataclasses.replace(self, cables=cables)

    # -- structure the model derives from ------------------------------------
    def bar_kind(self, bar: Bar) -> str:
        """How a bar is parametrized (docs/formulation.md, "Coordinates").

        'rooted': a universal joint at a body node and a free tip; two Cardan angles in the
        body's frame (the joint's physical axes). 'pointed': a ball joint, or a joint at
        another bar's tip (no body frame there): the tip's position is the coordinate and
        the bar's length a constraint. 'closure': both ends held on bodies (a length
        constraint). 'free': both ends free: both end points are coordinates, the length a
        constraint.
        """
        held = [j in HELD_JOINTS for j in bar.joints]
        if held == [True, True]:
            return "closure"
        if held == [True, False]:
            on_body = bar.ends[0] in self.body_of_node()
            return "rooted" if bar.joints[0] == "universal" and on_body else "pointed"
        return "free"

    def coordinate_names(self) -> list[str]:
        """Minimal coordinates, in the order the generated code uses.

        Free plate: {plate}.x .y .z and {plate}.rot_x .rot_y .rot_z (4 times the modified
        Rodrigues parameters of its rotation: the rotation vector to first order, in rad;
        no singularity short of a full turn); rooted bar:
        {bar}.theta_x .theta_y; pointed bar: {tip}.x .y .z; free bar: {root}.x .y .z and
        {tip}.x .y .z.
        """
        names: list[str] = []
        for body in self.free_plates():
            names += [f"{body.name}.{c}" for c in ("x", "y", "z", "rot_x", "rot_y", "rot_z")]
        for bar in self.bars:
            kind = self.bar_kind(bar)
            if kind == "rooted":
                names += [f"{bar.name}.theta_x", f"{bar.name}.theta_y"]
            elif kind == "pointed":
                names += [f"{bar.ends[1]}.{c}" for c in "xyz"]
            elif kind == "free":
                names += [f"{end}.{c}" for end in bar.ends for c in "xyz"]
        return names

    def guess_coordinate_names(self) -> list[str]:
        """Names an initial guess may set: the coordinates, plus a free plate's x-y-z Euler
        angles {plate}.phi_x .phi_y .phi_z (converted to its rotation parameters)."""
        names = self.coordinate_names()
        for body in self.free_plates():
            names += [f"{body.name}.phi_{c}" for c in "xyz"]
        return names

    def length_constrained_bars(self) -> list[Bar]:
        """Bars whose length is a constraint: closure, pointed and free bars (in bar order).

        Their multipliers are the bars' axial forces."""
        return [b for b in self.bars if self.bar_kind(b) != "rooted"]

    def constraint_names(self) -> list[str]:
        """Holonomic constraints: length-constrained bars' lengths and held cable lengths."""
        names = [f"{b.name}.length" for b in self.length_constrained_bars()]
        names += [f"{c.name}.length" for c in self.cables if c.law == "length"]
        return names
