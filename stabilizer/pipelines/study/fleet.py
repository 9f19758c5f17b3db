"""A synthetic fleet for benchmarks and demonstrations: the paper's ship, scaled.

Each vessel is the paper's Section 3.1 ship scaled geometrically by a length factor λ
(Froude scaling: displacement ∝ λ³, heights ∝ λ, roll inertia ∝ λ⁵, periods ∝ √λ, wave
moment per metre of wave height ∝ λ³), with seeded random variation of GM, the tank's
mass ratio and height, and the roll damping. Not real vessels: plausible inputs of a
realistic spread, for timing studies and for trying the tool.
"""

from __future__ import annotations

import math

import numpy as np

from ...vessel.data import G

__all__ = ["synthetic_fleet", "fleet_csv"]

#: the paper's ship (Section 3.1), in the template's units
BASE = dict(displacement=936.0, KG=3.69, roll_inertia=12655.0, roll_period=8.63, wave_moment=163.0,
            absorber_KG=1.56, depth=5.2)

HEADER = ("name,system,displacement [t],KG [m],KM [m],roll_inertia [t*m^2],roll_period [s],wave_moment [kN*m],"
          "absorber_mass [t],absorber_KG [m],depth [m],roll_damping_ratio [-],gm_source")


def synthetic_fleet(n: int, seed: int = 0, damping=(0.03, 0.08)) -> list[dict]:
    """``n`` System I vessels as template rows (dicts of the template's units); roll damping
    ratios uniform in ``damping``."""
    rng = np.random.default_rng(seed)
    rows = []
    for i in range(n):
        lam = float(rng.uniform(0.6, 2.5))
        gm_factor = float(rng.uniform(0.8, 1.25))  # GM ∝ λ, varied
        mu = float(rng.uniform(0.01, 0.04))
        M = BASE["displacement"] * lam**3
        KG = BASE["KG"] * lam
        I = BASE["roll_inertia"] * lam**5
        # the roll period follows from I, M and GM (gm_source = period keeps them consistent)
        GM = 0.73 * lam * gm_factor
        T0 = 2 * math.pi * math.sqrt(I * 1e3 / (M * 1e3 * G * GM))
        rows.append(dict(name=f"ship {i + 1:04d}", system="I", displacement=M, KG=KG, KM=KG + GM, roll_inertia=I,
                         roll_period=T0, wave_moment=BASE["wave_moment"] * lam**3 * float(rng.uniform(0.8, 1.2)),
                         absorber_mass=mu * M, absorber_KG=BASE["absorber_KG"] * lam * float(rng.uniform(0.8, 1.2)),
                         depth=BASE["depth"] * lam, roll_damping_ratio=float(rng.uniform(*damping)),
                         gm_source="period"))
    return rows


def fleet_csv(n: int, seed: int = 0, damping=(0.03, 0.08)) -> str:
    """The synthetic fleet as the text of a vessel CSV file."""
    lines = [HEADER]
    for r in synthetic_fleet(n, seed, damping):
        lines.append(",".join([r["name"], r["system"]] + [f"{r[k]:.6g}" for k in (
            "displacement", "KG", "KM", "roll_inertia", "roll_period", "wave_moment", "absorber_mass", "absorber_KG",
            "depth", "roll_damping_ratio")] + [r["gm_source"]]))
    return "\n".join(lines) + "\n"
