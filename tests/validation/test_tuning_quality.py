"""Quality of the tuning optimiser against published optima and brute force.

Sources: Nishihara & Asami (2002), J. Vib. Acoust. 124:576 (exact H∞ optimum, undamped
primary); Crandall & Mark (1963) and Warburton (1982) (H2 optimum for white noise);
Den Hartog, *Mechanical Vibrations* (fixed points); Asami, Nishihara & Baz (2002)
(damped primary: the optimum beats Den Hartog's setting by about 7 % at μ = 0.05,
ζ1 = 0.05). Closed forms in tests.validation.reference (docs/references.md).
"""

import math

import numpy as np
import pytest

from tests.validation.reference import crandall_mark_h2, den_hartog, nishihara_asami
from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, SYSTEM_II, TMD
from stabilizer.models.tmd import from_den_hartog, to_den_hartog
from stabilizer.analysis.tuning import Bounds, tune
from stabilizer.models.certificate import certify

from ..helpers import assert_close

#: the REFERENCES table of the exact H∞ optimum's minimal peak (4–5 digits)
NA_PEAK = {0.01: 14.1796, 0.02: 10.0530, 0.05: 6.4079, 0.1: 4.5892, 0.2: 3.3254}
TMD_BOUNDS = Bounds(Q=(0.5, 1.5), kappa=(1e-3, 2.0), alpha=(0.0, 0.0))
WIDE = (0.5, 1.5)  # contains both peaks for μ ≤ 0.2


def tmd_start(mu, zeta1=0.0, alpha=0.0):
    return from_den_hartog(mu, 1.0, 0.1, zeta1, eps=1.0, alpha=alpha)


@pytest.mark.parametrize("mu", sorted(NA_PEAK))
def test_tmd_minimax_reproduces_nishihara_asami(mu):
    """Undamped primary: the minimax optimum is the exact H∞ optimum, f and ζ to 1e-4
    relative; the peak agrees with the tabulated minimum to its 5 digits."""
    r = tune("tmd", tmd_start(mu), objective="minimax", band=WIDE, vary=("Q", "kappa"), bounds=TMD_BOUNDS)
    assert r.status == "optimal", r.message
    dh = to_den_hartog(r.params)
    f, zeta = nishihara_asami(mu)
    assert_close([dh.f, dh.zeta], [f, zeta], rtol=1e-4, what=f"(f, ζ) at μ = {mu}")
    assert r.certified_peak_R == pytest.approx(NA_PEAK[mu], abs=6e-5)


@pytest.mark.parametrize("mu", [0.01, 0.05, 0.2])
@pytest.mark.parametrize("alpha", [0.0, 1.5])
def test_tmd_h2_reproduces_crandall_mark(mu, alpha):
    """White noise: ∫₀^∞ R² dη minimised gives Crandall & Mark's f, ζ and integral to
    1e-4 relative (μ here is Den Hartog's mass ratio μ(1+α)²)."""
    bounds = Bounds(Q=(0.5, 1.5), kappa=(1e-3, 2.0), alpha=(alpha, alpha))
    r = tune("tmd", tmd_start(mu, alpha=alpha), objective="h2", vary=("Q", "kappa"), bounds=bounds)
    assert r.status == "optimal", r.message
    dh = to_den_hartog(r.params)
    f, zeta, integral = crandall_mark_h2(mu)
    assert_close([dh.f, dh.zeta], [f, zeta], rtol=1e-4, what=f"(f, ζ) at μ = {mu}")
    # ∫ (R/ε)² dη = sqrt(1 + μ) ∫ |x1/x_st|² dg, since g = η/sqrt(1 + μ)
    assert r.value / math.sqrt(1 + mu) == pytest.approx(integral, rel=1e-4)
    assert r.certified_value == pytest.approx(r.value, rel=1e-9)  # Lyapunov route agrees


@pytest.mark.parametrize("mu", [0.01, 0.05, 0.2])
def test_den_hartog_as_a_third_check(mu):
    """Den Hartog's tuning f = 1/(1+μ) is within 0.1 % of the optimum's; the optimum's
    peak lies above the fixed points sqrt(1 + 2/μ) (no damping can go below them) by
    under 0.5 %, and below the peak at Den Hartog's (f, ζ)."""
    r = tune("tmd", tmd_start(mu), objective="minimax", band=WIDE, vary=("Q", "kappa"), bounds=TMD_BOUNDS)
    f_dh, zeta_dh, height = den_hartog(mu)
    assert to_den_hartog(r.params).f == pytest.approx(f_dh, rel=1e-3)
    assert height <= r.certified_peak_R <= 1.005 * height
    dh_peak = certify(TMD, from_den_hartog(mu, f_dh, zeta_dh, 0.0), WIDE).peak_R
    assert r.certified_peak_R <= dh_peak


def test_damped_primary_beats_den_hartog_by_about_seven_percent():
    """Asami, Nishihara & Baz (2002): with ζ1 = 0.05 at μ = 0.05 there is no closed form;
    the optimum lies about 7 % below the peak at Den Hartog's setting."""
    mu, zeta1 = 0.05, 0.05
    f, zeta, _ = den_hartog(mu)
    dh = from_den_hartog(mu, f, zeta, zeta1)
    r = tune("tmd", dh, objective="minimax", band=WIDE, vary=("Q", "kappa"), bounds=TMD_BOUNDS)
    assert r.status == "optimal"
    gain = 1 - r.certified_peak_R / certify(TMD, dh, WIDE).peak_R
    assert 0.05 < gain < 0.09


def brute_force(system, p, band, Q_range, kappa_range, n=40, keep=3):
    """Grid search over (Q, log κ) on a dense η grid, then Nelder–Mead polish of the
    certified peak from the best cells: an independent route to the global optimum."""
    from scipy.optimize import minimize

    eta = np.linspace(band[0], band[1], 601)
    Qs = np.linspace(*Q_range, n)
    ks = np.exp(np.linspace(np.log(kappa_range[0]), np.log(kappa_range[1]), n))
    cells = sorted((float(np.nanmax(system.harmonic_balance(p.replace(Q=Q, kappa=k), eta).R)), Q, k)
                   for Q in Qs for k in ks)
    best = math.inf
    for _, Q, k in cells[:keep]:
        def peak(x):
            return certify(system, p.replace(Q=x[0], kappa=math.exp(x[1])), band).peak_R if x[0] > 0 else 1e9

        res = minimize(peak, [Q, math.log(k)], method="Nelder-Mead", options={"xatol": 1e-7, "fatol": 1e-12})
        best = min(best, float(res.fun))
    return best


@pytest.mark.slow
@pytest.mark.parametrize("system, p, band, Q_range", [
    (SYSTEM_I, Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.1, Q=1.0), (0.8, 1.2), (0.5, 1.5)),
    (SYSTEM_I, Params(eps=0.02, mu=0.03, alpha=-0.5, kappa0=0.1, kappa=0.1, Q=1.0), (0.7, 1.3), (0.5, 1.5)),
    (TMD, Params(eps=0.02, mu=0.02, alpha=1.0, kappa0=0.02, kappa=0.1, Q=1.0), (0.7, 1.3), (0.5, 1.5)),
    (SYSTEM_II, Params(eps=0.005, mu=0.01, alpha=2.0, kappa0=0.01, kappa=0.1, Q=2.0), (0.9, 1.1), (1.5, 2.5)),
], ids=["I-alpha1", "I-alpha-0.5", "tmd-damped", "II-three-roots"])
def test_within_a_tenth_of_a_percent_of_brute_force(system, p, band, Q_range):
    """The certified minimax optimum is within 0.1 % of the global optimum found by
    brute force (it is in fact equal to ~1e-10 here)."""
    r = tune(system, p, band=band, vary=("Q", "kappa"), bounds=Bounds(Q=Q_range, kappa=(1e-3, 2.0),
                                                                     alpha=(p.alpha, p.alpha)))
    assert r.status == "optimal", r.message
    assert r.certified_peak_R <= brute_force(system, p, band, Q_range, (1e-3, 2.0)) * (1 + 1e-3)
