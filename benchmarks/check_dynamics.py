"""MuJoCo against prismgen's statics, for every shipped topology (issue 16; docs/dynamics.md).

For each shipped topology (the paper robot with the rig actuation: actives held, passives
springs) the table gives:

- settle: MuJoCo released (kicked by 1 um) from prismgen's perfectly held equilibrium and run
  to rest; the largest node distance and cable-tension difference to prismgen's solve of the
  same model (held lengths as servos of stiffness kp = springs of stiffness kp), then to the
  perfectly held solve (the servo's compliance, T / kp per held wire);
- perturbed: the settled state moved by 1 mm (largest node) and settled again: the largest
  node distance and tension difference to prismgen's solve of the model, and after how many
  simulated seconds;

the worst of each over the topologies against its tolerance, with `met` or `MISSED`;
then the paper robot under the file's own tension control (unstable): how much of the motion
away from the equilibrium lies in the span of prismgen's unstable modes (and of as many of
the softest stable ones); then the servo-driven 35 s motion, dynamic vs quasi-static, for a
few joint-damping rates (`--quick` runs only the default one).

    python benchmarks/check_dynamics.py [--quick]
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from pathlib import Path

import mujoco

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import target_line, verdict_summary  # noqa: E402

from prismgen.api import Robot  # noqa: E402
from prismgen.model.loader import load_topology  # noqa: E402
from prismgen.model.overrides import rig_actuation  # noqa: E402
from prismgen.model.registry import shipped_topology_paths  # noqa: E402
from prismgen.paper.data import paper_topology_path  # noqa: E402
from prismgen.sim import dynamics as D  # noqa: E402
from prismgen.sim.mjcf import MjcfOptions  # noqa: E402

NODE_TOL_M = 1e-5
TENSION_TOL_N = 0.01
RIG = rig_actuation(load_topology(paper_topology_path()))  # actives held, passives springs


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="one damping rate for the 35 s motion")
    args = ap.parse_args()
    opts = MjcfOptions()
    print(
        f"mujoco {mujoco.__version__}, python {platform.python_version()}; time step "
        f"{opts.timestep_s:g} s, servo kp {opts.servo_kp_n_per_m:g} N/m, joint damping "
        f"{opts.damping_rate_per_s:g}/s x mass-matrix diagonal"
    )
    print()
    header = (
        f"{'topology':<26} {'actuation':<22} {'stable':<6} {'settle s':>8} "
        f"{'dnode mm':>9} {'dT N':>9} {'held mm':>8} {'held N':>7} "
        f"{'pert mm':>7} {'back mm':>9} {'back N':>9} {'back s':>6} {'ok':>3}"
    )
    print(header)
    print("-" * len(header))
    failures = 0
    worst = {"settled": True, "node": 0.0, "tension": 0.0, "back_node": 0.0, "back_tension": 0.0}
    for path in sorted(shipped_topology_paths(), key=lambda p: p.stem):
        robot = Robot.load(path, actuation="tension")
        paper = path.stem == "paper_triangular_2stage"
        over = RIG if paper else {}
        actuation = "rig (held + springs)" if paper else "file's laws"
        a = D.settle_agreement(robot, over, opts)
        p = D.perturbation_return(robot, over, opts, displacement_m=1e-3)
        ok = (
            a["settled"]
            and a["node_difference_m"] < NODE_TOL_M
            and a["tension_difference_n"] < TENSION_TOL_N
            and p["settled"]
            and p["statics_node_difference_m"] < NODE_TOL_M
            and p["statics_tension_difference_n"] < TENSION_TOL_N
        )
        failures += not ok
        worst["settled"] &= bool(a["settled"] and p["settled"])
        worst["node"] = max(worst["node"], a["node_difference_m"])
        worst["tension"] = max(worst["tension"], a["tension_difference_n"])
        worst["back_node"] = max(worst["back_node"], p["statics_node_difference_m"])
        worst["back_tension"] = max(worst["back_tension"], p["statics_tension_difference_n"])
        print(
            f"{path.stem:<26} {actuation:<22} {str(a['stable']):<6} {a['settle_time_s']:>8.2f} "
            f"{a['node_difference_m'] * 1e3:>9.2e} {a['tension_difference_n']:>9.2e} "
            f"{a['held_node_difference_m'] * 1e3:>8.3f} {a['held_tension_difference_n']:>7.3f} "
            f"{p['perturbation_m'] * 1e3:>7.2f} {p['statics_node_difference_m'] * 1e3:>9.2e} "
            f"{p['statics_tension_difference_n']:>9.2e} "
            f"{p['return_time_s']:>6.1f} {'yes' if ok else 'NO':>3}"
        )
    print(
        f"(tolerances: {NODE_TOL_M * 1e3:g} mm, {TENSION_TOL_N:g} N; 'held': the same settled "
        "state against perfectly held lengths)"
    )
    node_mm, tension_n = NODE_TOL_M * 1e3, TENSION_TOL_N
    for line in (
        target_line("every topology settles, released and perturbed", worst["settled"], True),
        target_line(
            "settled vs statics, largest node distance", worst["node"] * 1e3, node_mm, "mm"
        ),
        target_line(
            "settled vs statics, largest tension difference", worst["tension"], tension_n, "N"
        ),
        target_line(
            "perturbed and settled again vs statics, node distance",
            worst["back_node"] * 1e3,
            node_mm,
            "mm",
        ),
        target_line(
            "perturbed and settled again vs statics, tension difference",
            worst["back_tension"],
            tension_n,
            "N",
        ),
    ):
        print(line)
    print(verdict_summary() + " (no timing target: NumPy's threads are not varied here)")

    print()
    robot = Robot.load(
        next(p for p in shipped_topology_paths() if p.stem.startswith("paper")), actuation="tension"
    )
    u = D.instability_directions(robot, options=opts)
    print(
        "paper robot, tension control (the file's laws): unstable eigenvalues "
        + ", ".join(f"{e:.4g}" for e in u["unstable_eigenvalues"])
        + f"; left by {u['left_m'] * 1e3:.2f} mm after {u['time_s']:.2f} s; share of the "
        f"displacement in their span {u['fraction_in_unstable_span']:.3f} (softest stable "
        f"modes: {u['fraction_in_softest_stable_span']:.3f})"
    )

    f = D.natural_frequencies(robot, RIG, opts)
    print(
        "paper robot, rig actuation: lowest undamped natural frequencies "
        + ", ".join(f"{v:.3g}" for v in f[:6])
        + " Hz"
    )

    print()
    rates = (
        [D.MOTION_DAMPING_RATE_PER_S]
        if args.quick
        else [0.1, D.MOTION_DAMPING_RATE_PER_S, 1.0, 10.0]
    )
    print(
        "servo-driven 35 s motion (hardware/trajectories/paper_sine_35s.csv), dynamic vs quasi-static:"
    )
    print(
        f"{'damping 1/s':>11} {'max mm':>8} {'at s':>6} {'2nd half mm':>11} {'max dT N':>8} "
        f"{'vs held mm':>10} {'qs travel mm':>12} {'wall s':>6}"
    )
    last = None
    for rate in rates:
        t0 = time.perf_counter()
        r = D.servo_motion_comparison(damping_rate_per_s=rate, options=opts)
        wall = time.perf_counter() - t0
        print(
            f"{rate:>11g} {r['max_node_difference_m'] * 1e3:>8.2f} {r['time_of_max_s']:>6.2f} "
            f"{r['max_node_difference_second_half_m'] * 1e3:>11.2f} "
            f"{r['max_tension_difference_n']:>8.2f} {r['held_max_node_difference_m'] * 1e3:>10.2f} "
            f"{r['quasi_static_node_travel_m'] * 1e3:>12.1f} {wall:>6.1f}"
        )
        if rate == D.MOTION_DAMPING_RATE_PER_S:
            last = r
    print()
    print(last["sentence"])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
