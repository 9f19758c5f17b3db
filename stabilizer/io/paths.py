"""Output paths named on the command line, checked before any work is done.

Each check returns the path to write to, or raises :class:`~stabilizer.errors.OptionError` with a
message that names the option, the path and what would be valid.
"""

from __future__ import annotations

import os

from ..errors import OptionError

__all__ = ["output_file", "output_stem", "output_directory"]


def _parent_ok(parent: str, option: str, create: bool) -> None:
    if not os.path.isdir(parent):
        if create:
            os.makedirs(parent, exist_ok=True)
        else:
            raise OptionError(f"option {option}: directory {parent!r} does not exist")
    if not os.access(parent, os.W_OK):
        raise OptionError(f"option {option}: directory {parent!r} is not writable")


def output_file(path: str, option: str) -> str:
    """A file to write (``--csv``): not a directory, in a writable directory that exists."""
    if os.path.isdir(path):
        raise OptionError(f"option {option}: {path!r} is a directory; give a file name")
    _parent_ok(os.path.dirname(os.path.abspath(path)), option, create=False)
    return path


def output_stem(out: str | None, default: str, option: str = "--out") -> str:
    """The path without extension of a report set (``--out``; ``.html`` is dropped). The default
    place (``reports/``) is created on first use."""
    stem = out if out is not None else default
    stem = stem[:-5] if stem.endswith(".html") else stem
    if os.path.isdir(stem):
        raise OptionError(f"option {option}: {stem!r} is a directory; give a path without extension, e.g. reports/ship")
    parent = os.path.dirname(os.path.abspath(stem))
    _parent_ok(parent, option, create=out is None and os.path.basename(parent) == "reports")
    return stem


def output_directory(path: str, option: str = "--out") -> str:
    """A directory to write into (created if missing, in a parent that exists)."""
    if os.path.exists(path) and not os.path.isdir(path):
        raise OptionError(f"option {option}: {path!r} exists and is not a directory")
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise OptionError(f"option {option}: directory {parent!r} does not exist")
    return path
