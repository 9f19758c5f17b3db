"""Linear models: a two-degree-of-freedom primary–absorber pair given by its matrices.

A linear model gives the matrices of

    M x'' + C x' + K x = b ε cos ητ,    x = (φ, w),

as nested tuples written with plain arithmetic (:meth:`LinearModel.matrices`), and every
linear computation follows from them, the same for every linear model:

* the steady state (phasors), Φ and W with (K − η²M + iηC)(Φ, W) = ε b, by Cramer's rule
  (no division by zero at an undamped absorber resonance);
* the characteristic quartic det(Ms² + Cs + K) = a0 s⁴ + a1 s³ + a2 s² + a3 s + a4 and the
  Routh–Hurwitz stability test;
* the white-noise variance ∫₀^∞ (R/ε)² dη in closed form (the mean-square integral of a
  quartic transfer function, re-derived in ``tests/validation/test_derivation.py``);
* the state-space form (A, B, C) for the certificates and the Lyapunov checks;
* the same response and variance as CasADi expressions for the tuning NLP.

For System I (eq. 5 in complex form) M = [[1, μ̄(1+α)], [1+α, 1]], C = diag(κ0, κ),
K = [[1, μ̄q²], [q², Q²]], b = (1, 0).

These closed forms are those of two degrees of freedom. A linear model of any other size n
(:attr:`~stabilizer.models.base.Model.dof`; a hull with two tanks has three) gives n × n matrices
and takes the general routes of :mod:`.statespace` for the same quantities: LU at each frequency,
eigenvalues, the Lyapunov equation, the Schur complement and a symbolic linear solve. Its absorber
amplitude r is the largest absorber's (the tuning bounds each one).
"""

from __future__ import annotations

import functools
from abc import abstractmethod

import numpy as np

from . import statespace
from .base import Branches, Model, NLPResponse, routh_hurwitz_quartic

__all__ = ["LinearModel", "quartic_h2"]


def _const(x, v) -> bool:
    """Whether ``x`` is the Python number ``v`` (a constant entry; arrays and symbols are not)."""
    return isinstance(x, (int, float)) and x == v


def _mul(a, b):
    if _const(a, 0.0) or _const(b, 0.0):
        return 0.0
    return b if _const(a, 1.0) else a if _const(b, 1.0) else a * b


def _add(a, b):
    return b if _const(a, 0.0) else a if _const(b, 0.0) else a + b


def _sub(a, b):
    return a if _const(b, 0.0) else -b if _const(a, 0.0) else a - b


def quartic_h2(a, n):
    """∫₀^∞ |H(iη)|² dη of H(s) = (n2 s² + n1 s + n0) / (a0 s⁴ + a1 s³ + a2 s² + a3 s + a4).

    ``a = (a0, ..., a4)``, ``n = (n2, n1, n0)``. The mean-square integral of a quartic
    transfer function (from the Lyapunov equation of its companion form) is

        (1/2π)∫|H(iω)|²dω = [a0a3n0² − a1a2n0² + 2a1a4n2n0 − a1a4n1² − a3a4n2²]
                            / [2a4(a0a3² + a1²a4 − a1a2a3)],

    and ∫₀^∞ = π times that. Plain arithmetic (works for CasADi expressions). Valid for an
    asymptotically stable denominator.
    """
    a0, a1, a2, a3, a4 = a
    b1, b2, b3 = n
    num = a0 * a3 * b3 * b3 - a1 * a2 * b3 * b3 + 2.0 * a1 * a4 * b1 * b3 - a1 * a4 * b2 * b2 - a3 * a4 * b1 * b1
    den = 2.0 * a4 * (a0 * a3 * a3 + a1 * a1 * a4 - a1 * a2 * a3)
    return 3.141592653589793 * num / den


class LinearModel(Model):
    """A model whose harmonic balance is linear: everything follows from its matrices."""

    linear = True
    max_solutions = 1

    @abstractmethod
    def matrices(self, params):
        """(M, C, K, b): the n×n mass, damping and stiffness matrices (nested tuples) and the
        input vector (n,) of the linearised equations, n = :attr:`dof` (see the module docstring)."""

    @property
    def closed_form(self) -> bool:
        """Whether the two-degree-of-freedom closed forms apply (else the routes of :mod:`.statespace`)."""
        return self.dof == 2

    def design_constraints(self, params) -> list:
        """With more than two degrees of freedom: static stability, the GM loss below 1 (the absorbers'
        static coupling must not beat the roll stiffness; K's Schur complement), as the ship models ask
        Q² > μj. Two degrees of freedom: none (the models give their own)."""
        if self.closed_form:
            return []
        return [(1.0 - statespace.gm_loss(self.matrices(params)), 1e-3, float("inf"))]

    def slowest_decay(self, params) -> float:
        """The slowest decay rate of free oscillations [1/τ]: with more than two degrees of freedom the
        least −Re λ of the state matrix (every absorber's damping counts)."""
        if self.closed_form:
            return super().slowest_decay(params)
        rates = -np.linalg.eigvals(statespace.state_space(self.matrices(params))[0]).real
        return max(float(np.min(rates)), 1e-3)

    def _general(self, what: str):
        return ValueError(f"{what} is the closed form of two degrees of freedom; {self.label} has {self.dof}")

    # -- equations of motion: the linear equations themselves (models override) ------------
    def derivatives(self, y, params, force):
        """(q', q''): the two-degree-of-freedom form, or for any other size M q'' = b·force − C q' − K q
        solved by LU (CasADi's symbolic solve on expressions)."""
        if self.closed_form:
            return super().derivatives(y, params, force)
        n = self.dof
        q, dq = [y[i] for i in range(n)], [y[n + i] for i in range(n)]
        return (*dq, *statespace.accelerations(self.matrices(params), q, dq, force))

    def accelerations(self, phi, w, dphi, dw, params, force):
        """(φ'', w'') of M x'' + C x' + K x = b·force, solved by Cramer's rule (two degrees of freedom;
        other sizes give :meth:`derivatives`)."""
        if not self.closed_form:
            raise self._general("accelerations(φ, w, φ', w')")
        M, C, K, b = self.matrices(params)
        (m00, m01), (m10, m11) = M
        f1 = b[0] * force - C[0][0] * dphi - C[0][1] * dw - K[0][0] * phi - K[0][1] * w
        f2 = b[1] * force - C[1][0] * dphi - C[1][1] * dw - K[1][0] * phi - K[1][1] * w
        det = m00 * m11 - m01 * m10
        return (m11 * f1 - m01 * f2) / det, (m00 * f2 - m10 * f1) / det

    # -- steady state --------------------------------------------------------------------
    def transfer(self, params):
        """The steady-state phasors as a function ``H(eta) -> (Φ, W)`` with the matrices evaluated
        once: for a scalar η it uses Python complex arithmetic (fast inside quadratures), for an
        array numpy, skipping the terms whose coefficients vanish. See :meth:`phasors`.

        With more than two degrees of freedom W is the phasor of the absorber with the largest
        amplitude at each η (:meth:`coordinates` gives every one)."""
        if not self.closed_form:
            every = self.coordinates(params)

            def H_general(eta):
                Q = every(eta)
                k = 1 + np.argmax(np.abs(Q[1:]), axis=0)
                if np.ndim(eta) == 0:
                    return complex(Q[0]), complex(Q[k])
                return Q[0], Q[k, np.arange(Q.shape[1])]

            return H_general
        *square, vector = self.matrices(params)
        M, C, K = (tuple(tuple(float(v) for v in row) for row in X) for X in square)
        b = tuple(float(v) for v in vector)
        eps = float(params.eps)

        def entry(i, j, e, e2, scalar):
            m, c, k = M[i][j], C[i][j], K[i][j]
            re = (k - e2 if m == 1.0 else k - e2 * m) if m else k
            if not c:
                return re
            if scalar:
                return complex(re, c * e)
            out = np.empty(e.shape, dtype=complex)
            out.real, out.imag = re, c * e
            return out

        def combine(x, a, y, c):  # a·x − c·y, skipping zero and unit coefficients
            ax = (x if a == 1.0 else x * a) if a else None
            if not c:
                return ax if ax is not None else 0.0
            cy = y if c == 1.0 else y * c
            return ax - cy if ax is not None else -cy

        def H(eta):
            scalar = np.ndim(eta) == 0
            e = float(eta) if scalar else np.asarray(eta, dtype=float)
            e2 = e * e
            z00, z01, z10, z11 = (entry(i, j, e, e2, scalar) for i, j in ((0, 0), (0, 1), (1, 0), (1, 1)))
            det = z00 * z11 - z01 * z10
            n_phi, n_w = combine(z11, b[0], z01, b[1]), combine(z00, b[1], z10, b[0])
            if scalar:
                if det == 0:
                    return (complex(np.inf), complex(np.inf)) if eps > 0 else (0j, 0j)
                return eps * n_phi / det + 0j, eps * n_w / det + 0j
            with np.errstate(divide="ignore", invalid="ignore"):
                scale = eps / det
                phi, w = n_phi * scale, n_w * scale
            if eps > 0:
                unbounded = det == 0
                if unbounded.any():
                    phi, w = np.where(unbounded, np.inf, phi), np.where(unbounded, np.inf, w)
            phi, w = np.asarray(phi, dtype=complex), np.asarray(w, dtype=complex)
            if phi.shape != e.shape or w.shape != e.shape:
                phi, w = (np.broadcast_to(x, e.shape).copy() for x in (phi, w))
            return phi, w

        return H

    def coordinates(self, params):
        """Every coordinate's phasor as a function ``eta -> Q``, Q of shape (dof,) for a scalar η and
        (dof, N) for N frequencies (:func:`.statespace.phasors`; two degrees of freedom: (Φ, W) of
        :meth:`transfer`)."""
        if self.closed_form:
            H = self.transfer(params)

            def two(eta):
                return np.array(H(eta) if np.ndim(eta) == 0 else H(np.asarray(eta, dtype=float)))

            return two
        matrices, eps = statespace.numeric(self.matrices(params)), float(params.eps)

        def general(eta):
            Q = statespace.phasors(matrices, eps, np.atleast_1d(np.asarray(eta, dtype=float)))
            return Q[:, 0] if np.ndim(eta) == 0 else Q

        return general

    def phasors(self, params, eta):
        """Steady-state phasors (Φ, W) at ``eta`` (shape ``(N,)``): φ = Re(Φ e^{iητ}).

        Solves (K − η²M + iηC)(Φ, W) = ε b by Cramer's rule. An undamped resonance of the
        coupled system (determinant exactly zero) gives an unbounded response (inf), also where
        0/0 would give NaN (e.g. μ = 0 and η = Q = 1 without damping).
        """
        return self.transfer(params)(np.asarray(eta, dtype=float))

    def characteristic(self, params):
        """(a0, a1, a2, a3, a4) of det(M s² + C s + K) (plain arithmetic; two degrees of freedom)."""
        if not self.closed_form:
            raise self._general("the characteristic quartic")
        M, C, K, _ = self.matrices(params)
        (m00, m01), (m10, m11) = M
        (c00, c01), (c10, c11) = C
        (k00, k01), (k10, k11) = K
        a0 = m00 * m11 - m01 * m10
        a1 = m00 * c11 + c00 * m11 - m01 * c10 - c01 * m10
        a2 = m00 * k11 + c00 * c11 + k00 * m11 - m01 * k10 - c01 * c10 - k01 * m10
        a3 = c00 * k11 + k00 * c11 - c01 * k10 - k01 * c10
        a4 = k00 * k11 - k01 * k10
        return a0, a1, a2, a3, a4

    def gm_loss(self, params):
        """ΔGM/GM = K12·K21/(K11·K22): the roll stiffness lost when the absorber is free to take
        its static position (the stiffness matrix's Schur complement; ship models: μj/Q²; the
        classical TMD: 0). Plain arithmetic; with more absorbers, the Schur complement of K's absorber
        block (:func:`.statespace.gm_loss`)."""
        if not self.closed_form:
            return statespace.gm_loss(self.matrices(params))
        (k00, k01), (k10, k11) = self.matrices(params)[2]
        return _mul(k01, k10) / (k00 * k11)

    def stable(self, params) -> bool:
        """Asymptotic stability of the linearised equations (independent of η), by
        Routh–Hurwitz on the characteristic quartic; its constant term a4 = det K is the
        static limit (System I: the absorber's spring must beat gravity, Q² > μ̄q⁴). Other sizes: the
        eigenvalues of the state matrix."""
        if not self.closed_form:
            return statespace.stable(self.matrices(params))
        a0, a1, a2, a3, a4 = (float(a) for a in self.characteristic(params))
        if not a0 > 0:
            return False
        return bool(routh_hurwitz_quartic(a1 / a0, a2 / a0, a3 / a0, a4 / a0))

    def harmonic_balance(self, params, eta) -> Branches:
        """R(η) = |Φ| and r(η) = |W| (System I: eqs. 8 and 7), vectorised over ``eta``.

        Computed from :meth:`response_squared` (real arithmetic); an undamped resonance of the
        coupled system gives an unbounded amplitude (inf).
        """
        eta = np.atleast_1d(np.asarray(eta, dtype=float))
        if not self.closed_form:  # every absorber's amplitude; r is the largest
            Q = np.abs(self.coordinates(params)(eta))
            R, r = Q[0][:, None], np.max(Q[1:], axis=0)[:, None]
            return Branches(R=R, r=r, w0=np.zeros_like(R), stable=np.full(R.shape, self.stable(params)))
        with np.errstate(divide="ignore", invalid="ignore"):
            A2, r2 = self.response_squared(params, eta)
            R, r = params.eps * np.sqrt(A2), params.eps * np.sqrt(r2)
        if params.eps > 0 and not (np.isfinite(R).all() and np.isfinite(r).all()):
            R, r = np.where(np.isfinite(A2), R, np.inf), np.where(np.isfinite(A2), r, np.inf)
        R, r = np.broadcast_to(R, eta.shape)[:, None], np.broadcast_to(r, eta.shape)[:, None]
        stable = np.full(R.shape, self.stable(params))
        return Branches(R=R, r=r, w0=np.zeros_like(R), stable=stable)

    def largest_response(self, params, eta):
        """(R, r) at each η (one solution per η): for a scalar η from the model's cached transfer
        closure (Python arithmetic, fast inside Brent's iterations), for arrays from
        :meth:`harmonic_balance`."""
        if np.ndim(eta) == 0:
            phi, w = _cached_transfer(self, params)(float(eta))
            return np.array([abs(phi)]), np.array([abs(w)])
        branches = self.harmonic_balance(params, eta)
        return branches.R[:, 0], branches.r[:, 0]

    def state_space(self, params):
        """(A, B, C, D) of x' = A x + B u, y = C x + D u (python-control's convention) with x = (q, q'),
        u = ε cos ητ and y = q: A = [[0, I], [−M⁻¹K, −M⁻¹C]], B = [0; M⁻¹b], D = 0."""
        if not self.closed_form:
            return statespace.state_space(self.matrices(params))
        M, C, K, b = (np.array(m, dtype=float) for m in self.matrices(params))
        Minv = np.linalg.inv(M)
        A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Minv @ K, -Minv @ C]])
        B = np.concatenate([np.zeros(2), Minv @ b])[:, None]
        return A, B, np.hstack([np.eye(2), np.zeros((2, 2))]), np.zeros((2, 1))

    # -- symbolic forms (floats, arrays or CasADi expressions) ---------------------------
    def response_squared(self, params, eta):
        """((R/ε)², (r/ε)²) at ``eta`` in real arithmetic (the optimiser's model, and the fast
        numeric route of :meth:`harmonic_balance`).

        The same quantities as :meth:`phasors`, with +, −, ×, ÷ only, so that floats, numpy
        arrays and CasADi expressions all work; terms with a constant zero coefficient are left
        out (smaller expressions, fewer array operations).

        With more than two degrees of freedom: ((R/ε)², ((r_1/ε)², …)), one entry per absorber, from
        :func:`.statespace.response_squared`.
        """
        if not self.closed_form:
            return statespace.response_squared(self.matrices(params), eta)
        M, C, K, b = self.matrices(params)
        e2 = eta * eta

        def z(i, j):
            return _sub(K[i][j], _mul(e2, M[i][j])), _mul(eta, C[i][j])

        (ar, ai), (br, bi), (cr, ci), (dr, di) = z(0, 0), z(0, 1), z(1, 0), z(1, 1)
        det_r = _sub(_sub(_mul(ar, dr), _mul(ai, di)), _sub(_mul(br, cr), _mul(bi, ci)))
        det_i = _sub(_add(_mul(ar, di), _mul(ai, dr)), _add(_mul(br, ci), _mul(bi, cr)))
        phi_r, phi_i = _sub(_mul(dr, b[0]), _mul(br, b[1])), _sub(_mul(di, b[0]), _mul(bi, b[1]))
        w_r, w_i = _sub(_mul(ar, b[1]), _mul(cr, b[0])), _sub(_mul(ai, b[1]), _mul(ci, b[0]))
        D = _add(_mul(det_r, det_r), _mul(det_i, det_i))
        return _add(_mul(phi_r, phi_r), _mul(phi_i, phi_i)) / D, _add(_mul(w_r, w_r), _mul(w_i, w_i)) / D

    def numerator(self, params):
        """(n2, n1, n0) of the roll numerator (M₁₁s² + C₁₁s + K₁₁)b₀ − (M₀₁s² + C₀₁s + K₀₁)b₁."""
        if not self.closed_form:
            raise self._general("the roll numerator")
        M, C, K, b = self.matrices(params)
        return tuple(X[1][1] * b[0] - X[0][1] * b[1] for X in (M, C, K))

    def h2(self, params):
        """∫₀^∞ (R/ε)² dη: the roll variance under unit white-noise excitation (closed form,
        :func:`quartic_h2`; valid for a stable model). Other sizes: the Lyapunov equation
        (:func:`.statespace.h2`, numbers only)."""
        if not self.closed_form:
            return statespace.h2(self.matrices(params))
        return quartic_h2(self.characteristic(params), self.numerator(params))

    def hurwitz(self, params):
        """(a4, a1a2a3 − a0a3² − a1²a4): positive for a stable model (a0 > 0 given), the
        conditions under which :meth:`h2` holds."""
        if not self.closed_form:
            raise self._general("the Hurwitz conditions of the quartic")
        a0, a1, a2, a3, a4 = self.characteristic(params)
        return a4, a1 * a2 * a3 - a0 * a3 * a3 - a1 * a1 * a4

    def nlp_response(self, nlp, params, eta) -> NLPResponse:
        """R² and r² of :meth:`response_squared` at the points; stationarity from R². With more than
        one absorber r² stacks every absorber's at every point (each stroke is bounded)."""
        A2, r2 = self.response_squared(params, eta)
        eps2 = params.eps * params.eps
        if not self.closed_form:
            import casadi as ca

            r2 = ca.vertcat(*r2)
        return NLPResponse(R2=eps2 * A2, r2=eps2 * r2)

    def certify(self, params, band, *, check: bool = True):
        """Certified band maxima of R and r: the Hamiltonian proof (with the dense-sampling check
        route unless ``check`` is false); see :mod:`stabilizer.models.certificate`."""
        from .certificate import certify_linear

        return certify_linear(self, params, band, check=check)

    def roll_below(self, params, band, level) -> bool:
        """The roll proven below ``level`` over the band by one Hamiltonian test
        (:func:`~stabilizer.models.certificate.roll_below`)."""
        from .certificate import roll_below

        return roll_below(self, params, band, level)

    def linear_polynomials(self, params):
        """(N, Mden, F2): |roll numerator|², |determinant|² and |stroke numerator|² as
        coefficient arrays in u = η² (low → high): (R/ε)² = N/Mden, (r/ε)² = F2/Mden (two degrees of
        freedom)."""
        if not self.closed_form:
            raise self._general("the response polynomials")
        from numpy.polynomial import polynomial as P

        M, C, K, b = (np.array(m, dtype=float) for m in self.matrices(params))

        def re(i, j):
            return np.array([K[i, j], -M[i, j]])

        def mag2(real, imag_over_eta):
            return P.polyadd(P.polymul(real, real), P.polymul([0.0, 1.0], P.polymul(imag_over_eta,
                                                                                    imag_over_eta)))

        num_phi = mag2(re(1, 1) * b[0] - re(0, 1) * b[1], np.array([C[1, 1] * b[0] - C[0, 1] * b[1]]))
        num_w = mag2(re(0, 0) * b[1] - re(1, 0) * b[0], np.array([C[0, 0] * b[1] - C[1, 0] * b[0]]))
        det_r = P.polysub(P.polysub(P.polymul(re(0, 0), re(1, 1)), [0.0, C[0, 0] * C[1, 1]]),
                          P.polysub(P.polymul(re(0, 1), re(1, 0)), [0.0, C[0, 1] * C[1, 0]]))
        det_i = (C[0, 0] * re(1, 1) + C[1, 1] * re(0, 0) - C[0, 1] * re(1, 0) - C[1, 0] * re(0, 1))
        return num_phi, mag2(det_r, det_i), num_w


@functools.lru_cache(maxsize=256)
def _cached_transfer(model, params):
    """The transfer closure of (model, params), built once (parameter sets are frozen and hashable)."""
    return model.transfer(params)
