"""Every data file of the package is declared as package data, so that a plain ``pip install .``
(not only the editable install the tests use) ships it: the report templates moved with the
architecture refactor and the declaration did not, which broke the README's first command."""

import fnmatch
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_every_data_file_of_the_package_is_package_data():
    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    missing = []
    for path in (ROOT / "stabilizer").rglob("*"):
        if not path.is_file() or path.suffix in (".py", ".pyc") or "__pycache__" in path.parts:
            continue
        package = path.parent
        while not (package / "__init__.py").exists():
            package = package.parent
        name = ".".join(package.relative_to(ROOT).parts)
        relative = path.relative_to(package).as_posix()
        if not any(fnmatch.fnmatch(relative, pattern) for pattern in declared.get(name, [])):
            missing.append(f"{name}: {relative}")
    assert not missing, f"not declared in [tool.setuptools.package-data]: {missing}"
    for name in declared:  # and every declaration names a package that exists
        assert (ROOT.joinpath(*name.split(".")) / "__init__.py").exists(), name
