"""Monte Carlo of the full equations in irregular seas: random-phase realisations.

The excitation ε(τ) = Σ_k a_k cos(η_k τ + θ_k) has amplitudes a_k = sqrt(2 S_ε(η_k) Δη) on
a uniform grid η_k = kΔη and independent uniform phases θ_k (seeded, reproducible). It is
synthesised by one inverse FFT per realisation on a fine time grid (spacing h/16) and
interpolated to the integrator's stage times; Δη = 2π/(N δ) is small enough that the
series does not repeat within the simulated time. Parseval: the variance of a realisation
over the FFT period is Σ a_k²/2 = Σ S_ε(η_k) Δη, the discretised spectral variance.

The full equations (3) or (14) are integrated with the compiled fixed-step DOP853
(:class:`~.compiled.ForcedIntegrator`), all realisations in one batch, from rest; the first
part (ten e-folding times of the slowest damping, at least 200 time units) is discarded.
σ_φ is estimated from each realisation; the 95 % confidence interval of the mean variance
comes from the spread between realisations (Student t).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...models.base import Model
from ...models.registry import get_model
from .compiled import _dop853, forced_integrator, param_vector

__all__ = ["monte_carlo", "MonteCarloResult", "synthesise"]


@dataclass(frozen=True)
class MonteCarloResult:
    """σ of the roll (and of w) from Monte Carlo of the full equations.

    ``sigma_phi`` [rad] with the 95 % confidence interval (``ci_low``, ``ci_high``); the
    per-realisation values in ``per_realisation``; ``zero_crossing_period`` in τ units.
    """

    sigma_phi: float
    ci_low: float
    ci_high: float
    standard_error: float  # of σ_φ, from the spread between realisations
    sigma_w: float
    per_realisation: np.ndarray
    zero_crossing_period: float
    duration: float
    transient: float
    realisations: int
    seed: int
    max_phi: float

    def to_dict(self) -> dict:
        return {"sigma_phi": self.sigma_phi, "ci_low": self.ci_low, "ci_high": self.ci_high,
                "standard_error": self.standard_error, "sigma_w": self.sigma_w, "zero_crossing_period": self.zero_crossing_period,
                "duration": self.duration, "transient": self.transient, "realisations": self.realisations,
                "seed": self.seed, "max_phi": self.max_phi}


def synthesise(excitation, times, *, rng, eta_max=4.0, fine_step=None, duration=None):
    """One random-phase realisation of ε(τ) at ``times`` (any shape), and its components.

    Returns (values, eta_k, a_k).
    """
    times = np.asarray(times, dtype=float)
    T = float(duration if duration is not None else times.max())
    delta = fine_step or 0.01
    n = 1 << int(math.ceil(math.log2(max(T / delta, 16)) + 1))  # period ≥ 2T: no repetition
    d_eta = 2 * np.pi / (n * delta)
    k = np.arange(1, int(eta_max / d_eta) + 1)
    eta_k = k * d_eta
    a_k = np.sqrt(2.0 * np.maximum(excitation(eta_k), 0.0) * d_eta)
    theta = rng.uniform(0.0, 2 * np.pi, size=k.size)
    spectrum = np.zeros(n // 2 + 1, complex)
    spectrum[k] = a_k * np.exp(1j * theta) * n / 2.0
    fine = np.fft.irfft(spectrum, n)  # x_j = Σ a_k cos(η_k jδ + θ_k)
    grid = np.arange(n) * delta
    return np.interp(times, grid, fine), eta_k, a_k


def monte_carlo(model: Model | str, params, excitation, *, realisations: int = 16,
                duration: float = 4000.0, seed: int = 0, transient: float | None = None,
                progress=None) -> MonteCarloResult:
    """σ of the full equations' roll under the excitation spectrum (see the module docstring).

    Parameters
    ----------
    system, params :
        The model; ``params.eps`` is not used (the spectrum sets the excitation).
    excitation : Excitation
        S_ε(η), e.g. from :func:`stabilizer.irregular.vessel_excitation`.
    realisations : int
        Independent random-phase histories (one batch).
    duration : float
        Analysed time per realisation, in τ = ω0 t units (after the transient).
    seed : int
        Seed of the phases: the same seed gives the same result.
    """
    model = get_model(model)
    integrator = forced_integrator(model)
    rng = np.random.default_rng(seed)
    h = 2 * np.pi / 24  # the period map's step at η = 1
    slow = model.slowest_decay(params)
    trans = transient if transient is not None else float(np.clip(10.0 / slow, 200.0, 5000.0))
    chunk = integrator.CHUNK
    steps = int(math.ceil((trans + duration) / h / chunk)) * chunk
    _, _, C = _dop853()
    t = (np.arange(steps)[:, None] + C[None, :]) * h  # (S, 12) stage times
    forcing = np.empty((realisations, 12, steps))
    for b in range(realisations):
        values, _, _ = synthesise(excitation, t, rng=rng, fine_step=h / 16, duration=steps * h)
        forcing[b] = values.T
    if progress:
        progress(f"integrating {realisations} realisations × {steps} steps")
    Y = integrator.run(np.zeros((integrator.states, realisations)), param_vector(params), h, forcing)
    keep = slice(int(trans / h), steps)
    phi = Y[0, :, keep]
    sigma_w = max(math.sqrt(np.mean(np.var(Y[k, :, keep], axis=1))) for k in range(1, model.dof))  # the largest absorber's
    var = np.var(phi, axis=1)
    mean_var = float(np.mean(var))
    from scipy.stats import t as student

    se_var = float(np.std(var, ddof=1) / math.sqrt(realisations)) if realisations > 1 else float("inf")
    half = float(student.ppf(0.975, realisations - 1) * se_var) if realisations > 1 else float("inf")
    up = np.sum((phi[:, :-1] < 0) & (phi[:, 1:] >= 0))
    tz = (phi.shape[1] * h * realisations) / max(up, 1)
    return MonteCarloResult(
        sigma_phi=math.sqrt(mean_var), ci_low=math.sqrt(max(mean_var - half, 0.0)),
        ci_high=math.sqrt(mean_var + half), standard_error=se_var / (2 * math.sqrt(mean_var)), sigma_w=float(sigma_w),
        per_realisation=np.sqrt(var), zero_crossing_period=float(tz), duration=float((steps - keep.start) * h),
        transient=float(keep.start * h), realisations=realisations, seed=seed, max_phi=float(np.max(np.abs(phi))),
    )
