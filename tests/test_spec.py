"""The generated module spec: every module's INPUT_LAYOUT, read by prismgen.symbolic.spec."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from prismgen.model.loader import load_topology
from prismgen.model.quantities import CABLE_QUANTITIES, LAWS
from prismgen.model.registry import shipped_topology_paths
from prismgen.symbolic import codegen, runtime
from prismgen.symbolic.spec import InputLayout, layout_of, selector_name, value_name

SHIPPED = [(path, "general") for path in shipped_topology_paths()] + [
    (p, "paper") for p in shipped_topology_paths() if p.stem == "paper_triangular_2stage"
]


@pytest.fixture(scope="module", params=SHIPPED, ids=lambda s: f"{s[0].stem}-{s[1]}")
def module(request):
    path, formulation = request.param
    return codegen.load_generated(load_topology(path), formulation, regenerate=False)


def test_layout_round_trips_names_and_indices(module):
    layout = layout_of(module)
    assert layout is layout_of(module)  # built once per module
    assert layout.size == len(module.INPUT_NAMES)
    assert layout.cables == tuple(module.CABLE_NAMES)
    names = list(module.INPUT_NAMES)
    assert [names[i] for i in range(layout.gravity.start, layout.gravity.stop)] == [
        "gravity.x",
        "gravity.y",
        "gravity.z",
    ]
    for i in layout.node_mass.tolist() + layout.body_mass.tolist():
        assert names[i] in ("m_n", "m_tp", "m_L") or names[i].endswith(".mass")
    for c, cable in enumerate(layout.cables):
        for q in CABLE_QUANTITIES:
            if layout.values[c, layout.quantities.index(q)] >= 0:
                assert names[layout.value_index(cable, q)] == value_name(cable, q)
                assert layout.value_index(c, q) == layout.value_index(cable, q)
        if layout.has_selectors:
            for law in LAWS:
                assert names[layout.selector_index(cable, law)] == selector_name(cable, law)
    every = set(layout.cable_inputs().tolist())
    assert every == {i for i, n in enumerate(names) if n.split(".")[0] in layout.cables}


def test_laws_read_and_written_through_the_layout():
    module = codegen.load_generated(
        load_topology(next(p for p in shipped_topology_paths() if p.stem == "snelson_p3"))
    )
    layout = layout_of(module)
    p = np.zeros(module.NI)
    for c in range(layout.n_cables):
        layout.set_law(p, c, LAWS[c % len(LAWS)])
    assert layout.laws_of(p) == [LAWS[c % len(LAWS)] for c in range(layout.n_cables)]
    assert layout.has_law(p, "length").tolist() == [
        LAWS[c % len(LAWS)] == "length" for c in range(layout.n_cables)
    ]
    batch = np.stack([p, p])
    assert layout.has_law(batch, "tension").shape == (2, layout.n_cables)
    orig = p.copy()
    layout.set_tension(p, 0, 12.5)
    assert layout.laws_of(p)[0] == "tension" and layout.value(p, "tension")[0] == 12.5
    layout.copy_cable(p, orig, 0)
    np.testing.assert_array_equal(p, orig)
    assert layout.is_cable_input(layout.cable_inputs(1))
    assert not layout.is_cable_input([layout.gravity.start])
    # the tension a law prescribes: the set tension, k (L - L0), nothing for a held length
    lengths = np.full(layout.n_cables, 2.0)
    for c in range(layout.n_cables):
        p[layout.value_index(c, "tension")] = 3.0
        p[layout.value_index(c, "stiffness")] = 10.0
        p[layout.value_index(c, "rest_length")] = 1.5
    want = {"tension": 3.0, "spring": 5.0, "length": 0.0}
    got = layout.prescribed_tensions(p, lengths)
    assert got.tolist() == [want[law] for law in layout.laws_of(p)]


def test_paper_layout_has_fixed_laws():
    path = next(p for p in shipped_topology_paths() if p.stem == "paper_triangular_2stage")
    layout = layout_of(codegen.load_generated(load_topology(path), "paper", regenerate=False))
    assert not layout.has_selectors
    p = np.zeros(layout.size)
    assert layout.laws_of(p) == ["tension"] * 6 + ["length"]
    with pytest.raises(KeyError):
        layout.set_law(p, "a1", "spring")
    with pytest.raises(KeyError):
        layout.value_index("a1", "stiffness")


def test_a_layout_of_other_laws_is_refused():
    path = next(p for p in shipped_topology_paths() if p.stem == "snelson_p3")
    literal = dict(codegen.load_generated(load_topology(path)).INPUT_LAYOUT)
    literal["laws"] = ("tension", "spring")
    with pytest.raises(ValueError, match="regenerate"):
        InputLayout.from_literal(literal)


def test_law_terms_partials_against_finite_differences():
    rng = np.random.default_rng(3)
    nc = 5
    t, length = rng.normal(size=nc), rng.uniform(0.5, 2.0, nc)
    w, v = rng.uniform(size=(nc, len(LAWS))), rng.normal(size=(nc, len(CABLE_QUANTITIES)))
    r, per_law, dt, dl, dv = runtime.law_terms(t, length, w, v, True)
    h = 1e-6
    np.testing.assert_allclose(
        dt, (runtime.law_terms(t + h, length, w, v, False)[0] - r) / h, atol=1e-6
    )
    np.testing.assert_allclose(
        dl, (runtime.law_terms(t, length + h, w, v, False)[0] - r) / h, atol=1e-5
    )
    for j in range(len(CABLE_QUANTITIES)):
        vh = v.copy()
        vh[:, j] += h
        fd = (runtime.law_terms(t, length, w, vh, False)[0] - r) / h
        np.testing.assert_allclose(np.broadcast_to(dv[j], r.shape), fd, atol=1e-5)
    np.testing.assert_allclose(r, sum(w[:, k] * per_law[k] for k in range(len(LAWS))))


def test_loading_a_current_module_imports_no_sympy():
    code = (
        "import sys\n"
        "from prismgen.api import Robot\n"
        "r = Robot.load('paper_triangular_2stage')\n"
        "r.solve()\n"
        "print('sympy' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False", out.stderr
