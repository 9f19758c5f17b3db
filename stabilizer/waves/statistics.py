"""Short-term roll statistics: σ, significant amplitude, most probable maximum, criteria.

Rayleigh-distributed amplitudes of a narrow-band Gaussian response (Longuet-Higgins 1952):
the probability that one amplitude exceeds a is exp(−a²/2σ²), the most probable maximum in N
cycles is σ√(2 ln N). RMS roll limits are NORDFORSK's (1987), as quoted by Fossen (2011) and
Perez (2005); see docs/references.md. Pure (math only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

__all__ = ["CRITERIA", "RollStatistics", "roll_statistics", "rayleigh_exceedance", "most_probable_maximum",
           "criterion_value"]

#: RMS roll limits [deg] (NORDFORSK 1987, as quoted by Fossen 2011 and Perez 2005)
CRITERIA = {
    "merchant ship": 6.0, "naval vessel": 4.0, "fast small craft": 4.0, "light manual work": 6.0,
    "heavy manual work": 4.0, "intellectual work": 3.0, "transit passengers": 2.5, "cruise liner": 2.0,
}


def criterion_value(criterion) -> tuple[str, float]:
    """(label, RMS limit in degrees) from a criterion name of :data:`CRITERIA` or a number.

    Raises
    ------
    ValueError
        For an unknown name or a limit that is not a positive number of degrees.
    """
    if criterion is None:
        return "merchant ship", CRITERIA["merchant ship"]
    if isinstance(criterion, (int, float)):
        return f"{criterion:g}° (user)", float(criterion)
    key = str(criterion).strip().lower()
    if key in CRITERIA:
        return key, CRITERIA[key]
    try:
        value = float(key)
    except ValueError:
        raise ValueError(f"unknown criterion {criterion!r}: give an RMS limit in degrees or one of "
                         f"{', '.join(CRITERIA)}") from None
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"criterion {criterion!r} is invalid: an RMS roll limit must be > 0 degrees")
    return f"{value:g}° (user)", value


@dataclass(frozen=True)
class RollStatistics:
    """Short-term roll statistics of one response (angles in degrees)."""

    sigma_roll_deg: float
    significant_roll_deg: float
    mpm_roll_deg: float
    cycles: float
    zero_crossing_period: float | None
    criterion_deg: float | None = None
    passed: bool | None = None
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"sigma_roll_deg": self.sigma_roll_deg, "significant_roll_deg": self.significant_roll_deg,
                "mpm_roll_deg": self.mpm_roll_deg, "criterion_deg": self.criterion_deg, "pass": self.passed,
                "cycles": self.cycles, "zero_crossing_period": self.zero_crossing_period, **self.extra}


def most_probable_maximum(sigma, cycles):
    """Rayleigh most probable maximum in N cycles: σ sqrt(2 ln N)."""
    return sigma * math.sqrt(2.0 * math.log(max(cycles, 1.0 + 1e-12)))


def rayleigh_exceedance(sigma, amplitude):
    """Probability that one roll amplitude (peak) exceeds ``amplitude``: exp(−a²/(2σ²))."""
    return math.exp(-(amplitude**2) / (2.0 * sigma**2)) if sigma > 0 else 0.0


def roll_statistics(sigma_rad, *, m2_rad=None, omega0=None, duration_s=3 * 3600.0, cycles=None,
                    criterion_deg=None) -> RollStatistics:
    """σ, significant amplitude 2σ, most probable maximum, pass/fail against an RMS limit.

    The number of cycles is ``cycles``, or duration / Tz with the response's zero-crossing
    period Tz = 2π sqrt(m0/m2) (from ``m2_rad``, the variance of the roll rate in η units,
    and ω0), or duration × ω0/(2π) if m2 is not given.
    """
    sigma_deg = math.degrees(sigma_rad)
    tz = None
    if cycles is None:
        if m2_rad is not None and m2_rad > 0 and omega0:
            tz = 2 * math.pi * math.sqrt(sigma_rad**2 / m2_rad) / omega0
        else:
            tz = 2 * math.pi / omega0 if omega0 else None
        cycles = duration_s / tz if tz else 1000.0
    mpm = most_probable_maximum(sigma_deg, cycles)
    passed = None if criterion_deg is None else bool(sigma_deg <= criterion_deg)
    return RollStatistics(sigma_deg, 2 * sigma_deg, mpm, float(cycles), tz, criterion_deg, passed)
