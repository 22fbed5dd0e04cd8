"""The client side of a campaign on dask.distributed: a local cluster (processes, one thread
each) or an existing one, the .ssp scattered once, the runs in tasks of a few runs each (fewer
near the end), results as they come with a progress bar.

What a run costs beyond its flight is the scheduler's and client's bookkeeping of its task
(about 3 to 6 ms of CPU a task here, whatever the task does) and the cluster's own periodic
work; on a local cluster both run on the cores the workers fly on. Hence tasks of several runs
(:func:`batches`) and, on a local cluster, Dask's periodic work made rare
(:data:`LOCAL_CLUSTER`)."""

from __future__ import annotations

import hashlib
import logging
import math
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Any

import dask

from .spec import Campaign
from .worker import fly_batch
from .worker import unpacked_system


@dataclass
class Flown:
    """A flown campaign: one row per run (run, seed, status, error, flown_until: the time of
    its last row, the dispersed values by Component.variable, the metrics), the runs' decimated trajectories by run number, and
    how long the runs took on how many workers."""
    campaign: Campaign
    rows: list[dict[str, Any]]
    trajectories: dict[int, dict]
    seconds: float
    workers: int
    warnings: dict[str, int] = field(default_factory=dict)
    # CPU seconds over `seconds`: the workers' processes (all their threads) and this process
    # (the client; on a local cluster also its scheduler and the workers' nannies).
    worker_cpu: float = math.nan
    client_cpu: float = math.nan
    # Stopped (Ctrl-C) before every run came back: those that did not have status "interrupted".
    interrupted: bool = False

    @property
    def runs_per_second(self) -> float:
        return sum(r["status"] != "interrupted" for r in self.rows) / self.seconds

    @property
    def failed(self) -> int:
        """The runs that came back failed or were lost."""
        return sum(r["status"] not in ("ok", "interrupted") for r in self.rows)


# A local cluster's own periodic work, made rare: its runs take a fraction of a second each and
# no dashboard looks at it. At Dask's defaults (an event-loop tick every 20 ms, each worker's
# memory checked every 100 ms and its stack sampled every 10 ms for the dashboard's profile, a
# system monitor every 500 ms) an idle local cluster of two workers took about 12 % of a core
# here (5 % in the scheduler and client's process, 3.4 % in each worker), which two workers on
# two cores take from their runs; with these, about 1.5 %. A cluster of your own keeps its
# configuration.
LOCAL_CLUSTER = {
    "distributed.admin.tick.interval": "1s",
    "distributed.worker.memory.monitor-interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.profile.enabled": False,
}
# The most runs in one task: the progress bar moves by at most this many runs, and a worker
# that dies loses no more (the cluster flies them again elsewhere).
MOST_RUNS_PER_TASK = 8


def batches(runs: list, workers: int) -> list[list]:
    """`runs` in tasks, in order: each half of what remains per worker (at most
    MOST_RUNS_PER_TASK), so that the tasks are few while much remains and single runs at the
    end, where the workers would otherwise wait for the last long task of one of them."""
    tasks, i = [], 0
    while i < len(runs):
        size = max(1, min(MOST_RUNS_PER_TASK, (len(runs) - i) // (2 * workers)))
        tasks.append(runs[i:i + size])
        i += size
    return tasks


def default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def fly(campaign: Campaign, runs: int | None = None, workers: int | None = None, scheduler: str | None = None,
        progress: bool = True) -> Flown:
    """Flies `runs` runs (default: the campaign's) of `campaign` on a local cluster of
    `workers` processes (default: the machine's cores) or on the cluster whose scheduler is at
    `scheduler`. Run k gets the seed ``campaign.run_seed(k)`` and the values it draws.
    `Flown.seconds` is the time from the first run submitted to the last result, once every
    worker has imported the package and unpacked the system (the cluster's start not
    counted)."""
    from distributed import Client, LocalCluster

    runs = campaign.runs if runs is None else runs
    with open(campaign.system, "rb") as f:
        archive = f.read()
    digest = hashlib.sha256(archive).hexdigest()
    plans = []
    for k in range(runs):
        seed = campaign.run_seed(k)
        plans.append((k, seed, campaign.parameters(seed)))
    if scheduler is None:
        with dask.config.set(LOCAL_CLUSTER):
            # No dashboard; the scheduler's HTTP server (which Dask starts anyway) on a free
            # port, not 8787, which another cluster may hold (Dask would warn).
            cluster = LocalCluster(n_workers=workers or default_workers(), threads_per_worker=1, processes=True,
                                   dashboard_address=None, scheduler_kwargs={"dashboard_address": ":0"},
                                   silence_logs=logging.ERROR)
    else:
        cluster = None
    try:
        with Client(cluster if cluster is not None else scheduler) as client:
            if cluster is None:
                client.wait_for_workers(1, timeout=60)
            n_workers = len(client.scheduler_info()["workers"])
            shared = client.scatter(archive, broadcast=True, hash=False)
            # Each worker imports the package and unpacks the system before the clock starts,
            # so that runs per second measure the runs.
            client.gather([client.submit(unpacked_system, shared, digest, workers=[w], pure=False)
                           for w in client.scheduler_info()["workers"]])
            tasks = batches([(k, {**campaign.fixed, **values}) for k, _, values in plans], n_workers)
            cpu = _cpu(client)
            started = time.monotonic()
            futures = client.map(fly_batch, [shared] * len(tasks), [digest] * len(tasks), tasks, stop=campaign.stop,
                                 step=campaign.step, metric_list=campaign.metrics, envelope=campaign.envelope,
                                 pure=False)
            results, interrupted = _gather(futures, tasks, runs, progress, started)
            seconds = time.monotonic() - started
            if interrupted:  # what came back is kept; the rest is not waited for
                client.cancel(futures)
                worker_cpu = client_cpu = math.nan
            else:
                worker_cpu, client_cpu = (b - a for a, b in zip(cpu, _cpu(client)))
    finally:
        if cluster is not None:
            cluster.close()
    flown = _assemble(campaign, plans, results, seconds, n_workers)
    flown.worker_cpu, flown.client_cpu, flown.interrupted = worker_cpu, client_cpu, interrupted
    return flown


def _cpu(client) -> tuple[float, float]:
    """CPU seconds so far of the workers' processes (summed) and of this one."""
    return sum(client.run(time.process_time).values()), time.process_time()


def _gather(futures, tasks: list[list], runs: int, progress: bool, started: float) -> tuple[dict[int, dict], bool]:
    """The results by run number as they come, and whether Ctrl-C stopped the waiting."""
    from distributed import as_completed

    bar = Bar(progress, runs, started)
    results: dict[int, dict] = {}
    index = {f.key: i for i, f in enumerate(futures)}
    try:
        for future, batch in as_completed(futures, with_results=True, raise_errors=False):
            if future.status == "finished":
                results.update((r["run"], r) for r in batch)
            else:  # the task itself failed: its worker died, or the cluster lost it
                error = future.exception()
                for k, _ in tasks[index[future.key]]:
                    results[k] = {"run": k, "status": "lost", "error": f"{type(error).__name__}: {error}",
                                  "metrics": {}, "trajectory": None, "warnings": [], "flown_until": math.nan}
            future.release()
            bar.update(len(results), sum(r["status"] != "ok" for r in results.values()))
    except KeyboardInterrupt:
        bar.close()
        return results, True
    bar.close()
    return results, False


def _assemble(campaign: Campaign, plans, results: dict[int, dict], seconds: float, workers: int) -> Flown:
    rows, trajectories, warnings = [], {}, {}
    names = [m.name for m in campaign.metrics]
    for k, seed, values in plans:
        r = results.get(k) or {"status": "interrupted", "error": "not flown: the campaign was interrupted",
                               "flown_until": math.nan, "metrics": {}, "trajectory": None}
        rows.append({"run": k, "seed": seed, "status": r["status"], "error": r["error"],
                     "flown_until": r["flown_until"], **values, **{n: r["metrics"].get(n, math.nan) for n in names}})
        if r["trajectory"] is not None:
            trajectories[k] = r["trajectory"]
        for w in r.get("warnings", []):
            warnings[w] = warnings.get(w, 0) + 1
    return Flown(campaign, rows, trajectories, seconds, workers, warnings)


class Bar:
    """One line on stderr: runs done, failed, elapsed time and runs per second; redrawn at
    most five times a second."""

    def __init__(self, on: bool, total: int, started: float):
        self.on, self.total, self.started, self.drawn = on, total, started, 0.0

    def update(self, done: int, failed: int):
        now = time.monotonic()
        if not self.on or (done < self.total and now - self.drawn < 0.2):
            return
        self.drawn = now
        elapsed = now - self.started
        bar = "#" * (30 * done // self.total)
        sys.stderr.write(f"\r[{bar:<30}] {done}/{self.total} runs, {failed} failed  "
                         f"({elapsed:.1f} s, {done / elapsed:.2f} runs/s)")
        sys.stderr.flush()

    def close(self):
        if self.on:
            sys.stderr.write("\n")
            sys.stderr.flush()
