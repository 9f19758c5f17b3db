"""User-facing input errors: every problem names where it is, the value, and what is valid."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

__all__ = ["Problem", "InputError", "OptionError", "SpecError"]


@dataclass(frozen=True)
class Problem:
    """One problem found in user input.

    Attributes
    ----------
    message : str
        What is wrong and what would be valid.
    file, sheet : str, optional
    row : int, optional
        The row as the spreadsheet numbers it (the header is row 1).
    column : str, optional
        The column header as written in the file (or a field name).
    value : object, optional
        The offending value as read.
    option : str, optional
        A command-line option, for problems with options.
    item : str, optional
        For JSON/YAML records: which entry (``entry 3``).
    cell : str, optional
        For workbooks: the cell reference (``C5``).
    """

    message: str
    file: str | None = None
    sheet: str | None = None
    row: int | None = None
    column: str | None = None
    value: object = dataclasses.field(default=None)
    option: str | None = None
    item: str | None = None
    cell: str | None = None

    def where(self) -> str:
        parts = []
        if self.file is not None:
            parts.append(str(self.file))
        if self.sheet is not None:
            parts.append(f"sheet {self.sheet!r}")
        if self.item is not None:
            parts.append(self.item)
        if self.row is not None:
            parts.append(f"row {self.row}")
        if self.column is not None:
            parts.append(f"column {self.column!r}")
        if self.cell is not None:
            parts.append(f"cell {self.cell}")
        if self.option is not None:
            parts.append(f"option {self.option}")
        return ", ".join(parts)

    def __str__(self) -> str:
        where = self.where()
        value = "" if self.value is None else f"value {self.value!r}: "
        return f"{where}: {value}{self.message}" if where else f"{value}{self.message}"

    def at(self, **where) -> "Problem":
        """A copy with location fields set (``file=``, ``row=``, ``column=`` ...)."""
        return dataclasses.replace(self, **where)


class InputError(ValueError):
    """Bad user input; carries every problem found, each printable on one line."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class OptionError(ValueError):
    """A choice given to a pipeline that is not valid; the message names the option (as the
    command line spells it), the value and what would be valid."""


class SpecError(OptionError):
    """An invalid design spec (:class:`~stabilizer.pipelines.spec.DesignSpec`) or a setting of one that
    cannot apply: the message names the spec's field (``DesignSpec.starts``), or the command-line option
    that sets it (``option --vary``) where the setting came from one, the value and what would be valid;
    ``field`` is the spec's field either way. A ``ValueError`` (and an :class:`OptionError`, so the
    command line answers it as bad input, exit 2)."""

    def __init__(self, message: str, *, field: str | None = None):
        super().__init__(message)
        self.field = field
