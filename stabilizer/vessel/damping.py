"""Damping as built: a U-tube's duct losses and the hull's quadratic roll damping, from a row's columns.

The duct loses Δp = ½ρK·v_d|v_d| (K referred to the duct velocity v_d). With v_d = (w_r/h_d)·ż and
ż = (W/2)τ̇ (continuity between a reservoir and the duct), the loss power Δp·h_d x_t·v_d is the
dissipation of the equivalent point's stroke u = L_t τ, and in the ship model's variables
(``tests/validation/test_quadratic.py``, sympy)

    κq = K · w_r² W GM / (8 h_d² L_t²)                                     (:func:`loss_factor`)

A thin sharp-edged orifice of open area f·A_d in the duct (Idelchik, *Handbook of Hydraulic
Resistance*, 3rd ed. 1994, diagram 4-14, thin-walled orifice in a straight duct, Re ≳ 10⁵):

    K_o = (0.707 (1 − f)^0.375 + 1 − f)² / f²                              (:func:`orifice_loss`)

which is Borda–Carnot's loss of the jet's sudden expansion, (1/(C_c f) − 1)², with the jet's
contraction C_c = 1/(1 + 0.707(1 − f)^0.375) (0.586 for a small hole; Kirchhoff's free-streamline value
is π/(π + 2) = 0.611): derived in the test. (The handbook's earlier editions print √(1 − f) for
(1 − f)^0.375: 9 % less loss at f = 0.5.) The duct's own friction adds K_f = f_D·L_d/D_h (Darcy–Weisbach)
over the duct between the reservoirs' inner walls, L_d = W − w_r, with the rectangular duct's
hydraulic diameter D_h = 2h_d x_t/(h_d + x_t) and a turbulent friction factor f_D = 0.015 (Moody: a
welded-steel duct at Re ≈ 10⁶). Bends and the reservoir–duct junctions are not included: where they
are known, give the total as ``tank_loss_coefficient``.

The hull's roll damping moment is B1 φ̇ + B2 φ̇|φ̇| (ITTC 7.5-02-07-04.5, §3.1, rev. 2011). Its decay
coefficients (§3.3) are 2α = B1/(I + A44) and β = B2/(I + A44) [1/rad]: ``roll_damping_ratio`` is
ζ0 = α/ω0 and ``roll_damping_quadratic`` is β. In the ship model's time τ = ω0t, β is κ0q itself.
At a roll amplitude φ_a and frequency ω the equivalent ratio is ζ0 + (4/3π)(ω/ω0)β φ_a.

Everything here is SI and pure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError, Problem
from .schema import group

__all__ = ["Losses", "orifice_loss", "orifice_for_loss", "duct_friction", "loss_factor", "LOSS_FIELDS",
           "FRICTION_FACTOR", "PLAUSIBLE_LOSS", "PLAUSIBLE_BETA"]

#: the row's loss columns (declared in :mod:`.schema`)
LOSS_FIELDS = group("loss")
#: each loss column's attribute of :class:`Losses`
_LOSS_ATTRIBUTES = {"tank_loss_coefficient": "loss_coefficient", "tank_orifice_ratio": "orifice_ratio",
                    "roll_damping_quadratic": "roll_damping_quadratic"}
#: the duct's turbulent Darcy friction factor (Moody chart, welded steel, Re ≈ 10⁶)
FRICTION_FACTOR = 0.015
#: a loss coefficient beyond this is a closed valve, not a tank
PLAUSIBLE_LOSS = 1e5
#: a quadratic roll decay coefficient β beyond this [1/rad] is not a ship's (ships: about 0.01–0.5)
PLAUSIBLE_BETA = 2.0


def orifice_loss(f: float) -> float:
    """Idelchik's thin sharp-edged orifice, K_o referred to the duct velocity, for an open area ratio
    ``f`` in (0, 1] (module docstring)."""
    return (0.707 * (1.0 - f) ** 0.375 + 1.0 - f) ** 2 / (f * f)


def orifice_for_loss(K: float) -> float:
    """The open area ratio f whose orifice loss is ``K`` (NaN for K < 0; 1 for K = 0): K_o falls
    strictly from ∞ at f → 0 to 0 at f = 1, so the root is unique (bisection)."""
    if not K >= 0.0:
        return math.nan
    if K == 0.0:
        return 1.0
    lo, hi = 1e-12, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if orifice_loss(mid) > K:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15:
            break
    return 0.5 * (lo + hi)


def duct_friction(tank, factor: float = FRICTION_FACTOR) -> float:
    """K_f = f_D (W − w_r)/D_h of a U-tube's duct, D_h = 2h_d x_t/(h_d + x_t) (module docstring)."""
    D_h = 2.0 * tank.duct_height * tank.length / (tank.duct_height + tank.length)
    return factor * (tank.spacing - tank.reservoir_width) / D_h


def loss_factor(tank, fill: float, GM: float) -> float:
    """κq per unit K of a U-tube at ``fill`` on a row of GM ``GM``: w_r² W GM/(8 h_d² L_t²)."""
    L = tank.pendulum_length(fill)
    return tank.reservoir_width**2 * tank.spacing * GM / (8.0 * tank.duct_height**2 * L * L)


@dataclass(frozen=True)
class Losses:
    """A row's quadratic losses (the columns of :data:`LOSS_FIELDS`; None where not given).

    ``loss_coefficient`` and ``orifice_ratio`` describe a U-tube's duct (give one of them);
    ``roll_damping_quadratic`` is the hull's β.

    Raises
    ------
    InputError
        Naming each column that is not valid.
    """

    loss_coefficient: float | None = None
    orifice_ratio: float | None = None
    roll_damping_quadratic: float | None = None

    def __post_init__(self) -> None:
        problems = []
        for column, name in _LOSS_ATTRIBUTES.items():
            value = getattr(self, name)
            if value is None:
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                problems.append(Problem("must be a finite number", column=column, value=value))
                continue
            object.__setattr__(self, name, float(value))
        if problems:
            raise InputError(problems)
        K, f, beta = self.loss_coefficient, self.orifice_ratio, self.roll_damping_quadratic
        if K is not None and not 0.0 <= K <= PLAUSIBLE_LOSS:
            problems.append(Problem(f"a loss coefficient referred to the duct velocity is from 0 to {PLAUSIBLE_LOSS:g} "
                                    "(an open duct's friction is about 0.1–1, a sharp orifice of half the area about 4)",
                                    column="tank_loss_coefficient", value=K))
        if f is not None and not 0.0 < f <= 1.0:
            problems.append(Problem("the orifice's open area over the duct's is above 0 and at most 1 (1: no orifice)",
                                    column="tank_orifice_ratio", value=f))
        elif f is not None and orifice_loss(f) > PLAUSIBLE_LOSS:
            problems.append(Problem(f"an orifice this small is a closed valve (its loss coefficient "
                                    f"{orifice_loss(f):.3g} is above {PLAUSIBLE_LOSS:g})", column="tank_orifice_ratio",
                                    value=f))
        if K is not None and f is not None:
            problems.append(Problem("give either the loss coefficient or the orifice ratio (the loss coefficient is "
                                    "derived from the orifice ratio), not both", column="tank_orifice_ratio", value=f))
        if beta is not None and not 0.0 <= beta <= PLAUSIBLE_BETA:
            problems.append(Problem(f"ITTC's quadratic roll decay coefficient β = B2/(I + A44) is from 0 to "
                                    f"{PLAUSIBLE_BETA:g} per radian (ships: about 0.01–0.5)",
                                    column="roll_damping_quadratic", value=beta))
        if problems:
            raise InputError(problems)

    @property
    def tank_given(self) -> bool:
        """Whether the row gives the duct's loss (a coefficient or an orifice)."""
        return self.loss_coefficient is not None or self.orifice_ratio is not None

    @property
    def any(self) -> bool:
        return self.tank_given or bool(self.roll_damping_quadratic)

    def total_loss(self, tank) -> float | None:
        """K of the duct: the given coefficient, or the orifice's plus the duct's friction; None: not given."""
        if self.loss_coefficient is not None:
            return self.loss_coefficient
        if self.orifice_ratio is not None:
            return orifice_loss(self.orifice_ratio) + duct_friction(tank)
        return None

    @classmethod
    def from_columns(cls, values: dict) -> "Losses":
        """The losses of a row's loss columns (absent ones None)."""
        return cls(**{name: values.get(column) for column, name in _LOSS_ATTRIBUTES.items()})

    def to_dict(self) -> dict:
        """The loss columns and their values."""
        return {column: getattr(self, name) for column, name in _LOSS_ATTRIBUTES.items()}
