"""The summary report of a finished fleet study: roll reduction against mass ratio.

Reads the study's finished results only (a :class:`~stabilizer.study.StudyResult`): a
table per objective (vessels × mass ratios, the certified peak-roll reduction against the
bare vessel) and a plot, as one self-contained HTML page, plus the same numbers as JSON.
"""

from __future__ import annotations

import datetime as _dt

from .render import TEMPLATES, _environment, _json_writer, text_writer, write_all

__all__ = ["summary_tables", "render_study", "write_study_summary", "write_study", "SUMMARY_COLUMNS"]

#: the vessels listed per objective in the summary page (a fleet of thousands is in its JSON and the table)
MAX_TABLE_ROWS = 500
#: the table columns the summary reads (a narrow frame: a large study's summary holds no full table)
SUMMARY_COLUMNS = ("row", "vessel", "mass_ratio", "objective", "status", "reduction_pct")


def summary_tables(frame, pivot: bool = True) -> list[dict]:
    """Per objective, the peak-roll reduction [%] of every vessel (None where a case did not
    end optimal).

    ``pivot``: one column per mass ratio (a study with mass-ratio variants) —
    ``{"objective", "mass_ratios", "rows": [{"vessel", "row", "reduction": [...]}], "median"}``;
    otherwise one line per vessel with its own μ — ``mass_ratios`` is None and each row has
    ``mass_ratio`` and a one-element ``reduction``.
    """
    out = []
    data = frame[frame["status"] != "invalid"].drop_duplicates(["row", "mass_ratio", "objective"])
    for objective in dict.fromkeys(data["objective"].dropna()):
        part = data[data["objective"] == objective]
        ratios = sorted(part["mass_ratio"].dropna().unique()) if pivot else [None]
        rows = []
        for (row, vessel), group in part.groupby(["row", "vessel"], sort=False):
            by_mu = {m: (r, s) for m, r, s in zip(group["mass_ratio"], group["reduction_pct"], group["status"])}
            if pivot:
                reduction = [float(by_mu[m][0]) if m in by_mu and by_mu[m][1] == "optimal" else None for m in ratios]
                rows.append({"vessel": vessel, "row": int(row), "reduction": reduction})
            else:
                (m, (r, st)), = by_mu.items()
                rows.append({"vessel": vessel, "row": int(row), "mass_ratio": float(m),
                             "reduction": [float(r) if st == "optimal" else None]})
        out.append({"objective": objective, "mass_ratios": [float(m) for m in ratios] if pivot else None,
                    "rows": rows, "median": [_median([r["reduction"][j] for r in rows]) for j in range(len(ratios))]})
    return out


def _median(values):
    """The median of the values that are not None (None when there are none)."""
    import statistics

    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def render_study(result, command: str = "", frame=None) -> str:
    """The study summary as one self-contained HTML page (inline SVG); ``frame``: the study's
    ``to_frame(SUMMARY_COLUMNS)``, if already made."""
    import matplotlib

    matplotlib.use("Agg")
    from ..plotting import figure_to_svg

    frame = result.to_frame(SUMMARY_COLUMNS) if frame is None else frame
    axes = result.plot(frame=frame)
    svg = figure_to_svg(axes[0].figure)
    template = _environment().get_template("study.html.j2")
    return template.render(result=result, tables=summary_tables(frame, _pivot(result)), svg=svg, command=command,
                           max_rows=MAX_TABLE_ROWS,
                           created=_dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                           version=_version(), css=(TEMPLATES / "style.css").read_text(encoding="utf-8"))


def _pivot(result) -> bool:
    return result.settings.mass_ratios is not None


def _version() -> str:
    from ... import __version__

    return __version__


def write_study_summary(result, stem, command: str = "") -> list[str]:
    """Write ``stem.html`` and ``stem.json`` (the summary tables and the run), atomically together."""
    frame = result.to_frame(SUMMARY_COLUMNS)  # the records read once for the page and its JSON
    html = render_study(result, command, frame)
    data = {**result.to_dict(), "tables": summary_tables(frame, _pivot(result))}
    return write_all(stem, {".html": text_writer(html), ".json": _json_writer(data)})


def write_study(result, directory, command: str = "") -> list[str]:
    """The study's tidy table (``results.csv``, ``results.xlsx``) and its summary report in
    ``directory``; returns the paths. The tables are written row by row from the records (read from
    the checkpoints), so a study of any size is written without holding its table."""
    import os

    from ...io.results import write_records
    from ...pipelines.study.compute import COLUMNS

    whole = ("case", "row", "iterations")
    files = [write_records(result.records, COLUMNS, os.path.join(directory, "results.csv"), integers=whole),
             write_records(result.records, COLUMNS, os.path.join(directory, "results.xlsx"), integers=whole)]
    return files + write_study_summary(result, os.path.join(directory, "summary"), command=command)
