"""Atomic file output: write to a temporary file beside the target, then rename.

A reader (or a rerun after ``kill -9``) sees either the old file or the complete new one,
never a partial file. A set of files (a report's HTML, PDF and JSON) is replaced all or
nothing (:func:`atomic_write_set`). Temporaries are named ``.NAME.part-PID-XXXXXXXX``; those a
killed process left behind (its PID no longer running, or, without a PID, older than an hour)
are removed the next time the same file is written (:func:`clean_stale`).

No output of a command replaces a file the same command has read as input (:func:`remember_input`,
called by the input reader): a moment table or a scatter diagram named inside a vessel file is
protected as much as the vessel file. The record belongs to one command, :func:`command_scope` (the
command line opens one per command; a Python user may open one around a read and a write), not to
the process: outside a scope nothing is recorded, so a library user who has read a file may later
write it. An output path that is a symbolic link is written through to the file it
names (the link stays), unless it leads into ``/proc``, ``/dev`` or ``/sys``.
"""

from __future__ import annotations

import contextlib
import contextvars
import os
import re
import tempfile
import time
from pathlib import Path

__all__ = ["atomic_write", "atomic_write_text", "atomic_write_set", "clean_stale", "remember_input", "output_target",
           "command_scope", "STALE_SECONDS"]

#: a temporary without a PID (an older version's) counts as stale after this many seconds
STALE_SECONDS = 3600.0


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process: running
        return True
    except OSError:
        return False
    return True


def clean_stale(directory, base: str) -> list[str]:
    """Remove the temporaries of ``base`` (a file name) in ``directory`` that a killed process left
    (see the module docstring); returns the names removed. Files of running processes, and
    anything that is not a regular file, are left alone."""
    directory = os.fspath(directory)
    ours = re.compile(rf"^\.{re.escape(base)}\.part-(?:(\d+)-)?[A-Za-z0-9_]{{8}}(\.[A-Za-z0-9]+)?$")
    legacy = re.compile(rf"^\.{re.escape(os.path.splitext(base)[0])}-[a-z0-9_]{{8}}\.(html|json|pdf)$")
    removed = []
    try:
        entries = list(os.scandir(directory))
    except OSError:
        return removed
    now = time.time()
    for entry in entries:
        match = ours.match(entry.name)
        if match is None and legacy.match(entry.name) is None:
            continue
        try:
            if not entry.is_file(follow_symlinks=False):
                continue
            pid = match.group(1) if match is not None else None
            if pid is not None:
                if int(pid) == os.getpid() or _alive(int(pid)):
                    continue
            elif now - entry.stat(follow_symlinks=False).st_mtime < STALE_SECONDS:
                continue
            os.unlink(entry.path)
            removed.append(entry.name)
        except OSError:
            continue
    return removed


#: (device, inode) → path of every file the current command has read as input (None: no command open)
_INPUTS: contextvars.ContextVar = contextvars.ContextVar("stabilizer_inputs", default=None)


@contextlib.contextmanager
def command_scope():
    """One command's record of the files it reads, which its outputs may not replace (module
    docstring). Scopes nest: an inner one starts empty and the outer one is back after it."""
    token = _INPUTS.set({})
    try:
        yield
    finally:
        _INPUTS.reset(token)
#: where a link may not lead an output
SYSTEM_DIRECTORIES = ("/proc", "/dev", "/sys")


def remember_input(info: os.stat_result, path) -> None:
    """Record a file read as input (its ``fstat``) in the open :func:`command_scope`, so that no output
    of that command replaces it (outside a scope: nothing is recorded)."""
    inputs = _INPUTS.get()
    if inputs is not None:
        inputs[(info.st_dev, info.st_ino)] = os.fspath(path)


def output_target(path) -> str:
    """The file an output ``path`` really writes: ``path``, or the file a symbolic link names.

    Raises
    ------
    OptionError
        If the path is a file this command read as input, or a link into ``/proc``, ``/dev`` or
        ``/sys`` (``/dev/stdout`` and the like: outputs are files, not streams).
    """
    from ..errors import OptionError

    path = os.fspath(path)
    target = path
    if os.path.islink(path):
        hop = os.path.abspath(path)
        for _ in range(40):  # every hop of the link chain (/dev/stdout → /proc/self/fd/1 → …)
            if any(hop == d or hop.startswith(d + os.sep) for d in SYSTEM_DIRECTORIES):
                raise OptionError(f"output {path!r} is a link through {hop!r}, a system path: outputs are written "
                                  "to regular files; give a file name")
            if not os.path.islink(hop):
                break
            hop = os.path.normpath(os.path.join(os.path.realpath(os.path.dirname(hop)), os.readlink(hop)))
        target = os.path.realpath(path)
        if any(target == d or target.startswith(d + os.sep) for d in SYSTEM_DIRECTORIES):
            raise OptionError(f"output {path!r} is a link to {target!r}, a system path: outputs are written to "
                              "regular files; give a file name")
    try:
        info = os.stat(target)
    except OSError:
        return target
    source = (_INPUTS.get() or {}).get((info.st_dev, info.st_ino))
    try:  # still that file (not a new one that got a deleted input's inode number)
        same = source is not None and os.path.samefile(source, target)
    except OSError:
        same = False
    if same:
        raise OptionError(f"output {path!r} is the input file {source!r} that this command read; writing it would "
                          "destroy the data: give another output name")
    return target


def _temporary(directory: str, base: str, suffix: str) -> str:
    fd, tmp = tempfile.mkstemp(prefix=f".{base}.part-{os.getpid()}-", suffix=suffix, dir=directory)
    os.close(fd)
    return tmp


def _publish_mode(path: str) -> None:
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(path, 0o666 & ~umask)  # mkstemp makes the file private; outputs follow the umask


def atomic_write(path, write, *, fsync: bool = False) -> None:
    """Call ``write(temporary path)``, then rename the temporary onto ``path``.

    ``fsync`` flushes the data to disk before the rename (for checkpoints that must survive
    a crash of the machine, not only of the process).
    """
    path = output_target(path)
    directory = os.path.dirname(os.path.abspath(path))
    base = os.path.basename(path)
    clean_stale(directory, base)
    # keep the extension last: some writers (pandas, matplotlib) pick the format from it
    tmp = _temporary(directory, base, os.path.splitext(base)[1])
    try:
        write(tmp)
        if fsync:
            with open(tmp, "rb+") as handle:
                os.fsync(handle.fileno())
        _publish_mode(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_text(path, text: str, *, fsync: bool = False) -> None:
    """Write ``text`` (UTF-8; a lone surrogate, from an undecodable file name, as its escape) to
    ``path`` atomically."""
    def write(tmp):
        with open(tmp, "w", encoding="utf-8", errors="backslashreplace", newline="") as handle:
            handle.write(text)

    atomic_write(path, write, fsync=fsync)


def _keep(directory: str, target: Path) -> str:
    """A second name for ``target``'s current content (a hard link, else a copy), for a rollback."""
    backup = _temporary(directory, target.name, ".old")
    try:
        os.unlink(backup)
        os.link(target, backup)
    except OSError:
        import shutil

        shutil.copy2(target, backup)
    return backup


def atomic_write_set(stem, outputs: dict) -> list[str]:
    """Write ``stem + suffix`` for every ``suffix: write(path)`` of ``outputs``, all or nothing.

    Every file is written to a temporary first; then each new file is renamed over its target
    (atomically), the old content kept under a second name. If any step fails, the targets already
    replaced get their old content back (or are removed if they are new), so the set is either
    entirely the old one or entirely the new one.

    Raises
    ------
    IsADirectoryError
        If a target is a directory (checked before anything is written).
    """
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    targets = {suffix: Path(output_target(stem.with_name(stem.name + suffix))) for suffix in outputs}
    if len({os.path.realpath(t) for t in targets.values()}) < len(targets):
        from ..errors import OptionError

        raise OptionError(f"two outputs of {stem} lead to one file (links): each output needs a file of its own")
    for target in targets.values():
        if target.is_dir():
            raise IsADirectoryError(f"{target} is a directory, so the report cannot be written there")
        clean_stale(str(target.parent), target.name)
    temps: dict = {}
    backups: dict = {}
    placed: list = []
    try:
        for suffix, write in outputs.items():
            temps[suffix] = _temporary(str(targets[suffix].parent), targets[suffix].name, suffix)
            write(Path(temps[suffix]))
            _publish_mode(temps[suffix])
        for suffix, tmp in temps.items():
            target = targets[suffix]
            if os.path.lexists(target):  # keep the old file's content beside it (the target stays in place)
                backups[suffix] = _keep(str(target.parent), target)
            os.replace(tmp, target)  # atomic: on failure the target is still the old file
            placed.append(suffix)
    except BaseException:
        for suffix in placed:  # undo: the old files back over the new ones (or the new ones out)
            try:
                if suffix in backups:
                    os.replace(backups.pop(suffix), targets[suffix])
                else:
                    os.unlink(targets[suffix])
            except OSError:
                pass
        for backup in backups.values():  # kept content of targets never replaced
            try:
                os.unlink(backup)
            except OSError:
                pass
        raise
    finally:
        for tmp in temps.values():
            if os.path.exists(tmp):
                os.unlink(tmp)
    for backup in backups.values():
        try:
            os.unlink(backup)
        except OSError:
            pass
    return [str(targets[suffix]) for suffix in outputs]
