"""The rule book: cable laws, the quantities they read, their units and bounds.

Every other module takes these from here: the loader (which fields a law needs), the
symbolic model and the generated modules' input layout (one selector per law, one value
per quantity), the statics core (the law's residual and its partials), form-finding (the
same residual on its node model), the MJCF export (how MuJoCo realises a law) and the CLI
(words). A cable law is one `CableLaw` record in `LAW_TABLE`; adding one there reaches
every one of them (docs/architecture.md, "Adding a cable law").

The values a user may give (`--set`, a motion CSV's columns, form-finding's overrides) are
bounded by one table, `INPUT_BOUNDS` (a `Bound` per quantity), checked by `checked_value`
(a --set item) or `Bound.problem` (a number read elsewhere); the `--set` keys themselves
are read by `prismgen.model.overrides`.

A law is a residual r(t, L; v) = 0 between a cable's tension t (N), its length L along its
route (m) and its values v (tension, stiffness, rest_length, length; SI). The functions are
plain arithmetic, so they work on floats, on NumPy arrays (batched, broadcast) and inside
numba-compiled kernels alike.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.model.friction import MU_MAX

# The values a cable may carry, in this order everywhere (input layout, partials).
CABLE_QUANTITIES = ("tension", "stiffness", "rest_length", "length")
QUANTITY_UNITS = {"tension": "N", "stiffness": "N/m", "rest_length": "m", "length": "m"}
# The `Cable` attribute holding each quantity (SI, suffixed by its unit).
QUANTITY_ATTRIBUTES = {
    "tension": "tension_n",
    "stiffness": "stiffness_n_per_m",
    "rest_length": "rest_length_m",
    "length": "length_m",
}


@dataclass(frozen=True)
class CableLaw:
    """One cable law.

    `controls`: the quantity a user actuates under this law (the servo length, the set
    tension, a spring's rest length). `needs`: the quantities a file must give.
    `residual(t, L, tension, stiffness, rest_length, length)` is zero at equilibrium;
    `partials` returns (dr/dt, dr/dL, (dr/dtension, dr/dstiffness, dr/drest_length, dr/dlength)).
    `fixed_tension(L, ...)` is the tension the law prescribes at length L, or None where the
    law leaves the tension to the statics (a held length). `mjcf`: how MuJoCo realises it,
    a kind and the quantities that give its parameters: ("force", "tension") a motor pulling
    with that tension; ("spring", k, L0) a tendon spring of stiffness k and rest length L0
    (a position actuator moving L0 where the cable is an input); ("position", L) a servo
    holding length L where the cable is an input, else a tendon limit at L.
    """

    name: str
    controls: str
    needs: tuple[str, ...]
    words: str
    mjcf: tuple[str, ...]
    residual: Callable
    partials: Callable
    fixed_tension: Callable

    @property
    def prescribes_tension(self) -> bool:
        """False for a law that holds a length and leaves the tension to the statics (a
        constraint on the posture); True for one that gives the tension at each length."""
        return self.fixed_tension(1.0, 0.0, 0.0, 0.0, 0.0) is not None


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
        mjcf=("force", "tension"),
        residual=_tension_residual,
        partials=_tension_partials,
        fixed_tension=_tension_fixed,
    ),
    "spring": CableLaw(
        "spring",
        controls="rest_length",
        needs=("stiffness", "rest_length"),
        words="a spring",
        mjcf=("spring", "stiffness", "rest_length"),
        residual=_spring_residual,
        partials=_spring_partials,
        fixed_tension=_spring_fixed,
    ),
    "length": CableLaw(
        "length",
        controls="length",
        needs=("length",),
        words="held at a length",
        mjcf=("position", "length"),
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


def unread_value_problem(cable: str, law: str, quantity: str, switch: str = "") -> str | None:
    """Why a cable under `law` does not read its `quantity` (None when it does): the one
    message for --set, motion columns and --free-inputs. `switch` adds another way out."""
    if quantity in LAW_FIELDS[law]:
        return None
    wanted = " and ".join(f"{cable}.{q}" for q in LAW_FIELDS[law])
    new_law = next((n for n, needs in LAW_FIELDS.items() if quantity in needs), None)
    how = f"--set {cable}.law={new_law}" if new_law else f"--set {cable}.law=..."
    return (
        f"cable {cable} is {LAW_WORDS[law]} (law {law}), so {quantity} is not an input it "
        f"reads: give {wanted}, or switch the law with {how}{switch}"
    )


# --------------------------------------------------------------------------- bounds


@dataclass(frozen=True)
class Bound:
    """The values a quantity may take: `low` (excluded when `low_open`) to `high`, in `unit`.

    `below` and `above` say what is wrong with a value past an end ("is negative: a cable
    cannot push"; None: only the range).
    """

    low: float | None
    high: float | None
    unit: str = ""
    low_open: bool = False
    below: str | None = None
    above: str | None = None

    def text(self) -> str:
        """The range as words: '>= 0 and <= 1e+05 N'."""
        parts = []
        if self.low is not None:
            parts.append(f"{'>' if self.low_open else '>='} {self.low:g}")
        if self.high is not None:
            parts.append(f"<= {self.high:g}")
        return " and ".join(parts) + (f" {self.unit}" if self.unit else "")

    def problem(self, value: float) -> str | None:
        """What is wrong with `value`, to follow it in a message ('is not a finite number',
        'is negative: a cable cannot push; must be >= 0 and <= 100000 N'), or None."""
        if not math.isfinite(value):
            return "is not a finite number"
        low, high = self.low, self.high
        if low is not None and (value < low or (self.low_open and value == low)):
            why = self.below
        elif high is not None and value > high:
            why = self.above
        else:
            return None
        return f"{why}; must be {self.text()}" if why else f"must be {self.text()}"


MAX_COORDINATE_M = 1000.0  # |x|, |y|, |z| of a target, a measured node or a motion frame

_PLAUSIBLE = "is beyond the plausible range"
_POSITIVE = "is not positive"
# What a user may give for a model input (--set, a motion CSV's columns, form-finding), by
# quantity. The highs are plausibility limits, not physics: a robot of this kind (bars of
# centimetres to metres, wires of a few millimetres) is far inside them, and a value past
# one is a typo or a unit slip (mm for m, g for kg) that would only surface as a solver
# failure. A tension of 1e5 N is ten tonnes-force, beyond the breaking load of any wire
# such a robot uses (a 3 mm steel rope breaks near 5e3 N); a stiffness of 1e8 N/m is a
# 1 m steel rod of 5 cm^2 section; 100 m is fifty times the largest shipped robot; 1e4 kg
# is a car; 1000 m/s^2 is a hundred g.
INPUT_BOUNDS: dict[str, Bound] = {
    "tension": Bound(0.0, 1e5, "N", below="is negative: a cable cannot push", above=_PLAUSIBLE),
    "stiffness": Bound(0.0, 1e8, "N/m", True, below=_POSITIVE, above=_PLAUSIBLE),
    "rest_length": Bound(0.0, 100.0, "m", True, below=_POSITIVE, above=_PLAUSIBLE),
    "length": Bound(0.0, 100.0, "m", True, below=_POSITIVE, above=_PLAUSIBLE),
    "mass": Bound(0.0, 1e4, "kg", below="is a negative mass", above=_PLAUSIBLE),
    "gravity": Bound(-1e3, 1e3, "m/s^2", below=_PLAUSIBLE, above=_PLAUSIBLE),
    # a pulley contact's friction coefficient (prismgen.model.friction; dry steel ~0.8)
    "mu": Bound(0.0, MU_MAX, "", below="is negative", above=_PLAUSIBLE),
}


def input_quantity(name: str) -> str | None:
    """The quantity of an input name ('a1.tension' -> 'tension', 'gravity.z' -> 'gravity',
    'n21.mass' -> 'mass', 'b11.length' -> 'length'), or None for a name without a bound."""
    owner, _, field = name.rpartition(".")
    if name == "gravity" or owner == "gravity":
        return "gravity"
    return field if field in INPUT_BOUNDS else None


def checked_value(
    key: str,
    value: object,
    quantity: str | None,
    error: type[PrismgenError] = SolverInputError,
) -> float:
    """A --set value (text or number) as a float within INPUT_BOUNDS[quantity] (only finite
    when `quantity` is None), else `error` (exit 2) naming `--set KEY=VALUE`."""
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise error(f"--set {key}={value!r}: not a number") from None
    if not math.isfinite(v):
        raise error(f"--set {key}={value!r}: not a finite number")
    problem = INPUT_BOUNDS[quantity].problem(v) if quantity is not None else None
    if problem:
        raise error(f"--set {key}={value} {problem}")
    return v
