"""The shared schema layer (prismgen/model/schema.py): safe reading, positions, validation."""

from __future__ import annotations

import os
import threading

import pytest
from pydantic import BaseModel, Field

from prismgen.errors import SchemaError, TopologyError
from prismgen.model import schema
from prismgen.model.loader import load_topology


class Inner(BaseModel):
    model_config = schema.STRICT
    k: int = Field(ge=0)


class Outer(BaseModel):
    model_config = schema.STRICT
    name: str
    items: dict[str, Inner]
    values: list[float] = []


def test_positions_of_values_keys_and_list_items():
    doc = schema.parse_yaml("name: x\nitems:\n  a: {k: 1}\n  b:\n    k: 2\nvalues: [1, 2.5]\n", "f")
    assert doc.data == {"name": "x", "items": {"a": {"k": 1}, "b": {"k": 2}}, "values": [1, 2.5]}
    assert doc.marks[("items", "a", "k")] == (3, 10)
    assert doc.marks[("items", "b", "k")] == (5, 8)
    assert doc.key_marks[("items", "b")] == (4, 3)
    assert doc.marks[("values", 1)] == (6, 13)
    assert doc.position(("items", "b", "nope")) == (5, 5)  # nearest located parent


@pytest.mark.parametrize(
    "text, where, msg",
    [
        ("name: x\nitems: {a: {k: -1}}\n", "f:2:16: [items.a.k]", "greater than or equal to 0"),
        ("name: x\nitems: {a: {k: '1'}}\n", "f:2:16: [items.a.k]", "got '1' (str)"),
        ("name: x\nitems: {a: {k: 1, j: 2}}\n", "f:2:19: [items.a.j]", "unknown key 'j'; known: k"),
        ("items: {}\n", "f:1:1: [name]", "required"),
        ("name: x\nitems: {}\nvalues: [1, .nan]\n", "f:3:13: [values.1]", "finite"),
        ("name: [x\n", "f:2:1:", "YAML syntax error"),
        ("name: x\nname: y\nitems: {}\n", "f:2:1: [name]", "duplicate key 'name'"),
    ],
)
def test_validation_errors_are_one_located_line(text, where, msg):
    with pytest.raises(SchemaError) as info:
        schema.validate(Outer, schema.parse_yaml(text, "f"))
    s = str(info.value)
    assert "\n" not in s
    assert s.startswith(where + " ") or s.startswith(where), s
    assert msg in s, s


def test_every_problem_is_listed_at_its_place_with_a_did_you_mean():
    text = "nme: x\nitems: {a: {k: -1}, b: {kk: 2}}\nvalue: [1]\n"
    with pytest.raises(SchemaError) as info:
        schema.validate(Outer, schema.parse_yaml(text, "f"))
    s = str(info.value)
    assert "\n" not in s
    # in the file's order; the misspelt required key is said once, where it was written
    assert s.startswith("f:1:1: [nme] unknown key 'nme'; did you mean 'name' (required, not given)")
    assert "(problem 1 of 4)" in s
    assert "problem 2 of 4: f:2:16: [items.a.k] input should be greater than or equal to 0" in s
    assert "problem 3 of 4: f:2:25: [items.b.kk] unknown key 'kk'; did you mean 'k' (required" in s
    assert "problem 4 of 4: f:3:1: [value] unknown key 'value'; did you mean 'values'?" in s
    assert "[name] required" not in s and "[items.b.k] required" not in s
    assert (info.value.line, info.value.column, info.value.field) == (1, 1, "nme")


def test_suggestion():
    assert schema.suggestion("spool_radus_m", ["spool_radius_m", "gear"]) == "spool_radius_m"
    assert schema.suggestion("zzz", ["spool_radius_m"]) is None


def test_read_text_refuses_what_it_must_not_read(tmp_path):
    fifo = tmp_path / "f.yaml"
    os.mkfifo(fifo)
    with pytest.raises(SchemaError, match="not a regular file"):
        schema.read_text(fifo, "thing")  # would block forever if opened
    dev = tmp_path / "zero.yaml"
    dev.symlink_to("/dev/zero")
    with pytest.raises(SchemaError, match="not a regular file"):
        schema.read_text(dev, "thing")
    big = tmp_path / "big.yaml"
    big.write_bytes(b"x" * 2000)
    with pytest.raises(SchemaError, match="limited to 1000 bytes"):
        schema.read_text(big, "thing", max_bytes=1000)
    bad = tmp_path / "bad.yaml"
    bad.write_bytes(b"a: 1\nb: \xff\n")
    with pytest.raises(SchemaError) as info:
        schema.read_text(bad, "thing")
    assert (info.value.line, info.value.column) == (2, 4)
    bom = tmp_path / "bom.yaml"
    bom.write_bytes("\ufeffa: 1\n".encode())
    assert schema.read_text(bom, "thing") == "a: 1\n"


def test_topology_loader_refuses_a_fifo_without_blocking(tmp_path):
    fifo = tmp_path / "t.yaml"
    os.mkfifo(fifo)
    out: list = []

    def load():
        try:
            load_topology(fifo)
        except TopologyError as exc:
            out.append(exc)

    t = threading.Thread(target=load, daemon=True)
    t.start()
    t.join(5.0)
    if t.is_alive():  # unblock the reader so the test process can end
        with open(fifo, "w"):
            pass
        pytest.fail("load_topology blocked on a FIFO")
    assert out and "not a regular file" in str(out[0])


def test_numbers_in_exponent_form_are_numbers_in_every_file():
    """YAML 1.2 numbers: 1e-6 and 2E5 (no dot) read as floats, in topologies, rig configs and
    sweep specs alike (one composer); quoted they stay text."""
    from prismgen.model.loader import load_topology_text
    from prismgen.model.schema import parse_yaml
    from prismgen.paths import shipped_dir

    doc = parse_yaml("a: 1e-6\nb: 2E5\nc: -3e+2\nd: '1e5'\ne: 12\n", "x.yaml")
    assert doc.data == {"a": 1e-6, "b": 2e5, "c": -300.0, "d": "1e5", "e": 12}
    text = (shipped_dir("topologies") / "paper_triangular_2stage.yaml").read_text()
    text = text.replace("tension: 65.0, kind: active}", "tension: 65e0, kind: active}", 1)
    topo = load_topology_text(text, "x.yaml")
    assert topo.cable("a1").tension_n == 65.0
