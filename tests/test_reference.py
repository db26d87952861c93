"""The reference case: pinned numbers (with tolerances), report files, data files, calibration."""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.cli.app import main
from prismgen.errors import SolverInputError
from prismgen.model.overrides import rig_actuation
from prismgen.paper import data as paperdata
from prismgen.reference import report as reference
from prismgen.reference import text
from prismgen.statics.calibration import calibrate, read_nodes_csv

# the report (the whole reference case, tens of seconds) is built once: one xdist worker
# runs this file's tests (--dist loadgroup, pyproject.toml)
pytestmark = pytest.mark.xdist_group("test_reference-report")


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref")
    r = reference.run(out, calibrate_leave_one_out=False)
    return out, r


def test_data_files_have_sources_and_the_printed_values():
    for name in ("table1.csv", "table2.csv", "table3.csv"):
        assert "Table" in paperdata.source(name) and "Robotics 2023" in paperdata.source(name)
    t1 = paperdata.table1()
    assert t1["s_a"] == 65.0 and t1["s_p"] == 90.0 and t1["k_p"] == 1800.0
    t2 = paperdata.table2()
    assert len(t2.simulation) == 12 and len(t2.experiment) == 12
    np.testing.assert_allclose(t2.simulation["n1b"], [0.135, -0.070, 0.662])
    np.testing.assert_allclose(
        paperdata.table2_as_read("experiment")["n1b"], [-0.122, -0.068, 0.677]
    )
    assert paperdata.table3()["n21"] == pytest.approx(0.000156)


def test_report_files(report):
    out, r = report
    data = json.loads((out / "report.json").read_text())
    md = (out / "report.md").read_text()
    for key in ("general", "paper"):
        f = data["formulations"][key]
        for col in ("simulation", "experiment"):
            t2 = f["table2"][col]["as_read"]
            assert set(t2["nodes"]) == set(paperdata.NODE_ORDER)
            assert len(t2["nodes"]["n21"]["difference_m"]) == 3
            assert t2["mean_m"] > 0 and t2["max_m"] >= t2["mean_m"]
        assert "residual_table1" in f["table2_equilibrium"]
        assert "best_fit_tensions_n" in f["table2_equilibrium"]
    for col in ("simulation", "experiment"):
        cal = data["calibration"]["all_free"][col]
        assert {"values", "standard_errors", "errors_after_m", "identifiable"} <= set(cal)
    assert "average_node_error_m" in data["motion"]["length"]["exact"]
    for fig in data["figures"].values():
        assert (out / fig.rsplit("/", 1)[-1]).stat().st_size > 20_000
    assert "## Is Table 2 an equilibrium?" in md and "| n1b |" in md
    assert all(r["table1_in_topology"].values())


def test_initial_posture_pinned(report):
    _, r = report
    g = r["formulations"]["general"]
    assert g["converged"]
    assert g["plate"]["z"] == pytest.approx(1.5964, abs=5e-4)
    assert g["plate"]["phi_z"] == pytest.approx(-0.3805, abs=2e-3)
    assert g["saddle_tension_n"] == pytest.approx(94.29, abs=0.1)
    assert not g["stability"]["stable"]
    sim = g["table2"]["simulation"]
    assert sim["as_read"]["mean_m"] == pytest.approx(0.1084, abs=0.002)
    assert sim["as_printed"]["mean_m"] == pytest.approx(0.1343, abs=0.002)
    assert g["table2"]["experiment"]["as_read"]["mean_m"] == pytest.approx(0.1092, abs=0.002)
    assert g["table2"]["experiment"]["as_printed"]["mean_m"] == pytest.approx(0.1331, abs=0.002)
    # the paper's equations as printed differ only by Eq. 15's missing bar weight
    assert r["formulations"]["paper"]["converged"]
    assert r["formulations"]["paper"]["max_difference_to_general_m"] == pytest.approx(
        0.00058, abs=2e-4
    )


def test_n1b_reading(report):
    _, r = report
    for col in ("simulation", "experiment"):
        d = r["n1b"][col]
        assert (
            d["as_read_distance_to_prediction_m"]
            < 0.025
            < 0.2
            < d["printed_distance_to_prediction_m"]
        )


def test_table2_is_not_an_equilibrium(report):
    _, r = report
    te = r["formulations"]["general"]["table2_equilibrium"]
    assert te["geometry_fit"]["mean_m"] < 0.002  # the kinematics reproduce the table
    assert te["residual_table1"]["norm"] == pytest.approx(33.2, rel=0.05)
    assert te["residual_best_fit"]["norm"] > 1.0
    own = te["self_check_on_model_posture"]
    assert own["residual_norm"] < 1e-6
    for a in ("a1", "a2", "a3"):
        assert own["best_fit_tensions_n"][a] == pytest.approx(65.0, abs=1e-4)
    assert own["best_fit_tensions_n"]["p1"] == pytest.approx(90.0, abs=1e-4)


def test_stability_study(report):
    _, r = report
    st = r["stability"]
    assert st["tension actives, constant passives (the paper's model)"]["stable"] is False
    rig = st["length-held actives, spring passives (the rig)"]
    assert rig["stable"] is True and rig["same_posture_m"] < 1e-8


def test_report_json_keys_as_named_in_issue_15(report):
    out, _ = report
    data = json.loads((out / "report.json").read_text())
    d = data["diagnosis"]
    assert set(d) == {"twist_sign_change_ratio", "best", "mirrored_wiring_best_mean_mm"}
    for col in ("simulation", "experiment"):
        assert set(d["best"][col]) == {
            "ratio",
            "active_n",
            "passive_n",
            "saddle_n",
            "mean_mm",
            "max_mm",
        }
        b = d["best"][col]
        assert b["ratio"] == pytest.approx(b["passive_n"] / b["active_n"])
        assert set(data["symmetric_floor"][col]) == {"mean_mm", "max_mm"}
        assert set(data["calibration"]["scale_fixed"][col]) == {"mean_mm", "max_mm", "parameters"}
    assert set(data["symmetric_floor"]) == {"simulation", "experiment"}
    assert set(data["calibration"]["scale_fixed"]) == {"simulation", "experiment"}


def test_diagnosis_pinned(report):
    _, r = report
    d, det = r["diagnosis"], r["diagnosis_details"]
    assert d["twist_sign_change_ratio"] == pytest.approx(1.031, abs=0.01)
    sim, exp = d["best"]["simulation"], d["best"]["experiment"]
    assert sim["ratio"] == pytest.approx(0.748, abs=0.01)
    assert sim["mean_mm"] == pytest.approx(20.8, abs=0.5)
    assert exp["ratio"] == pytest.approx(0.775, abs=0.01)
    assert exp["mean_mm"] == pytest.approx(33.9, abs=0.8)
    assert sim["max_mm"] >= sim["mean_mm"]
    # every scan point converged and was checked; the sign change lies between two of them
    for scan in det["scans"].values():
        assert all(p["converged"] for p in scan["points"])
        (change,) = scan["twist_sign_change"]
        lo, hi = change["between"]
        assert lo <= change["ratio"] <= hi
    # Table 1's active and passive values swapped come close to the best ratio
    swap = next(
        p
        for p in det["permutations"]
        if p["saddle_held"] and p["active_n"] == 90.0 and p["passive_n"] == 65.0
    )
    assert swap["converged"] and swap["simulation_mean_m"] < 0.025
    # eleven mirrored wirings; none fits better than the paper's at its best ratio
    assert len(det["wirings"]) == 11
    assert d["mirrored_wiring_best_mean_mm"] > sim["mean_mm"]
    assert "Swapping active and passive" in det["conclusion"]
    assert det["conclusion"] == text.conclusion(r)
    assert "swapped" in text.diagnosis_sentence(r)


def test_conclusion_for_a_reader_in_a_hurry(report):
    """At most 40 words at the top of report.md, every number in it read from report.json."""
    out, _ = report
    data = json.loads((out / "report.json").read_text())
    md = (out / "report.md").read_text()
    words = data["diagnosis_details"]["conclusion"]
    assert len(words.split()) <= text.CONCLUSION_MAX_WORDS == 40
    # the first paragraph under the title, before any section
    first = md.split("\n\n")[1]
    assert first == f"**In short.** {words}" and md.index(words) < md.index("## Summary")
    assert md.count(words) == 1
    # every number in it (but the tables' names), in order, from report.json
    found = [float(v) for v in re.findall(r"(?<!Table )(?<![\w.])\d+(?:\.\d+)?", words)]
    det = data["diagnosis_details"]
    swap = next(
        p
        for p in det["permutations"]
        if p["saddle_held"] and p["active_n"] == 90.0 and p["passive_n"] == 65.0
    )
    expected = [
        abs(math.degrees(det["model_twist_rad"])),
        abs(math.degrees(det["table2_twist_rad"]["simulation"])),
        1000 * data["formulations"]["general"]["table2"]["simulation"]["as_read"]["mean_m"],
        1000 * swap["simulation_mean_m"],
        data["symmetric_floor"]["simulation"]["mean_mm"],
    ]
    assert found == [round(v) for v in expected]
    # the turns' directions as seen from above (right-handed about +z: positive anticlockwise)
    model_turn, table_turn = re.findall(r"° (\w+)", words)
    assert model_turn == ("anticlockwise" if det["model_twist_rad"] > 0 else "clockwise")
    assert table_turn == (
        "anticlockwise" if det["table2_twist_rad"]["simulation"] > 0 else "clockwise"
    )
    # with Table 1's tensions the plate turns the other way from the table's: the discrepancy
    assert det["model_twist_rad"] * det["table2_twist_rad"]["simulation"] < 0
    # without the swapped tensions' equilibrium, the best ratio, in as few words
    swap["converged"] = False
    other = text.conclusion(data)
    assert len(other.split()) <= text.CONCLUSION_MAX_WORDS and "Swapping" not in other
    assert f"ratio of {data['diagnosis']['best']['simulation']['ratio']:.2f}" in other


def test_symmetric_floor_pinned(report):
    _, r = report
    f, det = r["symmetric_floor"], r["symmetric_floor_details"]
    assert f["simulation"]["mean_mm"] == pytest.approx(12.1, abs=0.3)
    assert f["experiment"]["mean_mm"] == pytest.approx(24.4, abs=0.5)
    for col in ("simulation", "experiment"):
        # no symmetric model does better than the floor: the best ratio's posture is symmetric
        assert f[col]["mean_mm"] <= r["diagnosis"]["best"][col]["mean_mm"]
        assert det[col]["model_kinematics_reproduce_it_max_m"] < 1e-6
    assert det["self_check_model_posture_mean_m"] < 1e-6


def test_calibration_pinned(report):
    _, r = report
    sf = r["calibration"]["scale_fixed"]
    for col, p_n, l_s, mean in (
        ("simulation", 49.7, 1.721, 20.5),
        ("experiment", 50.7, 1.684, 31.8),
    ):
        par = sf[col]["parameters"]
        assert set(par) == {"p.tension", "s.length"}
        assert par["p.tension"]["value"] == pytest.approx(p_n, abs=1.0)
        assert par["s.length"]["value"] == pytest.approx(l_s, abs=0.01)
        assert sf[col]["mean_mm"] == pytest.approx(mean, abs=1.0)
        for v in par.values():
            assert v["identifiable"] and not v["at_bound"]
            assert v["standard_error"] < 0.05 * v["value"]
    per_wire = r["calibration"]["scale_fixed_details"]["fits"]["per_wire"]["simulation"]
    assert per_wire["correlations"]["p1.tension"]["p2.tension"] > 0.9
    free = r["calibration"]["all_free"]
    for col in ("simulation", "experiment"):
        assert not all(free[col]["identifiable"].values())
        assert "common tension scale" in free[col]["unidentifiable_direction"]
    assert free["experiment"]["values"]["s.length"] == pytest.approx(1.684, abs=0.01)


def test_motion_table3_analogue_pinned(report):
    _, r = report
    m = r["motion"]["length"]
    assert m["forward_converged"] == m["steps"] == 3500
    assert max(m["exact"]["average_node_error_m"].values()) < 1e-9  # a round trip
    noisy = m["noise_1mm"]["median_node_error_m"]
    assert (
        0.05 < max(noisy[n] for n in paperdata.MOVING_NODES) < 0.5
    )  # far above Table 3's < 1.1 mm
    xy = m["noise_1mm_xy_only"]["median_node_error_m"]
    assert (
        max(xy[n] for n in paperdata.MOVING_NODES) < 0.005
    )  # the height is what the inputs cannot fix


def test_calibration_recovers_known_parameters():
    robot = Robot.load(paperdata.paper_topology_path(), actuation="tension")
    base = robot.solve()
    rig = robot.solve(rig_actuation(robot.topology), guess=base)
    truth = {
        "s.length": 1.752,
        "p1.rest_length": rig.p[robot.module.INPUT_NAMES.index("p1.rest_length")] + 0.004,
    }
    measured = robot.solve({**rig_actuation(robot.topology), **truth}, guess=rig)
    assert measured.converged
    cal = calibrate(
        robot.system,
        measured.nodes,
        list(truth),
        rig,
        bounds={"s.length": (1.5, 2.0), "p1.rest_length": (1.0, 2.0)},
        leave_one_out=True,
    )
    for k, v in truth.items():
        assert cal.values[k] == pytest.approx(v, abs=1e-6)
        assert cal.identifiable[k]
    assert cal.rms_after_m < 1e-8 < cal.rms_before_m
    assert cal.mean_after_m < 1e-8 < cal.mean_before_m
    assert max(cal.leave_one_out.values()) < 1e-6


def test_calibration_with_a_tied_parameter_recovers_it():
    """Actives fixed (the measured scale): one passive tension for three wires, and l_s."""
    robot = Robot.load(paperdata.paper_topology_path(), actuation="tension")
    base = robot.solve()
    truth = {"p1.tension": 55.0, "p2.tension": 55.0, "p3.tension": 55.0, "s.length": 1.74}
    measured = robot.solve(truth, guess=base)
    assert measured.converged
    tied = {"p.tension": ["p1.tension", "p2.tension", "p3.tension"]}
    cal = calibrate(
        robot.system,
        measured.nodes,
        ["p.tension", "s.length"],
        base,
        bounds={"p.tension": (0.0, 400.0), "s.length": (1.0, 2.5)},
        tied=tied,
    )
    assert cal.values["p.tension"] == pytest.approx(55.0, abs=1e-5)
    assert cal.values["s.length"] == pytest.approx(1.74, abs=1e-7)
    assert cal.at_bound == [] and all(cal.identifiable.values())
    assert cal.correlations["p.tension"]["p.tension"] == pytest.approx(1.0)
    assert cal.to_json()["tied"] == tied
    # a bound that cuts the optimum off is reported
    cut = calibrate(
        robot.system,
        measured.nodes,
        ["p.tension"],
        base,
        bounds={"p.tension": (60.0, 400.0)},
        tied=tied,
    )
    assert cut.at_bound == ["p.tension"] and cut.values["p.tension"] == pytest.approx(60.0)


def test_calibrate_cli_and_bad_csv(tmp_path, capsys):
    good = tmp_path / "posture.csv"
    t = paperdata.table2_as_read("simulation")
    good.write_text("node,x,y,z\n" + "".join(f"{n},{v[0]},{v[1]},{v[2]}\n" for n, v in t.items()))
    assert set(read_nodes_csv(str(good))) == set(t)
    out = tmp_path / "cal.json"
    rc = main(
        [
            "calibrate",
            str(paperdata.paper_topology_path()),
            "--measured",
            str(good),
            "--params",
            "s.length",
            "--json",
            str(out),
        ]
    )
    assert rc == 0
    assert math.isfinite(json.loads(out.read_text())["values"]["s.length"])
    bad = tmp_path / "bad.csv"
    bad.write_text("node,x,y,z\nn11,0.1,abc,0.9\n")
    with pytest.raises(SolverInputError, match="bad.csv:2"):
        read_nodes_csv(str(bad))
    assert (
        main(
            [
                "calibrate",
                str(paperdata.paper_topology_path()),
                "--measured",
                str(bad),
                "--params",
                "s.length",
            ]
        )
        == 2
    )


def test_friction_section_keys_and_words(report):
    """Issue 22, item 6: the section, the `friction` keys, its CPU budget and its verdict."""
    out, r = report
    data = json.loads((out / "report.json").read_text())
    md = (out / "report.md").read_text()
    f = data["friction"]
    assert {"model", "mu_fit", "simulation", "experiment", "hysteresis_mm"} <= set(f)
    for col in ("simulation", "experiment"):
        assert set(f[col]) == {"mean_mm", "max_mm", "inside_band"}
        assert f[col]["max_mm"] >= f[col]["mean_mm"] > 0
    section = md.split("## Friction at the pulleys", 1)[1].split("\n## ", 1)[0]
    assert "**Conclusion.**" in section and "paper's own frictionless simulation" in section
    assert "motor (or spring) side" in section  # where the load cells measure
    assert data["phase_seconds"]["friction at the pulleys"]["cpu"] <= 30.0
    assert (out / "fig_friction_hysteresis.png").stat().st_size > 20_000
    det = data["friction_details"]
    # the fit: sliding friction at the top of the range; Table 2's simulated twist and height
    # inside its band, the experiment's height not with its twist
    assert f["model"] == "capstan" and f["mu_fit"] == pytest.approx(0.3)
    assert f["simulation"]["inside_band"] is True and f["experiment"]["inside_band"] is False
    assert f["simulation"]["mean_mm"] == pytest.approx(24.3, abs=1.5)
    assert f["experiment"]["mean_mm"] == pytest.approx(31.3, abs=1.5)
    assert f["hysteresis_mm"] < 0.01  # at mu 0.3 every contact sticks over the 4 mm stroke
    # a real ball bearing: a band a few mrad wide, nowhere near either column
    bearing = det["verdicts"]["bearing 0.005"]
    assert min(bearing[c]["mean_mm"] for c in bearing) > 100.0
    assert not any(bearing[c]["inside_band"] for c in bearing)
    # every converged band point is one the servos can hold; the load cells read 65 N there
    for case in det["cases"]:
        assert case["band_points_held"] and all(case["band_points_held"])
        cells = case["closest"]["simulation"]["mean"]["load_cells"]
        assert cells["a1"]["motor_side_n"] == pytest.approx(65.0, abs=1e-6)
    loops = {(m["model"], m["mu"]): m for m in det["motions"]}
    assert all(m["converged"] for m in loops.values())
    assert loops[("capstan", 0.1)]["hysteresis_mm"] == pytest.approx(2.25, abs=0.3)
    assert "far too small to explain Table 2" in text.friction_conclusion(data)
    # the verdict follows the numbers: a bearing band that held Table 2 would say so
    bearing["simulation"]["inside_band"] = True
    assert "even as built with ball bearings" in text.friction_conclusion(data)
