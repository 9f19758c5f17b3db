"""The progress bar: rich's on a terminal, plain periodic lines in a log (issue 20: progress on rich)."""

from __future__ import annotations

import io

from stabilizer.output.progress import ProgressBar, TerminalSafe


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_terminal_bar_is_rich_and_the_label_cannot_inject_control_codes():
    raw = _Terminal()
    bar = ProgressBar("s\x1b[31m[b]x[/b]", stream=TerminalSafe(raw, keep="\n\t\r"))
    for i in range(1, 6):
        bar.last = -1e9  # draw every call
        bar(i, 5, reused=1)
    out = raw.getvalue()
    assert "5/5" in out and "(1 resumed)" in out
    assert "\x1b[31m" not in out and "s\\u001b[31m" in out  # the label's escape is shown, not obeyed
    assert "[b]x[/b]" in out  # no markup interpreted
    assert out.endswith("\n\x1b[?25h") or out.endswith("\n")  # the line is ended and the cursor restored


def test_log_lines_are_plain_and_periodic():
    log = io.StringIO()
    bar = ProgressBar("stabilizer study:", stream=log)
    for i in range(1, 101):
        bar(i, 100)
    lines = log.getvalue().splitlines()
    assert len(lines) <= 2 and lines[-1].startswith("stabilizer study: [") and "100/100" in lines[-1]
    assert "\x1b" not in log.getvalue()


def test_an_interrupted_terminal_bar_is_closed():
    raw = _Terminal()
    bar = ProgressBar("work", stream=raw)
    bar(1, 10)
    bar.close()
    assert raw.getvalue().endswith("\n\x1b[?25h") or raw.getvalue().endswith("\n")


def test_a_reused_bar_times_each_cycle_from_the_last_ones_end():
    """The same bar serves each row's multi-start: its second cycle starts its clock where the first
    ended, so the first line of a cycle shows no absurd rate."""
    log = io.StringIO()
    bar = ProgressBar("starts", stream=log)
    bar(4, 4)
    bar.last = -1e9
    bar(1, 4)
    line = log.getvalue().splitlines()[-1]
    rate = float(line.split("  ")[1].split("/s")[0])
    assert rate < 1e5 and "1/4" in line
