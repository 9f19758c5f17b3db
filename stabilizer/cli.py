"""The ``stabilizer`` command line: parse, call one pipeline function, print.

Scientific libraries are imported inside the subcommands so that ``--help`` is fast.
Bad input exits with status 2 and one line per problem on stderr, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

from .errors import InputError  # stdlib-only, cheap

EXIT_BAD_INPUT = 2

# the six parameters of eq. (3): option -> (Params field, help)
PARAM_OPTIONS = {
    "--eps": ("eps", "excitation amplitude ε ≥ 0"),
    "--mu": ("mu", "mass ratio μ = m/M ≥ 0"),
    "--alpha": ("alpha", "absorber offset α = l0/l (below the centre of gravity > 0)"),
    "--kappa0": ("kappa0", "pendulum (roll) damping κ0 ≥ 0; for a vessel 2ζ"),
    "--kappa": ("kappa", "absorber damping κ ≥ 0"),
    "--Q": ("Q", "absorber frequency ratio Q > 0"),
}


class UsageError(Exception):
    """A bad option or input, reported as one line per problem with exit status 2."""

    def __init__(self, *lines: str):
        self.lines = lines
        super().__init__("\n".join(lines))


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and exit status 2."""

    def error(self, message):  # noqa: D102 - argparse API
        raise UsageError(f"{self.prog}: error: {message} (see '{self.prog} --help')")


# -- option types --------------------------------------------------------------------------
def _finite(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected a finite number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected a finite number")
    return value


def _eta_range(text: str):
    """``START:STOP:N`` → (start, stop, n)."""
    parts = text.split(":")
    valid = "expected START:STOP:N with finite START, STOP ≥ 0 and a whole N from 1 to 10000000, e.g. 0.5:1.5:201"
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: {valid}")
    try:
        start, stop = float(parts[0]), float(parts[1])
        n = int(parts[2])
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: {valid}") from None
    if not (math.isfinite(start) and math.isfinite(stop)) or start < 0 or stop < 0 or not 1 <= n <= 10_000_000:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: {valid}")
    return start, stop, n


def _range(text: str):
    """``A:B`` → (a, b) with a ≤ b, finite."""
    parts = text.split(":")
    try:
        a, b = (float(v) for v in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected A:B with finite A ≤ B, e.g. 0.8:1.2") from None
    if not (math.isfinite(a) and math.isfinite(b)) or a > b:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected A:B with finite A ≤ B, e.g. 0.8:1.2")
    return a, b


def _band(text: str):
    """``A:B`` with 0 < A < B, or a single frequency ``A`` > 0 (the harmonic objective)."""
    valid = "expected A:B with 0 < A < B (e.g. 0.8:1.2), or one frequency A > 0 for --objective harmonic"
    parts = text.split(":")
    try:
        values = [float(v) for v in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: {valid}") from None
    if len(values) == 1:
        values = values * 2
    if len(values) != 2 or not all(math.isfinite(v) for v in values) or values[0] <= 0 or values[0] > values[1]:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: {valid}")
    return tuple(values)


def _vary(text: str):
    names = {"q": "Q", "kappa": "kappa", "κ": "kappa", "alpha": "alpha", "α": "alpha"}
    out = []
    for item in (t.strip() for t in text.split(",") if t.strip()):
        if item.lower() not in names:
            raise argparse.ArgumentTypeError(f"invalid value {item!r}: valid are Q, kappa, alpha (comma-separated)")
        out.append(names[item.lower()])
    if not out:
        raise argparse.ArgumentTypeError("invalid value '': name at least one of Q, kappa, alpha")
    return tuple(dict.fromkeys(out))


def _float_list(text: str):
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected numbers > 0 separated by commas") from None
    if not values or not all(math.isfinite(v) and v > 0 for v in values):
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected numbers > 0 separated by commas")
    return values


def _objectives(text: str):
    valid = ("minimax", "mean", "h2", "rms")
    out = [t.strip().lower() for t in text.split(",") if t.strip()]
    bad = [t for t in out if t not in valid]
    if bad or not out:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: valid objectives are {', '.join(valid)} "
                                         "(comma-separated)")
    return tuple(dict.fromkeys(out))


def _sea_state(text: str):
    """``SPECTRUM:HS:TP[:GAMMA]`` → (spectrum, hs, tp, gamma)."""
    valid = "expected SPECTRUM:HS:TP[:GAMMA] with SPECTRUM pm, ittc or jonswap, HS > 0 m, TP > 0 s, e.g. jonswap:2:8.63"
    parts = text.split(":")
    if len(parts) not in (3, 4) or parts[0].strip().lower() not in ("pm", "ittc", "jonswap"):
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: {valid}")
    try:
        hs, tp = float(parts[1]), float(parts[2])
        gamma = float(parts[3]) if len(parts) == 4 else 3.3
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: {valid}") from None
    spectrum = parts[0].strip().lower()
    if not (math.isfinite(hs) and hs > 0 and math.isfinite(tp) and tp > 0):
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: {valid}")
    if not 1.0 <= gamma <= 10.0 or (len(parts) == 4 and spectrum != "jonswap"):
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: γ is the JONSWAP peak factor, in [1, 10]")
    return spectrum, hs, tp, gamma


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected a whole number ≥ 1") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected a whole number ≥ 1")
    return value


# -- parser --------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = _Parser(
        prog="stabilizer",
        description="Design of passive roll stabilisers (U-tanks) and dynamic absorbers (TLP dampers).",
    )
    parser.add_argument("--version", action="version", version=f"stabilizer {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    p_map = sub.add_parser(
        "map", help="map vessel data to the dimensionless parameters (paper Section 3)",
        description="Read a vessel file (CSV, XLSX, ODS, JSON, YAML) and print μ, α, ε, κ0, GM, ω0 and data warnings for every row.",
    )
    p_map.add_argument("file", metavar="FILE", help="vessel file (CSV, XLSX, ODS, JSON, YAML) (see vessels/ and docs/vessel-template.md)")
    _add_input_options(p_map)
    _add_output_options(p_map)
    p_map.set_defaults(func=cmd_map)

    p_curve = sub.add_parser(
        "curve", help="harmonic-balance response curves R(η), r(η), w0(η)",
        description=(
            "Harmonic-balance response of System I (eqs 5-9), System II (eqs 15-20, all roots with "
            "slow-flow stability) or the classical TMD. Give the six parameters, or a vessel file whose "
            "mapping supplies them (explicit options override)."
        ),
    )
    _add_model_options(p_curve)
    _add_output_options(p_curve, csv=True)
    p_curve.set_defaults(func=cmd_curve)

    p_sim = sub.add_parser(
        "simulate", help="steady-state extremes of the full nonlinear equations (time domain)",
        description=(
            "Integrate the full equations (3) or (14), no truncation, to steady state at each η (successive "
            "stroboscopic samples agree; shooting skips long transients) and report the extremes [φ], [w]. "
            "--sweep up/down carries the state from one η to the next, so hysteresis and jumps show. A response "
            "that does not settle is classified from its Poincaré samples (periodic: false)."
        ),
    )
    _add_model_options(p_sim)
    p_sim.add_argument("--sweep", choices=["rest", "up", "down"], default="rest",
                       help="start each η from rest (default) or sweep up/down carrying the state")
    p_sim.add_argument("--max-periods", dest="max_periods", type=_positive_int, default=3000, metavar="N",
                       help="forcing periods before a response is classified as not settling (default 3000)")
    _add_output_options(p_sim, csv=True)
    p_sim.set_defaults(func=cmd_simulate)

    p_per = sub.add_parser(
        "periodic", help="exact periodic orbits of the full equations, continued in η, with Floquet stability",
        description=(
            "Periodic orbits of the full equations by shooting, continued in η by pseudo-arclength (folds are "
            "passed), seeded also from up and down sweeps so that every branch they reach is traced. One record "
            "per orbit at each requested η; R is max |φ|."
        ),
    )
    _add_model_options(p_per)
    _add_output_options(p_per, csv=True)
    p_per.set_defaults(func=cmd_periodic)

    p_val = sub.add_parser(
        "validate", help="how good is the paper's harmonic balance: every model against the exact orbits",
        description=(
            "Compare the paper's harmonic balance, the simulation dots, the first-harmonic and a multi-harmonic "
            "balance of the full equations with the exact periodic orbits; write a plot and a CSV table."
        ),
    )
    _add_model_options(p_val)
    p_val.add_argument("--out", metavar="DIR", help="output directory (default reports/validate-<system>-Q<Q>)")
    _add_output_options(p_val)
    p_val.set_defaults(func=cmd_validate)

    p_sea = sub.add_parser(
        "seaway", help="roll statistics in irregular seas: bare, tuned for the sea state, and pass/fail",
        description=(
            "Roll statistics of every vessel row in a sea state: σ, significant amplitude (2σ), most probable "
            "maximum in the duration, and pass/fail against an RMS criterion, for the vessel with the absorber "
            "locked (bare), with the absorber tuned for the sea state (rms) unless the file gives Q and κ, and "
            "with the absorber tuned for regular waves (minimax). System II, and any system with --monte-carlo, "
            "uses Monte Carlo of the full equations. The sea state of --spectrum/--hs/--tp (or --scatter) applies "
            "to every row; without them each row's own (its spectrum, Hs, Tp, gamma columns) is used."
        ),
    )
    p_sea.add_argument("file", metavar="VESSEL_FILE", help="vessel file (CSV, XLSX, ODS, JSON, YAML)")
    _add_sea_options(p_sea, required=False, white=False)
    p_sea.add_argument("--criterion", default="merchant ship", metavar="NAME|DEG",
                       help="RMS roll limit: a NORDFORSK class (merchant ship 6°, naval vessel 4°, cruise liner 2°, "
                            "...) or degrees (default merchant ship)")
    p_sea.add_argument("--duration", type=_finite, default=3.0, metavar="HOURS",
                       help="exposure for the most probable maximum (default 3 h)")
    p_sea.add_argument("--angle", type=_finite, metavar="DEG", help="also the probability of exceeding this roll angle")
    p_sea.add_argument("--monte-carlo", dest="monte_carlo", type=_positive_int, default=0, metavar="N",
                       help="also N Monte Carlo realisations of the full equations (System II always uses 16)")
    p_sea.add_argument("--seed", type=int, default=0, help="seed of the Monte Carlo phases (default 0)")
    p_sea.add_argument("--equivalent", action="store_true",
                       help="also the equivalent (statistical) linearisation of System I: the full equations' "
                            "softening at large roll, in milliseconds")
    p_sea.add_argument("--name", help="only this vessel row")
    p_sea.add_argument("--linearity", type=_float_list, metavar="H1,H2,...",
                       help="compare linear statistics with Monte Carlo of the full equations at these Hs [m]")
    _add_input_options(p_sea)
    _add_output_options(p_sea)
    p_sea.set_defaults(func=cmd_seaway)

    p_design = sub.add_parser(
        "design", help="the main job: map, tune and check every row and write an HTML/PDF/JSON design report",
        description=(
            "Map every vessel row (paper Section 3), tune its absorber (certified), check the design (detuning, "
            "a (Q, κ) map, the exact response of the full equations) and write reports/NAME.html (self-contained), "
            "reports/NAME.pdf and reports/NAME.json (every number). Several rows of one system also get one "
            "robust absorber for all of them. Exit status 1 when a step failed (the report shows it)."
        ),
    )
    p_design.add_argument("file", metavar="VESSEL_FILE", help="vessel file (CSV, XLSX, ODS, JSON, YAML)")
    p_design.add_argument("--out", metavar="PATH", help="output path without extension (default reports/<file name>)")
    p_design.add_argument("--objective", default="minimax", choices=["minimax", "mean", "harmonic", "h2"],
                          help="what the tuning minimises (default minimax)")
    _add_band_vary(p_design)
    p_design.add_argument("--robust", dest="robust", action="store_true", default=None,
                          help="also one absorber for all rows (default when all rows share a system)")
    p_design.add_argument("--no-robust", dest="robust", action="store_false", help="no robust design")
    p_design.add_argument("--no-nonlinear", dest="nonlinear", action="store_false",
                          help="skip the exact response of the full equations")
    p_design.add_argument("--no-pdf", dest="pdf", action="store_false", help="write HTML and JSON only")
    _add_sea_options(p_design, required=False)
    p_design.add_argument("--criterion", metavar="NAME|DEG", help="RMS roll limit for the irregular-sea table")
    _add_input_options(p_design)
    p_design.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p_design.add_argument("--json", action="store_true", help="print a JSON summary to stdout")
    p_design.set_defaults(func=cmd_design)

    p_paper = sub.add_parser(
        "paper", help="recompute the paper's Figures 3-12 into one HTML page with a note per figure",
        description="Regenerate the paper's Figures 3-12 with the parameters of their captions, plus the exact "
                    "and simulated results where the paper had dots; write PATH.html and PATH.json.",
    )
    p_paper.add_argument("--out", metavar="PATH", default=os.path.join("reports", "paper"),
                         help="output path without extension (default reports/paper)")
    p_paper.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p_paper.add_argument("--json", action="store_true", help="print a JSON summary to stdout")
    p_paper.set_defaults(func=cmd_paper)

    p_study = sub.add_parser(
        "study", help="fleet study: tune every row and variant in parallel, resumably; tidy table and summary",
        description=(
            "Tune every vessel row for every variant (mass ratios, objectives, sea states) and write one tidy "
            "results table (DIR/results.csv and DIR/results.xlsx) and a summary report (DIR/summary.html: roll "
            "reduction against mass ratio per vessel). Cases run in parallel (a process pool, or a dask "
            "cluster with --scheduler) and are checkpointed one by one in DIR/cases: an interrupted study, "
            "rerun with the same command, resumes where it stopped. Exit status 1 when a case did not end "
            "optimal, 130 when interrupted."
        ),
    )
    p_study.add_argument("file", metavar="VESSEL_FILE", help="vessel file (CSV, XLSX, ODS, JSON, YAML)")
    p_study.add_argument("--out", metavar="DIR", help="study directory (default reports/<file name>-study)")
    p_study.add_argument("--workers", type=_positive_int, metavar="N",
                         help="worker processes (default: the number of CPUs; 1 computes in this process)")
    p_study.add_argument("--scheduler", metavar="ADDRESS",
                         help="run on a dask.distributed cluster, e.g. tcp://10.0.0.5:8786 (the cluster extra)")
    p_study.add_argument("--mass-ratios", dest="mass_ratios", type=_float_list, metavar="MU1,MU2,...",
                         help="mass ratio variants μ = absorber mass/displacement (default: each row's own)")
    p_study.add_argument("--objective", type=_objectives, default=("minimax",), metavar="NAME[,NAME...]",
                         help="tuning objectives, each a variant: minimax, mean, h2, rms (default minimax)")
    p_study.add_argument("--sea-state", dest="sea_states", action="append", type=_sea_state, default=[],
                         metavar="SPECTRUM:HS:TP[:GAMMA]",
                         help="a sea state for every row (repeatable), e.g. jonswap:2:8.63; rows may also have "
                              "their own (Hs, Tp columns)")
    _add_band_vary(p_study)
    p_study.add_argument("--criterion", default="merchant ship", metavar="NAME|DEG",
                         help="RMS roll limit for the sea-state columns (default merchant ship, 6°)")
    _add_input_options(p_study)
    p_study.add_argument("--quiet", action="store_true", help="no progress bar on stderr")
    p_study.add_argument("--json", action="store_true", help="print a JSON summary to stdout")
    p_study.set_defaults(func=cmd_study)

    p_tpl = sub.add_parser(
        "template", help="write an empty vessel template (CSV, XLSX, ODS, JSON or YAML)",
        description="Write an empty vessel file with every column and its default unit. XLSX and ODS get a "
                    "second sheet, 'columns', that explains each column with its unit and an example; YAML gets "
                    "the same as comments. Refuses to overwrite an existing file unless --force.",
    )
    p_tpl.add_argument("file", metavar="FILE", help="output file: .csv, .xlsx, .ods, .json or .yaml")
    p_tpl.add_argument("--force", action="store_true", help="overwrite an existing file")
    p_tpl.add_argument("--json", action="store_true", help="print the column guide as JSON to stdout")
    p_tpl.set_defaults(func=cmd_template)

    p_tune = sub.add_parser(
        "tune", help="tune the absorber (Q, κ, α) by CasADi/IPOPT, certified over the band",
        description=(
            "Choose the absorber's Q, κ (and α) to minimise the roll: the peak over a band (minimax), the "
            "band mean, the response at one frequency (harmonic) or the white-noise variance (h2; linear "
            "models). Give the parameters, or a vessel file: then every row is tuned and reported in physical "
            "units (absorber period, damping, height, stroke, roll), and --robust tunes one absorber for all "
            "rows. Exit status 1 when an optimisation is not certified optimal."
        ),
    )
    p_tune.add_argument("file", nargs="?", metavar="VESSEL_FILE", help="vessel file (CSV, XLSX, ODS, JSON, YAML) (optional)")
    p_tune.add_argument("--system", help="I, II or tmd (parameter mode)")
    for option, (_, help_text) in PARAM_OPTIONS.items():
        extra = " (start / fixed value)" if option in ("--Q", "--kappa", "--alpha") else ""
        p_tune.add_argument(option, type=_finite, metavar=option[2:].upper(), help=help_text + extra)
    p_tune.add_argument("--objective", default="minimax", choices=["minimax", "mean", "harmonic", "h2", "rms"],
                        help="what to minimise (default minimax; rms: σ of the roll in the sea state "
                             "given by --spectrum)")
    _add_band_vary(p_tune)
    p_tune.add_argument("--Q-range", dest="Q_range", type=_range, metavar="A:B", help="bounds on Q")
    p_tune.add_argument("--kappa-range", dest="kappa_range", type=_range, metavar="A:B",
                        help="bounds on κ (the lower one is κ_min)")
    p_tune.add_argument("--alpha-range", dest="alpha_range", type=_range, metavar="A:B",
                        help="bounds on α (a vessel's hull bounds it too)")
    p_tune.add_argument("--stroke-max", dest="stroke_max", type=_finite, metavar="X",
                        help="stroke limit: in units of l (parameters) or metres (vessel file)")
    p_tune.add_argument("--starts", type=_positive_int, default=4, metavar="N", help="multi-start count (default 4)")
    _add_sea_options(p_tune, required=False)
    p_tune.add_argument("--robust", action="store_true", help="one absorber for every row of the vessel file")
    p_tune.add_argument("--name", help="tune only this vessel row")
    _add_input_options(p_tune)
    _add_output_options(p_tune)
    p_tune.set_defaults(func=cmd_tune)
    return parser


def _add_band_vary(parser) -> None:
    """--band and --vary, shared by the tuning commands."""
    parser.add_argument("--band", type=_band, default=(0.8, 1.2), metavar="A:B",
                        help="frequency band η1:η2 (default 0.8:1.2); for harmonic, the one frequency η")
    parser.add_argument("--vary", type=_vary, default=("Q", "kappa"), metavar="Q,kappa,alpha",
                        help="the variables to tune (default Q,kappa)")


def _add_sea_options(parser, required: bool, white: bool = True) -> None:
    """A sea state: spectrum, Hs and one period."""
    extra = ["white"] if white and not required else []
    parser.add_argument("--spectrum", choices=["pm", "ittc", "jonswap"] + extra,
                        required=required, help="wave spectrum (white: unit white noise, no vessel needed)")
    parser.add_argument("--hs", type=_finite, metavar="H", help="significant wave height [m]")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--tp", type=_finite, metavar="T", help="peak period [s]")
    group.add_argument("--t1", type=_finite, metavar="T", help="mean period T1 [s] (converted to Tp)")
    group.add_argument("--tz", type=_finite, metavar="T", help="zero-crossing period Tz [s] (converted to Tp)")
    parser.add_argument("--gamma", type=_finite, default=3.3, metavar="G", help="JONSWAP peak factor (default 3.3)")
    parser.add_argument("--scatter", metavar="FILE", help="a scatter diagram (CSV or workbook: Hs rows × Tp "
                                                          "columns of probabilities) instead of --hs and --tp")


def _seaway_from(args, command):
    """The Seaway of the options, or None for white noise; errors name the option."""
    from .seaway import Seaway

    if args.spectrum == "white":
        return None
    if getattr(args, "scatter", None) is not None:
        if args.hs is not None or any(getattr(args, k) is not None for k in ("tp", "t1", "tz")):
            raise UsageError(f"stabilizer {command}: error: option --scatter: the scatter diagram replaces --hs "
                             "and --tp/--t1/--tz")
        return None
    if args.hs is None:
        raise UsageError(f"stabilizer {command}: error: option --hs is required with --spectrum {args.spectrum}")
    kind, period = next(((k, getattr(args, k)) for k in ("tp", "t1", "tz") if getattr(args, k) is not None),
                        (None, None))
    if kind is None:
        raise UsageError(f"stabilizer {command}: error: one of the options --tp, --t1, --tz is required")
    for option, value in (("--hs", args.hs), (f"--{kind}", period)):
        if not value > 0:
            raise UsageError(f"stabilizer {command}: error: option {option}: invalid value {value:g}: must be > 0")
    if args.spectrum == "jonswap" and not 1.0 <= args.gamma <= 10.0:
        raise UsageError(f"stabilizer {command}: error: option --gamma: invalid value {args.gamma:g}: the JONSWAP "
                         "peak factor must be in [1, 10]")
    return Seaway.from_period(args.spectrum, args.hs, period, kind=kind, gamma=args.gamma)


def _add_model_options(parser) -> None:
    """The system, the six parameters (or a vessel file) and the frequencies."""
    parser.add_argument("--system", help="I, II or tmd (default: the vessel's)")
    for option, (_, help_text) in PARAM_OPTIONS.items():
        parser.add_argument(option, type=_finite, metavar=option[2:].upper(), help=help_text)
    parser.add_argument("--eta", type=_eta_range, required=True, metavar="START:STOP:N",
                        help="frequency ratios η = ω/ω0: N points from START to STOP")
    parser.add_argument("--vessel", metavar="FILE", help="take ε, μ, α, κ0 (and Q, κ if given) from this vessel file")
    parser.add_argument("--name", help="vessel name in --vessel FILE (needed when it has several rows)")
    parser.add_argument("--sheet", metavar="NAME", help="workbook sheet of --vessel FILE (XLSX/ODS)")


# -- subcommands ---------------------------------------------------------------------------
def _add_output_options(parser, csv: bool = False) -> None:
    """--json (and --csv FILE for the curve-like commands)."""
    parser.add_argument("--json", action="store_true", help="print JSON to stdout")
    if csv:
        parser.add_argument("--csv", metavar="FILE", help="also write the table to this CSV file")


def _add_input_options(parser) -> None:
    """--sheet and --skip-invalid for commands that read a vessel file."""
    parser.add_argument("--sheet", metavar="NAME", help="workbook sheet to read (XLSX/ODS; default the first)")
    parser.add_argument("--skip-invalid", dest="skip_invalid", action="store_true",
                        help="process the valid rows and list the invalid ones (default: any invalid row is an "
                             "error)")


def _load_vessels(args, path: str):
    """The valid vessels of ``path``; with --skip-invalid the rejected rows go to stderr and to
    ``_invalid(args)`` for the JSON output."""
    from .io import load_vessels

    loaded = load_vessels(path, sheet=getattr(args, "sheet", None), skip_invalid=getattr(args, "skip_invalid", False))
    args.loaded = loaded
    for bad in loaded.rejected:
        for problem in bad.problems:
            print(f"stabilizer {args.command}: warning: row left out: {problem}", file=sys.stderr)
    return list(loaded.vessels)


def _invalid(args) -> list[dict]:
    loaded = getattr(args, "loaded", None)
    return loaded.rejected_dicts() if loaded is not None else []


def cmd_map(args) -> int:
    from .vessel import map_vessel

    mappings = [map_vessel(v) for v in _load_vessels(args, args.file)]
    if args.json:
        _print_json({"vessels": [m.to_dict() for m in mappings], "invalid": _invalid(args)})
        return 0
    for i, m in enumerate(mappings):
        if i:
            print()
        print(_format_mapping(m))
    return 0


def _format_mapping(m) -> str:
    v = m.vessel
    d = m.to_dict()
    lines = [f"{v.name}  (System {v.system})"]
    rows = [
        ("GM", f"{m.GM:.3f} m", f"gm_source = {v.gm_source}; KM − KG = {v.GM_hydrostatic:.3f} m, "
                                 f"I ω0²/(M g) = {v.GM_period:.3f} m"),
        ("ω0", f"{m.omega0:.4f} rad/s", f"T0 = {v.roll_period:g} s"),
        ("l0", f"{m.l0:.3f} m", "KG − absorber_KG"),
        ("μ", f"{m.mu:.4f}", "absorber_mass / displacement"),
        ("α", f"{m.alpha:.3f}", "l0 / GM"),
        ("ε", f"{m.eps:.5f}", f"wave height {v.wave_height:g} m; {d['eps_per_metre']:.5f} per metre"),
        ("κ0", f"{m.kappa0:.4f}", "2 × roll_damping_ratio"),
        ("Q", "-" if m.Q is None else f"{m.Q:.4f}", m.Q_source if m.Q is None else "T0 / absorber_period"),
        ("κ", "-" if m.kappa is None else f"{m.kappa:.4f}",
         "not given (no absorber_damping_ratio)" if m.kappa is None else "2 × absorber_damping_ratio × Q"),
    ]
    for label, value, note in rows:
        lines.append(f"  {label:<3} {value:>16}   {note}")
    for w in m.warnings:
        lines.append(f"  warning: {w}")
    return "\n".join(lines)


def _curve_inputs(args, command="curve"):
    """Resolve the system, Params and (optional) vessel mapping from the options."""
    from .params import ParameterError, Params
    from .systems import get_system
    from .vessel import map_vessel

    mapping = None
    given = {field: getattr(args, option[2:]) for option, (field, _) in PARAM_OPTIONS.items()}
    if args.vessel is not None:
        vessels = _load_vessels(args, args.vessel)
        if args.name is not None:
            chosen = [v for v in vessels if v.name == args.name]
            if not chosen:
                names = ", ".join(repr(v.name) for v in vessels)
                raise UsageError(f"stabilizer {command}: error: option --name: no vessel {args.name!r} in "
                                 f"{args.vessel}; valid names are {names}")
        elif len(vessels) > 1:
            names = ", ".join(repr(v.name) for v in vessels)
            raise UsageError(f"stabilizer {command}: error: option --name is required: {args.vessel} has "
                             f"{len(vessels)} vessels ({names})")
        else:
            chosen = vessels
        mapping = map_vessel(chosen[0])
    elif args.name is not None:
        raise UsageError(f"stabilizer {command}: error: option --name needs --vessel FILE")

    system_name = args.system if args.system is not None else (mapping.system if mapping else None)
    if system_name is None:
        raise UsageError(f"stabilizer {command}: error: option --system is required (I, II or tmd) "
                         "unless --vessel gives it")
    try:
        system = get_system(system_name)
    except ValueError as exc:
        raise UsageError(f"stabilizer {command}: error: option --system: {exc}") from None

    if mapping is not None and given["kappa"] is None and mapping.vessel.absorber_damping_ratio is None:
        raise UsageError(f"stabilizer {command}: error: option --kappa is required: {args.vessel} gives no "
                         "absorber_damping_ratio for this vessel")
    if mapping is None:
        missing = [option for option, (field, _) in PARAM_OPTIONS.items() if given[field] is None]
        if missing:
            raise UsageError(f"stabilizer {command}: error: missing option(s) {', '.join(missing)} "
                             "(or give --vessel FILE)")
    try:
        if mapping is None:
            params = Params(**given)
        else:  # the vessel's values, overridden by any option given
            overrides = {k: v for k, v in given.items() if v is not None and k not in ("Q", "kappa")}
            params = mapping.params(Q=given["Q"], kappa=given["kappa"], **overrides)
    except ParameterError as exc:
        option = next(o for o, (f, _) in PARAM_OPTIONS.items() if f == exc.name)
        source = "" if given.get(exc.name) is not None or mapping is None else f" (from {args.vessel})"
        raise UsageError(f"stabilizer {command}: error: option {option}{source}: {exc}") from None
    return system, params, mapping


def cmd_curve(args) -> int:
    import numpy as np

    from .response import frequency_response

    system, params, mapping = _curve_inputs(args)
    start, stop, n = args.eta
    if system.name == "II" and min(start, stop) <= 0.0:
        raise UsageError(f"stabilizer curve: error: option --eta: invalid value "
                         f"'{start:g}:{stop:g}:{n}': System II needs η > 0 (the harmonic balance "
                         "of eq. 15 degenerates at η = 0)")
    if args.csv is not None:
        _check_writable(args.csv, "--csv")
    if mapping is not None:  # only once the inputs are known to be good
        for w in mapping.warnings:
            print(f"stabilizer curve: warning: {mapping.vessel.name}: {w}", file=sys.stderr)
    response = frequency_response(system, params, np.linspace(start, stop, n))
    records = response.solutions()
    if mapping is not None:
        scale = mapping.scales.length
        for rec in records:
            rec["roll_deg"] = None if rec["R"] is None else math.degrees(rec["R"])
            rec["stroke_m"] = None if rec["r"] is None else rec["r"] * scale
            rec["offset_m"] = None if rec["w0"] is None else rec["w0"] * scale
    if args.csv is not None:
        _write_csv_atomic(args.csv, records)
    if args.json:
        out = response.to_dict()
        out["solutions"] = records
        if mapping is not None:
            out["vessel"] = {"name": mapping.vessel.name, "GM": mapping.GM, "omega0": mapping.omega0,
                             "T0": mapping.vessel.roll_period, "wave_height": mapping.vessel.wave_height}
        _print_json(out)
        return 0
    print(_format_curve(response, records, mapping))
    return 0


def _format_curve(response, records, mapping) -> str:
    p = response.params
    head = [
        f"System {response.system.name}: {response.system.title}",
        "  " + "  ".join(f"{k} = {v:g}" for k, v in p.as_dict().items())
        + f"   (μ̄ = {p.mu_bar:.6g}, q² = {p.q2:.6g})",
    ]
    if mapping is not None:
        head.append(f"  vessel {mapping.vessel.name!r}: GM = {mapping.GM:.3f} m, ω0 = {mapping.omega0:.4f} rad/s, "
                    f"wave height {mapping.vessel.wave_height:g} m")
    head.append(f"  {response.message}")
    cols = ["eta", "branch", "R [rad]", "r [-]", "w0 [-]", "stable"]
    if mapping is not None:
        cols += ["roll [deg]", "stroke [m]"] + (["offset [m]"] if response.system.name == "II" else [])
    lines = head + ["", "".join(f"{c:>13}" for c in cols)]

    def fmt(v):
        return f"{'inf':>13}" if v is None else f"{v:>13.6g}"

    for rec in records:
        row = [fmt(rec["eta"]), f"{rec['branch']:>13d}", fmt(rec["R"]), fmt(rec["r"]), fmt(rec["w0"]),
               f"{'yes' if rec['stable'] else 'no':>13}"]
        if mapping is not None:
            row += [fmt(rec["roll_deg"]), fmt(rec["stroke_m"])]
            if response.system.name == "II":
                row.append(fmt(rec["offset_m"]))
        lines.append("".join(row))
    return "\n".join(lines)


def _nonlinear_inputs(args, command, min_points=1):
    import numpy as np

    system, params, mapping = _curve_inputs(args, command)
    start, stop, n = args.eta
    if min(start, stop) <= 0.0:
        raise UsageError(f"stabilizer {command}: error: option --eta: invalid value '{start:g}:{stop:g}:{n}': "
                         "the full equations are simulated at η > 0")
    if n < min_points or (min_points > 1 and start == stop):
        raise UsageError(f"stabilizer {command}: error: option --eta: invalid value '{start:g}:{stop:g}:{n}': "
                         f"need at least {min_points} distinct frequencies")
    if getattr(args, "csv", None) is not None:
        _check_writable(args.csv, "--csv", command)
    return system, params, mapping, np.linspace(start, stop, n)


def cmd_simulate(args) -> int:
    from .nonlinear import simulate

    system, params, mapping, eta = _nonlinear_inputs(args, "simulate")
    _progress(f"simulating {eta.size} frequencies ({args.sweep})", "simulate")
    result = simulate(system, params, eta, sweep=args.sweep, max_periods=args.max_periods)
    records = result.solutions()
    if args.csv is not None:
        _write_csv_atomic(args.csv, records)
    if args.json:
        _print_json(_clean(result.to_dict()))
        return 0
    head = [f"System {system.name}: full equations, steady state ({args.sweep}); {result.message}",
            "  " + "  ".join(f"{k} = {v:g}" for k, v in params.as_dict().items()), ""]
    cols = ["eta", "phi_max", "phi_min", "w_max", "w_min", "w_mean", "periodic", "periods"]
    lines = head + [_table(records, cols)]
    print("\n".join(lines))
    return 0


def cmd_periodic(args) -> int:
    from .nonlinear.periodic import periodic_orbits

    system, params, mapping, eta = _nonlinear_inputs(args, "periodic", min_points=2)
    _progress(f"continuing periodic orbits over {eta.size} frequencies", "periodic")
    try:
        result = periodic_orbits(system, params, eta)
    except RuntimeError as exc:
        print(f"stabilizer periodic: {exc}", file=sys.stderr)
        return 1
    records = result.solutions()
    if args.csv is not None:
        _write_csv_atomic(args.csv, records)
    if args.json:
        _print_json(_clean(result.to_dict()))
        return 0
    cols = ["eta", "branch", "R", "w_max", "w_min", "w_mean", "stable", "floquet_max"]
    lines = [f"System {system.name}: periodic orbits of the full equations; {result.message}",
             "  " + "  ".join(f"{k} = {v:g}" for k, v in params.as_dict().items()), "",
             _table(records, cols)]
    print("\n".join(lines))
    return 0


def cmd_validate(args) -> int:
    from .nonlinear.compare import compare

    system, params, mapping, eta = _nonlinear_inputs(args, "validate", min_points=2)
    out = args.out or os.path.join("reports", f"validate-{system.name}-Q{params.Q:g}")
    if os.path.exists(out) and not os.path.isdir(out):
        raise UsageError(f"stabilizer validate: error: option --out: {out!r} exists and is not a directory")
    parent = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(parent):
        raise UsageError(f"stabilizer validate: error: option --out: directory {parent!r} does not exist")
    try:
        comparison = compare(system, params, eta, progress=lambda m: _progress(m, "validate"))
    except RuntimeError as exc:
        print(f"stabilizer validate: {exc}", file=sys.stderr)
        return 1
    files = _write_comparison(comparison, out)
    summary = comparison.summary()
    if args.json:
        _print_json(_clean({"system": system.name, "params": params.as_dict(), "summary": summary,
                            "files": files}))
        return 0
    lines = [f"System {system.name}: how far each model is from the exact periodic orbits "
             f"({comparison.eta.size} frequencies with one stable orbit)",
             "  " + "  ".join(f"{k} = {v:g}" for k, v in params.as_dict().items()), "",
             f"  {'model':<15}{'peak [φ]':>12}{'at η':>9}{'max |err [φ]|':>16}{'max |err [w]|':>16}"]
    for row in summary:
        lines.append(f"  {row['model']:<15}{row['peak_R']:>12.6g}{row['peak_eta']:>9.4g}"
                     f"{row['max_error_R']:>16.3g}{row['max_error_w']:>16.3g}")
    lines += ["", "  wrote " + ", ".join(files)]
    print("\n".join(lines))
    return 0


def _table(records, cols) -> str:
    """A fixed-width text table of records (floats to 6 significant digits)."""
    def cell(v):
        return f" {v:>12.6g}" if isinstance(v, float) else f" {str(v):>12}"

    lines = ["".join(f" {c:>12}" for c in cols)]
    lines += ["".join(cell(r[c]) for c in cols) for r in records]
    return "\n".join(lines)


def _write_comparison(comparison, out) -> list[str]:
    """The comparison table (CSV), summary (CSV) and plot (SVG, PNG), each written atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(out, exist_ok=True)
    files = []
    for name, frame in (("comparison.csv", comparison.to_frame()),
                        ("summary.csv", __import__("pandas").DataFrame(comparison.summary()))):
        path = os.path.join(out, name)
        _atomic(path, lambda tmp, f=frame: f.to_csv(tmp, index=False))
        files.append(path)
    axes = comparison.plot()
    fig = axes[0].figure
    fig.tight_layout()
    for ext in ("svg", "png"):
        path = os.path.join(out, f"comparison.{ext}")
        _atomic(path, lambda tmp, e=ext: fig.savefig(tmp, format=e, dpi=110))
        files.append(path)
    plt.close(fig)
    return files


def _atomic(path, write) -> None:
    """Call write(temporary path), then rename it onto ``path``: no partial output."""
    from .io.atomic import atomic_write

    atomic_write(path, write)


def _output_stem(out, default, command) -> str:
    stem = out if out is not None else default
    stem = stem[:-5] if stem.endswith(".html") else stem
    parent = os.path.dirname(os.path.abspath(stem))
    if os.path.isdir(stem):
        raise UsageError(f"stabilizer {command}: error: option --out: {stem!r} is a directory; give a path "
                         "without extension, e.g. reports/ship")
    if not os.path.isdir(parent):
        if out is None and os.path.basename(parent) == "reports":
            os.makedirs(parent, exist_ok=True)  # the default place is created on first use
        else:
            raise UsageError(f"stabilizer {command}: error: option --out: directory {parent!r} does not exist")
    if not os.access(parent, os.W_OK):
        raise UsageError(f"stabilizer {command}: error: option --out: directory {parent!r} is not writable")
    return stem


def _say(command, quiet):
    import time

    start = time.perf_counter()

    def say(message):
        if not quiet:
            print(f"stabilizer {command}: {message} ({time.perf_counter() - start:.1f} s)", file=sys.stderr)

    return say


def _scatter_from(args):
    from .io.scatter import read_scatter
    from .seaway import ScatterDiagram

    hs, tp, P = read_scatter(args.scatter)
    return ScatterDiagram.from_table(args.spectrum, hs, tp, P, gamma=args.gamma)


def cmd_seaway(args) -> int:
    if args.linearity and args.scatter is not None:
        raise UsageError("stabilizer seaway: error: option --linearity: the linearity table is for one sea state "
                         "(--tp), not a scatter diagram (--scatter)")
    if args.linearity and args.hs is None:
        args.hs = args.linearity[0]  # the Hs list replaces --hs
    given = _sea_options_given(args)
    if given and args.spectrum is None:
        raise UsageError(f"stabilizer seaway: error: option --spectrum is required with {given[0]} (pm, ittc or "
                         "jonswap)")
    if not given and args.spectrum is not None:
        raise UsageError(f"stabilizer seaway: error: option --spectrum {args.spectrum}: give --hs and --tp (or "
                         "--scatter) with it; without sea-state options each row's own sea state is used")
    seaway = _seaway_from(args, "seaway") if given else None
    from .seastate import assess, criterion_value
    from .vessel import map_vessel

    try:
        criterion_value(args.criterion)
    except ValueError as exc:
        raise UsageError(f"stabilizer seaway: error: option --criterion: {exc}") from None
    if not args.duration > 0:
        raise UsageError(f"stabilizer seaway: error: option --duration: invalid value {args.duration:g}: "
                         "must be > 0 hours")
    vessels = _load_vessels(args, args.file)
    if args.name is not None:
        vessels = [v for v in vessels if v.name == args.name]
        if not vessels:
            raise UsageError(f"stabilizer seaway: error: option --name: no vessel {args.name!r} in {args.file}")
    if args.scatter is not None:
        return _seaway_scatter(args, vessels)
    quiet = args.json and not sys.stderr.isatty()
    say = _say("seaway", quiet)
    if args.linearity:
        from .seastate import linearity

        rows = {}
        for v in vessels:
            try:
                rows[v.name] = linearity(map_vessel(v), seaway.spectrum, seaway.tp, args.linearity,
                                         gamma=seaway.gamma, realisations=max(args.monte_carlo, 32), seed=args.seed,
                                         progress=say)
            except ValueError as exc:
                raise UsageError(f"stabilizer seaway: error: option --linearity: vessel {v.name!r}: {exc}") from None
        if args.json:
            _print_json(_clean({"spectrum": seaway.spectrum, "tp": seaway.tp, "linearity": rows}))
            return 0
        for name, table in rows.items():
            print(f"{name}: linear σ against Monte Carlo of the full equations ({seaway.spectrum.upper()}, "
                  f"Tp = {seaway.tp:.4g} s)")
            print(f"  {'Hs [m]':>7} {'case':<6} {'σ lin [deg]':>12} {'σ MC [deg]':>11} {'95 % CI':>17} "
                  f"{'diff':>8}  {'linear ok':<9} {'σ eq. lin [deg]':>15} {'diff':>8}  eq. lin ok")
            for r in table:
                eq = r["sigma_equivalent_deg"]
                eq_text = (f"{'no fixed point':>15} {'':>8}  -" if eq is None else
                           f"{eq:>15.4g} {r['equivalent_difference_pct']:>+7.2f}%  "
                           f"{'yes' if r['equivalent_consistent'] else 'NO'}")
                print(f"  {r['hs']:>7g} {r['case']:<6} {r['sigma_linear_deg']:>12.4g} {r['sigma_mc_deg']:>11.4g} "
                      f"{r['ci_low_deg']:>8.4g}–{r['ci_high_deg']:<8.4g} {r['difference_pct']:>+7.2f}%  "
                      f"{'yes' if r['consistent'] else 'NO':<9} {eq_text}")
            print("  ok: within 3 standard errors of the Monte Carlo; eq. lin: equivalent (statistical) "
                  "linearisation")
        return 0
    seaways = _own_sea_states(args, vessels) if seaway is None else [seaway] * len(vessels)
    results = [assess(map_vessel(v), s, criterion=args.criterion, duration_s=args.duration * 3600.0,
                      angle=args.angle, monte_carlo=args.monte_carlo, seed=args.seed, progress=say,
                      equivalent=args.equivalent)
               for v, s in zip(vessels, seaways)]
    if args.json:
        top = ({"spectrum": None, "hs": None, "tp": None, "gamma": None, "sea_states": "each row's own"}
               if seaway is None else seaway.to_dict())
        _print_json(_clean({**top, "duration_h": args.duration,
                            "vessels": [r.to_dict() for r in results],
                            "invalid": _invalid(args)}))
        return 0
    heading = _sea_text(seaway) if seaway is not None else "each row's own sea state"
    lines = [f"{heading}; exposure {args.duration:g} h"]
    for r, s in zip(results, seaways):
        lines += ["", f"{r.name} (System {r.system}; {r.method}; criterion {r.criterion})"]
        if seaway is None:
            lines.append(f"  {_sea_text(s)} (the row's own)")
        lines += [f"  roll moment: {r.roll_moment}",
                  f"  {'case':<9}{'σ [deg]':>9}{'2σ [deg]':>10}{'MPM [deg]':>11}{'limit':>8}{'':>3}{'pass':<6}"
                  f"{'Q':>9}{'κ':>9}  absorber"]
        for case in ("bare", "tuned", "minimax"):
            st, d = r.cases[case], r.designs[case]
            verdict = "pass" if st.passed else "FAIL"
            mc = st.extra.get("monte_carlo")
            q = "–" if d["Q"] is None else f"{d['Q']:.4g}"
            k = "–" if d["kappa"] is None else f"{d['kappa']:.4g}"
            lines.append(f"  {case:<9}{st.sigma_roll_deg:>9.4g}{st.significant_roll_deg:>10.4g}"
                         f"{st.mpm_roll_deg:>11.4g}{st.criterion_deg:>8.3g}   {verdict:<6}{q:>9}{k:>9}  {d['source']}")
            if args.angle is not None:
                lines.append(f"  {'':<9}P(a roll amplitude > {args.angle:g}°) = {st.extra['p_exceed_per_cycle']:.3g} "
                             f"per cycle, {st.extra['p_exceed_duration']:.3g} in {args.duration:g} h")
            el = st.extra.get("equivalent_linearisation")
            if el is not None:
                lines.append(f"  {'':<9}" + ("equivalent linearisation: no stable fixed point" if el["sigma_roll_deg"]
                                             is None else
                                             f"equivalent linearisation: σ = {el['sigma_roll_deg']:.4g}°, 2σ = "
                                             f"{el['significant_roll_deg']:.4g}°, MPM {el['mpm_roll_deg']:.4g}° "
                                             f"({'pass' if el['pass'] else 'FAIL'})"))
            if mc and r.system != "II":
                lines.append(f"  {'':<9}Monte Carlo of the full equations: σ = {mc['sigma_roll_deg']:.4g}° "
                             f"(95 % CI {mc['ci_low_deg']:.4g}–{mc['ci_high_deg']:.4g}°)")
        for note in r.notes:
            lines.append(f"  note: {note}")
    print("\n".join(lines))
    return 0


def _own_sea_states(args, vessels, command: str = "seaway"):
    """Each row's own sea state (its spectrum/Hs/Tp/gamma columns); rows without one are an error."""
    from .seaway import Seaway

    row_of = dict(zip((v.name for v in args.loaded.vessels), args.loaded.rows))
    missing = [f"row {row_of[v.name]} ({v.name!r})" for v in vessels if v.sea_state is None]
    if missing:
        names = ", ".join(missing[:5]) + (" …" if len(missing) > 5 else "")
        raise UsageError(f"stabilizer {command}: error: {args.file}: no sea state for {names}: give --spectrum, --hs "
                         "and --tp for every row, or fill the rows' Hs and Tp columns (and spectrum, gamma)")
    return [Seaway(*v.sea_state) for v in vessels]


def _sea_options_given(args) -> list[str]:
    """The sea-state options given besides --spectrum (--hs, a period, --scatter)."""
    return [o for o, v in (("--hs", args.hs), ("--tp", args.tp), ("--t1", args.t1), ("--tz", args.tz),
                           ("--scatter", args.scatter)) if v is not None]


def _sea_text(seaway) -> str:
    return (f"{seaway.spectrum.upper()} sea state: Hs = {seaway.hs:g} m, Tp = {seaway.tp:.4g} s"
            + (f", γ = {seaway.gamma:g}" if seaway.spectrum == "jonswap" else ""))


def _seaway_scatter(args, vessels) -> int:
    from .seastate import assess_scatter
    from .vessel import map_vessel

    scatter = _scatter_from(args)
    linear = [v for v in vessels if v.system != "II"]
    if not linear:
        raise UsageError(f"stabilizer seaway: error: option --scatter: {args.file} has only System II vessels; a "
                         "scatter diagram needs linear statistics (System I or TMD); assess System II one sea "
                         "state at a time with --hs and --tp")
    say = _say("seaway", args.json and not sys.stderr.isatty())
    skipped = [v.name for v in vessels if v.system == "II"]
    for name in skipped:
        print(f"stabilizer seaway: warning: vessel {name!r} skipped: System II has no linear statistics for a "
              "scatter diagram (assess it with --hs and --tp)", file=sys.stderr)
    results = []
    for v in linear:
        try:
            results.append(assess_scatter(map_vessel(v), scatter, criterion=args.criterion,
                                          duration_s=args.duration * 3600.0, progress=say))
        except ValueError as exc:
            raise UsageError(f"stabilizer seaway: error: option --scatter: vessel {v.name!r}: {exc}") from None
    if args.json:
        _print_json(_clean({"spectrum": args.spectrum, "scatter": args.scatter, "vessels": results,
                            "invalid": _invalid(args),
                            "skipped": [{"name": n, "reason": "System II: no linear statistics"} for n in skipped]}))
        return 0
    for r in results:
        print(f"{r['name']} (System {r['system']}) over {len(r['sea_states'])} sea states of {args.scatter}; "
              f"criterion {r['criterion']}")
        print(f"  roll moment: {r['roll_moment']}")
        print(f"  {'Hs [m]':>7}{'Tp [s]':>8}{'p':>8}   {'σ bare':>8} {'':4} {'σ tuned':>8} {'':4} {'σ minimax':>9}")
        for st in r["sea_states"]:
            cells = [f"{st[c]['sigma_roll_deg']:>8.3g} {'pass' if st[c]['pass'] else 'FAIL':<4}"
                     for c in ("bare", "tuned", "minimax")]
            print(f"  {st['hs']:>7g}{st['tp']:>8g}{st['probability']:>8.3g}   " + " ".join(cells))
        for case in ("bare", "tuned", "minimax"):
            sm = r["summary"][case]
            print(f"  {case:<8} probability-weighted σ {sm['mean_sigma_deg']:.4g}°, passes with probability "
                  f"{sm['p_pass']:.3g}")
        d = r["designs"]
        print(f"  tuned over the diagram: Q = {d['tuned']['Q']:.4g}, κ = {d['tuned']['kappa']:.4g} "
              f"({d['tuned']['status']}); minimax: Q = {d['minimax']['Q']:.4g}, κ = {d['minimax']['kappa']:.4g}")
    return 0


def cmd_design(args) -> int:
    band = args.band
    if args.objective != "harmonic" and band[0] == band[1]:
        raise UsageError(f"stabilizer design: error: option --band: invalid value '{band[0]:g}': the "
                         f"{args.objective} objective needs a band A:B with A < B")
    if args.objective == "harmonic" and band[0] != band[1]:
        raise UsageError("stabilizer design: error: option --band: the harmonic objective takes one frequency, "
                         f"e.g. --band {0.5 * (band[0] + band[1]):g}")
    name = os.path.splitext(os.path.basename(args.file))[0]
    stem = _output_stem(args.out, os.path.join("reports", name), "design")
    seaway = None
    if args.spectrum is not None:
        if args.spectrum == "white":
            raise UsageError("stabilizer design: error: option --spectrum: the report needs a wave spectrum "
                             "(pm, ittc or jonswap)")
        seaway = _seaway_from(args, "design")
    if args.criterion is not None:
        from .seastate import criterion_value

        try:
            criterion_value(args.criterion)
        except ValueError as exc:
            raise UsageError(f"stabilizer design: error: option --criterion: {exc}") from None
    _load_vessels(args, args.file)  # bad input: exit 2 before any work
    import matplotlib

    matplotlib.use("Agg")
    from .report.design import build_design
    from .report.render import write_report

    say = _say("design", args.quiet)
    command = "stabilizer " + " ".join(sys.argv[1:]) if sys.argv and sys.argv[0].endswith("stabilizer") else \
        "stabilizer design " + args.file
    report = build_design(args.file, objective=args.objective, band=band, vary=args.vary, robust=args.robust,
                          nonlinear=args.nonlinear, command=command, progress=say, seaway=seaway,
                          criterion=args.criterion, sheet=args.sheet, skip_invalid=args.skip_invalid)
    say("writing the report")
    files = write_report(report, stem, pdf=args.pdf)
    summary = {"files": files, "failures": report.failures, "invalid": report.invalid,
               "vessels": [{"name": r.name, "status": r.result.status if r.result else "failed",
                            "roll_deg": r.physical["roll_deg"] if r.physical else None,
                            "reduction_bare": r.physical["reduction_bare"] if r.physical else None}
                           for r in report.rows]}
    if args.json:
        _print_json(_clean(summary))
    else:
        for r in report.rows:
            if r.physical:
                d = r.physical
                print(f"{r.name}: {r.result.status}; T_a = {d['T_a']:.4g} s, b = {d['damping']:.4g} kN·s/m, "
                      f"KG_B = {d['KG_B']:.4g} m; roll {d['roll_deg']:.4g}° (bare {d['bare_roll_deg']:.4g}°, "
                      f"−{d['reduction_bare']:.1f} %)")
        print("wrote " + ", ".join(files))
    for failure in report.failures:
        print(f"stabilizer design: {failure}", file=sys.stderr)
    say("done")
    return 1 if report.failures else 0


def cmd_study(args) -> int:
    from .progress import ProgressBar
    from .seastate import criterion_value

    try:
        criterion_value(args.criterion)
    except ValueError as exc:
        raise UsageError(f"stabilizer study: error: option --criterion: {exc}") from None
    if args.band[0] == args.band[1]:
        raise UsageError(f"stabilizer study: error: option --band: invalid value '{args.band[0]:g}': a study "
                         "needs a band A:B with A < B")
    if args.mass_ratios and not all(m < 1.0 for m in args.mass_ratios):
        raise UsageError(f"stabilizer study: error: option --mass-ratios: invalid value "
                         f"{','.join(f'{m:g}' for m in args.mass_ratios)}: each μ must be in (0, 1)")
    if args.workers is not None and args.scheduler is not None:
        raise UsageError("stabilizer study: error: option --workers: the dask cluster's workers do the work with "
                         "--scheduler; give one of the two")
    from .study import StudySettings, plan_study, run_study
    from .study.runner import StudyInterrupted

    settings = StudySettings(objectives=args.objective, mass_ratios=tuple(args.mass_ratios) if args.mass_ratios
                             else None, sea_states=tuple(args.sea_states), band=tuple(args.band),
                             vary=tuple(args.vary), criterion=args.criterion)
    loaded, cases = plan_study(args.file, settings, sheet=args.sheet, skip_invalid=args.skip_invalid)
    args.loaded = loaded
    for bad in loaded.rejected:
        for problem in bad.problems:
            print(f"stabilizer study: warning: row left out: {problem}", file=sys.stderr)
    if "rms" in args.objective and not settings.sea_states and not any(v.sea_state for v in loaded.vessels):
        raise UsageError("stabilizer study: error: option --objective rms: no sea state: give --sea-state "
                         "SPECTRUM:HS:TP or Hs and Tp columns in the file")
    name = os.path.splitext(os.path.basename(args.file))[0]
    directory = args.out or os.path.join("reports", f"{name}-study")
    if os.path.exists(directory) and not os.path.isdir(directory):
        raise UsageError(f"stabilizer study: error: option --out: {directory} exists and is not a directory")
    bar = ProgressBar("stabilizer study:", quiet=args.quiet)
    try:
        result = run_study(args.file, directory, settings, sheet=args.sheet, skip_invalid=args.skip_invalid,
                           workers=args.workers, scheduler=args.scheduler, progress=bar,
                           planned=(loaded, cases))
    except StudyInterrupted as exc:
        bar.close()
        print(f"stabilizer study: interrupted: {exc.done} of {exc.total} cases are checkpointed in "
              f"{os.path.join(directory, 'cases')}; rerun the same command to resume", file=sys.stderr)
        return 130
    except RuntimeError as exc:  # the dask scheduler
        raise UsageError(f"stabilizer study: error: option --scheduler: {exc}") from None
    from .io.results import write_table
    from .report.study import write_study_summary

    frame = result.to_frame()
    files = [write_table(frame, os.path.join(directory, "results.csv")),
             write_table(frame, os.path.join(directory, "results.xlsx"))]
    command = "stabilizer " + " ".join(sys.argv[1:]) if sys.argv and sys.argv[0].endswith("stabilizer") else ""
    files += write_study_summary(result, os.path.join(directory, "summary"), command=command)
    out = {"directory": directory, "files": files, **result.to_dict()}
    if args.json:
        _print_json(_clean(out))
    else:
        run = result.run
        counts = ", ".join(f"{k} {v}" for k, v in result.counts.items())
        print(f"{run['total']} cases ({run['reused']} resumed from checkpoints, {run['computed']} computed on "
              f"{run['executor']} in {run['seconds']:.1f} s): {counts}")
        print("wrote " + ", ".join(files))
    for failure in result.failures[:20]:
        print(f"stabilizer study: {failure}", file=sys.stderr)
    if len(result.failures) > 20:
        print(f"stabilizer study: ... and {len(result.failures) - 20} more cases not optimal (see results.csv)",
              file=sys.stderr)
    return 1 if result.failures else 0


def cmd_template(args) -> int:
    from .io.template import column_guide, write_template

    if os.path.exists(args.file) and not args.force:
        raise UsageError(f"stabilizer template: error: {args.file}: the file exists; choose another name or "
                         "pass --force to overwrite it")
    path = write_template(args.file)
    if args.json:
        _print_json({"file": path, "columns": column_guide()})
    else:
        print(f"wrote {path}: {len(column_guide())} columns (fill one row per vessel or loading condition)")
    return 0


def cmd_paper(args) -> int:
    stem = _output_stem(args.out, os.path.join("reports", "paper"), "paper")
    import datetime as dt

    import matplotlib

    matplotlib.use("Agg")
    from . import __version__
    from .report.paper import build_paper
    from .report.render import write_paper

    say = _say("paper", args.quiet)
    figures = build_paper(progress=say)
    say("writing the page")
    files = write_paper(figures, stem, __version__, dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"))
    if args.json:
        _print_json({"files": files, "figures": [{"number": f.number, "note": f.note} for f in figures]})
    else:
        for f in figures:
            print(f"Figure {f.number}: {f.note}")
        print("wrote " + ", ".join(files))
    say("done")
    return 0


def cmd_tune(args) -> int:
    objective = args.objective
    band = args.band
    if objective != "harmonic" and band[0] == band[1]:
        raise UsageError(f"stabilizer tune: error: option --band: invalid value '{band[0]:g}': the {objective} "
                         "objective needs a band A:B with A < B")
    if objective == "harmonic" and band[0] != band[1]:
        raise UsageError("stabilizer tune: error: option --band: the harmonic objective takes one frequency, "
                         f"e.g. --band {0.5 * (band[0] + band[1]):g}")
    if args.stroke_max is not None and not args.stroke_max > 0:
        raise UsageError(f"stabilizer tune: error: option --stroke-max: invalid value {args.stroke_max:g}: "
                         "the stroke limit must be > 0")
    for option, rng in (("--Q-range", args.Q_range), ("--kappa-range", args.kappa_range)):
        if rng is not None and not rng[0] > 0:
            raise UsageError(f"stabilizer tune: error: option {option}: invalid value '{rng[0]:g}:{rng[1]:g}': "
                             "the lower bound must be > 0")
    if args.file is not None:
        return _tune_vessels(args, objective, band)
    if args.robust or args.name:
        raise UsageError("stabilizer tune: error: options --robust and --name need a VESSEL_FILE")
    return _tune_params(args, objective, band)


def _tune_params(args, objective, band):
    from .params import ParameterError, Params
    from .systems import get_system
    from .tuning import Bounds, default_bounds, tune
    from .tuning.design import detuning

    if args.system is None:
        raise UsageError("stabilizer tune: error: option --system is required (I, II or tmd) without a VESSEL_FILE")
    try:
        system = get_system(args.system)
    except ValueError as exc:
        raise UsageError(f"stabilizer tune: error: option --system: {exc}") from None
    missing = [o for o in ("--eps", "--mu", "--kappa0") if getattr(args, o[2:]) is None]
    if missing:
        raise UsageError(f"stabilizer tune: error: missing option(s) {', '.join(missing)}")
    if "alpha" not in args.vary and args.alpha is None:
        raise UsageError("stabilizer tune: error: option --alpha is required unless --vary includes alpha")
    base = default_bounds(system)
    bounds = Bounds(Q=args.Q_range or base.Q, kappa=args.kappa_range or base.kappa,
                    alpha=args.alpha_range or base.alpha)
    start = dict(eps=args.eps, mu=args.mu, kappa0=args.kappa0,
                 alpha=args.alpha if args.alpha is not None else 0.5 * sum(bounds.alpha),
                 Q=args.Q if args.Q is not None else 0.5 * sum(bounds.Q) if system.name != "II" else 2.0,
                 kappa=args.kappa if args.kappa is not None else 0.1)
    try:
        params = Params(**start)
    except ParameterError as exc:
        option = next(o for o, (f, _) in PARAM_OPTIONS.items() if f == exc.name)
        raise UsageError(f"stabilizer tune: error: option {option}: {exc}") from None
    excitations = None
    if objective == "rms":
        if args.spectrum is None:
            raise UsageError("stabilizer tune: error: option --spectrum is required with --objective rms")
        if args.spectrum != "white":
            raise UsageError(f"stabilizer tune: error: option --spectrum: {args.spectrum} is a physical wave "
                             "spectrum and needs a VESSEL_FILE for the scales; without one, use --spectrum white")
        from .irregular import white_noise

        excitations = [white_noise(1.0)]
    try:
        result = tune(system, params, objective=objective, band=band, vary=args.vary, bounds=bounds,
                      stroke_max=args.stroke_max, eta_star=band[0] if objective == "harmonic" else None,
                      starts=args.starts, excitations=excitations)
    except ValueError as exc:
        raise UsageError(f"stabilizer tune: error: {exc}") from None
    out = result.to_dict()
    out["detuning"] = detuning(system, result.params, band)
    if args.json:
        _print_json(_clean(out))
    else:
        print(_format_tuning(result))
        print(_format_detuning(out["detuning"]))
    return _tuning_exit([("", result)])


def _tune_vessels(args, objective, band):
    from .tuning.design import detuning, physical_design, tune_robust, tune_vessel
    from .vessel import map_vessel

    vessels = _load_vessels(args, args.file)
    if args.name is not None:
        vessels = [v for v in vessels if v.name == args.name]
        if not vessels:
            raise UsageError(f"stabilizer tune: error: option --name: no vessel {args.name!r} in {args.file}")
    mappings = [map_vessel(v) for v in vessels]
    kwargs = dict(objective=objective, band=band, vary=args.vary, Q_range=args.Q_range,
                  kappa_range=args.kappa_range, alpha_range=args.alpha_range,
                  eta_star=band[0] if objective == "harmonic" else None, starts=args.starts)
    seaway, own = None, None
    if objective == "rms":
        if args.robust:
            raise UsageError("stabilizer tune: error: option --robust is not available with --objective rms")
        given = _sea_options_given(args)
        if args.spectrum is None and given:
            raise UsageError(f"stabilizer tune: error: option --spectrum is required with {given[0]}")
        if args.spectrum is None:
            own = _own_sea_states(args, vessels, "tune")  # each row's own sea state
        else:
            seaway = _seaway_from(args, "tune")
    scatter = None
    if args.scatter is not None:
        if objective != "rms":
            raise UsageError(f"stabilizer tune: error: option --scatter: a scatter diagram is used by --objective rms "
                             f"only, not --objective {objective}")
        if args.spectrum == "white":
            raise UsageError("stabilizer tune: error: option --scatter: a scatter diagram needs a wave spectrum "
                             "(--spectrum pm, ittc or jonswap), not white")
        scatter = _scatter_from(args)
    cert_band = band  # (η*, η*) for the harmonic objective: a single frequency
    rows, results = [], []
    for i, m in enumerate(mappings):
        _progress(f"tuning {m.vessel.name!r} ({i + 1}/{len(mappings)})")
        try:
            if objective == "rms":
                from .irregular import vessel_excitation, white_noise

                if scatter is not None:
                    kwargs["excitations"] = [(vessel_excitation(m, s), p) for s, p in
                                             zip(scatter.seaways, scatter.probabilities)]
                elif own is not None:
                    kwargs["excitations"] = [vessel_excitation(m, own[i])]
                else:
                    kwargs["excitations"] = [white_noise(1.0) if seaway is None else vessel_excitation(m, seaway)]
            r = tune_vessel(m, stroke_max_m=args.stroke_max, **kwargs)
        except ValueError as exc:
            raise UsageError(f"stabilizer tune: error: {args.file}: vessel {m.vessel.name!r}: {exc}") from None
        results.append((m.vessel.name, r))
        rows.append(dict(name=m.vessel.name, **r.to_dict(), physical=physical_design(m, r.params, cert_band).to_dict(),
                         detuning=detuning(m.system, r.params, cert_band), warnings=list(m.warnings)))
        if own is not None:
            rows[-1]["sea_state"] = own[i].to_dict()
    robust = None
    if args.robust:
        _progress(f"robust tuning over {len(mappings)} conditions")
        try:
            r = tune_robust(mappings, **kwargs)
        except ValueError as exc:
            raise UsageError(f"stabilizer tune: error: {args.file}: --robust: {exc}") from None
        results.append(("robust", r))
        robust = dict(**r.to_dict(), conditions=[
            dict(name=m.vessel.name, Q=p.Q, kappa=p.kappa, alpha=p.alpha,
                 physical=physical_design(m, p, cert_band).to_dict())
            for m, p in zip(mappings, r.condition_params)])
    if args.json:
        _print_json(_clean({"objective": objective, "band": list(band), "vessels": rows, "robust": robust,
                            "invalid": _invalid(args)}))
    else:
        blocks = []
        for (name, r), row in zip(results, rows):
            blocks.append(f"{name}\n" + _format_tuning(r) + "\n" + _format_physical(row["physical"]) + "\n"
                          + _format_detuning(row["detuning"]))
        if robust is not None:
            r = results[-1][1]
            text = [f"robust design for all {len(mappings)} rows\n" + _format_tuning(r)]
            for cond in robust["conditions"]:
                text.append(f"  {cond['name']}:\n" + _format_physical(cond["physical"], indent="    "))
            blocks.append("\n".join(text))
        print("\n\n".join(blocks))
    return _tuning_exit(results)


def _progress(message: str, command: str = "tune") -> None:
    """Progress of long work, on stderr when it is a terminal (logs and pipes stay clean)."""
    if sys.stderr.isatty():
        print(f"stabilizer {command}: {message}", file=sys.stderr)


def _tuning_exit(results) -> int:
    """0 when every optimisation is certified optimal; else 1, one line per failure on stderr."""
    failed = [(name, r) for name, r in results if r.status != "optimal"]
    for name, r in failed:
        where = f"{name}: " if name else ""
        print(f"stabilizer tune: {where}{r.status}: {r.message}", file=sys.stderr)
    return 1 if failed else 0


def _format_tuning(r) -> str:
    vary = ", ".join({"Q": "Q", "kappa": "κ", "alpha": "α"}[v] for v in r.vary)
    band = f"η = {r.eta_star:g}" if r.objective == "harmonic" else f"η {r.band[0]:g}–{r.band[1]:g}"
    fixed = lambda name: "" if name in r.vary else " (fixed)"  # noqa: E731
    lines = [
        f"  System {r.system}, {r.objective} over {band}, varying {vary}: {r.status} — {r.message}",
        f"  Q = {r.Q:.6g}{fixed('Q')}   κ = {r.kappa:.6g}{fixed('kappa')}   α = {r.alpha:.6g}{fixed('alpha')}",
        f"  objective {r.value:.8g}; certified {r.certified_value:.8g}",
        f"  peak R {r.certified_peak_R:.6g} rad ({math.degrees(r.certified_peak_R):.4g}°) at η = "
        f"{r.certified_peak_eta:.5g}, certified over the continuous band (grid: {r.peak_R:.6g})",
        f"  {r.iterations} IPOPT iterations, {len(r.starts)} starts, IPOPT status {r.ipopt_status}",
    ]
    return "\n".join(lines)


def _format_physical(d, indent="  ") -> str:
    per = " per m wave height" if d["roll_deg_per_m"] is not None else f" at H = {d['wave_height']:g} m"
    rows = [
        ("absorber period T_a", f"{d['T_a']:.4g} s"),
        ("damping coefficient b", f"{d['damping']:.4g} kN·s/m (ζ_a = {d['zeta_a']:.4g})"),
        ("absorber height KG_B", f"{d['KG_B']:.4g} m"),
        ("worst frequency", f"η = {d['worst_eta']:.4g} (wave period {d['worst_period']:.4g} s)"),
        ("roll amplitude", f"{d['roll_deg']:.4g}°{per} (bare {d['bare_roll_deg']:.4g}°, "
                           f"reference {d['reference_roll_deg']:.4g}°)"),
        ("roll reduction", f"{d['reduction_bare']:.1f} % against the bare vessel, "
                           f"{d['reduction_reference']:.1f} % against the reference absorber "
                           f"(Q = {d['reference']['Q']:.4g}, κ = {d['reference']['kappa']:.4g}: "
                           f"{d['reference']['source']})"),
        ("stroke at worst frequency", f"{d['stroke']:.4g} m{per} (largest over the band {d['stroke_max']:.4g} m)"),
    ]
    tank = d.get("u_tube")
    if tank is not None and "error" in tank:
        rows.append(("U-tube tank (Lloyd)", tank["error"]))
    elif tank is not None:
        rows.append(("U-tube tank (Lloyd)", f"reservoirs {tank['w_r']:.3g} m wide, liquid {tank['h_r']:.3g} m deep, "
                                            f"centres {tank['w']:.3g} m apart; duct {tank['h_d']:.3g} m high; "
                                            f"{tank['x_t']:.3g} m long"))
        rows.append(("reservoir level change", f"{tank['level']:.3g} m{per} (largest {tank['level_max']:.3g} m"
                                               + ("; a reservoir RUNS DRY)" if tank["runs_dry"] else ")")))
    return "\n".join(f"{indent}{label:<26} {value}" for label, value in rows)


def _format_detuning(rows) -> str:
    lines = ["  detuning        Q          κ     peak R   change"]
    for row in rows:
        lines.append(f"  {row['case']:<9} {row['Q']:>8.5g} {row['kappa']:>10.5g} {row['peak_R']:>10.5g} "
                     f"{row['change_pct']:>+7.2f} %")
    return "\n".join(lines)


def _clean(obj):
    """JSON-ready (:func:`stabilizer.io.results.json_ready`)."""
    from .io.results import json_ready

    return json_ready(obj)


# -- output helpers ------------------------------------------------------------------------
def _print_json(obj) -> None:
    json.dump(obj, sys.stdout, indent=2, ensure_ascii=False, allow_nan=False)
    sys.stdout.write("\n")


def _check_writable(path: str, option: str, command: str = "curve") -> None:
    directory = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise UsageError(f"stabilizer {command}: error: option {option}: {path!r} is a directory; give a file name")
    if not os.path.isdir(directory):
        raise UsageError(f"stabilizer {command}: error: option {option}: directory {directory!r} does not exist")
    if not os.access(directory, os.W_OK):
        raise UsageError(f"stabilizer {command}: error: option {option}: directory {directory!r} is not writable")


def _write_csv_atomic(path: str, records: list[dict]) -> None:
    """Write records as CSV via a temporary file and a rename: no partial output."""
    import csv

    fields = list(records[0]) if records else ["eta", "branch", "R", "r", "w0", "stable"]

    def write(tmp):
        with open(tmp, "w", newline="", encoding="utf-8") as handle:
            writer = csv.DictWriter(handle, fieldnames=fields)
            writer.writeheader()
            for rec in records:
                writer.writerow({k: ("" if v is None else v) for k, v in rec.items()})

    _atomic(path, write)


# -- entry point ---------------------------------------------------------------------------
def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = build_parser()
    args = None
    try:
        args = parser.parse_args(argv)
        return args.func(args)
    except UsageError as exc:
        for line in exc.lines:
            print(line, file=sys.stderr)
        return EXIT_BAD_INPUT
    except InputError as exc:
        prefix = f"stabilizer {args.command}: error: " if args is not None else "stabilizer: error: "
        for problem in exc.problems:
            print(prefix + str(problem), file=sys.stderr)
        return EXIT_BAD_INPUT
    except BrokenPipeError:  # the reader went away (e.g. piped into head): stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
