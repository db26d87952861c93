"""What the viewer draws for a posture, as plain data (no browser, no viser).

    scale = TensionScale.around(result)
    drawing = drawing_of(topology, result.nodes, tensions_of(result), result.slack, scale)

Plates and bars are the meshes of `prismgen.io.export.posture_meshes` (bars at their own
diameter, plates as thin slabs); cables are straight segments between their route's nodes,
coloured by tension on one colour scale (`TensionScale`, a viridis-like ramp from 0 N), slack
cables grey; the inner nodes of a route are pulleys. Lengths in metres, colours RGB 0-255.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from prismgen.io.export import BODY_COLOUR, complete_nodes, posture_meshes
from prismgen.model.topology import Topology
from prismgen.statics.solver import EquilibriumResult

# A viridis-like ramp (matplotlib's viridis at 0, 1/4, 1/2, 3/4, 1), low tension dark blue.
RAMP: tuple[tuple[int, int, int], ...] = (
    (68, 1, 84),
    (59, 82, 139),
    (33, 145, 140),
    (94, 201, 98),
    (253, 231, 37),
)
SLACK_COLOUR = (150, 150, 150)
BASE_COLOUR = (95, 95, 100)  # the fixed bodies, darker than the moving plates
GHOST_COLOUR = (120, 120, 130)
NODE_COLOUR = (40, 40, 40)
PULLEY_COLOUR = (230, 120, 20)


def ramp_colour(fraction: float) -> tuple[int, int, int]:
    """The ramp's colour at `fraction` in [0, 1] (clipped), linearly between its stops."""
    f = min(1.0, max(0.0, float(fraction))) * (len(RAMP) - 1)
    k = min(int(f), len(RAMP) - 2)
    w = f - k
    a, b = RAMP[k], RAMP[k + 1]
    return tuple(int(round((1 - w) * x + w * y)) for x, y in zip(a, b))  # type: ignore[return-value]


# The browser draws the scene with ACES filmic tone mapping (react-three-fiber's default, as
# three.js writes it); unlit lines come out as `screen_colour` of their colour.
_ACES_IN = np.array(
    [[0.59719, 0.35458, 0.04823], [0.07600, 0.90834, 0.01566], [0.02840, 0.13383, 0.83777]]
)
_ACES_OUT = np.array(
    [[1.60475, -0.53108, -0.07367], [-0.10208, 1.10813, -0.00605], [-0.00327, -0.07276, 1.07602]]
)


def screen_colour(rgb: Sequence[int]) -> tuple[int, int, int]:
    """The colour an unlit line of colour `rgb` (sRGB 0-255) shows on the page: sRGB to
    linear, three.js's ACES filmic fit (exposure 1), back to sRGB."""
    c = np.asarray(rgb, dtype=float) / 255.0
    v = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4) / 0.6
    v = _ACES_IN @ v
    v = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081)
    v = np.clip(_ACES_OUT @ v, 0.0, 1.0)
    s = np.where(v <= 0.0031308, 12.92 * v, 1.055 * v ** (1 / 2.4) - 0.055)
    return tuple(int(round(255 * x)) for x in s)  # type: ignore[return-value]


@dataclass(frozen=True)
class TensionScale:
    """Tensions 0 N .. `max_n` N mapped onto the ramp (above `max_n`: its top colour)."""

    max_n: float

    @classmethod
    def around(cls, tensions: Iterable[float], headroom: float = 1.5) -> TensionScale:
        """A scale up to `headroom` times the largest tension, rounded up to 10 N."""
        top = max([0.0, *[float(t) for t in tensions if np.isfinite(t)]]) * headroom
        return cls(max(10.0, 10.0 * np.ceil(top / 10.0)))

    def colour(self, tension_n: float) -> tuple[int, int, int]:
        return ramp_colour(tension_n / self.max_n)

    def css_gradient(self, steps: int = 16) -> str:
        """The ramp as the page shows the cables (`screen_colour`), a CSS linear-gradient
        from 0 N (left) to max_n."""
        stops = ", ".join(
            f"rgb{screen_colour(ramp_colour(k / steps))} {100 * k / steps:.1f}%"
            for k in range(steps + 1)
        )
        return f"linear-gradient(to right, {stops})"


@dataclass
class MeshPart:
    """A triangle mesh to draw: vertices (V, 3) in m, faces (F, 3), one colour."""

    vertices: np.ndarray
    faces: np.ndarray
    colour: tuple[int, int, int]


@dataclass
class CablePart:
    """A cable's straight segments (2 k points: start, end of each), its tension and colour."""

    points: np.ndarray
    tension_n: float
    slack: bool
    colour: tuple[int, int, int]


@dataclass
class Drawing:
    """One posture as parts: `meshes` by name ("body.NAME", "bar.NAME"), `cables` by cable
    name, node and pulley positions (m)."""

    meshes: dict[str, MeshPart]
    cables: dict[str, CablePart]
    nodes: dict[str, np.ndarray]
    pulleys: list[str]


def tensions_of(result: EquilibriumResult) -> dict[str, float]:
    """Cable name -> tension (N) of a result."""
    return {name: float(c.tension_n) for name, c in result.cables.items()}


def pulley_nodes(topology: Topology) -> list[str]:
    """The nodes a cable runs over (the inner nodes of a route; every node of a closed one)."""
    out: list[str] = []
    for cable in topology.cables:
        inner = cable.route if cable.closed else cable.route[1:-1]
        out += [n for n in inner if n not in out]
    return out


def drawing_of(
    topology: Topology,
    nodes: Mapping[str, Sequence[float]],
    tensions: Mapping[str, float],
    slack: Iterable[str],
    scale: TensionScale,
    bar_radius_m: float | None = None,
) -> Drawing:
    """The parts that draw `topology` standing at `nodes` (m) with cable `tensions` (N);
    bars at half their diameter unless `bar_radius_m`."""
    pos = complete_nodes(topology, nodes)
    fixed = {b.name for b in topology.bodies if b.kind == "fixed"}
    meshes = {}
    for name, mesh in posture_meshes(topology, pos, bar_radius_m=bar_radius_m, wires=False).items():
        kind, _, owner = name.partition(".")
        if kind == "body":
            colour = BASE_COLOUR if owner in fixed else BODY_COLOUR
        else:
            colour = tuple(int(c) for c in mesh.visual.face_colors[0][:3])
        meshes[name] = MeshPart(
            np.asarray(mesh.vertices, dtype=np.float32),
            np.asarray(mesh.faces, dtype=np.uint32),
            colour,  # type: ignore[arg-type]
        )
    slack_set = set(slack)
    cables = {}
    for cable in topology.cables:
        pts = np.array([pos[n] for pair in cable.segments() for n in pair], dtype=np.float32)
        t = float(tensions.get(cable.name, float("nan")))
        is_slack = cable.name in slack_set or not np.isfinite(t) or t <= 0.0
        colour = SLACK_COLOUR if is_slack else scale.colour(t)
        cables[cable.name] = CablePart(pts, t, is_slack, colour)
    return Drawing(meshes, cables, pos, pulley_nodes(topology))
