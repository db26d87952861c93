"""Fit uncertain model parameters to a measured posture by nonlinear least squares.

Every evaluation is an equilibrium solve (warm-started); the Jacobian of the node
positions with respect to the parameters comes from implicit differentiation of the
generated residual, dx/dtheta = -(dr/dx)^-1 dr/dtheta, so no finite differences.
Works for any topology and any measured node set (a lab's motion-capture CSV).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from prismgen.errors import SolverInputError
from prismgen.statics import equilibrium
from prismgen.statics.solver import EquilibriumResult
from prismgen.statics.system import System


def read_nodes_csv(path: str) -> dict[str, np.ndarray]:
    """A measured posture: CSV with header `node,x,y,z` in m. Clear errors name the line."""
    try:
        with open(path, newline="") as fh:
            rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith("#")]
    except (OSError, UnicodeDecodeError) as exc:
        raise SolverInputError(f"{path}: cannot read: {exc}") from None
    if not rows or [c.strip() for c in rows[0]] != ["node", "x", "y", "z"]:
        raise SolverInputError(f"{path}:1: header must be node,x,y,z (metres)")
    out: dict[str, np.ndarray] = {}
    for ln, row in enumerate(rows[1:], start=2):
        if len(row) != 4:
            raise SolverInputError(f"{path}:{ln}: expected 4 values (node,x,y,z), got {len(row)}")
        try:
            xyz = np.array([float(v) for v in row[1:]])
        except ValueError:
            raise SolverInputError(
                f"{path}:{ln}: coordinates of {row[0]!r} are not numbers"
            ) from None
        if not np.all(np.isfinite(xyz)):
            raise SolverInputError(f"{path}:{ln}: coordinates of {row[0]!r} are not finite")
        if row[0].strip() in out:
            raise SolverInputError(f"{path}:{ln}: node {row[0]!r} listed twice")
        out[row[0].strip()] = xyz
    if not out:
        raise SolverInputError(f"{path}: no nodes")
    return out


def tie_parameters(
    params: Sequence[str], ties: Sequence[Sequence[str]]
) -> tuple[list[str], dict[str, list[str]]]:
    """The fitted parameters and `calibrate`'s `tied` mapping when each group of `ties`
    shares one value: a group's members are among `params`, of one quantity (the part after
    the dot, so one unit), at least two, and no parameter is in two groups. A group is
    fitted as one parameter named by its members joined with '=' (`p1.tension=p2.tension`),
    where the first of its members stands in `params`."""
    where: dict[str, int] = {}
    for k, group in enumerate(ties):
        members = list(group)
        label = ",".join(members)
        if len(members) < 2:
            raise SolverInputError(f"tie {label!r}: ties at least two parameters to one value")
        for m in members:
            if m not in params:
                raise SolverInputError(
                    f"tie {label!r}: {m!r} is not among the fitted parameters "
                    f"({', '.join(params)}); add it to the parameters"
                )
            if m in where:
                first = ",".join(ties[where[m]]) if where[m] != k else label
                raise SolverInputError(
                    f"tie {label!r}: {m!r} is already tied (in {first!r}); "
                    "a parameter is in one tie at most"
                )
            where[m] = k
        fields = {m.rpartition(".")[2] for m in members}
        if len(fields) > 1:
            raise SolverInputError(
                f"tie {label!r}: tied parameters share one value, so they must be one "
                f"quantity (got {', '.join(sorted(fields))})"
            )
    tied = {"=".join(group): list(group) for group in ties}
    fitted: list[str] = []
    for name in params:
        if name not in where:
            fitted.append(name)
        elif "=".join(ties[where[name]]) not in fitted:
            fitted.append("=".join(ties[where[name]]))
    return fitted, tied


@dataclass
class CalibrationResult:
    """A fit's values with standard errors, correlations and node errors.

    Node errors are distances (m) per measured free node; `mean_*` and `max_*` summarise
    them (the report's statistic); `rms_*` is the RMS over coordinates (what least squares
    minimises), kept for the command line.
    """

    parameters: list[str]
    nominal: dict[str, float]
    values: dict[str, float]
    standard_errors: dict[str, float]
    identifiable: dict[str, bool]
    singular_values: list[float]
    weakest_direction: dict[str, float]
    nodes_used: list[str]
    errors_before_m: dict[str, float]
    errors_after_m: dict[str, float]
    rms_before_m: float
    rms_after_m: float
    converged: bool
    message: str
    evaluations: int
    result: EquilibriumResult | None = None
    leave_one_out: dict[str, float] = field(default_factory=dict)
    correlations: dict[str, dict[str, float]] = field(default_factory=dict)
    at_bound: list[str] = field(default_factory=list)
    tied: dict[str, list[str]] = field(default_factory=dict)

    @property
    def mean_before_m(self) -> float:
        return float(np.mean(list(self.errors_before_m.values())))

    @property
    def mean_after_m(self) -> float:
        return float(np.mean(list(self.errors_after_m.values())))

    @property
    def max_before_m(self) -> float:
        return float(np.max(list(self.errors_before_m.values())))

    @property
    def max_after_m(self) -> float:
        return float(np.max(list(self.errors_after_m.values())))

    def to_json(self) -> dict:
        return {
            "parameters": self.parameters,
            "tied": self.tied,
            "nominal": self.nominal,
            "values": self.values,
            "standard_errors": self.standard_errors,
            "correlations": self.correlations,
            "identifiable": self.identifiable,
            "at_bound": self.at_bound,
            "singular_values": self.singular_values,
            "weakest_direction": self.weakest_direction,
            "nodes_used": self.nodes_used,
            "errors_before_m": self.errors_before_m,
            "errors_after_m": self.errors_after_m,
            "mean_before_m": self.mean_before_m,
            "max_before_m": self.max_before_m,
            "mean_after_m": self.mean_after_m,
            "max_after_m": self.max_after_m,
            "rms_coordinate_error_before_m": self.rms_before_m,
            "rms_coordinate_error_after_m": self.rms_after_m,
            "converged": self.converged,
            "message": self.message,
            "evaluations": self.evaluations,
            "leave_one_out_m": self.leave_one_out,
        }


class _Problem:
    def __init__(
        self,
        system: System,
        measured: Mapping[str, np.ndarray],
        params: Sequence[str],
        start: EquilibriumResult,
        nodes: Sequence[str],
        tied: Mapping[str, Sequence[str]] | None = None,
    ):
        mod = system.module
        self.system, self.mod = system, mod
        self.params = list(params)
        self.pidx: list[list[int]] = []
        for name in self.params:
            members = list((tied or {}).get(name, [name]))
            for m in members:
                if m not in mod.INPUT_NAMES:
                    raise SolverInputError(
                        f"calibration parameter {m!r} is not an input of the model"
                    )
            self.pidx.append([mod.INPUT_NAMES.index(m) for m in members])
        self.nodes = list(nodes)
        self.nidx = [mod.NODE_NAMES.index(n) for n in self.nodes]
        self.target = np.concatenate([np.asarray(measured[n], dtype=float) for n in self.nodes])
        self.p0 = start.p.copy()
        self.last = start
        self.evaluations = 0

    def solve(self, theta: np.ndarray) -> EquilibriumResult | None:
        p = self.p0.copy()
        for k, idx in enumerate(self.pidx):
            p[idx] = theta[k]
        res = equilibrium.solve_warm(self.system, self.last, p)
        self.evaluations += 1
        if not res.converged:
            return None
        out = equilibrium.build_result(self.system, res, p, self.system.topology, stability=False)
        self.last = out
        return out

    def nodes_of(self, res: EquilibriumResult) -> np.ndarray:
        return np.concatenate([res.nodes[n] for n in self.nodes])

    def residual(self, theta):
        res = self.solve(theta)
        if res is None:
            return np.full(self.target.size, 1.0)  # no equilibrium there: a 1 m penalty
        return self.nodes_of(res) - self.target

    def jacobian(self, theta):
        res = self.last
        mod = self.mod
        _, jx, jp = mod.residual_and_jacobians(res.x, res.p, True)
        jt = np.stack([jp[:, idx].sum(axis=1) for idx in self.pidx], axis=1)
        dx = -np.linalg.lstsq(jx, jt, rcond=None)[0]
        _, jn, _ = mod.kinematics(res.x[: mod.NQ])
        jn = jn[self.nidx].reshape(len(self.nidx) * 3, mod.NQ)
        return jn @ dx[: mod.NQ]


def calibrate(
    system: System,
    measured: Mapping[str, np.ndarray],
    params: Sequence[str],
    start: EquilibriumResult,
    nodes: Sequence[str] | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    leave_one_out: bool = False,
    tied: Mapping[str, Sequence[str]] | None = None,
) -> CalibrationResult:
    """Fit `params` (input names, e.g. s.length, p1.tension, a1.tension) so that the model's
    nodes match `measured` (m). Only free nodes are fitted (fixed base nodes carry no
    information about the parameters). `tied` names a parameter that sets several inputs
    to one value ({"p.tension": ["p1.tension", "p2.tension", "p3.tension"]}). Standard
    errors and correlations from the Jacobian at the optimum; a parameter is reported not
    identifiable when its standard error exceeds half its value's scale or the fit's
    Jacobian is rank deficient along it, and `at_bound` lists those that end on a bound.
    """
    if start.friction is not None:  # its evaluations are frictionless warm solves
        raise SolverInputError(
            "calibration fits a frictionless model: start from a solve without friction at "
            "the pulleys (--friction 0)"
        )
    mod = system.module
    fixed = {n for b in system.topology.bodies if b.kind == "fixed" for n in b.nodes}
    nodes = [n for n in (nodes or mod.NODE_NAMES) if n in measured and n not in fixed]
    unknown = [n for n in measured if n not in mod.NODE_NAMES]
    if unknown:
        raise SolverInputError(f"measured nodes not in the topology: {', '.join(unknown)}")
    if len(nodes) * 3 < len(params):
        raise SolverInputError(
            f"{len(nodes)} measured free nodes cannot determine {len(params)} parameters"
        )
    prob = _Problem(system, measured, params, start, nodes, tied)
    theta0 = np.array([float(np.mean(start.p[idx])) for idx in prob.pidx])
    lo = np.array([(bounds or {}).get(n, (0.0, np.inf))[0] for n in params])
    hi = np.array([(bounds or {}).get(n, (0.0, np.inf))[1] for n in params])
    r0 = prob.residual(theta0)
    before = _per_node(r0, nodes)
    prob.last = start
    fit = least_squares(
        prob.residual,
        theta0,
        jac=prob.jacobian,
        bounds=(lo, hi),
        x_scale="jac",
        method="trf",
        xtol=1e-10,
        ftol=1e-12,
        gtol=1e-10,
        max_nfev=200,
    )
    r = prob.residual(fit.x)
    final = prob.last
    j = prob.jacobian(fit.x)
    m, n = j.shape
    dof = max(m - n, 1)
    s2 = float(r @ r) / dof
    scale = np.maximum(np.abs(fit.x), 1e-3)
    js = j * scale  # relative sensitivities: d node / d (relative change of the parameter)
    u, sv, vt = np.linalg.svd(js, full_matrices=False)
    cov = s2 * np.linalg.pinv(j.T @ j, rcond=1e-12)
    se = np.sqrt(np.maximum(np.diag(cov), 0.0))
    with np.errstate(all="ignore"):
        corr = cov / np.outer(se, se)
    span = np.maximum(hi - lo, 1e-12)
    ends = [
        name
        for k, name in enumerate(params)
        if min(abs(fit.x[k] - lo[k]), abs(fit.x[k] - hi[k])) < 1e-6 * max(span[k], 1.0)
    ]
    # the weakest direction of the relative sensitivities, if it is 100x weaker than the best
    weak = vt[-1] if sv.size and sv[-1] < 1e-2 * sv[0] else np.zeros(n)
    ident = {
        name: bool(se[k] < 0.5 * scale[k] and abs(weak[k]) < 0.5) for k, name in enumerate(params)
    }
    out = CalibrationResult(
        parameters=list(params),
        nominal={k: float(v) for k, v in zip(params, theta0)},
        values={k: float(v) for k, v in zip(params, fit.x)},
        standard_errors={k: float(v) for k, v in zip(params, se)},
        identifiable=ident,
        singular_values=[float(v) for v in sv],
        weakest_direction={k: float(v) for k, v in zip(params, weak)},
        nodes_used=nodes,
        errors_before_m=before,
        errors_after_m=_per_node(r, nodes),
        rms_before_m=float(math.sqrt(np.mean(r0**2))),
        rms_after_m=float(math.sqrt(np.mean(r**2))),
        converged=bool(fit.success),
        message=str(fit.message),
        evaluations=prob.evaluations,
        result=final,
        correlations={
            a: {
                b: float(corr[i, j]) if np.isfinite(corr[i, j]) else float("nan")
                for j, b in enumerate(params)
            }
            for i, a in enumerate(params)
        },
        at_bound=ends,
        tied={k: list(v) for k, v in (tied or {}).items() if k in params},
    )
    if leave_one_out:
        for node in nodes:
            rest = [k for k in nodes if k != node]
            # start from the full fit: same optimum basin, fewer solves
            sub = calibrate(
                system,
                measured,
                params,
                final if final is not None else start,
                rest,
                bounds,
                tied=tied,
            )
            if sub.result is None:
                out.leave_one_out[node] = float("nan")
                continue
            out.leave_one_out[node] = float(np.linalg.norm(sub.result.nodes[node] - measured[node]))
    return out


def _per_node(r: np.ndarray, nodes: list[str]) -> dict[str, float]:
    return {n: float(np.linalg.norm(r[3 * i : 3 * i + 3])) for i, n in enumerate(nodes)}
