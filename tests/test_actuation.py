"""Actuation is part of the design (issue 25): one actuation, one verdict, answers that help.

- the format: `actuation:` in a topology file, its errors with file:line:col;
- one verdict: a family member run through `new`, `solve`, `formfind`, `simulate --settle`
  and `sweep` is judged stable (or not) by all five under the same actuation;
- unstable and singular postures exit 3 unless --allow-unstable;
- a failed solve prints its last iterate under a heading that says it is not an
  equilibrium, with the causes it can see;
- `ik` with no --free-inputs on a design with more actuated inputs than targets chooses
  them, and says why; a target it cannot reach fails with a physical reason.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from prismgen.api import Robot
from prismgen.cli.app import main
from prismgen.errors import TopologyError
from prismgen.model.loader import dump_topology, load_topology_text
from prismgen.model.overrides import actuation_laws, rig_actuation
from prismgen.paths import shipped_dir

PAPER = shipped_dir("topologies") / "paper_triangular_2stage.yaml"
# the paper robot's file without its own `actuation:` line (each test adds one)
BARE = "".join(
    line
    for line in PAPER.read_text().splitlines(keepends=True)
    if not line.startswith("actuation:")
)


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


# ------------------------------------------------------------------------------ format
def test_actuation_forms_round_trip_and_resolve():
    text = BARE
    assert "actuation: rig" in PAPER.read_text()  # how the robot is driven
    for extra, laws in (
        ("", {}),
        ("actuation: tension\n", {}),
        ("actuation: rig\n", None),
        ("actuation: {a1: length, p2: spring}\n", {"a1.law": "length", "p2.law": "spring"}),
    ):
        topo = load_topology_text(text + extra, "x.yaml")
        again = load_topology_text(dump_topology(topo), "y.yaml")
        assert again.actuation == topo.actuation
        want = rig_actuation(topo) if laws is None else laws
        assert actuation_laws(topo) == want
        assert actuation_laws(topo, "tension") == {}
        assert actuation_laws(topo, "rig") == rig_actuation(topo)


@pytest.mark.parametrize(
    "extra, message",
    [
        ("actuation: servo\n", "[actuation] 'servo' is not one of tension, rig"),
        ("actuation: {a1: lenght}\n", "did you mean 'length'"),
        ("actuation: {x9: length}\n", "[actuation.x9] unknown cable 'x9'"),
        ("actuation: {s: spring}\n", "cable 's' has no stiffness"),
    ],
)
def test_actuation_errors_name_the_place(extra, message):
    text = BARE
    line = text.count("\n") + 1
    with pytest.raises(TopologyError) as exc:
        load_topology_text(text + extra, "x.yaml")
    assert message in str(exc.value)
    assert f"x.yaml:{line}:" in str(exc.value)


def test_robot_under_rig_actuation_is_the_rig():
    """The same posture as the file's (values taken from it), held lengths and springs."""
    tension = Robot.load(PAPER, actuation="tension")
    rig = Robot.load(PAPER)  # the file's own actuation: the rig's
    a, b = tension.solve(), rig.solve()
    assert a.converged and b.converged
    assert {c: s.law for c, s in b.cables.items()} == {
        "a1": "length", "a2": "length", "a3": "length",
        "p1": "spring", "p2": "spring", "p3": "spring", "s": "length",
    }  # fmt: skip
    for n in a.nodes:
        assert abs(a.nodes[n] - b.nodes[n]).max() < 1e-9
    # the same result as the six --set flags it replaces
    c = tension.solve(overrides=rig_actuation(tension.topology))
    assert b.stability.min_eigenvalue == pytest.approx(c.stability.min_eigenvalue, rel=1e-9)
    assert rig.actuated_inputs() == ["a1.length", "a2.length", "a3.length"]


# ------------------------------------------------------------------------- one verdict
DESIGNS = [(3, 2, "paper"), (4, 3, "paper"), (6, 2, "paper"), (6, 2, "snelson")]


@pytest.mark.slow  # five commands, MuJoCo and a sweep per design
@pytest.mark.parametrize("sides, stages, pattern", DESIGNS, ids=lambda v: str(v))
def test_one_verdict(tmp_path, capsys, sides, stages, pattern):
    """`new`, `solve`, `formfind`, `simulate --settle` and `sweep` judge one design alike."""
    pytest.importorskip("mujoco")
    design = tmp_path / "design.yaml"
    code, out, err = run(
        capsys, "new", "prism", "--sides", sides, "--stages", stages,
        "--pattern", pattern, "-o", design,
    )  # fmt: skip
    new_stable = code == 0 and "stable under" in out
    assert code in (0, 1), err
    if code != 0:  # `new` refused it: the others must say why too (write it anyway)
        run(capsys, "new", "prism", "--sides", sides, "--stages", stages,
            "--pattern", pattern, "-o", design, "--force")  # fmt: skip
    assert "actuation: rig" in design.read_text()

    code, out, err = run(capsys, "solve", design, "--json", tmp_path / "solve.json")
    solved = json.loads((tmp_path / "solve.json").read_text())
    solve_stable = bool(solved["converged"] and solved["stability"]["stable"])
    assert code == (0 if solve_stable and solved["feasible"] else 3), (code, err)

    code, out, err = run(capsys, "formfind", design, "--json", tmp_path / "ff.json")
    ff = json.loads((tmp_path / "ff.json").read_text())
    formfind_stable = bool(ff["formfind"]["stable"] and ff["runtime"]["stable"])

    code, out, err = run(
        capsys, "simulate", design, "--settle", "--max-time", "30",
        "--json", tmp_path / "settle.json",
    )  # fmt: skip
    simulate_stable = code == 0

    spec = tmp_path / "spec.yaml"
    spec.write_text(
        f"family: prism\npattern: {pattern}\ngrid: {{sides: [{sides}], stages: [{stages}]}}\n"
    )
    code, out, err = run(capsys, "sweep", spec, "-o", tmp_path / "sweep", "--workers", "1",
                         "--quiet", "--no-plots")  # fmt: skip
    assert code in (0, 1), err
    with open(tmp_path / "sweep" / "designs.csv", newline="") as fh:
        (row,) = list(csv.DictReader(fh))
    sweep_stable = row["stable"] == "true"

    verdicts = {
        "new": new_stable,
        "solve": solve_stable,
        "formfind": formfind_stable,
        "simulate": simulate_stable,
        "sweep": sweep_stable,
    }
    assert len(set(verdicts.values())) == 1, verdicts
    assert row["actuation"] == ("rig" if pattern == "paper" else "tension")
    assert solved["actuation"] == "rig"


# -------------------------------------------------------------------------- verdicts
# the tests of quad3 (formfound and generated once) run in one xdist worker (--dist
# loadgroup, pyproject.toml), with tests/test_certificate.py's 4x3 paper member (the same
# generated module, found in the session's cache by whichever runs second)
uses_quad3 = pytest.mark.xdist_group("paper_p4_l3")


@pytest.fixture(scope="module")
def quad3(tmp_path_factory) -> Path:
    """The 4x3 paper-pattern design, as `new prism` writes it."""
    path = tmp_path_factory.mktemp("quad3") / "quad3.yaml"
    assert main(["new", "prism", "--sides", "4", "--stages", "3", "-o", str(path)]) == 0
    return path


@uses_quad3
def test_unstable_is_not_ok(quad3, capsys):
    """Under the file's tension laws the 4x3 design is unstable: exit 3, one-line reason."""
    code, out, err = run(capsys, "solve", quad3, "--actuation", "tension")
    assert code == 3
    assert "UNSTABLE" in out
    assert "not a posture the robot can hold: unstable (smallest eigenvalue" in err
    code, _, _ = run(capsys, "solve", quad3, "--actuation", "tension", "--allow-unstable")
    assert code == 0
    code, out, _ = run(capsys, "solve", quad3)  # its own actuation: the rig's
    assert code == 0 and "actuation: rig" in out and "stability: stable" in out


def test_a_failed_solve_reads_as_a_failure(capsys):
    code, out, err = run(
        capsys, "solve", PAPER, "--actuation", "tension", "--set", "a1.tension=2000"
    )
    assert code == 1
    head, _, rest = out.partition("last iterate, NOT an equilibrium")
    assert "NOT converged" in head and "at the last iterate:" in head
    assert "cables:" in rest and "cables:" not in head


@uses_quad3
def test_ik_chooses_its_inputs_and_reaches_2cm_off_centre(quad3, capsys, tmp_path):
    out_json = tmp_path / "ik.json"
    code, out, err = run(capsys, "ik", quad3, "--target", "0.02,0,2.4148", "--json", out_json)
    assert code == 0, out + err
    res = json.loads(out_json.read_text())
    chosen = res["ik"]["chosen"]
    assert len(chosen["inputs"]) == 3
    # the top module's held lengths are tied in a self-stress with its bars: left out
    assert set(chosen["left_out"]) == {f"a3_{i}.length" for i in range(1, 5)}
    assert all(name.startswith("a1_") for name in chosen["inputs"])
    assert "ik: chose" in out
    assert abs(res["coordinates"]["plate2.x"] - 0.02) < 1e-9


@uses_quad3
def test_ik_that_cannot_reach_says_why(quad3, capsys):
    code, out, err = run(capsys, "ik", quad3, "--target", "0.3,0,2.4")
    assert code == 1
    first = out.splitlines()[0]
    assert "by the linear estimate: the target needs" in first
    assert "would push on the way" in first or "would go slack on the way" in first


@uses_quad3
def test_ik_refuses_inputs_tied_in_a_self_stress(quad3, capsys):
    code, out, err = run(
        capsys, "ik", quad3, "--target", "0.002,0,2.4148",
        "--free-inputs", "a3_1.length,a3_2.length,a3_3.length",
    )  # fmt: skip
    assert code == 1
    assert "tied in a self-stress" in out.splitlines()[0]


@pytest.mark.slow
def test_one_verdict_for_the_shipped_paper_robot(tmp_path, capsys):
    """The shipped file (the rig's actuation) and its family twin agree: stable, in `solve`,
    `formfind` and `simulate --settle`; under the paper's tension model all three say not."""
    pytest.importorskip("mujoco")
    for actuation, stable in (("file", True), ("tension", False)):
        act = ["--actuation", actuation]
        code, _, _ = run(capsys, "solve", PAPER, *act, "--json", tmp_path / "s.json")
        solved = json.loads((tmp_path / "s.json").read_text())
        assert solved["stability"]["stable"] is stable and code == (0 if stable else 3)
        run(capsys, "formfind", PAPER, *act, "--json", tmp_path / "ff.json")
        ff = json.loads((tmp_path / "ff.json").read_text())
        assert ff["runtime"]["stable"] is stable, ff["runtime"]
        code, _, _ = run(
            capsys, "simulate", PAPER, *act, "--settle", "--max-time", "20",
            "--json", tmp_path / "settle.json",
        )  # fmt: skip
        assert (code == 0) is stable
