"""The small protocol that System I, System II and the classical TMD share."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from ..params import Params

__all__ = ["System", "Branches", "routh_hurwitz_quartic"]


@dataclass(frozen=True)
class Branches:
    """Harmonic-balance solutions at a batch of frequencies.

    All arrays have shape ``(N, K)``: ``N`` frequencies, ``K`` the system's maximum
    number of coexisting solutions (1 for the linear models, 3 for System II).
    Unused slots are NaN (``stable`` is False there). Solutions are sorted by
    ascending ``R`` along the last axis.

    Attributes
    ----------
    R : ndarray
        Pendulum (roll) amplitude [rad].
    r : ndarray
        Absorber amplitude, in units of ``l`` (first harmonic for System I,
        second harmonic for System II).
    w0 : ndarray
        Absorber mean displacement, in units of ``l`` (0 for the linear models).
    stable : ndarray of bool
        Whether the steady state is asymptotically stable.
    """

    R: np.ndarray
    r: np.ndarray
    w0: np.ndarray
    stable: np.ndarray

    @property
    def count(self) -> np.ndarray:
        """Number of solutions at each frequency, shape ``(N,)``."""
        return np.sum(~np.isnan(self.R), axis=-1)


def routh_hurwitz_quartic(a1, a2, a3, a4):
    """Asymptotic stability of λ⁴ + a1 λ³ + a2 λ² + a3 λ + a4 (all roots Re λ < 0).

    The Routh–Hurwitz conditions for a quartic: a1 > 0, a3 > 0, a4 > 0 and
    a1·a2·a3 > a3² + a1²·a4. Vectorised; NaN inputs give False.
    """
    with np.errstate(invalid="ignore"):
        return (a1 > 0) & (a3 > 0) & (a4 > 0) & (a1 * a2 * a3 > a3 * a3 + a1 * a1 * a4)


class System(ABC):
    """A dynamic-absorber model: full equations of motion plus harmonic balance.

    Subclasses are stateless; use the module-level instances ``SYSTEM_I``,
    ``SYSTEM_II`` and ``TMD``.
    """

    #: short name used on the command line and in files: "I", "II" or "tmd"
    name: str
    #: maximum number of coexisting harmonic-balance solutions per frequency
    max_solutions: int
    #: one-line description
    title: str

    @abstractmethod
    def accelerations(self, tau, phi, w, dphi, dw, params: Params, eta, psi=0.0):
        """Return ``(phi'', w'')`` of the full equations of motion (broadcasting)."""

    def rhs(self, tau, y, params: Params, eta, psi=0.0):
        """First-order form ``y' = f(τ, y)`` with ``y = (φ, w, φ', w')``.

        Parameters
        ----------
        tau : float or ndarray
            Dimensionless time τ = ω0 t.
        y : ndarray, shape ``(4, ...)``
            State; trailing axes broadcast against ``eta`` (a batch of frequencies).
        params : Params
        eta : float or ndarray
            Excitation frequency ratio η = ω/ω0.
        psi : float or ndarray, optional
            Phase of the excitation, ε cos(ητ + ψ).

        Returns
        -------
        ndarray, shape like ``y``
        """
        phi, w, dphi, dw = y
        ddphi, ddw = self.accelerations(tau, phi, w, dphi, dw, params, eta, psi)
        return np.stack(np.broadcast_arrays(dphi, dw, ddphi, ddw))

    @abstractmethod
    def harmonic_balance(self, params: Params, eta) -> Branches:
        """Steady-state amplitudes by harmonic balance at the frequencies ``eta`` (1-D)."""

    def __repr__(self) -> str:
        return f"<System {self.name}: {self.title}>"
