"""The layering rules: physics imports no I/O, pandas, matplotlib or pint; the CLI's
--help imports no scientific library. Checked in fresh interpreters."""

import json
import subprocess
import sys

import pytest

HEAVY = ["pandas", "matplotlib", "pint", "scipy", "casadi", "cvxpy"]


def imported_after(code: str) -> set[str]:
    probe = code + "\nimport sys, json; print(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True, text=True).stdout
    return {name.split(".")[0] for name in json.loads(out.splitlines()[-1])}


@pytest.mark.parametrize("module", ["stabilizer.params", "stabilizer.systems", "stabilizer.cubic",
                                    "stabilizer.response", "stabilizer.vessel", "stabilizer.tuning",
                                    "stabilizer.nonlinear", "stabilizer.seaway", "stabilizer.irregular",
                                    "stabilizer.seastate"])
def test_physics_imports_no_io_libraries(module):
    loaded = imported_after(f"import {module}")
    assert not loaded & {"pandas", "matplotlib", "pint"}, loaded & set(HEAVY)


def test_cli_help_imports_nothing_heavy():
    loaded = imported_after("import stabilizer.cli as c\nc.build_parser()")
    assert not loaded & set(HEAVY + ["numpy"])


def test_lower_layers_never_import_upper_ones():
    """params ← systems ← response ← vessel ← io ← plotting/cli (by source inspection)."""
    import ast
    from pathlib import Path

    root = Path(__file__).resolve().parents[2] / "stabilizer"
    upper = {"tuning", "cli", "report"}
    forbidden = {
        "params.py": {"systems", "response", "vessel", "io", "plotting", "units"} | upper,
        "cubic.py": {"params", "systems", "response", "vessel", "io", "plotting", "units"} | upper,
        "classical.py": {"params", "systems", "response", "vessel", "io", "plotting", "units"} | upper,
        "systems": {"response", "vessel", "io", "plotting", "units"} | upper,
        "response.py": {"vessel", "io", "units"} | upper,
        "vessel.py": {"response", "io", "plotting", "units"} | upper,
        "io": {"plotting", "response"} | upper,
        "tuning": {"io", "cli", "units", "nonlinear"},
        "nonlinear": {"io", "cli", "units", "tuning", "vessel", "report"},
        "report": {"cli"},
        "seaway.py": {"systems", "response", "vessel", "io", "plotting", "units", "tuning", "nonlinear",
                      "irregular", "seastate", "params"} | upper,
        "irregular.py": {"vessel", "io", "plotting", "units", "nonlinear", "seastate"} | upper,
        "seastate.py": {"io", "plotting", "units", "cli", "report"},
        "study": {"cli", "report", "units"},  # plot() imports plotting lazily, as TuningResult does
        "progress.py": {"study", "tuning", "io"} | upper,
    }
    for name, banned in forbidden.items():
        files = [root / name] if name.endswith(".py") else sorted((root / name).glob("*.py"))
        for file in files:
            for node in ast.walk(ast.parse(file.read_text())):
                if isinstance(node, ast.ImportFrom) and node.level >= 1:
                    target = (node.module or "").split(".")[0]
                    assert target not in banned, f"{file.name} imports .{target}"
