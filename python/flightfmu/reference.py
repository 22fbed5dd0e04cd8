"""Reference results: a short run of each FMU alone, through fmpy, with the inputs a
representative flight would give it. `modelDescription/<id>_ref.csv` holds them (the time,
every input as set, then every output); `python/tests/test_reference_results.py` reruns them
and compares. After a change of behaviour that is meant, `cargo xtask references` rewrites
them (the same as `python -m flightfmu.reference --dist dist --out modelDescription`).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
from dataclasses import dataclass, field
from typing import Callable

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from flightfmu.files import directory_problem, dist_problem

# Each value within TOLERANCE times its column's largest magnitude (at least 1) of the reference.
TOLERANCE = 1e-7
DIGITS = 10


def held(t: float, steps: list[tuple[float, float]], before: float = 0.0) -> float:
    """A signal that jumps to each value at its time: steps = [(time, value), ...]."""
    value = before
    for time, new in steps:
        if t >= time - 1e-9:
            value = new
    return value


@dataclass
class Scenario:
    stop: float
    step: float
    parameters: dict = field(default_factory=dict)
    # inputs(t, first) -> {name: value} at each communication point; `first` holds the outputs
    # after initialization (the plants' trim), and is empty in initialization mode.
    inputs: Callable[[float, dict], dict] = lambda t, first: {}


def _f16_inputs(t, first):
    doublet = held(t, [(1.0, -math.radians(1.0)), (2.0, math.radians(1.0)), (3.0, 0.0)])
    trim = {name: first.get(f"trim_{name}", 0.0) for name in ["throttle", "elevator", "aileron", "rudder"]}
    return {"throttle_cmd": trim["throttle"], "elevator_cmd": trim["elevator"] + doublet,
            "aileron_cmd": trim["aileron"] + held(t, [(3.0, math.radians(2.0)), (3.5, 0.0)]),
            "rudder_cmd": trim["rudder"], "wind_n": held(t, [(4.0, -5.0)]), "wind_e": 0.0, "wind_d": 0.0}


def _ductedfan_inputs(t, first):
    pitch = held(t, [(0.5, 0.02), (0.8, 0.0)])
    return {"rotor_speed_cmd": first.get("trim_rotor_speed", 0.0) + held(t, [(1.2, 20.0)]),
            "vane1_cmd": pitch, "vane2_cmd": 0.0, "vane3_cmd": -pitch, "vane4_cmd": 0.0,
            "wind_n": held(t, [(1.5, -3.0)]), "wind_e": 0.0, "wind_d": 0.0}


def _fixedwing_guidance_inputs(t, first):
    # Along the paper's first line at 156 m/s, 2 m right of it and 1 m low, then into the arc.
    return {"pos_n": 156.0 * t, "pos_e": 2.0, "h": -1.0, "vel_n": 156.0, "vel_e": 0.0, "vel_d": 0.0,
            "vt": 156.0, "alpha": 0.05, "beta": 0.0, "phi": 0.0, "theta": 0.05, "psi": 0.0}


def _fixedwing_autopilot_inputs(t, first):
    return {"nz_cmd": held(t, [(0.5, 2.0), (1.5, 1.0)], 1.0), "bank_error": held(t, [(2.0, 0.3)]),
            "nz": held(t, [(0.7, 1.5), (1.7, 1.0)], 1.0), "p": held(t, [(2.2, 0.2)]), "q": held(t, [(0.6, 0.05)]),
            "r": 0.0, "beta": held(t, [(2.5, 0.02)]), "vt": 150.0, "vt_cmd": 156.0,
            "trim_throttle": 0.3, "trim_elevator": -0.02}


SENSED = ["vt", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r", "pos_n", "pos_e", "h",
          "vel_n", "vel_e", "vel_d", "ax", "ay", "az", "nz"]


def _sensors_inputs(t, first):
    truth = {name: 0.1 * (i + 1) * held(t, [(0.5, 1.0), (2.0, -1.0)]) for i, name in enumerate(SENSED)}
    truth["vt"] += 156.0
    truth["psi"] = 3.0 + 0.2 * t  # crosses +pi: wrapped the short way
    return {f"{name}_true": value for name, value in truth.items()}


def _wind_inputs(t, first):
    # A vehicle at 60 m/s climbing through 1000 ft to 2000 ft (the interpolated band) while
    # turning: the turbulence's scales, intensities and rotation all move.
    return {"airspeed": 60.0, "altitude": 250.0 + 100.0 * t, "heading": 0.5 * t}


def _vtol_attitude_inputs(t, first):
    return {"theta_cmd": held(t, [(0.5, math.radians(5.0)), (2.0, 0.0)]), "phi_cmd": held(t, [(2.5, math.radians(5.0))]),
            "psi_cmd": 0.0, "h_cmd": held(t, [(1.0, 1.0)]), "climb_rate_cmd": 0.0,
            "theta": held(t, [(0.6, math.radians(2.0)), (2.1, 0.0)]), "phi": held(t, [(2.6, math.radians(2.0))]),
            "psi": 0.0, "p": 0.0, "q": held(t, [(0.55, 0.2), (0.65, 0.0)]), "r": 0.0, "h": held(t, [(1.5, 0.5)]),
            "vel_d": held(t, [(1.2, -0.5), (1.8, 0.0)]), "vt": 0.5, "alpha": 0.0, "beta": 0.0,
            "rotor_speed": 1000.0, "trim_rotor_speed": 1000.0, "landed": 0.0}


def _vtol_guidance_inputs(t, first):
    # A vehicle that climbs to 2 m in 4 s, then flies north at 1 m/s.
    climbing = t < 4.0
    return {"pos_n": 0.0 if climbing else t - 4.0, "pos_e": 0.0, "h": min(0.5 * t, 2.0), "psi": 0.0,
            "vel_n": 0.0 if climbing else 1.0, "vel_e": 0.0, "vel_d": -0.5 if climbing else 0.0}


SCENARIOS: dict[str, Scenario] = {
    "F16": Scenario(5.0, 0.025, {"xcg": 0.3}, _f16_inputs),
    "DuctedFan": Scenario(2.0, 0.01, {"h_0": 5.0, "ground": False}, _ductedfan_inputs),
    "FixedWingGuidance": Scenario(2.0, 0.01, {}, _fixedwing_guidance_inputs),
    "FixedWingAutopilot": Scenario(3.0, 0.01, {}, _fixedwing_autopilot_inputs),
    "Sensors": Scenario(3.0, 0.01, {"seed": 7, "sample_period": 0.02, "h_lag": 0.2, "psi_lag": 0.1, "vt_bias": 0.5,
                                    "vt_noise": 0.3, "alpha_noise": 0.002, "pos_n_noise": 1.0}, _sensors_inputs),
    "Wind": Scenario(4.0, 0.02, {"mean_speed": 5.0, "mean_from": math.pi / 4, "step_time": 1.0, "step_speed": 10.0,
                                 "step_from": math.pi / 2, "gust_start": 2.0, "gust_length": 1.5,
                                 "gust_amplitude": 4.0, "gust_from": math.pi, "gust_down": 2.0,
                                 "turbulence_w20": 10.0, "turbulence_seed": 3}, _wind_inputs),
    "VtolAttitude": Scenario(3.0, 0.01, {}, _vtol_attitude_inputs),
    "VtolGuidance": Scenario(6.0, 0.02, {"mission": "takeoff 2\ngoto 3 0 2 speed 1\nhover 1\nland\n"},
                             _vtol_guidance_inputs),
}


# Each variable type: how a value is converted, and the name of fmpy's get and set methods.
TYPES = {"Real": (float, "Real"), "Integer": (int, "Integer"), "Boolean": (bool, "Boolean"),
         "String": (str, "String"), "Float64": (float, "Float64"), "Int32": (int, "Int32")}


class _Typed:
    """Get and set by name, typed by the model description (FMI 2.0 Real, Integer, Boolean,
    String; FMI 3.0 Float64, Int32, Boolean, String)."""

    def __init__(self, fmu: FMU2Slave | FMU3Slave, md):
        self.fmu = fmu
        self.variables = {v.name: v for v in md.modelVariables}

    def set(self, values: dict):
        for name, value in values.items():
            v = self.variables[name]
            convert, method = TYPES[v.type]
            getattr(self.fmu, f"set{method}")([v.valueReference], [convert(value)])

    def get(self, names: list[str]) -> list[float]:
        values = []
        for name in names:
            v = self.variables[name]
            values.append(float(getattr(self.fmu, f"get{TYPES[v.type][1]}")([v.valueReference])[0]))
        return values


def simulate(fmu_path: str, scenario: Scenario) -> tuple[list[str], list[list[float]]]:
    """Runs `scenario` on the FMU (FMI 2.0 or 3.0 Co-Simulation); returns the column names
    and the rows (one per communication point, from the start)."""
    md = read_model_description(fmu_path)
    fmi3 = md.fmiVersion.startswith("3.")
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    fmu = (FMU3Slave if fmi3 else FMU2Slave)(guid=md.guid, unzipDirectory=extract(fmu_path),
                                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName="reference")
    typed = _Typed(fmu, md)
    rows = []
    fmu.instantiate()
    try:
        if fmi3:
            fmu.enterInitializationMode(startTime=0.0)
        else:
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
        typed.set(scenario.parameters)
        typed.set(scenario.inputs(0.0, {}))
        fmu.exitInitializationMode()
        first = dict(zip(outputs, typed.get(outputs)))
        steps = int(round(scenario.stop / scenario.step))
        for k in range(steps + 1):
            t = k * scenario.step
            applied = {name: 0.0 for name in inputs} | scenario.inputs(t, first)
            typed.set({name: applied[name] for name in inputs})
            rows.append([t] + [applied[name] for name in inputs] + typed.get(outputs))
            if k < steps:
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=scenario.step)
        fmu.terminate()
    finally:
        fmu.freeInstance()
    return ["time"] + inputs + outputs, rows


def write(path: str, columns: list[str], rows: list[list[float]]):
    with open(path, "w", newline="") as f:
        out = csv.writer(f, lineterminator="\n")
        out.writerow(columns)
        for row in rows:
            out.writerow([f"{x:.{DIGITS}g}" for x in row])


def read(path: str) -> tuple[list[str], list[list[float]]]:
    with open(path, newline="") as f:
        lines = list(csv.reader(f))
    return lines[0], [[float(x) for x in line] for line in lines[1:]]


def differences(columns, rows, ref_columns, ref_rows) -> list[str]:
    """What differs from the reference beyond TOLERANCE, one line per column (empty: none)."""
    if columns != ref_columns:
        return [f"columns {columns} instead of {ref_columns}"]
    if len(rows) != len(ref_rows):
        return [f"{len(rows)} rows instead of {len(ref_rows)}"]
    found = []
    for j, name in enumerate(columns):
        scale = max([1.0] + [abs(r[j]) for r in ref_rows])
        errors = [abs(r[j] - s[j]) for r, s in zip(rows, ref_rows)]
        worst = max(range(len(errors)), key=errors.__getitem__)
        if errors[worst] > TOLERANCE * scale:
            found.append(f"{name}: {rows[worst][j]!r} instead of {ref_rows[worst][j]!r} at t = {rows[worst][0]:g}")
    return found


def main(argv: list[str] | None = None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dist", default="dist")
    parser.add_argument("--out", default="modelDescription")
    args = parser.parse_args(argv)
    wrong = dist_problem(args.dist, [f"{identifier}.fmu" for identifier in SCENARIOS]) or (
        os.path.exists(args.out) and directory_problem(args.out, "the directory of the reference results"))
    if wrong:
        print(f"error: {wrong}", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    for identifier, scenario in SCENARIOS.items():
        columns, rows = simulate(os.path.join(args.dist, f"{identifier}.fmu"), scenario)
        path = os.path.join(args.out, f"{identifier}_ref.csv")
        write(path, columns, rows)
        print(f"wrote {path} ({len(rows)} rows, {len(columns)} columns)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
