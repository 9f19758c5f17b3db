"""How good is the paper's harmonic balance? A side-by-side against the full equations.

For one parameter set and a band of frequencies :func:`compare` computes

* ``paper``: the paper's harmonic balance (eqs. 8/7 or 19/18; largest solution);
* ``exact``: the exact periodic orbits of the full equations (shooting and continuation,
  :mod:`.periodic`), the reference for every error below;
* ``simulation``: the paper's "dots", steady-state extremes of the full equations
  integrated from rest (:mod:`.simulate`);
* ``improved``: the first-harmonic balance of the full, untruncated equations
  (H = 1 for System I, H = 2 for System II: the least that holds the 1:2 resonance);
* ``multiharmonic``: the same with more harmonics (H = 4 / 5), nearly exact,

and the error of each against the exact solution in R = max|φ| and in [w]. The paper's
[w] is ±r (System I) and w0 ± r (System II).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...models.base import Model
from ...models.parameters import Params
from ...models.registry import get_model
from .hbm import harmonic_balance_curve
from .periodic import periodic_orbits
from .simulate import simulate

__all__ = ["compare", "Comparison", "FIGURE_SETTINGS"]

#: Figures 11 and 12: ε = 0.02, μ = 0.01, κ0 = 0.05, κ = 0.02, α = 1
FIGURE_SETTINGS = {
    ("I", 0.9): Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=0.9),
    ("I", 1.1): Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=1.1),
    ("II", 1.95): Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=1.95),
    ("II", 2.05): Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=2.05),
}

MODELS = ("paper", "improved", "multiharmonic", "simulation")


@dataclass(frozen=True)
class Comparison:
    """R = max|φ| and the extremes of w by every model, at frequencies where the exact
    periodic solution is unique and stable (so that "the" response is well defined).

    ``values[model]`` is a dict of arrays ``R``, ``w_max``, ``w_min`` (and ``w_mean``),
    ``errors[model]`` the same minus the exact values.
    """

    model: Model
    params: object
    eta: np.ndarray
    exact: dict
    values: dict
    harmonics: tuple

    @property
    def errors(self) -> dict:
        return {m: {k: v[k] - self.exact[k] for k in ("R", "w_max", "w_min")} for m, v in self.values.items()}

    def peak(self, model: str):
        """(peak R, η of the peak) of a model ('exact' included)."""
        R = self.exact["R"] if model == "exact" else self.values[model]["R"]
        i = int(np.argmax(R))
        return float(R[i]), float(self.eta[i])

    def summary(self) -> list[dict]:
        """Per model: peak, its η, and the largest |error| in R and [w] over the band."""
        rows = [{"model": "exact", "peak_R": self.peak("exact")[0], "peak_eta": self.peak("exact")[1],
                 "max_error_R": 0.0, "max_error_w": 0.0}]
        for m in self.values:
            e = self.errors[m]
            rows.append({"model": m, "peak_R": self.peak(m)[0], "peak_eta": self.peak(m)[1],
                         "max_error_R": float(np.max(np.abs(e["R"]))),
                         "max_error_w": float(max(np.max(np.abs(e["w_max"])), np.max(np.abs(e["w_min"]))))})
        return rows

    def to_frame(self):
        """One row per η: the exact values, every model's values and their errors."""
        import pandas as pd

        cols = {"eta": self.eta}
        for k in ("R", "w_max", "w_min", "w_mean"):
            cols[f"exact_{k}"] = self.exact[k]
        for m, v in self.values.items():
            for k in ("R", "w_max", "w_min"):
                cols[f"{m}_{k}"] = v[k]
                cols[f"{m}_{k}_error"] = v[k] - self.exact[k]
        frame = pd.DataFrame(cols)
        frame.attrs.update(system=self.model.system, model=self.model.family, **self.params.as_dict())
        return frame

    def plot(self, axes=None):
        from ...output.plotting import plot_comparison

        return plot_comparison(self, axes=axes)


def compare(model: Model | str, params, eta, *, progress=None) -> Comparison:
    """Every model against the exact periodic solution at ``eta`` (see the module docstring)."""
    model = get_model(model)
    grid = np.sort(np.unique(np.asarray(eta, float)))
    say = progress or (lambda message: None)
    say("exact periodic orbits (shooting, continuation)")
    exact = periodic_orbits(model, params, grid)
    # keep the frequencies with exactly one periodic orbit, and that one stable
    unique = [e for e in grid if np.sum(exact.eta == e) == 1 and exact.stable[exact.eta == e][0]]
    keep = np.isin(exact.eta, unique)
    E = exact.eta[keep]
    ex = {k: getattr(exact, k)[keep] for k in ("R", "w_max", "w_min", "w_mean")}

    values = {}
    br = model.harmonic_balance(params, E)
    k = np.nanargmax(br.R, axis=1)
    rows = np.arange(E.size)
    R, r, w0 = br.R[rows, k], br.r[rows, k], br.w0[rows, k]
    values["paper"] = {"R": R, "w_max": w0 + r, "w_min": w0 - r, "w_mean": w0}

    low, high = model.harmonics
    start = exact.states[:, keep][:, 0]
    for name, H in (("improved", low), ("multiharmonic", high)):
        say(f"{H}-harmonic balance of the full equations")
        e, Rh, wmax, wmin, wmean = harmonic_balance_curve(model, params, E, H, start)
        values[name] = _on(E, e, {"R": Rh, "w_max": wmax, "w_min": wmin, "w_mean": wmean})

    say("simulation from rest")
    sim = simulate(model, params, E)
    values["simulation"] = {"R": np.maximum(np.abs(sim.phi_max), np.abs(sim.phi_min)), "w_max": sim.w_max,
                            "w_min": sim.w_min, "w_mean": sim.w_mean}
    return Comparison(model=model, params=params, eta=E, exact=ex, values=values, harmonics=(low, high))


def _on(target, eta, columns):
    """Columns given at ``eta`` placed on ``target`` (NaN where a model found no solution)."""
    out = {}
    index = {float(e): i for i, e in enumerate(eta)}
    for k, v in columns.items():
        arr = np.full(target.size, np.nan)
        for j, e in enumerate(target):
            i = index.get(float(e))
            if i is not None:
                arr[j] = v[i]
        out[k] = arr
    return out
