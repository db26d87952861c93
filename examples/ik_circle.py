"""Inverse kinematics along a circle: which wire tensions move the plate around a circle.

    python examples/ik_circle.py --out DIR [--radius 0.01] [--points 16]

For the paper's robot, solves the IK (the paper's Eqs. 27-29, nonlinear) for plate
positions on a horizontal circle around the rest position (at the rest height: the
height is nearly singular there, d z / d tensions is rank deficient), each step
warm-started from the last. Writes DIR/ik_circle.csv (angle, target, achieved,
tensions, converged) and DIR/ik_circle.png (the plate centre against the target circle, and the
tensions against the angle).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

try:
    import prismgen  # noqa: F401
except ImportError:  # run from a checkout without installing
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from prismgen.api import Robot
from prismgen.io import plots as viz

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("example_output"), help="output directory")
    parser.add_argument("--radius", type=float, default=0.01, help="circle radius (m)")
    parser.add_argument("--points", type=int, default=16, help="points on the circle")
    parser.add_argument(
        "--drop", type=float, default=0.0, help="circle this far below the rest height (m)"
    )
    args = parser.parse_args(argv)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)

    robot = Robot.load(PAPER, actuation="tension")  # the paper's model: tension inputs
    rest = robot.solve()
    if not rest.converged:
        print(f"no rest equilibrium: {rest.reason}", file=sys.stderr)
        return 1
    plate = robot.top_plate()
    centre = rest.plate_position(plate) - (0.0, 0.0, args.drop)
    inputs = list(robot.actuated_inputs())

    rows, frames = [], []
    guess = rest
    for k in range(args.points + 1):  # back to the start: the loop closes
        angle = 2 * math.pi * k / args.points
        target = centre + args.radius * np.array([math.cos(angle), math.sin(angle), 0.0])
        res = robot.ik(target=tuple(target), guess=guess)
        achieved = res.plate_position(plate)
        rows.append(
            [
                math.degrees(angle),
                *target,
                *achieved,
                *(res.inputs[i] for i in inputs),
                int(res.converged),
            ]
        )
        if res.converged:
            guess = res
            frames.append(res.nodes)
        print(
            f"{math.degrees(angle):6.1f} deg: {res.reason[:60]}; "
            + ", ".join(f"{i} {res.inputs[i]:.2f}" for i in inputs)
        )

    with (out / "ik_circle.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "angle_deg",
                "target.x",
                "target.y",
                "target.z",
                f"{plate}.x",
                f"{plate}.y",
                f"{plate}.z",
                *inputs,
                "converged",
            ]
        )
        w.writerows(rows)
    done = sum(r[-1] for r in rows)
    print(f"{done} of {len(rows)} circle points converged")
    if rows[0][-1] and rows[-1][-1]:
        # the plate's rotation is not targeted, so the loop need not close in the tensions
        start, end = np.array(rows[0][7:-1]), np.array(rows[-1][7:-1])
        print(f"tensions after the loop differ from the start by {np.abs(end - start).max():.2f} N")
    if not frames:
        return 1

    table = np.array(rows, dtype=float)
    ok = table[:, -1] > 0.5
    fig = viz.new_figure((12, 5.5))
    ax0, ax = fig.subplots(1, 2)
    ax0.plot(1000 * table[:, 1], 1000 * table[:, 2], "k--", lw=1, label="target circle")
    ax0.plot(1000 * table[ok, 4], 1000 * table[ok, 5], "o", color="tab:red", label="plate (IK)")
    ax0.set_aspect("equal")
    ax0.set_xlabel(f"{plate}.x (mm)")
    ax0.set_ylabel(f"{plate}.y (mm)")
    ax0.grid(alpha=0.3)
    ax0.legend()
    ax0.set_title(f"{robot.topology.name}: plate centre")
    for j, name in enumerate(inputs):
        ax.plot(table[ok, 0], table[ok, 7 + j], marker="o", label=name)
    ax.set_xlabel("angle on the circle (deg)")
    ax.set_ylabel("tension (N)")
    ax.set_title(
        f"IK: circle of {1000 * args.radius:.0f} mm at z = {centre[2]:.3f} m "
        f"({done}/{len(rows)} converged)"
    )
    ax.grid(alpha=0.3)
    ax.legend()
    viz.save(fig, out / "ik_circle.png")
    print(f"wrote {out / 'ik_circle.csv'}\nwrote {out / 'ik_circle.png'}")
    return 0 if done == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
