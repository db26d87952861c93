"""Load, validate and dump topology YAML files (format: docs/topology-format.md).

Every problem is reported as a `TopologyError` naming the file, line, column and the
field path (e.g. ``cables.a1.route[2]``). The file is read and composed by the schema layer
(`prismgen.model.schema.read_text` and `compose_yaml`: the one size limit of user files,
marks kept, aliases and deep nesting refused); this module rejects tags other than the
plain YAML core types and validates the node tree.
"""

from __future__ import annotations

import hashlib
import logging
import math
import os
import re
from dataclasses import dataclass, replace
from typing import Any

import networkx as nx
import yaml

from prismgen.errors import TopologyError
from prismgen.model.friction import (
    FRICTION_KEYS,
    FRICTION_MODELS,
    MU_MAX,
    Friction,
    friction_problem,
)
from prismgen.model.overrides import ACTUATIONS
from prismgen.model.quantities import INPUT_BOUNDS, LAW_FIELDS
from prismgen.model.rotations import rotation_xyz
from prismgen.model.schema import check_size, compose_yaml, read_text, suggestion
from prismgen.model.topology import (
    CABLE_QUANTITIES,
    DEFAULT_BAR_DIAMETER_M,
    LAWS,
    Bar,
    Body,
    Cable,
    Topology,
)

log = logging.getLogger(__name__)

NAME_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
MAX_NAME_CHARS = 100  # a topology's, body's, bar's, cable's or node's name
POSITION_TOL_M = 1e-9

TOP_KEYS = (
    "name",
    "metadata",
    "gravity",
    "node_masses",
    "bodies",
    "bars",
    "cables",
    "inputs",
    "initial_guess",
    "formulation",
    "bar_diameter_m",
    "actuation",
    "defaults",
)
DEFAULTS_KEYS = ("friction",)
BODY_KEYS = ("kind", "nodes", "mass", "com", "position", "euler_xyz")
BAR_KEYS = ("ends", "length", "mass", "joints", "zero_direction", "stage", "diameter")
CABLE_KEYS = (
    "route", "closed", "law", "tension", "stiffness", "rest_length", "length", "kind", "friction",
)  # fmt: skip
GUESS_KEYS = ("coordinates", "nodes")
JOINTS = ("universal", "ball", "free")
DEFAULT_GRAVITY = (0.0, 0.0, -9.80665)

_YAML = "tag:yaml.org,2002:"
_ALLOWED_TAGS = {_YAML + t for t in ("str", "int", "float", "bool", "null", "seq", "map")}


# ---------------------------------------------------------------------------
# Errors at a YAML node
# ---------------------------------------------------------------------------
def _error(message: str, path: str, mark: Any = None, field: str | None = None) -> TopologyError:
    line = column = None
    if mark is not None:
        line, column = mark.line + 1, mark.column + 1
    return TopologyError(message, path, line, column, field)


# ---------------------------------------------------------------------------
# Typed field readers over yaml nodes
# ---------------------------------------------------------------------------
_CONSTRUCTOR = yaml.constructor.SafeConstructor()


@dataclass
class _Entry:
    key: yaml.ScalarNode
    value: yaml.Node


class _Reader:
    def __init__(self, path: str) -> None:
        self.path = path

    def err(self, message: str, node: yaml.Node | None, field: str | None) -> TopologyError:
        mark = node.start_mark if node is not None else None
        return _error(message, self.path, mark, field or None)

    # -- structure --------------------------------------------------------
    def check_tag(self, node: yaml.Node, field: str) -> None:
        if node.tag not in _ALLOWED_TAGS:
            if node.tag == _YAML + "timestamp":
                raise self.err("a date/time is not allowed here (quote it for text)", node, field)
            raise self.err(
                f"YAML tag {node.tag!r} is not allowed; use plain strings, numbers, lists and "
                "mappings",
                node,
                field,
            )

    def mapping(self, node: yaml.Node, field: str, what: str = "a mapping") -> dict[str, _Entry]:
        self.check_tag(node, field)
        if not isinstance(node, yaml.MappingNode):
            raise self.err(f"expected {what}, got {self.describe(node)}", node, field)
        out: dict[str, _Entry] = {}
        for key, value in node.value:
            sub = f"{field}.{key.value}" if field and isinstance(key, yaml.ScalarNode) else field
            if not isinstance(key, yaml.ScalarNode):
                raise self.err("mapping keys must be plain names", key, field)
            if key.tag == _YAML + "merge":
                raise self.err("merge keys (<<) are not allowed", key, field)
            self.check_tag(key, sub)
            name = str(key.value)
            if name in out:
                first = out[name].key.start_mark.line + 1
                raise self.err(f"duplicate key {name!r} (first given on line {first})", key, sub)
            out[name] = _Entry(key, value)
        return out

    def keys(
        self,
        entries: dict[str, _Entry],
        allowed: tuple[str, ...],
        required: tuple[str, ...],
        field: str,
        node: yaml.Node,
    ) -> None:
        for name, entry in entries.items():
            if name not in allowed:
                hint = suggestion(name, allowed)
                extra = f"; did you mean {hint!r}?" if hint else ""
                known = ", ".join(allowed)
                raise self.err(
                    f"unknown key {name!r}{extra} (allowed: {known})", entry.key, _join(field, name)
                )
        for name in required:
            if name not in entries:
                where = f" in {field}" if field else ""
                raise self.err(f"missing required field {name!r}{where}", node, _join(field, name))

    def seq(self, node: yaml.Node, field: str, what: str = "a list") -> list[yaml.Node]:
        self.check_tag(node, field)
        if not isinstance(node, yaml.SequenceNode):
            raise self.err(f"expected {what}, got {self.describe(node)}", node, field)
        return list(node.value)

    def is_null(self, node: yaml.Node) -> bool:
        return isinstance(node, yaml.ScalarNode) and node.tag == _YAML + "null"

    def describe(self, node: yaml.Node) -> str:
        if isinstance(node, yaml.MappingNode):
            return "a mapping"
        if isinstance(node, yaml.SequenceNode):
            return "a list"
        kind = node.tag.rsplit(":", 1)[-1]
        kind = {
            "str": "text",
            "null": "nothing (null)",
            "int": "an integer",
            "float": "a number",
        }.get(kind, kind)
        value = node.value if len(node.value) <= 40 else node.value[:37] + "..."
        return f"{kind} {value!r}" if kind != "nothing (null)" else kind

    # -- scalars ------------------------------------------------------------
    def scalar(self, node: yaml.Node, field: str, what: str) -> yaml.ScalarNode:
        self.check_tag(node, field)
        if not isinstance(node, yaml.ScalarNode):
            raise self.err(f"expected {what}, got {self.describe(node)}", node, field)
        return node

    def name(self, node: yaml.Node, field: str, what: str = "a name") -> str:
        node = self.scalar(node, field, what)
        value = str(node.value)
        if len(value) > MAX_NAME_CHARS:
            raise self.err(
                f"a name of {len(value)} characters ({value[:24]!r}...): at most "
                f"{MAX_NAME_CHARS} (names become file names and column headers)",
                node,
                field,
            )
        if not NAME_RE.match(value):
            raise self.err(
                f"{value!r} is not a valid name (letters, digits and '_', not starting with a "
                "digit)",
                node,
                field,
            )
        return value

    def text(self, node: yaml.Node, field: str) -> str:
        node = self.scalar(node, field, "text")
        if node.tag != _YAML + "str":
            raise self.err(f"expected text, got {self.describe(node)} (quote it)", node, field)
        return str(node.value)

    def choice(self, node: yaml.Node, field: str, options: tuple[str, ...]) -> str:
        node = self.scalar(node, field, "one of " + "|".join(options))
        value = str(node.value)
        if value not in options:
            raise self.err(
                f"{value!r} is not one of {', '.join(options)}{_suggest(value, options)}",
                node,
                field,
            )
        return value

    def boolean(self, node: yaml.Node, field: str) -> bool:
        node = self.scalar(node, field, "true or false")
        if node.tag != _YAML + "bool":
            raise self.err(f"expected true or false, got {self.describe(node)}", node, field)
        return bool(_CONSTRUCTOR.construct_yaml_bool(node))

    def integer(self, node: yaml.Node, field: str, minimum: int | None = None) -> int:
        node = self.scalar(node, field, "an integer")
        if node.tag != _YAML + "int":
            raise self.err(f"expected an integer, got {self.describe(node)}", node, field)
        try:
            value = int(_CONSTRUCTOR.construct_yaml_int(node))
        except ValueError:
            raise self.err("integer too large", node, field) from None
        if minimum is not None and value < minimum:
            raise self.err(f"must be >= {minimum}, got {value}", node, field)
        return value

    def number(
        self,
        node: yaml.Node,
        field: str,
        unit: str = "",
        positive: bool = False,
        nonnegative: bool = False,
    ) -> float:
        node = self.scalar(node, field, "a number")
        value: float | None = None
        try:
            if node.tag == _YAML + "int":
                value = float(_CONSTRUCTOR.construct_yaml_int(node))
            elif node.tag == _YAML + "float":
                value = float(_CONSTRUCTOR.construct_yaml_float(node))
            elif node.tag == _YAML + "str" and node.style is None:
                # YAML 1.1 reads 1e-3 (no dot) as text; accept it as the number it looks like.
                value = float(node.value.replace("_", ""))
        except (ValueError, OverflowError):
            value = None
        if value is None:
            raise self.err(f"expected a number, got {self.describe(node)}", node, field)
        if not math.isfinite(value):
            raise self.err(f"must be a finite number, got {node.value}", node, field)
        suffix = f" {unit}" if unit else ""
        if positive and value <= 0:
            raise self.err(f"must be > 0{suffix}, got {node.value}", node, field)
        if nonnegative and value < 0:
            raise self.err(f"must be >= 0{suffix}, got {node.value}", node, field)
        return value

    def vec3(self, node: yaml.Node, field: str) -> tuple[float, float, float]:
        items = self.seq(node, field, "a list [x, y, z]")
        if len(items) != 3:
            raise self.err(f"expected 3 numbers [x, y, z], got {len(items)}", node, field)
        x, y, z = (self.number(item, f"{field}[{i}]") for i, item in enumerate(items))
        return (x, y, z)


def _join(field: str, name: str) -> str:
    return f"{field}.{name}" if field else name


# ---------------------------------------------------------------------------
# Parsed document (with the yaml nodes kept for error marks)
# ---------------------------------------------------------------------------
@dataclass
class _Parsed:
    root: yaml.Node
    name: str
    metadata: dict[str, str]
    gravity: tuple[float, float, float]
    default_node_mass: float
    node_masses: dict[str, tuple[float, yaml.Node]]
    bodies: list[tuple[Body, _Entry, dict[str, yaml.Node]]]
    bars: list[tuple[Bar, _Entry, tuple[yaml.Node, yaml.Node], tuple[str, str]]]
    cables: list[tuple[Cable, _Entry, list[yaml.Node]]]
    inputs: list[tuple[str, yaml.Node]]
    guess_coords: dict[str, tuple[float, yaml.Node]]
    guess_nodes: dict[str, tuple[tuple[float, float, float], yaml.Node]]
    formulation: str
    bar_diameter_m: float
    actuation: str | dict[str, tuple[str, yaml.Node, yaml.Node]] = "tension"
    default_friction: Friction | None = None


def _has_key(node: yaml.Node, key: str) -> bool:
    return isinstance(node, yaml.MappingNode) and any(k.value == key for k, _ in node.value)


def _parse_friction(node: yaml.Node, field: str, r: _Reader) -> Friction | None:
    """A friction model mapping ({model: capstan, mu: 0.15}; bearing adds pulley_radius_m
    and bore_radius_m), or null / `none` for frictionless pulleys."""
    if r.is_null(node) or (isinstance(node, yaml.ScalarNode) and node.value == "none"):
        return None
    m = r.mapping(node, field, "a friction mapping ({model: capstan, mu: 0.15}) or none")
    r.keys(m, FRICTION_KEYS, ("model", "mu"), field, node)
    model = r.choice(m["model"].value, f"{field}.model", FRICTION_MODELS)
    mu = r.number(m["mu"].value, f"{field}.mu", nonnegative=True)
    if mu > MU_MAX:
        raise r.err(f"must be <= {MU_MAX:g}, got {mu:g}", m["mu"].value, f"{field}.mu")
    radii: dict[str, float] = {}
    for key in ("pulley_radius_m", "bore_radius_m"):
        if key in m:
            if model != "bearing":
                raise r.err(
                    f"{key} is for model bearing, not {model}", m[key].key, f"{field}.{key}"
                )
            radii[key] = r.number(m[key].value, f"{field}.{key}", "m", positive=True)
    problem = friction_problem(model, mu, radii.get("pulley_radius_m"), radii.get("bore_radius_m"))
    if problem:
        raise r.err(problem, node, field)
    return Friction(model, mu, radii.get("pulley_radius_m"), radii.get("bore_radius_m"))


def _parse(root: yaml.Node, r: _Reader) -> _Parsed:
    top = r.mapping(root, "", "a mapping at the top level (name:, bodies:, bars:, cables:, ...)")
    r.keys(top, TOP_KEYS, ("name", "bodies"), "", root)

    def optional(key: str) -> yaml.Node | None:
        entry = top.get(key)
        if entry is None or r.is_null(entry.value):
            return None
        return entry.value

    name = r.name(top["name"].value, "name", "the topology's name")

    metadata: dict[str, str] = {}
    if (node := optional("metadata")) is not None:
        for key, entry in r.mapping(node, "metadata").items():
            metadata[key] = r.text(entry.value, f"metadata.{key}")

    gravity = DEFAULT_GRAVITY
    if "gravity" in top:
        gravity = r.vec3(top["gravity"].value, "gravity")

    default_mass = 0.0
    node_masses: dict[str, tuple[float, yaml.Node]] = {}
    if (node := optional("node_masses")) is not None:
        for key, entry in r.mapping(node, "node_masses").items():
            field = f"node_masses.{key}"
            value = r.number(entry.value, field, "kg", nonnegative=True)
            if key == "default":
                default_mass = value
            else:
                r.name(entry.key, field, "a node name")
                node_masses[key] = (value, entry.key)

    bodies = []
    bodies_node = top["bodies"].value
    body_map = r.mapping(bodies_node, "bodies", "a mapping of body name -> body")
    if not body_map:
        raise r.err("at least one body (the fixed base) is required", bodies_node, "bodies")
    for bname, entry in body_map.items():
        bodies.append(_parse_body(bname, entry, r))

    bars = []
    if (node := optional("bars")) is not None:
        for bname, entry in r.mapping(node, "bars", "a mapping of bar name -> bar").items():
            bars.append(_parse_bar(bname, entry, r))

    cables = []
    if (node := optional("cables")) is not None:
        for cname, entry in r.mapping(node, "cables", "a mapping of cable name -> cable").items():
            cables.append(_parse_cable(cname, entry, r))

    inputs = []
    if (node := optional("inputs")) is not None:
        for i, item in enumerate(r.seq(node, "inputs", "a list of 'cable.quantity'")):
            text = r.text(item, f"inputs[{i}]")
            inputs.append((text, item))

    coords: dict[str, tuple[float, yaml.Node]] = {}
    guess_nodes: dict[str, tuple[tuple[float, float, float], yaml.Node]] = {}
    if (node := optional("initial_guess")) is not None:
        guess = r.mapping(node, "initial_guess")
        r.keys(guess, GUESS_KEYS, (), "initial_guess", node)
        if "coordinates" in guess and not r.is_null(guess["coordinates"].value):
            for key, entry in r.mapping(
                guess["coordinates"].value, "initial_guess.coordinates"
            ).items():
                field = f"initial_guess.coordinates.{key}"
                coords[key] = (r.number(entry.value, field), entry.key)
        if "nodes" in guess and not r.is_null(guess["nodes"].value):
            for key, entry in r.mapping(guess["nodes"].value, "initial_guess.nodes").items():
                field = f"initial_guess.nodes.{key}"
                guess_nodes[key] = (r.vec3(entry.value, field), entry.key)

    formulation = "general"
    if "formulation" in top:
        formulation = r.name(top["formulation"].value, "formulation", "a formulation name")

    bar_diameter = DEFAULT_BAR_DIAMETER_M
    if (node := optional("bar_diameter_m")) is not None:
        bar_diameter = r.number(node, "bar_diameter_m", "m", positive=True)

    actuation: str | dict[str, tuple[str, yaml.Node, yaml.Node]] = "tension"
    if (node := optional("actuation")) is not None:
        if isinstance(node, yaml.MappingNode):
            actuation = {}
            for cname, entry in r.mapping(node, "actuation", "cable: law entries").items():
                law = r.choice(entry.value, f"actuation.{cname}", LAWS)
                actuation[cname] = (law, entry.key, entry.value)
        else:
            actuation = r.choice(node, "actuation", ACTUATIONS)

    default_friction = None
    if (node := optional("defaults")) is not None:
        defaults = r.mapping(node, "defaults")
        r.keys(defaults, DEFAULTS_KEYS, (), "defaults", node)
        if "friction" in defaults:
            default_friction = _parse_friction(defaults["friction"].value, "defaults.friction", r)
    if default_friction is not None:  # every cable that does not say otherwise
        cables = [
            (c if _has_key(e.value, "friction") else replace(c, friction=default_friction), e, i)
            for c, e, i in cables
        ]

    return _Parsed(
        root, name, metadata, gravity, default_mass, node_masses, bodies, bars, cables, inputs,
        coords, guess_nodes, formulation, bar_diameter, actuation, default_friction,
    )  # fmt: skip


def _parse_body(bname: str, entry: _Entry, r: _Reader) -> tuple[Body, _Entry, dict[str, yaml.Node]]:
    field = f"bodies.{bname}"
    r.name(entry.key, field, "a body name")
    m = r.mapping(entry.value, field, "a body mapping (kind:, nodes:, ...)")
    r.keys(m, BODY_KEYS, ("kind", "nodes"), field, entry.value)
    kind = r.choice(m["kind"].value, f"{field}.kind", ("fixed", "free"))
    only = {"mass": "free", "com": "free", "position": "fixed", "euler_xyz": "fixed"}
    for key, needed in only.items():
        if key in m and kind != needed:
            raise r.err(
                f"{key!r} is only for {needed} bodies (this body is {kind})",
                m[key].key,
                f"{field}.{key}",
            )
    nodes_field = f"{field}.nodes"
    nodes_map = r.mapping(m["nodes"].value, nodes_field, "a mapping of node name -> [x, y, z]")
    if not nodes_map:
        raise r.err("a body needs at least one node", m["nodes"].value, nodes_field)
    nodes = {}
    marks = {}
    for nname, nentry in nodes_map.items():
        nfield = f"{nodes_field}.{nname}"
        r.name(nentry.key, nfield, "a node name")
        nodes[nname] = r.vec3(nentry.value, nfield)
        marks[nname] = nentry.key
    kwargs: dict[str, Any] = {}
    if "mass" in m:
        kwargs["mass_kg"] = r.number(m["mass"].value, f"{field}.mass", "kg", nonnegative=True)
    for key, attr in (("com", "com"), ("position", "position"), ("euler_xyz", "euler_xyz")):
        if key in m:
            kwargs[attr] = r.vec3(m[key].value, f"{field}.{key}")
    return Body(name=bname, kind=kind, nodes=nodes, **kwargs), entry, marks  # type: ignore[arg-type]


def _parse_bar(bname: str, entry: _Entry, r: _Reader):  # noqa: ANN202
    field = f"bars.{bname}"
    r.name(entry.key, field, "a bar name")
    m = r.mapping(entry.value, field, "a bar mapping (ends:, length:, ...)")
    r.keys(m, BAR_KEYS, ("ends", "length"), field, entry.value)
    ends_nodes = r.seq(m["ends"].value, f"{field}.ends", "a list [first, second]")
    if len(ends_nodes) != 2:
        raise r.err(
            f"expected 2 end nodes, got {len(ends_nodes)}", m["ends"].value, f"{field}.ends"
        )
    ends = [r.name(n, f"{field}.ends[{i}]", "a node name") for i, n in enumerate(ends_nodes)]
    ends_fields = [f"{field}.ends[0]", f"{field}.ends[1]"]
    length = r.number(m["length"].value, f"{field}.length", "m", positive=True)
    mass = 0.0
    if "mass" in m:
        mass = r.number(m["mass"].value, f"{field}.mass", "kg", nonnegative=True)
    joints = ["universal", "free"]
    if "joints" in m:
        jnodes = r.seq(
            m["joints"].value, f"{field}.joints", "a list of two of universal, ball, free"
        )
        if len(jnodes) != 2:
            raise r.err(
                f"expected 2 joints, got {len(jnodes)}", m["joints"].value, f"{field}.joints"
            )
        joints = [r.choice(n, f"{field}.joints[{i}]", JOINTS) for i, n in enumerate(jnodes)]
    zero = "up"
    if "zero_direction" in m:
        zero = r.choice(m["zero_direction"].value, f"{field}.zero_direction", ("up", "down"))
    stage = 1
    if "stage" in m:
        stage = r.integer(m["stage"].value, f"{field}.stage", minimum=1)
    diameter = None
    if "diameter" in m:
        diameter = r.number(m["diameter"].value, f"{field}.diameter", "m", positive=True)
    if joints[0] == "free" and joints[1] != "free":  # normalise: the held end comes first
        ends.reverse()
        ends_nodes.reverse()
        ends_fields.reverse()
        joints.reverse()
    bar = Bar(
        name=bname,
        ends=(ends[0], ends[1]),
        length_m=length,
        mass_kg=mass,
        joints=(joints[0], joints[1]),
        zero_direction=zero,  # type: ignore[arg-type]
        stage=stage,
        diameter_m=diameter,
    )
    return bar, entry, (ends_nodes[0], ends_nodes[1]), (ends_fields[0], ends_fields[1])


def _parse_cable(cname: str, entry: _Entry, r: _Reader):  # noqa: ANN202
    field = f"cables.{cname}"
    r.name(entry.key, field, "a cable name")
    m = r.mapping(entry.value, field, "a cable mapping (route:, law:, ...)")
    r.keys(m, CABLE_KEYS, ("route", "law"), field, entry.value)
    rnode = m["route"].value
    items = r.seq(rnode, f"{field}.route", "a list of node names")
    route = [r.name(n, f"{field}.route[{i}]", "a node name") for i, n in enumerate(items)]
    closed = r.boolean(m["closed"].value, f"{field}.closed") if "closed" in m else False
    if len(route) < 2:
        raise r.err(f"a route needs at least two nodes, got {len(route)}", rnode, f"{field}.route")
    for i in range(1, len(route)):
        if route[i] == route[i - 1]:
            raise r.err(
                f"node {route[i]!r} repeated back to back in the route",
                items[i],
                f"{field}.route[{i}]",
            )
    if closed:
        if len(route) < 3:
            raise r.err(
                f"a closed route needs at least three nodes, got {len(route)}",
                rnode,
                f"{field}.route",
            )
        if route[0] == route[-1]:
            raise r.err(
                f"closed route ends on its first node {route[0]!r}; a closed route returns to "
                "its first node by itself, do not repeat it",
                items[-1],
                f"{field}.route[{len(route) - 1}]",
            )
    law = r.choice(m["law"].value, f"{field}.law", LAWS)
    values: dict[str, float] = {}
    for key in CABLE_QUANTITIES:
        if key in m:
            bound = INPUT_BOUNDS[key]  # the sign rule; files are not held to the --set highs
            values[key] = r.number(
                m[key].value,
                f"{field}.{key}",
                bound.unit,
                positive=bound.low_open,
                nonnegative=not bound.low_open,
            )
    for key in LAW_FIELDS[law]:
        if key not in values:
            raise r.err(
                f"missing {key!r}: law {law} needs {' and '.join(LAW_FIELDS[law])}",
                entry.value,
                f"{field}.{key}",
            )
    kind = r.text(m["kind"].value, f"{field}.kind") if "kind" in m else "cable"
    friction = (
        _parse_friction(m["friction"].value, f"{field}.friction", r) if "friction" in m else None
    )
    cable = Cable(
        name=cname,
        route=tuple(route),
        law=law,  # type: ignore[arg-type]
        closed=closed,
        tension_n=values.get("tension"),
        stiffness_n_per_m=values.get("stiffness"),
        rest_length_m=values.get("rest_length"),
        length_m=values.get("length"),
        kind=kind,
        friction=friction,
    )
    return cable, entry, items


# ---------------------------------------------------------------------------
# Cross-reference and structural checks
# ---------------------------------------------------------------------------
def _world(body: Body, p: tuple[float, float, float]) -> tuple[float, ...]:
    rot = rotation_xyz(body.euler_xyz)
    return tuple(body.position[i] + sum(rot[i][k] * p[k] for k in range(3)) for i in range(3))


def _same_place(bodies: dict[str, Body], owner: dict[str, str], a: str, b: str) -> bool:
    """True if nodes a and b are known to sit at the same place (same body or both fixed)."""
    if a not in owner or b not in owner:
        return False
    ba, bb = bodies[owner[a]], bodies[owner[b]]
    if ba.name == bb.name:
        pa, pb = ba.nodes[a], bb.nodes[b]
    elif ba.kind == "fixed" and bb.kind == "fixed":
        pa, pb = _world(ba, ba.nodes[a]), _world(bb, bb.nodes[b])
    else:
        return False
    return math.dist(pa, pb) <= POSITION_TOL_M


def _check(p: _Parsed, r: _Reader) -> Topology:  # noqa: C901 - one linear list of checks
    names: dict[str, tuple[str, yaml.Node]] = {}

    def claim(name: str, what: str, node: yaml.Node, field: str) -> None:
        if name in names:
            other, onode = names[name]
            raise r.err(
                f"name {name!r} is already used by {other} (line {onode.start_mark.line + 1}); "
                "bodies, nodes, bars and cables share one namespace",
                node,
                field,
            )
        names[name] = (what, node)

    bodies = {b.name: b for b, _, _ in p.bodies}
    owner: dict[str, str] = {}
    for body, entry, _marks in p.bodies:
        claim(body.name, f"body {body.name!r}", entry.key, f"bodies.{body.name}")
    for body, _entry, marks in p.bodies:
        for node_name, knode in marks.items():
            field = f"bodies.{body.name}.nodes.{node_name}"
            if node_name == "default":
                raise r.err("'default' is reserved (node_masses.default)", knode, field)
            claim(node_name, f"node {node_name!r} of body {body.name!r}", knode, field)
            owner[node_name] = body.name
    if not any(b.kind == "fixed" for b in bodies.values()):
        raise r.err(
            "no body has kind: fixed; the structure needs a fixed base",
            p.bodies[0][1].key,
            "bodies",
        )
    for bar, entry, _, _ in p.bars:
        claim(bar.name, f"bar {bar.name!r}", entry.key, f"bars.{bar.name}")
    for cable, entry, _ in p.cables:
        claim(cable.name, f"cable {cable.name!r}", entry.key, f"cables.{cable.name}")

    # Free ends: owned by exactly one bar, never a body node.
    tip_of: dict[str, str] = {}
    for bar, _entry, end_nodes, end_fields in p.bars:
        if bar.ends[0] == bar.ends[1]:
            raise r.err(
                f"bar ends coincide: both ends are node {bar.ends[0]!r}",
                end_nodes[1],
                end_fields[1],
            )
        for end, joint, enode, efield in zip(
            bar.ends, bar.joints, end_nodes, end_fields, strict=True
        ):
            if joint != "free":
                continue
            if end in owner:
                raise r.err(
                    f"free end {end!r} is a node of body {owner[end]!r}; a free end belongs to "
                    "its bar (use joints [universal, ...] to hold a bar on a body node)",
                    enode,
                    efield,
                )
            if end in tip_of:
                raise r.err(
                    f"node {end!r} is already the free end of bar {tip_of[end]!r}; no two bars "
                    "can own one node (make this end 'universal' to join the bars)",
                    enode,
                    efield,
                )
            if end in names:
                claim(end, "", enode, efield)  # raises: collides with an element name
            tip_of[end] = bar.name
            names[end] = (f"node {end!r} (free end of bar {bar.name!r})", enode)

    known_nodes = set(owner) | set(tip_of)
    for bar, _entry, end_nodes, end_fields in p.bars:
        for end, joint, enode, efield in zip(
            bar.ends, bar.joints, end_nodes, end_fields, strict=True
        ):
            if joint == "free":
                continue
            if "free" not in bar.joints and end not in owner:
                raise r.err(
                    f"{end!r} is not a body node; a bar held at both ends closes a loop "
                    "between two body nodes",
                    enode,
                    efield,
                )
            if end not in owner and end not in tip_of:
                raise r.err(
                    f"{joint} end {end!r} is neither a body node nor the free end of another "
                    f"bar{_suggest(end, known_nodes)}",
                    enode,
                    efield,
                )
        if _same_place(bodies, owner, bar.ends[0], bar.ends[1]):
            raise r.err(
                f"bar ends coincide: nodes {bar.ends[0]!r} and {bar.ends[1]!r} are at the same "
                "position",
                end_nodes[1],
                end_fields[1],
            )

    # Chains of bars rooted on bar tips must end on a body (or a free bar).
    chain = nx.DiGraph()
    for bar, _, _, _ in p.bars:
        if bar.joints[0] != "free" and bar.ends[0] in tip_of:
            chain.add_edge(bar.name, tip_of[bar.ends[0]])
    try:
        cycle = nx.find_cycle(chain)
    except nx.NetworkXNoCycle:
        cycle = None
    if cycle:
        members = [u for u, _ in cycle]
        entry = next(e for b, e, _, _ in p.bars if b.name == members[0])
        raise r.err(
            f"bars {', '.join(members)} are rooted on each other's tips in a circle; a chain of "
            "bars must start at a body",
            entry.key,
            f"bars.{members[0]}",
        )

    # Routes.
    for cable, _entry, items in p.cables:
        for i, node_name in enumerate(cable.route):
            if node_name not in known_nodes:
                raise r.err(
                    f"route names unknown node {node_name!r}{_suggest(node_name, known_nodes)}",
                    items[i],
                    f"cables.{cable.name}.route[{i}]",
                )
        segs = cable.segments()
        for i, (a, b) in enumerate(segs):
            if _same_place(bodies, owner, a, b):
                j = (i + 1) % len(cable.route)
                raise r.err(
                    f"route segment {a!r} -> {b!r} has zero length (both at the same position)",
                    items[j],
                    f"cables.{cable.name}.route[{j}]",
                )

    for node_name, (_, knode) in p.node_masses.items():
        if node_name not in known_nodes:
            raise r.err(
                f"unknown node {node_name!r}{_suggest(node_name, known_nodes)}",
                knode,
                f"node_masses.{node_name}",
            )

    # Every body node is used; every bar tip carries something besides its own bar.
    touches: dict[str, int] = {n: 0 for n in known_nodes}
    for bar, _, _, _ in p.bars:
        for end in bar.ends:
            touches[end] += 1
    for cable, _, _ in p.cables:
        for node_name in set(cable.route):
            touches[node_name] += 1
    for body, _entry, marks in p.bodies:
        for node_name, knode in marks.items():
            if touches[node_name] == 0:
                raise r.err(
                    f"node {node_name!r} of body {body.name!r} is not touched by any bar or cable",
                    knode,
                    f"bodies.{body.name}.nodes.{node_name}",
                )
    for bar, _entry, end_nodes, end_fields in p.bars:
        for end, joint, enode, efield in zip(
            bar.ends, bar.joints, end_nodes, end_fields, strict=True
        ):
            if joint == "free" and touches[end] < 2:
                raise r.err(
                    f"free end {end!r} of bar {bar.name!r} is touched by no cable or other bar "
                    "(the bar would dangle)",
                    enode,
                    efield,
                )

    # Connected to the ground through bodies, bars and cables.
    graph = nx.Graph()
    graph.add_node(("ground",))
    for body in bodies.values():
        graph.add_node(("body", body.name))
        if body.kind == "fixed":
            graph.add_edge(("ground",), ("body", body.name))
        for node_name in body.nodes:
            graph.add_edge(("body", body.name), ("node", node_name))
    for bar, _, _, _ in p.bars:
        graph.add_edge(("node", bar.ends[0]), ("node", bar.ends[1]))
    for cable, _, _ in p.cables:
        for a, b in cable.segments():
            graph.add_edge(("node", a), ("node", b))
    grounded = nx.node_connected_component(graph, ("ground",))
    for body, entry, _ in p.bodies:
        if ("body", body.name) not in grounded:
            raise r.err(
                f"body {body.name!r} is not connected to a fixed body by any bar or cable",
                entry.key,
                f"bodies.{body.name}",
            )
    for bar, entry, _, _ in p.bars:
        if ("node", bar.ends[0]) not in grounded:
            raise r.err(
                f"bar {bar.name!r} is not connected to a fixed body by any bar or cable",
                entry.key,
                f"bars.{bar.name}",
            )

    # Inputs.
    cables = {c.name: c for c, _, _ in p.cables}
    seen_inputs: dict[str, yaml.Node] = {}
    for i, (text, inode) in enumerate(p.inputs):
        field = f"inputs[{i}]"
        parts = text.split(".")
        if len(parts) != 2:
            raise r.err(
                f"input {text!r} must be 'cable.quantity' (quantity: "
                f"{', '.join(CABLE_QUANTITIES)})",
                inode,
                field,
            )
        cname, quantity = parts
        if cname not in cables:
            raise r.err(
                f"input {text!r} names unknown cable {cname!r}{_suggest(cname, cables)}",
                inode,
                field,
            )
        if quantity not in CABLE_QUANTITIES:
            raise r.err(
                f"input {text!r} names unknown quantity {quantity!r} (one of "
                f"{', '.join(CABLE_QUANTITIES)})",
                inode,
                field,
            )
        if text in seen_inputs:
            raise r.err(
                f"input {text!r} is listed twice (first on line "
                f"{seen_inputs[text].start_mark.line + 1})",
                inode,
                field,
            )
        seen_inputs[text] = inode

    topology = Topology(
        name=p.name,
        bodies=tuple(b for b, _, _ in p.bodies),
        bars=tuple(b for b, _, _, _ in p.bars),
        cables=tuple(c for c, _, _ in p.cables),
        inputs=tuple(t for t, _ in p.inputs),
        gravity=p.gravity,
        node_masses={k: v for k, (v, _) in p.node_masses.items()},
        default_node_mass_kg=p.default_node_mass,
        metadata=dict(p.metadata),
        initial_guess={k: v for k, (v, _) in p.guess_coords.items()},
        initial_nodes={k: v for k, (v, _) in p.guess_nodes.items()},
        formulation=p.formulation,
        bar_diameter_m=p.bar_diameter_m,
        actuation=_checked_actuation(p, cables, r),
    )

    coordinates = set(topology.guess_coordinate_names())
    for key, (_, knode) in p.guess_coords.items():
        if key not in coordinates:
            raise r.err(
                f"unknown coordinate {key!r}{_suggest(key, coordinates)}",
                knode,
                f"initial_guess.coordinates.{key}",
            )
    for key, (_, knode) in p.guess_nodes.items():
        if key not in tip_of:
            what = f"a node of body {owner[key]!r}" if key in owner else "not a known node"
            raise r.err(
                f"{key!r} is {what}; initial_guess.nodes takes bar free ends only",
                knode,
                f"initial_guess.nodes.{key}",
            )
    return topology


def _suggest(name: str, options: Any) -> str:
    hint = suggestion(name, sorted(options))
    return f" (did you mean {hint!r}?)" if hint else ""


# ---------------------------------------------------------------------------
# Public API
# ---------------------------------------------------------------------------
def load_topology_text(text: str, path: str = "<string>") -> Topology:
    """Parse and validate topology YAML text. Raises TopologyError for any problem."""
    raw = text.encode("utf-8", errors="surrogatepass")
    return _load(text, raw, path)


def load_topology(path: str | os.PathLike[str]) -> Topology:
    """Read, parse and validate a topology YAML file.

    The file is read by `prismgen.model.schema.read_text`: a regular file (a device, FIFO or
    socket is refused unread) of at most schema.MAX_BYTES, UTF-8 text.
    """
    spath = str(path)
    text = read_text(spath, "topology file", error=TopologyError)
    return _load(text, text.encode("utf-8", errors="surrogatepass"), spath)


def _load(text: str, raw: bytes, path: str) -> Topology:
    check_size(len(raw), path, "topology file", error=TopologyError)
    try:
        root = compose_yaml(text, path, "topology file", TopologyError)
        if root is None:
            raise TopologyError(
                "the file is empty; expected a mapping with name:, bodies:, bars:, cables:",
                path,
                1,
                1,
            )
        reader = _Reader(path)
        topology = _check(_parse(root, reader), reader)
    except TopologyError:
        raise
    except RecursionError:
        raise TopologyError("nesting too deep to process", path) from None
    except Exception as exc:  # never show a traceback for a malformed file
        log.debug("unexpected error while loading %s", path, exc_info=True)
        raise TopologyError(
            f"could not load topology ({type(exc).__name__}: {exc}); this is a bug in prismgen's "
            "loader, please report it with the file",
            path,
        ) from exc
    return replace(topology, source_path=path, source_sha256=hashlib.sha256(raw).hexdigest())


def without_source(topology: Topology) -> Topology:
    """The topology with source_path/source_sha256 cleared (for comparing round trips)."""
    return replace(topology, source_path=None, source_sha256=None)


# ---------------------------------------------------------------------------
# Dumping
# ---------------------------------------------------------------------------
_RESOLVER = yaml.resolver.Resolver()


def _num(x: float) -> str:
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"cannot write non-finite number {x}")
    s = repr(x)
    if "e" in s and "." not in s.split("e")[0]:
        mant, exp = s.split("e")
        s = f"{mant}.0e{exp}"  # YAML 1.1 floats need a dot
    return s


def _str(s: str) -> str:
    """A YAML scalar for s: plain if it reads back as the same string, else double-quoted."""
    plain_ok = (
        s != ""
        and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.\-]*", s) is not None
        and _RESOLVER.resolve(yaml.ScalarNode, s, (True, False)) == _YAML + "str"
    )
    if plain_ok:
        return s
    out = ['"']
    for ch in s:
        code = ord(ch)
        if ch in '"\\':
            out.append("\\" + ch)
        elif 0x20 <= code <= 0x7E:
            out.append(ch)
        elif code <= 0xFF:
            out.append(f"\\x{code:02x}")
        elif code <= 0xFFFF:
            out.append(f"\\u{code:04x}")
        else:
            out.append(f"\\U{code:08x}")
    out.append('"')
    return "".join(out)


def _vec(v: tuple[float, ...]) -> str:
    return "[" + ", ".join(_num(x) for x in v) + "]"


def _checked_actuation(p: _Parsed, cables: dict[str, Cable], r: _Reader) -> str | dict[str, str]:
    """`actuation:` as the Topology holds it; a cable -> law table checked against the
    cables (each named cable exists and has what its law needs)."""
    if isinstance(p.actuation, str):
        return p.actuation
    out = {}
    for cname, (law, knode, vnode) in p.actuation.items():
        field = f"actuation.{cname}"
        if cname not in cables:
            raise r.err(f"unknown cable {cname!r}{_suggest(cname, cables)}", knode, field)
        cab = cables[cname]
        if law == "spring" and cab.stiffness_n_per_m is None:
            raise r.err(
                f"cable {cname!r} has no stiffness: it cannot be a spring (give "
                f"cables.{cname}.stiffness, N/m)",
                vnode,
                field,
            )
        out[cname] = law
    return out


def dump_topology(topology: Topology) -> str:
    """YAML text for a topology; `load_topology_text` of it gives back an equal Topology."""
    t = topology
    out: list[str] = [f"name: {_str(t.name)}"]
    if t.metadata:
        out.append("metadata:")
        out += [f"  {_str(k)}: {_str(v)}" for k, v in t.metadata.items()]
    if t.formulation != "general":
        out.append(f"formulation: {_str(t.formulation)}")
    out.append(f"gravity: {_vec(t.gravity)}")
    if t.bar_diameter_m != DEFAULT_BAR_DIAMETER_M:
        out.append(f"bar_diameter_m: {_num(t.bar_diameter_m)}")
    out.append("node_masses:")
    out.append(f"  default: {_num(t.default_node_mass_kg)}")
    out += [f"  {_str(k)}: {_num(v)}" for k, v in t.node_masses.items()]
    out.append("bodies:")
    for body in t.bodies:
        out.append(f"  {_str(body.name)}:")
        out.append(f"    kind: {body.kind}")
        if body.kind == "free":
            out.append(f"    mass: {_num(body.mass_kg)}")
            if any(body.com):
                out.append(f"    com: {_vec(body.com)}")
        else:
            if any(body.position):
                out.append(f"    position: {_vec(body.position)}")
            if any(body.euler_xyz):
                out.append(f"    euler_xyz: {_vec(body.euler_xyz)}")
        out.append("    nodes:")
        out += [f"      {_str(n)}: {_vec(p)}" for n, p in body.nodes.items()]
    if t.bars:
        out.append("bars:")
        for bar in t.bars:
            fields = [
                f"ends: [{_str(bar.ends[0])}, {_str(bar.ends[1])}]",
                f"length: {_num(bar.length_m)}",
                f"mass: {_num(bar.mass_kg)}",
            ]
            if tuple(bar.joints) != ("universal", "free"):
                fields.append(f"joints: [{bar.joints[0]}, {bar.joints[1]}]")
            if bar.zero_direction != "up":
                fields.append(f"zero_direction: {bar.zero_direction}")
            fields.append(f"stage: {int(bar.stage)}")
            if bar.diameter_m is not None:
                fields.append(f"diameter: {_num(bar.diameter_m)}")
            out.append(f"  {_str(bar.name)}: {{{', '.join(fields)}}}")
    if t.cables:
        out.append("cables:")
        for c in t.cables:
            fields = [f"route: [{', '.join(_str(n) for n in c.route)}]"]
            if c.closed:
                fields.append("closed: true")
            fields.append(f"law: {c.law}")
            for key in CABLE_QUANTITIES:
                value = c.value(key)
                if value is not None:
                    fields.append(f"{key}: {_num(value)}")
            fields.append(f"kind: {_str(c.kind)}")
            if c.friction is not None:
                fr = ", ".join(
                    f"{k}: {_num(v) if k != 'model' else v}"
                    for k, v in c.friction.to_json().items()
                )
                fields.append(f"friction: {{{fr}}}")
            out.append(f"  {_str(c.name)}: {{{', '.join(fields)}}}")
    if t.inputs:
        out.append(f"inputs: [{', '.join(_str(i) for i in t.inputs)}]")
    if isinstance(t.actuation, dict):
        out.append("actuation:")
        out += [f"  {_str(c)}: {law}" for c, law in t.actuation.items()]
    elif t.actuation != "tension":
        out.append(f"actuation: {t.actuation}")
    if t.initial_guess or t.initial_nodes:
        out.append("initial_guess:")
        if t.initial_guess:
            out.append("  coordinates:")
            out += [f"    {_str(k)}: {_num(v)}" for k, v in t.initial_guess.items()]
        if t.initial_nodes:
            out.append("  nodes:")
            out += [f"    {_str(k)}: {_vec(v)}" for k, v in t.initial_nodes.items()]
    return "\n".join(out) + "\n"
