"""The one `--set` parser and the rig's actuation, as overrides of a topology.

    items = parse_set(["a1.tension=70", "gravity=9.81"])      # {"a1.tension": "70", ...}
    found = classify_overrides(topology, items)               # [Override(...), ...], checked
    topo = with_overrides(topology, found)                    # the topology they describe

Every caller of `--set` (the general `Robot`, form-finding, the paper robot) reads its keys
through `classify_overrides`, so a key means one thing and a bad one gets one message
(exit 2). The values' bounds are `prismgen.model.quantities.INPUT_BOUNDS`.

`rig_actuation` is the rig's actuation of a topology (the motors hold the actuated cables'
lengths; the other tension-given cables with a stiffness are passive springs) as `--set`
overrides: the reference report, form-finding, the sweep and the simulated rig use it.

`actuation_laws` is how a topology is driven, as such overrides: the file's `actuation:`
(`tension`, `rig`, or cable -> law), or the `--actuation` every command takes.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.model.friction import Friction
from prismgen.model.quantities import CABLE_QUANTITIES, LAWS, checked_value
from prismgen.model.topology import Topology, Vec3

# What a --set key sets: a cable's law or value, a mass (node, bar or plate), the default
# node mass, gravity, or a bar's length (geometry: compiled into the generated code).
OVERRIDE_KINDS = ("law", "cable", "mass", "default_mass", "gravity", "bar_length", "mu")


@dataclass(frozen=True)
class Override:
    """One checked `--set` item: `kind` (OVERRIDE_KINDS) of `name`'s `field` to `value`
    (a law name, a float in range, or gravity's (x, y, z) in m/s^2)."""

    key: str
    kind: str
    name: str
    field: str
    value: str | float | Vec3


def parse_set(items: Iterable[str]) -> dict[str, str]:
    """KEY=VALUE strings (the CLI's --set) into a mapping; a key given twice is refused
    (the last would win silently)."""
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or not key or not value:
            raise SolverInputError(f"--set {item!r}: expected KEY=VALUE, e.g. a1.tension=70")
        if key in out:
            raise SolverInputError(f"--set {key} is given twice ({key}={out[key]!r} and {item!r})")
        out[key] = value
    return out


def parse_gravity(key: str, value: object, error: type[PrismgenError] = SolverInputError) -> Vec3:
    """`gravity=G` (a magnitude, pointing down -z) or `gravity=X,Y,Z` (m/s^2)."""
    parts = list(value) if isinstance(value, (tuple, list)) else str(value).split(",")
    if len(parts) == 1:
        mag = checked_value(key, parts[0], "gravity", error)
        return (0.0, 0.0, -abs(mag)) if mag else (0.0, 0.0, 0.0)
    if len(parts) == 3:
        x, y, z = (checked_value(key, v, "gravity", error) for v in parts)
        return (x, y, z)
    raise error(f"--set {key}={value!r}: give one number or x,y,z")


def classify_overrides(
    topology: Topology,
    overrides: Mapping[str, object],
    error: type[PrismgenError] = SolverInputError,
) -> list[Override]:
    """Each --set item of `topology` classified and its value checked, in the given order.

    Keys: CABLE.law, CABLE.tension / .stiffness / .rest_length / .length, CABLE.mu (friction
    at its pulleys; `friction` sets it on every cable with a contact), NODE.mass,
    BAR.mass, PLATE.mass, node_masses.default, gravity, BAR.length. Anything else is
    refused with `error` naming the key.
    """
    cables = {c.name for c in topology.cables}
    bars = {b.name for b in topology.bars}
    massive = set(topology.node_names()) | bars | {b.name for b in topology.bodies}
    out: list[Override] = []
    own_mu = {k.rpartition(".")[0] for k in overrides if k.endswith(".mu")}
    for key, value in overrides.items():
        if key == "gravity":
            out.append(Override(key, "gravity", "", "", parse_gravity(key, value, error)))
            continue
        if key == "friction":  # --friction MU: every contact (a cable's own .mu wins)
            mu = checked_value("friction", value, "mu", error)
            for c in topology.cables:
                if c.contacts() and c.name not in own_mu:
                    out.append(Override(key, "mu", c.name, "mu", mu))
            continue
        name, dot, field = key.rpartition(".")
        if not dot or not name:
            raise error(
                f"--set {key}: unknown key (use CABLE.law, CABLE.tension, NODE.mass, gravity, ...)"
            )
        if name in cables:
            if field == "law":
                if str(value) not in LAWS:
                    raise error(f"--set {key}={value}: law must be one of {', '.join(LAWS)}")
                out.append(Override(key, "law", name, field, str(value)))
            elif field in CABLE_QUANTITIES:
                out.append(
                    Override(key, "cable", name, field, checked_value(key, value, field, error))
                )
            elif field == "mu":
                mu = checked_value(key, value, "mu", error)
                if not any(c.name == name for c in topology.cables if c.contacts()):
                    raise error(
                        f"--set {key}: cable {name} has no pulley contact (a two-node route)"
                    )
                out.append(Override(key, "mu", name, field, mu))
            elif field.startswith("w_") and field[2:] in LAWS:
                raise error(
                    f"--set {key}: {field} is an internal law selector; switch the law with "
                    f"--set {name}.law={field[2:]}"
                )
            else:
                raise error(
                    f"--set {key}: cable {name} has no field {field!r} "
                    f"(law, {', '.join(CABLE_QUANTITIES)}, mu)"
                )
        elif field == "mass" and name in massive:
            out.append(Override(key, "mass", name, field, checked_value(key, value, "mass", error)))
        elif name == "node_masses" and field == "default":
            v = checked_value(key, value, "mass", error)
            out.append(Override(key, "default_mass", name, field, v))
        elif name in bars and field == "length":
            v = checked_value(key, value, "length", error)
            out.append(Override(key, "bar_length", name, field, v))
        else:
            raise error(
                f"--set {key}: no cable, node, bar or plate named {name!r} with field {field!r}"
            )
    return out


def with_overrides(topology: Topology, items: Iterable[Override]) -> Topology:
    """`topology` with checked overrides applied: laws (only the law: its values are the
    cable's own or others in `items`), cable values, masses, gravity, bar lengths."""
    cables = {c.name: c for c in topology.cables}
    bars = {b.name: b for b in topology.bars}
    bodies = {b.name: b for b in topology.bodies}
    masses = dict(topology.node_masses)
    default_mass, gravity = topology.default_node_mass_kg, topology.gravity
    for o in items:
        if o.kind == "law":
            cables[o.name] = dataclasses.replace(cables[o.name], law=o.value)
        elif o.kind == "cable":
            cables[o.name] = cables[o.name].with_value(o.field, o.value)
        elif o.kind == "mass" and o.name in bars:
            bars[o.name] = dataclasses.replace(bars[o.name], mass_kg=o.value)
        elif o.kind == "mass" and o.name in bodies:
            bodies[o.name] = dataclasses.replace(bodies[o.name], mass_kg=o.value)
        elif o.kind == "mass":
            masses[o.name] = o.value
        elif o.kind == "default_mass":
            default_mass = o.value
        elif o.kind == "gravity":
            gravity = o.value
        elif o.kind == "bar_length":
            bars[o.name] = dataclasses.replace(bars[o.name], length_m=o.value)
        elif o.kind == "mu":  # the cable's model (capstan where it has none) at this mu
            fr = cables[o.name].friction or Friction("capstan", 0.0)
            cables[o.name] = dataclasses.replace(cables[o.name], friction=fr.with_mu(o.value))
    return dataclasses.replace(
        topology,
        cables=tuple(cables[c.name] for c in topology.cables),
        bars=tuple(bars[b.name] for b in topology.bars),
        bodies=tuple(bodies[b.name] for b in topology.bodies),
        node_masses=masses,
        default_node_mass_kg=default_mass,
        gravity=gravity,
    )


def rig_actuation(topology: Topology, active: Sequence[str] | None = None) -> dict[str, str]:
    """The rig's actuation of `topology` as `--set` law overrides (values: the posture's).

    The motors hold the `active` cables' lengths (default: the cables whose tension is an
    input); every other cable whose tension the file gives and that has a stiffness is a
    passive spring. Other cables keep their law.
    """
    held = set(active) if active is not None else {i.rpartition(".")[0] for i in topology.inputs}
    out: dict[str, str] = {}
    for cab in topology.cables:
        if cab.name in held and (active is not None or cab.law == "tension"):
            out[f"{cab.name}.law"] = "length"
        elif cab.law == "tension" and cab.stiffness_n_per_m:
            out[f"{cab.name}.law"] = "spring"
    return out


# --actuation: "file" (what the topology says, its `actuation:`), or one of these by name
ACTUATIONS = ("tension", "rig")
ACTUATION_CHOICES = ("file", *ACTUATIONS)
ACTUATION_HELP = (
    "how the robot is driven: file (the topology's `actuation:`, tension when it has none), "
    "tension (every cable under the law the file writes for it: the paper's "
    "tension-controlled model), rig (the rig: servos hold the actuated cables' lengths, the "
    "passives with a stiffness are springs) (default: file)"
)


def actuation_name(topology: Topology, choice: str = "file") -> str:
    """The actuation a `--actuation` choice means for `topology`, in words for a summary:
    "tension", "rig" or "custom" (the file's own cable -> law table)."""
    act = topology.actuation if choice == "file" else choice
    return act if isinstance(act, str) else "custom"


def actuation_laws(topology: Topology, choice: str = "file") -> dict[str, str]:
    """The law overrides (`CABLE.law` -> law) that put `topology` under an actuation.

    choice: "file" (the topology's own `actuation:`), "tension" (no override: the laws the
    file writes) or "rig" (`rig_actuation`). Switched laws take their held values (length,
    rest length, tension) from the file's own equilibrium, as a `--set CABLE.law=` does.
    """
    if choice not in ACTUATION_CHOICES:
        raise SolverInputError(
            f"--actuation {choice!r}: must be one of {', '.join(ACTUATION_CHOICES)}"
        )
    act = topology.actuation if choice == "file" else choice
    if isinstance(act, Mapping):
        laws = {c.name: c.law for c in topology.cables}
        return {f"{c}.law": law for c, law in act.items() if laws.get(c) != law}
    if act == "rig":
        return rig_actuation(topology)
    if act == "tension":
        return {}
    raise SolverInputError(f"{topology.name}: unknown actuation {act!r}")


def with_actuation(overrides: Mapping[str, object] | None, laws: Mapping[str, str]) -> dict:
    """`overrides` on top of an actuation's law overrides: a `--set CABLE.law=` wins."""
    out: dict[str, object] = dict(laws)
    out.update(overrides or {})
    return out
