"""`prismgen sweep` against damaged folders and bad addresses (issue 26): a resume verifies
each stored design before it trusts it, ids never merge two designs, one sweep per folder,
--scheduler checked before any connection and bounded after."""

from __future__ import annotations

import contextlib
import copy
import fcntl
import json
import os
import shutil
import socket
import threading
import time
from pathlib import Path

import pytest

from prismgen.cli import app as cli
from prismgen.sweep import run as sweep

SPEC = """\
family: prism
pattern: paper
grid: {sides: [3], stages: [1], bar_length: [1.0], stiffness: [1800, 3600]}
workspace: {servo_range_m: 0.004, steps: 2}
"""


@pytest.fixture(scope="module")
def pristine(tmp_path_factory):
    """A finished two-design sweep: its folder, designs.csv text and rows by design id."""
    root = tmp_path_factory.mktemp("pristine")
    spec = root / "s.yaml"
    spec.write_text(SPEC)
    summary = sweep.run_sweep(spec, root / "out", workers=1, progress=False)
    assert (summary.designs, summary.failed) == (2, 0)
    rows = {
        p.stem: json.loads(p.read_text()) for p in sorted((root / "out" / "designs").glob("*.json"))
    }
    assert len(rows) == 2
    return spec, root / "out", (root / "out" / "designs.csv").read_text(), rows


@pytest.fixture
def folder(pristine, tmp_path, monkeypatch):
    """A copy of the finished sweep, and the list of design ids evaluated (again) in it:
    evaluating returns the pristine row, so designs.csv must come out the same."""
    spec, out, _csv, rows = pristine
    dst = tmp_path / "out"
    shutil.copytree(out, dst)
    calls: list[str] = []

    def fake_task(payload):
        d = payload[0]
        calls.append(d["design_id"])
        like = next(r for r in rows.values() if r["stiffness"] == d["stiffness"])
        row = copy.deepcopy(rows.get(d["design_id"], like))
        row.update({k: d[k] for k in ("design_id", *sweep.GRID_KEYS)})
        row.pop("row_hash")
        return row

    monkeypatch.setattr(sweep, "_task", fake_task)
    return spec, dst, calls


def run_cli(*args: str) -> int:
    return cli.main(["sweep", *args, "--workers", "1", "--quiet", "--no-plots"])


def ids(pristine) -> list[str]:
    return list(pristine[3])


def one_line(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert "Traceback" not in err
    return "\n".join(lines)


# ------------------------------------------------------------------- corrupted records
def _edit(key, value):
    def change(row, other):
        row[key] = value
        return json.dumps(row)

    return change


def _drop(key):
    def change(row, other):
        row.pop(key)
        return json.dumps(row)

    return change


def _rehash(**kw):
    def change(row, other):
        row.update(kw)
        row["row_hash"] = sweep.row_hash(row)
        return json.dumps(row)

    return change


CORRUPT = {
    "null": (lambda row, other: "null", "holds null, not a design record"),
    "list": (lambda row, other: "[1, 2]", "holds a list"),
    "string": (lambda row, other: '"design"', "holds a string"),
    "number": (lambda row, other: "3", "holds a number"),
    "empty object": (lambda row, other: "{}", "[design_id]"),
    "no design_id": (_drop("design_id"), "[design_id] Field required"),
    "design_id null": (_edit("design_id", None), "[design_id]"),
    "volume as text": (_edit("workspace_volume_m3", "three"), "[workspace_volume_m3]"),
    "points as text": (_edit("workspace_points", "5"), "[workspace_points]"),
    "points negative": (_edit("workspace_points", -1), "[workspace_points]"),
    "stiffness as text": (_edit("stiffness_z_n_per_m", "1"), "[stiffness_z_n_per_m]"),
    "sides as text": (_edit("sides", "three"), "[sides]"),
    "sides as float": (_edit("sides", 3.0), "[sides]"),
    "status object": (_edit("status", {"a": 1}), "[status]"),
    "status unknown": (_edit("status", "maybe"), "[status]"),
    "unknown key": (_edit("colour", "red"), "[colour]"),
    "deep nesting": (lambda row, other: "[" * 100_000 + "]" * 100_000, "nested too deeply"),
    "not json": (lambda row, other: '{"design_id": ', "not valid JSON"),
    "another design's file": (lambda row, other: json.dumps(other), "is the record of design"),
    "edited number": (
        lambda row, other: json.dumps({**row, "workspace_volume_m3": 1.0}),
        "content hash does not match",
    ),
    "no hash": (_drop("row_hash"), "[row_hash]"),
    "grid value off": (
        lambda row, other: _rehash(radius=row["radius"] * (1 + 1e-9))(row, other),
        "its radius is",
    ),
}


@pytest.mark.parametrize("case", list(CORRUPT))
def test_a_damaged_record_is_evaluated_again_and_said(pristine, folder, capsys, case):
    spec, out, calls = folder
    change, why = CORRUPT[case]
    first, second = ids(pristine)
    row, other = copy.deepcopy(pristine[3][first]), copy.deepcopy(pristine[3][second])
    target = out / "designs" / f"{first}.json"
    target.write_text(change(row, other))
    rc = run_cli(str(spec), "-o", str(out))
    err = one_line(capsys.readouterr().err)
    assert rc == 0, err
    assert calls == [first]  # only the damaged one, once; the other is reused
    assert err.count("\n") == 0 and err.startswith(f"prismgen: warning: {target}: ")
    assert why in err and err.endswith(f"evaluating {first} again")
    assert (out / "designs.csv").read_text() == pristine[2]  # each design once, in order
    assert sweep.read_stored_row(target, pristine[3][first])[1] is None  # rewritten


def test_a_record_within_the_grid_tolerance_is_reused(pristine, folder, capsys):
    spec, out, calls = folder
    first = ids(pristine)[0]
    row = copy.deepcopy(pristine[3][first])
    row["radius"] *= 1 + 1e-14
    row["row_hash"] = sweep.row_hash(row)
    (out / "designs" / f"{first}.json").write_text(json.dumps(row))
    assert run_cli(str(spec), "-o", str(out)) == 0
    assert calls == [] and capsys.readouterr().err == ""


def test_non_utf8_bytes(pristine, folder, capsys):
    spec, out, calls = folder
    first = ids(pristine)[0]
    (out / "designs" / f"{first}.json").write_bytes(b"\xff\xfe{}")
    assert run_cli(str(spec), "-o", str(out)) == 0
    assert "not UTF-8" in one_line(capsys.readouterr().err)
    assert calls == [first]


def test_a_fifo_is_never_opened(pristine, folder, capsys):
    spec, out, calls = folder
    first = ids(pristine)[0]
    target = out / "designs" / f"{first}.json"
    target.unlink()
    os.mkfifo(target)
    done: list[int] = []
    worker = threading.Thread(target=lambda: done.append(run_cli(str(spec), "-o", str(out))))
    worker.start()
    worker.join(60)
    if worker.is_alive():  # unblock the reader so that the test run can end
        fd = os.open(target, os.O_WRONLY | os.O_NONBLOCK)
        os.close(fd)
        worker.join(10)
        pytest.fail("the resume opened the FIFO and blocked")
    err = one_line(capsys.readouterr().err)
    assert done == [0] and calls == [first]
    assert "not a regular file" in err and "evaluating" in err
    assert (out / "designs.csv").read_text() == pristine[2]
    assert "kept in designs.csv only" in err  # a FIFO is not replaced either
    assert target.is_fifo()


def test_a_folder_or_symlink_at_a_record(pristine, folder, capsys, tmp_path):
    spec, out, calls = folder
    first, second = ids(pristine)
    (out / "designs" / f"{first}.json").unlink()
    (out / "designs" / f"{first}.json").mkdir()
    elsewhere = tmp_path / "elsewhere.json"
    elsewhere.write_text(json.dumps(pristine[3][second]))
    (out / "designs" / f"{second}.json").unlink()
    (out / "designs" / f"{second}.json").symlink_to(elsewhere)
    rc = run_cli(str(spec), "-o", str(out))
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert rc == 0 and calls == [first, second]  # neither trusted; the sweep goes on
    assert "is a folder" in err and "symbolic link" in err
    assert (out / "designs.csv").read_text() == pristine[2]
    assert elsewhere.read_text() == json.dumps(pristine[3][second])  # not written through


# ------------------------------------------------------------------------- design ids
def test_distinct_grid_values_are_distinct_designs(tmp_path):
    lengths = [0.9 + k * 1e-9 for k in range(50)]
    text = f"family: prism\ngrid: {{sides: [3], stages: [1], bar_length: {lengths}}}\n"
    (tmp_path / "b.yaml").write_text(text)
    ds = sweep.designs(sweep.load_spec(tmp_path / "b.yaml"))
    assert len(ds) == 50 and len({d["design_id"] for d in ds}) == 50
    assert [d["bar_length"] for d in ds] == lengths
    a = {"pattern": "paper", "sides": 3, "stages": 1, "bar_length": 1.0, "stiffness": 1800.0}
    assert sweep.design_id({**a, "radius": 0.2598081}) != sweep.design_id(
        {**a, "radius": 0.2598076211}
    )
    assert sweep.design_id({**a, "radius": 0.25}) == "paper_p3_l1_b1_r0.25_k1800"
    # the same value written twice is still one design
    (tmp_path / "c.yaml").write_text(
        "family: prism\ngrid: {sides: [3], stages: [1], bar_length: [1, 1.0, 1.00]}\n"
    )
    assert len(sweep.designs(sweep.load_spec(tmp_path / "c.yaml"))) == 1


def test_a_close_radius_does_not_reuse_the_stored_row(pristine, folder, capsys):
    """Issue 26: a radius of 0.2598081 reused the stored 0.2598076211 row."""
    spec, out, calls = folder
    first = ids(pristine)[0]
    row = pristine[3][first]
    near = row["radius"] + 5e-7
    text = SPEC.replace("bar_length: [1.0]", f"bar_length: [1.0], radius: [{near!r}]")
    spec2 = out.parent / "near.yaml"
    spec2.write_text(text)
    assert run_cli(str(spec2), "-o", str(out)) == 0
    assert len(calls) == 2 and all(repr(near) in c for c in calls)
    rows = sweep.read_csv_rows(out / "designs.csv")
    assert [float(r["radius"]) for r in rows] == pytest.approx([near, near], rel=1e-9)


# ------------------------------------------------------------------ one sweep per folder
def test_a_folder_in_use_is_refused(pristine, folder, capsys):
    spec, out, calls = folder
    with open(out / ".lock", "a+") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        held.write("pid 4242 on elsewhere\n")
        held.flush()
        rc = run_cli(str(spec), "-o", str(out))
    err = one_line(capsys.readouterr().err)
    assert rc == 2 and calls == []
    assert err.count("\n") == 0 and "in use by another sweep (pid 4242 on elsewhere" in err
    assert (out / "designs.csv").read_text() == pristine[2]


def test_a_stale_lock_is_taken_over_and_released(pristine, folder, capsys):
    spec, out, calls = folder
    (out / ".lock").write_text("pid 999999 on a host long gone\n")  # nobody holds it
    assert run_cli(str(spec), "-o", str(out)) == 0
    with open(out / ".lock", "a+") as fh:  # released at the end
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)


def test_two_sweeps_at_once_into_one_folder(pristine, folder, capsys, monkeypatch):
    spec, out, calls = folder
    (out / "designs" / f"{ids(pristine)[0]}.json").unlink()
    inside = threading.Event()
    release = threading.Event()
    real = sweep._task

    def slow(payload):
        inside.set()
        release.wait(30)
        return real(payload)

    monkeypatch.setattr(sweep, "_task", slow)
    first: list[int] = []
    t = threading.Thread(target=lambda: first.append(run_cli(str(spec), "-o", str(out))))
    t.start()
    assert inside.wait(30)
    try:
        assert run_cli(str(spec), "-o", str(out)) == 2
    finally:
        release.set()
        t.join(30)
    assert first == [0]
    assert "in use by another sweep" in capsys.readouterr().err
    assert (out / "designs.csv").read_text() == pristine[2]


@pytest.mark.parametrize("name", ["designs.csv", "sweep.json"])
def test_a_bad_output_path_is_refused_before_any_design(pristine, folder, capsys, name):
    spec, out, calls = folder
    (out / "designs" / f"{ids(pristine)[0]}.json").unlink()
    (out / name).unlink()
    (out / name).mkdir()
    assert run_cli(str(spec), "-o", str(out)) == 2
    assert calls == []
    assert "is a folder" in one_line(capsys.readouterr().err)


def test_designs_as_a_symlink_is_refused(pristine, tmp_path, capsys):
    spec = pristine[0]
    out = tmp_path / "o"
    out.mkdir()
    (tmp_path / "outside").mkdir()
    (out / "designs").symlink_to(tmp_path / "outside")
    assert run_cli(str(spec), "-o", str(out)) == 2
    assert "must be a folder of its own" in one_line(capsys.readouterr().err)
    assert list((tmp_path / "outside").iterdir()) == []


# --------------------------------------------------------------------------- --scheduler
@pytest.mark.parametrize(
    "address, why",
    [
        ("bogus", "no scheme"),
        ("tcp://", "no port"),
        ("127.0.0.1", "no scheme"),
        ("127.0.0.1:8786", "no scheme"),
        ("tcp://127.0.0.1", "no port"),
        ("tcp://:8786", "no host"),
        ("http://127.0.0.1:1", "http:// is not supported"),
        ("inproc://x", "inproc:// is not supported"),
        ("ucx://127.0.0.1:8786", "ucx:// is not supported"),
        ("tls://127.0.0.1:8786", "tls:// needs TLS certificates"),
        ("tcp://127.0.0.1:1?x=1", "no path, query"),
        ("tcp://127.0.0.1:1/path", "no path, query"),
        ("tcp://user@127.0.0.1:1", "no path, query"),
        ("tcp://127.0.0.1:99999", "not a number in 1..65535"),
        ("tcp://127.0.0.1:-5", "not a number in 1..65535"),
        ("tcp://127.0.0.1:0", "not a number in 1..65535"),
        ("tcp://127.0.0.1:http", "not a number in 1..65535"),
        ("tcp://127.0.0.1:8786\ntcp://x:1", "control characters"),
        ("tcp://bad_host!:8786", "not a host name"),
        ("tcp://[::1:8786", "[ADDRESS]:PORT"),
        ("tcp://[zz]:8786", "not an IPv6 address"),
        ("", "empty"),
    ],
)
def test_a_malformed_scheduler_is_refused_before_connecting(
    pristine, tmp_path, capsys, monkeypatch, address, why
):
    def no_connect(*a, **k):
        raise AssertionError("connected")

    monkeypatch.setattr(sweep, "_connect", no_connect)
    rc = run_cli(str(pristine[0]), "-o", str(tmp_path / "o"), "--scheduler", address)
    err = one_line(capsys.readouterr().err)
    assert rc == 2
    assert err.count("\n") == 0 and err.startswith("prismgen: error: --scheduler ")
    assert why in err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize(
    "address", ["tcp://127.0.0.1:8786", "tcp://sched-1.lab.example:1", "tcp://[::1]:65535"]
)
def test_good_scheduler_addresses(address):
    assert sweep.check_scheduler(address) == address
    assert sweep.check_scheduler(address.replace("tcp", "TCP", 1)) == address


def _listener(echo: bool) -> tuple[socket.socket, int]:
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)

    def serve(conn: socket.socket) -> None:
        with conn:
            while echo and (data := conn.recv(65536)):
                conn.sendall(data)
            if not echo:
                time.sleep(30)

    def accept() -> None:
        while True:
            try:
                conn, _ = srv.accept()
            except OSError:
                return
            threading.Thread(target=serve, args=(conn,), daemon=True).start()

    threading.Thread(target=accept, daemon=True).start()
    return srv, srv.getsockname()[1]


@pytest.mark.parametrize("echo", [False, True], ids=["silent", "echo"])
def test_a_listener_that_is_no_scheduler_is_bounded(pristine, tmp_path, capsys, echo):
    pytest.importorskip("distributed")
    srv, port = _listener(echo)
    start = time.monotonic()
    try:
        rc = run_cli(
            str(pristine[0]),
            "-o",
            str(tmp_path / "o"),
            "--scheduler",
            f"tcp://127.0.0.1:{port}",
            "--connect-timeout",
            "1",
        )
    finally:
        srv.close()
    took = time.monotonic() - start
    err = one_line(capsys.readouterr().err)
    assert rc == 1 and took < 10  # it ran: unreachable (2 is for a malformed address)
    assert err.count("\n") == 0
    assert f"cannot reach a Dask scheduler at tcp://127.0.0.1:{port} within 1 s" in err
    assert "AssertionError" not in err or "did not answer as a Dask scheduler" in err
    assert not (tmp_path / "o" / "designs.csv").exists()


def test_a_scheduler_without_workers_says_so(pristine, tmp_path, capsys):
    """A real scheduler (its own process: no state shared with this one) with no worker."""
    import subprocess
    import sys

    pytest.importorskip("distributed")
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    cmd = [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1"]
    cmd += ["--port", str(port), "--no-dashboard"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        end = time.monotonic() + 60
        while time.monotonic() < end:
            with socket.socket() as s, contextlib.suppress(OSError):
                s.connect(("127.0.0.1", port))
                break
            time.sleep(0.2)
        start = time.monotonic()
        rc = run_cli(
            str(pristine[0]), "-o", str(tmp_path / "o"), "--scheduler", address,
            "--connect-timeout", "3",
        )  # fmt: skip
        took = time.monotonic() - start
    finally:
        proc.terminate()
        proc.wait(10)
    err = one_line(capsys.readouterr().err)
    assert rc == 1 and took < 20, err
    assert f"the Dask scheduler at {address} has no workers (waited 3 s" in err
    assert not (tmp_path / "o" / "designs.csv").exists()


# ------------------------------------------------------- Ctrl-C and a dead local worker
EIGHT = """\
family: prism
pattern: paper
grid: {sides: [3], stages: [1], stiffness: [1000, 1500, 2000, 2500, 3000, 3500, 4000, 4500]}
workspace: {servo_range_m: 0.004, steps: 3}
"""


def _children(pid: int) -> list[int]:
    try:
        text = Path(f"/proc/{pid}/task/{pid}/children").read_text()
    except OSError:
        return []
    return [int(x) for x in text.split()]


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _wait_for_rows(folder: Path, n: int, timeout: float) -> list[Path]:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        found = sorted(folder.glob("*.json")) if folder.is_dir() else []
        if len(found) >= n:
            return found
        time.sleep(0.05)
    pytest.fail(f"fewer than {n} designs finished in {timeout} s")


def test_ctrl_c_keeps_the_finished_designs_and_exits_promptly(tmp_path):
    import signal
    import subprocess
    import sys

    spec = tmp_path / "eight.yaml"
    spec.write_text(EIGHT)
    out = tmp_path / "out"
    code = "import sys; from prismgen.cli.app import main; sys.exit(main(sys.argv[1:]))"
    args = ["sweep", str(spec), "-o", str(out), "--workers", "2", "--quiet", "--no-plots"]
    proc = subprocess.Popen(
        [sys.executable, "-c", code, *args], stderr=subprocess.PIPE, stdout=subprocess.PIPE
    )
    try:
        _wait_for_rows(out / "designs", 1, 120)
        kids = _children(proc.pid)
        assert kids  # the workers (and the resource tracker)
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        _out, err = proc.communicate(timeout=30)
        took = time.monotonic() - sent
    finally:
        proc.kill()
    err = err.decode()
    assert proc.returncode == 130, err
    assert took < 2.5, took
    assert "Traceback" not in err and "interrupted" in err
    stored = {p.stem for p in (out / "designs").glob("*.json")}
    rows = sweep.read_csv_rows(out / "designs.csv")
    assert {r["design_id"] for r in rows} == stored and 1 <= len(rows) < 8
    assert all(r["status"] == "ok" for r in rows)
    assert json.loads((out / "sweep.json").read_text())["interrupted"] is True
    time.sleep(0.5)
    assert [k for k in kids if _alive(k)] == []


def test_a_killed_worker_costs_a_retry_not_the_queue(tmp_path):
    import signal

    spec = tmp_path / "eight.yaml"
    spec.write_text(EIGHT)
    out = tmp_path / "out"
    killed: list[int] = []

    def killer() -> None:
        _wait_for_rows(out / "designs", 1, 120)
        import multiprocessing

        kids = [p for p in multiprocessing.active_children() if p.pid]
        if kids:
            os.kill(kids[0].pid, signal.SIGKILL)
            killed.append(kids[0].pid)

    messages: list[str] = []
    t = threading.Thread(target=killer, daemon=True)
    t.start()
    summary = sweep.run_sweep(spec, out, workers=2, progress=False, warn=messages.append)
    t.join(5)
    assert killed, "no worker was killed"
    rows = sweep.read_csv_rows(out / "designs.csv")
    assert len(rows) == 8 and all(r["status"] == "ok" for r in rows), [
        (r["design_id"], r["reason"]) for r in rows if r["status"] != "ok"
    ]
    assert summary.failed == 0 and summary.evaluated == 8
    assert any("a sweep worker process died" in m for m in messages)


@pytest.mark.parametrize("sig", ["SIGTERM", "SIGKILL"])
def test_workers_end_with_the_sweep(tmp_path, sig):
    import signal
    import subprocess
    import sys

    spec = tmp_path / "eight.yaml"
    spec.write_text(EIGHT)
    out = tmp_path / "out"
    code = "import sys; from prismgen.cli.app import main; sys.exit(main(sys.argv[1:]))"
    args = ["sweep", str(spec), "-o", str(out), "--workers", "2", "--quiet", "--no-plots"]
    proc = subprocess.Popen(
        [sys.executable, "-c", code, *args],
        stderr=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
    )
    try:
        _wait_for_rows(out / "designs", 1, 120)
        kids = _children(proc.pid)
        assert len(kids) >= 2  # two workers (and the resource tracker)
        proc.send_signal(getattr(signal, sig))
        proc.wait(10)
    finally:
        proc.kill()
    end = time.monotonic() + 5
    while time.monotonic() < end and any(_alive(k) for k in kids):
        time.sleep(0.1)
    assert [k for k in kids if _alive(k)] == []
    # what was finished is kept, and a resume completes the table
    kept = {p.stem for p in (out / "designs").glob("*.json")}
    assert kept
    with open(out / ".lock", "a+") as fh:  # the dead sweep's lock is free
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)


def test_a_users_own_designs_csv_is_not_replaced_without_force(pristine, tmp_path, capsys):
    spec = pristine[0]
    out = tmp_path / "o"
    out.mkdir()
    (out / "designs.csv").write_text("my,own\n1,2\n")
    assert run_cli(str(spec), "-o", str(out)) == 2
    err = one_line(capsys.readouterr().err)
    assert "is not a sweep's designs.csv" in err and "--force" in err
    assert (out / "designs.csv").read_text() == "my,own\n1,2\n"
    assert not (out / "designs").exists() or not list((out / "designs").iterdir())
    assert run_cli(str(spec), "-o", str(out), "--force") == 0
    assert (out / "designs.csv").read_text() == pristine[2]


def test_a_radius_too_large_for_the_bar_is_bad_input(tmp_path, capsys):
    spec = tmp_path / "wide.yaml"
    spec.write_text(
        "family: prism\ngrid: {sides: [3], stages: [1], bar_length: [1.0], radius: [0.3, 0.6]}\n"
    )
    assert run_cli(str(spec), "-o", str(tmp_path / "o")) == 2
    err = one_line(capsys.readouterr().err)
    assert err.count("\n") == 0 and f"{spec}: [grid] design paper_p3_l1_b1_r0.6_k1800" in err
    assert "radius too large for the bar length" in err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("workers", ["1", "2"])
def test_a_running_design_shows_its_phases(tmp_path, capsys, monkeypatch, workers):
    """A long design is visibly alive: its phases (form-finding, code, solve, the workspace
    map's points) on stderr, from this process and from local workers alike."""
    from prismgen.sweep import run as R

    monkeypatch.setattr(R, "PHASE_EVERY_S", 0.0)
    spec = tmp_path / "s.yaml"
    spec.write_text(
        "family: prism\npattern: paper\ngrid: {sides: [3], stages: [1], bar_length: [1.0, 0.9]}\n"
        "workspace: {servo_range_m: 0.002, steps: 3}\n"
    )
    import prismgen.cli.app as app

    assert app.main(["sweep", str(spec), "-o", str(tmp_path / "o"), "--workers", workers]) == 0
    err = capsys.readouterr().err
    for what in ("form-finding", "solving under its actuation", "workspace: 27 of 27 points"):
        assert what in err, err[-2000:]
