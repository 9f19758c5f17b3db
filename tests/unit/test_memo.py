"""The memo of pure computations (:mod:`stabilizer.memo`): shared inside a scope, plain outside."""

from __future__ import annotations

from stabilizer import memo

CALLS = []


@memo.once
def _square(x, *, scale=1.0):
    CALLS.append((x, scale))
    return scale * x * x


def test_outside_a_scope_every_call_computes():
    CALLS.clear()
    assert _square(3) == 9 and _square(3) == 9
    assert len(CALLS) == 2


def test_inside_a_scope_equal_calls_compute_once_and_defaults_count_as_given():
    CALLS.clear()
    with memo.scope():
        assert _square(3) == 9
        assert _square(3, scale=1.0) == 9  # the same call, the default spelt out
        assert _square(x=3) == 9
        assert _square(4) == 16
        stats = memo.stats()
    assert CALLS == [(3, 1.0), (4, 1.0)]
    assert stats["computed"]["_square"] == 2 and stats["reused"]["_square"] == 2
    assert memo.stats()["computed"] == {}  # the scope is over


def test_unhashable_arguments_are_shared_by_identity_only():
    seen = []

    @memo.once
    def total(values):
        seen.append(1)
        return sum(values)

    a, b = [1, 2], [1, 2]
    with memo.scope():
        assert total(a) == 3 and total(a) == 3 and total(b) == 3
    assert len(seen) == 2  # a once, b (equal, but another object) once


def test_nested_scopes_start_empty():
    CALLS.clear()
    with memo.scope():
        _square(5)
        with memo.scope():
            _square(5)
        _square(5)
    assert len(CALLS) == 2
