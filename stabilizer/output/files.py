"""Result files written by the command line: CSV tables of records, the validation set."""

from __future__ import annotations

import os

from ..io.atomic import atomic_write, output_target
from ..io.results import spreadsheet_text

__all__ = ["write_records_csv", "write_comparison"]


def write_records_csv(path: str, records: list[dict], default_fields=("eta", "branch", "R", "r", "w0", "stable")):
    """Write records as CSV via a temporary file and a rename: no partial output."""
    import csv

    fields = list(records[0]) if records else list(default_fields)

    def write(tmp):
        with open(tmp, "w", newline="", encoding="utf-8") as handle:
            writer = csv.DictWriter(handle, fieldnames=fields)
            writer.writeheader()
            for rec in records:
                writer.writerow({k: ("" if v is None else spreadsheet_text(v)) for k, v in rec.items()})

    atomic_write(path, write)


def write_comparison(comparison, out) -> list[str]:
    """The comparison table (CSV), summary (CSV) and plot (SVG, PNG) in directory ``out``,
    each written atomically; returns the paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    os.makedirs(out, exist_ok=True)
    for name in ("comparison.csv", "summary.csv", "comparison.svg", "comparison.png"):
        output_target(os.path.join(out, name))  # none is an input file: checked before any is written
    files = []
    for name, frame in (("comparison.csv", comparison.to_frame()), ("summary.csv", pd.DataFrame(comparison.summary()))):
        path = os.path.join(out, name)
        safe = frame.apply(lambda col: col.map(spreadsheet_text) if col.map(lambda v: isinstance(v, str)).any() else col)
        atomic_write(path, lambda tmp, f=safe: f.to_csv(tmp, index=False))
        files.append(path)
    axes = comparison.plot()
    fig = axes[0].figure
    fig.tight_layout()
    for ext in ("svg", "png"):
        path = os.path.join(out, f"comparison.{ext}")
        atomic_write(path, lambda tmp, e=ext: fig.savefig(tmp, format=e, dpi=110))
        files.append(path)
    plt.close(fig)
    return files
