"""Fleet studies: the plan, the results against direct tuning, the executors agree, resume."""

import json
import math

import pytest

from stabilizer.io import read_vessels
from stabilizer.pipelines.study import StudySettings, plan_study, run_case, run_study
from stabilizer.pipelines.study.cases import plan_cases
from stabilizer.pipelines.study.fleet import fleet_csv, synthetic_fleet
from stabilizer.pipelines.study.runner import checkpoint_path
from stabilizer.pipelines.design import physical_design, tune_vessel
from stabilizer.vessel import map_vessel
BOTH = "vessels/paper_vessels.csv"


@pytest.fixture(scope="module")
def fleet(tmp_path_factory):
    path = tmp_path_factory.mktemp("fleet") / "fleet.csv"
    path.write_text(fleet_csv(12, seed=3))
    return path


def test_plan_order_and_keys():
    vessels = read_vessels(BOTH)
    settings = StudySettings(objectives=("minimax", "rms"), mass_ratios=(0.005, 0.01),
                             sea_states=(("jonswap", 2.0, 8.63, 3.3), ("pm", 3.0, 10.0, 3.3)))
    cases = plan_cases(vessels, [2, 3], settings, "test")
    # per row and μ: one minimax case (judged in both sea states) and one rms case per sea state
    assert len(cases) == 2 * 2 * (1 + 2)
    assert [c.index for c in cases] == list(range(len(cases)))
    assert [(c.row, c.mass_ratio, c.objective, len(c.sea_states)) for c in cases[:3]] == [
        (2, 0.005, "minimax", 2), (2, 0.005, "rms", 1), (2, 0.005, "rms", 1)]
    assert cases[0].vessel.absorber_mass == pytest.approx(0.005 * vessels[0].displacement, rel=1e-15)
    keys = [c.key for c in cases]
    assert len(set(keys)) == len(keys)
    assert keys == [c.key for c in plan_cases(vessels, [2, 3], settings, "test")]  # stable
    changed = plan_cases([vessels[0].replace(roll_damping_ratio=0.06), vessels[1]], [2, 3], settings,
                         "test")
    assert [c.key for c in changed][:6] != keys[:6] and [c.key for c in changed][6:] == keys[6:]
    assert [c.key for c in plan_cases(vessels, [2, 3], settings, "other version")][0] != keys[0]


def test_a_case_equals_direct_tuning():
    """The study's record against calling the tuning and physical design directly."""
    (v,) = [x for x in read_vessels(BOTH) if x.system == "I"]
    (case,) = plan_cases([v], [2], StudySettings(), "test")
    (rec,) = run_case(case)
    m = map_vessel(v)
    r = tune_vessel(m)
    d = physical_design(m, r.params, (0.8, 1.2))
    assert rec["status"] == "optimal" == r.status
    assert (rec["Q"], rec["kappa"], rec["alpha"]) == (r.params.Q, r.params.kappa, r.params.alpha)
    assert rec["reduction_pct"] == d.reduction_bare and rec["T_a_s"] == d.T_a and rec["KG_B_m"] == d.KG_B
    assert rec["mass_ratio"] == pytest.approx(m.mu, rel=1e-15)


def test_sea_state_columns_two_routes():
    """σ in a sea state from the study against seastate.assess (bare and the same absorber)."""
    from stabilizer.pipelines.assess import assess
    from stabilizer.waves.spectra import Seaway
    (v,) = [x for x in read_vessels(BOTH) if x.system == "I"]
    (case,) = plan_cases([v], [2], StudySettings(sea_states=(("jonswap", 2.0, 8.63, 3.3),)), "test")
    (rec,) = run_case(case)
    a = assess(map_vessel(v), Seaway("jonswap", 2.0, 8.63))
    assert rec["sigma_bare_deg"] == pytest.approx(a.cases["bare"].sigma_roll_deg, rel=1e-9)
    assert rec["sigma_tuned_deg"] == pytest.approx(a.cases["minimax"].sigma_roll_deg, rel=1e-4)
    assert rec["pass_bare"] is False and rec["pass_tuned"] is True and rec["criterion_deg"] == 6.0


def test_skipped_cases_say_why():
    vessels = read_vessels(BOTH)
    cases = plan_cases(vessels, [2, 3], StudySettings(objectives=("rms", "h2")), "test")
    records = [rec for c in cases for rec in run_case(c)]
    by = {(r["vessel"][:3], r["objective"]): r for r in records}
    assert by[("U-t", "rms")]["status"] == "skipped" and "needs a sea state" in by[("U-t", "rms")]["message"]
    assert by[("TLP", "h2")]["status"] == "skipped" and "linear model" in by[("TLP", "h2")]["message"]
    assert by[("U-t", "h2")]["status"] == "optimal"


def test_in_process_and_process_pool_agree(fleet, tmp_path):
    settings = StudySettings(mass_ratios=(0.01, 0.03))
    one = run_study(fleet, tmp_path / "one", settings, workers=1)
    two = run_study(fleet, tmp_path / "two", settings, workers=2)
    assert one.to_frame().equals(two.to_frame())
    assert two.run["workers"] == 2 and two.run["computed"] == 24 and two.counts == {"optimal": 24}
    assert len(list((tmp_path / "two" / "cases").glob("*.json"))) == 24


def test_resume_reuses_checkpoints_and_recomputes_missing(fleet, tmp_path):
    settings = StudySettings(mass_ratios=(0.02,))
    first = run_study(fleet, tmp_path / "s", settings, workers=1)
    loaded, cases = plan_study(fleet, settings)
    checkpoint_path(tmp_path / "s", cases[3].key).unlink()  # as if the study had stopped before this case
    checkpoint_path(tmp_path / "s", cases[7].key).write_text("{truncated")  # never happens (atomic), but safe
    again = run_study(fleet, tmp_path / "s", settings, workers=1)
    assert again.run["reused"] == 10 and again.run["computed"] == 2
    assert again.to_frame().equals(first.to_frame())
    manifest = json.loads((tmp_path / "s" / "study.json").read_text())
    assert manifest["keys"] == [c.key for c in cases] and manifest["sha256"] == first.sha256


def test_dask_cluster_agrees(fleet, tmp_path):
    """The same study on a dask.distributed LocalCluster (127.0.0.1, no dashboard)."""
    distributed = pytest.importorskip("distributed", reason="dask.distributed is the optional 'cluster' extra")
    settings = StudySettings(mass_ratios=(0.015,))
    local = run_study(fleet, tmp_path / "local", settings, workers=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        remote = run_study(fleet, tmp_path / "dask", settings, scheduler=cluster.scheduler_address)
    assert remote.run["executor"].startswith("dask scheduler tcp://127.0.0.1:")
    assert remote.to_frame().equals(local.to_frame())


def test_invalid_rows_are_listed_in_the_table(tmp_path):
    text = fleet_csv(3, seed=1).splitlines()
    text[2] = text[2].replace(",I,", ",IV,")
    path = tmp_path / "f.csv"
    path.write_text("\n".join(text) + "\n")
    result = run_study(path, tmp_path / "s", StudySettings(), workers=1, skip_invalid=True)
    frame = result.to_frame()
    assert list(frame["status"]) == ["optimal", "optimal", "invalid"]
    bad = frame.iloc[2]
    assert bad["row"] == 3 and bad["vessel"] == "ship 0002" and "valid systems are I, II and tmd" in bad["message"]


def test_synthetic_fleet_is_plausible():
    """The benchmark fleet: Froude-scaled ships whose stated period and GM agree."""
    rows = synthetic_fleet(50, seed=7)
    for r in rows:
        gm = r["KM"] - r["KG"]
        implied = r["roll_inertia"] * (2 * math.pi / r["roll_period"]) ** 2 / (r["displacement"] * 9.80665)
        assert implied == pytest.approx(gm, rel=1e-12)
        assert 0.01 <= r["absorber_mass"] / r["displacement"] <= 0.04
    assert len({r["name"] for r in rows}) == 50


def test_tasks_hold_at_least_a_tenth_of_a_second(fleet, tmp_path):
    """Batching: every task but the study's last holds ≥ 0.1 s of work by the measured cost
    (System I cases take ~30 ms, so tasks hold several cases)."""
    from stabilizer.pipelines.study.runner import FLOOR_TASK_SECONDS, run_cases

    loaded, cases = plan_study(fleet, StudySettings(mass_ratios=(0.01, 0.02, 0.03, 0.04)))
    results, stats = run_cases(cases, tmp_path / "s", executor=None, workers=2)
    assert sum(stats.batch_sizes) == len(cases) == 48 and len(results) == 48
    per_case = stats.case_seconds / stats.computed
    assert all(n * per_case >= 0.5 * FLOOR_TASK_SECONDS for n in stats.batch_sizes[:-1]), stats.batch_sizes
    assert stats.tasks < len(cases) / 2


def test_the_records_stay_on_disk_and_the_table_is_streamed(fleet, tmp_path):
    """A study holds no case's records: they are read from the checkpoints as they are used (indexing,
    iteration, the tables), and the streamed tables equal the DataFrame route's (pandas' CSV byte for
    byte, the XLSX cell for cell). A checkpoint changed after the run is an error, not a silent hole."""
    import openpyxl

    from stabilizer.io.results import write_records, write_table
    from stabilizer.pipelines.study import StudyRecords
    from stabilizer.pipelines.study.compute import COLUMNS

    settings = StudySettings(mass_ratios=(0.01, 0.03), sea_states=(("jonswap", 2.0, 8.0, 3.3),))
    result = run_study(fleet, tmp_path / "s", settings, workers=1)
    records = result.records
    assert isinstance(records, StudyRecords) and set(vars(records)) == {"directory", "keys", "invalid", "_ends"}
    assert len(records) == 24 and records[0]["case"] == 0 and records[-1]["case"] == 23
    assert [r["case"] for r in records[5:8]] == [5, 6, 7] and list(records)[9] == records[9]
    assert result.counts == {"optimal": 24} and result.failures == []
    frame = result.to_frame()
    for suffix in ("csv", "xlsx"):
        write_table(frame, tmp_path / f"frame.{suffix}")
        write_records(records, COLUMNS, tmp_path / f"stream.{suffix}", integers=("case", "row", "iterations"))
    assert (tmp_path / "frame.csv").read_bytes() == (tmp_path / "stream.csv").read_bytes()

    def cells(path):
        return [[(c.value, c.data_type) for c in row] for row in openpyxl.load_workbook(path).active.iter_rows()]

    assert cells(tmp_path / "frame.xlsx") == cells(tmp_path / "stream.xlsx")
    checkpoint_path(tmp_path / "s", records.keys[4]).unlink()
    from stabilizer.errors import InputError

    with pytest.raises(InputError, match="removed or changed after the study ran"):
        list(records)


def test_streamed_tables_keep_every_edge_value(tmp_path):
    """write_records against write_table on the awkward values: NaN, ±inf, None, booleans, whole numbers,
    text that starts like a formula (neutralised in CSV, a string cell in XLSX) and text with commas."""
    import math as m

    import openpyxl
    import pandas as pd

    from stabilizer.io.results import write_records, write_table

    rows = [{"n": 1, "x": 0.1, "t": "=SUM(A1)", "b": True}, {"n": None, "x": m.nan, "t": "a, \"b\"", "b": False},
            {"n": 3, "x": m.inf, "t": None, "b": None}, {"n": 4, "x": -1e-300, "t": "+1", "b": True}]
    frame = pd.DataFrame(rows)
    frame["n"] = frame["n"].astype("Int64")
    frame["b"] = frame["b"].astype("boolean")
    for suffix in ("csv", "xlsx"):
        write_table(frame, tmp_path / f"frame.{suffix}")
        write_records(rows, ["n", "x", "t", "b"], tmp_path / f"stream.{suffix}", integers=("n",))
    assert (tmp_path / "frame.csv").read_bytes() == (tmp_path / "stream.csv").read_bytes()
    book = openpyxl.load_workbook(tmp_path / "stream.xlsx").active
    assert book["C2"].value == "=SUM(A1)" and book["C2"].data_type == "s"  # a string, never a formula
    assert [[c.value for c in r] for r in openpyxl.load_workbook(tmp_path / "frame.xlsx").active.iter_rows()] == \
        [[c.value for c in r] for r in book.iter_rows()]


def test_a_checkpoint_written_always_reads_back(tmp_path):
    """A case's message may carry a control character (an exception's text): the checkpoint holds it as an
    escape, so it reads back and the table is written (it is never taken for a damaged checkpoint)."""
    from stabilizer.pipelines.study.compute import COLUMNS
    from stabilizer.pipelines.study.runner import _write_checkpoint, load_checkpoint

    (tmp_path / "cases").mkdir()
    record = dict.fromkeys(COLUMNS)
    record.update(case=0, row=2, vessel="a", mass_ratio=0.01, objective="minimax", status="failed",
                  message="ValueError: bad \x1b[31m colour \x85 and\ta tab")
    _write_checkpoint(tmp_path, "k", [record], 0.1)
    (back,) = load_checkpoint(tmp_path, "k")
    assert back["message"] == "ValueError: bad \\x1b[31m colour \\x85 and\ta tab"


def test_repeated_variants_are_merged_the_same_way():
    """Objectives, mass ratios and sea states given twice (or a row's own sea state given again as the
    study's) plan each case once, in the order first given."""
    vessels = read_vessels(BOTH)
    sea = ("jonswap", 2.0, 8.63, 3.3)
    once = StudySettings(objectives=("minimax", "mean"), mass_ratios=(0.01, 0.02), sea_states=(sea,))
    twice = StudySettings(objectives=("minimax", "mean", "minimax"), mass_ratios=(0.01, 0.02, 0.010),
                          sea_states=(sea, list(sea)))
    assert twice == once and twice.to_dict() == once.to_dict()
    a, b = plan_cases(vessels, [2, 3], once, "t"), plan_cases(vessels, [2, 3], twice, "t")
    assert [c.key for c in a] == [c.key for c in b] and len({c.key for c in b}) == len(b)
    own = vessels[0].replace(Hs=2.0, Tp=8.63, spectrum="jonswap", gamma=3.3)
    (case, *_) = plan_cases([own], [2], StudySettings(sea_states=(sea,)), "t")
    assert case.sea_states == (sea,)
