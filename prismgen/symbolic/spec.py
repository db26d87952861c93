"""The generated module spec: the named layout of a module's input vector p.

Every generated module carries its layout as the literal `INPUT_LAYOUT`, written at
generation time by `layout_literal` (the one place that decides where each input goes),
and `layout_of(module)` reads it back as an `InputLayout`. Nothing else indexes p by
arithmetic: code that needs a cable's law or values asks the layout
(`layout.has_law(p, "length")`, `layout.value_index("a1", "tension")`,
`layout.set_law(p, "p1", "tension")`, ...).

The layout of p:

- `gravity`: a slice of three entries (m/s^2);
- `node_mass`, `body_mass`: the indices of the node masses and of the bar and plate masses
  (kg), in the formulation's order;
- per cable one *selector* per law (`quantities.LAWS` order; a weight, 1 for the cable's
  law and 0 for the others) and one *value* per quantity (`quantities.CABLE_QUANTITIES`
  order). The cable-law residual is sum_k w_k r_k(t, L; values) (prismgen.symbolic.runtime).

A formulation whose cables have fixed laws (the paper's) writes -1 for the selectors and
names each cable's law in `fixed_laws`; a value a formulation does not take is -1.

This module imports neither sympy nor scipy.
"""

from __future__ import annotations

import functools
import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from types import ModuleType

import numpy as np

from prismgen.model.quantities import CABLE_QUANTITIES, LAW_TABLE, LAWS

SELECTED = 0.5  # a selector above this selects its law (the only place the threshold lives)


def selector_name(cable: str, law: str) -> str:
    """The input name of a cable's selector for a law ("a1.w_length")."""
    return f"{cable}.w_{law}"


def value_name(cable: str, quantity: str) -> str:
    """The input name of a cable's value ("a1.length")."""
    return f"{cable}.{quantity}"


def cable_input_names(cable: str) -> list[str]:
    """A cable's input names in layout order: its selectors, then its values."""
    return [selector_name(cable, law) for law in LAWS] + [
        value_name(cable, q) for q in CABLE_QUANTITIES
    ]


def layout_literal(
    input_names: Sequence[str],
    cables: Sequence[str],
    node_mass: Sequence[str],
    body_mass: Sequence[str],
    fixed_laws: Sequence[str] | None = None,
) -> dict:
    """The `INPUT_LAYOUT` a generator writes into a module, from the module's input names.

    `node_mass`, `body_mass`: input names of the masses; `fixed_laws`: per cable its law
    when the formulation has no selectors (then every selector is -1).
    """
    index = {n: i for i, n in enumerate(input_names)}
    if len(index) != len(input_names):
        raise ValueError("duplicate input names")
    selectors = tuple(
        tuple(-1 if fixed_laws else index[selector_name(c, law)] for law in LAWS) for c in cables
    )
    values = tuple(tuple(index.get(value_name(c, q), -1) for q in CABLE_QUANTITIES) for c in cables)
    g = [index[f"gravity.{a}"] for a in "xyz"]
    if g != list(range(g[0], g[0] + 3)):
        raise ValueError("gravity.x/.y/.z must be adjacent")
    return {
        "size": len(input_names),
        "gravity": (g[0], g[0] + 3),
        "node_mass": tuple(index[n] for n in node_mass),
        "body_mass": tuple(index[n] for n in body_mass),
        "laws": tuple(LAWS),
        "quantities": tuple(CABLE_QUANTITIES),
        "cables": tuple(cables),
        "selectors": selectors,
        "values": values,
        "fixed_laws": tuple(fixed_laws) if fixed_laws else None,
    }


@dataclass(frozen=True, eq=False)
class InputLayout:
    """Where each input sits in p (see the module docstring). Arrays are read-only."""

    size: int
    gravity: slice
    node_mass: np.ndarray  # (n_nodes,) indices
    body_mass: np.ndarray  # (n_bars + n_plates,) indices
    laws: tuple[str, ...]
    quantities: tuple[str, ...]
    cables: tuple[str, ...]
    selectors: np.ndarray  # (NC, n_laws) indices, -1 where the law is fixed
    values: np.ndarray  # (NC, n_quantities) indices, -1 where not an input
    fixed_laws: tuple[str, ...] | None

    @classmethod
    def from_literal(cls, literal: dict) -> InputLayout:
        if tuple(literal["laws"]) != LAWS or tuple(literal["quantities"]) != CABLE_QUANTITIES:
            raise ValueError(
                f"the module's layout has laws {literal['laws']} and quantities "
                f"{literal['quantities']}, prismgen has {LAWS} and {CABLE_QUANTITIES}: "
                "regenerate it"
            )

        def ro(a, shape):  # noqa: ANN001, ANN202
            a = np.asarray(a, dtype=np.intp).reshape(shape)
            a.setflags(write=False)
            return a

        nc = len(literal["cables"])
        return cls(
            size=int(literal["size"]),
            gravity=slice(*literal["gravity"]),
            node_mass=ro(literal["node_mass"], (-1,)),
            body_mass=ro(literal["body_mass"], (-1,)),
            laws=LAWS,
            quantities=CABLE_QUANTITIES,
            cables=tuple(literal["cables"]),
            selectors=ro(literal["selectors"], (nc, len(LAWS))),
            values=ro(literal["values"], (nc, len(CABLE_QUANTITIES))),
            fixed_laws=tuple(literal["fixed_laws"]) if literal.get("fixed_laws") else None,
        )

    # ------------------------------------------------------------------ names <-> indices
    @property
    def n_cables(self) -> int:
        return len(self.cables)

    @property
    def has_selectors(self) -> bool:
        """False when every cable's law is fixed by the formulation."""
        return self.fixed_laws is None

    def cable_index(self, cable: int | str) -> int:
        return cable if isinstance(cable, int | np.integer) else self.cables.index(cable)

    def law_index(self, law: str) -> int:
        try:
            return self.laws.index(law)
        except ValueError:
            raise KeyError(f"unknown cable law {law!r} (known: {', '.join(self.laws)})") from None

    def selector_index(self, cable: int | str, law: str) -> int:
        """Index in p of a cable's selector for `law`."""
        i = int(self.selectors[self.cable_index(cable), self.law_index(law)])
        if i < 0:
            raise KeyError(f"cable {cable!r} has a fixed law ({self.fixed_laws})")
        return i

    def value_index(self, cable: int | str, quantity: str) -> int:
        """Index in p of a cable's value of `quantity` ("tension", "rest_length", ...)."""
        i = int(self.values[self.cable_index(cable), self.quantities.index(quantity)])
        if i < 0:
            raise KeyError(f"cable {cable!r} takes no {quantity} input")
        return i

    def cable_inputs(self, cable: int | str | None = None) -> np.ndarray:
        """Indices in p of one cable's selectors and values (of every cable's when None)."""
        rows = slice(None) if cable is None else [self.cable_index(cable)]
        idx = np.concatenate([self.selectors[rows].ravel(), self.values[rows].ravel()])
        return np.sort(idx[idx >= 0])

    @property
    def law_selectors(self) -> np.ndarray:
        """Indices in p of every cable's law selectors (cable-major), empty when fixed."""
        s = self.selectors.ravel()
        return s[s >= 0]

    def is_cable_input(self, indices: Sequence[int] | np.ndarray) -> bool:
        """True when every index is one of the cables' selectors or values."""
        return bool(np.isin(np.asarray(indices, dtype=np.intp), self.cable_inputs()).all())

    # ------------------------------------------------------------------ reading p
    def weights(self, p: np.ndarray) -> np.ndarray:
        """The selectors' values, shape (..., NC, n_laws) (fixed laws as 0/1)."""
        p = np.asarray(p)
        if self.has_selectors:
            return p[..., self.selectors]
        w = np.zeros(p.shape[:-1] + self.selectors.shape)
        for c, law in enumerate(self.fixed_laws):
            w[..., c, self.law_index(law)] = 1.0
        return w

    def cable_values(self, p: np.ndarray) -> np.ndarray:
        """Every cable's values, shape (..., NC, n_quantities) (0 where not an input)."""
        p = np.asarray(p)
        out = p[..., np.maximum(self.values, 0)]
        return np.where(self.values >= 0, out, 0.0)

    def weight(self, p: np.ndarray, law: str) -> np.ndarray:
        """Every cable's selector for `law` at inputs p, shape (..., NC)."""
        return self.weights(p)[..., self.law_index(law)]

    def value(self, p: np.ndarray, quantity: str) -> np.ndarray:
        """Every cable's value of `quantity` at inputs p, shape (..., NC)."""
        return self.cable_values(p)[..., self.quantities.index(quantity)]

    def selected(self, p: np.ndarray) -> np.ndarray:
        """Which law each cable obeys at inputs p: bool, shape (..., NC, n_laws)."""
        return self.weights(p) > SELECTED

    def has_law(self, p: np.ndarray, law: str) -> np.ndarray:
        """Which cables obey `law` at inputs p: bool, shape (..., NC)."""
        return self.weight(p, law) > SELECTED

    def laws_of(self, p: np.ndarray) -> list[str]:
        """The law each cable's selectors encode at inputs p (one configuration)."""
        w = self.weights(np.asarray(p))
        return [self.laws[i] for i in np.argmax(w, axis=-1).tolist()]

    def prescribed_tensions(self, p: np.ndarray, lengths: np.ndarray) -> np.ndarray:
        """Per cable the tension its law prescribes at `lengths` (0 where the law leaves it
        to the statics), weighted by the selectors: shape (..., NC)."""
        w = self.weights(p)
        v = self.cable_values(p)
        vals = [v[..., j] for j in range(len(self.quantities))]
        out = np.zeros(np.broadcast_shapes(w.shape[:-1], np.shape(lengths)))
        for k, law in enumerate(self.laws):
            t = LAW_TABLE[law].fixed_tension(lengths, *vals)
            if t is not None:
                out = out + w[..., k] * t
        return out

    @functools.cached_property
    def holding_laws(self) -> np.ndarray:
        """Indices (in `laws`) of the laws that hold a length and leave the tension to the
        statics (the rule book's laws that prescribe no tension)."""
        return np.array(
            [k for k, law in enumerate(self.laws) if not LAW_TABLE[law].prescribes_tension],
            dtype=np.intp,
        )

    def holds_length(self, p: np.ndarray) -> np.ndarray:
        """Which cables obey a law that holds their length (a constraint, its tension left
        to the statics) at inputs p: bool, shape (..., NC)."""
        cols = self.holding_laws
        p = np.asarray(p)
        if self.has_selectors:
            return (p[..., self.selectors[:, cols]] > SELECTED).any(axis=-1)
        return (self.weights(p)[..., cols] > SELECTED).any(axis=-1)

    # ------------------------------------------------------------------ writing p
    def set_law(self, p: np.ndarray, cable: int | str, law: str) -> None:
        """Select `law` for a cable in p (in place; its values stay as they are)."""
        c = self.cable_index(cable)
        if not self.has_selectors:
            raise KeyError(f"cable {self.cables[c]!r} has a fixed law ({self.fixed_laws[c]})")
        p[..., self.selectors[c]] = 0.0
        p[..., self.selector_index(c, law)] = 1.0

    def set_tension(self, p: np.ndarray, cable: int | str, tension: float) -> None:
        """Make a cable tension-controlled at `tension` in p (in place; a slack spring is
        set_tension(p, c, 0.0))."""
        self.set_law(p, cable, "tension")
        p[..., self.value_index(cable, "tension")] = tension

    def copy_cable(self, p: np.ndarray, source: np.ndarray, cable: int | str) -> None:
        """Copy one cable's law selectors and values from `source` into p (in place)."""
        cols = self.cable_inputs(cable)
        p[..., cols] = source[..., cols]


_LAYOUTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
_BY_LITERAL: dict[int, tuple[dict, InputLayout]] = {}


def layout_of(module: ModuleType) -> InputLayout:
    """The input layout of a generated module (or of a view of one), built once per module."""
    try:
        return _LAYOUTS[module]
    except (KeyError, TypeError):
        pass
    literal = module.INPUT_LAYOUT
    hit = _BY_LITERAL.get(id(literal))  # views of a module share its literal
    if hit is None or hit[0] is not literal:
        hit = (literal, InputLayout.from_literal(literal))
        _BY_LITERAL[id(literal)] = hit
    try:
        _LAYOUTS[module] = hit[1]
    except TypeError:
        pass
    return hit[1]
