"""The paper's robot solved with the paper's own equations (CE1-CE6), at run time.

Loads the module that prismgen.symbolic.paper printed (never sympy) and solves it with
the same solver and result objects as the general formulation (prismgen.statics). `compare` solves both
formulations side by side.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping

import numpy as np

from prismgen.errors import PrismgenError, SolverInputError
from prismgen.fast import kernels as fast
from prismgen.model.loader import load_topology
from prismgen.model.overrides import parse_gravity
from prismgen.model.paper_names import (
    BAR_ENDS,
    CABLE_NAMES,
    CE4_AS_PRINTED,
    COORDINATE_NAMES,
    GENERAL_COORDINATE,
    GENERAL_LUMPING,
    INPUT_NAMES,
    JOINT_BAR,
    LENGTH_ROW,
    LITERAL_NAMES,
    MOMENT_NAMES,
    RESIDUAL_NAMES,
    ROUTES,
    STABILITY_NOTE,
    TOP_BAR_FORCE,
    UNKNOWN_NAMES,
    check_paper_robot,
)
from prismgen.model.quantities import checked_value, input_quantity
from prismgen.model.rotations import rotation_xyz
from prismgen.model.topology import Topology
from prismgen.statics import equilibrium
from prismgen.statics import solver as S
from prismgen.statics.guess import joint_angles_toward
from prismgen.statics.system import System
from prismgen.symbolic.codegen import load_generated

PAPER_MASSES = ("m_tp", "m_L", "m_n")  # the paper's masses (kg): plate, bar, node


def _unique(values: list[float], what: str) -> float:
    if max(values) - min(values) > 1e-12:
        raise PrismgenError(f"formulation 'paper' has one {what} for all (Table 1); got {values}")
    return float(values[0])


class PaperRobot:
    """The paper's robot solved with the paper's own equations (CE1-CE6).

    Same solver (prismgen.statics.solver.newton, with its Levenberg-Marquardt fallback) and the
    same result objects as prismgen.api.Robot; `x` of a result is the paper's q. A PaperRobot
    is the `model` of its results (it computes their nodes, cables and bars).
    """

    formulation = "paper"

    def __init__(self, topology: Topology, module) -> None:
        self.topology = topology
        self.module = module
        self.options = S.SolverOptions()

    @classmethod
    def from_topology(cls, topology: Topology, regenerate: bool = True) -> PaperRobot:

        check_paper_robot(topology)
        return cls(topology, load_generated(topology, "paper", regenerate=regenerate))

    @classmethod
    def load(cls, path: str, regenerate: bool = True) -> PaperRobot:

        return cls.from_topology(load_topology(str(path)), regenerate=regenerate)

    def top_plate(self) -> str:
        return "plate"

    # -- inputs ---------------------------------------------------------------
    def default_inputs(self) -> dict[str, float]:
        topo = self.topology
        vals = {f"gravity.{c}": float(v) for c, v in zip("xyz", topo.gravity, strict=True)}
        vals["m_tp"] = topo.body("plate").mass_kg
        vals["m_L"] = _unique([b.mass_kg for b in topo.bars], "bar mass m_L")
        tips = [BAR_ENDS[b][1] for b in BAR_ENDS] + list(topo.body("plate").nodes)
        vals["m_n"] = _unique([topo.node_mass(n) for n in tips], "node mass m_n")
        for c in ("a1", "a2", "a3", "p1", "p2", "p3"):
            cab = topo.cable(c)
            if cab.law != "tension" or cab.tension_n is None:
                raise PrismgenError(
                    f"formulation 'paper' takes cable {c} as a given tension (Section 3.2); "
                    f"the topology has law {cab.law}"
                )
            vals[f"{c}.tension"] = float(cab.tension_n)
        s = topo.cable("s")
        if s.law != "length" or s.length_m is None:
            raise PrismgenError("formulation 'paper' holds the saddle length l_s (CE6, Eq. 23)")
        vals["s.length"] = float(s.length_m)
        vals["ce3.top_bar_weight_share"] = 0.0
        vals["ce4.node_weight_factor"] = 1.0
        vals["ce4.bar_weight_factor"] = 0.5
        return vals

    def input_vector(self, overrides: Mapping[str, object] | None = None) -> np.ndarray:
        """p for the topology's values with overrides (keys of INPUT_NAMES, aliases, gravity)."""
        vals = self.default_inputs()
        for key, value in (overrides or {}).items():
            if key == "gravity":
                for c, v in zip("xyz", parse_gravity(key, value), strict=True):
                    vals[f"gravity.{c}"] = v
                continue
            name = {"plate.mass": "m_tp", "node_masses.default": "m_n"}.get(key, key)
            if name.endswith(".law"):
                cable = name.rpartition(".")[0]
                want = "length" if cable == "s" else "tension"
                if str(value) != want:
                    raise SolverInputError(
                        f"--set {key}={value}: formulation 'paper' fixes {cable}'s law to {want} "
                        "(Section 3.2); use the general formulation to switch laws"
                    )
                continue
            if name not in vals:
                raise SolverInputError(
                    f"--set {key}: not an input of formulation 'paper' (inputs: "
                    + ", ".join(INPUT_NAMES)
                    + ", gravity)"
                )
            vals[name] = checked_value(
                key, value, "mass" if name in PAPER_MASSES else input_quantity(name)
            )
        return np.array([vals[n] for n in INPUT_NAMES])

    # -- guesses ---------------------------------------------------------------
    def initial_x(self, p: np.ndarray | None = None) -> np.ndarray:
        """Table 2 guess (the topology's initial_guess / initial_nodes), Eq. 16, s_s = 120 N."""
        topo = self.topology
        p = self.input_vector() if p is None else p
        x = np.zeros(len(UNKNOWN_NAMES))
        guess = topo.initial_guess
        for n in ("u_px", "u_py", "u_pz", "phi_px", "phi_py", "phi_pz"):
            x[UNKNOWN_NAMES.index(n)] = guess.get(GENERAL_COORDINATE[n], 0.0)
        u = x[12:15]
        rp = rotation_xyz(x[15:18])
        for joint, bname in JOINT_BAR.items():
            bar = topo.bar(bname)
            root, tip = bar.ends
            if tip not in topo.initial_nodes:
                continue
            if joint.startswith("0"):
                base = topo.body("base")
                parent = rotation_xyz(base.euler_xyz)
                rpos = np.array(base.position) + parent @ np.array(base.nodes[root])
            else:
                parent = rp
                rpos = u + rp @ np.array(topo.body("plate").nodes[root])
            sign = 1.0 if bar.zero_direction == "up" else -1.0
            tx, ty = joint_angles_toward(parent, rpos, topo.initial_nodes[tip], sign)
            x[UNKNOWN_NAMES.index(f"theta_{joint}y")] = ty
            x[UNKNOWN_NAMES.index(f"theta_{joint}x")] = tx
        x[18:21] = self.eq16(p)
        x[21] = 120.0  # Table 1's saddle tension
        return x

    @staticmethod
    def eq16(p: np.ndarray) -> np.ndarray:
        """Eq. 16: f = s_a + k_p l_pi + (m_tp/3 + m_L + m_n)|g|, with k_p l_pi = s_p (Eq. 18).

        Wires paired with the plate node they end at: f21 <- a2, p2; f22 <- a1, p1;
        f23 <- a3, p3 (the printed f21 <- s_a1, l_p1i gives the same for Table 1).
        """
        v = dict(zip(INPUT_NAMES, p, strict=True))
        gn = math.sqrt(v["gravity.x"] ** 2 + v["gravity.y"] ** 2 + v["gravity.z"] ** 2)
        w = (v["m_tp"] / 3 + v["m_L"] + v["m_n"]) * gn
        pairs = (("a2", "p2"), ("a1", "p1"), ("a3", "p3"))
        return np.array([v[f"{a}.tension"] + v[f"{b}.tension"] + w for a, b in pairs])

    def x_from_result(self, result: S.EquilibriumResult) -> np.ndarray:
        """The paper's q from any result (general or paper) via coordinates and bar forces."""
        x = np.zeros(len(UNKNOWN_NAMES))
        for i, n in enumerate(COORDINATE_NAMES):
            x[i] = result.coordinates[GENERAL_COORDINATE[n]]
        for k, b in enumerate(("b21", "b22", "b23")):
            x[18 + k] = result.bars[b].force_n
        x[21] = result.cables["s"].tension_n
        return x

    # -- solving ---------------------------------------------------------------
    def scale(self) -> np.ndarray:
        s = np.ones(len(RESIDUAL_NAMES))
        s[LENGTH_ROW] = S.LENGTH_ROW_SCALE
        return s

    def _newton(self, p: np.ndarray, x0: np.ndarray, literal: bool = False) -> S.NewtonResult:
        mod = self.module
        if literal:

            def fun(x):
                return mod.residual_literal(x, p), mod.residual_literal_D_unknowns(x, p)
        else:

            def fun(x):
                return mod.residual_and_jacobians(x, p)

        # the general Robot's sequence: Newton, Newton homotopy from the guess, then LM
        return S.solve_robust(fun, x0, self.scale(), self.options, len(COORDINATE_NAMES))

    def solve(
        self,
        overrides: Mapping[str, object] | None = None,
        guess: S.EquilibriumResult | np.ndarray | None = None,
        literal: bool = False,
    ) -> S.EquilibriumResult:
        """Solve CE1-CE6 for the topology's inputs with `overrides` applied.

        `guess`: a result of either formulation or a paper-ordered x; default
        `initial_x()` (Table 2, Eq. 16, s_s = 120 N). A failed solve from a converged
        result is retried by continuation in the inputs. `literal=True` solves the
        printed c1..c22 (norms, CE4's printed gravity) instead: expect no convergence.
        """
        p = self.input_vector(overrides)
        if isinstance(guess, S.EquilibriumResult):
            own = guess.x.size == len(UNKNOWN_NAMES) and guess.task == "paper"
            x0 = guess.x.copy() if own else self.x_from_result(guess)
        elif guess is not None:
            x0 = np.asarray(guess, dtype=float).copy()
        else:
            x0 = self.initial_x(p)
        res = self._newton(p, x0, literal)
        warm = isinstance(guess, S.EquilibriumResult) and guess.converged and not literal
        if not res.converged and warm and guess.task == "paper":
            res = self._continuation(x0, guess.p, p)
        return self._result(res, p, literal)

    def _continuation(self, x0: np.ndarray, p0: np.ndarray, p1: np.ndarray) -> S.NewtonResult:
        mod = self.module

        def fun_for(p):
            return lambda x: mod.residual_and_jacobians(x, p)

        return S.continuation(
            fun_for, lambda p: self.scale(), x0, p0, p1, self.options, len(COORDINATE_NAMES)
        )

    def _result(
        self, res: S.NewtonResult, p: np.ndarray, literal: bool = False
    ) -> S.EquilibriumResult:
        x = res.x
        q = x[:18]
        _, cables = self.posture(x, p)
        v = dict(zip(INPUT_NAMES, p, strict=True))
        slack = sorted(c for c, st in cables.items() if st.tension_n < -1e-9)
        reason = res.reason
        if res.converged:
            reason = f"{res.reason}; {STABILITY_NOTE}"
            if slack:
                reason = "converged, but cables " + ", ".join(slack) + " are slack (tension <= 0); "
                reason += STABILITY_NOTE
        coords = {
            GENERAL_COORDINATE[n]: float(val) for n, val in zip(COORDINATE_NAMES, q, strict=True)
        }
        return S.EquilibriumResult(
            x=x.copy(),
            p=p.copy(),
            converged=res.converged,
            iterations=res.iterations,
            residual_norm=res.residual_norm,
            reason=reason,
            coordinates=coords,
            nfev=res.nfev,
            slack=slack,
            method=res.method,
            task="paper-literal" if literal else "paper",
            inputs={n: float(v[n]) for n in ("a1.tension", "a2.tension", "a3.tension")},
            model=self,
            topology=self.topology,
        )

    # -- a result's lazy views (prismgen.statics.solver.PostureModel) -------------
    def posture(
        self, x: np.ndarray, p: np.ndarray
    ) -> tuple[dict[str, np.ndarray], dict[str, S.CableState]]:
        """Node positions and cable states at the paper's unknowns x, inputs p."""
        mod, topo = self.module, self.topology
        q = x[:18]
        arr = mod.node_positions(q)
        nodes = {n: arr[i].copy() for i, n in enumerate(mod.NODE_NAMES)}
        lengths = mod.cable_lengths(q)
        tension = _tensions(x, p)
        cables = {
            c: S.CableState(topo.cable(c).law, float(lengths[i]), float(tension[c]))
            for i, c in enumerate(CABLE_NAMES)
        }
        return nodes, cables

    def bar_forces(
        self, x: np.ndarray, p: np.ndarray, nodes: dict[str, np.ndarray], topology: Topology
    ) -> dict[str, S.BarState]:
        """f21..f23 from the unknowns; the bottom bars' mid-bar axial force from their tips'
        loads (CE1's forces, Eqs. 7-9); positive = compression."""
        v = dict(zip(INPUT_NAMES, p, strict=True))
        tension = _tensions(x, p)
        bars = {}
        g = p[0:3]
        tip_weight = (v["m_n"] + 0.5 * v["m_L"]) * g
        for bname, (root, tip) in BAR_ENDS.items():
            if bname in TOP_BAR_FORCE:
                force = float(x[UNKNOWN_NAMES.index(TOP_BAR_FORCE[bname])])
            else:
                load = tip_weight.copy()
                for c, route in ROUTES.items():
                    nxt = route[1:] + (route[:1] if c == "s" else ())
                    segs = list(zip(route[: len(nxt)], nxt, strict=True))
                    for a, b in segs:
                        for here, there in ((a, b), (b, a)):
                            if here == tip:
                                d = nodes[there] - nodes[here]
                                load += tension[c] * d / np.linalg.norm(d)
                e = nodes[tip] - nodes[root]
                force = float(-load @ (e / np.linalg.norm(e)))
            bars[bname] = S.BarState((root, tip), force)
        return bars

    def collisions(self, nodes: dict[str, np.ndarray], topology: Topology) -> list[dict]:
        """Not checked under the paper's formulation (its results report none)."""
        return []

    def paper_coordinates(self, result: S.EquilibriumResult) -> dict[str, float]:
        """The result's unknowns under the paper's names (Section 3.3)."""
        return {n: float(val) for n, val in zip(UNKNOWN_NAMES, result.x, strict=True)}

    def ce2_moments(self, result: S.EquilibriumResult) -> dict[str, float]:
        """|T21|, |T22|, |T23| (Eqs. 11-13) and |T01..03| at a result: CE2 as a check."""
        m = self.module.joint_moments(result.x, result.p)
        return {n: float(np.linalg.norm(m[i])) for i, n in enumerate(MOMENT_NAMES)}


def _tensions(x: np.ndarray, p: np.ndarray) -> dict[str, float]:
    """Every cable's tension: the given ones from p, the saddle's s_s from x."""
    v = dict(zip(INPUT_NAMES, p, strict=True))
    tension = {c: v[f"{c}.tension"] for c in ("a1", "a2", "a3", "p1", "p2", "p3")}
    tension["s"] = float(x[21])
    return tension


# ------------------------------------------------------------------ comparison


def _node_diff_mm(a: S.EquilibriumResult, b: S.EquilibriumResult) -> dict:
    per = {n: 1e3 * (a.nodes[n] - b.nodes[n]) for n in a.nodes}
    dist = np.array([np.linalg.norm(v) for v in per.values()])
    return {
        "per_node_mm": {n: [float(c) for c in v] for n, v in per.items()},
        "max_mm": float(dist.max()),
        "rms_mm": float(np.sqrt(np.mean(dist**2))),
    }


def _summary(res: S.EquilibriumResult) -> dict:
    z = {n: float(v[2]) for n, v in res.nodes.items()}
    return {
        "converged": res.converged,
        "iterations": res.iterations,
        "residual_norm": res.residual_norm,
        "method": res.method,
        "plate_z_m": res.coordinates["plate.z"],
        "phi_z_rad": res.coordinates["plate.phi_z"],
        "bottom_tip_z_mm": 1e3 * float(np.mean([z["n11"], z["n12"], z["n13"]])),
        "top_tip_z_mm": 1e3 * float(np.mean([z["n1a"], z["n1b"], z["n1c"]])),
        "saddle_tension_n": res.cables["s"].tension_n,
        "bar_force_n": {b: st.force_n for b, st in res.bars.items()},
    }


def compare(topology: Topology, regenerate: bool = True) -> dict:
    """Solve the robot under both formulations with the topology's (Table 1) inputs.

    Variants of the paper's formulation, each solved from the Table 2 guess:
    "paper" (Eq. 15 as printed, CE4 with CE2's gravity term: the default),
    "paper+bar_weight" (Eq. 15 with the top bars' plate-side half weight: the general
    model's loads, so the two must agree to solver precision), "paper_ce4_as_printed"
    (Eqs. 19-21's -(m_n + m_L) g; CE2 then fails), and the literal system c1..c22.
    Node differences are paper minus general, in mm.
    """

    module = fast.select(load_generated(topology, "general", regenerate=regenerate))
    general = equilibrium.solve(System(topology, module))
    robot = PaperRobot.from_topology(topology, regenerate=regenerate)
    out: dict = {"general": _summary(general), "variants": {}}
    variants = {
        "paper": {},
        "paper+bar_weight": dict(GENERAL_LUMPING),
        "paper_ce4_as_printed": dict(CE4_AS_PRINTED),
    }
    solved = {}
    for name, ov in variants.items():
        res = robot.solve(overrides=ov)
        solved[name] = res
        entry = _summary(res)
        entry["overrides"] = ov
        entry["vs_general"] = _node_diff_mm(res, general)
        entry["ce2_moment_norms_nm"] = robot.ce2_moments(res)
        jac = robot.module.residual_D_unknowns(res.x, res.p)
        entry["jacobian_cond"] = float(np.linalg.cond(jac * robot.scale()[:, None]))
        out["variants"][name] = entry
    # the literal system: its residual and Jacobian at the default solution, and an LM try
    base = solved["paper"]
    lit = robot.module.residual_literal(base.x, base.p)
    jl = robot.module.residual_literal_D_unknowns(base.x, base.p) * robot.scale()[:, None]
    sv = np.linalg.svd(jl, compute_uv=False)
    lit_solve = robot.solve(literal=True)
    out["literal"] = {
        "residual_at_paper_solution": dict(
            zip(LITERAL_NAMES, (float(v) for v in lit), strict=True)
        ),
        "jacobian_singular_values_at_paper_solution": [float(s) for s in sv],
        "solve_from_table2": {
            "converged": lit_solve.converged,
            "residual_norm": lit_solve.residual_norm,
            "reason": lit_solve.reason,
            "method": lit_solve.method,
            "vs_general": _node_diff_mm(lit_solve, general),
        },
    }
    return out


def format_comparison(result: dict) -> str:
    """A short text report of compare()."""
    lines = []
    g = result["general"]
    lines.append(
        f"general: plate z {g['plate_z_m']:.4f} m, phi_z {g['phi_z_rad']:+.4f} rad, "
        f"tips {g['bottom_tip_z_mm']:.1f} / {g['top_tip_z_mm']:.1f} mm, "
        f"s_s {g['saddle_tension_n']:.2f} N"
    )
    for name, v in result["variants"].items():
        d = v["vs_general"]
        lines.append(
            f"{name}: converged {v['converged']} in {v['iterations']} ({v['method']}), plate z "
            f"{v['plate_z_m']:.4f} m, phi_z {v['phi_z_rad']:+.4f} rad, "
            f"tips {v['bottom_tip_z_mm']:.1f} / {v['top_tip_z_mm']:.1f} mm, "
            f"s_s {v['saddle_tension_n']:.2f} N, f2 {v['bar_force_n']['b21']:.2f} N; "
            f"vs general max {d['max_mm']:.4g} mm rms {d['rms_mm']:.4g} mm; "
            f"max |T2x| {max(v['ce2_moment_norms_nm'][k] for k in ('T21', 'T22', 'T23')):.3g} N m"
        )
        for n, vec in d["per_node_mm"].items():
            if not n.startswith("n0"):
                lines.append(f"    {n}: " + " ".join(f"{c:+8.3f}" for c in vec))
    lit = result["literal"]
    sv = lit["jacobian_singular_values_at_paper_solution"]
    worst = max(abs(v) for v in lit["residual_at_paper_solution"].values())
    ls = lit["solve_from_table2"]
    lines.append(
        f"literal c1..c22 at the paper solution: max |c| {worst:.3g}; "
        f"Jacobian singular values min {sv[-1]:.3g} max {sv[0]:.3g}; solve from Table 2: "
        f"converged {ls['converged']}, residual {ls['residual_norm']:.3g}"
    )
    return "\n".join(lines)


if __name__ == "__main__":  # pragma: no cover - `python -m prismgen.paper.robot [FILE]`
    path = sys.argv[1] if len(sys.argv) > 1 else "topologies/paper_triangular_2stage.yaml"
    print(format_comparison(compare(load_topology(path))))
