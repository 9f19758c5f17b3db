"""The columns of a vessel file as the reader, the template writer and the report's vessel table use them.

Derived from the one declaration, :data:`stabilizer.vessel.schema.COLUMNS` (kind, whether required,
meaning, example, unit and validity); nothing here declares a column.
"""

from __future__ import annotations

from ..vessel.schema import COLUMNS, KINDS

__all__ = ["FIELDS", "EXAMPLES", "TEMPLATE_UNITS", "template_header"]

#: the columns, in template order: name -> (kind, required, description)
FIELDS = {c.name: (c.kind, c.required, c.meaning) for c in COLUMNS.values()}

#: an example value per field, for the template's explanation sheet (the paper's ship, Section 3.1)
EXAMPLES = {c.name: c.example for c in COLUMNS.values()}

#: default unit written in the template, per kind
TEMPLATE_UNITS = {kind: k.template for kind, k in KINDS.items()}


def template_header() -> list[str]:
    """The documented template's column headers, with their default units."""
    out = []
    for name, (kind, _, _) in FIELDS.items():
        out.append(name if kind == "text" else f"{name} [{TEMPLATE_UNITS[kind]}]")
    return out
