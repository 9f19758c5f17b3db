"""Equivalent (statistical) linearisation of System I in irregular seas.

A fast approximation between the linear spectral statistics (small roll) and Monte Carlo of
the full equations (:mod:`.random`). The response is taken as a zero-mean stationary
Gaussian process. Each nonlinear term g of eq. (3) is replaced by the linear combination of
the state x = (φ, w, φ', w', φ'', w'') that is closest to it in mean square; for Gaussian x
the coefficients are the expected gradients, E[∂g/∂x_j] (Kazakov; Atalik & Utku 1976; Roberts
& Spanos, *Random Vibration and Statistical Linearization*, 1990). With c = E[cos φ] =
exp(−σ_φ²/2) and the covariances of the stationary response:

    sin φ            → c φ
    q² w cos φ       → q² c (w − E[wφ] φ)            (E[w sin φ] = E[wφ]·c, Stein's lemma)
    w² φ''           → E[w²] φ'' + 2E[wφ''] w
    2 w w' φ'        → 2E[w'φ'] w + 2E[wφ'] w' + 2E[ww'] φ'
    w φ'²            → E[φ'²] w + 2E[wφ'] φ'

Stationarity gives E[ww'] = 0 and E[wφ''] = −E[w'φ'], so the w-terms of the second and third
lines cancel. The equivalent equations are M x'' + C x' + K x = (ε, 0) with

    M = [[1 + μ̄E[w²], μ̄(1+α)], [1+α, 1]]
    C = [[κ0, 2μ̄E[wφ']], [−2E[wφ'], κ]]
    K = [[c − μ̄q²c E[wφ], μ̄q²c], [q²c, Q² − E[φ'²]]]

which at zero amplitude is the linearisation of eq. (3) (k12 = μ̄q², k21 = q²). The
covariances follow from the equivalent system's frequency response H(η) and the excitation
spectrum S_ε(η): E[ab] = ∫₀^∞ Re(A B*) S_ε dη for responses a, b with transfer functions
A, B. The two are iterated to a fixed point (under-relaxed). A fixed point whose equivalent
system is not asymptotically stable is reported, not hidden: the approximation has broken
down there.

The coefficients are the model's own (:meth:`~stabilizer.models.base.Model.equivalent_matrices`):
System I gives the matrices above; a linear model (the TMD) is its own equivalent
linearisation; System II oscillates about a non-zero mean w0 with quadratic coupling and has
none.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...models.registry import get_model

__all__ = ["EquivalentLinearisation", "equivalent_linearisation", "quadrature_nodes", "has_equivalent"]


def has_equivalent(model) -> bool:
    """Whether ``model`` has an equivalent (statistical) linearisation: it gives
    :meth:`~stabilizer.models.base.Model.equivalent_matrices` for nonlinear equations of motion."""
    from ...models.base import Model

    return type(get_model(model)).equivalent_matrices is not Model.equivalent_matrices


@dataclass(frozen=True)
class EquivalentLinearisation:
    """The statistics of the equivalent linear system at its fixed point.

    ``sigma_phi`` [rad] and ``sigma_w`` [-] are the standard deviations of roll and absorber
    displacement; ``sigma_dphi`` that of the roll rate φ' (so m2 = sigma_dphi²); ``c`` the
    roll-stiffness factor exp(−σ_φ²/2); ``matrices`` M, C, K of the equivalent system.
    """

    sigma_phi: float
    sigma_w: float
    sigma_dphi: float
    cov_phi_w: float
    c: float
    iterations: int
    converged: bool
    stable: bool
    matrices: dict = field(default_factory=dict, repr=False)

    def to_dict(self) -> dict:
        return {"sigma_phi": self.sigma_phi, "sigma_w": self.sigma_w, "sigma_dphi": self.sigma_dphi,
                "cov_phi_w": self.cov_phi_w, "stiffness_factor": self.c, "iterations": self.iterations,
                "converged": self.converged, "stable": self.stable}


def quadrature_nodes(n_dense: int = 2400, dense=(0.3, 3.0)):
    """Nodes and weights on [0, ∞) for the covariance integrals
    (:func:`stabilizer.irregular.spectral_nodes`), dense where the resonances sit: Δη ≈ 1e-3
    there, far below the bare peak's half-width κ0/2."""
    from ..irregular import spectral_nodes

    return spectral_nodes(n_dense, dense)


#: the statistics at zero amplitude (the starting point of the fixed-point iteration)
_ZERO = {"pp": 0.0, "ww": 0.0, "pw": 0.0, "w_dp": 0.0, "dpdp": 0.0, "dwdw": 0.0}


def _response(M, C, K, eta):
    """H(η) of ε → (φ, w): (K − η²M + iηC)⁻¹ (1, 0), vectorised (2×2, by Cramer's rule)."""
    e = eta[:, None, None]
    Z = K[None] - e**2 * M[None] + 1j * e * C[None]
    det = Z[:, 0, 0] * Z[:, 1, 1] - Z[:, 0, 1] * Z[:, 1, 0]
    return Z[:, 1, 1] / det, -Z[:, 1, 0] / det


def _statistics(M, C, K, eta, weight):
    phi, w = _response(M, C, K, eta)
    dphi = 1j * eta * phi
    return {
        "pp": float(np.sum(weight * np.abs(phi) ** 2)),
        "ww": float(np.sum(weight * np.abs(w) ** 2)),
        "pw": float(np.sum(weight * np.real(phi * np.conj(w)))),
        "w_dp": float(np.sum(weight * np.real(w * np.conj(dphi)))),
        "dpdp": float(np.sum(weight * np.abs(dphi) ** 2)),
        "dwdw": float(np.sum(weight * np.abs(eta * w) ** 2)),  # E[w'²] (quadratic absorber damping)
    }


def _stable(M, C, K) -> bool:
    Minv = np.linalg.inv(M)
    n = Minv.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    return bool(np.all(np.linalg.eigvals(A).real < 0.0))


def equivalent_linearisation(model, params, excitation, *, nodes=None, tol: float = 1e-10, max_iter: int = 500,
                             relax: float = 0.5, secant: bool = False) -> EquivalentLinearisation:
    """Gaussian equivalent linearisation of a model (System I: eq. 3) under the excitation spectrum.

    Parameters
    ----------
    model : Model or str
        A model with :meth:`~stabilizer.models.base.Model.equivalent_matrices`.
    params : ParameterSet
    excitation : callable
        S_ε(η), e.g. :func:`stabilizer.irregular.vessel_excitation` (white noise has infinite
        roll-rate variance in this model only in the limit; use a spectrum).
    nodes : (eta, weights), optional
        Quadrature on [0, ∞) (default :func:`quadrature_nodes`).
    tol : float
        Relative change of every statistic at which the iteration stops.
    relax : float
        The under-relaxation of the iteration.
    secant : bool
        Relax each statistic by 1/(1 − s) instead, s its map's slope estimated from the last two
        iterates (clipped to [0.2, 1]): a diagonal secant (Steffensen-like) step, for maps whose
        slopes are far from −1 (the quadratic dampings', whose statistics fall as they grow).

    Raises
    ------
    ValueError
        If the model has no equivalent linearisation.
    """
    model = get_model(model)
    if not has_equivalent(model):
        raise ValueError(f"{model.label} has no equivalent (statistical) linearisation")

    def matrices(s):
        return (math.exp(-0.5 * s["pp"]),) + tuple(model.equivalent_matrices(params, s))

    eta, w = nodes if nodes is not None else quadrature_nodes()
    weight = w * np.maximum(np.asarray(excitation(eta), dtype=float), 0.0)
    s = dict(_ZERO)
    keys = getattr(model, "equivalent_statistics", tuple(_ZERO)[:5])  # the statistics its matrices read
    converged = False
    previous = None  # (x, T(x)) of the last iterate, for the secant relaxation
    for iteration in range(1, max_iter + 1):
        _, M, C, K = matrices(s)
        new = _statistics(M, C, K, eta, weight)
        if not all(math.isfinite(new[k]) for k in keys):
            break
        scale = {k: max(abs(new[k]), abs(s[k]), 1e-300) for k in s}
        change = max(abs(new[k] - s[k]) / scale[k] for k in keys if scale[k] > 1e-300)
        lam = dict.fromkeys(s, relax)
        if secant and previous is not None:
            for k in s:
                dx = s[k] - previous[0][k]
                if abs(dx) > 1e-300:
                    slope = (new[k] - previous[1][k]) / dx
                    lam[k] = min(max(1.0 / (1.0 - slope), 0.2), 1.0) if slope < 1.0 else 0.2
        previous = (s, new)
        s = new if iteration == 1 else {k: (1 - lam[k]) * s[k] + lam[k] * new[k] for k in s}
        if change < tol:
            converged = True
            s = new
            break
    c, M, C, K = matrices(s)
    return EquivalentLinearisation(
        sigma_phi=math.sqrt(max(s["pp"], 0.0)), sigma_w=math.sqrt(max(s["ww"], 0.0)),
        sigma_dphi=math.sqrt(max(s["dpdp"], 0.0)), cov_phi_w=s["pw"], c=c, iterations=iteration,
        converged=converged, stable=_stable(M, C, K), matrices={"M": M, "C": C, "K": K})
