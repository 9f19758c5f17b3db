"""A U-tube anti-roll tank that realises a tuned System I absorber (Lloyd, *Seakeeping*, 1989).

Two wing reservoirs of width w_r (athwartships) with liquid height h_r, their centres a
distance w apart, joined by a duct of height h_d; the tank is x_t long (fore and aft). For a
reservoir level change z, continuity gives the duct velocity ż·w_r/h_d; with the duct length
taken as w (Lloyd's idealisation) the liquid's kinetic and potential energies per unit tank
length are

    T = ½ρ ż² (2 w_r h_r + w w_r²/h_d),   U = ρ g w_r z²,

so the tank's natural frequency is (``tests/validation/test_utank.py`` re-derives it)

    ω_t² = g / (h_r + w·w_r/(2 h_d)).

Moving the volume x_t w_r z from one reservoir to the other shifts the liquid's centre of mass
athwartships by u = ρ x_t w_r z w / m: the absorber stroke u of the paper's System I is a level
change z = u m / (ρ x_t w_r w), which must stay below h_r (a reservoir would run dry) — the
"cannot move more water than it holds" limit in geometric form.

:func:`size_u_tube` proposes a geometry for a tuned absorber period T_a and liquid mass m in a
hull of beam B, from proportions stated in :data:`PROPORTIONS`: the reservoirs' outer walls at
0.95·B/2, w_r = h_r = 0.15·B; then h_d follows from the period and x_t from the mass. It is a
first sizing for the period and the stroke, not a model of the tank's own dynamics (the
Section 3 analogy treats the liquid as a point mass; see docs/theory.md §5). The liquid mass
counts the duct between the reservoirs' inner walls, w − w_r; the frequency uses Lloyd's duct
length w.

The ship-consistent model (docs/theory.md §6) reads the same tank as a point absorber of
*effective* mass m_e = Q_t/L_t, Q_t = ρ w_r w² x_t/2 and L_t = g/ω_t², whose displacement is
u = L_t τ for the tank angle τ = 2z/w (Lloyd 1989; Holden, Perez & Fossen 2011;
``tests/validation/test_ship_derivation.py`` shows the equations coincide). With
``effective=True`` :func:`size_u_tube` sizes the tank so that m_e is the given mass; m_e is
30–50 % of the water for usual proportions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .data import G
from ..records import fields_dict

__all__ = ["UTube", "lloyd_frequency", "size_u_tube", "PROPORTIONS", "SEAWATER"]

#: density of sea water [kg/m³]
SEAWATER = 1025.0

#: the sizing rule's proportions of the beam B
PROPORTIONS = {"outer": 0.95, "reservoir_width": 0.15, "reservoir_height": 0.15}


def lloyd_frequency(w: float, w_r: float, h_r: float, h_d: float, g: float = G) -> float:
    """ω_t = sqrt(g / (h_r + w·w_r/(2 h_d))) [rad/s] of a U-tube tank (lengths in m)."""
    return math.sqrt(g / (h_r + w * w_r / (2.0 * h_d)))


@dataclass(frozen=True)
class UTube:
    """A U-tube geometry [m, kg] and what it gives: period [s], liquid mass, level change."""

    w: float
    w_r: float
    h_r: float
    h_d: float
    x_t: float
    density: float
    mass: float  # the liquid's mass [kg]
    period: float
    level_per_stroke: float  # reservoir level change z per metre of absorber stroke u [m/m]
    effective_mass: float = 0.0  # m_e = Q_t/L_t [kg], the point absorber of the ship model
    Q_t: float = 0.0  # ρ w_r w² x_t / 2 [kg·m]: the tank's free-surface moment (ΔGM = Q_t/M)

    def level(self, stroke: float) -> float:
        """Reservoir level change z [m] for an absorber stroke u [m]."""
        return stroke * self.level_per_stroke

    def to_dict(self) -> dict:
        return fields_dict(self)


def size_u_tube(period: float, mass: float, beam: float, *, density: float = SEAWATER,
                proportions: dict | None = None, effective: bool = False) -> UTube:
    """A U-tube tank of natural period ``period`` [s] holding ``mass`` [kg] in a hull of ``beam`` [m]
    (``effective``: ``mass`` is the effective moving mass m_e = Q_t/L_t, not the liquid's).

    Raises
    ------
    ValueError
        When no duct gives the period with these reservoirs (the period is too short for
        reservoirs that tall), naming the values.
    """
    p = {**PROPORTIONS, **(proportions or {})}
    for name, value in (("period", period), ("mass", mass), ("beam", beam), ("density", density)):
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"U-tube sizing: {name} must be a positive number, not {value!r}")
    w_r = p["reservoir_width"] * beam
    h_r = p["reservoir_height"] * beam
    w = p["outer"] * beam - w_r
    length = G * period**2 / (4.0 * math.pi**2)  # g/ω², the tank's equivalent pendulum length
    if length <= h_r:
        raise ValueError(f"U-tube sizing: a period of {period:.4g} s needs g/ω² = {length:.3g} m above the "
                         f"reservoir liquid height h_r = {h_r:.3g} m; no duct gives so short a period (a free-surface "
                         "tank would)")
    h_d = w * w_r / (2.0 * (length - h_r))
    area = 2.0 * w_r * h_r + (w - w_r) * h_d  # liquid cross-section: two reservoirs and the duct between
    per_length = density * w_r * w * w / 2.0  # Q_t per metre of tank length
    x_t = mass * length / per_length if effective else mass / (density * area)
    liquid = density * area * x_t
    level = w / (2.0 * length) if effective else liquid / (density * x_t * w_r * w)  # z = (w/2)·u/L_t
    return UTube(w=w, w_r=w_r, h_r=h_r, h_d=h_d, x_t=x_t, density=density, mass=liquid,
                 period=2.0 * math.pi / lloyd_frequency(w, w_r, h_r, h_d), level_per_stroke=level,
                 effective_mass=per_length * x_t / length, Q_t=per_length * x_t)


#: the room rule: the reservoirs' outer walls at this fraction of the half-beam (as :data:`PROPORTIONS`)
ROOM_OUTER = PROPORTIONS["outer"]


def size_in_room(period: float, mass: float, stroke: float, beam: float, bottom: float, top: float, length: float,
                 *, density: float = SEAWATER, points: int = 4001) -> dict:
    """The U-tube with the least liquid that gives a tuned absorber in a tank room.

    The rule: the room spans the hull, the reservoirs' outer walls at :data:`ROOM_OUTER`·B/2 (so
    W + w_r = 0.95·B); the duct lies on the room's floor (its centreline h_d/2 above ``bottom``) and
    the reservoirs reach the room's top. For reservoir width w_r and duct height h_d the period sets
    the fill, h = g/ω² − W w_r/(2h_d), and the effective mass Q_t/L_t = ``mass`` sets the length,
    x_t = 2 m_e L_t/(ρ w_r W²). The level change z = W u/(2 L_t) for the absorber's largest ``stroke``
    u must stay above the duct's top (h − h_d/2 ≥ z) and below the reservoirs' top, and the length
    within the room.

    At fixed w_r the liquid grows with h_d (∂/∂h_d of h + h_d/2 and of the duct's area are positive),
    and h − h_d/2 grows with h_d below √(W w_r): the least liquid is at the least h_d the duct-top limit
    allows, the smaller root of h_d² − 2(L_t − z)h_d + W w_r = 0. That leaves one variable, w_r,
    searched on a grid of ``points`` and refined by Brent's method within the feasible cells.

    The tank's effective height (the fill below the duct) is where the room puts it, not
    necessarily the point absorber's: the caller evaluates the tank as built.

    Returns ``{"tank": UTubeTank, "fill", "liquid_mass", "level", "x_t", "rule"}`` or ``{"error": why}``.
    """
    import numpy as np
    from scipy.optimize import minimize_scalar

    from .tanks import UTubeTank

    for name, value in (("period", period), ("mass", mass), ("beam", beam), ("length", length), ("stroke", stroke)):
        if not (math.isfinite(value) and value > 0):
            return {"error": f"U-tube sizing in the tank room: {name} must be a positive number, not {value!r}"}
    if not (math.isfinite(bottom) and math.isfinite(top) and 0.0 <= bottom < top):
        return {"error": f"U-tube sizing in the tank room: the room's bottom ({bottom!r} m) must be below its top "
                         f"({top!r} m)"}
    L = G * period**2 / (4.0 * math.pi**2)  # g/ω²
    outer, room = ROOM_OUTER * beam, top - bottom

    def design(wr):
        """(liquid, h_d, fill, x_t, level, feasible) at reservoir width ``wr`` (arrays)."""
        W = outer - wr
        z = W * stroke / (2.0 * L)
        disc = (L - z) ** 2 - W * wr
        with np.errstate(invalid="ignore"):
            hd = (L - z) - np.sqrt(np.where(disc >= 0, disc, np.nan))
            h = L - W * wr / (2.0 * hd)
            x_t = 2.0 * mass * L / (density * wr * W**2)
            liquid = density * x_t * (2.0 * wr * (h + hd / 2.0) + (W - wr) * hd)
            ok = (disc >= 0) & (hd > 0) & (hd < np.sqrt(W * wr)) & (room - hd / 2.0 - h >= z) & (x_t <= length) \
                & (W > wr)
        return np.where(ok, liquid, np.inf), hd, h, x_t, z, ok

    wr = np.linspace(1e-3, 0.5, points) * outer
    liquid, *_, ok = design(wr)
    if not ok.any():
        need = (outer - wr) * stroke / (2.0 * L)
        return {"error": f"no U-tube fits the tank room: its level change of about {float(np.min(need)):.3g} m each way "
                         f"above the duct and below the top needs more than the room's {room:.3g} m of height, or a "
                         f"room longer than {length:g} m"}
    i = int(np.argmin(liquid))
    lo, hi = wr[max(i - 1, 0)], wr[min(i + 1, points - 1)]
    found = minimize_scalar(lambda w: float(design(np.array([w]))[0][0]), bounds=(lo, hi), method="bounded",
                            options={"xatol": 1e-10 * outer})
    best = float(found.x) if float(design(np.array([found.x]))[0][0]) <= liquid[i] else float(wr[i])
    mass_l, hd, h, x_t, z, _ = (float(np.asarray(v)[0]) for v in design(np.array([best])))
    W = outer - best
    tank = UTubeTank(spacing=W, reservoir_width=best, duct_height=hd, length=x_t, duct_KG=bottom + hd / 2.0,
                     height=room - hd / 2.0, density=density)
    return {"tank": tank, "fill": h, "liquid_mass": mass_l, "level": z, "x_t": x_t, "rule":
            f"reservoirs' outer walls at {ROOM_OUTER:g}·B/2, the duct on the room's floor, the reservoirs to its top; "
            "the least liquid whose level change stays within the reservoirs and whose length fits the room (the "
            "duct as low as the level allows)"}
