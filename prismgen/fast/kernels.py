"""Compiled kernels for generated modules: the optional numba backend (`prismgen[fast]`).

For a general-formulation module, `kernels(module)` writes a kernel file (the module's
point kinematics rewritten to fill arrays, its tables, and prismgen/fast/template.py's
assembly and Newton loops) into the cache, keyed by the module's BODY_SHA256 and this
backend's source, and imports it. The point kinematics are compiled to an object file
beside it by llvmlite (native_ir); numba compiles each kernel on first use and keeps the
machine code beside the file (16-23 s for the paper robot, 30-38 s for P = 8, L = 3 on a
busy 2-core machine; docs/fast.md), so a topology compiles once per machine.

`select(module)` is what `Robot` calls. $PRISMGEN_BACKEND chooses:

- "auto" (the default): with numba installed, every kernel when this machine's cache holds
  the module's SCALAR_KERNELS (`compiled_before`: a solve with "numba" compiles them); else
  NumPy for single configurations, and for batches the kernels when the cache holds its
  BATCH_KERNELS (newton_batch, what a `solve_batch` compiles) or from the view's first
  batch of AUTO_MIN_BATCH configurations or more on; NumPy otherwise: a compilation costs
  seconds to tens of seconds per topology, more than a one-off solve or a small batch takes.
  docs/fast.md says the same; tests/test_auto_backend.py checks it on an empty cache.
- "numba": every kernel compiled (an error when numba is missing).
- "numpy": the generated NumPy module only.

The view's `reference` is the NumPy module, kept as the reference the tests compare the
kernels against (to 1e-12).
"""

from __future__ import annotations

import ast
import functools
import hashlib
import importlib.util
import inspect
import logging
import os
import struct
import sys
import threading
import types
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from prismgen import paths
from prismgen.errors import PrismgenError
from prismgen.model.quantities import CABLE_QUANTITIES, LAW_TABLE, LAWS
from prismgen.safeio import atomic_write_bytes, atomic_write_text
from prismgen.statics.newton import ARMIJO, MAX_STEP
from prismgen.statics.solver import LENGTH_ROW_SCALE
from prismgen.symbolic.spec import SELECTED, layout_of

log = logging.getLogger(__name__)

BACKEND_ENV = "PRISMGEN_BACKEND"
BACKENDS = ("auto", "numpy", "numba")
TEMPLATE = Path(__file__).with_name("template.py")
PLACEHOLDER_END = "# ---- end of placeholders ----\n"
KINEMATICS = (("_values", "values_full"), ("_values_nj", "values_nj"), ("_positions", "positions"))
_LOCK = threading.Lock()


@functools.cache
def numba_version() -> str | None:
    """numba's version, or None when it is not installed (read from its metadata: importing
    numba costs a few tenths of a second, paid only when a kernel is first built)."""
    if importlib.util.find_spec("numba") is None:
        return None
    try:
        from importlib.metadata import version

        return version("numba")
    except Exception:  # installed without metadata
        return "unknown"


def backend_choice(choice: str | None = None) -> str:
    """The backend asked for: `choice`, else $PRISMGEN_BACKEND ("auto" when unset)."""
    if choice is None:
        choice = os.environ.get(BACKEND_ENV, "auto")
    choice = choice.strip().lower() or "auto"
    if choice not in BACKENDS:
        raise PrismgenError(f"${BACKEND_ENV} must be one of {', '.join(BACKENDS)}, got {choice!r}")
    return choice


def enabled(choice: str | None = None) -> bool:
    """True when Robots get compiled kernels (for backend `choice`, else $PRISMGEN_BACKEND)."""
    choice = backend_choice(choice)
    if choice == "numpy":
        return False
    if numba_version() is None:
        if choice == "numba":
            raise PrismgenError(
                f"${BACKEND_ENV}=numba but numba cannot be imported: pip install 'prismgen[fast]'"
            )
        return False
    return True


def supports(module: types.ModuleType) -> bool:
    """Kernels exist for general-formulation modules (the paper formulation stays NumPy)."""
    return getattr(module, "FORMULATION", None) == "general" and hasattr(module, "_values_nj")


# ------------------------------------------------------------------------------ building
def _function_defs(source: str) -> dict[str, ast.FunctionDef]:
    tree = ast.parse(source)
    return {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}


def _array_filler(fn: ast.FunctionDef, new_name: str) -> str:
    """Rewrite a generated `def f(q0, ..., qn): try: ...; return [e0, ...]` as
    `def new_name(q, out): q0 = q[0]; ...; out[0] = e0; ...` (no exception handling:
    the kernels follow NumPy's rules, inf and nan instead of exceptions)."""
    body = fn.body
    if len(body) == 1 and isinstance(body[0], ast.Try):
        body = body[0].body
    *assigns, ret = body
    if not (isinstance(ret, ast.Return) and isinstance(ret.value, ast.List)):
        raise PrismgenError(f"unexpected generated function {fn.name}: no list returned")
    lines = [f"def {new_name}(q, out):"]
    lines += [f"    {a.arg} = q[{i}]" for i, a in enumerate(fn.args.args)]
    lines += ["    " + ast.unparse(s) for s in assigns]
    lines += [f"    out[{i}] = {ast.unparse(e)}" for i, e in enumerate(ret.value.elts)]
    if len(lines) == 1 + len(fn.args.args):
        lines.append("    pass")
    return "\n".join(lines) + "\n"


# The kinematics (straight-line code of thousands of lines) are not numba functions: numba's
# typing and lowering cost about a millisecond per operation (20 s for P = 8, L = 3), and
# an njit callee is linked into every function that calls it, where LLVM optimizes and
# emits it again at every level of calls. They are translated to LLVM IR here (the
# generated code is arithmetic, math.sin and math.cos only), compiled once by llvmlite
# (numba's own LLVM) into an object file cached beside the kernel file, and called by
# symbol from the kernels (numba.types.ExternalFunction). A function the translator does not
# know falls back to a numba cfunc called the same way. `_data` is an array's data pointer
# (C-contiguous arrays only).
_POINTER_SOURCE = """
_KINEMATICS_SIG = numba.types.void(
    numba.types.CPointer(numba.types.float64), numba.types.CPointer(numba.types.float64)
)


@intrinsic
def _data(typingctx, arr):
    if not (isinstance(arr, numba.types.Array) and arr.layout == "C"):
        return None

    def codegen(context, builder, signature, args):
        return context.make_array(arr)(context, builder, args[0]).data

    return numba.types.CPointer(arr.dtype)(arr), codegen
"""
NATIVE_MARK = "# kinematics: native (prismgen.fast.kernels.native_ir)\n"
NATIVE_OPT = 1  # LLVM level of the kinematics: as fast as 3 on them, a third of the compile


def _symbol(stem: str, new_name: str) -> str:
    return f"prismgen_{stem}_{new_name}"


def _external_kinematics(new_name: str, symbol: str) -> str:
    """The kernel file's `new_name(q, out)`: a call of the native kinematics `symbol`."""
    return (
        f"\n\n_{new_name}_x = numba.types.ExternalFunction({symbol!r}, _KINEMATICS_SIG)\n"
        f"\n\n@_jit\ndef {new_name}(q, out):\n    _{new_name}_x(_data(q), _data(out))\n"
    )


def _cfunc_kinematics(fn: ast.FunctionDef, new_name: str, symbol: str) -> str:
    """The fallback: the generated code as a numba cfunc on pointers (compiled when the
    kernel file is imported), registered as `symbol` and called like the native code."""
    return (
        '\n\n@numba.cfunc(_KINEMATICS_SIG, cache=True, error_model="numpy")\n'
        + _array_filler(fn, f"_{new_name}_c")
        + f"\n\nadd_symbol({symbol!r}, _{new_name}_c.address)\n"
        + _external_kinematics(new_name, symbol)
    )


def _double(value: float) -> str:
    """An LLVM double constant, exactly (its bits in hexadecimal)."""
    bits = struct.unpack("<Q", struct.pack("<d", float(value)))[0]
    return f"0x{bits:016X}"


class _Unsupported(Exception):
    pass


class _IRWriter:
    """One generated kinematics function as LLVM IR, operation by operation in Python's
    order, with numba's meanings: numbers are doubles (the generated integers are small),
    x ** k for an integer constant k is numba's unrolled squaring (1 / that when k < 0),
    math.sin and math.cos the llvm.sin and llvm.cos intrinsics numba calls; no fast-math,
    so LLVM keeps every rounding."""

    OPS = {ast.Add: "fadd", ast.Sub: "fsub", ast.Mult: "fmul", ast.Div: "fdiv"}
    CALLS = ("sin", "cos")

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.count = 0

    def _new(self, text: str) -> str:
        self.count += 1
        name = f"%t{self.count}"
        self.lines.append(f"  {name} = {text}")
        return name

    def _mul(self, a: str, b: str) -> str:
        return self._new(f"fmul double {a}, {b}")

    def _int_constant(self, node: ast.expr) -> int | None:
        sign = 1
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            sign, node = -1, node.operand
        if isinstance(node, ast.Constant) and type(node.value) is int:
            return sign * node.value
        return None

    def expr(self, node: ast.expr, env: dict[str, str]) -> str:
        if isinstance(node, ast.Constant) and type(node.value) in (int, float):
            return _double(node.value)
        if isinstance(node, ast.Name) and node.id in env:
            return env[node.id]
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            if isinstance(node.operand, ast.Constant) and type(node.operand.value) in (int, float):
                return _double(-node.operand.value)
            return self._new(f"fneg double {self.expr(node.operand, env)}")
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            k = self._int_constant(node.right)
            if k is None or abs(k) > 64:
                raise _Unsupported(ast.unparse(node))
            val, res, invert, k = self.expr(node.left, env), None, k < 0, abs(k)
            while k:  # numba.cpython.numbers.static_power_impl
                if k & 1:
                    res = val if res is None else self._mul(res, val)
                k >>= 1
                if k:
                    val = self._mul(val, val)
            res = _double(1.0) if res is None else res
            return self._new(f"fdiv double {_double(1.0)}, {res}") if invert else res
        if isinstance(node, ast.BinOp) and type(node.op) in self.OPS:
            a = self.expr(node.left, env)
            b = self.expr(node.right, env)
            return self._new(f"{self.OPS[type(node.op)]} double {a}, {b}")
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and isinstance(node.func.value, ast.Name)
            and node.func.value.id == "math"
            and node.func.attr in self.CALLS
            and len(node.args) == 1
            and not node.keywords
        ):
            a = self.expr(node.args[0], env)
            return self._new(f"call double @llvm.{node.func.attr}.f64(double {a})")
        raise _Unsupported(ast.unparse(node))

    def function(self, fn: ast.FunctionDef, symbol: str) -> str:
        body = fn.body
        if len(body) == 1 and isinstance(body[0], ast.Try):
            body = body[0].body
        *assigns, ret = body
        if not (isinstance(ret, ast.Return) and isinstance(ret.value, ast.List)):
            raise _Unsupported(f"{fn.name}: no list returned")
        env: dict[str, str] = {}
        for i, a in enumerate(fn.args.args):
            self.lines.append(f"  %pq{i} = getelementptr inbounds double, ptr %q, i64 {i}")
            self.lines.append(f"  %q{i} = load double, ptr %pq{i}")
            env[a.arg] = f"%q{i}"
        for stmt in assigns:
            if not (
                isinstance(stmt, ast.Assign)
                and len(stmt.targets) == 1
                and isinstance(stmt.targets[0], ast.Name)
            ):
                raise _Unsupported(ast.unparse(stmt))
            env[stmt.targets[0].id] = self.expr(stmt.value, env)
        for i, elt in enumerate(ret.value.elts):
            value = self.expr(elt, env)
            self.lines.append(f"  %po{i} = getelementptr inbounds double, ptr %out, i64 {i}")
            self.lines.append(f"  store double {value}, ptr %po{i}")
        text = "\n".join(self.lines)
        self.lines = []
        return f"define void @{symbol}(ptr %q, ptr %out) {{\nentry:\n{text}\n  ret void\n}}\n"


def native_ir(defs: dict[str, ast.FunctionDef], stem: str) -> str | None:
    """The LLVM IR module of the kinematics (symbols named after the kernel file), or None
    when the generated code holds something the translator does not know."""
    writer = _IRWriter()
    parts = [f"declare double @llvm.{f}.f64(double)\n" for f in _IRWriter.CALLS]
    try:
        for gen_name, new_name in KINEMATICS:
            parts.append(writer.function(defs[gen_name], _symbol(stem, new_name)))
    except _Unsupported as exc:
        log.info("kinematics of %s compiled by numba (not translated: %s)", stem, exc)
        return None
    return "\n".join(parts)


@functools.cache
def _target_machine():  # noqa: ANN202
    import llvmlite
    import llvmlite.binding as llvm

    llvm.initialize_native_target()
    llvm.initialize_native_asmprinter()
    cpu, features = llvm.get_host_cpu_name(), llvm.get_host_cpu_features().flatten()
    tm = llvm.Target.from_default_triple().create_target_machine(
        cpu=cpu, features=features, opt=NATIVE_OPT, reloc="pic", codemodel="default"
    )
    key = hashlib.sha256(f"{llvmlite.__version__} {tm.triple} {cpu} {features}".encode())
    return tm, key.hexdigest()[:12]


def native_object(ir: str) -> bytes:
    """The kinematics' IR compiled to an object file for this machine's CPU."""
    import llvmlite.binding as llvm

    tm, _key = _target_machine()
    module = llvm.parse_assembly(ir)
    module.triple = tm.triple
    module.data_layout = str(tm.target_data)
    module.verify()
    builder = llvm.create_pass_builder(tm, llvm.create_pipeline_tuning_options(NATIVE_OPT))
    builder.getModulePassManager().run(module, builder)
    return tm.emit_object(module)


_ENGINES: dict[str, object] = {}  # the loaded kinematics (their machine code lives there)


def _load_native(mod: types.ModuleType, path: Path) -> bool:
    """Build (once per machine) and load the kernel file's native kinematics, their symbols
    registered for the kernels; False when they are not translatable (numba compiles them)."""
    import llvmlite.binding as llvm

    stem = path.stem
    if stem in _ENGINES:
        return True
    tm, cpu_key = _target_machine()
    obj_path = path.with_name(f"{stem}.{cpu_key}.o")
    if obj_path.exists():
        data = obj_path.read_bytes()
    else:
        ir = native_ir(_function_defs(Path(mod.__file__).read_text()), stem)
        if ir is None:
            return False
        data = native_object(ir)
        atomic_write_bytes(obj_path, data, what="kinematics object")
    engine = llvm.create_mcjit_compiler(llvm.parse_assembly(""), tm)
    engine.add_object_file(llvm.ObjectFileRef.from_data(data))
    engine.finalize_object()
    for _gen, new_name in KINEMATICS:
        symbol = _symbol(stem, new_name)
        address = engine.get_function_address(symbol)
        if not address:
            raise PrismgenError(f"{obj_path} lacks {symbol}: delete it to rebuild it")
        llvm.add_symbol(symbol, address)
    _ENGINES[stem] = engine
    return True


def _int_array(values) -> str:  # noqa: ANN001
    return f"np.array({[int(v) for v in np.asarray(values).ravel()]!r}, dtype=np.intp)"


def _int_matrix(values) -> str:  # noqa: ANN001
    rows = np.asarray(values, dtype=np.intp)
    return f"np.array({rows.tolist()!r}, dtype=np.intp).reshape({rows.shape!r})"


def _tables(mod: types.ModuleType) -> str:
    """The module's tables as the kernel file's constants (frozen into the machine code)."""
    asm = mod.ASSEMBLY  # prismgen.symbolic.runtime.GeneralAssembly
    layout = layout_of(mod)
    nq, np_, nsc = mod.NQ, mod.NP, asm.nsc
    j_idx = np.asarray(asm.j_idx)
    h_idx = np.asarray(asm.h_idx)
    h_ab = h_idx % (nq * nq)
    seg_a, seg_b = np.asarray(asm.seg_a), np.asarray(asm.seg_b)
    # the coordinate columns on which each segment's end points depend
    j_point = j_idx // (3 * nq)
    point_cols = [sorted({int(c) for c in j_idx[j_point == k] % nq}) for k in range(np_)]
    seg_cols = [sorted(set(point_cols[a]) | set(point_cols[b])) for a, b in zip(seg_a, seg_b)]
    seg_ptr = np.cumsum([0] + [len(c) for c in seg_cols])
    mass_k, mass_i, mass_w = [], [], []
    for k, entries in enumerate(mod.POINT_MASS_MAP):
        for j, w in entries:
            mass_k.append(k)
            mass_i.append(j)
            mass_w.append(float(w))
    nh_values = int(np.max(mod.H_SRC)) + 1 if len(mod.H_SRC) else 0
    lines = [
        f"NQ = {nq}",
        f"NB = {mod.NB}",
        f"NC = {mod.NC}",
        f"NP = {np_}",
        f"NX = {mod.NX}",
        f"NI = {mod.NI}",
        f"N_N = {mod.N_N}",
        f"N_J = {mod.N_J}",
        f"NV = {mod.N_N + mod.N_J + nh_values}",
        f"NSEG = {len(seg_a)}",
        f"NSC = {nsc}",
        f"NH = {len(h_idx)}",
        f"NM = {len(mass_k)}",
        f"G0 = {int(layout.gravity.start)}",
        f"NL = {len(layout.laws)}",
        f"HELD_LAW = {layout.law_index('length')}",
        f"SELECTED = {SELECTED!r}",
        f"MAXM = {max([len(c) for c in seg_cols] + [1])}",
        f"LENGTH_ROW_SCALE = {float(LENGTH_ROW_SCALE)!r}",
        f"MAX_STEP = {float(MAX_STEP)!r}",
        f"ARMIJO = {float(ARMIJO)!r}",
        f"J_ROW = {_int_array(j_idx // nq)}",
        f"J_COL = {_int_array(j_idx % nq)}",
        f"H_ROW = {_int_array(h_idx // (nq * nq))}",
        f"H_A = {_int_array(h_ab // nq)}",
        f"H_B = {_int_array(h_ab % nq)}",
        f"H_SRC = {_int_array(np.asarray(mod.H_SRC) + mod.N_N + mod.N_J)}",
        f"SEG_A = {_int_array(seg_a)}",
        f"SEG_B = {_int_array(seg_b)}",
        f"SEG_CABLE = {_int_array(asm.seg_cable)}",
        f"SEL = {_int_matrix(layout.selectors if mod.NC else np.zeros((1, len(LAWS))))}",
        f"VAL = {_int_matrix(layout.values if mod.NC else np.zeros((1, len(CABLE_QUANTITIES))))}",
        f"SEG_PTR = {_int_array(seg_ptr)}",
        f"SEG_COLS = {_int_array([c for cols in seg_cols for c in cols] or [0])}",
        f"MASS_K = {_int_array(mass_k or [0])}",
        f"MASS_I = {_int_array(mass_i or [0])}",
        f"MASS_W = np.array({mass_w or [0.0]!r})",
        f"CLOSURE_LEN = np.array({[float(v) for v in asm.closure_len] or [0.0]!r})",
    ]
    return "\n".join(lines) + "\n"


def _law_functions() -> list:
    """(name, residual, partials) of every law, in layout order."""
    return [(name, LAW_TABLE[name].residual, LAW_TABLE[name].partials) for name in LAWS]


def law_source() -> str:
    """The cable laws of prismgen.model.quantities.LAW_TABLE in the kernel file: each law's
    own residual and partials (plain arithmetic, compiled as they are) and `_cable_law`,
    the weighted sum over the laws that the assembly calls for each cable."""
    nv = len(CABLE_QUANTITIES)
    vals = ", ".join(f"v{j}" for j in range(nv))
    out = []
    for k, (_name, res, par) in enumerate(_law_functions()):
        out += [inspect.getsource(res), inspect.getsource(par)]
        out.append(f"_LAW{k}_R = _jit({res.__name__})\n_LAW{k}_P = _jit({par.__name__})\n")
    residual = [
        "@_jit",
        "def _cable_law_residual(p, c, t, L):",
        '    """Cable c\'s law row at tension t and length L (sum_k w_k r_k)."""',
    ]
    residual += [f"    v{j} = p[VAL[c, {j}]]" for j in range(nv)]
    residual.append("    r = 0.0")
    residual += [f"    r += p[SEL[c, {k}]] * _LAW{k}_R(t, L, {vals})" for k in range(len(LAWS))]
    residual.append("    return r")
    out.append("\n".join(residual) + "\n")
    body = [
        "@_jit",
        "def _cable_law(p, c, t, L):",
        '    """Cable c\'s law row at tension t and length L: (r, dr/dt, dr/dL)."""',
    ]
    body += [f"    v{j} = p[VAL[c, {j}]]" for j in range(nv)]
    body += ["    r = 0.0", "    dt = 0.0", "    dl = 0.0"]
    for k in range(len(LAWS)):
        body += [
            f"    w = p[SEL[c, {k}]]",
            f"    pt, pl, pv = _LAW{k}_P(t, L, {vals})",
            f"    r += w * _LAW{k}_R(t, L, {vals})",
            "    dt += w * pt",
            "    dl += w * pl",
        ]
    body.append("    return r, dt, dl")
    # its own function (no flag): a constant flag would compile the laws twice
    body += [
        "",
        "",
        "@_jit",
        "def _cable_law_inputs(p, c, t, L, jp, row):",
        '    """Cable c\'s columns of d r / d p at tension t and length L into jp[row]',
        '    (selectors: each law\'s residual; values: the weighted partials)."""',
    ]
    body += [f"    v{j} = p[VAL[c, {j}]]" for j in range(nv)]
    for k in range(len(LAWS)):
        body += [
            f"    w = p[SEL[c, {k}]]",
            f"    jp[row, SEL[c, {k}]] = _LAW{k}_R(t, L, {vals})",
            f"    pt, pl, pv = _LAW{k}_P(t, L, {vals})",
        ]
        body += [f"    jp[row, VAL[c, {j}]] += w * pv[{j}]" for j in range(nv)]
    return "\n\n".join(out) + "\n\n" + "\n".join(body) + "\n"


def _template_body() -> str:
    text = TEMPLATE.read_text()
    head, sep, body = text.partition(PLACEHOLDER_END)
    if not sep:
        raise PrismgenError(f"{TEMPLATE} lacks its placeholder end marker")
    return body


@functools.cache
def _backend_sha256() -> str:
    h = hashlib.sha256()
    h.update(TEMPLATE.read_bytes())
    h.update(Path(__file__).read_bytes())
    h.update(law_source().encode())  # the laws' own code (prismgen.model.quantities)
    h.update(str(numba_version()).encode())
    return h.hexdigest()


def kernel_source(mod: types.ModuleType, compiled: bool = True) -> str:
    """The kernel file's text for a generated module. With compiled=False the decorators
    are the identity (the same code, run by the Python interpreter)."""
    text = Path(mod.__file__).read_text()
    defs = _function_defs(text)
    missing = [name for name, _ in KINEMATICS if name not in defs]
    if missing:
        raise PrismgenError(f"{mod.__file__} lacks {', '.join(missing)}: regenerate it")
    if compiled:
        header = (
            "import math\n\nimport numba\nimport numpy as np\n"
            "from llvmlite.binding import add_symbol\n"
            "from numba.extending import intrinsic\n\n"
            '_jit = numba.njit(cache=True, error_model="numpy", nogil=True)\n' + _POINTER_SOURCE
        )
    else:
        header = "import math\n\nimport numpy as np\n\n\ndef _jit(f):\n    return f\n"
    stem = kernel_path(mod).stem
    native = compiled and native_ir(defs, stem) is not None
    parts = [
        f"# Compiled kernels by prismgen.fast.kernels for {Path(mod.__file__).name}\n"
        f"# BODY_SHA256 = {getattr(mod, 'BODY_SHA256', '?')}\n"
        f"# BACKEND_SHA256 = {_backend_sha256()}\n" + (NATIVE_MARK if native else ""),
        header,
        _tables(mod),
    ]
    for gen_name, new_name in KINEMATICS:
        if native:
            parts.append(_external_kinematics(new_name, _symbol(stem, new_name)))
        elif compiled:
            parts.append(_cfunc_kinematics(defs[gen_name], new_name, _symbol(stem, new_name)))
        else:
            parts.append("\n\n@_jit\n" + _array_filler(defs[gen_name], new_name))
    parts.append("\n\n" + law_source())
    parts.append(_template_body())
    return "\n".join(parts)


def kernel_dir() -> Path:
    return paths.user_cache_dir() / "kernels"


def kernel_path(mod: types.ModuleType) -> Path:
    body = (
        getattr(mod, "BODY_SHA256", None)
        or hashlib.sha256(Path(mod.__file__).read_bytes()).hexdigest()
    )
    key = hashlib.sha256((body + _backend_sha256()).encode()).hexdigest()[:20]
    return kernel_dir() / f"k_{key}.py"


_KERNELS: dict[str, types.ModuleType] = {}


def kernels(mod: types.ModuleType) -> types.ModuleType:
    """The compiled-kernel module for a generated module (written and imported once)."""
    path = kernel_path(mod)
    key = str(path)
    with _LOCK:
        cached = _KERNELS.get(key)
        if cached is not None:
            return cached
        if not path.exists():
            path.parent.mkdir(parents=True, exist_ok=True)
            # atomic: processes sharing the cache never see half a file
            atomic_write_text(path, kernel_source(mod), what="kernel file")
        if NATIVE_MARK in path.read_text():
            _load_native(mod, path)  # before the kernels that call them are compiled or loaded
        name = f"prismgen_kernels_{path.stem}"
        spec = importlib.util.spec_from_file_location(name, path)
        assert spec and spec.loader
        kmod = importlib.util.module_from_spec(spec)
        sys.modules[name] = kmod  # numba's cache locates functions through their module
        spec.loader.exec_module(kmod)
        for fn, row_args in ROW_KERNELS.items():
            setattr(kmod, fn, _by_rows(getattr(kmod, fn), row_args))
        _KERNELS[key] = kmod
        return kmod


# The batched kernels and how many of their leading arguments are indexed by row. They are
# serial numba functions that release the GIL; kernels() wraps each so that a batch of
# PARALLEL_MIN_ROWS or more is split into contiguous row ranges run on a pool of
# $NUMBA_NUM_THREADS threads (default: one per CPU), the results put back in row order.
# numba's parallel=True (parfor) did the same with prange but cost more compile time than
# all the rest of the kernels.
ROW_KERNELS = {
    "residual_batch": 2,
    "jacobians_batch": 2,
    "cable_lengths_batch": 1,
    "newton_batch": 2,
    "anchor_data": 2,
}
PARALLEL_MIN_ROWS = 64
_POOL: list = []


def row_threads() -> int:
    """Threads the batched kernels use: $NUMBA_NUM_THREADS, else one per CPU."""
    import numba

    return max(1, int(numba.config.NUMBA_NUM_THREADS))


def _pool():  # noqa: ANN202
    with _LOCK:
        if not _POOL:
            _POOL.append(
                ThreadPoolExecutor(max_workers=row_threads(), thread_name_prefix="prismgen-kernel")
            )
        return _POOL[0]


def _by_rows(kernel, row_args: int):  # noqa: ANN001, ANN202
    """`kernel` run on row ranges in parallel (see ROW_KERNELS); the numba function itself
    is the wrapper's `rows`."""

    @functools.wraps(kernel, updated=())
    def run(*args):  # noqa: ANN002, ANN202
        rows = args[0].shape[0]
        threads = row_threads()
        if threads == 1 or rows < PARALLEL_MIN_ROWS:
            return kernel(*args)
        n = min(4 * threads, rows // (PARALLEL_MIN_ROWS // 2))
        bounds = [rows * i // n for i in range(n + 1)]
        rest = args[row_args:]
        parts = [
            _pool().submit(kernel, *(a[lo:hi] for a in args[:row_args]), *rest)
            for lo, hi in zip(bounds[:-1], bounds[1:])
        ]
        parts = [f.result() for f in parts]
        if isinstance(parts[0], tuple):
            return tuple(np.concatenate(z) for z in zip(*parts))
        return np.concatenate(parts)

    run.rows = kernel
    return run


# ------------------------------------------------------------------------------ the view
SCALAR_FUNCTIONS = (
    "residual",
    "residual_and_jacobians",
    "residual_D_unknowns",
    "residual_D_inputs",
    "cable_lengths",
)


SCALAR_KERNELS = ("residual", "residual_and_jacobians")
# what a solve_batch compiles (it does not call residual_batch): a large batch under "auto"
# compiles it, and later Robots of the module use the batched kernels from then on
BATCH_KERNELS = ("newton_batch",)


def compiled_before(mod: types.ModuleType, functions: tuple[str, ...] = SCALAR_KERNELS) -> bool:
    """True when this machine's cache holds the machine code of these kernels of the module
    (by default the single-configuration ones)."""
    path = kernel_path(mod)
    cache = path.parent / "__pycache__"
    return all(any(cache.glob(f"{path.stem}.{fn}-*.nbi")) for fn in functions)


AUTO_MIN_BATCH = 100_000  # "auto" compiles for a batch this large (the compilation pays)


def _accelerated(mod: types.ModuleType, scalar: bool) -> types.ModuleType:
    """A module object with the generated module's names, its hot functions compiled
    (the single-configuration ones only with `scalar`)."""
    view = types.ModuleType(mod.__name__ + "__numba", mod.__doc__)
    view.__dict__.update({n: v for n, v in mod.__dict__.items() if not n.startswith("__")})
    view.__file__ = mod.__file__
    view.BACKEND = "numba" if scalar else "numba-batch"
    view.reference = mod
    built: list[types.ModuleType] = []

    def get_kernels() -> types.ModuleType:
        """The kernel module, written and imported on first use."""
        if not built:
            try:
                built.append(kernels(mod))
            except PrismgenError:
                raise
            except Exception as exc:  # numba missing parts, or broken against this NumPy
                raise PrismgenError(
                    f"compiled kernels for {mod.__file__} could not be built "
                    f"({type(exc).__name__}: {exc}); set {BACKEND_ENV}=numpy to use NumPy"
                ) from exc
        return built[0]

    view.get_kernels = get_kernels
    # batched kernels in use: always with "numba"; in "auto" when this machine has compiled
    # them before (looked up once, here), else from the first batch large enough to pay
    ready = [scalar or compiled_before(mod, BATCH_KERNELS)]

    def compiled_for(rows: int) -> bool:
        """Whether a batch of `rows` configurations uses the compiled kernels: always once
        this view has used them, else when the batch has AUTO_MIN_BATCH rows or more."""
        if not ready[0] and rows >= AUTO_MIN_BATCH:
            ready[0] = True
        return ready[0]

    view.compiled_for = compiled_for
    nx, ni = mod.NX, mod.NI
    modes = {False: 0, None: 0, True: 1, "cables": 2}

    # the kernels get C-contiguous writable float arrays: a read-only one (np.broadcast_to's
    # view) would compile every kernel it reaches a second time (np.require is ten times
    # slower than this on a single configuration)
    def as_x(x):  # noqa: ANN001, ANN202
        x = np.ascontiguousarray(x, dtype=float)
        return x if x.flags.writeable else x.copy()

    def batch_args(x, p):  # noqa: ANN001, ANN202
        x = as_x(np.atleast_2d(x))
        return x, as_x(np.broadcast_to(np.asarray(p, dtype=float), x.shape[:1] + (ni,)))

    def residual(x, p):  # noqa: ANN001, ANN202
        return get_kernels().residual(as_x(x), as_x(p))

    def residual_and_jacobians(x, p, inputs=False):  # noqa: ANN001, ANN202
        r, jx, jp = get_kernels().residual_and_jacobians(as_x(x), as_x(p), modes[inputs])
        return (r, jx) if not modes[inputs] else (r, jx, jp)

    def residual_D_unknowns(x, p):  # noqa: ANN001, ANN202, N802
        return get_kernels().residual_and_jacobians(as_x(x), as_x(p), 0)[1]

    def residual_D_inputs(x, p):  # noqa: ANN001, ANN202, N802
        return get_kernels().residual_and_jacobians(as_x(x), as_x(p), 1)[2]

    def residual_batch(x, p):  # noqa: ANN001, ANN202
        if not compiled_for(np.shape(x)[0] if np.ndim(x) == 2 else 1):
            return mod.residual_batch(x, p)
        return get_kernels().residual_batch(*batch_args(x, p))

    def residual_D_unknowns_batch(x, p):  # noqa: ANN001, ANN202, N802
        if not compiled_for(np.shape(x)[0] if np.ndim(x) == 2 else 1):
            return mod.residual_D_unknowns_batch(x, p)
        return get_kernels().jacobians_batch(*batch_args(x, p), 0)

    def residual_D_inputs_batch(x, p):  # noqa: ANN001, ANN202, N802
        if not compiled_for(np.shape(x)[0] if np.ndim(x) == 2 else 1):
            return mod.residual_D_inputs_batch(x, p)
        return get_kernels().jacobians_batch(*batch_args(x, p), 1)

    def cable_lengths(q):  # noqa: ANN001, ANN202
        return get_kernels().cable_lengths(as_x(q))

    def cable_lengths_batch(q):  # noqa: ANN001, ANN202
        if not compiled_for(np.shape(q)[0] if np.ndim(q) == 2 else 1):
            return mod.cable_lengths_batch(q)
        return get_kernels().cable_lengths_batch(as_x(np.atleast_2d(q)))

    def newton_batch(x, p, tol: float, max_iter: int, rate: float, anchors=None):  # noqa: ANN001, ANN202
        """Newton on every row of x (B, NX) at inputs p (B, NI), as
        prismgen.statics.batch.newton_batch_numpy; anchors: prismgen.statics.batch.Anchors (equilibria
        whose factorized Jacobians and tangent predictors seed the rows). Returns
        (x, norms)."""
        x, p = batch_args(x, p)
        x = x.copy()
        if anchors is None:
            lu, piv = np.zeros((0, nx, nx)), np.zeros((0, nx), dtype=np.intp)
            ax, ap, tan = np.zeros((0, nx)), np.zeros((0, ni)), np.zeros((0, nx, 0))
            cols, inv_span = np.zeros(0, dtype=np.intp), np.zeros(0)
        else:
            lu, piv, ax, ap = anchors.lu, anchors.piv, anchors.x, anchors.p
            tan, cols, inv_span = anchors.tangent, anchors.cols, anchors.inv_span
        norms = get_kernels().newton_batch(
            x, p, float(tol), int(max_iter), float(rate), lu, piv, ax, ap, tan, cols, inv_span
        )
        return x, norms

    for fn in (
        residual,
        residual_and_jacobians,
        residual_D_unknowns,
        residual_D_inputs,
        cable_lengths,
        residual_batch,
        residual_D_unknowns_batch,
        residual_D_inputs_batch,
        cable_lengths_batch,
        newton_batch,
    ):
        if fn.__name__ in SCALAR_FUNCTIONS and not scalar:
            continue
        fn.__doc__ = (getattr(mod, fn.__name__, None) or fn).__doc__
        setattr(view, fn.__name__, fn)
    return view


def accelerate(mod: types.ModuleType, scalar: bool = True) -> types.ModuleType:
    """The compiled view of a generated module (whatever $PRISMGEN_BACKEND says); with
    scalar=False only the batched functions are compiled ones."""
    if getattr(mod, "BACKEND", None) == "numba":
        return mod
    mod = reference(mod)
    if numba_version() is None:
        raise PrismgenError("numba cannot be imported: pip install 'prismgen[fast]'")
    if not supports(mod):
        raise PrismgenError(f"no compiled kernels for {mod.__file__} (not the general formulation)")
    return _accelerated(mod, scalar)


def select(mod: types.ModuleType, choice: str | None = None) -> types.ModuleType:
    """The module Robots use for backend `choice` (else $PRISMGEN_BACKEND; see the module's
    docstring)."""
    choice = backend_choice(choice)
    mod_backend = getattr(mod, "BACKEND", "numpy")
    if choice == "numpy":
        return reference(mod)
    if mod_backend != "numpy" or not supports(mod) or not enabled(choice):
        return mod
    try:
        if choice == "numba":
            return accelerate(mod, scalar=True)
        return accelerate(mod, scalar=compiled_before(mod))
    except PrismgenError:
        raise
    except Exception as exc:  # a kernel that does not build must not stop a solve
        if choice == "numba":
            raise PrismgenError(f"compiled kernels for {mod.__file__} failed: {exc}") from exc
        log.warning("compiled kernels unavailable for %s (%s): using NumPy", mod.__file__, exc)
        return mod


def reference(mod: types.ModuleType) -> types.ModuleType:
    """The NumPy module behind a (possibly accelerated) module."""
    return getattr(mod, "reference", mod)


def backend_name(mod: types.ModuleType) -> str:
    return getattr(mod, "BACKEND", "numpy")
