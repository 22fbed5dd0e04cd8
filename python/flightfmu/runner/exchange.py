"""The values the components exchange in the communication steps, kept in arrays, so that a
step makes the FMI calls and a few numpy operations and nothing per variable in Python.

For each base type (Real, Integer, Boolean; an Enumeration is an Integer) one vector holds
every variable the master reads, each component's in one block: its outputs and the sources
of its connections (read after its step), then the recorded variables that are neither (read
for each row). Each component's connected inputs of a type are gathered from that vector by
index into a buffer of their own (``factor·x + offset`` applied where a connection transforms
or converts), which ``fmi2Set<Type>`` (``fmi3SetFloat64``, ...) takes as it is. The FMI calls go
to the C functions of the library fmpy loaded, with ctypes arrays of value references and
arguments made once (:meth:`Component.transfer`, :meth:`Component.stepper`; an FMI 3.0
Boolean, a byte, goes through the wrappers), with the failures and warnings of :meth:`Component.call`; the values
are the same bits fmpy's list wrappers would pass. String variables, which no array holds, go through the wrappers.

Setup and initialization use the component's typed get and set and the master's ``latest``;
:meth:`Exchange.load` takes the values from there once the components have left
initialization mode.
"""

from __future__ import annotations

import ctypes
from typing import Any, Callable

import numpy as np

from .component import Component

# Each numeric base type: the numpy and ctypes types of its values.
NUMERIC = {
    "Real": (np.float64, ctypes.c_double),
    "Integer": (np.int32, ctypes.c_int),  # fmi2Integer, fmi3Int32
    "Boolean": (np.int32, ctypes.c_int),  # fmi2Boolean (an fmi3Boolean is converted by the wrappers)
}


def vr_array(vrs: list[int]):
    return (ctypes.c_uint * len(vrs))(*vrs)


def pointer(array: np.ndarray, ctype):
    """A ctypes pointer to the first element of the contiguous `array` (which must stay alive)."""
    return ctypes.cast(array.ctypes.data, ctypes.POINTER(ctype))


class Exchange:
    """The vectors of values read, by base type, and the calls of each component's steps."""

    def __init__(self, components: dict[str, Component], reads: dict[str, dict[str, list[int]]],
                 links: dict[str, list], extra: dict[str, dict[str, list[int]]]):
        """`reads`: what each component's step reads, by base type; `links`: each component's
        resolved connections (the master's); `extra`: what each row reads beyond `reads`."""
        self.components = components
        # Position of each variable read in its type's vector, by (component, type, vr).
        self.index: dict[tuple[str, str, int], int] = {}
        sizes: dict[str, int] = {}
        blocks: list[tuple[str, str, list[int], bool]] = []  # (component, type, vrs, after each step)
        for name in components:
            for after_step, by_type in ((True, reads.get(name, {})), (False, extra.get(name, {}))):
                for kind, vrs in by_type.items():
                    if not vrs:
                        continue
                    start = sizes.get(kind, 0)
                    for i, vr in enumerate(vrs):
                        self.index[(name, kind, vr)] = start + i
                    sizes[kind] = start + len(vrs)
                    blocks.append((name, kind, vrs, after_step))
        self.values: dict[str, Any] = {kind: np.zeros(n, dtype=NUMERIC[kind][0]) if kind in NUMERIC else [None] * n
                                       for kind, n in sizes.items()}
        self.reads: dict[str, list[Callable[[], None]]] = {n: [] for n in components}
        self.row_reads: list[Callable[[], None]] = []
        for name, kind, vrs, after_step in blocks:
            start = self.index[(name, kind, vrs[0])]
            read = self._reader(components[name], kind, vrs, start)
            (self.reads[name] if after_step else self.row_reads).append(read)
        self.sets: dict[str, list[Callable[[], None]]] = {name: self.setters(name, links[name]) for name in components}
        self.do_steps = {name: self._stepper(comp) for name, comp in components.items()}

    def setters(self, name: str, links: list) -> list[Callable[[], None]]:
        """The calls that set component `name`'s connected inputs (`links`, the master's), one per
        base type (made again when a connection's factor or offset changes: Master.scale)."""
        return [self._setter(self.components[name], kind, [l for l in links if l.kind == kind])
                for kind in dict.fromkeys(l.kind for l in links)]

    def load(self, latest: dict[str, dict[tuple[str, int], Any]]):
        """The values the master read at initialization (its ``latest``)."""
        for (name, kind, vr), i in self.index.items():
            if (kind, vr) in latest[name]:
                self.values[kind][i] = latest[name][(kind, vr)]

    def position(self, name: str, kind: str, vr: int) -> int:
        return self.index[(name, kind, vr)]

    # --- The calls, made once -------------------------------------------------------------

    def _reader(self, comp: Component, kind: str, vrs: list[int], start: int) -> Callable[[], None]:
        """Get<kind> of `vrs` into the type's vector at `start`."""
        values = self.values[kind]
        block = values[start:start + len(vrs)] if kind in NUMERIC else None
        raw = comp.transfer("Get", kind, vr_array(vrs), len(vrs), pointer(block, NUMERIC[kind][1])) \
            if kind in NUMERIC else None
        if raw is None:
            def read():
                got = comp.get_values(kind, vrs)
                if block is not None:
                    block[:] = got
                else:
                    values[start:start + len(vrs)] = got
            return read
        return _raw_call(comp, comp.typed_function("Get", kind), raw, block)

    def _setter(self, comp: Component, kind: str, links: list) -> Callable[[], None]:
        """Set<kind> of `comp`'s connected inputs of that type to their sources' values."""
        values = self.values[kind]
        vrs = [l.target_vr for l in links]
        sources = np.array([self.index[(l.source.name, kind, l.source_vr)] for l in links], dtype=np.intp)
        if kind not in NUMERIC:
            def set_strings():
                comp.set_values({kind: (vrs, [values[i] for i in sources])})
            return set_strings
        buffer = np.zeros(len(links), dtype=NUMERIC[kind][0])
        # The connections that transform (Real only): factor·x + offset, as Link.value computes.
        moved = [i for i, l in enumerate(links) if kind == "Real" and (l.factor != 1.0 or l.offset != 0.0)]
        where = np.array(moved, dtype=np.intp)
        moved_sources = sources[where]
        factors = np.array([links[i].factor for i in moved], dtype=np.float64)
        offsets = np.array([links[i].offset for i in moved], dtype=np.float64)
        take = values.take

        def gather():
            take(sources, out=buffer)
            if moved:
                buffer[where] = values[moved_sources] * factors + offsets

        raw = comp.transfer("Set", kind, vr_array(vrs), len(vrs), pointer(buffer, NUMERIC[kind][1]))
        if raw is None:
            def set_wrapped():
                gather()
                comp.set_values({kind: (vrs, buffer.tolist())})
            return set_wrapped
        call = _raw_call(comp, comp.typed_function("Set", kind), raw, buffer)

        def set_values():
            gather()
            call()
        return set_values

    def _stepper(self, comp: Component) -> Callable[[float, float], None]:
        return comp.stepper()


def _raw_call(comp: Component, function: str, raw: Callable[[], int], keep) -> Callable[[], None]:
    """A get or set through `raw` (:meth:`Component.transfer`: the C function with its
    arguments made once), with the failures and warnings of Component.call; `keep`: the array
    the call reads or writes, kept alive with it."""
    def call():
        if comp.fatal:
            raise comp.not_called(function)
        before = comp.logged
        comp.new_warnings.clear()
        try:
            status = raw()
        except Exception as e:
            comp.new_warnings.clear()
            raise comp.error(f"{function} failed: {e}", before) from None
        if status > 1:
            raise comp.failed(function, status, before)
        if comp.new_warnings:
            comp.report_warnings(function)
    call.keep = keep
    return call
