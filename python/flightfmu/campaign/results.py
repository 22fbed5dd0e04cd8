"""A campaign's table of runs as DIR/runs.csv and DIR/runs.parquet: one row per run with
run, seed, status, error, flown_until (the time of its last row: the stop time, or for a
failed run the last communication point before the failure, whose metrics are those its flight
up to there fixes, NaN the others; NaN when not a row was flown), every dispersed
Component.variable and every metric."""

from __future__ import annotations

import csv
import os

from .cluster import Flown


def columns(flown: Flown) -> list[str]:
    c = flown.campaign
    return ["run", "seed", "status", "error", "flown_until"] + [d.target for d in c.dispersions] + [m.name for m in c.metrics]


def write(flown: Flown, out: str) -> list[str]:
    os.makedirs(out, exist_ok=True)
    return [write_csv(flown, os.path.join(out, "runs.csv")), write_parquet(flown, os.path.join(out, "runs.parquet"))]


def write_csv(flown: Flown, path: str) -> str:
    """Numbers as Python writes them (the shortest text that reads back to the same float),
    so that a run's values can be given to the runner again exactly."""
    names = columns(flown)
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        for row in flown.rows:
            writer.writerow([row[n] for n in names])
    return path


def write_parquet(flown: Flown, path: str) -> str:
    import pyarrow as pa
    import pyarrow.parquet as pq

    names = columns(flown)
    table = pa.table({n: [row[n] for row in flown.rows] for n in names})
    pq.write_table(table, path)
    return path
