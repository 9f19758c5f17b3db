"""Bernstein positivity proofs (System II's certificate): float and exact, on an interval and on a
box; checked against polynomials whose minima are known in closed form."""

from fractions import Fraction

import numpy as np
from numpy.polynomial import polynomial as P

from stabilizer.models.certificate import exact, positive_on, positive_on_box


def square_plus(c, root=0.3):
    """(u − root)² + c: minimum c at u = root."""
    return P.polyadd(P.polymul([-root, 1.0], [-root, 1.0]), [c])


def exact_square_plus(c, root=Fraction(3, 10)):
    """(u − root)² + c with Fraction coefficients (no rounding anywhere)."""
    return np.array([root * root + c, -2 * root, Fraction(1)], dtype=object)


def test_interval_small_positive_minimum_needs_exact_arithmetic():
    """(u − 0.3)² + 1e-18 on [0, 1]: floats cannot prove a minimum below their rounding margin,
    exact arithmetic can; a negative minimum is never proven, in either."""
    assert not positive_on(square_plus(1e-18), 0.0, 1.0)
    assert positive_on(exact_square_plus(Fraction(1, 10**18)), 0.0, 1.0, max_depth=80)
    assert positive_on(square_plus(1e-3), 0.0, 1.0)
    assert not positive_on(square_plus(-1e-3), 0.0, 1.0)
    assert not positive_on(exact_square_plus(Fraction(-1, 10**18)), 0.0, 1.0, max_depth=80)


def test_exact_turns_floats_into_their_exact_binary_values():
    (x,) = exact([0.1])
    assert isinstance(x, Fraction) and x == Fraction(0.1) and x != Fraction(1, 10)


def box_rows(c):
    """F(t, u) = (t − ½)²·… written in the cubic Bernstein basis in t, with u-dependent rows:
    F = (u − 0.3)² + (t − 0.5)² + c (minimum c at t = ½, u = 0.3)."""
    # (t − ½)² = t² − t + ¼ in the cubic Bernstein basis: coefficients (¼, −1/12, −1/12, ¼)
    return [square_plus(c + q) for q in (0.25, -1.0 / 12.0, -1.0 / 12.0, 0.25)]


def test_box_proves_a_positive_minimum_inside_and_refuses_a_negative_one():
    """On [0, 1] × [0, 1] the tensor Bernstein test proves F > 0 for c = 1e-3 in floats and for
    c = 1e-16 only exactly, and never for c < 0; the corners are F's values."""
    assert positive_on_box(box_rows(1e-3), 0.0, 1.0)
    assert not positive_on_box(box_rows(1e-16), 0.0, 1.0)
    quarter, twelfth = Fraction(1, 4), Fraction(-1, 12)
    for c, proven in ((Fraction(1, 10**16), True), (Fraction(-1, 10**12), False)):
        rows = [exact_square_plus(c + q) for q in (quarter, twelfth, twelfth, quarter)]
        assert positive_on_box(rows, 0.0, 1.0, max_cells=20000) is proven
    assert not positive_on_box(box_rows(-1e-3), 0.0, 1.0)
    # sampled check of the construction itself
    t, u = np.meshgrid(np.linspace(0, 1, 101), np.linspace(0, 1, 101))
    B = [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t**2 * (1 - t), t**3]
    F = sum(b * P.polyval(u, r) for b, r in zip(B, box_rows(0.0)))
    assert np.allclose(F, (u - 0.3) ** 2 + (t - 0.5) ** 2, atol=1e-12)
