"""Property tests over the valid parameter space (hypothesis).

For every valid parameter set with damping and a positive excitation, and every
η > 0, each system's harmonic balance gives at least one solution, all with finite
positive R and finite r ≥ 0; System II's roots satisfy eq. (19).
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, SYSTEM_II, TMD
from stabilizer.models.system_ii import coefficients


@st.composite
def damped_params(draw):
    mu = draw(st.one_of(st.just(0.0), st.floats(1e-12, 0.5)))  # physical mass ratios
    alpha = draw(st.floats(-3.0, 5.0))
    if 1 + mu * (1 + alpha) <= 0.05:
        alpha = 0.0
    return Params(eps=draw(st.floats(1e-4, 0.3)), mu=mu, alpha=alpha, kappa0=draw(st.floats(1e-3, 1.0)),
                  kappa=draw(st.floats(1e-4, 2.0)), Q=draw(st.floats(0.05, 5.0)))


etas = st.lists(st.floats(1e-3, 5.0), min_size=1, max_size=20).map(np.array)


@settings(max_examples=300, deadline=None)
@given(p=damped_params(), eta=etas)
def test_linear_systems_finite_positive(p, eta):
    for system in (SYSTEM_I, TMD):
        br = system.harmonic_balance(p, eta)
        assert (br.count == 1).all()
        assert np.all(np.isfinite(br.R)) and np.all(br.R > 0)
        assert np.all(np.isfinite(br.r)) and np.all(br.r >= 0)


@settings(max_examples=300, deadline=None)
@given(p=damped_params(), eta=etas)
def test_system_ii_finite_positive_roots_of_eq19(p, eta):
    br = SYSTEM_II.harmonic_balance(p, eta)
    assert np.all(br.count >= 1) and set(np.unique(br.count)) <= {1, 2, 3}
    ok = ~np.isnan(br.R)
    assert np.all(np.isfinite(br.R[ok])) and np.all(br.R[ok] > 0)
    assert np.all(np.isfinite(br.r[ok])) and np.all(br.r[ok] >= 0)
    # each root satisfies eq. (19): residual small against the size of its terms
    c3, c2, c1, c0 = (v[:, None] for v in coefficients(p, eta).cubic)
    x = br.R**2
    terms = np.abs(np.stack([c3 * x**3, c2 * x**2, c1 * x, np.broadcast_to(c0, x.shape)]))
    residual = np.abs(((c3 * x + c2) * x + c1) * x + c0)
    assert np.all(residual[ok] <= 1e-9 * terms.max(axis=0)[ok])
