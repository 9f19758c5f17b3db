"""User-facing input errors: every problem names where it is, the value, and what is valid."""

from __future__ import annotations

import contextlib
import contextvars
import dataclasses
import re
from dataclasses import dataclass

__all__ = ["Problem", "InputError", "OptionError", "SpecError", "setting", "spelling", "spelt", "current_spelling",
           "readable", "shown_path"]


def shown_path(path) -> str:
    """A path for a message: every control character (a newline, a tab, an escape) shown as its escape, so
    that a file name cannot forge a line of output or move the terminal's cursor."""
    text = str(path)
    if not any(c < " " or "\x7f" <= c <= "\x9f" for c in text):
        return text
    named = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}  # as the terminal's own escaping shows the others: \u001b
    return "".join(named.get(c, f"\\u{ord(c):04x}") if c < " " or "\x7f" <= c <= "\x9f" else c for c in text)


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
        if self.file is not None:  # a path as the user can read it back: control characters (a newline) escaped
            parts.append(shown_path(self.file))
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
        if self.option is not None:  # an option, or a setting (errors.setting) spelt as this context reads it
            marker = _MARKER.fullmatch(self.option)
            parts.append(_spellers("DesignSpec")[1](marker.group(1)) if marker else f"option {self.option}")
        return ", ".join(parts)

    def __str__(self) -> str:
        where = self.where()
        value = "" if self.value is None else f"value {self.value!r}: "
        message = spelt(self.message)
        return f"{where}: {value}{message}" if where else f"{value}{message}"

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


#: how settings are spelt in this context (inside a :class:`SpecError`, a :class:`Problem`'s option, a
#: pipeline's warning): None, the API's (``owner.field``), or the "module:function" of the command line's
#: spelling, ``function(owner) -> (spell, head)`` with ``spell(name, value, api)`` and ``head(name)``
_SPELLING: contextvars.ContextVar = contextvars.ContextVar("stabilizer_spelling", default=None)

#: a setting named in a message: ⟦name⟧, ⟦name|value⟧ or ⟦name|value|the API's words⟧
_MARKER = re.compile("\u27e6(\\w+)(?:\\|([^|\u27e7]*))?(?:\\|([^\u27e7]*))?\u27e7")


@contextlib.contextmanager
def spelling(where: str | None):
    """Inside the block, settings are spelt by the function ``where`` ("module:function", imported on
    first use: the command line passes ``"stabilizer.options:spell"``, its options). Per context, not per
    process: a library user's errors keep the API's names. ``current_spelling()`` gives it to pass on to
    worker processes."""
    token = _SPELLING.set(where)
    try:
        yield
    finally:
        _SPELLING.reset(token)


def current_spelling() -> str | None:
    """The spelling of this context (None: the API's), to set in a worker process."""
    return _SPELLING.get()


def setting(name: str, value: str | None = None, api: str | None = None) -> str:
    """A setting named inside a message, spelt where the message is read (:func:`spelt`): the command
    line's option (with ``value``, ``--model paper``), or the API's words (``api``, default
    ``owner.name``, with ``=value``)."""
    if value is None and api is None:
        return f"\u27e6{name}\u27e7"
    return f"\u27e6{name}|{value or ''}|{api or ''}\u27e7" if api is not None else f"\u27e6{name}|{value}\u27e7"


def _api_spelling(owner: str):
    def spell(name, value=None, api=None):
        if api:
            return api
        return f"{owner}.{name}" + (f"={value!r}" if value else "")

    return spell, lambda name: f"{owner}.{name}"


def _spellers(owner: str):
    where = _SPELLING.get()
    if where is None:
        return _api_spelling(owner)
    import importlib

    module, function = where.split(":")
    return getattr(importlib.import_module(module), function)(owner)


def spelt(text: str, owner: str = "DesignSpec") -> str:
    """``text`` with every setting marker (:func:`setting`) spelt as this context reads them."""
    if "\u27e6" not in text:
        return text
    spell, _ = _spellers(owner)
    return _MARKER.sub(lambda m: spell(m.group(1), m.group(2) or None, m.group(3) or None), text)


class SpecError(OptionError):
    """A setting of a pipeline that is not valid or cannot apply (a field of
    :class:`~stabilizer.pipelines.spec.DesignSpec`, of a study's settings, or an argument), in the
    pipeline's own terms: the setting ``owner.field``, the value and what would be valid.

    ``reason`` names any other setting through :func:`setting` (a marker). The message (``str``) spells
    the settings as the context reads them (:func:`spelling`): as the Python API does (``DesignSpec.vary:
    … needs DesignSpec.roll_max_deg …``), or inside a command as its options (``option --vary: … needs
    --roll-max …``, :func:`stabilizer.options.spell`). ``where`` places it (a file's vessel row). A
    ``ValueError`` (and an :class:`OptionError`, so the command line answers it as bad input, exit 2).
    """

    def __init__(self, reason: str, *, field: str | None = None, owner: str = "DesignSpec", where: str = ""):
        self.reason, self.field, self.owner, self.where = reason, field, owner, where
        super().__init__(self.render(*_api_spelling(owner)))

    def __reduce__(self):  # across processes (a study's workers) with its field, owner and place
        return _spec_error, (self.reason, self.field, self.owner, self.where)

    def __str__(self) -> str:
        return self.render(*_spellers(self.owner))

    def within(self, where: str) -> "SpecError":
        """The same error found at ``where`` (a file's vessel row, say): ``where: field: reason``."""
        return SpecError(self.reason, field=self.field, owner=self.owner,
                         where=f"{where}: {self.where}" if self.where else where)

    def render(self, spell, head) -> str:
        """The message with each setting spelt ``spell(name, value, api)`` and the field at its head
        ``head(field)``."""
        text = _MARKER.sub(lambda m: spell(m.group(1), m.group(2) or None, m.group(3) or None), self.reason)
        if self.field is not None:
            text = f"{head(self.field)}: {text}"
        return f"{self.where}: {text}" if self.where else text


def _spec_error(reason, field, owner, where) -> SpecError:
    return SpecError(reason, field=field, owner=owner, where=where)


#: Python's refusal of a long integer, with advice meant for programmers
_INT_DIGITS = re.compile(r"Exceeds the limit \(\d+ digits\) for integer string conversion: value has (\d+) digits; "
                         r"use sys\.set_int_max_str_digits\(\) to increase the limit")
#: a run of this many characters without a space is an echoed value, shortened
_LONG_RUN = 400


def readable(message: str) -> str:
    """A message for a user: Python's own advice replaced by what it means (a number of too many digits),
    and any echoed value longer than :data:`_LONG_RUN` characters shortened, saying how long it was."""
    message = _INT_DIGITS.sub(lambda m: f"a number of {m.group(1)} digits", message)
    return re.sub(r"[^\s'\";,:()/]{%d,}" % (_LONG_RUN + 1),  # a path's parts, each shorter, stay whole
                  lambda m: f"{m.group(0)[:40]}… ({len(m.group(0))} characters)", message)
