"""Scaling of the prism families (issues 4 and 12): every member, 2 patterns x P = 3..12 x
L = 1..6 = 120 rows.

Per member: the unknowns of the runtime model (coordinates + constraint multipliers + cable
tensions) and of the symmetric reduction form-finding solves first; the form-finding time
(`prism(P, L, pattern)`: the geometric guess, then prismgen.formfind.finder); the code generation
time (sympy -> NumPy module); then the check with the runtime (`Robot.solve` from the
member's guess, the rig actuation for pattern paper): converged, balance certificate,
distance between the guess and the solved posture, stability, the closest two bars (surface
distance at the family's 20 mm bar diameter), and plainly which members fail and why.

Everything is generated into a temporary PRISMGEN_CODEGEN_DIR: nothing is written to the
repository. On a shared 2-core machine the full table takes a long time: run it once,
in the background, e.g.

    nohup python benchmarks/bench_scaling.py > benchmarks/results/bench_scaling.txt 2>&1 &
    python benchmarks/bench_scaling.py --quick          # P in 3, 4, 5 and L in 1, 2, 3
    python benchmarks/bench_scaling.py --only paper:12:6 --profile   # cProfile of codegen
    python benchmarks/bench_scaling.py --pattern snelson             # one pattern's 60

Targets, printed with `met` or `MISSED`: every member meets all conditions, and generation
for P = 12, L = 6 finishes (issue 12). The check column is timed with NumPy's default threads
and again, each member re-checked in a re-executed subprocess, with one thread
(benchmarks/common.py); generation (sympy) and form-finding run once.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import os
import pickle
import platform
import pstats
import shutil
import sys
import tempfile
import time
from pathlib import Path

TMP = Path(tempfile.mkdtemp(prefix="prismgen_bench_scaling_"))
os.environ["PRISMGEN_CODEGEN_DIR"] = str(TMP)  # before prismgen is imported
os.environ.setdefault("PRISMGEN_BACKEND", "numpy")  # the check column: NumPy unless asked

import numpy as np  # noqa: E402
import sympy  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import (  # noqa: E402
    add_threads_child,
    numpy_threads,
    other_threads,
    rerun_other_threads,
    table,
    target_line,
    threads_note,
    verdict_summary,
    write_child_figures,
)

from prismgen.formfind import finder as formfind  # noqa: E402
from prismgen.formfind.families import prism  # noqa: E402
from prismgen.model import families  # noqa: E402
from prismgen.model.families import ACTIVE_TENSION_N  # noqa: E402
from prismgen.statics.guess import guess_posture  # noqa: E402
from prismgen.symbolic.codegen import generate  # noqa: E402

PATTERNS = ("paper", "snelson")
SIDES = tuple(range(3, 13))
STAGES = tuple(range(1, 7))


def header() -> str:
    return (
        f"# {time.strftime('%Y-%m-%d %H:%M:%S %Z')}  Python {platform.python_version()}  "
        f"numpy {np.__version__}  sympy {sympy.__version__}  {platform.machine()}, "
        f"{os.cpu_count()} CPUs (shared with other jobs: times are wall-clock); backend "
        f"{os.environ['PRISMGEN_BACKEND']}"
    )


def unknowns(topology) -> int:  # noqa: ANN001
    return (
        len(topology.coordinate_names())
        + len(topology.length_constrained_bars())
        + len(topology.cables)
    )


def reduced_unknowns(topology) -> int | None:  # noqa: ANN001
    sym = formfind.detect_symmetry(topology)
    if sym is None:
        return None
    model = formfind.NodeModel(topology)
    basis, reps, _ = formfind.symmetric_basis(model, sym)
    return basis.shape[1] + len(reps)


def member(pattern: str, p: int, ll: int, profile: bool, runtime: bool = True) -> dict:
    out: dict = {"pattern": pattern, "P": p, "L": ll, "problems": []}
    t0 = time.perf_counter()
    topo = prism(p, ll, pattern)
    out["t_formfind"] = time.perf_counter() - t0
    out["topology"] = topo
    if not runtime:
        return _model_only(out, topo)
    out["name"] = topo.name
    out["NX"] = unknowns(topo)
    out["NR"] = reduced_unknowns(topo)
    actives = [c.tension_n for c in topo.cables if c.kind == "active" and c.law == "tension"]
    out["prestress"] = (
        f"x{max(actives) / ACTIVE_TENSION_N:g}"
        if actives
        else f"k={topo.cables[0].stiffness_n_per_m:g}"
    )
    pr = cProfile.Profile() if profile else None
    if pr:
        pr.enable()
    rep = generate(topo, force=True)
    if pr:
        pr.disable()
        buf = io.StringIO()
        pstats.Stats(pr, stream=buf).sort_stats("cumulative").print_stats(25)
        out["profile"] = buf.getvalue()
    out["t_gen"] = rep.seconds
    check = formfind.check_posture(topo)
    out["check"] = check
    out["problems"] = check.problems()
    if check.converged and check.moved_m > 1e-6:
        out["problems"].append(f"the guess is {check.moved_m:.2e} m from the solved posture")
    return out


def _model_only(out: dict, topo) -> dict:  # noqa: ANN001
    """Without code generation: the posture re-checked in the form-finding's node model
    (equilibrium residual, stability under the actuation, clearance), as a RuntimeCheck."""
    from prismgen.statics.clearance import clearance

    out["name"] = topo.name
    out["NX"] = unknowns(topo)
    out["NR"] = reduced_unknowns(topo)
    actives = [c.tension_n for c in topo.cables if c.kind == "active" and c.law == "tension"]
    out["prestress"] = (
        f"x{max(actives) / ACTIVE_TENSION_N:g}"
        if actives
        else f"k={topo.cables[0].stiffness_n_per_m:g}"
    )
    t0 = time.perf_counter()
    model = formfind.NodeModel(topo)
    x = model.x_of(guess_posture(topo))
    lam = model.multipliers(x)
    residual = float(np.abs(model.gradient(x, lam)).max())
    act = formfind.resolve_actuation(topo)
    eig, _ = formfind.stability_at(model, x, lam, act)
    rep = clearance(topo, model.all_positions(x))
    bars = [c for c in rep["collisions"] if ":" not in c[0] + c[1]]
    converged = residual < 1e-6
    stable = bool(eig.size == 0 or eig[0] > 0)
    check = formfind.RuntimeCheck(
        converged=converged,
        reason=f"node-model residual {residual:.1e} N",
        residual_norm=residual,
        moved_m=0.0,
        stable=stable,
        min_eigenvalue=float(eig[0]) if eig.size else float("inf"),
        eigenvalues=[float(v) for v in eig[:6]],
        stability_laws=f"{act} actuation (node model)",
        bar_collisions=bars,
        min_bar_bar_m=rep["min_bar_bar_m"],
        min_bar_wire_m=rep["min_bar_wire_m"],
        slack=formfind._pushing_cables(model, x, lam),
        certificate=None,
        feasible=None,
        seconds=time.perf_counter() - t0,
    )
    out["t_gen"] = float("nan")
    out["check"] = check
    out["problems"] = check.problems()
    return out


def recheck(path: Path, runtime: bool) -> list[float]:
    """In the threads child: each member's check again (the modules the parent generated),
    its seconds."""
    members = pickle.loads(path.read_bytes())
    out = []
    for topo in members:
        if runtime:
            out.append(formfind.check_posture(topo).seconds)
        else:
            out.append(_model_only({}, topo)["check"].seconds)
    return out


def row(m: dict) -> list[object]:
    c = m["check"]
    cert = c.certificate
    cert_text = "-" if cert is None else ("passed" if getattr(cert, "passed", True) else "FAILED")
    if c.min_eigenvalue is None:
        eig = "-"
    elif c.min_eigenvalue == float("inf"):
        eig = "held"
    else:
        eig = f"{c.min_eigenvalue:.3g}"
    return [
        m["pattern"],
        m["P"],
        m["L"],
        m["NX"],
        m["NR"] if m["NR"] is not None else "-",
        m["prestress"],
        f"{m['t_formfind']:.2f}",
        f"{m['t_gen']:.2f}" if m["t_gen"] == m["t_gen"] else "-",
        f"{c.seconds:.2f}",
        f"{m['check_other_s']:.2f}" if m.get("check_other_s") is not None else "-",
        "yes" if c.converged else "NO",
        cert_text,
        f"{c.moved_m:.0e}" if c.converged else "-",
        "yes" if c.stable else ("NO" if c.stable is False else "-"),
        eig,
        f"{1000 * c.min_bar_bar_m:.1f}" if c.min_bar_bar_m is not None else "-",
        "ok" if not m["problems"] else "FAILS",
    ]


def parse_only(text: str) -> tuple[str, int, int]:
    pattern, p, ll = text.split(":")
    return pattern, int(p), int(ll)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="P in 3, 4, 5 and L in 1, 2, 3 only")
    ap.add_argument(
        "--only", action="append", default=[], metavar="PATTERN:P:L", help="these members only"
    )
    ap.add_argument("--profile", action="store_true", help="cProfile each code generation")
    ap.add_argument("--pattern", choices=PATTERNS, help="this pattern's members only")
    ap.add_argument("--recheck", type=Path, help=argparse.SUPPRESS)  # the threads child's
    add_threads_child(ap)
    ap.add_argument(
        "--no-runtime",
        action="store_true",
        help="no code generation: re-check each posture in the node model instead of the "
        "runtime (certificate and generation time then '-')",
    )
    args = ap.parse_args()
    if args.threads_child:  # the checks again, with the other thread setting
        os.environ["PRISMGEN_CODEGEN_DIR"] = str(args.recheck.parent)
        try:
            seconds = recheck(args.recheck, not args.no_runtime)
        finally:
            shutil.rmtree(TMP, ignore_errors=True)
        write_child_figures(args.threads_child, {"check_s": seconds})
        return 0
    if args.only:
        members = [parse_only(t) for t in args.only]
    else:
        sides, stages = ((3, 4, 5), (1, 2, 3)) if args.quick else (SIDES, STAGES)
        patterns = (args.pattern,) if args.pattern else PATTERNS
        members = [(pat, p, ll) for pat in patterns for p in sides for ll in stages]
    print(header())
    print(threads_note() + " (the check column; generation and form-finding: this process)")
    print("generated into a temporary PRISMGEN_CODEGEN_DIR (removed at exit); one run per member")
    start = time.perf_counter()
    results = []
    errors: list[tuple[str, str]] = []
    interrupted: list[str] = []
    try:
        generate(families.prism(3, 1, "snelson"), force=True)  # sympy's one-off costs
        for pat, p, ll in members:
            if interrupted:
                break
            try:
                m = member(pat, p, ll, args.profile, not args.no_runtime)
            except KeyboardInterrupt:  # Ctrl-C / kill -INT: print the table of those done
                interrupted.append(f"{pat}_p{p}_l{ll}")
                continue
            except Exception as exc:  # a member that breaks the run is a row that fails
                print(f"  {pat}_p{p}_l{ll}: {type(exc).__name__}: {exc}", flush=True)
                errors.append((f"{pat}_p{p}_l{ll}", f"{type(exc).__name__}: {exc}"))
                continue
            results.append(m)
            print(
                f"  done {m['name']}: form-finding {m['t_formfind']:.1f} s, generate "
                f"{m['t_gen']:.1f} s, check {m['check'].seconds:.1f} s, "
                f"{'ok' if not m['problems'] else 'FAILS: ' + '; '.join(m['problems'])}",
                flush=True,
            )
            if args.profile:
                print(m["profile"])
        if results:  # each check again with NumPy's other thread setting
            members_file = TMP / "members.pkl"
            members_file.write_bytes(pickle.dumps([m["topology"] for m in results]))
            argv = ["--recheck", str(members_file)] + (["--no-runtime"] if args.no_runtime else [])
            try:
                _text, child = rerun_other_threads(__file__, argv)
                for m, sec in zip(results, child["figures"]["check_s"]):
                    m["check_other_s"] = sec
            except (RuntimeError, KeyboardInterrupt) as exc:
                print(f"the checks with {other_threads()} did not run: {exc}")
    finally:
        shutil.rmtree(TMP, ignore_errors=True)

    print()
    print(
        "NX: unknowns of the runtime model (coordinates + constraint multipliers + cable "
        "tensions); NR: unknowns of the symmetric reduction (orbit representatives, plate "
        "heights and twists, one multiplier per constraint orbit); prestress: tensions as a "
        "multiple of Table 1's (paper) or the springs' stiffness in N/m (snelson); form-find s: "
        "prism(P, L) with its form-finding; gen s: sympy -> NumPy module; check s: runtime "
        f"solve from the guess + rig-actuation stability + clearance, with NumPy's {numpy_threads()}"
        f" and ({other_threads()}) again in a subprocess; moved: guess to solved "
        "posture (m); lowest eig: of the reduced Hessian (rig actuation for paper; 'held': "
        "fully constrained); bars mm: closest bar-bar surface distance at 20 mm diameter"
    )
    print(
        table(
            [row(m) for m in results],
            [
                "pattern",
                "P",
                "L",
                "NX",
                "NR",
                "prestress",
                "form-find s",
                "gen s",
                "check s",
                f"check s ({other_threads()})",
                "converged",
                "certificate",
                "moved",
                "stable",
                "lowest eig",
                "bars mm",
                "verdict",
            ],
        )
    )
    failed = [m for m in results if m["problems"]]
    print()
    n = len(results) + len(errors)
    conv = sum(m["check"].converged for m in results)
    stable = sum(bool(m["check"].stable) for m in results)
    free = sum(m["check"].converged and not m["check"].bar_collisions for m in results)
    gen = max(results, key=lambda m: m["t_gen"] if m["t_gen"] == m["t_gen"] else -1.0)
    ff = max(results, key=lambda m: m["t_formfind"])
    print(
        f"summary: {n} members; converged {conv}/{n}, stable {stable}/{n}, free of bar "
        f"collisions {free}/{n}, all conditions {n - len(failed) - len(errors)}/{n}; "
        + (
            f"slowest generation {gen['name']} {gen['t_gen']:.1f} s, "
            if gen["t_gen"] == gen["t_gen"]
            else "no code generated (--no-runtime), "
        )
        + f"slowest form-finding {ff['name']} {ff['t_formfind']:.1f} s"
    )
    print("members that fail, and why:")
    for m in failed:
        print(f"- {m['name']}: " + "; ".join(m["problems"]))
    for name, text in errors:
        print(f"- {name}: the run raised {text}")
    if not failed and not errors:
        print("- none")
    if interrupted:
        done = {m["name"] for m in results} | {name for name, _ in errors}
        left = [f"{pat}_p{p}_l{ll}" for pat, p, ll in members if f"{pat}_p{p}_l{ll}" not in done]
        print(f"INTERRUPTED at {interrupted[0]}: not run: {', '.join(left)}")
    ok = n - len(failed) - len(errors)
    print(
        target_line(
            f"members with all conditions (of {n}; issue 12)", ok, n, at_least=True, fmt="d"
        )
    )
    big = next((m for m in results if (m["pattern"], m["P"], m["L"]) == ("paper", 12, 6)), None)
    asked = ("paper", 12, 6) in members
    if args.no_runtime:
        finished, why = None, "not measured (--no-runtime: no code generated)"
    else:
        finished, why = (big is not None if asked else None), "not measured (not in this run)"
    print(
        target_line(
            "paper P = 12, L = 6: generation finishes (issue 12)", finished, True, unmeasured=why
        )
    )
    print(verdict_summary())
    print(f"total {time.perf_counter() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
