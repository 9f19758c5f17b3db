"""The registry of models: names to model objects, and the plug-in interface.

A model is found by its name (``"I"``, ``"II"``, ``"tmd"``), or by the absorber system a
vessel file names and a dynamics family (:func:`resolve`). The built-in models are imported
on first use; others are added with :func:`register` (a model defined anywhere, e.g. a test
or a script) or through the ``stabilizer.models`` entry-point group of an installed package,
whose entries name a model object (``"mypkg.models:MY_MODEL"``).

Standard library only: the command line asks the registry for names and parameter
specifications without loading numpy.
"""

from __future__ import annotations

import importlib

__all__ = ["register", "unregister", "get_model", "resolve", "names", "systems", "families", "loaded",
           "parameter_sets", "parameter_options", "ENTRY_POINTS"]

#: the entry-point group through which installed packages add models
ENTRY_POINTS = "stabilizer.models"

#: the built-in models: name -> (module, attribute, system, family)
_BUILTIN = {
    "I": ("stabilizer.models.system_i", "SYSTEM_I", "I", "paper"),
    "II": ("stabilizer.models.system_ii", "SYSTEM_II", "II", "paper"),
    "tmd": ("stabilizer.models.tmd", "TMD", "tmd", "paper"),
    "I-ship": ("stabilizer.models.ship", "SHIP_I", "I", "ship"),
    "II-ship": ("stabilizer.models.ship", "SHIP_II", "II", "ship"),
}

#: spellings of the built-in systems that the command line and vessel files accept
_ALIASES = {"1": "I", "2": "II", "i": "I", "ii": "II", "tmd": "tmd"}

_models: dict = {}  # name -> model object (built-ins once imported, and registered ones)
_extra: dict = {}  # name -> (system, family) of registered models
_entry_points_loaded = False


def register(model, *, replace: bool = False):
    """Add ``model`` to the registry under ``model.name`` and return it.

    Parameters
    ----------
    model : Model
        It must have ``name``, ``system``, ``family`` and ``params_type`` (see
        :class:`~stabilizer.models.base.Model`); its system and family must not clash with
        another model's.
    replace : bool
        Replace a model registered under the same name.

    Raises
    ------
    ValueError
        If the name (or the system and family) is taken and ``replace`` is false.
    """
    name, system, family = str(model.name), str(model.system), str(model.family)
    taken = {k: v for k, v in _entries().items() if k != name or not replace}
    if not replace and name in taken:
        raise ValueError(f"a model called {name!r} is already registered")
    clash = [k for k, (s, f) in taken.items() if (s, f) == (system, family) and k != name]
    if clash:
        raise ValueError(f"model {name!r}: system {system!r} with family {family!r} is already model {clash[0]!r}")
    _models[name] = model
    _extra[name] = (system, family)
    return model


def unregister(name: str) -> None:
    """Remove a model added with :func:`register` (built-ins stay)."""
    _extra.pop(name, None)
    if name not in _BUILTIN:
        _models.pop(name, None)


def _load_entry_points() -> None:
    global _entry_points_loaded
    if _entry_points_loaded:
        return
    _entry_points_loaded = True
    from importlib.metadata import entry_points

    for ep in entry_points(group=ENTRY_POINTS):
        model = ep.load()
        if model.name not in _entries():
            register(model)


def _entries() -> dict:
    """name -> (system, family) of every known model, built-ins first."""
    out = {name: (system, family) for name, (_, _, system, family) in _BUILTIN.items()}
    out.update(_extra)
    return out


def get_model(name):
    """The model called ``name`` (built-in names are case-insensitive; 1 and 2 are accepted).

    Parameters
    ----------
    name : str or Model
        A registry name; a model object is returned as it is.

    Raises
    ------
    ValueError
        Naming the value and the valid choices.
    """
    if not isinstance(name, str):
        return name
    key = name.strip()
    key = _ALIASES.get(key.lower(), key)
    if key not in _entries():
        _load_entry_points()
    if key in _models:
        return _models[key]
    if key in _BUILTIN:
        module, attribute, _, _ = _BUILTIN[key]
        model = getattr(importlib.import_module(module), attribute)
        _models[key] = model
        return model
    raise ValueError(f"unknown system {name!r}: valid are {', '.join(systems())}")


def resolve(system: str, family: str | None = None, prefer: str = "paper"):
    """The model of absorber ``system`` in dynamics ``family``.

    Parameters
    ----------
    system : str
        The absorber system as a vessel file's ``system`` column names it (I, II, tmd, ...).
    family : str, optional
        The dynamics family; default the system's ``prefer`` model, else its ``paper`` model,
        else its only one.
    prefer : str
        The family taken when ``family`` is None (vessel rows prefer ``ship``).

    Raises
    ------
    ValueError
        For an unknown system, or a family the system has no model in (naming the valid ones).
    """
    key = _ALIASES.get(str(system).strip().lower(), str(system).strip())
    entries = _entries()
    if not any(s == key for s, _ in entries.values()):
        _load_entry_points()
        entries = _entries()
    found = {f: n for n, (s, f) in entries.items() if s == key}
    if not found:
        raise ValueError(f"unknown system {system!r}: valid are {', '.join(systems())}")
    if family is None:
        family = prefer if prefer in found else "paper" if "paper" in found else next(iter(found))
    if family not in found:
        raise ValueError(f"system {key} has no {family!r} model: valid are {', '.join(found)}")
    return get_model(found[family])


def names() -> list[str]:
    """Every model name, built-ins first."""
    return list(_entries())


def systems() -> list[str]:
    """Every absorber system with a model, built-ins first (each once)."""
    return list(dict.fromkeys(s for s, _ in _entries().values()))


def families() -> list[str]:
    """Every dynamics family with a model (each once)."""
    return list(dict.fromkeys(f for _, f in _entries().values()))


def loaded() -> list:
    """The model objects registered with :func:`register` (not the built-ins)."""
    return [_models[name] for name in _extra if name in _models]


def parameter_sets() -> list:
    """The parameter-set classes the command line offers options for: the built-ins' (from
    the standard-library module :mod:`stabilizer.models.parameters`) and registered models'."""
    from . import parameters

    out = list(parameters.BUILTIN_SETS)
    for model in loaded():
        if model.params_type not in out:
            out.append(model.params_type)
    return out


def parameter_options() -> list:
    """Every model parameter the command line offers, once per option (the first set's wins)."""
    seen = {}
    for cls in parameter_sets():
        for par in cls.SPEC:
            seen.setdefault(par.cli_option, par)
    return list(seen.values())
