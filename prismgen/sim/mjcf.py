"""MuJoCo (MJCF) model of a topology in a given posture: the bridge from statics to dynamics.

    xml = build_mjcf(topology, result.nodes, result.coordinates).xml
    model = mujoco.MjModel.from_xml_string(xml)          # qpos0 is the posture
    mujoco.mj_resetDataKeyframe(model, data, 0)          # ... and the controls that hold it

What becomes what (docs/dynamics.md has the reasons):

- fixed bodies: bodies welded to the world; free plates: bodies on three slides (world x, y,
  z) and a ball (kinematically a free joint, with separate damping for translation and
  rotation), mass = plate mass + its node masses, plate inertia of a thin disc;
- rooted bars (`universal` on a body node): two hinges with prismgen's axes, tip =
  root + R_parent Rx(theta_x) Ry(theta_y) (0, 0, +-l), joint values = theta_x, theta_y;
  `ball` ends, and bars rooted on another bar's tip: a ball joint; free bars: slides + ball;
  closure bars (both ends held): universal at the first end and a `connect` equality between
  the far end and the node it sits on;
- bars are capsules of the bar's diameter (mass as a solid cylinder, plus the tip node's mass);
- a site at every node, named by the node; every cable a spatial tendon through its sites
  (one tension along the whole path); friction at its pulleys (prismgen.model.friction) as
  the tendon's `frictionloss`: the sum of its contacts' band half-widths in the posture
  (`tendon_frictionloss`; what MuJoCo cannot express is in FRICTION_LIMITS);
- laws: `tension` -> a motor on the tendon, gear -1, control = the tension (N);
  `spring` -> tendon stiffness with springlength [0, L0] (slack below L0); an actuated
  spring (its rest length an input) -> a position actuator kp = k, control = L0, pull only;
  `length` -> an actuated (input) cable: a position servo of stiffness `servo_kp`, control =
  the held length less the servo's stretch at the posture's tension, L - T / kp (so it pulls
  T at L: MuJoCo's equilibrium is prismgen's), pull only; a length that is not an input (the paper's saddle): an
  inextensible tendon, a one-sided length limit [0, L];
- every joint is damped: damping = damping_rate * (the joint's diagonal mass-matrix entry in
  the posture), implicit in the `implicitfast` integrator.

The posture is MuJoCo's reference configuration (qpos0): joint `ref` values and body poses
are set so that the model loads standing in it; keyframe 0, `equilibrium`, adds the controls.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from prismgen.api import Robot
from prismgen.errors import EXIT_NOT_CONVERGED, EXIT_OK, PrismgenError
from prismgen.io.export import complete_nodes, stage_colour
from prismgen.model.friction import band_half_width
from prismgen.model.quantities import law
from prismgen.model.rotations import rot_x, rot_y, rotation_xyz
from prismgen.model.topology import Bar, Body, Cable, Topology
from prismgen.safeio import atomic_write_text, check_output_path

MIN_MASS_KG = 1e-6  # a moving body needs mass: massless bars get this (noted in the model)
MIN_INERTIA_KG_M2 = 1e-9
MOTOR_CTRL_MAX_N = 1e6
SERVO_FORCE_MAX_N = 1e6
WIRE_RGBA = {
    "active": "0.8 0.12 0.12 1",
    "passive": "0.12 0.35 0.8 1",
    "saddle": "0.08 0.6 0.24 1",
    "top": "0.6 0.24 0.67 1",
    "vertical": "0.9 0.55 0.08 1",
}
OTHER_WIRE_RGBA = "0.25 0.25 0.25 1"
# What a tendon's frictionloss cannot say about prismgen's friction at the pulleys
# (docs/dynamics.md, "Friction at the pulleys"): in the file's comment and its notes.
FRICTION_LIMITS = (
    "MuJoCo cannot express: per-segment tensions (a tendon has one tension along its path); "
    "the capstan's exp(mu theta) growth with the tension and the wrap angle, and the "
    "bearing's dependence on the axle load (frictionloss is a constant, fixed at the "
    "exported posture and tension); friction against wire sliding from one segment to the "
    "next at a constant total length (frictionloss resists only a change of the tendon's "
    "length, so a held length's cable is free to redistribute); history (which contacts "
    "stick, how much wire lies in each segment: MuJoCo's dry friction is a velocity "
    "constraint, soft by solreffriction, with no memory)"
)


class MjcfError(PrismgenError):
    """A topology or posture that cannot be written as a MuJoCo model."""


@dataclass(frozen=True)
class MjcfOptions:
    """Numerical choices of the MuJoCo model (SI units; docs/dynamics.md explains them)."""

    timestep_s: float = 2e-4
    servo_kp_n_per_m: float = 1e6  # stiffness of a held (servo-driven) length
    servo_dampratio: float = 1.0  # servo damping relative to critical (MuJoCo `dampratio`)
    damping_rate_per_s: float = 10.0  # joint damping = rate * diagonal mass-matrix entry
    contact: bool = False  # bar-bar contact (capsules), off unless asked
    constraint_impedance: float = 0.9999  # solimp of closure connects and inextensible wires
    wire_width_m: float = 0.002  # drawing only

    def __post_init__(self) -> None:
        for name in ("timestep_s", "servo_kp_n_per_m", "wire_width_m"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise MjcfError(f"MuJoCo option {name} must be a positive number, not {v!r}")
        for name in ("servo_dampratio", "damping_rate_per_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise MjcfError(f"MuJoCo option {name} must be >= 0, not {v!r}")
        if not 0.0001 <= self.constraint_impedance <= 0.9999:
            raise MjcfError("constraint_impedance must lie in [0.0001, 0.9999] (MuJoCo solimp)")


@dataclass(frozen=True)
class CableModel:
    """How one cable is modelled: `motor`, `servo` (held length input), `spring_actuator`
    (rest length input), `spring` (passive tendon spring) or `inextensible` (tendon limit)."""

    name: str
    law: str
    kind: str
    ctrl: float | None  # the actuator's control in the posture (N or m), None without actuator
    stiffness: float | None = None  # N/m for springs and servos
    rest_length: float | None = None  # m: springs' rest length, servos' and limits' length
    stretch_m: float = 0.0  # a servo's T / kp at the posture: its control is the length less it


@dataclass
class MjcfModel:
    """The XML text and what the simulation needs to read it back."""

    xml: str
    topology: Topology
    options: MjcfOptions
    cables: dict[str, CableModel]
    actuators: list[str]  # actuator names in model order (= cable names)
    notes: list[str] = field(default_factory=list)
    # cable -> its tendon's frictionloss (N), the cables with friction at their pulleys
    frictionloss: dict[str, float] = field(default_factory=dict)

    def compile(self):
        """The mujoco.MjModel (imports mujoco)."""
        mujoco = require_mujoco()
        try:
            return mujoco.MjModel.from_xml_string(self.xml)
        except ValueError as exc:  # mujoco reports XML and compile errors as ValueError
            raise MjcfError(f"MuJoCo rejected the generated model: {exc}") from None


def require_mujoco():
    """Import mujoco or explain how to install it."""
    try:
        import mujoco
    except ImportError:
        raise MjcfError(
            "MuJoCo is not installed: pip install 'prismgen[mujoco]' (or pip install mujoco)"
        ) from None
    return mujoco


# ----------------------------------------------------------------- rotations


def quat_of(rot: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's method)."""
    m = rot
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return q if q[0] >= 0 else -q


def universal_angles(direction: np.ndarray, sign: int) -> tuple[float, float]:
    """(theta_x, theta_y) with Rx(theta_x) Ry(theta_y) (0, 0, sign) = direction (unit)."""
    u = sign * np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    return math.atan2(-u[1], u[2]), math.asin(max(-1.0, min(1.0, u[0])))


def _fmt(values) -> str:
    return " ".join(repr(float(v)) for v in np.atleast_1d(values))


# ----------------------------------------------------------------- posture


@dataclass
class _Frame:
    pos: np.ndarray  # world position of the body frame origin
    rot: np.ndarray  # world orientation


def _kabsch(body: Body, nodes: Mapping[str, np.ndarray]) -> _Frame:
    local = np.array([body.nodes[n] for n in body.nodes], dtype=float)
    world = np.array([nodes[n] for n in body.nodes], dtype=float)
    if len(local) == 1:
        return _Frame(world[0] - local[0], np.eye(3))
    cl, cw = local.mean(0), world.mean(0)
    h = (local - cl).T @ (world - cw)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rot = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return _Frame(cw - rot @ cl, rot)


def plate_frame(
    body: Body, nodes: Mapping[str, np.ndarray], coordinates: Mapping[str, float] | None
) -> _Frame:
    """A free plate's pose: fitted to its nodes when they span a plane (exact for a rigid
    posture, whatever coordinates the solver used), else from the x-y-z Euler angles in
    `coordinates` ({plate}.x .y .z .phi_x .phi_y .phi_z)."""
    local = np.array(list(body.nodes.values()), dtype=float)
    spans = len(local) >= 3 and np.linalg.svd(local - local.mean(0), compute_uv=False)[1] > 1e-9
    keys = [f"{body.name}.{c}" for c in ("x", "y", "z", "phi_x", "phi_y", "phi_z")]
    if not spans and coordinates and all(k in coordinates for k in keys):
        v = [float(coordinates[k]) for k in keys]
        return _Frame(np.array(v[:3]), rotation_xyz(v[3:]))
    return _kabsch(body, nodes)


def _tip_owner(topology: Topology) -> dict[str, str]:
    owner = {}
    for bar in topology.bars:
        for end, joint in zip(bar.ends, bar.joints):
            if joint == "free":
                owner[end] = bar.name
    return owner


def _bar_order(topology: Topology, owner: Mapping[str, str]) -> list[Bar]:
    """Bars so that a bar rooted at another bar's tip comes after that bar."""
    done: list[Bar] = []
    names: set[str] = set()
    pending = list(topology.bars)
    while pending:
        progressed = False
        for bar in list(pending):
            parent = owner.get(bar.ends[0]) if topology.bar_kind(bar) != "free" else None
            if parent is None or parent in names:
                done.append(bar)
                names.add(bar.name)
                pending.remove(bar)
                progressed = True
        if not progressed:
            raise MjcfError("bars are rooted at each other's tips in a cycle")
    return done


# ----------------------------------------------------------------- inertia


def _point_inertia(mass: float, r: np.ndarray) -> np.ndarray:
    r = np.asarray(r, dtype=float)
    return mass * (float(r @ r) * np.eye(3) - np.outer(r, r))


def _inertial(
    parts: list[tuple[float, np.ndarray, np.ndarray]],
) -> tuple[float, np.ndarray, np.ndarray]:
    """Combine (mass, centre, inertia about that centre) parts: total mass, COM, inertia."""
    mass = sum(m for m, _, _ in parts)
    if mass <= 0:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    com = sum(m * c for m, c, _ in parts) / mass
    inertia = np.zeros((3, 3))
    for m, c, i in parts:
        inertia += i + _point_inertia(m, c - com)
    return mass, com, inertia


def _inertial_element(parent: ET.Element, mass: float, com, inertia, what: str, notes) -> None:
    if mass < MIN_MASS_KG:
        notes.append(f"{what} has no mass: given {MIN_MASS_KG:g} kg so that MuJoCo can move it")
        mass = MIN_MASS_KG
    inertia = 0.5 * (inertia + inertia.T) + MIN_INERTIA_KG_M2 * np.eye(3)
    ET.SubElement(
        parent,
        "inertial",
        pos=_fmt(com),
        mass=repr(float(mass)),
        fullinertia=_fmt(
            [
                inertia[0, 0],
                inertia[1, 1],
                inertia[2, 2],
                inertia[0, 1],
                inertia[0, 2],
                inertia[1, 2],
            ]
        ),
    )


def _cylinder_inertia(mass: float, length: float, diameter: float) -> np.ndarray:
    """Solid cylinder along z about its centre."""
    r = 0.5 * diameter
    perp = mass * (3 * r * r + length * length) / 12.0
    return np.diag([perp, perp, 0.5 * mass * r * r])


# ----------------------------------------------------------------- cables


def cable_models(
    topology: Topology, options: MjcfOptions, tensions: Mapping[str, float] | None = None
) -> dict[str, CableModel]:
    """Decide each cable's MuJoCo element from its law's realisation (quantities.LAW_TABLE
    `mjcf`) and whether it is an input. A servo's control is its held length less its stretch
    T / kp at the tension `tensions[cable]` (N) of the posture (none without `tensions`), so
    that it pulls T at the held length."""
    actuated = {item.rpartition(".")[0] for item in topology.inputs}
    out = {}
    for c in topology.cables:
        kind, *quantities = law(c.law).mjcf
        values = [c.value(q) for q in quantities]
        if any(v is None for v in values):
            raise MjcfError(f"cable {c.name}: law {c.law} needs {' and '.join(quantities)}")
        values = [float(v) for v in values]
        if kind == "force":
            out[c.name] = CableModel(c.name, c.law, "motor", values[0])
        elif kind == "spring":
            k, l0 = values
            element = "spring_actuator" if c.name in actuated else "spring"
            ctrl = l0 if element == "spring_actuator" else None
            out[c.name] = CableModel(c.name, c.law, element, ctrl, k, l0)
        elif kind == "position":
            (held,) = values
            if c.name in actuated:
                kp = options.servo_kp_n_per_m
                stretch = max(0.0, float((tensions or {}).get(c.name, 0.0))) / kp
                out[c.name] = CableModel(c.name, c.law, "servo", held - stretch, kp, held, stretch)
            else:
                out[c.name] = CableModel(c.name, c.law, "inextensible", None, None, held)
        else:
            raise MjcfError(f"cable {c.name}: law {c.law} has no MuJoCo realisation {kind!r}")
    return out


def tendon_frictionloss(
    cable: Cable, nodes: Mapping[str, np.ndarray], tension: float
) -> tuple[float, list[tuple[str, float, float]]]:
    """A cable's MuJoCo tendon frictionloss (N) in the posture `nodes` at its tension
    `tension` (N), and per contact (node, wrap angle rad, band half-width N).

    MuJoCo applies one dry-friction force, at most frictionloss, against the rate of change
    of the tendon's whole length: while the length stays, the tension the tendon pulls with
    may lie anywhere in [T - frictionloss, T + frictionloss] on every segment. prismgen's
    contact j lets the tension change across it by its band's half-width h_j
    (prismgen.model.friction.band_half_width, the other side held at T) before it slips.
    When an open route's wire slides one way over every contact (the motor reels it in or
    pays it out), the tension changes from the law's end to the far end by the sum of what
    each contact holds: frictionloss = sum_j h_j(T), the far segment's band. For the capstan
    that is T sum_j (exp(mu theta_j) - 1), between the exact thresholds of the two
    directions, T (1 - exp(-mu sum theta)) <= frictionloss <= T (exp(mu sum theta) - 1) (all
    equal to first order in mu); for the bearing each pulley's friction moment adds. Closed
    routes get none (build_mjcf says why)."""
    route = cable.route
    n = len(route)
    t = max(0.0, float(tension))
    total, parts = 0.0, []
    for j, _, _ in cable.contacts():
        here = np.asarray(nodes[route[j]], dtype=float)
        d_prev = np.asarray(nodes[route[(j - 1) % n]], dtype=float) - here
        d_next = np.asarray(nodes[route[(j + 1) % n]], dtype=float) - here
        l_prev, l_next = float(np.linalg.norm(d_prev)), float(np.linalg.norm(d_next))
        if l_prev <= 0.0 or l_next <= 0.0:
            raise MjcfError(
                f"cable {cable.name}: contact {route[j]} coincides with a route neighbour "
                "in the posture (no wrap angle)"
            )
        u_prev, u_next = tuple(d_prev / l_prev), tuple(d_next / l_next)
        h = band_half_width(cable.friction, t, u_prev, u_next)
        theta = math.acos(max(-1.0, min(1.0, -float(np.dot(u_prev, u_next)))))
        parts.append((route[j], theta, h))
        total += h
    return total, parts


def _posture_tension(
    cable: Cable, nodes: Mapping[str, np.ndarray], tensions: Mapping[str, float] | None
) -> float | None:
    """The cable's tension in the posture (N): `tensions`' where given, else what its law
    prescribes at the route's length (None for a held length)."""
    if tensions and cable.name in tensions:
        return float(tensions[cable.name])
    length = sum(
        float(np.linalg.norm(np.asarray(nodes[b], float) - np.asarray(nodes[a], float)))
        for a, b in cable.segments()
    )
    values = (cable.tension_n, cable.stiffness_n_per_m, cable.rest_length_m, cable.length_m)
    fixed = law(cable.law).fixed_tension(length, *(float(v or 0.0) for v in values))
    return None if fixed is None else max(0.0, float(fixed))


# ----------------------------------------------------------------- the model


def build_mjcf(
    topology: Topology,
    nodes: Mapping[str, object],
    coordinates: Mapping[str, float] | None = None,
    options: MjcfOptions | None = None,
    comment: str = "",
    tensions: Mapping[str, float] | None = None,
) -> MjcfModel:
    """The MJCF model of `topology` standing in the posture `nodes` (world positions, m).

    `coordinates` (a prismgen result's) give the plates' poses; without them the poses are
    fitted to the plates' nodes. `tensions` (N, the posture's) set the servos' controls to
    their held lengths less T / kp, so that the model holds the posture (`cable_models`).
    The joint damping needs the mass matrix in the posture, so the model is compiled once
    without damping first (this imports mujoco).
    """
    options = options or MjcfOptions()
    model = _build(topology, nodes, coordinates, options, None, comment, tensions)
    mujoco = require_mujoco()
    compiled = model.compile()
    data = mujoco.MjData(compiled)
    mujoco.mj_forward(compiled, data)
    full = np.zeros((compiled.nv, compiled.nv))
    try:
        mujoco.mj_fullM(compiled, data, full)  # mujoco >= 4: (m, d, dst)
    except TypeError:
        mujoco.mj_fullM(compiled, full, data.qM)  # mujoco 3: (m, dst, M)
    diag = np.diag(full)
    damping = {}
    for j in range(compiled.njnt):
        name = mujoco.mj_id2name(compiled, mujoco.mjtObj.mjOBJ_JOINT, j)
        adr = compiled.jnt_dofadr[j]
        width = 3 if compiled.jnt_type[j] == mujoco.mjtJoint.mjJNT_BALL else 1
        damping[name] = options.damping_rate_per_s * float(diag[adr : adr + width].max())
    return _build(topology, nodes, coordinates, options, damping, comment, tensions)


def _build(
    topology: Topology,
    nodes_in: Mapping[str, object],
    coordinates: Mapping[str, float] | None,
    options: MjcfOptions,
    damping: Mapping[str, float] | None,
    comment: str,
    tensions: Mapping[str, float] | None = None,
) -> MjcfModel:

    nodes = complete_nodes(topology, nodes_in)
    notes: list[str] = []
    cables = cable_models(topology, options, tensions)
    owner = _tip_owner(topology)
    body_of = topology.body_of_node()

    root = ET.Element("mujoco", model=topology.name)
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    ET.SubElement(
        root,
        "option",
        timestep=repr(options.timestep_s),
        integrator="implicitfast",
        gravity=_fmt(topology.gravity),
    )
    size = max(float(np.ptp(np.array(list(nodes.values())), axis=0).max()), 0.1)
    centre = np.mean(np.array(list(nodes.values())), axis=0)
    ET.SubElement(root, "statistic", center=_fmt(centre), extent=repr(size))
    tc = 2.0 * options.timestep_s  # the smallest time constant MuJoCo accepts at this step
    imp = options.constraint_impedance
    solref = f"{tc!r} 1"
    solimp = f"{imp!r} {imp!r} 0.001 0.5 2"
    contype = "1" if options.contact else "0"
    default = ET.SubElement(root, "default")
    ET.SubElement(default, "geom", contype=contype, conaffinity=contype, group="1")
    ET.SubElement(default, "site", size="0.006", rgba="0.1 0.1 0.1 1", group="2")
    world = ET.SubElement(root, "worldbody")

    frames: dict[str, _Frame] = {}  # world frame of every MuJoCo body
    elements: dict[str, ET.Element] = {}

    def damp(name: str) -> dict[str, str]:
        return {"damping": repr(float(damping.get(name, 0.0)))} if damping else {}

    def child(parent_name: str | None, name: str, frame: _Frame) -> ET.Element:
        parent = elements[parent_name] if parent_name else world
        pf = frames[parent_name] if parent_name else _Frame(np.zeros(3), np.eye(3))
        rel_pos = pf.rot.T @ (frame.pos - pf.pos)
        rel_rot = pf.rot.T @ frame.rot
        el = ET.SubElement(
            parent, "body", name=name, pos=_fmt(rel_pos), quat=_fmt(quat_of(rel_rot))
        )
        frames[name], elements[name] = frame, el
        return el

    def free_joints(el: ET.Element, name: str, frame: _Frame) -> None:
        for k, axis in enumerate("xyz"):
            ET.SubElement(
                el,
                "joint",
                name=f"{name}.{axis}",
                type="slide",
                axis=_fmt(frame.rot.T[:, k]),  # world axis in the body frame
                ref=repr(float(frame.pos[k])),
                **damp(f"{name}.{axis}"),
            )
        ET.SubElement(el, "joint", name=f"{name}.rotation", type="ball", **damp(f"{name}.rotation"))

    # ---- bodies
    for body in topology.bodies:
        if body.kind == "fixed":
            frame = _Frame(np.asarray(body.position, float), rotation_xyz(body.euler_xyz))
            el = child(None, body.name, frame)
        else:
            frame = plate_frame(body, nodes, coordinates)
            el = child(None, body.name, frame)
            free_joints(el, body.name, frame)
            local = {n: np.asarray(r, float) for n, r in body.nodes.items()}
            com = np.asarray(body.com, float)
            radius = max((math.hypot(*(r - com)[:2]) for r in local.values()), default=0.0)
            disc = body.mass_kg * np.diag([radius**2 / 4, radius**2 / 4, radius**2 / 2])
            parts = [(body.mass_kg, com, disc)]
            parts += [(topology.node_mass(n), r, np.zeros((3, 3))) for n, r in local.items()]
            mass, c, inertia = _inertial(parts)
            _inertial_element(el, mass, c, inertia, f"plate {body.name}", notes)
        for n, r in body.nodes.items():
            ET.SubElement(el, "site", name=n, pos=_fmt(r))
        _plate_geom(el, body, options)

    # ---- bars
    connects: list[tuple[str, str]] = []
    for bar in _bar_order(topology, owner):
        kind = topology.bar_kind(bar)
        sign = 1 if bar.zero_direction == "up" else -1
        a, b = bar.ends
        d = nodes[b] - nodes[a]
        length = float(np.linalg.norm(d))
        if length <= 0:
            raise MjcfError(f"bar {bar.name}: its ends coincide in the posture")
        if abs(length - bar.length_m) > 1e-6 * max(1.0, bar.length_m):
            notes.append(
                f"bar {bar.name}: the posture's end distance {length:.9g} m differs from its "
                f"length {bar.length_m:.9g} m (the model uses the length)"
            )
        parent_name = owner.get(a) if kind != "free" else None
        on_body = kind != "free" and parent_name is None
        if on_body:
            parent_name = body_of[a]
        joint_kind = bar.joints[0]
        if kind == "free":
            tx, ty = universal_angles(d, sign)
            frame = _Frame(nodes[a].copy(), rot_x(tx) @ rot_y(ty))
            el = child(None, bar.name, frame)
            free_joints(el, bar.name, frame)
        elif on_body and joint_kind == "universal":
            pf = frames[parent_name]
            tx, ty = universal_angles(pf.rot.T @ d, sign)
            frame = _Frame(nodes[a].copy(), pf.rot @ rot_x(tx) @ rot_y(ty))
            el = child(parent_name, bar.name, frame)
            # R = R_parent Rx(theta_x) Ry(theta_y) with joint values theta: about the parent's
            # x axis (in this frame: Ry(theta_y)^T e_x), then about the turned y axis
            ET.SubElement(
                el,
                "joint",
                name=f"{bar.name}.theta_x",
                type="hinge",
                axis=_fmt(rot_y(ty).T[:, 0]),
                ref=repr(tx),
                **damp(f"{bar.name}.theta_x"),
            )
            ET.SubElement(
                el,
                "joint",
                name=f"{bar.name}.theta_y",
                type="hinge",
                axis="0 1 0",
                ref=repr(ty),
                **damp(f"{bar.name}.theta_y"),
            )
        else:  # a ball end, or a bar rooted on another bar's tip
            base = frames[parent_name].rot if on_body else np.eye(3)
            tx, ty = universal_angles(base.T @ d, sign)
            frame = _Frame(nodes[a].copy(), base @ rot_x(tx) @ rot_y(ty))
            el = child(parent_name, bar.name, frame)
            ET.SubElement(
                el, "joint", name=f"{bar.name}.ball", type="ball", **damp(f"{bar.name}.ball")
            )
        tip_local = np.array([0.0, 0.0, sign * bar.length_m])
        diameter = topology.diameter_of(bar)
        parts = [
            (bar.mass_kg, 0.5 * tip_local, _cylinder_inertia(bar.mass_kg, bar.length_m, diameter))
        ]
        for end, joint, local in zip(bar.ends, bar.joints, (np.zeros(3), tip_local)):
            if joint == "free":
                parts.append((topology.node_mass(end), local, np.zeros((3, 3))))
                ET.SubElement(el, "site", name=end, pos=_fmt(local))
        mass, c, inertia = _inertial(parts)
        _inertial_element(el, mass, c, inertia, f"bar {bar.name}", notes)
        ET.SubElement(
            el,
            "geom",
            name=bar.name,
            type="capsule",
            fromto=_fmt(np.r_[np.zeros(3), tip_local]),
            size=repr(0.5 * diameter),
            rgba=_stage_rgba(bar.stage),
        )
        if kind == "closure":
            ET.SubElement(el, "site", name=f"{bar.name}.end", pos=_fmt(tip_local))
            connects.append((f"{bar.name}.end", b))

    # ---- contact: off by default; when asked, not between bars that share a node
    if options.contact:
        contact = ET.SubElement(root, "contact")
        touching: dict[str, set[str]] = {}
        for bar in topology.bars:
            for end in bar.ends:
                touching.setdefault(end, set()).add(bar.name)
        pairs = set()
        for group in touching.values():
            for x in group:
                for y in group:
                    if x < y:
                        pairs.add((x, y))
        for x, y in sorted(pairs):
            ET.SubElement(contact, "exclude", body1=x, body2=y)

    # ---- closure constraints
    if connects:
        eq = ET.SubElement(root, "equality")
        for s1, s2 in connects:
            ET.SubElement(eq, "connect", site1=s1, site2=s2, solref=solref, solimp=solimp)

    # ---- cables
    tendon = ET.SubElement(root, "tendon")
    frictionloss: dict[str, float] = {}
    friction_words: list[str] = []
    for cable in topology.cables:
        if not cable.has_friction:
            continue
        if cable.closed:
            notes.append(
                f"cable {cable.name}: friction at its pulleys left out (no frictionloss): a "
                "closed route has no end to feed wire, so its wire cannot slide one way over "
                "every contact and a change of its length is a redistribution among its "
                "segments, which a tendon's frictionloss does not describe"
            )
            continue
        tension = _posture_tension(cable, nodes, tensions)
        if tension is None:
            notes.append(
                f"cable {cable.name}: friction at its pulleys left out (no frictionloss): "
                "the posture's tension of a held length was not given"
            )
            continue
        loss, parts = tendon_frictionloss(cable, nodes, tension)
        frictionloss[cable.name] = loss
        friction_words.append(
            f"{cable.name} ({cable.friction.words()}, {len(parts)} "
            + ("contact" if len(parts) == 1 else "contacts")
            + ", wrap "
            + ", ".join(f"{node} {theta:.4g} rad" for node, theta, _ in parts)
            + f"): frictionloss {loss:.6g} N at {tension:.6g} N"
        )
    if frictionloss:
        tendon.append(
            ET.Comment(
                " friction at the pulleys: each tendon's frictionloss is the sum of its "
                "contacts' band half-widths at the exported posture and tension: "
                + "; ".join(friction_words)
                + ". "
                + FRICTION_LIMITS
                + " (docs/dynamics.md) "
            )
        )
        notes.append(
            "friction at the pulleys as tendon frictionloss (the sum of each cable's contacts' "
            "band half-widths at this posture): " + "; ".join(friction_words)
        )
        notes.append(FRICTION_LIMITS)
    for cable in topology.cables:
        cm = cables[cable.name]
        attrs = {"name": cable.name, "width": repr(options.wire_width_m)}
        attrs["rgba"] = WIRE_RGBA.get(cable.kind, OTHER_WIRE_RGBA)
        if cable.name in frictionloss:
            attrs["frictionloss"] = repr(frictionloss[cable.name])
        if cm.kind == "spring":
            attrs["stiffness"] = repr(cm.stiffness)
            attrs["springlength"] = f"0 {cm.rest_length!r}"
        elif cm.kind == "inextensible":
            attrs.update(
                limited="true",
                range=f"0 {cm.rest_length!r}",
                solreflimit=solref,
                solimplimit=solimp,
            )
        sp = ET.SubElement(tendon, "spatial", **attrs)
        for n in _route(cable):
            ET.SubElement(sp, "site", site=n)

    actuator = ET.SubElement(root, "actuator")
    names: list[str] = []
    ctrl: list[float] = []
    for cable in topology.cables:
        cm = cables[cable.name]
        if cm.kind == "motor":
            ET.SubElement(
                actuator,
                "motor",
                name=cable.name,
                tendon=cable.name,
                gear="-1",  # a positive tendon force lengthens it: gear -1 makes ctrl a tension
                ctrlrange=f"0 {MOTOR_CTRL_MAX_N!r}",
            )
        elif cm.kind in ("servo", "spring_actuator"):
            extra = {"dampratio": repr(options.servo_dampratio)} if cm.kind == "servo" else {}
            ET.SubElement(
                actuator,
                "position",
                name=cable.name,
                tendon=cable.name,
                kp=repr(cm.stiffness),
                forcerange=f"{-SERVO_FORCE_MAX_N!r} 0",  # pulls only: slack below the control
                **extra,
            )
        else:
            continue
        names.append(cable.name)
        ctrl.append(cm.ctrl)
    if not names:
        root.remove(actuator)
    keyframe = ET.SubElement(root, "keyframe")
    key = ET.SubElement(keyframe, "key", name="equilibrium")
    if ctrl:
        key.set("ctrl", _fmt(ctrl))
    text = [
        f"prismgen topology {topology.name}",
        f"source {topology.source_path or '-'} sha256 {topology.source_sha256 or '-'}",
        "qpos0 is the exported posture; keyframe 0 (equilibrium) adds the controls "
        "(a servo's: its held length less T / kp)",
        "controls: " + ", ".join(f"{n} ({cables[n].kind})" for n in names),
    ]
    if comment:
        text.insert(1, comment)
    custom = ET.SubElement(root, "custom")
    ET.SubElement(custom, "text", name="prismgen", data="; ".join(text + notes))
    ET.indent(root)
    xml = "<!-- generated by prismgen: docs/dynamics.md -->\n" + ET.tostring(
        root, encoding="unicode"
    )
    return MjcfModel(xml + "\n", topology, options, cables, names, notes, frictionloss)


def _route(cable: Cable) -> list[str]:
    route = list(cable.route)
    return route + [route[0]] if cable.closed else route


def _stage_rgba(stage: int) -> str:

    r, g, b = stage_colour(stage)
    return f"{r / 255:.3f} {g / 255:.3f} {b / 255:.3f} 1"


def _plate_geom(el: ET.Element, body: Body, options: MjcfOptions) -> None:
    """A thin disc through the body's nodes, for drawing (no mass, no contact)."""
    pts = np.array(list(body.nodes.values()), dtype=float)
    if len(pts) < 3:
        return
    centre = pts.mean(0)
    radius = float(np.max(np.linalg.norm(pts - centre, axis=1)))
    if radius <= 0:
        return
    ET.SubElement(
        el,
        "geom",
        name=f"{body.name}.disc",
        type="cylinder",
        pos=_fmt(centre),
        size=f"{radius!r} 0.005",
        rgba="0.67 0.67 0.69 0.6",
        contype="0",
        conaffinity="0",
        mass="0",
    )


def servo_springs(
    topology: Topology,
    options: MjcfOptions | None = None,
    lengths: Mapping[str, float] | None = None,
    tensions: Mapping[str, float] | None = None,
) -> Topology:
    """The topology whose prismgen statics are exactly the MuJoCo model's: every servo-held
    length becomes a spring of the servo's stiffness whose rest length is the servo's
    control: the held length (or `lengths[cable]`, a commanded one) less the stretch the
    model's controls compensate, T / kp at `tensions` (none without): a servo of stiffness
    kp with control c is such a spring, pulling kp (L - c)."""
    out = topology
    for cm in cable_models(topology, options or MjcfOptions(), tensions).values():
        if cm.kind == "servo":
            rest = cm.ctrl if lengths is None else float(lengths[cm.name]) - cm.stretch_m
            cable = topology.cable(cm.name)
            out = out.replace_cable(
                dataclasses.replace(
                    cable, law="spring", stiffness_n_per_m=cm.stiffness, rest_length_m=rest
                )
            )
    return out


def model_equilibrium(robot, topology: Topology, options: MjcfOptions | None = None):
    """(prismgen's equilibrium of `topology`, the MuJoCo model's equilibrium): one result
    twice. The model exported in it (`robot_mjcf`) compensates its servos' stiffness (a
    servo's control is the held length less T / kp), so its equilibrium is prismgen's, the
    lengths held exactly; `servo_springs(topology, options, tensions=...)` is its statics.
    """
    held = robot.solve(topology=topology)
    return held, held


def robot_mjcf(
    robot, result, options: MjcfOptions | None = None, topology: Topology | None = None
) -> MjcfModel:
    """The MJCF model of `robot` (the effective `topology`: the --set laws and values,
    default the robot's) standing in the posture of the prismgen `result`, its servos'
    controls compensated for their stiffness at the result's tensions (ctrl = L - T / kp)."""
    topo = topology or robot.topology
    note = (
        "posture: prismgen's equilibrium of this model"
        if result.converged
        else f"posture: a prismgen solve that did NOT converge ({result.reason})"
    )
    tensions = {name: c.tension_n for name, c in result.cables.items()}
    return build_mjcf(
        topo, result.nodes, result.coordinates, options, comment=note, tensions=tensions
    )


def export_mjcf(
    robot, overrides: Mapping[str, object] | None, path, options: MjcfOptions | None = None
):
    """Solve `robot` with `overrides` and write its MJCF model to `path` (checked first).

    Returns (the path written, the prismgen result whose posture the model stands in, the
    model). The written file is compiled by MuJoCo before it replaces `path`.
    """

    out = check_output_path(path, "-o")
    require_mujoco()
    robot, rest = robot.with_geometry(overrides)
    topo = robot.effective_topology(rest)
    _, result = model_equilibrium(robot, topo, options)
    model = robot_mjcf(robot, result, options, topology=topo)
    model.compile()  # refuse to write a file MuJoCo would not load
    atomic_write_text(out, model.xml, "-o")
    return out, result, model


def run_export_mjcf(args, overrides: Mapping[str, object]) -> int:
    """`prismgen export FILE --format mjcf -o robot.xml` (called by prismgen.cli.commands.viz
    with the --set and --friction overrides)."""

    if getattr(args, "motion", None):
        raise MjcfError("--format mjcf exports one posture (the equilibrium), not --motion frames")
    units = getattr(args, "units", None)
    if units not in (None, "m"):
        raise MjcfError(f"--format mjcf is in metres (MuJoCo's SI units), not --units {units}")
    robot = Robot.load(args.file, actuation=getattr(args, "actuation", "file"))
    out, result, model = export_mjcf(robot, overrides, args.output)
    print(out)
    for note in model.notes:  # friction at the pulleys: what the model holds of it, and not
        if "friction" in note:
            print(f"prismgen: note: {note}", file=sys.stderr)
    if not result.converged:
        print(
            f"prismgen: warning: the solve did not converge ({result.reason}); the model "
            "stands in a posture that is not an equilibrium",
            file=sys.stderr,
        )
        return EXIT_NOT_CONVERGED
    return EXIT_OK
