"""The n-state linear core (:mod:`stabilizer.models.statespace`) against the two-degree-of-freedom
closed forms of :mod:`stabilizer.models.linear`: two independent routes to the same quantities.

The general routes (LU at each frequency, eigenvalues, the Lyapunov equation, the Schur complement,
a symbolic linear solve) take any size; applied to the built-in 2-DOF models' own matrices they
must give what Cramer's rule, Routh–Hurwitz and the quartic's mean-square integral give.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from stabilizer.models import statespace
from stabilizer.models.linear import LinearModel
from stabilizer.models.ship import SHIP_I
from stabilizer.models.system_i import SYSTEM_I
from stabilizer.models.tmd import TMD

CASES = [
    (SYSTEM_I, dict(eps=0.01, mu=0.05, alpha=0.5, kappa0=0.02, kappa=0.1, Q=0.95)),
    (TMD, dict(eps=0.02, mu=0.03, alpha=-0.3, kappa0=0.0, kappa=0.08, Q=1.02)),
    (SHIP_I, dict(eps=0.01, mu=0.02, alpha=0.8, kappa0=0.05, kappa=0.2, Q=0.97, inertia_ratio=30.0)),
]
ETA = np.linspace(0.5, 1.6, 111)
# Tolerances: the two routes are exact for the same equations and differ by rounding only. LU with pivoting
# and Cramer's rule each lose a few digits near the resonances (condition numbers up to ~1e3 here), so 1e-12
# of the largest value (phasors, absolute) and 1e-11 relative (squared magnitudes, the Lyapunov H2) hold on any
# CPU with margin; the GM loss is one division each way (1e-14).


@pytest.mark.parametrize("model, values", CASES, ids=lambda c: getattr(c, "name", ""))
def test_general_routes_reproduce_the_closed_forms(model, values):
    p = model.params(**values)
    mats = model.matrices(p)
    phi, w = model.phasors(p, ETA)
    Q = statespace.phasors(mats, p.eps, ETA)
    scale = np.max(np.abs(phi))
    np.testing.assert_allclose(Q[0], phi, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(Q[1], w, rtol=0, atol=1e-12 * np.max(np.abs(w)))
    A2, r2 = statespace.response_squared(mats, ETA)
    cA2, cr2 = model.response_squared(p, ETA)
    np.testing.assert_allclose(A2, cA2, rtol=1e-11)
    np.testing.assert_allclose(r2[0], cr2, rtol=1e-11)
    if p.kappa0 > 0:  # the white-noise variance exists only with roll damping
        assert statespace.h2(mats) == pytest.approx(float(model.h2(p)), rel=1e-10)
    assert statespace.stable(mats) == model.stable(p)
    assert float(statespace.gm_loss(mats)) == pytest.approx(float(model.gm_loss(p)), rel=1e-14, abs=1e-300)
    A, B, C, D = statespace.state_space(mats)
    A0, B0, C0, D0 = model.state_space(p)
    np.testing.assert_allclose(A, A0, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(B, B0, rtol=1e-13, atol=1e-15)
    np.testing.assert_array_equal(C, C0)
    assert D.shape == D0.shape == (2, 1) and not D.any()


@pytest.mark.parametrize("model, values", CASES, ids=lambda c: getattr(c, "name", ""))
def test_symbolic_solve_matches_the_closed_form_expressions(model, values):
    """The NLP's expressions: CasADi's symbolic solve of the real form against the closed form's
    plain-arithmetic Cramer expressions, evaluated at the same parameters (the NLP's route)."""
    p = model.params(**values)
    e = ca.SX.sym("e", 5)
    pts = np.array([0.7, 0.9, 1.0, 1.1, 1.4])
    A2, r2 = statespace.response_squared(model.matrices(p), e)
    f = ca.Function("f", [e], [A2, r2[0]])
    sA2, sr2 = (np.asarray(v).ravel() for v in f(pts))
    cA2, cr2 = model.response_squared(p, pts)
    np.testing.assert_allclose(sA2, cA2, rtol=1e-11)
    np.testing.assert_allclose(sr2, cr2, rtol=1e-11)


@pytest.mark.parametrize("model, values", CASES, ids=lambda c: getattr(c, "name", ""))
def test_general_accelerations_are_the_linear_equations(model, values):
    p = model.params(**values)
    rng = np.random.default_rng(7)
    q, dq = rng.normal(size=(2, 2, 9))
    force = rng.normal(size=9)
    mats = model.matrices(p)
    got = statespace.accelerations(mats, tuple(q), tuple(dq), force)
    M, C, K, b = (np.array(m, dtype=float) for m in mats)
    want = np.linalg.solve(M, b[:, None] * force - C @ dq - K @ q)
    np.testing.assert_allclose(np.array(got), want, rtol=1e-12, atol=1e-14)
    if type(model).accelerations is LinearModel.accelerations:  # System I's are its full nonlinear equations
        np.testing.assert_allclose(np.array(got), np.array(model.accelerations(q[0], q[1], dq[0], dq[1], p, force)),
                                   rtol=1e-12, atol=1e-14)


def test_singular_system_is_unbounded_not_nan():
    """Undamped resonances of a 3-DOF system (η = 1 and 2): the singular matrix gives inf, as the closed
    forms' zero determinant does; away from them the response is finite."""
    M = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    C = ((0.0,) * 3,) * 3
    K = ((1.0, 0.0, 0.0), (0.0, 4.0, 0.0), (0.0, 0.0, 9.0))
    Q = statespace.phasors((M, C, K, (1.0, 0.0, 0.0)), 0.1, np.array([1.0, 2.0, 0.5]))
    assert np.all(np.isinf(Q[:, :2])) and np.all(np.isfinite(Q[:, 2]))
    assert Q[0, 2] == pytest.approx(0.1 / 0.75)
    assert statespace.h2((M, C, K, (1.0, 0.0, 0.0))) == float("inf")
    assert not statespace.stable((M, C, K, (1.0, 0.0, 0.0)))


def test_inconsistent_sizes_are_refused():
    with pytest.raises(ValueError, match="n × n"):
        statespace.numeric((((1.0, 0.0), (0.0, 1.0)), ((0.0, 0.0), (0.0, 0.0)), ((1.0, 0.0), (0.0, 1.0)),
                            (1.0, 0.0, 0.0)))
