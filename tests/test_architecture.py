"""The architecture's recipes, done once (docs/architecture.md).

A cable law is one record in `prismgen/model/quantities.py`'s LAW_TABLE. This test adds a
toy law there, and only there, in a copy of the package, and runs the copy: the loader
accepts the law, the generator gives it a selector, and solve, form-finding, a batched solve
and the MJCF export all use it. The toy is a servo wire with series compliance,
t = k (L - L_held): physically a spring whose rest length is the held length, so its
equilibrium must equal the spring law's (an independent check, solved by the unmodified
package in this process).
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from prismgen import paths
from prismgen.api import Robot
from prismgen.formfind.finder import formfind
from prismgen.model.loader import dump_topology, load_topology
from prismgen.model.overrides import rig_actuation

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"
PASSIVES = ("p1", "p2", "p3")

TOY_LAW = """

def _compliant_residual(t, length, tension, stiffness, rest_length, held):
    return t - stiffness * (length - held)


def _compliant_partials(t, length, tension, stiffness, rest_length, held):
    return 1.0, -stiffness, (0.0, 0.0, 0.0, stiffness)


def _compliant_fixed(length, tension, stiffness, rest_length, held):
    return stiffness * (length - held)


LAW_TABLE["compliant"] = CableLaw(
    "compliant",
    controls="length",
    needs=("stiffness", "length"),
    words="a servo wire with series compliance",
    mjcf=("spring", "stiffness", "length"),
    residual=_compliant_residual,
    partials=_compliant_partials,
    fixed_tension=_compliant_fixed,
)
"""

SCRIPT = r"""
import json, sys
import numpy as np
from prismgen.api import Robot
from prismgen.formfind.finder import formfind
from prismgen.model.loader import load_topology
from prismgen.model.quantities import LAWS
from prismgen.sim.mjcf import robot_mjcf

path, out = sys.argv[1], sys.argv[2]
topology = load_topology(path)
robot = Robot.load(path, actuation="tension")
res = robot.solve()
lengths = {c: res.cables[c].length_m for c in ("p1", "p2", "p3")}
tensions = {c: res.cables[c].tension_n for c in ("p1", "p2", "p3")}
# a batch: the file's inputs and three larger a1 tensions (toward lower ones the robot with
# spring passives folds near 63 N: no equilibrium nearby), seeded from the solve
p0 = robot.input_vector()
names = list(robot.module.INPUT_NAMES)
batch = np.tile(p0, (4, 1))
for i, dt in enumerate((0.0, 1.0, 2.0, 4.0)):
    batch[i, names.index("a1.tension")] += dt
xb, conv, _ = robot.solve_batch(batch, res.x)
single = robot.solve({"a1.tension": float(batch[3, names.index("a1.tension")])}, guess=res)
ff = formfind(topology, actuation="rig")  # under the rig's actuation (actives held): the toy passives stay
ff_topology = ff.topology
ff_robot = Robot.from_topology(ff_topology, actuation="tension")
ff_res = ff_robot.solve()
xml = robot_mjcf(robot, res).xml
json.dump(
    {
        "laws": list(LAWS),
        "input_names": names,
        "converged": bool(res.converged),
        "nodes": {k: list(map(float, v)) for k, v in res.nodes.items()},
        "lengths": lengths,
        "tensions": tensions,
        "batch_converged": [bool(c) for c in conv],
        "batch_last_x": list(map(float, xb[3])),
        "single_x": list(map(float, single.x)),
        "formfind_ok": bool(ff.converged),
        "formfind_solve_converged": bool(ff_res.converged),
        "formfind_tensions": {c: ff_res.cables[c].tension_n for c in ("p1", "p2", "p3")},
        "formfind_lengths": {c: ff_res.cables[c].length_m for c in ("p1", "p2", "p3")},
        "formfind_nodes": {k: list(map(float, v)) for k, v in ff_topology.initial_nodes.items()},
        "mjcf": xml,
    },
    open(out, "w"),
)
"""


@pytest.mark.slow
def test_toy_cable_law_in_one_place(tmp_path):
    # the reference: the same robot with spring passives, solved by this (unmodified) package
    robot = Robot.load(PAPER, actuation="tension")
    springs = rig_actuation(robot.topology)
    springs = {k: v for k, v in springs.items() if k.split(".")[0] in PASSIVES}
    spring_topology = robot.effective_topology(springs)
    reference = robot.solve(topology=spring_topology)
    assert reference.converged
    rest = {c: spring_topology.cable(c).rest_length_m for c in PASSIVES}
    formfound = formfind(spring_topology, actuation="rig")
    assert formfound.converged
    stiffness = {c: spring_topology.cable(c).stiffness_n_per_m for c in PASSIVES}

    # the copy of the package, with the toy law added to LAW_TABLE and nowhere else
    site = tmp_path / "site"
    shutil.copytree(
        ROOT / "prismgen", site / "prismgen", ignore=shutil.ignore_patterns("__pycache__")
    )
    for name in ("topologies", "hardware"):
        (site / name).symlink_to(ROOT / name)
    (site / "codegen").mkdir()  # nothing shipped: the copy generates its own modules
    rules = site / "prismgen" / "model" / "quantities.py"
    text = rules.read_text()
    anchor = "\nLAWS = tuple(LAW_TABLE)"
    assert text.count(anchor) == 1
    rules.write_text(text.replace(anchor, textwrap.dedent(TOY_LAW) + anchor))

    # the paper robot with its passives as toy-law wires held at the springs' rest lengths
    topology = load_topology(PAPER)
    cables = []
    for c in topology.cables:
        if c.name in PASSIVES:
            c = c.with_value("length", rest[c.name]).with_value("stiffness", stiffness[c.name])
            c = dataclasses.replace(c, law="compliant", tension_n=None)
        cables.append(c)
    text = dump_topology(
        dataclasses.replace(
            topology, name="paper_compliant", cables=tuple(cables), actuation="tension"
        )
    )
    path = tmp_path / "paper_compliant.yaml"
    path.write_text(text)

    env = {
        **os.environ,
        "PYTHONPATH": str(site),
        paths.CACHE_ENV: str(tmp_path / "cache"),
        "PRISMGEN_BACKEND": "numpy",
    }
    out = tmp_path / "out.json"
    proc = subprocess.run(
        [sys.executable, "-c", SCRIPT, str(path), str(out)],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    got = json.loads(out.read_text())

    # the law reached the layout (a selector of its own) and the solve
    assert got["laws"][-1] == "compliant"
    assert "p1.w_compliant" in got["input_names"]
    assert got["converged"]
    for node, xyz in got["nodes"].items():
        np.testing.assert_allclose(xyz, reference.nodes[node], atol=1e-9, err_msg=node)
    for c in PASSIVES:
        assert got["tensions"][c] == pytest.approx(
            stiffness[c] * (got["lengths"][c] - rest[c]), abs=1e-7
        )
        assert got["tensions"][c] == pytest.approx(reference.cables[c].tension_n, abs=1e-6)
    # the batched solve: every row converged, and a row equals the scalar solve of its inputs
    assert all(got["batch_converged"])
    np.testing.assert_allclose(got["batch_last_x"], got["single_x"], atol=1e-8)
    # form-finding's node model used the law: its posture carries the law's tensions
    assert got["formfind_ok"] and got["formfind_solve_converged"]
    for c in PASSIVES:
        assert got["formfind_tensions"][c] == pytest.approx(
            stiffness[c] * (got["formfind_lengths"][c] - rest[c]), abs=1e-6
        )
    # ... and found the spring law's posture
    for node, xyz in got["formfind_nodes"].items():
        np.testing.assert_allclose(
            xyz, formfound.topology.initial_nodes[node], atol=1e-7, err_msg=node
        )
    # MJCF: the toy law's realisation, a tendon spring of stiffness k and rest length L_held
    xml = got["mjcf"]
    for c in PASSIVES:
        assert f'springlength="0 {rest[c]!r}"' in xml, c
        assert f'stiffness="{stiffness[c]!r}"' in xml, c
