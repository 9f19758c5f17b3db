"""Frequency response by harmonic balance: compute → result object → table / plot."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..models.base import Model
from ..models.registry import get_model
from ..records import finite_or_none

__all__ = ["FrequencyResponse", "frequency_response"]


@dataclass(frozen=True)
class FrequencyResponse:
    """Harmonic-balance response curves R(η), r(η), w0(η) of one system.

    Arrays have shape ``(N, K)`` with ``K`` the model's maximum number of
    coexisting solutions; unused slots are NaN. Solutions at one η are sorted by
    ascending R ("branch" 0, 1, 2).

    Attributes
    ----------
    model : Model
    params : ParameterSet
    eta : ndarray, shape ``(N,)``
    R, r, w0 : ndarray, shape ``(N, K)``
        Pendulum amplitude [rad], absorber amplitude and mean [units of l].
    stable : ndarray of bool, shape ``(N, K)``
    status : str
        "ok", or "non-finite" when some amplitude is unbounded (an undamped resonance).
    message : str
        A one-line summary.
    """

    model: Model
    params: object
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
                        "R": finite_or_none(R),
                        "r": finite_or_none(self.r[i, k]),
                        "w0": finite_or_none(self.w0[i, k]),
                        "stable": bool(self.stable[i, k]),
                    }
                )
        return records

    def physical_solutions(self, length: float) -> list[dict]:
        """:meth:`solutions` with ``roll_deg`` (R in degrees), ``stroke_m`` (= r·length) and
        ``offset_m`` (= w0·length), for a vessel whose pendulum length is ``length`` = GM [m]."""
        import math

        records = self.solutions()
        for rec in records:
            rec["roll_deg"] = None if rec["R"] is None else math.degrees(rec["R"])
            rec["stroke_m"] = None if rec["r"] is None else rec["r"] * length
            rec["offset_m"] = None if rec["w0"] is None else rec["w0"] * length
        return records

    def to_frame(self):
        """The solutions as a tidy pandas DataFrame (one row per solution)."""
        import pandas as pd

        frame = pd.DataFrame.from_records(
            self.solutions(), columns=["eta", "branch", "R", "r", "w0", "stable"]
        )
        frame.attrs.update(system=self.model.system, model=self.model.family, **self.params.as_dict())
        return frame

    def plot(self, ax=None, **kwargs):
        """Plot R(η), r(η) (and w0(η) where the model has an offset); see
        :func:`stabilizer.output.plotting.plot_response`."""
        from ..output.plotting import plot_response

        return plot_response(self, ax=ax, **kwargs)

    def to_dict(self) -> dict:
        """JSON-ready form: ``{"system", "model", "params", "derived", "status", "message", "solutions"}``."""
        return {
            "system": self.model.system,
            "model": self.model.family,
            "params": self.params.as_dict(),
            "derived": self.params.derived(),
            "status": self.status,
            "message": self.message,
            "solutions": self.solutions(),
        }


def _plural(n: int, one: str, many: str | None = None) -> str:
    return f"{n} {one if n == 1 else (many or one + 's')}"


def frequency_response(model: Model | str, params, eta) -> FrequencyResponse:
    """Harmonic-balance response of ``model`` at the frequency ratios ``eta``.

    Parameters
    ----------
    model : Model or str
        A model object or its name ("I", "II", "tmd").
    params : ParameterSet
        The model's parameters.
    eta : array_like, shape ``(N,)``
        Excitation frequency ratios η = ω/ω0; ≥ 0 (> 0 for models whose harmonic balance
        degenerates at η = 0, such as System II).

    Returns
    -------
    FrequencyResponse

    Raises
    ------
    ValueError
        If ``eta`` holds a non-finite or out-of-range value (naming it).
    """
    model = get_model(model)
    eta = np.atleast_1d(np.asarray(eta, dtype=float))
    if eta.ndim != 1:
        raise ValueError(f"eta must be one-dimensional, got shape {eta.shape}")
    bad = ~np.isfinite(eta) | (eta < 0.0) | ((eta == 0.0) & (not model.eta_zero))
    if bad.any():
        valid = "finite and ≥ 0" if model.eta_zero else f"finite and > 0 for {model.label}"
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
        model=model,
        params=params,
        eta=eta,
        R=branches.R,
        r=branches.r,
        w0=branches.w0,
        stable=branches.stable,
        status="ok" if finite else "non-finite",
        message=message,
    )
