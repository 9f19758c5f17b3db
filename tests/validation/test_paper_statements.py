"""The paper's statements about Systems I and II, checked on the harmonic balance.

Source: the paper, Sections 2 and 4; Figures 3–10 (ε = 0.02, μ = 0.01, κ0 = 0.05,
κ = 0.02 unless stated).
"""

import numpy as np
import pytest
from scipy.signal import find_peaks

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, SYSTEM_II, TMD
from stabilizer.models.system_ii import coefficients

from ..helpers import PAPER, assert_close, bare_pendulum

ETA = np.linspace(0.5, 1.5, 20001)


def peaks(R):
    idx, _ = find_peaks(R)
    return ETA[idx], R[idx]


def test_figure3_alpha_zero_leaves_R_practically_unchanged_near_resonance():
    """Figure 3 (Q = 1): "for α = 0 ... the absorber practically does not influence its
    vibration amplitude". With α = 0, q² = 1 and f = 1 − η² vanishes at η = 1; within
    ±5 % of resonance R differs from the bare pendulum by under 1 %."""
    p = Params(**PAPER, alpha=0.0, Q=1.0)
    near = np.abs(ETA - 1.0) <= 0.05
    R = SYSTEM_I.harmonic_balance(p, ETA[near]).R[:, 0]
    assert_close(R, bare_pendulum(p.eps, p.kappa0, ETA[near]), rtol=0.01, what="α = 0 vs bare pendulum")
    # whereas α = 1 removes most of the resonant response
    R1 = SYSTEM_I.harmonic_balance(p.replace(alpha=1.0), [1.0]).R[0, 0]
    assert R1 < 0.2 * bare_pendulum(p.eps, p.kappa0, 1.0)


def test_figure3_double_peak_widens_with_alpha():
    """Figure 3: for α ≠ 0 R(η) has two peaks, and "the distance between peaks grows by
    increasing the absolute value of α"; similar for α < 0."""
    spacing = {}
    for alpha in (-2.0, -0.5, 1.0, 2.0, 3.0):
        eta_pk, _ = peaks(SYSTEM_I.harmonic_balance(Params(**PAPER, alpha=alpha, Q=1.0), ETA).R[:, 0])
        assert eta_pk.size == 2, f"α = {alpha}: {eta_pk.size} peaks"
        spacing[alpha] = eta_pk[1] - eta_pk[0]
    assert spacing[1.0] < spacing[2.0] < spacing[3.0]
    assert spacing[-0.5] < spacing[-2.0]


def test_figure4_small_absorber_damping_best_exactly_at_resonance():
    """Figure 4 (α = 2): "when η is very close to 1, the smaller the value of κ, the
    better the quenching efficiency"; over a wider band some damping is favourable."""
    base = Params(**PAPER, alpha=2.0, Q=1.0)
    R_at_1 = [SYSTEM_I.harmonic_balance(base.replace(kappa=k), [1.0]).R[0, 0] for k in (0.02, 0.10, 0.20)]
    assert R_at_1[0] < R_at_1[1] < R_at_1[2]
    band_peak = [SYSTEM_I.harmonic_balance(base.replace(kappa=k), ETA).R[:, 0].max() for k in (0.02, 0.10, 0.20)]
    assert band_peak[1] < band_peak[0]


@pytest.mark.parametrize("Q", [0.9, 1.1])
def test_figures5_6_detuned_absorber_quenches_at_eta_equal_Q(Q):
    """Figures 5 and 6: "At η = Q the amplitude R is substantially reduced but the
    quenching effect at resonance is not significant"."""
    p = Params(**PAPER, alpha=2.0, Q=Q)
    at_Q = SYSTEM_I.harmonic_balance(p, [Q]).R[0, 0]
    bare_at_Q = bare_pendulum(p.eps, p.kappa0, Q)
    assert at_Q < 0.2 * bare_at_Q
    # at the pendulum's resonance the detuned absorber leaves most of the response
    peak = SYSTEM_I.harmonic_balance(p, ETA).R[:, 0].max()
    assert peak > 0.5 * bare_pendulum(p.eps, p.kappa0, 1.0)


def test_eq10_corrected_and_eq11_limit():
    """Eq. (10) corrected, R = ε/(κ0 + μ̄f²/κ) at Q = η = 1, and its limit eq. (11):
    R → 0 as κ → 0 (the absorber tuned to the excitation cancels the roll)."""
    for kappa in (0.2, 0.02, 2e-3, 2e-4, 2e-6):
        p = Params(**{**PAPER, "kappa": kappa}, alpha=2.0, Q=1.0)
        R = SYSTEM_I.harmonic_balance(p, [1.0]).R[0, 0]
        f = p.f(1.0)
        assert_close(R, p.eps / (p.kappa0 + p.mu_bar * f**2 / kappa), rtol=1e-12, what=f"eq. (10), κ = {kappa}")
    assert R < 1e-5 * p.eps / p.kappa0


def test_eq21_limit_system_ii():
    """Eq. (21): at Q = 2η = 2, R → 0 as κ → 0. From eq. (19) the rate is R ∝ κ^(1/3)."""
    Rs = []
    kappas = np.array([2e-3, 2e-4, 2e-5, 2e-6])
    for kappa in kappas:
        p = Params(**{**PAPER, "kappa": kappa}, alpha=1.0, Q=2.0)
        br = SYSTEM_II.harmonic_balance(p, [1.0])
        assert br.count[0] == 1
        Rs.append(br.R[0, 0])
    Rs = np.array(Rs)
    assert np.all(np.diff(Rs) < 0) and Rs[-1] < 0.04 * p.eps / p.kappa0
    slope = np.polyfit(np.log(kappas), np.log(Rs), 1)[0]
    assert slope == pytest.approx(1 / 3, abs=0.02)


def first_order_coupling(system, p, eta):
    """Size of the O(μ) term relative to the bare pendulum: |μ̄ f²/(d z0)| for the linear
    models (eq. 8 expanded in μ̄), |μ̄ s x_b / z0| for System II (eq. 19, x_b = bare R²)."""
    z0 = np.abs(1 - eta**2 + 1j * p.kappa0 * eta)
    if system is SYSTEM_II:
        c = coefficients(p, eta)
        return p.mu_bar * np.abs(c.s) * (p.eps / z0) ** 2 / z0
    f = system.coupling(p, eta)
    d = np.abs(p.Q**2 - eta**2 + 1j * p.kappa * eta)
    return p.mu_bar * f**2 / (d * z0)


@pytest.mark.parametrize("system", [SYSTEM_I, SYSTEM_II, TMD], ids=["I", "II", "tmd"])
def test_mass_ratio_to_zero_gives_bare_pendulum(system):
    """μ → 0: R(η) → ε/sqrt((1 − η²)² + κ0²η²) for every system (eqs. 8, 19); the
    difference is bounded by twice the first-order coupling term, and vanishes at μ = 0."""
    eta = np.linspace(0.2, 2.5, 231)
    bare = bare_pendulum(PAPER["eps"], PAPER["kappa0"], eta)
    for mu in (1e-3, 1e-5, 1e-7):
        p = Params(**{**PAPER, "mu": mu}, alpha=1.0, Q=2.0 if system is SYSTEM_II else 1.0)
        R = system.harmonic_balance(p, eta).R[:, 0]
        bound = 2 * first_order_coupling(system, p, eta)
        small = bound < 0.1  # where the expansion in μ is meaningful
        assert small.sum() > 0.9 * eta.size if mu < 1e-4 else small.any()
        assert np.all(np.abs(R[small] / bare[small] - 1) <= bound[small] + 1e-12), f"μ = {mu}"
    exact = system.harmonic_balance(Params(**{**PAPER, "mu": 0.0}, alpha=1.0, Q=1.0), eta).R[:, 0]
    assert_close(exact, bare, rtol=1e-13, what="μ = 0")


def test_figure7_system_ii_slight_quenching_and_small_w0():
    """Figure 7 (Q = 2): System II "yields only slight quenching"; "w0 is very small";
    "R(η) curves" double-peaked "while r(η) curves present a single maximum"; quenching
    diminishes as α decreases towards −1 (the absorber at the pivot)."""
    bare_peak = bare_pendulum(PAPER["eps"], PAPER["kappa0"], 1.0)
    R_at_1 = {}
    for alpha in (-1.0, -0.5, 0.0, 1.0, 2.0):
        br = SYSTEM_II.harmonic_balance(Params(**PAPER, alpha=alpha, Q=2.0), ETA)
        assert (br.count == 1).all()
        R, r, w0 = br.R[:, 0], br.r[:, 0], br.w0[:, 0]
        assert R.max() > 0.85 * bare_peak  # slight quenching only
        assert np.abs(w0).max() < 0.05 * r.max()  # w0 very small
        if alpha > -0.75:
            assert peaks(R)[0].size == 2
        assert peaks(r)[0].size == 1
        R_at_1[alpha] = R[np.searchsorted(ETA, 1.0)]
    values = [R_at_1[a] for a in (-1.0, -0.5, 0.0, 1.0, 2.0)]
    assert np.all(np.diff(values) < 0)  # more quenching as α grows
    # at α = −1 the gravity coupling q²wφ remains: some quenching (paper says zero)
    assert 0.85 * bare_peak < R_at_1[-1.0] < bare_peak
