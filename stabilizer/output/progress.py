"""A progress bar on stderr: count, rate and time left.

On a terminal the bar is rich's (``rich.progress``: it redraws in place, fits the terminal's width
and falls back to ASCII on a terminal that cannot show the bar's characters). Otherwise (a log file,
CI) it prints a plain line at most every :data:`LOG_INTERVAL` seconds and at the end. That path is
kept here because rich does worse at it: on a stream that is not a terminal it shows nothing until the
work ends, and a log of hour-long work needs a line every few seconds.
"""

from __future__ import annotations

import contextlib
import sys
import time

__all__ = ["ProgressBar", "reporter", "TerminalSafe", "terminal_safe", "close_all", "bars_closed"]

LOG_INTERVAL = 5.0


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class ProgressBar:
    """Call with (done, total, reused) as work finishes; ``reused`` items cost no time."""

    def __init__(self, label: str, stream=None, quiet: bool = False, width: int = 28):
        self.label, self.stream, self.quiet, self.width = label, stream or sys.stderr, quiet, width
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.start = time.perf_counter()
        self.last = -1e9
        self.finished = False
        self.ended = self.start
        self._rich = None  # (Progress, task) once drawn on a terminal

    def _rate(self, done: int, reused: int) -> float:
        elapsed = time.perf_counter() - self.start
        fresh = done - reused
        return fresh / elapsed if elapsed > 0 and fresh > 0 else 0.0

    def _draw(self, done: int, total: int, reused: int) -> None:
        """The terminal's bar, drawn by rich on the raw stream (its cursor codes must pass; the label,
        which can hold a vessel's name, is made terminal-safe here and rich's markup is off)."""
        if self._rich is None:
            from rich.console import Console
            from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn,
                                       TimeRemainingColumn)

            raw = getattr(self.stream, "raw_stream", self.stream)
            console = Console(file=raw, highlight=False, markup=False, emoji=False)
            progress = Progress(TextColumn("{task.description}", markup=False), BarColumn(bar_width=self.width),
                                MofNCompleteColumn(), TextColumn("{task.fields[rate]}", markup=False),
                                TextColumn("ETA"), TimeRemainingColumn(), TextColumn("elapsed"), TimeElapsedColumn(),
                                console=console, transient=False, auto_refresh=False,
                                redirect_stdout=False, redirect_stderr=False)  # our streams stay ours (--json)
            progress.start()
            _LIVE.add(self)
            self._rich = progress, progress.add_task(terminal_safe(self.label, keep=""), total=total,
                                                     completed=reused, rate="–/s")
        progress, task = self._rich
        rate = self._rate(done, reused)
        description = terminal_safe(self.label, keep="") + (f" ({reused} resumed)" if reused else "")
        progress.update(task, completed=done, total=total, rate=f"{rate:.1f}/s" if rate else "–/s",
                        description=description)
        progress.refresh()
        if done >= total:
            self._stop()

    def _stop(self) -> None:
        if self._rich is not None:
            self._rich[0].stop()
            self._rich = None  # a next cycle (the next row's multi-start) draws a new bar
        _LIVE.discard(self)

    def line(self, done: int, total: int, reused: int) -> str:
        """The plain line of a log (not a terminal)."""
        elapsed = time.perf_counter() - self.start
        rate = self._rate(done, reused)
        eta = (total - done) / rate if rate > 0 else None
        frac = done / total if total else 1.0
        filled = int(round(frac * self.width))
        bar = "#" * filled + "." * (self.width - filled)
        parts = [f"{self.label} [{bar}] {done}/{total}", f"{rate:.1f}/s" if rate else "–/s",
                 f"ETA {_clock(eta)}" if eta is not None else "ETA –", f"elapsed {_clock(elapsed)}"]
        if reused:
            parts.append(f"{reused} resumed")
        return "  ".join(parts)

    def __call__(self, done: int, total: int, reused: int = 0) -> None:
        if self.quiet:
            return
        now = time.perf_counter()
        if self.finished and done < total:  # a new cycle of the same bar: timed from the last one's end
            self.start, self.last, self.finished = self.ended, -1e9, False
        end = done >= total
        if self.tty:
            if end or now - self.last >= 0.1:
                self._draw(done, total, reused)
                self.last = now
        elif end or now - self.last >= LOG_INTERVAL:
            self.stream.write(self.line(done, total, reused) + "\n")
            self.stream.flush()
            self.last = now
        self.finished = end
        if end:
            self.ended = now

    def close(self) -> None:
        """End an unfinished bar (after an interruption): rich restores the cursor and ends the line."""
        self._stop()


#: the terminal bars being drawn (:func:`close_all` ends them, whatever stopped the work)
_LIVE: set = set()


def close_all() -> None:
    """End every bar still drawn (an error or an interruption mid-work must not leave the terminal's
    cursor hidden, nor its message on the bar's line)."""
    for bar in list(_LIVE):
        bar.close()


@contextlib.contextmanager
def bars_closed():
    """A block after which no bar is left drawn, however it ends (the command line runs each command in
    one, so an error's message comes after the bars are closed)."""
    try:
        yield
    finally:
        close_all()


def reporter(command: str, quiet: bool = False, always: bool = True):
    """A function printing ``stabilizer COMMAND: message (elapsed s)`` on stderr; silent when
    ``quiet``, and with ``always`` False unless stderr is a terminal (logs and pipes stay clean)."""
    start, show = time.perf_counter(), not quiet and (always or sys.stderr.isatty())

    def say(message):
        if show:
            print(f"stabilizer {command}: {message} ({time.perf_counter() - start:.1f} s)", file=sys.stderr)

    return say


def terminal_safe(text: str, keep: str = "\n\t") -> str:
    """``text`` with every control character (but ``keep``) and every invisible format character
    (bidirectional overrides, zero-width marks) written as a ``\\uXXXX`` escape: a vessel name
    cannot move the cursor, recolour or clear the terminal, or reorder what it shows. The escapes
    are JSON escapes, so JSON output stays valid and decodes to the same strings."""
    import unicodedata

    out = []
    for c in text:
        if c in keep or not (c < " " or "\x7f" <= c <= "\x9f" or unicodedata.category(c) in ("Cf", "Cs")):
            out.append(c)
        elif ord(c) > 0xFFFF:
            v = ord(c) - 0x10000
            out.append(f"\\u{0xD800 + (v >> 10):04x}\\u{0xDC00 + (v & 0x3FF):04x}")
        else:
            out.append(f"\\u{ord(c):04x}")
    return "".join(out)


class TerminalSafe:
    """A text stream that writes through :func:`terminal_safe` (the command line's stdout and
    stderr); everything else is the wrapped stream's."""

    def __init__(self, stream, keep: str = "\n\t"):
        self._stream, self._keep = stream, keep

    @property
    def raw_stream(self):
        """The wrapped stream, for a writer that makes its own text safe and must pass its own control
        codes (the terminal's progress bar)."""
        return self._stream

    def write(self, text: str) -> int:
        self._stream.write(terminal_safe(text, self._keep))
        return len(text)

    def __getattr__(self, name):
        return getattr(self._stream, name)
