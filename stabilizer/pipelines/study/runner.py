"""Run a fleet study in parallel, resumably, with nothing lost.

Parallelism goes through the :class:`concurrent.futures.Executor` interface: a
:class:`~concurrent.futures.ProcessPoolExecutor` by default, or a dask.distributed
cluster's executor when a scheduler address is given. Small cases are batched into tasks
of at least :data:`MIN_TASK_SECONDS`, sized from the measured cost of the cases so far.

Every finished case is checkpointed at once as ``DIR/cases/<key>.json``, written atomically
(temporary file, then rename). The parent process writes all files; workers only compute.
A study interrupted by Ctrl-C or ``kill -9`` and rerun with the same command skips the cases
whose checkpoint exists and produces the same table as an uninterrupted run.
"""

from __future__ import annotations

import json
import math
import os
import re
import time
from collections import deque
from concurrent.futures import FIRST_COMPLETED, wait
from dataclasses import dataclass, field
from pathlib import Path

from ...errors import current_spelling
from .cases import Case
from .compute import run_batch

__all__ = ["run_cases", "make_executor", "load_checkpoint", "digest", "StudyInterrupted", "MIN_TASK_SECONDS"]

#: batch cases into tasks of at least this many seconds (the issue's 0.1 s, with margin)
MIN_TASK_SECONDS = 0.15
#: no task is planned smaller than this (the issue's 0.1 s), even near the end of a study
FLOOR_TASK_SECONDS = 0.1
#: tasks kept in flight per worker (enough to hide the parent's checkpoint writes)
IN_FLIGHT_PER_WORKER = 3


class StudyInterrupted(Exception):
    """The study stopped early (Ctrl-C); the finished cases are checkpointed."""

    def __init__(self, done: int, total: int):
        self.done, self.total = done, total
        super().__init__(f"interrupted after {done} of {total} cases")


@dataclass
class RunStats:
    """What a run did: cases computed now, reused from checkpoints, time, workers, tasks."""

    total: int = 0
    reused: int = 0
    computed: int = 0
    tasks: int = 0
    seconds: float = 0.0
    case_seconds: float = 0.0
    workers: int = 1
    executor: str = ""
    batch_sizes: list = field(default_factory=list)

    def to_dict(self) -> dict:
        sizes = self.batch_sizes or [0]
        return {"total": self.total, "reused": self.reused, "computed": self.computed, "tasks": self.tasks,
                "seconds": self.seconds, "case_seconds": self.case_seconds, "workers": self.workers,
                "executor": self.executor, "batch_size_min": min(sizes), "batch_size_max": max(sizes)}


def make_executor(workers: int | None = None, scheduler: str | None = None):
    """(executor, number of workers, description) for a study.

    ``scheduler`` (``tcp://HOST:PORT``) connects to a dask.distributed scheduler (the
    ``cluster`` extra); otherwise a local process pool of ``workers`` processes (default:
    the CPU count).

    Raises
    ------
    RuntimeError
        If dask.distributed is not installed or the scheduler cannot be reached.
    """
    if scheduler is not None:
        check_scheduler_address(scheduler)
        try:
            from distributed import Client  # noqa: F401 - checked before the connection thread
        except ImportError:
            raise RuntimeError("--scheduler needs dask.distributed: pip install 'stabilizer[cluster]'") from None
        client = _connect(scheduler)
        n = max(1, sum(w.get("nthreads", 1) for w in client.scheduler_info().get("workers", {}).values()))
        executor = client.get_executor()
        executor._stabilizer_client = client  # closed with the executor (see _shutdown)
        return executor, n, f"dask scheduler {scheduler} ({n} worker threads)"
    from concurrent.futures import ProcessPoolExecutor

    n = capped_workers(workers, 1 << 30)[0]
    return ProcessPoolExecutor(max_workers=n, initializer=_worker_setup, initargs=(os.getpid(),)), n, \
        f"process pool ({n} workers)"


#: seconds to wait for a dask scheduler's answer (a listener that accepts and says nothing is no scheduler)
CONNECT_TIMEOUT = 15.0

_ADDRESS = re.compile(r"^(?:(tcp|tls|ucx|ws|wss)://)?(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9._-]+):(\d{1,5})$")


def check_scheduler_address(address: str) -> None:
    """A dask scheduler address ``[tcp://]HOST:PORT``, or RuntimeError saying what is valid."""
    match = _ADDRESS.match(address.strip()) if isinstance(address, str) else None
    if match is None or not 0 < int(match.group(3)) < 65536:
        raise RuntimeError(f"invalid scheduler address {address!r}: expected tcp://HOST:PORT with a port "
                           "1–65535, e.g. tcp://10.0.0.5:8786")


def _connect(scheduler: str):
    """A dask Client, connected within :data:`CONNECT_TIMEOUT` seconds (in a helper thread, so a
    peer that accepts the connection and never answers cannot hang the study)."""
    import threading

    from distributed import Client

    box = {}

    def connect():
        try:
            box["client"] = Client(scheduler, timeout=f"{CONNECT_TIMEOUT:g}s")
        except Exception as exc:  # noqa: BLE001 - reported below, whatever dask raised
            box["error"] = exc

    thread = threading.Thread(target=connect, name="stabilizer-dask-connect", daemon=True)
    thread.start()
    thread.join(CONNECT_TIMEOUT + 5.0)
    if thread.is_alive():
        raise RuntimeError(f"no answer from a dask scheduler at {scheduler} within {CONNECT_TIMEOUT + 5.0:g} s "
                           "(is it a dask scheduler, and is it running?)")
    if "error" in box:
        exc = box["error"]
        raise RuntimeError(f"cannot connect to the dask scheduler {scheduler}: {type(exc).__name__}: {exc}")
    return box["client"]


def capped_workers(workers: int | None, cases: int) -> tuple[int, str | None]:
    """(workers to start, a note or None): at most the CPUs and the cases to compute."""
    cpus = os.cpu_count() or 1
    wanted = workers or cpus
    n = max(1, min(wanted, cpus, max(cases, 1)))
    if workers is not None and n < workers:
        return n, (f"--workers {workers} capped at {n} (the {'cases to compute' if cases < cpus else 'CPUs'}: "
                   f"{min(cpus, max(cases, 1))}); more processes than that only compete")
    return n, None


def _worker_setup(parent: int) -> None:
    """Workers leave Ctrl-C to the parent, which cancels the study cleanly (no worker
    tracebacks; every finished case is already checkpointed by the parent), and end when
    the parent dies (``kill -9``), instead of lingering as orphans."""
    import signal
    import threading

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:  # Linux: the kernel kills this worker when its parent dies
        import ctypes

        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):
        pass

    def watch():  # elsewhere (and as a second line of defence): poll the parent
        while True:
            time.sleep(1.0)
            if os.getppid() != parent:
                os._exit(1)

    if os.getppid() != parent:  # the parent died before the death signal was set
        os._exit(1)
    threading.Thread(target=watch, name="stabilizer-parent-watch", daemon=True).start()


def _first_guess(case: Case) -> float:
    """A case's cost before any is measured [s]: the model's hint (spectral objectives cost about
    three times as much)."""
    from ...analysis.tuning import get_objective
    from ...models.registry import resolve

    hint = resolve(case.vessel.system, case.model, prefer="ship").cost_hint
    return hint * (3 if get_objective(case.objective).spectral else 1)


def _shutdown(executor, cancel: bool) -> None:
    try:
        executor.shutdown(wait=not cancel, cancel_futures=cancel)
    except TypeError:  # executors without cancel_futures
        executor.shutdown(wait=not cancel)
    client = getattr(executor, "_stabilizer_client", None)
    if client is not None:
        client.close()


def checkpoint_path(directory: Path, key: str) -> Path:
    return Path(directory) / "cases" / f"{key}.json"


def load_checkpoint(directory: Path, case: Case | str) -> list[dict] | None:
    """The records of a finished case (or of the case key), or None if it has no (readable, matching)
    checkpoint."""
    from ...errors import InputError
    from ...io.tables import read_regular_file

    key = case if isinstance(case, str) else case.key
    path = checkpoint_path(directory, key)
    if not os.path.lexists(path):
        return None
    try:  # a regular file only (a FIFO would block), of a sane size, that parses to our record shape
        doc = json.loads(read_regular_file(path, limit=16 * 2**20, data=False).decode("utf-8"))
    except (InputError, OSError, ValueError, RecursionError):
        return None
    if not isinstance(doc, dict) or doc.get("key") != key or not isinstance(doc.get("records"), list):
        return None
    records = doc["records"]
    if not records or not all(_record_ok(r) for r in records):
        return None  # damaged or tampered with: computed again
    return records


def _record_ok(record) -> bool:
    """A checkpoint record of the shape :func:`~.compute.run_case` writes: known columns, each a
    plain value (text without control characters but line breaks and tabs, a number, a bool or null)."""
    from .compute import COLUMNS

    if not isinstance(record, dict) or not isinstance(record.get("status"), str) or set(record) - set(COLUMNS):
        return False
    for value in record.values():
        if isinstance(value, str):
            if any((c < " " and c not in "\n\r\t") or "\x7f" <= c <= "\x9f" for c in value):
                return False
        elif value is not None and not isinstance(value, (bool, int, float)):
            return False
    return True


def _control_escaped(value):
    """A record's text with the control characters a checkpoint may not hold shown as escapes (an
    exception's message can carry one), so that every checkpoint written reads back (:func:`_record_ok`)."""
    if not isinstance(value, str):
        return value
    return "".join(c.encode("unicode_escape").decode("ascii") if (c < " " and c not in "\n\r\t")
                   or "\x7f" <= c <= "\x9f" else c for c in value)


def _write_checkpoint(directory: Path, key: str, records: list[dict], seconds: float) -> str:
    from ...io.atomic import atomic_write_text

    records = [{k: _control_escaped(v) for k, v in rec.items()} for rec in records]
    text = json.dumps({"key": key, "seconds": seconds, "records": records}, allow_nan=True)
    atomic_write_text(checkpoint_path(directory, key), text)
    return text


def digest(records: list[dict]) -> tuple:
    """What a study keeps of a finished case in memory (its records stay on disk): (the number of
    records, their statuses, the lines of those that did not end optimal)."""
    failed = [f"{r['vessel']} (row {r['row']}, μ = {r['mass_ratio']:.4g}, {r['objective']}): {r['status']}"
              + (f": {r['message']}" if r["message"] else "")
              for r in records if r["status"] not in ("optimal", "skipped", "invalid")]
    return len(records), tuple(r["status"] for r in records), tuple(failed)


def run_cases(cases: list[Case], directory, *, executor=None, workers: int = 1, executor_name: str = "",
              progress=None) -> tuple[dict, RunStats]:
    """Compute every case not yet checkpointed in ``directory``; returns ({key: digest}, stats), the
    :func:`digest` of each case (its records are in its checkpoint, not in memory: a study's memory
    stays flat in its size).

    ``executor`` None runs in this process (no pool); a callable returning (executor,
    workers, name) is called only if there is work left. ``progress(done, total, reused)``
    is called as cases finish. On KeyboardInterrupt the pending tasks are cancelled and
    :class:`StudyInterrupted` is raised; every finished case is already on disk.
    """
    directory = Path(directory)
    (directory / "cases").mkdir(parents=True, exist_ok=True)
    for stale in (directory / "cases").glob(".*.part-*"):  # a write cut short by kill -9: never renamed
        stale.unlink(missing_ok=True)
    stats = RunStats(total=len(cases), workers=workers, executor=executor_name or "this process")
    results: dict[str, tuple] = {}
    todo = deque()
    for case in cases:
        found = load_checkpoint(directory, case)
        if found is not None:
            results[case.key] = digest(found)
        else:
            todo.append(case)
    stats.reused = len(results)
    started = time.perf_counter()
    say = progress or (lambda done, total, reused: None)
    say(len(results), len(cases), stats.reused)
    cost = {}  # system/objective -> measured median seconds per case
    spelling = current_spelling()  # the workers name the settings as this process does

    def take_batch():
        first = todo[0]
        group = (first.vessel.system, first.objective)
        per_case = cost.get(group, _first_guess(first))
        per_case = max(per_case, 1e-6)
        size = max(1, math.ceil(MIN_TASK_SECONDS / per_case))
        # near the end of the study, smaller tasks keep every worker busy, but never below
        # the floor of 0.1 s of work per task (only the study's last cases can be fewer)
        floor = max(1, math.ceil(FLOOR_TASK_SECONDS / per_case))
        size = max(floor, min(size, math.ceil(len(todo) / (2 * workers))))
        batch = []
        while todo and len(batch) < size and (todo[0].vessel.system, todo[0].objective) == group:
            batch.append(todo.popleft())
        stats.batch_sizes.append(len(batch))
        return batch

    def finish(batch_out):
        for key, records, seconds in batch_out:
            # the table is read from the checkpoints (a JSON round trip, exact for floats), so a
            # resumed study's table equals an uninterrupted one's
            text = _write_checkpoint(directory, key, records, seconds)
            results[key] = digest(json.loads(text)["records"])
            stats.computed += 1
            stats.case_seconds += seconds
        say(len(results), len(cases), stats.reused)

    seen = {}  # group -> the last case times measured

    def learn(batch, batch_out):
        # the median is robust to a worker's first case, which also builds the NLPs (~0.4 s)
        group = (batch[0].vessel.system, batch[0].objective)
        times = (seen.get(group, []) + [t for _, _, t in batch_out])[-64:]
        seen[group] = times
        cost[group] = sorted(times)[len(times) // 2]

    if callable(executor) and not hasattr(executor, "submit"):
        executor, workers, executor_name = executor() if todo else (None, workers, executor_name)
        stats.workers, stats.executor = workers, executor_name or stats.executor
    try:
        if executor is None:
            while todo:
                batch = take_batch()
                out = run_batch(batch, spelling)
                learn(batch, out)
                finish(out)
                stats.tasks += 1
        else:
            running = {}
            while todo or running:
                while todo and len(running) < IN_FLIGHT_PER_WORKER * workers:
                    batch = take_batch()
                    running[executor.submit(run_batch, batch, spelling)] = batch
                    stats.tasks += 1
                done, _ = wait(list(running), return_when=FIRST_COMPLETED)
                for future in done:
                    batch = running.pop(future)
                    out = future.result()
                    learn(batch, out)
                    finish(out)
    except KeyboardInterrupt:
        if executor is not None:
            _shutdown(executor, cancel=True)
        stats.seconds = time.perf_counter() - started
        raise StudyInterrupted(len(results), len(cases)) from None
    if executor is not None:
        _shutdown(executor, cancel=False)
    stats.seconds = time.perf_counter() - started
    return results, stats
