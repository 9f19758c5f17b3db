"""Irregular seas: wave spectra, the roll-moment spectrum, and linear roll statistics.

Conventions: ω in rad/s; spectra one-sided, S(ω) in m²·s/rad with m0 = ∫S dω = Hs²/16;
ωp = 2π/Tp. All functions are pure (numpy, scipy).

Spectra (../shared/REFERENCES.md):

* Pierson–Moskowitz: S(ω) = (5/16) Hs² ωp⁴ ω⁻⁵ exp[−1.25 (ωp/ω)⁴].
* ITTC two-parameter: S(ω) = 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴) with T1 = 0.772 Tp;
  the same shape as Pierson–Moskowitz (m0 = 173/(4·691) Hs² ≈ Hs²/16).
* JONSWAP: S(ω) = C(γ) S_PM(ω) γ^exp[−(ω − ωp)²/(2σ²ωp²)], σ = 0.07 (ω ≤ ωp), 0.09
  (ω > ωp). C(γ) = 1 − 0.287 ln γ keeps m0 = Hs²/16 only to ±0.25 %; with
  ``normalise=True`` (default) C is computed so that m0 = Hs²/16 exactly.

Periods: T1 = 2π m0/m1 (mean) and Tz = 2π sqrt(m0/m2) (zero-crossing) follow from the
spectral moments; :meth:`Seaway.from_period` converts a given T1 or Tz to Tp by solving
with the spectrum's own moments (for PM and ITTC, T1 = 0.772 Tp and Tz = 0.710 Tp).

Roll excitation. The roll moment per unit wave amplitude is M(ω); by default (the paper's
Section 3 data) it is scaled from the synchronous wave moment by wave slope:
``wave_moment`` is per metre of wave *height* at ω0, so per metre of amplitude
M(ω) = 2·wave_moment·(ω/ω0)². A tabulated M(ω) (the vessel's ``moment_table``) replaces this:
linear interpolation between its points, the wave-slope law M ∝ ω² from the first point below
the table (M → 0 for long waves), and zero above it. The moment spectrum is S_M(ω) = |M(ω)|² S_ζ(ω). In the
paper's normalisation (ε = moment/(I ω0²), η = ω/ω0) the excitation spectrum is

    S_ε(η) = S_M(η ω0) · ω0 / (I ω0²)²,

and the linear roll variance is σ_φ² = ∫ |R/ε|²(η) S_ε(η) dη.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import quad

__all__ = ["Seaway", "SPECTRA", "pierson_moskowitz", "ittc", "jonswap", "CRITERIA", "RollStatistics",
           "roll_statistics", "excitation_spectrum", "tabulated_moment", "ScatterDiagram", "rayleigh_exceedance", "most_probable_maximum"]

SPECTRA = ("pm", "ittc", "jonswap")

#: RMS roll limits [deg] (NORDFORSK 1987, as quoted by Fossen 2011 and Perez 2005)
CRITERIA = {
    "merchant ship": 6.0, "naval vessel": 4.0, "fast small craft": 4.0, "light manual work": 6.0,
    "heavy manual work": 4.0, "intellectual work": 3.0, "transit passengers": 2.5, "cruise liner": 2.0,
}


def pierson_moskowitz(omega, hs, tp):
    """Pierson–Moskowitz spectrum S(ω) [m²·s/rad]."""
    w = np.asarray(omega, dtype=float)
    wp = 2 * np.pi / tp
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        s = 5.0 / 16.0 * hs**2 * wp**4 * w**-5.0 * np.exp(-1.25 * (wp / w) ** 4)
    return np.where(w > 0, s, 0.0)


def ittc(omega, hs, tp):
    """ITTC two-parameter spectrum with T1 = 0.772 Tp [m²·s/rad]."""
    w = np.asarray(omega, dtype=float)
    t1 = 0.772 * tp
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        s = 173.0 * hs**2 * t1**-4 * w**-5.0 * np.exp(-691.0 * t1**-4 * w**-4.0)
    return np.where(w > 0, s, 0.0)


def _jonswap_shape(omega, tp, gamma):
    w = np.asarray(omega, dtype=float)
    wp = 2 * np.pi / tp
    sigma = np.where(w <= wp, 0.07, 0.09)
    return pierson_moskowitz(w, 1.0, tp) * gamma ** np.exp(-((w - wp) ** 2) / (2 * sigma**2 * wp**2))


def _integral(fun, lo=0.0, hi=np.inf, points=()):
    value, _ = quad(fun, lo, hi, limit=400, points=points or None, epsabs=0.0, epsrel=1e-11) if hi != np.inf \
        else quad(fun, lo, hi, limit=400, epsabs=0.0, epsrel=1e-11)
    return value


@functools.lru_cache(maxsize=256)
def jonswap_factor(tp: float, gamma: float) -> float:
    """C(γ) with m0 = Hs²/16 exactly (computed once per Tp and γ)."""
    wp = 2 * np.pi / tp
    m0 = (_integral(lambda x: float(_jonswap_shape(x, tp, gamma)), 0.0, wp, ()) +
          _integral(lambda x: float(_jonswap_shape(x, tp, gamma)), wp, np.inf))
    return (1.0 / 16.0) / m0


def jonswap(omega, hs, tp, gamma=3.3, normalise=True):
    """JONSWAP spectrum [m²·s/rad]; normalised to m0 = Hs²/16 exactly unless told not to."""
    c = jonswap_factor(float(tp), float(gamma)) if normalise else 1.0 - 0.287 * math.log(gamma)
    return c * hs**2 * _jonswap_shape(omega, tp, gamma)


@dataclass(frozen=True)
class Seaway:
    """A sea state: spectrum, significant wave height Hs [m], peak period Tp [s], γ (JONSWAP).

    Raises
    ------
    ValueError
        Naming the value and what is valid.
    """

    spectrum: str
    hs: float
    tp: float
    gamma: float = 3.3

    def __post_init__(self):
        if self.spectrum not in SPECTRA:
            raise ValueError(f"unknown spectrum {self.spectrum!r}: valid are pm, ittc, jonswap")
        for name, value in (("hs", self.hs), ("tp", self.tp)):
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name} = {value!r} is invalid: must be a finite number > 0")
        if not (math.isfinite(self.gamma) and 1.0 <= self.gamma <= 10.0):
            raise ValueError(f"gamma = {self.gamma!r} is invalid: the JONSWAP peak factor must be in [1, 10]")
        object.__setattr__(self, "hs", float(self.hs))
        object.__setattr__(self, "tp", float(self.tp))

    def to_dict(self) -> dict:
        """``{"spectrum", "hs", "tp", "gamma"}``; γ only for JONSWAP (else None)."""
        return {"spectrum": self.spectrum, "hs": self.hs, "tp": self.tp,
                "gamma": self.gamma if self.spectrum == "jonswap" else None}

    @property
    def omega_p(self) -> float:
        return 2 * np.pi / self.tp

    def density(self, omega):
        """Wave elevation spectrum S_ζ(ω) [m²·s/rad]."""
        if self.spectrum == "pm":
            return pierson_moskowitz(omega, self.hs, self.tp)
        if self.spectrum == "ittc":
            return ittc(omega, self.hs, self.tp)
        return jonswap(omega, self.hs, self.tp, self.gamma)

    def moment(self, n: int) -> float:
        """Spectral moment m_n = ∫ ωⁿ S(ω) dω (numerical, split at ωp)."""
        f = lambda w: float(w**n * self.density(w))  # noqa: E731
        return _integral(f, 0.0, self.omega_p, ()) + _integral(f, self.omega_p, np.inf)

    @property
    def T1(self) -> float:
        return 2 * np.pi * self.moment(0) / self.moment(1)

    @property
    def Tz(self) -> float:
        return 2 * np.pi * math.sqrt(self.moment(0) / self.moment(2))

    @classmethod
    def from_period(cls, spectrum, hs, period, kind="tp", gamma=3.3) -> "Seaway":
        """A sea state from Hs and Tp, T1 (mean) or Tz (zero-crossing) period."""
        if kind == "tp":
            return cls(spectrum, hs, period, gamma)
        if kind not in ("t1", "tz"):
            raise ValueError(f"unknown period kind {kind!r}: valid are tp, t1, tz")
        unit = cls(spectrum, 1.0, 1.0, gamma)
        ratio = unit.T1 if kind == "t1" else unit.Tz  # the shape scales with Tp exactly
        return cls(spectrum, hs, period / ratio, gamma)


@dataclass(frozen=True)
class ScatterDiagram:
    """Sea states with their probabilities (an Hs × Tp table)."""

    seaways: tuple
    probabilities: tuple

    def __post_init__(self):
        p = np.asarray(self.probabilities, float)
        if p.size != len(self.seaways) or p.size == 0 or np.any(p < 0) or not p.sum() > 0:
            raise ValueError("a scatter diagram needs one non-negative probability per sea state, not all zero")
        object.__setattr__(self, "probabilities", tuple((p / p.sum()).tolist()))

    @classmethod
    def from_table(cls, spectrum, hs, tp, probabilities, gamma=3.3) -> "ScatterDiagram":
        """Sea states of an Hs × Tp table, keeping the cells with a probability above zero."""
        P = np.asarray(probabilities, float)
        states, probs = [], []
        for i, h in enumerate(hs):
            for j, t in enumerate(tp):
                if P[i, j] > 0:
                    states.append(Seaway(spectrum, float(h), float(t), gamma))
                    probs.append(P[i, j])
        return cls(tuple(states), tuple(probs))


def tabulated_moment(omega, table_omega, table_moment):
    """M(ω) from a table: linear inside, ∝ ω² (wave slope) below the first point, zero above the last."""
    omega = np.asarray(omega, dtype=float)
    w_tab, m_tab = np.asarray(table_omega, float), np.asarray(table_moment, float)
    inside = np.interp(omega, w_tab, m_tab, left=0.0, right=0.0)
    below = m_tab[0] * (omega / w_tab[0]) ** 2
    return np.where(omega < w_tab[0], below, np.where(omega > w_tab[-1], 0.0, inside))


def excitation_spectrum(seaway: Seaway, eta, *, omega0: float, wave_moment: float, roll_inertia: float,
                        moment_table=None):
    """Dimensionless roll excitation spectrum S_ε(η) (see the module docstring).

    Parameters
    ----------
    seaway : Seaway
    eta : array_like
    omega0 : float
        Roll natural frequency [rad/s].
    wave_moment : float
        Roll moment per metre of wave height at the synchronous wave [N·m/m].
    roll_inertia : float
        I including added inertia [kg·m²].
    moment_table : (omega, M) arrays, optional
        M(ω) per metre of wave *amplitude* [N·m/m] tabulated (:func:`tabulated_moment`); replaces
        the wave-slope scaling.
    """
    eta = np.asarray(eta, dtype=float)
    omega = eta * omega0
    if moment_table is None:
        M = 2.0 * wave_moment * eta**2
    else:
        M = tabulated_moment(omega, *moment_table)
    S_M = M**2 * seaway.density(omega)
    return S_M * omega0 / (roll_inertia * omega0**2) ** 2


@dataclass(frozen=True)
class RollStatistics:
    """Short-term roll statistics of one response (angles in degrees)."""

    sigma_roll_deg: float
    significant_roll_deg: float
    mpm_roll_deg: float
    cycles: float
    zero_crossing_period: float | None
    criterion_deg: float | None = None
    passed: bool | None = None
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"sigma_roll_deg": self.sigma_roll_deg, "significant_roll_deg": self.significant_roll_deg,
                "mpm_roll_deg": self.mpm_roll_deg, "criterion_deg": self.criterion_deg, "pass": self.passed,
                "cycles": self.cycles, "zero_crossing_period": self.zero_crossing_period, **self.extra}


def most_probable_maximum(sigma, cycles):
    """Rayleigh most probable maximum in N cycles: σ sqrt(2 ln N)."""
    return sigma * math.sqrt(2.0 * math.log(max(cycles, 1.0 + 1e-12)))


def rayleigh_exceedance(sigma, amplitude):
    """Probability that one roll amplitude (peak) exceeds ``amplitude``: exp(−a²/(2σ²))."""
    return math.exp(-(amplitude**2) / (2.0 * sigma**2)) if sigma > 0 else 0.0


def roll_statistics(sigma_rad, *, m2_rad=None, omega0=None, duration_s=3 * 3600.0, cycles=None,
                    criterion_deg=None) -> RollStatistics:
    """σ, significant amplitude 2σ, most probable maximum, pass/fail against an RMS limit.

    The number of cycles is ``cycles``, or duration / Tz with the response's zero-crossing
    period Tz = 2π sqrt(m0/m2) (from ``m2_rad``, the variance of the roll rate in η units,
    and ω0), or duration × ω0/(2π) if m2 is not given.
    """
    sigma_deg = math.degrees(sigma_rad)
    tz = None
    if cycles is None:
        if m2_rad is not None and m2_rad > 0 and omega0:
            tz = 2 * np.pi * math.sqrt(sigma_rad**2 / m2_rad) / omega0
        else:
            tz = 2 * np.pi / omega0 if omega0 else None
        cycles = duration_s / tz if tz else 1000.0
    mpm = most_probable_maximum(sigma_deg, cycles)
    passed = None if criterion_deg is None else bool(sigma_deg <= criterion_deg)
    return RollStatistics(sigma_deg, 2 * sigma_deg, mpm, float(cycles), tz, criterion_deg, passed)
