"""Solver benchmarks, each side by side with the baseline a user would write by hand:
scipy.optimize.root (MINPACK hybr, finite-difference Jacobian) on the generated NumPy
residual, from the same starting point, in the same process. Prints medians and ratios.

    python benchmarks/bench_solver.py [--quick]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import root

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import interleaved, table  # noqa: E402

from prismgen.api import Robot  # noqa: E402

PAPER = Path(__file__).resolve().parent.parent / "topologies" / "paper_triangular_2stage.yaml"
RIG = {
    "a1.law": "length",
    "a2.law": "length",
    "a3.law": "length",
    "p1.law": "spring",
    "p2.law": "spring",
    "p3.law": "spring",
}


class Reduced:
    """The system a user would write by hand: unknowns q, closure forces and the tensions
    of held-length cables only; given tensions and spring laws substituted as numbers."""

    def __init__(self, mod, p):
        self.mod, self.p = mod, p
        w = p[mod._CP :].reshape(mod.NC, 7)
        self.w = w
        held = [mod.NQ + mod.NB + c for c in range(mod.NC) if w[c, 2] > 0.5]
        self.unknown = np.array(list(range(mod.NQ + mod.NB)) + held)
        self.rows = self.unknown  # force rows, closure rows, held-length rows
        self.t_idx = np.arange(mod.NQ + mod.NB, mod.NX)

    def full(self, z):
        mod, w = self.mod, self.w
        x = np.zeros(mod.NX)
        x[self.unknown] = z
        lengths = mod.cable_lengths(x[: mod.NQ])
        t = x[self.t_idx]
        t = np.where(w[:, 0] > 0.5, w[:, 3], t)
        t = np.where(w[:, 1] > 0.5, w[:, 4] * (lengths - w[:, 5]), t)
        x[self.t_idx] = t
        return x

    def __call__(self, z):
        return self.mod.residual(self.full(z), self.p)[self.rows]


def baseline_solve(mod, x0, p):
    """scipy.optimize.root (hybr, finite-difference Jacobian) on the reduced NumPy residual."""
    red = Reduced(mod, p)
    sol = root(red, x0[red.unknown], method="hybr", options={"xtol": 1e-12})
    sol.x = red.full(sol.x)
    sol.success = bool(sol.success) or float(np.max(np.abs(red(sol.x[red.unknown])))) < 1e-8
    return sol


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument(
        "--quick", action="store_true", help="fewer repeats and steps (for CI smoke runs)"
    )
    args = ap.parse_args()
    reps = 15 if args.quick else 101
    robot = Robot.load(PAPER)
    mod = robot.module
    base = robot.solve()
    assert base.converged
    rows = []

    # warm solve: the next step of a motion (a1 +0.1 N), from the previous solution
    over = {"a1.tension": 65.1}
    p_new = robot.input_vector(robot.effective_topology(over))
    ours = robot.solve(over, guess=base, stability=False)
    ref = baseline_solve(mod, base.x, p_new)
    agree = float(np.max(np.abs(ours.x[: mod.NQ] - ref.x[: mod.NQ])))
    t_ours, t_base = interleaved(
        lambda: robot.solve(over, guess=base, stability=False),
        lambda: baseline_solve(mod, base.x, p_new),
        reps,
    )
    rows.append(["warm solve (a1 +0.1 N)", t_ours * 1e3, t_base * 1e3, t_base / t_ours, agree])

    # warm solve including the stability report
    t_ours2, _ = interleaved(lambda: robot.solve(over, guess=base), lambda: None, reps)
    rows.append(["warm solve + stability", t_ours2 * 1e3, t_base * 1e3, t_base / t_ours2, agree])

    # cold solve from the file's initial guess (Table 2)
    x0 = robot.initial_x()
    p0 = robot.input_vector()
    ref = baseline_solve(mod, x0, p0)
    cold = robot.solve()
    agree = (
        float(np.max(np.abs(cold.x[: mod.NQ] - ref.x[: mod.NQ]))) if ref.success else float("nan")
    )
    t_ours, t_base = interleaved(
        lambda: robot.solve(), lambda: baseline_solve(mod, x0, p0), max(5, reps // 5)
    )
    rows.append(["cold solve (Table 2 guess)", t_ours * 1e3, t_base * 1e3, t_base / t_ours, agree])
    print(f"baseline cold solve success={ref.success}: {ref.message}")
    print(f"baseline warm solve success={baseline_solve(mod, base.x, p_new).success}")

    # IK motion: 3,500 steps (35 s at 100 Hz), a 10 mm circle of the plate, rig actuation
    rig = robot.solve(RIG, guess=base)
    u0 = rig.plate_position("plate")
    n_steps = 350 if args.quick else 3500
    targets = [
        {
            "x": u0[0] + 0.01 * math.sin(2 * math.pi * k / 700),
            "y": u0[1] + 0.01 * (1 - math.cos(2 * math.pi * k / 700)),
            "z": u0[2],
        }
        for k in range(n_steps)
    ]
    t = time.perf_counter()
    res = robot.motion(targets, "inverse", overrides=RIG)
    t_motion = time.perf_counter() - t
    n_ok = sum(r.converged for r in res)
    # baseline: the same inverse problem by scipy root, warm-started, on the first 350 steps
    topo = robot.effective_topology(RIG, rig)
    p_rig = robot.input_vector(topo)
    ii = [mod.INPUT_NAMES.index(n) for n in ("a1.length", "a2.length", "a3.length")]
    tidx = [mod.UNKNOWN_NAMES.index(n) for n in ("plate.x", "plate.y", "plate.z")]
    keep = [i for i in range(mod.NX) if i not in tidx]
    red = Reduced(mod, p_rig)
    keep = [i for i in red.unknown if i not in tidx]
    z = np.concatenate([rig.x[keep], p_rig[ii]])
    n_base = min(350, n_steps)
    t = time.perf_counter()
    base_ok = 0
    for row in targets[:n_base]:
        tv = np.array([row["x"], row["y"], row["z"]])

        def f(zz, tv=tv):
            pp = p_rig.copy()
            pp[ii] = zz[len(keep) :]
            rr = Reduced(mod, pp)
            z_full = np.zeros(mod.NX)
            z_full[keep] = zz[: len(keep)]
            z_full[tidx] = tv
            return rr(z_full[rr.unknown])

        sol = root(f, z, method="hybr", options={"xtol": 1e-12})
        base_ok += bool(sol.success)
        z = sol.x
    t_base_motion = (time.perf_counter() - t) * n_steps / n_base
    rows.append(
        [
            f"IK motion {n_steps} steps (total)",
            t_motion * 1e3,
            t_base_motion * 1e3,
            t_base_motion / t_motion,
            f"{n_ok}/{n_steps} converged",
        ]
    )
    print(
        f"baseline IK motion: {base_ok}/{n_base} steps converged (timed on {n_base}, scaled to {n_steps})"
    )

    # 10,000 batched equilibria: a sweep of servo positions (active lengths +-2 mm, rig actuation)
    n_batch = 1000 if args.quick else 10000
    rng = np.random.default_rng(0)
    p_batch = np.tile(p_rig, (n_batch, 1))
    for name in ("a1.length", "a2.length", "a3.length"):
        p_batch[:, mod.INPUT_NAMES.index(name)] += rng.uniform(-0.002, 0.002, n_batch)
    t = time.perf_counter()
    xb, ok, norms = robot.solve_batch(p_batch, rig.x)
    t_batch = time.perf_counter() - t
    n_loop = 200
    t = time.perf_counter()
    loop_ok = 0
    for k in range(n_loop):
        sol = baseline_solve(mod, rig.x, p_batch[k])
        loop_ok += bool(sol.success) and np.max(np.abs(sol.x[: mod.NQ] - xb[k, : mod.NQ])) < 1e-6
    t_loop = (time.perf_counter() - t) * n_batch / n_loop
    t = time.perf_counter()
    for k in range(n_loop):
        robot._solve_p(p_batch[k], rig.x)
    t_ours_loop = (time.perf_counter() - t) * n_batch / n_loop
    rows.append(
        [
            f"{n_batch} batched equilibria",
            t_batch * 1e3,
            t_loop * 1e3,
            t_loop / t_batch,
            f"{int(ok.sum())}/{n_batch} converged; baseline agrees on {loop_ok}/{n_loop}",
        ]
    )
    rows.append(
        [
            f"{n_batch} equilibria, our scalar loop",
            t_ours_loop * 1e3,
            t_loop * 1e3,
            t_loop / t_ours_loop,
            "(extrapolated from 200)",
        ]
    )

    print()
    print(table(rows, ["case", "prismgen ms (median)", "baseline ms", "ratio", "check"]))
    print()
    print("targets: warm solve < 1 ms and >= 20x baseline; 3,500-step IK motion < 2 s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
