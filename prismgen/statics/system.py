"""The statics model value: a topology with its generated module, options and caches.

Every statics function (prismgen.statics.equilibrium, .ik, .motion, .batch, .calibration)
takes a `System`; `prismgen.api.Robot` builds one when it loads and delegates to them.
A System also builds what a solve starts from (the input vector p, the guess x) and what
a result's lazy views are computed from (node positions, cable states, bar forces,
collisions): `EquilibriumResult.model` is the System that solved it.

The unknown vector is x = (q, closure multipliers, cable tensions) of the generated module,
the input vector p = (gravity, masses, per cable: law selectors and values).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from types import ModuleType

import numpy as np

from prismgen.errors import SolverInputError
from prismgen.model.quantities import CABLE_QUANTITIES, LAW_FIELDS, LAW_INPUT_QUANTITY, LAWS
from prismgen.model.topology import Topology
from prismgen.statics.certificate import CertificatePlan
from prismgen.statics.clearance import bar_collisions
from prismgen.statics.friction import FrictionPlan
from prismgen.statics.guess import guess_coordinates
from prismgen.statics.solver import BarState, CableState, EquilibriumResult, SolverOptions
from prismgen.symbolic.spec import layout_of


def read_values_of(topology: Topology) -> frozenset[str]:
    """The cable values `CABLE.QUANTITY` that the cables' laws in `topology` read."""
    return frozenset(f"{c.name}.{q}" for c in topology.cables for q in LAW_FIELDS[c.law])


@dataclass(eq=False)
class System:
    """A topology and its generated module (NumPy, or prismgen.fast's compiled view), with
    the solver options and what the solves reuse between calls.

    `default_result` caches `equilibrium.default_equilibrium`; `last_batch_slack` is the
    slack-spring mask of the last `batch.solve_batch` (shape (B, NC)).
    """

    topology: Topology
    module: ModuleType
    options: SolverOptions = field(default_factory=SolverOptions)
    default_result: EquilibriumResult | None = field(default=None, init=False, repr=False)
    last_batch_slack: np.ndarray | None = field(default=None, init=False, repr=False)
    _actuated: tuple[Topology, tuple[str, ...]] | None = field(default=None, init=False, repr=False)
    _friction_plans: dict = field(default_factory=dict, init=False, repr=False)
    _friction_topologies: dict = field(default_factory=dict, init=False, repr=False)
    # equilibrium._switched_inputs: (laws switched, values given) -> (topology, its p)
    switched_topologies: dict = field(default_factory=dict, init=False, repr=False)

    # -- indices, computed once ------------------------------------------------
    @functools.cached_property
    def input_index(self) -> dict[str, int]:
        """Position in p of each input name."""
        return {n: i for i, n in enumerate(self.module.INPUT_NAMES)}

    @functools.cached_property
    def law_selectors(self) -> np.ndarray:
        """Indices in p of every cable's law selectors (one per law)."""
        return layout_of(self.module).law_selectors

    @functools.cached_property
    def read_values(self) -> frozenset[str]:
        """The cable values `CABLE.QUANTITY` the cables' laws read (what a --set may give
        without switching a law)."""
        return read_values_of(self.topology)

    @functools.cached_property
    def certificate_plan(self) -> CertificatePlan:
        return CertificatePlan(self.topology, self.module)

    def friction_topology(self, keys: dict, build) -> Topology:  # noqa: ANN001
        """The topology with these friction overrides (`build(system, keys)`), made once per
        distinct set: a motion's or a viewer's every solve reuses it and its plan."""
        key = tuple(sorted((k, str(v)) for k, v in keys.items()))
        topo = self._friction_topologies.get(key)
        if topo is None:
            topo = build(self, keys)
            self._friction_topologies[key] = topo
        return topo

    def friction_plan(self, topology: Topology | None = None) -> FrictionPlan:
        """The friction tables of `topology` (default: this System's), built once per set of
        cables with friction and their models (a plan depends on nothing else)."""
        topo = topology or self.topology
        key = tuple((c.name, c.friction) for c in topo.cables if c.has_friction)
        plan = self._friction_plans.get(key)
        if plan is None:
            plan = FrictionPlan(topo, self.module)
            self._friction_plans[key] = plan
        return plan

    @functools.cached_property
    def rotation_columns(self) -> list[int]:
        """Index in x of each free plate's first rotation parameter."""
        names = list(self.module.COORDINATE_NAMES)
        return [names.index(f"{pl}.rot_x") for pl in self.module.PLATE_NAMES]

    @functools.cached_property
    def base_inputs(self) -> np.ndarray:
        """p of the file's own topology (copy before changing it)."""
        return self.input_vector(self.topology)

    # -- inputs -----------------------------------------------------------------
    def input_vector(self, topology: Topology | None = None) -> np.ndarray:
        """The generated module's input vector p for a (possibly overridden) topology."""
        topo = topology or self.topology
        mod = self.module
        values = dict.fromkeys(mod.INPUT_NAMES, 0.0)
        values["gravity.x"], values["gravity.y"], values["gravity.z"] = topo.gravity
        for n in mod.NODE_NAMES:
            values[f"{n}.mass"] = topo.node_mass(n)
        for bar in topo.bars:
            values[f"{bar.name}.mass"] = bar.mass_kg
        for pl in mod.PLATE_NAMES:
            values[f"{pl}.mass"] = topo.body(pl).mass_kg
        for cable in topo.cables:
            for law in LAWS:
                values[f"{cable.name}.w_{law}"] = 1.0 if cable.law == law else 0.0
            for qty in CABLE_QUANTITIES:
                v = cable.value(qty)
                if v is None and LAW_INPUT_QUANTITY[cable.law] == qty:
                    raise SolverInputError(
                        f"cable {cable.name}: law {cable.law} needs a value for {qty}"
                    )
                if cable.law == "spring" and qty == "stiffness" and v is None:
                    raise SolverInputError(f"cable {cable.name}: law spring needs a stiffness")
                values[f"{cable.name}.{qty}"] = 0.0 if v is None else float(v)
        return np.array([values[n] for n in mod.INPUT_NAMES])

    def laws(self, p: np.ndarray) -> list[str]:
        """Each cable's law as encoded in an input vector p (its largest selector)."""
        return layout_of(self.module).laws_of(p)

    def actuated_inputs(
        self, topology: Topology | None = None, p: np.ndarray | None = None
    ) -> list[str]:
        """Input names of the actuated cables, with the quantity their law controls.

        The law is the topology's, or the one encoded in an input vector `p` (a result's).
        Remembered for the last topology object (topologies are immutable; a motion or an
        IK kernel passes the same one at every step).
        """
        topo = topology or self.topology
        if p is None and self._actuated is not None and self._actuated[0] is topo:
            return list(self._actuated[1])
        laws = dict(zip(self.module.CABLE_NAMES, self.laws(p))) if p is not None else None
        names = []
        for item in topo.inputs:
            cable, _, qty = item.rpartition(".")
            law = laws[cable] if laws else topo.cable(cable).law
            names.append(f"{cable}.{LAW_INPUT_QUANTITY[law]}" if qty in CABLE_QUANTITIES else item)
        if p is None:
            self._actuated = (topo, tuple(names))
        return names

    # -- guesses ----------------------------------------------------------------
    def initial_x(self, topology: Topology | None = None) -> np.ndarray:
        """Unknowns from the topology's initial guess; multipliers by least squares.

        Plates: position and x-y-z Euler angles from the guess (converted to rotation
        parameters). Rooted bars: joint angles from the guess, or aimed at the guessed tip.
        Pointed and cable-held ("free" kind) bars: end points from initial_guess.nodes, else
        straight along their zero direction from the root.
        """
        topo = topology or self.topology
        q = guess_coordinates(topo, self.module.COORDINATE_NAMES)  # prismgen.statics.guess
        return self.multipliers_for(q, self.input_vector(topo))

    def multipliers_for(self, q: np.ndarray, p: np.ndarray) -> np.ndarray:
        """x for coordinates q: given tensions where the law fixes them, the rest by least squares."""
        mod = self.module
        x = np.zeros(mod.NX)
        x[: mod.NQ] = q
        layout = layout_of(mod)
        x[mod.NQ + mod.NB :] = layout.prescribed_tensions(p, mod.cable_lengths(q))
        held = np.flatnonzero(layout.has_law(p, "length"))
        unknown = [mod.NQ + i for i in range(mod.NB)] + (mod.NQ + mod.NB + held).tolist()
        if unknown:
            r, jx = mod.residual_and_jacobians(x, p)
            a = jx[: mod.NQ][:, unknown]
            sol, *_ = np.linalg.lstsq(a, -r[: mod.NQ], rcond=None)
            x[unknown] += sol
        return x

    # -- a result's lazy views (solver.PostureModel) -----------------------------
    def posture(
        self, x: np.ndarray, p: np.ndarray
    ) -> tuple[dict[str, np.ndarray], dict[str, CableState]]:
        """Node positions (name -> [x, y, z] m) and cable states at unknowns x, inputs p."""
        mod = self.module
        nodes_arr, lengths = mod.node_positions_and_cable_lengths(x[: mod.NQ])
        t = x[mod.NQ + mod.NB :]
        nodes = dict(zip(mod.NODE_NAMES, nodes_arr))
        cables = {
            c: CableState(law, length, tension)
            for c, law, length, tension in zip(
                mod.CABLE_NAMES, self.laws(p), lengths.tolist(), t.tolist()
            )
        }
        return nodes, cables

    def bar_forces(
        self,
        x: np.ndarray,
        p: np.ndarray,
        nodes: dict[str, np.ndarray],
        topology: Topology,
        segment_tensions: dict[str, list[float]] | None = None,
    ) -> dict[str, BarState]:
        """Axial force at mid-bar (positive = compression), from node equilibrium;
        `segment_tensions` (cable -> per segment, N) where friction gives them."""
        mod = self.module
        t = x[mod.NQ + mod.NB :]
        per_seg = segment_tensions or {}
        lam = x[mod.NQ : mod.NQ + mod.NB]
        g = p[0:3]
        masses = dict(zip(mod.INPUT_NAMES, p))
        force = {n: masses[f"{n}.mass"] * g for n in mod.NODE_NAMES}
        for c, cable in enumerate(topology.cables):
            ts = per_seg.get(cable.name)
            for k, (a, b) in enumerate(cable.segments()):
                d = nodes[b] - nodes[a]
                u = d / max(np.linalg.norm(d), 1e-15)
                tk = t[c] if ts is None else ts[k]
                force[a] = force[a] + tk * u
                force[b] = force[b] - tk * u
        out: dict[str, BarState] = {}
        closure = {b: i for i, b in enumerate(mod.CLOSURE_NAMES)}
        children: dict[str, list] = {}
        for bar in topology.bars:
            if topology.bar_kind(bar) == "rooted":
                children.setdefault(bar.ends[0], []).append(bar)
        load: dict[str, np.ndarray] = {}

        def bar_weight(bar) -> np.ndarray:  # noqa: ANN001
            return masses[f"{bar.name}.mass"] * g

        def tip_load(bar) -> np.ndarray:  # noqa: ANN001
            """External force on the bar through its tip node (incl. bars hanging from it)."""
            if bar.name in load:
                return load[bar.name]
            tip = bar.ends[1]
            f = force[tip].copy()
            for child in children.get(tip, []):
                f = f + tip_load(child) + bar_weight(child)
            load[bar.name] = f
            return f

        for bar in topology.bars:
            a, b = bar.ends
            e = nodes[b] - nodes[a]
            e = e / max(np.linalg.norm(e), 1e-15)
            if bar.name in closure:
                f = -float(lam[closure[bar.name]])
            else:
                f = -float((tip_load(bar) + 0.5 * bar_weight(bar)) @ e)
            out[bar.name] = BarState((a, b), f)
        return out

    def collisions(self, nodes: dict[str, np.ndarray], topology: Topology) -> list[dict]:
        """Bar pairs closer than their diameters (prismgen.statics.clearance)."""
        return bar_collisions(topology, nodes)
