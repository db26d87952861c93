"""Scaling of the prism families (issue 4): for pattern paper and snelson, P sides and L
stages, the generation time, the size of the system, a cold solve from the family's own
geometric guess, and a warm solve (the next step of a motion: +0.1 N on the first actuated
tension for paper, +1 mm on the first input rest length for snelson, from the cold result).
Members whose cold solve does not converge are reported as such, with the solver's reason.

Everything is generated into a temporary PRISMGEN_CODEGEN_DIR: nothing is written to the
repository.

    python benchmarks/bench_scaling.py [--quick]
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import sys
import tempfile
import textwrap
import time
from pathlib import Path

TMP = Path(tempfile.mkdtemp(prefix="prismgen_bench_scaling_"))
os.environ["PRISMGEN_CODEGEN_DIR"] = str(TMP)  # before prismgen is imported

import numpy as np  # noqa: E402
import sympy  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import median_time, table  # noqa: E402

from prismgen.api import Robot  # noqa: E402
from prismgen.codegen import generate, load_generated  # noqa: E402
from prismgen.families import prism  # noqa: E402

NO_EQ = "no equilibrium from the family guess"


def header() -> str:
    return (
        f"# {time.strftime('%Y-%m-%d %H:%M:%S %Z')}  Python {platform.python_version()}  "
        f"numpy {np.__version__}  sympy {sympy.__version__}  {platform.machine()}, "
        f"{os.cpu_count()} CPUs"
    )


def warm_override(robot: Robot, pattern: str) -> tuple[str, float] | None:
    """The small input change of a motion step: (input name, new value)."""
    qty, delta = ("tension", 0.1) if pattern == "paper" else ("rest_length", 0.001)
    p = robot.input_vector()
    for name in robot.topology.inputs:
        if name.endswith("." + qty) and name in robot.module.INPUT_NAMES:
            return name, float(p[robot.module.INPUT_NAMES.index(name)]) + delta
    return None


def member(pattern: str, sides: int, stages: int, reps_cold: int, reps_warm: int) -> dict:
    topo = prism(sides, stages, pattern)
    rep = generate(topo, force=True)
    t = time.perf_counter()
    mod = load_generated(topo, regenerate=False)
    t_import = time.perf_counter() - t
    robot = Robot(topo, mod)
    cold = robot.solve()  # with the stability report
    t_cold = median_time(lambda: robot.solve(stability=False), reps_cold)
    jx = mod.residual_D_unknowns(cold.x, cold.p)
    out = {
        "name": topo.name,
        "pattern": pattern,
        "P": sides,
        "L": stages,
        "gen": rep.seconds,
        "import": t_import,
        "NX": mod.NX,
        "NQ": mod.NQ,
        "NB": mod.NB,
        "NC": mod.NC,
        "cold": cold,
        "t_cold": t_cold,
        "rank": int(np.linalg.matrix_rank(jx)),
    }
    if cold.converged:
        change = warm_override(robot, pattern)
        if change is not None:
            over = {change[0]: change[1]}
            warm = robot.solve(over, guess=cold, stability=False)
            out["warm"] = warm
            out["warm_change"] = change[0]
            out["t_warm"] = median_time(
                lambda: robot.solve(over, guess=cold, stability=False), reps_warm
            )
    return out


def row(m: dict) -> list[object]:
    cold = m["cold"]
    base = [
        m["pattern"],
        m["P"],
        m["L"],
        m["gen"],
        m["NX"],
        m["NQ"],
        m["NB"],
        f"{m['rank']}/{m['NX']}",
    ]
    if not cold.converged:
        return base + [NO_EQ, f"{cold.residual_norm:.1e}", m["t_cold"] * 1e3, "-", "-", "-", "-"]
    stab = cold.stability
    flag = "-" if stab is None else ("stable" if stab.stable else "NOT stable")
    min_eig = "-" if stab is None else f"{stab.min_eigenvalue:.3g}"
    warm = m.get("warm")
    if warm is None:
        w_ms, w_it = "-", "no input to change"
    else:
        w_ms = m["t_warm"] * 1e3 if warm.converged else "-"
        w_it = f"{warm.iterations} it ({warm.method})" if warm.converged else "did not converge"
    return base + [
        f"converged ({cold.method}, {cold.iterations} it)",
        f"{cold.residual_norm:.1e}",
        m["t_cold"] * 1e3,
        flag,
        min_eig,
        w_ms,
        w_it,
    ]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument(
        "--quick", action="store_true", help="P in 3, 4 and L in 1, 2 only, fewer repeats"
    )
    args = ap.parse_args()
    sides = (3, 4) if args.quick else (3, 4, 6, 8)
    stages = (1, 2) if args.quick else (1, 2, 3)
    reps_cold, reps_warm = (1, 11) if args.quick else (3, 51)
    print(header())
    print(
        f"generated into a temporary PRISMGEN_CODEGEN_DIR (removed at exit); cold solve: median of "
        f"{reps_cold}, warm solve: median of {reps_warm}"
    )
    start = time.perf_counter()
    members = []
    try:
        generate(
            prism(3, 1, "snelson"), force=True, directory=TMP / "warmup"
        )  # sympy's one-off costs
        for pattern in ("paper", "snelson"):
            for p in sides:
                for ll in stages:
                    m = member(pattern, p, ll, reps_cold, reps_warm)
                    members.append(m)
                    print(
                        f"  done {m['name']}: generate {m['gen']:.2f} s, "
                        f"cold converged={m['cold'].converged}",
                        flush=True,
                    )
    finally:
        shutil.rmtree(TMP, ignore_errors=True)

    print()
    print(
        "NB: closure bars (loop-closing constraints); rank J: rank of d residual/d x at the cold "
        "result (< NX: singular, the system is over- or under-constrained there)"
    )
    print(
        table(
            [row(m) for m in members],
            [
                "pattern",
                "P",
                "L",
                "generate s",
                "NX",
                "NQ",
                "NB",
                "rank J",
                "cold solve",
                "|r| scaled",
                "cold ms",
                "stability",
                "min eig",
                "warm ms",
                "warm",
            ],
        )
    )
    print()
    print("Cold solves that did not reach an equilibrium, with the solver's reason:")
    failed = [m for m in members if not m["cold"].converged]
    for m in failed:
        print(f"- {m['name']}: " + textwrap.fill(m["cold"].reason, 100, subsequent_indent="    "))
    if not failed:
        print("- none")
    notes = [m for m in members if m["cold"].converged and m["cold"].reason != "converged"]
    notes += [m for m in members if m["cold"].stability is not None and m["cold"].stability.note]
    if notes:
        print()
        print("Notes on converged members:")
        seen = set()
        for m in notes:
            if m["name"] in seen:
                continue
            seen.add(m["name"])
            st = m["cold"].stability
            extra = (
                f"; stability: min eigenvalue {st.min_eigenvalue:.3g}, dof {st.dof}" if st else ""
            )
            extra += f" ({st.note})" if st and st.note else ""
            print(f"- {m['name']}: {m['cold'].reason}{extra}")
    changes = sorted(
        {(m["pattern"], m.get("warm_change", "").partition(".")[2]) for m in members if "warm" in m}
    )
    print()
    print(
        "warm step: "
        + ", ".join(
            f"{pat}: +{'0.1 N on' if q == 'tension' else '1 mm on'} the first input {q}"
            for pat, q in changes
        )
    )
    print(f"total {time.perf_counter() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
