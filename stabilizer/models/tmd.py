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

from .linear import LinearModel
from .parameters import Params
from .system_i import den_hartog_start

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


class TunedMassDamper(LinearModel):
    """The classical tuned-mass-damper limit of System I."""

    name = "tmd"
    system = "tmd"
    label = "tmd"
    title = "classical tuned mass damper (System I linearised, no gravity cross-coupling)"
    params_type = Params

    def matrices(self, params):
        """System I's matrices without the gravity cross-coupling: K = diag(1, Q²)."""
        p = params
        mb, arm = p.mu_bar, p.arm
        return (((1.0, mb * arm), (arm, 1.0)), ((p.kappa0, 0.0), (0.0, p.kappa)),
                ((1.0, 0.0), (0.0, p.Q * p.Q)), (1.0, 0.0))

    def coupling(self, params, eta):
        """−(1+α)η²: eq. (6) without the gravity term q²."""
        eta = np.asarray(eta, dtype=float)
        return -params.arm * eta * eta

    def start(self, params) -> dict:
        """Den Hartog's tuning (Ormondroyd & Den Hartog 1928) at the absorber's position."""
        return den_hartog_start(params, params.alpha)


TMD = TunedMassDamper()
