"""The dimensionless excitation spectrum S_ε(η) that drives the models in irregular seas.

In the paper's normalisation (ε = moment/(I ω0²), η = ω/ω0) a roll-moment spectrum S_M(ω)
becomes S_ε(η) = S_M(ηω0)·ω0/(Iω0²)² (:func:`~stabilizer.waves.spectra.excitation_spectrum`);
:class:`Excitation` wraps it, or a white-noise level, with the points where quadratures
should be split.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Excitation", "white_noise"]


@dataclass(frozen=True)
class Excitation:
    """A dimensionless excitation spectrum S_ε(η) (one-sided, per unit η).

    ``white`` gives a constant level (white noise); otherwise ``function(eta)``. ``peak`` is
    where the spectrum peaks (η), used to split quadratures.
    """

    function: object = None
    white: float | None = None
    peak: float | None = None
    label: str = ""
    #: η where the spectrum has kinks (a tabulated moment's points), to split quadratures at
    breaks: tuple = ()

    def __call__(self, eta):
        eta = np.asarray(eta, dtype=float)
        if self.white is not None:
            return np.full_like(eta, self.white)
        return self.function(eta)


def white_noise(level: float = 1.0) -> Excitation:
    """White-noise excitation with S_ε(η) = level."""
    return Excitation(white=float(level), label=f"white noise, S = {level:g}")
