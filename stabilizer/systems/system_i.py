"""System I: absorber moving transversally to the pendulum axis (U-tank analogy).

Equations of motion: eq. (3) of the paper, re-derived from T and U of eq. (1)
(``tests/validation/test_derivation.py``); eq. (3) is printed correctly.
Harmonic balance: eqs. (4)–(9). The paper's eq. (10) has a typo (``f`` for ``f²``);
see ``docs/theory.md``.
"""

from __future__ import annotations

from abc import abstractmethod

import numpy as np

from ..params import Params
from ._base import Branches, System, routh_hurwitz_quartic

__all__ = ["SystemI", "SYSTEM_I", "LinearSystem", "linear_phasors", "linear_stability",
           "linear_response_squared", "linear_h2"]


def linear_response_squared(Q, kappa, kappa0, mu_bar, f, eta):
    """((R/ε)², (r/ε)²) of eqs. (7)–(8) in real arithmetic.

    The same quantities as :func:`linear_phasors`, written with +, −, ×, ÷ only so that
    floats, numpy arrays and CasADi expressions all work (the optimiser's model):

        d = Q² − η² + iκη,  D = (1 − η² + iκ0η) d − μ̄f²,
        (R/ε)² = |d|²/|D|²,  (r/ε)² = f²/|D|².
    """
    e2 = eta * eta
    dr, di = Q * Q - e2, kappa * eta
    zr, zi = 1.0 - e2, kappa0 * eta
    Dr = zr * dr - zi * di - mu_bar * f * f
    Di = zr * di + zi * dr
    M = Dr * Dr + Di * Di
    return (dr * dr + di * di) / M, f * f / M


def linear_h2(Q, kappa, kappa0, mu_bar, alpha, k12, k21):
    """∫₀^∞ (R/ε)² dη for the linear models (white-noise excitation), in closed form.

    The transfer function ε → φ is H(s) = b(s)/a(s) with b = s² + κs + Q² and a(s) the
    characteristic quartic of :func:`linear_stability` (m12 = μ̄(1+α), m21 = 1+α). The
    mean-square integral of a quartic transfer function (solving the Lyapunov equation of
    its companion form; derivation re-checked in the tests) is

        (1/2π)∫|H(iω)|²dω = [a0a3b3² − a1a2b3² + 2a1a4b1b3 − a1a4b2² − a3a4b1²]
                            / [2a4(a0a3² + a1²a4 − a1a2a3)],   (b1, b2, b3) = (1, κ, Q²),

    and ∫₀^∞ = π times that. Plain arithmetic (works for CasADi expressions). Valid for an
    asymptotically stable model.
    """
    m12, m21 = mu_bar * (1.0 + alpha), 1.0 + alpha
    a0 = 1.0 - m12 * m21
    a1 = kappa0 + kappa
    a2 = 1.0 + Q * Q + kappa0 * kappa - m12 * k21 - k12 * m21
    a3 = kappa0 * Q * Q + kappa
    a4 = Q * Q - k12 * k21
    b1, b2, b3 = 1.0, kappa, Q * Q
    num = a0 * a3 * b3 * b3 - a1 * a2 * b3 * b3 + 2.0 * a1 * a4 * b1 * b3 - a1 * a4 * b2 * b2 - a3 * a4 * b1 * b1
    den = 2.0 * a4 * (a0 * a3 * a3 + a1 * a1 * a4 - a1 * a2 * a3)
    return 3.141592653589793 * num / den


def linear_phasors(params: Params, eta, f):
    """Steady-state phasors of a linear 2-DOF pendulum–absorber model.

    Solves the harmonic-balance equations (5) in complex form: with
    φ = Re(Φ e^{iητ}), w = Re(W e^{iητ}) and the excitation ε cos ητ,

        (Q² − η² + iκη) W = −f Φ,          (eq. 5, third and fourth)
        (1 − η² + iκ0η) Φ + μ̄ f W = ε,     (eq. 5, first and second)

    so Φ = ε d / (z0 d − μ̄ f²) with d = Q² − η² + iκη and z0 = 1 − η² + iκ0η.
    This equals eqs. (8)–(9) but has no division by zero at η = Q, κ = 0.

    Parameters
    ----------
    params : Params
    eta : array_like, shape ``(N,)``
    f : array_like, shape ``(N,)``
        The coupling function: f(η) of eq. (6) for System I, −(1+α)η² for the TMD.

    Returns
    -------
    Phi, W : ndarray of complex, shape ``(N,)``
        Pendulum and absorber phasors (amplitudes ``|Phi| = R``, ``|W| = r``).
    """
    eta = np.asarray(eta, dtype=float)
    z0 = 1.0 - eta**2 + 1j * params.kappa0 * eta
    d = params.Q**2 - eta**2 + 1j * params.kappa * eta
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = z0 * d - params.mu_bar * f**2
        phi = params.eps * d / denom
        w = -params.eps * f / denom
    # an undamped resonance of the coupled system: the response is unbounded
    # (also where 0/0 would give NaN, e.g. μ = 0 and η = Q = 1 without damping)
    unbounded = (denom == 0) & (params.eps > 0)
    phi = np.where(unbounded, np.inf, phi)
    w = np.where(unbounded, np.inf, w)
    return phi, w


def linear_stability(params: Params, k12: float, k21: float) -> bool:
    """Asymptotic stability of the linear model M y'' + C y' + K y = 0.

    M = [[1, μ̄(1+α)], [1+α, 1]], C = diag(κ0, κ), K = [[1, k12], [k21, Q²]].
    The characteristic polynomial det(λ²M + λC + K) is, with m12 = μ̄(1+α), m21 = 1+α,

        (1 − m12 m21) λ⁴ + (κ0 + κ) λ³ + (1 + Q² + κ0κ − m12 k21 − k12 m21) λ²
        + (κ0 Q² + κ) λ + (Q² − k12 k21),

    tested by Routh–Hurwitz. For System I (k12 = μ̄q², k21 = q²) the constant term
    shows the static limit: the absorber's spring must beat gravity, Q² > μ̄q⁴.
    """
    p = params
    m12, m21 = p.mu_bar * (1.0 + p.alpha), 1.0 + p.alpha
    lead = 1.0 - m12 * m21  # = 1/[1 + μ(1+α)²] > 0
    a1 = (p.kappa0 + p.kappa) / lead
    a2 = (1.0 + p.Q**2 + p.kappa0 * p.kappa - m12 * k21 - k12 * m21) / lead
    a3 = (p.kappa0 * p.Q**2 + p.kappa) / lead
    a4 = (p.Q**2 - k12 * k21) / lead
    return bool(routh_hurwitz_quartic(a1, a2, a3, a4))


class LinearSystem(System):
    """Shared harmonic balance of the linear-coupling models (System I and the TMD).

    Subclasses give the coupling function f(η) and the stiffness cross-coupling
    (k12, k21) of their linearisation.
    """

    max_solutions = 1

    @staticmethod
    @abstractmethod
    def coupling_expr(q2, alpha, eta):
        """The coupling f(η) of the harmonic balance from q², α, η (plain arithmetic)."""

    @staticmethod
    @abstractmethod
    def cross_stiffness_expr(mu_bar, q2):
        """Off-diagonal stiffness (k12, k21) of the linearised equations (plain arithmetic)."""

    def coupling(self, params: Params, eta):
        """The coupling function f(η) at ``params`` (eq. 6 for System I), vectorised."""
        return self.coupling_expr(params.q2, params.alpha, np.asarray(eta, dtype=float))

    def cross_stiffness(self, params: Params) -> tuple[float, float]:
        """Off-diagonal stiffness (k12, k21) of the linearised equations at ``params``."""
        return self.cross_stiffness_expr(params.mu_bar, params.q2)

    def stable(self, params: Params) -> bool:
        """Asymptotic stability of the linearised equations (independent of η)."""
        return linear_stability(params, *self.cross_stiffness(params))

    def harmonic_balance(self, params: Params, eta) -> Branches:
        """R(η) of eq. (8) and r(η) of eq. (7), vectorised over ``eta``."""
        eta = np.atleast_1d(np.asarray(eta, dtype=float))
        phi, w = linear_phasors(params, eta, self.coupling(params, eta))
        R = np.abs(phi)[:, None]
        stable = np.full(R.shape, self.stable(params))
        return Branches(R=R, r=np.abs(w)[:, None], w0=np.zeros_like(R), stable=stable)


class SystemI(LinearSystem):
    """System I of the paper: transversal absorber, linear coupling (U-tank)."""

    name = "I"
    title = "transversal absorber, linear coupling (anti-roll U-tank)"

    def accelerations(self, tau, phi, w, dphi, dw, params: Params, eta, psi=0.0):
        """Solve eq. (3) for ``(φ'', w'')``; full nonlinear form, no truncation.

        Eq. (3):
            φ'' + κ0φ' + sin φ + μ̄[w²φ'' + (1+α)w'' + 2ww'φ' + q² w cos φ] = ε cos(ητ+ψ)
            w'' + κw' + Q²w + (1+α)φ'' − wφ'² + q² sin φ = 0
        The mass matrix [[1 + μ̄w², μ̄(1+α)], [1+α, 1]] has determinant
        1 + μ̄w² − μ̄(1+α)² ≥ 1/[1 + μ(1+α)²] > 0.
        """
        p = params
        mb, a1, q2 = p.mu_bar, 1.0 + p.alpha, p.q2
        sin_phi, cos_phi = np.sin(phi), np.cos(phi)
        f1 = (
            p.eps * np.cos(eta * tau + psi)
            - p.kappa0 * dphi
            - sin_phi
            - mb * (2.0 * w * dw * dphi + q2 * w * cos_phi)
        )
        f2 = -p.kappa * dw - p.Q**2 * w + w * dphi**2 - q2 * sin_phi
        m11 = 1.0 + mb * w**2
        det = m11 - mb * a1 * a1
        ddphi = (f1 - mb * a1 * f2) / det
        ddw = (m11 * f2 - a1 * f1) / det
        return ddphi, ddw

    @staticmethod
    def coupling_expr(q2, alpha, eta):
        """f(η) = q² − (1+α)η², eq. (6)."""
        return q2 - (1.0 + alpha) * eta * eta

    @staticmethod
    def cross_stiffness_expr(mu_bar, q2):
        """Gravity cross-coupling of the linearised eq. (3): (μ̄q², q²)."""
        return mu_bar * q2, q2


SYSTEM_I = SystemI()
