"""Flying dist/F16.fmu with fmpy: a trimmed flight and an elevator doublet."""

from __future__ import annotations

import math

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

CONTROLS = ["throttle_cmd", "elevator_cmd", "aileron_cmd", "rudder_cmd"]
TRIMS = ["trim_throttle", "trim_elevator", "trim_aileron", "trim_rudder"]
OUTPUTS = ["vt", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r", "pos_n", "pos_e", "h",
           "nz", "power", "thrust", "elevator", "aileron", "rudder"]


def doublet(t: float, start: float = 1.0, width: float = 1.0, amplitude: float = math.radians(2.0)) -> float:
    """Elevator doublet: trailing edge up (nose up, negative) for `width`, then down."""
    if start <= t < start + width:
        return -amplitude
    if start + width <= t < start + 2 * width:
        return amplitude
    return 0.0


def fly(fmu_path: str, parameters: dict[str, float] | None = None, stop_time: float = 60.0,
        step: float = 0.01, elevator: callable | None = None) -> tuple[np.ndarray, dict[str, float]]:
    """Trims the F-16 at initialization, sets the commands to the trim and flies `stop_time`
    seconds; `elevator(t)` is added to the trim elevator. Returns the recorded outputs
    (a structured array with `time`, `elevator_cmd` and OUTPUTS) and the trim."""
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="f16")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        for name, value in (parameters or {}).items():
            if name == "trim_mode":
                fmu.setInteger([vr[name]], [int(value)])
            else:
                fmu.setReal([vr[name]], [value])
        fmu.exitInitializationMode()
        trim = dict(zip(TRIMS, fmu.getReal([vr[n] for n in TRIMS])))
        fmu.setReal([vr[n] for n in CONTROLS], [trim[n] for n in TRIMS])
        output_vrs = [vr[n] for n in OUTPUTS]
        steps = int(round(stop_time / step))
        rows = np.zeros(steps + 1, dtype=[("time", float), ("elevator_cmd", float)] + [(n, float) for n in OUTPUTS])
        rows[0] = (0.0, trim["trim_elevator"], *fmu.getReal(output_vrs))
        for k in range(steps):
            t = k * step
            command = trim["trim_elevator"] + (elevator(t) if elevator else 0.0)
            fmu.setReal([vr["elevator_cmd"]], [command])
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            rows[k + 1] = ((k + 1) * step, command, *fmu.getReal(output_vrs))
        fmu.terminate()
    finally:
        fmu.freeInstance()
    return rows, trim
