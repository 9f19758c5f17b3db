"""The ship-consistent models derived from one Lagrangian with the paper's (issue: ship-consistent
dynamics; docs/theory.md §6).

One Lagrangian with the roll axis and the hull's own inertia as parameters,

    T = ½ I_h φ̇² + ½ m (u̇² + (u² + D²) φ̇² + 2 D u̇ φ̇)                     (transverse track)
    V = K_h (1 − cos φ) + m g D (1 − cos φ) + m g u sin φ + ½ k u²,

(I_h the hull's own inertia about the roll axis, D the track's depth below the axis, K_h the hull's
own restoring moment), gives

* with I_h = M l², D = l + l0, K_h = M g l (a pendulum hanging from the metacentre, the
  absorber's mass added to M) the paper's eq. (1) energies, hence eqs. (2), (3) and (5)–(9);
* with I_h = I − m d², D = d, K_h = M g GM − m g d (a hull rolling about G, I and GM with the
  absorber locked) the ship-consistent equations of the issue, which are eq. (3) with the
  groups μ̄ = μ/j, q² = j, arm = α.

Also: System II the same way; a roll axis e above G changes only the arm; the linearisation and
the models' matrices; the U-tube equations of Holden, Perez & Fossen (2011) (= Lloyd 1989) as
this point absorber; the static stiffness and the GM loss μj/Q²; the classical TMD limit and
Den Hartog / Nishihara–Asami; the energy balance over a period of the full equations; the
closed form against the time domain at small amplitude.
"""

import math

import numpy as np
import pytest
import sympy as sp

from stabilizer.models import SHIP_I, SHIP_II, TMD, ShipParams
from stabilizer.models.tmd import to_den_hartog

from . import derivation as d
from .reference import nishihara_asami

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

t = d.t
phi_t, u_t = d.phi_t, d.u_t
Ih, D, Kh, c, F, I, GM, dd, e = sp.symbols("I_h D K_h c F I GM d e", positive=True)
M, m, g, k, b0, Om, Om0 = d.M, d.m, d.g, d.k, d.b0, d.Om, d.Om0
eps, mu, alpha, kappa0, kappa, Q, eta, tau = d.eps, d.mu, d.alpha, d.kappa0, d.kappa, d.Q, d.eta, d.tau
j = sp.Symbol("j", positive=True)
ph, w, dph, dw, ddph, ddw = d.ph, d.w, d.dph, d.dw, d.ddph, d.ddw


def is_zero(expr) -> bool:
    return sp.simplify(sp.cancel(sp.together(sp.expand(expr)))) == 0


def energies(system: str):
    """The one Lagrangian's T and V (transverse track: System I; axial: System II)."""
    pd, ud = phi_t.diff(t), u_t.diff(t)
    if system == "I":
        T = Ih * pd**2 / 2 + m * (ud**2 + (u_t**2 + D**2) * pd**2 + 2 * D * ud * pd) / 2
        V = Kh * (1 - sp.cos(phi_t)) + m * g * D * (1 - sp.cos(phi_t)) + m * g * u_t * sp.sin(phi_t) + k * u_t**2 / 2
    else:
        T = Ih * pd**2 / 2 + m * (ud**2 + (D + u_t) ** 2 * pd**2) / 2
        V = Kh * (1 - sp.cos(phi_t)) + m * g * (D + u_t) * (1 - sp.cos(phi_t)) + k * u_t**2 / 2
    return T, V


def lagrange(system: str):
    """[eq_φ, eq_u] (each "= 0") with Rayleigh damping ½b0φ̇² + ½cu̇² and the moment F cos Ωt."""
    T, V = energies(system)
    L = T - V
    R = b0 * phi_t.diff(t) ** 2 / 2 + c * u_t.diff(t) ** 2 / 2
    out = []
    for q, force in ((phi_t, F * sp.cos(Om * t)), (u_t, 0)):
        qd = q.diff(t)
        out.append(sp.expand(sp.diff(L.diff(qd), t) - L.diff(q) + R.diff(qd) - force))
    return out


PAPER = {Ih: M * d.l**2, D: d.l + d.l0, Kh: M * g * d.l, F: d.P * d.l, c: d.b}
SHIP = {Ih: I - m * dd**2, D: dd, Kh: M * g * GM - m * g * dd}


def ship_dimensionless(system: str, axis_height=0):
    """The ship setting's equations, scaled: τ = ω0 t, ω0² = M g GM/I, u = GM·w, d = α·GM,
    m = μM, I = jM GM², k = Q²mω0², c = κmω0, b0 = κ0Iω0, F = εIω0², Ω = ηω0; E_φ = eq_φ/(Iω0²),
    E_w = eq_u/(m GM ω0²). ``axis_height``: the roll axis e above G (D = d + e)."""
    setting = dict(SHIP)
    if axis_height:
        setting = {Ih: I - m * (dd + e) ** 2, D: dd + e, Kh: M * g * GM - m * g * (dd + e)}
    state = {phi_t.diff(t, 2): ddph * Om0**2, u_t.diff(t, 2): GM * ddw * Om0**2, phi_t.diff(t): dph * Om0,
             u_t.diff(t): GM * dw * Om0}
    scal = {g: Om0**2 * I / (M * GM), k: Q**2 * m * Om0**2, c: kappa * m * Om0, b0: kappa0 * I * Om0,
            F: eps * I * Om0**2, Om: eta * Om0}
    out = []
    for eq, norm in zip(lagrange(system), (I * Om0**2, m * GM * Om0**2)):
        ex = eq.subs(setting).subs(state).subs({phi_t: ph, u_t: GM * w}).subs(scal).subs(t, tau / Om0)
        ex = (ex / norm).subs({m: mu * M}).subs({I: j * M * GM**2, dd: alpha * GM})
        out.append(sp.expand(sp.cancel(sp.together(ex))))
    return out


def group_form(system: str, mb, q2, arm):
    """Eq. (3) (System I) or eq. (14) (System II) written with coupling groups (μ̄, q², arm)."""
    force = eps * sp.cos(eta * tau)
    if system == "I":
        e1 = ddph + kappa0 * dph + sp.sin(ph) + mb * (w**2 * ddph + arm * ddw + 2 * w * dw * dph
                                                       + q2 * w * sp.cos(ph)) - force
        e2 = ddw + kappa * dw + Q**2 * w + arm * ddph - w * dph**2 + q2 * sp.sin(ph)
    else:
        e1 = ddph + kappa0 * dph + sp.sin(ph) + mb * ((2 * arm + w) * w * ddph + 2 * (arm + w) * dw * dph
                                                       + q2 * w * sp.sin(ph)) - force
        e2 = ddw + kappa * dw + Q**2 * w - (arm + w) * dph**2 + q2 * (1 - sp.cos(ph))
    return e1, e2


# -- one Lagrangian, two settings ---------------------------------------------------------------
@pytest.mark.parametrize("system", ["I", "II"])
def test_the_paper_setting_is_the_papers_lagrangian(system):
    """I_h = M l², D = l + l0, K_h = M g l: the energies are the paper's eq. (1) / eq. (12), so the
    equations of motion are eq. (2) / (13) exactly (and with them eqs. 3, 5–9 and 14–20, which
    tests/validation/test_derivation.py derives from those energies)."""
    T, V = energies(system)
    T0, V0 = d.energies(system)
    assert is_zero(T.subs(PAPER) - T0) and is_zero(V.subs(PAPER) - V0)
    for ours, theirs in zip(lagrange(system), d.lagrange(system)):
        assert is_zero(ours.subs(PAPER) - theirs)


def test_the_ship_setting_gives_the_issues_equations():
    """I_h = I − m d², D = d, K_h = M g GM − m g d (the hull rolls about G; I, M, GM with the absorber
    locked): the dimensionless equations are, exactly,
        (1 + μw²/j)φ'' + 2(μ/j)ww'φ' + (μα/j)w'' + κ0φ' + sin φ + μw cos φ = ε cos ητ
        w'' + αφ'' − wφ'² + κw' + Q²w + j sin φ = 0."""
    e1, e2 = ship_dimensionless("I")
    issue1 = (1 + mu * w**2 / j) * ddph + 2 * (mu / j) * w * dw * dph + (mu * alpha / j) * ddw + kappa0 * dph \
        + sp.sin(ph) + mu * w * sp.cos(ph) - eps * sp.cos(eta * tau)
    issue2 = ddw + alpha * ddph - w * dph**2 + kappa * dw + Q**2 * w + j * sp.sin(ph)
    assert not (e1.free_symbols | e2.free_symbols) & {M, m, g, k, c, b0, F, I, GM, dd, Om0, Om}
    assert is_zero(e1 - issue1) and is_zero(e2 - issue2)


@pytest.mark.parametrize("system", ["I", "II"])
def test_ship_equations_are_the_papers_with_groups_mu_over_j_j_alpha(system):
    """Both ship models are eq. (3) / eq. (14) with μ̄ = μ/j, q² = j, arm = α; the parameter set's
    groups are exactly these."""
    for ours, form in zip(ship_dimensionless(system), group_form(system, mu / j, j, alpha)):
        assert is_zero(ours - form)
    p = ShipParams(eps=0.01, mu=0.004, alpha=-0.3, kappa0=0.1, kappa=0.4, Q=0.98, inertia_ratio=37.0)
    assert (p.mu_bar, p.q2, p.arm) == (0.004 / 37.0, 37.0, -0.3)


def test_a_roll_axis_above_G_changes_only_the_arm():
    """A roll axis a height e above G (inertia and restoring about that axis): the equations are
    those about G with α → α + e/GM."""
    shifted = ship_dimensionless("I", axis_height=True)
    arm = alpha + e / GM
    for ours, form in zip(shifted, group_form("I", mu / j, j, arm)):
        assert is_zero(ours - form)


@pytest.mark.parametrize("model, system", [(SHIP_I, "I"), (SHIP_II, "II")], ids=["I-ship", "II-ship"])
def test_the_models_accelerations_are_the_derived_equations(model, system):
    """The code's full nonlinear ship equations equal (φ'', w'') solved from the derivation, at random
    states including large angles (tolerance: rounding relative to the size of the terms)."""
    e1, e2 = ship_dimensionless(system)
    sol = sp.solve([e1, e2], [ddph, ddw], dict=True)[0]
    args = (ph, w, dph, dw, tau, eps, mu, alpha, kappa0, kappa, Q, eta, j)
    f_phi, f_w = (sp.lambdify(args, sol[x], "numpy") for x in (ddph, ddw))
    rng = np.random.default_rng(12)
    for _ in range(40):
        jj = rng.uniform(3.0, 60.0)
        p = ShipParams(eps=rng.uniform(0.0, 0.1), mu=rng.uniform(0.0, 0.02), alpha=rng.uniform(-2.0, 3.0),
                       kappa0=rng.uniform(0.0, 0.3), kappa=rng.uniform(0.0, 1.0), Q=rng.uniform(0.5, 2.5),
                       inertia_ratio=jj)
        state = rng.uniform(-1.2, 1.2, size=4)
        tt, ee = rng.uniform(0, 50), rng.uniform(0.2, 3)
        want = np.array([f(*state, tt, p.eps, p.mu, p.alpha, p.kappa0, p.kappa, p.Q, ee, jj) for f in (f_phi, f_w)])
        got = np.array(model.accelerations(*state, p, p.eps * np.cos(ee * tt)))
        scale = 1.0 + np.abs(state).max() ** 3 + p.Q**2 + jj
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * scale)


def test_linearised_ship_equations_and_the_models_matrices():
    """To first order: φ'' + κ0φ' + φ + (μα/j)w'' + μw = ε cos ητ, w'' + κw' + Q²w + αφ'' + jφ = 0; the
    model's (M, C, K, b) are these coefficients."""
    lin = [d.truncate(x, 1) for x in ship_dimensionless("I")]
    want = [ddph + kappa0 * dph + ph + (mu * alpha / j) * ddw + mu * w - eps * sp.cos(eta * tau),
            ddw + kappa * dw + Q**2 * w + alpha * ddph + j * ph]
    for a, b in zip(lin, want):
        assert is_zero(a - b)
    p = ShipParams(eps=0.02, mu=0.004, alpha=0.7, kappa0=0.08, kappa=0.5, Q=0.97, inertia_ratio=42.0)
    Mm, Cm, Km, bv = SHIP_I.matrices(p)
    values = {mu: p.mu, alpha: p.alpha, j: p.inertia_ratio, kappa0: p.kappa0, kappa: p.kappa, Q: p.Q}
    for row, eq in enumerate(want):
        for col, (acc, vel, pos) in enumerate(((ddph, dph, ph), (ddw, dw, w))):
            for matrix, sym in ((Mm, acc), (Cm, vel), (Km, pos)):
                assert float(matrix[row][col]) == pytest.approx(float(sp.diff(eq, sym).subs(values)), rel=1e-14,
                                                                abs=1e-15)
    assert bv == (1.0, 0.0)


# -- the U-tube -------------------------------------------------------------------------------------
def test_holdens_u_tube_is_exactly_the_point_absorber():
    """Holden, Perez & Fossen (2011) (= Lloyd 1989): tank a_τττ̈ + b_ττ τ̇ + c_ττ τ = a_τφ φ̈ + c_τφ φ, hull
    Iφ̈ + B44φ̇ + C44φ = M_w + a_τφ τ̈ + c_τφ τ, a_ττ = Q_t L_t (L_t = g/ω_t²), c_ττ = c_τφ = Q_t g,
    a_τφ = Q_t d_e (d_e = z_d + h_r). With u = −L_t τ these are the linearised ship equations of a point
    absorber of mass m_e = Q_t/L_t on a track d_e below the roll axis, k = m_e ω_t², c = b_ττ/L_t²."""
    Qt, Lt, de, btt, B44, C44, Mw = sp.symbols("Q_t L_t d_e b_tt B44 C44 M_w", positive=True)
    tau_t = sp.Function("tau")(t)
    p_, pd, pdd = phi_t, phi_t.diff(t), phi_t.diff(t, 2)
    tank = Qt * Lt * tau_t.diff(t, 2) + btt * tau_t.diff(t) + Qt * g * tau_t - Qt * de * pdd - Qt * g * p_
    hull = I * pdd + B44 * pd + C44 * p_ - Mw - Qt * de * tau_t.diff(t, 2) - Qt * g * tau_t
    sub = {tau_t: -u_t / Lt}
    tank_u, hull_u = (sp.expand(x.subs(sub).doit()) for x in (tank, hull))
    me = Qt / Lt
    ud, udd = u_t.diff(t), u_t.diff(t, 2)
    absorber = me * udd + (btt / Lt**2) * ud + me * (g / Lt) * u_t + me * de * pdd + me * g * p_
    roll = I * pdd + B44 * pd + C44 * p_ + me * de * udd + me * g * u_t - Mw
    assert is_zero(tank_u / (-Lt) - absorber) and is_zero(hull_u - roll)
    # and the general Lagrangian's ship setting, linearised, is that roll equation and that absorber
    lin = [x.subs(SHIP).subs({sp.sin(phi_t): phi_t, sp.cos(phi_t): 1}) for x in lagrange("I")]
    small = {u_t**2: 0}
    ship_roll = sp.expand(lin[0]).subs(F, Mw)
    ship_roll = sum(term for term in ship_roll.as_ordered_terms() if not term.has(u_t * pd) and
                    not term.has(u_t**2))
    want_roll = I * pdd + b0 * pd + M * g * GM * p_ + m * dd * udd + m * g * u_t - Mw * sp.cos(Om * t)
    assert is_zero(ship_roll - want_roll)
    ship_abs = sp.expand(lin[1]).subs(small)
    ship_abs = sum(term for term in ship_abs.as_ordered_terms() if not term.has(pd**2))
    assert is_zero(ship_abs - (m * udd + c * ud + k * u_t + m * dd * pdd + m * g * p_))


def test_a_sized_u_tube_responds_as_its_point_absorber():
    """A U-tube sized by the tool (Lloyd's frequency, effective mass m_e = Q_t/L_t): Holden's 2-DOF
    equations solved in the frequency domain give the roll of SHIP_I with μ = m_e/M, Q = ω_t/ω0, α =
    d_e/GM, to rounding; its free-surface correction Q_t/M is the model's GM loss μj/Q²."""
    from stabilizer.vessel.utank import lloyd_frequency, size_u_tube

    Mass, GMv, Iv, T0, ge = 2.4e6, 0.62, 2.4e6 * 0.62**2 * 41.0, 9.9, 9.80665
    w0 = 2 * math.pi / T0
    Iv = Mass * ge * GMv / w0**2  # consistent I, GM, T0
    tank = size_u_tube(T0 / 0.985, 14e3, 9.2, effective=True)
    wt = lloyd_frequency(tank.w, tank.w_r, tank.h_r, tank.h_d)
    Lt = ge / wt**2
    de = 0.4  # track depth below G [m]
    Qt = tank.Q_t
    me = Qt / Lt
    assert me == pytest.approx(14e3, rel=1e-12) and tank.period == pytest.approx(T0 / 0.985, rel=1e-12)
    zeta_t, zeta0, Mw = 0.25, 0.04, 2.0e5
    btt = 2 * zeta_t * Qt * Lt * wt  # critical fraction of the tank mode
    p = ShipParams(eps=Mw / (Iv * w0**2), mu=me / Mass, alpha=de / GMv, kappa0=2 * zeta0, kappa=btt / (Lt**2 * me * w0),
                   Q=wt / w0, inertia_ratio=Iv / (Mass * GMv**2))
    for eta_ in (0.8, 0.95, 1.0, 1.07, 1.2):
        om = eta_ * w0
        A = np.array([[-om**2 * Iv + 1j * om * 2 * zeta0 * Iv * w0 + Mass * ge * GMv, om**2 * Qt * de - Qt * ge],
                      [om**2 * Qt * de - Qt * ge, -om**2 * Qt * Lt + 1j * om * btt + Qt * ge]])
        phi, _ = np.linalg.solve(A, [Mw, 0.0])
        R = SHIP_I.harmonic_balance(p, [eta_]).R[0, 0]
        assert R == pytest.approx(abs(phi), rel=1e-10)
    assert p.gm_loss == pytest.approx(Qt / (Mass * GMv), rel=1e-12)


def test_static_stiffness_gives_the_gm_loss():
    """The Hessian of V at rest, [[MgGM, mg], [mg, k]]: with the absorber free the roll stiffness is
    MgGM − (mg)²/k, so ΔGM/GM = (mg)²/(k MgGM) = μj/Q² — the model's gm_loss (its stiffness matrix's
    Schur complement) and the parameter set's."""
    V = energies("I")[1].subs(SHIP).subs({phi_t: ph, u_t: w})
    H = sp.hessian(V, (ph, w)).subs({ph: 0, w: 0})
    assert is_zero(H[0, 0] - M * g * GM) and is_zero(H[0, 1] - m * g) and is_zero(H[1, 1] - k)
    loss = (H[0, 1] ** 2 / H[1, 1]) / H[0, 0]
    ours = loss.subs({k: Q**2 * m * Om0**2}).subs({g: Om0**2 * I / (M * GM)}).subs({m: mu * M, I: j * M * GM**2})
    assert is_zero(ours - mu * j / Q**2)
    rng = np.random.default_rng(3)
    for _ in range(20):
        p = ShipParams(eps=0.01, mu=rng.uniform(0, 0.01), alpha=rng.uniform(-1, 1), kappa0=0.1, kappa=0.3,
                       Q=rng.uniform(0.7, 1.3), inertia_ratio=rng.uniform(10, 60))
        assert SHIP_I.gm_loss(p) == pytest.approx(p.mu * p.inertia_ratio / p.Q**2, rel=1e-14)
        assert SHIP_I.stable(p) == (p.gm_loss < 1)  # with damping, static stability is the stability limit


# -- the classical TMD limit -----------------------------------------------------------------------
def test_the_tmd_limit_is_the_classical_tmd():
    """With μ = μ_T j/α² and w = αv, α → ∞ removes the gravity couplings: the linear ship equations
    become φ'' + κ0φ' + φ + μ_T v'' = ε cos ητ, v'' + κv' + Q²v + φ'' = 0 — the tmd model with
    μ̄(1+α)² = μ_T, i.e. Den Hartog's mass ratio μ_DH = μ_T/(1 − μ_T)."""
    v, dv, ddv, muT, big = sp.symbols("v dv ddv mu_T A", positive=True)
    lin = [ddph + kappa0 * dph + ph + (mu * alpha / j) * ddw + mu * w - eps * sp.cos(eta * tau),
           ddw + kappa * dw + Q**2 * w + alpha * ddph + j * ph]
    sub = {mu: muT * j / big**2, alpha: big, w: big * v, dw: big * dv, ddw: big * ddv}
    roll = sp.limit(sp.expand(lin[0].subs(sub)), big, sp.oo)
    absorber = sp.limit(sp.expand(lin[1].subs(sub) / big), big, sp.oo)
    assert is_zero(roll - (ddph + kappa0 * dph + ph + muT * ddv - eps * sp.cos(eta * tau)))
    assert is_zero(absorber - (ddv + kappa * dv + Q**2 * v + ddph))


def test_the_ship_model_converges_to_nishihara_asami_in_the_tmd_limit():
    """Numerically, in the limit of the previous test: the ship response approaches the tmd model's at
    rate j/α (first order), and the ship model's exact H∞ tuning at large α approaches Nishihara &
    Asami's closed form for μ_DH (2002), within O(j/α)."""
    from stabilizer.analysis.tuning import Bounds, tune
    from stabilizer.models import Params

    jj, muT = 30.0, 0.05 / 1.05  # μ_DH = 0.05
    tmd = Params(eps=1.0, mu=muT, alpha=0.0, kappa0=0.0, kappa=0.2, Q=0.95)  # μ̄(1+α)² = μ/(1+μ)... below
    tmd = tmd.replace(mu=muT / (1 - muT))  # tmd groups: μ̄·arm² = μ/(1+μ) = μ_T
    assert to_den_hartog(tmd).mass_ratio == pytest.approx(0.05 / 1.05 / (1 - 0.05 / 1.05), rel=1e-12)
    eta_ = np.linspace(0.8, 1.2, 41)
    errors = []
    for big in (1e3, 1e4, 1e5):
        ship = ShipParams(eps=1.0, mu=muT * jj / big**2, alpha=big, kappa0=0.0, kappa=0.2, Q=0.95, inertia_ratio=jj)
        errors.append(np.max(np.abs(SHIP_I.harmonic_balance(ship, eta_).R / TMD.harmonic_balance(tmd, eta_).R - 1)))
    assert errors[1] / errors[0] == pytest.approx(0.1, rel=0.05) and errors[2] / errors[1] == pytest.approx(0.1, rel=0.05)
    big = 1e5
    start = ShipParams(eps=1.0, mu=muT * jj / big**2, alpha=big, kappa0=0.0, kappa=0.2, Q=0.95, inertia_ratio=jj)
    r = tune(SHIP_I, start, vary=("Q", "kappa"), band=(0.6, 1.5),
             bounds=Bounds(Q=(0.8, 1.1), kappa=(1e-3, 1.0), alpha=(big, big), mu=(start.mu, start.mu)))
    mdh = muT / (1 - muT)
    f, zeta = nishihara_asami(mdh)
    # tmd normalisation: Q = f·√(1 + μ_DH), κ = 2ζQ (stabilizer.models.tmd)
    assert r.status == "optimal"
    assert r.Q == pytest.approx(f * math.sqrt(1 + mdh), rel=3 * jj / big + 1e-6)
    assert r.kappa == pytest.approx(2 * zeta * f * math.sqrt(1 + mdh), rel=1e-3)


# -- energy and the time domain --------------------------------------------------------------------
def test_energy_balance_over_a_period_of_the_full_equations():
    """The full ship equations come from a Lagrangian with Rayleigh damping, so over any periodic orbit
    the work of the wave equals the dissipation: ⟨ε cos ητ · φ'⟩ = ⟨κ0φ'² + (μ/j)κw'²⟩ (the absorber
    equation weighs μ/j = m GM²/I). Checked on the exact periodic orbit (shooting), integrated
    independently by scipy's DOP853, and for the harmonic balance from its phasors."""
    from scipy.integrate import solve_ivp

    from stabilizer.analysis.nonlinear.periodic import periodic_orbits

    p = ShipParams(eps=0.05, mu=0.004, alpha=-0.2, kappa0=0.08, kappa=0.5, Q=0.98, inertia_ratio=40.0)
    orbits = periodic_orbits(SHIP_I, p, np.array([0.9, 1.0, 1.1]))
    for i, eta_ in enumerate(orbits.eta):
        period = 2 * math.pi / eta_

        def rhs(s, y):
            phi, ww, dphi, dww, _, _ = y
            a, b = SHIP_I.accelerations(phi, ww, dphi, dww, p, p.eps * math.cos(eta_ * s))
            return [dphi, dww, a, b, p.eps * math.cos(eta_ * s) * dphi,
                    p.kappa0 * dphi**2 + p.mu / p.inertia_ratio * p.kappa * dww**2]

        sol = solve_ivp(rhs, (0, period), [*orbits.states[:, i], 0.0, 0.0], method="DOP853", rtol=1e-12,
                        atol=1e-14)
        work, loss = sol.y[4, -1], sol.y[5, -1]
        np.testing.assert_allclose(sol.y[:4, -1], orbits.states[:, i], atol=1e-8)  # periodic
        assert work == pytest.approx(loss, rel=1e-7)
    # the harmonic balance (linear): ½εη Im(Φ̄)... as phasors
    H = SHIP_I.transfer(p)
    for eta_ in (0.8, 1.0, 1.2):
        Phi, W = H(eta_)
        work = 0.5 * p.eps * (1j * eta_ * Phi).real  # ⟨ε cos ητ · Re(iηΦ e^{iητ})⟩
        loss = 0.5 * eta_**2 * (p.kappa0 * abs(Phi) ** 2 + p.mu / p.inertia_ratio * p.kappa * abs(W) ** 2)
        assert work == pytest.approx(loss, rel=1e-12)


def test_closed_form_against_the_time_domain_at_small_amplitude():
    """At small ε the steady roll of the full ship equations (time domain, forced integrator to steady
    state) equals the closed-form harmonic balance to the size of the neglected cubic terms."""
    from stabilizer.analysis.nonlinear import simulate

    p = ShipParams(eps=0.002, mu=0.004, alpha=-0.2, kappa0=0.08, kappa=0.5, Q=0.98, inertia_ratio=40.0)
    eta_ = np.array([0.85, 1.0, 1.15])
    sim = simulate(SHIP_I, p, eta_)
    hb = SHIP_I.harmonic_balance(p, eta_).R[:, 0]
    got = np.array([max(s["phi_max"], -s["phi_min"]) for s in sim.solutions()])
    assert all(s["periodic"] for s in sim.solutions())
    # the neglected terms, relative: sin φ − φ and wφ'² ~ R², μ̄w²φ'' ~ (μ/j)r² (r ≈ 0.4: j drives the absorber)
    r = SHIP_I.harmonic_balance(p, eta_).r[:, 0]
    rel = np.abs(got / hb - 1)
    assert np.all(rel < 3 * (hb**2 + p.mu_bar * r**2)), (got, hb)
