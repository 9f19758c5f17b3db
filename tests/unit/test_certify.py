"""Unit tests of the peak certificate: two routes, and against dense sampling."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, SYSTEM_II, TMD
from stabilizer.models.certificate import certify, exact_linear_peaks, refined_peaks


@st.composite
def linear_case(draw):
    p = Params(eps=draw(st.floats(0.001, 0.1)), mu=draw(st.floats(0.001, 0.2)), alpha=draw(st.floats(-0.8, 4.0)),
               kappa0=draw(st.floats(0.005, 0.3)), kappa=draw(st.floats(0.005, 1.0)), Q=draw(st.floats(0.6, 1.4)))
    a = draw(st.floats(0.3, 1.2))
    return p, (a, a + draw(st.floats(0.05, 1.0)))


@settings(max_examples=60, deadline=None)
@given(case=linear_case(), system=st.sampled_from([SYSTEM_I, TMD]))
def test_exact_and_refined_routes_agree(case, system):
    """The polynomial route (roots of d|R|²/dη) and sampling + Brent give the same peak."""
    p, band = case
    exact = exact_linear_peaks(system, p, band)
    refined = refined_peaks(system, p, band, n=4001)
    assert exact[0] == pytest.approx(refined[0], rel=1e-8)
    assert exact[3] == pytest.approx(refined[3], rel=1e-8)  # stroke


def test_certificate_exceeds_grid_and_matches_fine_sampling():
    """A sharp peak between grid points: the certificate finds it; 10⁶ samples agree."""
    p = Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.005, kappa=0.002, Q=1.0)
    band = (0.8, 1.2)
    cert = certify(SYSTEM_I, p, band)
    coarse = SYSTEM_I.harmonic_balance(p, np.linspace(*band, 41)).R.max()
    fine_eta = np.linspace(*band, 1_000_001)
    fine = SYSTEM_I.harmonic_balance(p, fine_eta).R.max()
    assert cert.peak_R > 1.05 * coarse
    assert cert.peak_R >= fine * (1 - 1e-12) and cert.peak_R == pytest.approx(fine, rel=1e-5)
    assert cert.check_R == pytest.approx(cert.peak_R, rel=1e-9) and cert.method == "hamiltonian"
    assert cert.certified and cert.peak_R <= cert.upper_R <= cert.peak_R * (1 + 1e-9)
    assert len(cert.local_maxima) == 2


def test_system_ii_certificate_bounds_the_largest_root():
    p = Params(eps=0.005, mu=0.01, alpha=2.0, kappa0=0.01, kappa=0.01, Q=2.0)
    band = (0.9, 1.1)
    cert = certify(SYSTEM_II, p, band)
    eta = np.linspace(*band, 200_001)
    R = np.nanmax(SYSTEM_II.harmonic_balance(p, eta).R, axis=1)
    assert cert.method == "descartes"
    assert cert.peak_R == pytest.approx(R.max(), rel=1e-7) and cert.peak_R >= R.max() * (1 - 1e-12)


def test_single_frequency_band():
    p = Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.1, Q=1.0)
    cert = certify(SYSTEM_I, p, (1.05, 1.05))
    assert cert.peak_eta == 1.05
    assert cert.peak_R == pytest.approx(SYSTEM_I.harmonic_balance(p, [1.05]).R[0, 0], rel=1e-15)


@settings(max_examples=60, deadline=None)
@given(case=linear_case(), system=st.sampled_from([SYSTEM_I, TMD]), factor=st.floats(0.5, 2.0))
def test_one_hamiltonian_test_agrees_with_the_certificate(case, system, factor):
    """roll_below (one eigenvalue problem, used by the outside-band warning) against the full
    certificate (a second route): proven below a level only when the certified peak is below it,
    and always proven for a level 1 % above a closed bracket's upper bound."""
    p, band = case
    cert = certify(system, p, band)
    level = factor * cert.peak_R
    if system.roll_below(p, band, level):
        assert cert.peak_R < level
    if cert.certified:
        assert system.roll_below(p, band, 1.01 * cert.upper_R)
    assert not system.roll_below(p, band, 0.99 * cert.peak_R)


def test_an_undamped_pole_is_never_proven_below():
    """Without any damping the roll is unbounded at the coupled modes: never "below" any level."""
    p = Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.0, kappa=0.0, Q=1.0)
    assert not SYSTEM_I.roll_below(p, (0.5, 1.5), 1e12)
    assert not TMD.roll_below(p, (0.5, 1.5), 1e12)
