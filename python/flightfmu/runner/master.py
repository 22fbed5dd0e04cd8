"""The master: the components wired by their connections, put in order, and stepped.

Order. The components are put in signal-flow order: a topological order of the graph with an
edge A → B for every connection from a variable of A to an input of B (a component's
connection to itself makes no edge); among the components that are ready, the one first in
the SSD goes first. When none is ready, the remaining components hold a cycle, and it is
broken at the first remaining component in the SSD that lies on a cycle of the remaining
components (it is reachable from itself along their edges; a component merely fed by a cycle
is not) that can break it: it goes next, and its inputs from components after it get their
values from the previous communication point. A component can break a cycle when none of its
outputs that feed the cycle depends directly on an input the cycle drives (its model
structure's ``dependencies``; an output that declares none depends on every input). A cycle in
which no component can break it is an algebraic loop the runner cannot order: a RunError
naming its components and connections, before any FMU is called.

Setup, for every component: ``fmi2Instantiate``, ``fmi2SetupExperiment(start, stop)``, then
the values of its parameters: the SSD's bindings (those of the component, then those of the
system, each in document order, so that a later and a higher-level binding wins), then the
``--set`` overrides, each typed by the FMU's model description (Real, Integer, Enumeration,
Boolean, String). These are set before ``fmi2EnterInitializationMode``, as SSP prescribes (a
start value with ``initial="approx"`` may only be set then). Then every component enters
initialization mode (``fmi2EnterInitializationMode``) and gets the bound and ``--set`` values
of its inputs, in the same order: FMI 2.0 (section 4.2.4) lets an input be set in
initialization mode, not before, since an input has no ``initial`` attribute.

An FMI 3.0 component gets the same calls in their FMI 3.0 form (:mod:`.component`):
``fmi3InstantiateCoSimulation`` (no Event Mode, no early return), no setup call (FMI 3.0 has
none) but the start and stop time given to ``fmi3EnterInitializationMode``, its Float64, Int32,
Boolean and String variables set and got as the Real, Integer, Boolean and String ones of FMI
2.0 (so that the two versions connect), ``fmi3DoStep``, ``fmi3Terminate``; its statuses are
taken as fmi2's are.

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

Scaled connections (``--scale C.v=k`` or ``C.v=k@T``): from the end of initialization (or
from the first communication point at or after T) the connection into input C.v passes its
value then, v0, plus k times its deviation from it, ``v0 + k·(x − v0)``: folded into the
connection's factor and offset, so that both master algorithms and the exchange apply it
unchanged (a loop's gain scaled at that connection, as the margins of
``python -m flightfmu.linearize`` predict).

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

import os
import warnings
from ctypes import byref
from dataclasses import dataclass
from typing import Any, Callable, Iterable

from fmpy.fmi2 import (calloc, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE, free)

from .component import Component, base_type, base_unit, open_component, typed
from .errors import RunError, RunWarning, with_article
from .exchange import Exchange
from .ssd import Connection, SystemSpec

ALGORITHMS = ("gauss-seidel", "jacobi")


def split_name(target: str, what: str) -> tuple[str, str]:
    """"component.variable" as (component, variable)."""
    component, _, variable = target.partition(".")
    if not variable:
        raise RunError(f"{what} {target}: write component.variable")
    return component, variable


@dataclass
class Link:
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


def signal_flow_order(names: list[str], edges: Iterable[tuple[str, str]],
                      can_break: Callable[[str, set[str]], bool] | None = None) -> list[str]:
    """A topological order of `names` under `edges` (source, target); ties are resolved by the
    order of `names`, and a cycle is broken at the first remaining name that lies on a cycle of
    the remaining names and, by `can_break(name, the names on its cycles)`, can break it (see
    the module's docstring). Raises RunError when no name on a remaining cycle can."""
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

    def reachable(n: str, done: set, step: dict[str, set]) -> set:
        seen, stack = set(), [n]
        while stack:
            m = stack.pop()
            for x in step[m]:
                if x not in done and x not in seen:
                    seen.add(x)
                    stack.append(x)
        return seen

    def cycle_of(n: str, done: set) -> set:
        """The names on a cycle with `n` among those not yet `done`, `n` included."""
        return (reachable(n, done, succs) & reachable(n, done, preds)) | {n}

    order, done = [], set()
    while len(order) < len(names):
        ready = [n for n in names if n not in done and preds[n] <= done]
        if ready:
            n = ready[0]
        else:
            # Every remaining name has a remaining predecessor, so a cycle remains: break it at
            # the first name on one (not at a name only downstream of it) that can break it.
            on_cycles = [n for n in names if n not in done and on_cycle(n, done)]
            if can_break is None:
                n = on_cycles[0]
            else:
                cycles = {n: cycle_of(n, done) for n in on_cycles}
                n = next((n for n in on_cycles if can_break(n, cycles[n])), None)
                if n is None:
                    members = cycles[on_cycles[0]]
                    raise RunError(f"the cycle of {', '.join(m for m in names if m in members)} has no component that "
                                   "can break it: each one's outputs on the cycle depend directly on its inputs from "
                                   "the cycle (the model structures' dependencies), an algebraic loop the runner "
                                   "cannot order")
        order.append(n)
        done.add(n)
    return order


class Master:
    def __init__(self, spec: SystemSpec, work_dir: str):
        self.spec = spec
        self.components: dict[str, Component] = {}
        for c in spec.components:
            self.components[c.name] = open_component(c, os.path.join(work_dir, f"fmu-{len(self.components)}"))
        self.callbacks = self._callbacks()
        self.links: dict[str, list[Link]] = {n: [] for n in self.components}
        driven = {}
        for c in spec.connections:
            self._link(c, driven)
        self.order = [self.components[n] for n in signal_flow_order(
            list(self.components), ((c.start[0], c.end[0]) for c in spec.connections), self.can_break)]
        # The outputs of each component, read after every step (what links and rows use).
        self.read: dict[str, dict[str, list]] = {}
        for name, comp in self.components.items():
            by_type: dict[str, list] = {}
            for v in comp.md.modelVariables:
                if v.causality == "output" and comp.exchanges(v):
                    by_type.setdefault(base_type(v), []).append(v.valueReference)
            for link in (l for links in self.links.values() for l in links if l.source is comp):
                vrs = by_type.setdefault(link.kind, [])
                if link.source_vr not in vrs:
                    vrs.append(link.source_vr)
            self.read[name] = by_type
        # The latest value of each variable read, by (base type, value reference).
        self.latest: dict[str, dict[tuple[str, int], Any]] = {n: {} for n in self.components}

    def can_break(self, name: str, cycle: set[str]) -> bool:
        """Whether component `name` can go first on a cycle of the components `cycle`: none of
        its outputs that feed them depends directly on one of its inputs they drive."""
        comp = self.components[name]
        driven = {(link.kind, link.target_vr) for link in self.links[name]
                  if link.source.name in cycle and link.source is not comp}
        if not driven:
            return True
        feeding = {(link.kind, link.source_vr) for target in cycle - {name} for link in self.links[target]
                   if link.source is comp}
        dependencies = {(base_type(u.variable), u.variable.valueReference): u.dependencies for u in comp.md.outputs}
        for output in feeding:
            if output not in dependencies:
                continue  # a parameter or calculated parameter: no input reaches it
            depends_on = dependencies[output]
            if depends_on is None:  # none declared: every input
                return False
            if any((base_type(v), v.valueReference) in driven for v in depends_on):
                return False
        return True

    def _link(self, c: Connection, driven: dict):
        what = f"connection {c.start[0]}.{c.start[1]} -> {c.end[0]}.{c.end[1]}"
        for comp_name in (c.start[0], c.end[0]):
            if comp_name not in self.components:
                raise RunError(f"{what}: there is no component {comp_name}")
        source, target = self.components[c.start[0]], self.components[c.end[0]]
        sv, tv = source.variable(c.start[1], what), target.variable(c.end[1], what)
        if sv.causality not in ("output", "calculatedParameter", "parameter"):
            raise RunError(f"{what}: {c.start[0]}.{c.start[1]} is {with_article(sv.causality)}, not an output")
        if tv.causality != "input":
            raise RunError(f"{what}: {c.end[0]}.{c.end[1]} is {with_article(tv.causality)}, not an input")
        kind = base_type(sv)
        if kind != base_type(tv):
            raise RunError(f"{what}: {with_article(sv.type)} cannot drive {with_article(tv.type)}")
        factor, offset = c.factor, c.offset
        if kind == "Real" and not c.suppress_unit_conversion:
            su, tu = source.unit(sv), target.unit(tv)
            if su and tu and su != tu:
                a, b = source.units.get(su), target.units.get(tu)
                if a is None or b is None or base_unit(a) is None or base_unit(a) != base_unit(b):
                    raise RunError(f"{what}: unit {su} cannot be converted to {tu}")
                # x in su → SI → tu, then the connection's own transformation.
                fa, oa, fb, ob = a.baseUnit.factor, a.baseUnit.offset, b.baseUnit.factor, b.baseUnit.offset
                factor, offset = factor * fa / fb, factor * (oa - ob) / fb + offset
        elif kind != "Real" and (factor != 1.0 or offset != 0.0):
            raise RunError(f"{what}: a linear transformation of {with_article(kind)}")
        if (c.end[0], c.end[1]) in driven:
            raise RunError(f"{what}: {c.end[0]}.{c.end[1]} is driven by another connection too")
        driven[(c.end[0], c.end[1])] = c
        self.links[target.name].append(Link(source, sv.valueReference, tv.valueReference, kind, factor, offset))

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
        except ImportError:  # pragma: no cover - without it the messages are the bare formats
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

    def start_values(self, overrides: list[tuple[str, Any]]) -> dict[str, list[tuple[Any, Any, str]]]:
        """The values to set, by component: the SSD's bindings, then `overrides`, typed and
        checked, each as (variable, value, origin)."""
        values: dict[str, list[tuple[Any, Any, str]]] = {n: [] for n in self.components}
        for b in self.spec.bindings:
            comp = self.components.get(b.component)
            if comp is None or b.variable not in comp.variables:
                warnings.warn(f"{b.origin}: there is no variable {b.component}.{b.variable}; its value is ignored, "
                              "as SSP prescribes", RunWarning, stacklevel=4)
                continue
            v = comp.variables[b.variable]
            if not comp.exchanges(v):
                raise RunError(comp.not_exchanged(v, b.origin))
            if v.causality not in ("parameter", "input") or v.variability == "constant":
                warnings.warn(f"{b.origin}: {b.component}.{b.variable} is {with_article(v.variability)} {v.causality}, "
                              "which cannot be parameterized; its value is ignored", RunWarning, stacklevel=4)
                continue
            values[b.component].append((v, typed(v, b.value, f"{b.origin}: {b.component}.{b.variable}"), b.origin))
        for target, value in overrides:
            name, variable = split_name(target, "--set")
            if name not in self.components:
                raise RunError(f"--set {target}: there is no component {name} "
                               f"(the components are {', '.join(self.components)})")
            v = self.components[name].variable(variable, f"--set {target}")
            if v.causality not in ("parameter", "input") or v.variability == "constant":
                raise RunError(f"--set {target}: {target} is {with_article(v.variability)} {v.causality}; "
                               "only parameters and inputs can be set")
            values[name].append((v, typed(v, value, f"--set {target}"), "--set"))
        return values

    def set_up(self, start: float, stop: float, values: dict[str, list[tuple[Any, Any, str]]]):
        """Instantiates every component, sets up the experiment and sets the values of its
        parameters (those of its inputs wait for initialization mode)."""
        self.latest = {n: {} for n in self.components}
        for comp in self.order:
            comp.time = start
            comp.instantiate(self.callbacks)
            comp.setup_experiment(start, stop)
            for v, value, _ in values[comp.name]:
                if v.causality != "input":
                    comp.set_values({base_type(v): ([v.valueReference], [value])})

    def initialize(self, values: dict[str, list[tuple[Any, Any, str]]], scales: dict[str, float] | None = None):
        """Initialization mode for every component: the bound values of its inputs, then, in
        order, its connected inputs, and out of initialization mode; then every output read,
        and the connections of `scales` ({"C.v": k}) scaled about their values now."""
        for comp in self.order:
            comp.enter_initialization()
            for v, value, _ in values[comp.name]:
                if v.causality == "input":
                    comp.set_values({base_type(v): ([v.valueReference], [value])})
        for comp in self.order:
            comp.set_values(self.inputs_of(comp, fresh=True))
            comp.exit_initialization()
        for comp in self.order:
            self.refresh(comp)
        self.unscale()
        self.scale(scales or {})

    def unscale(self):
        """Every connection back to its factor and offset as resolved."""
        for link, factor, offset in getattr(self, "unscaled", []):
            link.factor, link.offset = factor, offset
        self.unscaled = []

    def scale(self, scales: dict[str, float], values=None):
        """Each connection into an input of `scales` passes v0 + k·(x − v0) from now on, v0 its
        value now: from `latest` in initialization, or from the exchange's `values` (by base
        type) during the steps, whose setters are then made again."""
        for target, k in scales.items():
            link = self.scaled_link(target)
            self.unscaled.append((link, link.factor, link.offset))
            if values is None:
                v0 = link.value(self.latest[link.source.name])
            else:
                v0 = link.factor * values["Real"][self.exchange.position(link.source.name, "Real", link.source_vr)] \
                    + link.offset
            link.factor, link.offset = k * link.factor, k * link.offset + (1.0 - k) * v0
        if values is not None:
            for name in {split_name(t, "--scale")[0] for t in scales}:
                self.exchange.sets[name] = self.exchange.setters(name, self.links[name])
            self.plan = [(comp, self.exchange.sets[comp.name], self.exchange.do_steps[comp.name],
                          self.exchange.reads[comp.name]) for comp in self.order]

    def scaled_link(self, target: str) -> Link:
        """The connection into the input `target` ("C.v") that --scale names; a RunError if none."""
        name, variable = split_name(target, "--scale")
        comp = self.components.get(name)
        v = comp.variable(variable, f"--scale {target}") if comp else None
        link = next((l for l in self.links.get(name, []) if v is not None and l.target_vr == v.valueReference
                     and l.kind == base_type(v)), None)
        if link is None or link.kind != "Real":
            raise RunError(f"--scale {target}: not a Real input that a connection drives")
        return link

    def start_steps(self, extra: dict[str, dict[str, list[int]]]) -> Exchange:
        """The arrays and calls of the communication steps (:mod:`.exchange`), with the values
        read at initialization; `extra`: what each row reads beyond the outputs."""
        self.exchange = Exchange(self.components, self.read, self.links, extra)
        self.exchange.load(self.latest)
        self.plan = [(comp, self.exchange.sets[comp.name], self.exchange.do_steps[comp.name],
                      self.exchange.reads[comp.name]) for comp in self.order]
        return self.exchange

    def step(self, t: float, h: float, algorithm: str):
        """One communication step from `t` to `t + h`, Gauss-Seidel or Jacobi (after
        :meth:`start_steps`)."""
        end = t + h
        if algorithm == "jacobi":
            # Every input from the values at t: nothing is read before every component stepped.
            for _, sets, _, _ in self.plan:
                for set_inputs in sets:
                    set_inputs()
            for comp, _, do_step, _ in self.plan:
                do_step(t, h)
                comp.time = end
            for _, _, _, reads in self.plan:
                for read in reads:
                    read()
        else:
            for comp, sets, do_step, reads in self.plan:
                for set_inputs in sets:
                    set_inputs()
                do_step(t, h)
                comp.time = end
                for read in reads:
                    read()

    def terminate(self):
        for comp in self.order:
            comp.terminate()

    def free(self, keep_libraries: bool = False):
        """Frees every instance (and unloads its library, unless `keep_libraries`: then the
        components can be instantiated again, for another run), after reporting how often each
        of its warnings came."""
        for c in self.components.values():
            c.report_repetitions()
            c.free(keep_libraries)

    @property
    def fatal(self) -> bool:
        """Whether a component returned fmi2Fatal: its instance can never be freed."""
        return any(c.fatal for c in self.components.values())
