"""A workspace map: where the plate goes over a grid of two active tensions.

    python examples/workspace_map.py --out DIR [--steps 9] [--lo 64] [--hi 66]

For the paper's robot, solves the equilibrium for a1 and a2 tensions on a grid (a3 held at
the file's value; the robot is soft here: a few newtons move the plate by centimetres) in
one batched Newton run started from the rest posture; points it does not reach are marked
as not converged. Writes DIR/workspace.csv (tensions, plate position, convergence,
clearance) and DIR/workspace.png (the plate's x-y positions coloured by height, and the
height over the tension grid).
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

try:
    import prismgen  # noqa: F401
except ImportError:  # run from a checkout without installing
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from prismgen.api import Robot
from prismgen.io import plots as viz
from prismgen.statics.clearance import clearance

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("example_output"), help="output directory")
    parser.add_argument("--steps", type=int, default=9, help="grid points per tension")
    parser.add_argument("--lo", type=float, default=64.0, help="lowest tension (N)")
    parser.add_argument("--hi", type=float, default=66.0, help="highest tension (N)")
    parser.add_argument("--max-iter", type=int, default=40, help="Newton iterations per point")
    args = parser.parse_args(argv)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)

    robot = Robot.load(PAPER, actuation="tension")  # the paper's model: tension inputs
    mod = robot.module
    plate = robot.top_plate()
    rest = robot.solve(stability=False)
    if not rest.converged:
        print(f"no starting equilibrium: {rest.reason}", file=sys.stderr)
        return 1
    grid = np.linspace(args.lo, args.hi, args.steps)
    pairs = [(t1, t2) for t1 in grid for t2 in grid]
    p_batch = np.array(
        [
            robot.input_vector(robot.effective_topology({"a1.tension": a, "a2.tension": b}))
            for a, b in pairs
        ]
    )
    # one batched Newton solve of the whole grid, every point started from the rest posture
    x, converged, _ = robot.solve_batch(p_batch, rest.x, max_iter=args.max_iter)
    names = list(mod.COORDINATE_NAMES)
    cols = [names.index(f"{plate}.{c}") for c in "xyz"]
    rows = []
    for (t1, t2), xk, ok in zip(pairs, x, converged, strict=True):
        q = xk[: mod.NQ]
        slack = bool(np.any(xk[mod.NQ + mod.NB :] < -1e-9))
        gap = float("nan")
        if ok:
            nodes = dict(zip(mod.NODE_NAMES, mod.node_positions(q), strict=True))
            gap = clearance(robot.topology, nodes)["min_bar_bar_m"]
        rows.append([t1, t2, *q[cols], int(ok), int(slack), gap])
    table = np.array(rows, dtype=float)
    with (out / "workspace.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "a1.tension",
                "a2.tension",
                f"{plate}.x",
                f"{plate}.y",
                f"{plate}.z",
                "converged",
                "slack",
                "min_bar_bar_m",
            ]
        )
        w.writerows(rows)
    ok = table[:, 5] > 0.5
    print(f"{int(ok.sum())} of {len(rows)} grid points converged")
    if not ok.any():
        return 1
    z = table[ok, 4]
    print(
        f"plate x {table[ok, 2].min():+.4f}..{table[ok, 2].max():+.4f} m, "
        f"y {table[ok, 3].min():+.4f}..{table[ok, 3].max():+.4f} m, "
        f"z {z.min():.4f}..{z.max():.4f} m; "
        f"smallest bar-bar clearance {np.nanmin(table[ok, 7]) * 1000:.1f} mm"
    )

    fig = viz.new_figure((12, 5.5))
    ax1, ax2 = fig.subplots(1, 2)
    sc = ax1.scatter(1000 * table[ok, 2], 1000 * table[ok, 3], c=1000 * z, cmap="viridis", s=40)
    if (~ok).any():
        ax1.plot([], [], "rx", label=f"{int((~ok).sum())} not converged")
        ax1.legend()
    ax1.set_aspect("equal")
    ax1.set_xlabel(f"{plate}.x (mm)")
    ax1.set_ylabel(f"{plate}.y (mm)")
    ax1.set_title(f"plate positions, a1 and a2 in {args.lo:.0f}..{args.hi:.0f} N")
    ax1.grid(alpha=0.3)
    fig.colorbar(sc, ax=ax1, label=f"{plate}.z (mm)")
    zgrid = np.full((args.steps, args.steps), np.nan)
    for t1, t2, _, _, zz, conv, *_ in rows:
        if conv:
            zgrid[np.searchsorted(grid, t1), np.searchsorted(grid, t2)] = 1000 * zz
    im = ax2.imshow(
        zgrid,
        origin="lower",
        cmap="viridis",
        aspect="auto",
        extent=(args.lo, args.hi, args.lo, args.hi),
    )
    ax2.set_xlabel("a2.tension (N)")
    ax2.set_ylabel("a1.tension (N)")
    ax2.set_title("plate height over the tension grid (blank: no equilibrium)")
    fig.colorbar(im, ax=ax2, label=f"{plate}.z (mm)")
    viz.save(fig, out / "workspace.png")
    print(f"wrote {out / 'workspace.csv'}\nwrote {out / 'workspace.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
