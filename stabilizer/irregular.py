"""Linear roll statistics in irregular seas, and the vessel's excitation spectrum.

σ_φ² = ∫₀^∞ |R/ε|²(η) S_ε(η) dη for the linear models (System I, TMD), by adaptive
quadrature split at the peaks of the response and of the spectrum; for white noise
(S_ε constant) exactly, by the closed-form Lyapunov solution of
:func:`~stabilizer.systems.system_i.linear_h2`. The roll-rate moment m2 = ∫ η²|R/ε|²S_ε dη
gives the response's zero-crossing period for the most probable maximum.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.integrate import quad

from .params import Params
from .seaway import Seaway, excitation_spectrum
from .systems import System, get_system
from .systems.system_i import LinearSystem, linear_h2, linear_phasors

__all__ = ["Excitation", "white_noise", "vessel_excitation", "linear_variance", "spectral_nodes"]


@dataclass(frozen=True)
class Excitation:
    """A dimensionless excitation spectrum S_ε(η) (one-sided, per unit η).

    ``white`` gives a constant level (white noise); otherwise ``function(eta)``. ``peak`` is
    where the spectrum peaks (η), used to split quadratures.
    """

    function: object = None
    white: float | None = None
    peak: float | None = None
    label: str = ""
    #: η where the spectrum has kinks (a tabulated moment's points), to split quadratures at
    breaks: tuple = ()

    def __call__(self, eta):
        eta = np.asarray(eta, dtype=float)
        if self.white is not None:
            return np.full_like(eta, self.white)
        return self.function(eta)


def white_noise(level: float = 1.0) -> Excitation:
    """White-noise excitation with S_ε(η) = level."""
    return Excitation(white=float(level), label=f"white noise, S = {level:g}")


def vessel_excitation(mapping, seaway: Seaway, moment_table=None) -> Excitation:
    """The excitation spectrum S_ε(η) of a vessel (a :class:`~stabilizer.vessel.VesselMapping`) in a sea state.

    The roll moment is ``moment_table`` if given, else the vessel's tabulated ``moment_curve``,
    else scaled from its synchronous ``wave_moment`` by wave slope.
    """
    v = mapping.vessel
    if moment_table is None:
        moment_table = v.moment_curve
    fn = lambda eta: excitation_spectrum(seaway, eta, omega0=mapping.omega0, wave_moment=v.wave_moment,  # noqa: E731
                                         roll_inertia=v.roll_inertia, moment_table=moment_table)
    breaks = ()
    if moment_table is not None:  # split quadratures at the table's kinks (at most ~200 of them)
        nodes = moment_table[0][:: max(1, len(moment_table[0]) // 200)]
        breaks = tuple(float(w) / mapping.omega0 for w in nodes)
    return Excitation(function=fn, peak=seaway.omega_p / mapping.omega0, breaks=breaks,
                      label=f"{seaway.spectrum.upper()} Hs = {seaway.hs:g} m, Tp = {seaway.tp:g} s")


def _amplitude2(system: LinearSystem, params: Params, eta):
    """|R/ε|² of a linear model at η (phasor form of eqs. 7–8)."""
    p = params.replace(eps=1.0)
    phi, _ = linear_phasors(p, eta, system.coupling(p, eta))
    return np.abs(phi) ** 2


def linear_variance(system: System | str, params: Params, excitation: Excitation, *, moment: int = 0):
    """∫₀^∞ η^moment |R/ε|²(η) S_ε(η) dη for a linear model (σ² for moment 0, m2 for 2).

    White noise and moment 0 use the closed form; otherwise adaptive quadrature.

    Raises
    ------
    ValueError
        For System II (nonlinear: use the Monte Carlo of :mod:`stabilizer.nonlinear.random`).
    """
    model = get_system(system) if isinstance(system, str) else system
    if not isinstance(model, LinearSystem):
        raise ValueError("linear roll statistics need a linear model (system I or tmd); System II needs "
                         "the Monte Carlo of the full equations")
    if excitation.white is not None and moment == 0:
        k12, k21 = model.cross_stiffness(params)
        return excitation.white * float(linear_h2(params.Q, params.kappa, params.kappa0, params.mu_bar,
                                                  params.alpha, k12, k21))
    f = lambda e: float(e**moment * _amplitude2(model, params, np.array([e]))[0] * excitation(np.array([e]))[0])  # noqa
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

