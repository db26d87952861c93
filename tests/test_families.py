"""Prism families: the paper's robot reproduced, naming, geometry of the guesses, properties."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from prismgen.errors import PrismgenError
from prismgen.formfind import families as found
from prismgen.model.families import prism
from prismgen.model.loader import dump_topology, load_topology, load_topology_text, without_source

PAPER = Path(__file__).resolve().parent.parent / "topologies" / "paper_triangular_2stage.yaml"


def _world_nodes(t):
    """Guessed world positions of every node (bodies from initial_guess, tips from nodes)."""
    out = {}
    for body in t.bodies:
        z = t.initial_guess.get(f"{body.name}.z", body.position[2])
        phi = t.initial_guess.get(f"{body.name}.phi_z", body.euler_xyz[2])
        c, s = math.cos(phi), math.sin(phi)
        for name, (x, y, zz) in body.nodes.items():
            out[name] = (c * x - s * y, s * x + c * y, z + zz)
    out.update(t.initial_nodes)
    return out


def test_paper_pattern_reproduces_the_shipped_paper_robot():
    gen, ref = prism(3, 2), load_topology(PAPER)
    assert [b.name for b in gen.bodies] == [b.name for b in ref.bodies]
    for gb, rb in zip(gen.bodies, ref.bodies, strict=True):
        assert gb.kind == rb.kind and gb.mass_kg == rb.mass_kg
        assert list(gb.nodes) == list(rb.nodes)
        for name in gb.nodes:
            assert math.dist(gb.nodes[name], rb.nodes[name]) < 1e-6, name
    assert [(b.name, b.ends, b.joints, b.zero_direction, b.stage, b.length_m, b.mass_kg)
            for b in gen.bars] == [
        (b.name, b.ends, b.joints, b.zero_direction, b.stage, b.length_m, b.mass_kg)
        for b in ref.bars
    ]  # fmt: skip
    assert [(c.name, c.route, c.closed, c.law, c.kind, c.tension_n, c.stiffness_n_per_m)
            for c in gen.cables] == [
        (c.name, c.route, c.closed, c.law, c.kind, c.tension_n, c.stiffness_n_per_m)
        for c in ref.cables
    ]  # fmt: skip
    assert gen.inputs == ref.inputs
    assert gen.default_node_mass_kg == ref.default_node_mass_kg == 0.1
    assert gen.coordinate_names() == ref.coordinate_names()
    assert gen.constraint_names() == ref.constraint_names()
    # the guessed posture is close to the paper's Table 2 (simulation column)
    for name, p in ref.initial_nodes.items():
        assert math.dist(gen.initial_nodes[name], p) < 0.03, name
    assert abs(gen.cable("s").length_m - ref.cable("s").length_m) < 0.02


@pytest.mark.parametrize("pattern", ["paper", "snelson"])
@pytest.mark.parametrize("sides,stages", [(3, 1), (3, 3), (4, 2), (5, 5), (10, 2), (12, 6)])
def test_guesses_keep_bar_lengths_exact(pattern, sides, stages):
    t = prism(sides, stages, pattern, bar_length_m=0.8, radius_m=0.2)
    pos = _world_nodes(t)
    for bar in t.bars:
        assert math.dist(pos[bar.ends[0]], pos[bar.ends[1]]) == pytest.approx(0.8, abs=1e-9)
    for c in t.cables:
        if c.law == "length":
            pts = [pos[n] for n in c.route]
            length = sum(math.dist(a, b) for a, b in zip(pts, pts[1:] + pts[:1], strict=True))
            assert c.length_m == pytest.approx(length, abs=1e-9)
        if c.law == "spring":
            length = math.dist(pos[c.route[0]], pos[c.route[1]])
            assert c.rest_length_m == pytest.approx(0.8 * length, abs=1e-9)
    for body in t.free_plates():  # plates stack upwards
        assert t.initial_guess[f"{body.name}.z"] > 0


def test_names_and_counts_paper_l3():
    t = prism(3, 3)
    assert [b.name for b in t.bodies] == ["base", "plate1", "plate2"]
    assert list(t.body("plate1").nodes) == ["n21", "n22", "n23", "n2a", "n2b", "n2c"]
    assert list(t.body("plate2").nodes) == ["n31", "n32", "n33"]
    assert [c.name for c in t.cables] == [
        "a1_1", "a1_2", "a1_3", "p1_1", "p1_2", "p1_3", "s1", "a3_1", "a3_2", "a3_3",
    ]  # fmt: skip
    closures = t.length_constrained_bars()
    assert [b.name for b in closures] == ["b31", "b32", "b33"]
    assert closures[0].ends == ("n2a", "n32") and closures[0].stage == 3
    assert t.cable("a3_1").route == ("n2a", "n31")
    assert t.inputs[-1] == "a3_3.tension" and len(t.inputs) == 6


def test_names_paper_l1_and_l4():
    t = prism(4, 1)
    assert [c.name for c in t.cables] == ["a1", "a2", "a3", "a4"]
    assert [b.ends for b in t.bars][0] == ("n01", "n12")
    assert t.bodies[1].name == "plate"
    t4 = prism(3, 4)
    assert [b.name for b in t4.bodies] == ["base", "plate1", "plate2"]
    assert "s2" in [c.name for c in t4.cables]
    assert t4.cable("a2_1").route == ("n2b", "n32", "n42")  # module 2 on plate1's upper side


def test_names_more_than_nine_sides():
    t = prism(11, 2)
    assert "n0_11" in t.body("base").nodes and "n1_k" in t.node_names()
    assert t.bars[0].name == "b1_1" and t.bars[0].ends == ("n0_2", "n1_1")
    assert [c.name for c in t.cables][:2] == ["a1", "a2"]
    s = prism(10, 2, "snelson")
    assert s.bars[-1].name == "b2_10" and s.bars[-1].ends == ("n1_10", "n2_10")


def test_snelson_wiring():
    t = prism(4, 2, "snelson")
    assert list(t.body("base").nodes) == ["n01", "n02", "n03", "n04"]
    assert t.bar("b21").ends == ("n11", "n21")  # class-2 chain
    assert t.cable("t1_4").route == ("n14", "n11") and t.cable("t1_4").kind == "top"
    assert t.cable("v1_1").route == ("n11", "n04") and t.cable("v1_1").kind == "vertical"
    assert t.cable("v2_2").route == ("n22", "n11")
    assert all(c.law == "spring" and c.stiffness_n_per_m == 1800.0 * 2 for c in t.cables)
    assert t.inputs == tuple(f"v{k}_{i}.rest_length" for k in (1, 2) for i in range(1, 5))
    assert t.free_plates() == []
    # base nodes counter-clockwise from +x
    assert t.body("base").nodes["n02"][1] > 0


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(sides=2, stages=1),
        dict(sides=13, stages=1),
        dict(sides=3, stages=0),
        dict(sides=3, stages=7),
        dict(sides=3.0, stages=1),
        dict(sides=3, stages=1, pattern="kagome"),
        dict(sides=3, stages=1, bar_length_m=0),
        dict(sides=3, stages=1, radius_m=-0.1),
        dict(sides=3, stages=1, radius_m=float("nan")),
        dict(sides=3, stages=2, radius_m=2.0),
        dict(sides=3, stages=1, pattern="snelson", radius_m=2.0),
    ],
)
def test_bad_arguments(kwargs):
    with pytest.raises(PrismgenError):
        prism(**kwargs)


def test_write_prism(tmp_path):
    out = tmp_path / "p.yaml"
    found.write_prism(out, 3, 2)
    assert without_source(load_topology(out)) == found.prism(3, 2)  # the form-found guess too
    with pytest.raises(PrismgenError, match="exists"):
        found.write_prism(out, 3, 2)
    found.write_prism(out, 4, 1, force=True)


@settings(max_examples=30, deadline=None)
@given(
    sides=st.integers(3, 12),
    stages=st.integers(1, 6),
    pattern=st.sampled_from(["paper", "snelson"]),
    bar=st.floats(0.3, 3.0),
    radius_frac=st.floats(0.05, 0.3),
)
def test_family_validates_and_round_trips(sides, stages, pattern, bar, radius_frac):
    t = prism(sides, stages, pattern, bar_length_m=bar, radius_m=radius_frac * bar)
    text = dump_topology(t)
    loaded = load_topology_text(text)
    assert without_source(loaded) == t
    assert dump_topology(loaded) == text
    nodes = t.node_names()
    assert len(nodes) == len(set(nodes))


@pytest.mark.parametrize("pattern", ["paper", "snelson"])
def test_default_radius_follows_the_bar_length(pattern):
    """No radius given: the default member's shape, scaled to the bar length."""
    full = _world_nodes(prism(3, 2, pattern))
    half = _world_nodes(prism(3, 2, pattern, bar_length_m=0.5))
    assert half.keys() == full.keys()
    for name, xyz in full.items():
        assert half[name] == pytest.approx([0.5 * v for v in xyz], abs=1e-9), name
    assert prism(3, 2, pattern, bar_length_m=0.5) == prism(
        3, 2, pattern, bar_length_m=0.5, radius_m=0.5 * 0.45 / math.sqrt(3)
    )


def test_new_prism_with_only_a_bar_length(tmp_path, capsys):
    from prismgen.cli.app import main

    out = tmp_path / "half.yaml"
    argv = ["new", "prism", "--sides", "3", "--stages", "2", "--bar-length", "0.5"]
    assert main([*argv, "-o", str(out)]) == 0, capsys.readouterr().err
    base = next(b for b in load_topology(out).bodies if b.kind == "fixed")
    radius = math.hypot(*base.nodes["n01"][:2])
    assert radius == pytest.approx(0.5 * 0.45 / math.sqrt(3), abs=1e-9)
    assert main(["new", "prism", "--help"]) == 0
    assert "0.2598 x the bar length" in " ".join(capsys.readouterr().out.split())
