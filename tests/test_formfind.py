"""Form-finding (prismgen.formfind.finder), `prismgen formfind`, and family members that stand
(issue 12). The default run checks the committed members with the node model (no code
generation) and runs the CLI twice; the slow tests regenerate every committed member and
confirm it with the runtime solver."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import numpy as np
import pytest

from prismgen.cli import app as cli
from prismgen.formfind import families as found
from prismgen.formfind import finder as F
from prismgen.model.families import prism
from prismgen.model.loader import dump_topology, load_topology, without_source
from prismgen.statics.clearance import clearance
from prismgen.statics.guess import guess_posture

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "topologies" / "paper_triangular_2stage.yaml"
MEMBERS = sorted((Path(__file__).resolve().parent / "data" / "families").glob("*.yaml"))


def _member(path: Path) -> tuple[str, int, int]:
    pattern, p, ll = re.fullmatch(r"(paper|snelson)_p(\d+)_l(\d+)", path.stem).groups()
    return pattern, int(p), int(ll)


@pytest.fixture
def codegen_tmp(tmp_path, monkeypatch):
    monkeypatch.setenv("PRISMGEN_CODEGEN_DIR", str(tmp_path / "codegen"))
    return tmp_path


def _equilibrium_check(topology):
    """Independent of formfind's own search: the guess balances in the node model."""
    model = F.NodeModel(topology)
    x = model.x_of(guess_posture(topology))
    lam = model.multipliers(x)
    forces = float(np.abs(model.gradient(x, lam)).max())
    lengths = float(np.abs(model.constraints(x)).max())
    return model, x, lam, forces, lengths


# ----------------------------------------------------------------------------- the members
def test_committed_members_cover_the_issue():
    got = {_member(p) for p in MEMBERS}
    assert len(got) >= 30
    assert {pat for pat, _, _ in got} == {"paper", "snelson"}
    assert {4, 5, 6, 12} <= {p for _, p, _ in got}
    assert {2, 3, 6} <= {ll for _, _, ll in got}


@pytest.mark.parametrize("path", MEMBERS, ids=[p.stem for p in MEMBERS])
def test_committed_member_stands(path):
    """Converged (the guess is an equilibrium to 1e-6 N), stable (rig actuation for paper,
    own laws for snelson), no bar collisions at the bar diameter, no cable pushing,
    P-fold symmetric to 1e-9 m."""
    topology = load_topology(path)
    pattern, p, _ = _member(path)
    assert topology.bar_diameter_m == 0.02
    model, x, lam, forces, lengths = _equilibrium_check(topology)
    assert forces < 1e-6 and lengths < 1e-9
    act = F.resolve_actuation(topology)
    assert act == ("rig" if pattern == "paper" else "tension")
    eig, _ = F.stability_at(model, x, lam, act)
    assert eig.size == 0 or eig[0] > 0, eig[:3]
    report = clearance(topology, model.all_positions(x), bar_radius_m=0.01)
    assert not [c for c in report["collisions"] if ":" not in c[0] + c[1]]
    assert report["min_bar_bar_m"] > 0
    assert not F._pushing_cables(model, x, lam)
    sym = F.detect_symmetry(topology)
    assert sym is not None and sym.order == p
    assert F.symmetry_residual(model, sym, x) < F.SYMMETRY_TOL_M


@pytest.mark.slow
@pytest.mark.parametrize("path", MEMBERS, ids=[p.stem for p in MEMBERS])
def test_member_regenerates_and_the_runtime_confirms_it(path, codegen_tmp):
    pattern, p, ll = _member(path)
    fresh = found.prism(p, ll, pattern)
    committed = without_source(load_topology(path))
    assert fresh.cables == committed.cables
    for n, v in committed.initial_nodes.items():
        assert np.allclose(fresh.initial_nodes[n], v, atol=1e-9), n
    check = F.check_posture(fresh)
    assert check.ok, check.problems()
    assert check.moved_m < 1e-6


# ----------------------------------------------------------------------------- the model
def test_node_model_derivatives_match_finite_differences():
    rng = np.random.default_rng(7)
    for topology in (load_topology(PAPER), prism(3, 3)):
        model = F.NodeModel(topology)
        x = model.rebase(model.x_of(guess_posture(topology)))
        x = x + 0.01 * rng.normal(size=x.size)
        x = model.rebase(x)
        lam = rng.normal(size=model.m)

        def lag(v, model=model, lam=lam):
            return model.potential(v) + lam @ model.constraints(v)

        h = 1e-6
        num = np.array([(lag(x + h * e) - lag(x - h * e)) / (2 * h) for e in np.eye(x.size)])
        grad = model.gradient(x, lam)
        assert np.abs(grad - num).max() < 1e-5 * max(1.0, np.abs(grad).max())
        jac = model.constraint_jacobian(x)
        num_j = np.array(
            [
                (model.constraints(x + h * e) - model.constraints(x - h * e)) / (2 * h)
                for e in np.eye(x.size)
            ]
        ).T
        assert np.abs(jac - num_j).max() < 1e-6


def test_symmetry_detection():
    assert F.detect_symmetry(load_topology(PAPER)).order == 3
    assert F.detect_symmetry(prism(5, 2)).order == 5
    assert F.detect_symmetry(prism(6, 2, "snelson")).order == 6
    t = prism(4, 2)
    t = F.apply_overrides(t, {"a1.tension": 70})
    assert F.detect_symmetry(t) is None


def test_five_sided_robot_is_symmetric_stable_and_clear():
    """The issue's example: P = 5, L = 2 used to come out turned 3.09 rad with 46 collisions."""
    res = F.formfind(prism(5, 2))
    assert res.converged and res.stable and res.feasible
    assert res.symmetry_order == 5 and res.symmetry_residual_m < F.SYMMETRY_TOL_M
    twist = res.topology.initial_guess["plate.phi_z"]
    assert abs(twist) < 0.5  # the plate is not turned round
    assert not res.changed_inputs


@pytest.mark.slow
def test_symmetry_breaking_instability_is_reported():
    """A 6-stage snelson tower at 1800 N/m (not the family's stiffness) sways: the symmetric
    equilibrium is unstable, and the stable posture found is not symmetric, and says so."""
    t = prism(3, 6, "snelson")
    t = F.apply_overrides(t, {f"{c.name}.stiffness": 1800.0 for c in t.cables})
    res = F.formfind(t)
    assert res.converged and res.stable
    assert res.symmetry_residual_m > F.SYMMETRY_TOL_M
    assert "symmetry-breaking" in res.symmetry_note
    assert any("energy descent" in m for m in res.methods)


def test_apply_overrides_and_bad_values():
    t = F.apply_overrides(load_topology(PAPER), {"a1.tension": "70", "p1.law": "spring",
                                                 "p1.rest_length": 0.6, "gravity": "9.81"})  # fmt: skip
    assert t.cable("a1").tension_n == 70.0 and t.cable("p1").law == "spring"
    assert t.gravity == (0.0, 0.0, -9.81)
    for bad in ({"a1.tension": "x"}, {"zz.tension": 1}, {"a1.law": "glue"}, {"b11.length": 0}):
        with pytest.raises(F.FormFindError):
            F.apply_overrides(load_topology(PAPER), bad)
    with pytest.raises(F.FormFindError, match="needs length"):
        F.apply_overrides(load_topology(PAPER), {"a1.law": "length"})


# ----------------------------------------------------------------------------- the CLI
def test_formfind_recovers_the_paper_equilibrium_from_vertical_bars(codegen_tmp, capsys):
    shipped = load_topology(PAPER)
    vertical = dataclasses.replace(shipped, initial_nodes={}, initial_guess={"plate.z": 1.6})
    src, out, js = codegen_tmp / "vertical.yaml", codegen_tmp / "found.yaml", codegen_tmp / "r.json"
    src.write_text(dump_topology(vertical))
    assert cli.main(["formfind", str(src), "-o", str(out), "--json", str(js)]) == 0
    text = capsys.readouterr().out
    assert "3-fold symmetric" in text and "wrote" in text
    # reference: Newton in the node model from the shipped file's own guess (Table 2),
    # no symmetry, no formfind search
    model = F.NodeModel(shipped)
    ref = F.newton_kkt(model, model.x_of(guess_posture(shipped)), F.Subspace.full(model))
    assert ref.converged
    ref_nodes = model.all_positions(ref.x)
    found = load_topology(out)
    for name, pos in found.initial_nodes.items():
        assert np.linalg.norm(np.asarray(pos) - ref_nodes[name]) < 1e-6, name
    report = json.loads(js.read_text())
    assert report["runtime"]["converged"] and report["runtime"]["stable"]
    assert report["runtime"]["moved_m"] < 1e-6  # the runtime agrees with the node model
    assert report["formfind"]["symmetry_residual_m"] < F.SYMMETRY_TOL_M
    assert report["formfind"]["actuation"] == "rig" and report["formfind"]["feasible"]


def test_formfind_checks_output_paths_and_values_first(tmp_path, capsys):
    missing = tmp_path / "no" / "such" / "dir.yaml"
    assert cli.main(["formfind", str(PAPER), "-o", str(missing)]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert cli.main(["formfind", str(PAPER), "--set", "a1.tension=abc"]) == 2
    assert "not a number" in capsys.readouterr().err


def test_new_prism_refuses_a_member_that_does_not_stand(codegen_tmp, capsys):
    out = codegen_tmp / "wide.yaml"
    args = ["new", "prism", "--sides", "12", "--stages", "2", "--pattern", "snelson",
            "--radius", "0.6", "-o", str(out)]  # fmt: skip
    assert cli.main(args) == 3  # converged, but bars collide: not a posture it can hold
    err = capsys.readouterr().err
    assert "does not stand" in err and "bars collide" in err and "nothing written" in err
    assert not out.exists()
    assert cli.main([*args, "--force"]) == 0
    assert out.exists()


@pytest.mark.slow  # generates the paper module's code (a minute or more on a shared machine)
def test_new_prism_readme_member_stands(codegen_tmp, capsys):
    out = codegen_tmp / "quad2.yaml"
    assert cli.main(["new", "prism", "--sides", "4", "--stages", "2", "-o", str(out)]) == 0
    assert "its guess is its equilibrium" in capsys.readouterr().out
    t = load_topology(out)
    assert abs(t.initial_guess["plate.phi_z"]) < 0.5  # not turned 2.99 rad as before


@pytest.mark.parametrize("path", sorted((ROOT / "topologies").glob("*.yaml")), ids=lambda p: p.stem)
def test_every_shipped_topology_stands_up_from_vertical_bars(path):
    t = load_topology(path)
    vertical = dataclasses.replace(
        t,
        initial_nodes={},
        initial_guess={k: v for k, v in t.initial_guess.items() if k.endswith(".z")},
    )
    res = F.formfind(vertical)
    assert res.converged and res.stable and res.feasible, res.reason
    assert res.symmetry_order >= 3 and res.symmetry_residual_m < F.SYMMETRY_TOL_M
    _, _, _, forces, lengths = _equilibrium_check(res.topology)
    assert forces < 1e-6 and lengths < 1e-9


# ----------------------------------------------------------------------------- one start
def test_a_file_is_form_found_from_the_start_it_is_solved_from():
    """rot_* plate guesses, theta_* joint guesses and guessed tips are read once
    (prismgen.statics.guess): Robot.initial_x and form-finding start at the same posture."""
    from prismgen.api import Robot

    robot = Robot.load(PAPER)
    mod = robot.module
    base = load_topology(PAPER)
    guess = {k: v for k, v in base.initial_guess.items() if ".phi_" not in k}
    guess.update({"plate.rot_x": 0.04, "plate.rot_y": -0.03, "plate.rot_z": 1.7})
    guess.update({"b11.theta_x": 0.2, "b11.theta_y": -0.1, "b22.theta_y": 0.15})
    nodes = {n: v for n, v in base.initial_nodes.items() if n != "n1b"}
    variants = {
        "rot and theta": dataclasses.replace(base, initial_guess=guess, initial_nodes=nodes),
        "the file's own": base,
    }
    for what, topo in variants.items():
        q = robot.initial_x(topo)[: mod.NQ]
        solve_start = dict(zip(mod.NODE_NAMES, mod.node_positions(q).reshape(-1, 3), strict=True))
        model = F.NodeModel(topo)
        ff_start = model.all_positions(model.x_of(guess_posture(topo)))
        for n, p in solve_start.items():
            np.testing.assert_allclose(ff_start[n], p, atol=1e-12, err_msg=f"{what}: {n}")
    # the guesses were read, not ignored: the plate turned by about 1.7 / 2 rad (rho = 4 sigma)
    q = robot.initial_x(variants["rot and theta"])[: mod.NQ]
    assert q[list(mod.COORDINATE_NAMES).index("plate.rot_z")] == pytest.approx(1.7)
    assert q[list(mod.COORDINATE_NAMES).index("b11.theta_x")] == pytest.approx(0.2)
