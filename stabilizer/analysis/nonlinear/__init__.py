"""The full nonlinear equations (3) and (14): time-domain steady states, periodic orbits,
and how far the harmonic balance is from them."""

from .simulate import SimulationResult, simulate

__all__ = ["simulate", "SimulationResult"]
