"""The compiled kernels (prismgen.fast.kernels) against the NumPy modules they are built from.

Every compiled function is compared with the generated NumPy function it replaces, to
1e-12 relative to the size of the values; the batched Newton iteration with the NumPy
reference iteration (prismgen.statics.batch.newton_batch_numpy) on the paper robot's servo sweep,
plain and seeded by anchors; and the kernel template runs as plain Python too (the same
code without numba), which checks its logic where numba is missing.
"""

from __future__ import annotations

import numpy as np
import pytest

from prismgen import paths
from prismgen.api import Robot, load
from prismgen.errors import PrismgenError
from prismgen.fast import kernels as fast
from prismgen.model.loader import load_topology
from prismgen.model.overrides import rig_actuation
from prismgen.statics import batch, newton, solver

# the rig actuation of the paper robot: actives held at their lengths, passives springs
RIG = rig_actuation(load_topology(paths.shipped_dir("topologies") / "paper_triangular_2stage.yaml"))
# shipped general modules: plates with rotation parameters, universal joints, point bars
# with length constraints (snelson: springs only)
TOPOLOGIES = ("paper_triangular_2stage", "snelson_p3", "prism_p3_l1_plate")

needs_numba = pytest.mark.skipif(fast.numba_version() is None, reason="numba not installed")


def close(a, b, rtol: float = 1e-12) -> float:
    """Largest difference relative to max(1, |b|) (tensions are ~100 N, lengths ~1 m)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    err = float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))) if a.size else 0.0
    assert err <= rtol, f"differs by {err:.3g} (relative)"
    return err


@pytest.fixture(scope="module", params=TOPOLOGIES)
def pair(request):
    """(NumPy module, compiled view, equilibrium x, its inputs p) for a shipped topology."""
    robot = Robot.load(request.param)
    numpy_mod = fast.reference(robot.module)
    res = robot.solve()
    assert res.converged, res.reason
    compiled = fast.accelerate(numpy_mod) if fast.numba_version() else None
    return numpy_mod, compiled, res.x, res.p


def _points(x, p, n=6, seed=0):
    rng = np.random.default_rng(seed)
    xs = x + rng.normal(0.0, 0.02, (n, x.size))
    ps = np.tile(p, (n, 1))
    ps[:, :3] *= 1.0 + rng.normal(0.0, 0.01, (n, 3))  # gravity (and so every weight) moves
    return xs, ps


@pytest.mark.slow  # compiles the kernels (tens of seconds)
@needs_numba
def test_scalar_functions_match_numpy(pair):
    ref, comp, x0, p0 = pair
    assert comp.BACKEND == "numba" and comp.reference is ref
    for x, p in zip(*_points(x0, p0)):
        close(comp.residual(x, p), ref.residual(x, p))
        for inputs in (False, True, "cables"):
            for a, b in zip(
                comp.residual_and_jacobians(x, p, inputs),
                ref.residual_and_jacobians(x, p, inputs),
                strict=True,
            ):
                close(a, b)
        close(comp.residual_D_unknowns(x, p), ref.residual_D_unknowns(x, p))
        close(comp.residual_D_inputs(x, p), ref.residual_D_inputs(x, p))
        close(comp.cable_lengths(x[: ref.NQ]), ref.cable_lengths(x[: ref.NQ]))


@pytest.mark.slow  # compiles the kernels (tens of seconds)
@needs_numba
def test_batched_functions_match_numpy(pair):
    ref, comp, x0, p0 = pair
    xs, ps = _points(x0, p0, n=9, seed=1)
    close(comp.residual_batch(xs, ps), ref.residual_batch(xs, ps))
    close(comp.residual_D_unknowns_batch(xs, ps), ref.residual_D_unknowns_batch(xs, ps))
    close(comp.residual_D_inputs_batch(xs, ps), ref.residual_D_inputs_batch(xs, ps))
    close(comp.cable_lengths_batch(xs[:, : ref.NQ]), ref.cable_lengths_batch(xs[:, : ref.NQ]))
    # one input vector for the whole batch broadcasts, as in the NumPy module
    close(comp.residual_batch(xs, p0), ref.residual_batch(xs, p0))


def test_kernel_template_runs_as_plain_python(pair):
    """The kernel file without numba (decorators the identity): the same assembly in loops."""
    ref, _comp, x0, p0 = pair
    ns: dict = {}
    exec(compile(fast.kernel_source(ref, compiled=False), "<kernels>", "exec"), ns)  # noqa: S102
    x, p = _points(x0, p0, n=1, seed=2)[0][0], p0
    r, jx, jp = ns["residual_and_jacobians"](x, p, 1)
    rr, jxr, jpr = ref.residual_and_jacobians(x, p, True)
    close(r, rr)
    close(jx, jxr)
    close(jp, jpr)
    close(ns["residual"](x, p), ref.residual(x, p))


@pytest.fixture(scope="module")
def servo_sweep():
    """The paper robot under the rig actuation and 400 servo offsets within +-3 mm."""
    loaded = Robot.load("paper_triangular_2stage")
    robot = Robot(loaded.topology, fast.reference(loaded.module), backend="numpy")
    rig = robot.solve(RIG, guess=robot.solve())
    assert rig.converged
    p_rig = robot.input_vector(robot.effective_topology(RIG, rig))
    rng = np.random.default_rng(3)
    p_batch = np.tile(p_rig, (400, 1))
    for name in ("a1.length", "a2.length", "a3.length"):
        p_batch[:, robot.module.INPUT_NAMES.index(name)] += rng.uniform(-0.003, 0.003, 400)
    return loaded, robot, rig, p_batch


@pytest.mark.slow  # compiles the kernels (tens of seconds)
@needs_numba
def test_batched_newton_matches_numpy(servo_sweep):
    loaded, numpy_robot, rig, p_batch = servo_sweep
    ref = fast.reference(loaded.module)
    comp = fast.accelerate(ref)
    x0 = np.tile(rig.x, (p_batch.shape[0], 1))
    xr, cr, nr = batch.newton_batch_numpy(ref, p_batch, x0, 1e-8, 30)
    xc, nc = comp.newton_batch(x0, p_batch, 1e-8, 30, batch.CHORD_RATE)
    assert cr.all() and np.array_equal(cr, nc < 1e-8)
    close(xc, xr)
    # anchored (the batch seeded by solved configurations): same anchors, same iteration
    anchors = batch._anchors(numpy_robot.system, p_batch, x0, 1e-8, 30)
    assert anchors is not None and anchors.x.shape[0] >= 10
    xr, cr, _ = batch.newton_batch_numpy(ref, p_batch, x0, 1e-8, 30, anchors)
    xc, nc = comp.newton_batch(x0, p_batch, 1e-8, 30, batch.CHORD_RATE, anchors)
    assert cr.all() and np.array_equal(cr, nc < 1e-8)
    close(xc, xr)


@pytest.mark.slow  # compiles the kernels (tens of seconds)
@needs_numba
def test_solve_batch_same_answers_on_both_backends(servo_sweep):
    loaded, numpy_robot, rig, p_batch = servo_sweep
    compiled_robot = Robot(loaded.topology, fast.reference(loaded.module), backend="numba")
    xn, cn, _ = numpy_robot.solve_batch(p_batch, rig.x)
    xc, cc, _ = compiled_robot.solve_batch(p_batch, rig.x)
    assert cn.all() and np.array_equal(cn, cc)
    close(xc, xn)
    assert np.array_equal(numpy_robot.last_batch_slack, compiled_robot.last_batch_slack)
    # every batched answer is an equilibrium by the NumPy residual (an independent check
    # of the compiled iteration's convergence test)
    scale = solver.row_scale(numpy_robot.module, p_batch)
    res = numpy_robot.module.residual_batch(xc, p_batch) * scale
    assert float(np.abs(res).max()) < 1e-8
    # and matches a single certified solve of a few of them
    names = ("a1.length", "a2.length", "a3.length")
    idx = [numpy_robot.module.INPUT_NAMES.index(n) for n in names]
    for k in (0, 17, 399):
        over = dict(RIG, **{n: float(p_batch[k, i]) for n, i in zip(names, idx)})
        one = numpy_robot.solve(over, guess=rig, stability=False)
        assert one.converged and one.certificate.passed
        np.testing.assert_allclose(one.x[: loaded.module.NQ], xc[k, : loaded.module.NQ], atol=1e-8)


@pytest.mark.slow  # compiles the kernels (tens of seconds)
@needs_numba
def test_robot_solve_and_ik_agree_on_both_backends():
    loaded = Robot.load("paper_triangular_2stage")
    ref = fast.reference(loaded.module)
    a = Robot(loaded.topology, ref, backend="numpy")
    b = Robot(loaded.topology, ref, backend="numba")
    assert fast.backend_name(a.module) == "numpy" and fast.backend_name(b.module) == "numba"
    ra, rb = a.solve(), b.solve()
    assert ra.converged and rb.converged and rb.certificate.passed
    np.testing.assert_allclose(rb.x, ra.x, rtol=0, atol=1e-9)
    rig_a, rig_b = a.solve(RIG, guess=ra), b.solve(RIG, guess=rb)
    moved = a.solve(
        {
            **RIG,
            "a1.length": rig_a.inputs["a1.length"] - 0.004,
            "a2.length": rig_a.inputs["a2.length"] + 0.002,
        },
        guess=rig_a,
    )
    assert moved.converged
    target = {k: moved.coordinates[k] for k in ("plate.x", "plate.y", "plate.rot_z")}
    ia = a.ik(target=target, overrides=RIG, guess=rig_a)
    ib = b.ik(target=target, overrides=RIG, guess=rig_b)
    assert ia.converged and ib.converged
    np.testing.assert_allclose(ib.x, ia.x, rtol=0, atol=1e-8)


def test_backend_choice(monkeypatch):
    loaded = Robot.load("snelson_p3")
    ref = fast.reference(loaded.module)
    assert fast.select(ref, "numpy") is ref
    monkeypatch.setenv(fast.BACKEND_ENV, "fortran")
    with pytest.raises(PrismgenError, match="PRISMGEN_BACKEND must be one of"):
        fast.select(ref)
    monkeypatch.setenv(fast.BACKEND_ENV, "numpy")
    assert Robot(loaded.topology, ref).module is ref
    if fast.numba_version() is None:
        monkeypatch.setenv(fast.BACKEND_ENV, "numba")
        with pytest.raises(PrismgenError, match="numba cannot be imported"):
            fast.select(ref)
        return
    # auto: batched functions compiled; single configurations compiled once this machine
    # has compiled them (never before a first use pays the compilation)
    monkeypatch.setenv(fast.BACKEND_ENV, "auto")
    view = fast.select(ref)
    if fast.compiled_before(ref):
        assert fast.backend_name(view) == "numba"
    else:
        assert fast.backend_name(view) == "numba-batch"
        assert view.residual is ref.residual and view.residual_batch is not ref.residual_batch
    assert fast.backend_name(fast.select(ref, "numba")) == "numba"


def test_paper_formulation_stays_numpy():
    from prismgen.paper.robot import PaperRobot

    robot = load("paper_triangular_2stage", formulation="paper")
    assert isinstance(robot, PaperRobot)
    assert not fast.supports(robot.module)
    assert fast.select(robot.module, "auto") is robot.module


@needs_numba
def test_kernel_files_live_in_the_cache():
    loaded = Robot.load("snelson_p3")
    kmod = fast.kernels(fast.reference(loaded.module))
    path = fast.kernel_path(fast.reference(loaded.module))
    assert kmod.__file__ == str(path)
    assert path.is_relative_to(paths.user_cache_dir())
    assert path.exists()
    text = path.read_text()
    assert "BODY_SHA256 = " + loaded.module.BODY_SHA256 in text


def test_step_cap_is_the_scalar_solvers():
    assert fast.MAX_STEP == newton.MAX_STEP == solver.SolverOptions().max_step


@needs_numba
def test_native_kinematics_match_the_generated_code(tmp_path, monkeypatch):
    """The kinematics compiled from LLVM IR (kernels.native_ir) against the generated Python
    functions they are translated from (Python's float arithmetic and libm's sin, cos)."""
    import ast
    import math
    from pathlib import Path

    monkeypatch.setenv("PRISMGEN_CACHE_DIR", str(tmp_path))
    ref = fast.reference(Robot.load("paper_triangular_2stage").module)
    kmod = fast.kernels(ref)
    assert fast.NATIVE_MARK in Path(kmod.__file__).read_text()
    tree = ast.parse(Path(ref.__file__).read_text())
    namespace = {"math": math}
    exec(compile(tree, ref.__file__, "exec"), namespace)
    rng = np.random.default_rng(1)
    for gen_name, new_name in fast.KINEMATICS:
        for _ in range(5):
            q = rng.uniform(-1.0, 1.0, ref.NQ)
            want = np.array(namespace[gen_name](*q), dtype=float)
            got = np.full(want.size, np.nan)
            getattr(kmod, new_name)(q, got)
            close(got, want, rtol=1e-14)


@pytest.mark.slow  # compiles the kernels of snelson_p3 (seconds)
@needs_numba
def test_kinematics_fall_back_to_numba(tmp_path, monkeypatch):
    """Code the IR translator does not know is compiled by numba (a cfunc), same values."""
    monkeypatch.setenv("PRISMGEN_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(fast, "native_ir", lambda defs, stem: None)
    monkeypatch.setattr(fast, "_KERNELS", {})
    robot = Robot.load("snelson_p3")
    ref = fast.reference(robot.module)
    res = robot.solve()
    view = fast.accelerate(ref)
    for x, p in zip(*_points(res.x, res.p, n=3)):
        close(view.residual(x, p), ref.residual(x, p))
        for a, b in zip(
            view.residual_and_jacobians(x, p, True), ref.residual_and_jacobians(x, p, True)
        ):
            close(a, b)
    assert fast.NATIVE_MARK not in fast.kernel_path(ref).read_text()
