"""Frequency response by harmonic balance: compute → result object → table / plot."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .params import Params
from .systems import System, get_system

__all__ = ["FrequencyResponse", "frequency_response"]


@dataclass(frozen=True)
class FrequencyResponse:
    """Harmonic-balance response curves R(η), r(η), w0(η) of one system.

    Arrays have shape ``(N, K)`` with ``K`` the system's maximum number of
    coexisting solutions; unused slots are NaN. Solutions at one η are sorted by
    ascending R ("branch" 0, 1, 2).

    Attributes
    ----------
    system : System
    params : Params
    eta : ndarray, shape ``(N,)``
    R, r, w0 : ndarray, shape ``(N, K)``
        Pendulum amplitude [rad], absorber amplitude and mean [units of l].
    stable : ndarray of bool, shape ``(N, K)``
    status : str
        "ok", or "non-finite" when some amplitude is unbounded (an undamped resonance).
    message : str
        A one-line summary.
    """

    system: System
    params: Params
    eta: np.ndarray
    R: np.ndarray
    r: np.ndarray
    w0: np.ndarray
    stable: np.ndarray
    status: str = "ok"
    message: str = ""

    @property
    def count(self) -> np.ndarray:
        """Number of solutions at each η, shape ``(N,)``."""
        return np.sum(~np.isnan(self.R), axis=-1)

    def solutions(self) -> list[dict]:
        """One record per solution, ordered by η then by ascending R.

        Keys: ``eta``, ``branch``, ``R``, ``r``, ``w0``, ``stable``. Non-finite
        amplitudes (an undamped resonance) are ``None``.
        """
        records = []
        for i, eta in enumerate(self.eta.tolist()):
            for k in range(self.R.shape[1]):
                R = self.R[i, k]
                if np.isnan(R):
                    continue
                records.append(
                    {
                        "eta": eta,
                        "branch": k,
                        "R": _finite_or_none(R),
                        "r": _finite_or_none(self.r[i, k]),
                        "w0": _finite_or_none(self.w0[i, k]),
                        "stable": bool(self.stable[i, k]),
                    }
                )
        return records

    def to_frame(self):
        """The solutions as a tidy pandas DataFrame (one row per solution)."""
        import pandas as pd

        frame = pd.DataFrame.from_records(
            self.solutions(), columns=["eta", "branch", "R", "r", "w0", "stable"]
        )
        frame.attrs.update(system=self.system.name, **self.params.as_dict())
        return frame

    def plot(self, ax=None, **kwargs):
        """Plot R(η), r(η) (and w0(η) for System II); see :func:`stabilizer.plotting.plot_response`."""
        from .plotting import plot_response

        return plot_response(self, ax=ax, **kwargs)

    def to_dict(self) -> dict:
        """JSON-ready form: ``{"system", "params", "derived", "solutions"}``."""
        return {
            "system": self.system.name,
            "params": self.params.as_dict(),
            "derived": self.params.derived(),
            "status": self.status,
            "message": self.message,
            "solutions": self.solutions(),
        }


def _plural(n: int, one: str, many: str | None = None) -> str:
    return f"{n} {one if n == 1 else (many or one + 's')}"


def _finite_or_none(value):
    value = float(value)
    return value if np.isfinite(value) else None


def frequency_response(system: System | str, params: Params, eta) -> FrequencyResponse:
    """Harmonic-balance response of ``system`` at the frequency ratios ``eta``.

    Parameters
    ----------
    system : System or str
        A model object or its name ("I", "II", "tmd").
    params : Params
    eta : array_like, shape ``(N,)``
        Excitation frequency ratios η = ω/ω0; ≥ 0, and > 0 for System II.

    Returns
    -------
    FrequencyResponse

    Raises
    ------
    ValueError
        If ``eta`` holds a non-finite or out-of-range value (naming it).
    """
    model = get_system(system) if isinstance(system, str) else system
    eta = np.atleast_1d(np.asarray(eta, dtype=float))
    if eta.ndim != 1:
        raise ValueError(f"eta must be one-dimensional, got shape {eta.shape}")
    bad = ~np.isfinite(eta) | (eta < 0.0) | ((eta == 0.0) & (model.max_solutions > 1))
    if bad.any():
        valid = "finite and > 0 for System II" if model.max_solutions > 1 else "finite and ≥ 0"
        raise ValueError(f"eta = {eta[bad][0]!r} is invalid: frequency ratios must be {valid}")
    branches = model.harmonic_balance(params, eta)
    finite = np.isfinite(branches.R[~np.isnan(branches.R)]).all() and np.isfinite(
        branches.r[~np.isnan(branches.r)]
    ).all()
    n_multi = int(np.sum(branches.count > 1))
    n_unstable = int(np.sum(~branches.stable & ~np.isnan(branches.R)))
    message = f"{_plural(eta.size, 'frequency', 'frequencies')}, {_plural(int(branches.count.sum()), 'solution')}"
    if n_multi:
        message += f", {_plural(n_multi, 'frequency', 'frequencies')} with coexisting solutions"
    message += f", {n_unstable} unstable"
    if not finite:
        message += "; some amplitudes are unbounded (undamped resonance)"
    return FrequencyResponse(
        system=model,
        params=params,
        eta=eta,
        R=branches.R,
        r=branches.r,
        w0=branches.w0,
        stable=branches.stable,
        status="ok" if finite else "non-finite",
        message=message,
    )
