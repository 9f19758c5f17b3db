"""The response models: System I, System II, the classical TMD, their ship-consistent forms, and any
registered plug-in.

Each model is a stateless object with the :class:`~stabilizer.models.base.Model` interface;
look one up with :func:`get_model` (by name) or :func:`resolve` (by absorber system and
dynamics family), add one with :func:`register`.

Attributes are loaded lazily: the registry and the parameter specifications need only the
standard library (the command line's ``--help`` reads them without numpy).
"""

from __future__ import annotations

import importlib

_LAZY = {
    "Model": "base", "Branches": "base", "NLPResponse": "base", "LinearModel": "linear",
    "Certificate": "certificate", "certify": "certificate",
    "Parameter": "parameters", "ParameterSet": "parameters", "ParameterError": "parameters", "Params": "parameters",
    "get_model": "registry", "resolve": "registry", "register": "registry", "unregister": "registry",
    "names": "registry", "systems": "registry",
    "SYSTEM_I": "system_i", "SystemI": "system_i", "SYSTEM_II": "system_ii", "SystemII": "system_ii",
    "TMD": "tmd", "TunedMassDamper": "tmd", "ShipParams": "parameters",
    "SHIP_I": "ship", "ShipSystemI": "ship", "SHIP_II": "ship", "ShipSystemII": "ship",
}

__all__ = list(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
