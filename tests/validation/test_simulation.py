"""Harmonic balance and its stability flags against direct simulation.

Source: the paper's Section 4.3 (validation by "direct numerical solution of
differential equations (3) and (13)"). Reference integrator: scipy DOP853 at
rtol 1e-9 (tests/validation/simulate.py). These tests are slow; ``.ci/run`` runs them.
"""

import numpy as np
import pytest

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, SYSTEM_II
from stabilizer.models.system_ii import _equilibria

from .simulate import full, phasor_state, steady_state, truncated_system_ii

pytestmark = pytest.mark.slow

#: a System II setting with three harmonic-balance solutions at η = 0.98
THREE = Params(eps=0.005, mu=0.01, alpha=2.0, kappa0=0.01, kappa=0.01, Q=2.0)

#: periodicity: stroboscopic samples of a periodic steady state agree to this (rad)
PERIODIC = 1e-6


def start_on(p, eta, k, nudge=1e-3):
    """Initial state on harmonic-balance solution k, nudged by a relative 1e-3."""
    _, c, x, Phi, W = _equilibria(p, [eta])
    return phasor_state(Phi[0, k], W[0, k], c.H0[0] * x[0, k], eta) * (1 + nudge)


def test_system_i_small_amplitude_matches_simulation():
    """At small amplitude (ε = 0.002, |φ| < 3°) eq. (8) is the steady state of eq. (3)
    to within the neglected cubic terms, O(R²) ≈ 1e-3 relative."""
    p = Params(eps=0.002, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=1.0)
    for eta in (0.9, 0.96, 1.0, 1.06, 1.15):
        R = SYSTEM_I.harmonic_balance(p, [eta]).R[0, 0]
        strob, phi_max, (w_min, w_max, _) = steady_state(full(SYSTEM_I, p), np.zeros(4), eta, periods=600)
        assert np.ptp(strob[0]) < PERIODIC
        assert phi_max == pytest.approx(R, rel=5e-3), f"η = {eta}"
        # System I oscillates symmetrically about zero (paper Section 4.3)
        assert w_max == pytest.approx(-w_min, rel=1e-3)


def test_system_ii_three_solutions_stability_in_simulation():
    """Three solutions at η = 0.98: the slow flow says lower and upper stable, middle
    unstable (a saddle). Started on each, the truncated equations (the ones eq. 16
    balances) stay on the stable ones and leave the saddle for another branch."""
    eta = 0.98
    br = SYSTEM_II.harmonic_balance(THREE, [eta])
    assert br.count[0] == 3 and br.stable[0].tolist() == [True, False, True]
    rhs = truncated_system_ii(THREE)
    landed = []
    for k in range(3):
        strob, phi_max, _ = steady_state(rhs, start_on(THREE, eta, k), eta)
        assert np.ptp(strob[0]) < PERIODIC
        landed.append(phi_max)
    # stable branches persist; averaging error of the first-harmonic ansatz ≲ 5 %
    assert landed[0] == pytest.approx(br.R[0, 0], rel=0.05)
    assert landed[2] == pytest.approx(br.R[0, 2], rel=0.05)
    # the saddle is left: it lands on one of the stable branches
    assert min(abs(landed[1] - landed[0]), abs(landed[1] - landed[2])) < 1e-6
    assert abs(landed[1] - br.R[0, 1]) > 0.1 * br.R[0, 1]


@pytest.mark.parametrize("which", ["truncated", "full"])
def test_system_ii_hopf_instability_gives_non_periodic_response(which):
    """At η = 1 (Q = 2) the single solution has P'(x) > 0, so the saddle-node criterion
    calls it stable, but the slow-flow Jacobian has a complex pair with positive real
    part (a Hopf instability). The simulated response is indeed not periodic: its
    stroboscopic samples spread, in the truncated and in the full equations."""
    eta = 1.0
    br = SYSTEM_II.harmonic_balance(THREE, [eta])
    assert br.count[0] == 1 and not br.stable[0, 0]
    assert not SYSTEM_II.saddle_node_unstable(THREE, [eta], br.R)[0, 0]
    ev = SYSTEM_II.slow_flow_eigenvalues(THREE, [eta])[0, 0]
    unstable = ev[ev.real > 0]
    assert unstable.size == 2 and np.all(np.abs(unstable.imag) > 0)
    rhs = truncated_system_ii(THREE) if which == "truncated" else full(SYSTEM_II, THREE)
    strob, _, _ = steady_state(rhs, start_on(THREE, eta, 0), eta, periods=600)
    assert np.ptp(strob[0]) > 0.1 * br.R[0, 0]


def test_system_ii_stable_solution_persists_in_full_equations():
    """A stable solution at η = 0.99: the full eq. (14), started on it, settles to a
    periodic response whose amplitude the harmonic balance gives to within the
    neglected third-order terms (≈ 15 % at |φ| ≈ 0.2 rad). The absorber oscillates
    about a non-zero mean close to the paper's w0 = H0 R² (eq. 18)."""
    eta = 0.99
    br = SYSTEM_II.harmonic_balance(THREE, [eta])
    assert br.count[0] == 1 and br.stable[0, 0]
    strob, phi_max, (w_min, w_max, w_mean) = steady_state(full(SYSTEM_II, THREE), start_on(THREE, eta, 0), eta,
                                                          periods=600)
    assert np.ptp(strob[0]) < PERIODIC
    assert phi_max == pytest.approx(br.R[0, 0], rel=0.15)
    # System II's absorber oscillates asymmetrically (paper Section 4.3), about w0
    assert w_mean > 0 and w_max + w_min > 0
    assert w_mean == pytest.approx(br.w0[0, 0], rel=0.35)
