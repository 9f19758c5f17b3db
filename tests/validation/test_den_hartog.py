"""The ``tmd`` limit against Den Hartog's fixed-point theory.

Source: Den Hartog, *Mechanical Vibrations* (1956), §3.3; Ormondroyd & Den Hartog
(1928); Brock (1946). Closed forms in docs/references.md. Undamped primary.
For a mass ratio μ and tuning f the response curves for all absorber damping ζ
pass through two fixed points, at the roots g² of

    (2 + μ) g⁴ − 2 (1 + f² + μ f²) g² + 2 f² = 0,

with height 1/|1 − (1 + μ) g²|. At f = 1/(1 + μ) both heights equal sqrt(1 + 2/μ).
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from stabilizer.models import TMD
from stabilizer.models.tmd import from_den_hartog

from ..helpers import assert_close


def fixed_points(mu, f):
    a, b, c = 2 + mu, -2 * (1 + f**2 + mu * f**2), 2 * f**2
    g2 = np.sort(np.roots([a, b, c]).real)
    return np.sqrt(g2), 1 / np.abs(1 - (1 + mu) * g2)


def response(mu, f, zeta, g, alpha=1.0):
    """|x1/x_st| of the tmd model at Den Hartog's forcing ratio g."""
    p = from_den_hartog(mu, f, zeta, 0.0, alpha=alpha)
    eta = np.asarray(g) * np.sqrt(1 + mu)
    return TMD.harmonic_balance(p, np.atleast_1d(eta)).R[:, 0]


@pytest.mark.parametrize("mu", [0.01, 0.05, 0.2])
@pytest.mark.parametrize("f", [0.85, 0.95, 1.0])
@pytest.mark.parametrize("alpha", [0.0, 2.9])
def test_curves_for_all_damping_pass_through_the_fixed_points(mu, f, alpha):
    g, height = fixed_points(mu, f)
    for zeta in (0.01, 0.1, 0.3, 3.0):
        assert_close(response(mu, f, zeta, g, alpha), height, rtol=1e-10, what=f"ζ = {zeta}")


@pytest.mark.parametrize("mu", [0.01, 0.05, 0.2])
def test_fixed_points_found_numerically_as_curve_intersections(mu):
    """Second route: intersect the curves for ζ = 0.05 and ζ = 0.5 by root finding."""
    f = 0.97
    g_closed, h_closed = fixed_points(mu, f)
    diff = lambda g: response(mu, f, 0.05, [g])[0] - response(mu, f, 0.5, [g])[0]  # noqa: E731
    lo = brentq(diff, 0.6, 0.5 * (g_closed[0] + g_closed[1]), xtol=1e-14)
    hi = brentq(diff, 0.5 * (g_closed[0] + g_closed[1]), 1.6, xtol=1e-14)
    assert_close([lo, hi], g_closed, rtol=1e-9, what="fixed-point frequencies")


#: how far above the fixed points Den Hartog's (f, ζ) leave the peak, by mass ratio
#: (measured here; the exact H∞ optimum of Nishihara & Asami lies in between)
DEN_HARTOG_EXCESS = {0.01: 0.01, 0.02: 0.01, 0.05: 0.01, 0.1: 0.03, 0.2: 0.07}


@pytest.mark.parametrize("mu", sorted(DEN_HARTOG_EXCESS))
def test_den_hartog_tuning_equalises_fixed_points(mu):
    """f = 1/(1+μ) makes both fixed points sqrt(1 + 2/μ) high. No damping can bring the
    peak below the fixed points; Brock's ζ = sqrt(3μ/(8(1+μ)³)) brings it close."""
    f = 1 / (1 + mu)
    g, height = fixed_points(mu, f)
    assert_close(height, [np.sqrt(1 + 2 / mu)] * 2, rtol=1e-12, what="equal heights")
    grid = np.linspace(0.5, 1.5, 40001)
    for zeta in (0.3 * np.sqrt(mu), np.sqrt(3 * mu / (8 * (1 + mu) ** 3)), 3 * np.sqrt(mu)):
        assert response(mu, f, zeta, grid).max() >= height[0] * (1 - 1e-9)
    peak = response(mu, f, np.sqrt(3 * mu / (8 * (1 + mu) ** 3)), grid).max()
    assert peak <= (1 + DEN_HARTOG_EXCESS[mu]) * height[0]
