"""The benchmark scripts run (small sizes) and their routes agree; no timing asserted."""

import importlib.util
from pathlib import Path

BENCH = Path(__file__).resolve().parents[2] / "benchmarks"


def load(name):
    spec = importlib.util.spec_from_file_location(name, BENCH / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_harmonic_balance_benchmark_routes_agree(capsys):
    figures = load("bench_harmonic_balance").main(n=3000, repeat=1)
    assert figures["max_dR"] < 1e-10 and figures["flag_agree"] == 1.0
    assert "ratios (same run)" in capsys.readouterr().out


def test_tuning_benchmark_runs_and_ours_is_certified_no_worse(capsys):
    figures = load("bench_tuning").main(repeats=1, cold_repeats=1)
    assert figures["status"] == "optimal" and figures["cold_tune"] > 0 and figures["cold_curve"] > 0
    assert figures["certified_ours"] <= figures["certified_baseline"] * (1 + 1e-9)
    out = capsys.readouterr().out
    assert "baseline / ours time" in out and "cold tune − cold curve" in out


def test_simulation_benchmark_runs(capsys):
    figures = load("bench_simulation").main(subset=1)
    for name in ("I", "II"):
        assert figures[name]["err_ours"] < 1e-4 and figures[name]["err_up"] < 1e-4
    assert "ratio baseline / ours" in capsys.readouterr().out


def test_periodic_benchmark_runs(capsys):
    figures = load("bench_periodic").main(n=40)
    assert all(f["same"] and f["orbits"] == 40 for f in figures.values())


def test_design_benchmark_runs(capsys):
    figures = load("bench_design").main()
    assert figures["failures"] == []
    assert "goal ≤ 30 s" in capsys.readouterr().out


def test_study_benchmark_runs(capsys):
    figures = load("bench_study").main(rows=12)
    assert figures["same"] and figures["counts"] == {"optimal": 12}
    assert "speed-up 1 → 2 workers" in capsys.readouterr().out


def test_irregular_benchmark_runs_and_routes_agree(capsys):
    figures = load("bench_irregular").main(heights=(4.0,), realisations=6, duration=2000.0)
    for row in figures["rows"]:
        assert row["converged"] and abs(row["eq"] / row["mc"] - 1) < 0.05
    assert "median ratio Monte Carlo / equivalent linearisation" in capsys.readouterr().out


def test_ship_benchmark_runs(capsys):
    figures = load("bench_ship").main(repeats=1)
    assert all(f["status"] == "optimal" for f in figures["figures"].values())
    assert "ratios ship model / System I" in capsys.readouterr().out


def test_tank_benchmark_runs(capsys):
    figures = load("bench_tanks").main(repeats=1)
    assert figures["ratio"] > 0 and figures["chart"] > 0
    assert "ratio tank / point absorber of the same row" in capsys.readouterr().out
