"""A whole SSP system linearized: every component's A, B, C, D wired as the SSD wires them.

The operating point. The system is read by the runner (its SSD reader and its master: the
components, their connections resolved with their factors and unit conversions, the
signal-flow order, the bound and ``--set`` values); each component is instantiated as Model
Exchange and initialized as the master initializes the Co-Simulation instances (parameters,
then in initialization mode its bound inputs, then in order its connected inputs from its
sources, and out of initialization mode): the plant trims itself there and the controllers
start from their initial states. In continuous-time mode the connected inputs are then set
from their sources, in order, until they no longer change (the back edges of the order got
their values from sources still in initialization mode).

The components. A, B, C, D of each at that point, over its connected Real inputs and the Real
outputs its connections read, from ``fmi2GetDirectionalDerivative`` (FMI 3.0: ``fmi3...``) where the FMU provides it,
else central differences (:mod:`.plant`; the output says which, per component). A plant (a
component whose outputs include five or more of its own ``*_0`` parameters' names: F16,
DuctedFan) is taken in those states by the exact change of variables of :mod:`.states`; a
controller in the FMU's own continuous states. Integer and Boolean connections (a guidance
phase, ``landed``) and outputs that are not continuous (``trim_*``) are held: they carry no
deviation.

The closed loop. With the inputs u = M y (M: each connection's factor, offsets vanish in
deviations) and y = C x + D u, y = (I − D M)⁻¹ C x and A_cl = A + B M (I − D M)⁻¹ C.

A loop broken at a connection (into input b): the connection is cut, an input e drives b and
z is what the connection would pass; the loop transfer is L = −z/e (so the closed loop is
1/(1 + L) and a connection multiplied by k is 1 + k·L: k = the gain margin is the edge of
stability), with every other connection closed.

The sampled loop. The co-simulation holds each component's inputs over a communication step
h (zero-order hold) and, in Gauss-Seidel order, gives a component the outputs of the
components before it at t_k+1 and those after it at t_k: a one-step delay on every back
edge. :func:`sampled` builds that discrete system exactly (each component's own ZOH, then
the master's order), which python-control's ``c2d`` of the closed loop cannot: it would hold
nothing inside the loop.
"""

from __future__ import annotations

import math
import os
import tempfile
import zipfile
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from ..runner.errors import RunError
from ..runner.master import Master
from ..runner.simulation import parse_overrides
from ..runner.ssd import read_ssd
from . import modes as mode_names
from . import model_state_names
from . import states as state_change
from .plant import LinearizeError, Plant, base_type, calls, unpacked

# How many passes of setting the connected inputs at the operating point, and when they agree.
PASSES = 50
AGREE = 1e-12
# A plant names at least this many of its outputs by its `*_0` parameters.
PLANT_STATES = 5


@dataclass
class Part:
    """One component's linear model: ẋ = A x + B u, y = C x + D u in deviations."""
    name: str
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    derivatives: str
    plant: bool = False
    modes: list = field(default_factory=list)  # a plant's open-loop modes, for the names


@dataclass
class Wiring:
    """The parts and the connections between them: u = M y."""
    parts: list[Part]  # in the master's order
    M: np.ndarray
    inputs: list[tuple[str, str]]  # (component, input) of each row of M
    outputs: list[tuple[str, str]]  # (component, output) of each column of M
    h: float

    @property
    def states(self) -> list[str]:
        return [f"{p.name}.{s}" for p in self.parts for s in p.states]

    def blocks(self):
        """Block-diagonal A, B, C, D of all the parts."""
        return (scipy.linalg.block_diag(*[p.A for p in self.parts]),
                _block(p.B for p in self.parts), _block(p.C for p in self.parts), _block(p.D for p in self.parts))

    def closed(self, cut: int | None = None):
        """A, B, C, D of the system with row `cut` of M opened: e drives that input, z is what
        the connection would pass. Without a cut, A_cl alone."""
        A, B, C, D = self.blocks()
        M = self.M.copy()
        if cut is None:
            N = self._solve(M, D)
            return A + B @ M @ N @ C
        row = M[cut].copy()
        M[cut] = 0.0
        E = np.zeros((M.shape[0], 1))
        E[cut, 0] = 1.0
        N = self._solve(M, D)
        Ab = A + B @ M @ N @ C
        Bb = B @ M @ N @ D @ E + B @ E
        Cz = row[None, :] @ N @ C
        Dz = row[None, :] @ N @ D @ E
        return Ab, Bb, Cz, Dz

    @staticmethod
    def _solve(M, D):
        I = np.eye(D.shape[0])
        try:
            return np.linalg.inv(I - D @ M)
        except np.linalg.LinAlgError:
            raise LinearizeError("the connections close an algebraic loop with no solution (I - D M is singular)") \
                from None

    def row(self, component: str, variable: str) -> int:
        return self.inputs.index((component, variable))


def _block(matrices) -> np.ndarray:
    matrices = list(matrices)
    rows = sum(m.shape[0] for m in matrices)
    cols = sum(m.shape[1] for m in matrices)
    out = np.zeros((rows, cols))
    r = c = 0
    for m in matrices:
        out[r:r + m.shape[0], c:c + m.shape[1]] = m
        r, c = r + m.shape[0], c + m.shape[1]
    return out


def zoh(A: np.ndarray, B: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Φ = e^{Ah}, Γ = ∫₀ʰ e^{As} ds B: the exact discretization with the input held."""
    n, m = A.shape[0], B.shape[1]
    block = np.zeros((n + m, n + m))
    block[:n, :n], block[:n, n:] = A * h, B * h
    E = scipy.linalg.expm(block)
    return E[:n, :n], E[:n, n:]


def sampled(w: Wiring, cut: int | None = None):
    """The co-simulation as a discrete system over one Gauss-Seidel communication step: the
    state is every part's x and every output y (what the master holds between steps); each
    part, in the master's order, takes its inputs from the latest outputs (or, at the cut,
    from e) and steps with them held. Returns (Ad, Bd, Cz, Dz) (Bd, Cz, Dz for a cut only)."""
    n = sum(len(p.states) for p in w.parts)
    ny = len(w.outputs)
    dim = n + ny + (cut is not None)
    T = np.eye(dim)
    x0 = y0 = 0
    x_at, y_at, u_at = {}, {}, {}
    for p in w.parts:
        x_at[p.name] = slice(x0, x0 + len(p.states))
        x0 += len(p.states)
    for p in w.parts:
        y_at[p.name] = slice(n + y0, n + y0 + len(p.outputs))
        y0 += len(p.outputs)
    u0 = 0
    for p in w.parts:
        u_at[p.name] = slice(u0, u0 + len(p.inputs))
        u0 += len(p.inputs)
    M = w.M.copy()
    z = None
    if cut is not None:
        M[cut] = 0.0
    for p in w.parts:
        rows = u_at[p.name]
        U = M[rows] @ T[n:n + ny]
        if cut is not None and rows.start <= cut < rows.stop:
            z = w.M[cut] @ T[n:n + ny]  # what the connection would pass, read as the part reads it
            U[cut - rows.start] += T[-1]
        Phi, Gamma = zoh(p.A, p.B, w.h)
        X = Phi @ T[x_at[p.name]] + Gamma @ U
        Y = p.C @ X + p.D @ U
        T[x_at[p.name]] = X
        T[y_at[p.name]] = Y
    if cut is None:
        return T, None, None, None
    s = slice(0, n + ny)
    return T[s, s], T[s, -1:], z[None, s], z[None, -1:]


class Held:
    """A component without Model Exchange, held (``--hold``): a Co-Simulation instance
    initialized as the master initializes it, whose outputs are the operating point's and carry
    no deviation (its loops open), and which is never stepped."""

    def __init__(self, path: str, instance: str):
        md, directory = unpacked(path)
        self.md, self.variables, self.n, self.messages, self.initialized = md, {v.name: v for v in md.modelVariables}, 0, [], False
        self.state_names = []
        self.calls = calls(md, directory, instance, self.messages, cs=True)
        self.fmu = self.calls.fmu

    set, put, get, free = Plant.set, Plant.put, Plant.get, Plant.free


def operating_point(ssp: str, overrides, work: str, at: float | None = None, hold=()):
    """The system's components as Model Exchange instances at the operating point (their
    start, or with `at` the state reached by flying them there: :func:`fly`), and the master
    that resolved the system."""
    if os.path.isfile(ssp) and zipfile.is_zipfile(ssp):
        with zipfile.ZipFile(ssp) as z:
            z.extractall(os.path.join(work, "ssp"))
        spec = read_ssd(os.path.join(work, "ssp"))
    else:
        spec = read_ssd(ssp)
    master = Master(spec, work)
    values = master.start_values(parse_overrides(overrides))
    start = spec.start_time or 0.0
    sources = {c.name: c.source for c in spec.components}
    instances: dict[str, Plant] = {}
    try:
        for comp in master.order:
            if comp.name in hold:
                instances[comp.name] = plant = Held(sources[comp.name], comp.name)
            elif comp.md.modelExchange is None:
                raise LinearizeError(f"component {comp.name}: {os.path.basename(sources[comp.name])} has no Model "
                                     "Exchange interface: linearizing needs every component's derivatives (or "
                                     f"--hold {comp.name}: its outputs held at the operating point, its loops open)")
            else:
                instances[comp.name] = plant = Plant(sources[comp.name], instance=comp.name, initialize=False)
            plant.calls.setup(start)
            for v, value, _ in values[comp.name]:
                if v.causality != "input":
                    plant.set(v.name, value)
        for comp in master.order:
            plant = instances[comp.name]
            plant.calls.enter_initialization()
            for v, value, _ in values[comp.name]:
                if v.causality == "input":
                    plant.set(v.name, value)
        for comp in master.order:
            _set_inputs(master, instances, comp.name, discrete=True)
            instances[comp.name].calls.exit_initialization()
        for comp in master.order:
            plant = instances[comp.name]
            if isinstance(plant, Held):
                plant.initialized = True
                continue
            plant.calls.enter_continuous_time()
            plant.initialized = True
        converged = False
        for _ in range(PASSES):
            changed = max(_set_inputs(master, instances, comp.name) for comp in master.order)
            if changed <= AGREE:
                converged = True
                break
        if at is not None and at > start:
            if hold:
                raise LinearizeError("--at and --hold: a held component cannot be flown in Model Exchange")
            fly(master, instances, start, at, spec.step_size or 0.01)
    except LinearizeError:
        for plant in instances.values():
            plant.free()
        raise
    except Exception as e:
        messages = "; ".join(m for p in instances.values() for m in p.messages)
        for plant in instances.values():
            plant.free()
        raise LinearizeError(f"{ssp}: {messages or e}") from None
    return master, instances, converged, start


def fly(master: Master, instances: dict[str, Plant], start: float, stop: float, h: float):
    """Flies the Model Exchange instances together from `start` to `stop`: every state
    integrated by classic RK4 in steps of `h`, the connected inputs set from the outputs at
    each stage (the continuous loop, not the sampled co-simulation: our FMUs refuse a
    Co-Simulation instance's state in a Model Exchange one, so the runner's flight cannot be
    carried over)."""
    order = [instances[c.name] for c in master.order]

    def rates(t, x):
        for p, xi in zip(order, x):
            p.fmu.setTime(t)
            if p.n:
                p.set_states(xi)
        for c in master.order:
            _set_inputs(master, instances, c.name)
        return [p.derivatives() if p.n else xi for p, xi in zip(order, x)]

    x = [p.states() if p.n else np.zeros(0) for p in order]
    steps = max(1, math.ceil((stop - start) / h - 1e-9))
    dt = (stop - start) / steps
    for k in range(steps):
        t = start + k * dt
        k1 = rates(t, x)
        k2 = rates(t + dt / 2, [a + dt / 2 * b for a, b in zip(x, k1)])
        k3 = rates(t + dt / 2, [a + dt / 2 * b for a, b in zip(x, k2)])
        k4 = rates(t + dt, [a + dt * b for a, b in zip(x, k3)])
        x = [a + dt / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(x, k1, k2, k3, k4)]
    rates(stop, x)


def _set_inputs(master: Master, instances: dict[str, Plant], name: str, discrete: bool = False) -> float:
    """Sets `name`'s connected inputs from its sources' outputs (the Integer and Boolean ones
    with `discrete` only: in initialization, as Model Exchange allows; in continuous time they
    are held); the largest relative change."""
    plant = instances[name]
    changed = 0.0
    for link in master.links[name]:
        if link.kind not in ("Real", "Integer", "Boolean") or (link.kind != "Real" and not discrete):
            continue
        x = instances[link.source.name].get(link.kind, link.source_vr)
        value = link.factor * x + link.offset if link.kind == "Real" else x
        if link.kind == "Real":
            before = plant.get("Real", link.target_vr)
            changed = max(changed, abs(value - before) / max(1.0, abs(value)))
        plant.put(link.kind, link.target_vr, value)
    return changed


def part_of(name: str, plant: Plant, inputs: list[str], outputs: list[str]) -> Part:
    """The linear model of one component at its current point (of a held one: no states, its
    outputs independent of its inputs)."""
    if isinstance(plant, Held):
        return Part(name, [], inputs, outputs, np.zeros((0, 0)), np.zeros((0, len(inputs))),
                    np.zeros((len(outputs), 0)), np.zeros((len(outputs), len(inputs))),
                    "none: held (--hold), its outputs fixed at the operating point, its loops open")
    md_vars = plant.variables
    continuous = [n for n, v in md_vars.items() if v.causality == "output" and base_type(v) == "Real"
                  and v.variability == "continuous"]
    A, B, C_all, D_all = plant.jacobians(inputs, continuous)
    rows = {n: i for i, n in enumerate(continuous)}

    def pick(C_all, D_all):
        C = np.zeros((len(outputs), C_all.shape[1]))
        D = np.zeros((len(outputs), len(inputs)))
        for k, o in enumerate(outputs):
            if o in rows:  # else held: a discrete output (a trim) carries no deviation
                C[k], D[k] = C_all[rows[o]], D_all[rows[o]]
        return C, D

    named = model_state_names(plant, continuous, C_all) if plant.n else []
    own = [n for n in named if n + "_0" in md_vars]
    if len(own) >= PLANT_STATES:
        G = C_all[[rows[n] for n in named]]
        values = dict(zip(named, plant.real(named)))
        C, D = pick(C_all, D_all)
        Az, Bz, Cz, Dz = state_change.change(A, B, C, D, G, named, values, G_u=D_all[[rows[n] for n in named]])
        part = Part(name, named, inputs, outputs, Az, Bz, Cz, Dz, plant.derivatives_source, plant=True)
        part.modes = (mode_names.identify(Az, named) if "alpha" in named and "vt" in named
                      else mode_names.identify_plain(Az, named))
        return part
    C, D = pick(C_all, D_all)
    return Part(name, list(plant.state_names), inputs, outputs, A, B, C, D, plant.derivatives_source)


def wire(master: Master, instances: dict[str, Plant], h: float) -> Wiring:
    """Every component's linear model and the matrix M of the connections."""
    names = [c.name for c in master.order]
    real_vr = {n: {v.valueReference: v.name for v in instances[n].variables.values() if base_type(v) == "Real"}
               for n in names}
    inputs = {n: [] for n in names}
    outputs = {n: [] for n in names}
    for n in names:
        for link in master.links[n]:
            if link.kind != "Real":
                continue
            inputs[n].append(real_vr[n][link.target_vr])
            source_name = real_vr[link.source.name][link.source_vr]
            if source_name not in outputs[link.source.name]:
                outputs[link.source.name].append(source_name)
    parts = [part_of(n, instances[n], inputs[n], outputs[n]) for n in names]
    u_index = [(p.name, u) for p in parts for u in p.inputs]
    y_index = [(p.name, y) for p in parts for y in p.outputs]
    M = np.zeros((len(u_index), len(y_index)))
    for n in names:
        for link in master.links[n]:
            if link.kind == "Real":
                i = u_index.index((n, real_vr[n][link.target_vr]))
                j = y_index.index((link.source.name, real_vr[link.source.name][link.source_vr]))
                M[i, j] = link.factor
    return Wiring(parts, M, u_index, y_index, h)


@dataclass
class Pole:
    eigenvalue: complex
    component: str
    mode: str
    dominant: list[str]

    @property
    def natural_frequency(self) -> float:
        return abs(self.eigenvalue)

    @property
    def damping(self) -> float | None:
        w = abs(self.eigenvalue)
        return -self.eigenvalue.real / w if w > mode_names.ZERO else None

    def as_dict(self) -> dict:
        return {"re": self.eigenvalue.real, "im": self.eigenvalue.imag, "natural_frequency_rad_s":
                self.natural_frequency, "damping": self.damping, "component": self.component, "mode": self.mode,
                "dominant_states": self.dominant}


def poles(w: Wiring, A: np.ndarray) -> list[Pole]:
    """The closed-loop poles (Im ≥ 0), each named by the component with the most participation
    in it and, in a plant, by the open-loop mode whose participations it resembles most."""
    names = w.states
    result = []
    for lam, part in mode_names._poles(A, names):
        share = {}
        for p in w.parts:
            share[p.name] = sum(part[f"{p.name}.{s}"] for s in p.states)
        component = max(share, key=share.get)
        owner = next(p for p in w.parts if p.name == component)
        ranked = sorted(part.items(), key=lambda kv: -kv[1])
        dominant = [n for n, v in ranked if v >= 0.1] or [ranked[0][0]]
        if owner.plant and owner.modes:
            mine = np.array([part[f"{component}.{s}"] for s in owner.states])
            best = max(owner.modes, key=lambda m: float(np.dot(mine, [m.participation.get(s, 0.0)
                                                                      for s in owner.states])))
            mode = best.name
        else:
            mode = " ".join(n.split(".", 1)[1] for n in dominant if n.startswith(component + "."))
        result.append(Pole(lam, component, mode, dominant))
    result.sort(key=lambda p: -p.eigenvalue.real)
    return result
