"""Vectorised real roots of real cubic polynomials.

Used for System II's amplitude equation (eq. 19), a cubic in R², at many frequencies
at once: no Python loop over the batch.

Method. The closed forms (trigonometric for three real roots, Cardano for one; in the
arrangement of Press et al., *Numerical Recipes*, 3rd ed., §5.6) give the root of
*largest* magnitude to full relative accuracy, but lose the small ones to
cancellation when the roots are far apart (a System II cubic at small μ has roots
10¹⁰ apart). So:

1. the number of real roots comes from the sign of the discriminant Δ;
2. the largest root comes from the closed form of p(x), the smallest from the closed
   form of the reversed polynomial (roots 1/x);
3. with three real roots, the middle one is −d / (a · x_large · x_small) (Vieta);
   with one, it is whichever of the two is the dominant root of its form;
4. every root is polished by Newton's method on the original polynomial.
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
    """Real roots of ``b x² + c x + d`` (b ≠ 0), cancellation-free form; NaN where complex."""
    disc = c * c - 4.0 * b * d
    sq = np.sqrt(np.where(disc >= 0.0, disc, np.nan))
    q = -0.5 * (c + np.where(c >= 0.0, sq, -sq))
    with np.errstate(divide="ignore", invalid="ignore"):
        x1 = q / b
        x2 = np.where(q != 0.0, d / np.where(q != 0.0, q, 1.0), 0.0)
    return x1, np.where(np.isnan(sq), np.nan, x2)


def _dominant_root(a, b, c, d, three):
    """The real root of largest magnitude of ``a x³ + b x² + c x + d`` (a ≠ 0), 1-D arrays.

    ``three`` says whether there are three real roots (trigonometric form) or one
    (Cardano's form); each form is evaluated only where it applies.
    """
    A, B, C = b / a, c / a, d / a
    Qn = (A * A - 3.0 * B) / 9.0
    Rn = (2.0 * A**3 - 9.0 * A * B + 27.0 * C) / 54.0
    out = np.empty_like(A)
    if three.any():
        q, r, shift = Qn[three], Rn[three], A[three] / 3.0
        sqQ = np.sqrt(np.maximum(q, 0.0))
        denom = sqQ**3
        theta = np.arccos(np.clip(np.divide(r, denom, out=np.zeros_like(r), where=denom > 0), -1.0, 1.0))
        # the extreme roots are k = 0 (smallest) and k = 1 (largest); the third lies between
        lowest = -2.0 * sqQ * np.cos(theta / 3.0) - shift
        highest = -2.0 * sqQ * np.cos((theta + 2.0 * np.pi) / 3.0) - shift
        out[three] = np.where(np.abs(highest) >= np.abs(lowest), highest, lowest)
    one = ~three
    if one.any():
        q, r, shift = Qn[one], Rn[one], A[one] / 3.0
        S = -np.where(r >= 0.0, 1.0, -1.0) * np.cbrt(np.abs(r) + np.sqrt(np.maximum(r * r - q**3, 0.0)))
        T = np.divide(q, S, out=np.zeros_like(S), where=S != 0.0)
        out[one] = S + T - shift
    return out


def real_cubic_roots(a, b, c, d, polish: int = 2):
    """All real roots of ``a x³ + b x² + c x + d = 0``, batched.

    Parameters
    ----------
    a, b, c, d : array_like
        Real coefficients, broadcast against each other to a batch shape ``S``.
        ``a`` or ``d`` may be zero (then the cubic degenerates or has the root 0).
    polish : int, optional
        Newton iterations on the unnormalised polynomial after the closed form.

    Returns
    -------
    roots : ndarray, shape ``S + (3,)``
        Real roots in ascending order, padded with NaN where there are fewer than three.
        A double root (discriminant exactly zero after rounding) may be reported once.
    """
    a, b, c, d = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a, b, c, d)))
    shape = a.shape
    a, b, c, d = (v.ravel() for v in (a, b, c, d))
    roots = np.full(a.shape + (3,), np.nan)

    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        # -- proper cubic with d ≠ 0 ------------------------------------------------------
        full = (a != 0.0) & (d != 0.0)
        if full.any():
            fa, fb, fc, fd = a[full], b[full], c[full], d[full]
            scale = np.maximum.reduce([np.abs(fa), np.abs(fb), np.abs(fc), np.abs(fd)])
            na, nb, nc, nd = fa / scale, fb / scale, fc / scale, fd / scale
            disc = (18.0 * na * nb * nc * nd - 4.0 * nb**3 * nd + nb**2 * nc**2 - 4.0 * na * nc**3
                    - 27.0 * na**2 * nd**2)
            three = disc > 0.0
            large = _dominant_root(na, nb, nc, nd, three)
            small = 1.0 / _dominant_root(nd, nc, nb, na, three)
            middle = -nd / (na * large * small)
            # one real root: trust the form in which it is the dominant root
            single = np.where(np.abs(large) ** 3 >= np.abs(nd / na), large, small)
            sub = np.full(fa.shape + (3,), np.nan)
            sub[:, 0] = np.where(three, large, single)
            sub[three, 1] = middle[three]
            sub[three, 2] = small[three]
            roots[full] = sub

        # -- x = 0 is a root (d = 0): the rest solve a x² + b x + c ----------------------
        zero_root = (d == 0.0) & ((a != 0.0) | (b != 0.0) | (c != 0.0))
        roots[zero_root, 0] = 0.0
        quad0 = zero_root & (a != 0.0)
        if quad0.any():
            x1, x2 = _quadratic(a[quad0], b[quad0], c[quad0])
            roots[quad0, 1], roots[quad0, 2] = x1, x2
        lin0 = zero_root & (a == 0.0) & (b != 0.0)
        roots[lin0, 1] = -c[lin0] / b[lin0]

        # -- degenerate leading coefficient (a = 0, d ≠ 0) ---------------------------------
        quad = (a == 0.0) & (d != 0.0) & (b != 0.0)
        if quad.any():
            x1, x2 = _quadratic(b[quad], c[quad], d[quad])
            roots[quad, 0], roots[quad, 1] = x1, x2
        lin = (a == 0.0) & (d != 0.0) & (b == 0.0) & (c != 0.0)
        roots[lin, 0] = -d[lin] / c[lin]

        # -- Newton polishing on the original polynomial ----------------------------------
        coeffs = (a[:, None], b[:, None], c[:, None], d[:, None])
        p = polyval3(coeffs, roots)
        for _ in range(polish):
            dp = polyder3(coeffs, roots)
            candidate = roots - np.divide(p, dp, out=np.zeros_like(p), where=dp != 0.0)
            pc = polyval3(coeffs, candidate)
            better = np.abs(pc) <= np.abs(p)  # False for NaN: keeps the unpolished root
            roots = np.where(better, candidate, roots)
            p = np.where(better, pc, p)

    roots = np.sort(roots, axis=-1)  # NaN sorts last
    return roots.reshape(shape + (3,))
