"""The n-state linear core: a linear model of any number of degrees of freedom.

A linear model gives its second-order matrices

    M q'' + C q' + K q = b ε cos ητ,    q = (φ, w_1, …, w_m),

of any size n = m + 1: the roll φ first, then one coordinate per absorber (each in units of its own
length scale, so that one stroke limit bounds every absorber). Everything the tool computes of a
linear model follows from them, for every n, by the routes below; the two-degree-of-freedom models
(System I, the TMD, the ship models) keep their closed forms in :mod:`.linear`, which these routes
reproduce to rounding (``tests/unit/test_nstate.py``).

* The state space in python-control's convention, x' = A x + B u, y = C x + D u with
  x = (q, q'), u = ε cos ητ and y = q:

      A = [[0, I], [−M⁻¹K, −M⁻¹C]],   B = [0; M⁻¹b],   C = [I, 0],   D = 0.

* The steady state q = Re(Q e^{iητ}): (K − η²M + iηC) Q = ε b, solved by LU at each η
  (a singular matrix, an undamped resonance, gives an unbounded response).
* Stability: every eigenvalue of A in the open left half plane.
* The white-noise variance ∫₀^∞ |Φ/ε|² dη = π·(C P Cᵀ)₀₀ with A P + P Aᵀ + B Bᵀ = 0
  (the Lyapunov equation: (1/2π)∫|G(iω)|²dω = C P Cᵀ for a stable G; Zhou, Doyle & Glover,
  *Robust and Optimal Control*, 1996, §4.4).
* The static GM loss: the Schur complement of the absorbers' block of K,
  ΔGM/GM = K₀ₐ K_aa⁻¹ K_a0 / K₀₀.
* The response as CasADi expressions for the tuning NLP: the real form
  [[K − η²M, −ηC], [ηC, K − η²M]] (X; Y) = (b; 0) of the same complex system, solved symbolically.

The absorber amplitude r the tool bounds is the largest absorber's, r = maxₖ |W_k|; the tuning NLP
bounds each absorber's stroke, and the certificate proves each absorber's band maximum (the maximum
of maxima is the band maximum of r).

Plain functions of numbers, numpy arrays or CasADi expressions; no I/O.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["is_symbolic", "solve", "numeric", "state_space", "phasors", "stable", "h2", "gm_loss",
           "response_squared", "accelerations"]


def is_symbolic(*values) -> bool:
    """Whether any of ``values`` (numbers, arrays or CasADi expressions, nested in tuples) is a CasADi
    expression."""
    for v in values:
        if isinstance(v, (tuple, list)):
            if is_symbolic(*v):
                return True
        elif type(v).__module__.startswith("casadi"):
            return True
    return False


def solve(matrix, rhs):
    """x of ``matrix`` · x = ``rhs`` for nested-tuple ``matrix`` (n × n) and ``rhs`` (n entries): LU in
    numpy for numbers (``rhs`` entries may be arrays, broadcast along trailing axes), CasADi's
    symbolic solve for expressions. Returns a tuple of n entries."""
    n = len(rhs)
    if is_symbolic(matrix, rhs):
        import casadi as ca

        A = ca.vertcat(*[ca.horzcat(*[ca.SX(v) if not is_symbolic(v) else v for v in row]) for row in matrix])
        x = ca.solve(A, ca.vertcat(*[ca.SX(v) if not is_symbolic(v) else v for v in rhs]))
        return tuple(x[i] for i in range(n))
    A = np.array(matrix, dtype=float)
    b = np.stack(np.broadcast_arrays(*[np.asarray(v, dtype=float) for v in rhs]))
    shape = b.shape
    x = np.linalg.solve(A, b.reshape(n, -1)).reshape(shape)
    return tuple(x[i] for i in range(n))


def numeric(matrices):
    """(M, C, K, b) as float arrays, checked for consistent sizes."""
    M, C, K, b = (np.array(m, dtype=float) for m in matrices)
    n = b.shape[0]
    if b.ndim != 1 or any(X.shape != (n, n) for X in (M, C, K)):
        raise ValueError(f"a linear model's matrices must be n × n with b of n entries; got M {M.shape}, "
                         f"C {C.shape}, K {K.shape}, b {b.shape}")
    return M, C, K, b


def state_space(matrices):
    """(A, B, C, D) of the second-order ``matrices`` (M, C, K, b) in python-control's convention
    (module docstring): x = (q, q'), y = q."""
    M, Cm, K, b = numeric(matrices)
    n = b.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(M, K), -np.linalg.solve(M, Cm)]])
    B = np.concatenate([np.zeros(n), np.linalg.solve(M, b)])[:, None]
    return A, B, np.hstack([np.eye(n), np.zeros((n, n))]), np.zeros((n, 1))


def phasors(matrices, eps, eta):
    """Steady-state phasors Q (shape (n, N)) at the frequencies ``eta`` (N,): (K − η²M + iηC)Q = εb.

    A singular system matrix (an undamped resonance) gives inf in every coordinate when ε > 0 (0 when
    ε = 0), as the closed forms do.
    """
    M, Cm, K, b = numeric(matrices)
    eta = np.atleast_1d(np.asarray(eta, dtype=float))
    Z = K[None] - (eta * eta)[:, None, None] * M[None] + 1j * eta[:, None, None] * Cm[None]
    out = np.empty((eta.size, b.size), dtype=complex)
    rhs = (float(eps) * b).astype(complex)
    for k in range(eta.size):  # one LU each: a singular one is detected, not averaged into the batch
        try:
            out[k] = np.linalg.solve(Z[k], rhs)
        except np.linalg.LinAlgError:
            out[k] = np.inf if eps > 0 else 0.0
        else:
            if not np.all(np.isfinite(out[k])) and eps > 0:
                out[k] = np.inf
    return out.T


def stable(matrices) -> bool:
    """Asymptotic stability of M q'' + C q' + K q = 0: every eigenvalue of A has Re λ < 0."""
    A = state_space(matrices)[0]
    return bool(np.all(np.linalg.eigvals(A).real < 0.0))


def h2(matrices, output: int = 0) -> float:
    """∫₀^∞ |Q_output/ε|² dη from the Lyapunov equation (module docstring); inf when unstable."""
    from scipy.linalg import solve_continuous_lyapunov

    A, B, C, _ = state_space(matrices)
    if not np.all(np.linalg.eigvals(A).real < 0.0):
        return math.inf
    P = solve_continuous_lyapunov(A, -B @ B.T)
    c = C[output]
    return float(math.pi * c @ P @ c)


def gm_loss(matrices):
    """ΔGM/GM = K₀ₐ K_aa⁻¹ K_a0 / K₀₀: the roll stiffness lost when the absorbers take their static
    positions (the Schur complement of K's absorber block). Numbers or CasADi expressions."""
    _, _, K, _ = matrices
    n = len(K)
    block = tuple(tuple(K[i][j] for j in range(1, n)) for i in range(1, n))
    x = solve(block, tuple(K[i][0] for i in range(1, n)))
    total = 0.0
    for j in range(1, n):
        term = K[0][j] * x[j - 1]
        total = term if isinstance(total, float) and total == 0.0 else total + term
    return total / K[0][0]


def response_squared(matrices, eta):
    """(|Φ/ε|², (|W_1/ε|², …, |W_m/ε|²)) at the points ``eta`` as CasADi expressions (a column each)
    or numbers: the real form of (K − η²M + iηC)Q = b (module docstring), solved at each point."""
    M, Cm, K, b = matrices
    n = len(b)
    if is_symbolic(matrices, eta):
        import casadi as ca

        e = ca.SX(eta) if not is_symbolic(eta) else eta
        points = e.shape[0]
        cols = [[] for _ in range(n)]
        for k in range(points):
            ek = e[k]
            zr = tuple(tuple(K[i][j] - ek * ek * M[i][j] for j in range(n)) for i in range(n))
            zi = tuple(tuple(ek * Cm[i][j] for j in range(n)) for i in range(n))
            big = tuple(zr[i] + tuple(-v for v in zi[i]) for i in range(n)) + tuple(zi[i] + zr[i] for i in range(n))
            x = solve(big, tuple(b) + (0.0,) * n)
            for i in range(n):
                cols[i].append(x[i] * x[i] + x[n + i] * x[n + i])
        out = [ca.vertcat(*c) for c in cols]
        return out[0], tuple(out[1:])
    Q = phasors(matrices, 1.0, eta)
    mag = np.abs(Q) ** 2
    return mag[0], tuple(mag[1:])


def accelerations(matrices, q, dq, force):
    """q'' of M q'' + C q' + K q = b·force for the coordinates ``q`` and velocities ``dq`` (sequences
    of n numbers, arrays or CasADi expressions)."""
    M, Cm, K, b = matrices
    n = len(b)
    rhs = []
    for i in range(n):
        f = b[i] * force
        for j in range(n):
            f = f - Cm[i][j] * dq[j] - K[i][j] * q[j]
        rhs.append(f)
    return solve(M, tuple(rhs))
