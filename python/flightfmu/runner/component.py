"""One FMU instance of a system: its model description, its logger's messages, typed gets and
sets, and every FMI call turned into a RunError (failure) or RunWarning (fmi2Warning).

Logging. Every instance is instantiated with ``loggingOn``, because some FMUs (pythonfmu's, for
one) log the reason of a failure only then; the runner does its own filtering: messages with
status fmi2Warning, fmi2Discard, fmi2Error or fmi2Fatal are what a failure's RunError shows (or
a RunWarning, for a warning in a call that succeeds); fmi2OK messages (debug categories: events,
traces) are shown only when a failure came with nothing else. The last ``KEPT_MESSAGES``
messages are kept, so a long run's memory stays flat.

After an FMU returns fmi2Fatal nothing more is called on it, not even ``fmi2FreeInstance``
(FMI 2.0 allows no further call): its library stays loaded until the process ends.
"""

from __future__ import annotations

import ctypes
import os
import warnings
from collections import deque
from typing import Any

import fmpy
import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions

from .errors import RunError, RunWarning, with_article
from .ssd import ComponentSpec, parse_value

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
FATAL = 4
KEPT_MESSAGES = 200
# fmpy's wrappers, as fmpy defines them (before any test replaces one): see Component.raw.
FMPY_WRAPPERS = {name: getattr(FMU2Slave, name) for name in
                 ("setReal", "setInteger", "setBoolean", "getReal", "getInteger", "getBoolean", "doStep")}


class Component:
    """One FMU instance with its logger, and the value references it exchanges."""

    def __init__(self, spec: ComponentSpec, unzip_dir: str):
        self.name = spec.name
        if not os.path.isfile(spec.source):
            raise RunError(f"component {self.name}: its FMU {spec.uri or spec.source} (the source the SSD names) "
                           "does not exist")
        try:
            self.md = read_model_description(spec.source, validate=False)
        except Exception as e:
            raise RunError(f"component {self.name}: cannot read the model description of {spec.uri or spec.source}: "
                           f"{e}") from None
        if not (self.md.fmiVersion or "").startswith("2.") or self.md.coSimulation is None:
            raise RunError(f"component {self.name}: {os.path.basename(spec.source)} is FMI {self.md.fmiVersion}"
                           f"{'' if self.md.coSimulation else ' without Co-Simulation'}; the runner runs FMI 2.0 Co-Simulation FMUs")
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.units = {u.name: u for u in self.md.unitDefinitions}
        # The latest messages the FMU logged, each (serial number, status, text).
        self.messages: deque[tuple[int, int, str]] = deque(maxlen=KEPT_MESSAGES)
        self.logged = 0  # how many messages the FMU logged in all
        self.fatal = False  # the FMU returned fmi2Fatal: nothing more may be called on it
        self.new_warnings: list[str] = []  # fmi2Warning messages not yet reported
        self.warned: dict[str, int] = {}  # every fmi2Warning message reported: how often it came
        self.unzip_dir = extract(spec.source, unzip_dir, include=needed)
        self.fmu: FMU2Slave | None = None
        self.time = 0.0
        # Filled by the master: what this component reads from its sources.
        self.inputs: dict[str, list] = {}

    def variable(self, name: str, what: str):
        v = self.variables.get(name)
        if v is None:
            raise RunError(f"{what}: {self.name} ({self.md.modelName}) has no variable {name}")
        return v

    def unit(self, v) -> str | None:
        return v.unit or (v.declaredType.unit if v.declaredType is not None else None)

    def log(self, status: int, category: bytes | None, message: bytes | None):
        text = message.decode("utf-8", "replace") if message else ""
        label = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        self.messages.append((self.logged, status,
                              f"[{label}] {category.decode('utf-8', 'replace') if category else ''}: {text}"))
        self.logged += 1
        if status == 1:  # fmi2Warning
            self.new_warnings.append(text)

    def instantiate(self, callbacks: fmi2CallbackFunctions):
        """A new instance, in the library loaded before when it was kept (:meth:`free`), with
        nothing of an earlier instance's messages and warnings."""
        if self.fmu is None:
            self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                                 modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
        self.messages.clear()
        self.fatal = False
        self.new_warnings.clear()
        self.warned.clear()
        # Logging on, so that every FMU explains its failures; the runner filters (see above).
        self.call("fmi2Instantiate", lambda: self.fmu.instantiate(callbacks=callbacks, loggingOn=True))

    def call(self, function: str, f):
        """Calls the FMU; a failure becomes a RunError with what the FMU logged, a warning it
        logged during a call that succeeds a RunWarning. After fmi2Fatal, nothing is called."""
        if self.fatal:
            raise self.not_called(function)
        before = self.logged
        self.new_warnings.clear()
        try:
            result = f()
        except FMICallException as e:
            raise self.failed(function, e.status, before) from None
        except Exception as e:
            self.new_warnings.clear()
            raise self.error(f"{function} failed: {e}", before) from None
        if self.new_warnings:
            self.report_warnings(function)
        return result

    def raw(self, function: str, wrapper: str):
        """The FMU's C function `function` for the communication steps (:mod:`.exchange`), when
        the instance is fmpy's own FMU2Slave with fmpy's `wrapper` method and no call logger;
        else None, and the wrapper is called (a test's instrumented or stand-in slave sees every
        call). The function returns the fmi2Status and has no argument types: the caller passes
        a ctypes object of the C type for every argument, which spares ctypes converting them
        at each call (about half the cost of a call)."""
        fmu = self.fmu
        if (not isinstance(fmu, FMU2Slave) or getattr(type(fmu), wrapper, None) is not FMPY_WRAPPERS.get(wrapper)
                or getattr(fmu, "fmiCallLogger", None) is not None or getattr(fmu, "dll", None) is None):
            return None
        f = fmu.dll[function]  # a function object of its own: fmpy's keeps its argument types
        f.restype = ctypes.c_int
        return f

    def not_called(self, function: str) -> RunError:
        return RunError(f"{self.name}: {function} not called: the FMU returned fmi2Fatal before")

    def failed(self, function: str, status: int, since: int) -> RunError:
        """The RunError of `function` returning `status` (fmi2Discard or worse)."""
        self.new_warnings.clear()  # they are in the error's text
        self.fatal = status == FATAL
        label = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        return self.error(f"{function} returned {label}", since)

    def report_warnings(self, function: str):
        """A RunWarning for each fmi2Warning message logged by the last call, the first time it
        comes (`warned` counts the repetitions, for :meth:`report_repetitions`)."""
        for text in self.new_warnings:
            self.warned[text] = self.warned.get(text, 0) + 1
            if self.warned[text] == 1:
                warnings.warn(RunWarning(f"{self.name}: {text} (fmi2Warning in {function} at t = {self.time:.6g} s)"))
        self.new_warnings.clear()

    def report_repetitions(self):
        """How often each warning came, once at the end of a run."""
        for text, count in self.warned.items():
            if count > 1:
                warnings.warn(RunWarning(f"{self.name}: {text} (fmi2Warning, {count} times in all)"))
        self.warned.clear()

    def error(self, what: str, since: int = 0) -> RunError:
        """A RunError for `what`, with the messages logged since serial number `since`: those of
        status fmi2Warning and above, or, when there are none, the debug ones."""
        recent = [(status, text) for serial, status, text in self.messages if serial >= since]
        logged = [text for status, text in recent if status != 0] or [text for _, text in recent[-20:]]
        text = f"{self.name}: {what} at t = {self.time:.6g} s"
        if logged:
            text += "; the FMU logged:\n  " + "\n  ".join(logged)
        return RunError(text)

    def set_values(self, by_type: dict[str, tuple[list[int], list]]):
        for kind, (vrs, values) in by_type.items():
            if not vrs:
                continue
            if kind == "Real":
                self.call("fmi2SetReal", lambda: self.fmu.setReal(vrs, values))
            elif kind in ("Integer", "Enumeration"):
                self.call("fmi2SetInteger", lambda: self.fmu.setInteger(vrs, values))
            elif kind == "Boolean":
                self.call("fmi2SetBoolean", lambda: self.fmu.setBoolean(vrs, values))
            else:
                self.call("fmi2SetString", lambda: self.fmu.setString(vrs, [str(v) for v in values]))

    def get_values(self, kind: str, vrs: list[int]) -> list:
        if not vrs:
            return []
        if kind == "Real":
            return self.call("fmi2GetReal", lambda: self.fmu.getReal(vrs))
        if kind in ("Integer", "Enumeration"):
            return self.call("fmi2GetInteger", lambda: self.fmu.getInteger(vrs))
        if kind == "Boolean":
            return self.call("fmi2GetBoolean", lambda: self.fmu.getBoolean(vrs))
        return [s.decode("utf-8") if isinstance(s, bytes) else s
                for s in self.call("fmi2GetString", lambda: self.fmu.getString(vrs))]

    def free(self, keep_library: bool = False):
        """Frees the instance and unloads its library, or, with `keep_library`, only frees the
        instance, for the next :meth:`instantiate`. After fmi2Fatal nothing is called and the
        library stays loaded (with the instance) until the process ends."""
        if self.fmu is None:
            return
        if self.fatal:
            self.fmu = None  # FMI 2.0 allows no call after fmi2Fatal, not even fmi2FreeInstance
            return
        try:
            if keep_library:
                if self.fmu.component is not None:
                    self.fmu.fmi2FreeInstance(self.fmu.component)
                    self.fmu.component = None
                return
            if self.fmu.component is not None:
                self.fmu.freeInstance()  # frees the library too
            else:
                self.fmu.freeLibrary()
        except Exception:
            if keep_library:  # an instance that could not be freed: none of it is used again
                self.fmu = None
            return
        self.fmu = None


def needed(name: str) -> bool:
    """Whether the instance needs the FMU's file `name`: not its documentation, sources or
    other platforms' binaries (an FMU of ours carries four platforms' libraries)."""
    if name.startswith(("documentation/", "sources/")):
        return False
    return not name.startswith("binaries/") or name.startswith(f"binaries/{fmpy.platform}/")


def typed(v, value: Any, what: str) -> Any:
    """`value` (text from the command line, or a Python value) as the variable's type."""
    kind = v.type
    if isinstance(value, str) and kind != "String":
        return parse_value(kind, value, what)
    try:
        if kind == "Real":
            if isinstance(value, bool):
                raise TypeError
            return float(value)
        if kind in ("Integer", "Enumeration"):
            if isinstance(value, bool) or int(value) != value:
                raise TypeError
            return int(value)
        if kind == "Boolean":
            if isinstance(value, (bool, np.bool_)) or value in (0, 1):
                return bool(value)
            raise TypeError
        return str(value)
    except (TypeError, ValueError):
        raise RunError(f"{what}: {value!r} is not {with_article(kind)}") from None


def base_type(v) -> str:
    """How a variable is exchanged: an Enumeration as an Integer."""
    return "Integer" if v.type == "Enumeration" else v.type


def base_unit(unit) -> tuple:
    b = unit.baseUnit
    return (b.kg, b.m, b.s, b.A, b.K, b.mol, b.cd, b.rad) if b is not None else None
