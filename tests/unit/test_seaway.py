"""Unit tests of the wave spectra, excitation spectra and linear roll statistics.

Closed forms (Pierson & Moskowitz 1964; ITTC 1978; docs/references.md): for S = A ω⁻⁵ exp(−B ω⁻⁴) the moments are
m_n = (A/4) B^((n−4)/4) Γ(1 − n/4); Pierson–Moskowitz has A = (5/16) Hs² ωp⁴,
B = 1.25 ωp⁴ (so m0 = Hs²/16, T1 = 0.7718 Tp, Tz = 0.7104 Tp); ITTC has A = 173 Hs² T1⁻⁴,
B = 691 T1⁻⁴.
"""

import math

import numpy as np
import pytest

from stabilizer.waves import Excitation, white_noise

from stabilizer.analysis.irregular import linear_variance, spectral_nodes
from stabilizer.models.parameters import Params
from stabilizer.waves.spectra import Seaway, jonswap
from stabilizer.waves.statistics import most_probable_maximum, rayleigh_exceedance, roll_statistics
def closed_moment(A, B, n):
    return A / 4 * B ** ((n - 4) / 4) * math.gamma(1 - n / 4)


@pytest.mark.parametrize("hs, tp", [(1.0, 6.0), (3.0, 9.0), (7.5, 14.0)])
def test_pierson_moskowitz_moments(hs, tp):
    s = Seaway("pm", hs, tp)
    wp = 2 * math.pi / tp
    A, B = 5 / 16 * hs**2 * wp**4, 1.25 * wp**4
    for n in (0, 1, 2):
        assert s.moment(n) == pytest.approx(closed_moment(A, B, n), rel=1e-9)
    assert s.moment(0) == pytest.approx(hs**2 / 16, rel=1e-10)
    assert s.T1 / tp == pytest.approx(2 * math.pi / (wp * tp) / (1.25**0.25 * math.gamma(0.75)), rel=1e-9)
    assert s.Tz / tp == pytest.approx(0.71037, abs=1e-5)


def test_ittc_moments():
    s = Seaway("ittc", 2.0, 10.0)
    t1 = 0.772 * 10.0
    A, B = 173 * 4.0 * t1**-4, 691 * t1**-4
    assert s.moment(0) == pytest.approx(closed_moment(A, B, 0), rel=1e-9)
    assert s.moment(0) == pytest.approx(173 / (4 * 691) * 4.0, rel=1e-9)  # ≈ Hs²/16 (0.14 % above)
    assert s.moment(2) == pytest.approx(closed_moment(A, B, 2), rel=1e-9)


@pytest.mark.parametrize("gamma", [1.0, 2.0, 3.3, 5.0])
def test_jonswap_normalisation(gamma):
    """Normalised: m0 = Hs²/16 exactly; with C(γ) = 1 − 0.287 ln γ within ±0.25 % for γ = 1–5."""
    hs, tp = 4.0, 11.0
    assert Seaway("jonswap", hs, tp, gamma).moment(0) == pytest.approx(hs**2 / 16, rel=1e-9)
    from scipy.integrate import quad

    wp = 2 * math.pi / tp
    raw = quad(lambda w: float(jonswap(w, hs, tp, gamma, normalise=False)), 0, wp)[0] + \
        quad(lambda w: float(jonswap(w, hs, tp, gamma, normalise=False)), wp, np.inf)[0]
    assert raw == pytest.approx(hs**2 / 16, rel=0.0025 if gamma > 1 else 1e-9)


def test_period_conversions_round_trip():
    for spectrum in ("pm", "ittc", "jonswap"):
        base = Seaway(spectrum, 2.0, 9.0)
        for kind, value in (("t1", base.T1), ("tz", base.Tz)):
            assert Seaway.from_period(spectrum, 2.0, value, kind=kind).tp == pytest.approx(9.0, rel=1e-9)


def test_invalid_seaways_name_the_value():
    with pytest.raises(ValueError, match="unknown spectrum 'bretschneider'"):
        Seaway("bretschneider", 1.0, 8.0)
    with pytest.raises(ValueError, match="hs = -1"):
        Seaway("pm", -1.0, 8.0)
    with pytest.raises(ValueError, match="gamma"):
        Seaway("jonswap", 1.0, 8.0, gamma=20.0)


def test_white_noise_variance_two_routes():
    """σ² under white noise: the closed-form Lyapunov solution vs adaptive quadrature vs
    the fixed spectral nodes of the rms objective."""
    p = Params(eps=0.02, mu=0.03, alpha=2.0, kappa0=0.1, kappa=0.3, Q=0.9)
    closed = linear_variance("I", p, white_noise(2.5))
    quad = linear_variance("I", p, Excitation(function=lambda e: np.full_like(e, 2.5)))
    assert quad == pytest.approx(closed, rel=1e-8)
    from stabilizer.analysis.irregular import _amplitude2
    from stabilizer.models import SYSTEM_I

    eta, w = spectral_nodes(480)
    assert float(np.sum(w * 2.5 * _amplitude2(SYSTEM_I, p, eta))) == pytest.approx(closed, rel=1e-8)


def test_system_ii_has_no_linear_statistics():
    with pytest.raises(ValueError, match="Monte Carlo"):
        linear_variance("II", Params(eps=0.02, mu=0.01, alpha=1, kappa0=0.05, kappa=0.02, Q=2), white_noise())


def test_rayleigh_statistics():
    assert most_probable_maximum(2.0, 1000) == pytest.approx(2.0 * math.sqrt(2 * math.log(1000)))
    assert rayleigh_exceedance(2.0, 2.0 * math.sqrt(2)) == pytest.approx(math.exp(-1))
    s = roll_statistics(math.radians(3.0), cycles=1000, criterion_deg=4.0)
    assert s.significant_roll_deg == pytest.approx(6.0) and s.passed
    assert not roll_statistics(math.radians(5.0), cycles=10, criterion_deg=4.0).passed
