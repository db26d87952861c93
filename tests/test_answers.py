"""Every answer right or flagged (issue 11): converged results are equilibria.

The check here is written in the test, not taken from prismgen.statics.certificate: virtual work.
From a result's node positions, cable tensions and the constrained bars' forces it builds the
Lagrangian V(nodes) = weight + sum_c t_c L_c + sum_b lambda_b (|n_a - n_b| - l_b) with the
reported multipliers fixed, and moves the nodes along every admissible rigid motion (a free
plate with the bars jointed on it; a bar on a universal joint about its two joint axes; a
free point in x, y, z). At an equilibrium every such derivative vanishes.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from prismgen.api import Robot
from prismgen.model.registry import shipped_topology_paths
from prismgen.symbolic.spec import layout_of

SHIPPED = {p.stem: p for p in shipped_topology_paths()}
ROBOTS: dict[str, Robot] = {}


def robot(name: str) -> Robot:
    if name not in ROBOTS:
        if name in SHIPPED:
            ROBOTS[name] = Robot.load(SHIPPED[name])
        else:
            from prismgen.formfind.families import prism

            sides, stages, pattern = name.split("-")
            ROBOTS[name] = Robot.from_topology(prism(int(sides), int(stages), pattern))
    return ROBOTS[name]


def _rotate(points: np.ndarray, centre: np.ndarray, axis: np.ndarray, eps: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    v = points - centre
    return (
        centre
        + v * math.cos(eps)
        + np.cross(axis, v) * math.sin(eps)
        + np.outer(v @ axis, axis) * (1 - math.cos(eps))
    )


def virtual_work_residuals(rb: Robot, res) -> tuple[float, float]:
    """(largest |dV/d eps| over admissible motions, the load scale), in N (m of motion)."""
    topo, mod = rb.topology, rb.module
    names = list(mod.NODE_NAMES)
    ni = {n: i for i, n in enumerate(names)}
    nodes0 = np.array([res.nodes[n] for n in names])
    p = res.p
    inputs = dict(zip(mod.INPUT_NAMES, p))
    g = p[0:3]
    tens = np.array([res.cables[c.name].tension_n for c in topo.cables])
    lam = res.x[mod.NQ : mod.NQ + mod.NB]
    constrained = [topo.bar(b) for b in mod.CLOSURE_NAMES]
    body_of = topo.body_of_node()

    def lagrangian(nodes: np.ndarray) -> float:
        v = 0.0
        for n in names:
            v -= inputs[f"{n}.mass"] * (g @ nodes[ni[n]])
        for bar in topo.bars:
            mid = 0.5 * (nodes[ni[bar.ends[0]]] + nodes[ni[bar.ends[1]]])
            v -= inputs[f"{bar.name}.mass"] * (g @ mid)
        for c, cable in enumerate(topo.cables):
            length = sum(np.linalg.norm(nodes[ni[a]] - nodes[ni[b]]) for a, b in cable.segments())
            v += tens[c] * length
        for k, bar in enumerate(constrained):
            d = np.linalg.norm(nodes[ni[bar.ends[0]]] - nodes[ni[bar.ends[1]]])
            v += lam[k] * (d - bar.length_m)
        return v

    motions = []  # functions eps -> nodes
    # free plates: the plate nodes and every bar tip jointed on them move rigidly
    for plate in topo.free_plates():
        moving = [ni[n] for n in plate.nodes]
        for bar in topo.bars:
            if topo.bar_kind(bar) == "rooted" and body_of.get(bar.ends[0]) == plate.name:
                moving.append(ni[bar.ends[1]])
        moving = np.array(moving)
        centre = nodes0[moving].mean(axis=0)
        for axis in np.eye(3):

            def shift(eps, moving=moving, axis=axis):
                out = nodes0.copy()
                out[moving] += eps * axis
                return out

            def turn(eps, moving=moving, axis=axis, centre=centre):
                out = nodes0.copy()
                out[moving] = _rotate(nodes0[moving], centre, axis, eps)
                return out

            motions += [shift, turn]
    # the plate's own weight moves with it: add it as a point at its centre of mass
    plate_mass = {pl.name: inputs[f"{pl.name}.mass"] for pl in topo.free_plates()}
    # bars on universal joints at body nodes: rotations about the two joint axes
    frames = {b.name: _fixed_frame(b) for b in topo.bodies if b.kind == "fixed"}
    for plate in topo.free_plates():
        frames[plate.name] = _fit_frame(plate, nodes0, ni)
    for bar in topo.bars:
        if topo.bar_kind(bar) != "rooted":
            continue
        r, t = ni[bar.ends[0]], ni[bar.ends[1]]
        a1 = frames[body_of[bar.ends[0]]][:, 0]
        d = nodes0[t] - nodes0[r]
        a2 = np.cross(a1, d)
        axes = [a1] + ([a2] if np.linalg.norm(a2) > 1e-9 else [])
        for axis in axes:

            def swing(eps, r=r, t=t, axis=axis):
                out = nodes0.copy()
                out[t] = _rotate(nodes0[t : t + 1], nodes0[r], axis, eps)[0]
                return out

            motions.append(swing)
    # points of no body
    owned = set(body_of) | {b.ends[1] for b in topo.bars if topo.bar_kind(b) == "rooted"}
    for n in names:
        if n in owned:
            continue
        for axis in np.eye(3):

            def move(eps, i=ni[n], axis=axis):
                out = nodes0.copy()
                out[i] += eps * axis
                return out

            motions.append(move)

    h = 1e-6
    worst = 0.0
    for m in motions:
        plus, minus = m(h), m(-h)
        dv = (lagrangian(plus) - lagrangian(minus)) / (2 * h)
        # plate weights: the plate centre of mass moves with its nodes
        for plate in topo.free_plates():
            idx = [ni[n] for n in plate.nodes]
            c_plus = _com(plate, plus, idx)
            c_minus = _com(plate, minus, idx)
            dv -= plate_mass[plate.name] * (g @ (c_plus - c_minus)) / (2 * h)
        worst = max(worst, abs(dv))
    weight = sum(abs(v) for k, v in inputs.items() if k.endswith(".mass")) * np.linalg.norm(g)
    scale = max(1.0, float(np.abs(tens).max()), float(np.abs(lam).max()) if lam.size else 0.0)
    return worst, max(scale, weight)


def _fixed_frame(body) -> np.ndarray:
    from prismgen.model.rotations import rotation_xyz

    return rotation_xyz(body.euler_xyz)


def _fit_frame(plate, nodes0, ni) -> np.ndarray:
    local = np.array([plate.nodes[n] for n in plate.nodes])
    world = np.array([nodes0[ni[n]] for n in plate.nodes])
    h = (local - local.mean(0)).T @ (world - world.mean(0))
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    return vt.T @ np.diag([1, 1, d]) @ u.T


def _com(plate, nodes, idx) -> np.ndarray:
    local = np.array([plate.nodes[n] for n in plate.nodes])
    world = nodes[idx]
    h = (local - local.mean(0)).T @ (world - world.mean(0))
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rot = vt.T @ np.diag([1, 1, d]) @ u.T
    return world.mean(0) + rot @ (np.asarray(plate.com) - local.mean(0))


def check_answer(rb: Robot, res) -> None:
    """A converged result passes virtual work and the slack rules; else it says why."""
    if not res.converged:
        assert res.reason and res.reason != "converged"
        return
    worst, scale = virtual_work_residuals(rb, res)
    assert worst < 1e-5 * scale, f"converged but unbalanced: {worst:.3g} (scale {scale:.3g})"
    mod = rb.module
    layout = layout_of(mod)
    springs = layout.has_law(res.p, "spring")
    k, l0 = layout.value(res.p, "stiffness"), layout.value(res.p, "rest_length")
    for c, cable in enumerate(rb.topology.cables):
        state = res.cables[cable.name]
        law = state.law
        if cable.name in res.slack:
            assert abs(state.tension_n) < 1e-6, f"slack {cable.name} carries {state.tension_n}"
        if law in ("tension", "spring"):
            assert state.tension_n > -1e-6, f"{cable.name} pushes: {state.tension_n} N"
        if springs[c]:  # a taut spring obeys its law
            assert state.tension_n == pytest.approx(k[c] * (state.length_m - l0[c]), abs=1e-5)


def _spring_rest_lengths_ok(rb: Robot, res, overrides) -> None:
    """A spring listed as slack is not stretched past its rest length."""
    if not res.converged:
        return
    topo = rb.effective_topology(overrides)
    for name in res.slack:
        cable = topo.cable(name)
        if cable.law == "spring":
            assert res.cables[name].length_m <= cable.rest_length_m + 1e-8, (
                f"{name} is called slack but stretched {res.cables[name].length_m:.6f} m "
                f"> rest {cable.rest_length_m:.6f} m"
            )


# ------------------------------------------------------------------ the reported failures


def test_plate_at_a_quarter_turn_is_never_a_false_equilibrium():
    """The issue's example: converged with 8.3 N m unbalanced at phi_y = +-pi/2."""
    rb = robot("prism_p3_l1_plate")
    ov = {
        "a1.tension": 56.70189497383141,
        "a2.tension": 71.32772429507531,
        "a3.law": "spring",
        "a3.stiffness": 1337.515534867399,
        "a3.rest_length": 0.8277723706786769,
    }
    res = rb.solve(ov)
    check_answer(rb, res)
    _spring_rest_lengths_ok(rb, res, ov)
    if res.converged:
        assert res.certificate.passed


def test_certificate_fails_on_a_posture_that_is_not_an_equilibrium():
    rb = robot("paper_triangular_2stage")
    good = rb.solve()
    assert good.converged and good.certificate.passed
    from prismgen.statics.certificate import certify

    mod = rb.module
    x = good.x.copy()
    x[mod.COORDINATE_NAMES.index("plate.rot_z")] += 0.02
    cert = certify(
        rb.system.certificate_plan,
        mod.node_positions(x[: mod.NQ]),
        x[mod.NQ + mod.NB :],
        x[mod.NQ : mod.NQ + mod.NB],
        good.p,
    )
    assert not cert.passed and cert.worst
    assert cert.max_moment_residual_nm > 1e-3


def test_law_switches_from_the_files_equilibrium():
    rb = robot("paper_triangular_2stage")
    for ov in (
        {"a1.law": "length", "p1.law": "spring"},
        {"a1.law": "length"},
        {"p2.law": "spring", "a3.law": "length"},
    ):
        res = rb.solve(ov)
        assert res.converged, (ov, res.reason)
        check_answer(rb, res)
    ik = rb.ik(target=(0.0, 0.0, 1.596), overrides={"a1.law": "length"})
    assert ik.converged, ik.reason


def test_indeterminate_forces_are_the_same_cold_and_warm():
    """The four-bar single stage: the same posture, reached cold or warm, gives the same
    bar forces, the same flag and the same count of self-stress patterns."""
    rb = robot("prism_p4_l1_plate")
    cold = rb.solve()
    away = rb.solve({"a1.tension": 65.5, "a2.tension": 64.7})
    warm = rb.solve(guess=away)
    assert cold.converged and warm.converged and away.converged
    assert max(np.linalg.norm(cold.nodes[k] - warm.nodes[k]) for k in cold.nodes) < 1e-7
    assert cold.indeterminate == warm.indeterminate == 1
    assert "indeterminate" in cold.reason and "indeterminate" in warm.reason
    for name in cold.bars:
        assert warm.bars[name].force_n == pytest.approx(cold.bars[name].force_n, abs=1e-4)
    check_answer(rb, cold)
    check_answer(rb, warm)


def test_a_spring_that_would_push_is_solved_slack_in_motion():
    rb = robot("snelson_p3")
    rows = [{"v1_1.rest_length": v} for v in (0.70, 0.9, 1.2, 0.70)]
    for res in rb.motion(rows, "forward"):
        check_answer(rb, res)
        for c in res.cables.values():
            if c.law in ("spring", "tension"):
                assert c.tension_n > -1e-6


# ------------------------------------------------------------------ property tests

NAMES_DEFAULT = sorted(SHIPPED)
NAMES_SLOW = NAMES_DEFAULT + [
    f"{p}-{l}-{pat}" for p in (3, 4, 5, 6, 8) for l in (1, 2, 3) for pat in ("paper", "snelson")
]


def _random_case(rb: Robot, data, beyond: bool):
    topo = rb.topology
    ov: dict[str, object] = {}
    lo, hi = (0.1, 4.0) if beyond else (0.7, 1.3)
    for item in topo.inputs:
        cable, _, qty = item.rpartition(".")
        value = topo.cable(cable).value(qty)
        if value:
            ov[item] = float(value) * data.draw(st.floats(lo, hi))
    for cable in topo.cables:
        if data.draw(st.integers(0, 9)) == 0:
            law = data.draw(st.sampled_from(["tension", "spring", "length"]))
            ov[f"{cable.name}.law"] = law
            if law == "spring":
                ov[f"{cable.name}.stiffness"] = data.draw(st.floats(200.0, 5000.0))
    return ov


def _property(names, data):
    name = data.draw(st.sampled_from(names))
    rb = robot(name)
    beyond = data.draw(st.booleans())
    ov = _random_case(rb, data, beyond)
    warm = data.draw(st.integers(0, 9)) < 3
    guess = rb.default_equilibrium() if warm else None
    if guess is not None and not guess.converged:
        guess = None
    try:
        res = rb.solve(ov, guess=guess)
    except Exception as exc:  # bad combinations are refused with a message, never a crash
        from prismgen.errors import PrismgenError

        assert isinstance(exc, PrismgenError), repr(exc)
        return
    check_answer(rb, res)
    _spring_rest_lengths_ok(rb, res, ov)
    STATS["solves"] += 1
    STATS["converged"] += bool(res.converged)
    STATS["slack"] += bool(res.slack)
    STATS["certificate_failed"] += "certificate failed" in res.reason


STATS = {"solves": 0, "converged": 0, "slack": 0, "certificate_failed": 0}


@settings(
    max_examples=200,
    deadline=None,
    derandomize=True,
    phases=(Phase.explicit, Phase.generate),  # shrinking a solver case takes minutes
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(st.data())
def test_every_converged_answer_is_an_equilibrium(data):
    _property(NAMES_DEFAULT, data)


@pytest.mark.slow
@pytest.mark.skipif(
    not os.environ.get("PRISMGEN_SLOW"),
    reason="2,000 solves over 36 family members: PRISMGEN_SLOW=1",
)
@settings(
    max_examples=2000,
    deadline=None,
    derandomize=True,
    phases=(Phase.explicit, Phase.generate),  # shrinking a solver case takes minutes
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(st.data())
def test_every_converged_answer_is_an_equilibrium_many(data):
    _property(NAMES_SLOW, data)


def test_zz_report_counts(capsys):
    """Prints the counts of the property runs above (for the issue note)."""
    with capsys.disabled():
        print(f"\nanswers: {STATS}")


def test_motion_csv_names_the_slack_springs_per_row(tmp_path):
    """Forward motion solves slack springs as slack, and the CSV says which, row by row."""
    import csv

    from prismgen.cli.app import main

    rb = robot("snelson_p3")
    rest = rb.topology.cable("v1_1").rest_length_m
    long = 3.0  # longer than the node pair can ever be apart: v1_1 must go slack
    table = tmp_path / "in.csv"
    table.write_text(f"time,v1_1.rest_length\n0,{rest}\n1,{long}\n2,{rest}\n")
    out = tmp_path / "out.csv"
    assert main(["motion", str(SHIPPED["snelson_p3"]), "--inputs", str(table), "-o", str(out)]) in (
        0,
        3,
    )
    rows = list(csv.DictReader(out.open()))
    assert [r["converged"] for r in rows] == ["1", "1", "1"]
    assert rows[0]["slack"] == "" and rows[2]["slack"] == ""
    assert "v1_1" in rows[1]["slack"].split()
    assert float(rows[1]["v1_1.tension"]) == 0.0


def test_a_result_above_the_tolerance_is_never_converged():
    """A solver phase that claims convergence above the tolerance is not believed."""
    from prismgen.statics import equilibrium
    from prismgen.statics import solver as S

    rb = robot("paper_triangular_2stage")
    good = rb.solve()
    claim = S.NewtonResult(good.x.copy(), True, 3, 10 * rb.options.tol, "converged")
    res = equilibrium.build_result(rb.system, claim, good.p.copy(), rb.topology)
    assert not res.converged and "above the tolerance" in res.reason
