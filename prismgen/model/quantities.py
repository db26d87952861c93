"""The rule book: cable laws, the quantities they read, their units and bounds.

Every other module takes these from here: the loader (which fields a law needs), the
symbolic model and the generated modules' input layout (one selector per law, one value
per quantity), the statics core (the law's residual and its partials), form-finding (the
same residual on its node model), the MJCF export (how MuJoCo realises a law) and the CLI
(bounds and words). A cable law is one `CableLaw` record in `LAW_TABLE`; adding one there
reaches every one of them (docs/architecture.md, "Adding a cable law").

A law is a residual r(t, L; v) = 0 between a cable's tension t (N), its length L along its
route (m) and its values v (tension, stiffness, rest_length, length; SI). The functions are
plain arithmetic, so they work on floats, on NumPy arrays (batched, broadcast) and inside
numba-compiled kernels alike.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

# The values a cable may carry, in this order everywhere (input layout, partials).
CABLE_QUANTITIES = ("tension", "stiffness", "rest_length", "length")
QUANTITY_UNITS = {"tension": "N", "stiffness": "N/m", "rest_length": "m", "length": "m"}


@dataclass(frozen=True)
class CableLaw:
    """One cable law.

    `controls`: the quantity a user actuates under this law (the servo length, the set
    tension, a spring's rest length). `needs`: the quantities a file must give.
    `residual(t, L, tension, stiffness, rest_length, length)` is zero at equilibrium;
    `partials` returns (dr/dt, dr/dL, (dr/dtension, dr/dstiffness, dr/drest_length, dr/dlength)).
    `fixed_tension(L, ...)` is the tension the law prescribes at length L, or None where the
    law leaves the tension to the statics (a held length). `mjcf`: how MuJoCo realises it,
    "force" (a motor pulling with t), "spring" (a tendon spring) or "position" (a servo).
    """

    name: str
    controls: str
    needs: tuple[str, ...]
    words: str
    mjcf: str
    residual: Callable
    partials: Callable
    fixed_tension: Callable


def _tension_residual(t, length, tension, stiffness, rest_length, held):
    return t - tension


def _tension_partials(t, length, tension, stiffness, rest_length, held):
    return 1.0, 0.0, (-1.0, 0.0, 0.0, 0.0)


def _tension_fixed(length, tension, stiffness, rest_length, held):
    return tension


def _spring_residual(t, length, tension, stiffness, rest_length, held):
    return t - stiffness * (length - rest_length)


def _spring_partials(t, length, tension, stiffness, rest_length, held):
    return 1.0, -stiffness, (0.0, -(length - rest_length), stiffness, 0.0)


def _spring_fixed(length, tension, stiffness, rest_length, held):
    return stiffness * (length - rest_length)


def _length_residual(t, length, tension, stiffness, rest_length, held):
    return length - held


def _length_partials(t, length, tension, stiffness, rest_length, held):
    return 0.0, 1.0, (0.0, 0.0, 0.0, -1.0)


def _length_fixed(length, tension, stiffness, rest_length, held):
    return None


LAW_TABLE: dict[str, CableLaw] = {
    "tension": CableLaw(
        "tension",
        controls="tension",
        needs=("tension",),
        words="tension-controlled",
        mjcf="force",
        residual=_tension_residual,
        partials=_tension_partials,
        fixed_tension=_tension_fixed,
    ),
    "spring": CableLaw(
        "spring",
        controls="rest_length",
        needs=("stiffness", "rest_length"),
        words="a spring",
        mjcf="spring",
        residual=_spring_residual,
        partials=_spring_partials,
        fixed_tension=_spring_fixed,
    ),
    "length": CableLaw(
        "length",
        controls="length",
        needs=("length",),
        words="held at a length",
        mjcf="position",
        residual=_length_residual,
        partials=_length_partials,
        fixed_tension=_length_fixed,
    ),
}

# Law names in layout order (the generated modules carry one selector per law, this order).
LAWS = tuple(LAW_TABLE)


def law(name: str) -> CableLaw:
    """The law record called `name` (KeyError names the known laws)."""
    try:
        return LAW_TABLE[name]
    except KeyError:
        raise KeyError(f"unknown cable law {name!r} (known: {', '.join(LAW_TABLE)})") from None


# Derived tables (kept as views of LAW_TABLE so that they cannot disagree with it).
LAW_FIELDS = {name: rec.needs for name, rec in LAW_TABLE.items()}
LAW_INPUT_QUANTITY = {name: rec.controls for name, rec in LAW_TABLE.items()}
LAW_WORDS = {name: rec.words for name, rec in LAW_TABLE.items()}
