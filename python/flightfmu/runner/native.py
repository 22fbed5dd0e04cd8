"""The native engine: the master loop of :mod:`.master` in Rust (the ``engine/`` crate), called
through ctypes, which releases the GIL during the call, so that threads fly in parallel.

FMI 2.0 only: a system with an FMI 3.0 component is refused with engine="native" (a RunError
naming the component) and flown by the Python engine with engine="auto".

The Python side stays the one reader of the SSD: :class:`.master.Master` resolves the system
(the components, their connections and order, what each step reads), :meth:`Master.start_values`
the bindings and ``--set`` values, :class:`.recorder.Recorder` the columns; the library gets
them and makes the FMI calls the Python engine makes, in the same order with the same values
(fmpy's logger proxy formats the FMUs' messages for both), and fills numpy arrays with the
rows. The results, the RunError texts and the warnings are made here from what it reports, as
:mod:`.component` makes them, so that both engines give the same bytes.

The library is in ``native/<platform>/`` beside this file (``cargo xtask demo | dist | test``
build it there; ``FLIGHTFMU_ENGINE`` names another), ``platform`` as the FMUs' binaries
name it (linux64, win64, darwin64, aarch64-linux).
"""

from __future__ import annotations

import ctypes
import os
import pathlib
import platform
import signal
import threading
import warnings
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_int64, c_size_t, c_uint, c_void_p
from typing import Any

import fmpy
import numpy as np
from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

from .component import base_type
from .errors import RunError, RunWarning

VERSION = 1
KINDS = {"Real": 0, "Integer": 1, "Boolean": 2, "String": 3}
PROGRESS = ctypes.CFUNCTYPE(c_int, c_int64, c_double, c_int)
# The platform's folder, as xtask names it (flightfmu::fmi::PLATFORMS), and the library's name.
PLATFORM = {("Linux", "x86_64"): "linux64", ("Linux", "aarch64"): "aarch64-linux", ("Windows", "AMD64"): "win64",
            ("Darwin", "x86_64"): "darwin64", ("Darwin", "arm64"): "darwin64"}.get(
    (platform.system(), platform.machine()), f"{platform.system()}-{platform.machine()}")
LIBRARY_NAME = {"win64": "flightfmu_engine.dll", "darwin64": "libflightfmu_engine.dylib"}.get(
    PLATFORM, "libflightfmu_engine.so")

_library = None
_lock = threading.Lock()


def library_path() -> str:
    return os.environ.get("FLIGHTFMU_ENGINE") or os.path.join(os.path.dirname(__file__), "native", PLATFORM,
                                                               LIBRARY_NAME)


def library():
    """The native library, loaded once; None where it is not built."""
    global _library
    with _lock:
        if _library is None:
            path = library_path()
            if not os.path.isfile(path):
                return None
            lib = ctypes.CDLL(path)
            if lib.ffe_version() != VERSION:
                raise RunError(f"{path} is version {lib.ffe_version()} of the native engine, not {VERSION}: rebuild it")
            _declare(lib)
            _library = lib
        return _library


def available() -> bool:
    return library() is not None


def _declare(lib):
    sys_ = c_void_p
    for name, res, args in [
        ("ffe_logger", c_void_p, []),
        ("ffe_new", sys_, [c_void_p]),
        ("ffe_drop", None, [sys_]),
        ("ffe_add_component", c_int, [sys_, c_char_p, c_char_p, c_char_p, c_char_p]),
        ("ffe_add_link", c_int, [sys_, c_int, c_int, c_uint, c_int, c_uint, c_double, c_double]),
        ("ffe_add_read", c_int, [sys_, c_int, c_int, c_uint, c_int]),
        ("ffe_set_order", c_int, [sys_, POINTER(c_int), c_size_t]),
        ("ffe_clear_run", None, [sys_]),
        ("ffe_add_start", c_int, [sys_, c_int, c_int, c_uint, c_int, c_double, c_int64, c_char_p]),
        ("ffe_add_column", c_int, [sys_, c_int, c_int, c_uint]),
        ("ffe_run", c_int, [sys_, c_double, c_double, c_double, c_size_t, c_int, c_void_p, c_void_p, c_void_p,
                            c_void_p, POINTER(c_size_t), PROGRESS, c_int]),
        ("ffe_width", c_int, [sys_, c_int]),
        ("ffe_rows", c_int64, [sys_]),
        ("ffe_do_step_seconds", c_double, [sys_]),
        ("ffe_free_instances", None, [sys_, c_int]),
        ("ffe_fatal", c_int, [sys_, c_int]),
        ("ffe_failure", c_char_p, [sys_, POINTER(c_int), POINTER(c_double), POINTER(c_int), POINTER(c_int)]),
        ("ffe_failure_logged", c_char_p, [sys_, c_int]),
        ("ffe_events", c_int, [sys_]),
        ("ffe_event", c_char_p, [sys_, c_int, POINTER(c_int), c_char_p, POINTER(c_double), POINTER(c_int64)]),
    ]:
        f = getattr(lib, name)
        f.restype, f.argtypes = res, args


def logger_proxy(lib) -> int:
    """fmpy's proxy, which formats each message and passes it to the engine's logger: made the
    proxy's target again before each run (the Python engine's masters point it at theirs)."""
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = ctypes.cast(c_void_p(lib.ffe_logger()), fmi2CallbackLoggerTYPE)
    try:
        from fmpy.logging import addLoggerProxy
        addLoggerProxy(byref(callbacks))
    except ImportError:  # pragma: no cover - without it the messages are the bare formats
        pass
    return ctypes.cast(callbacks.logger, c_void_p).value


def _text(b: bytes | None) -> str:
    return b.decode("utf-8", "replace") if b is not None else ""


class Native:
    """A system of the Python master, in the native library: built once, flown run after run."""

    @staticmethod
    def check_built():
        if library() is None:
            raise RunError(f"the native engine is not built for {PLATFORM} ({library_path()}): "
                           "`cargo xtask demo` or `cargo xtask dist` builds it")

    def __init__(self, master):
        for comp in master.components.values():
            if comp.version != "2.0":
                raise RunError(f"component {comp.name}: {comp.md.modelName} is FMI {comp.md.fmiVersion}; the native "
                               "engine flies FMI 2.0 FMUs only: fly the system with engine='python' (or 'auto', "
                               "which picks it)")
        self.check_built()
        self.lib = lib = library()
        self.do_step_seconds = None
        self.master = master
        self.names = list(master.components)
        self.handle = lib.ffe_new(c_void_p(logger_proxy(lib)))
        index = {n: i for i, n in enumerate(self.names)}
        for name, comp in master.components.items():
            binaries = os.path.abspath(os.path.join(comp.unzip_dir, "binaries", fmpy.platform))
            path = os.path.join(binaries, comp.md.coSimulation.modelIdentifier + fmpy.sharedLibraryExtension)
            resources = pathlib.Path(comp.unzip_dir, "resources").as_uri()
            self._check(lib.ffe_add_component(self.handle, path.encode(), name.encode("utf-8"),
                                              comp.md.guid.encode("utf-8"), resources.encode("utf-8")) >= 0)
        for name in self.names:
            for link in master.links[name]:
                self._check(lib.ffe_add_link(self.handle, index[name], KINDS[link.kind], link.target_vr,
                                             index[link.source.name], link.source_vr, link.factor, link.offset) == 0)
            for kind, vrs in master.read[name].items():
                for vr in vrs:
                    self._check(lib.ffe_add_read(self.handle, index[name], KINDS[kind], vr, 0) == 0)
        order = (c_int * len(master.order))(*(index[c.name] for c in master.order))
        self._check(lib.ffe_set_order(self.handle, order, len(master.order)) == 0)
        self.index = index

    def _check(self, ok: bool):
        if not ok:
            raise RunError("the native engine refused the system the runner resolved")

    def run(self, recorder, values: dict[str, list[tuple[Any, Any, str]]], start: float, stop: float, h: float,
            n: int, algorithm: str, progress_bar, timing: bool = False) -> np.ndarray:
        """A run as :func:`.simulation.simulate` flies it; the rows as :meth:`Recorder.results`
        gives them. Raises RunError with the rows so far, KeyboardInterrupt on Ctrl-C."""
        lib, h_ = self.lib, self.handle
        lib.ffe_clear_run(h_)
        for name, by_kind in recorder.extra.items():
            for kind, vrs in by_kind.items():
                for vr in vrs:
                    self._check(lib.ffe_add_read(h_, self.index[name], KINDS[kind], vr, 1) == 0)
        for name, items in values.items():
            for v, value, _ in items:
                kind = base_type(v)
                real = float(value) if kind == "Real" else 0.0
                integer = int(value) if kind in ("Integer", "Boolean") else 0
                text = str(value).encode("utf-8") if kind == "String" else None
                self._check(lib.ffe_add_start(h_, self.index[name], KINDS[kind], v.valueReference,
                                              int(v.causality == "input"), real, integer, text) == 0)
        for comp, v in recorder.columns:
            self._check(lib.ffe_add_column(h_, self.index[comp.name], KINDS[base_type(v)], v.valueReference) == 0)
        # Every column a Real: the rows go straight into the results (time first, as in
        # Recorder); else each type's columns into an array of their own, put together after.
        stores = [np.zeros((n + 1, lib.ffe_width(h_, k)), dtype=dtype)
                  for k, dtype in ((0, np.float64), (1, np.int32), (2, np.int32))]
        if recorder.in_place:
            rows = np.zeros(n + 1, dtype=recorder.dtype)
            width = len(recorder.columns) + 1
            times_at, reals_at = rows.ctypes.data, rows.ctypes.data + 8
            strides = (c_size_t * 4)(width, width, 0, 0)
        else:
            rows, times = None, np.zeros(n + 1, dtype=np.float64)
            times_at, reals_at = times.ctypes.data, stores[0].ctypes.data
            strides = (c_size_t * 4)(1, *(s.shape[1] for s in stores))

        # The progress bar, and Ctrl-C: on the main thread a SIGINT handler notes it, and the
        # next callback (about every n/1000 steps, at most every 20 ms) stops the loop.
        interrupted = []
        main = threading.current_thread() is threading.main_thread()
        callback = None
        if progress_bar.on or main:
            def tick(done, t, last):
                if interrupted:
                    return 1
                if last:
                    progress_bar.update(1.0, t, force=progress_bar.shown)
                else:
                    progress_bar.update(done / n, t)
                return 0
            callback = PROGRESS(tick)
        previous = None
        if main:
            try:
                previous = signal.signal(signal.SIGINT, lambda *_: interrupted.append(True))
            except ValueError:  # pragma: no cover - not the main interpreter
                previous = None
        logger_proxy(lib)
        try:
            status = lib.ffe_run(h_, start, stop, h, n, int(algorithm == "jacobi"), times_at, reals_at,
                                 stores[1].ctypes.data, stores[2].ctypes.data, strides,
                                 callback if callback is not None else PROGRESS(), int(timing))
        finally:
            if previous is not None:
                signal.signal(signal.SIGINT, previous)
        self.do_step_seconds = lib.ffe_do_step_seconds(h_) if timing else None
        for i, name in enumerate(self.names):
            if lib.ffe_fatal(h_, i) == 1:
                self.master.components[name].fatal = True
        self.give_warnings()
        if status == 2 or interrupted:
            raise KeyboardInterrupt
        done = lib.ffe_rows(h_)
        rows = rows[:done] if rows is not None else self.results(recorder, times, stores, done)
        if status != 0:
            raise RunError(self.failure(), rows)
        return rows

    def results(self, recorder, times, stores, done: int) -> np.ndarray:
        rows = np.zeros(done, dtype=recorder.dtype)
        names = rows.dtype.names
        rows["time"] = times[:done]
        seen = [0, 0, 0]
        for j, (_, v) in enumerate(recorder.columns):
            k = KINDS[base_type(v)]
            column = stores[k][:done, seen[k]]
            seen[k] += 1
            rows[names[j + 1]] = column != 0 if rows.dtype[j + 1] == bool else column
        return rows

    def failure(self) -> str:
        """The RunError's text, as :meth:`Component.error` writes it."""
        component, time, has_time, logged = c_int(), c_double(), c_int(), c_int()
        what = _text(self.lib.ffe_failure(self.handle, byref(component), byref(time), byref(has_time), byref(logged)))
        name = self.names[component.value] if 0 <= component.value < len(self.names) else "the native engine"
        if not has_time.value:
            return f"{name}: {what}"
        text = f"{name}: {what} at t = {time.value:.6g} s"
        messages = [_text(self.lib.ffe_failure_logged(self.handle, i)) for i in range(logged.value)]
        if messages:
            text += "; the FMU logged:\n  " + "\n  ".join(messages)
        return text

    def give_warnings(self):
        """The warnings the run reported, in order, as :meth:`Component.report_warnings` and
        :meth:`Component.report_repetitions` word them."""
        lib, h_ = self.lib, self.handle
        component, time, count = c_int(), c_double(), c_int64()
        function = ctypes.create_string_buffer(64)
        for i in range(lib.ffe_events(h_)):
            text = _text(lib.ffe_event(h_, i, byref(component), function, byref(time), byref(count)))
            name = self.names[component.value]
            if count.value == 1 and function.value:
                warnings.warn(RunWarning(f"{name}: {text} (fmi2Warning in {function.value.decode()} "
                                         f"at t = {time.value:.6g} s)"))
            else:
                warnings.warn(RunWarning(f"{name}: {text} (fmi2Warning, {count.value} times in all)"))

    def free(self, keep_libraries: bool):
        """Frees the instances (the libraries too, unless `keep_libraries`), with the warnings
        of how often each came."""
        if self.handle is None:
            return
        self.lib.ffe_free_instances(self.handle, int(keep_libraries))
        self.give_warnings()

    def close(self):
        if self.handle is not None:
            self.lib.ffe_drop(self.handle)
            self.handle = None
