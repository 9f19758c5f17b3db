"""I/O at the boundary: vessel files in, units converted to SI, located errors."""

from .columns import template_header
from .vessels import Rejected, VesselFile, load_vessels, read_vessels

__all__ = ["read_vessels", "load_vessels", "VesselFile", "Rejected", "template_header"]
