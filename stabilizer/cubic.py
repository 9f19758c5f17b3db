"""Vectorised real roots of real cubic polynomials.

Used for System II's amplitude equation (eq. 19), a cubic in R², at many frequencies
at once: no Python loop over the batch. The closed form is the trigonometric /
Cardano pair in the numerically careful arrangement of Press et al. (*Numerical
Recipes*, 3rd ed., §5.6), followed by Newton polishing on the original, unnormalised
polynomial so that roots of very different magnitude are all accurate.
"""

from __future__ import annotations

import numpy as np

__all__ = ["real_cubic_roots", "polyval3", "polyder3"]


def polyval3(coeffs, x):
    """Evaluate ``a x³ + b x² + c x + d`` with ``coeffs = (a, b, c, d)`` by Horner's rule."""
    a, b, c, d = coeffs
    return ((a * x + b) * x + c) * x + d


def polyder3(coeffs, x):
    """Derivative ``3a x² + 2b x + c`` of the cubic ``coeffs = (a, b, c, d)``."""
    a, b, c, _ = coeffs
    return (3.0 * a * x + 2.0 * b) * x + c


def _quadratic(b, c, d):
    """Real roots of ``b x² + c x + d`` (b ≠ 0), stable form; NaN where complex."""
    disc = c * c - 4.0 * b * d
    sq = np.sqrt(np.where(disc >= 0.0, disc, np.nan))
    q = -0.5 * (c + np.where(c >= 0.0, sq, -sq))
    with np.errstate(divide="ignore", invalid="ignore"):
        x1 = q / b
        x2 = np.where(q != 0.0, d / np.where(q != 0.0, q, 1.0), 0.0)
    x2 = np.where(np.isnan(sq), np.nan, x2)
    return x1, x2


def real_cubic_roots(a, b, c, d, polish: int = 3):
    """All real roots of ``a x³ + b x² + c x + d = 0``, batched.

    Parameters
    ----------
    a, b, c, d : array_like
        Real coefficients, broadcast against each other to a batch shape ``S``.
        ``a`` may be zero (the polynomial is then quadratic or linear).
    polish : int, optional
        Newton iterations on the unnormalised polynomial after the closed form.

    Returns
    -------
    roots : ndarray, shape ``S + (3,)``
        Real roots in ascending order, padded with NaN where there are fewer than three.
        A double root is reported once when rounding puts the discriminant on the
        one-root side.
    """
    a, b, c, d = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a, b, c, d)))
    shape = a.shape
    a, b, c, d = (v.ravel() for v in (a, b, c, d))
    roots = np.full(a.shape + (3,), np.nan)

    cubic = a != 0.0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # --- cubic case: monic x³ + A x² + B x + C ---------------------------------
        ac = np.where(cubic, a, 1.0)
        A, B, C = b / ac, c / ac, d / ac
        Qn = (A * A - 3.0 * B) / 9.0
        Rn = (2.0 * A**3 - 9.0 * A * B + 27.0 * C) / 54.0
        Q3 = Qn**3
        three = cubic & (Rn * Rn < Q3)
        # three real roots (trigonometric form)
        sqQ = np.sqrt(np.where(three, Qn, 0.0))
        cos_arg = np.clip(Rn / np.where(three, sqQ**3, 1.0), -1.0, 1.0)
        theta = np.arccos(cos_arg)
        shift = A / 3.0
        t0 = -2.0 * sqQ * np.cos(theta / 3.0) - shift
        t1 = -2.0 * sqQ * np.cos((theta + 2.0 * np.pi) / 3.0) - shift
        t2 = -2.0 * sqQ * np.cos((theta - 2.0 * np.pi) / 3.0) - shift
        # one real root (Cardano, sign-chosen to avoid cancellation)
        one = cubic & ~three
        disc = np.sqrt(np.where(one, Rn * Rn - Q3, 0.0))
        S = -np.sign(Rn) * np.cbrt(np.abs(Rn) + disc)
        S = np.where(one & (Rn == 0.0), -np.cbrt(disc), S)  # Rn = 0: sign() gives 0
        T = np.where(S != 0.0, Qn / np.where(S != 0.0, S, 1.0), 0.0)
        single = S + T - shift

        roots[three, 0] = t0[three]
        roots[three, 1] = t1[three]
        roots[three, 2] = t2[three]
        roots[one, 0] = single[one]

        # --- degenerate leading coefficient ----------------------------------------
        quad = ~cubic & (b != 0.0)
        if quad.any():
            x1, x2 = _quadratic(b[quad], c[quad], d[quad])
            roots[quad, 0] = x1
            roots[quad, 1] = x2
        lin = ~cubic & (b == 0.0) & (c != 0.0)
        roots[lin, 0] = -d[lin] / c[lin]

        # --- Newton polishing on the original polynomial ----------------------------
        coeffs = (a[:, None], b[:, None], c[:, None], d[:, None])
        for _ in range(polish):
            p = polyval3(coeffs, roots)
            dp = polyder3(coeffs, roots)
            step = np.where(dp != 0.0, p / np.where(dp != 0.0, dp, 1.0), 0.0)
            candidate = roots - step
            better = np.abs(polyval3(coeffs, candidate)) <= np.abs(p)
            roots = np.where(better & np.isfinite(candidate), candidate, roots)

    roots = np.sort(roots, axis=-1)  # NaN sorts last
    return roots.reshape(shape + (3,))
