"""Linear roll statistics in irregular seas, and the vessel's excitation spectrum.

σ_φ² = ∫₀^∞ |R/ε|²(η) S_ε(η) dη for the linear models (System I, TMD), by adaptive
quadrature split at the peaks of the response and of the spectrum; for white noise
(S_ε constant) exactly, by the closed form of the model's
:meth:`~stabilizer.models.linear.LinearModel.h2`. The roll-rate moment m2 = ∫ η²|R/ε|²S_ε dη
gives the response's zero-crossing period for the most probable maximum.
"""

from __future__ import annotations

import functools

import numpy as np
from scipy.integrate import quad

from ..models.registry import get_model
from ..waves.excitation import Excitation

__all__ = ["linear_variance", "spectral_nodes"]


def _amplitude2(model, params, eta):
    """|R/ε|² of a linear model at η (its phasors; System I: eqs. 7–8)."""
    phi, _ = model.phasors(params.replace(eps=1.0), eta)
    return np.abs(phi) ** 2


def linear_variance(model, params, excitation: Excitation, *, moment: int = 0, output: int = 0):
    """∫₀^∞ η^moment |R/ε|²(η) S_ε(η) dη for a linear model (σ² for moment 0, m2 for 2); with
    ``output`` 1 the same of the absorber's stroke w = u/l (its transfer function's second output).

    White noise, the roll and moment 0 use the closed form; otherwise adaptive quadrature.

    Raises
    ------
    ValueError
        For a nonlinear model (use the Monte Carlo of :mod:`stabilizer.analysis.nonlinear.random`).
    """
    model = get_model(model)
    if not model.linear:
        raise ValueError(f"linear roll statistics need a linear model; {model.label} is nonlinear and needs "
                         "the Monte Carlo of the full equations")
    if excitation.white is not None and moment == 0 and output == 0:
        return excitation.white * float(model.h2(params))
    H = model.transfer(params.replace(eps=1.0))

    def f(e):
        return e**moment * abs(H(e)[output]) ** 2 * float(excitation(np.array([e]))[0])
    breaks = sorted({0.0, *[b for b in _breakpoints(model, params, excitation) if b > 0]})
    total = 0.0
    for a, b in zip(breaks[:-1], breaks[1:]):
        total += quad(f, a, b, limit=400, epsabs=0.0, epsrel=1e-11)[0]
    total += quad(f, breaks[-1], np.inf, limit=400, epsabs=0.0, epsrel=1e-11)[0]
    return total


def _breakpoints(model, params, excitation):
    """Where the integrand can be sharp: the response's peaks (from dense sampling) and the
    spectrum's peak, each bracketed by ±10 %."""
    grid = np.linspace(0.02, 4.0, 8001)
    a2 = _amplitude2(model, params, grid)
    peaks = grid[1:-1][(a2[1:-1] >= a2[:-2]) & (a2[1:-1] >= a2[2:])]
    pts = list(peaks) + [1.0, params.Q] + ([excitation.peak] if excitation.peak else [])
    out = []
    for p in sorted(pts):
        out += [0.9 * p, p, 1.1 * p]
    out.append(4.0)
    return out + list(excitation.breaks)


@functools.lru_cache(maxsize=16)
def spectral_nodes(n_dense: int = 240, dense=(0.4, 2.5)):
    """Quadrature nodes and weights on [0, ∞) for ∫ g(η) dη: Gauss–Legendre on [0, a],
    densely on [a, b] (where the resonances sit) and on [b, ∞) mapped by η = b/(1 − s).
    Cached; the arrays are read-only."""
    from scipy.special import roots_legendre

    a, b = dense
    out_eta, out_w = [], []
    for lo, hi, n in ((0.0, a, max(24, n_dense // 8)), (a, b, n_dense)):
        x, w = roots_legendre(n)
        out_eta.append(lo + (x + 1) * (hi - lo) / 2)
        out_w.append(w * (hi - lo) / 2)
    x, w = roots_legendre(max(24, n_dense // 8))
    s = (x + 1) / 2  # s ∈ (0, 1)
    out_eta.append(b / (1 - s))
    out_w.append(w / 2 * b / (1 - s) ** 2)
    eta, weights = np.concatenate(out_eta), np.concatenate(out_w)
    eta.flags.writeable = weights.flags.writeable = False
    return eta, weights

