"""Names and index maps of the paper's formulation (no sympy: shared by the formulation,
which prints the module, and prismgen.paper.robot, which solves with it)."""

from __future__ import annotations

import numpy as np

from prismgen.errors import PrismgenError
from prismgen.model.topology import Topology

# ----------------------------------------------------------------- names and maps

COORDINATE_NAMES = (
    "theta_01x", "theta_01y", "theta_02x", "theta_02y", "theta_03x", "theta_03y",
    "theta_21x", "theta_21y", "theta_22x", "theta_22y", "theta_23x", "theta_23y",
    "u_px", "u_py", "u_pz", "phi_px", "phi_py", "phi_pz",
)  # fmt: skip
EXTRA_UNKNOWNS = ("f21", "f22", "f23", "s_s")
UNKNOWN_NAMES = COORDINATE_NAMES + EXTRA_UNKNOWNS

# joint (paper index) -> bar of the topology (Eq. 4: <1>=2, <2>=3, <3>=1; Eq. 6)
JOINT_BAR = {"01": "b13", "02": "b11", "03": "b12", "21": "b21", "22": "b22", "23": "b23"}
BAR_ENDS = {
    "b13": ("n01", "n13"), "b11": ("n02", "n11"), "b12": ("n03", "n12"),
    "b21": ("n21", "n1b"), "b22": ("n22", "n1a"), "b23": ("n23", "n1c"),
}  # fmt: skip
TOP_BAR_FORCE = {"b21": "f21", "b22": "f22", "b23": "f23"}
ROUTES = {
    "a1": ("n02", "n12", "n22"), "a2": ("n03", "n13", "n21"), "a3": ("n01", "n11", "n23"),
    "p1": ("n03", "n1b", "n22"), "p2": ("n01", "n1c", "n21"), "p3": ("n02", "n1a", "n23"),
    "s": ("n11", "n1c", "n13", "n1b", "n12", "n1a"),
}  # fmt: skip

GENERAL_COORDINATE = {}
for _j, _b in JOINT_BAR.items():
    GENERAL_COORDINATE[f"theta_{_j}x"] = f"{_b}.theta_x"
    GENERAL_COORDINATE[f"theta_{_j}y"] = f"{_b}.theta_y"
for _c in "xyz":
    GENERAL_COORDINATE[f"u_p{_c}"] = f"plate.{_c}"
    GENERAL_COORDINATE[f"phi_p{_c}"] = f"plate.phi_{_c}"

INPUT_NAMES = (
    "gravity.x", "gravity.y", "gravity.z", "m_tp", "m_L", "m_n",
    "a1.tension", "a2.tension", "a3.tension", "p1.tension", "p2.tension", "p3.tension",
    "s.length", "ce3.top_bar_weight_share", "ce4.node_weight_factor", "ce4.bar_weight_factor",
)  # fmt: skip
INPUT_SYMBOLS = (
    "g_x", "g_y", "g_z", "m_tp", "m_L", "m_n", "s_a1", "s_a2", "s_a3", "s_p1", "s_p2", "s_p3",
    "l_s", "w3", "a4", "b4",
)  # fmt: skip
# Eq. 19-21 as printed: -(m_n + m_L) g
CE4_AS_PRINTED = {"ce4.node_weight_factor": -1.0, "ce4.bar_weight_factor": -1.0}
# the general model's lumping (half of every bar's weight at each end)
GENERAL_LUMPING = {"ce3.top_bar_weight_share": 0.5}

RESIDUAL_NAMES = (
    "CE1 T01.ex' (Eq. 7)", "CE1 T02.ex' (Eq. 8)", "CE1 T03.ex' (Eq. 9)",
    "CE1 T01.ey' (Eq. 7)", "CE1 T02.ey' (Eq. 8)", "CE1 T03.ey' (Eq. 9)",
    "CE3 x (Eq. 15)", "CE3 y (Eq. 15)", "CE3 z (Eq. 15)",
    "CE4 n1a x (Eq. 19)", "CE4 n1a y (Eq. 19)", "CE4 n1a z (Eq. 19)",
    "CE4 n1b x (Eq. 20)", "CE4 n1b y (Eq. 20)", "CE4 n1b z (Eq. 20)",
    "CE4 n1c x (Eq. 21)", "CE4 n1c y (Eq. 21)", "CE4 n1c z (Eq. 21)",
    "CE5 x (Eq. 22)", "CE5 y (Eq. 22)", "CE5 z (Eq. 22)",
    "CE6 (Eq. 23)",
)  # fmt: skip
LITERAL_NAMES = (
    "c1 |T01|", "c2 |T02|", "c3 |T03|", "c4 |T21|", "c5 |T22|", "c6 |T23|",
    "c7 CE3 x", "c8 CE3 y", "c9 CE3 z",
    "c10 CE4 n1a x", "c11 CE4 n1a y", "c12 CE4 n1a z",
    "c13 CE4 n1b x", "c14 CE4 n1b y", "c15 CE4 n1b z",
    "c16 CE4 n1c x", "c17 CE4 n1c y", "c18 CE4 n1c z",
    "c19 CE5 x", "c20 CE5 y", "c21 CE5 z", "c22 CE6",
)  # fmt: skip
MOMENT_NAMES = ("T01", "T02", "T03", "T21", "T22", "T23")
CABLE_NAMES = tuple(ROUTES)
LENGTH_ROW = 21  # CE6, in m: scaled to mm like the general solver's length rows

STABILITY_NOTE = (
    "stability not assessed under formulation 'paper': CE1-CE6 are force and moment "
    "balances, not the gradient of a potential; use the general formulation's report"
)


def check_paper_robot(topology: Topology) -> None:
    """The paper's formulation is written for the paper's robot: check its structure."""

    def fail(msg: str) -> None:
        raise PrismgenError(
            f"topology {topology.name!r} cannot use formulation 'paper' (the paper's CE1-CE6 "
            f"are written for its triangular 2-stage robot): {msg}"
        )

    names = {b.name for b in topology.bodies}
    if names != {"base", "plate"}:
        fail(f"needs bodies base and plate, has {sorted(names)}")
    base, plate = topology.body("base"), topology.body("plate")
    if base.kind != "fixed" or plate.kind != "free":
        fail("base must be fixed and plate free")
    if set(base.nodes) != {"n01", "n02", "n03"} or set(plate.nodes) != {"n21", "n22", "n23"}:
        fail("base nodes must be n01..n03 and plate nodes n21..n23")
    bars = {b.name: b for b in topology.bars}
    if set(bars) != set(BAR_ENDS):
        fail(f"needs bars {sorted(BAR_ENDS)}, has {sorted(bars)}")
    for name, ends in BAR_ENDS.items():
        bar = bars[name]
        if tuple(bar.ends) != ends or topology.bar_kind(bar) != "rooted":
            fail(f"bar {name} must be rooted at {ends[0]} with tip {ends[1]}")
        want = "up" if ends[0].startswith("n0") else "down"
        if bar.zero_direction != want:
            fail(f"bar {name} must have zero_direction {want} (Eq. 4 / Eq. 6)")
    cables = {c.name: c for c in topology.cables}
    if set(cables) != set(ROUTES):
        fail(f"needs cables {sorted(ROUTES)}, has {sorted(cables)}")
    for name, route in ROUTES.items():
        c = cables[name]
        if tuple(c.route) != route or c.closed != (name == "s"):
            fail(f"cable {name} must run {' -> '.join(route)}{' (closed)' if name == 's' else ''}")
    r = np.array(list(plate.nodes.values()))
    if np.max(np.abs(r.sum(axis=0))) > 1e-5 or np.max(np.abs(plate.com)) > 1e-9:
        fail("Eq. 22 has no gravity moments: plate nodes must sum to its centre, com at 0")
