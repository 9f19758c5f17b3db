"""Irregular seas: spectra and sea states (:mod:`.spectra`), the dimensionless excitation
spectrum (:mod:`.excitation`) and short-term roll statistics (:mod:`.statistics`)."""

from .excitation import Excitation, white_noise
from .spectra import SPECTRA, MomentTable, ScatterDiagram, Seaway, excitation_spectrum, tabulated_moment
from .statistics import CRITERIA, RollStatistics, criterion_value, roll_statistics

__all__ = ["Seaway", "ScatterDiagram", "MomentTable", "SPECTRA", "excitation_spectrum", "tabulated_moment",
           "Excitation", "white_noise", "CRITERIA", "RollStatistics", "roll_statistics", "criterion_value"]
