"""Fleet studies: tune every vessel row and variant, in parallel, resumably.

    from stabilizer.pipelines.study import StudySettings, run_study
    result = run_study("fleet.xlsx", "studies/fleet", StudySettings(mass_ratios=(0.01, 0.02, 0.03)))
    result.to_frame()      # the tidy results table (pandas)
    result.plot()          # roll reduction against mass ratio per vessel

The results table has one row per case and sea state (see
:data:`~stabilizer.study.compute.COLUMNS`), plus one row per invalid input row when the
file was read with ``skip_invalid``. Checkpoints live in ``DIR/cases``; ``DIR/study.json``
records the settings and the input's hash.
"""

from __future__ import annotations

import bisect
import hashlib
import itertools
import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from .cases import OBJECTIVES, Case, StudySettings, plan_cases
from .compute import COLUMNS, run_case
from .runner import StudyInterrupted, make_executor, run_cases

__all__ = ["run_study", "plan_study", "StudyResult", "StudyRecords", "StudySettings", "Case", "StudyInterrupted", "COLUMNS",
           "OBJECTIVES", "run_case", "make_executor"]


class StudyRecords(Sequence):
    """The study's table rows in order (the cases', then the invalid input rows'), read from the
    checkpoints as they are used: a sequence that holds no case's records, so a study's memory stays
    flat in its size. Indexing and iteration read the checkpoints again; a checkpoint removed, damaged
    or holding another number of records since the run raises
    :class:`~stabilizer.errors.InputError` naming it (rerun the study to compute it again)."""

    def __init__(self, directory, keys, sizes, invalid=()):
        self.directory, self.keys, self.invalid = Path(directory), tuple(keys), tuple(invalid)
        self._ends = list(itertools.accumulate(sizes))  # the cumulative record count after each case

    def _case(self, k: int) -> list[dict]:
        from ...errors import InputError, Problem
        from .runner import checkpoint_path, load_checkpoint

        records = load_checkpoint(self.directory, self.keys[k])
        size = self._ends[k] - (self._ends[k - 1] if k else 0)
        if records is None or len(records) != size:
            raise InputError([Problem("this case's checkpoint was removed or changed after the study ran; rerun the "
                                      "study to compute it again", file=str(checkpoint_path(self.directory,
                                                                                              self.keys[k])))])
        return records

    def __len__(self) -> int:
        return (self._ends[-1] if self._ends else 0) + len(self.invalid)

    def __iter__(self):
        for k in range(len(self.keys)):
            yield from self._case(k)
        yield from self.invalid

    def __getitem__(self, index):
        if isinstance(index, slice):  # each checkpoint read once
            wanted = range(*index.indices(len(self)))
            cases = self._ends[-1] if self._ends else 0
            found, out = {}, []
            for i in wanted:
                if i >= cases:
                    out.append(self.invalid[i - cases])
                    continue
                k = bisect.bisect_right(self._ends, i)
                if k not in found:
                    found = {k: self._case(k)}
                out.append(found[k][i - (self._ends[k - 1] if k else 0)])
            return out
        n = len(self)
        i = index + n if index < 0 else index
        if not 0 <= i < n:
            raise IndexError("study record index out of range")
        cases = self._ends[-1] if self._ends else 0
        if i >= cases:
            return self.invalid[i - cases]
        k = bisect.bisect_right(self._ends, i)
        return self._case(k)[i - (self._ends[k - 1] if k else 0)]


@dataclass
class StudyResult:
    """A finished study: the table's records in order (:class:`StudyRecords`, read from the
    checkpoints; any sequence of records where a study is assembled otherwise), how the run went, and
    its inputs. ``counts`` and ``failures`` come from the run's digests, so neither reads the records."""

    records: Sequence
    settings: StudySettings
    source: str
    sha256: str
    sheet: str | None
    directory: str
    run: dict = field(default_factory=dict)
    invalid: list = field(default_factory=list)
    #: per case in order, :func:`.runner.digest` of its records (None: taken from ``records``)
    digests: tuple | None = None

    def _statuses_and_failures(self):
        from .runner import digest

        if self.digests is None:
            _, statuses, failed = digest(list(self.records))
            return statuses, failed
        statuses = [s for _, each, _ in self.digests for s in each]
        statuses += [rec["status"] for rec in getattr(self.records, "invalid", ())]
        return statuses, [line for _, _, lines in self.digests for line in lines]

    @property
    def counts(self) -> dict:
        out = {}
        for status in self._statuses_and_failures()[0]:
            out[status] = out.get(status, 0) + 1
        return out

    @property
    def failures(self) -> list[str]:
        """One line per case that did not end optimal (skipped and invalid rows excluded)."""
        return list(self._statuses_and_failures()[1])

    def to_frame(self, columns=COLUMNS):
        """The tidy results table as a pandas DataFrame (``columns``, default all, in :data:`COLUMNS` order)."""
        import pandas as pd

        columns = [c for c in COLUMNS if c in set(columns)]
        frame = pd.DataFrame([{c: rec.get(c) for c in columns} for rec in self.records], columns=columns)
        for name in ("case", "row", "iterations"):  # whole numbers, with gaps for skipped/invalid rows
            if name in frame:
                frame[name] = frame[name].astype("Int64")
        for name in ("pass_bare", "pass_tuned"):
            if name in frame:
                frame[name] = frame[name].astype("boolean")
        return frame

    def plot(self, ax=None, frame=None, **kwargs):
        """Roll reduction against mass ratio per vessel; see :func:`stabilizer.plotting.plot_study`
        (``frame``: this study's :meth:`to_frame`, if already made)."""
        from ...output.plotting import plot_study

        return plot_study(self.to_frame() if frame is None else frame, ax=ax, **kwargs)

    def to_dict(self) -> dict:
        return {"source": self.source, "sha256": self.sha256, "sheet": self.sheet, "directory": self.directory,
                "settings": self.settings.to_dict(), "run": self.run, "counts": self.counts,
                "failures": self.failures, "invalid": self.invalid}


def _sha256(path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def plan_study(path, settings: StudySettings, *, sheet=None, skip_invalid=False, external_tables=False):
    """(VesselFile, cases) of a study: read and validate the file, then plan every case.

    Raises
    ------
    InputError
        For a bad file (unless ``skip_invalid`` leaves valid rows).
    """
    from ... import __version__
    from ...io import load_vessels

    loaded = load_vessels(path, sheet=sheet, skip_invalid=skip_invalid, external_tables=external_tables)
    return loaded, plan_cases(loaded.vessels, loaded.rows, settings, __version__)


def _invalid_records(loaded) -> list[dict]:
    out = []
    for bad in loaded.rejected:
        rec = dict.fromkeys(COLUMNS)
        rec.update(row=bad.row, vessel=bad.name, status="invalid", message="; ".join(str(p) for p in bad.problems))
        out.append(rec)
    return out


def run_study(path, directory, settings: StudySettings | None = None, *, sheet=None, skip_invalid=False,
              workers: int | None = None, scheduler: str | None = None, progress=None, planned=None) -> StudyResult:
    """Run (or resume) a study of the vessel file ``path`` into ``directory`` (the study pipeline).

    Parameters
    ----------
    path : str or Path
        The vessel file.
    directory : str or Path
        The study directory: ``study.json`` and the checkpoints ``cases/<key>.json``.
    settings : StudySettings, optional
        The variants (default: each row's own absorber, minimax).
    sheet, skip_invalid :
        As for :func:`stabilizer.io.load_vessels`.
    workers : int, optional
        Worker processes; 1 without a scheduler computes in this process.
    scheduler : str, optional
        A dask.distributed scheduler address (``tcp://HOST:PORT``) instead of a process pool.
    progress : callable, optional
        Called as ``progress(done, total, reused)`` as cases finish.
    planned : (VesselFile, list of Case), optional
        The result of :func:`plan_study`, if already computed.

    Returns
    -------
    StudyResult

    Raises
    ------
    InputError
        For a bad input file.
    StudyInterrupted
        On Ctrl-C; the finished cases are checkpointed and a rerun resumes.
    """
    settings = settings or StudySettings()
    loaded, cases = planned if planned is not None else plan_study(path, settings, sheet=sheet,
                                                                  skip_invalid=skip_invalid)
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    lock = _lock(directory)
    try:
        return _run_locked(path, directory, settings, loaded, cases, workers, scheduler, progress)
    finally:
        lock.close()


def _lock(directory: Path):
    """An exclusive lock on the study directory (``DIR/.lock``) for the whole run, or SpecError when
    another study holds it (two studies on one directory would interleave their tables)."""
    import fcntl

    from ...errors import SpecError, setting, shown_path

    handle = open(directory / ".lock", "a+")  # noqa: SIM115 - held open for the run
    try:
        fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.close()
        raise SpecError(f"another study is running in {shown_path(directory)} (it holds {shown_path(directory / '.lock')}); wait for it to "
                        f"finish, or give another {setting('directory')}", field="directory", owner="run_study") from None
    return handle


def _run_locked(path, directory: Path, settings, loaded, cases, workers, scheduler, progress) -> StudyResult:
    from ... import __version__
    from ...io.atomic import atomic_write_text

    sha = _sha256(path)
    manifest = {"tool": "stabilizer study", "version": __version__, "source": str(path), "sha256": sha,
                "sheet": loaded.sheet, "settings": settings.to_dict(), "cases": len(cases),
                "keys": [c.key for c in cases], "invalid": loaded.rejected_dicts()}
    atomic_write_text(directory / "study.json", json.dumps(manifest, indent=1) + "\n")
    if workers == 1 and scheduler is None:
        executor, n, name = None, 1, "this process"
    else:  # started only if some case is left to compute
        executor, n, name = (lambda: make_executor(workers, scheduler)), 1, "no executor (all cases resumed)"
    digests, stats = run_cases(cases, directory, executor=executor, workers=n, executor_name=name,
                               progress=progress)
    ordered = tuple(digests[case.key] for case in cases)
    records = StudyRecords(directory, [case.key for case in cases], [d[0] for d in ordered], _invalid_records(loaded))
    return StudyResult(records=records, settings=settings, source=str(path), sha256=sha, sheet=loaded.sheet,
                       directory=str(directory), run=stats.to_dict(), invalid=loaded.rejected_dicts(), digests=ordered)
