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


def _cse_body(exprs: list[sp.Expr], printer, indent: str = "    ") -> tuple[list[str], list[str]]:
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("c"), optimizations=None)
    lines = [f"{indent}{sym} = {printer.doprint(val)}" for sym, val in replacements]
    return lines, [printer.doprint(e) for e in reduced]


def print_function(name: str, args: list[sp.Symbol], exprs: list[sp.Expr], batch: bool) -> str:
    """Straight-line code (CSE) for exprs of the symbols args.

    Scalar form: `name(*args) -> list` of floats (math). Batched form: `name(a)` with `a` of
    shape (len(args), B...), returning an array of shape (len(exprs), B...) (numpy).
    """
    lines, outs = _cse_body(exprs, _BatchPrinter() if batch else _ScalarPrinter())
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


def _fmt_list(values) -> str:
    return "(" + ", ".join(repr(v) for v in values) + ("," if len(values) == 1 else "") + ")"
