"""The hull's roll damping from its main dimensions: the simplified Ikeda method.

Kawahara, Maekawa & Ikeda (2009), *A simple prediction formula of roll damping of conventional
cargo ships on the basis of Ikeda's method and its limitation*, STAB 2009 (and the authors' program
Roll_Damping.for, 2009): regression formulas fitted to Ikeda's component method for conventional cargo
ships at zero speed. The nondimensional damping B̂44 = B44/(ρ∇B²)·√(B/2g), ∇ = L_pp B d C_B, is the
sum of

* the friction component (Kato's formula; Ikeda, Himeno & Tanaka 1978): B̂_F, linear in φ̇;
* the wave component B̂_W, a regression in B/d, C_B, C_M, OG/d and ω̂ = ω√(B/2g): linear;
* the eddy component B̂_E = 4ω̂φ_a/(3πC_B(B/d)³)·C_R: quadratic (∝ φ_a);
* the bilge-keel component B̂_BK, a regression in bBK/B, lBK/L_pp, φ_a [deg] and the hull's form.

**Validity** (the paper's, and the program's refusals): 2.5 ≤ B/d ≤ 4.5, 0.5 ≤ C_B ≤ 0.85,
0.9 ≤ C_M ≤ 0.99, −1.5 ≤ OG/d ≤ 0.2 (OG from the waterline down to G), ω̂ ≤ 1, and with bilge keels
0.05 ≤ lBK/L_pp ≤ 0.4 and 0.01 ≤ bBK/B ≤ 0.06. Outside them the method extrapolates badly
(Alexandersson, Mao & Ringsberg 2021 found most modern ships outside, and the wave component's
extrapolation to blame): a row outside is refused, naming each quantity and its range.

**The ship model's ζ0 and β.** The method gives the equivalent linear damping at one amplitude,
B44(φ_a) = B1 + (8/3π)ωφ_a·B2 (ITTC 7.5-02-07-04.5 §3.2). Evaluated at the roll frequency ω0 over
φ_a = 2°–20° and fitted by least squares in φ_a, it gives B1 and B2 (the bilge keel's part is not
exactly linear in φ_a: the fit's largest relative residual is reported); then ζ0 = B1/(2Iω0) and
β = B2/I with the ship model's inertia I = MgGM/ω0².

Everything here is SI and pure; ρ = 1025 kg/m³, ν = 1.14·10⁻⁶ m²/s (sea water at 15 °C, the program's).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError, Problem
from .schema import group

__all__ = ["MainDimensions", "ikeda_components", "ikeda_damping", "IkedaDamping", "IKEDA_FIELDS", "LIMITS",
           "FIT_AMPLITUDES"]

#: the method's gravity (its program's, in ω̂ = ω√(B/2g) and the nondimensional damping: the regression was
#: fitted with it)
G = 9.81
RHO = 1025.0
NU = 1.14e-6
#: the row's columns of the method
IKEDA_FIELDS = group("ikeda")
#: the method's validity: quantity -> (lower, upper, its column(s))
LIMITS = {"B/d": (2.5, 4.5, "beam, draft"), "C_B": (0.5, 0.85, "block_coefficient"),
          "C_M": (0.9, 0.99, "midship_coefficient"), "OG/d": (-1.5, 0.2, "draft, KG"),
          "omega_hat": (0.0, 1.0, "roll_period, beam"), "lBK/Lpp": (0.05, 0.4, "bilge_keel_length"),
          "bBK/B": (0.01, 0.06, "bilge_keel_breadth")}
#: the roll amplitudes [deg] over which B1 and B2 are fitted
FIT_AMPLITUDES = tuple(float(a) for a in range(2, 21, 2))


@dataclass(frozen=True)
class MainDimensions:
    """A hull's main dimensions for the method (SI): L_pp, B, d, C_B, C_M, OG (down from the waterline
    to G), and the bilge keels' length and breadth (None: none)."""

    length_pp: float
    beam: float
    draft: float
    block_coefficient: float
    midship_coefficient: float
    OG: float
    bilge_keel_length: float | None = None
    bilge_keel_breadth: float | None = None

    @property
    def ratios(self) -> dict:
        r = {"B/d": self.beam / self.draft, "C_B": self.block_coefficient, "C_M": self.midship_coefficient,
             "OG/d": self.OG / self.draft}
        if self.bilge_keel_length is not None:
            r["lBK/Lpp"] = self.bilge_keel_length / self.length_pp
            r["bBK/B"] = self.bilge_keel_breadth / self.beam
        return r

    def omega_hat(self, omega: float) -> float:
        return omega * math.sqrt(self.beam / (2.0 * G))

    def problems(self, omega: float) -> list[Problem]:
        """Each quantity outside the method's validity, naming its column(s) and range."""
        out = []
        values = {**self.ratios, "omega_hat": self.omega_hat(omega)}
        for name, value in values.items():
            lo, hi, columns = LIMITS[name]
            slack = 1e-9 * max(abs(lo), abs(hi), 1.0)  # a limit met in decimal (1.9/38 = 0.05) is met
            if not lo - slack <= value <= hi + slack:
                out.append(Problem(f"the simplified Ikeda method (Kawahara, Maekawa & Ikeda 2009) holds for "
                                   f"{lo:g} ≤ {name} ≤ {hi:g}; this row has {name} = {value:.6g} (from {columns}): "
                                   "give roll_damping_ratio (and roll_damping_quadratic) from a decay test or "
                                   "another method instead", column=columns.split(",")[0].strip(), value=round(value, 6)))
        return out


def _wave(x1, x2, x3, x4, x5):
    """B̂_W of Kawahara et al. (2009): x1 = B/d, x2 = C_B, x3 = C_M, x4 = 1 − OG/d, x5 = ω̂."""
    a111 = -0.002222 * x1**3 + 0.040871 * x1**2 - 0.286866 * x1 + 0.599424
    a112 = 0.010185 * x1**3 - 0.161176 * x1**2 + 0.904989 * x1 - 1.641389
    a113 = -0.015422 * x1**3 + 0.220371 * x1**2 - 1.084987 * x1 + 1.834167
    a121 = -0.0628667 * x1**4 + 0.4989259 * x1**3 + 0.52735 * x1**2 - 10.7918672 * x1 + 16.616327
    a122 = 0.1140667 * x1**4 - 0.8108963 * x1**3 - 2.2186833 * x1**2 + 25.1269741 * x1 - 37.7729778
    a123 = -0.0589333 * x1**4 + 0.2639704 * x1**3 + 3.1949667 * x1**2 - 21.8126569 * x1 + 31.4113508
    a124 = 0.0107667 * x1**4 + 0.0018704 * x1**3 - 1.2494083 * x1**2 + 6.9427931 * x1 - 10.2018992
    a131 = 0.192207 * x1**3 - 2.787462 * x1**2 + 12.507855 * x1 - 14.764856
    a132 = -0.350563 * x1**3 + 5.222348 * x1**2 - 23.974852 * x1 + 29.007851
    a133 = 0.237096 * x1**3 - 3.535062 * x1**2 + 16.368376 * x1 - 20.539908
    a134 = -0.067119 * x1**3 + 0.966362 * x1**2 - 4.407535 * x1 + 5.894703
    a11 = a111 * x2**2 + a112 * x2 + a113
    a12 = a121 * x2**3 + a122 * x2**2 + a123 * x2 + a124
    a13 = a131 * x2**3 + a132 * x2**2 + a133 * x2 + a134
    aa111 = 17.945 * x1**3 - 166.294 * x1**2 + 489.799 * x1 - 493.142
    aa112 = -25.507 * x1**3 + 236.275 * x1**2 - 698.683 * x1 + 701.494
    aa113 = 9.077 * x1**3 - 84.332 * x1**2 + 249.983 * x1 - 250.787
    aa121 = -16.872 * x1**3 + 156.399 * x1**2 - 460.689 * x1 + 463.848
    aa122 = 24.015 * x1**3 - 222.507 * x1**2 + 658.027 * x1 - 660.665
    aa123 = -8.56 * x1**3 + 79.549 * x1**2 - 235.827 * x1 + 236.579
    aa11 = aa111 * x2**2 + aa112 * x2 + aa113
    aa12 = aa121 * x2**2 + aa122 * x2 + aa123
    aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0
    a1 = (a11 * x4**2 + a12 * x4 + a13) * aa1
    a2 = -1.402 * x4**3 + 7.189 * x4**2 - 10.993 * x4 + 9.45
    c = (
        (-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827),
        (61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917, -43358.7938, 4714.7918),
        (-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392, 95501.4948, -10682.8619),
        (-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189, 58039.7328, -4774.6414),
        (709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259, -457313.6939, 46600.823),
        (-822735.9289, 3238899.7308, -5256636.5472, 4500543.147, -2143487.3508, 538548.1194, -55751.1528),
        (299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393, -196679.7143, 20467.0904),
    )  # A31 … A37, each a sextic in C_B (highest power first)
    a3k = [sum(coef * x2 ** (6 - i) for i, coef in enumerate(row)) for row in c]
    aa311 = (-17.102 * x2**3 + 41.495 * x2**2 - 33.234 * x2 + 8.8007) * x4 + 36.566 * x2**3 - 89.203 * x2**2 \
        + 71.8 * x2 - 18.108
    aa31 = (-0.3767 * x1**3 + 3.39 * x1**2 - 10.356 * x1 + 11.588) * aa311
    aa32 = -0.0727 * x1**2 + 0.7 * x1 - 1.2818
    xx4 = x4 - aa32
    aa3 = aa31 * (-1.05584 * xx4**9 + 12.688 * xx4**8 - 63.70534 * xx4**7 + 172.84571 * xx4**6 - 274.05701 * xx4**5
                  + 257.68705 * xx4**4 - 141.40915 * xx4**3 + 44.13177 * xx4**2 - 7.1654 * xx4 - 0.0495 * x1**2
                  + 0.4518 * x1 - 0.61655)
    a3 = sum(a3k[i] * x4 ** (6 - i) for i in range(7)) + aa3
    return a1 / x5 * math.exp(-a2 * (math.log(x5) - a3) ** 2 / 1.44)


def ikeda_components(dims: MainDimensions, omega: float, phi_deg: float) -> dict:
    """B̂_F, B̂_W, B̂_E, B̂_BK and B̂44 at the roll frequency ``omega`` [rad/s] and amplitude ``phi_deg``
    [deg] (module docstring; zero speed)."""
    L, B, d, cb, cm = dims.length_pp, dims.beam, dims.draft, dims.block_coefficient, dims.midship_coefficient
    bd, ogd = B / d, dims.OG / d
    phi = math.radians(phi_deg)
    period = 2.0 * math.pi / omega
    w_hat = dims.omega_hat(omega)
    scale = RHO * L * B**3 * d * cb / math.sqrt(B / (2.0 * G))  # B44 = B̂44 · scale
    # friction (Kato): the mean radius and wetted surface, the laminar-boundary-layer coefficient
    r_f = d * ((0.887 + 0.145 * cb) * (1.7 + cb * bd) - 2.0 * ogd) / math.pi
    s_f = L * (1.75 * d + cb * B)
    c_f = 1.328 * (3.22 * r_f**2 * phi**2 / (period * NU)) ** -0.5
    b_f = 4.0 / (3.0 * math.pi) * RHO * s_f * r_f**3 * phi * omega * c_f / scale
    b_w = _wave(bd, cb, cm, 1.0 - ogd, w_hat)
    # eddy
    fe1 = (-0.0182 * cb + 0.0155) * (bd - 1.8) ** 3
    fe2 = -79.414 * cb**4 + 215.695 * cb**3 - 215.883 * cb**2 + 93.894 * cb - 14.848
    be1 = (3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd * ((0.9717 * cb**2 - 1.55 * cb + 0.723) * ogd
                                                             + 0.04567 * cb + 0.9408)
    be2 = (0.25 * ogd + 0.95) * ogd - 219.2 * cb**3 + 443.7 * cb**2 - 283.3 * cb + 59.6
    be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6
    c_r = (fe1 + fe2) * math.exp(be1 + be2 * cm**be3)
    b_e = 4.0 * w_hat * phi / (3.0 * math.pi * cb * bd**3) * c_r
    # bilge keels (φ in degrees in this regression)
    b_bk = 0.0
    if dims.bilge_keel_length is not None:
        lbk, bbk = dims.bilge_keel_length / L, dims.bilge_keel_breadth / B
        f1 = (-0.3651 * cb + 0.3907) * (bd - 2.83) ** 2 - 2.21 * cb + 2.632
        f2 = 0.00255 * phi_deg**2 + 0.122 * phi_deg + 0.4794
        f3 = (-0.8913 * bbk**2 - 0.0733 * bbk) * lbk**2 + (5.2857 * bbk**2 - 0.01185 * bbk + 0.00189) * lbk
        g1 = (5.0 * bbk + 0.3 * bd - 0.2 * lbk + 0.00125 * phi_deg**2 - 0.0425 * phi_deg - 1.86) * ogd
        g2 = -15.0 * bbk + 1.2 * cb - 0.1 * bd - 0.0657 * ogd**2 + 0.0586 * ogd + 1.6164
        g3 = 2.5 * ogd + 15.75
        b_bk = f1 * f2 * f3 * math.exp(g1 + g2 * cm**g3) * w_hat
    return {"friction": b_f, "wave": b_w, "eddy": b_e, "bilge_keel": b_bk, "total": b_f + b_w + b_e + b_bk,
            "scale": scale}


@dataclass(frozen=True)
class IkedaDamping:
    """ζ0 and β of a hull from the simplified Ikeda method (module docstring), with the fit's evidence."""

    zeta: float
    beta: float
    B1: float  # [N·m·s]
    B2: float  # [N·m·s²]
    omega_hat: float
    fit_residual: float  # the largest relative residual of B44(φ_a) = B1 + (8/3π)ωφ_a·B2 over FIT_AMPLITUDES
    components: dict  # B̂ of each component at 10°
    ratios: dict

    def to_dict(self) -> dict:
        return {"method": "simplified Ikeda (Kawahara, Maekawa & Ikeda 2009), zero speed", "zeta": self.zeta,
                "beta": self.beta, "B1": self.B1, "B2": self.B2, "omega_hat": self.omega_hat,
                "fit_amplitudes_deg": list(FIT_AMPLITUDES), "fit_residual": self.fit_residual,
                "components_at_10_deg": dict(self.components), "ratios": dict(self.ratios)}


def ikeda_damping(dims: MainDimensions, omega0: float, inertia: float) -> IkedaDamping:
    """ζ0 and β at the roll frequency ``omega0`` for the model's roll inertia ``inertia`` [kg·m²].

    Raises
    ------
    InputError
        For a hull outside the method's validity (each quantity named with its range).
    """
    problems = dims.problems(omega0)
    if problems:
        raise InputError(problems)
    phis = [math.radians(a) for a in FIT_AMPLITUDES]
    values = [ikeda_components(dims, omega0, a) for a in FIT_AMPLITUDES]
    b44 = [v["total"] * v["scale"] for v in values]
    n = len(phis)
    mx, my = sum(phis) / n, sum(b44) / n
    slope = sum((x - mx) * (y - my) for x, y in zip(phis, b44)) / sum((x - mx) ** 2 for x in phis)
    B1 = my - slope * mx
    B2 = slope / (8.0 / (3.0 * math.pi) * omega0)
    residual = max(abs(B1 + slope * x - y) / abs(y) for x, y in zip(phis, b44))
    at10 = ikeda_components(dims, omega0, 10.0)
    return IkedaDamping(zeta=B1 / (2.0 * inertia * omega0), beta=B2 / inertia, B1=B1, B2=B2,
                        omega_hat=dims.omega_hat(omega0), fit_residual=residual,
                        components={k: v for k, v in at10.items() if k != "scale"}, ratios=dims.ratios)
