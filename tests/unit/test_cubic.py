"""Unit tests of the vectorised cubic solver, against numpy's companion-matrix roots."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stabilizer.models.cubic import polyval3, real_cubic_roots


def reference_real_roots(a, b, c, d):
    """Real roots by numpy.roots (eigenvalues of the companion matrix), sorted."""
    r = np.roots([a, b, c, d])
    real = np.sort(r[np.abs(r.imag) <= 1e-7 * np.maximum(1.0, np.abs(r))].real)
    return real


coef = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False).filter(lambda v: abs(v) > 1e-3)


@settings(max_examples=300, deadline=None)
@given(a=coef, b=coef, c=coef, d=coef)
def test_roots_match_companion_matrix(a, b, c, d):
    got = real_cubic_roots(a, b, c, d)
    got = got[~np.isnan(got)]
    want = reference_real_roots(a, b, c, d)
    # near a double root either route may see 1 or 3 real roots; compare only the clear cases
    disc = 18 * a * b * c * d - 4 * b**3 * d + b**2 * c**2 - 4 * a * c**3 - 27 * a**2 * d**2
    scale = max(abs(b * c) ** 2, abs(a * d) ** 2, abs(b**3 * d), abs(a * c**3), 1e-300)
    if abs(disc) < 1e-6 * scale:
        return
    assert got.size == want.size
    np.testing.assert_allclose(got, want, rtol=1e-7, atol=1e-9 * max(1.0, np.abs(want).max()))
    # each root is a root: residual at rounding level of the largest term
    terms = np.abs([a * got**3, b * got**2, c * got, np.full_like(got, d)]).max(axis=0)
    assert np.all(np.abs(polyval3((a, b, c, d), got)) <= 1e-9 * np.maximum(terms, 1e-300))


def test_batched_shape_and_padding():
    # (x-1)(x-2)(x-3) and x³ + x + 1 (one real root) in one batch
    roots = real_cubic_roots([1.0, 1.0], [-6.0, 0.0], [11.0, 1.0], [-6.0, 1.0])
    assert roots.shape == (2, 3)
    np.testing.assert_allclose(roots[0], [1, 2, 3], rtol=1e-14)
    assert np.isnan(roots[1, 1:]).all()
    np.testing.assert_allclose(polyval3((1, 0, 1, 1), roots[1, 0]), 0, atol=1e-15)


def test_degenerate_leading_coefficients():
    roots = real_cubic_roots([0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [-3.0, 2.0, 0.0], [2.0, -4.0, 1.0])
    np.testing.assert_allclose(roots[0, :2], [1, 2], rtol=1e-14)  # x² − 3x + 2
    np.testing.assert_allclose(roots[1, 0], 2.0, rtol=1e-14)  # 2x − 4
    assert np.isnan(roots[2]).all()  # x² + 1: no real roots


@pytest.mark.parametrize("small", [1e-6, 1e-10, 1e-14])
def test_widely_separated_roots_are_all_accurate(small):
    """Roots 1e-? , 1, 1e?: the closed form alone loses the small one; polishing restores it."""
    r = np.array([small, 1.0, 1.0 / small])
    a, b, c, d = 1.0, -r.sum(), r[0] * r[1] + r[0] * r[2] + r[1] * r[2], -r.prod()
    got = real_cubic_roots(a, b, c, d)
    np.testing.assert_allclose(got, r, rtol=1e-9)
