"""The general formulation: any topology's statics as one law-generic residual.

Minimal coordinates and node kinematics come from prismgen.symbolic.derive; this module turns
them into the printed module: straight-line kinematics (sympy CSE) with first and second
derivatives, its tables and INPUT_LAYOUT (prismgen.symbolic.spec), and an unrolled scalar
residual for the solver's hot path. The assembly (the chain rule through segment lengths,
the cable laws, the batched forms) is not printed: the module binds
prismgen.symbolic.runtime.GeneralAssembly to its tables (`BINDINGS`). See docs/formulation.md.

It implements the formulation interface of prismgen.symbolic.formulation (`FORMULATION`); it imports
the printer and the spec, never the statics.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from prismgen.model.topology import Topology
from prismgen.symbolic.derive import SymbolicModel, build_model
from prismgen.symbolic.formulation import FORMULATION_SOURCES
from prismgen.symbolic.printer import fmt_list, print_function
from prismgen.symbolic.spec import layout_literal


@dataclass
class KinematicSpec:
    """The expressions to print and where each value goes (flat array indices)."""

    exprs: list[sp.Expr]
    n_idx: list[int]  # value index -> flat index into N (n_points*3)
    j_idx: list[int]
    h_src: list[int]  # for H scatter: value index (duplicates for the mirrored half)
    h_idx: list[int]
    n_n: int
    n_j: int
    defs: list[tuple[sp.Symbol, sp.Expr]]  # intermediate symbols the exprs use, in order


def kinematic_spec(model: SymbolicModel) -> KinematicSpec:
    """Positions, Jacobians and Hessians of every point, with the chain rule through the
    plates' rotation matrices.

    A point is linear in its plate's rotation matrix R, and R is a rational function of the
    plate's three rotation coordinates: differentiating the composed expression with sympy
    is slow (quotients) and its trees are large. Instead each point is differentiated with
    R's nine entries as symbols, their first and second derivatives as further symbols
    (d/dq z = D1, d/dq D1 = D2); the printed code computes those once (`defs`) and the
    points from them.
    """
    nq = model.n_q
    q = model.q
    d1: dict[tuple[sp.Symbol, int], sp.Symbol] = {}
    d2: dict[tuple[sp.Symbol, int, int], sp.Symbol] = {}
    subs: dict[sp.Symbol, sp.Expr] = {}
    rot_of: dict[sp.Symbol, list[int]] = {}
    for rot in model.rotations:
        for z, e in zip(rot.placeholders, rot.exprs):
            subs[z] = e
            rot_of[z] = rot.coordinates
            for a in rot.coordinates:
                s1 = sp.Symbol(f"D1_{z.name}_{a}", real=True)
                d1[(z, a)] = s1
                ea = sp.diff(e, q[a])
                subs[s1] = ea
                for b in rot.coordinates:
                    if (z, min(a, b), max(a, b)) not in d2:
                        s2 = sp.Symbol(f"D2_{z.name}_{min(a, b)}_{max(a, b)}", real=True)
                        d2[(z, min(a, b), max(a, b))] = s2
                        subs[s2] = sp.diff(ea, q[b])
    d1_of = {s1: (z, a) for (z, a), s1 in d1.items()}

    def total(expr: sp.Expr, a: int) -> sp.Expr:
        """d expr / d q_a, through the placeholders."""
        out = sp.diff(expr, q[a])
        for sym in expr.free_symbols:
            if sym in rot_of and a in rot_of[sym]:
                out += sp.diff(expr, sym) * d1[(sym, a)]
            elif sym in d1_of:
                z, b = d1_of[sym]
                if a in rot_of[z]:
                    out += sp.diff(expr, sym) * d2[(z, min(a, b), max(a, b))]
        return out

    exprs: list[sp.Expr] = []
    n_idx: list[int] = []
    j_vals: list[tuple[sp.Expr, int]] = []
    h_vals: list[tuple[sp.Expr, list[int]]] = []
    for k, point in enumerate(model.points):
        local = point.local if point.local is not None else point.position
        for i in range(3):
            e = local[i]
            exprs.append(e)
            n_idx.append(k * 3 + i)
            for a_pos, a in enumerate(point.deps):
                da = total(e, a)
                if da == 0:
                    continue
                j_vals.append((da, (k * 3 + i) * nq + a))
                for b in point.deps[a_pos:]:
                    dab = total(da, b)
                    if dab == 0:
                        continue
                    base = (k * 3 + i) * nq * nq
                    targets = [base + a * nq + b]
                    if a != b:
                        targets.append(base + b * nq + a)
                    h_vals.append((dab, targets))
    defs = list(subs.items())  # R entries first, then their derivatives (in that order)
    n_n = len(exprs)
    j_idx = []
    for e, idx in j_vals:
        exprs.append(e)
        j_idx.append(idx)
    n_j = len(j_idx)
    h_src: list[int] = []
    h_idx: list[int] = []
    for e, targets in h_vals:
        exprs.append(e)
        for t in targets:
            h_src.append(len(exprs) - 1 - n_n - n_j)
            h_idx.append(t)
    return KinematicSpec(exprs, n_idx, j_idx, h_src, h_idx, n_n, n_j, defs)


# The module's runtime: the assembly and the batched forms are prismgen code
# (prismgen.symbolic.runtime), bound here to the module's tables and printed kinematics.
BINDINGS = """
ASSEMBLY = GeneralAssembly(globals())
NQ, NB, NC, NP = ASSEMBLY.NQ, ASSEMBLY.NB, ASSEMBLY.NC, ASSEMBLY.NP
NX, NI = ASSEMBLY.NX, ASSEMBLY.NI
_LAW_RESIDUALS = ASSEMBLY.law_residuals
_residual_numpy = ASSEMBLY.residual_numpy
kinematics = ASSEMBLY.kinematics
kinematics_batch = ASSEMBLY.kinematics_batch
node_positions = ASSEMBLY.node_positions
node_positions_batch = ASSEMBLY.node_positions_batch
node_positions_and_cable_lengths = ASSEMBLY.node_positions_and_cable_lengths
cable_lengths = ASSEMBLY.cable_lengths
cable_lengths_batch = ASSEMBLY.cable_lengths_batch
plate_pose = plate_pose_batch = ASSEMBLY.plate_pose
residual_and_jacobians = ASSEMBLY.residual_and_jacobians
residual_D_unknowns = ASSEMBLY.residual_D_unknowns
residual_D_inputs = ASSEMBLY.residual_D_inputs
residual_batch = ASSEMBLY.residual_batch
residual_D_unknowns_batch = ASSEMBLY.residual_D_unknowns_batch
residual_D_inputs_batch = ASSEMBLY.residual_D_inputs_batch
"""


def scalar_residual_source(model: SymbolicModel, spec: KinematicSpec) -> str:
    """Straight-line float code for the residual of one configuration (the solver's hot path).

    The same equations as the vectorized assembly, unrolled over the topology's segments
    and the nonzero kinematic Jacobian entries: a dozen-odd NumPy calls per residual cost
    more than the arithmetic for robots of this size.
    """
    nq, nb, nc = model.n_q, len(model.closure_segments), len(model.cable_names)
    n_vals = spec.n_n + spec.n_j
    segs = list(model.segments) + list(model.closure_segments)
    out = [
        "def residual(x, p):",
        '    """Equilibrium residual, shape (NX,): rows = generalized forces (NQ), closure (NB),',
        "    cables (NC). Unrolled scalar code; _residual_numpy is the same in NumPy.",
        '    """',
        "    xs = numpy.asarray(x, dtype=float).tolist()",
        "    ps = numpy.asarray(p, dtype=float).tolist()",
    ]
    names = [f"v{i}" for i in range(n_vals)]
    out.append("    try:")
    body_start = len(out)
    out.append(f"    ({', '.join(names)},) = _values_nj(*xs[:{nq}])")
    g = input_layout(model)["gravity"][0]
    out.append(f"    g0, g1, g2 = ps[{g}], ps[{g + 1}], ps[{g + 2}]")
    for s, (a, b) in enumerate(segs):
        for i in range(3):
            out.append(f"    d{s}_{i} = v{3 * a + i} - v{3 * b + i}")
        out.append(f"    l{s} = math.sqrt(d{s}_0 * d{s}_0 + d{s}_1 * d{s}_1 + d{s}_2 * d{s}_2)")
        if s < len(model.segments):
            w = f"xs[{nq + nb + model.segment_cable[s]}]"
        else:
            w = f"xs[{nq + s - len(model.segments)}]"
        out.append(f"    f{s} = {w} / l{s}")
    # generalized-force coefficient of each point component that has Jacobian entries
    used = sorted({idx // nq for idx in spec.j_idx})
    for flat in used:
        k, i = divmod(flat, 3)
        terms = [f"f{s} * d{s}_{i}" for s, (a, _) in enumerate(segs) if a == k]
        terms += [f"-f{s} * d{s}_{i}" for s, (_, b) in enumerate(segs) if b == k]
        mass = [f"ps[{j}] * {w!r}" for j, w in model.point_mass_map[k]]
        if mass:
            terms.append(f"-({' + '.join(mass)}) * g{i}")
        expr = " + ".join(terms).replace("+ -", "- ") if terms else "0.0"
        out.append(f"    c{flat} = {expr}")
    rows = []
    for a in range(nq):
        terms = [
            f"c{idx // nq} * v{spec.n_n + j}" for j, idx in enumerate(spec.j_idx) if idx % nq == a
        ]
        rows.append(" + ".join(terms) if terms else "0.0")
    for b, length in enumerate(model.closure_lengths):
        rows.append(f"l{len(model.segments) + b} - {float(length)!r}")
    # the cable rows sum_k w_k r_k: r_k the laws of prismgen.model.quantities.LAW_TABLE,
    # called through the runtime (_LAW_RESIDUALS, in the layout's law order)
    layout = input_layout(model)
    out.append(f"    ({''.join(f'law{k}, ' for k in range(len(layout['laws'])))}) = _LAW_RESIDUALS")
    for c in range(nc):
        segs_c = [f"l{s}" for s, cc in enumerate(model.segment_cable) if cc == c]
        out.append(f"    L{c} = {' + '.join(segs_c) if segs_c else '0.0'}")
        args = ", ".join(
            [f"xs[{nq + nb + c}]", f"L{c}"] + [f"ps[{i}]" for i in layout["values"][c]]
        )
        # an unselected law adds nothing: its residual is not evaluated
        terms = [
            f"(ps[{si}] * law{k}({args}) if ps[{si}] else 0.0)"
            for k, si in enumerate(layout["selectors"][c])
        ]
        rows.append(" + ".join(terms))
    out.append("    return numpy.array([")
    out += [f"        {r}," for r in rows]
    out.append("    ])")
    out[body_start:] = ["    " + ln for ln in out[body_start:]]
    out += [
        "    except (ValueError, OverflowError, ZeroDivisionError):",
        "        # a zero-length segment or non-finite input: nan, as the NumPy form gives",
        "        return numpy.full(NX, numpy.nan)",
    ]
    return "\n".join(out) + "\n"


def render_body(topology: Topology, model: SymbolicModel | None = None) -> str:
    """The body of the generated module for the general formulation (codegen adds the banner)."""
    model = model or build_model(topology)
    spec = kinematic_spec(model)
    pos_exprs = spec.exprs[: spec.n_n]

    def func(name: str, exprs: list[sp.Expr], batch: bool) -> str:
        return print_function(name, model.q, exprs, batch, spec.defs)

    consts = [
        f"COORDINATE_NAMES = {fmt_list(model.coordinate_names)}",
        f"UNKNOWN_NAMES = {fmt_list(model.unknown_names)}",
        f"INPUT_NAMES = {fmt_list(model.input_names)}",
        f"NODE_NAMES = {fmt_list(model.node_names)}",
        f"POINT_NAMES = {fmt_list([p.name for p in model.points])}",
        f"CABLE_NAMES = {fmt_list(model.cable_names)}",
        f"CLOSURE_NAMES = {fmt_list(model.closure_names)}",
        f"PLATE_NAMES = {fmt_list(model.plate_names)}",
        f"PLATE_COORD_INDEX = {fmt_list([model.plate_coordinate_index[p] for p in model.plate_names])}",
        f"SEGMENTS = {fmt_list(model.segments)}",
        f"SEGMENT_CABLE = {fmt_list(model.segment_cable)}",
        f"CLOSURE_SEGMENTS = {fmt_list(model.closure_segments)}",
        f"CLOSURE_LENGTHS = {fmt_list(model.closure_lengths)}",
        f"POINT_MASS_MAP = {fmt_list([tuple(m) for m in model.point_mass_map])}",
        f"INPUT_LAYOUT = {input_layout(model)!r}",
        f"N_N = {spec.n_n}",
        f"N_J = {spec.n_j}",
        f"N_IDX = {fmt_list(spec.n_idx)}",
        f"J_IDX = {fmt_list(spec.j_idx)}",
        f"H_IDX = {fmt_list(spec.h_idx)}",
        f"H_SRC = {fmt_list(spec.h_src)}",
    ]
    doc = _docstring(model)
    body = "\n".join(
        [
            doc,
            "import math",
            "",
            "import numpy",
            "",
            "from prismgen.symbolic.runtime import GeneralAssembly",
            "",
            "\n".join(consts),
            "",
            "",
            func("_values", spec.exprs, False),
            "",
            func("_values_batch", spec.exprs, True),
            "",
            func("_positions", pos_exprs, False),
            "",
            func("_positions_batch", pos_exprs, True),
            "",
            func("_values_nj", spec.exprs[: spec.n_n + spec.n_j], False),
            scalar_residual_source(model, spec),
            BINDINGS,
        ]
    )
    return body


def input_layout(model: SymbolicModel) -> dict:
    """The module's INPUT_LAYOUT (prismgen.symbolic.spec): where each input sits in p."""
    return layout_literal(
        model.input_names,
        model.cable_names,
        node_mass=[f"{n}.mass" for n in model.node_names],
        body_mass=[f"{b.name}.mass" for b in model.topology.bars]
        + [f"{pl}.mass" for pl in model.plate_names],
    )


def _docstring(model: SymbolicModel) -> str:
    def block(title: str, names: list[str]) -> str:
        return f"{title}:\n" + "\n".join(f"    {i:3d}  {n}" for i, n in enumerate(names))

    return (
        '"""Generated statics of topology "'
        + model.topology.name
        + '" (general formulation).\n\n'
        + "Unknowns x = (coordinates, closure multipliers, cable tensions); inputs p as listed.\n"
        + "Functions: residual(x, p), residual_D_unknowns(x, p), residual_D_inputs(x, p),\n"
        + "node_positions(q), cable_lengths(q), plate_pose(q), kinematics(q), and *_batch forms\n"
        + "taking arrays with a leading axis of configurations.\n\n"
        + block("Unknowns", model.unknown_names)
        + "\n\n"
        + block("Inputs", model.input_names)
        + "\n\n"
        + block(
            "Residual rows",
            [f"force on {n}" for n in model.coordinate_names]
            + [f"closure {n}" for n in model.closure_names]
            + [f"law of cable {n}" for n in model.cable_names],
        )
        + '\n"""\n'
    )


class GeneralFormulation:
    """Formulation "general": every topology the format allows."""

    name = "general"
    sources = FORMULATION_SOURCES["general"]

    def render_body(self, topology: Topology) -> str:
        return render_body(topology)


FORMULATION = GeneralFormulation()
