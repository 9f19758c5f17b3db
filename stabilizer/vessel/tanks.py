"""Anti-roll tanks as built: a U-tube or a free-surface tank from its geometry.

Each tank type maps, at a filling level, onto the ship model's point absorber (docs/theory.md §7):
an effective mass m_e on a transverse track at depth d_e below G, natural frequency ω_t, driven by
gravity (m_e·g) and by the hull's angular acceleration (m_e·d_e). The maps are derived from the
liquid's kinetic and potential energies in ``tests/validation/test_tanks.py`` (sympy); the
formulas below cite that derivation.

U-tube (Lloyd 1989, ch. 13; Holden, Perez & Fossen 2011, eqs. 11–15), fill h above the duct
centreline, tank angle τ = 2z/W for a reservoir level change z:

    Q_t  = ρ w_r W² x_t / 2                      (the transfer moment, kg·m)
    L_t  = h + W w_r / (2 h_d),   ω_t² = g / L_t  (Lloyd's duct length W)
    a_ττ = Q_t L_t,  c_ττ = c_τφ = Q_t g,  a_τφ = Q_t (z_d + h)
    m_e  = Q_t / L_t,  d_e = z_d + h,  u = L_t τ

with z_d the duct centreline's depth below G: the effective point lies h *below the duct*
(``effective_KG = duct_KG − h``), not at the liquid's centre. The map is exact for the linear
equations (with the liquid counted as a solid weight in the row's mass data: a U-tube whose
liquid does not flow moves rigidly). The free-surface GM loss of the modelled flow is
Q_t/(M·GM), independent of the fill; each reservoir's own surface adds ρ x_t w_r³/12 (reported,
not a dynamic mode of the model).

Free-surface tank (rectangular, breadth b, length l, depth h; Graham & Rodriguez 1952; Abramson,
NASA SP-106, 1966; Ibrahim 2005, ch. 1), the antisymmetric modes k_n = (2n−1)π/b:

    ω_n² = g k_n tanh(k_n h)
    m_n  = 8 ρ l tanh(k_n h) / (k_n³ b)
    z_n  = h − (2/k_n) tanh(k_n h / 2)            (height above the bottom of the rotational
                                                   coupling; Housner's base-pressure height is
                                                   z_n + g/ω_n²)
    Σ m_n g/ω_n² = ρ l b³/12                      (the free-surface moment: the sum rule)

The first mode is the tuned absorber; the others are held locked (they carry 1 − 96/π⁴ = 1.45 %
of the free-surface moment at any depth, counted in the GM loss). With the modes locked the
liquid is the Stokes–Joukowski liquid of a closed box, whose roll inertia is less than the solid
one by ΔI = ρ l [h b³/3 − Σ 64 tanh(k_n h/2)/(b k_n⁵)] (the torsion constant of the rectangle): it is
reported beside the design, which keeps the row's inertia (warned above 1 % of it).
Below h/b = 0.1 the linear model is a first approximation (shallow-water sloshing forms bores
near resonance: Verhagen & van Wijngaarden 1965; Faltinsen & Timokha 2009, ch. 8).

Everything here is SI and pure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import ClassVar

from ..errors import InputError, Problem
from .schema import group
from ..records import fields_dict

__all__ = ["Tank", "UTubeTank", "FreeSurfaceTank", "TankAbsorber", "TANK_TYPES", "TANK_FIELDS", "make_tank",
           "SEAWATER", "SHALLOW_DEPTH_RATIO", "MODES"]

G = 9.80665
#: density of sea water [kg/m³]
SEAWATER = 1025.0
#: the depth ratio h/b below which a free-surface tank's linear model is a first approximation
SHALLOW_DEPTH_RATIO = 0.1
#: the number of antisymmetric sloshing modes summed for the inertia correction and the checks
MODES = 200
#: the depth k h beyond which a free-surface tank is deep (tanh(k h) = 1 − 10⁻⁶): its depth tunes it no more
DEEP_KH = math.atanh(1.0 - 1e-6)


@dataclass(frozen=True)
class TankAbsorber:
    """A tank at one fill as the ship model's point absorber (SI).

    Attributes
    ----------
    fill : float
        The filling level [m] (U-tube: above the duct centreline; free surface: the depth).
    mass : float
        The effective mass m_e [kg].
    KG : float
        The equivalent point's height above the keel [m] (``effective_KG``).
    omega : float
        The natural frequency ω_t [rad/s].
    level_per_stroke : float
        The level change at the tank's wall (U-tube: in a reservoir) per metre of the point's
        stroke [m/m].
    level_max : float
        The largest level change the geometry allows at this fill [m] (overflow or running dry,
        whichever comes first).
    liquid_mass : float
        The liquid [kg].
    free_surface_moment : float
        ρ·i of every free surface at this fill [kg·m]; GM loss = this / M.
    model_moment : float
        The part the model's absorber carries, m_e g/ω_t² [kg·m] (the ship model's μj/Q² · M·GM).
    inertia_correction : float
        The row's roll inertia minus the inertia the model's hull must have [kg·m²] (0 for a
        U-tube; the solid minus the Stokes–Joukowski liquid for a free-surface tank).
    """

    fill: float
    mass: float
    KG: float
    omega: float
    level_per_stroke: float
    level_max: float
    liquid_mass: float
    free_surface_moment: float
    model_moment: float
    inertia_correction: float = 0.0

    @property
    def period(self) -> float:
        return 2.0 * math.pi / self.omega

    def stroke_limit(self) -> float:
        """The largest stroke of the point absorber the level allows [m]."""
        return self.level_max / self.level_per_stroke


class Tank:
    """A tank type: its geometry (frozen dataclass fields, SI) and its map onto the point absorber.

    A type is a plug-in: a subclass registered in :data:`TANK_TYPES` under its ``type`` name,
    whose fields are the vessel file's ``tank_*`` columns (:data:`COLUMNS`).
    """

    type: ClassVar[str] = ""
    #: field name -> the vessel file's column
    COLUMNS: ClassVar[dict] = {}
    #: the columns a row must give
    REQUIRED: ClassVar[tuple] = ()

    def fill_range(self) -> tuple[float, float]:
        """The fills [m] at which the tank works (open interval)."""
        raise NotImplementedError

    def tuning_range(self) -> tuple[float, float]:
        """The fills [m] over which the fill tunes the tank: where its frequency still moves with it."""
        return self.fill_range()

    def absorber(self, fill: float) -> TankAbsorber:
        """The tank at ``fill`` [m] as the ship model's point absorber (heights above the keel).

        Raises
        ------
        ValueError
            For a fill outside :meth:`fill_range`.
        """
        raise NotImplementedError

    def _check_fill(self, fill) -> float:
        lo, hi = self.fill_range()
        if not (isinstance(fill, (int, float)) and not isinstance(fill, bool) and lo < fill < hi):
            raise ValueError(f"a {self.type} tank's fill must be between {lo:g} and {hi:g} m, not {fill!r}")
        return float(fill)

    def fill_for_frequency(self, omega: float) -> float:
        """The fill [m] at which the tank's natural frequency is ``omega`` [rad/s] (NaN: none)."""
        raise NotImplementedError

    def link(self, vessel, model_GM: float):
        """The :class:`~stabilizer.models.links.DesignLink` that makes the fill a design
        variable through Q (μ and α follow the fill) for a row mapped with GM ``model_GM``."""
        raise NotImplementedError

    def outline(self) -> dict:
        """The tank's walls for a drawing: heights above the keel and half-widths [m]."""
        raise NotImplementedError

    def to_dict(self) -> dict:
        return {"type": self.type, **fields_dict(self)}


#: a tank dimension beyond this is a unit mistake, not a tank [m]
PLAUSIBLE_LENGTH = 200.0
#: the liquids a tank holds [kg/m³]: from light oils to heavy brines
PLAUSIBLE_DENSITY = (600.0, 1600.0)


def _floats(tank) -> None:
    """Whole numbers become floats (``UTubeTank(spacing=8, …)``); anything else is checked as given."""
    for f in fields(tank):
        value = getattr(tank, f.name)
        if isinstance(value, int) and not isinstance(value, bool):
            object.__setattr__(tank, f.name, float(value))


def _check(tank, problems, require_positive=()):
    _floats(tank)
    for name in require_positive:
        value = getattr(tank, name)
        if not (isinstance(value, float) and math.isfinite(value) and value > 0):
            problems.append(Problem("must be a positive number of metres" if name != "density" else
                                    "must be a positive density (sea water 1025 kg/m³, fresh 1000)",
                                    column=tank.COLUMNS[name], value=value))
        elif name == "density" and not PLAUSIBLE_DENSITY[0] <= value <= PLAUSIBLE_DENSITY[1]:
            problems.append(Problem(f"{value:g} kg/m³ is not a tank liquid's density (valid: {PLAUSIBLE_DENSITY[0]:g}–"
                                    f"{PLAUSIBLE_DENSITY[1]:g} kg/m³; check the unit, t/m^3 written as kg/m^3?)",
                                    column=tank.COLUMNS[name], value=value))
        elif name != "density" and value > PLAUSIBLE_LENGTH:
            problems.append(Problem(f"{value:g} m is not plausible for a tank (valid: up to {PLAUSIBLE_LENGTH:g} m); check "
                                    "the unit in the header (mm written as m?)", column=tank.COLUMNS[name], value=value))


@dataclass(frozen=True)
class UTubeTank(Tank):
    """A U-tube tank: two wing reservoirs joined by a duct (Lloyd 1989; Holden, Perez & Fossen 2011).

    Parameters (SI) mirror the columns: ``spacing`` W between the reservoirs' centres,
    ``reservoir_width`` w_r, ``duct_height`` h_d, ``length`` x_t fore and aft, ``duct_KG`` the duct
    centreline above the keel, ``height`` the reservoirs' height above the duct centreline,
    ``density`` ρ.
    """

    spacing: float
    reservoir_width: float
    duct_height: float
    length: float
    duct_KG: float
    height: float
    density: float = SEAWATER

    type: ClassVar[str] = "u_tube"
    COLUMNS: ClassVar[dict] = {"spacing": "tank_spacing", "reservoir_width": "tank_reservoir_width",
                               "duct_height": "tank_duct_height", "length": "tank_length",
                               "duct_KG": "tank_duct_KG", "height": "tank_height", "density": "tank_density"}
    REQUIRED: ClassVar[tuple] = ("spacing", "reservoir_width", "duct_height", "length", "duct_KG", "height")

    def __post_init__(self) -> None:
        problems: list[Problem] = []
        _check(self, problems, ("spacing", "reservoir_width", "duct_height", "length", "height", "density"))
        if not (isinstance(self.duct_KG, float) and math.isfinite(self.duct_KG) and
                abs(self.duct_KG) <= PLAUSIBLE_LENGTH):
            problems.append(Problem(f"must be a number of metres above the keel (up to {PLAUSIBLE_LENGTH:g} m)",
                                    column="tank_duct_KG", value=self.duct_KG))
        if problems:
            raise InputError(problems)
        if not self.spacing > self.reservoir_width:
            problems.append(Problem(f"the reservoirs overlap: the spacing of their centres must exceed their width "
                                    f"{self.reservoir_width:g} m", column="tank_spacing", value=self.spacing))
        if not self.height > self.duct_height / 2.0:
            problems.append(Problem(f"the reservoirs must rise above the duct's top, half the duct height "
                                    f"({self.duct_height / 2:g} m) above its centreline", column="tank_height",
                                    value=self.height))
        if self.duct_KG - self.duct_height / 2.0 < 0.0:
            problems.append(Problem(f"the duct's bottom ({self.duct_KG - self.duct_height / 2:g} m) is below the keel",
                                    column="tank_duct_KG", value=self.duct_KG))
        if problems:
            raise InputError(problems)

    @property
    def transfer_moment(self) -> float:
        """Q_t = ρ w_r W² x_t / 2 [kg·m] (test_tanks: the potential energy ρ g w_r x_t z² and the
        gravity coupling)."""
        return self.density * self.reservoir_width * self.spacing**2 * self.length / 2.0

    @property
    def duct_length_term(self) -> float:
        """W w_r/(2 h_d) [m]: the duct's part of the equivalent pendulum length L_t."""
        return self.spacing * self.reservoir_width / (2.0 * self.duct_height)

    def pendulum_length(self, fill: float) -> float:
        """L_t = h + W w_r/(2 h_d) = g/ω_t² [m] (Lloyd's relation, derived in test_tanks)."""
        return fill + self.duct_length_term

    def fill_range(self) -> tuple[float, float]:
        return self.duct_height / 2.0, self.height

    def liquid_mass(self, fill: float) -> float:
        """ρ x_t [2 w_r (h + h_d/2) + (W − w_r) h_d] [kg]: both reservoirs from the duct's bottom, and
        the duct between their inner walls."""
        return self.density * self.length * (2.0 * self.reservoir_width * (fill + self.duct_height / 2.0)
                                             + (self.spacing - self.reservoir_width) * self.duct_height)

    def liquid_KG(self, fill: float) -> float:
        """The liquid's centre of gravity above the keel at rest [m] (for the loading computer)."""
        bottom = self.duct_KG - self.duct_height / 2.0
        column = fill + self.duct_height / 2.0  # each reservoir, from the duct's bottom
        reservoirs = 2.0 * self.reservoir_width * column
        duct = (self.spacing - self.reservoir_width) * self.duct_height
        return bottom + (reservoirs * column / 2.0 + duct * self.duct_height / 2.0) / (reservoirs + duct)

    def absorber(self, fill: float) -> TankAbsorber:
        fill = self._check_fill(fill)
        L = self.pendulum_length(fill)
        own = 2.0 * self.density * self.length * self.reservoir_width**3 / 12.0
        return TankAbsorber(
            fill=fill, mass=self.transfer_moment / L, KG=self.duct_KG - fill, omega=math.sqrt(G / L),
            level_per_stroke=self.spacing / (2.0 * L),  # z = (W/2)τ, u = L_t τ
            level_max=min(self.height - fill, fill - self.duct_height / 2.0),
            liquid_mass=self.liquid_mass(fill), free_surface_moment=self.transfer_moment + own,
            model_moment=self.transfer_moment)

    def fill_for_frequency(self, omega: float) -> float:
        return G / omega**2 - self.duct_length_term

    def link(self, vessel, model_GM: float):
        from ..models.links import UTubeLink

        GM = model_GM
        return UTubeLink((self.transfer_moment / (vessel.displacement * GM),
                          (vessel.KG - self.duct_KG - self.duct_length_term) / GM,
                          self.spacing / GM, self.height / GM, self.duct_height / GM, self.duct_length_term / GM))

    def outline(self) -> dict:
        half = self.spacing / 2.0
        return {"bottom": self.duct_KG - self.duct_height / 2.0, "duct_top": self.duct_KG + self.duct_height / 2.0,
                "top": self.duct_KG + self.height, "outer": half + self.reservoir_width / 2.0,
                "inner": half - self.reservoir_width / 2.0}


def _modes(b: float, h: float, n: int = MODES):
    """(k_n, tanh(k_n h)) of the first ``n`` antisymmetric modes of a rectangular tank."""
    out = []
    for i in range(1, n + 1):
        k = (2 * i - 1) * math.pi / b
        out.append((k, math.tanh(k * h)))
    return out


@dataclass(frozen=True)
class FreeSurfaceTank(Tank):
    """A rectangular free-surface (flume) tank across the ship.

    Parameters (SI): ``breadth`` b athwartships, ``length`` l fore and aft, ``bottom_KG`` its bottom
    above the keel, ``height`` its inner height, ``density`` ρ.
    """

    breadth: float
    length: float
    bottom_KG: float
    height: float
    density: float = SEAWATER

    type: ClassVar[str] = "free_surface"
    COLUMNS: ClassVar[dict] = {"breadth": "tank_breadth", "length": "tank_length", "bottom_KG": "tank_bottom_KG",
                               "height": "tank_height", "density": "tank_density"}
    REQUIRED: ClassVar[tuple] = ("breadth", "length", "bottom_KG", "height")

    def __post_init__(self) -> None:
        problems: list[Problem] = []
        _check(self, problems, ("breadth", "length", "height", "density"))
        if not (isinstance(self.bottom_KG, float) and math.isfinite(self.bottom_KG) and
                0.0 <= self.bottom_KG <= PLAUSIBLE_LENGTH):
            problems.append(Problem(f"must be a number of metres at or above the keel (up to {PLAUSIBLE_LENGTH:g} m)",
                                    column="tank_bottom_KG", value=self.bottom_KG))
        if problems:
            raise InputError(problems)

    @property
    def k(self) -> float:
        """k_1 = π/b [1/m]."""
        return math.pi / self.breadth

    def fill_range(self) -> tuple[float, float]:
        return 0.0, self.height

    def tuning_range(self) -> tuple[float, float]:
        """Up to k h = 7.25 at most (tanh(k h) = 1 − 10⁻⁶): deeper, the first mode's frequency no longer
        moves with the depth, and the depth is no knob."""
        return 0.0, min(self.height, DEEP_KH / self.k)

    def modal(self, fill: float, n: int = 1) -> tuple[float, float, float]:
        """(ω_n [rad/s], m_n [kg], z_n [m above the bottom]) of antisymmetric mode ``n`` at depth ``fill``
        (derived in test_tanks)."""
        k = (2 * n - 1) * math.pi / self.breadth
        t = math.tanh(k * fill)
        mass = 8.0 * self.density * self.length * t / (k**3 * self.breadth)
        return math.sqrt(G * k * t), mass, fill - 2.0 * math.tanh(k * fill / 2.0) / k

    def inertia_correction(self, fill: float) -> float:
        """ΔI = ρ l [h b³/3 − Σ 64 tanh(k_n h/2)/(b k_n⁵)] [kg·m²]: the solid liquid's roll inertia minus the
        Stokes–Joukowski liquid's (modes locked), independent of the axis (derived in test_tanks)."""
        b, h = self.breadth, fill
        total = sum(64.0 * math.tanh(k * h / 2.0) / (b * k**5) for k, _ in _modes(b, h))
        return self.density * self.length * (h * b**3 / 3.0 - total)

    def liquid_KG(self, fill: float) -> float:
        """The liquid's centre of gravity above the keel at rest [m] (for the loading computer)."""
        return self.bottom_KG + fill / 2.0

    def absorber(self, fill: float) -> TankAbsorber:
        fill = self._check_fill(fill)
        omega, mass, z1 = self.modal(fill)
        t = math.tanh(self.k * fill)
        return TankAbsorber(
            fill=fill, mass=mass, KG=self.bottom_KG + z1, omega=omega,
            level_per_stroke=4.0 * t / math.pi,  # the wall elevation per unit modal displacement
            level_max=min(self.height - fill, fill),
            liquid_mass=self.density * self.length * self.breadth * fill,
            free_surface_moment=self.density * self.length * self.breadth**3 / 12.0,
            model_moment=mass * G / omega**2, inertia_correction=self.inertia_correction(fill))

    def fill_for_frequency(self, omega: float) -> float:
        t = omega**2 / (G * self.k)
        return math.atanh(t) / self.k if 0.0 < t < 1.0 else math.nan

    def link(self, vessel, model_GM: float):
        from ..models.links import FreeSurfaceLink

        GM = model_GM
        model_moment = 8.0 * self.density * self.length * self.breadth**3 / math.pi**4  # m_1 g/ω_1², any depth
        return FreeSurfaceLink((model_moment / (vessel.displacement * GM), (vessel.KG - self.bottom_KG) / GM,
                                self.k * GM, self.height / GM))

    def outline(self) -> dict:
        return {"bottom": self.bottom_KG, "top": self.bottom_KG + self.height, "outer": self.breadth / 2.0}


#: the tank types, by the ``tank`` column's value
TANK_TYPES = {cls.type: cls for cls in (UTubeTank, FreeSurfaceTank)}

#: every tank column (besides ``tank``), with its unit and meaning declared once in :mod:`.schema`
TANK_FIELDS = group("tank")


def make_tank(kind: str, values: dict) -> tuple[Tank | None, list[Problem]]:
    """The tank of type ``kind`` from a row's ``tank_*`` values (SI; None when absent), or the problems.

    A column that the type does not use is refused (it would be silently ignored).
    """
    problems: list[Problem] = []
    cls = TANK_TYPES.get(kind)
    if cls is None:
        return None, [Problem(f"valid tank types are {' and '.join(TANK_TYPES)} (empty: the point absorber of "
                              "absorber_mass and absorber_KG)", column="tank", value=kind)]
    own = set(cls.COLUMNS.values()) | {"tank_fill"}
    for column, value in values.items():
        if column.startswith("tank_") and value is not None and column not in own:
            problems.append(Problem(f"a {kind} tank has no such dimension (its columns are "
                                    f"{', '.join(sorted(own))})", column=column, value=value))
    for name in cls.REQUIRED:
        if values.get(cls.COLUMNS[name]) is None:
            problems.append(Problem(f"a {kind} tank needs this dimension", column=cls.COLUMNS[name]))
    if problems:
        return None, problems
    kwargs = {name: values[column] for name, column in cls.COLUMNS.items() if values.get(column) is not None}
    kwargs = {k: float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v for k, v in kwargs.items()}
    try:
        return cls(**kwargs), []
    except InputError as exc:
        return None, list(exc.problems)
