"""Vessels: the data of one vessel or loading condition in SI (:mod:`.data`), its mapping
to a model's dimensionless parameters (:mod:`.mapping`, paper Section 3), and the U-tube
tank that realises a tuned transverse absorber (:mod:`.utank`)."""

from .data import G, TuningBounds, Vessel, VesselRow
from .mapping import Scales, VesselMapping, map_vessel, vessel_excitation

__all__ = ["Vessel", "TuningBounds", "VesselRow", "VesselMapping", "Scales", "map_vessel", "vessel_excitation", "G"]
