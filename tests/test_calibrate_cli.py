"""`prismgen calibrate --tie`: tied parameters are fitted as one shared value."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from prismgen.cli.app import main
from prismgen.errors import SolverInputError
from prismgen.statics.calibration import tie_parameters

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "topologies" / "paper_triangular_2stage.yaml")
MEASURED = str(ROOT / "examples" / "measured_nodes.csv")
PASSIVE = ["p1.tension", "p2.tension", "p3.tension"]


def test_tie_parameters_merges_each_group_in_place():
    fitted, tied = tie_parameters(["s.length", *PASSIVE, "a1.tension"], [PASSIVE])
    name = "=".join(PASSIVE)
    assert fitted == ["s.length", name, "a1.tension"]
    assert tied == {name: PASSIVE}
    assert tie_parameters(["a", "b"], []) == (["a", "b"], {})


@pytest.mark.parametrize(
    "ties, match",
    [
        ([["p1.tension"]], "at least two"),
        ([["p1.tension", "a1.tension"]], "not among the fitted"),
        ([["p1.tension", "p2.tension"], ["p2.tension", "p3.tension"]], "already tied"),
        ([["p1.tension", "s.length"]], "one quantity"),
    ],
)
def test_bad_ties_are_refused(ties, match):
    with pytest.raises(SolverInputError, match=match):
        tie_parameters([*PASSIVE, "s.length"], ties)


def test_cli_fits_the_tied_passive_tension_as_one_value(tmp_path, capsys):
    out = tmp_path / "cal.json"
    argv = [
        "calibrate",
        PAPER,
        "--actuation",
        "tension",  # the paper's model: Table 2's simulated posture is of tension-controlled wires
        "--measured",
        MEASURED,
        "--params",
        ",".join(["s.length", *PASSIVE]),
    ]
    assert main([*argv, "--tie", ",".join(PASSIVE), "--json", str(out)]) == 0
    name = "=".join(PASSIVE)
    assert name in capsys.readouterr().out
    tied = json.loads(out.read_text())
    assert tied["parameters"] == ["s.length", name]
    assert tied["tied"] == {name: PASSIVE}
    assert 30 < tied["values"][name] < 80
    assert tied["mean_after_m"] < 0.5 * tied["mean_before_m"]
    # untied, the same four inputs are fitted one by one: the three tensions differ
    assert main([*argv, "--json", str(out)]) == 0
    free = json.loads(out.read_text())
    assert sorted(free["values"]) == sorted(["s.length", *PASSIVE])
    spread = max(free["values"][k] for k in PASSIVE) - min(free["values"][k] for k in PASSIVE)
    assert spread > 1e-3
