"""I/O at the boundary: vessel files in, units converted to SI, located errors."""

from .vessels import read_vessels, template_header

__all__ = ["read_vessels", "template_header"]
