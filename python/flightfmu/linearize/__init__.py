"""Linear models and modes of a plant FMU at its trim: ``python -m flightfmu.linearize FMU``.

The FMU (Model Exchange) trims itself at initialization with the parameters given (for the
F-16 any `trim_mode`, `vt_0`, `h_0`, `xcg`, ...); its inputs are set to the trim; at that point
A, B, C, D come from its exact directional derivatives (`plant.py`), in the states the FMU
names by its `*_0` parameters (for the F-16 the book's vt, alpha, beta, phi, theta, psi, p,
q, r, pos_n, pos_e, h, power, and with the servos on elevator, aileron, rudder) by an exact
change of variables (`states.py`), and the modes are named by what moves in them
(`modes.py`). SI units throughout.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from . import modes as mode_names
from . import states as state_change
from .plant import LinearizeError, Plant, base_type

__all__ = ["LinearModel", "LinearizeError", "linearize"]

# How far from steady the non-kinematic states may drift at the trim (SI rates) before the
# linear model is flagged as taken away from an equilibrium.
STEADY = 1e-6
# States whose rates a trim leaves nonzero: the position, the heading (in a turn), and the
# Euler angles, whose rows come from the kinematics.
MOVING = ("pos_n", "pos_e", "h", "phi", "theta", "psi")


@dataclass
class LinearModel:
    fmu: str
    settings: dict[str, str]
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    trim: dict[str, float]
    units: dict[str, str]
    derivatives: str
    modes: list = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        return {
            "fmu": self.fmu,
            "settings": self.settings,
            "derivatives": self.derivatives,
            "states": self.states,
            "inputs": self.inputs,
            "outputs": self.outputs,
            "units": self.units,
            "trim": self.trim,
            "A": self.A.tolist(),
            "B": self.B.tolist(),
            "C": self.C.tolist(),
            "D": self.D.tolist(),
            "modes": [m.as_dict() for m in self.modes],
            "notes": self.notes,
        }

    def write_json(self, path: str):
        with open(path, "w") as f:
            json.dump(self.as_dict(), f, indent=1, allow_nan=False, default=float)
            f.write("\n")


def _unit(variable) -> str:
    unit = variable.declaredType.unit if variable.unit is None and variable.declaredType is not None else variable.unit
    return unit or "1"


def model_state_names(plant: Plant, outputs: list[str], G_all: np.ndarray) -> list[str]:
    """The outputs named as the FMU's `*_0` parameters, in their order, then the outputs that
    are one of the FMU's states alone (the position, the servos) covering a state no other
    name depends on."""
    names = [p.removesuffix("_0") for p, v in plant.variables.items()
             if p.endswith("_0") and v.causality == "parameter" and p.removesuffix("_0") in outputs]
    rows = {name: G_all[outputs.index(name)] for name in outputs}
    covered = np.zeros(plant.n, dtype=bool)
    for name in names:  # (what a derivative by central differences leaves as noise is not a dependence)
        covered |= np.abs(rows[name]) > 1e-9 * np.abs(rows[name]).max()
    for name in outputs:
        j = state_change.unit_row(rows[name])
        if name not in names and j is not None and not covered[j]:
            names.append(name)
            covered[j] = True
    return names


def linearize(path: str, settings: dict[str, str] | None = None, wind: bool = False,
              outputs: list[str] | None = None) -> LinearModel:
    """The linear model of the FMU at path, trimmed with `settings` (name → value text)."""
    settings = dict(settings or {})
    plant = Plant(path, settings)
    try:
        md_vars = plant.variables
        inputs = [n for n, v in md_vars.items() if v.causality == "input" and base_type(v) == "Real"
                  and (wind or not n.startswith("wind_"))]
        all_outputs = [n for n, v in md_vars.items() if v.causality == "output" and base_type(v) == "Real"
                       and v.variability == "continuous"]
        unknown = [n for n in (outputs or []) if n not in all_outputs]
        if unknown:
            raise LinearizeError(f"not continuous Real outputs of {path}: {', '.join(unknown)}")
        chosen = list(outputs) if outputs else all_outputs
        A, B, C_all, D_all = plant.jacobians(inputs, all_outputs)
        names = model_state_names(plant, all_outputs, C_all)
        rows = [all_outputs.index(n) for n in names]
        G = C_all[rows]
        notes = [f"the FMU warned: {m}" for m in plant.messages]
        values = dict(zip(names, plant.real(names)))
        f = plant.derivatives()
        rates = dict(zip(names, G @ f))
        unsteady = {n: r for n, r in rates.items() if n not in MOVING and abs(r) > STEADY}
        if unsteady:
            notes.append("not a steady trim (" + ", ".join(f"d{n}/dt = {r:.3g}" for n, r in unsteady.items())
                         + "): the linear model holds at this point, not around an equilibrium")
        wind_now = [n for n in md_vars if n.startswith("wind_") and md_vars[n].causality == "input"]
        if wind_now and np.any(plant.real(wind_now) != 0.0):
            notes.append("a wind is set: the air-data rows are exact only where the attitude is steady")
        out_rows = [all_outputs.index(n) for n in chosen]
        Az, Bz, Cz, Dz = state_change.change(A, B, C_all[out_rows], D_all[out_rows], G, names, values,
                                             G_u=D_all[rows])
        trim = values | dict(zip(inputs, plant.real(inputs)))
        units = {n: _unit(md_vars[n]) for n in names + inputs + chosen}
        model = LinearModel(fmu=path, settings=settings, states=names, inputs=inputs, outputs=chosen,
                            A=Az, B=Bz, C=Cz, D=Dz, trim=trim, units=units,
                            derivatives=plant.derivatives_source, notes=notes)
    finally:
        plant.free()
    if "alpha" in names and "vt" in names:
        model.modes = mode_names.identify(model.A, names)
    else:
        model.modes = mode_names.identify_plain(model.A, names)
    return model


def matrix_text(name: str, M: np.ndarray, rows: list[str], columns: list[str]) -> str:
    """A labelled matrix, every entry to 5 significant digits."""
    width = max(11, max((len(c) for c in columns), default=0) + 1)
    head = f"{name:<12}" + "".join(f"{c:>{width}}" for c in columns)
    lines = [head]
    for r, row in zip(rows, M):
        lines.append(f"{r:<12}" + "".join(f"{v:>{width}.4e}" if v != 0.0 else f"{'0':>{width}}" for v in row))
    return "\n".join(lines)


def report(model: LinearModel) -> str:
    """What the command line prints: the trim, A, B, C, D and the modes."""
    trim = ", ".join(f"{n} {v:.6g} {model.units.get(n, '')}".rstrip() for n, v in model.trim.items())
    parts = [f"linear model of {model.fmu}" + (f" with {', '.join(f'{k}={v}' for k, v in model.settings.items())}"
                                                if model.settings else "") + f"; Jacobians by {model.derivatives}",
             f"trim: {trim}",
             matrix_text("A", model.A, model.states, model.states),
             matrix_text("B", model.B, model.states, model.inputs),
             matrix_text("C", model.C, model.outputs, model.states),
             matrix_text("D", model.D, model.outputs, model.inputs),
             "modes:\n" + mode_names.table(model.modes)]
    parts += [f"note: {n}" for n in model.notes]
    return "\n\n".join(parts)

