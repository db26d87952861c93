"""`prismgen formfind`: a stable equilibrium for a topology file from a poor guess.

Exit codes: 0 found and confirmed (converged, stable, no bar collisions), 1 no stable
equilibrium found (or the runtime does not confirm it), 2 bad input, 3 found, but bars
collide. A file is written only with exit 0, or with --force.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys

from prismgen.cli import checks as C
from prismgen.errors import EXIT_INFEASIBLE, EXIT_NOT_CONVERGED, EXIT_OK
from prismgen.formfind.finder import apply_overrides, check_posture, formfind, formfind_from
from prismgen.model.loader import dump_topology, without_source
from prismgen.model.overrides import parse_set
from prismgen.model.registry import load_any
from prismgen.safeio import atomic_write_text, check_output_path

SET_HELP = (
    "change a value of the design before form-finding, SI units, kept in the output file: "
    "a1.tension=70 (N), a1.law=length, a1.length=1.6 (m), p1.stiffness=1800 (N/m), "
    "b11.length=1.2 (m), n21.mass=0.1 (kg), plate.mass=0.9, gravity=9.81; repeatable "
    "(default: none)"
)


def configure_formfind(p: argparse.ArgumentParser) -> None:
    """The options of `prismgen formfind`."""
    p.description = (
        "Form-find: a P-fold symmetric design is solved in its symmetric subspace (a few "
        "unknowns), then refined without symmetry; an equilibrium that is unstable under "
        "the robot's actuation is left by energy descent along its unstable mode; "
        "continuation in the plates' twist when Newton from the guess fails. The result "
        "is confirmed with the runtime solver. Exit 0 found, 1 none found or not stable, "
        "2 bad input, 3 bars collide."
    )
    p.add_argument("file", metavar="FILE", help="topology YAML file or registered topology name")
    p.add_argument(
        "-o",
        "--output",
        metavar="OUT",
        help="YAML file to write with the posture as its initial guess, '-' for stdout "
        "(default: none, report only)",
    )
    p.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", dest="set", help=SET_HELP
    )
    C.add_actuation(p)
    C.add_friction(p, refused=C.FORMFIND_FRICTION_HELP)
    p.add_argument(
        "--no-symmetry",
        action="store_true",
        help="do not look for a P-fold symmetry (default: use it when there is one)",
    )
    p.add_argument(
        "--json", metavar="OUT", help="also write the report as JSON to OUT, '-' for stdout"
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="write OUT even when no stable, collision-free equilibrium was found",
    )
    p.set_defaults(func=cmd_formfind)


def _eigs(values: list[float]) -> str:
    return ", ".join(f"{v:.4g}" for v in values[:4]) if values else "none (fully constrained)"


def cmd_formfind(args: argparse.Namespace) -> int:
    out = check_output_path(args.output, "-o") if args.output not in (None, "-") else None
    json_out = check_output_path(args.json, "--json") if args.json not in (None, "-") else None
    base = without_source(load_any(args.file))
    overrides = parse_set(args.set)
    C.refuse_friction("formfind", args, overrides, C.FORMFIND_FRICTION_WHY)
    topology = apply_overrides(base, overrides) if overrides else base
    res = formfind(topology, actuation=args.actuation, symmetric=not args.no_symmetry)
    if overrides and not res.converged:  # continuation from the design before --set
        cont = formfind_from(base, topology, args.actuation, not args.no_symmetry)
        if cont.converged:
            res = cont
    check = check_posture(res.topology, actuation=res.actuation) if res.converged else None

    lines = [
        f"{topology.name}: form-finding {'converged' if res.converged else 'FAILED'} "
        f"({res.reason}) in {res.seconds:.2f} s; methods: {', '.join(res.methods)}",
        f"  symmetry     {res.symmetry_note or 'none found (solved without symmetry)'}",
        f"  stable       {res.stable} under the {res.actuation} actuation; lowest eigenvalues "
        f"{_eigs(res.eigenvalues)}",
        f"  feasible     {res.feasible}; closest bars "
        + (
            f"{1000 * res.clearance['min_bar_bar_m']:.1f} mm"
            if res.clearance.get("min_bar_bar_m") is not None
            else "-"
        )
        + (
            f"; bar-bar collisions: {', '.join('/'.join(p) for p in res.clearance['collisions'][:6])}"
            if not res.feasible
            else ""
        ),
    ]
    if res.changed_inputs:
        lines.append(
            "  changed      "
            + ", ".join(f"{k} {a:.4g} -> {b:.4g}" for k, (a, b) in res.changed_inputs.items())
        )
    if res.negative_tensions:
        lines.append(f"  pushing      {', '.join(res.negative_tensions)} (a cable cannot push)")
    if check is not None:
        cert = check.certificate
        cert_text = (
            "not available"
            if cert is None
            else ("passed" if getattr(cert, "passed", True) else "FAILED")
        )
        lines.append(
            f"  runtime      converged {check.converged} (residual {check.residual_norm:.1e}, "
            f"moved {check.moved_m:.1e} m from the guess), certificate {cert_text}, stable "
            f"{check.stable} (lowest {_eigs(check.eigenvalues)}), feasible "
            f"{check.feasible if check.feasible is not None else not check.bar_collisions}"
        )
        for problem in check.problems():
            lines.append(f"  problem      {problem}")
    if topology.has_friction:
        lines.append(
            "  friction     the file's, at the pulleys: the form found is the frictionless one "
            "(every contact sticks there); the runtime check holds the contacts"
        )
    report_stream = sys.stderr if args.output == "-" or args.json == "-" else sys.stdout
    print("\n".join(lines), file=report_stream)

    ok_found = res.converged and res.stable and not res.negative_tensions
    confirmed = check is not None and check.converged and check.stable is not False
    if not (ok_found and confirmed):
        code = EXIT_NOT_CONVERGED
    elif not res.feasible or (check is not None and check.bar_collisions):
        code = EXIT_INFEASIBLE
    else:
        code = EXIT_OK
    report = {"formfind": res.to_json(), "runtime": check.to_json() if check else None}
    if args.json == "-":
        sys.stdout.write(json.dumps(report, indent=2) + "\n")
    elif json_out is not None:
        atomic_write_text(json_out, json.dumps(report, indent=2) + "\n", "--json")
    if args.output is not None and (code == EXIT_OK or args.force):
        written = res.topology
        if args.actuation != "file":  # written with the actuation it was checked under
            written = dataclasses.replace(written, actuation=args.actuation)
        text = dump_topology(written)
        if out is None:
            sys.stdout.write(text)
        else:
            atomic_write_text(out, text, "-o")
            print(f"wrote {out}", file=report_stream)
    elif args.output is not None:
        print(f"nothing written to {args.output} (exit {code}; --force writes it)", file=sys.stderr)
    return code
