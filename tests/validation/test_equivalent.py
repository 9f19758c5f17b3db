"""Equivalent (statistical) linearisation of System I against its two neighbours: the linear
spectral σ at small amplitude, and Monte Carlo of the full equations (3) at large amplitude.

Sources: Gaussian statistical linearisation (Roberts & Spanos, *Random Vibration and
Statistical Linearization*, 1990): for Gaussian x the mean-square-optimal linear replacement
of g(x) has the coefficients E[∂g/∂x] (checked here against the least-squares regression
computed by Gauss–Hermite quadrature); E[cos φ] = exp(−σ²/2) for φ ~ N(0, σ²).
"""

import math

import numpy as np
import pytest

from stabilizer.io import read_vessels
from stabilizer.analysis.irregular import linear_variance
from stabilizer.vessel import vessel_excitation
from stabilizer.analysis.nonlinear.equivalent import equivalent_linearisation
from stabilizer.models import SYSTEM_I
from stabilizer.analysis.nonlinear.random import monte_carlo
from stabilizer.waves.spectra import Seaway
from stabilizer.vessel import map_vessel
SHIP = map_vessel(read_vessels("vessels/paper_ship.csv")[0], "paper")
DESIGN = SHIP.params(Q=0.8532, kappa=0.3646)  # the ship's minimax tank


def sea(hs):
    return vessel_excitation(SHIP, Seaway("jonswap", hs, 8.63))


@pytest.mark.parametrize("params", [DESIGN, DESIGN.replace(mu=0.0), DESIGN.replace(alpha=-0.5, Q=1.1)])
def test_small_seas_give_the_linear_spectral_sigma(params):
    """As Hs → 0 the fixed point is the linearisation of eq. (3): its σ (fixed Gauss–Legendre
    nodes) equals the adaptive quadrature of the linear model to 1e-6."""
    el = equivalent_linearisation("I", params, sea(0.01))
    assert el.converged and el.stable
    assert el.sigma_phi == pytest.approx(math.sqrt(linear_variance("I", params, sea(0.01))), rel=1e-6)
    assert el.c == pytest.approx(1.0, abs=1e-6)


def gauss_hermite_2d(cov, f, n=40):
    """E[f(x, y)] for a zero-mean Gaussian (x, y) with covariance ``cov``."""
    z, w = np.polynomial.hermite_e.hermegauss(n)
    w = w / w.sum()
    L = np.linalg.cholesky(cov)
    Z1, Z2 = np.meshgrid(z, z, indexing="ij")
    X = L[0, 0] * Z1
    Y = L[1, 0] * Z1 + L[1, 1] * Z2
    return float(np.sum(np.outer(w, w) * f(X, Y)))


@pytest.mark.parametrize("s_phi, s_w, rho", [(0.3, 0.5, 0.6), (0.6, 1.2, -0.4)])
def test_coefficients_are_the_least_squares_regression(s_phi, s_w, rho):
    """Second route to the linearised terms: regress each nonlinear term on its arguments,
    b = E[xxᵀ]⁻¹E[x g], by Gauss–Hermite quadrature, and compare with the expected gradients
    the module uses (sin φ → cφ; w cos φ → c(w − E[wφ]φ); wφ'² → E[φ'²]w + 2E[wφ']φ')."""
    cov = np.array([[s_phi**2, rho * s_phi * s_w], [rho * s_phi * s_w, s_w**2]])
    c = math.exp(-(s_phi**2) / 2)

    def regress(g):
        Exg = np.array([gauss_hermite_2d(cov, lambda x, y: x * g(x, y)), gauss_hermite_2d(cov, lambda x, y: y * g(x, y))])
        return np.linalg.solve(cov, Exg)

    assert regress(lambda p, w: np.sin(p)) == pytest.approx([c, 0.0], abs=1e-12)
    assert regress(lambda p, w: w * np.cos(p)) == pytest.approx([-c * cov[0, 1], c], rel=1e-10)
    # (w, φ') as the pair: w φ'² → E[φ'²] w + 2E[wφ'] φ'
    assert regress(lambda w, dp: w * dp**2) == pytest.approx([cov[1, 1], 2 * cov[0, 1]], rel=1e-10)
    # and the model's matrices place them so (bare stiffness c, coupling q²c, softened Q² − E[φ'²])
    s = {"pp": s_phi**2, "ww": s_w**2, "pw": cov[0, 1], "w_dp": 0.1, "dpdp": 0.2}
    cc = math.exp(-0.5 * s["pp"])  # E[cos φ], the bare stiffness factor
    M, C, K = SYSTEM_I.equivalent_matrices(DESIGN, s)
    q2, mb = DESIGN.q2, DESIGN.mu_bar
    assert cc == pytest.approx(c)
    assert K == pytest.approx(np.array([[c - mb * q2 * c * cov[0, 1], mb * q2 * c], [q2 * c, DESIGN.Q**2 - 0.2]]))
    assert C == pytest.approx(np.array([[DESIGN.kappa0, 2 * mb * 0.1], [-0.2, DESIGN.kappa]]))
    assert M == pytest.approx(np.array([[1 + mb * s_w**2, mb * (1 + DESIGN.alpha)], [1 + DESIGN.alpha, 1.0]]))


def test_the_pendulum_softens():
    """At large roll the equivalent stiffness c = exp(−σ²/2) < 1 moves the bare resonance away
    from the spectral peak (Tp = T0): σ below the linear answer, and increasingly so."""
    ratios = []
    for hs in (2.0, 4.0, 8.0):
        el = equivalent_linearisation("I", DESIGN.replace(mu=0.0), sea(hs))
        assert el.converged and el.stable
        assert el.c == pytest.approx(math.exp(-el.sigma_phi**2 / 2), rel=1e-12)
        ratios.append(el.sigma_phi / math.sqrt(linear_variance("I", DESIGN.replace(mu=0.0), sea(hs))))
    assert 1 > ratios[0] > ratios[1] > ratios[2]


@pytest.mark.slow
@pytest.mark.parametrize("hs", [6.0, 8.0])
@pytest.mark.parametrize("case", ["bare", "tuned"])
def test_equivalent_linearisation_against_monte_carlo(hs, case):
    """Where the linear answer is off by 4–12 % (docs/irregular.md: Hs = 6 and 8 m, far beyond
    the Monte Carlo's standard error of about 0.4 %), the equivalent linearisation is within
    3.5 % of Monte Carlo of the full equations and at least 1.5 times closer than the linear
    answer (over seeds 0–5: bare within 1.4 % and 6–75× closer; tuned at 8 m 2–3 % high and
    1.9–3.4× closer: the Gaussian assumption is what limits it there)."""
    params = DESIGN if case == "tuned" else DESIGN.replace(mu=0.0)
    ex = sea(hs)
    mc = monte_carlo("I", params, ex, realisations=24, duration=6000.0, seed=11)
    el = equivalent_linearisation("I", params, ex)
    lin = math.sqrt(linear_variance("I", params, ex))
    assert el.converged and el.stable
    assert abs(el.sigma_phi / mc.sigma_phi - 1) < 0.035
    assert abs(el.sigma_phi - mc.sigma_phi) < abs(lin - mc.sigma_phi) / 1.5
