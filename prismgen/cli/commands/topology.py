"""`prismgen validate`, `prismgen new`, `prismgen list`."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from prismgen.cli import checks as C
from prismgen.errors import EXIT_INFEASIBLE, EXIT_NOT_CONVERGED, PrismgenError
from prismgen.formfind.finder import check_posture
from prismgen.model.families import DEFAULT_BAR_LENGTH_M, DEFAULT_RADIUS_M, RADIUS_PER_BAR_LENGTH
from prismgen.model.loader import dump_topology, load_topology_text
from prismgen.model.registry import (
    broken_plugins,
    get_family,
    list_families,
    list_topologies,
    load_any,
)
from prismgen.model.topology import Topology
from prismgen.safeio import atomic_write_text, check_output_path, parse_number

LENGTH = C.number(1e-3, 100.0, unit="m")


def configure_validate(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen validate`."""
    p.description = "Load and validate a topology; print what it describes. Exit 2 on errors."
    p.add_argument("file", metavar="FILE", help="topology YAML file or registered topology name")
    p.set_defaults(func=cmd_validate)


def configure_new(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen new`."""
    p.description = "Generate a topology from a family and write it as YAML."
    p.add_argument("family", metavar="FAMILY", help="family name: prism, or a plugin family")
    p.add_argument(
        "--sides",
        type=C.integer(1, 1000),
        metavar="P",
        help="number of sides (prism: 3..12, required; default: the family's)",
    )
    p.add_argument(
        "--stages",
        type=C.integer(1, 1000),
        metavar="L",
        help="number of bar layers (prism: 1..6, required; default: the family's)",
    )
    p.add_argument("--pattern", choices=("paper", "snelson"), help="prism wiring (default: paper)")
    p.add_argument(
        "--bar-length",
        type=LENGTH,
        metavar="M",
        help=f"bar length, m, in [0.001, 100] (default: the family's, "
        f"{DEFAULT_BAR_LENGTH_M:g} m for prism)",
    )
    p.add_argument(
        "--radius",
        type=LENGTH,
        metavar="M",
        help=f"node circle radius, m, in [0.001, 100] (default: the family's; for prism "
        f"{RADIUS_PER_BAR_LENGTH:.4f} x the bar length, {DEFAULT_RADIUS_M:.4f} m for "
        f"{DEFAULT_BAR_LENGTH_M:g} m bars)",
    )
    p.add_argument("--name", help="topology name written into the file (default: the family's)")
    p.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="extra keyword argument for a plugin family; numbers are read as int or float "
        "(repeatable; default: none)",
    )
    p.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="FILE",
        help="YAML file to write, '-' for stdout (required; an existing file needs --force)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="replace an existing file; for prism, also write a member that does not stand "
        "(not converged, bars colliding or unstable) (default: refuse both)",
    )
    p.add_argument(
        "--no-check",
        action="store_true",
        help="prism: skip the check with the runtime solver, which generates the model's code "
        "(default: check)",
    )
    C.add_actuation(p)
    C.add_friction(p, refused=C.FORMFIND_FRICTION_HELP)
    p.set_defaults(func=cmd_new)


def configure_list(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen list`."""
    p.description = "List the topologies and families prismgen knows, with where each comes from."
    p.set_defaults(func=cmd_list)


def summary(topology: Topology) -> str:
    coords = len(topology.coordinate_names())
    constraints = len(topology.constraint_names())
    constrained = len(topology.length_constrained_bars())
    unknowns = coords + constrained + len(topology.cables)
    lines = [
        f"{topology.name}: valid",
        f"  nodes        {len(topology.node_names())}",
        f"  bars         {len(topology.bars)} ({constrained} length-constrained)",
        f"  cables       {len(topology.cables)}",
        f"  bodies       {len(topology.bodies)} ({len(topology.free_plates())} free)",
        f"  coordinates  {coords}",
        f"  constraints  {constraints}",
        f"  unknowns     {unknowns} (coordinates + constrained-bar forces + cable tensions)",
        f"  inputs       {', '.join(topology.inputs) if topology.inputs else '(none)'}",
        f"  actuation    {_actuation_text(topology)}",
    ]
    if topology.source_sha256:
        lines.append(f"  sha256       {topology.source_sha256}")
    return "\n".join(lines)


def _actuation_text(topology: Topology) -> str:
    act = topology.actuation
    if isinstance(act, dict):
        return ", ".join(f"{c} {law}" for c, law in act.items())
    return {
        "tension": "tension (the cables' laws as written)",
        "rig": "rig (servos hold the actuated cables' lengths, passives are springs)",
    }.get(act, act)


def cmd_validate(args: argparse.Namespace) -> int:
    print(summary(load_any(args.file)))
    return 0


def _parse_param(text: str) -> tuple[str, object]:
    key, sep, value = text.partition("=")
    key = key.strip()
    if not sep or not key.isidentifier():
        raise PrismgenError(f"--param {text!r}: expected KEY=VALUE with KEY a keyword name")
    for convert in (int, parse_number):
        try:
            v = convert(value)
        except ValueError:
            continue
        if isinstance(v, float) and C.check_number(v):
            raise PrismgenError(f"--param {text!r}: {value!r} is not a finite number")
        return key, v
    return key, value


def cmd_new(args: argparse.Namespace) -> int:
    C.refuse_friction(f"new {args.family}", args, {}, C.FORMFIND_FRICTION_WHY)
    out = None if args.output == "-" else check_output_path(args.output, "-o")
    if out is not None and out.exists() and not args.force:
        raise PrismgenError(f"{out} exists; pass --force to overwrite it")
    family = get_family(args.family)
    kwargs: dict[str, object] = dict(_parse_param(t) for t in args.param)
    if args.family == "prism" and family.source == "shipped":
        if args.sides is None or args.stages is None:
            raise PrismgenError("new prism needs --sides P and --stages L")
    for key, value in (
        ("sides", args.sides),
        ("stages", args.stages),
        ("pattern", args.pattern),
        ("bar_length_m", args.bar_length),
        ("radius_m", args.radius),
        ("name", args.name),
    ):
        if value is not None:
            kwargs[key] = value
    try:
        topology = family.factory(**kwargs)
    except PrismgenError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        raise PrismgenError(f"family {args.family!r}: {exc}") from exc
    except Exception as exc:  # a plugin's own bug: name the plugin, not prismgen
        if family.source == "shipped":
            raise
        raise PrismgenError(
            f"family {args.family!r} ({family.source}) failed: {type(exc).__name__}: {exc}"
        ) from exc
    if args.actuation != "file":  # written with the actuation it is checked under
        topology = dataclasses.replace(topology, actuation=args.actuation)
    text = dump_topology(topology)
    load_topology_text(text, path=f"<generated {args.family}>")  # what we write must validate
    if args.family == "prism" and family.source == "shipped" and not args.no_check:
        _check_member(topology, args.force, sys.stdout if out is not None else sys.stderr)
    if out is None:
        sys.stdout.write(text)
        return 0
    atomic_write_text(out, text, "-o")
    print(
        f"wrote {out} ({topology.name}: {len(topology.bars)} bars, {len(topology.cables)} cables)"
    )
    return 0


class MemberDoesNotStand(PrismgenError):
    """A family member with no equilibrium from its guess (exit 1)."""

    exit_code = EXIT_NOT_CONVERGED


class MemberCannotHold(MemberDoesNotStand):
    """A family member whose equilibrium is not a posture the robot can hold: bars through
    each other, unstable (exit 3, as every command)."""

    exit_code = EXIT_INFEASIBLE


def _check_member(topology: Topology, force: bool, stream) -> None:  # noqa: ANN001
    """Solve the member with the runtime from its guess (its form-found equilibrium): it
    must converge there, without bar collisions at the bar diameter, and be stable (under
    the rig actuation for the paper pattern). Else exit 1 (not converged) or 3 (converged,
    but colliding or unstable) naming each failed condition, unless --force (a warning)."""
    check = check_posture(topology)
    problems = check.problems()
    if problems:
        message = f"{topology.name} does not stand: " + "; ".join(problems)
        if not force:
            kind = MemberCannotHold if check.converged else MemberDoesNotStand
            raise kind(message + " (nothing written; --force writes it anyway)")
        print(f"prismgen: warning: {message}", file=sys.stderr)
        return
    eig = check.min_eigenvalue
    eig_text = "fully constrained" if eig is None or eig == float("inf") else f"lowest {eig:.3g}"
    print(
        f"checked {topology.name}: its guess is its equilibrium (moved {check.moved_m:.1e} m), "
        f"stable under the {check.stability_laws} ({eig_text}), closest bars "
        f"{1000 * (check.min_bar_bar_m or 0.0):.1f} mm apart",
        file=stream,
    )


def cmd_list(args: argparse.Namespace) -> int:
    topologies = list_topologies()
    families = list_families()
    width = max([len(e.name) for e in topologies + families] + [8])
    print("topologies:")
    for entry in topologies:
        where = entry.path_or_factory if isinstance(entry.path_or_factory, Path) else "(built in)"
        print(f"  {entry.name:<{width}}  {entry.source:<30}  {where}")
    print("families:")
    for fam in families:
        print(f"  {fam.name:<{width}}  {fam.source}")
    broken = broken_plugins()
    if broken:
        print("broken plugins:")
        for b in broken:
            print(f"  {b.name:<{width}}  BROKEN ({b.value}): {b.error}")
    return 0
