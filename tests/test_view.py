"""`prismgen view` (prismgen/view, docs/viewer.md).

The state class is driven directly (warm re-solves, a failed or unstable posture, IK, Save,
playback, the drawing's colours); the command's bad input exits 2 before any server starts.
Then the real thing: `prismgen view topologies/paper_triangular_2stage.yaml` in a subprocess,
loaded in Debian's headless Chromium through playwright (no browser of playwright's own):
no request leaves the machine, the canvas shows the robot in its cable colours, a slider moved
in the page re-solves it, an input with no equilibrium says so and keeps the posture, a 1 cm
plate target is reached within 0.1 mm, Save writes files that load back and Ctrl-C exits 0.
The screenshots are kept in a temporary folder (printed; $PRISMGEN_VIEW_SHOTS copies them).
The browser tests are marked slow (`-m slow`, CI's second step).
"""

from __future__ import annotations

import io
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path
from urllib.parse import urlparse

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.cli.app import main
from prismgen.io.export import read_motion_csv
from prismgen.view.scene import (
    SLACK_COLOUR,
    TensionScale,
    drawing_of,
    screen_colour,
    tensions_of,
)
from prismgen.view.state import REACHED_TOL_M, Playback, ViewState, slider_for

ROOT = Path(__file__).resolve().parent.parent
PAPER = str(ROOT / "topologies" / "paper_triangular_2stage.yaml")
CHROMIUM = "/usr/bin/chromium"


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot.load(PAPER)


@pytest.fixture
def state(robot) -> ViewState:
    return ViewState(robot)


def max_node_distance(a, b) -> float:
    return max(
        float(np.linalg.norm(np.asarray(a.nodes[n]) - np.asarray(b.nodes[n]))) for n in a.nodes
    )


# ----------------------------------------------------------------------- the state class


def test_sliders_are_the_actuated_inputs_at_the_files_values(state, robot):
    assert (
        list(state.sliders)
        == robot.actuated_inputs(state.topology)
        == [
            "a1.length",
            "a2.length",
            "a3.length",
        ]
    )
    first = robot.solve()
    for name, s in state.sliders.items():
        assert s.file_value == pytest.approx(first.inputs[name])
        assert s.unit == "mm" and s.shown(s.file_value) == pytest.approx(1000 * s.file_value)
        assert s.low < s.file_value < s.high
    assert state.status.converged and state.status.stable and state.good is not None
    tension = slider_for("a1.tension", 65.0)
    assert (tension.unit, tension.low, tension.high) == ("N", 0.0, 162.5)


def test_a_warm_re_solve_matches_a_cold_solve(state, robot):
    v = state.inputs["a1.length"] - 0.003
    warm = state.set_input("a1.length", v)
    cold = robot.solve({"a1.length": v})
    assert warm.converged and cold.converged
    assert max_node_distance(warm, cold) < 1e-8
    assert state.status.solve_ms > 0 and state.drawn is warm and state.ghost is None
    assert any(line.startswith("solve time:") for line in state.status.lines())


def test_a_failed_solve_keeps_the_last_good_posture(state):
    good = state.set_input("a1.length", state.inputs["a1.length"] - 0.002)
    assert state.good is good
    failed = state.set_input("a1.length", state.sliders["a1.length"].low)  # 200 mm shorter
    assert not failed.converged
    assert state.drawn is good and state.good is good
    assert "NO EQUILIBRIUM" in state.status.message
    assert state.status.lines()[0].startswith("converged: NO")
    back = state.reset()
    assert back.converged and state.drawn is back


def test_an_unstable_posture_is_drawn_beside_the_last_good_one(state):
    good = state.good
    res = state.set_input("a1.length", state.inputs["a1.length"] + 0.1)
    assert res.converged and not res.stability.stable
    assert state.drawn is res and state.ghost is good
    assert "UNSTABLE" in state.status.message


def test_a_bad_input_is_refused_with_a_message(state):
    from prismgen.errors import SolverInputError

    with pytest.raises(SolverInputError, match="not an actuated input"):
        state.set_input("p1.tension", 10.0)
    with pytest.raises(SolverInputError, match="a1.length"):
        state.set_input("a1.length", -1.0)
    with pytest.raises(SolverInputError):
        state.set_input("a1.length", float("nan"))


@pytest.mark.parametrize("dx", [0.002, 0.01])
def test_dragging_the_plate_reaches_the_target(state, dx):
    before = dict(state.inputs)
    target = state.plate_position() + np.array([dx, 0.0, 0.0])
    res = state.drag_target(target)
    assert res.converged and state.status.reached
    assert state.status.miss_m <= REACHED_TOL_M
    assert np.linalg.norm(state.plate_position() - target) <= 1e-4
    assert state.inputs != before  # the sliders moved
    assert state.inputs == {n: pytest.approx(res.inputs[n]) for n in state.sliders}
    # the inputs ik chose, solved forward, stand the plate there too
    forward = state.solve()
    assert np.linalg.norm(np.asarray(forward.plate_position("plate")) - target) <= 1e-4


def test_save_writes_files_that_load_back(state, tmp_path):
    state.set_input("a2.length", state.inputs["a2.length"] + 0.004)
    row_file = state.save_motion_row(tmp_path / "view_motion.csv")
    state.set_input("a3.length", state.inputs["a3.length"] - 0.004)
    assert state.save_motion_row(row_file) == row_file
    frames = read_motion_csv(row_file, state.topology)
    assert frames.times == [0.0, 1.0] and all(frames.converged)
    assert frames.inputs[1]["a3.length"] == pytest.approx(state.inputs["a3.length"])
    for n, xyz in frames.frames[1].items():
        assert np.allclose(xyz, state.result.nodes[n], atol=1e-9)
    playback = Playback.from_motion_csv(row_file, state.topology)
    assert playback.index_at(0.5) == 0 and playback.index_at(1.0) == 1
    assert set(playback.tensions[0]) == {c.name for c in state.topology.cables}

    topo_file = state.save_topology(tmp_path / "view.yaml", source="paper")
    again = Robot.load(topo_file)
    res = again.solve()
    assert res.converged and res.stability.stable
    assert max_node_distance(res, state.result) < 1e-7  # the posture it was saved in
    assert res.nit <= 2  # the posture is its initial guess
    assert "prismgen view" in again.design.metadata["saved_by"]

    (tmp_path / "other.csv").write_text("time,x\n0,1\n")
    from prismgen.errors import SolverInputError

    with pytest.raises(SolverInputError, match="not a motion"):
        state.save_motion_row(tmp_path / "other.csv")


def test_nothing_is_saved_without_an_equilibrium(state, tmp_path):
    from prismgen.errors import SolverInputError

    state.set_input("a1.length", state.sliders["a1.length"].low)
    with pytest.raises(SolverInputError, match="nothing to save"):
        state.save_topology(tmp_path / "x.yaml")
    assert not (tmp_path / "x.yaml").exists()


def test_the_drawing_colours_cables_by_tension(state):
    res = state.result
    scale = TensionScale.around(tensions_of(res).values())
    assert scale.max_n == 150.0  # 1.5 x the 90 N passives, rounded up to 10 N
    d = drawing_of(state.topology, res.nodes, tensions_of(res), ["p2"], scale)
    assert set(d.cables) == {c.name for c in state.topology.cables}
    assert d.cables["a1"].colour == scale.colour(res.cables["a1"].tension_n)
    assert d.cables["p2"].colour == SLACK_COLOUR and d.cables["p2"].slack
    assert d.cables["s"].points.shape == (12, 3)  # a closed route of six nodes
    assert {"body.base", "body.plate"} <= set(d.meshes) and len(d.meshes) == 8
    bar = d.meshes["bar.b11"].vertices
    axis_distance = np.linalg.norm(
        np.cross(bar - res.nodes["n02"], res.nodes["n11"] - res.nodes["n02"]), axis=1
    )
    assert axis_distance.max() / np.linalg.norm(
        res.nodes["n11"] - res.nodes["n02"]
    ) == pytest.approx(0.5 * state.topology.diameter_of(state.topology.bar("b11")), rel=1e-3)
    assert "n1a" in d.pulleys and "n12" in d.pulleys


def test_screen_colours_are_the_browsers_tone_mapping():
    # measured in headless Chromium's screenshot of a cable drawn (40, 128, 140)
    assert screen_colour((40, 128, 140)) == (8, 139, 153)
    assert screen_colour((255, 255, 255))[0] > 200 and screen_colour((0, 0, 0)) == (0, 0, 0)


def test_a_simulation_plays_back(robot, state):
    pytest.importorskip("mujoco")
    pb = Playback.from_simulation(robot, {}, state.file_result, duration_s=0.2, every_s=0.05)
    assert pb.times[0] == 0.0 and pb.times[-1] == pytest.approx(0.2)
    assert set(pb.nodes[0]) >= set(state.topology.node_names())
    assert set(pb.tensions[0]) == {c.name for c in state.topology.cables}


# ----------------------------------------------------------------------- the command


@pytest.mark.parametrize(
    "argv, message",
    [
        (["view", "nosuch.yaml"], "no such file"),
        (["view", PAPER, "--port", "70000"], "--port"),
        (["view", PAPER, "--host", "not a host"], "--host"),
        (["view", PAPER, "--duration", "2"], "--duration is for --simulate"),
        (["view", PAPER, "--out-dir", "/nonexistent/folder"], "--out-dir"),
        (["view", PAPER, "--motion", "/nonexistent.csv"], "no such file"),
        (["view", PAPER, "--set", "a1.tension=-5"], "a1.tension"),
        (["view", PAPER, "--actuation", "springs"], "--actuation"),
    ],
)
def test_bad_input_exits_2_before_any_server(argv, message, capsys, monkeypatch):
    pytest.importorskip("viser", reason="viser (the view extra) is not installed")
    from prismgen.view.server import ViewServer

    started = []
    monkeypatch.setattr(ViewServer, "start", lambda self: started.append(1) or 0)
    monkeypatch.setattr(ViewServer, "serve_forever", lambda self: None)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not started  # refused before any server started


def test_a_host_off_this_machine_is_a_warning():
    from prismgen.cli.commands.view import _check_host

    assert _check_host("127.0.0.1") and _check_host("localhost") and _check_host("::1")
    assert not _check_host("0.0.0.0") and not _check_host("192.168.1.20")


def test_help_does_not_import_the_viewer():
    code = (
        "import contextlib, io, sys\n"
        "from prismgen.cli.app import main\n"
        "with contextlib.redirect_stdout(io.StringIO()) as out:\n"
        "    assert main(['--help']) == 0\n"
        "assert ' view ' in out.getvalue()\n"
        "print(sorted(m for m in ('viser', 'numpy', 'prismgen.view.state') if m in sys.modules))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


# ----------------------------------------------------------------------- in a real browser

CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    # WebGL in software (SwiftShader, inside Debian's chromium): there is no GPU
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    """`prismgen view` in a subprocess; its stdout lines collected by a thread."""

    def __init__(self, out_dir: Path):
        self.port = free_port()
        env = {
            **os.environ,
            "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""),
        }
        code = "import sys; from prismgen.cli.app import main; sys.exit(main(sys.argv[1:]))"
        self.proc = subprocess.Popen(
            [sys.executable, "-c", code, "view", "topologies/paper_triangular_2stage.yaml"]
            + ["--port", str(self.port), "--out-dir", str(out_dir)],
            cwd=ROOT,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self.lines: list[str] = []
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()
        self.wait_for(r"at http://127\.0\.0\.1:(\d+)/", timeout=120)
        self.port = int(re.search(r"127\.0\.0\.1:(\d+)", self.find(r"at http://")).group(1))

    def _read(self) -> None:
        for line in self.proc.stdout:
            self.lines.append(line.rstrip("\n"))

    def find(self, pattern: str, start: int = 0) -> str | None:
        for line in self.lines[start:]:
            if re.search(pattern, line):
                return line
        return None

    def wait_for(self, pattern: str, start: int = 0, timeout: float = 30.0) -> str:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            line = self.find(pattern, start)
            if line is not None:
                return line
            if self.proc.poll() is not None:
                raise AssertionError(
                    f"prismgen view exited {self.proc.returncode}: {self.proc.stderr.read()}"
                )
            time.sleep(0.05)
        raise AssertionError(f"no line matching {pattern!r} in {self.lines[start:]}")

    def stop(self) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)  # Ctrl-C
            try:
                self.proc.wait(20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.reader.join(5)
        return self.proc.returncode


def image(png: bytes) -> np.ndarray:
    import imageio.v3 as iio

    return np.asarray(iio.imread(io.BytesIO(png)))[..., :3].astype(int)


def colour_pixels(img: np.ndarray, rgb, tol: float = 12.0) -> int:
    return int((np.linalg.norm(img - np.asarray(rgb), axis=-1) <= tol).sum())


def in_the_browser(test):
    """A browser test: slow (a server, Chromium rendering WebGL in software on every core while
    the page is open: a minute and a half of a worker; CI's second step runs them, with the
    browser .ci/run installs), and in one xdist group: they share one server and one page, in
    this order (the last one stops the server), so one worker runs them all (--dist
    loadgroup, pyproject.toml)."""
    return pytest.mark.slow(pytest.mark.xdist_group("test_view-browser")(test))


@pytest.fixture(scope="module")
def browser_session(tmp_path_factory):
    if not os.path.exists(CHROMIUM):
        reason = f"no Chromium at {CHROMIUM} (apt-get install chromium chromium-driver)"
        if os.environ.get("CI"):  # .ci/run installs it: CI must not skip these
            pytest.fail(reason)
        pytest.skip(reason)
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
    pytest.importorskip("viser", reason="viser (the view extra) is not installed")
    shots = tmp_path_factory.mktemp("view-screenshots")
    out_dir = tmp_path_factory.mktemp("view-saved")
    print(f"\nview screenshots: {shots}")
    server = Server(out_dir)
    requests: list[str] = []
    pw = sync_api.sync_playwright().start()
    context = pw.chromium.launch_persistent_context(
        str(tmp_path_factory.mktemp("chromium-profile")),
        executable_path=CHROMIUM,
        headless=True,
        args=CHROMIUM_ARGS,
        viewport={"width": 1280, "height": 800},
    )
    page = context.new_page()
    page.on("request", lambda r: requests.append(r.url))
    session = {"server": server, "page": page, "requests": requests, "shots": shots, "out": out_dir}
    try:
        page.goto(f"http://127.0.0.1:{server.port}/", wait_until="load", timeout=60_000)
        page.get_by_text("converged: yes").first.wait_for(timeout=60_000)
        page.wait_for_timeout(1500)  # the scene's first frames
        close = page.locator(".mantine-Notification-closeButton")
        if close.count():  # "software WebGL" notice: not part of the robot's picture
            close.first.click()
            page.wait_for_timeout(500)
        yield session
    finally:
        context.close()
        pw.stop()
        session["exit"] = server.stop()
        if os.environ.get("PRISMGEN_VIEW_SHOTS"):
            shutil.copytree(shots, os.environ["PRISMGEN_VIEW_SHOTS"], dirs_exist_ok=True)


def shot(session, name: str) -> np.ndarray:
    png = session["page"].screenshot()
    (session["shots"] / f"{name}.png").write_bytes(png)
    img = image(png)
    return img[:, : img.shape[1] - 340]  # the canvas left of the panel


def status_text(page) -> str:
    return page.locator("p", has_text="solve time:").first.inner_text()


def cable_colours(robot) -> dict[str, tuple[int, int, int]]:
    res = robot.solve()
    scale = TensionScale.around(tensions_of(res).values())
    return {c: screen_colour(scale.colour(t)) for c, t in tensions_of(res).items()}


@in_the_browser
def test_browser_page_loads_locally_and_shows_the_robot(browser_session, robot):
    hosts = {
        urlparse(u).hostname or urlparse(u.removeprefix("blob:")).hostname
        for u in browser_session["requests"]
    }
    assert browser_session["requests"] and hosts <= {"127.0.0.1", "localhost"}, browser_session[
        "requests"
    ]
    canvas = shot(browser_session, "1-loaded")
    assert canvas.std() > 5 and (canvas.max(axis=-1) - canvas.min(axis=-1)).max() > 100  # not blank
    colours = cable_colours(robot)
    for cable in ("a1", "p1", "s"):  # active 65 N, passive 90 N, the saddle
        assert colour_pixels(canvas, colours[cable]) > 20, (cable, colours[cable])
    text = status_text(browser_session["page"])
    assert "converged: yes" in text and "stable: yes" in text and "certificate: passed" in text


@in_the_browser
def test_browser_a_slider_moved_in_the_page_re_solves(browser_session):
    page, server = browser_session["page"], browser_session["server"]
    before_text, before = status_text(page), shot(browser_session, "2-before-slider")
    mark = len(server.lines)
    thumb = page.locator("[role=slider]").first
    start = float(thumb.get_attribute("aria-valuenow"))
    thumb.focus()
    for _ in range(100):  # 100 steps of 0.1 mm: a1 10 mm shorter
        page.keyboard.press("ArrowLeft")
    end = float(thumb.get_attribute("aria-valuenow"))
    assert end == pytest.approx(start - 10.0, abs=0.05)
    line = server.wait_for(rf"view: input a1\.length={end:.3f}mm .*converged=yes", mark)
    assert "drawn=new" in line
    page.wait_for_function(
        "old => [...document.querySelectorAll('p')].some(p => p.innerText.includes('solve time:') "
        "&& p.innerText !== old)",
        arg=before_text,
        timeout=10_000,
    )
    page.wait_for_timeout(800)
    after_text, after = status_text(page), shot(browser_session, "3-after-slider")
    assert "converged: yes" in after_text and after_text != before_text
    solve_ms = float(re.search(r"solve time: ([\d.]+) ms", after_text).group(1))
    assert solve_ms > 0
    moved = (np.abs(after - before).sum(axis=-1) > 30).sum()
    assert moved > 50, moved  # the robot moved on screen


@in_the_browser
def test_browser_an_input_without_equilibrium_keeps_the_posture(browser_session, robot):
    page, server = browser_session["page"], browser_session["server"]
    mark = len(server.lines)
    thumb = page.locator("[role=slider]").first
    thumb.focus()
    page.keyboard.press("Home")  # the slider's low end: 200 mm shorter, no equilibrium
    line = server.wait_for(r"view: input a1\.length=.* converged=no", mark)
    assert "drawn=last-good" in line
    page.get_by_text("NO EQUILIBRIUM", exact=False).first.wait_for(timeout=10_000)
    page.wait_for_timeout(800)
    canvas = shot(browser_session, "4-no-equilibrium")
    assert canvas.std() > 5
    colours = cable_colours(robot)
    assert colour_pixels(canvas, colours["p1"]) > 20  # the last good posture, still drawn
    page.get_by_role("button", name="Reset to the file's values").click()
    server.wait_for(r"view: input .*converged=yes", mark + 1)


@in_the_browser
def test_browser_a_1_cm_plate_target_is_reached(browser_session):
    page, server = browser_session["page"], browser_session["server"]
    mark = len(server.lines)
    row = page.locator("div.mantine-Flex-root", has_text="Target (mm)").last
    x = row.locator("input").first
    x.fill("10")
    x.press("Enter")
    page.get_by_role("button", name="Go to target").click()
    line = server.wait_for(r"view: ik .*target=", mark)
    assert "target=reached" in line, line
    assert float(re.search(r"miss_mm=([\d.e-]+)", line).group(1)) <= 0.1
    page.get_by_text("ik target: reached", exact=False).first.wait_for(timeout=10_000)
    page.wait_for_timeout(800)
    shot(browser_session, "5-ik-1cm")


@in_the_browser
def test_browser_save_buttons_write_files_that_load_back(browser_session):
    page, server, out = browser_session["page"], browser_session["server"], browser_session["out"]
    mark = len(server.lines)
    page.get_by_role("button", name="Save inputs (motion CSV row)").click()
    server.wait_for(r"view: saved a row", mark)
    page.get_by_role("button", name="Save posture (topology file)").click()
    server.wait_for(r"view: saved the posture", mark)
    page.get_by_role("button", name="Screenshot (PNG)").click()
    server.wait_for(r"view: (saved a screenshot|no screenshot)", mark, timeout=30)
    assert server.find(r"view: saved a screenshot", mark), server.lines[mark:]
    saved = Robot.load(out / "paper_triangular_2stage_view.yaml")
    res = saved.solve()
    assert res.converged and res.nit <= 2
    frames = read_motion_csv(out / "paper_triangular_2stage_view_motion.csv", saved.topology)
    assert len(frames.times) == 1 and frames.converged == [True]
    png = image((out / "paper_triangular_2stage_view_1.png").read_bytes())
    assert png.std() > 5
    shutil.copy(
        out / "paper_triangular_2stage_view_1.png", browser_session["shots"] / "6-saved.png"
    )


@in_the_browser
def test_browser_ctrl_c_stops_the_server_cleanly(browser_session):
    server = browser_session["server"]
    assert server.stop() == 0
    assert server.find(r"prismgen view: stopped")


def test_ctrl_c_while_the_page_is_being_built_is_a_clean_stop(monkeypatch, tmp_path, capsys):
    """A Ctrl-C that arrives before the server loop (the page already answers while the scene
    is still being built) stops it the same way: exit 0, not 130."""
    pytest.importorskip("viser")
    from prismgen.cli.app import main
    from prismgen.view import server

    stopped = []

    def interrupted(self):  # noqa: ANN001, ANN202
        raise KeyboardInterrupt

    monkeypatch.setattr(server.ViewServer, "start", interrupted)
    monkeypatch.setattr(server.ViewServer, "stop", lambda self: stopped.append(True))
    code = main(["view", "paper_triangular_2stage", "--out-dir", str(tmp_path)])
    assert code == 0 and stopped
    assert "stopped" in capsys.readouterr().out
