"""A run of an SSP: unpack it, read its SSD, build the master, set up, initialize, step to
the stop time while recording (see :mod:`.master` for the algorithm)."""

from __future__ import annotations

import math
import os
import shutil
import sys
import tempfile
import threading
import zipfile
from typing import Any, Iterable

import numpy as np

from .errors import RunError
from .master import ALGORITHMS, Master
from .pacing import Pacer
from .native import Native
from .native import available as native_available
from .progress import Progress
from .recorder import Recorder, write_csv
from .ssd import read_ssd

# The engines: the Python one (the reference), the native one (the loop in Rust:
# :mod:`.native`), or "auto": the native one where it is built, else the Python one.
ENGINES = ("python", "native", "auto")


def run(ssp_path: str, stop: float | None = None, step: float | None = None, algorithm: str = "gauss-seidel",
        overrides: dict[str, Any] | Iterable[str] | None = None, record: Iterable[str] | None = None,
        start: float | None = None, progress: bool = False, out: str | None = None,
        real_time: float | None = None, engine: str = "python", scales: dict[str, float] | None = None) -> np.ndarray:
    """Runs the system of `ssp_path` (an .ssp, an unpacked SSP directory or an .ssd) from
    `start` to `stop` in communication steps of `step` (defaults: the SSD's default
    experiment) with the master `algorithm`; `overrides` ({"comp.var": value} or
    ["comp.var=value"]) are set after the SSD's parameter bindings. Returns the results as a
    structured array (``time`` and ``component.variable`` columns); raises RunError. `engine`
    (:data:`ENGINES`): ``python`` or ``native`` (the same calls and the same bytes).

    With `out`, the results are written there as CSV before any instance is freed, so that
    the rows computed before a failure are kept whatever freeing the FMUs does; a failure
    before the first row writes nothing.

    With `real_time` (a factor: 1 = real time, 2 = twice as fast), the simulated time is held to
    the wall clock times the factor (:mod:`.pacing`) and the pacing's summary is printed to
    stderr at the end.

    With `scales` ({"C.v": k, or "k@T"}), the connection into input C.v passes its value at
    the end of initialization (or at the first communication point at or after T) plus k
    times its deviation from it (:meth:`.master.Master.scale`; the Python engine's)."""
    if algorithm not in ALGORITHMS:
        raise RunError(f"algorithm {algorithm!r}: choose {' or '.join(ALGORITHMS)}")
    if (real_time is not None or scales) and engine == "auto":
        engine = "python"  # the pacing and the scaling are the Python engine's
    system = System(ssp_path, engine=engine)
    try:
        return system.run(stop, step, algorithm, overrides, record, start, progress, out, real_time, scales=scales)
    finally:
        system.close()


class System:
    """An SSP unpacked, its SSD read and its FMUs unpacked once, for one run or many: each run
    instantiates every FMU anew (fmi2Instantiate to fmi2FreeInstance, as :func:`run` does),
    and with `keep_libraries` in the libraries loaded for the first run, so that the runs after
    it skip unpacking, reading the model descriptions and loading the libraries, a fifth of
    a short flight's time. :meth:`close` frees the rest."""

    def __init__(self, ssp_path: str, keep_libraries: bool = False, engine: str = "python"):
        if engine not in ENGINES:
            raise RunError(f"engine {engine!r}: choose {', '.join(ENGINES)}")
        self.engine = "native" if engine == "native" or (engine == "auto" and native_available()) else "python"
        self.keep_libraries = keep_libraries
        self.native: Native | None = None
        self.master: Master | None = None
        self.work_dir = tempfile.mkdtemp(prefix="flightfmu-run-")
        try:
            if os.path.isfile(ssp_path) and zipfile.is_zipfile(ssp_path):
                try:
                    with zipfile.ZipFile(ssp_path) as z:
                        z.extractall(os.path.join(self.work_dir, "ssp"))
                except (zipfile.BadZipFile, OSError) as e:
                    raise RunError(f"cannot unpack {ssp_path}: {e}") from None
                self.spec = read_ssd(os.path.join(self.work_dir, "ssp"))
            elif os.path.exists(ssp_path):
                self.spec = read_ssd(ssp_path)
            else:
                raise RunError(f"{ssp_path} does not exist")
            self.path = ssp_path
            self.master = Master(self.spec, self.work_dir)
            fmi3 = [c.name for c in self.master.components.values() if c.version != "2.0"]
            if fmi3 and engine == "auto":
                self.engine = "python"  # the native engine flies FMI 2.0 only
            if self.engine == "native":
                self.native = Native(self.master)  # refuses FMI 3.0 components, then checks the build
        except BaseException:
            self.close()
            raise

    @property
    def spoiled(self) -> bool:
        """Whether an FMU returned fmi2Fatal in a run: its instance is never freed, so the
        system flies no more runs (a fresh one does)."""
        return self.master is None or self.master.fatal

    def run(self, stop: float | None = None, step: float | None = None, algorithm: str = "gauss-seidel",
            overrides: dict[str, Any] | Iterable[str] | None = None, record: Iterable[str] | None = None,
            start: float | None = None, progress: bool = False, out: str | None = None,
            real_time: float | None = None, timing: bool = False,
            scales: dict[str, float] | None = None) -> np.ndarray:
        """One run, as :func:`run` describes it; with `timing` and the native engine, the
        seconds inside the FMUs' fmi2DoStep are summed into ``self.native.do_step_seconds``;
        `real_time` paces the Python engine only."""
        if algorithm not in ALGORITHMS:
            raise RunError(f"algorithm {algorithm!r}: choose {' or '.join(ALGORITHMS)}")
        if self.spoiled:
            raise RunError(f"{self.path}: an FMU returned fmi2Fatal in an earlier run; fly a new System")
        spec, master = self.spec, self.master
        start = start if start is not None else (spec.start_time or 0.0)
        stop = stop if stop is not None else spec.stop_time
        step = step if step is not None else spec.step_size
        if stop is None or step is None:
            raise RunError(f"{self.path} has no default {'stop time' if stop is None else 'step size'}: give it")
        if not (math.isfinite(start) and math.isfinite(stop) and stop > start and step > 0):
            raise RunError(f"start {start}, stop {stop}, step {step}: need start < stop and step > 0")
        if real_time is not None and not (math.isfinite(real_time) and real_time > 0):
            raise RunError(f"real-time factor {real_time}: it must be positive (1 = real time)")
        try:
            try:
                if self.native is not None:
                    if scales:
                        raise RunError("scaled connections (--scale) are the Python engine's: the native engine "
                                       "takes the connections as resolved; fly with engine='python'")
                    if real_time is not None:
                        raise RunError("real-time pacing is the Python engine's: fly with engine='python'")
                    rows = simulate_native(master, self.native, start, stop, step, algorithm,
                                           parse_overrides(overrides), record, progress, timing)
                else:
                    rows = simulate(master, start, stop, step, algorithm, parse_overrides(overrides), record,
                                    progress, real_time, scales)
            except RunError as e:
                if out is not None and e.results is not None and len(e.results):
                    write_csv(e.results, out)
                raise
            if out is not None:
                write_csv(rows, out)
            return rows
        finally:
            if self.native is not None:
                self.native.free(self.keep_libraries)
            master.free(self.keep_libraries)

    def close(self, wait: bool = False):
        """Unloads the libraries and removes the unpacked files (on a thread of its own,
        unless `wait`)."""
        if self.native is not None:
            self.native.close()
            self.native = None
        if self.master is not None:
            self.master.free()
            self.master = None
        if self.work_dir is not None:
            if wait:
                shutil.rmtree(self.work_dir, ignore_errors=True)
            else:
                remove_in_background(self.work_dir)
            self.work_dir = None

    def __enter__(self) -> System:
        return self

    def __exit__(self, *exc):
        self.close()


def remove_in_background(path: str):
    """Removes the directory `path` on a thread of its own, so that the caller goes on: on some
    file systems (this project's CI machine's) each directory removed takes milliseconds, and
    the unpacked FMUs' took longer than the flight. The interpreter waits for the thread before
    it exits."""
    threading.Thread(target=shutil.rmtree, args=(path,), kwargs={"ignore_errors": True},
                     name="flightfmu-runner-cleanup").start()


def simulate(master: Master, start: float, stop: float, h: float, algorithm: str,
             overrides: list[tuple[str, Any]], record: Iterable[str] | None, progress: bool,
             real_time: float | None = None, scales: dict[str, float] | None = None) -> np.ndarray:
    """Runs `master` from `start` to `stop` in steps of `h` (held to the wall clock times
    `real_time` when given); a RunError carries the rows so far."""
    recorder = Recorder(master, record)
    values = master.start_values(overrides)
    now, later = parse_scales(scales, start)
    for target in list(now) + [target for _, target, _ in later]:
        master.scaled_link(target)  # a mistake found before any FMU is called
    n = max(1, math.ceil((stop - start) / h - 1e-9))
    recorder.allocate(n + 1)
    bar = pacer = None
    try:
        master.set_up(start, stop, values)
        master.initialize(values, now)
        recorder.start(master.start_steps(recorder.extra))
        recorder.record(0, start)
        bar = Progress(progress, stop)
        # The bar is updated about every 1/1000 of the run (it redraws at most 5 times a second).
        every = max(1, n // 1000)
        step, record = master.step, recorder.record
        if real_time is not None:
            pacer = Pacer(real_time, start)
        for k in range(n):
            t = start + k * h
            while later and later[0][0] <= t + 1e-9 * h:
                _, target, factor = later.pop(0)
                master.scale({target: factor}, master.exchange.values)
            if k < n - 1:
                step(t, h, algorithm)
                record(k + 1, start + (k + 1) * h)
                if pacer:
                    pacer.wait(start + (k + 1) * h)
                if k % every == every - 1:
                    bar.update((k + 1) / n, t + h)
            else:
                # The last step ends at stop: shortened when stop is not on the grid.
                last = stop - t if abs(stop - t - h) > 1e-9 * h else h
                step(t, last, algorithm)
                record(k + 1, stop)
                if pacer:
                    pacer.wait(stop)
                bar.update(1.0, t + last, force=bar.shown)
        bar.close()
        if pacer:
            print(pacer.summary(), file=sys.stderr)
        master.terminate()
    except RunError as e:
        if bar is not None:
            bar.close()
        if pacer:
            print(pacer.summary(), file=sys.stderr)
        raise RunError(str(e), recorder.results()) from None
    return recorder.results()


def simulate_native(master: Master, native: Native, start: float, stop: float, h: float, algorithm: str,
                    overrides: list[tuple[str, Any]], record: Iterable[str] | None, progress: bool,
                    timing: bool = False) -> np.ndarray:
    """:func:`simulate` by the native engine: the same calls, rows and errors."""
    recorder = Recorder(master, record)
    values = master.start_values(overrides)
    n = max(1, math.ceil((stop - start) / h - 1e-9))
    bar = Progress(progress, stop)
    try:
        return native.run(recorder, values, start, stop, h, n, algorithm, bar, timing)
    finally:
        bar.close()


def parse_scales(scales: dict[str, Any] | None, start: float) -> tuple[dict[str, float], list]:
    """`scales` ({"C.v": k or "k" or "k@T"}) as those applied at initialization and a list of
    (T, "C.v", k) applied at the first communication point at or after T, in time order."""
    now, later = {}, []
    for target, text in (scales or {}).items():
        factor, _, at = str(text).partition("@")
        try:
            k, t = float(factor), float(at) if at else start
        except ValueError:
            raise RunError(f"--scale {target}={text}: write C.v=K or C.v=K@T, K and T numbers") from None
        if t <= start:
            now[target] = k
        else:
            later.append((t, target, k))
    return now, sorted(later)


def parse_overrides(items: Iterable[str] | dict | None) -> list[tuple[str, Any]]:
    if items is None:
        return []
    if isinstance(items, dict):
        return list(items.items())
    result = []
    for item in items:
        target, sep, value = item.partition("=")
        if not sep:
            raise RunError(f"--set {item}: write component.variable=value")
        result.append((target.strip(), value.strip()))
    return result
