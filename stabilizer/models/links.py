"""Design links: model parameters that follow a design variable (a tank's fill through Q).

A tank of fixed geometry has one knob, its filling level h. On the ship model
(:class:`~stabilizer.models.parameters.ShipParams`, Q² = ω_t²/ω0², j = g/(GM ω0²)) the fill sets the
frequency ratio Q, and with it the effective mass ratio μ and the track offset α. Both tank types
give μ = λ·Q²/j with λ the GM loss of the modelled absorber (independent of the fill), so the GM
loss μj/Q² = λ is a constant of the geometry; α follows from the fill that gives Q
(:mod:`stabilizer.vessel.tanks` and ``tests/validation/test_tanks.py``). Q then stands for the fill
in the tuning NLP, and μ and α are its functions, written in plain arithmetic so that the same code
serves floats and CasADi symbols.

The level limits of a tank become stroke limits that depend on Q: r ≤ r_max(Q) in units of GM.

Lengths are in units of the row's GM, as everywhere in the models.
"""

from __future__ import annotations

import math
from typing import ClassVar

__all__ = ["DesignLink", "UTubeLink", "FreeSurfaceLink", "UTubeLinkWithoutLimits", "FreeSurfaceLinkWithoutLimits"]


def _log(x):
    """log for floats and CasADi symbols alike."""
    if isinstance(x, (int, float)):
        return math.log(x)
    import casadi as ca

    return ca.log(x)


class DesignLink:
    """Parameters set by functions of the design (a subclass per kind of link).

    ``constants`` are numbers of one row (the geometry in units of GM); the functions
    :meth:`expressions` and :meth:`stroke_limits` take them as an argument so that a tuning NLP can
    hold them as parameters (one NLP per kind of link, not per tank).
    """

    #: the parameters the link sets
    names: ClassVar[tuple] = ()
    #: the number of constants
    size: ClassVar[int] = 0
    #: whether :meth:`stroke_limits` gives any
    limits_stroke: ClassVar[bool] = False

    def __init__(self, constants):
        constants = tuple(float(c) for c in constants)
        if len(constants) != self.size or not all(math.isfinite(c) for c in constants):
            raise ValueError(f"{type(self).__name__}: {self.size} finite constants expected, got {constants!r}")
        self.constants = constants

    def __eq__(self, other):
        return type(self) is type(other) and self.constants == other.constants

    def __hash__(self):
        return hash((type(self).__name__, self.constants))

    def __repr__(self):
        return f"{type(self).__name__}{self.constants!r}"

    @staticmethod
    def expressions(values: dict, c) -> dict:
        """The linked parameters from the others (``values``: name → value or symbol)."""
        raise NotImplementedError

    @staticmethod
    def stroke_limits(values: dict, c) -> list:
        """Upper limits on the stroke amplitude r [units of GM] at these values."""
        return []

    @staticmethod
    def fill(values: dict, c):
        """The fill [units of GM] at these values."""
        raise NotImplementedError

    def apply(self, values: dict) -> dict:
        """``values`` with the linked parameters set (floats)."""
        return {**values, **self.expressions(values, self.constants)}

    def stroke_limit(self, values: dict) -> float:
        """The least of the stroke limits at these values (inf: none)."""
        limits = [float(x) for x in self.stroke_limits(values, self.constants)]
        return min(limits, default=math.inf)

    def fill_at(self, values: dict) -> float:
        return float(self.fill(values, self.constants))

    def without_limits(self) -> "DesignLink":
        """The same link with no stroke limits: for the rms objective (the limits hold at a wave
        height, not in a spectrum at ε = 1) and to find what the limits would need."""
        return _free(type(self))(self.constants)


class UTubeLink(DesignLink):
    """A U-tube: constants (λ, a0, W, H, h_d, c) in units of GM, with λ = Q_t/(M GM),
    a0 = (KG − duct_KG − c)/GM, W the spacing, H the reservoirs' height, h_d the duct height and
    c = W w_r/(2 h_d GM).

    ℓ = L_t/GM = j/Q² (ω_t² = g/L_t), h = ℓ − c, μ = λ/ℓ, α = a0 + ℓ; the reservoir level change
    z = W r/(2ℓ) must stay below H − h (overflow) and h − h_d/2 (the duct's top).
    """

    names = ("mu", "alpha")
    size = 6
    limits_stroke = True

    @staticmethod
    def expressions(values, c):
        lam, a0 = c[0], c[1]
        ell = values["inertia_ratio"] / (values["Q"] * values["Q"])
        return {"mu": lam / ell, "alpha": a0 + ell}

    @staticmethod
    def fill(values, c):
        return values["inertia_ratio"] / (values["Q"] * values["Q"]) - c[5]

    @staticmethod
    def stroke_limits(values, c):
        W, H, hd, cc = c[2], c[3], c[4], c[5]
        ell = values["inertia_ratio"] / (values["Q"] * values["Q"])
        h = ell - cc
        per = W / (2.0 * ell)  # level per stroke
        return [(H - h) / per, (h - hd / 2.0) / per]


class FreeSurfaceLink(DesignLink):
    """A rectangular free-surface tank: constants (λ, b0, k, H) in units of GM, with
    λ = m_1 g/(ω_1² M GM) = 8ρ l b³/(π⁴ M GM), b0 = (KG − bottom_KG)/GM, k = π GM/b and H the tank's
    height.

    t = tanh(k h) = Q²/(j k) (ω_1² = g k tanh(k h)), μ = λ Q²/j, the mode's coupling height
    z_1 = h − (2/k) tanh(k h/2) with tanh(k h/2) = t/(1 + √(1 − t²)), α = b0 − z_1; the wall's wave
    (4/π)·t·r must stay below H − h (the top) and h (the bottom).
    """

    names = ("mu", "alpha")
    size = 4
    limits_stroke = True

    @staticmethod
    def _t(values, c):
        return values["Q"] * values["Q"] / (values["inertia_ratio"] * c[2])

    @staticmethod
    def fill(values, c):
        t = FreeSurfaceLink._t(values, c)
        return 0.5 * _log((1.0 + t) / (1.0 - t)) / c[2]

    @staticmethod
    def expressions(values, c):
        lam, b0, k = c[0], c[1], c[2]
        t = FreeSurfaceLink._t(values, c)
        h = 0.5 * _log((1.0 + t) / (1.0 - t)) / k
        z1 = h - 2.0 * t / ((1.0 + (1.0 - t * t) ** 0.5) * k)
        return {"mu": lam * values["Q"] * values["Q"] / values["inertia_ratio"], "alpha": b0 - z1}

    @staticmethod
    def stroke_limits(values, c):
        t = FreeSurfaceLink._t(values, c)
        h = FreeSurfaceLink.fill(values, c)
        per = 4.0 * t / math.pi
        return [(c[3] - h) / per, h / per]



class UTubeLinkWithoutLimits(UTubeLink):
    """:class:`UTubeLink` without its level limits."""

    limits_stroke = False

    @staticmethod
    def stroke_limits(values, c):
        return []


class FreeSurfaceLinkWithoutLimits(FreeSurfaceLink):
    """:class:`FreeSurfaceLink` without its level limits."""

    limits_stroke = False

    @staticmethod
    def stroke_limits(values, c):
        return []


#: each kind of link and its kind without stroke limits (module-level classes: results pickle)
_FREE = {UTubeLink: UTubeLinkWithoutLimits, FreeSurfaceLink: FreeSurfaceLinkWithoutLimits}


def _free(kind: type) -> type:
    """The kind of link ``kind`` without stroke limits."""
    if not kind.limits_stroke:
        return kind
    try:
        return _FREE[kind]
    except KeyError:
        raise TypeError(f"{kind.__name__} has no kind without its stroke limits; add one to links._FREE") from None
