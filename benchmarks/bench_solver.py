"""Solver benchmarks, each side by side with scipy.optimize.root in the same process.

Two baselines, both MINPACK hybr with a finite-difference Jacobian
(scipy.optimize.approx_fprime, forward differences with an absolute step), from the same
starting point as prismgen:

- "hand-written": the residual a user writes by hand without prismgen
  (benchmarks/handwritten.py: Newton-Euler statics of the paper robot in NumPy). This is
  the baseline issue 4 names, and its target (>= 20x on the warm solve) is against it.
- "generated": prismgen's own generated residual with the given tensions substituted:
  the fastest residual an FD baseline could have, so its ratio isolates what analytic
  Jacobians and the Newton strategy alone buy.

MINPACK's built-in difference step (jac=None) is relative to |x|; at the symmetric
posture some coordinates are ~1e-17, its Jacobian is wrong and hybr stalls at the guess
(printed below), which is why both baselines pass approx_fprime as `jac`.

prismgen runs on NumPy (backend "numpy") and, with numba installed, on the compiled kernels
(backend "numba"), side by side. Targets, each printed with `met` or `MISSED`: a certified
warm solve at most 0.25 ms on NumPy and 0.1 ms on the kernels, and a 3,500-step IK motion at
most 1.2 s and 0.5 s (issue 23); a warm solve under 1 ms and at least 20x the hand-written
baseline, the faster of its two thread settings (issue 4). The whole benchmark runs with
NumPy's default threads and again, re-executed, with one (benchmarks/common.py).

    python benchmarks/bench_solver.py [--quick]
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import scipy
from scipy.optimize import approx_fprime, root

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import (  # noqa: E402
    VERDICTS,
    add_threads_child,
    faster,
    median_time,
    numpy_threads,
    rerun_other_threads,
    side_by_side,
    table,
    target_line,
    threads_note,
    verdict_summary,
    write_child_figures,
)
from handwritten import PaperRobotByHand  # noqa: E402

from prismgen.api import Robot  # noqa: E402
from prismgen.fast import kernels as fast  # noqa: E402
from prismgen.statics import equilibrium  # noqa: E402
from prismgen.symbolic.spec import layout_of  # noqa: E402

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
    """prismgen's generated residual as an FD baseline would use it: unknowns q, closure
    forces and the tensions of held-length cables; given tensions and springs substituted."""

    def __init__(self, mod, p):
        self.mod, self.p = mod, p
        lay = layout_of(mod)
        self.values = {q: lay.value(p, q) for q in ("tension", "stiffness", "rest_length")}
        held = (mod.NQ + mod.NB + np.flatnonzero(lay.has_law(p, "length"))).tolist()
        self.unknown = np.array(list(range(mod.NQ + mod.NB)) + held)
        self.rows = self.unknown  # force rows, closure rows, held-length rows
        self.t_idx = np.arange(mod.NQ + mod.NB, mod.NX)

        self.given = np.flatnonzero(lay.has_law(p, "tension"))  # tension law: the given value
        self.springs = np.flatnonzero(lay.has_law(p, "spring"))  # spring law: k (L - L0)

    def full(self, z):
        mod, v = self.mod, self.values
        x = np.zeros(mod.NX)
        x[self.unknown] = z
        t0 = mod.NQ + mod.NB
        x[t0 + self.given] = v["tension"][self.given]
        if self.springs.size:
            lengths = mod.cable_lengths(x[: mod.NQ])[self.springs]
            k, l0 = v["stiffness"][self.springs], v["rest_length"][self.springs]
            x[t0 + self.springs] = k * (lengths - l0)
        return x

    def __call__(self, z):
        return self.mod.residual(self.full(z), self.p)[self.rows]


def fd_root(f, z0):
    """scipy.optimize.root, hybr, Jacobian by forward differences (approx_fprime)."""
    return root(f, z0, jac=lambda z: approx_fprime(z, f), method="hybr")


def hand_z(hand: PaperRobotByHand, x: np.ndarray) -> np.ndarray:
    """The hand-written baseline's unknowns from prismgen's x (same coordinates)."""
    return np.concatenate([x[:18], x[18:][hand.held]])


class Baselines:
    """Both baselines for one set of inputs; each solve returns (x_prismgen_order, ok)."""

    def __init__(self, robot: Robot, p: np.ndarray, topology):
        self.mod = robot.module
        self.red = Reduced(self.mod, p)
        self.hand = PaperRobotByHand(topology)

    def generated(self, x0):
        sol = fd_root(self.red, x0[self.red.unknown])
        return self.red.full(sol.x), bool(sol.success)

    def handwritten(self, x0):
        sol = fd_root(self.hand, hand_z(self.hand, x0))
        x = np.array(x0, dtype=float)
        x[:18] = sol.x[:18]
        return x, bool(sol.success)


def agreement(mod, x, y) -> float:
    """Largest distance (m) between the nodes of two postures given by their coordinates."""
    d = mod.node_positions(x[: mod.NQ]) - mod.node_positions(y[: mod.NQ])
    return float(np.max(np.linalg.norm(d, axis=1)))


def median_run(fn, runs: int = 3):
    """(median seconds, last return value) of `runs` whole runs of fn()."""
    times, out = [], None
    for _ in range(runs):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


TARGETS = {  # issue 23 (certified warm solve, IK motion) and issue 4 (warm solve, ratio)
    "certified_numpy_ms": 0.25,
    "certified_kernels_ms": 0.1,
    "warm_ms": 1.0,
    "warm_ratio": 20.0,
    "ik_numpy_s": 1.2,
    "ik_kernels_s": 0.5,
    "friction_ratio": 3.0,  # issue 22: a warm solve with friction at most 3x the frictionless
}


def kernel_robot(robot: Robot) -> Robot | None:
    """The same robot on the compiled kernels (None without numba)."""
    if fast.numba_version() is None:
        return None
    return Robot(robot.topology, fast.reference(robot.module), backend="numba", actuation="tension")


def measure(quick: bool) -> tuple[list[str], list[list[object]], dict]:
    """Every case; returns (notes, table rows, figures)."""
    reps = 15 if quick else 101
    loaded = Robot.load(PAPER, actuation="tension")  # the paper's model (the rig: RIG)
    robot = Robot(
        loaded.topology, fast.reference(loaded.module), backend="numpy", actuation="tension"
    )
    krobot = kernel_robot(robot)
    mod = robot.module
    base = robot.solve()
    assert base.converged
    rows = []
    notes = [
        f"prismgen runs on NumPy (backend numpy) and on the compiled kernels (backend numba, "
        f"numba {fast.numba_version() or 'not installed'}; compiled or loaded from the cache "
        f"before timing); NumPy with {numpy_threads()}"
    ]
    figs: dict[str, float] = {}
    nan = float("nan")

    def kern(fn):
        """A kernel-robot callable (run once first: compiles or loads), or None."""
        if krobot is None:
            return None
        fn()
        return fn

    def timed(fns: list, n: int) -> list[float]:
        """side_by_side over the callables that exist (NaN for None)."""
        present = [f for f in fns if f is not None]
        times = iter(side_by_side(present, n))
        return [next(times) if f is not None else nan for f in fns]

    # cost of one residual evaluation of each, for the reader
    bl0 = Baselines(robot, base.p, robot.topology)
    z_h, z_g = hand_z(bl0.hand, base.x), base.x[bl0.red.unknown]
    notes.append(
        "one residual evaluation (median): hand-written "
        f"{median_time(lambda: bl0.hand(z_h), 2001) * 1e6:.1f} us, generated (reduced) "
        f"{median_time(lambda: bl0.red(z_g), 2001) * 1e6:.1f} us, prismgen residual "
        f"{median_time(lambda: mod.residual(base.x, base.p), 2001) * 1e6:.1f} us, "
        "prismgen residual + Jacobian "
        f"{median_time(lambda: mod.residual_and_jacobians(base.x, base.p), 2001) * 1e6:.1f} us"
    )

    # warm solve: the next step of a motion (a1 +0.1 N), from the previous solution
    over = {"a1.tension": 65.1}
    topo_new = robot.effective_topology(over)
    p_new = robot.input_vector(topo_new)
    bl = Baselines(robot, p_new, topo_new)
    ours = robot.solve(over, guess=base, stability=False)
    assert ours.converged
    xh, ok_h = bl.handwritten(base.x)
    xg, ok_g = bl.generated(base.x)
    sol_int = root(bl.red, base.x[bl.red.unknown], method="hybr")
    calls = [0]

    def counted_hand(z):
        calls[0] += 1
        return bl.hand(z)

    fd_root(counted_hand, hand_z(bl.hand, base.x))
    mod_calls = {"residual": 0, "jacobian": 0}
    res_fn, jac_fn = mod.residual, mod.residual_and_jacobians

    def count_res(*a, **k):
        mod_calls["residual"] += 1
        return res_fn(*a, **k)

    def count_jac(*a, **k):
        mod_calls["jacobian"] += 1
        return jac_fn(*a, **k)

    mod.residual, mod.residual_and_jacobians = count_res, count_jac
    try:
        robot.solve(over, guess=base, stability=False)
    finally:
        mod.residual, mod.residual_and_jacobians = res_fn, jac_fn
    notes.append(
        f"warm solve evaluations: prismgen {mod_calls['residual']} residuals + "
        f"{mod_calls['jacobian']} residual-and-Jacobian; the hand-written baseline {calls[0]} "
        "residuals (scipy's root also evaluates `jac` once up front to check its shape)"
    )
    notes.append(
        f"warm solve: prismgen {ours.iterations} iterations; hand-written converged={ok_h}, "
        f"generated converged={ok_g}; hybr with MINPACK's own difference step: "
        f"success={bool(sol_int.success)}, moved {agreement(mod, bl.red.full(sol_int.x), base.x) * 1e3:.3f} mm "
        f"of the {agreement(mod, ours.x, base.x) * 1e3:.3f} mm the posture moves"
    )
    # the balance certificate, part of every converged result (and of the times below)
    from prismgen.statics.certificate import certify

    q_w, nq, nb = ours.x[: mod.NQ], mod.NQ, mod.NB
    nodes_w = mod.node_positions(q_w)
    t_cert = median_time(
        lambda: certify(
            robot.system.certificate_plan, nodes_w, ours.x[nq + nb :], ours.x[nq : nq + nb], ours.p
        ),
        2001,
    )
    notes.append(
        f"balance certificate: {t_cert * 1e6:.1f} us per result (median), included in every "
        f"solve timed here; passed={ours.certificate.passed}, largest force residual "
        f"{ours.certificate.max_force_residual_n:.1e} N"
    )
    inline = PaperRobotByHand(topo_new, inline_cross=True)
    z_warm = hand_z(inline, base.x)
    xi = fd_root(inline, z_warm).x
    kbase = krobot.solve(guess=base.x) if krobot is not None else None
    k_warm = kern(lambda: krobot.solve(over, guess=kbase, stability=False))
    k_warm2 = kern(lambda: krobot.solve(over, guess=kbase))
    t_ours, t_ours2, t_hand, t_gen, t_inline, t_k, t_k2 = timed(
        [
            lambda: robot.solve(over, guess=base, stability=False),
            lambda: robot.solve(over, guess=base),
            lambda: bl.handwritten(base.x),
            lambda: bl.generated(base.x),
            lambda: fd_root(inline, z_warm),
            k_warm,
            k_warm2,
        ],
        reps,
    )
    figs.update(warm_numpy=t_ours, warm_kernels=t_k, warm_hand=t_hand)
    check = f"nodes agree to {max(agreement(mod, ours.x, xh), agreement(mod, ours.x, xg)):.1e} m"
    if krobot is not None:
        check += f"; kernels to {agreement(mod, ours.x, k_warm().x):.1e} m"
    rows.append(["warm solve (a1 +0.1 N)", t_ours, t_k, t_hand, t_gen, check])
    rows.append(["warm solve + stability", t_ours2, t_k2, t_hand, t_gen, check])
    rows.append(
        [
            "warm solve; hand-written cross products",
            t_ours,
            t_k,
            t_inline,
            t_gen,
            f"np.cross written out in the baseline; nodes agree to {agreement(mod, ours.x, xi):.1e} m",
        ]
    )

    # cold solve from the file's initial guess (Table 2)
    x0 = robot.initial_x()
    cold = robot.solve()
    bl_c = Baselines(robot, robot.input_vector(), robot.topology)
    xh, ok_h = bl_c.handwritten(x0)
    xg, ok_g = bl_c.generated(x0)
    n_cold = max(5, reps // 5)
    t_ours, t_k, t_hand, t_gen = timed(
        [
            robot.solve,
            kern(krobot.solve) if krobot is not None else None,
            lambda: bl_c.handwritten(x0),
            lambda: bl_c.generated(x0),
        ],
        n_cold,
    )
    check = (
        f"hand {'ok' if ok_h else 'FAILED'}, gen {'ok' if ok_g else 'FAILED'}; nodes agree to "
        f"{max(agreement(mod, cold.x, xh), agreement(mod, cold.x, xg)):.1e} m"
    )
    rows.append(["cold solve (Table 2 guess)", t_ours, t_k, t_hand, t_gen, check])

    # warm solve on the rig's actuation (length-held actives, spring passives): one servo step
    rig = robot.solve(RIG, guess=base)
    over_rig = dict(RIG, **{"a1.length": rig.cables["a1"].length_m + 1e-4})
    topo_rs = robot.effective_topology(over_rig, rig)
    bl_r = Baselines(robot, robot.input_vector(topo_rs), topo_rs)
    ours_r = robot.solve(over_rig, guess=rig, stability=False)
    assert ours_r.converged, ours_r.reason
    xh, ok_h = bl_r.handwritten(rig.x)
    xg, ok_g = bl_r.generated(rig.x)
    krig = krobot.solve(RIG, guess=rig.x) if krobot is not None else None
    k_rig = kern(lambda: krobot.solve(over_rig, guess=krig, stability=False))
    t_ours, t_k, t_hand, t_gen = timed(
        [
            lambda: robot.solve(over_rig, guess=rig, stability=False),
            k_rig,
            lambda: bl_r.handwritten(rig.x),
            lambda: bl_r.generated(rig.x),
        ],
        reps,
    )
    figs.update(rig_numpy=t_ours, rig_kernels=t_k, rig_hand=t_hand)
    check = (
        f"hand {'ok' if ok_h else 'FAILED'}, gen {'ok' if ok_g else 'FAILED'}; nodes agree to "
        f"{max(agreement(mod, ours_r.x, xh), agreement(mod, ours_r.x, xg)):.1e} m"
    )
    if krobot is not None:
        check += f"; kernels to {agreement(mod, ours_r.x, k_rig().x):.1e} m"
    rows.append(["warm solve, rig (a1 +0.1 mm)", t_ours, t_k, t_hand, t_gen, check])

    # the same servo step with friction at every pulley (capstan mu 0.1; issue 22), warm
    # from a friction result (the cables' state carried), beside the frictionless one
    over_fr = dict(over_rig, friction=0.1)
    fr0 = robot.solve(dict(RIG, friction=0.1), guess=rig, stability=False)
    fr1 = robot.solve(over_fr, guess=fr0, stability=False)
    assert fr0.converged and fr1.converged and fr1.certificate.passed, fr1.reason
    t_plain, t_fric = timed(
        [
            lambda: robot.solve(over_rig, guess=rig, stability=False),
            lambda: robot.solve(over_fr, guess=fr0, stability=False),
        ],
        reps,
    )
    figs.update(friction_numpy=t_fric, friction_plain=t_plain)
    slipping = sum(p.state == "slip" for p in fr1.friction.pulleys)
    rows.append(
        [
            "warm solve, rig, friction mu 0.1 (a1 +0.1 mm)",
            t_fric,
            nan,
            nan,
            nan,
            f"certified; {len(fr1.friction.pulleys)} contacts, {slipping} slipping; "
            f"frictionless side by side {t_plain * 1e3:.3f} ms",
        ]
    )

    # IK motion: 3,500 steps (35 s at 100 Hz), a 10 mm circle of the plate, rig actuation
    u0 = rig.plate_position("plate")
    n_steps = 350 if quick else 3500
    targets = [
        {
            "x": u0[0] + 0.01 * math.sin(2 * math.pi * k / 700),
            "y": u0[1] + 0.01 * (1 - math.cos(2 * math.pi * k / 700)),
            "z": u0[2],
        }
        for k in range(n_steps)
    ]
    t_motion, res = median_run(lambda: robot.motion(targets, "inverse", overrides=RIG))
    n_ok = sum(r.converged for r in res)
    t_kmotion, k_err, k_ok = nan, nan, 0
    if krobot is not None:
        krobot.motion(targets[:20], "inverse", overrides=RIG)  # compiles or loads
        t_kmotion, kres = median_run(lambda: krobot.motion(targets, "inverse", overrides=RIG))
        k_ok = sum(r.converged for r in kres)
        k_err = max(agreement(mod, a.x, b.x) for a, b in zip(res, kres))
    topo_rig = robot.effective_topology(RIG, rig)
    p_rig = robot.input_vector(topo_rig)
    n_base = 50 if quick else 350
    t_hand_motion, (ok_hand, err_hand) = median_run(
        lambda: _ik_baseline_hand(robot, topo_rig, rig, targets[:n_base], res)
    )
    t_gen_motion, (ok_gen, err_gen) = median_run(
        lambda: _ik_baseline_generated(robot, p_rig, rig, targets[:n_base], res)
    )
    scale = n_steps / n_base
    figs.update(ik_numpy=t_motion, ik_kernels=t_kmotion, ik_steps=n_steps)
    rows.append(
        [
            f"IK motion {n_steps} steps (total)",
            t_motion,
            t_kmotion,
            t_hand_motion * scale,
            t_gen_motion * scale,
            f"{n_ok}/{n_steps} converged (kernels {k_ok}, agree to {k_err:.1e} m); baselines "
            f"{ok_hand}/{n_base} (hand), {ok_gen}/{n_base} (gen), nodes agree to "
            f"{max(err_hand, err_gen):.1e} m",
        ]
    )
    notes.append(f"IK motion baselines timed on the first {n_base} steps, scaled to {n_steps}")

    # 10,000 batched equilibria: a sweep of servo positions (active lengths +-2 mm, rig actuation)
    n_batch = 1000 if quick else 10000
    rng = np.random.default_rng(0)
    p_batch = np.tile(p_rig, (n_batch, 1))
    names = ("a1.length", "a2.length", "a3.length")
    for name in names:
        p_batch[:, mod.INPUT_NAMES.index(name)] += rng.uniform(-0.002, 0.002, n_batch)
    t_batch, (xb, ok, norms) = median_run(lambda: robot.solve_batch(p_batch, rig.x))
    t_kbatch = nan
    if krobot is not None:
        krobot.solve_batch(p_batch[:64], rig.x)  # compiles or loads
        t_kbatch, _ = median_run(lambda: krobot.solve_batch(p_batch, rig.x))
    n_loop = 40 if quick else 200
    hand = PaperRobotByHand(topo_rig)
    held_idx = [mod.INPUT_NAMES.index(f"{mod.CABLE_NAMES[c]}.length") for c in hand.held]

    def loop_hand():
        agree = 0
        for k in range(n_loop):
            lengths = p_batch[k, held_idx]
            f = lambda z, lengths=lengths: hand(z, lengths)  # noqa: E731
            sol = fd_root(f, hand_z(hand, rig.x))
            agree += bool(sol.success) and agreement(mod, sol.x, xb[k]) < 1e-6
        return agree

    def loop_gen():
        agree = 0
        for k in range(n_loop):
            red = Reduced(mod, p_batch[k])
            sol = fd_root(red, rig.x[red.unknown])
            agree += bool(sol.success) and agreement(mod, red.full(sol.x), xb[k]) < 1e-6
        return agree

    def loop_ours():
        for k in range(n_loop):
            equilibrium.solve_inputs(robot.system, p_batch[k], rig.x)

    t_loop_h, agree_h = median_run(loop_hand)
    t_loop_g, agree_g = median_run(loop_gen)
    t_ours_loop, _ = median_run(loop_ours)
    t_loop_h, t_loop_g, t_ours_loop = (
        v * n_batch / n_loop for v in (t_loop_h, t_loop_g, t_ours_loop)
    )
    check = (
        f"{int(ok.sum())}/{n_batch} converged; baselines agree to 1e-6 m on "
        f"{agree_h}/{n_loop} (hand), {agree_g}/{n_loop} (gen)"
    )
    rows.append([f"{n_batch} batched equilibria", t_batch, t_kbatch, t_loop_h, t_loop_g, check])
    rows.append(
        [
            f"{n_batch} equilibria, our scalar loop",
            t_ours_loop,
            nan,
            t_loop_h,
            t_loop_g,
            f"(from {n_loop})",
        ]
    )
    notes.append(f"batched baselines timed on {n_loop} configurations, scaled to {n_batch}")
    return notes, rows, figs


def report(notes: list[str], rows: list[list[object]]) -> str:
    out = []
    for name, ours_s, kern_s, hand_s, gen_s, chk in rows:
        out.append(
            [
                name,
                ours_s * 1e3,
                "-" if math.isnan(kern_s) else kern_s * 1e3,
                hand_s * 1e3,
                hand_s / ours_s,
                gen_s * 1e3,
                gen_s / ours_s,
                chk,
            ]
        )
    header = [
        "case",
        "NumPy ms",
        "kernels ms",
        "hand-written ms",
        "ratio",
        "generated ms",
        "ratio",
        "check",
    ]
    return "\n".join(
        [
            *notes,
            "",
            table(out, header),
            "",
            "times are medians over alternating blocks of runs (benchmarks/common.py "
            "side_by_side); the motion and batch rows: median of 3 whole runs each (the "
            "baselines on a subset, scaled); ratios: the baseline over prismgen on NumPy, timed "
            "side by side in this process",
        ]
    )


def absolute_targets(figs: dict, threads: str) -> list[str]:
    """The targets on prismgen's own figures, for one thread setting."""
    k_missing = "not measured (numba not installed)"

    def kv(key: str) -> float | None:
        v = figs[key]
        return None if v is None or (isinstance(v, float) and math.isnan(v)) else v

    steps = int(figs["ik_steps"])
    ik_scale = 3500 / steps
    ik_label = "IK motion, 3,500 steps" + (
        "" if steps == 3500 else f" ({steps} steps x {ik_scale:g})"
    )
    lines = []
    for key, label in (("warm", "a1 +0.1 N"), ("rig", "servo step a1 +0.1 mm")):
        lines.append(
            target_line(
                f"certified warm solve ({label}), NumPy, {threads}",
                figs[f"{key}_numpy"] * 1e3,
                TARGETS["certified_numpy_ms"],
                "ms",
            )
        )
        k = kv(f"{key}_kernels")
        lines.append(
            target_line(
                f"certified warm solve ({label}), kernels, {threads}",
                None if k is None else k * 1e3,
                TARGETS["certified_kernels_ms"],
                "ms",
                unmeasured=k_missing,
            )
        )
    lines.append(
        target_line(
            f"warm solve with friction / frictionless (servo step), NumPy, {threads} (issue 22)",
            figs["friction_numpy"] / figs["friction_plain"],
            TARGETS["friction_ratio"],
            "x",
            fmt=".2f",
        )
    )
    lines.append(
        target_line(
            f"warm solve (a1 +0.1 N), NumPy, {threads} (issue 4)",
            figs["warm_numpy"] * 1e3,
            TARGETS["warm_ms"],
            "ms",
        )
    )
    lines.append(
        target_line(
            f"{ik_label}, NumPy, {threads}", figs["ik_numpy"] * ik_scale, TARGETS["ik_numpy_s"], "s"
        )
    )
    k = kv("ik_kernels")
    lines.append(
        target_line(
            f"{ik_label}, kernels, {threads}",
            None if k is None else k * ik_scale,
            TARGETS["ik_kernels_s"],
            "s",
            unmeasured=k_missing,
        )
    )
    return lines


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument(
        "--quick", action="store_true", help="fewer repeats and steps (for CI smoke runs)"
    )
    add_threads_child(ap)
    args = ap.parse_args()
    print(
        f"# {time.strftime('%Y-%m-%d %H:%M:%S %Z')}  Python {platform.python_version()}  "
        f"numpy {np.__version__}  scipy {scipy.__version__}  {platform.machine()}, "
        f"{os.cpu_count()} CPUs{'  (--quick)' if args.quick else ''}"
    )
    if not args.threads_child:
        print(threads_note())
    notes, rows, figs = measure(args.quick)
    print(report(notes, rows))
    print()
    threads = numpy_threads()
    for line in absolute_targets(figs, threads):
        print(line)
    if args.threads_child:
        write_child_figures(args.threads_child, figs)
        return 0
    print()
    child_text, child = rerun_other_threads(__file__, ["--quick"] if args.quick else [])
    print(f"-- the same with {child['threads']} (subprocess):")
    print(child_text.rstrip())
    print()
    # the ratio target against the faster baseline of the two thread settings
    other = child["figures"]
    hand, which = faster(figs["warm_hand"], other["warm_hand"])
    setting = (threads, child["threads"])[which]
    print(
        f"the hand-written baseline's warm solve: {hand * 1e3:.3f} ms with {setting} (the faster)"
    )
    for name, f in ((threads, figs), (child["threads"], other)):
        print(
            target_line(
                f"warm solve (a1 +0.1 N): hand-written baseline / NumPy, {name}",
                hand / f["warm_numpy"],
                TARGETS["warm_ratio"],
                "x",
                at_least=True,
                fmt=".1f",
            )
        )
    print(verdict_summary(child["verdicts"] + VERDICTS))
    return 0


def _ik_baseline_hand(robot, topo_rig, rig, targets, ours):
    """Inverse problem per step by FD root on the hand-written residual, warm-started:
    unknowns = coordinates except the plate's x, y, z, the held wires' tensions, and the
    active wires' lengths."""
    mod = robot.module
    hand = PaperRobotByHand(topo_rig)
    actives = [c for c in hand.held if mod.CABLE_NAMES[c].startswith("a")]
    n_act = len(actives)
    other = [i for i in range(18) if i not in (0, 1, 2)]
    n_t = len(hand.held)
    zz = np.concatenate(
        [
            rig.x[other],
            rig.x[18:][hand.held],
            [rig.cables[mod.CABLE_NAMES[c]].length_m for c in actives],
        ]
    )
    fixed = hand.held_length.copy()
    ok, err = 0, 0.0
    for k, row in enumerate(targets):
        tv = np.array([row["x"], row["y"], row["z"]])

        def f(v, tv=tv):
            z = np.empty(18 + n_t)
            z[0:3] = tv
            z[other] = v[: len(other)]
            z[18:] = v[len(other) : len(other) + n_t]
            lengths = fixed.copy()
            lengths[:n_act] = v[len(other) + n_t :]
            return hand(z, lengths)

        sol = fd_root(f, zz)
        ok += bool(sol.success)
        zz = sol.x
        q = np.empty(18)
        q[0:3] = tv
        q[other] = zz[: len(other)]
        err = max(err, agreement(mod, q, ours[k].x))
    return ok, err


def _ik_baseline_generated(robot, p_rig, rig, targets, ours):
    """The same inverse problem on prismgen's generated residual (Reduced)."""
    mod = robot.module
    ii = [mod.INPUT_NAMES.index(n) for n in ("a1.length", "a2.length", "a3.length")]
    tidx = [mod.UNKNOWN_NAMES.index(n) for n in ("plate.x", "plate.y", "plate.z")]
    red = Reduced(mod, p_rig)
    keep = [i for i in red.unknown if i not in tidx]
    z = np.concatenate([rig.x[keep], p_rig[ii]])
    ok, err = 0, 0.0
    for k, row in enumerate(targets):
        tv = np.array([row["x"], row["y"], row["z"]])

        def f(zz, tv=tv):
            pp = p_rig.copy()
            pp[ii] = zz[len(keep) :]
            red.p = pp  # only the held lengths change: the laws and given values stay
            z_full = np.zeros(mod.NX)
            z_full[keep] = zz[: len(keep)]
            z_full[tidx] = tv
            return red(z_full[red.unknown])

        sol = fd_root(f, z)
        ok += bool(sol.success)
        z = sol.x
        x = np.zeros(mod.NX)
        x[keep] = z[: len(keep)]
        x[tidx] = tv
        err = max(err, agreement(mod, x, ours[k].x))
    return ok, err


if __name__ == "__main__":
    sys.exit(main())
