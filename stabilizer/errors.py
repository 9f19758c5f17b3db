"""User-facing input errors: every problem names where it is, the value, and what is valid."""

from __future__ import annotations

import contextlib
import contextvars
import dataclasses
from dataclasses import dataclass

__all__ = ["Problem", "InputError", "OptionError", "SpecError", "setting", "spelling"]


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


#: how a :class:`SpecError` spells settings in this context: None (the API's ``owner.field``) or the
#: "module:function" of a spelling, ``function(owner) -> (spell, head)`` (the command line's options)
_SPELLING: contextvars.ContextVar = contextvars.ContextVar("stabilizer_spelling", default=None)


@contextlib.contextmanager
def spelling(where: str):
    """Inside the block, every :class:`SpecError` spells its settings by the function ``where``
    ("module:function", imported on first use; the command line: its options). Per context, not
    per process: a library user's errors keep the API's names."""
    token = _SPELLING.set(where)
    try:
        yield
    finally:
        _SPELLING.reset(token)


def setting(name: str) -> str:
    """Another setting named inside a :class:`SpecError`'s reason (spelt by the rendering: the API's
    ``DesignSpec.name`` or the command line's option)."""
    return f"\u27e6{name}\u27e7"


class SpecError(OptionError):
    """A setting of a pipeline that is not valid or cannot apply (a field of
    :class:`~stabilizer.pipelines.spec.DesignSpec`, of a study's settings, or an argument), in the
    pipeline's own terms: the setting ``owner.field``, the value and what would be valid.

    ``reason`` names any other setting through :func:`setting` (a marker the rendering replaces). The message (``str``) spells every setting as the
    Python API does (``DesignSpec.vary: … needs DesignSpec.roll_max_deg …``); the command line spells
    them as its options (:func:`stabilizer.options.error_text`: ``option --vary: … needs --roll-max …``)
    through :meth:`render`. A ``ValueError`` (and an :class:`OptionError`, so the command line answers
    it as bad input, exit 2).
    """

    def __init__(self, reason: str, *, field: str | None = None, owner: str = "DesignSpec"):
        self.reason, self.field, self.owner = reason, field, owner
        super().__init__(self.render(self._api))

    def __reduce__(self):  # across processes (a study's workers) with its field and owner
        return _spec_error, (self.reason, self.field, self.owner)

    def _api(self, name: str) -> str:
        return f"{self.owner}.{name}"

    def __str__(self) -> str:
        where = _SPELLING.get()
        if where is None:
            return self.render(self._api)
        import importlib

        module, function = where.split(":")
        return self.render(*getattr(importlib.import_module(module), function)(self.owner))

    def within(self, where: str) -> "SpecError":
        """The same error found at ``where`` (a file's vessel row, say): ``where: field: reason``."""
        head = "" if self.field is None else setting(self.field) + ": "
        return SpecError(f"{where}: {head}{self.reason}", owner=self.owner)

    def render(self, spell, head=None) -> str:
        """The message with each setting spelt ``spell(name)`` (the field at its head ``head(field)``,
        default the same)."""
        import re

        text = re.sub("\u27e6(\\w+)\u27e7", lambda m: spell(m.group(1)), self.reason)
        if self.field is None:
            return text
        return f"{(head or spell)(self.field)}: {text}"


def _spec_error(reason, field, owner) -> SpecError:
    return SpecError(reason, field=field, owner=owner)
