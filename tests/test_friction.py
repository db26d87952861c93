"""Friction at the pulleys (prismgen.model.friction, prismgen.statics.friction).

Independent checks: the capstan's and a bearing pulley's closed forms on a hanging load,
the friction rows' Jacobian against finite differences, mu = 0 and mu -> 0 against the
frictionless solve, a loading/unloading loop that closes as mu -> 0, the certificate
catching a contact outside its band, and the state's round trip through a motion CSV.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.cli import app as cli
from prismgen.errors import TopologyError
from prismgen.model.friction import Friction, band_excess, contact_terms
from prismgen.model.loader import load_topology_text
from prismgen.model.registry import shipped_topology_paths
from prismgen.statics import friction as F

HANG = Path(__file__).parent / "data" / "capstan_hang.yaml"
PAPER = "paper_triangular_2stage"
G = 9.80665
LOAD_N = 3.0 * G / 3  # each of the three wires carries a third of the 3 kg plate


@pytest.fixture(scope="module")
def hang() -> Robot:
    return Robot.load(HANG)


@pytest.fixture(scope="module")
def paper() -> Robot:
    return Robot.load(PAPER)


def _set_all(t: float) -> dict:
    return {f"w{i}.tension": t for i in (1, 2, 3)}


def test_capstan_holds_the_load_until_the_ratio_passes_exp_mu_theta(hang):
    mu = 0.15
    ref = hang.solve({"friction": mu, **_set_all(LOAD_N)})
    assert ref.converged and ref.friction is not None
    theta = ref.friction.pulleys[0].wrap_rad
    assert 3.1 < theta < math.pi  # the wire turns back over the guide
    kappa = math.exp(mu * theta)
    for ratio, holds in ((kappa * (1 - 1e-4), True), (kappa * (1 + 1e-3), False),
                         (1 / kappa * (1 + 1e-4), True), (1 / kappa * (1 - 1e-3), False)):  # fmt: skip
        res = hang.solve({"friction": mu, **_set_all(LOAD_N * ratio)})
        assert res.converged is holds, (ratio / kappa, res.reason)
        if holds:
            assert res.certificate.passed
            for p in res.friction.pulleys:  # the plate side still carries the load
                assert p.state == "stick"
                assert p.tension_out_n == pytest.approx(LOAD_N, rel=1e-9)
                assert p.tension_in_n == pytest.approx(LOAD_N * ratio, rel=1e-12)
        else:
            assert "friction" in res.reason


def test_bearing_pulley_closed_form(hang):
    mu, r_p, r_b = 0.05, 0.02, 0.004
    topo = hang.topology
    cables = tuple(
        dataclasses.replace(c, friction=Friction("bearing", mu, r_p, r_b)) for c in topo.cables
    )
    robot = Robot.from_topology(dataclasses.replace(topo, cables=cables))
    ref = robot.solve(_set_all(LOAD_N))
    p0 = ref.friction.pulleys[0]
    # the wire turns through theta: the axle load |T_in u_in + T_out u_out| with both
    # tensions equal is 2 T sin(theta / 2); at the band's edge T_in - T_out = rho |F|
    rho = mu * r_b / r_p
    half = p0.wrap_rad / 2
    # solve T_in - L = rho sqrt(T_in^2 + L^2 - 2 T_in L cos(theta)) for T_in (upper edge)
    c = math.cos(2 * half)
    a, b, cc = 1 - rho**2, -2 * LOAD_N * (1 - rho**2 * c), LOAD_N**2 * (1 - rho**2)
    edge = (-b + math.sqrt(b * b - 4 * a * cc)) / (2 * a)
    assert edge > LOAD_N
    inside = robot.solve(_set_all(edge * (1 - 1e-5)))
    outside = robot.solve(_set_all(edge * (1 + 1e-4)))
    assert inside.converged and inside.certificate.passed, inside.reason
    assert not outside.converged
    g, _ = band_excess(Friction("bearing", mu, r_p, r_b), edge, LOAD_N, (0, 0, -1), (0, 0, -1))
    # straight through (theta = pi: both unit vectors down) the closed form is exact
    assert abs(g) < 1e-9 or p0.wrap_rad < math.pi


def test_contact_terms_partials_match_finite_differences():
    rng = np.random.default_rng(3)
    for f in (Friction("capstan", 0.3), Friction("bearing", 0.01, 0.02, 0.005)):
        for s in (1, -1):
            for _ in range(5):
                tp, tn = rng.uniform(10, 100, 2)
                up = rng.normal(size=3)
                un = rng.normal(size=3)
                up, un = up / np.linalg.norm(up), un / np.linalg.norm(un)
                g, gp, gn, gup, gun = contact_terms(f, s, tp, tn, tuple(up), tuple(un))
                h = 1e-6
                num = [(contact_terms(f, s, tp + h, tn, tuple(up), tuple(un))[0]
                        - contact_terms(f, s, tp - h, tn, tuple(up), tuple(un))[0]) / (2 * h),
                       (contact_terms(f, s, tp, tn + h, tuple(up), tuple(un))[0]
                        - contact_terms(f, s, tp, tn - h, tuple(up), tuple(un))[0]) / (2 * h)]  # fmt: skip
                assert [gp, gn] == pytest.approx(num, rel=1e-6, abs=1e-8)
                for k in range(3):
                    d = np.zeros(3)
                    d[k] = h
                    n1 = (contact_terms(f, s, tp, tn, tuple(up + d), tuple(un))[0]
                          - contact_terms(f, s, tp, tn, tuple(up - d), tuple(un))[0]) / (2 * h)  # fmt: skip
                    n2 = (contact_terms(f, s, tp, tn, tuple(up), tuple(un + d))[0]
                          - contact_terms(f, s, tp, tn, tuple(up), tuple(un - d))[0]) / (2 * h)  # fmt: skip
                    assert gup[k] == pytest.approx(n1, rel=1e-5, abs=1e-6)
                    assert gun[k] == pytest.approx(n2, rel=1e-5, abs=1e-6)


def test_friction_rows_jacobian_matches_finite_differences(paper):
    system = paper.system
    for model in ("capstan", "bearing"):
        fr = (
            Friction("capstan", 0.2)
            if model == "capstan"
            else Friction("bearing", 0.05, 0.01, 0.004)
        )
        topo = dataclasses.replace(
            system.topology,
            cables=tuple(dataclasses.replace(c, friction=fr) for c in system.topology.cables),
        )
        plan = system.friction_plan(topo)
        base = paper.solve()
        state = F.initial_state(plan, system.module, base.x)
        rng = np.random.default_rng(1)
        for _ in range(3):
            modes = {fc.name: [int(v) for v in rng.integers(-1, 2, len(fc.contacts))]
                     for fc in plan.cables}  # fmt: skip
            for fc in plan.cables:
                if fc.closed and all(modes[fc.name]):
                    modes[fc.name][0] = 0
            prob = F.Problem(system, plan, base.p, state, modes)
            xf = np.concatenate([base.x, rng.uniform(50, 100, plan.n_extra)])
            xf += rng.normal(0, 1e-3, xf.size)
            _, jac = prob.fun(xf)
            num = np.zeros_like(jac)
            h = 1e-6
            for k in range(xf.size):
                d = np.zeros_like(xf)
                d[k] = h
                num[:, k] = (prob.fun(xf + d)[0] - prob.fun(xf - d)[0]) / (2 * h)
            assert np.max(np.abs(jac - num)) <= 1e-7 * max(1.0, np.max(np.abs(num)))


@pytest.mark.parametrize("path", sorted(shipped_topology_paths()), ids=lambda p: p.stem)
def test_mu_zero_and_all_sticking_reproduce_the_frictionless_equilibrium(path):
    robot = Robot.load(path)
    plain = robot.solve()
    assert robot.solve({"friction": 0.0}).x.tolist() == plain.x.tolist()  # mu 0: no friction
    with_contacts = [c for c in robot.topology.cables if c.contacts()]
    if not with_contacts or not plain.converged:
        return
    # friction, from the frictionless state at the same inputs: every contact sticks there
    res = robot.solve({"friction": 0.2})
    assert res.converged and res.certificate.passed, res.reason
    assert np.max(np.abs(res.x - plain.x)) < 1e-12
    assert all(p.state == "stick" for p in res.friction.pulleys)
    for cable, ts in res.friction.segment_tensions_n.items():
        assert ts == pytest.approx([plain.cables[cable].tension_n] * len(ts), abs=1e-12)


def test_small_mu_tends_to_the_frictionless_equilibrium(paper):
    # from the file's own equilibrium (every contact sticking), a1 wound in by 6 mm
    length = paper.solve().inputs["a1.length"]
    new = {"a1.length": length - 0.006}
    plain = paper.solve(new)
    nq = paper.module.NQ
    gaps = []
    for mu in (1e-3, 1e-4, 1e-5):
        start = paper.solve({"friction": mu})
        res = paper.solve({"friction": mu, **new}, guess=start)
        assert res.converged and res.certificate.passed, res.reason
        gaps.append(float(np.max(np.abs(res.x[:nq] - plain.x[:nq]))))
    # about linear in mu (the robot's soft twist makes the constant large: 0.1 N of tension
    # difference moves the plate by a fraction of a millimetre)
    assert gaps[0] > gaps[1] > gaps[2]
    assert gaps[2] < 0.3 * gaps[1] and gaps[1] < 0.3 * gaps[0]


def _loop_width(robot: Robot, mu: float, amplitude_m: float = 0.006) -> float:
    """The widest gap in plate twist (rad) between the loading and unloading halves."""
    length = robot.solve().inputs["a1.length"]
    down = [length - amplitude_m * k / 6 for k in range(7)]
    rows = [{"a1.length": v} for v in down + down[-2::-1]]
    res = robot.motion(rows, "forward", overrides={"friction": mu})
    assert all(r.converged and r.certificate.passed for r in res), [r.reason for r in res]
    twist = [r.coordinates["plate.phi_z"] for r in res]
    n = len(down)
    return max(abs(twist[k] - twist[2 * n - 2 - k]) for k in range(n))


def test_loading_and_unloading_loop_shrinks_with_mu_and_closes(paper):
    # a loop where contacts slip (at mu 0.05, 6 mm of winding), closing as mu -> 0; at a
    # large mu every contact sticks over this amplitude and the motion is reversible
    assert _loop_width(paper, 0.05) > 1e-3
    widths = [_loop_width(paper, mu) for mu in (1e-3, 1e-4, 1e-5)]
    assert widths[0] > widths[1] > widths[2]
    assert widths[2] < 0.05 * widths[0]
    assert _loop_width(paper, 0.3) < 1e-9


def test_certificate_names_a_contact_outside_its_band(paper):
    length = paper.solve().inputs["a1.length"]
    start = paper.solve({"friction": 0.3})
    res = paper.solve({"friction": 0.3, "a1.length": length - 0.006}, guess=start)
    assert res.converged and res.certificate.passed
    assert all(p.state == "stick" for p in res.friction.pulleys)
    # the same posture and tensions, in balance, judged with a tenth of the friction:
    # the contact with the largest tension ratio is outside its band
    topo = res.topology
    weak = dataclasses.replace(topo, cables=tuple(
        dataclasses.replace(c, friction=c.friction.with_mu(0.03)) for c in topo.cables))  # fmt: skip
    plan = paper.system.friction_plan(weak)
    cert = F.certify_posture(paper.system, plan, res.x, res.p, res.friction.extra)
    assert not cert.passed and cert.worst.startswith("pulley "), cert.worst
    balanced = F.certify_posture(
        paper.system, paper.system.friction_plan(topo), res.x, res.p, res.friction.extra
    )
    assert balanced.passed
    # and a segment tension changed breaks a balance
    extra = res.friction.extra.copy()
    extra[0] *= 1.2
    assert not F.certify_posture(paper.system, plan, res.x, res.p, extra).passed


def test_motion_csv_carries_the_state_to_history(paper, tmp_path, capsys):
    length = paper.solve().inputs["a1.length"]
    inputs = tmp_path / "in.csv"
    inputs.write_text("time,a1.length\n" + "".join(
        f"{k},{length - 0.002 * k!r}\n" for k in range(4)))  # fmt: skip
    out = tmp_path / "m.csv"
    assert (
        cli.main(["motion", PAPER, "--friction", "0.1", "--inputs", str(inputs), "-o", str(out)])
        == 0
    )
    header = out.read_text().splitlines()[0].split(",")
    assert "a1.n12.contact" in header and "s.segment5.tension" in header
    # the last row's state, read back, is the state the last result carries
    res = paper.motion([{"a1.length": length - 0.002 * k} for k in range(1, 4)], "forward",
                       overrides={"friction": 0.1})  # fmt: skip
    from prismgen.io.friction_state import friction_history

    topo = res[-1].topology
    state = friction_history(str(out), paper.system.friction_plan(topo), topo)
    for cable, seg in res[-1].friction.state.segment_lengths_m.items():
        assert state.segment_lengths_m[cable] == pytest.approx(seg, abs=1e-9)
    js = tmp_path / "o.json"
    assert cli.main(["solve", PAPER, "--friction", "0.1", "--history", str(out),
                     "--set", f"a1.length={length - 0.006!r}", "--json", str(js)]) == 0  # fmt: skip
    data = json.loads(js.read_text())
    assert data["certificate"]["passed"] and len(data["pulleys"]) == 12
    assert set(data["segment_tensions_n"]) == {"a1", "a2", "a3", "p1", "p2", "p3", "s"}
    assert cli.main(["solve", PAPER, "--friction", "0.1", "--history", str(js)]) == 0
    capsys.readouterr()


def test_solve_friction_band_is_a_band(tmp_path, capsys):
    out = tmp_path / "b.json"
    assert (
        cli.main(["solve", PAPER, "--friction", "0.1", "--friction-band", "--json", str(out)]) == 0
    )
    band = json.loads(out.read_text())["friction_band"]
    assert band["converged"]
    assert band["z"]["min"] < band["frictionless"]["z"] < band["z"]["max"]
    assert band["phi_z"]["min"] < band["frictionless"]["phi_z"] < band["phi_z"]["max"]
    assert all(e["certificate"]["passed"] for e in band["extremes"].values())
    assert "friction band: plate height" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("entry", "message"),
    [
        ("{model: capstan, mu: 3}", "must be <= 2"),
        ("{model: capstn, mu: 0.1}", "is not one of"),
        ("{model: bearing, mu: 0.01}", "needs pulley_radius_m"),
        ("{model: capstan, mu: 0.1, bore_radius_m: 0.004}", "is for model bearing"),
        ("{model: bearing, mu: 0.01, pulley_radius_m: 0.004, bore_radius_m: 0.01}", "smaller"),
        ("{mu: 0.1}", "model"),
    ],
)
def test_bad_friction_in_a_file_names_the_place(entry, message):
    text = HANG.read_text().replace(
        "w1: {route: [g1, q1, c1], law: tension, tension: 9.80665}",
        f"w1: {{route: [g1, q1, c1], law: tension, tension: 9.80665, friction: {entry}}}",
    )
    with pytest.raises(TopologyError) as err:
        load_topology_text(text, "hang.yaml")
    assert "hang.yaml:" in str(err.value) and "cables.w1.friction" in str(err.value)
    assert message in str(err.value)


def test_defaults_friction_and_a_cable_that_opts_out():
    text = (
        HANG.read_text()
        .replace("cables:", "defaults:\n  friction: {model: capstan, mu: 0.2}\ncables:")
        .replace("tension: 9.80665}\n  w3", "tension: 9.80665, friction: none}\n  w3")
    )
    topo = load_topology_text(text, "hang.yaml")
    assert [c.friction is not None for c in topo.cables] == [True, False, True]


def test_cli_refuses_mu_on_a_cable_without_a_contact_and_paper_formulation(capsys):
    assert cli.main(["solve", "snelson_p3", "--set", "nope.mu=0.1"]) == 2
    assert cli.main(["solve", PAPER, "--formulation", "paper", "--friction", "0.1"]) == 2
    assert cli.main(["solve", PAPER, "--friction", "3"]) == 2
    assert cli.main(["ik", PAPER, "--friction", "0.1", "--target", "0,0,1.6"]) == 2
    capsys.readouterr()
