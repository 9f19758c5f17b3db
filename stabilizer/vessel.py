"""Vessel data → dimensionless parameters and physical scales (paper, Section 3).

Everything here is SI (kg, m, s, N·m, rad) and pure: no files, units or pandas.

The analogy of Section 3
------------------------
The vessel rolling about its centre of gravity is modelled as a pendulum whose length
is the metacentric height, ``l = GM``; the absorber (tank water or damper mass) sits
``l0 = KG − absorber_KG`` below the centre of gravity. Then

    ω0 = 2π / T0                      (the vessel's still-water roll period)
    μ  = m / M                        (absorber mass over displacement)
    α  = l0 / l = (KG − KG_B) / GM
    ε  = M_w H / (I ω0²)              (wave moment per metre of wave height × H,
                                       over the roll inertia incl. added inertia)
    κ0 = 2 ζ0                         (roll damping ratio ζ0, fraction of critical)
    Q  = T0 / T_a                     (if the absorber period T_a is given)
    κ  = 2 ζ_a Q                      (absorber damping ratio ζ_a: b = 2 ζ_a m ω_a)

Results map back with: roll angle R [rad]; absorber displacement u = w·GM [m];
time t = τ/ω0 [s]; absorber period T_a = T0/Q [s]; absorber damping
b = κ m ω0 [N·s/m].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .errors import InputError, Problem
from .params import Params

__all__ = ["Vessel", "VesselMapping", "Scales", "map_vessel", "G", "NOMINAL_Q", "FIELDS", "EXAMPLES", "BOUND_FIELDS"]

#: standard gravity [m/s²]
G = 9.80665

#: the paper's optimal tuning rule: Q = η = 1 (System I, TMD), Q = 2η = 2 (System II)
NOMINAL_Q = {"I": 1.0, "II": 2.0, "tmd": 1.0}

#: usual mass ratios (lower, upper, where the range comes from)
USUAL_MASS_RATIO = {
    "I": (0.01, 0.05, "anti-roll U-tanks hold a few per cent of the displacement"),
    "II": (0.002, 0.01, "TLP dampers are 0.2–1 % of the total mass (paper, Section 3.2)"),
}

#: bare-vessel resonant roll beyond which the harmonic balance is doubtful [rad]
LARGE_ROLL = math.radians(15.0)

#: relative disagreement of the two GM values that triggers a warning
GM_TOLERANCE = 0.05

#: the Vessel fields, in template order: name -> (kind, required, description)
FIELDS = {
    "name": ("text", True, "vessel or loading-condition name, unique in the file"),
    "system": ("text", True, "absorber system: I (U-tank, transversal), II (TLP damper, axial) or tmd"),
    "displacement": ("mass", True, "mass displacement M"),
    "KG": ("length", True, "centre of gravity above keel"),
    "KM": ("length", True, "metacentre above keel"),
    "roll_inertia": ("inertia", True, "roll moment of inertia I, including added inertia"),
    "roll_period": ("time", True, "natural roll period T0 in still water"),
    "wave_moment": ("moment", True, "roll exciting moment per metre of wave height, synchronous beam wave"),
    "wave_height": ("length", False, "wave height H (default 1 m)"),
    "absorber_mass": ("mass", True, "absorber mass m (tank water, damper mass)"),
    "absorber_KG": ("length", True, "absorber centre of gravity above keel, KG_B"),
    "roll_damping_ratio": ("dimensionless", True, "roll damping, fraction of critical ζ0; κ0 = 2ζ0"),
    "absorber_damping_ratio": ("dimensionless", False, "absorber damping, fraction of critical ζ_a; κ = 2ζ_a Q"),
    "absorber_period": ("time", False, "absorber natural period T_a; Q = T0/T_a"),
    "depth": ("length", False, "moulded depth, keel to deck: the highest an absorber can sit (default KM)"),
    "stroke_max": ("length", False, "largest absorber stroke amplitude the absorber allows (tuning limit)"),
    "beam": ("length", False, "moulded beam B: with it, System I designs get a U-tube tank geometry (Lloyd)"),
    "gm_source": ("text", False, "hydrostatic (GM = KM − KG, default) or period (GM = I ω0²/(M g))"),
    "Q_min": ("dimensionless", False, "tuning bound: smallest frequency ratio Q = T0/T_a the absorber can have"),
    "Q_max": ("dimensionless", False, "tuning bound: largest frequency ratio Q"),
    "kappa_min": ("dimensionless", False, "tuning bound: smallest absorber damping κ (e.g. the tank's own losses)"),
    "kappa_max": ("dimensionless", False, "tuning bound: largest absorber damping κ"),
    "alpha_min": ("dimensionless", False, "tuning bound: smallest position ratio α = (KG − KG_B)/GM (highest "
                                          "absorber)"),
    "alpha_max": ("dimensionless", False, "tuning bound: largest position ratio α (lowest absorber)"),
    "spectrum": ("text", False, "sea state of this row: pm, ittc or jonswap (default jonswap when Hs is given)"),
    "Hs": ("length", False, "sea state: significant wave height"),
    "Tp": ("time", False, "sea state: spectral peak period"),
    "gamma": ("dimensionless", False, "sea state: JONSWAP peak factor γ (default 3.3)"),
    "moment_table": ("text", False, "tabulated roll moment M(ω) per metre of wave amplitude for irregular seas: a "
                                    "file next to this one (rao.csv), a sheet of another workbook (rao.xlsx#RAO) "
                                    "or of this workbook (#RAO); default: scaled from wave_moment by wave slope"),
    "notes": ("text", False, "free text"),
}

#: an example value per field, for the template's explanation sheet (the paper's ship, Section 3.1)
EXAMPLES = {
    "name": "U-tank ship", "system": "I", "displacement": "936 t", "KG": "3.69 m", "KM": "4.42 m",
    "roll_inertia": "12655 t*m^2", "roll_period": "8.63 s", "wave_moment": "163 kN*m", "wave_height": "1 m",
    "absorber_mass": "28.8 t", "absorber_KG": "1.56 m", "roll_damping_ratio": "0.05", "absorber_damping_ratio":
    "0.18", "absorber_period": "8.63 s", "depth": "5.2 m", "stroke_max": "0.5 m", "beam": "9 m",
    "gm_source": "period",
    "Q_min": "0.7", "Q_max": "1.3", "kappa_min": "0.05", "kappa_max": "1", "alpha_min": "1", "alpha_max": "4",
    "spectrum": "jonswap", "Hs": "2 m", "Tp": "8.63 s", "gamma": "3.3", "moment_table": "#RAO",
    "notes": "full load",
}

#: tuning-bound columns: field -> (lower/upper, the Bounds attribute)
BOUND_FIELDS = {"Q_min": ("Q", 0), "Q_max": ("Q", 1), "kappa_min": ("kappa", 0), "kappa_max": ("kappa", 1),
                "alpha_min": ("alpha", 0), "alpha_max": ("alpha", 1)}

SPECTRA = ("pm", "ittc", "jonswap")

GM_SOURCES = ("hydrostatic", "period")

#: damping ratios at or above these are data errors (a percentage without [%], usually): ζ0 ≥ 1 is a
#: vessel that does not roll; an absorber at twice critical damping is locked
PLAUSIBLE_DAMPING = {"roll_damping_ratio": 1.0, "absorber_damping_ratio": 2.0}

#: upper limits beyond which a value is a unit mistake, not a vessel (SI units)
PLAUSIBLE_LIMITS = {
    "displacement": (1e10, "kg (10 million t)"),
    "KG": (500.0, "m"), "KM": (500.0, "m"), "absorber_KG": (500.0, "m"), "depth": (500.0, "m"),
    "wave_height": (40.0, "m wave height"), "Hs": (25.0, "m significant wave height"),
    "roll_period": (600.0, "s roll period"), "absorber_period": (600.0, "s absorber period"),
    "Tp": (40.0, "s peak period"), "stroke_max": (500.0, "m"), "beam": (200.0, "m beam"),
}


@dataclass(frozen=True)
class Vessel:
    """One vessel or loading condition, in SI units.

    Parameters mirror the template columns (see :data:`FIELDS`): masses in kg,
    lengths in m, inertia in kg·m², periods in s, ``wave_moment`` in N·m per metre of
    wave height, damping ratios as fractions of critical.

    Raises
    ------
    InputError
        Listing every impossible value, each naming the field, the value and what is
        valid. (The I/O layer adds the file, row and column.)
    """

    name: str
    system: str
    displacement: float
    KG: float
    KM: float
    roll_inertia: float
    roll_period: float
    wave_moment: float
    absorber_mass: float
    absorber_KG: float
    roll_damping_ratio: float
    wave_height: float = 1.0
    absorber_damping_ratio: float | None = None
    absorber_period: float | None = None
    depth: float | None = None
    stroke_max: float | None = None
    beam: float | None = None
    gm_source: str = "hydrostatic"
    Q_min: float | None = None
    Q_max: float | None = None
    kappa_min: float | None = None
    kappa_max: float | None = None
    alpha_min: float | None = None
    alpha_max: float | None = None
    spectrum: str | None = None
    Hs: float | None = None
    Tp: float | None = None
    gamma: float | None = None
    moment_table: str = ""
    notes: str = ""
    #: the tabulated roll moment (ω [rad/s] increasing, M [N·m per metre of wave amplitude]) that
    #: ``moment_table`` refers to, read by the I/O layer; None: scaled from wave_moment
    moment_curve: tuple | None = None

    def __post_init__(self) -> None:
        problems: list[Problem] = []

        def bad(name, message):
            problems.append(Problem(message, column=name, value=getattr(self, name)))

        if not str(self.name).strip():
            bad("name", "a vessel needs a non-empty name")
        system = {"1": "I", "2": "II", "i": "I", "ii": "II", "tmd": "tmd"}.get(str(self.system).strip().lower())
        if system is None:
            bad("system", "valid systems are I, II and tmd")
        else:
            object.__setattr__(self, "system", system)
        source = str(self.gm_source).strip().lower() or "hydrostatic"
        if source not in GM_SOURCES:
            bad("gm_source", "valid are 'hydrostatic' (GM = KM − KG) and 'period' (GM = I ω0²/(M g))")
        else:
            object.__setattr__(self, "gm_source", source)

        if self.wave_height is None:
            object.__setattr__(self, "wave_height", 1.0)
        numeric = [n for n, (kind, _, _) in FIELDS.items() if kind != "text"]
        for name in numeric:
            value = getattr(self, name)
            if value is None:
                if FIELDS[name][1]:
                    bad(name, "a value is required")
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                bad(name, "must be a finite number")
                continue
            object.__setattr__(self, name, float(value))  # whole numbers must not change the arithmetic
        if problems:
            raise InputError(problems)

        positive = {
            "displacement": "the displacement must be > 0",
            "roll_inertia": "the roll inertia must be > 0",
            "roll_period": "the roll period must be > 0",
            "absorber_mass": "the absorber mass must be > 0",
            "wave_height": "the wave height must be > 0",
            "absorber_period": "the absorber period must be > 0",
            "depth": "the depth must be > 0",
            "stroke_max": "the stroke limit must be > 0",
            "beam": "the beam must be > 0",
        }
        for name, message in positive.items():
            value = getattr(self, name)
            if value is not None and not value > 0.0:
                bad(name, message)
        for name in ("roll_damping_ratio", "absorber_damping_ratio"):
            value = getattr(self, name)
            if value is not None and value < 0.0:
                bad(name, "a damping ratio must be ≥ 0 (fraction of critical, e.g. 0.05 or 5 %)")
            elif value is not None and value >= PLAUSIBLE_DAMPING[name]:
                bad(name, f"a damping ratio of {value:g} times critical is not plausible (valid: below "
                          f"{PLAUSIBLE_DAMPING[name]:g}); a percentage needs the unit [%], e.g. "
                          f"'{name} [%]' with 5")
        for name, (limit, what) in PLAUSIBLE_LIMITS.items():
            value = getattr(self, name)
            if value is not None and math.isfinite(value) and value > limit:
                bad(name, f"{value:g} {what} is not plausible for a floating body (valid: up to {limit:g}); check "
                          "the unit in the header (mm written as m, kg as t?)")
        if self.absorber_mass >= self.displacement > 0:
            bad("absorber_mass", f"the absorber ({self.absorber_mass / 1e3:g} t) is not lighter than the vessel "
                                 f"({self.displacement / 1e3:g} t): the absorber mass must be below the displacement")
        if self.wave_moment < 0.0:
            bad("wave_moment", "the wave moment is an amplitude and must be ≥ 0")
        if self.KG < 0.0:
            bad("KG", "KG must be ≥ 0 (the centre of gravity cannot be below the keel)")
        if self.absorber_KG < 0.0:
            bad("absorber_KG", "absorber_KG must be ≥ 0: the absorber cannot sit below the keel")
        if self.KM <= self.KG:
            bad("KM", f"KM must exceed KG = {self.KG:g} m: KM ≤ KG means no positive metacentric height GM")
        if self.depth is not None and self.depth > 0 and self.absorber_KG > self.depth:
            bad("absorber_KG", f"the absorber is outside the hull: absorber_KG must not exceed the depth "
                               f"{self.depth:g} m")
        self._check_bounds(bad, hull=not problems)
        self._check_sea_state(bad)
        self._check_moment_curve(bad)
        if problems:
            raise InputError(problems)

        # the locked system must have a positive restoring moment: 1 + μ(1+α) > 0
        m = self.mapping_inputs()
        if 1.0 + m["mu"] * (1.0 + m["alpha"]) <= 0.0:
            bad("absorber_KG", "the absorber is so high and heavy that the vessel with the absorber locked "
                               "has no positive restoring moment (1 + μ(1+α) ≤ 0)")
            raise InputError(problems)

    def _check_bounds(self, bad, hull: bool) -> None:
        for low, high, what in (("Q_min", "Q_max", "Q"), ("kappa_min", "kappa_max", "κ"),
                                ("alpha_min", "alpha_max", "α")):
            lo, hi = getattr(self, low), getattr(self, high)
            if what == "Q":
                for name in (low, high):
                    if getattr(self, name) is not None and not getattr(self, name) > 0:
                        bad(name, "a frequency ratio bound must be > 0")
            if what == "κ":
                for name in (low, high):
                    if getattr(self, name) is not None and getattr(self, name) < 0:
                        bad(name, "a damping bound must be ≥ 0")
            if lo is not None and hi is not None and not lo < hi:
                bad(high, f"{high} must exceed {low} = {lo:g}")
        if hull and (self.alpha_min is not None or self.alpha_max is not None):
            a, b = self.alpha_range()
            if self.alpha_max is not None and self.alpha_max > b:
                bad("alpha_max", f"α = {self.alpha_max:g} puts the absorber below the keel (outside the hull): "
                                 f"α ≤ KG/GM = {b:.4g} here")
            if self.alpha_min is not None and self.alpha_min < a:
                top = "the depth" if self.depth is not None else "KM (no depth given)"
                bad("alpha_min", f"α = {self.alpha_min:g} puts the absorber above {top} (outside the hull): "
                                 f"α ≥ {a:.4g} here")

    def _check_sea_state(self, bad) -> None:
        spectrum = None if self.spectrum is None else str(self.spectrum).strip().lower() or None
        object.__setattr__(self, "spectrum", spectrum)
        given = [n for n in ("Hs", "Tp") if getattr(self, n) is not None]
        if spectrum is not None and spectrum not in SPECTRA:
            bad("spectrum", "valid spectra are pm, ittc and jonswap")
        for name in given:
            if not getattr(self, name) > 0:
                bad(name, f"{name} must be > 0")
        if len(given) == 1:
            other = "Tp" if given == ["Hs"] else "Hs"
            bad(given[0], f"a sea state needs both Hs and Tp: {other} is missing")
        if not given and spectrum is not None:
            bad("spectrum", "a spectrum needs a sea state: give Hs and Tp too")
        if self.gamma is not None:
            if not 1.0 <= self.gamma <= 10.0:
                bad("gamma", "the JONSWAP peak factor γ must be in [1, 10]")
            elif (spectrum or "jonswap") != "jonswap":
                bad("gamma", f"γ is the JONSWAP peak factor; the {spectrum} spectrum has none")
        if len(given) == 2 and spectrum is None:
            object.__setattr__(self, "spectrum", "jonswap")

    def _check_moment_curve(self, bad) -> None:
        curve = self.moment_curve
        if curve is None:
            if str(self.moment_table or "").strip():
                bad("moment_table", "the table this refers to was not read (read vessel files with "
                                    "stabilizer.io.read_vessels, or pass moment_curve)")
            return
        try:
            omega, moment = (tuple(float(x) for x in part) for part in curve)
        except (TypeError, ValueError):
            bad("moment_table", "moment_curve must be two sequences of numbers: (ω [rad/s], M [N·m/m])")
            return
        object.__setattr__(self, "moment_curve", (omega, moment))
        if len(omega) != len(moment) or len(omega) < 2:
            bad("moment_table", f"a moment table needs ≥ 2 (ω, M) pairs of equal length; got {len(omega)} "
                                f"frequencies and {len(moment)} moments")
        elif not all(math.isfinite(x) for x in omega + moment):
            bad("moment_table", "the moment table has values that are not finite numbers")
        elif not (omega[0] > 0 and all(b > a for a, b in zip(omega[:-1], omega[1:]))):
            bad("moment_table", "the table's frequencies must be > 0 and strictly increasing")
        elif min(moment) < 0:
            bad("moment_table", "the table's moments are amplitudes and must be ≥ 0")

    @property
    def moment_source(self) -> str:
        """Where the irregular-sea roll moment M(ω) comes from, in words."""
        if self.moment_curve is None:
            return "scaled from wave_moment by wave slope, M(ω) = 2·wave_moment·(ω/ω0)² per metre of wave amplitude"
        omega = self.moment_curve[0]
        name = str(self.moment_table or "").strip() or "moment_curve"
        return (f"tabulated M(ω) from {name} ({len(omega)} points, ω = {omega[0]:.3g}–{omega[-1]:.3g} rad/s), "
                "per metre of wave amplitude")

    @property
    def sea_state(self) -> tuple[str, float, float, float] | None:
        """The row's sea state (spectrum, Hs [m], Tp [s], γ), or None."""
        if self.Hs is None:
            return None
        return self.spectrum, self.Hs, self.Tp, 3.3 if self.gamma is None else self.gamma

    # -- derived quantities ----------------------------------------------------------
    @property
    def omega0(self) -> float:
        """Roll natural frequency ω0 = 2π/T0 [rad/s]."""
        return 2.0 * math.pi / self.roll_period

    @property
    def GM_hydrostatic(self) -> float:
        """GM = KM − KG [m]."""
        return self.KM - self.KG

    @property
    def GM_period(self) -> float:
        """GM implied by inertia and period, I ω0² / (M g) [m]."""
        return self.roll_inertia * self.omega0**2 / (self.displacement * G)

    @property
    def GM(self) -> float:
        """The metacentric height used as pendulum length l [m], per ``gm_source``."""
        return self.GM_hydrostatic if self.gm_source == "hydrostatic" else self.GM_period

    def alpha_range(self) -> tuple[float, float]:
        """The α an absorber inside the hull can have: KG_B from the keel (0) up to the
        depth, or up to the metacentre KM when no depth is given; α = (KG − KG_B)/GM."""
        top = self.depth if self.depth is not None else self.KM
        return (self.KG - top) / self.GM, self.KG / self.GM

    def mapping_inputs(self) -> dict[str, float]:
        """μ, α, ε, κ0 of Section 3 (see the module docstring)."""
        return {
            "mu": self.absorber_mass / self.displacement,
            "alpha": (self.KG - self.absorber_KG) / self.GM,
            "eps": self.wave_moment * self.wave_height / (self.roll_inertia * self.omega0**2),
            "kappa0": 2.0 * self.roll_damping_ratio,
        }


@dataclass(frozen=True)
class Scales:
    """Physical scales that map dimensionless results back to SI.

    Attributes
    ----------
    length : float
        l = GM [m]; absorber displacement u = w · length.
    omega0 : float
        [rad/s]; time t = τ / omega0.
    period : float
        T0 [s].
    moment : float
        I ω0² [N·m]; the exciting moment amplitude is ε · moment.
    wave_height : float
        H [m] at which ε was computed (ε is proportional to H).
    """

    length: float
    omega0: float
    period: float
    moment: float
    wave_height: float


@dataclass(frozen=True)
class VesselMapping:
    """The dimensionless parameters and scales of one vessel (Section 3).

    ``Q`` and ``kappa`` are ``None`` when the vessel data do not fix them;
    :meth:`params` then needs them passed in.
    """

    vessel: Vessel
    mu: float
    alpha: float
    eps: float
    kappa0: float
    Q: float | None
    kappa: float | None
    Q_source: str
    scales: Scales
    l0: float
    warnings: tuple[str, ...] = field(default=())

    @property
    def system(self) -> str:
        return self.vessel.system

    @property
    def GM(self) -> float:
        return self.scales.length

    @property
    def omega0(self) -> float:
        return self.scales.omega0

    def params(self, Q: float | None = None, kappa: float | None = None, **overrides) -> Params:
        """A :class:`Params` for this vessel; explicit arguments override the data.

        Raises
        ------
        ValueError
            If Q or κ is neither given nor fixed by the vessel data.
        """
        Q = Q if Q is not None else self.Q if self.Q is not None else NOMINAL_Q[self.system]
        if kappa is None:
            if self.vessel.absorber_damping_ratio is None:
                raise ValueError(
                    f"vessel {self.vessel.name!r}: absorber damping κ is not fixed by the data "
                    "(no absorber_damping_ratio); pass kappa"
                )
            kappa = 2.0 * self.vessel.absorber_damping_ratio * Q
        values = {"eps": self.eps, "mu": self.mu, "alpha": self.alpha, "kappa0": self.kappa0,
                  "kappa": kappa, "Q": Q}
        values.update(overrides)
        return Params(**values)

    def to_dict(self) -> dict:
        """JSON-ready summary (the ``stabilizer map --json`` record)."""
        v = self.vessel
        return {
            "name": v.name,
            "system": v.system,
            "GM": self.GM,
            "GM_hydrostatic": v.GM_hydrostatic,
            "GM_period": v.GM_period,
            "gm_source": v.gm_source,
            "omega0": self.omega0,
            "T0": v.roll_period,
            "l0": self.l0,
            "mu": self.mu,
            "alpha": self.alpha,
            "eps": self.eps,
            "eps_per_metre": self.eps / v.wave_height,
            "wave_height": v.wave_height,
            "kappa0": self.kappa0,
            "Q": self.Q,
            "kappa": self.kappa,
            "Q_source": self.Q_source,
            "alpha_range": list(v.alpha_range()),
            "stroke_max": None if v.stroke_max is None else v.stroke_max / self.GM,
            "moment_table": v.moment_table or None,
            "roll_moment": v.moment_source,
            "warnings": list(self.warnings),
        }


def map_vessel(vessel: Vessel) -> VesselMapping:
    """Dimensionless parameters, scales and data warnings for ``vessel`` (Section 3)."""
    v = vessel
    m = v.mapping_inputs()
    if v.absorber_period is not None:
        Q, Q_source = v.roll_period / v.absorber_period, "absorber_period"
    else:
        Q, Q_source = None, f"not given; the paper's tuning rule suggests Q = {NOMINAL_Q[v.system]:g}"
    kappa = None
    if v.absorber_damping_ratio is not None:
        kappa = 2.0 * v.absorber_damping_ratio * (Q if Q is not None else NOMINAL_Q[v.system])
    scales = Scales(length=v.GM, omega0=v.omega0, period=v.roll_period,
                    moment=v.roll_inertia * v.omega0**2, wave_height=v.wave_height)
    return VesselMapping(
        vessel=v, mu=m["mu"], alpha=m["alpha"], eps=m["eps"], kappa0=m["kappa0"], Q=Q, kappa=kappa,
        Q_source=Q_source, scales=scales, l0=v.KG - v.absorber_KG, warnings=tuple(_warnings(v, m)),
    )


def _warnings(v: Vessel, m: dict[str, float]) -> list[str]:
    """Cross-checks of redundant or unusual data; each names the values involved."""
    out = []
    gm_h, gm_p = v.GM_hydrostatic, v.GM_period
    if abs(gm_h - gm_p) > GM_TOLERANCE * v.GM:
        used = "KM − KG" if v.gm_source == "hydrostatic" else "the period"
        out.append(
            f"GM = KM − KG = {gm_h:.3f} m and GM implied by roll_inertia and roll_period "
            f"(I ω0²/(M g)) = {gm_p:.3f} m differ by {abs(gm_h - gm_p) / v.GM:.0%} (more than "
            f"{GM_TOLERANCE:.0%}); using GM from {used} (gm_source = {v.gm_source})"
        )
    alpha = m["alpha"]
    if v.absorber_KG > v.KM:
        out.append(
            f"absorber_KG = {v.absorber_KG:.3f} m is above the metacentre KM = {v.KM:.3f} m "
            f"(α = {alpha:.2f} < −1): the absorber is above the pendulum's pivot, where absorbers do not sit"
        )
    elif v.system == "I" and abs(alpha) < 0.5:
        out.append(
            f"absorber_KG = {v.absorber_KG:.3f} m is within half a GM of KG = {v.KG:.3f} m (α = {alpha:.2f}): "
            "the paper's Figure 3 shows an absorber near the centre of gravity has almost no effect"
        )
    elif v.system == "II" and alpha < 0.0:
        out.append(
            f"absorber_KG = {v.absorber_KG:.3f} m is above KG = {v.KG:.3f} m (α = {alpha:.2f} < 0): "
            "System II quenching diminishes for α < 0 and is least at the pivot, α = −1 (paper Section 4.2)"
        )
    usual = USUAL_MASS_RATIO.get(v.system)
    if usual is not None:
        lo, hi, why = usual
        mu = m["mu"]
        if mu < lo * (1 - 1e-9) or mu > hi * (1 + 1e-9):
            out.append(f"mass ratio μ = absorber_mass/displacement = {mu:.4f} is outside the usual "
                       f"{lo:g}–{hi:g}: {why}")
    if m["kappa0"] == 0.0:
        out.append("roll_damping_ratio = 0: the bare vessel's resonant roll is unbounded")
    elif m["eps"] / m["kappa0"] > LARGE_ROLL:
        out.append(
            f"the bare vessel's resonant roll ε/κ0 = {math.degrees(m['eps'] / m['kappa0']):.1f}° exceeds 15°: "
            "the harmonic balance drops third-order terms and underpredicts such amplitudes (paper Section 4.3)"
        )
    if v.moment_curve is not None:
        out.extend(_moment_curve_warnings(v))
    if v.absorber_damping_ratio is not None and v.absorber_damping_ratio >= 1.0:
        out.append(f"absorber_damping_ratio = {v.absorber_damping_ratio:g} ≥ 1: an overdamped absorber; "
                   "is it a percentage written without '[%]'?")
    return out


#: the band the tabulated moment should cover, as η = ω/ω0 (the roll resonance and its flanks)
MOMENT_TABLE_BAND = (0.5, 2.0)

#: relative disagreement of the table's M(ω0) and 2·wave_moment that triggers a warning
MOMENT_TOLERANCE = 0.10


def _moment_curve_warnings(v: Vessel) -> list[str]:
    """The tabulated M(ω) against the band it should cover and against ``wave_moment``."""
    from .seaway import tabulated_moment

    out = []
    omega, moment = v.moment_curve
    lo, hi = (e * v.omega0 for e in MOMENT_TABLE_BAND)
    if omega[0] > lo or omega[-1] < hi:
        out.append(f"the moment table covers ω = {omega[0]:.3g}–{omega[-1]:.3g} rad/s (η = "
                   f"{omega[0] / v.omega0:.2f}–{omega[-1] / v.omega0:.2f}) but irregular-sea statistics need at least "
                   f"η = {MOMENT_TABLE_BAND[0]:g}–{MOMENT_TABLE_BAND[1]:g} ({lo:.3g}–{hi:.3g} rad/s): below the table M "
                   "is scaled by wave slope from its first point, above it M is taken as zero")
    m0 = float(tabulated_moment(v.omega0, omega, moment))
    scaled = 2.0 * v.wave_moment
    if abs(m0 - scaled) > MOMENT_TOLERANCE * max(m0, scaled):
        out.append(f"the moment table gives M(ω0) = {m0 / 1e3:.4g} kN·m per metre of wave amplitude, but "
                   f"2·wave_moment = {scaled / 1e3:.4g} kN·m/m (differ by more than {MOMENT_TOLERANCE:.0%}): harmonic "
                   "results (ε) use wave_moment, irregular-sea results use the table")
    return out
