"""Render a finished :class:`~.design.DesignReport` as HTML, PDF and JSON.

One Jinja2 template serves both outputs: the HTML is self-contained (CSS and SVG figures
inline, no network requests) and WeasyPrint turns the same HTML into the PDF. All files
of a report are written to temporaries first and renamed together at the end, so a
failure leaves no partial output behind.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from ...analysis.tuning import OBJECTIVES
from ...io.results import json_ready

__all__ = ["render_html", "write_report", "fmt", "render_pdf", "write_all", "render_paper", "write_paper"]

TEMPLATES = Path(__file__).with_name("templates")

def fmt(value, digits: int = 4) -> str:
    """A number to ``digits`` significant digits (the report's and the tests' one format)."""
    if value is None:
        return "–"
    try:
        x = float(value)
    except (TypeError, ValueError):
        return str(value)
    if not math.isfinite(x):
        return "–"
    if x == 0:
        return "0"
    text = f"{x:.{digits}g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        return f"{mantissa}×10^{int(exponent)}"
    return text


def _environment():
    import jinja2

    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATES)), autoescape=jinja2.select_autoescape(),
                             undefined=jinja2.StrictUndefined)
    env.globals["fmt"] = fmt
    return env


def _headless() -> None:
    """Reports are drawn off screen: the Agg backend."""
    import matplotlib

    matplotlib.use("Agg")


def _row_view(row):
    from ...io.columns import FIELDS
    from ...pipelines.report import VESSEL_FACTORS, VESSEL_UNITS
    from ..plotting import figure_to_svg, plot_design_curves, plot_gm_tradeoff, plot_qk_map

    fields = row.mapping.row.fields()
    vessel_rows = []
    for name, (kind, _, description) in FIELDS.items():
        value = fields[name]
        if value is None or value == "":
            continue
        if kind == "text":
            vessel_rows.append((name, value, ""))
        else:
            vessel_rows.append((f"{name}: {description}", fmt(value * VESSEL_FACTORS.get(name, 1.0), 5),
                                VESSEL_UNITS.get(name, "")))
    params = row.result.params if row.result is not None else None
    view = SimpleNamespace(
        name=row.name, mapping=row.mapping, result=row.result, ok=row.ok, failure=row.failure,
        physical=SimpleNamespace(**{**row.physical, "reference": SimpleNamespace(**row.physical["reference"])})
        if row.physical else None,
        detuning=[SimpleNamespace(**d) for d in row.detuning], nonlinear_note=row.nonlinear_note,
        seastate=row.seastate,
        linear=row.mapping.model.linear, vessel_rows=vessel_rows,
        mu_bar=params.derived().get("mu_bar") if params else row.mapping.mu,
        q2=params.derived().get("q2") if params else None,
        curves_svg=figure_to_svg(plot_design_curves(row)) if row.curves else "",
        map_svg=figure_to_svg(plot_qk_map(row)) if row.qk_map else "",
        warnings=row.warnings, model=row.mapping.model,
        comparison=_comparison_view(row.comparison) if row.comparison else None,
        tradeoff_svg=figure_to_svg(plot_gm_tradeoff(row)) if row.tradeoff else "",
    )
    return view


def _comparison_view(c: dict):
    """The ship/paper comparison's three designs as attribute views, and the ratio."""
    return SimpleNamespace(ship=SimpleNamespace(**c["ship"]), paper=SimpleNamespace(**c["paper"]),
                           installed=SimpleNamespace(**c["paper_on_ship"]), roll_ratio=c["roll_ratio"])


def _objective_text(name: str) -> str:
    objective = OBJECTIVES.get(name)
    return objective.text if objective is not None else name


def render_html(report) -> str:
    """The report as one self-contained HTML document."""
    _headless()
    env = _environment()
    template = env.get_template("design.html.j2")
    vary = ", ".join({"Q": "Q", "kappa": "κ", "alpha": "α", "mu": "mass"}[v] for v in report.vary)
    band = (f"η = {report.band[0]:g}" if report.band[0] == report.band[1]
            else f"η {report.band[0]:g}–{report.band[1]:g}")
    return template.render(
        report=report, title=report.title, rows=[_row_view(r) for r in report.rows],
        css=(TEMPLATES / "style.css").read_text(encoding="utf-8"),
        objective_text=f"{_objective_text(report.objective)} ({band})", vary_text=vary,
    )


def render_pdf(html: str, target) -> None:
    """HTML → PDF with WeasyPrint (needs Debian's pango and harfbuzz libraries)."""
    import logging

    from weasyprint import HTML

    logging.getLogger("weasyprint").setLevel(logging.ERROR)
    logging.getLogger("fontTools").setLevel(logging.ERROR)
    HTML(string=html, base_url=str(TEMPLATES)).write_pdf(str(target))


def _json_default(obj):
    if isinstance(obj, (np.floating, np.integer)):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, (set, tuple)):
        return list(obj)
    if isinstance(obj, Path):
        return str(obj)
    return str(obj)


def write_all(stem, outputs: dict) -> list[str]:
    """Write ``stem + suffix`` for every ``suffix: write(path)`` in ``outputs``, atomically
    as a set: all to temporaries first, then renamed; on any error none is left behind."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    temps = {}
    try:
        for suffix, write in outputs.items():
            fd, tmp = tempfile.mkstemp(prefix=f".{stem.name}-", suffix=suffix, dir=stem.parent)
            os.close(fd)
            temps[suffix] = Path(tmp)
            write(temps[suffix])
        umask = os.umask(0)
        os.umask(umask)
        written = []
        for suffix, tmp in temps.items():
            os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes files private; outputs follow the umask
            target = stem.with_name(stem.name + suffix)
            os.replace(tmp, target)
            written.append(str(target))
        return written
    finally:
        for tmp in temps.values():
            if tmp.exists():
                tmp.unlink()


def _json_writer(data):
    text = json.dumps(json_ready(data), indent=1, ensure_ascii=False, default=_json_default, allow_nan=False)
    return lambda p: p.write_text(text, encoding="utf-8")


def write_report(report, stem, *, pdf: bool = True) -> list[str]:
    """Write ``stem.html``, ``stem.pdf`` and ``stem.json`` for a design report, atomically."""
    html = render_html(report)
    outputs = {".html": lambda p: p.write_text(html, encoding="utf-8"), ".json": _json_writer(report.to_dict())}
    if pdf:
        outputs[".pdf"] = lambda p: render_pdf(html, p)
    return write_all(stem, outputs)


def render_paper(figures, version: str, created: str) -> str:
    """The paper's recomputed Figures 3–12 as one self-contained HTML page."""
    _headless()
    from ..plotting import figure_to_svg, plot_paper_figure

    template = _environment().get_template("paper.html.j2")
    views = [SimpleNamespace(number=f.number, caption=f.caption, note=f.note,
                             svg=figure_to_svg(plot_paper_figure(f))) for f in figures]
    return template.render(figures=views, version=version, created=created,
                           css=(TEMPLATES / "style.css").read_text(encoding="utf-8"))


def write_paper(figures, stem, version: str | None = None, created: str | None = None) -> list[str]:
    """Write ``stem.html`` (all ten figures) and ``stem.json`` (their notes and numbers); the
    version and time default to this tool's and now."""
    import datetime as dt

    from ... import __version__

    version = version or __version__
    created = created or dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    html = render_paper(figures, version, created)
    data = {"version": version, "created": created, "figures": [f.to_dict() for f in figures]}
    return write_all(stem, {".html": lambda p: p.write_text(html, encoding="utf-8"), ".json": _json_writer(data)})
