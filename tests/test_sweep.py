"""`prismgen sweep`: specs, one design's row against independent checks, resuming,
failures, local processes and a Dask LocalCluster giving the same designs.csv."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

from prismgen.api import Robot
from prismgen.cli import app as cli
from prismgen.formfind.families import settle
from prismgen.model import families
from prismgen.model.overrides import rig_actuation
from prismgen.statics.stability import module_stability_batch
from prismgen.sweep import run as sweep
from prismgen.symbolic import modcache

SMALL = """\
family: prism
pattern: paper
grid: {sides: [3], stages: [1, 2], bar_length: [1.0], stiffness: [1800, 3600]}
workspace: {servo_range_m: 0.004, steps: 3}
"""
MIXED = """\
family: prism
grid: {pattern: [paper, snelson], sides: [3, 4], stages: [1], bar_length: [0.9]}
workspace: {servo_range_m: 0.004, steps: 3, max_points: 30}
"""


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def design(**kw) -> dict:
    d = {"pattern": "paper", "sides": 3, "stages": 2, "bar_length": 1.0}
    d.update(radius=families.DEFAULT_RADIUS_M, stiffness=1800.0)
    d.update(kw)
    d["design_id"] = sweep.design_id(d)
    return d


OPTIONS = {
    "spec_version": sweep.SPEC_VERSION,
    "prismgen": "x",
    "family": "prism",
    "actuation": "file",
    "workspace": {"servo_range_m": 0.004, "steps": 3, "max_points": 4096},
}


# ----------------------------------------------------------------------------- the spec
def test_designs_are_the_grid_in_order(tmp_path):
    spec = sweep.load_spec(write(tmp_path, "s.yaml", SMALL))
    ds = sweep.designs(spec)
    assert [(d["stages"], d["stiffness"]) for d in ds] == [
        (1, 1800),
        (1, 3600),
        (2, 1800),
        (2, 3600),
    ]
    assert len({d["design_id"] for d in ds}) == 4
    assert ds[0]["design_id"] == "paper_p3_l1_b1_r0.2598076211353316_k1800"
    mixed = sweep.designs(sweep.load_spec(write(tmp_path, "m.yaml", MIXED)))
    assert [d["pattern"] for d in mixed] == ["paper", "paper", "snelson", "snelson"]


def test_default_radius_follows_each_bar_length(tmp_path):
    text = "family: prism\ngrid: {sides: [3], stages: [1], bar_length: [0.5, 1.0]}\n"
    ds = sweep.designs(sweep.load_spec(write(tmp_path, "b.yaml", text)))
    assert [d["radius"] for d in ds] == pytest.approx(
        [0.5 * families.DEFAULT_RADIUS_M, families.DEFAULT_RADIUS_M]
    )


@pytest.mark.parametrize(
    "text, where",
    [
        ("family: prism\ngrid: {sides: [3], stages: [1], colour: [red]}\n", "grid.colour"),
        ("family: prism\ngrid: {sides: [2], stages: [1]}\n", "grid.sides.0"),
        ("family: prism\ngrid: {sides: [3], stages: []}\n", "grid.stages"),
        ("family: tower\ngrid: {sides: [3], stages: [1]}\n", "family"),
        (
            "family: prism\ngrid: {sides: [3], stages: [1]}\nworkspace: {servo_range_m: -1}\n",
            "workspace.servo_range_m",
        ),
        ("family: prism\ngrid: {sides: [3], stages: [1], bar_length: [.nan]}\n", "bar_length"),
    ],
)
def test_bad_specs_exit_2_with_the_place(tmp_path, capsys, text, where):
    spec = write(tmp_path, "bad.yaml", text)
    rc = cli.main(["sweep", str(spec), "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert rc == 2
    assert "bad.yaml:" in err and where in err
    assert "Traceback" not in err
    assert not (tmp_path / "out" / "designs.csv").exists()


def test_every_problem_of_a_spec_is_listed_with_a_did_you_mean(tmp_path, capsys):
    text = "family: prism\ngrid: {sides: [3], stages: [1], bar_lenght: [1.0]}\nworkspce: {}\n"
    spec = write(tmp_path, "bad.yaml", text)
    assert cli.main(["sweep", str(spec), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err
    assert err.startswith(f"prismgen: error: {spec}:2:33: [grid.bar_lenght] unknown key ")
    assert "did you mean 'bar_length'? (problem 1 of 2)" in err
    assert f"problem 2 of 2: {spec}:3:1: [workspce] unknown key 'workspce'; " in err
    assert "did you mean 'workspace'?" in err


def test_output_folder_that_is_a_file_is_refused(tmp_path, capsys):
    spec = write(tmp_path, "s.yaml", SMALL)
    (tmp_path / "taken").write_text("x")
    assert cli.main(["sweep", str(spec), "-o", str(tmp_path / "taken")]) == 2
    assert "not a folder" in capsys.readouterr().err


# ----------------------------------------------------------------------------- one design
@pytest.fixture(scope="module")
def evaluated():
    d = design()
    row = sweep.evaluate_design(d, OPTIONS)
    assert row["status"] == "ok", row["reason"]
    return d, row


def _robot_for(d):
    top = sweep.build_topology(d)
    ff = settle(top, d["sides"], d["stages"], d["pattern"], d["bar_length"], d["radius"])
    module, _ = modcache.load(ff.topology)
    robot = Robot(ff.topology, module, backend="numpy")
    res = robot.solve()
    rig = robot.solve(overrides=rig_actuation(ff.topology), guess=res)
    return ff.topology, robot, rig


def test_row_against_the_runtime(evaluated):
    d, row = evaluated
    topology, robot, rig = _robot_for(d)
    assert row["converged"] and rig.converged
    assert row["actuation"] == "rig"
    assert row["stable"] == rig.stability.stable
    assert row["min_eigenvalue"] == pytest.approx(rig.stability.min_eigenvalue, rel=1e-9)
    assert row["n_unknowns"] == robot.module.NX
    mod = robot.module
    com = mod.kinematics(rig.x[: mod.NQ])[0][list(mod.POINT_NAMES).index("plate.com")]
    assert row["top_point"] == "plate.com"
    assert row["top_z_m"] == pytest.approx(float(com[2]), rel=1e-9)
    assert row["min_clearance_m"] > 0 and row["bar_collisions"] == 0


def test_vertical_stiffness_matches_a_resolve_with_more_plate_weight(evaluated):
    """Independent of the compliance formula: add 0.01 kg to the plate (a force of
    0.01 g at its centre of mass, the top point) and solve again."""
    d, row = evaluated
    topology, robot, rig = _robot_for(d)
    mod = robot.module
    points = list(mod.POINT_NAMES)
    com = points.index("plate.com")
    dm = 0.01
    over = {**rig_actuation(topology), **{k: v for k, v in rig.inputs.items()}}
    over["plate.mass"] = topology.body("plate").mass_kg + dm
    heavier = robot.solve(overrides=over, guess=rig)
    assert heavier.converged
    z0 = mod.kinematics(rig.x[: mod.NQ])[0][com, 2]
    z1 = mod.kinematics(heavier.x[: mod.NQ])[0][com, 2]
    k_fd = dm * 9.80665 / (z0 - z1)
    assert row["stiffness_z_n_per_m"] == pytest.approx(k_fd, rel=2e-3)


def test_workspace_points_are_equilibria(evaluated):
    """Recount the workspace from single certified solves of the same servo grid."""
    d, row = evaluated
    topology, robot, rig = _robot_for(d)
    over = rig_actuation(topology)
    servos = sweep._servo_inputs(robot, topology, over)
    offsets = sweep._servo_grid(len(servos), 3, 0.004, 4096, d["design_id"])
    assert row["workspace_samples"] == len(offsets) == 3 ** len(servos)
    reached = 0
    for off in offsets:
        item = dict(over, **{s: rig.inputs[s] + float(o) for s, o in zip(servos, off)})
        res = robot.solve(overrides=item, guess=rig)
        ok = res.converged and res.stability.stable and not res.pushing
        reached += bool(ok)
        if ok:
            assert res.certificate.passed
    assert row["workspace_points"] == reached


def test_servo_grid_is_full_or_a_fixed_sample():
    full = sweep._servo_grid(2, 3, 0.004, 100, "a")
    assert full.shape == (9, 2) and sorted({round(v, 6) for v in full.ravel()}) == [
        -0.002,
        0.0,
        0.002,
    ]
    big1 = sweep._servo_grid(6, 5, 0.004, 50, "design-1")
    big2 = sweep._servo_grid(6, 5, 0.004, 50, "design-1")
    other = sweep._servo_grid(6, 5, 0.004, 50, "design-2")
    assert big1.shape == (50, 6) and np.array_equal(big1, big2) and not np.array_equal(big1, other)
    assert len({tuple(r) for r in big1}) == 50  # without replacement
    assert np.abs(big1).max() <= 0.002 + 1e-15


def test_designs_that_differ_in_stiffness_share_one_module():
    a = sweep.build_topology(design(stiffness=1800.0))
    b = sweep.build_topology(design(stiffness=3600.0))
    assert a != b
    assert modcache.module_file(a) == modcache.module_file(b)
    c = sweep.build_topology(design(bar_length=0.9))
    assert modcache.module_file(c) != modcache.module_file(a)
    # the generated body really does not depend on what the key leaves out
    from prismgen.symbolic import general as general_formulation

    assert general_formulation.FORMULATION.render_body(a) == (
        general_formulation.FORMULATION.render_body(b)
    )


def test_a_shipped_module_text_is_checked_before_use(tmp_path, monkeypatch):
    top = sweep.build_topology(design(stages=1))
    module, _ = modcache.load(top)
    text = Path(module.__file__).read_text()
    monkeypatch.setenv("PRISMGEN_CACHE_DIR", str(tmp_path / "worker"))
    tampered = text.replace("d0 = ", "d0 = 1.0 + ", 1)
    assert not modcache.install(top, tampered)
    assert not modcache.module_file(top).exists()
    assert modcache.install(top, text)
    assert modcache.module_file(top).read_text() == text


def test_a_failing_design_is_recorded_not_raised(monkeypatch):
    def boom(*a, **k):
        raise ZeroDivisionError("a design the code cannot handle")

    monkeypatch.setattr(sweep, "_evaluate", boom)
    row = sweep.evaluate_design(design(), OPTIONS)
    assert row["status"] == "failed"
    assert row["reason"] == "ZeroDivisionError: a design the code cannot handle"


# ----------------------------------------------------------------------------- whole sweeps
def _csv(path: Path) -> str:
    return path.read_text()


def test_sweep_resumes_and_records_failures(tmp_path, monkeypatch, capsys):
    spec = write(tmp_path, "s.yaml", SMALL)
    out = tmp_path / "out"
    first = sweep.run_sweep(spec, out, workers=1, progress=False)
    assert (first.designs, first.evaluated, first.failed) == (4, 4, 0)
    rows = sweep.read_csv_rows(out / "designs.csv")
    assert [r["design_id"] for r in rows] == [
        d["design_id"] for d in sweep.designs(sweep.load_spec(spec))
    ]
    for col in (
        "design_id",
        "sides",
        "stages",
        "bar_length",
        "converged",
        "stable",
        "min_eigenvalue",
        "min_clearance_m",
        "workspace_points",
    ):
        assert col in rows[0]
    assert all(r["status"] == "ok" and r["converged"] == "true" for r in rows)
    assert (out / "sweep.json").exists() and (out / "pareto.png").exists()
    before = _csv(out / "designs.csv")
    # everything is there: nothing is evaluated again, the table is the same
    calls = []
    monkeypatch.setattr(sweep, "_task", lambda pl: calls.append(pl) or sweep.evaluate_design(*pl))
    again = sweep.run_sweep(spec, out, workers=1, progress=False)
    assert (again.evaluated, again.skipped) == (0, 4) and not calls
    assert _csv(out / "designs.csv") == before
    # a lost row is evaluated again, alone
    (out / "designs" / f"{rows[1]['design_id']}.json").unlink()
    third = sweep.run_sweep(spec, out, workers=1, progress=False)
    assert third.evaluated == 1 and len(calls) == 1
    assert _csv(out / "designs.csv") == before
    # a failing design: recorded with its reason, the others done, exit 1 from the CLI
    out2 = tmp_path / "out2"
    real = sweep._evaluate

    def flaky(d, *a, **k):
        if d["stages"] == 2 and d["stiffness"] == 3600:
            raise RuntimeError("worker lost its mind")
        return real(d, *a, **k)

    monkeypatch.setattr(sweep, "_evaluate", flaky)
    rc = cli.main(["sweep", str(spec), "-o", str(out2), "--workers", "1", "--quiet"])
    assert rc == 1
    rows2 = {r["design_id"]: r for r in sweep.read_csv_rows(out2 / "designs.csv")}
    bad = [r for r in rows2.values() if r["status"] == "failed"]
    assert len(bad) == 1 and bad[0]["reason"] == "RuntimeError: worker lost its mind"
    assert sum(r["status"] == "ok" for r in rows2.values()) == 3
    assert "1 design(s) failed" in capsys.readouterr().err
    # failed designs are skipped on a rerun unless asked
    monkeypatch.setattr(sweep, "_evaluate", real)
    assert sweep.run_sweep(spec, out2, workers=1, progress=False).evaluated == 0
    fixed = sweep.run_sweep(spec, out2, workers=1, progress=False, retry_failed=True)
    assert fixed.evaluated == 1 and fixed.failed == 0
    assert _csv(out2 / "designs.csv") == before


def test_processes_and_dask_give_the_same_table(tmp_path):
    distributed = pytest.importorskip("distributed")
    spec = write(tmp_path, "m.yaml", MIXED)
    serial = sweep.run_sweep(spec, tmp_path / "serial", workers=1, progress=False)
    local = sweep.run_sweep(spec, tmp_path / "local", workers=2, progress=False)
    assert serial.failed == local.failed == 0
    expected = _csv(tmp_path / "serial" / "designs.csv")
    assert _csv(tmp_path / "local" / "designs.csv") == expected
    env = {k: "1" for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "NUMBA_NUM_THREADS")}
    saved = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    # the workers' own, empty cache: the client's generated modules must reach them
    worker_cache = tmp_path / "worker-cache"
    try:
        with distributed.LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            env={"PRISMGEN_CACHE_DIR": str(worker_cache)},
        ) as cluster:
            on_dask = sweep.run_sweep(
                spec, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False
            )
    finally:
        for k, v in saved.items():
            os.environ.pop(k, None) if v is None else os.environ.__setitem__(k, v)
    assert on_dask.failed == 0 and on_dask.evaluated == 4
    assert _csv(tmp_path / "dask" / "designs.csv") == expected
    # shipped with the tasks, not generated again there
    shipped = sorted(p.name for p in (worker_cache / "codegen" / "content").glob("*.py"))
    assert shipped == sorted(
        p.name for p in modcache.content_dir().glob("*.py") if p.name in shipped
    )
    assert len(shipped) == 4
    rows = [json.loads(p.read_text()) for p in (tmp_path / "dask" / "designs").glob("*.json")]
    assert all(r["seconds"]["generate_s"] == 0.0 for r in rows)
    rows = sweep.read_csv_rows(tmp_path / "dask" / "designs.csv")
    assert {r["pattern"] for r in rows} == {"paper", "snelson"}
    assert all(math.isfinite(float(r["min_clearance_m"])) for r in rows)


def test_unreachable_scheduler_exits_1(tmp_path, capsys):
    pytest.importorskip("distributed")
    spec = write(tmp_path, "s.yaml", SMALL)
    rc = cli.main(
        ["sweep", str(spec), "-o", str(tmp_path / "o"), "--scheduler", "tcp://127.0.0.1:9"]
        + ["--connect-timeout", "2"]
    )
    err = capsys.readouterr().err
    assert rc == 1 and "Traceback" not in err
    assert "cannot reach a Dask scheduler at tcp://127.0.0.1:9 within 2 s" in err


def test_stability_batch_matches_single(evaluated):
    d, _row = evaluated
    topology, robot, rig = _robot_for(d)
    mod = robot.module
    names = [n for n in mod.INPUT_NAMES if n in ("a1.length", "a2.length", "a3.length")]
    rng = np.random.default_rng(5)
    p_batch = np.tile(rig.p, (30, 1))
    for n in names:
        p_batch[:, mod.INPUT_NAMES.index(n)] += rng.uniform(-0.01, 0.01, 30)
    x, conv, _ = robot.solve_batch(p_batch, rig.x)
    stable, min_eig = module_stability_batch(mod, x[conv], p_batch[conv])
    from prismgen.statics import solver

    for i, (xi, pi) in enumerate(zip(x[conv], p_batch[conv])):
        st = solver.stability(mod, xi, pi)
        assert stable[i] == st.stable
        assert min_eig[i] == pytest.approx(st.min_eigenvalue, rel=1e-9, abs=1e-9)
