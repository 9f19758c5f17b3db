"""Published closed forms for the classical tuned mass damper (undamped primary).

Notation of the classical results (docs/references.md): mass ratio μ = m2/m1,
tuning f = ω2/ω1, absorber damping ratio ζ = c2/(2 m2 ω2), response x1/x_st. Use
:func:`stabilizer.models.tmd.from_den_hartog` to turn them into the paper's (Q, κ, μ, α).
"""

from __future__ import annotations

import math

__all__ = ["den_hartog", "nishihara_asami", "crandall_mark_h2"]


def den_hartog(mu: float) -> tuple[float, float, float]:
    """Den Hartog's fixed-point tuning (Ormondroyd & Den Hartog 1928; Brock 1946).

    Returns (f, ζ, fixed-point height) = (1/(1+μ), sqrt(3μ/(8(1+μ)³)), sqrt(1 + 2/μ)).
    """
    return 1.0 / (1.0 + mu), math.sqrt(3.0 * mu / (8.0 * (1.0 + mu) ** 3)), math.sqrt(1.0 + 2.0 / mu)


def nishihara_asami(mu: float) -> tuple[float, float]:
    """Exact H∞ optimum (Nishihara & Asami 2002, J. Vib. Acoust. 124:576): (f, ζ).

    f = (2/(1+μ))·sqrt[2(16 + 23μ + 9μ² + 2(2+μ)sqrt(4+3μ)) / (3(64 + 80μ + 27μ²))],
    ζ = ¼·sqrt[(8 + 9μ − 4 sqrt(4+3μ)) / (1+μ)].
    """
    r = math.sqrt(4.0 + 3.0 * mu)
    f = 2.0 / (1.0 + mu) * math.sqrt(2.0 * (16.0 + 23.0 * mu + 9.0 * mu**2 + 2.0 * (2.0 + mu) * r)
                                     / (3.0 * (64.0 + 80.0 * mu + 27.0 * mu**2)))
    zeta = 0.25 * math.sqrt((8.0 + 9.0 * mu - 4.0 * r) / (1.0 + mu))
    return f, zeta


def crandall_mark_h2(mu: float) -> tuple[float, float, float]:
    """H2 optimum for white-noise force (Crandall & Mark 1963; Warburton 1982): (f, ζ, ∫₀^∞|H|²dg).

    f = sqrt(1 + μ/2)/(1+μ), ζ = sqrt[μ(1 + 3μ/4) / (4(1+μ)(1+μ/2))],
    ∫₀^∞ |x1/x_st|² dg = π sqrt[(1 + 3μ/4) / (μ(1+μ))].
    """
    f = math.sqrt(1.0 + mu / 2.0) / (1.0 + mu)
    zeta = math.sqrt(mu * (1.0 + 0.75 * mu) / (4.0 * (1.0 + mu) * (1.0 + mu / 2.0)))
    return f, zeta, math.pi * math.sqrt((1.0 + 0.75 * mu) / (mu * (1.0 + mu)))
