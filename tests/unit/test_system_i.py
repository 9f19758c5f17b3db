"""Unit tests of System I and the shared linear harmonic balance."""

import numpy as np
import pytest

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, TMD

from ..helpers import PAPER, ROUNDOFF, assert_close, printed_eq8


def state_matrix(system, p):
    """4×4 state matrix of the linearised equations, by central differences of the
    code's full equations of motion at rest (unforced)."""
    J = np.zeros((4, 4))
    h = 1e-5  # central differences: O(h²) = 1e-10 from the cubic terms, rounding ≈ 1e-11
    for j in range(4):
        e = np.zeros(4)
        e[j] = h
        p0 = p.replace(eps=0.0)
        f = lambda y: system.rhs(0.0, y, p0, 1.0)  # noqa: E731
        J[:, j] = (f(e) - f(-e)) / (2 * h)
    return J


@pytest.mark.parametrize("alpha, Q, kappa", [(1.0, 1.0, 0.02), (2.0, 0.9, 0.1), (-0.5, 1.1, 0.2), (3.0, 1.0, 0.0)])
def test_phasor_form_equals_printed_eq8(alpha, Q, kappa):
    """Two routes to eq. (8): the complex phasor solution vs the printed F1/F2 form."""
    p = Params(**{**PAPER, "kappa": kappa}, alpha=alpha, Q=Q)
    eta = np.linspace(0.0, 3.0, 301)
    eta = eta[np.abs(eta - Q) > 1e-9] if kappa == 0 else eta  # printed form divides by zero at η = Q
    br = SYSTEM_I.harmonic_balance(p, eta)
    R, r = printed_eq8(p, eta)
    assert_close(br.R[:, 0], R, rtol=1e-11, what="R(η), eq. (8)")
    assert_close(br.r[:, 0], r, rtol=1e-11, what="r(η), eq. (7)")
    assert br.w0.shape == br.R.shape and not br.w0.any()


def test_absorber_tuned_and_undamped_gives_zero_roll():
    """At η = Q with κ = 0 the phasor form stays finite: R = 0 exactly (eq. 11 limit)."""
    p = Params(**PAPER, alpha=2.0, Q=1.0).replace(kappa=0.0)
    br = SYSTEM_I.harmonic_balance(p, [1.0])
    assert br.R[0, 0] == 0.0
    assert np.isfinite(br.r[0, 0]) and br.r[0, 0] > 0


@pytest.mark.parametrize("system", [SYSTEM_I, TMD], ids=["I", "tmd"])
@pytest.mark.parametrize("Q", [0.05, 0.1, 0.3, 1.0, 2.0])
@pytest.mark.parametrize("kappa", [0.0, 0.02, 0.5])
def test_stability_flag_matches_eigenvalues(system, Q, kappa):
    """Routh–Hurwitz on the closed-form quartic vs eigenvalues of the state matrix."""
    p = Params(eps=0.0, mu=0.3, alpha=1.5, kappa0=0.05, kappa=kappa, Q=Q)
    ev = np.linalg.eigvals(state_matrix(system, p))
    margin = np.max(ev.real)
    if abs(margin) < 1e-8:
        pytest.skip("marginal case: eigenvalue on the imaginary axis")
    assert system.stable(p) == (margin < 0)


def test_static_instability_when_spring_loses_to_gravity():
    """Linearised eq. (3) at rest: the absorber's spring must beat gravity, Q² > μ̄ q⁴."""
    p = Params(eps=0.02, mu=0.3, alpha=1.5, kappa0=0.05, kappa=0.1, Q=1.0)
    q_crit = np.sqrt(p.mu_bar * p.q2**2)
    assert SYSTEM_I.stable(p.replace(Q=1.01 * q_crit))
    assert not SYSTEM_I.stable(p.replace(Q=0.99 * q_crit))
    assert TMD.stable(p.replace(Q=0.99 * q_crit))  # no gravity cross-coupling in the TMD


def test_rhs_batches_over_frequency():
    """rhs accepts a batch of states and frequencies and matches per-point calls."""
    p = Params(**PAPER, alpha=1.0, Q=1.0)
    rng = np.random.default_rng(3)
    y = rng.normal(scale=0.3, size=(4, 5))
    eta = np.linspace(0.8, 1.2, 5)
    batched = SYSTEM_I.rhs(2.0, y, p, eta)
    for j in range(5):
        assert_close(batched[:, j], SYSTEM_I.rhs(2.0, y[:, j], p, eta[j]), rtol=ROUNDOFF, what=f"column {j}")
