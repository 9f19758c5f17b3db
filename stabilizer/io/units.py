"""Units at the boundary: a pint registry with the aliases naval architects write.

Inside the package everything is SI (kg, m, s, N·m, rad). This module is imported
only by the I/O layer; pint is not needed below it.
"""

from __future__ import annotations

import functools
import re

__all__ = ["registry", "to_si", "UnitProblem", "DIMENSIONS"]

#: each kind of column: its SI unit (which fixes the dimension), examples, and a noun
DIMENSIONS = {
    "mass": ("kg", "t, kg, LT", "a mass"),
    "length": ("m", "m, ft", "a length"),
    "inertia": ("kg * m ** 2", "t*m^2, kg*m^2", "a moment of inertia"),
    "time": ("s", "s", "a time"),
    "moment": ("N * m", "kN*m, kNm, MN*m", "a moment"),
    "dimensionless": ("", "-, %", "a dimensionless ratio"),
    "rate": ("1 / s", "rad/s, 1/s, Hz", "a frequency"),
    "force": ("N", "kN*m/m, kNm/m, MN*m/m", "a moment per metre"),
    "density": ("kg / m ** 3", "kg/m^3, t/m^3", "a density"),
}

# Aliases pint lacks or reads wrongly. Plain pint parses "kNm" silently as something
# of dimension length/mass; define it explicitly as kilonewton-metre.
_DEFINITIONS = [
    "kNm = kilonewton * meter",
    "MNm = meganewton * meter",
    "Nm = newton * meter",
    "LT = long_ton",
]


class UnitProblem(ValueError):
    """A unit that does not parse, or has the wrong dimension."""


@functools.lru_cache(maxsize=1)
def registry():
    """The shared pint UnitRegistry (built once, on first use)."""
    import pint

    ureg = pint.UnitRegistry()
    for definition in _DEFINITIONS:
        ureg.define(definition)
    return ureg


#: an exponent operator and what follows it
_EXPONENT = re.compile(r"(\*\*|\^)\s*(\(?)\s*([-+]?\s*(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?)?")
#: superscript digits and signs (pint reads m² as m**2) and their plain forms
_SUPERSCRIPTS = re.compile("[⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺]+")
_PLAIN = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+")
#: the longest unit text and the largest exponent a unit may have (m**12 is far beyond any physical unit)
MAX_UNIT_CHARS, MAX_EXPONENT = 64, 12


def _plain_exponents(text: str, examples: str) -> None:
    """UnitProblem for a unit the parser could not evaluate in reasonable time or memory: too long,
    an exponent that is not a plain number, above :data:`MAX_EXPONENT`, or chained (m**9**9**9
    would be 9**387420489 to pint)."""
    if len(text) > MAX_UNIT_CHARS:
        raise UnitProblem(f"a unit of {len(text)} characters; a unit has at most {MAX_UNIT_CHARS}, e.g. {examples}")
    original, text = text, _SUPERSCRIPTS.sub(lambda m: "**" + m.group(0).translate(_PLAIN), text)  # as pint reads them
    for m in _EXPONENT.finditer(text):
        before = text[:m.start()].rstrip()
        if before.endswith(")"):  # the base is a group: it must not hold an exponent of its own
            depth, i = 0, len(before) - 1
            while i >= 0:
                depth += {")": 1, "(": -1}.get(before[i], 0)
                if depth == 0:
                    break
                i -= 1
            if re.search(r"\*\*|\^", before[i:]):
                raise UnitProblem(f"unit {original!r}: an exponent of a group with an exponent inside; write one "
                                  "exponent per unit, e.g. m**2")
        if m.group(3) is None:
            raise UnitProblem(f"unit {original!r}: an exponent must be a plain number, e.g. m**2")
        if not abs(float(m.group(3).replace(" ", ""))) <= MAX_EXPONENT:
            raise UnitProblem(f"unit {original!r}: exponent {m.group(3)} is out of range; exponents of a unit are "
                              f"at most {MAX_EXPONENT} in size, e.g. m**2")
        rest = text[m.end():].lstrip().lstrip(")").lstrip()
        if rest.startswith(("**", "^")):
            raise UnitProblem(f"unit {original!r}: chained exponents; write one exponent per unit, e.g. m**2")


@functools.lru_cache(maxsize=256)
def to_si(unit: str, kind: str) -> float:
    """Factor converting a value in ``unit`` to SI, checking the dimension ``kind``.

    ``unit`` may be empty or ``-`` for dimensionless quantities.

    Raises
    ------
    UnitProblem
        If the unit is unknown or of the wrong dimension; the message says what is valid.
    """
    import pint

    expected, examples, noun = DIMENSIONS[kind]
    text = unit.strip()
    if text in ("", "-"):
        if kind == "dimensionless":
            return 1.0
        raise UnitProblem(f"a unit is required for {noun}, e.g. {examples}")
    _plain_exponents(text, examples)
    ureg = registry()
    try:
        quantity = ureg.Quantity(1.0, text.replace("·", "*"))
    except Exception:  # pint raises many kinds (even ZeroDivisionError) on odd text
        raise UnitProblem(f"unknown unit {text!r}: expected a unit of {noun[2:]} such as {examples}") from None
    want = ureg.Quantity(1.0, expected).dimensionality
    if quantity.dimensionality != want:
        got = str(quantity.dimensionality) or "dimensionless"
        raise UnitProblem(
            f"unit {text!r} has dimension {got}, but {noun} is needed, e.g. {examples}"
        )
    try:
        factor = float(quantity.to_base_units().magnitude)
    except pint.errors.PintError:  # offset units and the like
        raise UnitProblem(f"unit {text!r} cannot be converted to SI") from None
    if not (factor > 0.0 and factor < float("inf")):
        raise UnitProblem(f"unit {text!r} has a non-positive or infinite scale; write a plain unit such as {examples}")
    return factor
