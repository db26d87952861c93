"""A corpus of bad invocations of the non-hardware commands.

Each must end with its exit code (2 bad input unless said otherwise) and one line on stderr,
"prismgen: error: ...", never a traceback; and leave the files around it as they were
(no partial output, no replaced FIFO, folder or symlink target). Fake special files live in
tmp folders; no case touches a real /dev entry.
"""

from __future__ import annotations

import os
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from prismgen.cli import app as cli
from prismgen.io import export as X

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "topologies" / "paper_triangular_2stage.yaml")


# ----------------------------------------------------------------------- fixture files


def _files(measured_ok: str) -> dict[str, str | bytes]:
    big = "6" * (129 * 1024)
    return {
        # motion --inputs
        "in_ok.csv": "time,a1.tension,a2.tension,a3.tension\n0,65,65,65\n",
        "in_nonutf8.csv": b"time,a1.tension\n0,\xff65\n",
        "in_nul.csv": "time,a1.tension\n0,6\x005\n",
        "in_empty.csv": "",
        "in_comments.csv": "# only a comment\n\n",
        "in_header_only.csv": "time,a1.tension\n",
        "in_no_time.csv": "a1.tension\n65\n",
        "in_time_only.csv": "time\n0\n",
        "in_dup.csv": "time,a1.tension,a1.tension\n0,65,66\n",
        "in_dup_time.csv": "time,time\n0,0\n",
        "in_empty_col.csv": "time,,a2.tension\n0,1,2\n",
        "in_internal.csv": "time,a1.w_tension\n0,1\n",
        "in_internal_len.csv": "time,a1.w_length,a1.length\n0,1,1.6\n",
        "in_law_len.csv": "time,a1.length\n0,1.6\n",
        "in_law_stiff.csv": "time,p1.stiffness\n0,1800\n",
        "in_law_rest.csv": "time,p1.rest_length\n0,1.5\n",
        "in_s_tension.csv": "time,s.tension\n0,90\n",
        "in_unknown.csv": "time,zz.tension\n0,1\n",
        "in_nodot.csv": "time,a1\n0,1\n",
        "in_gravity_q.csv": "time,gravity.q\n0,1\n",
        "in_cable_field.csv": "time,a1.colour\n0,1\n",
        "in_node_field.csv": "time,n21.x\n0,1\n",
        "in_nosuch_mass.csv": "time,nosuch.mass\n0,1\n",
        "in_nan.csv": "time,a1.tension\n0,nan\n",
        "in_inf.csv": "time,a1.tension\n0,inf\n",
        "in_text.csv": "time,a1.tension\n0,sixty\n",
        "in_blank_cell.csv": "time,a1.tension\n0,\n",
        "in_time_nan.csv": "time,a1.tension\nnan,65\n",
        "in_underscore.csv": "time,a1.tension\n0,6_5\n",
        "in_bigcell.csv": f"time,a1.tension\n0,{big}\n",
        "in_longcell.csv": "time,a1.tension\n0," + "6" * 300 + "\n",
        "in_bigheader.csv": f"time,{big}\n0,1\n",
        "in_neg_tension.csv": "time,a1.tension\n0,-5\n",
        "in_huge_tension.csv": "time,a1.tension\n0,1e300\n",
        "in_neg_mass.csv": "time,n21.mass\n0,-1\n",
        "in_gravity_huge.csv": "time,gravity.z\n0,-1e9\n",
        "in_extra_cells.csv": "time,a1.tension\n0,65,66\n",
        "in_few_cells.csv": "time,a1.tension,a2.tension\n0,65\n",
        "in_bad_quote.csv": 'time,a1.tension\n0,"6"5,1\n',
        # motion --targets
        "tg_ok.csv": "time,x,y,z\n0,0,0,1.59\n",
        "tg_unknown.csv": "time,w\n0,1\n",
        "tg_plate_q.csv": "time,plate.q\n0,1\n",
        "tg_dup.csv": "time,x,plate.x,y\n0,0,0,0\n",
        "tg_nan.csv": "time,x,y,z\n0,nan,0,1.6\n",
        "tg_far.csv": "time,x,y,z\n0,0,0,1e4\n",
        "tg_two.csv": "time,x,y\n0,0,0\n",
        "tg_nonplate.csv": "time,n21.x,y,z\n0,0,0,1.6\n",
        # calibrate --measured
        "m_ok.csv": measured_ok,
        "m_base.csv": "node,x,y,z\nn01,0.2598,0.15,0\n",
        "m_one.csv": "node,x,y,z\nn21,0.1,0.1,1.6\n",
        "m_nan.csv": "node,x,y,z\nn21,nan,nan,nan\nn22,nan,nan,nan\n",
        "m_huge.csv": "node,x,y,z\nn21,1e300,0,1\n",
        "m_beyond.csv": "node,x,y,z\nn21,1e5,0,1\n",
        "m_far.csv": "node,x,y,z\nn21,50,0,1\n",
        "m_mm.csv": "node,x,y,z\nn21,100,-50,1600\n",
        "m_header.csv": "name,x,y,z\nn21,0,0,1\n",
        "m_header5.csv": "node,x,y,z,w\nn21,0,0,1,1\n",
        "m_dup.csv": "node,x,y,z\nn21,0,0,1\nn21,0,0,1\n",
        "m_unknown.csv": "node,x,y,z\nzz,0,0,1\n",
        "m_short.csv": "node,x,y,z\nn21,0,0\n",
        "m_noname.csv": "node,x,y,z\n,0,0,1\n",
        "m_empty.csv": "",
        "m_nonutf8.csv": b"node,x,y,z\nn21,0,0,\xe91\n",
        "m_bigcell.csv": f"node,x,y,z\nn21,0,0,{big}\n",
        "m_text.csv": "node,x,y,z\nn21,0,zero,1\n",
        # plot --measured (JSON)
        "j_bad.json": "{",
        "j_deep.json": "[" * 100_000 + "]" * 100_000,
        "j_nan.json": '{"n21": [NaN, 0, 0]}',
        "j_inf.json": '{"n21": [Infinity, 0, 0]}',
        "j_two.json": '{"n21": [0, 0]}',
        "j_list.json": "[1, 2, 3]",
        "j_unknown.json": '{"zz": [0, 0, 1]}',
        "j_empty.json": "{}",
        "j_str.json": '{"n21": "abc"}',
        "j_huge.json": '{"n21": [1e300, 0, 0]}',
        "j_nonutf8.json": b'{"n21": [0, 0, 1]}\xff',
        # plot/export --motion
        "mo_nonode.csv": "time,foo\n0,1\n",
        "mo_nonutf8.csv": b"time,n21.x,n21.y,n21.z\n0,0,0,\xff\n",
        "mo_huge.csv": "time,n21.x,n21.y,n21.z\n0,0,0,1e9\n",
        "mo_text.csv": "time,n21.x,n21.y,n21.z\n0,0,0,high\n",
        "mo_dup.csv": "time,n21.x,n21.x\n0,0,0\n",
        # topology files
        "bad.yaml": b"\xff\xfe name: x\n",
        "empty.yaml": "",
        "notyaml.yaml": "name: [unclosed\n",
        # outputs that exist
        "existing.yaml": "keep\n",
        "robot.yaml": Path(PAPER).read_text(),
        "target.txt": "keep\n",
        "afile": "keep\n",
    }


@pytest.fixture(scope="module")
def work(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("corpus")
    from prismgen.api import Robot

    res = Robot.load(PAPER).solve()
    rows = [f"{n},{v[0] + 0.001:.6f},{v[1]:.6f},{v[2]:.6f}" for n, v in res.nodes.items()]
    for name, text in _files("node,x,y,z\n" + "\n".join(rows) + "\n").items():
        path = d / name
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text, encoding="utf-8")
    with open(d / "in_huge_file.csv", "wb") as fh:  # sparse: 17 MiB that take no space
        fh.write(b"time,a1.tension\n")
        fh.truncate(17 * 1024 * 1024)
    os.mkfifo(d / "fifo")
    os.mkfifo(d / "fifo.png")
    os.mkfifo(d / "fifo.stl")
    os.symlink(d / "target.txt", d / "link.json")
    os.symlink(d / "target.txt", d / "link.png")
    os.symlink(d / "target.txt", d / "link.stl")
    os.symlink(d / "target.txt", d / "link.yaml")
    os.symlink(d / "target.txt", d / "link.csv")
    os.symlink(d / "nothing", d / "dangling")
    (d / "sub").mkdir()
    (d / "sub.png").mkdir()
    (d / "sub.stl").mkdir()
    (d / "refdir").mkdir()
    os.mkfifo(d / "refdir" / "report.md")
    return d


@pytest.fixture(autouse=True)
def _private_cache(tmp_path, monkeypatch):
    """Models generated by a case (a --set bar length) go to a temporary cache."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setenv("PRISMGEN_CACHE_DIR", str(tmp_path / "cache" / "prismgen"))


def snapshot(folder: Path) -> dict[str, tuple]:
    """Every entry under `folder`: its type, and a regular file's inode, size and mtime
    (a rename over it changes the inode, a write in place the mtime)."""
    out = {}
    for path in sorted(folder.rglob("*")):
        st = path.lstat()
        if stat.S_ISREG(st.st_mode):
            out[str(path)] = ("file", st.st_ino, st.st_size, st.st_mtime_ns)
        elif stat.S_ISLNK(st.st_mode):
            out[str(path)] = ("link", os.readlink(path))
        else:
            out[str(path)] = (stat.S_IFMT(st.st_mode),)
    return out


def error_lines(err: str) -> list[str]:
    """stderr without log records (e.g. a broken plugin's warning)."""
    return [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("WARNING ")]


# ----------------------------------------------------------------------- the corpus

P = PAPER
# (id, argv with {D} for the fixture folder, exit code, text the message must contain)
CASES: list[tuple] = []


def case(id_: str, argv: list[str], code: int = 2, match: str = "", xfail: str = "") -> None:
    CASES.append((id_, argv, code, match, xfail))


# usage errors (argparse), on one line
case("no-command", [], match="COMMAND")
case("unknown-command", ["nosuch"], match="invalid choice")
case("unknown-global-option", ["--bogus"], match="required")
case("solve-no-file", ["solve"], match="FILE")
case("solve-unknown-option", ["solve", P, "--bogus"], match="--bogus")
case("solve-formulation", ["solve", P, "--formulation", "x"], match="--formulation")
case("ik-no-target", ["ik", P], match="--target")
case("ik-negative-target-needs-equals", ["ik", P, "--target", "-1,0,1.6"], match="--option=")
case("motion-no-table", ["motion", P, "-o", "{D}/o.csv"], match="--inputs")
case(
    "motion-both-tables",
    ["motion", P, "--inputs", "{D}/in_ok.csv", "--targets", "{D}/tg_ok.csv", "-o", "{D}/o.csv"],
    match="not allowed",
)
case("motion-no-output", ["motion", P, "--inputs", "{D}/in_ok.csv"], match="-o")
case("plot-no-output", ["plot", P], match="-o")
case("plot-view", ["plot", P, "--view", "nope", "-o", "{D}/o.png"], match="--view")
case("export-format", ["export", P, "--format", "step", "-o", "{D}/o.step"], match="--format")
case("export-units", ["export", P, "--units", "cm", "-o", "{D}/o.stl"], match="--units")
case("new-no-family", ["new"], match="FAMILY")
case("calibrate-no-measured", ["calibrate", P, "--params", "a1.tension"], match="--measured")
case("calibrate-no-params", ["calibrate", P, "--measured", "{D}/m_ok.csv"], match="--params")
case("generate-formulation", ["generate", P, "--formulation", "x"], match="--formulation")
case("validate-two-files", ["validate", P, P], match="unrecognized")

# FILE
for cmd in ("solve", "validate", "generate", "ik", "plot", "export"):
    extra = {
        "ik": ["--target", "0,0,1.6"],
        "plot": ["-o", "{D}/o.png"],
        "export": ["-o", "{D}/o.stl"],
    }.get(cmd, [])
    case(f"{cmd}-missing-file", [cmd, "{D}/nosuch.yaml", *extra], match="nosuch")
for name, match in (
    ("bad.yaml", "UTF-8"),
    ("empty.yaml", "empty"),
    ("notyaml.yaml", "notyaml.yaml"),
    ("sub", "directory"),
    ("dangling", "dangling"),
):
    case(f"solve-file-{name}", ["solve", f"{{D}}/{name}"], match=match)
case("solve-unknown-name", ["solve", "no_such_topology"], match="no_such_topology")
case("solve-empty-name", ["solve", ""])
case(
    "motion-missing-file",
    ["motion", "{D}/nosuch.yaml", "--inputs", "{D}/in_ok.csv", "-o", "{D}/o.csv"],
)
case(
    "calibrate-missing-file",
    ["calibrate", "{D}/nosuch.yaml", "--measured", "{D}/m_ok.csv", "--params", "a1.tension"],
)

# numbers: --bar-radius on every command that takes it
RADIUS_BAD = ("nan", "inf", "-inf", "-1", "0", "2", "abc", "", "1e400", "1_0")
for cmd, extra in (
    ("solve", []),
    ("ik", ["--target", "0,0,1.6"]),
    ("plot", ["-o", "{D}/o.png"]),
    ("export", ["-o", "{D}/o.stl"]),
):
    for v in RADIUS_BAD:
        case(
            f"{cmd}-bar-radius-{v or 'empty'}",
            [cmd, P, *extra, f"--bar-radius={v}"],
            match="--bar-radius",
        )
for v in ("nan", "0", "-1", "1", "abc"):
    case(
        f"export-wire-radius-{v}",
        ["export", P, "-o", "{D}/o.stl", f"--wire-radius={v}"],
        match="--wire-radius",
    )
for v in ("nan", "0", "-0.01", "5", "inf"):
    case(
        f"export-plate-thickness-{v}",
        ["export", P, "-o", "{D}/o.stl", f"--plate-thickness={v}"],
        match="--plate-thickness",
    )
for v in ("100000", "0", "-5", "1.5", "abc", "nan", "19", "601"):
    case(f"plot-dpi-{v}", ["plot", P, "-o", "{D}/o.png", f"--dpi={v}"], match="--dpi")

# new
NEW = ["new", "prism", "--sides", "3", "--stages", "1"]
for opt, v in (
    ("--sides", "0"),
    ("--sides", "-1"),
    ("--sides", "abc"),
    ("--sides", "2.5"),
    ("--sides", "13"),
    ("--stages", "0"),
    ("--stages", "7"),
    ("--bar-length", "nan"),
    ("--bar-length", "1e300"),
    ("--bar-length", "-1"),
    ("--bar-length", "0"),
    ("--radius", "inf"),
    ("--radius", "-2"),
    ("--radius", "0"),
):
    case(
        f"new-{opt[2:]}-{v}",
        [*NEW, f"{opt}={v}", "-o", "{D}/new.yaml"],
        match=opt.strip("-").split("-")[0],
    )
case("new-param-no-equals", [*NEW, "--param", "oops", "-o", "{D}/new.yaml"], match="--param")
case("new-param-nan", [*NEW, "--param", "twist=nan", "-o", "{D}/new.yaml"], match="finite")
case("new-param-bad-key", [*NEW, "--param", "1x=2", "-o", "{D}/new.yaml"], match="--param")
case("new-param-unknown", [*NEW, "--param", "colour=2", "-o", "{D}/new.yaml"], match="colour")
case("new-unknown-family", ["new", "nosuch", "-o", "{D}/new.yaml"], match="nosuch")
case("new-prism-no-sides", ["new", "prism", "-o", "{D}/new.yaml"], match="--sides")
case("new-pattern", [*NEW, "--pattern", "zigzag", "-o", "{D}/new.yaml"], match="--pattern")
case("new-name-newline", [*NEW, "--name", "a\nb", "-o", "{D}/new.yaml"])

# ik
IK = ["ik", P]
for v, match in (
    ("nan,0,1.6", "finite"),
    ("inf,0,1.6", "finite"),
    ("1,2", "3 comma"),
    ("1,2,3,4", "3 comma"),
    ("a,b,c", "not a number"),
    ("", "not a number"),
    ("0,0,1e300", "<= 1000"),
    ("0,0,1e4", "<= 1000"),
    ("0,,1.6", "not a number"),
):
    case(f"ik-target-{v or 'empty'}", [*IK, f"--target={v}"], match=match)
for v, match in (
    ("nan,0,0", "finite"),
    ("_,_,_", "not a number"),
    ("_,_,0", "not a number"),
    ("1,2", "3 comma"),
    ("0,0,100", "<="),
    ("x,0,0", "not a number"),
):
    case(f"ik-orientation-{v}", [*IK, "--target", "0,0,1.6", f"--orientation={v}"], match=match)
for v, match in (
    ("", "empty"),
    ("a1.tension,,a2.tension", "empty name"),
    ("a1.tension,a2.tension,a1.tension", "twice"),
    ("a1.w_tension,a2.tension,a3.tension", "internal"),
    ("nosuch.tension,a2.tension,a3.tension", "nosuch"),
    ("a1.length,a2.tension,a3.tension", "tension-controlled"),
    ("a1.tension", "1 free inputs"),
    ("a1.tension,a2.tension,a3.tension,p1.tension", "4 free inputs"),
    ("gravity.q,a2.tension,a3.tension", "gravity"),
):
    case(f"ik-free-{v or 'empty'}", [*IK, "--target", "0,0,1.6", f"--free-inputs={v}"], match=match)
case("ik-target-dashes", [*IK, "--target=--"], match="'--' is not a value")
case("ik-free-dashes", [*IK, "--target", "0,0,1.6", "--free-inputs=--"], match="'--'")
case("solve-bar-radius-dashes", ["solve", P, "--bar-radius=--"], match="'--'")
case(
    "export-wire-radius-denormal",
    ["export", P, "-o", "{D}/o.stl", "--wire-radius=1e-320"],
    match=">=",
)
case("plot-dpi-dashes", ["plot", P, "-o", "{D}/o.png", "--dpi=--"], match="'--'")
case("ik-plate", [*IK, "--target", "0,0,1.6", "--plate", "nosuch"], match="nosuch")
case(
    "ik-orientation-not-square",
    [*IK, "--target", "0,0,1.6", "--orientation", "0,0,0"],
    match="6 targeted",
)

# --set
for v, match, xfail in (
    ("node_masses.default=-5", "negative", ""),
    ("a1.tension=1e300", "plausible range", ""),
    ("gravity=1e300", "plausible range", ""),
    ("n21.mass=1e300", "plausible range", ""),
    ("node_masses.default=nan", "finite", ""),
    ("a1.tension=-1", "push", ""),
    ("a1.tension=nan", "finite", ""),
    ("a1.tension=inf", "finite", ""),
    ("a1.tension=abc", "not a number", ""),
    ("a1.length=-1", "positive", ""),
    ("s.length=0", "positive", ""),
    ("a1.stiffness=0", "positive", ""),
    ("n21.mass=-1", "negative", ""),
    ("plate.mass=inf", "finite", ""),
    ("b11.mass=-2", "negative", ""),
    ("gravity=nan", "finite", ""),
    ("gravity=1,2", "x,y,z", ""),
    ("nosuch.tension=3", "nosuch", ""),
    ("a1.law=rope", "law", ""),
    ("=5", "KEY=VALUE", ""),
    ("a1.tension=", "KEY=VALUE", ""),
    ("a1.tension", "KEY=VALUE", ""),
    ("b11.length=-1", "positive", ""),
    ("b11.length=nan", "finite", ""),
    ("a1.colour=3", "colour", ""),
    ("nodot=3", "unknown key", ""),
):
    case(f"solve-set-{v}", ["solve", P, "--set", v], match=match, xfail=xfail)
case("plot-set", ["plot", P, "--set", "a1.tension=nan", "-o", "{D}/o.png"], match="finite")
case("export-set", ["export", P, "--set", "a1.tension=-3", "-o", "{D}/o.stl"], match="push")
case(
    "motion-set",
    ["motion", P, "--inputs", "{D}/in_ok.csv", "--set", "a1.law=rope", "-o", "{D}/o.csv"],
    match="law",
)
case("ik-set", [*IK, "--target", "0,0,1.6", "--set", "n21.mass=-1"], match="negative")

# motion --inputs (never a FIFO as an input: reading it would block)
MOTION_INPUTS = {
    "nosuch.csv": "no such file",
    "sub": "folder",
    "in_nonutf8.csv": "UTF-8",
    "in_nul.csv": "NUL",
    "in_empty.csv": "empty",
    "in_comments.csv": "empty",
    "in_header_only.csv": "no data rows",
    "in_no_time.csv": "time",
    "in_time_only.csv": "at least one column",
    "in_dup.csv": "twice",
    "in_dup_time.csv": "twice",
    "in_empty_col.csv": "no name",
    "in_internal.csv": "internal",
    "in_internal_len.csv": "internal",
    "in_law_len.csv": "tension-controlled",
    "in_law_stiff.csv": "tension-controlled",
    "in_law_rest.csv": "tension-controlled",
    "in_s_tension.csv": "held at a length",
    "in_unknown.csv": "zz",
    "in_nodot.csv": "not an input name",
    "in_gravity_q.csv": "gravity",
    "in_cable_field.csv": "colour",
    "in_node_field.csv": "n21",
    "in_nosuch_mass.csv": "nosuch",
    "in_nan.csv": "finite",
    "in_inf.csv": "finite",
    "in_text.csv": "not a number",
    "in_blank_cell.csv": "not a number",
    "in_time_nan.csv": "finite",
    "in_underscore.csv": "not a number",
    "in_bigcell.csv": "CSV",
    "in_longcell.csv": "characters",
    "in_bigheader.csv": "CSV",
    "in_neg_tension.csv": ">= 0",
    "in_huge_tension.csv": "<=",
    "in_neg_mass.csv": ">= 0",
    "in_gravity_huge.csv": ">= -1000",
    "in_extra_cells.csv": "header has",
    "in_few_cells.csv": "header has",
    "in_huge_file.csv": "limit",
}
for name, match in MOTION_INPUTS.items():
    case(
        f"motion-inputs-{name}",
        ["motion", P, "--inputs", f"{{D}}/{name}", "-o", "{D}/o.csv"],
        match=match,
    )
case(
    "motion-inputs-law-switched-away",
    ["motion", P, "--inputs", "{D}/in_ok.csv", "--set", "a1.law=length", "-o", "{D}/o.csv"],
    match="held at a length",
)
MOTION_TARGETS = {
    "tg_unknown.csv": "not a coordinate",
    "tg_plate_q.csv": "not a coordinate",
    "tg_dup.csv": "twice",
    "tg_nan.csv": "finite",
    "tg_far.csv": "<= 1000",
    "tg_nonplate.csv": "not a coordinate",
    "in_nonutf8.csv": "UTF-8",
}
for name, match in MOTION_TARGETS.items():
    case(
        f"motion-targets-{name}",
        ["motion", P, "--targets", f"{{D}}/{name}", "-o", "{D}/o.csv"],
        match=match,
    )

# calibrate
CAL = ["calibrate", P, "--measured", "{D}/m_ok.csv"]
for v, match in (
    ("", "empty"),
    (",", "empty name"),
    ("a1.tension,a1.tension", "twice"),
    ("gravity.z", "gravity"),
    ("a1.w_tension", "internal"),
    ("a1.length", "tension-controlled"),
    ("nosuch.tension", "nosuch"),
    ("zz", "not an input name"),
    ("p1.stiffness", "tension-controlled"),
):
    case(f"calibrate-params-{v or 'empty'}", [*CAL, f"--params={v}"], match=match)
# calibrate --tie: each group among --params, of one quantity, two or more, in one tie only
PT = "p1.tension,p2.tension,p3.tension"
for name, params, ties, match in (
    ("unknown", PT, ["p1.tension,p9.tension"], "no cable, node, bar or plate 'p9'"),
    ("internal", PT, ["p1.tension,p2.w_tension"], "internal"),
    ("not-fitted", "p1.tension,p2.tension", [PT], "'p3.tension' is not among the fitted"),
    ("twice", PT, ["p1.tension,p2.tension", "p2.tension,p3.tension"], "already tied"),
    ("one", PT, ["p1.tension"], "at least two"),
    ("repeated", PT, ["p1.tension,p1.tension"], "twice"),
    ("empty", PT, [""], "empty"),
    ("units", "p1.tension,s.length", ["p1.tension,s.length"], "one quantity"),
):
    case(
        f"calibrate-tie-{name}",
        [*CAL, "--params", params, *(f"--tie={t}" for t in ties)],
        match=match,
    )
for name, match in (
    ("nosuch.csv", "no such file"),
    ("sub", "folder"),
    ("m_nan.csv", "finite"),
    ("m_huge.csv", "<= 1000"),
    ("m_beyond.csv", "<= 1000"),
    ("m_far.csv", "not a measurement"),
    ("m_mm.csv", "<= 1000"),
    ("m_header.csv", "node,x,y,z"),
    ("m_header5.csv", "node,x,y,z"),
    ("m_dup.csv", "twice"),
    ("m_unknown.csv", "zz"),
    ("m_short.csv", "header has"),
    ("m_noname.csv", "no node name"),
    ("m_empty.csv", "empty"),
    ("m_nonutf8.csv", "UTF-8"),
    ("m_bigcell.csv", "CSV"),
    ("m_text.csv", "not a number"),
):
    case(
        f"calibrate-measured-{name}",
        ["calibrate", P, "--measured", f"{{D}}/{name}", "--params", "a1.tension"],
        match=match,
    )

# plot inputs
PLOT = ["plot", P, "-o", "{D}/o.png"]
for name, match in (
    ("nosuch.json", "no such file"),
    ("j_bad.json", "expected JSON"),
    ("j_deep.json", "expected JSON"),
    ("j_nan.json", "finite"),
    ("j_inf.json", "finite"),
    ("j_two.json", "3 coordinates"),
    ("j_list.json", "expected JSON"),
    ("j_unknown.json", "zz"),
    ("j_empty.json", "no nodes"),
    ("j_str.json", "expected JSON"),
    ("j_huge.json", "<= 1000"),
    ("j_nonutf8.json", "UTF-8"),
    ("m_nan.csv", "finite"),
    ("m_dup.csv", "twice"),
):
    case(f"plot-measured-{name}", [*PLOT, "--measured", f"{{D}}/{name}"], match=match)
for name, match in (
    ("nosuch.csv", "no such file"),
    ("mo_nonode.csv", "no node columns"),
    ("mo_nonutf8.csv", "UTF-8"),
    ("mo_huge.csv", "beyond"),
    ("mo_text.csv", "not a number"),
    ("mo_dup.csv", "twice"),
):
    case(f"plot-motion-{name}", [*PLOT, "--motion", f"{{D}}/{name}"], match=match)
    case(
        f"export-motion-{name}",
        ["export", P, "-o", "{D}/o.stl", "--motion", f"{{D}}/{name}"],
        match=match,
    )
case(
    "plot-motion-with-posture",
    [*PLOT, "--view", "posture", "--motion", "{D}/mo_huge.csv"],
    match="paths only",
)
case(
    "plot-measured-with-paths",
    [*PLOT, "--motion", "{D}/mo_huge.csv", "--measured", "{D}/m_ok.csv"],
    match="overlay only",
)
case("plot-nodes-with-posture", [*PLOT, "--nodes", "n21"], match="paths only")
case(
    "plot-set-with-topology", [*PLOT, "--view", "topology", "--set", "a1.tension=60"], match="--set"
)
case(
    "plot-set-with-motion",
    [*PLOT, "--motion", "{D}/mo_huge.csv", "--set", "a1.tension=60"],
    match="--set",
)
case(
    "export-set-with-motion",
    ["export", P, "-o", "{D}/o.stl", "--motion", "{D}/mo_huge.csv", "--set", "gravity=0"],
    match="--set",
)
case(
    "calibrate-base-only",
    ["calibrate", P, "--measured", "{D}/m_base.csv", "--params", "a1.tension"],
    match="fixed base",
)
case(
    "calibrate-too-few-nodes",
    [
        "calibrate",
        P,
        "--measured",
        "{D}/m_one.csv",
        "--params",
        "a1.tension,a2.tension,a3.tension,s.length",
    ],
    match="cannot determine",
)
case(
    "calibrate-leave-one-out-one-node",
    ["calibrate", P, "--measured", "{D}/m_one.csv", "--params", "a1.tension", "--leave-one-out"],
    match="left out",
)
case("plot-paths-no-motion", [*PLOT, "--view", "paths"], match="--motion")
case("plot-overlay-no-measured", [*PLOT, "--view", "overlay"], match="--measured")
case("plot-nodes-empty", [*PLOT, "--motion", "{D}/mo_huge.csv", "--nodes="], match="--nodes")

# output paths, checked before the work
OUTPUTS = {
    "solve": (["solve", P, "--json"], ".json", "--json"),
    "ik": (["ik", P, "--target", "0,0,1.6", "--json"], ".json", "--json"),
    "calibrate": ([*CAL, "--params", "a1.tension", "--json"], ".json", "--json"),
    "motion": (["motion", P, "--inputs", "{D}/in_ok.csv", "-o"], ".csv", "-o"),
    "plot": (["plot", P, "-o"], ".png", "-o"),
    "export": (["export", P, "-o"], ".stl", "-o"),
    "new": ([*NEW, "-o"], ".yaml", "-o"),
}
for cmd, (argv, ext, what) in OUTPUTS.items():
    targets = {
        "missing-folder": ("{D}/nodir/out" + ext, "does not exist"),
        "folder": ("{D}/sub" + (ext if cmd in ("plot", "export") else ""), "folder"),
        "fifo": ("{D}/fifo" + (ext if cmd in ("plot", "export") else ""), "not a regular file"),
        "symlink": ("{D}/link" + (ext if cmd != "motion" else ".csv"), "symbolic link"),
        "empty-name": ("", "usable"),
    }
    if cmd == "new":
        targets["exists"] = ("{D}/existing.yaml", "--force")
    if cmd == "plot":
        targets["empty-name"] = ("", "file name")
        targets["bad-extension"] = ("{D}/out.xyz", "cannot write .xyz")
        targets["trailing-slash"] = ("{D}/sub/", "file name")
    if cmd == "export":
        targets["no-extension"] = ("{D}/out", "format")
    for label, (target, match) in targets.items():
        case(f"{cmd}-output-{label}", [*argv, target], match=(what, match))
case(
    "solve-output-is-the-topology",
    ["solve", "{D}/robot.yaml", "--json", "{D}/robot.yaml"],
    match="input",
)
case(
    "motion-output-is-the-table",
    ["motion", P, "--inputs", "{D}/in_ok.csv", "-o", "{D}/in_ok.csv"],
    match="input",
)
case(
    "calibrate-output-is-measured",
    [*CAL, "--params", "a1.tension", "--json", "{D}/m_ok.csv"],
    match="input",
)
case(
    "export-output-is-the-topology",
    ["export", "{D}/robot.yaml", "--format", "stl", "-o", "{D}/robot.yaml"],
    match="input",
)
case(
    "solve-set-twice",
    ["solve", P, "--set", "a1.tension=60", "--set", "a1.tension=70"],
    match="twice",
)
case(
    "motion-set-twice",
    [
        "motion",
        P,
        "--inputs",
        "{D}/in_ok.csv",
        "--set",
        "gravity=0",
        "--set",
        "gravity=1",
        "-o",
        "{D}/o.csv",
    ],
    match="twice",
)
case("reference-out-is-file", ["reference", "--out", "{D}/afile"], match="not a folder")
case("reference-out-under-file", ["reference", "--out", "{D}/afile/report"], match="not a folder")
case("reference-out-dangling", ["reference", "--out", "{D}/dangling"], match="symbolic link")
case(
    "reference-out-fifo-inside", ["reference", "--outdir", "{D}/refdir"], match="not a regular file"
)
case("reference-out-empty", ["reference", "--out="], match="usable")


# commands that take --actuation: the corpus runs the paper robot as the paper models it,
# tension-controlled (its file's own actuation is the rig's; tests/test_actuation.py)
ACTUATED = {"solve", "ik", "motion", "plot", "export", "simulate", "calibrate", "formfind"}


def paper_model(argv: list[str]) -> list[str]:
    if len(argv) > 1 and argv[0] in ACTUATED and argv[1] == PAPER and "--actuation" not in argv:
        return [argv[0], PAPER, "--actuation", "tension", *argv[2:]]
    return argv


def _params():
    out = []
    for id_, argv, code, match, xfail in CASES:
        argv = paper_model(argv)
        marks = [pytest.mark.xfail(reason=xfail, strict=False)] if xfail else []
        out.append(pytest.param(argv, code, match, id=id_, marks=marks))
    return out


def test_corpus_size():
    assert len(CASES) >= 150
    assert len({c[0] for c in CASES}) == len(CASES)  # unique ids


@pytest.mark.parametrize(("argv", "code", "match"), _params())
def test_bad_invocation(work, argv, code, match, capsys):
    argv = [a.replace("{D}", str(work)) for a in argv]
    before = snapshot(work)
    rc = cli.main(argv)
    out, err = capsys.readouterr()
    lines = error_lines(err)
    assert rc == code, f"exit {rc}, stderr: {err!r}, stdout: {out[-500:]!r}"
    assert "Traceback" not in err + out
    assert len(lines) == 1, lines
    assert lines[0].startswith("prismgen: error: "), lines
    for text in match if isinstance(match, tuple) else (match,):
        assert text in lines[0], (text, lines[0])
    assert snapshot(work) == before  # nothing written, replaced or left behind


# ----------------------------------------------------------------------- beyond the corpus


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes read-only files: chmod has no effect")
def test_read_only_outputs_are_refused(tmp_path, capsys):
    ro = tmp_path / "ro.json"
    ro.write_text("keep\n")
    ro.chmod(0o444)
    assert cli.main(["solve", PAPER, "--json", str(ro)]) == 2
    assert "not writable" in capsys.readouterr().err
    assert ro.read_text() == "keep\n"
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    assert cli.main(["plot", PAPER, "-o", str(folder / "x.png")]) == 2
    assert "not writable" in capsys.readouterr().err
    assert not list(folder.iterdir())


def test_unwritable_folder_is_refused_before_the_solve(tmp_path, capsys, monkeypatch):
    """The folder check without relying on permissions (which root ignores)."""
    folder = tmp_path / "locked"
    folder.mkdir()
    real_access = os.access

    def access(path, mode, *a, **k):
        if Path(path) == folder and mode & os.W_OK:
            return False
        return real_access(path, mode, *a, **k)

    monkeypatch.setattr(os, "access", access)
    solved = []
    from prismgen.api import Robot

    monkeypatch.setattr(Robot, "solve", lambda *a, **k: solved.append(1))
    for argv in (
        ["solve", PAPER, "--json", str(folder / "r.json")],
        ["motion", PAPER, "--inputs", str(tmp_path / "in.csv"), "-o", str(folder / "m.csv")],
        ["reference", "--out", str(folder / "report")],
        ["export", PAPER, "-o", str(folder / "x.glb")],
    ):
        assert cli.main(argv) == 2, argv
        err = capsys.readouterr().err
        assert "not writable" in err, err
    assert not solved and not list(folder.iterdir())


def test_failed_write_leaves_no_partial_file(tmp_path, monkeypatch, capsys):
    """An error while the output is written leaves neither the file nor a temporary one."""
    out = tmp_path / "r.json"

    def broken(*a, **k):
        raise OSError(28, "No space left on device")

    import prismgen.cli.commands.solve as solve_cmd

    monkeypatch.setattr(solve_cmd.json, "dumps", lambda *a, **k: "x" * 100)
    monkeypatch.setattr(os, "fsync", broken)
    rc = cli.main(["solve", PAPER, "--json", str(out)])
    err = capsys.readouterr().err
    assert rc == 2 and "No space left" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


def test_csv_reader_line_numbers_bom_crlf_comments(tmp_path):
    from prismgen import safeio as C

    path = tmp_path / "t.csv"
    path.write_bytes(b"\xef\xbb\xbftime,a1.tension\r\n# note\r\n\r\n0,65\r\n1,sixty\r\n")
    table = C.read_csv(path, "t", first=("time",))
    assert table.header == ["time", "a1.tension"]
    assert [ln for ln, _ in table.rows] == [4, 5]
    with pytest.raises(C.InputFileError, match=r"t.csv:5: column 'a1.tension'"):
        [table.number(ln, "a1.tension", cells[1]) for ln, cells in table.rows]
    path.write_text('time,a\n0,"1\n2"\n3,4,5\n')  # a quoted cell over two lines
    with pytest.raises(C.InputFileError, match=r"t.csv:4: 3 values"):
        C.read_csv(path, "t")


def test_plot_without_extension_writes_and_prints_png(tmp_path, capsys):
    out = tmp_path / "NAME"
    assert cli.main(["plot", PAPER, "--view", "topology", "-o", str(out)]) == 0
    printed = capsys.readouterr().out.strip().splitlines()[-1]
    assert printed == str(out) + ".png"
    assert Path(printed).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not out.exists()


def test_motion_onto_a_fake_device_keeps_the_node(tmp_path, capsys):
    """A FIFO stands in for a character device: the node must survive, as the issue's
    /dev case did not (its node was replaced by a regular file)."""
    fifo = tmp_path / "dev"
    os.mkfifo(fifo)
    (tmp_path / "in.csv").write_text("time,a1.tension,a2.tension,a3.tension\n0,65,65,65\n")
    rc = cli.main(["motion", PAPER, "--inputs", str(tmp_path / "in.csv"), "-o", str(fifo)])
    assert rc == 2
    assert stat.S_ISFIFO(fifo.lstat().st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dev", "in.csv"]


def test_outputs_onto_a_fake_character_device_are_refused(tmp_path, capsys):
    """A character-device node made in tmp_path (the null device's numbers, so even a
    write would be harmless) survives every command pointed at it."""
    dev = tmp_path / "ttyFAKE"
    try:
        os.mknod(dev, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    except (PermissionError, OSError) as exc:
        pytest.skip(f"cannot make a device node here: {exc}")
    (tmp_path / "in.csv").write_text("time,a1.tension,a2.tension,a3.tension\n0,65,65,65\n")
    for argv in (
        ["motion", PAPER, "--inputs", str(tmp_path / "in.csv"), "-o", str(dev)],
        ["solve", PAPER, "--json", str(dev)],
        ["export", PAPER, "--format", "stl", "-o", str(dev)],
        ["plot", PAPER, "-o", str(dev) + ".png"],  # absent: fine, so make it a device too
    ):
        if argv[0] == "plot":
            os.mknod(argv[-1], stat.S_IFCHR | 0o666, os.makedev(1, 3))
        assert cli.main(argv) == 2, argv
        assert "not a regular file" in capsys.readouterr().err
    assert stat.S_ISCHR(dev.lstat().st_mode)
    assert stat.S_ISCHR(Path(str(dev) + ".png").lstat().st_mode)


def test_motion_input_of_a_switched_law_is_accepted(tmp_path, capsys):
    """a1.length is refused while a1 is tension-controlled, used once --set switches a1."""
    table = tmp_path / "in.csv"
    table.write_text("time,a1.length\n0,1.67\n0.1,1.668\n")
    out = tmp_path / "out.csv"
    args = ["motion", PAPER, "--inputs", str(table), "-o", str(out), "--quiet"]
    assert cli.main([*args, "--actuation", "tension"]) == 2
    assert "tension-controlled" in capsys.readouterr().err
    rc = cli.main([*args, "--actuation", "tension", "--set", "a1.law=length"])
    assert rc in (0, 1, 3)
    header = out.read_text().splitlines()[0].split(",")
    assert header[:2] == ["time", "a1.length"]
    assert cli.main(args) in (0, 1, 3)  # the file's own actuation, the rig's, holds a1


MY_COMMANDS = (
    "validate",
    "new",
    "list",
    "generate",
    "solve",
    "ik",
    "motion",
    "reference",
    "calibrate",
    "plot",
    "export",
    "sweep",
    "examples",
)


def test_exit_3_for_an_infeasible_posture(tmp_path, monkeypatch, capsys):
    """Converged but infeasible (the result's `feasible` flag) exits 3 and says why; the
    files are still written."""
    from prismgen.statics.solver import EquilibriumResult

    monkeypatch.setattr(EquilibriumResult, "feasible", property(lambda self: False))
    (tmp_path / "in.csv").write_text("time,a1.tension,a2.tension,a3.tension\n0,65,65,65\n")
    for argv, written in (
        (["solve", PAPER, "--json", str(tmp_path / "r.json")], "r.json"),
        (
            [
                "motion",
                PAPER,
                "--actuation",
                "tension",
                "--inputs",
                str(tmp_path / "in.csv"),
                "-o",
                str(tmp_path / "m.csv"),
            ],
            "m.csv",
        ),
        (["plot", PAPER, "-o", str(tmp_path / "p.png")], "p.png"),
        (["export", PAPER, "-o", str(tmp_path / "r.stl")], "r.stl"),
    ):
        assert cli.main(argv) == 3, argv
        assert (tmp_path / written).stat().st_size > 0
        captured = capsys.readouterr()
        assert "infeasible" in captured.err + captured.out, argv


def test_exit_1_when_not_converged(tmp_path, capsys):
    out = tmp_path / "r.json"
    assert cli.main(["solve", PAPER, "--set", "s.length=20", "--json", str(out)]) == 1
    assert "NOT converged" in capsys.readouterr().out
    assert out.exists()


def test_every_option_has_help_with_a_default():
    """Every option of these commands says what it is; the valued ones their default."""
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    missing = []
    for name in MY_COMMANDS:
        for action in sub.choices[name]._actions:
            if action.dest == "help":
                continue
            text = action.help or ""
            if not text.strip():
                missing.append(f"{name} {action.dest}: no help")
            elif action.option_strings and not action.required and "default" not in text:
                if "required" in text:  # one of a required group
                    continue
                missing.append(f"{name} {'/'.join(action.option_strings)}: no default in help")
    assert not missing, missing


def test_no_developer_notes_in_help():
    """What a user reads (descriptions, option help, epilogs of every command and hw
    subcommand) says what a command does, not where its code lives."""
    import re

    def texts(p, path):
        yield path, p.description or ""
        yield path, p.epilog or ""
        for action in p._actions:
            yield f"{path} {'/'.join(action.option_strings) or action.dest}", action.help or ""
            if isinstance(action.choices, dict):
                for name, child in action.choices.items():
                    yield from texts(child, f"{path} {name}")
                for choice in getattr(action, "_choices_actions", []):
                    yield f"{path} {choice.dest}", choice.help or ""

    note = re.compile(r"prismgen/(cli|commands)|commands/|\.py\b|configure_|developer|\bTODO\b")
    found = [(w, t) for w, t in texts(cli.build_parser(), "prismgen") if note.search(t)]
    assert not found, found


def test_help_imports_only_the_parser():
    """`prismgen --help` lists every command from the table without importing one: no
    numpy, scipy or sympy; a command's own module is imported only when it is chosen."""
    code = (
        "import contextlib, io, sys\n"
        "from prismgen.cli.app import main\n"
        "with contextlib.redirect_stdout(io.StringIO()) as out:\n"
        "    assert main(['--help']) == 0\n"
        "assert all(f' {name} ' in out.getvalue() for name in ('validate', 'sweep', 'hw'))\n"
        "heavy = ('numpy', 'scipy', 'sympy', 'prismgen.cli.commands.solve')\n"
        "print(sorted(m for m in heavy if m in sys.modules))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


def test_every_command_in_the_table_is_defined():
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    assert list(sub.choices) == list(cli.COMMANDS)
    for name, choice in sub.choices.items():
        assert choice.get_default("func") is not None or name == "hw", name
        assert choice.description, name


def test_help_texts_name_units():
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command").choices
    for cmd, opt, unit in (
        ("export", "--bar-radius", " m"),
        ("export", "--wire-radius", " m"),
        ("export", "--plate-thickness", " m"),
        ("export", "--units", "mm for STL"),
        ("plot", "--dpi", "dots per inch"),
        ("solve", "--bar-radius", " m"),
        ("ik", "--target", " m"),
        ("ik", "--orientation", "rad"),
        ("motion", "--set", "(N)"),
        ("new", "--bar-length", " m"),
    ):
        action = next(a for a in sub[cmd]._actions if opt in a.option_strings)
        assert unit in action.help, (cmd, opt, action.help)
    gen = sub["generate"].description
    assert "cache" in gen and "to codegen/" not in gen


@pytest.mark.parametrize("fmt", ["stl", "obj", "ply"])
def test_export_mm_is_1000_times_metres(tmp_path, fmt, capsys):
    mm, m = tmp_path / f"mm.{fmt}", tmp_path / f"m.{fmt}"
    assert cli.main(["export", PAPER, "-o", str(mm)]) in (0, 3)  # mm: the default
    assert cli.main(["export", PAPER, "--units", "m", "-o", str(m)]) in (0, 3)
    assert X.read_units(mm) == "mm" and X.read_units(m) == "m"
    raw_mm, raw_m = X.load_parts(mm, metres=False), X.load_parts(m, metres=False)
    assert set(raw_mm) == set(raw_m)
    for name in raw_m:
        # OBJ writes 8 decimals: 1e-8 m in the metre file is 1e-5 mm
        np.testing.assert_allclose(
            raw_mm[name].vertices, 1000 * raw_m[name].vertices, rtol=1e-6, atol=2e-5
        )
    back = X.load_parts(mm)  # scaled back to metres by the file's own units
    for name in raw_m:
        np.testing.assert_allclose(back[name].bounds, raw_m[name].bounds, atol=1e-6)
    if fmt == "stl":
        head = mm.read_text().splitlines()[0]
        assert head == "solid prismgen units mm"
        coords = [float(v) for v in mm.read_text().split("vertex ", 2)[1].split()[:3]]
        assert max(abs(c) for c in coords) > 1.0  # millimetres, not metres


def test_export_glb_is_metres_and_says_so(tmp_path, capsys):
    out = tmp_path / "r.glb"
    assert cli.main(["export", PAPER, "-o", str(out)]) in (0, 3)
    import json
    import struct

    data = out.read_bytes()
    (length,) = struct.unpack_from("<I", data, 12)
    tree = json.loads(data[20 : 20 + length])
    assert tree["asset"]["extras"]["units"] == "m"
    mm = tmp_path / "mm.glb"
    assert cli.main(["export", PAPER, "--units", "mm", "-o", str(mm)]) in (0, 3)
    assert X.read_units(mm) == "mm"
    a, b = X.load_parts(out), X.load_parts(mm)
    for name in a:
        np.testing.assert_allclose(a[name].bounds, b[name].bounds, atol=1e-6)


SUBPROCESS_CASES = [
    ["plot", PAPER, "--dpi", "100000", "-o", "x.png"],
    ["export", PAPER, "--plate-thickness", "nan", "-o", "x.stl"],
    ["new", "prism", "--sides", "3", "--stages", "1", "--bar-length", "1e300", "-o", "p.yaml"],
    ["calibrate", PAPER, "--measured", "m.csv", "--params", "gravity.z"],
    ["motion", PAPER, "--inputs", "in.csv", "-o", "fifo"],
    [],
]


@pytest.mark.parametrize("argv", SUBPROCESS_CASES, ids=lambda a: " ".join(a[:1] + a[-2:]))
def test_real_process_prints_one_line(tmp_path, argv):
    """The same contract from a real process: exit 2, one error line, no traceback."""
    (tmp_path / "m.csv").write_text("node,x,y,z\nn21,0,0,1.6\n")
    (tmp_path / "in.csv").write_text("time,a1.tension\n0,65\n")
    os.mkfifo(tmp_path / "fifo")
    env = dict(os.environ, XDG_CACHE_HOME=str(tmp_path / "cache"))
    env["PRISMGEN_CACHE_DIR"] = str(tmp_path / "cache" / "prismgen")
    proc = subprocess.run(
        [sys.executable, "-m", "prismgen.cli.app", *argv],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
    )
    lines = error_lines(proc.stderr)
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    assert len(lines) == 1 and lines[0].startswith("prismgen: error: "), proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fifo", "in.csv", "m.csv"]
