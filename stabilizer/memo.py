"""Each piece of work done once: a memo of pure computations within one scope.

A design asks for the same certificate or tuning from several places: the tuner certifies its
optimum, the physical design and the detuning table certify the same parameters, and the sea-state
assessment tunes the same row for regular waves that the design has just tuned. The functions marked
:func:`once` are pure (frozen parameters in, an immutable result out), so inside a :func:`scope` each
distinct call is computed once and its result shared; outside any scope they are plain calls.

A scope is the unit of sharing and of memory: the report pipeline opens one per vessel row (the
row's design, its report figures and its sea-state assessment), so memory stays flat in the number
of rows. :func:`stats` counts the computations and the reuses of the innermost scope, for the tests
that check that a design does each piece of work once.

Standard library only; no module of the package is imported (every layer may use it).
"""

from __future__ import annotations

import contextlib
import contextvars
import functools
import inspect
from collections import Counter

__all__ = ["once", "scope", "stats"]


class _Memo:
    def __init__(self):
        self.results: dict = {}
        self.keep: list = []  # the unhashable arguments keyed by id, kept alive so that no id is reused
        self.computed: Counter = Counter()
        self.reused: Counter = Counter()


_MISSING = object()
_CURRENT: contextvars.ContextVar = contextvars.ContextVar("stabilizer_memo", default=None)


@contextlib.contextmanager
def scope():
    """Share the results of :func:`once` functions inside the block (a nested scope starts empty and
    the outer one is back after it)."""
    token = _CURRENT.set(_Memo())
    try:
        yield
    finally:
        _CURRENT.reset(token)


def stats() -> dict:
    """``{"computed": Counter, "reused": Counter}`` by function name in the innermost scope (empty
    outside one)."""
    memo = _CURRENT.get()
    if memo is None:
        return {"computed": Counter(), "reused": Counter()}
    return {"computed": Counter(memo.computed), "reused": Counter(memo.reused)}


def _key_part(value, keep):
    try:
        hash(value)
    except TypeError:
        keep.append(value)
        return ("id", type(value).__qualname__, id(value))
    return value


def once(fn):
    """Mark a pure function: inside a :func:`scope`, a call with arguments equal to an earlier one's
    (by value where they are hashable, by identity where they are not) returns the earlier result."""
    signature = inspect.signature(fn)
    name = fn.__qualname__
    ident = (fn.__module__, fn.__qualname__, id(fn))  # two functions never share results

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        memo = _CURRENT.get()
        if memo is None:
            return wrapper.uncached(*args, **kwargs)
        bound = signature.bind(*args, **kwargs)
        bound.apply_defaults()
        keep = []
        key = (ident, tuple((k, _key_part(v, keep)) for k, v in bound.arguments.items()))
        try:
            found = memo.results.get(key, _MISSING)
        except TypeError:  # an argument whose hash works but whose comparison fails: no sharing
            return wrapper.uncached(*args, **kwargs)
        if found is not _MISSING:
            memo.reused[name] += 1
            return found
        result = wrapper.uncached(*args, **kwargs)  # outside any handler: its errors are its own
        memo.results[key] = result
        memo.keep.extend(keep)
        memo.computed[name] += 1
        return result

    #: the computation itself (what a scope calls once per distinct call; tests count its calls)
    wrapper.uncached = fn
    return wrapper
