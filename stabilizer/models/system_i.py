"""System I: absorber moving transversally to the pendulum axis (U-tank analogy).

Equations of motion: eq. (3) of the paper, re-derived from T and U of eq. (1)
(``tests/validation/test_derivation.py``); eq. (3) is printed correctly.
Harmonic balance: eqs. (4)–(9), through the model's matrices
(:class:`~stabilizer.models.linear.LinearModel`). The paper's eq. (10) has a typo (``f`` for
``f²``); see ``docs/theory.md``.

The equations are written with the coupling groups of the parameter set (μ̄, q², and the
arm 1 + α), so that a parameter set with other groups gives the same structure.
"""

from __future__ import annotations

import math

import numpy as np

from .linear import LinearModel
from .parameters import Params

__all__ = ["SystemI", "SYSTEM_I", "den_hartog_start"]


def den_hartog_start(params, alpha) -> dict:
    """Den Hartog's fixed-point tuning of the TMD equivalent at position ``alpha``
    (Ormondroyd & Den Hartog 1928; Brock 1946), mapped by :mod:`stabilizer.models.tmd`:
    Q = 1/√(1 + μ_DH), κ = 2ζQ with ζ = √(3μ_DH / (8(1 + μ_DH)³)), μ_DH = μ(1+α)²."""
    mdh = params.mu * (1.0 + alpha) ** 2
    Q = 1.0 / math.sqrt(1.0 + mdh)
    kappa = 2.0 * math.sqrt(3.0 * mdh / (8.0 * (1.0 + mdh) ** 3)) * Q if mdh > 0 else 0.1
    return {"Q": Q, "kappa": kappa}


class SystemI(LinearModel):
    """System I of the paper: transversal absorber, linear coupling (U-tank)."""

    name = "I"
    system = "I"
    label = "System I"
    title = "transversal absorber, linear coupling (anti-roll U-tank)"
    params_type = Params
    u_tube = True
    usual_mass_ratio = (0.01, 0.05, "anti-roll U-tanks hold a few per cent of the displacement")

    def matrices(self, params):
        """Eq. (3) to first order: M = [[1, μ̄·arm], [arm, 1]], C = diag(κ0, κ),
        K = [[1, μ̄q²], [q², Q²]], b = (1, 0)."""
        p = params
        mb, arm, q2 = p.mu_bar, p.arm, p.q2
        return (((1.0, mb * arm), (arm, 1.0)), ((p.kappa0, 0.0), (0.0, p.kappa)),
                ((1.0, mb * q2), (q2, p.Q * p.Q)), (1.0, 0.0))

    def accelerations(self, phi, w, dphi, dw, params, force):
        """Solve eq. (3) for ``(φ'', w'')``; full nonlinear form, no truncation.

        Eq. (3):
            φ'' + κ0φ' + sin φ + μ̄[w²φ'' + (1+α)w'' + 2ww'φ' + q² w cos φ] = ε cos(ητ+ψ)
            w'' + κw' + Q²w + (1+α)φ'' − wφ'² + q² sin φ = 0
        The mass matrix [[1 + μ̄w², μ̄(1+α)], [1+α, 1]] has determinant
        1 + μ̄w² − μ̄(1+α)² ≥ 1/[1 + μ(1+α)²] > 0.
        """
        p = params
        mb, a1, q2 = p.mu_bar, p.arm, p.q2
        sin_phi, cos_phi = np.sin(phi), np.cos(phi)
        f1 = force - p.kappa0 * dphi - sin_phi - mb * (2.0 * w * dw * dphi + q2 * w * cos_phi)
        f2 = -p.kappa * dw - p.Q**2 * w + w * dphi**2 - q2 * sin_phi
        m11 = 1.0 + mb * w**2
        det = m11 - mb * a1 * a1
        return (f1 - mb * a1 * f2) / det, (m11 * f2 - a1 * f1) / det

    def coupling(self, params, eta):
        """The coupling f(η) = q² − (1+α)η² of eq. (6), vectorised."""
        eta = np.asarray(eta, dtype=float)
        return params.q2 - params.arm * eta * eta

    def start(self, params) -> dict:
        """Den Hartog's tuning of the TMD equivalent at the absorber's position."""
        return den_hartog_start(params, params.alpha)

    def equivalent_matrices(self, params, stats):
        """(M, C, K) of the Gaussian equivalent linearisation of eq. (3).

        With c = E[cos φ] = exp(−σ_φ²/2) and the covariances of the stationary response
        (``stats``: ``pp`` = E[φ²], ``ww`` = E[w²], ``pw`` = E[φw], ``w_dp`` = E[wφ'],
        ``dpdp`` = E[φ'²]):

            M = [[1 + μ̄E[w²], μ̄(1+α)], [1+α, 1]]
            C = [[κ0, 2μ̄E[wφ']], [−2E[wφ'], κ]]
            K = [[c − μ̄q²c E[wφ], μ̄q²c], [q²c, Q² − E[φ'²]]]

        (see :mod:`stabilizer.analysis.nonlinear.equivalent` for the derivation).
        """
        p = params
        mb, a1, q2 = p.mu_bar, p.arm, p.q2
        c = math.exp(-0.5 * stats["pp"])
        M = np.array([[1.0 + mb * stats["ww"], mb * a1], [a1, 1.0]])
        C = np.array([[p.kappa0, 2.0 * mb * stats["w_dp"]], [-2.0 * stats["w_dp"], p.kappa]])
        K = np.array([[c - mb * q2 * c * stats["pw"], mb * q2 * c], [q2 * c, p.Q**2 - stats["dpdp"]]])
        return M, C, K

    def position_warnings(self, mapping) -> list[str]:
        above = super().position_warnings(mapping)
        if above:
            return above
        v, alpha = mapping.vessel, mapping.alpha
        if abs(alpha) < 0.5:
            return [f"paper model: absorber_KG = {v.absorber_KG:.3f} m is within half a GM of KG = {v.KG:.3f} m "
                    f"(α = {alpha:.2f}): in the paper's pendulum analogy (Figure 3) an absorber near the centre of "
                    "gravity has almost no effect; on a ship it is driven by gravity along its track and does work "
                    "(--model ship)"]
        return []


SYSTEM_I = SystemI()
