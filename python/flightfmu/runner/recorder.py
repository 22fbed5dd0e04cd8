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
                if v.causality == "output" and c.exchanges(v) and base_type(v) in ("Real", "Integer", "Boolean")]
    result = []
    for target in record:
        name, variable = split_name(target, "--record")
        if name not in master.components:
            raise RunError(f"--record {target}: there is no component {name}")
        v = master.components[name].variable(variable, f"--record {target}")
        if base_type(v) == "String":
            raise RunError(f"--record {target}: String variables cannot be recorded")
        result.append((master.components[name], v))
    return result


class Recorder:
    """Rows of the recorded variables, taken from the values the master read after each step
    (:mod:`.exchange`); a recorded variable that is not an output is read from its FMU for its
    row. When every column is a Real, the rows are written in place in the results array (one
    numpy take a row); else each base type's columns go to an array of their own, put together
    into the results when asked for."""

    def __init__(self, master: Master, record: Iterable[str] | None):
        self.master = master
        self.columns = columns(master, record)
        numpy_type = {"Real": float, "Boolean": bool}
        self.dtype = [("time", float)] + [(f"{c.name}.{v.name}", numpy_type.get(base_type(v), np.int64))
                                          for c, v in self.columns]
        # Extra reads for recorded variables that are not outputs.
        self.extra: dict[str, dict[str, list[int]]] = {}
        for c, v in self.columns:
            kind = base_type(v)
            vrs = self.extra.setdefault(c.name, {}).setdefault(kind, [])
            if v.valueReference not in master.read[c.name].get(kind, []) and v.valueReference not in vrs:
                vrs.append(v.valueReference)
        self.kinds = list(dict.fromkeys(base_type(v) for _, v in self.columns))
        self.in_place = self.kinds in ([], ["Real"])
        self.rows = np.zeros(0, dtype=self.dtype)
        self.done = 0

    def allocate(self, n: int):
        """Room for `n` rows."""
        self.rows = np.zeros(n, dtype=self.dtype)
        self.done = 0

    def start(self, exchange):
        """Rows from `exchange`'s values, from now on."""
        self.exchange = exchange
        n = len(self.rows)
        # Per base type: the columns' positions in the results, in the type's vector, and where
        # the rows go.
        self.by_kind = []
        for kind in self.kinds:
            columns = [j for j, (_, v) in enumerate(self.columns) if base_type(v) == kind]
            sources = np.array([exchange.position(self.columns[j][0].name, kind, self.columns[j][1].valueReference)
                                for j in columns], dtype=np.intp)
            if self.in_place:
                store = self.rows.view(np.float64).reshape(n, len(self.columns) + 1)[:, 1:]
            else:
                store = np.zeros((n, len(columns)), dtype=exchange.values[kind].dtype)
            self.by_kind.append((columns, exchange.values[kind].take, sources, store))
        self.times = self.rows["time"]

    def record(self, k: int, t: float):
        """Row `k`, at time `t`."""
        for read in self.exchange.row_reads:
            read()
        self.times[k] = t
        for _, take, sources, store in self.by_kind:
            take(sources, out=store[k])
        self.done = k + 1

    def results(self) -> np.ndarray:
        """The rows recorded so far."""
        if not self.in_place and self.done:
            names = self.rows.dtype.names
            for columns, _, _, store in self.by_kind:
                for i, j in enumerate(columns):
                    column = self.rows[names[j + 1]]
                    column[:self.done] = store[:self.done, i] != 0 if column.dtype == bool else store[:self.done, i]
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
