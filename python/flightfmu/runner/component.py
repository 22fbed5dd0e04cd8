"""One FMU instance of a system: its model description, its logger's messages, typed gets and
sets, and every FMI call turned into a RunError (failure) or RunWarning (a warning status).

One interface for both FMI versions. :func:`open_component` reads the model description and
returns a :class:`Component` of its version: :class:`Component2` (FMI 2.0, fmpy's FMU2Slave)
or :class:`Component3` (FMI 3.0 Co-Simulation, fmpy's FMU3Slave). The master calls only what
:class:`Component` declares (instantiate, setup_experiment, enter/exit_initialization,
set_values/get_values by base type, do_step, get/set/free_state, terminate, free) and never
asks the version; :mod:`.exchange` takes each version's C functions for the steps from
:meth:`Component.transfer` and :meth:`Component.stepper`. Variables are exchanged by base
type, ``Real``, ``Integer``, ``Boolean``, ``String`` (:func:`base_type`): an FMI 3.0
``Float64`` is a Real, an ``Int32`` an Integer, so an FMI 2.0 output drives an FMI 3.0 input
of the same base type. FMI 3.0 variables of the other types (Float32, the other integers,
Enumeration, Binary, Clock) are not exchanged: naming one is a RunError.

FMI 3.0: ``fmi3InstantiateCoSimulation`` with eventModeUsed and earlyReturnAllowed false (no
Event Mode, no early return; the FMU's intermediate update is not asked for), the start and
stop time given to ``fmi3EnterInitializationMode`` (tolerance undefined, as
``fmi2SetupExperiment`` gets it), ``fmi3DoStep`` with its out-arguments: an FMU that asks to
terminate the simulation or returns early stops the run with a RunError. Each instance has a
logger callback of its own (FMI 3.0's gets no instance name; its messages come formatted).

Logging. Every instance is instantiated with ``loggingOn``, because some FMUs (pythonfmu's, for
one) log the reason of a failure only then; the runner does its own filtering: messages with
status Warning, Discard, Error or Fatal are what a failure's RunError shows (or a RunWarning,
for a warning in a call that succeeds); OK messages (debug categories: events, traces) are
shown only when a failure came with nothing else. The last ``KEPT_MESSAGES`` messages are
kept, so a long run's memory stays flat.

After an FMU returns Fatal nothing more is called on it, not even its FreeInstance (FMI 2.0 and
3.0 allow no further call): its library stays loaded until the process ends.
"""

from __future__ import annotations

import ctypes
import os
import warnings
from collections import deque
from typing import Any, Callable

import fmpy
import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions
from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Float64

from .errors import RunError, RunWarning, with_article
from .ssd import ComponentSpec, parse_value

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
FATAL = 4
KEPT_MESSAGES = 200
# fmpy's wrappers, as fmpy defines them (before any test replaces one): see Component2.raw.
FMPY_WRAPPERS = {name: getattr(FMU2Slave, name) for name in
                 ("setReal", "setInteger", "setBoolean", "getReal", "getInteger", "getBoolean", "doStep")}
FMPY_WRAPPERS3 = {name: getattr(FMU3Slave, name) for name in
                  ("setFloat64", "setInt32", "getFloat64", "getInt32", "doStep")}
# The base types (what the master exchanges) of the variable types; any other is not exchanged.
BASE_TYPES = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean",
              "String": "String", "Float64": "Real", "Int32": "Integer"}
# FMI 3.0: the type of each base type's functions (fmi3GetFloat64, ...), and the variable types exchanged.
FMI3_TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}


def open_component(spec: ComponentSpec, unzip_dir: str) -> Component:
    """The component of `spec`, of its FMU's FMI version (2.0 or 3.0, Co-Simulation)."""
    if not os.path.isfile(spec.source):
        raise RunError(f"component {spec.name}: its FMU {spec.uri or spec.source} (the source the SSD names) "
                       "does not exist")
    try:
        md = read_model_description(spec.source, validate=False)
    except Exception as e:
        raise RunError(f"component {spec.name}: cannot read the model description of {spec.uri or spec.source}: "
                       f"{e}") from None
    version = md.fmiVersion or ""
    kind = Component2 if version.startswith("2.") else Component3 if version.startswith("3.") else None
    if kind is None or md.coSimulation is None:
        raise RunError(f"component {spec.name}: {os.path.basename(spec.source)} is FMI {md.fmiVersion}"
                       f"{'' if md.coSimulation else ' without Co-Simulation'}; the runner runs FMI 2.0 and 3.0 "
                       "Co-Simulation FMUs")
    return kind(spec, md, unzip_dir)


class Component:
    """One FMU instance with its logger, and the value references it exchanges; the
    version-neutral part (a subclass per FMI version makes the calls)."""

    version = ""  # "2.0" or "3.0"
    prefix = ""  # "fmi2" or "fmi3": the FMI functions' names in messages

    def __init__(self, spec: ComponentSpec, md, unzip_dir: str):
        self.name = spec.name
        self.md = md
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.units = {u.name: u for u in self.md.unitDefinitions}
        # The latest messages the FMU logged, each (serial number, status, text).
        self.messages: deque[tuple[int, int, str]] = deque(maxlen=KEPT_MESSAGES)
        self.logged = 0  # how many messages the FMU logged in all
        self.fatal = False  # the FMU returned Fatal: nothing more may be called on it
        self.new_warnings: list[str] = []  # Warning messages not yet reported
        self.warned: dict[str, int] = {}  # every Warning message reported: how often it came
        self.unzip_dir = extract(spec.source, unzip_dir, include=needed)
        self.fmu = None
        self.time = 0.0
        # Filled by the master: what this component reads from its sources.
        self.inputs: dict[str, list] = {}

    def exchanges(self, v) -> bool:
        """Whether the runner exchanges variable `v` (its type has a base type)."""
        return v.type in BASE_TYPES

    def variable(self, name: str, what: str):
        v = self.variables.get(name)
        if v is None:
            raise RunError(f"{what}: {self.name} ({self.md.modelName}) has no variable {name}")
        if not self.exchanges(v):
            raise RunError(self.not_exchanged(v, what))
        return v

    def not_exchanged(self, v, what: str) -> str:
        return (f"{what}: {self.name}.{v.name} is {with_article(v.type)}, which the runner does not exchange "
                f"(FMI {self.version}: {', '.join(FMI3_TYPES.values())})")

    def unit(self, v) -> str | None:
        return v.unit or (v.declaredType.unit if v.declaredType is not None else None)

    def log(self, status: int, category: bytes | None, message: bytes | None):
        text = message.decode("utf-8", "replace") if message else ""
        label = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        self.messages.append((self.logged, status,
                              f"[{label}] {category.decode('utf-8', 'replace') if category else ''}: {text}"))
        self.logged += 1
        if status == 1:  # Warning
            self.new_warnings.append(text)

    def _fresh(self):
        """Nothing of an earlier instance's messages and warnings."""
        self.messages.clear()
        self.fatal = False
        self.new_warnings.clear()
        self.warned.clear()

    def function(self, what: str) -> str:
        """The FMI function's name: "fmi2DoStep", "fmi3DoStep", ..."""
        return self.prefix + what

    def typed_function(self, direction: str, kind: str) -> str:
        """The name of the Get or Set function (`direction`) of base type `kind`: "fmi2GetReal"."""
        return self.function(direction + kind)

    def call(self, function: str, f):
        """Calls the FMU; a failure becomes a RunError with what the FMU logged, a warning it
        logged during a call that succeeds a RunWarning. After Fatal, nothing is called."""
        if self.fatal:
            raise self.not_called(function)
        before = self.logged
        self.new_warnings.clear()
        try:
            result = f()
        except FMICallException as e:
            raise self.failed(function, e.status, before) from None
        except RunError:
            raise
        except Exception as e:
            self.new_warnings.clear()
            raise self.error(f"{function} failed: {e}", before) from None
        if self.new_warnings:
            self.report_warnings(function)
        return result

    def not_called(self, function: str) -> RunError:
        return RunError(f"{self.name}: {function} not called: the FMU returned {self.prefix}Fatal before")

    def failed(self, function: str, status: int, since: int) -> RunError:
        """The RunError of `function` returning `status` (Discard or worse)."""
        self.new_warnings.clear()  # they are in the error's text
        self.fatal = status == FATAL
        label = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        return self.error(f"{function} returned {label}", since)

    def report_warnings(self, function: str):
        """A RunWarning for each Warning message logged by the last call, the first time it
        comes (`warned` counts the repetitions, for :meth:`report_repetitions`)."""
        for text in self.new_warnings:
            self.warned[text] = self.warned.get(text, 0) + 1
            if self.warned[text] == 1:
                warnings.warn(RunWarning(f"{self.name}: {text} ({self.prefix}Warning in {function} "
                                         f"at t = {self.time:.6g} s)"))
        self.new_warnings.clear()

    def report_repetitions(self):
        """How often each warning came, once at the end of a run."""
        for text, count in self.warned.items():
            if count > 1:
                warnings.warn(RunWarning(f"{self.name}: {text} ({self.prefix}Warning, {count} times in all)"))
        self.warned.clear()

    def error(self, what: str, since: int = 0) -> RunError:
        """A RunError for `what`, with the messages logged since serial number `since`: those of
        status Warning and above, or, when there are none, the debug ones."""
        recent = [(status, text) for serial, status, text in self.messages if serial >= since]
        logged = [text for status, text in recent if status != 0] or [text for _, text in recent[-20:]]
        text = f"{self.name}: {what} at t = {self.time:.6g} s"
        if logged:
            text += "; the FMU logged:\n  " + "\n  ".join(logged)
        return RunError(text)

    def checked_step(self, function: str, raw_step: Callable[[float, float], int]) -> Callable[[float, float], None]:
        """`raw_step(t, h)` (a C function's status) with the failures and warnings of :meth:`call`."""
        def do_step(t: float, h: float):
            if self.fatal:
                raise self.not_called(function)
            before = self.logged
            self.new_warnings.clear()
            try:
                status = raw_step(t, h)
            except RunError:
                raise
            except Exception as e:
                self.new_warnings.clear()
                raise self.error(f"{function} failed: {e}", before) from None
            if status > 1:
                raise self.failed(function, status, before)
            if self.new_warnings:
                self.report_warnings(function)
        return do_step

    # --- What each version implements ------------------------------------------------------

    def instantiate(self, callbacks: fmi2CallbackFunctions):
        """A new instance, in the library loaded before when it was kept (:meth:`free`), with
        nothing of an earlier instance's messages and warnings; `callbacks`: the master's FMI 2.0
        callbacks (its logger), which an FMI 2.0 instance takes."""
        raise NotImplementedError

    def setup_experiment(self, start: float, stop: float):
        """The experiment's start and stop time, before initialization mode."""
        raise NotImplementedError

    def enter_initialization(self):
        raise NotImplementedError

    def exit_initialization(self):
        raise NotImplementedError

    def set_values(self, by_type: dict[str, tuple[list[int], list]]):
        """Sets values by base type: {"Real": (vrs, values), ...}."""
        raise NotImplementedError

    def get_values(self, kind: str, vrs: list[int]) -> list:
        """The values of `vrs` of base type `kind`."""
        raise NotImplementedError

    def do_step(self, t: float, h: float):
        self.stepper()(t, h)

    def get_state(self):
        """The FMU's state now (an FMU with canGetAndSetFMUstate), for :meth:`set_state`."""
        raise NotImplementedError

    def set_state(self, state):
        raise NotImplementedError

    def free_state(self, state):
        raise NotImplementedError

    def terminate(self):
        self.call(self.function("Terminate"), self.fmu.terminate)

    def transfer(self, direction: str, kind: str, vrs, n: int, values) -> Callable[[], int] | None:
        """For the steps (:mod:`.exchange`): a call of the FMU's C function Get<kind> or
        Set<kind> (`direction` "Get" or "Set") of the ctypes array `vrs` (`n` value references)
        from or into `values` (a ctypes pointer to the base type's numpy values), returning the
        status; None when the wrappers must be called (:meth:`get_values`, :meth:`set_values`)."""
        return None

    def stepper(self) -> Callable[[float, float], None]:
        """DoStep(t, h) for the steps, with the failures and warnings of :meth:`call`."""
        raise NotImplementedError

    def _free_instance(self):
        raise NotImplementedError

    def free(self, keep_library: bool = False):
        """Frees the instance and unloads its library, or, with `keep_library`, only frees the
        instance, for the next :meth:`instantiate`. After Fatal nothing is called and the
        library stays loaded (with the instance) until the process ends."""
        if self.fmu is None:
            return
        if self.fatal:
            self.fmu = None  # FMI allows no call after Fatal, not even FreeInstance
            return
        try:
            if keep_library:
                if self.fmu.component is not None:
                    self._free_instance()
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


class Component2(Component):
    """An FMI 2.0 Co-Simulation instance, through fmpy's FMU2Slave."""

    version, prefix = "2.0", "fmi2"

    def instantiate(self, callbacks: fmi2CallbackFunctions):
        if self.fmu is None:
            self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                                 modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
        self._fresh()
        # Logging on, so that every FMU explains its failures; the runner filters (see above).
        self.call("fmi2Instantiate", lambda: self.fmu.instantiate(callbacks=callbacks, loggingOn=True))

    def setup_experiment(self, start: float, stop: float):
        self.call("fmi2SetupExperiment", lambda: self.fmu.setupExperiment(startTime=start, stopTime=stop))

    def enter_initialization(self):
        self.call("fmi2EnterInitializationMode", self.fmu.enterInitializationMode)

    def exit_initialization(self):
        self.call("fmi2ExitInitializationMode", self.fmu.exitInitializationMode)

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

    def transfer(self, direction: str, kind: str, vrs, n: int, values) -> Callable[[], int] | None:
        raw = self.raw(f"fmi2{direction}{kind}", f"{direction.lower()}{kind}")
        if raw is None:
            return None
        handle, n = ctypes.c_void_p(self.fmu.component), ctypes.c_size_t(n)
        return lambda: raw(handle, vrs, n, values)

    def stepper(self) -> Callable[[float, float], None]:
        raw = self.raw("fmi2DoStep", "doStep")
        if raw is None:
            def do_step_wrapped(t: float, h: float):
                self.call("fmi2DoStep", lambda: self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h))
            return do_step_wrapped
        handle, true, double = ctypes.c_void_p(self.fmu.component), ctypes.c_int(1), ctypes.c_double
        # noSetFMUStatePriorToCurrentPoint true, as fmpy's doStep passes it
        return self.checked_step("fmi2DoStep", lambda t, h: raw(handle, double(t), double(h), true))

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

    def get_state(self):
        return self.call("fmi2GetFMUstate", self.fmu.getFMUstate)

    def set_state(self, state):
        self.call("fmi2SetFMUstate", lambda: self.fmu.setFMUstate(state))

    def free_state(self, state):
        self.call("fmi2FreeFMUstate", lambda: self.fmu.freeFMUstate(state))

    def _free_instance(self):
        self.fmu.fmi2FreeInstance(self.fmu.component)


class Component3(Component):
    """An FMI 3.0 Co-Simulation instance, through fmpy's FMU3Slave: Float64, Int32, Boolean
    and String variables exchanged as Real, Integer, Boolean and String."""

    version, prefix = "3.0", "fmi3"

    def __init__(self, spec: ComponentSpec, md, unzip_dir: str):
        super().__init__(spec, md, unzip_dir)
        self.start, self.stop = 0.0, None
        # The logger callback (FMI 3.0 passes no instance name: one callback per instance).
        self.log_message = lambda environment, status, category, message: self.log(status, category, message)

    def exchanges(self, v) -> bool:
        return v.type in FMI3_TYPES.values()

    def typed_function(self, direction: str, kind: str) -> str:
        return self.function(direction + FMI3_TYPES.get(kind, kind))

    def instantiate(self, callbacks: fmi2CallbackFunctions | None = None):
        if self.fmu is None:
            self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                                 modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
        self._fresh()
        # No Event Mode, no early return; logging on, the runner filters (see above).
        self.call("fmi3InstantiateCoSimulation", lambda: self.fmu.instantiate(
            loggingOn=True, eventModeUsed=False, earlyReturnAllowed=False, logMessage=self.log_message))

    def setup_experiment(self, start: float, stop: float):
        self.start, self.stop = start, stop  # FMI 3.0 takes them in fmi3EnterInitializationMode

    def enter_initialization(self):
        self.call("fmi3EnterInitializationMode",
                  lambda: self.fmu.enterInitializationMode(tolerance=None, startTime=self.start, stopTime=self.stop))

    def exit_initialization(self):
        self.call("fmi3ExitInitializationMode", self.fmu.exitInitializationMode)

    def raw(self, function: str, wrapper: str):
        """As :meth:`Component2.raw`, for fmpy's FMU3Slave."""
        fmu = self.fmu
        if (not isinstance(fmu, FMU3Slave) or getattr(type(fmu), wrapper, None) is not FMPY_WRAPPERS3.get(wrapper)
                or getattr(fmu, "fmiCallLogger", None) is not None or getattr(fmu, "dll", None) is None):
            return None
        f = fmu.dll[function]
        f.restype = ctypes.c_int
        return f

    def transfer(self, direction: str, kind: str, vrs, n: int, values) -> Callable[[], int] | None:
        if kind not in ("Real", "Integer"):  # an fmi3Boolean is a byte, not the exchange's int32
            return None
        raw = self.raw(f"fmi3{direction}{FMI3_TYPES[kind]}", f"{direction.lower()}{FMI3_TYPES[kind]}")
        if raw is None:
            return None
        handle, n = ctypes.c_void_p(self.fmu.component), ctypes.c_size_t(n)
        return lambda: raw(handle, vrs, n, values, n)  # nValues = nValueReferences: no arrays

    def stepper(self) -> Callable[[float, float], None]:
        raw = self.raw("fmi3DoStep", "doStep")
        if raw is None:
            def do_step_wrapped(t: float, h: float):
                _, terminate, early, _ = self.call("fmi3DoStep", lambda: self.fmu.doStep(
                    currentCommunicationPoint=t, communicationStepSize=h))
                self._check_step(terminate, early)
            return do_step_wrapped
        handle, true, double = ctypes.c_void_p(self.fmu.component), fmi3Boolean(True), ctypes.c_double
        event, terminate, early, last = fmi3Boolean(), fmi3Boolean(), fmi3Boolean(), fmi3Float64()
        out = (ctypes.byref(event), ctypes.byref(terminate), ctypes.byref(early), ctypes.byref(last))

        def step(t: float, h: float) -> int:
            # noSetFMUStatePriorToCurrentPoint true, as fmpy's doStep passes it
            status = raw(handle, double(t), double(h), true, *out)
            if status <= 1:
                self._check_step(terminate.value, early.value)
            return status
        return self.checked_step("fmi3DoStep", step)

    def _check_step(self, terminate: bool, early: bool):
        """fmi3DoStep's out-arguments: eventHandlingNeeded is moot without Event Mode."""
        if terminate:
            raise self.error("fmi3DoStep set terminateSimulation: the FMU ended the simulation", self.logged - 1)
        if early:
            raise self.error("fmi3DoStep set earlyReturn, which the runner did not allow", self.logged - 1)

    def set_values(self, by_type: dict[str, tuple[list[int], list]]):
        for kind, (vrs, values) in by_type.items():
            if not vrs:
                continue
            name = FMI3_TYPES.get(kind)
            if name is None:
                raise RunError(f"{self.name}: the runner does not exchange {kind} variables of FMI 3.0")
            if kind == "String":
                values = [str(v) for v in values]
            elif kind == "Boolean":
                values = [bool(v) for v in values]
            setter = getattr(self.fmu, f"set{name}")
            self.call(f"fmi3Set{name}", lambda: setter(vrs, values))

    def get_values(self, kind: str, vrs: list[int]) -> list:
        if not vrs:
            return []
        name = FMI3_TYPES.get(kind)
        if name is None:
            raise RunError(f"{self.name}: the runner does not exchange {kind} variables of FMI 3.0")
        got = self.call(f"fmi3Get{name}", lambda: getattr(self.fmu, f"get{name}")(vrs))
        if kind == "String":
            return [s.decode("utf-8") if isinstance(s, bytes) else s for s in got]
        return got

    def get_state(self):
        return self.call("fmi3GetFMUState", self.fmu.getFMUState)

    def set_state(self, state):
        self.call("fmi3SetFMUState", lambda: self.fmu.setFMUState(state))

    def free_state(self, state):
        self.call("fmi3FreeFMUState", lambda: self.fmu.freeFMUState(state))

    def _free_instance(self):
        self.fmu.fmi3FreeInstance(self.fmu.component)


def needed(name: str) -> bool:
    """Whether the instance needs the FMU's file `name`: not its documentation, sources or
    other platforms' binaries (an FMU of ours carries four platforms' libraries)."""
    if name.startswith(("documentation/", "sources/")):
        return False
    return not name.startswith("binaries/") or name.startswith((f"binaries/{fmpy.platform}/",  # FMI 2.0
                                                                 f"binaries/{fmpy.platform_tuple}/"))  # FMI 3.0


def typed(v, value: Any, what: str) -> Any:
    """`value` (text from the command line, or a Python value) as the variable's type (an FMI
    3.0 Float64 as a Real, an Int32 as an Integer)."""
    kind = v.type if v.type in ("Real", "Integer", "Enumeration", "Boolean", "String") else base_type(v)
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
    """How a variable is exchanged: Real, Integer, Boolean or String (an FMI 2.0 Enumeration as
    an Integer, an FMI 3.0 Float64 as a Real, an Int32 as an Integer); any other type as itself
    (not exchanged: :meth:`Component.exchanges`)."""
    return BASE_TYPES.get(v.type, v.type)


def base_unit(unit) -> tuple:
    b = unit.baseUnit
    return (b.kg, b.m, b.s, b.A, b.K, b.mol, b.cd, b.rad) if b is not None else None
