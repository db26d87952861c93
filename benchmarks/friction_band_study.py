"""The friction band of the paper robot over a fine mu grid, both models (issue 22).

The reference report's section "Friction at the pulleys" (prismgen/reference/friction.py)
runs three cases to stay within its CPU budget; this script runs the same searches over a
finer grid and writes what they give:

- per (model, mu), every contact with friction, the rig set by its load cells (Table 1's
  65 N and 90 N at the motor and spring side, the servo lengths whatever gives them): the
  band of plate twist and height, whether each Table 2 column's twist and height lie inside
  it, the closest postures (smallest mean and smallest max node distance per column);
- per mu, capstan friction on one contact group only (the mid-node pulleys of actives and
  passives, or the saddle's six contacts): the closest posture to the experiment column;
- per (model, mu), the servo-driven stroke down and up (the rig): the hysteresis loop's
  width and the load cells' reading against the plate side.

The bearing grid runs past a real ball bearing's 0.001-0.005 on purpose, to show what a
bearing would need. Results: benchmarks/results/friction_band_study.json (everything),
.csv (one row per case), .png (the figure) and .txt (what the run printed).

    python benchmarks/friction_band_study.py [--out DIR] [--quick]

About 1-1.5 min of CPU on the 2-core development machine (--quick: three points, ~20 s).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import platform
import time
from pathlib import Path

import numpy as np

from prismgen.api import Robot
from prismgen.paper import data as paperdata
from prismgen.reference import friction as FR
from prismgen.reference.report import _clean

CAPSTAN_MUS = (0.02, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3)
# a real ball bearing (0.001-0.005), then what a bearing would need
BEARING_MUS = (0.001, 0.002, 0.005, 0.02, 0.1, 0.3, 0.8)
GROUP_MUS = (0.1, 0.2, 0.3)
QUICK = {"capstan": (0.1, 0.3), "bearing": (0.005,), "groups": (0.3,)}
HERE = Path(__file__).resolve().parent
LINES: list[str] = []  # what the run prints, kept for the .txt


def say(text: str) -> None:
    print(text, flush=True)
    LINES.append(text)


def run(quick: bool = False) -> dict:
    """Every case of the grid; the dict written to the JSON."""
    c0, w0 = time.process_time(), time.perf_counter()
    path = paperdata.paper_topology_path()
    robot = Robot.load(path, actuation="tension")
    general = robot.solve()
    rig = Robot.load(path)
    tables = {col: paperdata.table2_as_read(col) for col in ("simulation", "experiment")}
    arrays = {col: FR.table_array(t) for col, t in tables.items()}
    plates = {col: FR.table_plate(t, robot.topology) for col, t in tables.items()}
    systems = {m: FR.with_model(robot.system, m) for m in ("capstan", "bearing")}
    grid = {
        "capstan": QUICK["capstan"] if quick else CAPSTAN_MUS,
        "bearing": QUICK["bearing"] if quick else BEARING_MUS,
    }
    cases, motions, groups = [], [], []
    for model, mus in grid.items():
        prev = None
        for mu in mus:  # up the grid, each case from the last one's answers (nested bands)
            case = FR.make_case("load cells", systems[model], general.x, model, mu, "all")
            r = FR.case_result(case, arrays, plates, previous=prev)
            r["verdicts"] = FR.verdicts(r)
            prev = r
            cases.append(r)
            m = FR.hysteresis(rig, model, mu)
            motions.append(m)
            say(
                f"{model} mu {mu:g}: twist {r['band']['twist']['reached']['min']:+.3f}.."
                f"{r['band']['twist']['reached']['max']:+.3f} rad, closest "
                f"{r['verdicts']['simulation']['mean_mm']:.1f} / "
                f"{r['verdicts']['experiment']['mean_mm']:.1f} mm, inside "
                f"{r['verdicts']['simulation']['inside_band']} / "
                f"{r['verdicts']['experiment']['inside_band']}, loop "
                f"{m['hysteresis_mm']:.2f} mm ({r['cpu_s']:.1f} s)"
            )
    last: dict[str, dict] = {}
    for mu in QUICK["groups"] if quick else GROUP_MUS:
        for g in ("mid", "saddle"):
            case = FR.make_case("load cells", systems["capstan"], general.x, "capstan", mu, g)
            r = FR.case_result(
                case, arrays, plates, columns=("experiment",), band=False, stats=("mean",),
                previous=last.get(g),
            )  # fmt: skip
            last[g] = r
            groups.append(r)
            say(
                f"capstan mu {mu:g}, {g} only: experiment closest "
                f"{r['closest']['experiment']['mean']['mean_mm']:.1f} mm"
            )
    for r in (*cases, *groups):
        r.pop("_points")
    return {
        "what": __doc__.split("\n\n")[0],
        "tables": plates,
        "frictionless": {
            "height_m": float(general.coordinates["plate.z"]),
            "twist_rad": FR.Measures(robot.system).twist(general.x[: robot.module.NQ]),
        },
        "assumptions": {
            "pulley_radius_m": FR.PULLEY_RADIUS_M,
            "bore_radius_m": FR.BORE_RADIUS_M,
            "bearing_mu_range": FR.BEARING_MU_RANGE,
            "tilt_reach_rad": FR.TILT_REACH_RAD,
            "reach": FR.REACH,
            "band_max_iter": FR.BAND_MAX_ITER,
            "table_height_tol_m": FR.TABLE_HEIGHT_TOL_M,
            "table_twist_tol_rad": FR.TABLE_TWIST_TOL_RAD,
            "stroke_m": FR.STROKE_M,
            "stroke_steps": FR.STROKE_STEPS,
        },
        "cases": cases,
        "groups": groups,
        "motions": motions,
        "threshold": thresholds(cases),
        "machine": platform.platform(),
        "cpu_s": time.process_time() - c0,
        "wall_s": time.perf_counter() - w0,
    }


def thresholds(cases: list[dict]) -> dict:
    """Per model and column, the smallest mu of the grid whose band holds the column's
    twist and height (None: none of the grid's)."""
    out: dict = {}
    for model in ("capstan", "bearing"):
        rows = sorted((c for c in cases if c["model"] == model), key=lambda c: c["mu"])
        out[model] = {
            col: next((c["mu"] for c in rows if c["verdicts"][col]["inside_band"]), None)
            for col in ("simulation", "experiment")
        }
    return out


def rows(data: dict) -> list[dict]:
    """One CSV row per (model, mu)."""
    out = []
    motions = {(m["model"], m["mu"]): m for m in data["motions"]}
    for c in data["cases"]:
        v = c["verdicts"]
        m = motions[(c["model"], c["mu"])]
        row = {
            "model": c["model"],
            "mu": c["mu"],
            "twist_min_rad": c["band"]["twist"]["reached"]["min"],
            "twist_max_rad": c["band"]["twist"]["reached"]["max"],
            "height_min_m": c["band"]["height"]["reached"]["min"],
            "height_max_m": c["band"]["height"]["reached"]["max"],
        }
        for col in ("simulation", "experiment"):
            row[f"{col}_inside_band"] = v[col]["inside_band"]
            row[f"{col}_mean_mm"] = v[col]["mean_mm"]
            row[f"{col}_max_mm"] = v[col]["max_mm"]
        row.update(
            {
                "band_points": c["band_points"],
                "band_points_converged": c["band_points_converged"],
                "servos_hold_all": all(c["band_points_held"]),
                "hysteresis_mm": m["hysteresis_mm"],
                "closing_gap_mm": m["closing_gap_mm"],
                "max_motor_minus_plate_n": m["max_motor_minus_plate_n"],
                "contacts_slipped": len(m["slipped"]),
                "cpu_s": c["cpu_s"],
            }
        )
        out.append(row)
    return out


def figure(data: dict, path: Path) -> Path:
    """Four panels against mu, both models: twist band, height band, closest mean node
    distance per column, hysteresis loop width."""
    from prismgen.io import plots as viz  # noqa: PLC0415 - matplotlib: heavy

    fig = viz.new_figure((13.0, 9.0))
    axes = [fig.add_subplot(2, 2, k) for k in (1, 2, 3, 4)]
    styles = {"capstan": ("tab:blue", "o"), "bearing": ("tab:green", "s")}
    tabs = data["tables"]
    for model, (c, mk) in styles.items():
        cs = sorted((x for x in data["cases"] if x["model"] == model), key=lambda x: x["mu"])
        mu = [x["mu"] for x in cs]
        for ax, qty, scale in ((axes[0], "twist", 1.0), (axes[1], "height", 1.0)):
            lo = [scale * x["band"][qty]["reached"]["min"] for x in cs]
            hi = [scale * x["band"][qty]["reached"]["max"] for x in cs]
            ax.fill_between(mu, lo, hi, color=c, alpha=0.25, label=f"{model}: band reached")
            ax.plot(mu, lo, color=c, marker=mk, ms=3, lw=1)
            ax.plot(mu, hi, color=c, marker=mk, ms=3, lw=1)
        for col, ls in (("simulation", "-"), ("experiment", ":")):
            axes[2].plot(
                mu, [x["verdicts"][col]["mean_mm"] for x in cs], color=c, ls=ls, marker=mk,
                ms=4, label=f"{model}, {col} column",
            )  # fmt: skip
            inside = [x["mu"] for x in cs if x["verdicts"][col]["inside_band"]]
            if inside:
                axes[2].plot(
                    inside,
                    [x["verdicts"][col]["mean_mm"] for x in cs if x["mu"] in inside],
                    ls="none", marker="*", ms=11, color=c, mec="k",
                )  # fmt: skip
        ms = sorted((m for m in data["motions"] if m["model"] == model), key=lambda m: m["mu"])
        axes[3].plot([m["mu"] for m in ms], [m["hysteresis_mm"] for m in ms], color=c,
                     marker=mk, label=model)  # fmt: skip
    for col, ls in (("simulation", "-"), ("experiment", ":")):
        axes[0].axhline(tabs[col]["twist_rad"], color="k", ls=ls, lw=1, label=f"Table 2 {col}")
        axes[1].axhline(tabs[col]["height_m"], color="k", ls=ls, lw=1, label=f"Table 2 {col}")
    axes[0].axhline(data["frictionless"]["twist_rad"], color="crimson", lw=1, label="frictionless")
    axes[1].axhline(data["frictionless"]["height_m"], color="crimson", lw=1, label="frictionless")
    axes[0].set_ylabel("plate twist (rad)")
    axes[1].set_ylabel("plate height (m)")
    axes[2].set_ylabel("closest posture: mean node distance (mm); * inside the band")
    axes[3].set_ylabel("servo-driven stroke: loop width (mm)")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("mu")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    a = data["assumptions"]
    viz.set_title(
        fig,
        "The friction band of the paper robot, every contact with friction, the rig set by its "
        "load cells (65 N / 90 N at the motor side); bearing: "
        f"{a['pulley_radius_m'] * 1e3:g} mm pulley on a {a['bore_radius_m'] * 1e3:g} mm bore (a "
        f"real ball bearing: mu {a['bearing_mu_range'][0]:g}-{a['bearing_mu_range'][1]:g}); "
        "Table 2 with n1b as read",
        fontsize=9.5,
    )
    return viz.save(fig, path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(HERE / "results"), help="output folder")
    ap.add_argument("--quick", action="store_true", help="three points only")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    data = run(args.quick)
    stem = out / "friction_band_study"
    stem.with_suffix(".json").write_text(json.dumps(_clean(data), indent=1) + "\n")
    table = rows(data)
    with stem.with_suffix(".csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(table[0]))
        w.writeheader()
        for row in table:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()})
    figure(data, stem.with_suffix(".png"))
    say(f"thresholds (smallest mu whose band holds the column): {data['threshold']}")
    if any(not math.isfinite(r["simulation_mean_mm"]) for r in table):
        say("some closest postures were not found (see the JSON)")
    say(f"{data['cpu_s']:.0f} s CPU ({data['wall_s']:.0f} s) on {data['machine']}")
    stem.with_suffix(".txt").write_text("\n".join(LINES) + "\n")
    print(f"wrote {stem}.json, .csv, .png, .txt")


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
