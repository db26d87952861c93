"""The reference case in words, from the report dict of prismgen.reference.report: report.md
(`render`), the console summary (`summary`), the conclusion and the node-error statistic."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from prismgen.paper import data as paperdata

STATISTIC = (
    "the distance between model and table node; mean and max over the nine moving "
    "nodes (the base nodes are fixed by the geometry)"
)


def _mm(v) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{1000 * v:.1f}"


def _f(v, digits=3) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}g}"


def _opening(paper: str, ours: str) -> list[str]:
    """Each section's first line: what the paper reports, what we get."""
    return [f"*The paper reports* {paper} / *we get* {ours}", ""]


def _mmv(v) -> str:
    """A value already in mm."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.1f}"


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
        f"Node error: mean {_mm(cmp['mean_m'])} mm, max {_mm(cmp['max_m'])} mm.",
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
        f"**In short.** {conclusion(r)}",
        "",
        "Yeshmukhametov & Koganezawa, *Robotics* 2023, 12, 56: the triangular two-stage robot of "
        "Section 2, solved by prismgen against the paper's Tables 1-3. Every number below is computed "
        f"by `prismgen reference` from the model and from the data files in `prismgen/data/paper/` "
        f"(this run: {r['seconds']:.1f} s).",
        "",
    ]

    # summary
    L += ["## Summary", ""]
    L += _opening(
        'that the simulated and measured initial postures are "consistently close" (Table 2) and '
        "sub-millimetre node errors over the motion (Table 3)",
        f"Table 2 reproduced to a mean of {_mmv(r['diagnosis']['best']['simulation']['mean_mm'])} mm only "
        f"at a tension ratio other than Table 1's, and no Table 3 analogue below "
        f"{_mm(motion_statistic(r['motion']['length']['noise_1mm'])['mean_m'])} mm with 1 mm of plate noise.",
    )
    L += [
        f"**Node error**, used throughout: {STATISTIC}. Any other figure is named for what it is.",
        "",
    ]
    t2s = g["table2"]["simulation"]["as_read"]
    t2e = g["table2"]["experiment"]["as_read"]
    det = r["diagnosis_details"]
    sf = r["calibration"]["scale_fixed"]
    ms = motion_statistic(r["motion"]["length"]["exact"])
    mn = motion_statistic(r["motion"]["length"]["noise_1mm"])
    L += [
        f"- With Table 1's inputs the model stands at plate height {g['plate']['z']:.4f} m with the plate "
        f"twisted by {det['model_twist_rad']:+.3f} rad; Table 2's nodes put the twist at "
        f"{det['table2_twist_rad']['simulation']:+.3f} rad (simulation column) and "
        f"{det['table2_twist_rad']['experiment']:+.3f} rad (experiment). Node error: simulation column "
        f"mean {_mm(t2s['mean_m'])} mm (max {_mm(t2s['max_m'])}), experiment column mean {_mm(t2e['mean_m'])} mm "
        f"(max {_mm(t2e['max_m'])}). Heights agree within a few cm; the difference is the twist.",
        f"- The paper's own equations (CE1-CE6, `formulation: paper`) give the same posture: "
        f"max node difference {_mm(p.get('max_difference_to_general_m'))} mm to the general formulation "
        f"(the part that is not zero is Eq. 15 omitting the top bars' weight on the plate; see docs/formulation.md).",
        f"- Table 2's posture is not an equilibrium of the model: with Table 1's tensions the generalized-force "
        f"residual there is {_f(g['table2_equilibrium']['residual_table1']['norm'])} (N, N m), and no set of "
        f"non-negative tensions balances it (best residual "
        f"{_f(g['table2_equilibrium']['residual_best_fit']['norm'])}).",
        f"- Best tension ratio (passive / active): simulation column {r['diagnosis']['best']['simulation']['ratio']:.3f}, "
        f"mean {_mmv(r['diagnosis']['best']['simulation']['mean_mm'])} mm; experiment column "
        f"{r['diagnosis']['best']['experiment']['ratio']:.3f}, mean {_mmv(r['diagnosis']['best']['experiment']['mean_mm'])} mm. "
        f"Symmetric floor: {_mmv(r['symmetric_floor']['simulation']['mean_mm'])} mm and "
        f"{_mmv(r['symmetric_floor']['experiment']['mean_mm'])} mm.",
        "- Under tension control (the paper's model) the equilibrium is unstable; with the servos holding the "
        "active lengths and the passive wires as springs (the rig) it is stable.",
        f"- Calibration with the actives at the load cells' 65 N (common passive tension and saddle length; "
        f"{_identifiability(sf)}): node error mean {_mmv(sf['simulation']['mean_mm'])} mm (simulation column), "
        f"{_mmv(sf['experiment']['mean_mm'])} mm (experiment column).",
        f"- Synthetic motion (servo-driven): the inverse problem given the exact plate path recovers the nodes "
        f"(mean {_mm(ms['mean_m'])} mm); with 1 mm of noise on the plate position the node error is mean "
        f"{_mm(mn['mean_m'])} mm (worst node {_mm(mn['max_m'])} mm), far from Table 3's sub-millimetre figures.",
    ]
    if r.get("friction_details"):
        L.append(
            "- Friction at the pulleys, the paper's own explanation of Table 2 (rig set by its load "
            f"cells, every contact): {friction_opening(r)}"
        )
    L.append("")

    # choices
    sl = r["saddle_length"]
    sv = r["saddle_tension_against_length"]
    tt = [t for t, ok in zip(sv["tension_n"], sv["converged"]) if ok] or [float("nan")]
    L += ["## Choices the paper leaves open", ""]
    L += _opening(
        "no saddle length l_s, and s_s = 120 N as an initial value",
        f"l_s = {sl['value_m']:.4f} m from Table 2's posture, and the saddle tension from equilibrium "
        f"({g['saddle_tension_n']:.1f} N).",
    )
    L += [
        f"- **Saddle length** l_s = {sl['value_m']:.4f} m: {sl['how']} "
        f"({sl['table2_route_length_as_read_m']:.4f} m as read, {sl['table2_route_length_printed_m']:.4f} m "
        "with n1b as printed). The paper prints no value (CE6). The equilibrium saddle tension then is "
        f"{g['saddle_tension_n']:.1f} N, not Table 1's 120 N, which the paper lists as an initial value; "
        f"across l_s = {sv['length_m'][0]:g}..{sv['length_m'][-1]:g} m the saddle tension stays within "
        f"{min(tt):.1f}-{max(tt):.1f} N ({sum(sv['converged'])}/{len(sv['converged'])} lengths converged)"
        + (", so no l_s there reproduces 120 N." if max(tt) < 120.0 else "."),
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
    L += ["## The n1b row of Table 2", ""]
    nb = r["n1b"]["simulation"]
    pred_x = 0.5 * (nb["predicted_from_n1a_m"][0] + nb["predicted_from_n1c_m"][0])
    L += _opening(
        f"n1b at x = {_mm(r['n1b']['simulation']['printed_m'][0])} mm (simulation) and "
        f"{_mm(r['n1b']['experiment']['printed_m'][0])} mm (experiment), "
        f"{_mm(r['n1b']['simulation']['printed_distance_to_n1a_m'])} mm from n1a",
        f"the 3-fold symmetry predicts x = {_mm(pred_x)} mm (simulation column); the reading with "
        f"x negative is {_mm(nb['as_read_distance_to_prediction_m'])} mm from the prediction, the "
        f"printed value {_mm(nb['printed_distance_to_prediction_m'])} mm.",
    )
    L += [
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
    L += _opening(
        "Table 2's simulated posture from Table 1's inputs, \"relatively close\" to the experiment",
        f"node error mean {_mm(t2s['mean_m'])} mm to the simulation column and {_mm(t2e['mean_m'])} mm to "
        "the experiment column with Table 1's inputs (tension-driven, saddle held at l_s).",
    )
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
    L += ["## Is Table 2 an equilibrium?", ""]
    L += _opening(
        "Table 2's simulation column as the equilibrium for Table 1's tensions",
        f"a generalized-force residual of {_f(g['table2_equilibrium']['residual_table1']['norm'])} there.",
    )
    L += [
        "The coordinates that best reproduce Table 2's simulated nodes (n1b as read) are found first "
        "(kinematic fit), then the equilibrium equations are evaluated there.",
        "",
        "| formulation | kinematic fit: node error mean / max (mm) | residual with Table 1 tensions (norm, max) | "
        "best-fit non-negative tensions (N) | residual with best-fit tensions |",
        "|---|---|---|---|---|",
    ]
    for name, e in (("general", g), ("paper", p)):
        te = e["table2_equilibrium"]
        best = ", ".join(f"{k} {v:.1f}" for k, v in te["best_fit_tensions_n"].items())
        L.append(
            f"| {name} | {_mm(te['geometry_fit']['mean_m'])} / {_mm(te['geometry_fit']['max_m'])} | "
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
        f"The kinematics fit Table 2 to {_mm(g['table2_equilibrium']['geometry_fit']['mean_m'])} mm on "
        "average, so the geometry is this robot's; but the tensions that would hold exactly that geometry "
        "are essentially zero: the printed posture is not balanced by Table 1's tensions, nor by any other "
        "non-negative ones. A table rounded to millimetres and not 3-fold symmetric (see the symmetric "
        "floor) need not be an exact equilibrium; the next section finds the equilibria nearest to it: "
        f"within a mean of {_mmv(r['diagnosis']['best']['simulation']['mean_mm'])} mm, at a passive/active "
        f"ratio of {r['diagnosis']['best']['simulation']['ratio']:.3f}.",
        "",
    ]

    L += _diagnosis(r)
    L += _floor(r)

    # stability
    L += ["## Stability: tension control versus position control", ""]
    st = r["stability"]
    L += _opening(
        "no stability analysis",
        "; ".join(f"{k}: {'stable' if v['stable'] else 'unstable'}" for k, v in st.items()) + ".",
    )
    L += [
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

    L += _calibration(r)

    # motion
    L += ["## Motion (Section 4.2) and the Table 3 analogue", ""]
    t3 = r["table3_paper_m"]
    L += _opening(
        f"average node errors of {_f(1000 * min(t3.values()))}-{_f(1000 * max(t3.values()))} mm over "
        "the 35 s "
        "motion (Table 3)",
        f"mean {_mm(ms['mean_m'])} mm with the exact plate path and {_mm(mn['mean_m'])} mm (max "
        f"{_mm(mn['max_m'])}) with 1 mm of plate noise, servo-driven.",
    )
    ch = r["motion"]["choices"]
    L += [
        f"Figure 7's amplitudes and period are not given as numbers, so the synthetic motion is: "
        f"{ch['duration_s']:g} s at {ch['rate_hz']:g} Hz, the three active inputs sinusoidal with period "
        f"{ch['period_s']:g} s and phases 0/120/240 deg, amplitude {ch['tension_amplitude_n']:g} N "
        f"(tension-driven, the paper's variable) or {1000 * ch['length_amplitude_m']:g} mm of wire "
        "(servo-driven, the rig). The forward motion is solved, then its plate positions are given to the "
        "inverse problem (Eq. 27, nonlinear) and the recovered nodes are compared with the forward ones; "
        f"the noisy run adds {1000 * ch['noise_m']:g} mm (1 sigma, per axis) to the plate positions. The "
        f"inverse runs use every {ch['noisy_samples_every']}th sample "
        f"({ch['rate_hz'] / ch['noisy_samples_every']:g} Hz).",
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
            "Per node: the average over the samples of the node's distance to the forward "
            "posture (Table 3's quantity), and its median; the last rows are the report's node "
            "error over those averages (mean and max over the nine moving nodes).",
            "",
            "| node | Table 3 (paper, mm) | exact plate path: mean (mm) | 1 mm noise: mean (mm) | "
            "1 mm noise: median (mm) | noise in x, y only: mean (mm) | noise in x, y only: median (mm) |",
            "|---|---|---|---|---|---|---|",
        ]
        for n in paperdata.NODE_ORDER:
            L.append(
                f"| {n} | {_mm(t3[n])} | {_mm(m['exact']['average_node_error_m'][n])} | "
                f"{_mm(m['noise_1mm']['average_node_error_m'][n])} | {_mm(m['noise_1mm']['median_node_error_m'][n])} | "
                f"{_mm(m['noise_1mm_xy_only']['average_node_error_m'][n])} | "
                f"{_mm(m['noise_1mm_xy_only']['median_node_error_m'][n])} |"
            )
        st = {k: motion_statistic(m[k]) for k in ("exact", "noise_1mm", "noise_1mm_xy_only")}
        t3m = [t3[n] for n in paperdata.MOVING_NODES]
        for stat in ("mean", "max"):
            agg = sum(t3m) / len(t3m) if stat == "mean" else max(t3m)
            L.append(
                f"| **{stat}, 9 moving nodes** | {_mm(agg)} | {_mm(st['exact'][stat + '_m'])} | "
                f"{_mm(st['noise_1mm'][stat + '_m'])} | - | "
                f"{_mm(st['noise_1mm_xy_only'][stat + '_m'])} | - |"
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

    # dynamics
    dyn = r.get("dynamics") or {}
    L += ["## Dynamics: the servo-driven motion in MuJoCo", ""]
    if not dyn.get("run"):
        L += _opening(
            "a quasi-static model of the motion (Section 4.2)",
            f"no dynamic run ({dyn.get('note')}).",
        )
    else:
        L += _opening(
            "a quasi-static model of the motion (Section 4.2)",
            f"a largest node difference of {_mm(dyn['max_node_difference_m'])} mm between the dynamic "
            f"and the quasi-static run (at t = {dyn['time_of_max_s']:.2f} s), "
            f"{_mm(dyn['max_node_difference_second_half_m'])} mm in the second half.",
        )
        L += [
            f"The 35 s trajectory `{Path(dyn['trajectory']).name}` drives the held active lengths "
            f"(spool radius {1000 * dyn['spool_radius_m']:g} mm) of the MJCF model "
            "(`prismgen export --format mjcf`; servos of stiffness "
            f"{dyn['servo_kp_n_per_m']:g} N/m, joint damping {dyn['damping_rate_per_s']:g}/s, time "
            f"step {dyn['timestep_s']:g} s); {dyn['frames']} frames every {dyn['every_s']:g} s are "
            "compared with prismgen's quasi-static solves of the same model "
            f"({dyn['quasi_static_converged']}/{dyn['frames']} converged). The nodes travel "
            f"{_mm(dyn['quasi_static_node_travel_m'])} mm quasi-statically; the largest tension "
            f"difference is {dyn['max_tension_difference_n']:.2f} N. {dyn['sentence']}",
            "",
        ]

    L += _friction(r)

    # figures
    L += ["## Figures", ""]
    L += _opening(
        "Figures 6, 10 and 11",
        "their analogues below; each says which actuation and which table column it shows.",
    )
    for k, v in r["figures"].items():
        name = v.rsplit("/", 1)[-1]
        L.append(f"- {k}: ![{k}]({name})")
    L.append("")
    return "\n".join(L)


def _diagnosis(r: dict) -> list[str]:
    d, det = r["diagnosis"], r["diagnosis_details"]
    bs, be = d["best"]["simulation"], d["best"]["experiment"]
    L = ["## Why Table 2 comes out as it does", ""]
    L += _opening(
        f"Table 2 for Table 1's tensions (passive / active = {det['table1_ratio']:.3f})",
        f"Table 2 at a ratio of {bs['ratio']:.3f} (simulation column, mean {_mmv(bs['mean_mm'])} mm) "
        f"and {be['ratio']:.3f} (experiment, mean {_mmv(be['mean_mm'])} mm).",
    )
    L += [diagnosis_sentence(r), ""]
    L += [
        "The ratio is the passive over the active tension. Two scans, tension-driven with the saddle "
        "held at l_s: the passive tension with the actives at Table 1's 65 N, and the active tension "
        "with the passives at Table 1's 90 N ("
        + ", ".join(
            f"{v} scan: {sc['solver']['points']} points in {sc['solver']['batched_calls']} batched "
            f"calls, {sc['solver']['batched_converged']} converged there, "
            f"{sc['solver'].get('serial_converged', 0)} more by the serial solver"
            for v, sc in det["scans"].items()
        )
        + "). Each batch grows outward from Table 1's point, every point warm-started from its "
        "nearest solved neighbour; every equilibrium is checked by evaluating the residual.",
        "",
        "| scan | twist changes sign at | best for simulation: ratio, tensions a/p/s (N), mean / max (mm) "
        "| best for experiment |",
        "|---|---|---|---|",
    ]
    for vary, sc in det["scans"].items():
        ch = (
            ", ".join(
                f"{c['ratio']:.3f} (between {c['between'][0]:.3f} and {c['between'][1]:.3f})"
                for c in sc["twist_sign_change"]
            )
            or "no sign change"
        )
        cells = []
        for col in ("simulation", "experiment"):
            b = sc["best"][col]
            cells.append(
                f"{b['ratio']:.3f}: {b['active_n']:.1f} / {b['passive_n']:.1f} / {b['saddle_n']:.1f}; "
                f"{_mm(b['mean_m'])} / {_mm(b['max_m'])}"
                if b.get("converged")
                else "-"
            )
        L.append(f"| {vary} tension varied | {ch} | {cells[0]} | {cells[1]} |")
    L += [
        "",
        f"The sign change ({det['how_sign_change']}) of the passive scan is the headline number "
        f"({d['twist_sign_change_ratio']:.3f}): its actives stay at the value the load cells measure. "
        "The best ratios are refined between the grid's neighbours by a bounded 1-D search. "
        "The two scans differ only through gravity's weight beside the tensions. See the twist figure.",
        "",
        "**Table 1's three values permuted** among the wire groups (active, passive, saddle). With the "
        "saddle held at l_s its assigned value is unused and its tension is solved; with the saddle at "
        "the assigned tension its length is free.",
        "",
        "| active (N) | passive (N) | saddle (N) | saddle | ratio | converged | twist (rad) | saddle "
        "tension (N) / length (m) | simulation: mean / max (mm) | experiment: mean / max (mm) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for p in det["permutations"]:
        L.append(
            f"| {p['active_n']:g} | {p['passive_n']:g} | {p['saddle_n']:g} | "
            f"{'held at l_s' if p['saddle_held'] else 'at its tension'} | {p['ratio']:.3f} | "
            f"{'yes' if p['converged'] else 'no'} | {_f(p['twist_rad'])} | "
            f"{_f(p['saddle_tension_n'], 4)} / {_f(p['saddle_length_m'], 4)} | "
            f"{_mm(p['simulation_mean_m'])} / {_mm(p['simulation_max_m'])} | "
            f"{_mm(p['experiment_mean_m'])} / {_mm(p['experiment_max_m'])} |"
        )
    L += [
        "",
        "With the saddle at a fixed tension the structure has no equilibrium near Table 2: either "
        "none is found, or the one found has a saddle several metres long, nothing like the robot.",
        "",
        "**Mirrored wirings.** Built from the paper topology: each active or passive wire led to the "
        "other plate node next to its base node (pulley unchanged), and the saddle loop rerouted so "
        "that each bottom tip meets the other pair of top tips (both 3-fold symmetric ways, "
        "`saddle1` and `saddle2`); every combination, each generated as its own module (cached by "
        "content) and solved at Table 1's inputs and along the passive-tension scan (batched).",
        "",
        "| wiring | changed routes | at Table 1: twist (rad), simulation mean (mm) | scan points "
        "converged | best ratio, simulation mean / max (mm) | best ratio, experiment mean (mm) |",
        "|---|---|---|---|---|---|",
    ]
    for w in det["wirings"]:
        t1 = w["table1"]
        bs_, be_ = w["best"]["simulation"], w["best"]["experiment"]
        changed = "; ".join(
            f"{k} {v}" for k, v in w["routes"].items() if v != det["paper_routes"][k]
        )
        L.append(
            f"| {w['wiring']} | {changed} | "
            + (
                f"{t1['twist_rad']:+.3f}, {_mm(t1['simulation_mean_m'])}"
                if t1["converged"]
                else "no equilibrium found"
            )
            + f" | {w['scan_converged']}/{w['scan_points']} | "
            + (
                f"{bs_['ratio']:.3f}: {_mm(bs_['mean_m'])} / {_mm(bs_['max_m'])}"
                if bs_.get("converged")
                else "-"
            )
            + " | "
            + (f"{be_['ratio']:.3f}: {_mm(be_['mean_m'])}" if be_.get("converged") else "-")
            + " |"
        )
    L += [
        "",
        f"Best mirrored wiring: `{det['mirrored_wiring_best']}`, mean {_mmv(d['mirrored_wiring_best_mean_mm'])} mm "
        f"to the simulation column, against {_mmv(bs['mean_mm'])} mm for the paper's wiring at its best "
        + (
            "ratio: no mirrored wiring fits better."
            if d["mirrored_wiring_best_mean_mm"] >= bs["mean_mm"]
            else "ratio: this mirrored wiring fits better."
        )
        + " A wiring with no equilibrium found along the scan cannot be judged here.",
        "",
    ]
    return L


def _floor(r: dict) -> list[str]:
    f, det = r["symmetric_floor"], r["symmetric_floor_details"]
    L = ["## The symmetric floor", ""]
    L += _opening(
        "Table 2's nodes, which are not 3-fold symmetric",
        f"no 3-fold symmetric posture of this robot comes closer than mean {_mmv(f['simulation']['mean_mm'])} mm "
        f"(simulation column) and {_mmv(f['experiment']['mean_mm'])} mm (experiment column).",
    )
    L += [
        "Any model with symmetric inputs (equal tensions in each wire group, a symmetric robot) has "
        "a symmetric equilibrium. The closest 3-fold symmetric posture of this robot's kinematics: "
        "plate height and twist, one bar direction per stage (polar and azimuth angle at its held "
        "end), the other bars by the symmetry, every bar at its length; fitted by least squares, "
        "then the mean node distance itself minimised from there.",
        "",
        "| column | floor: mean / max (mm) | best ratio: mean (mm) | share of the best mean | share of "
        "the Table 1 mean | floor's twist (rad) | table's twist (rad) | model kinematics reproduce it to (mm) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for col in ("simulation", "experiment"):
        e, dd = f[col], det[col]
        L.append(
            f"| {col} | {_mmv(e['mean_mm'])} / {_mmv(e['max_mm'])} | "
            f"{_mmv(r['diagnosis']['best'][col]['mean_mm'])} | {100 * dd['share_of_best_model_mean']:.0f}% | "
            f"{100 * dd['share_of_table1_model_mean']:.0f}% | {dd['parameters']['plate_twist_rad']:+.3f} | "
            f"{dd['table_twist_rad']:+.3f} | {_mm(dd['model_kinematics_reproduce_it_max_m'])} |"
        )
    L += [
        "",
        "The share is the floor's mean over the model's: that much of the model's mean node error is the "
        "table's own asymmetry, which no symmetric model can remove. Self-check: the floor of the model's "
        f"own (symmetric) equilibrium is {_mm(det['self_check_model_posture_mean_m'])} mm.",
        "",
    ]
    return L


def _cal_table(c: dict) -> list[str]:
    L = [
        "| parameter | nominal | fitted | standard error | identifiable | at a bound |",
        "|---|---|---|---|---|---|",
    ]
    for k in c["parameters"]:
        L.append(
            f"| {k} | {_f(c['nominal'][k], 5)} | {_f(c['values'][k], 5)} | "
            f"{_f(c['standard_errors'][k], 3)} | {'yes' if c['identifiable'][k] else 'no'} | "
            f"{'AT ITS BOUND' if k in c['at_bound'] else 'no'} |"
        )
    return L


def _corr(c: dict) -> str:
    ps = c["parameters"]
    pairs = [
        f"{a} / {b} {c['correlations'][a][b]:+.3f}"
        for i, a in enumerate(ps)
        for b in ps[i + 1 :]
        if c["correlations"][a][b] is not None
    ]
    return ", ".join(pairs) or "-"


def _identifiability(sf: dict) -> str:
    """'every parameter identifiable, none at a bound', or which are not."""
    bad = sorted(
        {
            f"{k} ({col})"
            for col, e in sf.items()
            for k, v in e["parameters"].items()
            if not v["identifiable"]
        }
    )
    ends = sorted(
        {
            f"{k} ({col})"
            for col, e in sf.items()
            for k, v in e["parameters"].items()
            if v["at_bound"]
        }
    )
    text = "every parameter identifiable" if not bad else "not identifiable: " + ", ".join(bad)
    return text + (", none at a bound" if not ends else "; at a bound: " + ", ".join(ends))


def _calibration(r: dict) -> list[str]:
    cal = r["calibration"]
    det = cal["scale_fixed_details"]
    sf = cal["scale_fixed"]
    L = ["## Calibration: what one posture can identify", ""]
    L += _opening(
        "no calibration of the model (a posture calibration of the rig by its tension sensors)",
        f"with the actives fixed at the load cells' {det['active_tension_n']:g} N, node error mean "
        f"{_mmv(sf['simulation']['mean_mm'])} mm (simulation column) and {_mmv(sf['experiment']['mean_mm'])} mm "
        f"(experiment column); {_identifiability(sf)}.",
    )
    L += [
        "Nonlinear least squares through the solver (implicit-function Jacobian), fitted to the nine "
        "moving nodes of each column (n1b as read), tension-driven with the saddle held at the fitted "
        "l_s. The tension scale is fixed by a measured quantity: the rig's load cells measure the "
        f"active tensions, Table 1 gives {det['active_tension_n']:g} N. Geometry (radii, bar lengths, pulley "
        "offsets) is compiled into the generated code, so fitting it would regenerate a module per "
        "evaluation; it is not fitted here.",
        "",
    ]
    for name, title in (
        ("common", "one passive tension for the three passive wires, and l_s"),
        ("per_wire", "each passive wire's tension, and l_s"),
    ):
        fit = det["fits"][name]
        bounds = ", ".join(f"{k} {v[0]:g}..{v[1]:g}" for k, v in fit["bounds"].items())
        L += [
            f"### Scale fixed: {title}"
            + (" (report.json: calibration.scale_fixed)" if name == det["primary"] else ""),
            "",
            f"Bounds: {bounds}.",
            "",
        ]
        for col in ("simulation", "experiment"):
            c = fit[col]
            L += [
                f"**{col.capitalize()} column**: node error mean {_mm(c['mean_before_m'])} -> "
                f"{_mm(c['mean_after_m'])} mm, max {_mm(c['max_before_m'])} -> {_mm(c['max_after_m'])} mm; "
                f"ratio {c['ratio']:.3f}; {c['evaluations']} solves; {c['message']}",
                "",
            ]
            L += _cal_table(c)
            loo = c["leave_one_out_m"]
            L += [
                "",
                f"Correlations: {_corr(c)}. Weakest direction: {c['unidentifiable_direction']}.",
                "Leave one node out (fit without it, predict it; mm): "
                + (", ".join(f"{n} {_mm(v)}" for n, v in loo.items()) if loo else "not run")
                + (
                    f"; mean {_mm(sum(loo.values()) / len(loo))} mm against {_mm(c['mean_after_m'])} mm in sample."
                    if loo
                    else "."
                ),
                "",
            ]
    free = cal["all_free"]
    L += [
        "### All free (for comparison): l_s and all six wire tensions",
        "",
        "Bounds: " + ", ".join(f"{k} {v[0]:g}..{v[1]:g}" for k, v in free["bounds"].items()) + ".",
        "",
    ]
    for col in ("simulation", "experiment"):
        c = free[col]
        L += [
            f"**{col.capitalize()} column**: node error mean {_mm(c['mean_before_m'])} -> "
            f"{_mm(c['mean_after_m'])} mm, max {_mm(c['max_after_m'])} mm; {c['evaluations']} solves.",
            "",
        ]
        L += _cal_table(c)
        L += [
            "",
            "Unidentifiable direction: "
            + c["unidentifiable_direction"]
            + " (components: "
            + ", ".join(f"{k} {v:+.2f}" for k, v in c["weakest_direction"].items() if abs(v) > 0.05)
            + "). Singular values of the relative-sensitivity Jacobian: "
            + ", ".join(_f(v) for v in c["singular_values"])
            + ".",
            "",
        ]
    L += [
        "With all seven free, one posture cannot fix the tension level: the fit slides along the "
        "common scale of all tensions, and its standard errors exceed the values. Fixing the actives "
        "at the measured 65 N removes that direction; what is left (the passive tension and l_s) is "
        "determined to a few percent, and the per-wire passive tensions come out nearly equal and "
        "almost perfectly correlated, so one posture says nothing about their differences beyond "
        "that they are small.",
        "",
    ]
    return L


def motion_statistic(run: dict) -> dict:
    """Mean and max over the nine moving nodes of the per-node average error of a run."""
    v = [run["average_node_error_m"][n] for n in paperdata.MOVING_NODES]
    ok = [x for x in v if x is not None and math.isfinite(x)]
    return {
        "mean_m": float(np.mean(ok)) if ok else float("nan"),
        "max_m": float(np.max(ok)) if ok else float("nan"),
    }


CONCLUSION_MAX_WORDS = 40


def _turn(rad: float) -> str:
    """A rotation about +z as seen from above: '22° clockwise'."""
    deg = math.degrees(rad)
    return f"{abs(deg):.0f}° {'anticlockwise' if deg > 0 else 'clockwise'}"


def swapped_tensions(r: dict) -> dict | None:
    """The permutation that gives the actives Table 1's passive value and the passives its
    active value (saddle held at l_s), if the diagnosis ran it."""
    det = r["diagnosis_details"]
    s_a, s_p = det["scans"]["passive"]["held_n"], det["scans"]["active"]["held_n"]
    return next(
        (
            p
            for p in det["permutations"]
            if p["saddle_held"] and p["active_n"] == s_p and p["passive_n"] == s_a
        ),
        None,
    )


def conclusion(r: dict) -> str:
    """The report for a reader in a hurry: at most CONCLUSION_MAX_WORDS plain words, every
    number from the report (Table 2's simulation column, n1b as read): the plate's turn
    with Table 1's tensions against the table's, the mean node distance, what comes close
    (the swapped tensions, else the best tension ratio) and the symmetric floor."""
    det = r["diagnosis_details"]
    t1 = r["formulations"]["general"]["table2"]["simulation"]["as_read"]["mean_m"]
    swap = swapped_tensions(r)
    text = (
        f"Seen from above, Table 1's tensions turn the model's plate "
        f"{_turn(det['model_twist_rad'])}, Table 2's simulated plate "
        f"{_turn(det['table2_twist_rad']['simulation'])}: mean node distance {1000 * t1:.0f} mm. "
    )
    if swap and swap["converged"] and swap["simulation_mean_m"] < t1:
        text += (
            f"Swapping active and passive tensions gives {1000 * swap['simulation_mean_m']:.0f} mm"
        )
    else:
        b = r["diagnosis"]["best"]["simulation"]
        text += f"A passive/active tension ratio of {b['ratio']:.2f} gives {b['mean_mm']:.0f} mm"
    floor = r["symmetric_floor"]["simulation"]["mean_mm"]
    return text + f"; Table 2's own asymmetry accounts for {floor:.0f} mm."


def diagnosis_sentence(r: dict) -> str:
    """The diagnosis in one sentence, from the numbers (the diagnosis section's lead)."""
    d = r["diagnosis"]
    det = r["diagnosis_details"]
    bs, be = d["best"]["simulation"], d["best"]["experiment"]
    fl = r["symmetric_floor"]
    swap = swapped_tensions(r)
    text = (
        f"Table 2 is what this model gives for a passive/active tension ratio near "
        f"{bs['ratio']:.2f} (simulation column, mean {bs['mean_mm']:.1f} mm) or "
        f"{be['ratio']:.2f} (experiment, {be['mean_mm']:.1f} mm), not Table 1's "
        f"{det['table1_ratio']:.2f}: the twist changes sign at a ratio of "
        f"{d['twist_sign_change_ratio']:.2f}"
    )
    if swap and swap["converged"]:
        text += (
            f", and Table 1's active and passive values swapped (actives {swap['active_n']:g} N, "
            f"passives {swap['passive_n']:g} N) give {1000 * swap['simulation_mean_m']:.1f} mm"
        )
    none = sum(1 for w in det["wirings"] if not w["scan_converged"])
    better = d["mirrored_wiring_best_mean_mm"] < bs["mean_mm"]
    text += (
        f"; {'a mirrored wiring does better' if better else 'no mirrored wiring does better'} "
        f"(best {d['mirrored_wiring_best_mean_mm']:.1f} mm"
        + (f"; {none} of {len(det['wirings'])} have no equilibrium along the scan" if none else "")
        + "), and "
        f"of what remains the table's own asymmetry accounts for {fl['simulation']['mean_mm']:.1f}"
        f" mm (simulation) and {fl['experiment']['mean_mm']:.1f} mm (experiment), the floor of "
        "any model with symmetric inputs."
    )
    return text


# the friction section's contact groups (prismgen.reference.friction.GROUPS) in words
GROUP_WORDS = {
    "all": "every contact (mid-node pulleys and the saddle's)",
    "mid": "the mid-node pulleys of the actives and passives only",
    "saddle": "the saddle loop's six contacts only",
}


def _case(det: dict, model: str, mu: float) -> dict:
    return next(c for c in det["cases"] if c["model"] == model and c["mu"] == mu)


def _yes(v) -> str:
    return {True: "yes", False: "no", None: "undetermined"}[v]


def _range(band: dict, qty: str, digits: int, unit: str) -> str:
    """A band's reach (certified points) with its ends' convergence in words."""
    b = band[qty]
    lo, hi = b["reached"]["min"], b["reached"]["max"]
    notes = []
    for end in ("min", "max"):
        e = b[end]
        if not e["converged"]:
            notes.append(f"{end} not converged")
        elif [c for c in e["at_search_edge"] if c not in ("plate.rot_x", "plate.rot_y")]:
            notes.append(f"{end} at the search's edge")
        elif abs(e["value"] - (lo if end == "min" else hi)) > 10**-digits:
            notes.append(f"{end}: a local extreme")
    text = f"{lo:.{digits}f}..{hi:.{digits}f}" + (f" {unit}" if unit else "")
    return text + (f" ({'; '.join(notes)})" if notes else "")


def _friction_cases(det: dict) -> tuple[dict, dict, dict]:
    """(the bearing case, the largest and the smallest capstan mu) of the section."""
    bear = next(c for c in det["cases"] if c["model"] == "bearing")
    cap = [c for c in det["cases"] if c["model"] == "capstan"]
    return bear, max(cap, key=lambda c: c["mu"]), min(cap, key=lambda c: c["mu"])


def friction_opening(r: dict) -> str:
    """The friction section's first line: what friction can reach, in one sentence."""
    det = r["friction_details"]
    bear, top, _ = _friction_cases(det)
    tv = det["verdicts"][f"capstan {top['mu']:g}"]
    bv = det["verdicts"][f"bearing {bear['mu']:g}"]
    tw = bear["band"]["twist"]["reached"]
    words = {"simulation": "simulated", "experiment": "measured"}
    reach = [words[col] for col in ("simulation", "experiment") if tv[col]["inside_band"]]
    head = (
        f"a band that holds Table 2's {' and '.join(reach)} twist and height together only with "
        f"sliding friction, capstan mu {top['mu']:g} at every contact"
        if reach
        else f"a band that holds neither column's twist and height, up to capstan mu {top['mu']:g}"
    )
    return (
        f"{head} (closest posture: mean {tv['simulation']['mean_mm']:.1f} mm to the simulation "
        f"column, {tv['experiment']['mean_mm']:.1f} mm to the experiment); with the pulleys' ball "
        f"bearings (bearing mu {bear['mu']:g}) the band's twist is {1e3 * (tw['max'] - tw['min']):.0f} "
        f"mrad wide and no posture in it comes closer than "
        f"{min(bv[c]['mean_mm'] for c in bv):.1f} mm."
    )


def friction_conclusion(r: dict) -> str:
    """The friction section's conclusion, from its numbers, ending with a plain verdict."""
    det = r["friction_details"]
    tab = det["tables"]
    fl = det["frictionless"]
    bear, top, low = _friction_cases(det)
    bv = det["verdicts"][f"bearing {bear['mu']:g}"]
    tv = det["verdicts"][f"capstan {top['mu']:g}"]
    b_near = min(bv[c]["mean_mm"] for c in bv)
    bearing_in = any(bv[c]["inside_band"] for c in bv)
    text = (
        f"With the robot's pulleys turning on ball bearings (the bearing model at mu "
        f"{bear['mu']:g}, {det['assumptions']['pulley_radius_m'] * 1e3:g} mm pulleys on "
        f"{det['assumptions']['bore_radius_m'] * 1e3:g} mm bores) the band's twist spans only "
        f"{_range(bear['band'], 'twist', 3, 'rad')} against Table 2's "
        f"{tab['simulation']['twist_rad']:+.3f} (simulation) and "
        f"{tab['experiment']['twist_rad']:+.3f} rad (experiment); no posture in it comes "
        f"closer than a mean of {b_near:.1f} mm to either column (frictionless: "
        f"{fl['simulation_mean_mm']:.1f} mm). "
    )
    sim, exp = tv["simulation"], tv["experiment"]
    cols = []
    for col, v in (("simulation", sim), ("experiment", exp)):
        tg = top["target"].get(col)
        where = {True: "inside the band", False: "outside it", None: "undetermined"}[
            v["inside_band"]
        ]
        if (
            v["inside_band"] is False
            and tg
            and tg["converged"]
            and abs(tg["twist_off_rad"]) <= det["assumptions"]["table_twist_tol_rad"]
        ):
            where += (
                f" (the nearest band point has its twist but lies "
                f"{abs(tg['height_off_m']) * 1e3:.1f} mm "
                f"{'lower' if tg['height_off_m'] < 0 else 'higher'})"
            )
        cols.append(
            f"the {col} column's twist and height are {where}, closest posture mean "
            f"{v['mean_mm']:.1f} mm" + (f" (max {v['max_mm']:.1f} mm)" if v["max_mm"] else "")
        )
    text += f"With sliding friction at every contact, capstan mu {top['mu']:g}: " + "; ".join(cols)
    lb = low["band"]["twist"]["reached"]["max"]
    lv = det["verdicts"][f"capstan {low['mu']:g}"]["experiment"]["mean_mm"]
    text += (
        f". At capstan mu {low['mu']:g} the twist reaches only {lb:+.3f} rad and the closest "
        f"posture stays {lv:.1f} mm (experiment) away. "
    )
    mo = {(m["model"], m["mu"]): m for m in det["motions"]}
    loops = ", ".join(
        f"{m['hysteresis_mm']:.1f} mm at {m['model']} mu {m['mu']:g}"
        + (" (every contact sticks)" if not m["slipped"] else "")
        for m in mo.values()
    )
    gap = max(m["max_motor_minus_plate_n"] for m in mo.values())
    text += (
        f"In the servo-driven stroke the loop is {loops}; the load cells read within "
        f"{gap:.1f} N of the plate side. "
    )
    # the plain verdict
    best_exp = r["diagnosis"]["best"]["experiment"]["mean_mm"]
    groups = {g["group"]: g["closest"]["experiment"]["mean"]["mean_mm"] for g in det["groups"]}
    if bearing_in:
        text += "So friction at the pulleys, even as built with ball bearings, can explain Table 2."
    elif sim["inside_band"] or exp["inside_band"]:
        text += (
            f"So the paper's hypothesis holds only if the wires slide over their pulleys with a "
            f"capstan mu above {low['mu']:g} (at {top['mu']:g}, the top of the realistic range, "
            "the band holds the simulated posture's twist and height): friction of that size at "
            "every contact"
            + (
                ", above all the saddle's,"
                if groups.get("saddle", 1e9) < groups.get("mid", 0)
                else ""
            )
            + f" turns the plate to Table 2's twist and brings it to a mean of "
            f"{exp['mean_mm']:.1f} mm from the experiment, against {best_exp:.1f} mm for the best "
            "tension ratio without friction; with the pulleys turning on ball bearings, as "
            "built, friction is far too small to explain Table 2."
        )
    else:
        text += (
            f"So friction at the pulleys does not explain Table 2, up to capstan mu {top['mu']:g} "
            "and with ball bearings."
        )
    return text


def _friction(r: dict) -> list[str]:
    f, det = r["friction"], r["friction_details"]
    a = det["assumptions"]
    tab = det["tables"]
    fl = det["frictionless"]
    best = r["diagnosis"]["best"]
    L = ["## Friction at the pulleys", ""]
    L += _opening(
        'that the discrepancies with Table 2 are likely due to "neglected friction terms (which '
        'are usually very difficult to model)" (Section 4.1)',
        friction_opening(r),
    )
    L += [
        "Table 2's simulation column is the paper's own frictionless simulation; its experiment "
        "column is the rig. Both are read with n1b's x negative, as everywhere after the initial "
        "posture. The robot guides every wire over a pulley at a mid node (3-D printed, ball "
        "bearings inside): one contact per active and passive wire, and the saddle loop runs over "
        "all six mid nodes, six contacts. Each contact sticks while its tensions lie inside a band "
        "and slips at its edge (docs/friction.md): `capstan` is a wire sliding on a fixed guide, "
        "exp(-mu theta) <= T_out/T_in <= exp(mu theta), with the wrap angle theta from the current "
        "geometry; `bearing` a pulley turning on its bearing, |T_in - T_out| r_p <= mu r_b |load|.",
        "",
        "**Where the load cells measure.** The paper installs one tension sensor per wire and does "
        "not say where on it; we take them at the motor (or spring) side, the route's start, so "
        "Table 1's 65 N and 90 N are the tensions before the first pulley. prismgen's cable law acts "
        "at a cable's first segment: exactly that tension.",
        "",
        "**Which rig.** The rig's actuation: the servos hold the active lengths, the passives are "
        "springs. Its posture calibration (Section 2) turns the motors until the sensors read Table "
        "1's tensions, so for Table 2 the servo lengths and the springs' rest lengths are whatever "
        "gives those readings: for one posture, the tension law at the first segment. The band is "
        "then every equilibrium with those readings whose contacts all lie inside their bands (any "
        "cable state; prismgen.statics.band, SLSQP, every point certified by the balance "
        "certificate), with the plate within "
        f"{a['tilt_reach_rad']:g} rad of level (the calibration levels it; Table 2's plates tilt "
        f"by 0.02-0.04 rad) and every other coordinate within {a['reach']:g} (m or rad) of the "
        "frictionless posture. Every closest posture below is also checked with the servos "
        "holding it (the actives at its own lengths, the passives springs, every contact held). "
        "A second rig, the file's own `actuation: rig` with the servo lengths of the frictionless "
        "posture, follows the table.",
        "",
        f"**Assumptions.** Capstan mu up to {a['capstan_mu_max']:g} (a wire dragging on a plastic "
        f"or metal guide); a ball bearing's coefficient, referred to its bore, of "
        f"{a['bearing_mu_range'][0]:g}-{a['bearing_mu_range'][1]:g}, with pulleys of "
        f"{a['pulley_radius_m'] * 1e3:g} mm radius on bores of {a['bore_radius_m'] * 1e3:g} mm "
        "radius (the paper gives no dimensions). A table value counts as inside the band within "
        f"the table's own precision: {a['table_height_tol_m'] * 1e3:g} mm of height, "
        f"{a['table_twist_tol_rad'] * 1e3:g} mrad of twist (Table 2 is printed in whole mm). Few "
        "mu values here (each band point costs 0.3-2 s); `benchmarks/friction_band_study.py` runs "
        "a finer grid of both models (`benchmarks/results/friction_band_study.*`).",
        "",
        f"Frictionless (Table 1's inputs): plate height {fl['height_m']:.4f} m, twist "
        f"{fl['twist_rad']:+.3f} rad, mean node distance {fl['simulation_mean_mm']:.1f} mm "
        f"(simulation column) and {fl['experiment_mean_mm']:.1f} mm (experiment). Table 2: height "
        f"{tab['simulation']['height_m']:.4f} m and twist {tab['simulation']['twist_rad']:+.3f} rad "
        f"(simulation), {tab['experiment']['height_m']:.4f} m and "
        f"{tab['experiment']['twist_rad']:+.3f} rad (experiment).",
        "",
        "| every contact | twist band (rad) | height band (m) | simulation: twist and height inside "
        "(twist / height alone) | closest, mean / max (mm) | experiment: inside (twist / height) "
        "| closest, mean / max (mm) | servos hold the converged points | band points converged | CPU (s) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for c in det["cases"]:
        v = det["verdicts"][f"{c['model']} {c['mu']:g}"]
        cells = []
        for col in ("simulation", "experiment"):
            e = v[col]
            cells.append(
                f"{_yes(e['inside_band'])} ({_yes(e.get('twist_inside'))} / "
                f"{_yes(e.get('height_inside'))})"
            )
            cells.append(f"{e['mean_mm']:.1f} / " + (f"{e['max_mm']:.1f}" if e["max_mm"] else "-"))
        held = c["band_points_held"]
        L.append(
            f"| {c['model']} mu {c['mu']:g} | {_range(c['band'], 'twist', 3, '')} | "
            f"{_range(c['band'], 'height', 4, '')} | {cells[0]} | {cells[1]} | {cells[2]} | {cells[3]} | "
            f"{sum(1 for h in held if h)}/{len(held)} stable | "
            f"{c['band_points_converged']}/{c['band_points']} | {c['cpu_s']:.1f} |"
        )
    L += [
        "",
        "A band's range is what its certified points reach (the four extremes and the closest "
        "postures): the band extends at least that far. An extreme that does not converge, ends on "
        "the search region's edge (other than the plate's tilt limit, part of the band's "
        "definition) or is passed by another certified point (a local extreme: the band is not "
        "convex) is marked; a table value beyond such an end is undetermined. Where the ends "
        "do not decide, the nearest band point to the table's twist and height decides (searched "
        "from the closest posture). The closest distances minimise the mean and, separately, the "
        "max of the nine moving nodes' distances (an epigraph variable for the max). Without "
        f"friction, the best passive/active tension ratio reaches {best['simulation']['mean_mm']:.1f} "
        f"mm (simulation) and {best['experiment']['mean_mm']:.1f} mm (experiment).",
        "",
    ]
    # groups
    L += [
        f"**Which contacts.** Capstan mu {det['groups'][0]['mu']:g} on one group of contacts, the "
        "others frictionless (experiment column):",
        "",
        "| contacts with friction | closest, mean / max (mm) | its twist (rad) | nearest band point "
        "to the table's twist and height: twist off (rad), height off (mm) |",
        "|---|---|---|---|",
    ]
    for g in det["groups"]:
        e = g["closest"]["experiment"]["mean"]
        tg = g["target"].get("experiment")
        L.append(
            f"| {GROUP_WORDS[g['group']]} | {e['mean_mm']:.1f} / {e['max_mm']:.1f} | "
            f"{e['twist_rad']:+.3f} | "
            + (
                f"{tg['twist_off_rad']:+.3f}, {tg['height_off_m'] * 1e3:+.1f}"
                + ("" if tg["converged"] else " (not converged)")
                if tg
                else "-"
            )
            + " |"
        )
    all_exp = _case(det, "capstan", det["groups"][0]["mu"])["closest"]["experiment"]["mean"]
    L += [
        "",
        f"Every contact together: {all_exp['mean_mm']:.1f} mm.",
        "",
    ]
    # servo lengths
    sv = det["servo_lengths"]
    cells = {col: sv["closest"][col]["mean"] for col in ("simulation", "experiment")}
    reads = cells["experiment"]["load_cells"]
    s_a = r["calibration"]["scale_fixed_details"]["active_tension_n"]
    L += [
        f"**The servo lengths of the frictionless posture** (the file's `actuation: rig`, capstan "
        f"mu {sv['mu']:g} at every contact): the closest postures are "
        f"{cells['simulation']['mean_mm']:.1f} mm (simulation) and "
        f"{cells['experiment']['mean_mm']:.1f} mm (experiment) away, twist "
        f"{cells['experiment']['twist_rad']:+.3f} rad; there the load cells would read "
        + ", ".join(f"{w} {reads[w]['motor_side_n']:.0f} N" for w in paperdata.ACTIVE)
        + f" (Table 1: {s_a:g} N)"
        + (
            ": held at these lengths, the band gets that close only with readings the rig did "
            "not see."
            if max(abs(reads[w]["motor_side_n"] - s_a) for w in paperdata.ACTIVE) > 0.1 * s_a
            else "."
        ),
        "",
    ]
    # spread
    sp = det["spread"]
    L += [
        f"**The spread between Table 2's columns.** The experiment column lies a mean of "
        f"{sp['spread_mean_mm']:.1f} mm from the paper's frictionless simulation (node by node). "
        f"Applied to this model's frictionless posture as a displacement, the band ({f['model']} mu "
        f"{f['mu_fit']:g}) reproduces it to a mean of {sp['left_mean_mm']:.1f} mm: friction can "
        f"account for {100 * sp['share']:.0f}% of the spread"
        + ("" if sp["converged"] else " (the search did not converge)")
        + ". By quantity: the columns differ by "
        f"{tab['experiment']['twist_rad'] - tab['simulation']['twist_rad']:+.3f} rad of twist, "
        "which the band's twist range covers many times over, and by "
        f"{(tab['experiment']['height_m'] - tab['simulation']['height_m']) * 1e3:+.1f} mm of "
        "height, which it does not reach together with the experiment's twist (above).",
        "",
    ]
    # motion
    L += [
        f"**Hysteresis of the servo-driven motion** (Figure 10/11 analogue; the rig: active "
        f"lengths held, passives springs, every contact with friction): the three active wires "
        f"shortened together by {a['stroke_m'] * 1e3:g} mm in {a['stroke_steps']} steps (the "
        "synthetic motion's amplitude) and lengthened back, the cables' state carried from step "
        "to step. The loop's width: at each shortening visited both ways, the largest distance of "
        "a moving node between the two postures.",
        "",
        "| model | loop width (mm) | left after the cycle (mm) | n21 travel, x / y (mm; "
        "frictionless) | load cell - plate side, largest (N) | contacts that slipped |",
        "|---|---|---|---|---|---|",
    ]
    for m in det["motions"]:
        xy = np.array(m["n21_m"])
        fr = np.array(m["n21_frictionless_m"])
        L.append(
            f"| {m['model']} mu {m['mu']:g} | {m['hysteresis_mm']:.2f} | {m['closing_gap_mm']:.2f} | "
            f"{1e3 * np.ptp(xy[:, 0]):.1f} / {1e3 * np.ptp(xy[:, 1]):.1f} "
            f"({1e3 * np.ptp(fr[:, 0]):.1f} / {1e3 * np.ptp(fr[:, 1]):.1f}) | "
            f"{m['max_motor_minus_plate_n']:.2f} | {', '.join(m['slipped']) or 'none: all stick'} |"
            + ("" if m["converged"] else " (not every step converged)")
        )
    L += [
        "",
        "A contact that sticks keeps its segments' lengths: the motion is elastic and the loop "
        "closes; the loop opens where contacts slip. The load cell reads the motor side; the "
        "plate is pulled by the last segment.",
        "",
        f"**Conclusion.** {friction_conclusion(r)}",
        "",
        f"This section took {det.get('phase_cpu_s', det['cpu_s']):.1f} s of CPU "
        f'(`phase_seconds`: "friction at the pulleys"), its figure '
        f"{det.get('figure_cpu_s', 0.0):.1f} s more.",
        "",
    ]
    return L


def summary(r: dict) -> str:
    """The console summary: the same numbers, from the same report entries, as report.md."""
    g = r["formulations"]["general"]
    lines = [
        f"reference case written in {r['seconds']:.1f} s ({r['cpu_seconds']:.1f} s CPU)",
        f"general formulation: {'converged' if g['converged'] else 'NOT converged'}, plate z "
        f"{g['plate']['z']:.4f} m, twist {r['diagnosis_details']['model_twist_rad']:.3f} rad, "
        f"saddle {g['saddle_tension_n']:.1f} N, "
        f"{'stable' if g['stability']['stable'] else 'unstable'} under tension control",
        f"node error = {STATISTIC}",
    ]
    for col in ("simulation", "experiment"):
        t2 = g["table2"][col]["as_read"]
        b = r["diagnosis"]["best"][col]
        cal = r["calibration"]["scale_fixed"][col]
        fl = r["symmetric_floor"][col]
        lines.append(
            f"Table 2 {col} (n1b as read): Table 1 inputs mean {_mm(t2['mean_m'])} mm (max "
            f"{_mm(t2['max_m'])}); best ratio {b['ratio']:.3f} mean {b['mean_mm']:.1f} mm (max "
            f"{b['max_mm']:.1f}); calibrated, actives at 65 N: mean {cal['mean_mm']:.1f} mm "
            f"(max {cal['max_mm']:.1f}); symmetric floor mean {fl['mean_mm']:.1f} mm (max "
            f"{fl['max_mm']:.1f})"
        )
    m = r["motion"]["length"]
    ex, no = motion_statistic(m["exact"]), motion_statistic(m["noise_1mm"])
    lines.append(
        f"motion (servo-driven), inverse problem from the plate path: mean {_mm(ex['mean_m'])} "
        f"mm (max {_mm(ex['max_m'])}) exact, mean {_mm(no['mean_m'])} mm (max "
        f"{_mm(no['max_m'])}) with 1 mm noise"
    )
    f = r.get("friction")
    if f:
        lines.append(
            f"friction at the pulleys: closest band posture ({f['model']} mu {f['mu_fit']:g}) "
            f"mean {f['simulation']['mean_mm']:.1f} mm (simulation), "
            f"{f['experiment']['mean_mm']:.1f} mm (experiment); inside the band: simulation "
            f"{_yes(f['simulation']['inside_band'])}, experiment "
            f"{_yes(f['experiment']['inside_band'])}; loop {f['hysteresis_mm']:.2f} mm"
        )
    lines.append("conclusion: " + conclusion(r))
    return "\n".join(lines)
