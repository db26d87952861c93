"""The code printer: sympy expressions -> straight-line Python (scalar, math) or NumPy (batched).

Every formulation prints its generated functions with `print_function`; the printed code
imports only math and numpy. This module knows nothing of topologies or of the runtime.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter


class _ScalarPrinter(PythonCodePrinter):
    def _print_Float(self, expr):  # full precision, plain literal
        return repr(float(expr))


class _BatchPrinter(NumPyPrinter):
    def _print_Float(self, expr):
        return repr(float(expr))


def _cse_body(
    exprs: list[sp.Expr], printer, indent: str = "    ", prefix: str = "c"
) -> tuple[list[str], list[str]]:
    # order="none": keep the input order (deterministic; skips the canonical sort, ~30% faster)
    replacements, reduced = sp.cse(
        exprs, symbols=sp.numbered_symbols(prefix), optimizations=None, order="none"
    )
    lines = [f"{indent}{sym} = {printer.doprint(val)}" for sym, val in replacements]
    return lines, [printer.doprint(e) for e in reduced]


def print_function(
    name: str,
    args: list[sp.Symbol],
    exprs: list[sp.Expr],
    batch: bool,
    defs: list[tuple[sp.Symbol, sp.Expr]] = (),
) -> str:
    """Straight-line code (CSE) for exprs of the symbols args.

    Scalar form: `name(*args) -> list` of floats (math). Batched form: `name(a)` with `a` of
    shape (len(args), B...), returning an array of shape (len(exprs), B...) (numpy).
    `defs` are intermediate symbols (in order, each an expression of args and earlier defs)
    that `exprs` may use; those that no expression needs are left out.
    """
    printer = _BatchPrinter() if batch else _ScalarPrinter()
    defs = _needed(defs, exprs)
    lines: list[str] = []
    if defs:  # the intermediates first (their own CSE), then the outputs that use them
        def_lines, def_outs = _cse_body([e for _, e in defs], printer, prefix="d")
        lines = def_lines + [f"    {sym} = {out}" for (sym, _), out in zip(defs, def_outs)]
    main_lines, outs = _cse_body(list(exprs), printer)
    lines += main_lines
    names = ", ".join(str(a) for a in args)
    if batch:
        head = [f"def {name}(a):"] + ([f"    ({names},) = a"] if args else [])
        tail = [f"    out = numpy.empty(({len(outs)},) + numpy.shape(a)[1:])"]
        tail += [f"    out[{i}] = {o}" for i, o in enumerate(outs)]
        tail.append("    return out")
    else:
        # math raises at non-finite or degenerate input where NumPy gives nan: do the same
        head = [f"def {name}({names}):", "    try:"]
        lines = ["    " + ln for ln in lines]
        tail = ["        return [", *[f"            {o}," for o in outs], "        ]"]
        tail += [
            "    except (ValueError, OverflowError, ZeroDivisionError):",
            f"        return [math.nan] * {len(outs)}",
        ]
    return "\n".join(head + lines + tail) + "\n"


def _needed(defs, exprs) -> list:
    """The defs that exprs use, directly or through later defs, in their order."""
    need: set = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
    keep = []
    for sym, expr in reversed(list(defs)):
        if sym in need:
            keep.append((sym, expr))
            need |= expr.free_symbols
    return keep[::-1]


def fmt_list(values) -> str:
    return "(" + ", ".join(repr(v) for v in values) + ("," if len(values) == 1 else "") + ")"
