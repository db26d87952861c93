"""Loader/validator: the bad-topology corpus, robustness, round trips, the CLI."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import prismgen.cli.app as cli
from prismgen.errors import PrismgenError, TopologyError
from prismgen.model.loader import dump_topology, load_topology, load_topology_text, without_source
from prismgen.model.registry import shipped_topology_paths
from prismgen.model.schema import MAX_BYTES

HERE = Path(__file__).resolve().parent
BAD = sorted((HERE / "bad_topologies").glob("*.yaml"))
PAPER = HERE.parent / "topologies" / "paper_triangular_2stage.yaml"
SHIPPED = shipped_topology_paths()


def _expectations(path: Path) -> dict[str, object]:
    lines = path.read_text(encoding="utf-8").splitlines()
    out: dict[str, object] = {}
    for line in lines:
        if line.startswith("# expect-"):
            key, value = line[len("# expect-") :].split(":", 1)
            out[key] = value.strip()
    marked = [i for i, line in enumerate(lines) if "# <-- error" in line]
    assert len(marked) == 1, f"{path.name}: mark exactly one line with '# <-- error'"
    out["line"] = marked[0] + 1
    token = out.get("column-of")
    if token:
        column = lines[marked[0]].find(str(token))
        assert column >= 0, f"{path.name}: token {token!r} not on the marked line"
        out["column"] = column + 1
    return out


def test_corpus_is_large_enough():
    assert len(BAD) >= 60


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_bad_topology(path: Path):
    expect = _expectations(path)
    with pytest.raises(TopologyError) as info:
        load_topology(path)
    err = info.value
    assert err.path == str(path)
    assert str(expect["message"]) in err.message, err.message
    assert err.line == expect["line"], f"{err} (expected line {expect['line']})"
    if "column" in expect:
        assert err.column == expect["column"], f"{err} (expected column {expect['column']})"
    field = None if expect["field"] == "none" else expect["field"]
    assert err.field == field, str(err)
    text = str(err)
    assert text.startswith(f"{path}:{err.line}:")
    if field:
        assert f"[{field}]" in text


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_shipped_topologies_load_and_round_trip(path: Path):
    t = load_topology(path)
    assert t.source_path == str(path)
    assert len(t.source_sha256) == 64
    again = load_topology_text(dump_topology(t))
    assert without_source(again) == without_source(t)


def test_paper_robot_contents():
    t = load_topology(PAPER)
    assert [b.name for b in t.bodies] == ["base", "plate"]
    assert t.body("base").kind == "fixed" and t.body("plate").mass_kg == 0.86
    assert sorted(t.node_names()) == sorted(
        "n01 n02 n03 n11 n12 n13 n1a n1b n1c n21 n22 n23".split()
    )
    assert [c.name for c in t.cables] == ["a1", "a2", "a3", "p1", "p2", "p3", "s"]
    s = t.cable("s")
    assert s.closed and s.law == "length" and 1.5 < s.length_m < 2.0
    assert t.cable("p1").stiffness_n_per_m == 1800.0 and t.cable("p1").tension_n == 90.0
    assert t.inputs == ("a1.tension", "a2.tension", "a3.tension")
    assert t.default_node_mass_kg == 0.1
    assert t.initial_guess == {"plate.z": 1.6, "plate.phi_z": 0.45}
    assert t.initial_nodes["n1b"] == (-0.135, -0.070, 0.662)
    assert t.bar("b21").zero_direction == "down" and t.bar("b21").stage == 2
    assert len(t.coordinate_names()) == 18 and t.constraint_names() == ["s.length"]


def test_free_universal_is_normalised_and_defaults():
    text = PAPER.read_text().replace(
        "b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}",
        "b11: {ends: [n11, n02], joints: [free, universal], length: 1, mass: 0.18}",
    )
    t = load_topology_text(text)
    bar = t.bar("b11")
    assert bar.ends == ("n02", "n11") and bar.joints == ("universal", "free")
    assert bar.length_m == 1.0 and isinstance(bar.length_m, float) and bar.stage == 1


def test_exponent_without_dot_is_a_number():
    text = PAPER.read_text().replace(
        "stiffness: 1800.0, kind: passive}", "stiffness: 1.8e3, kind: passive}", 1
    )
    assert load_topology_text(text).cable("p1").stiffness_n_per_m == 1800.0


def test_sha256_is_of_raw_bytes(tmp_path: Path):
    import hashlib

    raw = PAPER.read_bytes()
    assert load_topology(PAPER).source_sha256 == hashlib.sha256(raw).hexdigest()


# -- robustness: never a traceback --------------------------------------------------------
def _expect_topology_error(tmp_path: Path, data: bytes, fragment: str) -> TopologyError:
    path = tmp_path / "input.yaml"
    path.write_bytes(data)
    with pytest.raises(TopologyError) as info:
        load_topology(path)
    assert fragment in info.value.message, info.value.message
    assert cli.main(["validate", str(path)]) == 2
    return info.value


def test_empty_file(tmp_path):
    _expect_topology_error(tmp_path, b"", "empty")
    _expect_topology_error(tmp_path, b"# only a comment\n\n", "empty")


def test_scalar_file(tmp_path):
    _expect_topology_error(tmp_path, b"just text\n", "expected a mapping at the top level")


def test_binary_garbage(tmp_path):
    err = _expect_topology_error(tmp_path, bytes(range(256)) * 64, "not UTF-8")
    assert err.line is not None


def test_control_characters(tmp_path):
    _expect_topology_error(tmp_path, b"name: a\x00b\n", "unacceptable character")


def test_huge_file_refused_before_parsing(tmp_path):
    path = tmp_path / "huge.yaml"
    with open(path, "wb") as fh:  # 50 MB, sparse where the filesystem allows it
        fh.write(b"name: x\n")
        fh.seek(50 * 1024 * 1024)
        fh.write(b"\n")
    with pytest.raises(TopologyError, match="limited to 1 MB"):
        load_topology(path)
    assert os.path.getsize(path) > MAX_BYTES


def test_huge_text_refused():
    with pytest.raises(TopologyError, match="limited to 1 MB"):
        load_topology_text("#" * (MAX_BYTES + 1))


@pytest.mark.parametrize(
    "data",
    [
        b"a: " + b"[" * 100_000 + b"]" * 100_000,
        b"a: " + b"{x: " * 50_000 + b"}" * 50_000,
        b"".join(b"  " * i + b"k:\n" for i in range(200)),
        b"- " * 10_000 + b"x",
    ],
    ids=["flow-lists", "flow-maps", "block-maps", "block-lists"],
)
def test_deep_nesting(tmp_path, data):
    path = tmp_path / "deep.yaml"
    path.write_bytes(data)
    with pytest.raises(TopologyError) as info:
        load_topology(path)
    assert "deeper than" in info.value.message or "expected a mapping" in info.value.message


def test_billion_laughs(tmp_path):
    lines = ['a0: &a0 ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for i in range(1, 10):
        lines.append(f"a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * 9) + "]")
    err = _expect_topology_error(tmp_path, "\n".join(lines).encode(), "aliases")
    assert err.line == 2


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(TopologyError, match="cannot read"):
        load_topology(tmp_path / "nope.yaml")
    with pytest.raises(TopologyError, match="directory"):
        load_topology(tmp_path)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_mutated_paper_file_never_crashes(data):
    raw = bytearray(PAPER.read_bytes())
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(raw) - 1))
        action = data.draw(st.sampled_from(["replace", "delete", "insert"]))
        byte = data.draw(st.sampled_from(list(b"[]{}:,-&*!#'\"\n 0a.|>%@`\t\xff")))
        if action == "replace":
            raw[i] = byte
        elif action == "delete":
            del raw[i]
        else:
            raw.insert(i, byte)
    try:
        text = bytes(raw).decode("utf-8")
    except UnicodeDecodeError:
        return
    try:
        load_topology_text(text)
    except TopologyError as exc:
        assert "bug in prismgen" not in exc.message, exc.message


# -- CLI ---------------------------------------------------------------------------------
def test_cli_validate_ok(capsys):
    assert cli.main(["validate", str(PAPER)]) == 0
    out = capsys.readouterr().out
    for fragment in ("nodes        12", "bars         6", "cables       7", "bodies       2",
                     "coordinates  18", "constraints  1", "unknowns     25",
                     "a1.tension, a2.tension, a3.tension"):  # fmt: skip
        assert fragment in out, out


def test_cli_validate_by_registered_name(capsys):
    assert cli.main(["validate", "snelson_p4"]) == 0
    assert "snelson_p4: valid" in capsys.readouterr().out


def test_cli_validate_bad(capsys):
    bad = HERE / "bad_topologies" / "route_unknown_node.yaml"
    assert cli.main(["validate", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "route_unknown_node.yaml:" in err and "[cables.a1.route[2]]" in err
    assert "Traceback" not in err


def test_cli_new_and_overwrite(tmp_path, capsys):
    out = tmp_path / "quad2.yaml"
    assert cli.main(["new", "prism", "--sides", "4", "--stages", "2", "-o", str(out)]) == 0
    assert load_topology(out).name == "paper_p4_l2"
    assert cli.main(["new", "prism", "--sides", "4", "--stages", "2", "-o", str(out)]) == 2
    assert "--force" in capsys.readouterr().err
    args = ["new", "prism", "--sides", "6", "--stages", "1", "--pattern", "snelson"]
    args += ["--bar-length", "0.5", "--radius", "0.1", "--name", "s6", "-o", str(out), "--force"]
    assert cli.main(args) == 0
    t = load_topology(out)
    assert t.name == "s6" and t.bars[0].length_m == 0.5
    assert cli.main(["validate", str(out)]) == 0


@pytest.mark.parametrize(
    "args",
    [
        ["--sides", "2", "--stages", "1"],
        ["--sides", "13", "--stages", "1"],
        ["--sides", "3", "--stages", "7"],
        ["--sides", "3", "--stages", "0"],
        ["--sides", "3", "--stages", "1", "--bar-length", "-1"],
        ["--sides", "3", "--stages", "1", "--radius", "0"],
        ["--sides", "3", "--stages", "1", "--radius", "5"],
        ["--sides", "3"],
    ],
)
def test_cli_new_rejects(tmp_path, capsys, args):
    out = tmp_path / "x.yaml"
    assert cli.main(["new", "prism", *args, "-o", str(out)]) == 2
    assert not out.exists()
    assert "prismgen: error:" in capsys.readouterr().err


def test_cli_list(capsys):
    assert cli.main(["list"]) == 0
    out = capsys.readouterr().out
    assert "paper_triangular_2stage" in out and "shipped" in out and "prism" in out


def test_cli_subprocess(tmp_path):
    bad = HERE / "bad_topologies" / "bar_length_zero.yaml"
    env = dict(os.environ, PYTHONPATH=str(HERE.parent))
    ok = subprocess.run(
        [sys.executable, "-m", "prismgen.cli.app", "validate", str(PAPER)],
        capture_output=True,
        text=True,
        env=env,
    )
    assert ok.returncode == 0, ok.stderr
    assert "coordinates  18" in ok.stdout
    res = subprocess.run(
        [sys.executable, "-m", "prismgen.cli.app", "validate", str(bad)],
        capture_output=True,
        text=True,
        env=env,
    )
    assert res.returncode == 2
    assert "[bars.b11.length]" in res.stderr and "Traceback" not in res.stderr


def test_errors_are_prismgen_errors():
    assert issubclass(TopologyError, PrismgenError)
