"""The viser layer of `prismgen view`: draws a ViewState and wires the page to it.

    ViewServer(state, host="127.0.0.1", port=8080, out_dir=Path(".")).serve_forever()

Only drawing and wiring live here; every posture comes from the state (`ViewState.set_inputs`,
`.drag_target`, `.reset`, a Playback's frames). Slider moves and plate drags go to one worker
thread that keeps only the latest request, so a fast drag never queues stale solves. Each
solve is also logged as one line on stdout ("view: ...").
"""

from __future__ import annotations

import contextlib
import io
import math
import threading
import time
from collections.abc import Callable
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import viser

from prismgen.errors import PrismgenError
from prismgen.model.rotations import rotation_xyz
from prismgen.statics.solver import EquilibriumResult
from prismgen.view.scene import (
    GHOST_COLOUR,
    NODE_COLOUR,
    PULLEY_COLOUR,
    Drawing,
    TensionScale,
    drawing_of,
    tensions_of,
)
from prismgen.view.state import Playback, Status, ViewState

CABLE_PX = 5.0  # cable lines, screen pixels
NODE_RADIUS_M = 0.012
GHOST_OPACITY = 0.3


def _wxyz(angles: tuple[float, float, float] | list[float]) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of x-y-z Euler angles."""
    r = rotation_xyz(list(angles))
    w = math.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2.0
    if w > 1e-6:
        return np.array(
            [
                w,
                (r[2, 1] - r[1, 2]) / (4 * w),
                (r[0, 2] - r[2, 0]) / (4 * w),
                (r[1, 0] - r[0, 1]) / (4 * w),
            ]
        )
    i = int(np.argmax(np.diag(r)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(max(0.0, 1.0 + r[i, i] - r[j, j] - r[k, k])) * 2.0
    q = np.zeros(4)
    q[0] = (r[k, j] - r[j, k]) / s
    q[1 + i] = 0.25 * s
    q[1 + j] = (r[j, i] + r[i, j]) / s
    q[1 + k] = (r[k, i] + r[i, k]) / s
    return q


def status_markdown(status: Status) -> str:
    """The status panel as markdown (a warning line in bold)."""
    lines = status.lines()
    out = []
    for line in lines:
        bold = line == status.message or "NO" in line.split(":", 1)[-1][:4] or "FAILED" in line
        out.append(f"**{line}**" if bold and line else line)
    return "  \n".join(out)


class ViewServer:
    """A viser server showing `state`; Save writes into `out_dir` under `stem`."""

    def __init__(
        self,
        state: ViewState,
        host: str = "127.0.0.1",
        port: int = 8080,
        out_dir: Path | None = None,
        stem: str | None = None,
        source: str | None = None,
        playback: Playback | None = None,
        bar_radius_m: float | None = None,
        log: Callable[[str], None] | None = None,
    ):
        self.state = state
        self.host, self.port = host, port
        self.out_dir = Path(out_dir or ".")
        self.stem = stem or state.topology.name
        self.source = source
        self.playback = playback
        self.bar_radius_m = bar_radius_m
        self.log = log or (lambda line: print(line, flush=True))
        self.scale = TensionScale.around(tensions_of(state.result).values())
        self._cond = threading.Condition()
        self._pending_inputs: dict[str, float] = {}
        self._pending_target: np.ndarray | None = None
        self._pending_reset = False
        self._stopped = False
        self._shots = 0
        self.server: viser.ViserServer | None = None

    # -- start and stop -------------------------------------------------------------
    def start(self) -> int:
        """Start serving; returns the port bound."""
        with contextlib.redirect_stdout(io.StringIO()):  # viser's banner: the CLI prints its own
            self.server = viser.ViserServer(
                host=self.host, port=self.port, label="prismgen view", verbose=False
            )
        self.port = self.server.get_port()
        self.server.scene.set_up_direction("+z")
        pts = np.array([v for v in self.state.drawn.nodes.values()], dtype=float)
        centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
        size = float(max(np.ptp(pts, axis=0).max(), 0.1))
        self.server.initial_camera.look_at = tuple(centre)
        self.server.initial_camera.position = tuple(centre + size * np.array([1.1, -1.1, 0.45]))
        self._build_scene()
        self._build_gui()
        self._draw()
        self._worker = threading.Thread(target=self._work, name="prismgen-view-solver", daemon=True)
        self._worker.start()
        if self.playback is not None:
            self._player = threading.Thread(
                target=self._play, name="prismgen-view-player", daemon=True
            )
            self._player.start()
        return self.port

    def stop(self) -> None:
        with self._cond:
            self._stopped = True
            self._cond.notify_all()
        if self.server is not None:
            with contextlib.redirect_stdout(io.StringIO()):
                self.server.stop()

    def serve_forever(self) -> None:
        """Serve until Ctrl-C (KeyboardInterrupt), then stop."""
        try:
            while not self._stopped:
                time.sleep(0.2)
        except KeyboardInterrupt:
            pass
        finally:
            self.stop()

    # -- the scene ------------------------------------------------------------------
    def _build_scene(self) -> None:
        sc = self.server.scene
        sc.add_grid("/ground", width=2.0, height=2.0, cell_size=0.1, section_size=0.5, plane="xy")
        topo = self.state.topology
        self.node_handles = {}
        pulleys = set(drawing_of(topo, self.state.drawn.nodes, {}, [], self.scale).pulleys)
        for n in topo.node_names():
            colour = PULLEY_COLOUR if n in pulleys else NODE_COLOUR
            self.node_handles[n] = sc.add_icosphere(
                f"/robot/nodes/{n}", radius=NODE_RADIUS_M, color=colour, subdivisions=2
            )
        self.labels = {}
        for n in topo.node_names():
            self.labels[n] = sc.add_label(f"/labels/{n}", n, visible=False)
        for c in topo.cables:
            self.labels[f"cable.{c.name}"] = sc.add_label(
                f"/labels/cable_{c.name}", c.name, visible=False
            )
        for b in topo.bars:
            self.labels[f"bar.{b.name}"] = sc.add_label(
                f"/labels/bar_{b.name}", b.name, visible=False
            )
        self.ghost_root = sc.add_frame("/ghost", show_axes=False, visible=False)
        self.frame = None
        if self.state.plate is not None:
            self.frame = sc.add_frame("/robot/plate_frame", axes_length=0.15, axes_radius=0.006)
            self.handle = sc.add_transform_controls(
                "/ik_handle", scale=0.35, disable_rotations=True, visible=False
            )
            self.handle.on_update(self._on_drag)

    def _draw_parts(self, prefix: str, drawing: Drawing, ghost: bool) -> None:
        sc = self.server.scene
        for name, part in drawing.meshes.items():
            sc.add_mesh_simple(
                f"{prefix}/{name}",
                part.vertices,
                part.faces,
                color=GHOST_COLOUR if ghost else part.colour,
                opacity=GHOST_OPACITY if ghost else None,
                cast_shadow=not ghost,
            )
        for name, cable in drawing.cables.items():
            segs = cable.points.reshape(-1, 2, 3)
            colour = GHOST_COLOUR if ghost else cable.colour
            sc.add_line_segments(
                f"{prefix}/cables/{name}",
                segs,
                tuple(int(c) for c in colour),  # one colour: drawn as given (sRGB)
                thickness=CABLE_PX * (0.5 if ghost else 1.0),
                thickness_units="screen",
            )

    def _draw(self, frame: tuple | None = None) -> None:
        """Draw the state's posture, or a playback `frame` (nodes, tensions, slack)."""
        st = self.state
        live = frame is None
        if live:
            res: EquilibriumResult = st.drawn
            nodes, tensions, slack = res.nodes, tensions_of(res), res.slack
        else:
            nodes, tensions, slack = frame
        top = max([0.0, *[t for t in tensions.values() if np.isfinite(t)]])
        if top > self.scale.max_n:
            self.scale = TensionScale.around([top])
        drawing = drawing_of(st.topology, nodes, tensions, slack, self.scale, self.bar_radius_m)
        ghost = st.ghost if live and self.show_ghost.value else None
        with self.server.atomic():
            self._draw_parts("/robot", drawing, ghost=False)
            if ghost is not None:
                g = drawing_of(
                    st.topology, ghost.nodes, tensions_of(ghost), ghost.slack, self.scale,
                    self.bar_radius_m,
                )  # fmt: skip
                self._draw_parts("/ghost", g, ghost=True)
            self.ghost_root.visible = ghost is not None
            for n, h in self.node_handles.items():
                h.position = tuple(float(v) for v in drawing.nodes[n])
            self._place_labels(drawing)
            if self.frame is not None and live:
                pos = tuple(float(v) for v in st.drawn.plate_position(st.plate))
                ang = [float(st.drawn.coordinates.get(f"{st.plate}.phi_{c}", 0.0)) for c in "xyz"]
                self.frame.position, self.frame.wxyz = pos, _wxyz(ang)
                if st.status.action != "ik":
                    self.handle.position = pos
        self.colour_bar.content = self._colour_bar_html()

    def _place_labels(self, drawing: Drawing) -> None:
        topo = self.state.topology
        for n in topo.node_names():
            self.labels[n].position = tuple(
                float(v) for v in drawing.nodes[n] + np.array([0, 0, 0.03])
            )
        for c in topo.cables:
            pts = drawing.cables[c.name].points
            mid = pts[len(pts) // 2 - 1 : len(pts) // 2 + 1].mean(axis=0)
            label = self.labels[f"cable.{c.name}"]
            label.position = tuple(float(v) for v in mid)
            t = drawing.cables[c.name].tension_n
            label.text = f"{c.name} {t:.1f} N" + (" slack" if drawing.cables[c.name].slack else "")
        for b in topo.bars:
            a, e = b.ends
            self.labels[f"bar.{b.name}"].position = tuple(
                float(v) for v in 0.5 * (drawing.nodes[a] + drawing.nodes[e])
            )

    def _colour_bar_html(self) -> str:
        top = self.scale.max_n
        return (
            '<div style="font-size:0.8em;padding:2px 0">cable tension (N); grey: slack'
            f'<div style="height:12px;border-radius:3px;background:{self.scale.css_gradient()}"></div>'
            '<div style="display:flex;justify-content:space-between">'
            f"<span>0</span><span>{top / 2:.0f}</span><span>{top:.0f}</span></div></div>"
        )

    # -- the panel ------------------------------------------------------------------
    def _build_gui(self) -> None:
        gui = self.server.gui
        st = self.state
        gui.add_markdown(f"**{st.topology.name}** ({st.robot.actuation} actuation)")
        self.status_md = gui.add_markdown(status_markdown(st.status))
        self.colour_bar = gui.add_html(self._colour_bar_html())
        self.sliders = {}
        with gui.add_folder("Inputs"):
            for name, s in st.sliders.items():
                handle = gui.add_slider(
                    s.label,
                    min=round(s.shown(s.low), 3),
                    max=round(s.shown(s.high), 3),
                    step=round(s.shown(s.step), 6),
                    initial_value=round(s.shown(st.inputs[name]), 3),
                    marks=((round(s.shown(s.file_value), 3), "file"),),
                    hint=f"{name}: {s.quantity}, the file's value marked",
                )
                handle.on_update(self._slider_callback(name))
                self.sliders[name] = handle
            gui.add_button("Reset to the file's values").on_click(self._on_reset)
        if st.plate is not None and st.topology.has_friction:
            with gui.add_folder("Inverse kinematics"):
                gui.add_markdown(
                    "off: friction at the pulleys (the inverse solver is frictionless); move "
                    "the sliders, each re-solve carries the contacts' state"
                )
        elif st.plate is not None:
            with gui.add_folder("Inverse kinematics"):
                self.ik_on = gui.add_checkbox(
                    "Drag the top plate", False, hint="a handle on the plate"
                )
                self.ik_on.on_update(self._on_ik_toggle)
                pos = st.plate_position()
                self.ik_target = gui.add_vector3(
                    "Target (mm)", tuple(round(1000 * float(v), 3) for v in pos), step=0.1
                )
                gui.add_button("Go to target").on_click(self._on_go)
        with gui.add_folder("Show"):
            self.show_labels = gui.add_checkbox("Labels", False)
            self.show_labels.on_update(self._on_labels)
            self.show_ghost = gui.add_checkbox("Last good posture beside a failed one", True)
            self.show_ghost.on_update(lambda _: self._draw())
        if self.playback is not None:
            pb = self.playback
            with gui.add_folder("Playback"):
                gui.add_markdown(pb.source)
                end = max(pb.times[-1], 1e-3)
                self.play_time = gui.add_slider(
                    "time (s)",
                    min=float(pb.times[0]),
                    max=float(end),
                    step=min(0.01, end / 100),
                    initial_value=float(pb.times[0]),
                )
                self.play_time.on_update(self._on_play_time)
                self.playing = gui.add_checkbox("Play", False)
                gui.add_button("Back to the live robot").on_click(lambda _: self._request_live())
        with gui.add_folder("Save"):
            gui.add_button("Save inputs (motion CSV row)").on_click(self._on_save_row)
            gui.add_button("Save posture (topology file)").on_click(self._on_save_topology)
            gui.add_button("Screenshot (PNG)").on_click(self._on_screenshot)
            self.saved_md = gui.add_markdown(f"writes into {self.out_dir.resolve()}")

    def _slider_callback(self, name: str):
        def cb(event) -> None:
            if event.client_id is None:  # set by the server (ik, reset): no solve
                return
            s = self.state.sliders[name]
            self._request(inputs={name: s.from_shown(event.target.value)})

        return cb

    def _on_reset(self, _event) -> None:
        self._request(reset=True)

    def _on_ik_toggle(self, _event) -> None:
        self.handle.visible = self.ik_on.value

    def _on_drag(self, handle) -> None:
        self._request(target=np.asarray(handle.position, dtype=float))

    def _on_go(self, _event) -> None:
        self._request(target=np.asarray(self.ik_target.value, dtype=float) / 1000.0)

    def _on_labels(self, _event) -> None:
        for h in self.labels.values():
            h.visible = self.show_labels.value

    def _on_play_time(self, event) -> None:
        if self.playback is None:
            return
        k = self.playback.index_at(self.play_time.value)
        pb = self.playback
        slack = [c for c, t in pb.tensions[k].items() if t <= 0.0]
        self._draw((pb.nodes[k], pb.tensions[k], slack))
        self.status_md.content = status_markdown(self.state.show_frame(pb, k))

    def _request_live(self) -> None:
        self.playing.value = False
        self._draw()
        self.status_md.content = status_markdown(self.state.status)

    def _play(self) -> None:
        pb = self.playback
        while not self._stopped:
            time.sleep(0.05)
            if not self.playing.value:
                continue
            t = self.play_time.value + 0.05
            if t > pb.times[-1]:
                t = pb.times[0]
            self.play_time.value = t  # calls _on_play_time

    def _saved(self, text: str) -> None:
        self.saved_md.content = text
        self.log(f"view: {text}")

    def _on_save_row(self, _event) -> None:
        try:
            path = self.state.save_motion_row(self.out_dir / f"{self.stem}_view_motion.csv")
            self._saved(f"saved a row to {path}")
        except PrismgenError as exc:
            self._saved(f"not saved: {exc}")

    def _on_save_topology(self, _event) -> None:
        try:
            path = self.state.save_topology(self.out_dir / f"{self.stem}_view.yaml", self.source)
            self._saved(f"saved the posture to {path}")
        except PrismgenError as exc:
            self._saved(f"not saved: {exc}")

    def _on_screenshot(self, event) -> None:
        client = event.client
        if client is None:
            return
        self._shots += 1
        path = self.out_dir / f"{self.stem}_view_{self._shots}.png"
        try:
            image = client.get_render(height=720, width=1280, transport_format="png", timeout=10.0)
            iio.imwrite(path, image)
            self._saved(f"saved a screenshot to {path}")
        except Exception as exc:  # the browser did not send a frame, or the file
            self._saved(f"no screenshot: {type(exc).__name__}: {exc}")

    # -- the solver thread ----------------------------------------------------------
    def _request(self, inputs=None, target=None, reset: bool = False) -> None:
        with self._cond:
            if inputs:
                self._pending_inputs.update(inputs)
                self._pending_target = None
            if target is not None:
                self._pending_target = target
                self._pending_inputs.clear()
            if reset:
                self._pending_reset = True
                self._pending_inputs.clear()
                self._pending_target = None
            self._cond.notify()

    def _work(self) -> None:
        while True:
            with self._cond:
                while not (
                    self._stopped
                    or self._pending_inputs
                    or self._pending_reset
                    or self._pending_target is not None
                ):
                    self._cond.wait()
                if self._stopped:
                    return
                inputs, target, reset = (
                    self._pending_inputs,
                    self._pending_target,
                    self._pending_reset,
                )
                self._pending_inputs, self._pending_target, self._pending_reset = {}, None, False
            try:
                if reset:
                    self.state.reset()
                elif target is not None:
                    self.state.drag_target(target)
                else:
                    self.state.set_inputs(inputs)
            except PrismgenError as exc:
                self.status_md.content = status_markdown(self.state.status)
                self.log(f"view: refused: {exc}")
                continue
            except Exception as exc:  # a bug: keep serving, say so
                self.log(f"view: internal error: {type(exc).__name__}: {exc}")
                continue
            self._show()

    def _show(self) -> None:
        st = self.state
        for name, handle in self.sliders.items():
            s = st.sliders[name]
            handle.value = round(s.shown(st.inputs[name]), 3)
        if st.status.target is not None and st.status.reached:
            self.ik_target.value = tuple(round(1000 * v, 3) for v in st.status.target)
        self._draw()
        self.status_md.content = status_markdown(st.status)
        s = st.status
        inputs = " ".join(
            f"{n}={st.sliders[n].shown(v):.3f}{st.sliders[n].unit}" for n, v in st.inputs.items()
        )
        extra = ""
        if s.target is not None:
            extra = f" target={'reached' if s.reached else 'NOT reached'}" + (
                "" if s.miss_m is None else f" miss_mm={1000 * s.miss_m:.5f}"
            )
        if s.contacts:  # friction at the pulleys: how many contacts slip
            slipping = sum(mode != "stick" for cs in s.contacts.values() for _, mode in cs)
            extra += f" slipping={slipping}"
        self.log(
            f"view: {s.action} {inputs} converged={'yes' if s.converged else 'no'} "
            f"stable={s.stable} drawn={'new' if st.drawn is st.result else 'last-good'}"
            f"{extra} solve_ms={s.solve_ms:.2f}"
        )
