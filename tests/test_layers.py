"""The package's layers: data flows one way, from the YAML model to the result.

- The import-linter `layers` contract of pyproject.toml holds (as `lint-imports` in .ci/run).
- No import cycle among prismgen's modules, counting imports inside functions (which
  import-linter counts too, but a cycle inside one layer it allows).
- No module imports a private name of another (`from prismgen.x import _y`, or `x._y` on a
  prismgen module it imported).
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import networkx as nx
from importlinter import cli as importlinter_cli

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "prismgen"


def _modules() -> dict[str, Path]:
    """Dotted name -> file of every module of the package (a package is its __init__.py)."""
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(ROOT).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _absolute(module: str, path: Path, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    package = module.split(".") if path.name == "__init__.py" else module.split(".")[:-1]
    base = package[: len(package) - node.level + 1]
    return ".".join(base + ([node.module] if node.module else []))


def _imports(module: str) -> Iterator[tuple[str, str | None, int]]:
    """(imported prismgen module, name taken from it or None, line) of every import statement
    of `module`, at any depth (module top, functions, classes, `if` blocks)."""
    path = MODULES[module]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in MODULES:
                    yield alias.name, None, node.lineno
        elif isinstance(node, ast.ImportFrom):
            source = _absolute(module, path, node)
            if source not in MODULES:
                continue
            for alias in node.names:
                submodule = f"{source}.{alias.name}"
                if submodule in MODULES:
                    yield submodule, None, node.lineno
                else:
                    yield source, alias.name, node.lineno


def _where(module: str, line: int) -> str:
    return f"{MODULES[module].relative_to(ROOT)}:{line}"


def test_layers_contract_holds(capsys):
    passed = importlinter_cli.use_cases.lint_imports(
        config_filename=str(ROOT / "pyproject.toml"), cache_dir=None, no_logo=True
    )
    assert passed, capsys.readouterr().out


def test_no_import_cycle_counting_imports_inside_functions():
    graph = nx.DiGraph()
    graph.add_nodes_from(MODULES)
    lines: dict[tuple[str, str], int] = {}
    for module in MODULES:
        for target, _, line in _imports(module):
            if target != module:
                graph.add_edge(module, target)
                lines.setdefault((module, target), line)
    cycles = []  # each group of modules that reach each other, with the imports that close it
    for component in nx.strongly_connected_components(graph):
        if len(component) > 1:
            edges = graph.subgraph(component).edges
            cycles.append(
                f"cycle among {', '.join(sorted(component))}:\n"
                + "\n".join(sorted(f"  {_where(a, lines[a, b])}: {a} -> {b}" for a, b in edges))
            )
    assert not cycles, "\n".join(sorted(cycles))


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def _private_uses(module: str) -> Iterator[str]:
    path = MODULES[module]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    bound: dict[str, str] = {}  # local name -> the prismgen module it is bound to
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in MODULES and alias.asname:
                    bound[alias.asname] = alias.name
        elif isinstance(node, ast.ImportFrom):
            source = _absolute(module, path, node)
            if source not in MODULES:
                continue
            for alias in node.names:
                submodule = f"{source}.{alias.name}"
                if submodule in MODULES:
                    bound[alias.asname or alias.name] = submodule
                    # a private module is its package's own business
                    if _private(alias.name) and not module.startswith(source + "."):
                        yield f"{_where(module, node.lineno)}: imports module {submodule}"
                elif _private(alias.name):
                    yield f"{_where(module, node.lineno)}: imports {source}.{alias.name}"
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr):
            chain, value = [], node.value
            while isinstance(value, ast.Attribute):
                chain.append(value.attr)
                value = value.value
            if isinstance(value, ast.Name):
                target = ".".join([bound.get(value.id, value.id), *reversed(chain)])
                if target in MODULES and target != module:
                    yield f"{_where(module, node.lineno)}: uses {target}.{node.attr}"


def test_no_module_imports_a_private_name_of_another():
    uses = [use for module in MODULES for use in _private_uses(module)]
    assert not uses, "\n".join(uses)


# What a function may import inside itself: the optional extras, matplotlib (heavy; a
# command that draws nothing never loads it) and the standard library's metadata reader.
LAZY_OK = (
    "mujoco",
    "numba",
    "llvmlite",  # numba's own LLVM binding (the fast extra): the kernels' native kinematics
    "dask",
    "distributed",
    "dynamixel_sdk",
    "serial",
    "matplotlib",
    "viser",
    "playwright",
)
# matplotlib behind the plots, viser behind the viewer's server
# matplotlib; viser; scipy.optimize (0.26 s of start-up, only for a friction band)
LAZY_PRISMGEN_OK = {"prismgen.io.plots", "prismgen.view.server", "prismgen.statics.band"}


def test_imports_inside_functions_are_only_for_optional_extras():
    found = []
    for module, path in MODULES.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for func in ast.walk(tree):
            if not isinstance(func, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            for node in ast.walk(func):
                if isinstance(node, ast.Import):
                    names = [a.name for a in node.names]
                elif isinstance(node, ast.ImportFrom) and not node.level:
                    base = node.module or ""
                    names = [
                        f"{base}.{a.name}" if base == "prismgen.io" else base for a in node.names
                    ]
                else:
                    continue
                for name in names:
                    if name.split(".")[0] in LAZY_OK or name in LAZY_PRISMGEN_OK:
                        continue
                    if name == "importlib.metadata":
                        continue
                    found.append(f"{_where(module, node.lineno)}: imports {name} inside a function")
    assert not found, "\n".join(found)
