"""Tuning of the absorber (Q, κ, α) by CasADi + IPOPT, certified over the continuous band."""

from .certify import Certificate, certify
from .nlp import Condition
from .optimise import Bounds, TuningResult, default_bounds, tune

__all__ = ["tune", "TuningResult", "Bounds", "default_bounds", "Condition", "certify", "Certificate"]
