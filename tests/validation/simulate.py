"""A plain reference integrator for the validation tests (scipy DOP853, tight tolerances).

Deliberately simple and independent of the package's harmonic balance: it integrates
a right-hand side for a fixed number of forcing periods and returns the stroboscopic
samples (one per period) and the extremes of φ over the last periods.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp


def truncated_system_ii(p):
    """Eq. (14) truncated to second order, the equations that eqs. (16) balance:
        φ''(1 + 2(1+α)μ̄w) = ε cos ητ − κ0φ' − φ − μ̄[2(1+α)w'φ' + q²wφ]
        w'' = −κw' − Q²w + (1+α)φ'² − ½q²φ²
    """
    a1, mb, q2 = 1 + p.alpha, p.mu_bar, p.q2

    def rhs(t, y, eta):
        ph, w, dph, dw = y
        ddw = -p.kappa * dw - p.Q**2 * w + a1 * dph**2 - 0.5 * q2 * ph**2
        ddph = (p.eps * np.cos(eta * t) - p.kappa0 * dph - ph - mb * (2 * a1 * dw * dph + q2 * w * ph)) / (
            1 + 2 * a1 * mb * w)
        return [dph, dw, ddph, ddw]

    return rhs


def full(system, p):
    """The package's full nonlinear equations of motion (verified against the sympy
    derivation in test_derivation.py)."""
    return lambda t, y, eta: system.rhs(t, np.asarray(y), p, eta)


def steady_state(rhs, y0, eta, periods=800, keep=50, samples_per_period=200):
    """Integrate ``periods`` forcing periods from ``y0``.

    Returns
    -------
    strob : ndarray, shape (4, keep)
        The state at the last ``keep`` multiples of the forcing period.
    phi_max : float
        max |φ| over the last ``keep`` periods (dense output).
    w_stats : tuple
        (min w, max w, mean w) over the last ``keep`` periods.
    """
    T = 2 * np.pi / eta
    times = np.arange(periods + 1) * T
    sol = solve_ivp(rhs, (0.0, times[-1]), y0, args=(eta,), method="DOP853", rtol=1e-9, atol=1e-11,
                    t_eval=times, dense_output=True)
    assert sol.success, sol.message
    # uniform samples over whole periods (endpoint excluded), so the mean is a period mean
    dense = sol.sol(np.linspace(times[-keep - 1], times[-1], keep * samples_per_period, endpoint=False))
    w = dense[1]
    return sol.y[:, -keep:], float(np.abs(dense[0]).max()), (float(w.min()), float(w.max()), float(w.mean()))


def phasor_state(Phi, W, w0, eta):
    """State at τ = 0 of φ = Re(Φ e^{iητ}), w = w0 + Re(W e^{2iητ})."""
    return np.array([Phi.real, w0 + W.real, -eta * Phi.imag, -2 * eta * W.imag])
