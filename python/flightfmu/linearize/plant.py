"""An FMU as Model Exchange with fmpy: trimmed at initialization, its Jacobians at the trim.

The Jacobians come from `fmi2GetDirectionalDerivative` (FMI 3.0: `fmi3GetDirectionalDerivative`)
when the FMU provides it (exact, for our plants forward-mode automatic differentiation through
the physics); otherwise from central differences of the derivatives and the outputs, which
`derivatives_source` says. FMI 2.0 and FMI 3.0 FMUs alike: :class:`Calls2` and :class:`Calls3`
make the same few calls (instantiate, initialize, get and set by base type, the continuous
states, the derivatives, the directional derivatives) in each version's form.
"""

from __future__ import annotations

import atexit
import ctypes
import functools
import os
import shutil
import xml.etree.ElementTree as ET

import numpy as np
from ctypes import byref

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Model, FMU2Slave, calloc, fmi2CallbackAllocateMemoryTYPE,
                       fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Real,
                       free)
from fmpy.fmi3 import FMU3Model, FMU3Slave

from ..runner.component import BASE_TYPES, FMI3_TYPES

# Central-difference step, relative to max(|x|, the state's nominal); the error is O(step²).
RELATIVE_STEP = 1e-6


class LinearizeError(Exception):
    pass


@functools.cache
def unpacked(path: str):
    """The model description and the unpacked directory of an FMU, once per process (a sweep
    instantiates it many times); the directory is removed at exit."""
    md = read_model_description(path, validate=False)  # as the runner reads it
    directory = extract(path)
    atexit.register(shutil.rmtree, directory, ignore_errors=True)
    return md, directory


def is_fmi3(md) -> bool:
    return (md.fmiVersion or "").startswith("3.")


def base_type(v) -> str:
    """Real, Integer, Boolean or String (an FMI 3.0 Float64 is a Real, an Int32 an Integer)."""
    return BASE_TYPES.get(v.type, v.type)


def provides_directional_derivatives(md, directory: str) -> bool:
    """Whether the Model Exchange interface declares exact directional derivatives (FMI 3.0's
    providesDirectionalDerivatives, which fmpy does not read, from the XML itself)."""
    if not is_fmi3(md):
        return bool(md.modelExchange.providesDirectionalDerivative)
    me = ET.parse(os.path.join(directory, "modelDescription.xml")).getroot().find("ModelExchange")
    return me is not None and me.get("providesDirectionalDerivatives") in ("true", "1")


def typed(variable, text: str):
    """A --set value in the variable's type."""
    kind = base_type(variable)
    if kind == "Real":
        return float(text)
    if kind == "Integer":
        return int(text)
    if kind == "Boolean":
        if text.lower() in ("true", "1"):
            return True
        if text.lower() in ("false", "0"):
            return False
        raise LinearizeError(f"{variable.name} is Boolean: give true or false, not {text!r}")
    return text


class Calls2:
    """The FMI 2.0 calls of a Model Exchange (or, `cs`, a Co-Simulation) instance."""

    def __init__(self, md, directory: str, instance: str, messages: list[str], cs: bool = False):
        self.callbacks = self._callbacks(messages)
        kind, interface = (FMU2Slave, md.coSimulation) if cs else (FMU2Model, md.modelExchange)
        self.fmu = kind(guid=md.guid, unzipDirectory=directory, modelIdentifier=interface.modelIdentifier,
                        instanceName=instance)
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=True)
        self.start = 0.0
        self.set = {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger, "Boolean": self.fmu.setBoolean,
                    "String": self.fmu.setString}
        self.get = {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger, "Boolean": self.fmu.getBoolean}

    derivatives_function = "fmi2GetDerivatives"

    @staticmethod
    def _callbacks(messages: list[str]) -> fmi2CallbackFunctions:
        """A logger keeping the FMU's warnings and errors, for the message of a failure."""
        def log(environment, instance_name, status, category, message):
            if status >= 1:  # fmi2Warning and worse
                messages.append(message.decode("utf-8", "replace") if message else "")

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:  # fmpy's proxy formats the message's variadic arguments
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(byref(callbacks))
        except ImportError:  # pragma: no cover
            pass
        return callbacks

    def setup(self, start: float):
        self.fmu.setupExperiment(startTime=start)

    def enter_initialization(self):
        self.fmu.enterInitializationMode()

    def exit_initialization(self):
        self.fmu.exitInitializationMode()

    def enter_continuous_time(self):
        """The event iteration after initialization, then continuous-time mode."""
        while self.fmu.newDiscreteStates()[0]:
            pass
        self.fmu.enterContinuousTimeMode()

    def derivatives(self, dx, n: int):
        self.fmu.getDerivatives(dx, n)


class Calls3(Calls2):
    """The FMI 3.0 calls: the instance's own logger (messages come formatted), the start time
    given to fmi3EnterInitializationMode, fmi3UpdateDiscreteStates, Float64/Int32 by base type."""

    derivatives_function = "fmi3GetContinuousStateDerivatives"

    def __init__(self, md, directory: str, instance: str, messages: list[str], cs: bool = False):
        def log(environment, status, category, message):
            if status >= 1:  # fmi3Warning and worse
                messages.append(message.decode("utf-8", "replace") if message else "")

        kind, interface = (FMU3Slave, md.coSimulation) if cs else (FMU3Model, md.modelExchange)
        self.fmu = kind(guid=md.guid, unzipDirectory=directory, modelIdentifier=interface.modelIdentifier,
                        instanceName=instance)
        self.fmu.instantiate(loggingOn=True, logMessage=log)
        self.start = 0.0
        self.set = {kind: getattr(self.fmu, f"set{name}") for kind, name in FMI3_TYPES.items()}
        self.get = {kind: getattr(self.fmu, f"get{name}") for kind, name in FMI3_TYPES.items() if kind != "String"}

    def setup(self, start: float):
        self.start = start  # FMI 3.0 takes it in fmi3EnterInitializationMode

    def enter_initialization(self):
        self.fmu.enterInitializationMode(startTime=self.start)

    def enter_continuous_time(self):
        while self.fmu.updateDiscreteStates()[0]:
            pass
        self.fmu.enterContinuousTimeMode()

    def derivatives(self, dx, n: int):
        self.fmu.getContinuousStateDerivatives(dx, n)


def calls(md, directory: str, instance: str, messages: list[str], cs: bool = False) -> Calls2:
    return (Calls3 if is_fmi3(md) else Calls2)(md, directory, instance, messages, cs)


class Plant:
    """One Model Exchange instance of the FMU, initialized (trimmed) with `start` values, the
    inputs set to the trim (`X_cmd` from a `trim_X` output), in continuous-time mode."""

    def __init__(self, path: str, start: dict[str, str] | None = None, instance: str = "linearize",
                 initialize: bool = True):
        """With `initialize` false the instance is left instantiated, for the caller to
        initialize (a system's components, initialized as the runner's master does)."""
        md, directory = unpacked(path)
        if md.modelExchange is None:
            raise LinearizeError(f"{path} is not a Model Exchange FMU: linearizing needs its derivatives")
        self.md = md
        self.variables = {v.name: v for v in md.modelVariables}
        self.messages: list[str] = []
        derivatives = [u.variable for u in md.derivatives]
        self.state_names = [d.derivative.name for d in derivatives]
        self.state_vrs = [d.derivative.valueReference for d in derivatives]
        self.derivative_vrs = [d.valueReference for d in derivatives]
        self.n = len(derivatives)
        self.exact = provides_directional_derivatives(md, directory)
        self.prefix = "fmi3" if is_fmi3(md) else "fmi2"
        self.initialized = False
        self.calls = calls(md, directory, instance, self.messages)
        self.fmu = self.calls.fmu
        if not initialize:
            return
        try:
            self._initialize(start or {})
        except FMICallException as e:
            self.free()
            raise LinearizeError(f"{path}: {'; '.join(self.messages) or e}") from None
        except Exception as e:
            self.free()
            raise LinearizeError(f"{path}: {e}") from e
        self.initialized = True

    def _initialize(self, start: dict[str, str]):
        self.calls.setup(0.0)
        self.calls.enter_initialization()
        for name, text in start.items():
            v = self.variables.get(name)
            if v is None:
                raise LinearizeError(f"no variable {name!r}")
            self.set(name, typed(v, text))
        self.calls.exit_initialization()
        for name, v in self.variables.items():
            trim = self.variables.get("trim_" + name.removesuffix("_cmd"))
            if v.causality == "input" and name.endswith("_cmd") and trim is not None and name not in start:
                self.set(name, self.get("Real", trim.valueReference))
        self.calls.enter_continuous_time()

    def set(self, name: str, value):
        v = self.variables[name]
        self.put(base_type(v), v.valueReference, value)

    def put(self, kind: str, vr: int, value):
        """Sets the variable `vr` of base type `kind` (Real, Integer, Boolean, String)."""
        self.calls.set[kind]([vr], [value])

    def get(self, kind: str, vr: int):
        return self.calls.get[kind]([vr])[0]

    def real(self, names: list[str]) -> np.ndarray:
        return np.array(self.calls.get["Real"]([self.variables[n].valueReference for n in names]))

    def states(self) -> np.ndarray:
        x = np.zeros(self.n)
        self.fmu.getContinuousStates(x.ctypes.data_as(ctypes.POINTER(fmi2Real)), self.n)
        return x

    def set_states(self, x: np.ndarray):
        x = np.ascontiguousarray(x, dtype=float)
        self.fmu.setContinuousStates(x.ctypes.data_as(ctypes.POINTER(fmi2Real)), self.n)

    def derivatives(self) -> np.ndarray:
        dx = np.zeros(self.n)
        self.calls.derivatives(dx.ctypes.data_as(ctypes.POINTER(fmi2Real)), self.n)
        return dx

    def nominals(self) -> np.ndarray:
        x = np.zeros(self.n)
        self.fmu.getNominalsOfContinuousStates(x.ctypes.data_as(ctypes.POINTER(fmi2Real)), self.n)
        return x

    @property
    def derivatives_source(self) -> str:
        derivatives = self.calls.derivatives_function
        return (f"{self.prefix}GetDirectionalDerivative (exact)" if self.exact else
                f"central differences of {derivatives} (the FMU gives no directional derivatives)")

    def jacobians(self, inputs: list[str], outputs: list[str]):
        """A = ∂ẋ/∂x, B = ∂ẋ/∂u, C = ∂y/∂x, D = ∂y/∂u at the current point."""
        input_vrs = [self.variables[n].valueReference for n in inputs]
        output_vrs = [self.variables[n].valueReference for n in outputs]
        unknowns = self.derivative_vrs + output_vrs
        if self.exact:
            def column(vr):
                return np.array(self.fmu.getDirectionalDerivative(unknowns, [vr], [1.0]))
            x_columns = [column(vr) for vr in self.state_vrs]
            u_columns = [column(vr) for vr in input_vrs]
        else:
            x_columns, u_columns = self._central_differences(inputs, outputs)
        J_x = np.column_stack(x_columns) if x_columns else np.zeros((len(unknowns), 0))
        J_u = np.column_stack(u_columns) if u_columns else np.zeros((len(unknowns), 0))
        n = self.n
        return J_x[:n], J_u[:n], J_x[n:], J_u[n:]

    def _evaluate(self, outputs):
        return np.concatenate([self.derivatives(), self.real(outputs)])

    def _central_differences(self, inputs, outputs):
        x0 = self.states()
        scale = np.maximum(np.abs(x0), np.abs(self.nominals()))
        x_columns = []
        for j in range(self.n):
            h = RELATIVE_STEP * max(scale[j], 1.0)
            values = []
            for sign in (1.0, -1.0):
                x = x0.copy()
                x[j] += sign * h
                self.set_states(x)
                values.append(self._evaluate(outputs))
            x_columns.append((values[0] - values[1]) / (2.0 * h))
        self.set_states(x0)
        u0 = self.real(inputs)
        u_columns = []
        for name, value in zip(inputs, u0):
            h = RELATIVE_STEP * max(abs(value), 1.0)
            values = []
            for sign in (1.0, -1.0):
                self.set(name, value + sign * h)
                values.append(self._evaluate(outputs))
            self.set(name, value)
            u_columns.append((values[0] - values[1]) / (2.0 * h))
        return x_columns, u_columns

    def free(self):
        if self.fmu is not None:
            if self.initialized:
                self.fmu.terminate()
            self.fmu.freeInstance()
            self.fmu = None
