"""The rule book (prismgen/model/quantities.py) and the one --set parser (model/overrides.py)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from prismgen.errors import SchemaError, SolverInputError
from prismgen.model import schema
from prismgen.model.loader import load_topology
from prismgen.model.overrides import (
    classify_overrides,
    parse_gravity,
    parse_set,
    rig_actuation,
    with_overrides,
)
from prismgen.model.quantities import (
    CABLE_QUANTITIES,
    INPUT_BOUNDS,
    LAW_FIELDS,
    LAW_INPUT_QUANTITY,
    LAW_TABLE,
    QUANTITY_ATTRIBUTES,
    Bound,
    checked_value,
    input_quantity,
)

PAPER = Path(__file__).resolve().parents[1] / "topologies" / "paper_triangular_2stage.yaml"


def test_tables_are_views_of_the_law_table():
    assert set(QUANTITY_ATTRIBUTES) == set(CABLE_QUANTITIES) <= set(INPUT_BOUNDS)
    for name, rec in LAW_TABLE.items():
        assert LAW_FIELDS[name] == rec.needs and LAW_INPUT_QUANTITY[name] == rec.controls
        assert rec.controls in rec.needs


def test_bounds_say_what_is_wrong_and_the_range():
    assert INPUT_BOUNDS["tension"].problem(0.0) is None
    assert "cannot push" in INPUT_BOUNDS["tension"].problem(-1.0)
    assert ">= 0 and <= 100000 N" in INPUT_BOUNDS["tension"].problem(2e5)
    assert "not positive" in INPUT_BOUNDS["length"].problem(0.0)  # excluded low end
    assert "finite" in INPUT_BOUNDS["mass"].problem(float("nan"))
    assert Bound(-1.0, 1.0, "m").problem(2.0) == "must be >= -1 and <= 1 m"
    assert Bound(None, None).problem(1e300) is None


def test_input_quantity_and_checked_value():
    names = ("a1.tension", "gravity.z", "gravity", "n21.mass", "b11.length", "ce3.share")
    assert [input_quantity(n) for n in names] == [
        "tension", "gravity", "gravity", "mass", "length", None,
    ]  # fmt: skip
    assert checked_value("a1.tension", "70", "tension") == 70.0
    assert checked_value("ce3.share", "1e300", None) == 1e300  # unbounded: only finite
    for value, fragment in (("x", "not a number"), ("inf", "finite"), ("1e300", "plausible")):
        with pytest.raises(SolverInputError, match=fragment):
            checked_value("a1.tension", value, "tension")
    with pytest.raises(SchemaError, match="--set n21.mass=-1 is a negative mass"):
        checked_value("n21.mass", "-1", "mass", error=SchemaError)


def test_parse_set_refuses_bad_items_and_repeats():
    assert parse_set([" a1.tension = 70 ", "gravity=0,0,-9.81"]) == {
        "a1.tension": "70",
        "gravity": "0,0,-9.81",
    }
    for items, fragment in ((["a1.tension"], "KEY=VALUE"), (["=5"], "KEY=VALUE"),
                            (["a1.tension=1", "a1.tension=2"], "given twice")):  # fmt: skip
        with pytest.raises(SolverInputError, match=fragment):
            parse_set(items)
    assert parse_gravity("gravity", "9.81") == (0.0, 0.0, -9.81)
    assert parse_gravity("gravity", (1, 2, 3)) == (1.0, 2.0, 3.0)
    with pytest.raises(SolverInputError, match="x,y,z"):
        parse_gravity("gravity", "1,2")


def test_classify_and_apply_every_kind():
    topo = load_topology(PAPER)
    items = classify_overrides(
        topo,
        {
            "a1.law": "length",
            "a1.length": "1.2",
            "n21.mass": 0.1,
            "b11.mass": 0.3,
            "plate.mass": 2,
            "node_masses.default": 0.05,
            "gravity": "9.81",
            "b11.length": 0.9,
        },
    )
    assert [o.kind for o in items] == [
        "law", "cable", "mass", "mass", "mass", "default_mass", "gravity", "bar_length",
    ]  # fmt: skip
    out = with_overrides(topo, items)
    assert out.cable("a1").law == "length" and out.cable("a1").length_m == 1.2
    assert out.node_masses["n21"] == 0.1 and out.bar("b11").mass_kg == 0.3
    assert out.body("plate").mass_kg == 2.0 and out.default_node_mass_kg == 0.05
    assert out.gravity == (0.0, 0.0, -9.81) and out.bar("b11").length_m == 0.9
    for bad, fragment in (({"nodot": 1}, "unknown key"), ({"a1.colour": 1}, "colour"),
                          ({"zz.mass": 1}, "zz"), ({"a1.law": "rope"}, "law must be")):  # fmt: skip
        with pytest.raises(SolverInputError, match=fragment):
            classify_overrides(topo, bad)


def test_rig_actuation_holds_the_inputs_and_springs_the_passives():
    topo = load_topology(PAPER)
    rig = {
        **{f"a{i}.law": "length" for i in (1, 2, 3)},
        **{f"p{i}.law": "spring" for i in (1, 2, 3)},
    }
    assert rig_actuation(topo) == rig
    assert rig_actuation(topo, active=("a1",)) == {
        "a1.law": "length",
        **{f"p{i}.law": "spring" for i in (1, 2, 3)},
    }  # a2, a3 have no stiffness: they keep their law


def test_clearance_radius_is_half_the_largest_bar_diameter():
    topo = load_topology(PAPER)
    assert topo.clearance_radius_m() == 0.5 * topo.bar_diameter_m
    thick = dataclasses.replace(topo.bars[0], diameter_m=0.05)
    topo = dataclasses.replace(topo, bars=(thick, *topo.bars[1:]))
    assert topo.clearance_radius_m() == 0.025


def test_one_yaml_stack_refuses_aliases_everywhere():
    with pytest.raises(SchemaError, match=r"aliases \(\*a\) are not allowed in a rig config"):
        schema.parse_yaml("a: &a [1]\nb: *a\n", "f", "rig config")
    assert schema.compose_yaml("", "f") is None
    with pytest.raises(SchemaError, match="limited to 1 MB"):
        schema.check_size(schema.MAX_BYTES + 1, "f", "topology file")
