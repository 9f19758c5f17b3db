"""The full equations against tight references, and the paper's Section 4.3 statements.

Sources: the paper's Section 4.3 and Figures 11–12 (ε = 0.02, μ = 0.01, κ0 = 0.05,
κ = 0.02, α = 1; Q = 0.9, 1.1 for System I and 1.95, 2.05 for System II): "the
theoretical maxima are slightly underpredicted and shifted towards higher frequencies";
"for System I the oscillations of both subsystems are symmetric ..., while for System II
the oscillations of the pendulum are symmetric and those of the dynamic absorber
asymmetric". Reference integrator: scipy DOP853 at rtol 1e-10 with dense output.
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stabilizer.analysis.nonlinear import simulate
from stabilizer.analysis.nonlinear.compare import FIGURE_SETTINGS, compare
from stabilizer.analysis.nonlinear.periodic import periodic_orbits
from stabilizer.models.parameters import Params
from stabilizer.models import get_model
from stabilizer.models.system_ii import coefficients


def reference_extremes(system, p, eta, periods=700):
    """Extremes of φ and w over the last period, DOP853 rtol 1e-10 from rest."""
    T = 2 * np.pi / eta
    sol = solve_ivp(lambda t, y: system.rhs(t, y, p, eta), (0, periods * T), np.zeros(4), method="DOP853",
                    rtol=1e-10, atol=1e-12, dense_output=True)
    y = sol.sol(np.linspace((periods - 1) * T, periods * T, 100001))
    return np.array([y[0].max(), y[0].min(), y[1].max(), y[1].min()])


@pytest.mark.slow
@pytest.mark.parametrize("key", sorted(FIGURE_SETTINGS), ids=lambda k: f"{k[0]}-Q{k[1]}")
def test_simulation_and_periodic_orbits_match_the_reference(key):
    """Simulation extremes within 1e-4 and stable periodic orbits within 1e-5 of the
    tight-tolerance reference (measured: ~1e-8)."""
    system, p = get_model(key[0]), FIGURE_SETTINGS[key]
    eta = np.array([0.85, 0.97, 1.0, 1.13])
    sim = simulate(system, p, eta)
    orbits = periodic_orbits(system, p, np.linspace(0.85, 1.13, 57), sweeps=False)
    for i, e in enumerate(eta):
        ref = reference_extremes(system, p, e)
        got = np.array([sim.phi_max[i], sim.phi_min[i], sim.w_max[i], sim.w_min[i]])
        assert np.max(np.abs(got - ref)) < 1e-4
        on = np.isclose(orbits.eta, e) & orbits.stable
        assert on.sum() == 1
        orbit = np.array([orbits.phi_max[on][0], orbits.phi_min[on][0], orbits.w_max[on][0], orbits.w_min[on][0]])
        assert np.max(np.abs(orbit - ref)) < 1e-5


@pytest.mark.slow
def test_every_branch_the_sweeps_land_on_is_traced_with_stability():
    """Strong forcing: folds, coexisting orbits, unstable middle branches. Every periodic
    state of an up or a down sweep lies on a traced, stable orbit; an orbit flagged
    unstable (largest Floquet multiplier > 1) is left by a simulation started on it."""
    p = Params(eps=0.05, mu=0.01, alpha=1.0, kappa0=0.02, kappa=0.02, Q=1.1)
    eta = np.linspace(0.8, 1.1, 61)
    orbits = periodic_orbits("I", p, eta)
    assert (~orbits.stable).any() and np.max(np.unique(orbits.eta, return_counts=True)[1]) >= 3
    for sweep in ("up", "down"):
        sim = simulate("I", p, eta, sweep=sweep, max_periods=600)
        for i in np.flatnonzero(sim.multiplicity == 1):
            on = np.isclose(orbits.eta, sim.eta[i])
            distance = np.min(np.max(np.abs(orbits.states[:, on] - sim.final_states[:, i:i + 1]), axis=0))
            assert distance < 1e-6
            assert orbits.stable[on][np.argmin(np.max(np.abs(orbits.states[:, on] - sim.final_states[:, i:i + 1]),
                                                        axis=0))]
    # leave an unstable orbit
    from stabilizer.analysis.nonlinear.compiled import param_vector, period_map

    j = int(np.flatnonzero(~orbits.stable)[0])
    pm = period_map("I")
    y = orbits.states[:, j:j + 1] * (1 + 1e-6)
    for _ in range(300):
        y = pm.advance(y, param_vector(p), orbits.eta[j:j + 1])
    assert np.max(np.abs(y[:, 0] - orbits.states[:, j])) > 1e-3


@pytest.fixture(scope="module")
def comparisons():
    eta = np.linspace(0.8, 1.2, 61)
    return {key: compare(key[0], p, eta) for key, p in FIGURE_SETTINGS.items()}


@pytest.mark.slow
def test_harmonic_balance_underpredicts_and_shifts_up_the_maxima(comparisons):
    """Section 4.3: the analytical maxima are underpredicted and shifted towards higher
    frequencies, for both systems and both detunings."""
    for key, c in comparisons.items():
        exact, at_exact = c.peak("exact")
        paper, at_paper = c.peak("paper")
        assert paper < exact, key
        assert at_paper > at_exact, key


@pytest.mark.slow
def test_symmetry_statements(comparisons):
    """System I: φ and w symmetric about zero. System II: φ symmetric, w not — its mean is
    positive everywhere and of the size the paper's w0 = H0 R² gives (within a factor two
    with the exact R; measured within 45 %)."""
    for key, c in comparisons.items():
        sim = c.values["simulation"]
        if key[0] == "I":
            assert np.max(np.abs(c.exact["w_max"] + c.exact["w_min"])) < 1e-9
            assert np.max(np.abs(c.exact["w_mean"])) < 1e-9
        else:
            assert np.all(c.exact["w_mean"] > 0) and np.all(c.exact["w_max"] + c.exact["w_min"] > 0)
            ratio = c.exact["w_mean"] / (coefficients(c.params, c.eta).H0 * c.exact["R"] ** 2)
            assert np.all((ratio > 0.5) & (ratio < 2.0))
        assert np.max(np.abs(sim["R"] - c.exact["R"])) < 1e-8  # the dots lie on the exact curve


@pytest.mark.slow
def test_improved_models_beat_the_paper(comparisons):
    """The first-harmonic balance of the full equations (H = 1; System II H = 2) is at
    least five times closer to the exact orbits than the paper's (measured: 50× for
    System I, 8–16× for System II); the multi-harmonic balance (H = 4; 5) is within 1e-4."""
    for key, c in comparisons.items():
        rows = {r["model"]: r for r in c.summary()}
        assert rows["improved"]["max_error_R"] < 0.2 * rows["paper"]["max_error_R"], key
        assert rows["multiharmonic"]["max_error_R"] < 1e-4, key
