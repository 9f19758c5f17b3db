"""The paper's Section 3: vessel data mapped to the dimensionless parameters.

Source: Section 3.1 (U-tank ship: μ = 0.031, α = 2.9, ε = 0.024, ω0 = 0.728 rad/s,
l = 0.73 m, l0 = 2.13 m) and Section 3.2 (TLP: μ = 0.010, α = 1.69, ε = 0.0068,
ω0 = 0.383 rad/s, l = GM = 18.8 m, l0 = 31.8 m). Tolerance: half a unit in the last
printed digit.
"""

from pathlib import Path

import pytest

from stabilizer.io import read_vessels
from stabilizer.vessel import map_vessel
VESSELS = Path(__file__).resolve().parents[2] / "vessels"


def printed(value: str):
    """A printed number and its half-unit-in-the-last-digit tolerance."""
    decimals = len(value.split(".")[1]) if "." in value else 0
    return float(value), 0.5 * 10.0**-decimals


CASES = {
    "paper_ship.csv": {"mu": "0.031", "alpha": "2.9", "eps": "0.024", "omega0": "0.728", "GM": "0.73",
                       "l0": "2.13"},
    "paper_tlp.csv": {"mu": "0.010", "alpha": "1.69", "eps": "0.0068", "omega0": "0.383", "GM": "18.8",
                      "l0": "31.8"},
}


@pytest.mark.parametrize("file", sorted(CASES))
def test_vessel_maps_to_printed_values(file):
    (vessel,) = read_vessels(VESSELS / file)
    mapping = map_vessel(vessel, "paper").to_dict()
    for key, text in CASES[file].items():
        value, tol = printed(text)
        assert mapping[key] == pytest.approx(value, abs=tol), f"{file}: {key}"


def test_ship_data_is_inconsistent_as_printed():
    """The printed ship has KM − KG = 0.63 m but uses l = GM = 0.73 m, the GM implied by
    I and T0. With the hydrostatic GM, α would be 3.4, not the printed 2.9; the mapping
    warns, naming both values."""
    (ship,) = read_vessels(VESSELS / "paper_ship.csv")
    assert ship.gm_source == "period"
    assert ship.GM_hydrostatic == pytest.approx(0.63, abs=1e-9)
    assert ship.GM_period == pytest.approx(0.73, abs=0.005)

    hydro = map_vessel(ship.replace(gm_source="hydrostatic"), "paper")
    assert hydro.alpha == pytest.approx(3.38, abs=0.005)
    (warning,) = map_vessel(ship, "paper").warnings
    assert "0.630 m" in warning and "0.731 m" in warning


def test_tlp_data_is_consistent():
    (tlp,) = read_vessels(VESSELS / "paper_tlp.csv")
    assert abs(tlp.GM_hydrostatic - tlp.GM_period) / tlp.GM < 0.01
    assert map_vessel(tlp, "paper").warnings == ()
