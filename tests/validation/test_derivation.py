"""Re-derivation of the paper's equations with sympy, compared with the printed
equations and with the package's code.

Source: the paper, eqs. (1)–(21). Each test names the equation it checks. The tests
that compare with the code (``test_code_*``) evaluate both at random points, so they
fail if the code and the derivation ever disagree.
"""

import numpy as np
import pytest
import sympy as sp

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, SYSTEM_II
from stabilizer.models.system_ii import coefficients

from . import derivation as d

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

DIMENSIONAL = {d.M, d.m, d.l, d.l0, d.g, d.k, d.b, d.b0, d.P, d.Om, d.Om0}


def is_zero(expr) -> bool:
    return sp.cancel(sp.together(sp.expand(expr))) == 0


def random_params(rng, n):
    """Random valid parameter sets spanning the physically interesting ranges."""
    for _ in range(n):
        yield Params(eps=rng.uniform(0.001, 0.2), mu=rng.uniform(0.0, 0.3), alpha=rng.uniform(-0.9, 4.0),
                     kappa0=rng.uniform(0.0, 0.5), kappa=rng.uniform(0.0, 0.5), Q=rng.uniform(0.3, 3.0))


def subs_params(p: Params, eta):
    return {d.eps: p.eps, d.mu: p.mu, d.alpha: p.alpha, d.kappa0: p.kappa0, d.kappa: p.kappa, d.Q: p.Q,
            d.eta: eta, d.MB: p.mu_bar, d.Q2: p.q2}


# ---------------------------------------------------------------------------------------
# Equations of motion
# ---------------------------------------------------------------------------------------
def test_eq2_system_i_equations_of_motion_as_printed():
    """Eq. (2) follows from T, U of eq. (1) by Lagrange's equations: printed correctly."""
    for derived, printed in zip(d.lagrange("I"), d.printed_dimensional("I")):
        assert sp.expand(derived - printed) == 0


def test_eq13_printed_damping_typo():
    """Eq. (13) as printed has the damping b0·u̇ in the pendulum equation; Lagrange's
    equations from eq. (12) give b0·φ̇ (correction recorded in docs/theory.md)."""
    (derived_phi, derived_u), (printed_phi, printed_u) = d.lagrange("II"), d.printed_dimensional("II")
    phidot, udot = d.phi_t.diff(d.t), d.u_t.diff(d.t)
    assert sp.expand(derived_phi - printed_phi - d.b0 * (phidot - udot)) == 0
    assert sp.expand(derived_u - printed_u) == 0


@pytest.mark.parametrize("system", ["I", "II"])
def test_eq3_eq14_dimensionless_forms(system):
    """Eqs. (3) and (14): the derived dimensionless equations equal the printed ones, and
    no dimensional symbol survives the paper's scalings (ω0² = g/l_c, q² = l_c/l, ...)."""
    for derived, printed in zip(d.dimensionless(system), d.printed_dimensionless(system)):
        assert not derived.free_symbols & DIMENSIONAL
        assert is_zero(derived - printed)


@pytest.mark.parametrize("system", [SYSTEM_I, SYSTEM_II], ids=["I", "II"])
def test_code_accelerations_match_derivation(system):
    """The code's full nonlinear equations of motion (eqs. 3, 14) equal the accelerations
    solved from the Lagrangian derivation, at random states including large angles."""
    ddphi_sym, ddw_sym = d.accelerations(system.name)
    args = (d.ph, d.w, d.dph, d.dw, d.tau, d.eps, d.mu, d.alpha, d.kappa0, d.kappa, d.Q, d.eta)
    f_phi = sp.lambdify(args, ddphi_sym, "numpy")
    f_w = sp.lambdify(args, ddw_sym, "numpy")
    rng = np.random.default_rng(20001)
    for p in random_params(rng, 40):
        state = rng.uniform(-1.5, 1.5, size=4)
        tau, eta = rng.uniform(0, 50), rng.uniform(0.1, 3)
        want = np.array([f(*state, tau, p.eps, p.mu, p.alpha, p.kappa0, p.kappa, p.Q, eta) for f in (f_phi, f_w)])
        got = np.array(system.accelerations(*state, p, p.eps * np.cos(eta * tau)))
        # tolerance: rounding relative to the size of the terms in the equations
        scale = 1.0 + np.abs(state).max() ** 3 + p.Q**2
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * scale)


# ---------------------------------------------------------------------------------------
# Harmonic balance, System I
# ---------------------------------------------------------------------------------------
def test_eq5_balance_equations_system_i():
    """Eq. (5): truncating eq. (3) to first order and balancing the first harmonic of the
    ansatz (4) gives exactly the printed equations."""
    for derived, printed in zip(d.balance_equations("I"), d.printed_balance_equations("I")):
        assert is_zero(derived - printed)


def test_eq7_eq8_eq9_closed_forms():
    """Eqs. (7)–(9): solving eq. (5) gives A = F1 R, B = F2 R, r = |f| R / sqrt(...),
    and the amplitude equation (8). All printed correctly."""
    poly, absorber = d.amplitude_equation("I")
    f, F1, F2 = d.printed_eq9()
    assert is_zero(absorber[d.A] - F1 * d.R)
    assert is_zero(absorber[d.B] - F2 * d.R)
    r2 = absorber[d.A] ** 2 + absorber[d.B] ** 2
    assert is_zero(r2 - f**2 * d.R**2 / ((d.Q**2 - d.eta**2) ** 2 + d.kappa**2 * d.eta**2))
    eq8 = d.R**2 * ((1 - d.eta**2 + d.MB * f * F1) ** 2 + (d.kappa0 * d.eta - d.MB * f * F2) ** 2) - d.eps**2
    assert is_zero(poly - eq8)


def test_eq10_typo_f_squared():
    """Eq. (10) as printed, ε/|κ0 + μ̄f/κ|, is wrong: at Q = η = 1 the derivation gives
    ε/(κ0 + μ̄f²/κ) (correction recorded in docs/theory.md)."""
    poly, _ = d.amplitude_equation("I")
    at_tuning = poly.subs({d.Q: 1, d.eta: 1})
    f1 = d.Q2 - (1 + d.alpha)  # f(η = 1)
    corrected = d.R**2 * (d.kappa0 + d.MB * f1**2 / d.kappa) ** 2 - d.eps**2
    printed = d.R**2 * (d.kappa0 + d.MB * f1 / d.kappa) ** 2 - d.eps**2
    assert is_zero(at_tuning - corrected)
    assert not is_zero(at_tuning - printed)


def test_code_system_i_matches_derivation():
    """The code's R(η), r(η) for System I satisfy the derived eq. (8) and eq. (7)."""
    poly, absorber = d.amplitude_equation("I")
    args = (d.R, d.eps, d.kappa0, d.kappa, d.Q, d.alpha, d.eta, d.MB, d.Q2)
    f_poly = sp.lambdify(args, poly, "numpy")
    f_r2 = sp.lambdify(args, absorber[d.A] ** 2 + absorber[d.B] ** 2, "numpy")
    rng = np.random.default_rng(5)
    for p in random_params(rng, 30):
        eta = np.linspace(0.05, 2.5, 23)
        br = SYSTEM_I.harmonic_balance(p, eta)
        R, r = br.R[:, 0], br.r[:, 0]
        vals = (p.eps, p.kappa0, p.kappa, p.Q, p.alpha, eta, p.mu_bar, p.q2)
        # eq. (8) residual relative to ε² (each term is of that size at the root)
        np.testing.assert_allclose(f_poly(R, *vals) / p.eps**2, 0.0, atol=1e-10)
        np.testing.assert_allclose(r, np.sqrt(f_r2(R, *vals)), rtol=1e-10)


# ---------------------------------------------------------------------------------------
# Harmonic balance, System II
# ---------------------------------------------------------------------------------------
def test_eq16_balance_equations_system_ii():
    """Eq. (16): truncating eq. (14) to second order and balancing the ansatz (15)
    (first harmonic of φ; mean and second harmonic of w) gives the printed equations."""
    for derived, printed in zip(d.balance_equations("II"), d.printed_balance_equations("II")):
        assert is_zero(derived - printed)


def test_eq18_eq20_absorber_solution():
    """Eqs. (18) and (20): w0 = H0 R², A = H1 R², B = H2 R², r = ¼|h₊|R²/sqrt(...)."""
    _, absorber = d.amplitude_equation("II")
    H0, H1, H2 = d.printed_eq20()
    assert is_zero(absorber[d.w0] - H0 * d.R**2)
    assert is_zero(absorber[d.A] - H1 * d.R**2)
    assert is_zero(absorber[d.B] - H2 * d.R**2)
    hp = d.Q2 + 2 * (1 + d.alpha) * d.eta**2
    r2 = absorber[d.A] ** 2 + absorber[d.B] ** 2
    assert is_zero(r2 - hp**2 * d.R**4 / (16 * ((d.Q**2 - 4 * d.eta**2) ** 2 + 4 * d.kappa**2 * d.eta**2)))


def test_eq19_printed_sign_typo():
    """Eq. (19) as printed has (1 − η²)² − κ0²η² as the R² coefficient; the derivation
    gives (1 − η²)² + κ0²η² (correction recorded in docs/theory.md). The R⁶ and R⁴
    coefficients are printed correctly."""
    poly, _ = d.amplitude_equation("II")
    assert is_zero(poly - d.printed_eq19(sign_as_printed=False))
    assert is_zero(poly - d.printed_eq19(sign_as_printed=True) - 2 * d.kappa0**2 * d.eta**2 * d.R**2)


def test_code_system_ii_cubic_matches_derivation():
    """The code's cubic coefficients of eq. (19) in x = R² equal the derived ones."""
    poly, _ = d.amplitude_equation("II")
    num = sp.numer(sp.together(poly))
    den = sp.denom(sp.together(poly))
    # cancel common factors so that the numeric evaluation is not a ratio of tiny numbers
    coeffs_sym = [sp.cancel(sp.Poly(num, d.R).coeff_monomial(d.R**n) / den) for n in (6, 4, 2, 0)]
    args = (d.eps, d.kappa0, d.kappa, d.Q, d.alpha, d.eta, d.MB, d.Q2)
    fns = [sp.lambdify(args, c, "numpy") for c in coeffs_sym]
    rng = np.random.default_rng(19)
    for p in random_params(rng, 30):
        eta = np.linspace(0.1, 2.0, 17)
        code = coefficients(p, eta).cubic
        vals = (p.eps, p.kappa0, p.kappa, p.Q, p.alpha, eta, p.mu_bar, p.q2)
        for got, fn in zip(code, fns):
            want = np.broadcast_to(fn(*vals), eta.shape)
            # the lambdified expanded form cancels terms of size ~(1 + η²)² near η = 1,
            # so compare with an absolute floor at that size (1e-11 ≈ 1e5 ulp)
            floor = 1e-11 * max(1.0, np.abs(want).max())
            np.testing.assert_allclose(got, want, rtol=1e-10, atol=floor)


def test_code_system_ii_roots_satisfy_derived_eq19():
    """Every root the code returns satisfies the derived eq. (19), and r, w0 follow eq. (18)."""
    poly, absorber = d.amplitude_equation("II")
    args = (d.R, d.eps, d.kappa0, d.kappa, d.Q, d.alpha, d.eta, d.MB, d.Q2)
    f_poly = sp.lambdify(args, poly, "numpy")
    f_w0 = sp.lambdify(args, absorber[d.w0], "numpy")
    f_r = sp.lambdify(args, sp.sqrt(absorber[d.A] ** 2 + absorber[d.B] ** 2), "numpy")
    rng = np.random.default_rng(7)
    for p in random_params(rng, 30):
        p = p.replace(Q=rng.uniform(1.6, 2.4), eps=rng.uniform(0.01, 0.1))
        eta = np.linspace(0.6, 1.4, 41)
        br = SYSTEM_II.harmonic_balance(p, eta)
        for k in range(3):
            ok = ~np.isnan(br.R[:, k])
            if not ok.any():
                continue
            vals = (p.eps, p.kappa0, p.kappa, p.Q, p.alpha, eta[ok], p.mu_bar, p.q2)
            np.testing.assert_allclose(f_poly(br.R[ok, k], *vals) / p.eps**2, 0.0, atol=1e-9)
            np.testing.assert_allclose(br.w0[ok, k], f_w0(br.R[ok, k], *vals), rtol=1e-10, atol=1e-15)
            np.testing.assert_allclose(br.r[ok, k], f_r(br.R[ok, k], *vals), rtol=1e-10, atol=1e-15)
