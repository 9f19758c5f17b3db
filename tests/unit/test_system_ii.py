"""Unit tests of System II: the cubic of eq. (19), the slow flow and its stability."""

import numpy as np
import pytest

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_II
from stabilizer.models.system_ii import (
    _equilibria,
    characteristic_quartic,
    coefficients,
    slow_flow,
    slow_flow_jacobian,
)

from ..helpers import PAPER, assert_close, bare_pendulum

#: a setting with three solutions over a band of η (found by scanning; ε large, κ0 small)
THREE = Params(eps=0.05, mu=0.01, alpha=2.0, kappa0=0.02, kappa=0.02, Q=2.0)
ETA = np.linspace(0.8, 1.15, 701)


def phasors(p, eta):
    eta, c, x, Phi, W = _equilibria(p, eta)
    return eta, c, x, Phi, W


def test_setting_has_three_solutions():
    br = SYSTEM_II.harmonic_balance(THREE, ETA)
    assert (br.count == 3).sum() > 100
    assert set(np.unique(br.count)) <= {1, 3}


def test_roots_are_equilibria_of_the_slow_flow():
    """Every harmonic-balance solution (eq. 16) is a fixed point of the slow flow."""
    eta, c, x, Phi, W = phasors(THREE, ETA)
    ok = ~np.isnan(x)
    v = np.stack([Phi.real, Phi.imag, W.real, W.imag], axis=-1)
    rate = slow_flow(THREE, np.broadcast_to(eta[:, None], x.shape)[ok], v[ok])
    scale = np.abs(Phi[ok]) + np.abs(W[ok])
    assert np.all(np.abs(rate).max(axis=-1) <= 1e-10 * np.maximum(scale, 1e-3)[:])


def test_jacobian_matches_finite_differences():
    """The analytic slow-flow Jacobian vs central differences of slow_flow."""
    eta, c, x, Phi, W = phasors(THREE, ETA[::50])
    rng = np.random.default_rng(0)
    for i, k in zip(*np.nonzero(~np.isnan(x))):
        v0 = np.array([Phi[i, k].real, Phi[i, k].imag, W[i, k].real, W[i, k].imag]) + rng.normal(scale=0.01, size=4)
        J = slow_flow_jacobian(THREE, eta[i], v0[0] + 1j * v0[1], v0[2] + 1j * v0[3])
        h = 1e-6
        fd = np.column_stack([(slow_flow(THREE, eta[i], v0 + h * e) - slow_flow(THREE, eta[i], v0 - h * e)) / (2 * h)
                              for e in np.eye(4)])
        # central differences: error O(h²·f''') ≈ 1e-10 relative to the entries
        assert_close(J, fd, rtol=0, atol=1e-7 * max(1.0, np.abs(fd).max()), what=f"η = {eta[i]}")


def test_closed_form_characteristic_polynomial_matches_eigenvalues():
    """a1..a4 of characteristic_quartic vs the polynomial with the Jacobian's eigenvalues."""
    eta, c, x, Phi, W = phasors(THREE, ETA[::7])
    ok = ~np.isnan(x)
    Phi, W = np.where(ok, Phi, 0), np.where(ok, W, 0)
    J = slow_flow_jacobian(THREE, eta[:, None], Phi, W)
    ev = np.linalg.eigvals(J)[ok]
    a = np.stack(characteristic_quartic(THREE, eta[:, None], Phi, W), axis=-1)[ok]
    # monic polynomial from the eigenvalues: elementary symmetric functions
    from numpy.polynomial import polynomial as P

    want = np.array([np.real(P.polyfromroots(e)[::-1][1:]) for e in ev])
    scale = np.abs(want).max(axis=1, keepdims=True)
    assert_close(a, want, atol=1e-10 * scale.max(), what="(a1, a2, a3, a4)")


def test_stability_flag_matches_eigenvalues():
    """Routh–Hurwitz flag vs the sign of the largest real part of the eigenvalues."""
    br = SYSTEM_II.harmonic_balance(THREE, ETA)
    ev = SYSTEM_II.slow_flow_eigenvalues(THREE, ETA)
    ok = ~np.isnan(br.R)
    margin = np.max(np.where(np.isnan(ev.real), -np.inf, ev.real), axis=-1)
    clear = ok & (np.abs(margin) > 1e-9)
    assert np.array_equal(br.stable[clear], margin[clear] < 0)
    assert (~br.stable[ok]).any() and br.stable[ok].any()


def test_determinant_has_the_sign_of_dP_dx():
    """det J = (|d2|²/16η²)·(1/4η²)·P'(x): a saddle-node (P' = 0) is where one real
    eigenvalue crosses zero, and every stable solution has P'(x) > 0."""
    eta, c, x, Phi, W = phasors(THREE, ETA)
    ok = ~np.isnan(x)
    a4 = characteristic_quartic(THREE, eta[:, None], np.where(ok, Phi, 0), np.where(ok, W, 0))[3]
    c3, c2, c1, _ = (v[:, None] for v in c.cubic)
    dP = (3 * c3 * x + 2 * c2) * x + c1
    expected = np.abs(c.d2[:, None]) ** 2 / (16 * eta[:, None] ** 2) * dP / (4 * eta[:, None] ** 2)
    assert_close(a4[ok], expected[ok], rtol=1e-8, atol=1e-13, what="det J")
    br = SYSTEM_II.harmonic_balance(THREE, ETA)
    sn = SYSTEM_II.saddle_node_unstable(THREE, ETA, br.R)
    assert not (br.stable & sn).any()
    # the middle of three solutions is always the saddle
    three = br.count == 3
    assert sn[three, 1].all() and not sn[three, 0].any() and not sn[three, 2].any()


def test_bare_pendulum_when_mu_is_zero():
    """μ = 0: one solution per η, the linear bare pendulum, stable when damped."""
    p = Params(**{**PAPER, "mu": 0.0}, alpha=1.0, Q=2.0)
    eta = np.linspace(0.2, 2.0, 181)
    br = SYSTEM_II.harmonic_balance(p, eta)
    assert (br.count == 1).all()
    assert_close(br.R[:, 0], bare_pendulum(p.eps, p.kappa0, eta), rtol=1e-12, what="bare pendulum")
    assert br.stable[:, 0].all()


def test_zero_excitation_gives_trivial_solution():
    p = Params(**{**PAPER, "eps": 0.0}, alpha=1.0, Q=2.0)
    br = SYSTEM_II.harmonic_balance(p, [0.5, 1.0, 1.5])
    assert (br.count == 1).all() and (br.R[:, 0] == 0).all() and br.stable[:, 0].all()


def test_undamped_internal_resonance_limit():
    """κ = 0 at Q = 2η exactly: eq. (21)'s limit, R = 0 with an unbounded absorber."""
    p = Params(**{**PAPER, "kappa": 0.0}, alpha=1.0, Q=2.0)
    br = SYSTEM_II.harmonic_balance(p, [1.0])
    assert br.R[0, 0] == 0.0 and np.isinf(br.r[0, 0]) and not br.stable[0, 0]


def test_coefficients_are_eq20():
    p = Params(**PAPER, alpha=1.5, Q=1.9)
    eta = np.array([0.7, 1.0, 1.3])
    c = coefficients(p, eta)
    hm, hp = p.q2 - 5 * eta**2, p.q2 + 5 * eta**2
    den = (p.Q**2 - 4 * eta**2) ** 2 + 4 * p.kappa**2 * eta**2
    assert_close(c.H0, -hm / (4 * p.Q**2), rtol=1e-14, what="H0")
    assert_close(c.H1, -hp / 4 * (p.Q**2 - 4 * eta**2) / den, rtol=1e-14, what="H1")
    assert_close(c.H2, -hp / 4 * 2 * p.kappa * eta / den, rtol=1e-14, what="H2")


@pytest.mark.parametrize("mu", [1e-12, 1e-8, 1e-4])
def test_tiny_mass_ratio_keeps_the_physical_root(mu):
    """Small μ puts spurious roots at x ~ 1/μ̄ far from the physical one; all roots must
    still be accurate. Reference: mpmath polyroots at 50 digits on the same cubic."""
    import mpmath

    p = Params(**{**PAPER, "mu": mu}, alpha=1.0, Q=2.0)
    eta = np.linspace(0.5, 1.5, 41)
    br = SYSTEM_II.harmonic_balance(p, eta)
    c3, c2, c1, c0 = coefficients(p, eta).cubic
    mpmath.mp.dps = 50
    for i in range(eta.size):
        roots = mpmath.polyroots([c3[i], c2[i], c1[i], c0[i]], maxsteps=200, extraprec=200)
        real = sorted(float(r.real) for r in roots if abs(r.imag) <= 1e-20 * abs(r) and r.real > 0)
        got = br.R[i][~np.isnan(br.R[i])] ** 2
        assert_close(got, real, rtol=1e-9, what=f"R² at η = {eta[i]}")
    # and the physical branch is close to the bare pendulum, as μ → 0 requires
    assert_close(br.R[:, 0], bare_pendulum(p.eps, p.kappa0, eta), rtol=1e3 * mu ** 0.5, what="μ → 0")
