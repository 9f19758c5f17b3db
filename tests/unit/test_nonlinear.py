"""Unit tests of the compiled period map, the simulation driver and the continuation."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stabilizer.analysis.nonlinear import simulate
from stabilizer.analysis.nonlinear.compiled import PeriodMap, param_vector, period_map
from stabilizer.analysis.nonlinear.simulate import _classify
from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, SYSTEM_II, TMD

FIG = Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=1.1)


@pytest.mark.parametrize("system", [SYSTEM_I, SYSTEM_II, TMD], ids=["I", "II", "tmd"])
def test_period_map_matches_dop853(system):
    """One period of the compiled fixed-step DOP853 against scipy's adaptive DOP853 at
    rtol 1e-12, from random states including large angles: agreement to 1e-7 (the fixed
    step's truncation error at these amplitudes)."""
    p = FIG.replace(Q=2.05) if system is SYSTEM_II else FIG
    pm = period_map(system)
    rng = np.random.default_rng(1)
    y0 = rng.uniform(-0.6, 0.6, size=(4, 5))
    eta = rng.uniform(0.8, 1.2, size=5)
    got = pm.advance(y0, param_vector(p), eta)
    for j in range(5):
        T = 2 * np.pi / eta[j]
        ref = solve_ivp(lambda t, y: system.rhs(t, y, p, eta[j]), (0, T), y0[:, j], method="DOP853",
                        rtol=1e-12, atol=1e-14).y[:, -1]
        np.testing.assert_allclose(got[:, j], ref, rtol=0, atol=1e-7)


def test_flow_jacobian_matches_finite_differences():
    pm = period_map("II")
    p = param_vector(FIG.replace(Q=2.05))
    y0 = np.array([[0.1], [0.02], [0.0], [0.05]])
    eta = np.array([0.97])
    _, J = pm.run_flow(y0, p, eta)
    h = 1e-6
    fd = np.zeros((4, 5))
    for j in range(5):
        e = np.zeros((5, 1))
        e[j] = h
        plus = pm.advance(y0 + e[:4], p, eta + e[4])
        minus = pm.advance(y0 - e[:4], p, eta - e[4])
        fd[:, j] = (plus - minus)[:, 0] / (2 * h)
    np.testing.assert_allclose(J[0], fd, rtol=1e-6, atol=1e-8)


def test_compiled_functions_are_cached_on_disk(tmp_path, monkeypatch):
    monkeypatch.setenv("STABILIZER_CACHE", str(tmp_path))
    PeriodMap(TMD, steps=8)
    libraries = sorted(p.name for p in tmp_path.glob("*.so"))
    assert len(libraries) == 2 and all("systmd_n8_" in name for name in libraries)
    stamp = [p.stat().st_mtime_ns for p in sorted(tmp_path.glob("*.so"))]
    PeriodMap(TMD, steps=8)  # loads, does not recompile
    assert [p.stat().st_mtime_ns for p in sorted(tmp_path.glob("*.so"))] == stamp


def test_simulation_settles_by_the_criterion_and_shooting_agrees():
    eta = np.linspace(0.9, 1.1, 9)
    fast = simulate("I", FIG, eta)
    slow = simulate("I", FIG, eta, shoot=False)
    assert fast.periodic.all() and (fast.multiplicity == 1).all()
    assert fast.periods.max() < slow.periods.min()  # shooting skips the transient
    assert slow.periods.max() < 3000  # the stroboscopic criterion, not an end time, stopped it
    np.testing.assert_allclose(fast.phi_max, slow.phi_max, atol=1e-8)
    np.testing.assert_allclose(fast.w_min, slow.w_min, atol=1e-8)


def test_non_periodic_response_is_flagged():
    """At a Hopf-unstable frequency (slow flow, docs/theory.md §4) the full System II
    response never settles: flagged not periodic, with a large Poincaré spread."""
    p = Params(eps=0.005, mu=0.01, alpha=2.0, kappa0=0.01, kappa=0.01, Q=2.0)
    r = simulate("II", p, [1.0], max_periods=400)
    assert not r.periodic[0] and r.multiplicity[0] == 0
    assert r.spread[0] > 0.02 and r.status == "not periodic"


def test_classify_subharmonic_from_poincare_samples():
    a, b = np.array([0.1, 0, 0, 0.3]), np.array([-0.2, 0.05, 0.1, 0])
    assert _classify([a, b] * 10, 1e-9)[0] == 2
    rng = np.random.default_rng(0)
    assert _classify([rng.normal(size=4) for _ in range(40)], 1e-9)[0] == 0


def test_sweeps_show_hysteresis():
    """Strong forcing bends System I's resonance (the soft pendulum): sweeping up and down
    land on different responses over a band of frequencies, and agree outside it."""
    p = Params(eps=0.05, mu=0.01, alpha=1.0, kappa0=0.02, kappa=0.02, Q=1.1)
    eta = np.linspace(0.8, 0.95, 31)
    up = simulate("I", p, eta, sweep="up", max_periods=800)
    down = simulate("I", p, eta, sweep="down", max_periods=800)
    both = up.periodic & down.periodic
    differ = both & (np.abs(up.phi_max - down.phi_max) > 0.05)
    assert differ.any()
    assert np.allclose(up.phi_max[both & ~differ], down.phi_max[both & ~differ], atol=1e-6)


def test_bad_requests():
    with pytest.raises(ValueError, match="unknown sweep"):
        simulate("I", FIG, [1.0], sweep="sideways")
    with pytest.raises(ValueError, match="> 0"):
        simulate("I", FIG, [0.0])
