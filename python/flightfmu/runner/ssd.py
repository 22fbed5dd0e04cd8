"""The SSD reader: an SSP 1.0 System Structure Description (and its .ssv parameter sets) as
plain data, for the master to run (see the package docstring for what is supported)."""

from __future__ import annotations

import os
import urllib.parse
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Any

from .errors import RunError, with_article

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
FMU_TYPE = "application/x-fmu-sharedlibrary"
PARAMETER_SET_TYPE = "application/x-ssp-parameter-set"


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
    uri: str = ""  # the source as the SSD writes it, for messages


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
        result.append((name, kind, parse_value(kind, text, f"{origin}: parameter {name}")))
    return result


def parse_value(kind: str, text: str | None, what: str) -> Any:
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
        raise RunError(f"{what}: {text!r} is not {with_article(kind)}") from None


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
        components.append(ComponentSpec(e.get("name"), _resolve(ssd_dir, e.get("source")), e.get("source")))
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
