"""Every public name of ``import stabilizer`` has a numpydoc docstring (as python-control checks in
its docstrings_test): a summary line, and for a function every parameter under "Parameters"."""

import inspect
import re

import pytest

import stabilizer

PUBLIC = [name for name in stabilizer.__all__ if name != "__version__"]


def documented_parameters(doc: str) -> set[str]:
    """Names listed in the docstring's Parameters section (``name : type`` or ``a, b :``)."""
    section = re.search(r"Parameters\n\s*-+\n(.*?)(\n\s*\n\s*[A-Z][a-z]+\n\s*-+\n|\Z)", doc, re.S)
    if section is None:
        return set()
    names = set()
    for line in section.group(1).splitlines():
        match = re.match(r"^\s{0,8}([A-Za-z_*][\w, *]*?)\s*:", line)
        if match:
            names |= {n.strip().lstrip("*") for n in match.group(1).split(",")}
    return names


@pytest.mark.parametrize("name", PUBLIC)
def test_public_name_has_a_docstring(name):
    obj = getattr(stabilizer, name)
    target = obj if inspect.isclass(obj) or inspect.isfunction(obj) else type(obj)
    doc = inspect.getdoc(target)
    assert doc and doc.split("\n")[0].strip(), f"{name} has no docstring"
    if inspect.isfunction(obj):
        wanted = {p for p in inspect.signature(obj).parameters if p not in ("self", "args", "kwargs")}
        missing = wanted - documented_parameters(doc)
        assert not missing, f"{name}: parameters not documented: {sorted(missing)}"


def test_every_public_name_resolves_and_is_listed():
    assert sorted(dir(stabilizer)) == sorted(stabilizer.__all__)
    for name in PUBLIC:
        assert getattr(stabilizer, name) is not None
