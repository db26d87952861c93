"""report.md for the reference case, rendered from the report dict of prismgen.reference."""

from __future__ import annotations

import math

from prismgen import paperdata

FREE = ("n11", "n12", "n13", "n1a", "n1b", "n1c", "n21", "n22", "n23")


def _mm(v) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{1000 * v:.1f}"


def _f(v, digits=3) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}g}"


def _table2_block(cmp: dict, title: str) -> list[str]:
    out = [
        f"**{title}** (mm; difference = model - table)",
        "",
        "| node | model X | model Y | model Z | table X | table Y | table Z | dX | dY | dZ | distance |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for n in paperdata.NODE_ORDER:
        row = cmp["nodes"][n]
        m, t, d = row["model_m"], row["table_m"], row["difference_m"]
        out.append(
            f"| {n} | "
            + " | ".join(_mm(v) for v in (*m, *t, *d))
            + f" | {_mm(row['distance_m'])} |"
        )
    out += [
        "",
        f"Mean {_mm(cmp['mean_m'])} mm, max {_mm(cmp['max_m'])} mm over the nine free nodes.",
        "",
    ]
    return out


def render(r: dict) -> str:
    g = r["formulations"]["general"]
    p = r["formulations"]["paper"]
    L: list[str] = []
    L += [
        "# The paper's reference case",
        "",
        "Yeshmukhametov & Koganezawa, *Robotics* 2023, 12, 56: the triangular two-stage robot of "
        "Section 2, solved by prismgen against the paper's Tables 1-3. Every number below is computed "
        f"by `prismgen reference` from the model and from the data files in `prismgen/data/paper/` "
        f"(this run: {r['seconds']:.1f} s).",
        "",
    ]

    # summary
    L += ["## Summary", ""]
    t2s = g["table2"]["simulation"]["as_read"]
    t2e = g["table2"]["experiment"]["as_read"]
    cs, ce = r["calibration"]["simulation"], r["calibration"]["experiment"]
    ms = r["motion"]["length"]
    L += [
        f"- With Table 1's inputs the model stands at plate height {g['plate']['z']:.4f} m with the plate "
        f"twisted by {g['plate']['phi_z']:.3f} rad; Table 2's simulated posture has the plate twisted the "
        f"other way (about +0.41 rad, from its nodes). Node errors to Table 2 (n1b as read): simulation column "
        f"mean {_mm(t2s['mean_m'])} mm (max {_mm(t2s['max_m'])}), experiment column mean {_mm(t2e['mean_m'])} mm "
        f"(max {_mm(t2e['max_m'])}). Heights agree within a few cm; the difference is the twist.",
        f"- The paper's own equations (CE1-CE6, `formulation: paper`) give the same posture: "
        f"max node difference {_mm(p.get('max_difference_to_general_m'))} mm to the general formulation "
        f"(the part that is not zero is Eq. 15 omitting the top bars' weight on the plate; see docs/formulation.md).",
        f"- Table 2's posture is not an equilibrium of the model: with Table 1's tensions the generalized-force "
        f"residual there is {_f(g['table2_equilibrium']['residual_table1']['norm'])} (N, N m), and no set of "
        f"non-negative tensions balances it (best residual "
        f"{_f(g['table2_equilibrium']['residual_best_fit']['norm'])}).",
        "- Under tension control (the paper's model) the equilibrium is unstable; with the servos holding the "
        "active lengths and the passive wires as springs (the rig) it is stable.",
        f"- Calibration (saddle length, passive tensions, active tensions) lowers the rms node error from "
        f"{_mm(cs['rms_before_m'])} to {_mm(cs['rms_after_m'])} mm (simulation column) and from "
        f"{_mm(ce['rms_before_m'])} to {_mm(ce['rms_after_m'])} mm (experiment column); "
        f"the tensions are not identifiable from one posture (see below).",
        f"- Synthetic motion (servo-driven): the inverse problem given the exact plate path recovers every node "
        f"to {_mm(max(ms['exact']['average_node_error_m'].values()))} mm; with 1 mm of noise on the plate "
        f"position the median node error is {_mm(max(ms['noise_1mm']['median_node_error_m'][n] for n in FREE))} mm "
        f"(worst node), far from Table 3's sub-millimetre figures.",
        "",
    ]

    # choices
    sl = r["saddle_length"]
    L += [
        "## Choices the paper leaves open",
        "",
        f"- **Saddle length** l_s = {sl['value_m']:.4f} m: {sl['how']} "
        f"({sl['table2_route_length_as_read_m']:.4f} m as read, {sl['table2_route_length_printed_m']:.4f} m "
        "with n1b as printed). The paper prints no value (CE6). The equilibrium saddle tension then is "
        f"{g['saddle_tension_n']:.1f} N, not Table 1's 120 N, which the paper lists as an initial value; "
        "across l_s = 1.5..1.9 m the saddle tension stays within 93-96 N, so no l_s reproduces 120 N.",
        "- **Passive wires** as constant 90 N tensions, as Section 3.2 does (Eq. 18 reduces to a constant).",
        "- **Conventions**: right-handed rotations; base nodes at 0, -120, +120 deg (Table 2's base rows), "
        "plate nodes at +60, 180, -60 deg in the plate frame (Eq. 5 read with Eq. 2's transposed z-rotation).",
        "- **Which n1b**: see the next section; comparisons are given both as printed and as read.",
        "",
    ]
    checks = r["table1_in_topology"]
    L += [
        "Table 1 as carried by the topology file (checked against `prismgen/data/paper/table1.csv`): "
        + ", ".join(f"{k} {'ok' if v else 'MISMATCH'}" for k, v in checks.items())
        + ".",
        "",
    ]

    # n1b
    L += [
        "## The n1b row of Table 2",
        "",
        "| column | printed (mm) | as read (mm) | symmetry prediction from n1a (mm) | from n1c (mm) | "
        "printed: distance to prediction | as read: distance | printed: distance to n1a |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for col, d in r["n1b"].items():
        L.append(
            f"| {col} | "
            + ", ".join(_mm(v) for v in d["printed_m"])
            + " | "
            + ", ".join(_mm(v) for v in d["as_read_m"])
            + " | "
            + ", ".join(_mm(v) for v in d["predicted_from_n1a_m"])
            + " | "
            + ", ".join(_mm(v) for v in d["predicted_from_n1c_m"])
            + " | "
            + f"{_mm(d['printed_distance_to_prediction_m'])} | {_mm(d['as_read_distance_to_prediction_m'])} | "
            f"{_mm(d['printed_distance_to_n1a_m'])} |"
        )
    L += [
        "",
        "Rotating n1a by -120 deg and n1c by +120 deg (the robot's 3-fold symmetry) puts n1b at "
        "x of about -123 mm in both columns. The printed +135 / +122 puts two bar tips 15 mm apart; the "
        "printed Difference column (13 mm in x) is consistent with both columns having lost the same sign. "
        "We read x(n1b) as negative in both columns and report both readings.",
        "",
    ]

    # initial posture
    L += ["## Initial posture (Section 4.1)", ""]
    for name, e in (("general", g), ("paper", p)):
        L += [
            f"### Formulation `{name}`",
            "",
            f"{'Converged' if e['converged'] else 'NOT converged'} in {e['iterations']} iterations "
            f"({e['reason']}); saddle tension {e['saddle_tension_n']:.2f} N."
            + (
                f" Stability under tension control: {'stable' if e['stability']['stable'] else 'unstable'}, "
                f"smallest eigenvalues {', '.join(_f(v) for v in e['stability']['eigenvalues'][:3])}."
                if e.get("stability")
                else " (No potential is defined for the paper's equations, so no "
                "stability test under this formulation; the general one gives it for the same posture.)"
            ),
            "",
        ]
        for col in ("simulation", "experiment"):
            L += _table2_block(e["table2"][col]["as_read"], f"Table 2 {col} column, n1b as read")
            L += [
                f"As printed (n1b x positive): mean {_mm(e['table2'][col]['as_printed']['mean_m'])} mm, "
                f"max {_mm(e['table2'][col]['as_printed']['max_m'])} mm.",
                "",
            ]

    # equilibrium check
    L += [
        "## Is Table 2 an equilibrium?",
        "",
        "The coordinates that best reproduce Table 2's simulated nodes (n1b as read) are found first "
        "(kinematic fit), then the equilibrium equations are evaluated there.",
        "",
        "| formulation | kinematic fit rms / max (mm) | residual with Table 1 tensions (norm, max) | "
        "best-fit non-negative tensions (N) | residual with best-fit tensions |",
        "|---|---|---|---|---|",
    ]
    for name, e in (("general", g), ("paper", p)):
        te = e["table2_equilibrium"]
        best = ", ".join(f"{k} {v:.1f}" for k, v in te["best_fit_tensions_n"].items())
        L.append(
            f"| {name} | {_mm(te['geometry_fit']['rms_m'])} / {_mm(te['geometry_fit']['max_m'])} | "
            f"{_f(te['residual_table1']['norm'])}, {_f(te['residual_table1']['max_abs'])} | {best} | "
            f"{_f(te['residual_best_fit']['norm'])} |"
        )
    sc = g["table2_equilibrium"]["self_check_on_model_posture"]
    L += [
        "",
        "Residual rows are generalized forces: N for the plate position, N m for angles (general); the "
        "paper's c1..c22 (N and N m) for `paper`. Self-check: the same procedure applied to the model's own "
        "equilibrium returns "
        + ", ".join(f"{k} {v:.2f}" for k, v in sc["best_fit_tensions_n"].items())
        + f" N (residual {_f(sc['residual_norm'])}), i.e. Table 1's tensions and the solved saddle tension.",
        "",
        "The kinematics fit Table 2 to about a millimetre, so the geometry is this robot's; but the "
        "tensions that would hold that geometry are essentially zero: the printed posture is not balanced by "
        "Table 1's tensions, nor by any other non-negative ones. Either the published table was produced "
        "with other loads or conventions than those printed, or it is not a converged solution.",
        "",
    ]

    # stability
    L += [
        "## Stability: tension control versus position control",
        "",
        "| actuation | same posture (max node shift, mm) | stable | smallest eigenvalues | free directions |",
        "|---|---|---|---|---|",
    ]
    for name, e in r["stability"].items():
        L.append(
            f"| {name} | {_mm(e['same_posture_m'])} | {e['stable']} | "
            + ", ".join(_f(v) for v in (e["eigenvalues"] or []))
            + f" | {e['dof']} |"
        )
    L += [
        "",
        "The Hessian of the Lagrangian projected on the constraints' null space (docs/stability.md). "
        "With every active wire at a fixed tension the posture is a saddle point of the energy: the paper's "
        "robot, modelled as the paper models it, would not stay there. Holding the active lengths (what the "
        "rig's position servos do) and letting the passive wires act as springs makes it stable.",
        "",
    ]

    # calibration
    cal = r["calibration"]
    L += [
        "## Calibration to Table 2",
        "",
        "Nonlinear least squares through the solver (implicit-function Jacobian), fitted to the nine free "
        "nodes of each column (n1b as read); bounds "
        + ", ".join(f"{k} {v[0]:g}..{v[1]:g}" for k, v in cal["bounds"].items())
        + ".",
        "",
    ]
    for col in ("simulation", "experiment"):
        c = cal[col]
        L += [
            f"### {col.capitalize()} column",
            "",
            f"rms node error {_mm(c['rms_before_m'])} mm before, {_mm(c['rms_after_m'])} mm after "
            f"(mean {_mm(c['mean_error_after_m'])}, max {_mm(c['max_error_after_m'])} mm); "
            f"{c['evaluations']} solves; {c['message']}",
            "",
            "| parameter | nominal | fitted | standard error | identifiable |",
            "|---|---|---|---|---|",
        ]
        for k in c["parameters"]:
            flag = "yes" if c["identifiable"][k] else "no"
            if k in c["at_bound"]:
                flag += " (at its bound)"
            L.append(
                f"| {k} | {_f(c['nominal'][k], 5)} | {_f(c['values'][k], 5)} | "
                f"{_f(c['standard_errors'][k], 3)} | {flag} |"
            )
        L += [
            "",
            "Per-wire active tension offsets (fitted - 65 N): "
            + ", ".join(f"{k} {v:+.1f} N" for k, v in c["offsets_n"].items())
            + ".",
            "Singular values of the relative-sensitivity Jacobian: "
            + ", ".join(_f(v) for v in c["singular_values"])
            + "; weakest direction: "
            + ", ".join(f"{k} {v:+.2f}" for k, v in c["weakest_direction"].items() if abs(v) > 0.05)
            + ".",
            "",
            "| node | error before (mm) | error after (mm) | left out: predicted error (mm) |",
            "|---|---|---|---|",
        ]
        for n in c["nodes_used"]:
            L.append(
                f"| {n} | {_mm(c['errors_before_m'][n])} | {_mm(c['errors_after_m'][n])} | "
                f"{_mm(c['leave_one_out_m'].get(n))} |"
            )
        L.append("")
    L += [
        "One posture cannot separate the tension level from the geometry: all tensions scaled together "
        "change the posture only through gravity's relative weight, and the held saddle turns a common change "
        "of the active tensions into self-stress. The leave-one-node-out column fits without a node and "
        "predicts it; where it is much larger than the in-sample error the fit is paying for its freedom.",
        "",
    ]

    # motion
    L += ["## Motion (Section 4.2) and the Table 3 analogue", ""]
    ch = r["motion"]["choices"]
    L += [
        f"Figure 7's amplitudes and period are not given as numbers, so the synthetic motion is: "
        f"{ch['duration_s']:g} s at {ch['rate_hz']:g} Hz, the three active inputs sinusoidal with period "
        f"{ch['period_s']:g} s and phases 0/120/240 deg, amplitude {ch['tension_amplitude_n']:g} N "
        f"(tension-driven, the paper's variable) or {1000 * ch['length_amplitude_m']:g} mm of wire "
        "(servo-driven, the rig). The forward motion is solved, then its plate positions are given to the "
        "inverse problem (Eq. 27, nonlinear) and the recovered nodes are compared with the forward ones; "
        f"the noisy run adds {1000 * ch['noise_m']:g} mm (1 sigma, per axis) to the plate positions.",
        "",
    ]
    t3 = r["table3_paper_m"]
    for mode, label in (
        ("length", "servo-driven (length-held actives, spring passives)"),
        ("tension", "tension-driven (the paper's model)"),
    ):
        m = r["motion"][mode]
        L += [
            f"### {label}",
            "",
            f"Forward: {m['forward_converged']}/{m['steps']} steps converged in {m['forward_seconds']:.1f} s; "
            f"plate path radius {_mm(m['plate_path_radius_m'])} mm, height range {_mm(m['plate_z_range_m'])} mm. "
            f"Inverse, exact: {m['exact']['converged']}/{m['exact']['samples']} converged; "
            f"with noise: {m['noise_1mm']['converged']}/{m['noise_1mm']['samples']} "
            f"({m['noise_1mm']['rate_hz']:g} Hz samples), "
            f"{100 * m['noise_1mm']['fraction_within_10mm']:.0f}% of them with every node within 10 mm.",
            "",
            "| node | Table 3 (paper, mm) | exact plate path: mean (mm) | 1 mm noise: mean (mm) | "
            "1 mm noise: median (mm) | noise in x, y only: median (mm) |",
            "|---|---|---|---|---|---|",
        ]
        for n in paperdata.NODE_ORDER:
            L.append(
                f"| {n} | {_mm(t3[n])} | {_mm(m['exact']['average_node_error_m'][n])} | "
                f"{_mm(m['noise_1mm']['average_node_error_m'][n])} | {_mm(m['noise_1mm']['median_node_error_m'][n])} | "
                f"{_mm(m['noise_1mm_xy_only']['median_node_error_m'][n])} |"
            )
        L += [
            "",
            "Singular values of d(plate position)/d(inputs) along the path: "
            f"{_f(m['exact']['min_singular_value'])} .. {_f(m['exact']['max_singular_value'])}.",
            "",
        ]
    pf = r["motion"]["tension"].get("paper_formulation_forward", {})
    L += [
        f"The paper's formulation along the tension-driven motion ({pf.get('samples')} samples) differs from the "
        f"general one by at most {_mm(pf.get('max_node_difference_to_general_m'))} mm: Eq. 15's missing bar "
        "weight, amplified by a structure that is nearly a mechanism under tension control.",
        "",
        "With the exact plate path the servo-driven inverse problem returns the forward postures (a round "
        "trip). Under tension control it does not: the map from the three tensions to the plate position is "
        "nearly singular (the held saddle absorbs a common change of the active tensions as self-stress), so "
        "the same plate position is held by many tension sets and the inverse problem wanders between them. "
        "With 1 mm of noise on the plate, the recovered nodes are off by tens to hundreds of millimetres in "
        "both actuation modes. The height is the culprit: the three inputs move the plate height hardly at all "
        "(the smallest singular value above), so the inverse problem turns a millimetre of height error into "
        "a large change of the inputs and of the plate's twist, which the plate position does not constrain. "
        "With the noise in x and y only, the errors drop by an order of magnitude (last column). We cannot "
        "reproduce Table 3's sub-millimetre errors from the model and do not know what exactly the paper "
        "averaged.",
        "",
    ]

    # figures
    L += ["## Figures", ""]
    for k, v in r["figures"].items():
        name = v.rsplit("/", 1)[-1]
        L.append(f"- {k}: ![{k}]({name})")
    L.append("")
    return "\n".join(L)
