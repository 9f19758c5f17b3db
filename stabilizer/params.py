"""The dimensionless parameter set of the paper's eq. (3).

Conventions (written down once, used everywhere)
-----------------------------------------------
* Angles are in radians; ``R`` is the roll (pendulum) amplitude in radians.
* Lengths are scaled by the pendulum length ``l`` (for a vessel: ``l = GM``):
  ``w = u / l``, ``alpha = l0 / l``.
* Time is scaled by ``omega0 = sqrt(g / l_c)``, the natural frequency of the pendulum
  with the absorber *locked* (``u = 0``): ``tau = omega0 * t``; ``eta = omega / omega0``.
* ``l_c = [M l^2 + m (l + l0)^2] / [M l + m (l + l0)]`` is the reduced length of the
  locked system; ``q^2 = g / (l omega0^2) = l_c / l``.

Only the six independent inputs of eq. (3) are stored; every derived value
(``mu_bar``, ``q2``, ``f(eta)``, ``h_minus(eta)``, ``h_plus(eta)``) is computed.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Params", "ParameterError", "derived_groups"]


def derived_groups(mu, alpha):
    """(1 + μ(1+α)², μ̄, q²) of eq. (3), by plain arithmetic.

    Works for floats, numpy arrays and CasADi expressions alike, so that the
    optimiser's symbolic model and the numeric code share one formula.
    """
    inertia = 1.0 + mu * (1.0 + alpha) ** 2
    return inertia, mu / inertia, inertia / (1.0 + mu * (1.0 + alpha))


class ParameterError(ValueError):
    """An invalid dimensionless parameter.

    Attributes
    ----------
    name : str
        The parameter's name as in :class:`Params` (``"mu"``, ``"Q"``, ...).
    value : object
        The offending value.
    valid : str
        What would be valid, in words.
    """

    def __init__(self, name: str, value: object, valid: str):
        self.name = name
        self.value = value
        self.valid = valid
        super().__init__(f"{name} = {value!r} is invalid: {valid}")


# name -> (what is valid, lower bound, is the bound itself valid?)
_RANGES = {
    "eps": ("excitation amplitude ε must be a finite number ≥ 0", 0.0, True),
    "mu": ("mass ratio μ = m/M must be a finite number ≥ 0 (0 is the bare pendulum)", 0.0, True),
    "alpha": ("absorber offset α = l0/l must be a finite number", -math.inf, False),
    "kappa0": ("pendulum damping κ0 must be a finite number ≥ 0", 0.0, True),
    "kappa": ("absorber damping κ must be a finite number ≥ 0", 0.0, True),
    "Q": ("absorber frequency ratio Q must be a finite number > 0", 0.0, False),
}


@dataclass(frozen=True, slots=True)
class Params:
    """Dimensionless parameters of eq. (3) (System I) and eq. (14) (System II).

    Parameters
    ----------
    eps : float
        Excitation amplitude ε = P / (M l ω0² [1 + μ(1+α)²]) ≥ 0 (eq. 3).
    mu : float
        Mass ratio μ = m / M ≥ 0. ``mu = 0`` is the bare pendulum.
    alpha : float
        Absorber offset α = l0 / l; positive when the absorber sits below the
        pendulum's centre of gravity. Must satisfy 1 + μ(1+α) > 0 (positive
        restoring moment of the locked system).
    kappa0 : float
        Pendulum damping κ0 = b0 / (ω0 M l² [1 + μ(1+α)²]) ≥ 0; for a vessel κ0 = 2ζ.
    kappa : float
        Absorber damping κ = b / (ω0 m) ≥ 0.
    Q : float
        Absorber frequency ratio Q = sqrt(k/m) / ω0 > 0.

    Raises
    ------
    ParameterError
        A ``ValueError`` naming the parameter, its value and the valid range.
    """

    eps: float
    mu: float
    alpha: float
    kappa0: float
    kappa: float
    Q: float

    def __post_init__(self) -> None:
        for name, (valid, low, inclusive) in _RANGES.items():
            raw = getattr(self, name)
            if isinstance(raw, bool) or not isinstance(raw, (int, float, np.integer, np.floating)):
                raise ParameterError(name, raw, valid)
            value = float(raw)  # whole numbers must not change the arithmetic
            if not math.isfinite(value):
                raise ParameterError(name, raw, valid)
            if (value < low) if inclusive else (value <= low):
                raise ParameterError(name, raw, valid)
            object.__setattr__(self, name, value)
        if 1.0 + self.mu * (1.0 + self.alpha) <= 0.0:
            raise ParameterError(
                "alpha",
                self.alpha,
                f"1 + μ(1+α) must be > 0 (here μ = {self.mu!r}); otherwise the pendulum "
                "with the absorber locked has no positive restoring moment (l_c ≤ 0)",
            )

    # -- derived values (eq. 3, 6, 17) -------------------------------------------------
    @property
    def inertia_factor(self) -> float:
        """1 + μ(1+α)²: the locked system's inertia about the pivot over M l² (eq. 3)."""
        return derived_groups(self.mu, self.alpha)[0]

    @property
    def mu_bar(self) -> float:
        """μ̄ = μ / [1 + μ(1+α)²] (eq. 3)."""
        return derived_groups(self.mu, self.alpha)[1]

    @property
    def q2(self) -> float:
        """q² = g/(l ω0²) = l_c/l = [1 + μ(1+α)²] / [1 + μ(1+α)] (eq. 3)."""
        return derived_groups(self.mu, self.alpha)[2]

    def f(self, eta):
        """System I coupling f(η) = q² − (1+α)η² (eq. 6). Vectorised over ``eta``."""
        eta = np.asarray(eta, dtype=float)
        return self.q2 - (1.0 + self.alpha) * eta**2

    def h_minus(self, eta):
        """System II coupling h₋(η) = q² − 2(1+α)η² (eq. 17). Vectorised over ``eta``."""
        eta = np.asarray(eta, dtype=float)
        return self.q2 - 2.0 * (1.0 + self.alpha) * eta**2

    def h_plus(self, eta):
        """System II coupling h₊(η) = q² + 2(1+α)η² (eq. 17). Vectorised over ``eta``."""
        eta = np.asarray(eta, dtype=float)
        return self.q2 + 2.0 * (1.0 + self.alpha) * eta**2

    # -- conveniences ------------------------------------------------------------------
    def replace(self, **changes) -> "Params":
        """Return a copy with some inputs changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict[str, float]:
        """The six inputs as a plain dict (JSON-ready)."""
        return {name: getattr(self, name) for name in _RANGES}

    def derived(self) -> dict[str, float]:
        """The η-independent derived values as a plain dict."""
        return {"mu_bar": self.mu_bar, "q2": self.q2}

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Names of the six inputs, in the order of eq. (3)."""
        return tuple(_RANGES)
