"""Absorber models: System I, System II and the classical TMD limit.

Each is a stateless object sharing the :class:`System` protocol; look one up by its
command-line name with :func:`get_system`.
"""

from ._base import Branches, System
from .system_i import SYSTEM_I, SystemI
from .system_ii import SYSTEM_II, SystemII
from .tmd import TMD, TunedMassDamper

__all__ = ["System", "Branches", "SYSTEM_I", "SYSTEM_II", "TMD", "SystemI", "SystemII",
           "TunedMassDamper", "SYSTEMS", "get_system"]

#: the models by their command-line names
SYSTEMS: dict[str, System] = {s.name: s for s in (SYSTEM_I, SYSTEM_II, TMD)}


def get_system(name: str) -> System:
    """The model called ``name`` ("I", "II" or "tmd"; case-insensitive; 1 and 2 accepted).

    Raises
    ------
    ValueError
        Naming the value and the valid choices.
    """
    key = str(name).strip()
    aliases = {"1": "I", "2": "II", "i": "I", "ii": "II", "tmd": "tmd"}
    key = aliases.get(key.lower(), key)
    try:
        return SYSTEMS[key]
    except KeyError:
        raise ValueError(f"unknown system {name!r}: valid are I, II, tmd") from None
