"""The paper's reference case: reproduce Section 4 against Tables 1-3 and write a report.

`prismgen reference [--out DIR]` runs `run()` and writes report.md, report.json and the
figures. Every number in the report is computed here from the model and from the paper's
data files (prismgen.paper.data); none is copied from the paper's text.
"""

from __future__ import annotations

import dataclasses
import json
import math
import time
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares, lsq_linear

from prismgen.api import Robot
from prismgen.model.overrides import rig_actuation
from prismgen.model.rotations import rot_z
from prismgen.paper import data as paperdata
from prismgen.paper.data import ACTIVE, PASSIVE, paper_topology_path
from prismgen.paper.robot import PaperRobot
from prismgen.reference import diagnosis as D
from prismgen.reference import friction as FR
from prismgen.reference.text import STATISTIC, conclusion, render
from prismgen.sim.dynamics import servo_motion_comparison
from prismgen.statics.calibration import calibrate

CABLES = ACTIVE + PASSIVE + ("s",)
FREE_NODES = paperdata.MOVING_NODES
PASSIVE_TENSION_BOUNDS_N = (0.0, 400.0)
SADDLE_LENGTH_BOUNDS_M = (1.0, 2.5)

# The synthetic counterpart of the 35 s experiment (Section 4.2, Figure 7). The figure's
# numbers are not in the text, so these are choices, stated in the report.
MOTION_DURATION_S = 35.0
MOTION_RATE_HZ = 100.0
MOTION_PERIOD_S = 35.0  # one full revolution of the three phases over the experiment
MOTION_TENSION_AMPLITUDE_N = 0.5  # tension-driven (the paper's input variable)
MOTION_LENGTH_AMPLITUDE_M = 0.004  # position-driven (the rig's servos)
NOISE_M = 0.001  # motion-capture noise on the plate position, per axis (1 sigma)
NOISY_STEP_EVALUATIONS = 150  # evaluation budget per noisy inverse step
NOISE_EVERY = 10  # the inverse runs use every 10th sample (10 Hz) to keep the report < 1 min
FRICTION_PHASE = "friction at the pulleys"  # its phase_seconds entry (issue 22: <= 30 s CPU)


# ----------------------------------------------------------------------- helpers


def compare_nodes(model: dict[str, np.ndarray], table: dict[str, np.ndarray]) -> dict:
    """Per-node differences (model - table) in m, their norms, and the report's statistic:
    mean and max node distance over the nine moving nodes (paperdata.node_error)."""
    rows = {}
    for n in paperdata.NODE_ORDER:
        d = model[n] - table[n]
        rows[n] = {
            "model_m": model[n].tolist(),
            "table_m": table[n].tolist(),
            "difference_m": d.tolist(),
            "distance_m": float(np.linalg.norm(d)),
        }
    err = paperdata.node_error(model, table)
    return {
        "nodes": rows,
        "mean_m": err["mean_m"],
        "max_m": err["max_m"],
        "note": STATISTIC,
    }


def n1b_symmetry() -> dict:
    """Where the 3-fold symmetry puts n1b, from n1a and n1c, against both readings."""

    out = {}
    for col in ("simulation", "experiment"):
        t = paperdata.table2().column(col)
        # rotation by -120 deg maps n1a -> n1b -> n1c (the robot's own symmetry)
        from_a = rot_z(-2 * math.pi / 3) @ np.asarray(t["n1a"], dtype=float)
        from_c = rot_z(2 * math.pi / 3) @ np.asarray(t["n1c"], dtype=float)
        pred = 0.5 * (from_a + from_c)
        printed = t["n1b"]
        read = printed * np.array([-1.0, 1.0, 1.0])
        out[col] = {
            "predicted_from_n1a_m": from_a.tolist(),
            "predicted_from_n1c_m": from_c.tolist(),
            "printed_m": printed.tolist(),
            "as_read_m": read.tolist(),
            "printed_distance_to_prediction_m": float(np.linalg.norm(printed - pred)),
            "as_read_distance_to_prediction_m": float(np.linalg.norm(read - pred)),
            "printed_distance_to_n1a_m": float(np.linalg.norm(printed - t["n1a"])),
        }
    return out


def fit_geometry(
    mod, nq: int, table: dict[str, np.ndarray], q0: np.ndarray
) -> tuple[np.ndarray, dict]:
    """Coordinates whose kinematics best reproduce a table posture (free nodes, m)."""
    names = list(mod.NODE_NAMES)
    idx = [names.index(n) for n in FREE_NODES]
    target = np.concatenate([table[n] for n in FREE_NODES])

    def f(q):
        return mod.node_positions(q)[idx].ravel() - target

    sol = least_squares(f, q0[:nq], xtol=1e-12, ftol=1e-12)
    d = np.linalg.norm(sol.fun.reshape(-1, 3), axis=1)
    return sol.x, {"mean_m": float(np.mean(d)), "max_m": float(np.max(d))}


def table2_equilibrium_general(robot: Robot, table: dict[str, np.ndarray], q0: np.ndarray) -> dict:
    """Residual of the general model at the table's geometry, and best-balancing tensions."""
    mod = robot.module
    q, fit = fit_geometry(mod, mod.NQ, table, q0)
    p = robot.input_vector()
    x = robot.multipliers_for(q, p)  # given tensions from Table 1, the saddle's by least squares
    r = mod.residual(x, p)
    _, jx, jp = mod.residual_and_jacobians(x, p, True)
    # the force rows are linear in the tensions: r_q = r_q(t = 0) + G t
    t_cols = [mod.NQ + mod.NB + mod.CABLE_NAMES.index(c) for c in CABLES]
    g = jx[: mod.NQ, t_cols]
    x0 = x.copy()
    x0[mod.NQ + mod.NB :] = 0.0
    r0 = mod.residual(x0, p)[: mod.NQ]
    ls = lsq_linear(g, -r0, bounds=(0.0, np.inf))
    best = dict(zip(CABLES, (float(v) for v in ls.x)))
    r_best = r0 + g @ ls.x
    return {
        "geometry_fit": fit,
        "residual_table1": _residual_summary(r[: mod.NQ], mod.COORDINATE_NAMES),
        "saddle_tension_ls_n": float(x[mod.NQ + mod.NB + mod.CABLE_NAMES.index("s")]),
        "best_fit_tensions_n": best,
        "residual_best_fit": _residual_summary(r_best, mod.COORDINATE_NAMES),
    }


def table2_equilibrium_paper(paper_robot, table: dict[str, np.ndarray], q0: np.ndarray) -> dict:
    """The same for the paper's CE1-CE6 (unknown f21..f23, s_s by least squares)."""
    mod = paper_robot.module
    q, fit = fit_geometry(mod, 18, table, q0)
    p = paper_robot.input_vector()
    x = np.zeros(mod.NX)
    x[:18] = q
    r0 = mod.residual(x, p)
    _, jx, jp = mod.residual_and_jacobians(x, p, True)
    mult = [18, 19, 20, 21]  # f21, f22, f23, s_s
    ls = lsq_linear(jx[:, mult], -r0)
    x[mult] = ls.x
    r = mod.residual(x, p)
    # best fit: the six wire tensions as well (all rows are linear in forces)
    tin = [list(mod.INPUT_NAMES).index(f"{c}.tension") for c in ACTIVE + PASSIVE]
    a = np.hstack([jx[:, mult], jp[:, tin]])
    x_zero = x.copy()
    x_zero[mult] = 0.0
    p_zero = p.copy()
    p_zero[tin] = 0.0
    rz = mod.residual(x_zero, p_zero)
    ls2 = lsq_linear(a, -rz, bounds=(np.r_[-np.inf * np.ones(3), 0.0, np.zeros(6)], np.inf))
    best = {"f21": ls2.x[0], "f22": ls2.x[1], "f23": ls2.x[2], "s": ls2.x[3]}
    best.update(dict(zip(ACTIVE + PASSIVE, ls2.x[4:])))
    return {
        "geometry_fit": fit,
        "residual_table1": _residual_summary(r, mod.UNKNOWN_NAMES),
        "multipliers_ls_n": {
            "f21": float(x[18]),
            "f22": float(x[19]),
            "f23": float(x[20]),
            "s": float(x[21]),
        },
        "best_fit_tensions_n": {k: float(v) for k, v in best.items()},
        "residual_best_fit": _residual_summary(rz + a @ ls2.x, mod.UNKNOWN_NAMES),
    }


def _residual_summary(r: np.ndarray, names) -> dict:
    k = int(np.argmax(np.abs(r)))
    return {
        "norm": float(np.linalg.norm(r)),
        "max_abs": float(np.abs(r[k])),
        "worst_row": f"row {k}",
        "rows": [float(v) for v in r],
    }


def stability_study(robot: Robot, base) -> dict:
    """The same posture under the paper's actuation and under the rig's."""
    cases = {
        "tension actives, constant passives (the paper's model)": {},
        "length-held actives, constant passives": {f"{a}.law": "length" for a in ACTIVE},
        "tension actives, spring passives": {f"{p}.law": "spring" for p in PASSIVE},
        "length-held actives, spring passives (the rig)": rig_actuation(robot.topology),
    }
    out = {}
    for name, over in cases.items():
        res = robot.solve(over, guess=base) if over else base
        st = res.stability
        out[name] = {
            "converged": res.converged,
            "same_posture_m": float(
                max(np.linalg.norm(res.nodes[n] - base.nodes[n]) for n in FREE_NODES)
            ),
            "stable": st.stable if st else None,
            "eigenvalues": st.eigenvalues[:4] if st else None,
            "dof": st.dof if st else None,
        }
    return out


# --------------------------------------------------------------------- diagnosis


def _mm_pair(entry: dict) -> dict:
    return {"mean_mm": 1000 * entry["mean_m"], "max_mm": 1000 * entry["max_m"]}


def diagnosis_study(robot: Robot, general, tables: dict, t1: dict) -> tuple[dict, dict]:
    """Tension-ratio scans, permuted Table 1 values, mirrored wirings.

    Returns (the `diagnosis` entry of report.json, the details behind it).
    """
    t0, c0 = time.perf_counter(), time.process_time()
    a, p = t1["s_a"], t1["s_p"]
    scans = {
        vary: D.ratio_scan(robot, general.x, tables, vary, a, p) for vary in ("passive", "active")
    }
    t_scans = time.perf_counter() - t0
    perms = D.permutations(
        robot, general.x, tables, {"active": a, "passive": p, "saddle": t1["s_s"]}
    )
    t1_ = time.perf_counter()
    wirings = D.wiring_study(robot, general.x, tables, a, p)
    t_wirings = time.perf_counter() - t1_
    # the passive scan holds the actives at the load cells' 65 N: its sign change is the one
    changes = scans["passive"]["twist_sign_change"]
    best = {}
    for col in tables:
        cands = [scans[v]["best"][col] for v in scans if scans[v]["best"][col].get("converged")]
        b = min(cands, key=lambda e: e["mean_m"])
        best[col] = {
            "ratio": b["ratio"],
            "active_n": b["active_n"],
            "passive_n": b["passive_n"],
            "saddle_n": b["saddle_n"],
            **_mm_pair(b),
        }
    mirrored = [
        (w["best"]["simulation"]["mean_m"], w["wiring"])
        for w in wirings
        if w["best"]["simulation"].get("converged")
    ]
    best_mirror = min(mirrored) if mirrored else (math.nan, None)
    entry = {
        "twist_sign_change_ratio": changes[0]["ratio"]
        if len(changes) == 1
        else (changes[0]["ratio"] if changes else None),
        "best": best,
        "mirrored_wiring_best_mean_mm": 1000 * best_mirror[0],
    }
    details = {
        "ratio": "passive over active tension",
        "how_sign_change": "linear interpolation of the twist in the ratio between the two "
        "neighbouring converged scan points of opposite twist",
        "scans": scans,
        "table1_ratio": p / a,
        "table2_twist_rad": {c: D.plate_twist(t, robot.topology) for c, t in tables.items()},
        "model_twist_rad": D.plate_twist(general.nodes, robot.topology),
        "permutations": perms,
        "wirings": wirings,
        "paper_routes": D.describe_wiring(robot.topology),
        "mirrored_wiring_best": best_mirror[1],
        "mirrored_wiring_best_mean_mm_column": "simulation",
        "seconds": {
            "scans": t_scans,
            "wirings": t_wirings,
            "total": time.perf_counter() - t0,
            "cpu_total": time.process_time() - c0,
        },
    }
    return entry, details


def floor_study(robot: Robot, tables: dict, model_best: dict, general) -> tuple[dict, dict]:
    """The best 3-fold symmetric posture of this kinematics, per column (the floor)."""
    entry, details = {}, {}
    mod = robot.module
    q0 = robot.initial_x()[: mod.NQ]
    for col, table in tables.items():
        fit = D.symmetric_floor(robot.topology, table, FREE_NODES)
        # the symmetric posture must be one of the model's kinematics: fit q to it
        _, kin = fit_geometry(mod, mod.NQ, fit.nodes, q0)
        at_table1 = paperdata.node_error(general.nodes, table)
        best_mean = model_best[col]["mean_mm"] / 1000
        entry[col] = {"mean_mm": 1000 * fit.mean_m, "max_mm": 1000 * fit.max_m}
        details[col] = {
            "parameters": fit.parameters,
            "distances_m": fit.distances_m,
            "model_kinematics_reproduce_it_max_m": kin["max_m"],
            "share_of_best_model_mean": fit.mean_m / best_mean,
            "share_of_table1_model_mean": fit.mean_m / at_table1["mean_m"],
            "table_twist_rad": D.plate_twist(table, robot.topology),
        }
    own = D.symmetric_floor(robot.topology, general.nodes, FREE_NODES)
    details["self_check_model_posture_mean_m"] = own.mean_m
    return entry, details


SADDLE_LENGTHS_M = np.linspace(1.5, 1.9, 9)


def saddle_length_scan(robot: Robot, general) -> dict:
    """Equilibrium saddle tension for held saddle lengths around l_s (batched)."""
    names = list(robot.module.INPUT_NAMES)
    p0 = robot.input_vector()
    rows = []
    for length in SADDLE_LENGTHS_M:
        p = p0.copy()
        p[names.index("s.length")] = length
        rows.append(p)
    rows = np.array(rows)
    start = int(np.argmin(np.abs(SADDLE_LENGTHS_M - robot.topology.cable("s").length_m)))
    xs, ok, _ = D.scan_equilibria(robot, rows, start, general.x)
    t = [
        D.posture_of(robot, xs[k], rows[k], bool(ok[k])).saddle_n
        for k in range(len(SADDLE_LENGTHS_M))
    ]
    return {"length_m": SADDLE_LENGTHS_M.tolist(), "tension_n": t, "converged": ok.tolist()}


WEAK_WORDS = 0.15  # components of a weakest direction smaller than this are not named


def describe_direction(direction: dict[str, float]) -> str:
    """A weakest parameter direction in words."""
    big = {k: v for k, v in direction.items() if abs(v) >= WEAK_WORDS}
    if not big:
        return "none (every direction is determined)"
    tens = {k: v for k, v in big.items() if k.endswith(".tension")}
    if len(tens) == len(big) and len({np.sign(v) for v in tens.values()}) == 1:
        text = "all fitted tensions changed together in proportion"
        if len(tens) < sum(k.endswith(".tension") for k in direction):
            text = "the tensions " + ", ".join(sorted(tens)) + " changed together"
        return (
            text + ": a common tension scale, which one posture sees only through gravity's "
            "weight beside the tensions"
        )
    parts = [f"{'+' if v > 0 else '-'}{abs(v):.2f} {k}" for k, v in sorted(big.items())]
    return "the combination " + ", ".join(parts) + " (relative changes)"


def calibration_study(robot: Robot, general, tables: dict, t1: dict, leave_one_out: bool) -> dict:
    """Calibration with the tension scale fixed (actives at Table 1's 65 N, what the load
    cells measure), and the all-free fit for comparison."""
    out: dict = {}
    b_t = PASSIVE_TENSION_BOUNDS_N
    b_s = SADDLE_LENGTH_BOUNDS_M
    passive = [f"{w}.tension" for w in PASSIVE]
    fits = {
        "common": (["p.tension", "s.length"], {"p.tension": passive}),
        "per_wire": (passive + ["s.length"], None),
    }
    details: dict = {"active_tension_n": t1["s_a"], "fits": {}}
    for name, (params, tied) in fits.items():
        bounds = {k: b_t for k in params if k.endswith(".tension")}
        bounds["s.length"] = b_s
        details["fits"][name] = {"parameters": params, "tied": tied or {}, "bounds": bounds}
        for col, table in tables.items():
            cal = calibrate(
                robot.system,
                table,
                params,
                general,
                bounds=bounds,
                leave_one_out=leave_one_out,
                tied=tied,
            )
            e = cal.to_json()
            e["ratio"] = (
                float(np.mean([cal.values[k] for k in params if k.endswith(".tension")]))
                / t1["s_a"]
            )
            e["unidentifiable_direction"] = describe_direction(cal.weakest_direction)
            details["fits"][name][col] = e
    primary = "common"
    details["primary"] = primary
    scale_fixed = {}
    for col in tables:
        e = details["fits"][primary][col]
        scale_fixed[col] = {
            "mean_mm": 1000 * e["mean_after_m"],
            "max_mm": 1000 * e["max_after_m"],
            "parameters": {
                k: {
                    "value": e["values"][k],
                    "standard_error": e["standard_errors"][k],
                    "at_bound": k in e["at_bound"],
                    "identifiable": e["identifiable"][k],
                }
                for k in e["parameters"]
            },
        }
    out["scale_fixed"] = scale_fixed
    out["scale_fixed_details"] = details
    # all free: the saddle length and all six wire tensions (the previous report's fit)
    params = ["s.length"] + passive + [f"{a}.tension" for a in ACTIVE]
    bounds = {k: b_t for k in params if k.endswith(".tension")}
    bounds["s.length"] = b_s
    free = {"parameters": params, "bounds": bounds}
    for col, table in tables.items():
        cal = calibrate(
            robot.system, table, params, general, bounds=bounds, leave_one_out=leave_one_out
        )
        e = cal.to_json()
        e["offsets_n"] = {a: cal.values[f"{a}.tension"] - t1["s_a"] for a in ACTIVE}
        e["unidentifiable_direction"] = describe_direction(cal.weakest_direction)
        free[col] = e
    out["all_free"] = free
    return out


# ------------------------------------------------------------------------ motion


def motion_rows(
    mode: str, base_inputs: dict[str, float]
) -> tuple[list[float], list[dict[str, float]]]:
    n = int(MOTION_DURATION_S * MOTION_RATE_HZ)
    times = [k / MOTION_RATE_HZ for k in range(n)]
    amp = MOTION_TENSION_AMPLITUDE_N if mode == "tension" else MOTION_LENGTH_AMPLITUDE_M
    qty = "tension" if mode == "tension" else "length"
    rows = []
    for t in times:
        row = {}
        for i, a in enumerate(ACTIVE):
            phase = 2 * math.pi * t / MOTION_PERIOD_S + 2 * math.pi * i / 3
            row[f"{a}.{qty}"] = base_inputs[f"{a}.{qty}"] + amp * math.sin(phase)
        rows.append(row)
    return times, rows


def motion_study(
    robot: Robot, base, mode: str, rng: np.random.Generator, exact_every: int = 1
) -> dict:
    """Forward motion, then the paper's validation: plate positions -> inverse problem."""
    over = rig_actuation(robot.topology) if mode == "length" else {}
    start = robot.solve(over, guess=base) if over else base
    times, rows = motion_rows(mode, start.inputs)
    t0 = time.perf_counter()
    forward = robot.motion(rows, "forward", overrides=over)
    t_fwd = time.perf_counter() - t0
    ok = [r.converged for r in forward]
    plate = np.array([r.plate_position("plate") for r in forward])
    out = {
        "mode": mode,
        "steps": len(rows),
        "forward_converged": int(sum(ok)),
        "forward_seconds": t_fwd,
        "plate_path_radius_m": float(
            np.max(np.linalg.norm(plate[:, :2] - plate[:, :2].mean(0), axis=1))
        ),
        "plate_z_range_m": float(np.ptp(plate[:, 2])),
    }
    runs = (
        ("exact", 0.0, exact_every, 3),
        ("noise_1mm", NOISE_M, NOISE_EVERY, 3),
        ("noise_1mm_xy_only", NOISE_M, NOISE_EVERY, 2),
    )
    for label, noise, every, axes in runs:
        sel = list(range(0, len(rows), every))
        jitter = rng.normal(scale=noise, size=(len(sel), 3)) if noise else np.zeros((len(sel), 3))
        jitter[:, axes:] = 0.0  # axes=2: the height is given exactly
        targets = plate[sel] + jitter
        trows = [{"x": float(u[0]), "y": float(u[1]), "z": float(u[2])} for u in targets]
        t0 = time.perf_counter()
        saved = robot.options
        if noise:  # a noisy target that needs more than this is counted as not converged
            robot.options = dataclasses.replace(saved, max_evaluations=NOISY_STEP_EVALUATIONS)
        try:
            inverse = robot.motion(
                trows, "inverse", overrides=over, max_depth=4 if not noise else 1
            )
        finally:
            robot.options = saved
        t_inv = time.perf_counter() - t0
        pairs = [
            (inv, forward[k])
            for inv, k in zip(inverse, sel)
            if inv.converged and forward[k].converged
        ]
        dist = {
            n: [float(np.linalg.norm(a.nodes[n] - b.nodes[n])) for a, b in pairs]
            for n in paperdata.NODE_ORDER
        }
        errs = {n: float(np.mean(v)) if v else float("nan") for n, v in dist.items()}
        median = {n: float(np.median(v)) if v else float("nan") for n, v in dist.items()}
        worst = np.max([dist[n] for n in FREE_NODES], axis=0) if pairs else np.array([])
        inp = list(inverse[0].inputs) if inverse else []
        in_err = (
            {k: float(np.mean([abs(a.inputs[k] - b.inputs[k]) for a, b in pairs])) for k in inp}
            if pairs
            else {}
        )
        sv = [a.ik["singular_values"] for a, _ in pairs if a.ik]
        out[label] = {
            "samples": len(sel),
            "rate_hz": MOTION_RATE_HZ / every,
            "converged": len(pairs),
            "seconds": t_inv,
            "average_node_error_m": errs,
            "median_node_error_m": median,
            "fraction_within_10mm": float(np.mean(worst < 0.01)) if worst.size else float("nan"),
            "average_input_error": in_err,
            "min_singular_value": float(np.min([s[-1] for s in sv])) if sv else float("nan"),
            "max_singular_value": float(np.max([s[0] for s in sv])) if sv else float("nan"),
        }
    out["_series"] = {"times": times, "forward": forward}
    return out


# ----------------------------------------------------------------------- figures


MOTION_ACTUATION = (
    "servo-driven, as on the rig: active wire lengths held by the servos "
    f"(sinusoidal, {1000 * MOTION_LENGTH_AMPLITUDE_M:g} mm amplitude, phases 0/120/240 deg), "
    "passive wires as 1800 N/m springs, saddle length held at l_s"
)


def figures(outdir: Path, robot: Robot, general, motion: dict, report: dict) -> dict[str, str]:
    """The report's figures; each says which actuation and which table column it shows."""
    from prismgen.io import plots as viz  # matplotlib: heavy

    files = {}
    det = report["diagnosis_details"]
    twists = {"model": det["model_twist_rad"]}
    columns = {}
    for col in ("simulation", "experiment"):
        name = f"Table 2, {col} column (n1b as read)"
        columns[name] = paperdata.table2_as_read(col)
        twists[name] = det["table2_twist_rad"][col]
    fig = viz.plot_top_view(
        robot.topology,
        general.nodes,
        columns,
        tensions=viz.tensions_of(general),
        twists=twists,
        three_d=next(iter(columns)),
        title="Figure 6 analogue: the model with Table 1's inputs against Table 2's two "
        "columns; "
        + (
            "seen from above, the model's top plate is turned the other way from Table 2's"
            if all(t * twists["model"] < 0 for t in det["table2_twist_rad"].values())
            else "seen from above, the plates' turn about z"
        ),
        actuation="tension-driven, the paper's model: "
        + viz.describe_actuation(robot.topology, general),
    )
    files["figure6"] = str(viz.save(fig, outdir / "fig6_initial_posture.png"))
    files["figure_twist"] = str(twist_figure(outdir / "fig_twist_vs_ratio.png", report))
    series = motion["_series"]
    frames = [r.nodes for r in series["forward"] if r.converged]
    fig = viz.plot_paths(
        robot.topology,
        frames[::10],
        title="Figure 10 analogue: node paths over the synthetic 35 s motion, seen from above; "
        "one full cycle, so each path ends near its start; no table column: the paper prints "
        "no numbers for it",
        actuation=MOTION_ACTUATION,
        three_d=False,
    )
    files["figure10"] = str(viz.save(fig, outdir / "fig10_node_paths.png"))
    t = np.array([tt for tt, r in zip(series["times"], series["forward"]) if r.converged])
    n21 = np.array([r.nodes["n21"] for r in series["forward"] if r.converged])
    fig = viz.new_figure((8.5, 4.6))
    ax = fig.add_subplot()
    ax.plot(t, n21[:, 0] * 1000, label="x (model, forward)")
    ax.plot(t, n21[:, 1] * 1000, label="y (model, forward)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("n21 position (mm)")
    ax.legend()
    ax.grid(alpha=0.3)
    viz.set_title(
        fig,
        "Figure 11 analogue: n21 over the synthetic motion (no measured curve: the paper "
        f"prints none)\n{MOTION_ACTUATION}",
        fontsize=10,
    )
    files["figure11"] = str(viz.save(fig, outdir / "fig11_n21_xy.png"))
    c0 = time.process_time()
    files["figure_friction"] = str(friction_figure(outdir / "fig_friction_hysteresis.png", report))
    report["friction_details"]["figure_cpu_s"] = time.process_time() - c0
    return files


def friction_figure(path: Path, report: dict) -> Path:
    """The servo-driven stroke with friction, down and back up (Figure 10/11 analogue): the
    plate's twist, the loop's width and the load cell's reading against the plate side."""
    from prismgen.io import plots as viz  # matplotlib: heavy

    det = report["friction_details"]
    fig = viz.new_figure((14.0, 4.8))
    axes = [fig.add_subplot(1, 3, k) for k in (1, 2, 3)]
    motions = det["motions"]
    n = FR.STROKE_STEPS
    first = motions[0]
    short = 1000 * np.array(first["shortening_m"])
    free = 1000 * np.array(first["plate_twist_frictionless_rad"])
    axes[0].plot(short[: n + 1], free[: n + 1] - free[0], color="0.5", lw=2.5,
                 label="frictionless (the same path both ways)")  # fmt: skip
    for m, c in zip(motions, ("tab:blue", "tab:orange", "tab:green", "tab:red")):
        label = f"{m['model']} mu {m['mu']:g}"
        tw = 1000 * np.array(m["plate_twist_rad"])
        gap = [cell["a1"]["motor_side_n"] - cell["a1"]["plate_side_n"] for cell in m["load_cells"]]
        for ax, y in ((axes[0], tw - tw[0]), (axes[2], np.array(gap))):
            ax.plot(short[: n + 1], y[: n + 1], color=c, ls="-", marker="o", ms=3, label=label)
            ax.plot(short[n:], y[n:], color=c, ls="--", marker="^", ms=3)
        axes[1].plot(short[: n + 1], m["loop_width_mm"], color=c, marker="o", ms=3,
                     label=f"{label}: widest {m['hysteresis_mm']:.2f} mm")  # fmt: skip
    axes[0].set_ylabel("plate twist from its start (mrad)")
    axes[1].set_ylabel("loop width: largest node distance, down vs up (mm)")
    axes[2].set_ylabel("a1: load cell (motor side) - plate side (N)")
    axes[2].axhline(0.0, color="0.5", lw=1.0)
    for ax in axes:
        ax.set_xlabel("active wires shortened (mm)")
        ax.legend(fontsize=7.5)
        ax.grid(alpha=0.3)
    viz.set_title(
        fig,
        "Friction at the pulleys, servo-driven (rig: active lengths held, passives springs): "
        f"the three actives shortened together by {1000 * FR.STROKE_M:g} mm and back (solid "
        "down, dashed up), every contact with friction; no table column (the paper prints no "
        "numbers for the motion)",
        fontsize=9.5,
    )
    return viz.save(fig, path)


def twist_figure(path: Path, report: dict) -> Path:
    """Plate twist and mean node error against the passive/active tension ratio."""
    from prismgen.io import plots as viz  # matplotlib: heavy

    d = report["diagnosis"]
    det = report["diagnosis_details"]
    fig = viz.new_figure((12.0, 5.2))
    ax, ax2 = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    styles = {"passive": ("tab:blue", "-"), "active": ("tab:orange", "--")}
    labels = {
        "passive": f"passives varied, actives at {det['scans']['passive']['held_n']:g} N",
        "active": f"actives varied, passives at {det['scans']['active']['held_n']:g} N",
    }
    for vary, scan in det["scans"].items():
        pts = [p for p in scan["points"] if p["converged"]]
        r = [p["ratio"] for p in pts]
        c, ls = styles[vary]
        ax.plot(r, [p["twist_rad"] for p in pts], color=c, ls=ls, lw=1.8, label=labels[vary])
        for col, mk in (("simulation", "-"), ("experiment", ":")):
            ax2.plot(
                r,
                [1000 * p[f"{col}_mean_m"] for p in pts],
                color=c,
                ls=mk,
                lw=1.6,
                label=f"{col} column; {labels[vary]}",
            )
    for col, ls in (("simulation", "-"), ("experiment", ":")):
        ax.axhline(
            det["table2_twist_rad"][col],
            color="k",
            ls=ls,
            lw=1.0,
            label=f"Table 2 {col} column: {det['table2_twist_rad'][col]:+.3f} rad",
        )
        b = d["best"][col]
        ax2.plot(b["ratio"], b["mean_mm"], "o", color="k", ms=5)
        ax2.annotate(
            f"best {col}: {b['mean_mm']:.1f} mm at {b['ratio']:.3f}",
            (b["ratio"], b["mean_mm"]),
            textcoords="offset points",
            xytext=(10, -14 if col == "simulation" else 8),
            fontsize=8,
        )
    for a in (ax, ax2):
        a.axvline(
            det["table1_ratio"],
            color="crimson",
            lw=1.0,
            label=f"Table 1: {det['table1_ratio']:.3f} (90 N / 65 N)",
        )
        a.set_xscale("log")
        a.set_xlabel("passive / active tension")
        a.grid(alpha=0.3, which="both")
    sc = d["twist_sign_change_ratio"]
    if sc is not None:
        ax.axvline(sc, color="0.4", lw=0.8, ls="-.", label=f"twist changes sign at {sc:.3f}")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_ylabel("plate twist about z (rad)")
    ax.legend(fontsize=7.5, loc="upper right")
    ax2.set_ylabel("mean node distance, 9 moving nodes (mm)")
    ax2.set_ylim(bottom=0)
    ax2.legend(fontsize=7, loc="upper left")
    viz.set_title(
        fig,
        "Plate twist and node error against the tension ratio, tension-driven (the paper's "
        "model), saddle held at l_s; compared with Table 2's simulation and experiment "
        "columns (n1b as read)",
        fontsize=10,
    )
    return viz.save(fig, path)


# ------------------------------------------------------------------------ report


def run(outdir: str | Path = "reference-report", calibrate_leave_one_out: bool = True) -> dict:
    """Run the whole reference case; write report.md, report.json and figures to outdir."""
    t_start, c_start = time.perf_counter(), time.process_time()
    clock = _Clock()
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    path = paper_topology_path()
    robot = Robot.load(path, actuation="tension")  # the paper's model; the rig below
    paper_robot = PaperRobot.load(str(path))
    rng = np.random.default_rng(20230403)
    t1 = paperdata.table1()
    table = paperdata.table2()
    topo = robot.topology

    # the topology must carry Table 1 (checked, not retyped)
    checks = {
        "bar_length": all(abs(b.length_m - t1["l_bar"]) < 1e-12 for b in topo.bars),
        "bar_mass": all(abs(b.mass_kg - t1["m_L"]) < 1e-12 for b in topo.bars),
        "plate_mass": abs(topo.body("plate").mass_kg - t1["m_tp"]) < 1e-12,
        "node_mass": abs(topo.default_node_mass_kg - t1["m_n"]) < 1e-12,
        "active_tension": all(abs(topo.cable(a).tension_n - t1["s_a"]) < 1e-12 for a in ACTIVE),
        "passive_tension": all(abs(topo.cable(p).tension_n - t1["s_p"]) < 1e-12 for p in PASSIVE),
        "gravity": abs(topo.gravity[2] - t1["g_z"]) < 1e-12,
        "triangle_side": all(
            abs(np.linalg.norm(np.subtract(b.nodes[a], b.nodes[c])) - t1["l_triangle"]) < 1e-6
            for b in topo.bodies
            for a, c in zip(list(b.nodes), list(b.nodes)[1:])
        ),
    }

    clock.lap("load")
    general = robot.solve()
    paper = paper_robot.solve(guess=general)
    report: dict = {
        "topology": str(path.name),
        "table1_in_topology": checks,
        "saddle_length": {
            "value_m": topo.cable("s").length_m,
            "how": "the saddle route length of Table 2's simulated posture with n1b read as x = -135 mm",
            "table2_route_length_as_read_m": _route_length(paperdata.table2_as_read("simulation")),
            "table2_route_length_printed_m": _route_length(table.simulation),
        },
        "n1b": n1b_symmetry(),
        "saddle_tension_against_length": saddle_length_scan(robot, general),
        "formulations": {},
    }
    q0 = robot.initial_x()[: robot.module.NQ]
    for name, res in (("general", general), ("paper", paper)):
        entry = {
            "converged": res.converged,
            "iterations": res.iterations,
            "reason": res.reason,
            "residual_norm": res.residual_norm,
            "plate": {
                k: res.coordinates.get(f"plate.{k}")
                for k in ("x", "y", "z", "phi_x", "phi_y", "phi_z")
            }
            if name == "general"
            else None,
            "saddle_tension_n": res.cables["s"].tension_n,
            "stability": res.stability.to_json() if res.stability else None,
            "table2": {},
        }
        for col in ("simulation", "experiment"):
            entry["table2"][col] = {
                "as_printed": compare_nodes(res.nodes, table.column(col)),
                "as_read": compare_nodes(res.nodes, paperdata.table2_as_read(col)),
            }
        report["formulations"][name] = entry
    if paper.converged:
        report["formulations"]["paper"]["max_difference_to_general_m"] = float(
            max(np.linalg.norm(paper.nodes[n] - general.nodes[n]) for n in FREE_NODES)
        )
    report["formulations"]["general"]["table2_equilibrium"] = table2_equilibrium_general(
        robot, paperdata.table2_as_read("simulation"), q0
    )
    # the same procedure on the model's own equilibrium must give back Table 1's tensions
    own = table2_equilibrium_general(robot, general.nodes, general.x[: robot.module.NQ])
    report["formulations"]["general"]["table2_equilibrium"]["self_check_on_model_posture"] = {
        "best_fit_tensions_n": own["best_fit_tensions_n"],
        "residual_norm": own["residual_best_fit"]["norm"],
    }
    report["formulations"]["paper"]["table2_equilibrium"] = table2_equilibrium_paper(
        paper_robot, paperdata.table2_as_read("simulation"), q0
    )
    report["stability"] = stability_study(robot, general)
    clock.lap("initial posture, Table 2 equilibrium, stability")

    # why Table 2 comes out as it does, and what a symmetric model can reach at best
    tables = {col: paperdata.table2_as_read(col) for col in ("simulation", "experiment")}
    report["diagnosis"], report["diagnosis_details"] = diagnosis_study(robot, general, tables, t1)
    clock.lap("diagnosis")
    report["symmetric_floor"], report["symmetric_floor_details"] = floor_study(
        robot, tables, report["diagnosis"]["best"], general
    )
    clock.lap("symmetric floor")
    # calibration to each column (as read), through the general model's solver
    report["calibration"] = calibration_study(
        robot, general, tables, t1, leave_one_out=calibrate_leave_one_out
    )
    report["diagnosis_details"]["conclusion"] = conclusion(report)
    clock.lap("calibration")

    # motion: the paper's variable (tension) and the rig's (servo position)
    motions = {
        "tension": motion_study(robot, general, "tension", rng, exact_every=NOISE_EVERY),
        "length": motion_study(robot, general, "length", rng, exact_every=NOISE_EVERY),
    }
    # the paper's formulation along the same tension motion (forward), compared with the general one
    series = motions["tension"]["_series"]
    diffs = []
    prev = paper
    for k in range(0, len(series["forward"]), 50):
        res_g = series["forward"][k]
        if not res_g.converged:
            continue
        res_p = paper_robot.solve(
            {f"{a}.tension": res_g.inputs[f"{a}.tension"] for a in ACTIVE}, guess=prev
        )
        if res_p.converged:
            prev = res_p
            diffs.append(max(np.linalg.norm(res_p.nodes[n] - res_g.nodes[n]) for n in FREE_NODES))
    motions["tension"]["paper_formulation_forward"] = {
        "samples": len(diffs),
        "max_node_difference_to_general_m": float(max(diffs)) if diffs else float("nan"),
    }
    report["motion"] = {
        k: {kk: vv for kk, vv in v.items() if kk != "_series"} for k, v in motions.items()
    }
    report["motion"]["choices"] = {
        "duration_s": MOTION_DURATION_S,
        "rate_hz": MOTION_RATE_HZ,
        "period_s": MOTION_PERIOD_S,
        "phases_deg": [0, 120, 240],
        "tension_amplitude_n": MOTION_TENSION_AMPLITUDE_N,
        "length_amplitude_m": MOTION_LENGTH_AMPLITUDE_M,
        "noise_m": NOISE_M,
        "noisy_samples_every": NOISE_EVERY,
        "noisy_step_evaluation_budget": NOISY_STEP_EVALUATIONS,
    }
    report["table3_paper_m"] = paperdata.table3()
    clock.lap("motion")
    report["dynamics"] = dynamics_study(robot)
    clock.lap("dynamics (MuJoCo)")
    # friction at the pulleys: the paper's own hypothesis for Table 2 (issue 22)
    rig = Robot.load(path)  # the file's actuation: the rig
    report["friction"], report["friction_details"] = FR.study(robot, rig, general, tables)
    clock.lap(FRICTION_PHASE)
    report["figures"] = figures(outdir, robot, general, motions["length"], report)
    clock.lap("figures")
    report["phase_seconds"] = clock.laps
    report["friction_details"]["phase_cpu_s"] = clock.laps[FRICTION_PHASE]["cpu"]
    report["seconds"] = time.perf_counter() - t_start
    report["cpu_seconds"] = time.process_time() - c_start
    (outdir / "report.json").write_text(json.dumps(_clean(report), indent=2) + "\n")
    (outdir / "report.md").write_text(render(report))
    return report


def dynamics_study(robot: Robot) -> dict:
    """The servo-driven 35 s motion in MuJoCo beside the quasi-static one (docs/dynamics.md).

    Needs the mujoco extra; without it the report says so and how to add it."""
    try:
        import mujoco  # noqa: F401
    except ImportError:
        return {
            "run": False,
            "note": "mujoco is not installed: pip install 'prismgen[mujoco]' for this section",
        }
    out = servo_motion_comparison(robot=robot)
    out["run"] = True
    return out


class _Clock:
    """Wall-clock and CPU seconds of each phase of the run."""

    def __init__(self) -> None:
        self.laps: dict[str, dict[str, float]] = {}
        self._t, self._c = time.perf_counter(), time.process_time()

    def lap(self, name: str) -> None:
        t, c = time.perf_counter(), time.process_time()
        self.laps[name] = {"wall": t - self._t, "cpu": c - self._c}
        self._t, self._c = t, c


def _route_length(nodes: dict[str, np.ndarray]) -> float:
    route = ["n11", "n1c", "n13", "n1b", "n12", "n1a"]
    return float(sum(np.linalg.norm(nodes[route[i]] - nodes[route[(i + 1) % 6]]) for i in range(6)))


def _clean(obj):
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        v = float(obj)
        return v if math.isfinite(v) else None
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, np.ndarray):
        return _clean(obj.tolist())
    return obj
