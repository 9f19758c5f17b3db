"""The vessel columns are declared once (stabilizer.vessel.schema): every table of columns agrees with it."""

import dataclasses

from stabilizer.io.columns import EXAMPLES, FIELDS, template_header
from stabilizer.vessel import schema
from stabilizer.vessel.data import SEA_FIELDS, TuningBounds, Vessel, VesselRow
from stabilizer.vessel.damping import LOSS_FIELDS, Losses
from stabilizer.vessel.ikeda import IKEDA_FIELDS
from stabilizer.vessel.tanks import TANK_FIELDS


def test_every_data_field_is_a_declared_column_and_every_column_is_read():
    """The dataclasses' fields are schema columns (nothing undeclared is stored), and a row that names every
    column is refused only for its values, never for an unknown column."""
    declared = set(schema.COLUMNS)
    stored = {f.name for f in dataclasses.fields(Vessel)} - {"equivalent_absorber"}
    stored |= {f.name for f in dataclasses.fields(TuningBounds)}
    assert stored <= declared
    try:  # an unknown name raises TypeError before any value is looked at; every declared one is read
        VesselRow.from_fields(**dict.fromkeys(declared))
    except TypeError as exc:
        raise AssertionError(f"a declared column is not read: {exc}") from None
    except Exception:  # noqa: BLE001 - the empty values are refused as values
        pass
    try:
        VesselRow.from_fields(**dict.fromkeys(declared), not_a_column=1.0)
    except TypeError as exc:
        assert "not_a_column" in str(exc)
    else:
        raise AssertionError("an undeclared column was accepted")


def test_the_groups_and_tables_are_the_schema():
    assert SEA_FIELDS == schema.group("sea") == ("spectrum", "Hs", "Tp", "gamma")
    assert TANK_FIELDS == schema.group("tank") and IKEDA_FIELDS == schema.group("ikeda")
    assert set(LOSS_FIELDS) == set(Losses().to_dict()) == set(schema.group("loss"))
    assert list(FIELDS) == list(EXAMPLES) == list(schema.COLUMNS)
    assert all(c.example for c in schema.COLUMNS.values())  # the template's explanation sheet has one each
    assert len(template_header()) == len(schema.COLUMNS)
    assert {k for k, (_, required, _) in FIELDS.items() if required} == \
        {"name", "system", "displacement", "KG", "KM", "roll_inertia", "roll_period", "wave_moment"}


def test_validity_comes_from_the_schema():
    """A positive column refused at 0, a plausibility limit refused above it, each naming its column."""
    base = dict(name="s", system="I", displacement=936e3, KG=3.69, KM=4.42, roll_inertia=12655e3, roll_period=8.63,
                wave_moment=163e3, absorber_mass=28.8e3, absorber_KG=1.56, roll_damping_ratio=0.05)
    Vessel(**base)
    for name in schema.POSITIVE:
        if name in base or name in ("wave_height", "absorber_period", "depth", "beam"):
            try:
                Vessel(**{**base, name: 0.0})
            except Exception as exc:  # noqa: BLE001
                assert name in str(exc) and "must be > 0" in str(exc)
            else:
                raise AssertionError(f"{name} = 0 accepted")
    for name, (limit, _) in schema.PLAUSIBLE_LIMITS.items():
        if name in {f.name for f in dataclasses.fields(Vessel)} and name not in ("KM", "depth", "absorber_KG"):
            try:
                Vessel(**{**base, name: 2.0 * limit})
            except Exception as exc:  # noqa: BLE001
                assert name in str(exc)
            else:
                raise AssertionError(f"{name} = {2 * limit:g} accepted")


def test_every_numeric_column_has_a_unit_in_the_report_and_the_json():
    from stabilizer.pipelines.report import VESSEL_FACTORS, VESSEL_SI_UNITS, VESSEL_UNITS

    numeric = set(schema.numeric())
    assert set(VESSEL_UNITS) == set(VESSEL_SI_UNITS) == numeric
    assert VESSEL_UNITS["tank_density"] == "kg/m³" and VESSEL_UNITS["beam"] == "m"
    assert VESSEL_FACTORS == {"displacement": 1e-3, "roll_inertia": 1e-3, "wave_moment": 1e-3, "absorber_mass": 1e-3}
