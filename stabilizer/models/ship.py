"""The ship-consistent models: a hull rolling about its centre of gravity with its own inertia.

The paper's Section 3 treats a vessel as a mathematical pendulum hanging from the metacentre
(inertia M·GM²). A ship rolls about G with inertia I, and j = I/(M GM²) = (k_xx/GM)² is 20–60.
The standard linear ship + U-tube model (Lloyd 1989, ch. 13; Holden, Perez & Fossen 2011) has
that structure. From the Lagrangian (docs/theory.md §6; derived with sympy in
``tests/validation/test_ship_derivation.py``)

    T = ½Iφ̇² + ½m(u̇² + u²φ̇² + 2du̇φ̇),    V = MgGM(1 − cos φ) + mgu sin φ + ½ku²,

with I including the added inertia and the absorber as a locked weight, M and GM those of the
vessel with the absorber locked (solid GM), d = α·GM the track's depth below G, and
τ = ω0t, ω0² = MgGM/I, w = u/GM, μ = m/M, Q = ω_a/ω0, κ = c/(mω0), ε = M_wH/(Iω0²):

    (1 + μw²/j)φ'' + 2(μ/j)ww'φ' + (μα/j)w'' + κ0φ' + sin φ + μw cos φ = ε cos ητ
    w'' + αφ'' − wφ'² + κw' + Q²w + j sin φ = 0                       (System I, ship)

This is the paper's eq. (3) with the coupling groups μ̄ = μ/j, q² = j, arm = α
(:class:`~stabilizer.models.parameters.ShipParams`), so System I's harmonic balance,
certificate, NLP terms, integrators and equivalent linearisation apply unchanged. The axial
absorber (System II, a damper moving along the hull's vertical axis, u down from d below G):

    T = ½Iφ̇² + ½m(u̇² + (2du + u²)φ̇²),   V = MgGM(1 − cos φ) + mgu(1 − cos φ) + ½ku²

gives the paper's eq. (14) with the same groups.

The free-surface identity: with the absorber free, the static roll stiffness is
MgGM − (mg)²/k, so the tank costs ΔGM/GM = μ·j/Q² of GM (:attr:`ShipParams.gm_loss`); static
stability needs Q² > μj.
"""

from __future__ import annotations

import math

from .parameters import ShipParams
from .system_i import SystemI
from .system_ii import SystemII

__all__ = ["ShipSystemI", "ShipSystemII", "SHIP_I", "SHIP_II", "ship_quantities", "GM_LOSS_WARNING"]

#: the free-surface GM loss above which a design is warned about
GM_LOSS_WARNING = 0.20


def ship_quantities(vessel) -> dict:
    """μ, α, ε, κ0, j and the moment scale of a vessel row for the ship models.

    ω0 = 2π/T0 (the roll period) and GM (per ``gm_source``) define the model: the inertia they
    imply is I_s = MgGM/ω0² = I·GM/GM_period, so j = I_s/(M GM²) = g/(GM ω0²) and
    ε = M_wH/(I_s ω0²) = M_wH/(MgGM). With ``gm_source = period`` I_s is the data's
    roll_inertia; otherwise a disagreeing roll_inertia is not used (and warned about).
    """
    inertia = vessel.roll_inertia * vessel.GM / vessel.GM_period
    moment = inertia * vessel.omega0**2
    return {"mu": vessel.absorber_mass / vessel.displacement,
            "alpha": (vessel.KG - vessel.absorber_KG) / vessel.GM,
            "eps": vessel.wave_moment * vessel.wave_height / moment,
            "kappa0": 2.0 * vessel.roll_damping_ratio,
            "inertia_ratio": inertia / (vessel.displacement * vessel.GM**2),
            "moment": moment}


class _Ship:
    """What the ship-consistent models share (mixed into System I and II)."""

    family = "ship"
    params_type = ShipParams
    design = ("Q", "kappa", "alpha", "mu")
    usual_mass_ratio = None
    effective_mass = True

    def bare(self, params):
        """The hull with the absorber locked: μ → 0 (I, M, GM and ω0 already include it)."""
        return params.replace(mu=0.0)

    def vessel_quantities(self, vessel) -> dict:
        """See :func:`ship_quantities`."""
        return ship_quantities(vessel)

    def model_warnings(self, mapping) -> list[str]:
        """Which data define ω0 and j when roll_inertia, roll_period and GM disagree."""
        v = mapping.vessel
        data_j = v.roll_inertia / (v.displacement * v.GM**2)
        if abs(data_j / mapping.inertia_ratio - 1.0) <= 0.05:
            return []
        gm = "KM − KG" if v.gm_source == "hydrostatic" else "the period"
        return [f"ship model: ω0 from roll_period = {v.roll_period:g} s and GM = {v.GM:.3f} m (from {gm}) define the "
                f"inertia ratio j = g/(GM ω0²) = {mapping.inertia_ratio:.2f}; roll_inertia = {v.roll_inertia / 1e3:.6g} "
                f"t·m² would give j = {data_j:.2f} and is not used"]

    def inertia_constraints(self, params) -> list:
        """The hull's own inertia stays positive, μα² < j (a constraint once μ or α varies)."""
        return [(1.0 - params.mu * params.alpha**2 / params.inertia_ratio, 1e-6, math.inf)]


class ShipSystemI(_Ship, SystemI):
    """System I on a ship: a transverse absorber (U-tank) on a hull rolling about G."""

    name = "I-ship"
    label = "System I (ship model)"
    title = "transversal absorber on a hull rolling about G with its own inertia (ship + U-tube)"
    bounds = {"Q": (0.5, 1.5), "kappa": (1e-3, 2.0), "alpha": (-4.0, 4.0), "mu": (1e-6, 0.1)}
    static_coupling = True

    def start(self, params) -> dict:
        """Den Hartog's tuning for the gravity-driven absorber: near η = 1 the coupling
        μ̄ f(1)² = μ(j − α)²/j plays the part of the TMD mass ratio."""
        j, alpha = params.inertia_ratio, params.alpha
        mdh = params.mu * (j - alpha) ** 2 / j
        return _den_hartog(mdh) if mdh > 0 else {"Q": 1.0, "kappa": 0.1}

    def design_constraints(self, params) -> list:
        """Static stability Q² > μj (the GM loss below 1) and a positive hull inertia."""
        return [(1.0 - params.mu * params.inertia_ratio / (params.Q * params.Q), 1e-3, math.inf),
                *self.inertia_constraints(params)]

    def position_warnings(self, mapping) -> list[str]:
        """None of the paper model's: on a ship the absorber is driven by gravity along its track
        wherever it sits (an absorber near G works)."""
        return []


class ShipSystemII(_Ship, SystemII):
    """System II on a ship or a freely floating platform: an axial absorber on a hull rolling about G."""

    name = "II-ship"
    label = "System II (ship model)"
    title = "axial absorber on a hull rolling about G with its own inertia (quadratic coupling, 1:2 resonance)"
    bounds = {"Q": (1.0, 3.0), "kappa": (1e-3, 2.0), "alpha": (-4.0, 4.0), "mu": (1e-6, 0.1)}

    def design_constraints(self, params) -> list:
        """A positive hull inertia (System II has no static roll coupling: no GM loss)."""
        return self.inertia_constraints(params)

    def position_warnings(self, mapping) -> list[str]:
        v, alpha = mapping.vessel, mapping.alpha
        if alpha < 0.0:
            return [f"ship model: absorber_KG = {v.absorber_KG:.3f} m is above KG = {v.KG:.3f} m (α = {alpha:.2f} < 0): "
                    "the axial absorber's inertial drive (α + w)φ'² changes sign above G"]
        return []


def _den_hartog(mdh: float) -> dict:
    """Q and κ of Den Hartog's tuning for a TMD mass ratio ``mdh`` (Ormondroyd & Den Hartog 1928)."""
    Q = 1.0 / math.sqrt(1.0 + mdh)
    return {"Q": Q, "kappa": 2.0 * math.sqrt(3.0 * mdh / (8.0 * (1.0 + mdh) ** 3)) * Q}


SHIP_I = ShipSystemI()
SHIP_II = ShipSystemII()
