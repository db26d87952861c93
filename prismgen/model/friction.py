"""Friction at a cable's pulley contacts: the rule book (models, bands, slip rows).

A cable's inner route nodes are its contacts (every node of a closed route). At a contact
the cable arrives along the segment before it (tension `t_prev`, from the route's start:
the motor or spring side) and leaves along the segment after it (`t_next`). `u_prev` and
`u_next` are the unit vectors from the contact node to its two route neighbours.

Two models, the same form: a contact sticks while, for both slip directions s = +1 (the
cable would slide toward the next segment, pulled by it) and s = -1 (toward the previous),

    g_s = s (t_next - t_prev) - allowance_s <= 0

and slips in direction s at g_s = 0 (the band's edge). The allowance is

- capstan (wire sliding on a fixed guide, the Euler-Eytelwein law
  exp(-mu theta) <= t_next / t_prev <= exp(mu theta)):
  allowance_s = (exp(mu theta) - 1) * t_low, t_low the tension on the side that does not
  pull (t_prev for s = +1, t_next for s = -1), theta = arccos(-u_prev . u_next) the wrap
  angle from the current geometry;
- bearing (a pulley turning on a bearing of bore radius r_b in a sheave of radius r_p: the
  bearing's friction moment mu r_b |F| against the tension difference's moment
  |t_next - t_prev| r_p, F = t_prev u_prev + t_next u_next the load on the axle):
  allowance_s = mu (r_b / r_p) |F|.

`contact_terms` gives g_s and its partials in the two tensions and the two unit vectors,
for the statics (its rows and Jacobian), the certificate (every contact's band) and the
MJCF export (the band's half-width at a posture). Plain float arithmetic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

FRICTION_MODELS = ("capstan", "bearing")
FRICTION_KEYS = ("model", "mu", "pulley_radius_m", "bore_radius_m")
# fields a model needs beyond mu
MODEL_FIELDS = {"capstan": (), "bearing": ("pulley_radius_m", "bore_radius_m")}
MU_MAX = 2.0  # a friction coefficient past this is a typo (steel on steel dry: ~0.8)
WRAP_TOL = 1e-9  # sin(theta) below this: the wire runs straight through (no wrap gradient)


@dataclass(frozen=True)
class Friction:
    """One cable's friction model at its contacts (SI; `mu` dimensionless)."""

    model: str
    mu: float
    pulley_radius_m: float | None = None
    bore_radius_m: float | None = None

    @property
    def active(self) -> bool:
        """Friction that changes anything (mu > 0)."""
        return self.mu > 0.0

    @property
    def bearing_ratio(self) -> float:
        """mu r_b / r_p: the allowance per newton of axle load (bearing model)."""
        return self.mu * float(self.bore_radius_m) / float(self.pulley_radius_m)

    def with_mu(self, mu: float) -> Friction:
        return Friction(self.model, float(mu), self.pulley_radius_m, self.bore_radius_m)

    def to_json(self) -> dict:
        out: dict = {"model": self.model, "mu": self.mu}
        if self.model == "bearing":
            out["pulley_radius_m"] = self.pulley_radius_m
            out["bore_radius_m"] = self.bore_radius_m
        return out

    def words(self) -> str:
        if self.model == "bearing":
            return (
                f"bearing mu {self.mu:g} (bore {self.bore_radius_m * 1e3:g} mm, "
                f"pulley {self.pulley_radius_m * 1e3:g} mm)"
            )
        return f"capstan mu {self.mu:g}"


def friction_problem(model: str, mu: float, pulley: float | None, bore: float | None) -> str | None:
    """What is wrong with a friction model's values, in words, or None."""
    if model not in FRICTION_MODELS:
        return f"model must be one of {', '.join(FRICTION_MODELS)}, got {model!r}"
    if not (math.isfinite(mu) and 0.0 <= mu <= MU_MAX):
        return f"mu must be >= 0 and <= {MU_MAX:g}, got {mu!r}"
    if model == "bearing":
        for name, v in (("pulley_radius_m", pulley), ("bore_radius_m", bore)):
            if v is None:
                return f"model bearing needs {name}"
            if not (math.isfinite(v) and 0.0 < v <= 1.0):
                return f"{name} must be > 0 and <= 1 m, got {v!r}"
        if bore >= pulley:  # type: ignore[operator]
            return f"bore_radius_m ({bore:g}) must be smaller than pulley_radius_m ({pulley:g})"
    return None


def wrap_angle(u_prev: tuple, u_next: tuple) -> float:
    """theta = arccos(-u_prev . u_next): 0 where the wire runs straight through, pi where it
    turns back on itself."""
    c = -(u_prev[0] * u_next[0] + u_prev[1] * u_next[1] + u_prev[2] * u_next[2])
    return math.acos(max(-1.0, min(1.0, c)))


def contact_terms(
    f: Friction, s: int, t_prev: float, t_next: float, u_prev: tuple, u_next: tuple
) -> tuple[float, float, float, list[float], list[float]]:
    """g_s at one contact and its partials: (g, dg/dt_prev, dg/dt_next, dg/du_prev,
    dg/du_next) (the last two as 3-lists). s = +1 or -1 (the slip direction)."""
    if f.model == "capstan":
        theta = wrap_angle(u_prev, u_next)
        kappa = math.exp(f.mu * theta)
        low = t_prev if s > 0 else t_next
        g = s * (t_next - t_prev) - (kappa - 1.0) * low
        dg_prev = -s - ((kappa - 1.0) if s > 0 else 0.0)
        dg_next = s - ((kappa - 1.0) if s < 0 else 0.0)
        # d theta / d u: theta = acos(c), c = -u_prev . u_next
        sin = math.sin(theta)
        if sin < WRAP_TOL:
            return g, dg_prev, dg_next, [0.0] * 3, [0.0] * 3
        k = -low * f.mu * kappa / sin  # dg/dtheta * dtheta/dc, dc/du_prev = -u_next
        return (
            g,
            dg_prev,
            dg_next,
            [k * u_next[i] for i in range(3)],
            [k * u_prev[i] for i in range(3)],
        )
    rho = f.bearing_ratio
    load = [t_prev * u_prev[i] + t_next * u_next[i] for i in range(3)]
    mag = math.sqrt(load[0] * load[0] + load[1] * load[1] + load[2] * load[2])
    g = s * (t_next - t_prev) - rho * mag
    if mag == 0.0:
        return g, -s, s, [0.0] * 3, [0.0] * 3
    unit = [v / mag for v in load]
    dot_prev = sum(unit[i] * u_prev[i] for i in range(3))
    dot_next = sum(unit[i] * u_next[i] for i in range(3))
    return (
        g,
        -s - rho * dot_prev,
        s - rho * dot_next,
        [-rho * t_prev * unit[i] for i in range(3)],
        [-rho * t_next * unit[i] for i in range(3)],
    )


def edge_residual(
    f: Friction, s: int, t_prev: float, t_next: float, u_prev: tuple, u_next: tuple
) -> float:
    """g_s alone (contact_terms' first value, without the partials)."""
    diff = s * (t_next - t_prev)
    if f.model == "capstan":
        low = t_prev if s > 0 else t_next
        return diff - (math.exp(f.mu * wrap_angle(u_prev, u_next)) - 1.0) * low
    load = [t_prev * u_prev[i] + t_next * u_next[i] for i in range(3)]
    return diff - f.bearing_ratio * math.sqrt(sum(v * v for v in load))


def band_excess(
    f: Friction, t_prev: float, t_next: float, u_prev: tuple, u_next: tuple
) -> tuple[float, int]:
    """(max(g_+, g_-), the direction of the larger): <= 0 inside the band (the contact can
    stick), > 0 by how many newtons it is outside, toward that direction."""
    gp = edge_residual(f, 1, t_prev, t_next, u_prev, u_next)
    gm = edge_residual(f, -1, t_prev, t_next, u_prev, u_next)
    return (gp, 1) if gp >= gm else (gm, -1)


def band_half_width(f: Friction, tension: float, u_prev: tuple, u_next: tuple) -> float:
    """How far the tension on one side may move, the other held at `tension`, before the
    contact slips (N): MuJoCo's tendon frictionloss at this posture (a symmetric band)."""
    if f.model == "capstan":
        return (math.exp(f.mu * wrap_angle(u_prev, u_next)) - 1.0) * tension
    load = [tension * (u_prev[i] + u_next[i]) for i in range(3)]
    return f.bearing_ratio * math.sqrt(sum(v * v for v in load))
