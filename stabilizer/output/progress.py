"""A progress bar on stderr: count, rate and time left.

On a terminal the bar redraws in place; otherwise (a log file, CI) it prints a line at most
every :data:`LOG_INTERVAL` seconds and at the end, so logs stay short.
"""

from __future__ import annotations

import sys
import time

__all__ = ["ProgressBar", "reporter", "TerminalSafe", "terminal_safe"]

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

    def line(self, done: int, total: int, reused: int) -> str:
        elapsed = time.perf_counter() - self.start
        fresh = done - reused
        rate = fresh / elapsed if elapsed > 0 and fresh > 0 else 0.0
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
        end = done >= total
        if self.tty:
            if end or now - self.last >= 0.1:
                self.stream.write("\r" + self.line(done, total, reused) + ("\n" if end else ""))
                self.stream.flush()
                self.last = now
        elif end or now - self.last >= LOG_INTERVAL:
            self.stream.write(self.line(done, total, reused) + "\n")
            self.stream.flush()
            self.last = now
        self.finished = end

    def close(self) -> None:
        """End an unfinished bar's line (after an interruption)."""
        if self.tty and not self.finished and not self.quiet:
            self.stream.write("\n")
            self.stream.flush()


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

    def write(self, text: str) -> int:
        self._stream.write(terminal_safe(text, self._keep))
        return len(text)

    def __getattr__(self, name):
        return getattr(self._stream, name)
