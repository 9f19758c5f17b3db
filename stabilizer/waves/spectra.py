"""Irregular seas: wave spectra, sea states, scatter diagrams and the roll-moment spectrum.

Conventions: ω in rad/s; spectra one-sided, S(ω) in m²·s/rad with m0 = ∫S dω = Hs²/16;
ωp = 2π/Tp. All functions are pure (numpy, scipy). Roll statistics are in
:mod:`stabilizer.waves.statistics`.

Spectra (Pierson & Moskowitz 1964; ITTC 1978; Hasselmann et al. 1973, JONSWAP; see
docs/references.md):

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
from dataclasses import dataclass

import numpy as np

__all__ = ["HS_RANGE", "TP_RANGE", "Seaway", "SPECTRA", "pierson_moskowitz", "ittc", "jonswap", "excitation_spectrum", "tabulated_moment",
           "ScatterDiagram", "MomentTable", "GAMMA_RANGE", "check_gamma"]

SPECTRA = ("pm", "ittc", "jonswap")

#: the JONSWAP peak factors the tool accepts (DNV-RP-C205 gives 1–7 as the usual range)
GAMMA_RANGE = (1.0, 10.0)


def check_gamma(gamma) -> str | None:
    """Why ``gamma`` is not a valid JONSWAP peak factor, or None when it is."""
    lo, hi = GAMMA_RANGE
    if not (isinstance(gamma, (int, float)) and math.isfinite(gamma) and lo <= gamma <= hi):
        return f"the JONSWAP peak factor γ must be in [{lo:g}, {hi:g}]"
    return None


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
    from scipy.integrate import quad  # here: a vessel file is read without scipy's integrators (a cold start)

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


#: significant wave heights of a sea state [m] (0 excluded): the highest recorded seas are about 20 m
HS_RANGE = (0.0, 30.0)
#: peak periods of a sea state [s]: ocean waves, from a short chop to the longest swell
TP_RANGE = (1.0, 60.0)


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
        for name, value, (lo, hi), unit in (("hs", self.hs, HS_RANGE, "m"), ("tp", self.tp, TP_RANGE, "s")):
            if not (isinstance(value, (int, float)) and math.isfinite(value) and lo <= value <= hi and value > 0):
                raise ValueError(f"{name} = {value!r} is invalid: a sea state has {name.capitalize()} from {lo:g} to "
                                 f"{hi:g} {unit}" + (" (above 0)" if lo == 0 else ""))
        problem = check_gamma(self.gamma)
        if problem is not None:
            raise ValueError(f"gamma = {self.gamma!r} is invalid: {problem.replace('γ ', '')}")
        object.__setattr__(self, "hs", float(self.hs))
        object.__setattr__(self, "tp", float(self.tp))

    def as_tuple(self) -> tuple:
        """(spectrum, Hs, Tp, γ)."""
        return self.spectrum, self.hs, self.tp, self.gamma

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
        if not np.all(np.isfinite(P)) or not math.isfinite(float(P.sum())):
            raise ValueError("the probabilities must be finite numbers with a finite sum (counts or fractions)")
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
class MomentTable:
    """A tabulated roll exciting moment M(ω) per metre of wave *amplitude*.

    Parameters
    ----------
    omega : tuple of float
        Wave frequencies ω [rad/s], > 0 and strictly increasing.
    moment : tuple of float
        Moment amplitudes [N·m per metre of wave amplitude], ≥ 0.
    reference : str
        Where the table came from (the vessel row's ``moment_table`` cell).

    Raises
    ------
    ValueError
        Saying what is wrong with the table.
    """

    omega: tuple
    moment: tuple
    reference: str = ""

    def __post_init__(self):
        try:
            omega, moment = (tuple(float(x) for x in part) for part in (self.omega, self.moment))
        except (TypeError, ValueError):
            raise ValueError("moment_curve must be two sequences of numbers: (ω [rad/s], M [N·m/m])") from None
        object.__setattr__(self, "omega", omega)
        object.__setattr__(self, "moment", moment)
        if len(omega) != len(moment) or len(omega) < 2:
            raise ValueError(f"a moment table needs ≥ 2 (ω, M) pairs of equal length; got {len(omega)} "
                             f"frequencies and {len(moment)} moments")
        if not all(math.isfinite(x) for x in omega + moment):
            raise ValueError("the moment table has values that are not finite numbers")
        if not (omega[0] > 0 and all(b > a for a, b in zip(omega[:-1], omega[1:]))):
            raise ValueError("the table's frequencies must be > 0 and strictly increasing")
        if min(moment) < 0:
            raise ValueError("the table's moments are amplitudes and must be ≥ 0")

    def __call__(self, omega):
        """M(ω) by :func:`tabulated_moment`."""
        return tabulated_moment(omega, self.omega, self.moment)

    @property
    def curve(self) -> tuple:
        """(ω, M) as two tuples."""
        return self.omega, self.moment

    @property
    def source(self) -> str:
        """Where M(ω) comes from, in words."""
        name = str(self.reference or "").strip() or "moment_curve"
        return (f"tabulated M(ω) from {name} ({len(self.omega)} points, ω = {self.omega[0]:.3g}–{self.omega[-1]:.3g} "
                "rad/s), per metre of wave amplitude")
