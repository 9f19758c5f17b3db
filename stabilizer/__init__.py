"""stabilizer: design of passive roll stabilisers and dynamic absorbers.

The physics is that of the paper "Dynamic absorbers for an externally excited
pendulum" (J. Sound Vib., 2000): System I (transversal absorber, U-tank), System II
(axial absorber, TLP damper), and the classical tuned-mass-damper limit.

Attributes are loaded lazily so that ``import stabilizer`` (and the command line's
``--help``) does not pay for numpy, scipy or pandas.
"""

from __future__ import annotations

import importlib

try:  # pragma: no cover - trivial
    from importlib.metadata import PackageNotFoundError, version

    __version__ = version("stabilizer")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.0.0+unknown"

_LAZY = {
    "Params": "stabilizer.params",
    "ParameterError": "stabilizer.params",
    "SYSTEM_I": "stabilizer.systems",
    "SYSTEM_II": "stabilizer.systems",
    "TMD": "stabilizer.systems",
    "get_system": "stabilizer.systems",
    "frequency_response": "stabilizer.response",
    "FrequencyResponse": "stabilizer.response",
    "Vessel": "stabilizer.vessel",
    "VesselMapping": "stabilizer.vessel",
    "map_vessel": "stabilizer.vessel",
    "read_vessels": "stabilizer.io",
}

__all__ = ["__version__", *_LAZY]


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'stabilizer' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
