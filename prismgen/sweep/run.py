"""Design sweeps: many family members, each form-found, generated, checked and mapped.

A spec (YAML) names a family, a grid of its parameters and an optional workspace grid:

    family: prism
    pattern: paper
    grid: {sides: [3, 4], stages: [1, 2], bar_length: [0.9, 1.0], stiffness: [1800, 3600]}
    workspace: {servo_range_m: 0.004, steps: 5}

Per design (`evaluate_design`, a pure function of the design and the options, so that it
gives the same row wherever it runs):

1. the family member, its spring stiffness set, form-found (prismgen.formfind.families.settle);
2. its generated module, cached by structure (prismgen.symbolic.modcache: designs that differ only
   in numbers the generated code takes as inputs share one module);
3. the runtime's solve from the form-found posture, under the robot's actuation (the rig's
   for tension-controlled designs, as prismgen.formfind.finder), with its stability margin (the
   smallest reduced-Hessian eigenvalue) and the bars' clearance at their diameter;
4. the stiffness of the top point (the top plate's centre of mass, else the centroid of
   the top bars' tips) against a force there: vertical, and the softest lateral direction;
5. the workspace: the top point over a grid of servo positions (every actuated cable's
   held length, or rest length, offset over servo_range_m in `steps` levels; a
   deterministic sample of max_points when the full grid is larger), each reached by
   continuation along the straight servo path from the equilibrium (WORKSPACE_STEPS
   batched steps), counting the points that are converged, stable and where no held
   cable pushes;
6. with friction at the pulleys (a `mu` of the grid above 0, applied as `--friction MU`:
   every contact, capstan): the friction band of the top point's height at the design's
   inputs (prismgen.statics.band.band_extreme, from the frictionless equilibrium). Steps
   3-5 are the frictionless design's, whatever its mu (the batched solver is frictionless;
   the row's friction_note says so).

`run_sweep` writes one JSON per design into DIR/designs/ as it finishes (so a sweep is
resumable: designs done with the same options are skipped), then DIR/designs.csv in grid
order, DIR/pareto.png and DIR/sweep.json. A design that fails is recorded with its reason
and never stops the sweep. Work runs in local processes, or on a Dask cluster
(`scheduler=ADDRESS`); generated code reaches workers by content: each worker keys its
own cache by the design's structure, and a module the client already has is shipped with
the task.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import csv
import dataclasses
import hashlib
import ipaddress
import itertools
import json
import math
import multiprocessing
import os
import socket
import stat
import sys
import threading
import time
from collections.abc import Callable, Iterator
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError
from scipy.spatial import ConvexHull, QhullError

import prismgen
from prismgen.api import Robot
from prismgen.errors import (
    EXIT_BAD_INPUT,
    EXIT_NOT_CONVERGED,
    EXIT_OK,
    PrismgenError,
    SchemaError,
    SolverInputError,
)
from prismgen.formfind import finder as formfind
from prismgen.formfind.families import settle
from prismgen.model import families, schema
from prismgen.model.friction import MU_MAX
from prismgen.model.schema import STRICT
from prismgen.safeio import OutputPathError, atomic_write_text, check_output_path, output_folder
from prismgen.statics.clearance import clearance
from prismgen.statics.stability import module_stability_batch
from prismgen.symbolic import modcache
from prismgen.symbolic.spec import layout_of

try:  # the folder lock (POSIX); without it a sweep runs unlocked
    import fcntl
except ImportError:  # pragma: no cover - not POSIX
    fcntl = None  # type: ignore[assignment]

SPEC_VERSION = 1
# the columns of designs.csv, in order (the grid parameters come right after design_id)
GRID_KEYS = ("pattern", "sides", "stages", "bar_length", "radius", "stiffness", "mu")
RESULT_KEYS = (
    "status",
    "reason",
    "converged",
    "stable",
    "min_eigenvalue",
    "min_clearance_m",
    "min_bar_wire_m",
    "bar_collisions",
    "actuation",
    "top_point",
    "top_z_m",
    "stiffness_z_n_per_m",
    "stiffness_lateral_n_per_m",
    "workspace_points",
    "workspace_samples",
    "workspace_converged",
    "workspace_volume_m3",
    "workspace_span_m",
    "friction_contacts",
    "friction_band_z_min_m",
    "friction_band_z_max_m",
    "friction_note",
    "n_unknowns",
    "pareto",
)
CSV_COLUMNS = ("design_id", *GRID_KEYS, *RESULT_KEYS)
# the columns friction added: a designs.csv of a sweep before them has the others, in order
FRICTION_COLUMNS = (
    "mu", "friction_contacts", "friction_band_z_min_m", "friction_band_z_max_m", "friction_note",
)  # fmt: skip
PRE_FRICTION_COLUMNS = tuple(c for c in CSV_COLUMNS if c not in FRICTION_COLUMNS)
# what a row with friction says of its metrics (designs.csv's friction_note)
FRICTION_NOTE = (
    "only friction_band_* use friction (the top point's height over the equilibria it allows "
    "at the design's inputs); stable, stiffness and workspace are the frictionless design's"
)
FLOAT_DIGITS = 10  # significant digits in designs.csv (rows agree across machines)
WORKSPACE_STEPS = 4  # continuation steps from the equilibrium to each servo grid point


class SweepSpecError(SchemaError):
    exit_code = EXIT_BAD_INPUT


Sides = Annotated[int, Field(ge=3, le=12)]
Stages = Annotated[int, Field(ge=1, le=6)]
Length = Annotated[float, Field(gt=0.0, le=20.0)]
Stiffness = Annotated[float, Field(gt=0.0, le=1e7)]
Pattern = Literal["paper", "snelson"]
Mu = Annotated[float, Field(ge=0.0, le=MU_MAX)]


class GridSpec(BaseModel):
    """Each key a list of values; the designs are every combination."""

    model_config = STRICT
    sides: list[Sides] = Field(min_length=1)
    stages: list[Stages] = Field(min_length=1)
    bar_length: list[Length] = Field(default=[1.0], min_length=1)  # m
    radius: list[Length] | None = Field(default=None, min_length=1)  # m; family default
    stiffness: list[Stiffness] | None = Field(default=None, min_length=1)  # N/m
    pattern: list[Pattern] | None = Field(default=None, min_length=1)
    # friction at every pulley contact (capstan), as --friction MU; default frictionless
    mu: list[Mu] | None = Field(default=None, min_length=1)


class WorkspaceSpec(BaseModel):
    model_config = STRICT
    servo_range_m: Annotated[float, Field(gt=0.0, le=0.5)]
    steps: Annotated[int, Field(ge=2, le=101)] = 5
    max_points: Annotated[int, Field(ge=1, le=1_000_000)] = 4096


class SweepSpec(BaseModel):
    model_config = STRICT
    family: Literal["prism"]
    pattern: Pattern = "paper"
    grid: GridSpec
    workspace: WorkspaceSpec | None = None
    actuation: Literal["file", "tension", "rig"] = "file"


def load_spec(path: str | os.PathLike[str]) -> SweepSpec:
    """Read and validate a sweep spec; errors name the file, line and key."""
    spec, _doc = schema.load_model(SweepSpec, path, what="sweep spec", error=SweepSpecError)
    return spec


# ---------------------------------------------------------------------------------- designs
def _num(v: float) -> str:
    """The shortest text that reads back as exactly v (repr), without a trailing ".0":
    two distinct values never share an id (1.0 -> "1", 0.2598076211353316 as it is)."""
    text = repr(float(v))
    return text[:-2] if text.endswith(".0") else text


def design_id(d: dict) -> str:
    """The design's name (its JSON file's stem): the grid values at full precision (a mu
    of 0, frictionless, adds nothing: the design of a sweep without mu)."""
    mu = float(d.get("mu", 0.0))
    return (
        f"{d['pattern']}_p{d['sides']}_l{d['stages']}_b{_num(d['bar_length'])}"
        f"_r{_num(d['radius'])}_k{_num(d['stiffness'])}" + (f"_mu{_num(mu)}" if mu else "")
    )


def designs(spec: SweepSpec) -> list[dict]:
    """Every combination of the grid, in a fixed order (pattern, sides, stages, bar length,
    radius, stiffness, mu), each with its design_id. No radius given: each bar length's
    `families.default_radius`; no mu: 0 (frictionless)."""
    g = spec.grid
    radius = g.radius or [None]
    stiffness = g.stiffness or [families.SPRING_STIFFNESS_N_PER_M]
    out, seen = [], set()
    for combo in itertools.product(
        g.pattern or [spec.pattern], g.sides, g.stages, g.bar_length, radius, stiffness,
        g.mu or [0.0],
    ):  # fmt: skip
        d = dict(zip(GRID_KEYS, combo))
        if d["radius"] is None:
            d["radius"] = families.default_radius(d["bar_length"])
        d["design_id"] = design_id(d)
        if d["design_id"] not in seen:  # a value listed twice is one design
            seen.add(d["design_id"])
            out.append(d)
    return out


def check_geometry(spec: SweepSpec, spec_path: str | os.PathLike[str]) -> None:
    """Every design of the grid can be built (its family member's geometry: a radius too
    large for its bar, say), else SweepSpecError naming the design: bad input (exit 2)
    before anything runs, not a failed design."""
    for d in designs(spec):
        try:
            build_topology(d)
        except PrismgenError as exc:
            raise SweepSpecError(
                f"design {d['design_id']} (bar_length {d['bar_length']:g} m, radius "
                f"{d['radius']:g} m, sides {d['sides']}, stages {d['stages']}): {exc}",
                path=os.fspath(spec_path),
                field="grid",
            ) from None


def options_of(spec: SweepSpec) -> dict:
    """What, besides the design, decides a row (a stored row is reused only if it matches)."""
    return {
        "spec_version": SPEC_VERSION,
        "prismgen": prismgen.__version__,
        "family": spec.family,
        "actuation": spec.actuation,
        "workspace": spec.workspace.model_dump() if spec.workspace else None,
    }


def options_hash(options: dict) -> str:
    return hashlib.sha256(json.dumps(options, sort_keys=True).encode()).hexdigest()[:16]


# ------------------------------------------------------------------------- stored rows
MAX_ROW_BYTES = 1_000_000  # a design's JSON is a few kB; anything larger is not one
GRID_RTOL = 1e-12  # a stored row's grid values must equal the design's to this (relative)
Count = Annotated[int, Field(ge=0)]
Number = float | None  # JSON null for "not computed"; NaN and infinities are results


class StoredRow(BaseModel):
    """DIR/designs/<design_id>.json as run_sweep writes it; a file that does not validate
    is not reused (strict: a number given as text, an unknown key, a wrong status)."""

    model_config = ConfigDict(strict=True, extra="forbid", allow_inf_nan=True)
    design_id: str = Field(min_length=1, max_length=300)
    pattern: Pattern
    sides: Sides
    stages: Stages
    bar_length: Length
    radius: Length
    stiffness: Stiffness
    mu: Mu = 0.0  # (a record written before friction has none: frictionless)
    status: Literal["ok", "failed"]
    reason: Annotated[str, Field(max_length=100_000)]
    options_hash: str
    row_hash: str
    seconds: dict[str, float]
    converged: bool | None = None
    stable: bool | None = None
    actuation: Annotated[str, Field(max_length=200)] | None = None
    top_point: Annotated[str, Field(max_length=2_000)] | None = None
    workspace_note: Annotated[str, Field(max_length=2_000)] | None = None
    friction_note: Annotated[str, Field(max_length=2_000)] | None = None
    friction_band_z_min_m: Number = None
    friction_band_z_max_m: Number = None
    friction_contacts: Count | None = None
    min_eigenvalue: Number = None
    min_clearance_m: Number = None
    min_bar_wire_m: Number = None
    top_z_m: Number = None
    stiffness_z_n_per_m: Number = None
    stiffness_lateral_n_per_m: Number = None
    workspace_volume_m3: Number = None
    workspace_span_m: Number = None
    bar_collisions: Count | None = None
    workspace_points: Count | None = None
    workspace_samples: Count | None = None
    workspace_converged: Count | None = None
    workspace_servos: Count | None = None
    n_unknowns: Count | None = None


def row_hash(row: dict) -> str:
    """A content hash of everything in a stored row but the hash itself (and the Pareto
    mark, which depends on the other rows): a resume recomputes it, so a row edited by
    hand, or damaged, is evaluated again. Not a signature: it detects accidents."""
    body = {k: v for k, v in row.items() if k not in ("row_hash", "pareto")}
    text = json.dumps(body, sort_keys=True, default=_json_default, allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def _kind(value: object) -> str:
    return {type(None): "null", list: "a list", str: "a string", bool: "a boolean"}.get(
        type(value), "a number" if isinstance(value, (int, float)) else type(value).__name__
    )


def read_stored_row(path: Path, d: dict) -> tuple[dict | None, str | None]:
    """(the row stored at path for design d, None) if it is a valid record of d; (None,
    why) if the file is there but is not one; (None, None) if there is no file. Never
    blocks (a FIFO or a device is not opened) and never raises."""
    try:
        st = path.lstat()
    except FileNotFoundError:
        return None, None
    except OSError as exc:
        return None, f"cannot inspect it ({exc.strerror})"
    if stat.S_ISLNK(st.st_mode):
        return None, "it is a symbolic link, not a design record"
    if not stat.S_ISREG(st.st_mode):
        return None, "it is not a regular file (a folder, FIFO, socket or device)"
    if st.st_size > MAX_ROW_BYTES:
        return None, f"it has {st.st_size} bytes, more than a design record's {MAX_ROW_BYTES}"
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOFOLLOW", 0))
        try:
            if not stat.S_ISREG(os.fstat(fd).st_mode):  # replaced since the lstat
                return None, "it is not a regular file"
            with os.fdopen(fd, "rb", closefd=False) as fh:
                data = fh.read(MAX_ROW_BYTES + 1)
        finally:
            os.close(fd)
        obj = json.loads(data.decode("utf-8"))
    except OSError as exc:
        return None, f"cannot read it ({exc.strerror})"
    except UnicodeDecodeError:
        return None, "it is not UTF-8 text"
    except RecursionError:
        return None, "its JSON is nested too deeply"
    except ValueError as exc:
        return None, f"it is not valid JSON ({' '.join(str(exc).split())[:120]})"
    if not isinstance(obj, dict):
        return None, f"it holds {_kind(obj)}, not a design record"
    try:
        rec = StoredRow.model_validate(obj)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(x) for x in err["loc"]) or "(record)"
        more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        return None, f"[{loc}] {' '.join(err['msg'].split())[:120]}{more}"
    if rec.design_id != d["design_id"]:
        return None, f"it is the record of design {rec.design_id[:120]!r}"
    for k in GRID_KEYS:
        mine, theirs = d.get(k, 0.0) if k == "mu" else d[k], getattr(rec, k)
        if isinstance(mine, str) or k in ("sides", "stages"):
            same = mine == theirs
        else:
            same = abs(float(theirs) - float(mine)) <= GRID_RTOL * abs(float(mine))
        if not same:
            return None, f"its {k} is {theirs!r}, the design's is {mine!r}"
    if obj["row_hash"] != row_hash(obj):
        return None, "its content hash does not match its contents (edited or damaged)"
    obj.setdefault("mu", 0.0)  # a record from before friction: frictionless
    return obj, None


# ---------------------------------------------------------------------------- one design
def build_topology(d: dict):  # noqa: ANN201
    """The family member of design d with its spring stiffness, before form-finding.
    `stiffness` is the family's base spring stiffness (N/m): the paper pattern's passives;
    the snelson pattern's springs, which the family scales by the number of stages."""
    top = families.prism(
        d["sides"],
        d["stages"],
        d["pattern"],
        bar_length_m=d["bar_length"],
        radius_m=d["radius"],
    )
    factor = float(d["stiffness"]) / families.SPRING_STIFFNESS_N_PER_M
    cables = tuple(
        c.with_value("stiffness", c.stiffness_n_per_m * factor) if c.stiffness_n_per_m else c
        for c in top.cables
    )
    return dataclasses.replace(top, cables=cables)


def _top_point(robot, topology) -> tuple[str, list[int]]:  # noqa: ANN001
    """(label, indices into the module's POINT_NAMES) of the point whose workspace and
    stiffness are reported: the top plate's centre of mass, else the top bars' tips."""
    mod = robot.module
    points = list(mod.POINT_NAMES)
    if mod.PLATE_NAMES:
        plate = robot.top_plate()
        return f"{plate}.com", [points.index(f"{plate}.com")]
    top = max(b.stage for b in topology.bars)
    tips = [b.ends[1] for b in topology.bars if b.stage == top]
    return "centroid of " + "+".join(tips), [points.index(n) for n in tips]


def _point_jacobian(mod, q: np.ndarray, idx: list[int]) -> tuple[np.ndarray, np.ndarray]:  # noqa: ANN001
    """Position (3,) and Jacobian (3, NQ) of the mean of the points idx."""
    n, j, _h = mod.kinematics(q)
    return n[idx].mean(axis=0), j[idx].mean(axis=0)


def _points_batch(mod, q: np.ndarray, idx: list[int]) -> np.ndarray:  # noqa: ANN001
    pts = mod._positions_batch(np.ascontiguousarray(q).T).T.reshape(q.shape[0], mod.NP, 3)
    return pts[:, idx].mean(axis=1)


def _stiffness(mod, x: np.ndarray, p: np.ndarray, jc: np.ndarray) -> tuple[float, float]:  # noqa: ANN001
    """(vertical, softest lateral) stiffness in N/m of the top point. The residual's force
    rows are minus the generalized forces, so a force f there enters as r(x) - Jc^T f = 0
    and the compliance is C = Jc [J^-1]_qq Jc^T (positive definite when stable); jc is the
    top point's Jacobian (3, NQ)."""
    jac = mod.residual_D_unknowns(x, p)
    rhs = np.zeros((mod.NX, 3))
    rhs[: mod.NQ] = jc.T
    try:
        dx = np.linalg.solve(jac, rhs)
    except np.linalg.LinAlgError:
        return math.nan, math.nan
    comp = jc @ dx[: mod.NQ]
    comp = 0.5 * (comp + comp.T)
    kz = 1.0 / comp[2, 2] if comp[2, 2] != 0 else math.inf
    lat = np.linalg.eigvalsh(comp[:2, :2])
    klat = 1.0 / lat[-1] if lat[-1] != 0 else math.inf
    return float(kz), float(klat)


def _servo_inputs(robot, topology, overrides: dict) -> list[str]:  # noqa: ANN001
    """The input names a servo sets: held lengths under the rig actuation, else the file's
    inputs that are lengths or rest lengths."""
    out = []
    for item in topology.inputs:
        cable, _, quantity = item.rpartition(".")
        law = overrides.get(f"{cable}.law", topology.cable(cable).law)
        if law == "length":
            out.append(f"{cable}.length")
        elif quantity in ("length", "rest_length"):
            out.append(item)
    return out


def _servo_grid(n: int, steps: int, span: float, max_points: int, seed: str) -> np.ndarray:
    """Offsets (m), shape (points, n): the full grid of `steps` levels over [-span/2, span/2]
    when it has at most max_points points, else max_points of its points drawn without
    replacement by a generator seeded from `seed` (the same on every machine)."""
    levels = np.linspace(-span / 2, span / 2, steps)
    total = steps**n
    if total <= max_points:
        idx = np.arange(total)
    else:
        rng = np.random.default_rng(int(hashlib.sha256(seed.encode()).hexdigest()[:16], 16))
        if total < 2**62:
            idx = np.sort(rng.choice(total, size=max_points, replace=False))
        else:  # astronomically many: independent draws per axis (duplicates are rare)
            return levels[rng.integers(0, steps, size=(max_points, n))]
    digits = np.empty((idx.size, n), dtype=np.int64)
    rest = idx.copy()
    for k in range(n - 1, -1, -1):
        digits[:, k] = rest % steps
        rest //= steps
    return levels[digits]


def _hull(points: np.ndarray) -> tuple[float, float]:
    """(convex-hull volume in m^3, bounding-box diagonal in m) of reached points."""
    if points.shape[0] == 0:
        return 0.0, 0.0
    span = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
    if points.shape[0] < 4:
        return 0.0, span
    try:
        return float(ConvexHull(points).volume), span
    except (QhullError, ValueError):  # flat or degenerate: no volume
        return 0.0, span


def _workspace(robot, topology, base, ws: dict, idx, seed: str) -> dict:  # noqa: ANN001
    mod = robot.module
    servos = _servo_inputs(robot, topology, {})  # (its laws are the actuation's already)
    out = {"workspace_points": 0, "workspace_samples": 0, "workspace_converged": 0}
    out.update(workspace_volume_m3=0.0, workspace_span_m=0.0, workspace_servos=len(servos))
    if not servos:
        out["workspace_note"] = "no servo inputs"
        return out
    offsets = _servo_grid(
        len(servos), ws["steps"], ws["servo_range_m"], ws["max_points"], seed=seed
    )
    cols = [mod.INPUT_NAMES.index(s) for s in servos]
    p_batch = np.tile(base.p, (offsets.shape[0], 1))
    # continuation along the straight servo path from the equilibrium, each step from the
    # last: the points stay on its branch (a point whose step fails is not reached)
    x = np.tile(base.x, (offsets.shape[0], 1))
    conv = np.ones(offsets.shape[0], dtype=bool)
    for k in range(1, WORKSPACE_STEPS + 1):
        p_batch[:, cols] = base.p[cols] + (k / WORKSPACE_STEPS) * offsets
        rows = np.flatnonzero(conv)
        if not rows.size:
            break
        _phase(
            seed, f"workspace: {rows.size} of {offsets.shape[0]} points, step {k}/{WORKSPACE_STEPS}"
        )
        xk, ck, _norm = robot.solve_batch(p_batch[rows], x[rows])
        x[rows] = xk
        conv[rows] = ck
    stable = np.zeros(conv.shape, dtype=bool)
    if conv.any():
        _phase(seed, f"workspace: stability of {int(conv.sum())} points")
        stable[conv], _ = module_stability_batch(mod, x[conv], p_batch[conv])
    t = x[:, mod.NQ + mod.NB :]
    pushing = np.any(layout_of(mod).holds_length(p_batch) & (t < -1e-6), axis=1)
    reached = conv & stable & ~pushing
    pts = _points_batch(mod, x[reached][:, : mod.NQ], idx) if reached.any() else np.zeros((0, 3))
    vol, span = _hull(pts)
    out.update(
        workspace_points=int(reached.sum()),
        workspace_samples=int(offsets.shape[0]),
        workspace_converged=int(conv.sum()),
        workspace_volume_m3=vol,
        workspace_span_m=span,
    )
    return out


def evaluate_design(d: dict, options: dict, backend: str = "numpy", module_text=None) -> dict:  # noqa: ANN001, C901
    """One design's row (see the module's docstring). Never raises: a failure is a row with
    status "failed" and its reason."""
    row: dict[str, Any] = {k: d[k] for k in ("design_id", *GRID_KEYS) if k != "mu"}
    row.update(mu=float(d.get("mu", 0.0)), status="ok", reason="")
    row["options_hash"] = options_hash(options)
    times: dict[str, float] = {}
    start = time.perf_counter()
    try:
        _evaluate(d, options, backend, module_text, row, times)
    except PrismgenError as exc:
        row.update(status="failed", reason=" ".join(str(exc).split()))
    except Exception as exc:  # a bug, or a design the code cannot handle: recorded, not fatal
        row.update(status="failed", reason=f"{type(exc).__name__}: {' '.join(str(exc).split())}")
    times["total_s"] = time.perf_counter() - start
    row["seconds"] = times
    return row


def _evaluate(d, options, backend, module_text, row, times) -> None:  # noqa: ANN001
    t = time.perf_counter()
    _phase(d["design_id"], "form-finding")
    top = build_topology(d)
    ff = settle(top, d["sides"], d["stages"], d["pattern"], d["bar_length"], d["radius"])
    times["formfind_s"] = time.perf_counter() - t
    topology = ff.topology
    if not ff.converged:
        row.update(converged=False, reason=f"form-finding found no equilibrium: {ff.reason}")
        return
    t = time.perf_counter()
    if module_text is not None:
        modcache.install(topology, module_text)
    _phase(d["design_id"], "generating its code (cached by structure)")
    module, generated = modcache.load(topology)
    times["generate_s"] = time.perf_counter() - t if generated else 0.0
    row["n_unknowns"] = int(module.NX)

    t = time.perf_counter()
    _phase(d["design_id"], "solving under its actuation")
    act = formfind.resolve_actuation(topology, options["actuation"])
    row["actuation"] = act
    try:  # the design under its actuation (held values from its own equilibrium)
        robot = Robot(topology, module, backend=backend, actuation=options["actuation"])
    except SolverInputError as exc:
        row["converged"] = False
        row["reason"] = f"the runtime's solve did not converge: {exc}"
        times["check_s"] = time.perf_counter() - t
        return
    base = robot.solve()
    converged = bool(base.converged)
    row["converged"] = converged
    if not converged:
        row["reason"] = f"the runtime's solve did not converge: {base.reason}"
        times["check_s"] = time.perf_counter() - t
        return
    st = base.stability
    row["stable"] = bool(st.stable) if st is not None else None
    row["min_eigenvalue"] = float(st.min_eigenvalue) if st is not None else math.nan
    report = clearance(topology, base.nodes)
    row["min_clearance_m"] = _or_nan(report.get("min_bar_bar_m"))
    row["min_bar_wire_m"] = _or_nan(report.get("min_bar_wire_m"))
    row["bar_collisions"] = len(formfind.bar_collisions_of(report))
    label, idx = _top_point(robot, topology)
    row["top_point"] = label
    c, jc = _point_jacobian(robot.module, base.x[: robot.module.NQ], idx)
    row["top_z_m"] = float(c[2])
    if st is not None and st.dof == 0:  # held lengths and bars fix every coordinate: rigid
        kz = klat = math.inf
    else:
        kz, klat = _stiffness(robot.module, base.x, base.p, jc)
    row["stiffness_z_n_per_m"], row["stiffness_lateral_n_per_m"] = kz, klat
    if base.slack:
        row["reason"] = f"slack at the equilibrium: {', '.join(base.slack)}"
    times["check_s"] = time.perf_counter() - t
    if options.get("workspace"):
        t = time.perf_counter()
        row.update(
            _workspace(robot, robot.topology, base, options["workspace"], idx, d["design_id"])
        )
        times["workspace_s"] = time.perf_counter() - t
    if row["mu"] > 0:
        t = time.perf_counter()
        _phase(d["design_id"], f"the friction band at mu {row['mu']:g}")
        row.update(_friction_band(robot, base, idx, row["mu"]))
        times["friction_s"] = time.perf_counter() - t


def _friction_band(robot, base, idx: list[int], mu: float) -> dict:  # noqa: ANN001
    """The friction band of the top point's height at the design's inputs (mu at every
    contact, as --friction MU): its extremes over the equilibria friction allows, from the
    frictionless equilibrium `base` (band.band_extreme, re-checked by the certificate)."""
    import prismgen.statics.band as band  # noqa: PLC0415 - scipy.optimize, only with friction

    topo = robot.effective_topology({"friction": mu})
    plan = robot.system.friction_plan(topo)
    out: dict[str, Any] = {"friction_contacts": plan.n_contacts}
    if not plan:
        out["friction_note"] = "no pulley contacts: mu changes nothing"
        out["friction_band_z_min_m"] = out["friction_band_z_max_m"] = float(
            _points_batch(robot.module, base.x[None, : robot.module.NQ], idx)[0, 2]
        )
        return out
    mod = robot.module

    def height(q: np.ndarray) -> float:
        return float(_points_batch(mod, q[None, :], idx)[0, 2])

    lo = band.band_extreme(robot.system, plan, base.p, lambda q: 1e3 * height(q), base.x)
    hi = band.band_extreme(robot.system, plan, base.p, lambda q: -1e3 * height(q), base.x)
    note = FRICTION_NOTE
    failed = [f"{k}: {bp.reason}" for k, bp in (("min", lo), ("max", hi)) if not bp.converged]
    if failed:
        note = "friction band NOT found (" + "; ".join(failed) + "); " + note
    out["friction_band_z_min_m"] = height(lo.x[: mod.NQ]) if lo.converged else math.nan
    out["friction_band_z_max_m"] = height(hi.x[: mod.NQ]) if hi.converged else math.nan
    out["friction_note"] = note
    return out


def _or_nan(v) -> float:  # noqa: ANN001
    return math.nan if v is None else float(v)


def _task(payload: tuple) -> dict:
    """What a worker runs (a local process or a Dask worker): one design."""
    d, options, backend, module_text = payload
    return evaluate_design(d, options, backend, module_text)


# -------------------------------------------------------------------------------- output
def _fmt(v) -> str:  # noqa: ANN001
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return format(v, f".{FLOAT_DIGITS}g")
    return str(v)


def pareto_front(rows: list[dict]) -> set[str]:
    """design_ids on the front of workspace volume against vertical stiffness (both larger
    is better), among converged, stable designs with a workspace."""
    cand = [
        r
        for r in rows
        if r.get("status") == "ok"
        and r.get("converged")
        and r.get("stable")
        and (r.get("workspace_points") or 0) > 0
        and math.isfinite(r.get("stiffness_z_n_per_m", math.nan))
    ]
    front = set()
    for r in cand:
        a, b = r["workspace_volume_m3"], r["stiffness_z_n_per_m"]
        dominated = any(
            (o["workspace_volume_m3"] >= a and o["stiffness_z_n_per_m"] >= b)
            and (o["workspace_volume_m3"] > a or o["stiffness_z_n_per_m"] > b)
            for o in cand
        )
        if not dominated:
            front.add(r["design_id"])
    return front


def write_csv(path: Path, rows: list[dict]) -> None:
    lines = [",".join(CSV_COLUMNS)]
    for r in rows:
        cells = []
        for k in CSV_COLUMNS:
            text = _fmt(r.get(k))
            if any(ch in text for ch in ',"\n'):
                text = '"' + text.replace('"', '""') + '"'
            cells.append(text)
        lines.append(",".join(cells))
    atomic_write_text(path, "\n".join(lines) + "\n", what="designs.csv")


def write_plot(path: Path, rows: list[dict]) -> bool:
    """Workspace volume against vertical stiffness, the Pareto front drawn; False if no
    design has both."""
    pts = [
        r
        for r in rows
        if r.get("status") == "ok"
        and r.get("converged")
        and r.get("stable")
        and (r.get("workspace_points") or 0) > 0
        and 0 < r.get("stiffness_z_n_per_m", math.nan) < math.inf
        and r.get("workspace_volume_m3", 0) > 0
    ]
    if not pts:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    sides = sorted({r["sides"] for r in pts})
    cmap = plt.get_cmap("viridis", max(2, len(sides)))
    markers = {"paper": "o", "snelson": "^"}
    for i, s in enumerate(sides):
        for pattern, marker in markers.items():
            sel = [r for r in pts if r["sides"] == s and r["pattern"] == pattern]
            if not sel:
                continue
            ax.scatter(
                [r["stiffness_z_n_per_m"] for r in sel],
                [r["workspace_volume_m3"] * 1e6 for r in sel],
                color=cmap(i),
                marker=marker,
                s=18,
                label=f"P = {s}, {pattern}",
            )
    front = sorted((r for r in pts if r.get("pareto")), key=lambda r: r["stiffness_z_n_per_m"])
    if front:
        ax.plot(
            [r["stiffness_z_n_per_m"] for r in front],
            [r["workspace_volume_m3"] * 1e6 for r in front],
            "k--",
            lw=1,
            label="Pareto front",
        )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("vertical stiffness of the top point (N/m)")
    ax.set_ylabel("workspace volume (cm^3, stable points)")
    ax.set_title(
        f"{len(pts)} stable designs with a workspace volume "
        "(rigid ones, infinitely stiff, not shown)",
        fontsize=10,
    )
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


# -------------------------------------------------------------------------------- running
class Progress:
    """A progress line on stderr: redrawn in place on a terminal, one line per design else."""

    def __init__(self, total: int, done: int, stream=None, enabled: bool = True) -> None:  # noqa: ANN001
        self.total, self.done, self.failed = total, done, 0
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.start = time.perf_counter()
        self.new = 0
        self._phase_shown: dict[str, float] = {}

    def update(self, row: dict) -> None:
        self.done += 1
        self.new += 1
        self.failed += row.get("status") != "ok"
        if not self.enabled:
            return
        rate = (time.perf_counter() - self.start) / self.new
        left = (self.total - self.done) * rate
        width = 30
        fill = int(width * self.done / max(1, self.total))
        status = row.get("status", "?")
        if status == "ok" and row.get("converged") is False:
            status = "no equilibrium"
        text = (
            f"[{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} designs, "
            f"{self.failed} failed, ETA {left / 60:.1f} min: {row['design_id']} {status}"
        )
        if self.tty:
            self.stream.write("\r" + text[:150].ljust(150))
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def phase(self, design_id: str, text: str) -> None:
        """What a running design is doing (form-finding, its workspace's points, ...)."""
        if not self.enabled:
            return
        now = time.perf_counter()
        if self.tty:
            line = f"{self.done}/{self.total} designs; running {design_id}: {text}"
            self.stream.write("\r" + line[:150].ljust(150))
        else:
            last = self._phase_shown.get(design_id)
            if last is not None and now - last < PHASE_EVERY_S:
                return
            self._phase_shown[design_id] = now
            self.stream.write(f"  {design_id}: {text} ({now - self.start:.0f} s)\n")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled and self.tty:
            self.stream.write("\n")
            self.stream.flush()


_WORKER_ENV = {  # one thread per process: the processes are the parallelism
    "OPENBLAS_NUM_THREADS": "1",
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
}


_STARTED = None  # in a local worker: the queue on which it says which design it starts
# where a design's phase goes (a long design is visibly alive): the progress line in the
# sweep's own process, the queue to it in a local worker, nowhere on a Dask worker
_PHASE: Callable[[str, str], None] | None = None
PHASE_EVERY_S = 10.0  # without a terminal: a design's phase at most this often


def _phase(design_id: str, text: str) -> None:
    if _PHASE is not None:
        with contextlib.suppress(Exception):  # progress never breaks a design
            _PHASE(design_id, text)


PARENT_CHECK_S = 0.5  # how often a local worker checks that the sweep's process is alive


def _init_worker(started) -> None:  # noqa: ANN001
    """A local worker's start: the queue to report on, and a watch that ends this worker
    when the sweep's process is gone (SIGKILL or SIGTERM leave no cleanup to it)."""
    global _STARTED, _PHASE
    _STARTED = started
    _PHASE = lambda design_id, text: started.put(("phase", design_id, text))  # noqa: E731
    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_CHECK_S)
        os._exit(1)

    threading.Thread(target=watch, name="prismgen-parent-watch", daemon=True).start()


def _pool_task(payload: tuple) -> dict:
    """_task in a local worker process, after telling the parent which design it starts
    (so that a dead worker costs only the designs actually running)."""
    if _STARTED is not None:
        _STARTED.put(payload[0]["design_id"])
    return _task(payload)


def _run_local(
    payloads: list[tuple],
    workers: int,
    on_row: Callable[[dict], None],
    warn: Callable[[str], None] | None = None,
    on_phase: Callable[[str, str], None] | None = None,
) -> None:
    """Every payload's row to on_row, in `workers` spawned processes (1: here), each running
    design's phases to on_phase. A worker
    that dies breaks the pool: the designs that had not started run again; those that had
    are retried once each, one at a time, and recorded as failed if they break it again.
    KeyboardInterrupt cancels the queued designs and ends the workers at once."""
    if workers <= 1 or len(payloads) <= 1:
        global _PHASE
        saved_phase, _PHASE = _PHASE, on_phase
        try:
            for pl in payloads:
                on_row(_task(pl))
        finally:
            _PHASE = saved_phase
        return
    saved = {k: os.environ.get(k) for k in _WORKER_ENV}
    os.environ.update(_WORKER_ENV)
    try:
        ctx = multiprocessing.get_context("spawn")
        tries: dict[str, int] = {}
        pending, suspects = list(payloads), []
        while pending or suspects:
            alone = bool(suspects)  # a retried design runs alone: if it breaks, it did
            batch = suspects if alone else pending
            if alone:
                suspects = []
            else:
                pending = []
            started, waiting, progressed = _pool_round(
                ctx, batch, 1 if alone else workers, on_row, on_phase
            )
            if (started or waiting) and warn is not None:
                running = ", ".join(pl[0]["design_id"] for pl in started) or "none"
                warn(
                    f"a sweep worker process died (designs running: {running}); those are "
                    f"retried once, alone, and {len(waiting)} not started run again"
                )
            for pl in started:
                did = pl[0]["design_id"]
                tries[did] = tries.get(did, 0) + 1
                if tries[did] >= 2:
                    on_row(_failure_row(pl, "its worker process died, twice (BrokenProcessPool)"))
                else:
                    suspects.append(pl)
            if alone:
                suspects += waiting
            else:
                pending += waiting
            if not progressed and not started:  # the pool breaks before any design starts
                for pl in suspects + pending:
                    on_row(_failure_row(pl, "no worker process could start (BrokenProcessPool)"))
                return
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _pool_round(
    ctx, batch: list[tuple], workers: int, on_row, on_phase=None
) -> tuple[list, list, bool]:  # noqa: ANN001
    """One process pool over batch; (the payloads running when the pool broke, those that
    had not started, whether any row was given to on_row)."""
    started_q = ctx.SimpleQueue()
    before = set(multiprocessing.active_children())
    pool = cf.ProcessPoolExecutor(
        max_workers=min(workers, len(batch)),
        mp_context=ctx,
        initializer=_init_worker,
        initargs=(started_q,),
    )
    broken: list[tuple] = []
    progressed = finished = False
    ran: set[str] = set()

    def drain() -> None:
        while not started_q.empty():
            msg = started_q.get()
            if isinstance(msg, str):  # a design starts
                ran.add(msg)
            elif on_phase is not None:  # ("phase", design_id, text)
                on_phase(msg[1], msg[2])

    try:
        futures = {pool.submit(_pool_task, pl): pl for pl in batch}
        waiting_for = set(futures)
        while waiting_for:
            done, waiting_for = cf.wait(waiting_for, timeout=1.0, return_when=cf.FIRST_COMPLETED)
            drain()
            for fut in done:
                if isinstance(fut.exception(), BrokenProcessPool):
                    broken.append(futures[fut])
                    continue
                on_row(_result_or_failure(fut, futures[fut]))
                progressed = True
        finished = True
    finally:
        if finished:
            pool.shutdown(wait=True)
        else:  # interrupted (Ctrl-C) or on_row failed: nothing more is waited for
            pool.shutdown(wait=False, cancel_futures=True)
            mine = [p for p in multiprocessing.active_children() if p not in before]
            for p in mine:
                p.terminate()
            for p in mine:
                p.join(1.0)
    drain()
    started = [pl for pl in broken if pl[0]["design_id"] in ran]
    waiting = [pl for pl in broken if pl[0]["design_id"] not in ran]
    started_q.close()
    return started, waiting, progressed


CONNECT_TIMEOUT_S = 20.0  # --connect-timeout: reaching the scheduler, and its first worker
MAX_PORT = 65535


class SchedulerError(PrismgenError):
    """A --scheduler address that is malformed: exit 2, before any connection."""

    exit_code = EXIT_BAD_INPUT


class SchedulerUnreachableError(SchedulerError):
    """A scheduler that does not answer, answers as something else than Dask, or has no
    workers within --connect-timeout: exit 1 (it ran, nothing was evaluated)."""

    exit_code = EXIT_NOT_CONVERGED


def check_scheduler(address: str) -> str:
    """The address if it is tcp://HOST:PORT (HOST a name, an IPv4 address or [IPv6], PORT
    1..65535, nothing after it), else SchedulerError, before any connection is tried.
    tls:// needs certificates (a distributed Security), which prismgen does not take."""
    shown = repr(address) if len(address) <= 80 else repr(address[:80]) + "..."

    def bad(why: str) -> SchedulerError:
        return SchedulerError(f"--scheduler {shown}: {why}; give tcp://HOST:PORT")

    if not address:
        raise bad("empty (leave --scheduler out to run in local processes)")
    if len(address) > 300 or any(ch.isspace() or not ch.isprintable() for ch in address):
        raise bad("it has spaces, control characters or is too long")
    scheme, sep, rest = address.partition("://")
    if not sep:
        raise bad("no scheme")
    scheme = scheme.lower()
    if scheme == "tls":
        raise bad("tls:// needs TLS certificates, which prismgen sweep does not take")
    if scheme != "tcp":
        raise bad(f"the scheme {scheme}:// is not supported (only tcp://)")
    if any(ch in rest for ch in "/?#@"):
        raise bad("no path, query, fragment or user part is allowed")
    if rest.startswith("["):  # [IPv6]:PORT
        host, close, port = rest[1:].partition("]")
        if not close or not port.startswith(":"):
            raise bad("an IPv6 host is written [ADDRESS]:PORT")
        port = port[1:]
        try:
            ipaddress.IPv6Address(host)
        except ValueError:
            raise bad(f"{host!r} is not an IPv6 address") from None
    else:
        host, colon, port = rest.rpartition(":")
        if not colon:
            raise bad("no port")
        if not host:
            raise bad("no host")
        labels = host.split(".")
        if len(host) > 253 or not all(
            label and len(label) <= 63 and label.replace("-", "").isalnum() and label.isascii()
            for label in labels
        ):
            raise bad(f"{host!r} is not a host name or an IPv4 address")
    if not (port.isascii() and port.isdigit()) or not 1 <= int(port) <= MAX_PORT:
        raise bad(f"the port {port!r} is not a number in 1..{MAX_PORT}")
    return f"tcp://{rest}"


def _run_dask(
    payloads: list[tuple],
    address: str,
    on_row: Callable[[dict], None],
    connect_timeout_s: float = CONNECT_TIMEOUT_S,
) -> None:
    try:
        from distributed import Client, as_completed
    except ImportError as exc:
        raise PrismgenError(
            "--scheduler needs dask.distributed: pip install 'prismgen[dask]'"
        ) from exc
    client = _connect(Client, address, connect_timeout_s)
    try:
        try:
            client.wait_for_workers(1, timeout=connect_timeout_s)
        except (TimeoutError, OSError) as exc:
            raise SchedulerUnreachableError(
                f"the Dask scheduler at {address} has no workers (waited "
                f"{connect_timeout_s:g} s, --connect-timeout); start some with "
                f"`dask worker {address} --nthreads 1`"
            ) from exc
        futures = client.map(_task, payloads, pure=False)
        by_future = dict(zip(futures, payloads))
        for fut in as_completed(futures):
            on_row(_result_or_failure(fut, by_future[fut]))
    finally:
        with contextlib.suppress(Exception):
            client.close(timeout=min(5.0, connect_timeout_s))


def _connect(client_class, address: str, timeout_s: float):  # noqa: ANN001, ANN202
    """A distributed Client at address within timeout_s, else SchedulerError naming it:
    a listener that never answers (distributed's own timeout does not bound its handshake,
    so the client is made in a daemon thread and abandoned after timeout_s), or one that
    answers with something else than Dask (an echo or HTTP server makes distributed fail
    in its own ways: any error here is that)."""
    what = f"cannot reach a Dask scheduler at {address} within {timeout_s:g} s (--connect-timeout)"
    box: dict[str, Any] = {}

    def make() -> None:
        try:
            box["client"] = client_class(address, timeout=f"{timeout_s}s")
        except BaseException as exc:  # noqa: BLE001 - reported by the caller
            box["error"] = exc

    thread = threading.Thread(target=make, name="prismgen-dask-connect", daemon=True)
    thread.start()
    thread.join(timeout_s + 1.0)
    if thread.is_alive():
        raise SchedulerUnreachableError(f"{what}: no answer")
    exc = box.get("error")
    if exc is None:
        return box["client"]
    if isinstance(exc, (OSError, TimeoutError)):
        raise SchedulerUnreachableError(f"{what}: {_one_line(exc) or type(exc).__name__}") from None
    if not isinstance(exc, Exception):  # KeyboardInterrupt, SystemExit
        raise exc
    raise SchedulerUnreachableError(
        f"{what}: it did not answer as a Dask scheduler ({type(exc).__name__}"
        + (f": {_one_line(exc)}" if _one_line(exc) else "")
        + ")"
    ) from None


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())[:200]


@contextlib.contextmanager
def folder_lock(out: Path) -> Iterator[None]:
    """Hold DIR/.lock (an exclusive flock, the holder's pid and host written in it) while
    a sweep writes DIR; SweepLockedError (exit 2) if another live process holds it. The
    system drops the lock when its process ends however it ends, so a stale file is
    simply taken over."""
    if fcntl is None:  # pragma: no cover - not POSIX
        yield
        return
    path = out / ".lock"
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o644)
    except OSError as exc:
        raise OutputPathError(f"sweep output folder: cannot open {path}: {exc.strerror}") from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            owner = " ".join(os.pread(fd, 200, 0).decode("utf-8", "replace").split())
            raise SweepLockedError(
                f"{out} is in use by another sweep ({owner or 'a live process'}, {path}); "
                "wait for it to finish or give another -o folder"
            ) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"pid {os.getpid()} on {socket.gethostname()}\n".encode(), 0)
        try:
            yield
        finally:
            with contextlib.suppress(OSError):
                os.ftruncate(fd, 0)
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


class SweepLockedError(PrismgenError):
    exit_code = EXIT_BAD_INPUT


def _result_or_failure(fut, payload: tuple) -> dict:  # noqa: ANN001
    try:
        return fut.result()
    except Exception as exc:  # the worker died or the task could not run: recorded
        return _failure_row(
            payload, f"the worker failed: {type(exc).__name__}: {' '.join(str(exc).split())}"
        )


def _failure_row(payload: tuple, reason: str) -> dict:
    d, options = payload[0], payload[1]
    row = {k: d.get(k, 0.0) if k == "mu" else d[k] for k in ("design_id", *GRID_KEYS)}
    row.update(status="failed", reason=reason, options_hash=options_hash(options), seconds={})
    return row


def _shippable_text(d: dict) -> str | None:
    """The generated module the client already has for this design's structure, if any."""
    try:
        path = modcache.module_file(build_topology(d))
    except Exception:
        return None
    return path.read_text() if path.exists() else None


@dataclasses.dataclass
class SweepSummary:
    designs: int
    evaluated: int
    skipped: int
    failed: int
    seconds: float
    csv: Path
    plot: Path | None

    @property
    def exit_code(self) -> int:
        return EXIT_NOT_CONVERGED if self.failed else EXIT_OK


def run_sweep(
    spec_path: str | os.PathLike[str],
    out_dir: str | os.PathLike[str],
    scheduler: str | None = None,
    workers: int | None = None,
    backend: str = "numpy",
    retry_failed: bool = False,
    progress: bool = True,
    plots: bool = True,
    actuation: str | None = None,
    connect_timeout_s: float = CONNECT_TIMEOUT_S,
    warn: Callable[[str], None] | None = None,
    force: bool = False,
) -> SweepSummary:
    """Run (or resume) a sweep; see the module's docstring. `actuation` (the CLI's
    --actuation) replaces the spec's. `warn` gets one line per stored design file that is
    not reused (default: printed on stderr). An existing DIR/designs.csv that a sweep did
    not write is refused unless `force`."""

    if warn is None:
        warn = _warn_stderr
    if backend not in ("numpy", "numba"):
        raise PrismgenError(f"backend must be numpy or numba, got {backend!r}")
    if scheduler is not None:
        scheduler = check_scheduler(scheduler)
    spec = load_spec(spec_path)
    if actuation is not None:
        spec = spec.model_copy(update={"actuation": actuation})
    check_geometry(spec, spec_path)
    out = output_folder(out_dir, "sweep output folder")
    out.mkdir(parents=True, exist_ok=True)
    with folder_lock(out):
        return _run_locked(
            spec, spec_path, out, scheduler, workers, backend, retry_failed, progress, plots,
            connect_timeout_s, warn, force,
        )  # fmt: skip


def _warn_stderr(message: str) -> None:
    print(f"prismgen: warning: {message}", file=sys.stderr, flush=True)


def _written_by_a_sweep(path: Path) -> bool:
    """True if there is no file at path or its first line is designs.csv's header (this
    version's, or that of a sweep before friction's columns)."""
    if not path.exists():
        return True
    try:
        with open(path, "rb") as fh:
            first = fh.readline(8192)
    except OSError:
        return False
    return first.rstrip(b"\r\n") in (
        ",".join(CSV_COLUMNS).encode(),
        ",".join(PRE_FRICTION_COLUMNS).encode(),
    )


def _rows_folder(out: Path) -> Path:
    """DIR/designs, a real folder inside DIR (created), never a symlink."""
    rows_dir = out / "designs"
    if rows_dir.is_symlink() or (rows_dir.exists() and not rows_dir.is_dir()):
        raise OutputPathError(
            f"sweep output folder: {str(rows_dir)!r} must be a folder of its own "
            "(it is a symbolic link or a file); move it away"
        )
    rows_dir.mkdir(exist_ok=True)
    return rows_dir


def _run_locked(  # noqa: ANN202, PLR0913
    spec, spec_path, out, scheduler, workers, backend, retry_failed, progress, plots,  # noqa: ANN001
    connect_timeout_s, warn, force,  # noqa: ANN001
):  # fmt: skip
    rows_dir = _rows_folder(out)
    csv_path = check_output_path(out / "designs.csv", "designs.csv")
    if not force and not _written_by_a_sweep(csv_path):
        raise OutputPathError(
            f"{csv_path} exists and is not a sweep's designs.csv (its first line is not the "
            "sweep's header); move it away, or give --force to replace it"
        )
    summary_path = check_output_path(out / "sweep.json", "sweep.json")
    plot_path = check_output_path(out / "pareto.png", "pareto.png") if plots else None
    options = options_of(spec)
    ohash = options_hash(options)
    all_designs = designs(spec)
    done: dict[str, dict] = {}
    for d in all_designs:
        f = rows_dir / f"{d['design_id']}.json"
        row, why = read_stored_row(f, d)
        if why is not None:
            warn(f"{f}: {why}; evaluating {d['design_id']} again")
            continue
        if row is not None and row["options_hash"] == ohash:
            if not (retry_failed and row["status"] != "ok"):
                done[d["design_id"]] = row
    todo = [d for d in all_designs if d["design_id"] not in done]
    start = time.perf_counter()
    bar = Progress(len(all_designs), len(done), enabled=progress)
    failed_now = evaluated_now = 0

    def on_row(row: dict) -> None:
        nonlocal failed_now, evaluated_now
        evaluated_now += 1
        row["row_hash"] = row_hash(row)
        path = rows_dir / f"{row['design_id']}.json"
        try:
            atomic_write_text(
                path,
                json.dumps(row, indent=1, default=_json_default) + "\n",
                what="design result",
            )
        except OutputPathError as exc:  # this design's file only: the others go on
            warn(f"{exc}; {row['design_id']} is kept in designs.csv only")
        done[row["design_id"]] = row
        failed_now += row.get("status") != "ok"
        bar.update(row)

    ship = scheduler is not None
    payloads = [(d, options, backend, _shippable_text(d) if ship else None) for d in todo]
    interrupted = False
    try:
        if scheduler:
            _run_dask(payloads, scheduler, on_row, connect_timeout_s)
        else:
            _run_local(payloads, workers or os.cpu_count() or 1, on_row, warn, bar.phase)
    except KeyboardInterrupt:  # the finished designs are kept: designs.csv of those
        interrupted = True
    finally:
        bar.close()
    elapsed = time.perf_counter() - start
    rows = [done[d["design_id"]] for d in all_designs if d["design_id"] in done]
    front = pareto_front(rows)
    for r in rows:
        r["pareto"] = r["design_id"] in front
    write_csv(csv_path, rows)
    plot = plot_path if plot_path is not None and write_plot(plot_path, rows) else None
    failed = sum(r.get("status") != "ok" for r in rows)
    summary = {
        "spec": str(spec_path),
        "designs": len(all_designs),
        "evaluated_now": evaluated_now,
        "skipped": len(all_designs) - len(todo),
        "failed": failed,
        "converged": sum(bool(r.get("converged")) for r in rows),
        "stable": sum(bool(r.get("stable")) for r in rows),
        "seconds": elapsed,
        "designs_per_s": evaluated_now / elapsed if elapsed > 0 and evaluated_now else None,
        "workspace_equilibria": sum(int(r.get("workspace_samples") or 0) for r in rows),
        "backend": backend,
        "scheduler": scheduler or f"local processes ({workers or os.cpu_count()})",
        "options": options,
    }
    if any(d["mu"] > 0 for d in all_designs):
        summary["friction"] = (
            "mu > 0: friction at every pulley contact (capstan), as --friction MU; " + FRICTION_NOTE
        )
    if interrupted:
        summary["interrupted"] = True
    atomic_write_text(summary_path, json.dumps(summary, indent=1) + "\n", what="sweep.json")
    if interrupted:
        warn(
            f"interrupted: designs.csv has the {len(rows)} of {len(all_designs)} designs done; "
            "the same command resumes"
        )
        raise KeyboardInterrupt
    return SweepSummary(
        len(all_designs), evaluated_now, len(all_designs) - len(todo), failed, elapsed, csv_path,
        plot,
    )  # fmt: skip


def _json_default(v):  # noqa: ANN001, ANN202
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, Path):
        return str(v)
    raise TypeError(f"not JSON: {type(v).__name__}")


def read_csv_rows(path: str | os.PathLike[str]) -> list[dict[str, str]]:
    """designs.csv back as dicts of strings (for comparing runs)."""
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


__all__ = ["SweepSpec", "designs", "evaluate_design", "load_spec", "run_sweep"]
