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
import tempfile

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
        description="Read a vessel CSV file and print μ, α, ε, κ0, GM, ω0 and data warnings for every row.",
    )
    p_map.add_argument("file", metavar="FILE", help="vessel CSV file (see vessels/ and docs/vessel-template.md)")
    p_map.add_argument("--json", action="store_true", help="print JSON to stdout")
    p_map.set_defaults(func=cmd_map)

    p_curve = sub.add_parser(
        "curve", help="harmonic-balance response curves R(η), r(η), w0(η)",
        description=(
            "Harmonic-balance response of System I (eqs 5-9), System II (eqs 15-20, all roots with "
            "slow-flow stability) or the classical TMD. Give the six parameters, or a vessel file whose "
            "mapping supplies them (explicit options override)."
        ),
    )
    p_curve.add_argument("--system", help="I, II or tmd (default: the vessel's)")
    for option, (_, help_text) in PARAM_OPTIONS.items():
        p_curve.add_argument(option, type=_finite, metavar=option[2:].upper(), help=help_text)
    p_curve.add_argument("--eta", type=_eta_range, required=True, metavar="START:STOP:N",
                         help="frequency ratios η = ω/ω0: N points from START to STOP")
    p_curve.add_argument("--vessel", metavar="FILE", help="take ε, μ, α, κ0 (and Q, κ if given) from this vessel file")
    p_curve.add_argument("--name", help="vessel name in --vessel FILE (needed when it has several rows)")
    p_curve.add_argument("--json", action="store_true", help="print JSON to stdout")
    p_curve.add_argument("--csv", metavar="FILE", help="also write the table to this CSV file")
    p_curve.set_defaults(func=cmd_curve)
    return parser


# -- subcommands ---------------------------------------------------------------------------
def _load_vessels(path: str):
    from .io import read_vessels

    return read_vessels(path)


def cmd_map(args) -> int:
    from .vessel import map_vessel

    mappings = [map_vessel(v) for v in _load_vessels(args.file)]
    if args.json:
        _print_json({"vessels": [m.to_dict() for m in mappings]})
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


def _curve_inputs(args):
    """Resolve the system, Params and (optional) vessel mapping from the options."""
    from .params import ParameterError, Params
    from .systems import get_system
    from .vessel import map_vessel

    mapping = None
    given = {field: getattr(args, option[2:]) for option, (field, _) in PARAM_OPTIONS.items()}
    if args.vessel is not None:
        vessels = _load_vessels(args.vessel)
        if args.name is not None:
            chosen = [v for v in vessels if v.name == args.name]
            if not chosen:
                names = ", ".join(repr(v.name) for v in vessels)
                raise UsageError(f"stabilizer curve: error: option --name: no vessel {args.name!r} in "
                                 f"{args.vessel}; valid names are {names}")
        elif len(vessels) > 1:
            names = ", ".join(repr(v.name) for v in vessels)
            raise UsageError(f"stabilizer curve: error: option --name is required: {args.vessel} has "
                             f"{len(vessels)} vessels ({names})")
        else:
            chosen = vessels
        mapping = map_vessel(chosen[0])
    elif args.name is not None:
        raise UsageError("stabilizer curve: error: option --name needs --vessel FILE")

    system_name = args.system if args.system is not None else (mapping.system if mapping else None)
    if system_name is None:
        raise UsageError("stabilizer curve: error: option --system is required (I, II or tmd) "
                         "unless --vessel gives it")
    try:
        system = get_system(system_name)
    except ValueError as exc:
        raise UsageError(f"stabilizer curve: error: option --system: {exc}") from None

    if mapping is not None and given["kappa"] is None and mapping.vessel.absorber_damping_ratio is None:
        raise UsageError(f"stabilizer curve: error: option --kappa is required: {args.vessel} gives no "
                         "absorber_damping_ratio for this vessel")
    if mapping is None:
        missing = [option for option, (field, _) in PARAM_OPTIONS.items() if given[field] is None]
        if missing:
            raise UsageError(f"stabilizer curve: error: missing option(s) {', '.join(missing)} "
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
        raise UsageError(f"stabilizer curve: error: option {option}{source}: {exc}") from None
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


# -- output helpers ------------------------------------------------------------------------
def _print_json(obj) -> None:
    json.dump(obj, sys.stdout, indent=2, ensure_ascii=False, allow_nan=False)
    sys.stdout.write("\n")


def _check_writable(path: str, option: str) -> None:
    directory = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise UsageError(f"stabilizer curve: error: option {option}: {path!r} is a directory; give a file name")
    if not os.path.isdir(directory):
        raise UsageError(f"stabilizer curve: error: option {option}: directory {directory!r} does not exist")
    if not os.access(directory, os.W_OK):
        raise UsageError(f"stabilizer curve: error: option {option}: directory {directory!r} is not writable")


def _write_csv_atomic(path: str, records: list[dict]) -> None:
    """Write records as CSV via a temporary file and a rename: no partial output."""
    import csv

    directory = os.path.dirname(os.path.abspath(path))
    fields = list(records[0]) if records else ["eta", "branch", "R", "r", "w0", "stable"]
    fd, tmp = tempfile.mkstemp(prefix=".stabilizer-", suffix=".csv", dir=directory)
    try:
        with os.fdopen(fd, "w", newline="", encoding="utf-8") as handle:
            writer = csv.DictWriter(handle, fieldnames=fields)
            writer.writeheader()
            for rec in records:
                writer.writerow({k: ("" if v is None else v) for k, v in rec.items()})
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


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


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
