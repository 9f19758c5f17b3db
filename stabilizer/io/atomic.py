"""Atomic file output: write to a temporary file beside the target, then rename.

A reader (or a rerun after ``kill -9``) sees either the old file or the complete new one,
never a partial file.
"""

from __future__ import annotations

import os
import tempfile

__all__ = ["atomic_write", "atomic_write_text"]


def atomic_write(path, write, *, fsync: bool = False) -> None:
    """Call ``write(temporary path)``, then rename the temporary onto ``path``.

    ``fsync`` flushes the data to disk before the rename (for checkpoints that must survive
    a crash of the machine, not only of the process).
    """
    path = os.fspath(path)
    directory = os.path.dirname(os.path.abspath(path))
    base = os.path.basename(path)
    # keep the extension last: some writers (pandas, matplotlib) pick the format from it
    fd, tmp = tempfile.mkstemp(prefix=f".{base}.part-", suffix=os.path.splitext(base)[1], dir=directory)
    os.close(fd)
    try:
        write(tmp)
        if fsync:
            with open(tmp, "rb+") as handle:
                os.fsync(handle.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes the file private; outputs follow the umask
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_text(path, text: str, *, fsync: bool = False) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    def write(tmp):
        with open(tmp, "w", encoding="utf-8", newline="") as handle:
            handle.write(text)

    atomic_write(path, write, fsync=fsync)
