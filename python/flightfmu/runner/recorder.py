"""The results of a run: a row per communication point of the recorded variables (every
output by default), as a numpy structured array, and as CSV."""

from __future__ import annotations

import csv
import os
from typing import Any, Iterable

import numpy as np

from .component import Component, base_type
from .errors import RunError
from .master import Master, split_name


def columns(master: Master, record: Iterable[str] | None) -> list[tuple[Component, Any]]:
    """(component, variable) of every column after ``time``: every Real, Integer and Boolean
    output in SSD order, or exactly those of `record` ("component.variable")."""
    if record is None:
        return [(c, v) for c in master.components.values() for v in c.md.modelVariables
                if v.causality == "output" and v.type in ("Real", "Integer", "Enumeration", "Boolean")]
    result = []
    for target in record:
        name, variable = split_name(target, "--record")
        if name not in master.components:
            raise RunError(f"--record {target}: there is no component {name}")
        v = master.components[name].variable(variable, f"--record {target}")
        if v.type == "String":
            raise RunError(f"--record {target}: String variables cannot be recorded")
        result.append((master.components[name], v))
    return result


class Recorder:
    """Rows of the recorded variables, read from what the master read after each step; a
    recorded variable that is not an output is read from its FMU for its row."""

    def __init__(self, master: Master, record: Iterable[str] | None):
        self.master = master
        self.columns = columns(master, record)
        self.dtype = [("time", float)] + [(f"{c.name}.{v.name}", {"Real": float, "Boolean": bool}.get(v.type, np.int64))
                                          for c, v in self.columns]
        # Extra reads for recorded variables that are not outputs.
        self.extra: dict[str, dict[str, list[int]]] = {}
        for c, v in self.columns:
            kind = base_type(v)
            if v.valueReference not in master.read[c.name].get(kind, []):
                self.extra.setdefault(c.name, {}).setdefault(kind, []).append(v.valueReference)
        self.rows = np.zeros(0, dtype=self.dtype)
        self.done = 0

    def allocate(self, n: int):
        """Room for `n` rows."""
        self.rows = np.zeros(n, dtype=self.dtype)
        self.done = 0

    def record(self, k: int, t: float):
        """Row `k`, at time `t`."""
        extra_values = {}
        for name, by_type in self.extra.items():
            for kind, vrs in by_type.items():
                extra_values.update({(name, kind, vr): x
                                     for vr, x in zip(vrs, self.master.components[name].get_values(kind, vrs))})
        row = [t]
        for c, v in self.columns:
            key = (base_type(v), v.valueReference)
            latest = self.master.latest[c.name]
            row.append(latest[key] if key in latest else extra_values[(c.name, *key)])
        self.rows[k] = tuple(row)
        self.done = k + 1

    def results(self) -> np.ndarray:
        """The rows recorded so far."""
        return self.rows[:self.done]


def write_csv(rows: np.ndarray, path: str):
    """`rows` as CSV: a header line, then one line per communication point; Reals with 17
    significant digits (they read back bit for bit), Booleans as 0/1. Written beside `path`
    and then renamed, so that `path` is never half-written."""
    partial = f"{path}.part"
    with open(partial, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(rows.dtype.names)
        kinds = [rows.dtype[name].kind for name in rows.dtype.names]
        for row in rows.tolist():
            w.writerow([repr(x) if k == "f" else int(x) for x, k in zip(row, kinds)])
    os.replace(partial, path)
