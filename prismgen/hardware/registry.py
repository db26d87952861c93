"""Backends by name, found through entry points, like the topologies.

Groups: "prismgen.motor_backends" and "prismgen.sensor_backends". A value is a class (or
factory) with `from_config(config, port=None, ...)`. prismgen's own backends
("dynamixel", "serial") are registered in pyproject.toml and are also known here
directly, so they work from a source checkout that was never pip-installed.

A lab's own package adds, for example:

    [project.entry-points."prismgen.motor_backends"]
    mylab_can = "mylab_rig.motors:CanBus"
"""

from __future__ import annotations

import importlib
import logging
from importlib.metadata import entry_points

from prismgen.hardware.errors import BackendNotFoundError

log = logging.getLogger(__name__)

MOTOR_GROUP = "prismgen.motor_backends"
SENSOR_GROUP = "prismgen.sensor_backends"

BUILTIN = {
    MOTOR_GROUP: {"dynamixel": "prismgen.hardware.dynamixel:DynamixelBus"},
    SENSOR_GROUP: {"serial": "prismgen.hardware.sensors:SerialTensionSensors"},
}


def _load(spec: str):
    module, _, attr = spec.partition(":")
    obj = importlib.import_module(module)
    for part in attr.split("."):
        obj = getattr(obj, part)
    return obj


def available(group: str) -> dict[str, str]:
    """name -> "module:attr" for every backend of `group`."""
    found = dict(BUILTIN.get(group, {}))
    for ep in entry_points(group=group):
        found.setdefault(ep.name, ep.value)
    return found


def get_backend(group: str, name: str):
    specs = available(group)
    if name not in specs:
        kind = "motor" if group == MOTOR_GROUP else "sensor"
        raise BackendNotFoundError(
            f"no {kind} backend named {name!r}; available: {', '.join(sorted(specs)) or 'none'} "
            f"(backends register under the entry-point group {group!r})"
        )
    for ep in entry_points(group=group):
        if ep.name == name:
            return ep.load()
    return _load(specs[name])


def motor_backend(name: str):
    return get_backend(MOTOR_GROUP, name)


def sensor_backend(name: str):
    return get_backend(SENSOR_GROUP, name)
