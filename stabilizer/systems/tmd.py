"""The classical tuned-mass-damper limit (``tmd``).

System I's linearisation (eq. 3 to first order) with the gravity cross-coupling
removed, i.e. without the ``μ̄ q² w`` term in the pendulum equation and the ``q² φ``
term in the absorber equation:

    φ'' + κ0 φ' + φ + μ̄ (1+α) w'' = ε cos(ητ + ψ)
    w'' + κ w' + Q² w + (1+α) φ'' = 0

Same normalisation as System I: time scaled by ω0 of the system with the absorber
locked. Its harmonic balance is System I's with the coupling f(η) of eq. (6)
replaced by −(1+α)η².

Mapping to Den Hartog's classical two-mass model (primary m1, k1, c1; absorber m2,
k2, c2; forcing F): put X = (1+α)φ (the primary's displacement at the absorber, in
units of l) and z = w (the absorber's stroke relative to the primary). Multiplying
the first equation by (1+α) gives the classical equations in time scaled by
ω0² = k1/(m1 + m2), with

    mass ratio         μ_DH = m2/m1 = μ(1+α)²           [m2/(m1+m2) = μ̄(1+α)²]
    primary frequency  ω1 = ω0 √(1 + μ_DH)
    tuning             f = ω2/ω1 = Q / √(1 + μ_DH)
    absorber damping   ζ = c2/(2 m2 ω2) = κ / (2Q)
    primary damping    ζ1 = c1/(2 m1 ω1) = κ0 √(1 + μ_DH) / 2
    forcing frequency  g = ω/ω1 = η / √(1 + μ_DH)
    response           x1/x_st = R/ε,   z/x_st = r / ((1+α) ε).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..params import Params
from .system_i import LinearSystem

__all__ = ["TunedMassDamper", "TMD", "DenHartog", "to_den_hartog", "from_den_hartog"]


@dataclass(frozen=True)
class DenHartog:
    """Den Hartog's classical TMD parameters (see the module docstring for the map)."""

    mass_ratio: float
    f: float
    zeta: float
    zeta1: float

    def frequency(self, eta):
        """Classical forcing ratio g = ω/ω1 for the paper's η."""
        return np.asarray(eta, dtype=float) / math.sqrt(1.0 + self.mass_ratio)


def to_den_hartog(params: Params) -> DenHartog:
    """Den Hartog's (μ_DH, f, ζ, ζ1) for the ``tmd`` parameters ``params``."""
    mdh = params.mu * (1.0 + params.alpha) ** 2
    s = math.sqrt(1.0 + mdh)
    return DenHartog(
        mass_ratio=mdh, f=params.Q / s, zeta=params.kappa / (2.0 * params.Q), zeta1=params.kappa0 * s / 2.0
    )


def from_den_hartog(mass_ratio: float, f: float, zeta: float, zeta1: float = 0.0, *, eps: float = 1.0,
                    alpha: float = 0.0) -> Params:
    """``tmd`` parameters reproducing Den Hartog's (μ_DH, f, ζ, ζ1).

    ``alpha`` is free (only μ(1+α)² matters to the TMD); μ = μ_DH/(1+α)².
    With ``eps = 1`` the response R is Den Hartog's amplification x1/x_st.
    """
    if 1.0 + alpha == 0.0:
        raise ValueError("alpha = -1 puts the absorber at the pivot: no TMD coupling; choose alpha != -1")
    s = math.sqrt(1.0 + mass_ratio)
    Q = f * s
    return Params(eps=eps, mu=mass_ratio / (1.0 + alpha) ** 2, alpha=alpha, kappa0=2.0 * zeta1 / s,
                  kappa=2.0 * zeta * Q, Q=Q)


class TunedMassDamper(LinearSystem):
    """The classical tuned-mass-damper limit of System I."""

    name = "tmd"
    title = "classical tuned mass damper (System I linearised, no gravity cross-coupling)"

    def accelerations(self, tau, phi, w, dphi, dw, params: Params, eta, psi=0.0):
        """Solve the (linear) TMD equations of the module docstring for ``(φ'', w'')``."""
        p = params
        mb, a1 = p.mu_bar, 1.0 + p.alpha
        f1 = p.eps * np.cos(eta * tau + psi) - p.kappa0 * dphi - phi
        f2 = -p.kappa * dw - p.Q**2 * w
        det = 1.0 - mb * a1 * a1
        return (f1 - mb * a1 * f2) / det, (f2 - a1 * f1) / det

    @staticmethod
    def coupling_expr(q2, alpha, eta):
        """−(1+α)η²: eq. (6) without the gravity term q²."""
        return -(1.0 + alpha) * eta * eta + 0.0 * q2

    @staticmethod
    def cross_stiffness_expr(mu_bar, q2):
        """No gravity cross-coupling: (0, 0)."""
        return 0.0, 0.0


TMD = TunedMassDamper()
