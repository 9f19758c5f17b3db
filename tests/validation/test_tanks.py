"""Tanks as built (stabilizer.vessel.tanks): each tank's map onto the ship model's point absorber,
derived from the liquid's energies, and checked by a second route.

Sources:
* U-tube: Lloyd, *Seakeeping* (1989), ch. 13; Holden, Perez & Fossen (2011), Ocean Eng. 38:341,
  eqs. 11–15 (a_ττ, c_ττ, a_τφ, c_τφ). Derived here from the kinetic and potential energy of the
  liquid in a rolling hull (Lloyd's idealisation: columns from the duct centreline, duct length W).
* Free surface: Graham & Rodriguez (1952), Abramson (NASA SP-106, 1966) and Ibrahim, *Liquid Sloshing
  Dynamics* (2005), ch. 1: the linear modes of a rectangular tank; the rotational coupling derived
  here from the potentials, the base-pressure height of Housner (1957) recovered; the sum rule
  Σ m_n g/ω_n² = ρ l b³/12 (the free-surface moment of the IS Code).
"""

import math

import numpy as np
import pytest
import sympy as sp

from stabilizer.models.links import FreeSurfaceLink, UTubeLink
from stabilizer.vessel import map_vessel
from stabilizer.vessel.data import G, VesselRow
from stabilizer.vessel.tanks import MODES, FreeSurfaceTank, UTubeTank

from ..helpers import ROUNDOFF

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

#: the closed form evaluated by two formulas: rounding only
EXACT = 1e-11

t = sp.Symbol("t")
phi, tau = sp.Function("phi")(t), sp.Function("tau")(t)


def lagrange(L, q):
    return sp.expand(sp.diff(sp.diff(L, sp.diff(q, t)), t) - sp.diff(L, q))


def linear_coefficients(eq, coords):
    """(inertia, stiffness) coefficients of a linear equation in the coordinates."""
    out = {}
    for c in coords:
        out[c] = (sp.simplify(eq.coeff(sp.diff(c, t, 2))), sp.simplify(eq.coeff(c)))
    return out


def utube_lagrangian():
    """The liquid of a U-tube in a hull rolling by φ about G, linearised.

    Tank frame: y athwartships (starboard +), z up from G. The reservoirs' columns at y = ±W/2
    (width w_r) stand from the duct centreline z = −z_d to the free surface −z_d + h ± ζ, with
    the level change ζ = (W/2)τ; the duct (height h_d, Lloyd's length W) carries ζ̇ w_r/h_d by
    continuity. Velocity = the rigid rotation φ̇(−z, y) + the relative flow.
    """
    rho, W, wr, hd, xt, h, zd, g = sp.symbols("rho W w_r h_d x_t h z_d g", positive=True)
    y, z = sp.symbols("y z", real=True)
    zeta = W * tau / 2
    zdot = sp.diff(zeta, t)
    rigid = (-z * sp.diff(phi, t), y * sp.diff(phi, t))

    def kinetic(rel, ylo, yhi, zlo, zhi):
        vy, vz = rigid[0] + rel[0], rigid[1] + rel[1]
        return sp.Rational(1, 2) * rho * xt * sp.integrate(sp.integrate(sp.expand(vy**2 + vz**2), (z, zlo, zhi)),
                                                           (y, ylo, yhi))

    # the rigid part of the reservoirs uses their still columns (the moving volume is second order)
    T = (kinetic((0, zdot), W / 2 - wr / 2, W / 2 + wr / 2, -zd, -zd + h)
         + kinetic((0, -zdot), -W / 2 - wr / 2, -W / 2 + wr / 2, -zd, -zd + h)
         + kinetic((zdot * wr / hd, 0), -W / 2, W / 2, -zd - hd / 2, -zd + hd / 2))
    # gravity in the heeled frame: height of a point = z cos φ + y sin φ ≈ z + y φ
    V = rho * g * xt * (sp.integrate(sp.integrate(z + y * phi, (z, -zd, -zd + h + zeta)), (y, W / 2 - wr / 2, W / 2 + wr / 2))
                        + sp.integrate(sp.integrate(z + y * phi, (z, -zd, -zd + h - zeta)),
                                       (y, -W / 2 - wr / 2, -W / 2 + wr / 2)))
    return T, V, dict(rho=rho, W=W, wr=wr, hd=hd, xt=xt, h=h, zd=zd, g=g)


def test_utube_coefficients_from_the_energies():
    """a_ττ = Q_t L_t, c_ττ = c_τφ = Q_t g, a_τφ = Q_t (z_d + h) with Q_t = ρ w_r W² x_t/2 and
    L_t = h + W w_r/(2 h_d): Holden, Perez & Fossen's eqs. 14–15 (their signs are those of τ taken
    the other way round; the response is the same), and Lloyd's ω_t² = g/L_t."""
    T, V, s = utube_lagrangian()
    L = sp.expand(T - V)
    eq_tau = lagrange(L, tau)
    Qt = s["rho"] * s["wr"] * s["W"] ** 2 * s["xt"] / 2
    Lt = s["h"] + s["W"] * s["wr"] / (2 * s["hd"])
    c = linear_coefficients(eq_tau, (tau, phi))
    assert sp.simplify(c[tau][0] - Qt * Lt) == 0  # a_ττ
    assert sp.simplify(c[tau][1] - Qt * s["g"]) == 0  # c_ττ
    assert sp.simplify(c[phi][0] - Qt * (s["zd"] + s["h"])) == 0  # a_τφ
    assert sp.simplify(c[phi][1] - Qt * s["g"]) == 0  # c_τφ
    assert sp.simplify(c[tau][1] / c[tau][0] - s["g"] / Lt) == 0  # Lloyd's frequency


def test_utube_is_exactly_the_point_absorber():
    """With u = L_t τ the tank's Lagrangian (less the liquid's own rigid inertia, which the row
    counts as a solid weight) is the ship model's point absorber ½m_e(u̇² + 2 d_e u̇ φ̇) − m_e g u φ
    − ½k u² to second order, with m_e = Q_t/L_t, d_e = z_d + h and k = m_e g/L_t; and the code's
    UTubeTank gives these numbers."""
    T, V, s = utube_lagrangian()
    Qt = s["rho"] * s["wr"] * s["W"] ** 2 * s["xt"] / 2
    Lt = s["h"] + s["W"] * s["wr"] / (2 * s["hd"])
    me, de = Qt / Lt, s["zd"] + s["h"]
    u = Lt * tau
    point_T = sp.Rational(1, 2) * me * (sp.diff(u, t) ** 2 + 2 * de * sp.diff(u, t) * sp.diff(phi, t))
    point_V = me * s["g"] * u * phi + sp.Rational(1, 2) * (me * s["g"] / Lt) * u**2
    rigid = T.subs(tau, 0).doit()  # the liquid moving with the hull
    dT = sp.expand(T - rigid - point_T)
    dV = sp.expand(V - V.subs(tau, 0).doit() - point_V)
    assert sp.simplify(dT) == 0
    assert sp.simplify(dV) == 0
    values = {s["rho"]: 1025.0, s["W"]: 8.0, s["wr"]: 1.5, s["hd"]: 0.24, s["xt"]: 1.8, s["h"]: 0.8, s["g"]: G}
    tank = UTubeTank(8.0, 1.5, 0.24, 1.8, 4.4, 1.5)
    a = tank.absorber(0.8)
    assert a.mass == pytest.approx(float(me.subs(values)), rel=ROUNDOFF)
    assert a.omega == pytest.approx(math.sqrt(G / float(Lt.subs(values))), rel=ROUNDOFF)
    zd = 4.1 - 4.4  # the duct 0.3 m above G
    assert 4.1 - a.KG == pytest.approx(float(de.subs({**values, s["zd"]: zd})), rel=ROUNDOFF)
    assert a.model_moment == pytest.approx(float(Qt.subs(values)), rel=ROUNDOFF)  # m_e g/ω² = Q_t
    assert a.level_per_stroke == pytest.approx(8.0 / (2 * float(Lt.subs(values))), rel=ROUNDOFF)  # ζ = (W/2)u/L_t


# -- free-surface tank --------------------------------------------------------------------------

def test_free_surface_modes_and_coupling_from_the_potentials():
    """The antisymmetric modes ψ_n = sin(k_n y) cosh(k_n z)/cosh(k_n h) of a tank b wide and h deep
    (bottom z = 0), k_n = (2n−1)π/b: ω_n² = g k tanh(k h); the modal mass from matching the mode's
    kinetic energy ½ρl k tanh(kh) N β̇² and its gravity coupling ρ g l φ ∫ y η dy to the point
    absorber's; the rotational coupling height from the Stokes–Joukowski potential of the box
    rotating about z_a, Ψ = −y(z − z_a) + Σ 2c_m sin(k_m y) sinh(k_m(z − h/2))/(k_m cosh(k_m h/2)),
    d_n = ⟨Ψ(y,h), s_n⟩/⟨y, s_n⟩ = z_a − z_n."""
    y, z, b, h, rho, l, g, za = sp.symbols("y z b h rho l g z_a", positive=True)
    n = sp.Symbol("n", integer=True, positive=True)
    k = (2 * n - 1) * sp.pi / b
    s_n = sp.sin(k * y)
    psi = s_n * sp.cosh(k * z) / sp.cosh(k * h)
    assert sp.simplify(sp.diff(psi, y, 2) + sp.diff(psi, z, 2)) == 0
    assert sp.simplify(sp.diff(psi, y).subs(y, b / 2)) == 0  # no flow through the walls
    assert sp.simplify(sp.diff(psi, z).subs(z, 0)) == 0  # nor the bottom
    N = sp.simplify(sp.integrate(s_n**2, (y, -b / 2, b / 2)))
    ys = sp.simplify(sp.integrate(y * s_n, (y, -b / 2, b / 2)))
    assert sp.simplify(N - b / 2) == 0
    assert sp.simplify(ys - 2 * (-1) ** (n + 1) / k**2) == 0
    surface = sp.diff(psi, z).subs(z, h)  # η = β ∂zψ at the surface
    assert sp.simplify(surface - k * sp.tanh(k * h) * s_n) == 0
    omega2 = g * k * sp.tanh(k * h)  # the dynamic condition: ψ β̈ + g η = 0
    kinetic = rho * l * k * sp.tanh(k * h) * N  # ρ l ∮ ψ ∂nψ
    coupling = rho * l * k * sp.tanh(k * h) * ys  # ρ l ∫ y η dy per β
    mass = sp.simplify(coupling**2 / kinetic)  # u = (N/⟨y,s⟩) β matches ½m u̇² and m g u φ
    assert sp.simplify(mass - 8 * rho * l * sp.tanh(k * h) / (k**3 * b)) == 0
    # the Stokes–Joukowski potential: its correction Ψ' has ∂zΨ' = 2y at the bottom and the lid
    cn = ys / N
    f = sp.sinh(k * (z - h / 2)) / (k * sp.cosh(k * h / 2))
    assert sp.simplify(sp.diff(2 * cn * f, z).subs(z, h) - 2 * cn) == 0
    assert sp.simplify(sp.diff(2 * cn * f, z).subs(z, 0) - 2 * cn) == 0
    psi_h_proj = -(h - za) * ys + 2 * cn * N * f.subs(z, h)  # ⟨Ψ(y,h), s_n⟩ (the s_m are orthogonal)
    d_n = sp.simplify(psi_h_proj / ys)
    z_n = h - 2 * sp.tanh(k * h / 2) / k
    assert sp.simplify(d_n - (za - z_n)) == 0
    # Housner's height with the base pressure (the mode's weight shift adds g/ω² to its moment arm)
    housner = h - (sp.cosh(k * h) - 2) / (k * sp.sinh(k * h))
    assert sp.simplify((z_n + g / omega2 - housner).rewrite(sp.exp)) == 0
    # the code
    tank = FreeSurfaceTank(breadth=16.0, length=8.0, bottom_KG=10.0, height=4.0)
    for depth, mode in ((2.0, 1), (3.1, 2)):
        w, m, zn = tank.modal(depth, mode)
        vals = {b: 16.0, h: depth, rho: 1025.0, l: 8.0, g: G, n: mode}
        assert w == pytest.approx(float(sp.sqrt(omega2.subs(vals))), rel=ROUNDOFF)
        assert m == pytest.approx(float(mass.subs(vals)), rel=ROUNDOFF)
        assert zn == pytest.approx(float(z_n.subs(vals)), rel=ROUNDOFF)


def test_free_surface_sum_rule():
    """Σ m_n g/ω_n² = ρ l b³/12 (the rectangle's free-surface moment, IS Code), exactly: each term
    is 8ρl/(k_n⁴ b) and Σ 1/(2n−1)⁴ = π⁴/96; the first mode carries 96/π⁴ of it at any depth."""
    n = sp.Symbol("n", integer=True, positive=True)
    assert sp.simplify(sp.summation(1 / (2 * n - 1) ** 4, (n, 1, sp.oo)) - sp.pi**4 / 96) == 0
    tank = FreeSurfaceTank(breadth=16.0, length=8.0, bottom_KG=10.0, height=4.0)
    whole = 1025.0 * 8.0 * 16.0**3 / 12.0
    for depth in (0.3, 2.0, 3.9):
        terms = [(lambda w, m: m * G / w**2)(*tank.modal(depth, i)[:2]) for i in range(1, 4001)]
        assert math.fsum(terms) == pytest.approx(whole, rel=1e-10)  # the tail beyond 4000 modes ~ 1e-11
        a = tank.absorber(depth)
        assert a.free_surface_moment == pytest.approx(whole, rel=ROUNDOFF)
        assert a.model_moment / whole == pytest.approx(96 / math.pi**4, rel=ROUNDOFF)


def _box_potential(b, h, za, ny=121, nz=61):
    """The Stokes–Joukowski potential of a closed box rotating about z_a, by finite differences
    (Neumann conditions: ∂Ψ/∂n = the walls' normal velocity), and the liquid's kinetic energy per
    unit φ̇² and length, ∫∫|∇Ψ|² dA (an independent route to the series)."""
    import scipy.sparse as sps
    import scipy.sparse.linalg as spl

    dy, dz = b / (ny - 1), h / (nz - 1)
    yv = np.linspace(-b / 2, b / 2, ny)
    zv = np.linspace(0.0, h, nz)
    idx = np.arange(ny * nz).reshape(nz, ny)
    rows, cols, vals, rhs = [], [], [], np.zeros(ny * nz)
    # finite volumes on the node-centred grid: the Neumann flux enters through boundary faces
    for j in range(nz):
        for i in range(ny):
            p = idx[j, i]
            wy = (0.5 if i in (0, ny - 1) else 1.0) * dy
            wz = (0.5 if j in (0, nz - 1) else 1.0) * dz
            diag = 0.0
            for di, dj, face, dist in ((1, 0, wz, dy), (-1, 0, wz, dy), (0, 1, wy, dz), (0, -1, wy, dz)):
                ii, jj = i + di, j + dj
                if 0 <= ii < ny and 0 <= jj < nz:
                    rows.append(p), cols.append(idx[jj, ii]), vals.append(face / dist)
                    diag -= face / dist
            rows.append(p), cols.append(p), vals.append(diag)
            flux = 0.0  # ∂Ψ/∂n integrated over the boundary faces of this cell
            if i == 0:
                flux += (zv[j] - za) * wz  # wall y = −b/2, n = −y: ∂Ψ/∂n = −(−(z − z_a))
            if i == ny - 1:
                flux += -(zv[j] - za) * wz
            if j == 0:
                flux += -yv[i] * wy  # bottom, n = −z: −y
            if j == nz - 1:
                flux += yv[i] * wy  # the lid: y
            rhs[p] = -flux
    A = sps.csr_matrix((vals, (rows, cols)), shape=(ny * nz, ny * nz)).tolil()
    A[0, :] = 0.0
    A[0, 0] = 1.0
    rhs[0] = 0.0
    psi = spl.spsolve(A.tocsr(), rhs).reshape(nz, ny)
    gy = np.gradient(psi, dy, axis=1)
    gz = np.gradient(psi, dz, axis=0)
    energy = np.trapezoid(np.trapezoid(gy**2 + gz**2, dx=dy, axis=1), dx=dz)
    return yv, zv, psi, energy


def test_free_surface_inertia_correction_against_a_numerical_potential():
    """ΔI = ρl[h b³/3 − Σ 64 tanh(k_n h/2)/(b k_n⁵)] = the solid liquid's roll inertia less that of
    the liquid in the closed box (the modes locked), by a finite-difference solution of the box's
    potential; and the first mode's coupling height z_1 from the same potential. The grid's error is
    O(Δ²): 0.03 % of ΔI and 0.05 % of the height on this grid (tolerance 0.2 %)."""
    b, h, za = 8.0, 2.0, 3.0
    tank = FreeSurfaceTank(breadth=b, length=1.0, bottom_KG=0.0, height=3.0)
    yv, zv, psi, energy = _box_potential(b, h, za)
    solid = h * b**3 / 12 + b * ((h - za) ** 3 + za**3) / 3  # ∫∫ y² + (z − z_a)² dA
    assert solid - energy == pytest.approx(tank.inertia_correction(h) / 1025.0, rel=2e-3)
    k = math.pi / b
    s1 = np.sin(k * yv)
    proj = np.trapezoid(psi[-1] * s1, yv) / np.trapezoid(yv * s1, yv)  # d_1 = ⟨Ψ(y,h), s_1⟩/⟨y, s_1⟩
    assert za - proj == pytest.approx(tank.modal(h)[2], rel=2e-3)


def test_links_follow_the_tanks():
    """The design links (μ and α as functions of Q, the level limits as stroke limits) give what the
    tank gives at the fill of that Q: two routes to the same numbers."""
    row = VesselRow.from_fields(name="x", system="I", displacement=950e3, KG=4.1, KM=4.72, roll_inertia=15200e3,
                                roll_period=10.193, wave_moment=80.9e3, roll_damping_ratio=0.05, absorber_mass=3e3,
                                absorber_KG=4.2)
    m = map_vessel(row)
    j, GM = m.inertia_ratio, m.GM
    u = UTubeTank(8.0, 1.5, 0.24, 1.8, 4.4, 1.5)
    f = FreeSurfaceTank(breadth=9.0, length=1.2, bottom_KG=4.0, height=1.5)
    for tank, kind in ((u, UTubeLink), (f, FreeSurfaceLink)):
        link = tank.link(row.vessel, GM)
        assert isinstance(link, kind)
        lo, hi = tank.fill_range()
        for fill in np.linspace(lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo), 7):
            a = tank.absorber(float(fill))
            Q = a.omega / m.omega0
            values = link.apply({"Q": Q, "inertia_ratio": j})
            assert values["mu"] == pytest.approx(a.mass / 950e3, rel=EXACT)
            assert values["alpha"] * GM == pytest.approx(4.1 - a.KG, rel=EXACT, abs=1e-12)
            assert link.fill_at(values) * GM == pytest.approx(float(fill), rel=EXACT)
            assert link.stroke_limit(values) * GM == pytest.approx(a.stroke_limit(), rel=EXACT)
            assert tank.fill_for_frequency(a.omega) == pytest.approx(float(fill), rel=EXACT)
            # the ship model's GM loss of the modelled absorber: μj/Q² = m_e g/(ω² M GM), any fill
            assert values["mu"] * j / Q**2 == pytest.approx(a.model_moment / (950e3 * GM), rel=EXACT)


# -- the coupled response in physical units --------------------------------------------------------

def _ship(**tank):
    """A trawler-sized row (consistent I, T0, GM) with a tank."""
    M, KG, KM, I = 950e3, 4.1, 4.72, 15200e3
    T0 = 2 * math.pi * math.sqrt(I / (M * G * (KM - KG)))
    return VesselRow.from_fields(name="x", system="I", displacement=M, KG=KG, KM=KM, roll_inertia=I, roll_period=T0,
                                 wave_moment=80.9e3, roll_damping_ratio=0.05, **tank)


def _physical_roll(I, B, C, Mw, absorbers, omega):
    """|φ| of the hull with absorbers (m, d, ω_a, ζ) in SI: for each, m(ü + d φ̈) + c u̇ + k u + m g φ = 0
    and the hull I φ̈ + Σ m d ü + B φ̇ + C φ + Σ m g u = M_w (the Lagrangian's linear equations)."""
    n = len(absorbers)
    A = np.zeros((n + 1, n + 1), complex)
    A[0, 0] = -omega**2 * I + 1j * omega * B + C
    for i, (m, d, wa, z) in enumerate(absorbers, start=1):
        A[0, i] = -omega**2 * m * d + m * G
        A[i, 0] = -omega**2 * m * d + m * G
        A[i, i] = m * (-omega**2 + 2j * z * wa * omega + wa**2)
    rhs = np.zeros(n + 1, complex)
    rhs[0] = Mw
    return abs(np.linalg.solve(A, rhs)[0])


@pytest.mark.parametrize("tank", [
    dict(tank="u_tube", tank_spacing=8.0, tank_reservoir_width=1.5, tank_duct_height=0.24, tank_length=1.8,
         tank_duct_KG=4.4, tank_height=1.5, tank_fill=0.8),
    dict(tank="free_surface", tank_breadth=9.0, tank_length=1.2, tank_bottom_KG=4.0, tank_height=1.5, tank_fill=0.6),
])
def test_tank_row_response_equals_the_physical_equations(tank):
    """The ship model's R(η) of a tank row equals the roll of the hull + tank written in SI from the
    tank's own coefficients (U-tube: a_ττ, c_ττ, a_τφ, c_τφ; free surface: the first mode), to
    rounding, over η 0.5–1.5."""
    row = _ship(**tank)
    m = map_vessel(row)
    zeta = 0.2
    p = m.params(kappa=2 * zeta * m.Q)
    eta = np.linspace(0.5, 1.5, 41)
    R = m.model.largest_response(p, eta)[0]
    v = row.vessel
    I, C = v.roll_inertia, v.displacement * G * v.GM
    B = 2 * v.roll_damping_ratio * I * m.omega0
    a = row.tank.absorber(row.tank_fill)
    if row.tank.type == "u_tube":  # the tank equation in τ: a_ττ τ̈ + b τ̇ + c_ττ τ + a_τφ φ̈ + c_τφ φ = 0
        t = row.tank
        Qt, Lt = t.transfer_moment, t.pendulum_length(row.tank_fill)
        zd = v.KG - t.duct_KG
        for e, R_model in zip(eta, R):
            w = e * m.omega0
            A = np.array([[-w**2 * I + 1j * w * B + C, -w**2 * Qt * (zd + row.tank_fill) + Qt * G],
                          [-w**2 * Qt * (zd + row.tank_fill) + Qt * G,
                           -w**2 * Qt * Lt + 1j * w * 2 * zeta * a.omega * Qt * Lt + Qt * G]])
            phi_amp = abs(np.linalg.solve(A, [v.wave_moment, 0.0])[0])
            assert phi_amp == pytest.approx(R_model, rel=1e-10)
    else:
        for e, R_model in zip(eta, R):
            roll = _physical_roll(I, B, C, v.wave_moment, [(a.mass, v.KG - a.KG, a.omega, zeta)], e * m.omega0)
            assert roll == pytest.approx(R_model, rel=1e-10)


def test_free_surface_one_mode_against_many_modes_and_the_locked_inertia():
    """What the first-mode model leaves out: the higher modes (free, with the same damping ratio)
    and the liquid's inertia with the modes locked (ΔI). For a flume tank of h/b = 0.067 on the
    trawler the band peak moves by 0.12 % (the modes n ≥ 2 carry 1.45 % of the free-surface
    moment, their frequencies are √3–3 times the first's)."""
    row = _ship(tank="free_surface", tank_breadth=9.0, tank_length=1.2, tank_bottom_KG=4.0, tank_height=1.5,
                tank_fill=0.6)
    m = map_vessel(row)
    v, tank = row.vessel, row.tank
    zeta = 0.2
    omega = np.linspace(0.8, 1.2, 201) * m.omega0
    I, C = v.roll_inertia, v.displacement * G * v.GM
    B = 2 * v.roll_damping_ratio * I * m.omega0
    modes = []
    for n in range(1, 8):
        w, mass, zn = tank.modal(0.6, n)
        modes.append((mass, v.KG - (tank.bottom_KG + zn), w, zeta))
    one = [_physical_roll(I, B, C, v.wave_moment, modes[:1], w) for w in omega]
    many = [_physical_roll(I - tank.inertia_correction(0.6), B, C, v.wave_moment, modes, w) for w in omega]
    assert max(many) == pytest.approx(max(one), rel=3e-3)  # measured: +0.12 %
    assert MODES >= 100


def test_liquid_centre_of_gravity_by_integration():
    """The liquid's centre of gravity (for the loading computer) against a direct integration of the
    liquid's cross-section: a U-tube's two reservoir columns and duct; a box's half depth."""
    y, z = sp.symbols("y z", real=True)
    W, wr, hd, dKG, h = 8.0, 1.5, 0.24, 4.4, 0.8
    b0 = dKG - hd / 2
    parts = [((W / 2 - wr / 2, W / 2 + wr / 2), (b0, dKG + h)), ((-W / 2 - wr / 2, -W / 2 + wr / 2), (b0, dKG + h)),
             ((-W / 2 + wr / 2, W / 2 - wr / 2), (b0, b0 + hd))]
    area = sum(sp.integrate(1, (z, *zs), (y, *ys)) for ys, zs in parts)
    moment = sum(sp.integrate(z, (z, *zs), (y, *ys)) for ys, zs in parts)
    tank = UTubeTank(W, wr, hd, 1.8, dKG, 1.5)
    assert tank.liquid_KG(h) == pytest.approx(float(moment / area), rel=ROUNDOFF)
    assert tank.liquid_mass(h) == pytest.approx(1025.0 * 1.8 * float(area), rel=ROUNDOFF)
    box = FreeSurfaceTank(breadth=9.0, length=1.2, bottom_KG=4.0, height=1.5)
    assert box.liquid_KG(0.6) == pytest.approx(4.3, rel=ROUNDOFF)
