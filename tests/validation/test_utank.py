"""The U-tube tank sizing (stabilizer.vessel.utank) against Lloyd's relation, re-derived.

Source: Lloyd, *Seakeeping* (1989), and Holden, Perez & Fossen (2011), as quoted in
Lloyd (1989), docs/references.md: ω_t² = g / (h_r + w·w_r/(2·h_d)).
"""

import math

import pytest
import sympy as sp

from stabilizer.io import read_vessels
from stabilizer.pipelines.design import physical_design, tune_vessel
from stabilizer.vessel.utank import PROPORTIONS, SEAWATER, lloyd_frequency, size_u_tube
from stabilizer.vessel import G, map_vessel
def test_lloyd_relation_from_the_energies():
    """Re-derive ω_t² from the liquid's kinetic and potential energy (per unit tank length):
    reservoir level z, duct velocity ż·w_r/h_d by continuity over Lloyd's duct length w."""
    rho, g, w, w_r, h_r, h_d = sp.symbols("rho g w w_r h_r h_d", positive=True)
    z, zd = sp.symbols("z zdot")
    T = sp.Rational(1, 2) * rho * (2 * w_r * h_r * zd**2 + w * h_d * (zd * w_r / h_d) ** 2)
    U = rho * g * w_r * z**2  # one reservoir up by z, the other down: 2·(ρ g w_r z)(z/2)
    omega2 = sp.diff(U, z, 2) / sp.diff(T, zd, 2)
    assert sp.simplify(omega2 - g / (h_r + w * w_r / (2 * h_d))) == 0
    values = {g: G, w: 7.2, w_r: 1.35, h_r: 1.35, h_d: 0.2}
    assert float(sp.sqrt(omega2.subs(values))) == pytest.approx(lloyd_frequency(7.2, 1.35, 1.35, 0.2), rel=1e-14)


@pytest.mark.parametrize("period, mass, beam", [(10.11, 28.8e3, 9.0), (14.0, 300e3, 22.0), (6.0, 5e3, 6.0)])
def test_sizing_gives_the_period_and_the_mass(period, mass, beam):
    """Round trip: the sized tank's Lloyd period is the requested one and it holds the mass;
    the proportions are those documented."""
    t = size_u_tube(period, mass, beam)
    assert 2 * math.pi / lloyd_frequency(t.w, t.w_r, t.h_r, t.h_d) == pytest.approx(period, rel=1e-12)
    assert t.period == pytest.approx(period, rel=1e-12)
    volume = t.x_t * (2 * t.w_r * t.h_r + (t.w - t.w_r) * t.h_d)
    assert SEAWATER * volume == pytest.approx(mass, rel=1e-12)
    assert t.w_r == pytest.approx(PROPORTIONS["reservoir_width"] * beam)
    assert t.w + t.w_r == pytest.approx(PROPORTIONS["outer"] * beam)
    assert 0 < t.h_d < t.h_r  # a U-tube's duct is lower than its reservoirs


def test_level_change_moves_the_centre_of_mass_by_the_stroke():
    """Moving x_t·w_r·z of liquid across w shifts the centre of mass by u: z = u·m/(ρ x_t w_r w)."""
    t = size_u_tube(10.0, 28.8e3, 9.0)
    z = t.level(0.2)
    moved = SEAWATER * t.x_t * t.w_r * z
    assert moved * t.w / t.mass == pytest.approx(0.2, rel=1e-12)


def test_too_short_a_period_is_refused():
    with pytest.raises(ValueError, match=r"needs g/ω² = .* above the reservoir liquid height"):
        size_u_tube(1.5, 1e4, 9.0)  # g/ω² = 0.56 m < h_r = 1.35 m
    with pytest.raises(ValueError, match="beam must be a positive number"):
        size_u_tube(10.0, 1e4, 0.0)


def test_the_paper_ships_design_gets_a_tank():
    """The paper's ship (B = 9.00 m) with its minimax tank: a tank of the tuned period holding
    the 28.8 t of the paper, whose level change at the worst frequency leaves the reservoirs wet;
    a wave height that empties a reservoir is flagged."""
    (v,) = read_vessels("vessels/paper_ship.csv")
    assert v.beam == 9.0
    m = map_vessel(v, "paper")
    r = tune_vessel(m)
    d = physical_design(m, r.params, r.band)
    assert d.u_tube["period"] == pytest.approx(d.T_a, rel=1e-12) and d.u_tube["mass"] == 28.8e3
    assert d.u_tube["level"] == pytest.approx(d.stroke * d.u_tube["level_per_stroke"], rel=1e-12)
    assert not d.u_tube["runs_dry"]
    steep = map_vessel(v.replace(wave_height=12.0), "paper")
    d12 = physical_design(steep, r.params.replace(eps=steep.eps), r.band)
    assert d12.u_tube["runs_dry"] and d12.u_tube["level_max"] >= d12.u_tube["h_r"]
    assert physical_design(map_vessel(v.replace(beam=None), "paper"), r.params, r.band).u_tube is None
