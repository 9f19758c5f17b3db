"""Unit tests of the tuning NLP: derivatives, the largest-root formulation, caching."""

import numpy as np
import pytest

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_II
from stabilizer.models.system_ii import coefficients
from stabilizer.analysis.tuning.nlp import Condition, get_nlp

CONDITIONS = [Condition(fixed=dict(eps=0.02, mu=0.01, kappa0=0.05), stroke=2.0),
              Condition(fixed=dict(eps=0.03, mu=0.012, kappa0=0.04), scale={"Q": 1.05, "kappa": 0.9, "alpha": 1.1},
                        offset={"alpha": 0.1}, stroke=1.5)]


def random_point(nlp, rng, n, k):
    z = np.array([nlp.model.nominal["Q"] + rng.uniform(-0.2, 0.2), rng.uniform(0.05, 0.5), rng.uniform(0.5, 2.0)])
    ranges = {"eta_p": (0.9, 1.1), "x": (0.01, 0.2), "y": (0.0, 0.1)}  # peak points, System II's roots and slacks
    blocks = {b.key: rng.uniform(*ranges[b.name], size=b.size) for b in nlp.blocks}
    x = nlp.pack_x(z, 0.5, blocks)
    eta = np.sort(rng.uniform(0.8, 1.2, size=(n, k)), axis=0)
    weight = np.full((n, k), 1.0 / n)
    return x, nlp.pack_parameters(CONDITIONS[:k], eta, weight, 0.3)


@pytest.mark.parametrize("system, objective, stroke, peaks", [
    ("I", "minimax", True, 2), ("tmd", "minimax", False, 1), ("I", "mean", True, 0), ("I", "h2", False, 0),
    ("II", "minimax", True, 2), ("II", "mean", False, 0), ("tmd", "harmonic", True, 0),
])
@pytest.mark.parametrize("k", [1, 2])
def test_constraint_jacobian_matches_finite_differences(system, objective, stroke, peaks, k):
    """CasADi's exact Jacobian of every constraint vs central differences (OpenMDAO-style
    check_partials): agreement to 1e-6 of the entry size, the FD truncation level."""
    n = 1 if objective == "harmonic" else 5
    nlp = get_nlp(system, objective, n, k, stroke, peaks)
    rng = np.random.default_rng(hash((system, objective, k)) % 2**32)
    x, p = random_point(nlp, rng, n, k)
    J = np.asarray(nlp.jac_fun(x, p).full())
    h = 1e-6
    fd = np.column_stack([(np.asarray(nlp.g_fun(x + h * e, p)).ravel() - np.asarray(nlp.g_fun(x - h * e, p)).ravel())
                          / (2 * h) for e in np.eye(x.size)])
    scale = np.maximum(np.abs(fd), 1.0)
    assert np.all(np.abs(J - fd) <= 1e-6 * scale), np.max(np.abs(J - fd) / scale)


def test_problem_is_built_once_and_re_solved_with_new_parameters():
    a = get_nlp("I", "minimax", 16, 1, False, 0)
    b = get_nlp("I", "minimax", 16, 1, False, 0)
    assert a is b  # cached: a study re-solves without rebuilding
    eta = np.linspace(0.8, 1.2, 16)
    results = []
    for eps in (0.01, 0.02):
        p = a.pack_parameters([Condition(fixed=dict(eps=eps, mu=0.01, kappa0=0.05))], eta, np.zeros(16), eps / 0.05)
        x0 = a.pack_x([1.0, 0.1, 1.0], 1.0)
        x0[3] = a.epigraph_level(x0, p)
        x, stats = a.solve(x0, p, [0.5, 1e-3, 1.0], [1.5, 2.0, 1.0])
        assert stats["return_status"] == "Solve_Succeeded"
        results.append(x[:2])
    # the optimum of a linear model is independent of ε (the objective scales with it)
    np.testing.assert_allclose(results[0], results[1], rtol=1e-6)


def test_only_the_largest_root_is_feasible():
    """System II (eq. 19): with three roots, the conditions of the NLP admit only the
    largest — P(x) = 0, P'(x) ≥ 0, y² ≤ 4c3P'(x), 3c3x + c2 + y ≥ 0 for some y ≥ 0."""
    p = Params(eps=0.005, mu=0.01, alpha=2.0, kappa0=0.01, kappa=0.01, Q=2.0)
    eta = 0.98
    br = SYSTEM_II.harmonic_balance(p, [eta])
    assert br.count[0] == 3
    c3, c2, c1, _ = (float(v[0]) for v in coefficients(p, [eta]).cubic)
    feasible = []
    for x in br.R[0] ** 2:
        dP = (3 * c3 * x + 2 * c2) * x + c1
        b = 3 * c3 * x + c2
        # best possible slack: y = 2 sqrt(c3 P') (the largest the quadratic constraint allows)
        y = 2 * np.sqrt(max(c3 * dP, 0.0))
        feasible.append(dP >= 0 and b + y >= -1e-12)
    assert feasible == [False, False, True]


def test_unknown_objective_and_h2_for_system_ii_are_refused():
    with pytest.raises(ValueError, match="valid are minimax, mean, harmonic, h2"):
        get_nlp("I", "peak", 4)
    with pytest.raises(ValueError, match="linear model"):
        get_nlp("II", "h2", 1)
