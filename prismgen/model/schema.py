"""The schema layer for the files users write: safe YAML reading and typed validation.

    doc = load_yaml(path, what="rig config")          # SchemaError: one line, file:line:col
    cfg = validate(RigFile, doc)                       # pydantic v2, positions from the YAML

Reading refuses what is not a regular file (/dev/zero, a FIFO, a tty: nothing is opened
that could block, reset a board or fill memory), files over the size limit (MAX_BYTES),
text that is not UTF-8, YAML aliases, deep nesting and duplicate keys; a YAML syntax error
becomes one line. `compose_yaml` gives the node tree (the topology loader reads it with
its own marks), `parse_yaml` plain data with positions (for `validate`). Validation runs a
pydantic model over the plain data and maps the first error's location back to the YAML
node it came from, so the message reads `file:line:col: [field.path] what is wrong`.
"""

from __future__ import annotations

import difflib
import os
import re
import stat
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from prismgen.errors import SchemaError

# The limits of every user file (topology, rig config, calibration, sweep spec): one set.
MAX_BYTES = (
    1 << 20
)  # the largest shipped topology is 3 KB, a 12-sided robot ~40 KB: 1 MiB is generous
MAX_NODES = 100_000  # YAML values in one file
MAX_DEPTH = 64  # nesting; no file needs more

Loc = tuple[str | int, ...]
M = TypeVar("M", bound=BaseModel)

# Strict: no "1" for 1, no true for 1; no nan/inf; unknown keys are errors.
STRICT = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False)


@dataclass
class Located:
    """Plain YAML data plus the (line, column) of every value and key, by path (1-based)."""

    data: Any
    path: str
    marks: dict[Loc, tuple[int, int]] = field(default_factory=dict)
    key_marks: dict[Loc, tuple[int, int]] = field(default_factory=dict)

    def position(self, loc: Loc, key: bool = False) -> tuple[int | None, int | None]:
        """The position of `loc`, or of its nearest located parent."""
        loc = tuple(loc)
        if key and loc in self.key_marks:
            return self.key_marks[loc]
        while True:
            if loc in self.marks:
                return self.marks[loc]
            if not loc:
                return None, None
            loc = loc[:-1]

    def error(
        self, loc: Loc, message: str, error: type[SchemaError] = SchemaError, key: bool = False
    ) -> SchemaError:
        """An error at `loc` (field path a.b.c), ready to raise."""
        line, col = self.position(loc, key)
        return error(message, self.path, line, col, ".".join(str(p) for p in loc) or None)

    def get(self, loc: Loc, default: Any = None) -> Any:
        node = self.data
        for p in loc:
            if isinstance(node, Mapping) and p in node:
                node = node[p]
            elif isinstance(node, list) and isinstance(p, int) and 0 <= p < len(node):
                node = node[p]
            else:
                return default
        return node


def read_text(
    path: str | os.PathLike[str],
    what: str = "file",
    max_bytes: int = MAX_BYTES,
    error: type[SchemaError] = SchemaError,
) -> str:
    """The UTF-8 text of a regular file of at most `max_bytes`, else a one-line error."""
    p = os.fspath(path)
    name = p or "''"
    try:
        st = os.stat(p)
    except FileNotFoundError:
        raise error(f"cannot read {what}: no such file", name) from None
    except OSError as exc:
        raise error(f"cannot read {what}: {exc.strerror}", name) from None
    if stat.S_ISDIR(st.st_mode):
        raise error(f"is a directory, not a {what}", name)
    if not stat.S_ISREG(st.st_mode):
        raise error(f"is not a regular file (a device, FIFO or socket); {what} not read", name)
    check_size(st.st_size, name, what, max_bytes, error)
    try:
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_NONBLOCK", 0))
    except OSError as exc:
        raise error(f"cannot read {what}: {exc.strerror}", name) from None
    with os.fdopen(fd, "rb") as fh:
        if not stat.S_ISREG(os.fstat(fh.fileno()).st_mode):  # replaced since the stat
            raise error(f"is not a regular file; {what} not read", name)
        data = fh.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise error(f"a {what} is limited to {_size(max_bytes)} (refusing to read it)", name)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[: exc.start]
        line = before.count(b"\n") + 1
        col = exc.start - (before.rfind(b"\n") + 1) + 1
        raise error(
            f"not UTF-8 text (byte 0x{data[exc.start]:02x} at offset {exc.start}); "
            f"save the {what} as UTF-8",
            name,
            line,
            col,
        ) from None
    return text.removeprefix("\ufeff")


def check_size(
    nbytes: int,
    name: str,
    what: str = "file",
    max_bytes: int = MAX_BYTES,
    error: type[SchemaError] = SchemaError,
) -> None:
    """Refuse a file or text of `nbytes` over `max_bytes` (the one size limit of user files)."""
    if nbytes > max_bytes:
        raise error(
            f"{nbytes / 1e6:.1f} MB; a {what} is limited to {_size(max_bytes)} "
            "(refusing to read it)",
            name,
        )


def _size(n: int) -> str:
    return f"{n >> 20} MB" if n % (1 << 20) == 0 else f"{n} bytes"


def _mark(m) -> tuple[int, int]:
    return m.line + 1, m.column + 1


class _Composer(yaml.SafeLoader):
    """SafeLoader that refuses aliases (no "billion laughs") and deep nesting while composing."""

    def __init__(self, stream: str, path: str, what: str, error: type[SchemaError]) -> None:
        super().__init__(stream)
        self._path, self._what, self._error = path, what, error
        self._depth = 0

    def compose_node(self, parent, index):  # noqa: ANN001, ANN201 - pyyaml's signature
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            line, col = _mark(event.start_mark)
            raise self._error(
                f"YAML aliases (*{event.anchor}) are not allowed in a {self._what}; write the "
                "value out in full (aliases can expand exponentially: 'billion laughs')",
                self._path,
                line,
                col,
            )
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                line, col = _mark(self.peek_event().start_mark)
                raise self._error(
                    f"nesting deeper than {MAX_DEPTH} levels; a {self._what} never needs that",
                    self._path,
                    line,
                    col,
                )
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


# YAML 1.2 reads 1e-6 and 2E5 as numbers; PyYAML's YAML 1.1 resolver wants a dot (1.0e-6)
# and would make them text: every file prismgen reads takes both
_Composer.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def compose_yaml(
    text: str, name: str = "<input>", what: str = "file", error: type[SchemaError] = SchemaError
) -> yaml.Node | None:
    """The YAML node tree of one document (None when empty), with its marks; aliases, deep
    nesting and syntax errors are refused with a one-line `error` at their line and column."""
    loader = _Composer(text, name, what, error)
    try:
        return loader.get_single_node()
    except SchemaError:
        raise
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = " ".join(p for p in (exc.context, exc.problem) if p) or str(exc)
        line, col = _mark(mark) if mark is not None else (None, None)
        raise error(f"YAML syntax error: {problem}", name, line, col) from None
    except yaml.reader.ReaderError as exc:
        line = text.count("\n", 0, exc.position) + 1
        col = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
        raise error(
            f"YAML syntax error: unacceptable character {exc.character!r} ({exc.reason})",
            name,
            line,
            col,
        ) from None
    except yaml.YAMLError as exc:
        raise error(f"YAML syntax error: {exc}", name) from None
    except RecursionError:
        raise error(f"nesting too deep to parse (more than {MAX_DEPTH} levels)", name) from None
    finally:
        loader.dispose()


def parse_yaml(
    text: str, name: str = "<input>", what: str = "file", error: type[SchemaError] = SchemaError
) -> Located:
    """Parse one YAML document into plain data with positions; duplicate keys are errors."""
    node = compose_yaml(text, name, what, error)
    doc = Located(None, name)
    if node is not None:
        doc.marks[()] = _mark(node.start_mark)
        try:
            doc.data = _build(_CONSTRUCTOR, node, (), doc, [0], error)
        except yaml.YAMLError as exc:
            line, col = _mark(node.start_mark)
            raise error(f"YAML error: {exc}", name, line, col) from None
    return doc


_CONSTRUCTOR = yaml.constructor.SafeConstructor()


def _build(constructor, node, loc: Loc, doc: Located, count, error) -> Any:  # noqa: ANN001
    count[0] += 1
    if count[0] > MAX_NODES:
        line, col = _mark(node.start_mark)
        raise error(f"more than {MAX_NODES} YAML values", doc.path, line, col)
    if isinstance(node, yaml.ScalarNode):
        return constructor.construct_object(node, deep=True)
    if isinstance(node, yaml.SequenceNode):
        out = []
        for i, item in enumerate(node.value):
            doc.marks[loc + (i,)] = _mark(item.start_mark)
            out.append(_build(constructor, item, loc + (i,), doc, count, error))
        return out
    if isinstance(node, yaml.MappingNode):
        constructor.flatten_mapping(node)  # merge keys (<<) of inline mappings
        out: dict = {}
        for knode, vnode in node.value:
            key = constructor.construct_object(knode, deep=True)
            kline, kcol = _mark(knode.start_mark)
            try:
                hash(key)
            except TypeError:
                raise error("a mapping key must be a plain value", doc.path, kline, kcol) from None
            if key in out:
                raise error(
                    f"duplicate key {key!r}",
                    doc.path,
                    kline,
                    kcol,
                    ".".join(map(str, loc + (key,))),
                )
            doc.key_marks[loc + (key,)] = (kline, kcol)
            doc.marks[loc + (key,)] = _mark(vnode.start_mark)
            out[key] = _build(constructor, vnode, loc + (key,), doc, count, error)
        return out
    return constructor.construct_object(node, deep=True)  # pragma: no cover - no other kinds


def load_yaml(
    path: str | os.PathLike[str],
    what: str = "file",
    max_bytes: int = MAX_BYTES,
    error: type[SchemaError] = SchemaError,
) -> Located:
    """read_text + parse_yaml."""
    text = read_text(path, what, max_bytes, error)
    return parse_yaml(text, os.fspath(path), what, error)


# --- validation --------------------------------------------------------------------------


def _model_at(model: type[BaseModel], loc: Loc) -> type[BaseModel] | None:
    """The model reached by following `loc` from `model`, if any."""
    tp: Any = model
    for part in loc:
        tp = _unwrap(tp)
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            f = tp.model_fields.get(part) if isinstance(part, str) else None
            if f is None:
                f = next((f for f in tp.model_fields.values() if f.alias == part), None)
            if f is None:
                return None
            tp = f.annotation
        else:
            args = typing.get_args(tp)
            origin = typing.get_origin(tp)
            if origin in (dict, Mapping) and len(args) == 2:
                tp = args[1]
            elif origin in (list, tuple) and args:
                tp = args[0]
            else:
                return None
    tp = _unwrap(tp)
    return tp if isinstance(tp, type) and issubclass(tp, BaseModel) else None


def _names(m: type[BaseModel], required_only: bool = False) -> list[str]:
    return [f.alias or n for n, f in m.model_fields.items() if f.is_required() or not required_only]


def _unwrap(tp: Any) -> Any:
    """The model inside Optional[...] / X | None / Annotated[...]."""
    while True:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            tp = typing.get_args(tp)[0]
        elif origin in (typing.Union, types.UnionType):
            models = [
                a for a in typing.get_args(tp) if isinstance(a, type) and issubclass(a, BaseModel)
            ]
            if len(models) != 1:
                return tp
            tp = models[0]
        else:
            return tp


def suggestion(name: str, options: Any) -> str | None:
    """The option `name` is probably a misspelling of (difflib's closest match), or None.
    The one did-you-mean of every user file: topology, rig config, calibration, sweep spec."""
    if not isinstance(name, str):
        return None
    hint = difflib.get_close_matches(name, [str(o) for o in options], n=1)
    return hint[0] if hint else None


def _misspelt(err: dict, model: type[BaseModel], missing: frozenset[Loc]) -> Loc | None:
    """The location of the key an unknown key probably misspells (a missing required key
    first), or None (not an unknown key, or nothing close)."""
    loc = tuple(err["loc"])
    if err["type"] != "extra_forbidden" or not loc:
        return None
    m = _model_at(model, loc[:-1])
    if m is None:
        return None
    names = _names(m)
    near = suggestion(loc[-1], [n for n in names if loc[:-1] + (n,) in missing])
    near = near or suggestion(loc[-1], names)
    return None if near is None else loc[:-1] + (near,)


def _describe(
    err: dict, model: type[BaseModel], missing: frozenset[Loc] = frozenset()
) -> tuple[Loc, str, bool]:
    """(where, what is wrong, whether the key is meant) of one pydantic error. An unknown key
    names the key it is probably a misspelling of; `missing` are the locations of required
    keys not given (an unknown key that misspells one says so)."""
    loc = tuple(err["loc"])
    kind = err["type"]
    key = False
    if loc and loc[-1] == "[key]":
        loc, key = loc[:-1], True
        return loc, f"key {err.get('input')!r}: {err['msg'].lower()}", key
    if kind == "extra_forbidden":
        m = _model_at(model, loc[:-1])
        near = _misspelt(err, model, missing)
        if near is not None:
            needed = " (required, not given)" if near in missing else ""
            return loc, f"unknown key {loc[-1]!r}; did you mean {near[-1]!r}{needed}?", True
        hint = f"; known: {', '.join(_names(m))}" if m else ""
        return loc, f"unknown key {loc[-1]!r}{hint}", True
    if kind == "missing":
        m = _model_at(model, loc)
        need = _names(m, required_only=True) if m else []
        what = f"required section missing (it needs {', '.join(need)})" if need else "required"
        return loc, what + ", not given", False
    msg = re.sub(r" or instance of \w+", "", err["msg"])
    if kind in ("path_type", "path_parse"):
        msg = "must be a file path (text)"
    if kind.startswith("value_error"):
        msg = msg.removeprefix("Value error, ")
    elif "input" in err:
        got = err["input"]
        text = repr(got)
        if len(text) > 60:
            text = text[:57] + "..."
        msg = f"{msg}, got {text} ({type(got).__name__})"
    return loc, msg[0].lower() + msg[1:] if msg else msg, key


def validate(
    model: type[M],
    doc: Located,
    error: type[SchemaError] = SchemaError,
    context: Mapping[str, Any] | None = None,
) -> M:
    """model.model_validate(doc.data); its errors become one SchemaError at the first one's
    node whose message lists every problem, each with its file:line:col and field path
    (`problems`)."""
    data = {} if doc.data is None else doc.data
    try:
        return model.model_validate(data, context=dict(context or {}))
    except ValidationError as exc:
        found = problems(model, doc, exc, error)
        first = found[0]
        if len(found) > 1:
            n = len(found)
            rest = "".join(f"; problem {k} of {n}: {e}" for k, e in enumerate(found[1:], 2))
            first = error(
                f"{first.message} (problem 1 of {n}){rest}",
                first.path,
                first.line,
                first.column,
                first.field,
            )
        raise first from None


def problems(
    model: type[BaseModel],
    doc: Located,
    exc: ValidationError,
    error: type[SchemaError] = SchemaError,
) -> list[SchemaError]:
    """Every problem of a failed validation, in the file's order, each at its node: an
    unknown key with its did-you-mean; a required key that an unknown key misspells is
    said there, not again as missing."""
    errs = exc.errors(include_url=False)
    missing = frozenset(tuple(e["loc"]) for e in errs if e["type"] == "missing")
    described = [_describe(e, model, missing) for e in errs]
    meant = {_misspelt(e, model, missing) for e in errs} & missing
    out, seen = [], set()
    for (loc, msg, key), e in zip(described, errs):
        if e["type"] == "missing" and loc in meant or (loc, msg) in seen:
            continue
        seen.add((loc, msg))
        out.append(doc.error(loc, msg, error, key=key))
    order = {id(e): k for k, e in enumerate(out)}
    return sorted(out, key=lambda e: (e.line or 0, e.column or 0, order[id(e)]))


def load_model(
    model: type[M],
    path: str | os.PathLike[str],
    what: str = "file",
    error: type[SchemaError] = SchemaError,
    context: Mapping[str, Any] | None = None,
) -> tuple[M, Located]:
    """Read, parse and validate `path`; returns the model and the located data."""
    doc = load_yaml(path, what, error=error)
    return validate(model, doc, error, context), doc


__all__ = [
    "MAX_BYTES",
    "check_size",
    "compose_yaml",
    "STRICT",
    "Located",
    "load_model",
    "load_yaml",
    "parse_yaml",
    "problems",
    "read_text",
    "suggestion",
    "validate",
]
