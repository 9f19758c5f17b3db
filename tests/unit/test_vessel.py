"""Unit tests of the pure vessel mapping (stabilizer.vessel)."""

import math
from dataclasses import replace

import pytest

from stabilizer.errors import InputError
from stabilizer.vessel import G, Vessel, VesselRow, map_vessel
SHIP = dict(name="ship", system="I", displacement=936e3, KG=3.69, KM=4.42, roll_inertia=12655e3,
            roll_period=8.63, wave_moment=163e3, absorber_mass=28.8e3, absorber_KG=1.56,
            roll_damping_ratio=0.05)


def problems(**changes):
    with pytest.raises(InputError) as info:
        VesselRow.from_fields(**{**SHIP, **changes})
    return {p.column: p for p in info.value.problems}


def test_mapping_formulas():
    v = Vessel(**SHIP, absorber_damping_ratio=0.1, absorber_period=8.0, wave_height=2.0)
    m = map_vessel(v, "paper")
    w0 = 2 * math.pi / 8.63
    assert m.omega0 == pytest.approx(w0, rel=1e-15)
    assert m.GM == pytest.approx(4.42 - 3.69, rel=1e-14)
    assert m.mu == pytest.approx(28.8 / 936, rel=1e-15)
    assert m.alpha == pytest.approx((3.69 - 1.56) / (4.42 - 3.69), rel=1e-14)
    assert m.eps == pytest.approx(163e3 * 2.0 / (12655e3 * w0**2), rel=1e-14)
    assert m.kappa0 == 0.1
    assert m.Q == pytest.approx(8.63 / 8.0, rel=1e-15)
    assert m.kappa == pytest.approx(2 * 0.1 * m.Q, rel=1e-15)
    assert m.scales.moment == pytest.approx(12655e3 * w0**2, rel=1e-15)
    assert v.GM_period == pytest.approx(12655e3 * w0**2 / (936e3 * G), rel=1e-15)
    p = m.params()
    assert (p.eps, p.mu, p.alpha, p.kappa0, p.kappa, p.Q) == (m.eps, m.mu, m.alpha, m.kappa0, m.kappa, m.Q)


def test_params_needs_kappa_when_data_has_none():
    m = map_vessel(Vessel(**SHIP), "paper")
    assert m.Q is None and m.kappa is None
    with pytest.raises(ValueError, match="absorber_damping_ratio"):
        m.params()
    p = m.params(kappa=0.1)
    assert p.Q == 1.0  # the paper's tuning rule for System I
    assert map_vessel(Vessel(**{**SHIP, "system": "II"}), "paper").params(kappa=0.1).Q == 2.0


@pytest.mark.parametrize("field, value, words", [
    ("KM", 3.0, "KM must exceed KG"),
    ("KM", 3.69, "KM must exceed KG"),
    ("displacement", 0.0, "> 0"),
    ("roll_inertia", -1.0, "> 0"),
    ("roll_period", 0.0, "> 0"),
    ("absorber_mass", 0.0, "> 0"),
    ("roll_damping_ratio", -0.01, "≥ 0"),
    ("absorber_KG", -0.1, "below the keel"),
    ("KG", -1.0, "below the keel"),
    ("wave_moment", -5.0, "must be > 0"),
    ("wave_moment", 0.0, "must be > 0"),
    ("system", "III", "I, II and tmd"),
    ("gm_source", "guess", "hydrostatic"),
    ("name", "  ", "non-empty"),
    ("roll_period", math.nan, "finite"),
    ("KG", math.inf, "finite"),
])
def test_impossible_data_is_an_error_naming_the_field(field, value, words):
    found = problems(**{field: value})
    assert field in found
    assert words in found[field].message
    assert found[field].value == value or (isinstance(value, float) and math.isnan(value))


def test_all_problems_reported_at_once():
    found = problems(displacement=-1.0, roll_period=0.0, absorber_KG=-2.0)
    assert {"displacement", "roll_period", "absorber_KG"} <= set(found)


def test_heavy_high_absorber_without_restoring_moment():
    found = problems(absorber_mass=468e3, absorber_KG=40.0)
    assert "restoring moment" in found["absorber_KG"].message


@pytest.mark.parametrize("changes, field, words", [
    (dict(roll_damping_ratio=5.0), "roll_damping_ratio", "a percentage needs the unit [%]"),
    (dict(absorber_damping_ratio=3.0), "absorber_damping_ratio", "not plausible"),
    (dict(KG=3690.0, KM=4420.0), "KG", "mm written as m"),
    (dict(roll_period=8630.0), "roll_period", "not plausible"),
    (dict(absorber_mass=936e3), "absorber_mass", "must be below the displacement"),
    (dict(Hs=2.0), "Hs", "Tp is missing"),
    (dict(Q_min=1.2, Q_max=0.8), "Q_max", "must exceed Q_min"),
    (dict(alpha_max=9.0), "alpha_max", "below the keel"),
    (dict(spectrum="bretschneider", Hs=2.0, Tp=8.0), "spectrum", "valid spectra"),
    (dict(gamma=3.0, spectrum="pm", Hs=2.0, Tp=8.0), "gamma", "has none"),
])
def test_absurd_and_inconsistent_values(changes, field, words):
    found = problems(**changes)
    assert field in found and words in found[field].message, {k: p.message for k, p in found.items()}


def test_whole_numbers_are_cast_to_float():
    v = Vessel(**{**SHIP, "displacement": 936000, "KG": 4, "KM": 5})
    assert type(v.displacement) is float and type(v.KG) is float


@pytest.mark.parametrize("changes, words", [
    (dict(KM=4.32), "differ by 16%"),
    (dict(absorber_KG=4.6), "above the metacentre"),
    (dict(absorber_KG=3.5), "Figure 3"),
    (dict(absorber_mass=2e3), "outside the usual"),
    (dict(absorber_mass=100e3), "outside the usual"),
    (dict(roll_damping_ratio=0.0), "unbounded"),
    (dict(roll_damping_ratio=0.01), "exceeds 15°"),
    (dict(absorber_damping_ratio=1.5), "percentage"),
    (dict(system="II", absorber_mass=5e3, absorber_KG=3.9), "α = -0.29 < 0"),
])
def test_warnings_name_the_values(changes, words):
    warnings = map_vessel(Vessel(**{**SHIP, **changes}), "paper").warnings
    assert any(words in w for w in warnings), warnings


def test_consistent_ship_has_no_warnings():
    assert map_vessel(Vessel(**SHIP), "paper").warnings == ()


def test_gm_source_period_uses_inertia_and_period():
    v = Vessel(**{**SHIP, "KM": 4.32, "gm_source": "period"})
    assert v.GM == pytest.approx(v.GM_period, rel=0)
    assert replace(v, gm_source="hydrostatic").GM == pytest.approx(0.63, abs=1e-12)
