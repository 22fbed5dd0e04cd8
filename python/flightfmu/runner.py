"""Runs a system of FMI 2.0 Co-Simulation FMUs described by an SSP 1.0 file, with fmpy.

Command line::

    python -m flightfmu.runner SYSTEM.ssp [--stop 60] [--step 0.01] [--start 0]
        [--algorithm gauss-seidel|jacobi] [--set comp.var=value ...]
        [--record comp.var,...] [--out results.csv] [--quiet]

Python::

    from flightfmu.runner import run
    rows = run("dist/F16OpenLoop.ssp", stop=60.0, step=0.01, algorithm="jacobi",
               overrides={"Wind.step_speed": 20.0})
    rows["time"], rows["F16.vt"]          # a numpy structured array

Any SSP whose system is a flat set of FMU components (ours or other vendors') runs: the
SystemStructure.ssd (or another .ssd given as the path, or an unpacked SSP directory) with
its components (``source`` relative to the SSD), connections between their variables (with an
optional ``ssc:LinearTransformation``), parameter bindings (inline ``ssv:ParameterSet`` or
``.ssv`` files, with ``prefix``; on the components and on the system with ``Component.var``
names) and the default experiment (``startTime``, ``stopTime``, and the step size of the
``com.opensimulationplatform`` annotation, as libcosim reads it). Not supported, and refused
with a message: nested systems, parameter mappings, FMI 1.0/3.0 and Model Exchange-only FMUs.

The master algorithm
--------------------
Order. The components are put in signal-flow order: a topological order of the graph with an
edge A → B for every connection from a variable of A to an input of B (a component's
connection to itself makes no edge); among the components that are ready, the one first in
the SSD goes first. When none is ready, the remaining components hold a cycle, and it is
broken at the first remaining component in the SSD that lies on a cycle of the remaining
components (it is reachable from itself along their edges; a component merely fed by a cycle
is not): it goes next, and its inputs from components after it get their values from the
previous communication point.

Setup, for every component: ``fmi2Instantiate``, ``fmi2SetupExperiment(start, stop)``, then
the values of its parameters: the SSD's bindings (those of the component, then those of the
system, each in document order, so that a later and a higher-level binding wins), then the
``--set`` overrides, each typed by the FMU's model description (Real, Integer, Enumeration,
Boolean, String). These are set before ``fmi2EnterInitializationMode``, as SSP prescribes (a
start value with ``initial="approx"`` may only be set then). Then every component enters
initialization mode (``fmi2EnterInitializationMode``) and gets the bound and ``--set`` values
of its inputs, in the same order: FMI 2.0 (section 4.2.4) lets an input be set in
initialization mode, not before, since an input has no ``initial`` attribute.

Initialization, for every component in order: its connected inputs are set to the current
values of their sources (over a bound or ``--set`` value of the same input), then it leaves
initialization mode (``fmi2ExitInitializationMode``). A source earlier in the order has left
initialization mode already, so what is set are its initial outputs; a source later in the
order (a broken cycle), and a component feeding itself, is still in initialization mode and
gives what it computes from the values set so far. The first row of the results, at the start
time, is read after all have left initialization mode.

Communication steps, from t_k = start + k·h to t_k+1 (the last one shortened to end at stop):

- ``gauss-seidel`` (the default): for every component in order, its connected inputs are set
  to the latest outputs of their sources (at t_k+1 from the components before it in the order,
  which have stepped already; at t_k from itself and from components after it), then
  ``fmi2DoStep(t_k, h)``.
- ``jacobi``: first every connected input of every component is set to its source's output at
  t_k; then every component does ``fmi2DoStep(t_k, h)``.

After the step the outputs of every component are read: the row at t_k+1. Each connection
passes ``factor·x + offset`` of its ``ssc:LinearTransformation`` (default 1, 0), after a unit
conversion when the two FMUs declare different units of the same dimension.

Results: a structured array (and with ``--out`` a CSV) with ``time``, then a column
``component.variable`` for every Real, Integer and Boolean output of every component in SSD
order, or exactly the variables of ``--record`` (any causality).

Errors: an FMU call that returns fmi2Discard, fmi2Error or fmi2Fatal stops the run with a
:class:`RunError` naming the component, the call and the time, and carrying the messages the
FMU logged (captured from its logger callback) and the rows computed so far; the command line
prints it, writes those rows to ``--out``, and exits with status 1 (a ``--set`` value that
the FMU refuses, e.g. one outside its valid range, is such an error). Mistakes found before
any FMU is called (an SSP the runner cannot read, an unknown component or variable in a
connection, ``--set`` or ``--record``, a value of the wrong type) are a RunError without
results (exit status 2). What SSP says to ignore (a bound parameter the FMU does not have) is
a :class:`RunWarning`, and so is a message an FMU logs with status fmi2Warning during a call
that succeeds (named by the component, with the call and the time; a message that comes again
is warned about once, and once more at the end of the run with how often it came). The command
line prints the warnings to stderr when the run ends (``warning: ...``).

Variables are told apart by their base type and value reference, (Real | Integer | Boolean |
String, vr), an Enumeration counting as an Integer: FMI 2.0 (section 2.2.7) makes a value
reference unique only within its base type.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import shutil
import sys
import tempfile
import time as wallclock
import urllib.parse
import warnings
import xml.etree.ElementTree as ET
import zipfile
from ctypes import byref
from dataclasses import dataclass
from typing import Any, Iterable

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, calloc, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, free)

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
FMU_TYPE = "application/x-fmu-sharedlibrary"
PARAMETER_SET_TYPE = "application/x-ssp-parameter-set"
ALGORITHMS = ("gauss-seidel", "jacobi")
STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


class RunWarning(UserWarning):
    """Something in the SSP that SSP says to ignore, e.g. a bound parameter the FMU lacks, or a
    warning an FMU logged (fmi2Warning) during a call that succeeded."""


class RunError(Exception):
    """A run that could not start or could not go on; ``results`` holds the rows computed."""

    def __init__(self, message: str, results: np.ndarray | None = None):
        super().__init__(message)
        self.results = results


# --- The SSD ---------------------------------------------------------------------------------

@dataclass
class Binding:
    component: str
    variable: str
    type: str  # Real, Integer, Boolean, String, Enumeration
    value: Any
    origin: str


@dataclass
class Connection:
    start: tuple[str, str]
    end: tuple[str, str]
    factor: float = 1.0
    offset: float = 0.0
    suppress_unit_conversion: bool = False


@dataclass
class ComponentSpec:
    name: str
    source: str  # path of the .fmu


@dataclass
class SystemSpec:
    name: str
    components: list[ComponentSpec]
    connections: list[Connection]
    bindings: list[Binding]
    start_time: float | None = None
    stop_time: float | None = None
    step_size: float | None = None


def _q(namespace: str, tag: str) -> str:
    return f"{{{namespace}}}{tag}"


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _resolve(base_dir: str, uri: str) -> str:
    parsed = urllib.parse.urlparse(uri)
    if parsed.scheme == "file":
        return urllib.parse.unquote(parsed.path)
    if parsed.scheme and len(parsed.scheme) > 1:
        raise RunError(f"cannot open {uri}: only relative paths and file: URIs are supported")
    return os.path.normpath(os.path.join(base_dir, urllib.parse.unquote(uri)))


def _parameter_set(element: ET.Element, origin: str) -> list[tuple[str, str, Any]]:
    """(name, type, value) of every parameter of an ssv:ParameterSet."""
    parameters = element.find(_q(SSV, "Parameters"))
    result = []
    for p in parameters if parameters is not None else []:
        name = p.get("name")
        typed = next((c for c in p if _local(c.tag) in ("Real", "Integer", "Boolean", "String", "Enumeration")), None)
        if name is None or typed is None:
            raise RunError(f"{origin}: a parameter without a name or a Real/Integer/Boolean/String value")
        kind, text = _local(typed.tag), typed.get("value")
        if kind == "Enumeration":
            raise RunError(f"{origin}: parameter {name}: Enumeration values (by item name) are not supported")
        result.append((name, kind, _parse_value(kind, text, f"{origin}: parameter {name}")))
    return result


def _a(word: str) -> str:
    return f"{'an' if word[:1].lower() in 'aeiou' else 'a'} {word}"


def _parse_value(kind: str, text: str | None, what: str) -> Any:
    if text is None:
        raise RunError(f"{what}: no value")
    try:
        if kind == "Real":
            return float(text)
        if kind in ("Integer", "Enumeration"):
            return int(text)
        if kind == "Boolean":
            if text.strip().lower() in ("true", "1"):
                return True
            if text.strip().lower() in ("false", "0"):
                return False
            raise ValueError(text)
        return text
    except ValueError:
        raise RunError(f"{what}: {text!r} is not {_a(kind)}") from None


def _bindings_of(element: ET.Element, ssd_dir: str, owner: str | None) -> list[Binding]:
    """The parameter values bound on a component (owner: its name) or on the system (None:
    the names are ``Component.variable``)."""
    result = []
    container = element.find(_q(SSD, "ParameterBindings"))
    for b in container if container is not None else []:
        kind = b.get("type", PARAMETER_SET_TYPE)
        where = f"the parameter binding of {owner or 'the system'}"
        if kind != PARAMETER_SET_TYPE:
            raise RunError(f"{where}: type {kind} is not supported (only {PARAMETER_SET_TYPE})")
        if b.find(_q(SSD, "ParameterMapping")) is not None:
            raise RunError(f"{where}: parameter mappings are not supported")
        source = b.get("source")
        if source:
            path = _resolve(ssd_dir, source)
            try:
                root = ET.parse(path).getroot()
            except (OSError, ET.ParseError) as e:
                raise RunError(f"{where}: cannot read {source}: {e}") from None
            origin = source
        else:
            values = b.find(_q(SSD, "ParameterValues"))
            root = values.find(_q(SSV, "ParameterSet")) if values is not None else None
            origin = f"{where} (inline)"
            if root is None:
                continue
        if root.tag != _q(SSV, "ParameterSet"):
            raise RunError(f"{origin}: not an ssv:ParameterSet")
        # SSP 1.0: "the specified prefix is prepended to all names in the parameter source prior
        # to processing the normal name resolution" (e.g. "Wind." on a system-level binding of a
        # parameter set written for the component Wind).
        prefix = b.get("prefix", "")
        for name, kind, value in _parameter_set(root, origin):
            name = prefix + name
            if owner is None:
                component, _, variable = name.partition(".")
                if not variable:
                    raise RunError(f"{origin}: a system-level parameter needs a Component.variable name, not {name!r}")
            else:
                component, variable = owner, name
            result.append(Binding(component, variable, kind, value, origin))
    return result


def read_ssd(path: str) -> SystemSpec:
    """The system of an unpacked SSP: `path` is the .ssd file or the directory holding
    SystemStructure.ssd."""
    ssd_path = os.path.join(path, "SystemStructure.ssd") if os.path.isdir(path) else path
    ssd_dir = os.path.dirname(os.path.abspath(ssd_path))
    try:
        root = ET.parse(ssd_path).getroot()
    except (OSError, ET.ParseError) as e:
        raise RunError(f"cannot read {ssd_path}: {e}") from None
    if root.tag != _q(SSD, "SystemStructureDescription"):
        raise RunError(f"{ssd_path} is not an SSP 1.0 SystemStructureDescription (root {root.tag})")
    system = root.find(_q(SSD, "System"))
    if system is None:
        raise RunError(f"{ssd_path}: no ssd:System")
    components = []
    elements = system.find(_q(SSD, "Elements"))
    for e in elements if elements is not None else []:
        tag = _local(e.tag)
        if tag == "System":
            raise RunError(f"nested system {e.get('name')}: only flat systems of FMU components are supported")
        if tag != "Component":
            continue  # e.g. a signal dictionary reference: nothing to run
        kind = e.get("type", FMU_TYPE)
        if kind != FMU_TYPE:
            raise RunError(f"component {e.get('name')}: type {kind} is not supported (only FMUs, {FMU_TYPE})")
        components.append(ComponentSpec(e.get("name"), _resolve(ssd_dir, e.get("source"))))
    names = [c.name for c in components]
    if len(set(names)) != len(names):
        raise RunError(f"{ssd_path}: two components have the same name")
    connections = []
    container = system.find(_q(SSD, "Connections"))
    for c in container if container is not None else []:
        start, end = c.get("startElement"), c.get("endElement")
        if not start or not end:
            raise RunError(f"connection {start}.{c.get('startConnector')} -> {end}.{c.get('endConnector')}: "
                           "connections to the system's own connectors are not supported")
        connection = Connection((start, c.get("startConnector")), (end, c.get("endConnector")),
                                suppress_unit_conversion=c.get("suppressUnitConversion", "false") == "true")
        for t in c:
            if _local(t.tag) == "LinearTransformation":
                connection.factor = float(t.get("factor", "1"))
                connection.offset = float(t.get("offset", "0"))
            elif _local(t.tag) in ("BooleanMappingTransformation", "IntegerMappingTransformation",
                                   "EnumerationMappingTransformation"):
                raise RunError(f"connection {start} -> {end}: {_local(t.tag)} is not supported")
        connections.append(connection)
    bindings = []
    for e in elements if elements is not None else []:
        if _local(e.tag) == "Component":
            bindings += _bindings_of(e, ssd_dir, e.get("name"))
    bindings += _bindings_of(system, ssd_dir, None)  # the system's own win: they come last
    spec = SystemSpec(root.get("name") or system.get("name") or "system", components, connections, bindings)
    experiment = root.find(_q(SSD, "DefaultExperiment"))
    if experiment is not None:
        spec.start_time = float(experiment.get("startTime")) if experiment.get("startTime") else None
        spec.stop_time = float(experiment.get("stopTime")) if experiment.get("stopTime") else None
        for e in experiment.iter():
            if _local(e.tag) == "FixedStepAlgorithm" and e.get("baseStepSize"):
                spec.step_size = float(e.get("baseStepSize"))
    return spec


# --- The components --------------------------------------------------------------------------

class Component:
    """One FMU instance with its logger, and the value references it exchanges."""

    def __init__(self, spec: ComponentSpec, unzip_dir: str):
        self.name = spec.name
        if not os.path.isfile(spec.source):
            raise RunError(f"component {self.name}: {spec.source} does not exist")
        try:
            self.md = read_model_description(spec.source, validate=False)
        except Exception as e:
            raise RunError(f"component {self.name}: cannot read the model description of {spec.source}: {e}") from None
        if not (self.md.fmiVersion or "").startswith("2.") or self.md.coSimulation is None:
            raise RunError(f"component {self.name}: {os.path.basename(spec.source)} is FMI {self.md.fmiVersion}"
                           f"{'' if self.md.coSimulation else ' without Co-Simulation'}; the runner runs FMI 2.0 Co-Simulation FMUs")
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.units = {u.name: u for u in self.md.unitDefinitions}
        self.messages: list[str] = []
        self.new_warnings: list[str] = []  # fmi2Warning messages not yet reported
        self.warned: dict[str, int] = {}  # every fmi2Warning message reported: how often it came
        self.unzip_dir = extract(spec.source, unzip_dir)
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
        self.messages.append(f"[{label}] {category.decode('utf-8', 'replace') if category else ''}: {text}")
        if status == 1:  # fmi2Warning
            self.new_warnings.append(text)

    def instantiate(self, callbacks: fmi2CallbackFunctions):
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
        self.call("fmi2Instantiate", lambda: self.fmu.instantiate(callbacks=callbacks))

    def call(self, function: str, f):
        """Calls the FMU; a failure becomes a RunError with what the FMU logged, a warning it
        logged during a call that succeeds a RunWarning."""
        before = len(self.messages)
        self.new_warnings.clear()
        try:
            result = f()
        except FMICallException as e:
            self.new_warnings.clear()  # they are in the error's text
            status = STATUS[e.status] if 0 <= e.status < len(STATUS) else str(e.status)
            raise self.error(f"{function} returned {status}", before) from None
        except Exception as e:
            self.new_warnings.clear()
            raise self.error(f"{function} failed: {e}", before) from None
        if self.new_warnings:
            self.report_warnings(function)
        return result

    def report_warnings(self, function: str):
        """A RunWarning for each fmi2Warning message logged by the last call, the first time it
        comes (`warned` counts the repetitions, for :meth:`report_repetitions`)."""
        for text in self.new_warnings:
            self.warned[text] = self.warned.get(text, 0) + 1
            if self.warned[text] == 1:
                warnings.warn(RunWarning(f"{self.name}: {text} (fmi2Warning in {function} at t = {self.time:.6g} s)"))
        self.new_warnings.clear()

    def report_repetitions(self):
        for text, count in self.warned.items():
            if count > 1:
                warnings.warn(RunWarning(f"{self.name}: {text} (fmi2Warning, {count} times in all)"))

    def error(self, what: str, since: int = 0) -> RunError:
        logged = [m for m in self.messages[since:] if not m.startswith("[OK]")] or self.messages[since:]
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

    def free(self):
        if self.fmu is None:
            return
        try:
            if self.fmu.component is not None:
                self.fmu.freeInstance()  # frees the library too
            else:
                self.fmu.freeLibrary()
        except Exception:
            pass
        self.fmu = None


def _typed(v, value: Any, what: str) -> Any:
    """`value` (text from the command line, or a Python value) as the variable's type."""
    kind = v.type
    if isinstance(value, str) and kind != "String":
        return _parse_value(kind, value, what)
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
        raise RunError(f"{what}: {value!r} is not {_a(kind)}") from None


def _kind(v) -> str:
    """How a variable is exchanged: an Enumeration as an Integer."""
    return "Integer" if v.type == "Enumeration" else v.type


def _base(unit) -> tuple:
    b = unit.baseUnit
    return (b.kg, b.m, b.s, b.A, b.K, b.mol, b.cd, b.rad) if b is not None else None


# --- The master ------------------------------------------------------------------------------

@dataclass
class _Link:
    """A connection, resolved: what to read where, and how to pass it on. `kind` is the base
    type of both ends (an Enumeration an Integer): with the value reference, the key of a
    variable (FMI 2.0 makes value references unique only per base type)."""
    source: Component
    source_vr: int
    target_vr: int
    kind: str
    factor: float
    offset: float

    def value(self, latest: dict[tuple[str, int], Any]):
        x = latest[(self.kind, self.source_vr)]
        if self.kind == "Real" and (self.factor != 1.0 or self.offset != 0.0):
            return self.factor * x + self.offset
        return x


def signal_flow_order(names: list[str], edges: Iterable[tuple[str, str]]) -> list[str]:
    """A topological order of `names` under `edges` (source, target); ties are resolved by the
    order of `names`, and a cycle is broken at the first remaining name that lies on a cycle of
    the remaining names (see the module's docstring)."""
    preds: dict[str, set] = {n: set() for n in names}
    succs: dict[str, set] = {n: set() for n in names}
    for a, b in edges:
        if a != b:
            preds[b].add(a)
            succs[a].add(b)

    def on_cycle(n: str, done: set) -> bool:
        """Whether `n` is reachable from itself through names not yet `done`."""
        seen, stack = set(), [m for m in succs[n] if m not in done]
        while stack:
            m = stack.pop()
            if m == n:
                return True
            if m not in seen:
                seen.add(m)
                stack.extend(x for x in succs[m] if x not in done and x not in seen)
        return False

    order, done = [], set()
    while len(order) < len(names):
        ready = [n for n in names if n not in done and preds[n] <= done]
        if ready:
            n = ready[0]
        else:
            # Every remaining name has a remaining predecessor, so a cycle remains: break it at
            # the first name on one (not at a name only downstream of it).
            n = next(n for n in names if n not in done and on_cycle(n, done))
        order.append(n)
        done.add(n)
    return order


class Master:
    def __init__(self, spec: SystemSpec, work_dir: str):
        self.spec = spec
        self.components: dict[str, Component] = {}
        for c in spec.components:
            self.components[c.name] = Component(c, os.path.join(work_dir, f"fmu-{len(self.components)}"))
        self.callbacks = self._callbacks()
        self.links: dict[str, list[_Link]] = {n: [] for n in self.components}
        driven = {}
        for c in spec.connections:
            self._link(c, driven)
        self.order = [self.components[n] for n in signal_flow_order(
            list(self.components), ((c.start[0], c.end[0]) for c in spec.connections))]
        # The outputs of each component, read after every step (what links and rows use).
        self.read: dict[str, dict[str, list]] = {}
        for name, comp in self.components.items():
            by_type: dict[str, list] = {}
            for v in comp.md.modelVariables:
                if v.causality == "output":
                    by_type.setdefault(_kind(v), []).append(v.valueReference)
            for link in (l for links in self.links.values() for l in links if l.source is comp):
                vrs = by_type.setdefault(link.kind, [])
                if link.source_vr not in vrs:
                    vrs.append(link.source_vr)
            self.read[name] = by_type
        # The latest value of each variable read, by (base type, value reference).
        self.latest: dict[str, dict[tuple[str, int], Any]] = {n: {} for n in self.components}

    def _link(self, c: Connection, driven: dict):
        what = f"connection {c.start[0]}.{c.start[1]} -> {c.end[0]}.{c.end[1]}"
        for comp_name in (c.start[0], c.end[0]):
            if comp_name not in self.components:
                raise RunError(f"{what}: there is no component {comp_name}")
        source, target = self.components[c.start[0]], self.components[c.end[0]]
        sv, tv = source.variable(c.start[1], what), target.variable(c.end[1], what)
        if sv.causality not in ("output", "calculatedParameter", "parameter"):
            raise RunError(f"{what}: {c.start[0]}.{c.start[1]} is {_a(sv.causality)}, not an output")
        if tv.causality != "input":
            raise RunError(f"{what}: {c.end[0]}.{c.end[1]} is {_a(tv.causality)}, not an input")
        kind = _kind(sv)
        if kind != _kind(tv):
            raise RunError(f"{what}: {_a(sv.type)} cannot drive {_a(tv.type)}")
        factor, offset = c.factor, c.offset
        if kind == "Real" and not c.suppress_unit_conversion:
            su, tu = source.unit(sv), target.unit(tv)
            if su and tu and su != tu:
                a, b = source.units.get(su), target.units.get(tu)
                if a is None or b is None or _base(a) is None or _base(a) != _base(b):
                    raise RunError(f"{what}: unit {su} cannot be converted to {tu}")
                # x in su → SI → tu, then the connection's own transformation.
                fa, oa, fb, ob = a.baseUnit.factor, a.baseUnit.offset, b.baseUnit.factor, b.baseUnit.offset
                factor, offset = factor * fa / fb, factor * (oa - ob) / fb + offset
        elif kind != "Real" and (factor != 1.0 or offset != 0.0):
            raise RunError(f"{what}: a linear transformation of {_a(kind)}")
        if (c.end[0], c.end[1]) in driven:
            raise RunError(f"{what}: {c.end[0]}.{c.end[1]} is driven by another connection too")
        driven[(c.end[0], c.end[1])] = c
        self.links[target.name].append(_Link(source, sv.valueReference, tv.valueReference, kind, factor, offset))

    def _callbacks(self) -> fmi2CallbackFunctions:
        """One logger for all the instances, which tells them apart by their instance name
        (fmpy's C proxy, which formats the variadic arguments, keeps a single Python logger)."""
        def log(environment, instance_name, status, category, message):
            name = instance_name.decode("utf-8", "replace") if instance_name else ""
            component = self.components.get(name)
            if component is None:  # a name the FMU made up: keep it with every component
                for component in self.components.values():
                    component.log(status, category, (name + ": ").encode() + (message or b""))
            else:
                component.log(status, category, message)

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(byref(callbacks))
        except Exception:  # pragma: no cover - without it the messages are the bare formats
            pass
        return callbacks

    def refresh(self, comp: Component):
        """Reads `comp`'s outputs (and the variables its links read) into `latest`."""
        latest = self.latest[comp.name]
        for kind, vrs in self.read[comp.name].items():
            latest.update(zip(((kind, vr) for vr in vrs), comp.get_values(kind, vrs)))

    def inputs_of(self, comp: Component, fresh: bool) -> dict[str, tuple[list[int], list]]:
        """The values of `comp`'s connected inputs from its sources' latest outputs; with
        `fresh`, read now from sources still in initialization mode."""
        by_type: dict[str, tuple[list[int], list]] = {}
        if fresh:
            for source in {id(link.source): link.source for link in self.links[comp.name]}.values():
                self.refresh(source)
        for link in self.links[comp.name]:
            vrs, values = by_type.setdefault(link.kind, ([], []))
            vrs.append(link.target_vr)
            values.append(link.value(self.latest[link.source.name]))
        return by_type


def _parse_set(items: Iterable[str] | dict | None) -> list[tuple[str, Any]]:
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


def _split(target: str, what: str) -> tuple[str, str]:
    component, _, variable = target.partition(".")
    if not variable:
        raise RunError(f"{what} {target}: write component.variable")
    return component, variable


class _Progress:
    """A one-line progress bar on stderr: it appears once a run has taken half a second and
    is redrawn at most five times a second."""

    def __init__(self, on: bool, stop: float):
        self.on, self.stop = on, stop
        self.started = self.drawn = wallclock.monotonic()
        self.shown = False

    def update(self, done: float, t: float, force: bool = False):
        if not self.on:
            return
        now = wallclock.monotonic()
        if not force and (now - self.started < 0.5 or now - self.drawn < 0.2):
            return
        self.drawn, self.shown = now, True
        bar = "#" * int(30 * done)
        sys.stderr.write(f"\r[{bar:<30}] {100 * done:5.1f}%  t = {t:.2f} / {self.stop:g} s  ({now - self.started:.1f} s)")
        sys.stderr.flush()

    def close(self):
        if self.shown:
            sys.stderr.write("\n")
            sys.stderr.flush()


def run(ssp_path: str, stop: float | None = None, step: float | None = None, algorithm: str = "gauss-seidel",
        overrides: dict[str, Any] | Iterable[str] | None = None, record: Iterable[str] | None = None,
        start: float | None = None, progress: bool = False) -> np.ndarray:
    """Runs the system of `ssp_path` (an .ssp, an unpacked SSP directory or an .ssd) from
    `start` to `stop` in communication steps of `step` (defaults: the SSD's default
    experiment) with the master `algorithm`; `overrides` ({"comp.var": value} or
    ["comp.var=value"]) are set after the SSD's parameter bindings. Returns the results as a
    structured array (``time`` and ``component.variable`` columns); raises RunError."""
    if algorithm not in ALGORITHMS:
        raise RunError(f"algorithm {algorithm!r}: choose {' or '.join(ALGORITHMS)}")
    work_dir = tempfile.mkdtemp(prefix="flightfmu-run-")
    master = None
    try:
        if os.path.isfile(ssp_path) and zipfile.is_zipfile(ssp_path):
            try:
                with zipfile.ZipFile(ssp_path) as z:
                    z.extractall(os.path.join(work_dir, "ssp"))
            except (zipfile.BadZipFile, OSError) as e:
                raise RunError(f"cannot unpack {ssp_path}: {e}") from None
            spec = read_ssd(os.path.join(work_dir, "ssp"))
        elif os.path.exists(ssp_path):
            spec = read_ssd(ssp_path)
        else:
            raise RunError(f"{ssp_path} does not exist")
        start = start if start is not None else (spec.start_time or 0.0)
        stop = stop if stop is not None else spec.stop_time
        step = step if step is not None else spec.step_size
        if stop is None or step is None:
            raise RunError(f"{ssp_path} has no default {'stop time' if stop is None else 'step size'}: give it")
        if not (math.isfinite(start) and math.isfinite(stop) and stop > start and step > 0):
            raise RunError(f"start {start}, stop {stop}, step {step}: need start < stop and step > 0")
        master = Master(spec, work_dir)
        return _simulate(master, start, stop, step, algorithm, _parse_set(overrides), record, progress)
    finally:
        if master is not None:
            for c in master.components.values():
                c.report_repetitions()
                c.free()
        shutil.rmtree(work_dir, ignore_errors=True)


def _columns(master: Master, record: Iterable[str] | None) -> list[tuple[Component, Any]]:
    if record is None:
        return [(c, v) for c in master.components.values() for v in c.md.modelVariables
                if v.causality == "output" and v.type in ("Real", "Integer", "Enumeration", "Boolean")]
    columns = []
    for target in record:
        name, variable = _split(target, "--record")
        if name not in master.components:
            raise RunError(f"--record {target}: there is no component {name}")
        v = master.components[name].variable(variable, f"--record {target}")
        if v.type == "String":
            raise RunError(f"--record {target}: String variables cannot be recorded")
        columns.append((master.components[name], v))
    return columns


def _simulate(master: Master, start: float, stop: float, h: float, algorithm: str,
              overrides: list[tuple[str, Any]], record: Iterable[str] | None, progress: bool) -> np.ndarray:
    columns = _columns(master, record)
    dtype = [("time", float)] + [(f"{c.name}.{v.name}", {"Real": float, "Boolean": bool}.get(v.type, np.int64))
                                 for c, v in columns]
    # Extra reads for recorded variables that are not outputs.
    extra: dict[str, dict[str, list[int]]] = {}
    for c, v in columns:
        kind = _kind(v)
        if v.valueReference not in master.read[c.name].get(kind, []):
            extra.setdefault(c.name, {}).setdefault(kind, []).append(v.valueReference)

    # The values to set: bindings, then overrides, typed and checked; those of the inputs are
    # set in initialization mode, the others (parameters, initial exact or approx) before it.
    values: dict[str, list[tuple[Any, Any, str]]] = {n: [] for n in master.components}
    for b in master.spec.bindings:
        comp = master.components.get(b.component)
        if comp is None or b.variable not in comp.variables:
            warnings.warn(f"{b.origin}: there is no variable {b.component}.{b.variable}; its value is ignored, "
                          "as SSP prescribes", RunWarning, stacklevel=3)
            continue
        v = comp.variables[b.variable]
        if v.causality not in ("parameter", "input") or v.variability == "constant":
            warnings.warn(f"{b.origin}: {b.component}.{b.variable} is {_a(v.variability)} {v.causality}, which cannot "
                          "be parameterized; its value is ignored", RunWarning, stacklevel=3)
            continue
        values[b.component].append((v, _typed(v, b.value, f"{b.origin}: {b.component}.{b.variable}"), b.origin))
    for target, value in overrides:
        name, variable = _split(target, "--set")
        if name not in master.components:
            raise RunError(f"--set {target}: there is no component {name} (the components are {', '.join(master.components)})")
        v = master.components[name].variable(variable, f"--set {target}")
        if v.causality not in ("parameter", "input") or v.variability == "constant":
            raise RunError(f"--set {target}: {target} is {_a(v.variability)} {v.causality}; only parameters and inputs can be set")
        values[name].append((v, _typed(v, value, f"--set {target}"), "--set"))

    n = max(1, math.ceil((stop - start) / h - 1e-9))
    rows = np.zeros(n + 1, dtype=dtype)
    done = 0

    def record_row(k: int, t: float):
        nonlocal done
        extra_values = {}
        for name, by_type in extra.items():
            for kind, vrs in by_type.items():
                extra_values.update({(name, kind, vr): x
                                     for vr, x in zip(vrs, master.components[name].get_values(kind, vrs))})
        row = [t]
        for c, v in columns:
            key = (_kind(v), v.valueReference)
            latest = master.latest[c.name]
            row.append(latest[key] if key in latest else extra_values[(c.name, *key)])
        rows[k] = tuple(row)
        done = k + 1

    try:
        for comp in master.order:
            comp.time = start
            comp.instantiate(master.callbacks)
            comp.call("fmi2SetupExperiment", lambda: comp.fmu.setupExperiment(startTime=start, stopTime=stop))
            for v, value, origin in values[comp.name]:
                if v.causality != "input":
                    comp.set_values({_kind(v): ([v.valueReference], [value])})
        for comp in master.order:
            comp.call("fmi2EnterInitializationMode", comp.fmu.enterInitializationMode)
            for v, value, origin in values[comp.name]:
                if v.causality == "input":
                    comp.set_values({_kind(v): ([v.valueReference], [value])})
        for comp in master.order:
            comp.set_values(master.inputs_of(comp, fresh=True))
            comp.call("fmi2ExitInitializationMode", comp.fmu.exitInitializationMode)
        for comp in master.order:
            master.refresh(comp)
        record_row(0, start)

        bar = _Progress(progress, stop)
        for k in range(n):
            t = start + k * h
            # The last step ends at stop: shortened when stop is not on the grid.
            step = stop - t if k == n - 1 and abs(stop - t - h) > 1e-9 * h else h
            if algorithm == "jacobi":
                pending = [(comp, master.inputs_of(comp, fresh=False)) for comp in master.order]
                for comp, inputs in pending:
                    comp.set_values(inputs)
                for comp in master.order:
                    comp.call("fmi2DoStep", lambda: comp.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step))
                    comp.time = t + step
                for comp in master.order:
                    master.refresh(comp)
            else:
                for comp in master.order:
                    comp.set_values(master.inputs_of(comp, fresh=False))
                    comp.call("fmi2DoStep", lambda: comp.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step))
                    comp.time = t + step
                    master.refresh(comp)
            record_row(k + 1, stop if k == n - 1 else start + (k + 1) * h)
            bar.update((k + 1) / n, t + step, force=bar.shown and k == n - 1)
        bar.close()
        for comp in master.order:
            comp.call("fmi2Terminate", comp.fmu.terminate)
    except RunError as e:
        if "bar" in locals():
            bar.close()
        raise RunError(str(e), rows[:done]) from None
    return rows


def write_csv(rows: np.ndarray, path: str):
    """`rows` as CSV: a header line, then one line per communication point; Reals with 17
    significant digits (they read back bit for bit), Booleans as 0/1."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(rows.dtype.names)
        kinds = [rows.dtype[name].kind for name in rows.dtype.names]
        for row in rows.tolist():
            w.writerow([repr(x) if k == "f" else int(x) for x, k in zip(row, kinds)])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m flightfmu.runner",
                                     description="Runs an SSP 1.0 system of FMI 2.0 Co-Simulation FMUs with fmpy "
                                                 "(see the module's documentation for the master algorithm).")
    parser.add_argument("ssp", help="the .ssp (or an unpacked SSP directory, or an .ssd)")
    parser.add_argument("--start", type=float, help="start time, s (default: the SSD's, else 0)")
    parser.add_argument("--stop", type=float, help="stop time, s (default: the SSD's)")
    parser.add_argument("--step", type=float, help="communication step size, s (default: the SSD's)")
    parser.add_argument("--algorithm", choices=ALGORITHMS, default="gauss-seidel", help="master algorithm")
    parser.add_argument("--set", action="append", default=[], metavar="COMP.VAR=VALUE",
                        help="a parameter or input start value, after the SSD's bindings (repeatable)")
    parser.add_argument("--record", metavar="COMP.VAR,...",
                        help="record only these variables (default: every output of every component)")
    parser.add_argument("--out", help="write the results to this CSV file")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    record = [r.strip() for r in args.record.split(",") if r.strip()] if args.record else None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RunWarning)  # the runner reports each message once
        try:
            rows, error = run(args.ssp, stop=args.stop, step=args.step, algorithm=args.algorithm, overrides=args.set,
                              record=record, start=args.start, progress=not args.quiet), None
        except RunError as e:
            rows, error = None, e
    for w in caught:
        if issubclass(w.category, RunWarning):
            print(f"warning: {w.message}", file=sys.stderr)
        else:
            sys.stderr.write(warnings.formatwarning(w.message, w.category, w.filename, w.lineno, w.line))
    if error is not None:
        print(f"error: {error}", file=sys.stderr)
        if error.results is None:
            return 2
        if args.out and len(error.results):
            write_csv(error.results, args.out)
            print(f"the {len(error.results)} rows computed before the error are in {args.out}", file=sys.stderr)
        return 1
    if args.out:
        write_csv(rows, args.out)
        if not args.quiet:
            print(f"{len(rows)} rows, {len(rows.dtype.names) - 1} variables -> {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
