"""Every FMU and system through importers that share no code with fmpy: the FMU Compliance
Checker (fmuCheck), the Reference FMUs' fmusim and OpenModelica's OMSimulator; the plants also
as Model Exchange FMUs, integrated by fmuCheck and fmusim.

They are given by the environment: FMUCHECK, FMUSIM and OMSIMULATOR name the programs (`.ci/run`
points them at the copies CI keeps beside the repository). Without one, its tests
are skipped, and the run ends with one line saying what was skipped."""

from __future__ import annotations

import csv
import math
import os
import re
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from conftest import ROOT, dist, dist3, importer
from fmpy import read_model_description, simulate_fmu

FMUS = ["F16", "DuctedFan", "FixedWingGuidance", "FixedWingAutopilot", "Sensors", "Wind", "VtolGuidance",
        "VtolAttitude"]
PLANTS = ["F16", "DuctedFan"]
# the controllers that are also Model Exchange FMUs (docs/model-exchange.md)
ME_CONTROLLERS = ["FixedWingAutopilot", "VtolAttitude", "Sensors", "FixedWingGuidance", "VtolGuidance", "Wind"]
SSPS = ["F16OpenLoop", "F16PaperPath", "DuctedFanPaperAttitude", "DuctedFanMission"]
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


def default_experiment(fmu: str) -> tuple[float, float]:
    """(stop time, step size) of an FMU's DefaultExperiment."""
    e = read_model_description(fmu).defaultExperiment
    return float(e.stopTime), float(e.stepSize)


def trim_inputs(name: str, stop: float) -> np.ndarray | None:
    """The F16's command inputs held at its trim (read with fmpy) from 0 to `stop`, so that it
    flies level; the other FMUs run on their inputs' start values (the ducted fan rests on its
    legs, the controllers and sensors see a vehicle at rest)."""
    if name != "F16":
        return None
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    fmu = dist("F16.fmu")
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    f16 = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="F16", instanceName="trim")
    f16.instantiate()
    f16.setupExperiment(startTime=0.0)
    f16.enterInitializationMode()
    f16.exitInitializationMode()
    trim = f16.getReal([vr[f"trim_{c}"] for c in ("throttle", "elevator", "aileron", "rudder")])
    f16.terminate()
    f16.freeInstance()
    names = ["throttle_cmd", "elevator_cmd", "aileron_cmd", "rudder_cmd"]
    return np.array([(0.0, *trim), (stop, *trim)], dtype=[("time", float)] + [(n, float) for n in names])


def input_file(inputs: np.ndarray | None, path) -> list[str]:
    """The inputs as a CSV file (time, then one column per input), for an importer's option."""
    if inputs is None:
        return []
    with open(path, "w") as f:
        f.write(",".join(inputs.dtype.names) + "\n")
        for row in inputs.tolist():
            f.write(",".join(repr(x) for x in row) + "\n")
    return [str(path)]


def run(command: list[str], cwd, env_tmp) -> subprocess.CompletedProcess:
    """Runs an importer in `cwd` with its temporary files under `env_tmp`."""
    return subprocess.run(command, cwd=cwd, env=dict(os.environ, TMPDIR=str(env_tmp)), capture_output=True,
                          text=True, timeout=600)


# --- fmuCheck -----------------------------------------------------------------------------------

@pytest.mark.parametrize("name", FMUS)
def test_fmucheck_finds_no_error_and_no_warning(name, tmp_path):
    """The description checked against the standard, then a CS run over the default experiment at
    its step size (the F16 at its trim), every FMI call checked, warnings logged (-l 3)."""
    fmu_check = importer("FMUCHECK")
    fmu = dist(f"{name}.fmu")
    stop, step = default_experiment(fmu)
    inputs = input_file(trim_inputs(name, stop), tmp_path / "in.csv")
    p = run([fmu_check, "-k", "cs", "-h", repr(step), "-n", "0", "-l", "3", "-t", str(tmp_path),
             *(["-i", *inputs] if inputs else []), "-o", str(tmp_path / "out.csv"), fmu], tmp_path, tmp_path)
    log = p.stdout + p.stderr
    assert p.returncode == 0, log
    summary = log[log.index("FMU check summary:"):]
    assert re.search(r"FMU reported:\s+0 warning\(s\) and error\(s\)", summary), log
    assert re.search(r"Checker reported:\s+0 Warning\(s\)\s+0 Error\(s\)", summary), log
    rows = np.genfromtxt(tmp_path / "out.csv", delimiter=",", names=True, deletechars="")
    assert len(rows) == round(stop / step) + 1 and math.isclose(rows["time"][-1], stop), rows["time"][[0, -1]]


@pytest.mark.parametrize("name", PLANTS)
def test_fmucheck_integrates_the_plant_as_model_exchange_with_no_error_and_no_warning(name, tmp_path):
    """fmuCheck's own forward-Euler integration of the Model Exchange interface over the default
    experiment (the F16 at its trim, the ducted fan at rest on its legs), every call checked:
    0 errors and 0 warnings from the checker and the FMU, and the plant where it started."""
    fmu_check = importer("FMUCHECK")
    fmu = dist(f"{name}.fmu")
    stop, step = default_experiment(fmu)
    # Euler needs a step below the fastest mode: the ducted fan's legs (its solver_step, 1 ms).
    step = {"F16": step, "DuctedFan": 0.001}[name]
    inputs = input_file(trim_inputs(name, stop), tmp_path / "in.csv")
    out = tmp_path / "out.csv"
    p = run([fmu_check, "-k", "me", "-h", repr(step), "-n", "100", "-l", "3", "-t", str(tmp_path),
             *(["-i", *inputs] if inputs else []), "-o", str(out), fmu], tmp_path, tmp_path)
    log = p.stdout + p.stderr
    assert p.returncode == 0, log
    summary = log[log.index("FMU check summary:"):]
    assert re.search(r"FMU reported:\s+0 warning\(s\) and error\(s\)", summary), log
    assert re.search(r"Checker reported:\s+0 Warning\(s\)\s+0 Error\(s\)", summary), log
    rows = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    assert math.isclose(rows["time"][-1], stop), rows["time"][[0, -1]]
    # Euler is first order: the trimmed F16 keeps its altitude to a few metres, the fan stays put
    assert abs(rows["h"][-1] - rows["h"][0]) < {"F16": 5.0, "DuctedFan": 1e-3}[name], rows["h"][[0, -1]]


# The archive of each FMI version.
ARCHIVE = {"2.0": dist, "3.0": dist3}


@pytest.mark.parametrize("version", ARCHIVE)
@pytest.mark.parametrize("name", PLANTS)
def test_fmusim_integrates_the_plant_as_model_exchange_as_it_flies_in_co_simulation(name, version, tmp_path):
    """fmusim's CVODE on the Model Exchange interface over the default experiment (the F16 at its
    trim, the ducted fan at rest on its legs), with no message at level warning; the steady
    flight is the Co-Simulation run's (measured: within 1.5e-12 m in h, 1.2e-9 m in pos_n), in
    both FMI versions."""
    fmusim = importer("FMUSIM")
    fmu = ARCHIVE[version](f"{name}.fmu")
    stop, step = default_experiment(fmu)
    trim = trim_inputs(name, stop)
    inputs = input_file(trim, tmp_path / "in.csv")
    out = tmp_path / "out.csv"
    p = run([fmusim, "--interface-type", "me", "--solver", "cvode", "--tolerance", "1e-6", "--stop-time", repr(stop),
             "--output-interval", repr(step), "--log-level", "warning",
             *(["--input-file", *inputs] if inputs else []), "--output-file", str(out), fmu], tmp_path, tmp_path)
    assert p.returncode == 0 and not p.stdout.strip() and not p.stderr.strip(), p.stdout + p.stderr
    theirs = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    ours = simulate_fmu(fmu, stop_time=stop, output_interval=step, fmi_type="CoSimulation", input=trim)
    np.testing.assert_allclose(theirs["time"][-1], stop)
    for output, tolerance in [("h", 1e-6), ("pos_n", 1e-6), ("theta", 1e-9), ("vt", 1e-9)]:
        at = [np.searchsorted(theirs["time"], t + 1e-9, side="right") - 1 for t in ours["time"]]
        difference = np.abs(theirs[output][at] - ours[output]).max()
        print(f"{name} FMI {version} in fmusim (ME, CVODE at 1e-6) against CS: {output} {difference:.1e}")
        assert difference < tolerance, (output, difference)


@pytest.mark.parametrize("name", ME_CONTROLLERS)
def test_fmucheck_integrates_the_controller_as_model_exchange_with_no_error_and_no_warning(name, tmp_path):
    """fmuCheck's forward Euler on a controller's Model Exchange interface over its default
    experiment at the inputs' start values, every call checked: 0 errors and 0 warnings from the
    checker and the FMU, every output finite to the stop time."""
    fmu_check = importer("FMUCHECK")
    fmu = dist(f"{name}.fmu")
    stop, step = default_experiment(fmu)
    out = tmp_path / "out.csv"
    p = run([fmu_check, "-k", "me", "-h", repr(step), "-n", "100", "-l", "3", "-t", str(tmp_path),
             "-o", str(out), fmu], tmp_path, tmp_path)
    log = p.stdout + p.stderr
    assert p.returncode == 0, log
    summary = log[log.index("FMU check summary:"):]
    assert re.search(r"FMU reported:\s+0 warning\(s\) and error\(s\)", summary), log
    assert re.search(r"Checker reported:\s+0 Warning\(s\)\s+0 Error\(s\)", summary), log
    rows = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    assert math.isclose(rows["time"][-1], stop), rows["time"][[0, -1]]
    assert all(np.isfinite(rows[n]).all() for n in rows.dtype.names), log


# Off trim, so that the integrators and lags move: start values (inputs, parameters) and, for
# Sensors, a ramp of its true airspeed (fmusim interpolates it in ME, holds it in CS).
ME_START = {
    "FixedWingAutopilot": {"nz_cmd": 1.2, "bank_error": 0.1, "vt_cmd": 150, "vt": 148, "beta": 0.02, "r": 0.05,
                           "trim_throttle": 0.3, "trim_elevator": -0.02},
    "VtolAttitude": {"phi_cmd": 0.02, "theta_cmd": -0.03, "psi_cmd": 0.02, "h": 10, "h_cmd": 10.1,
                     "rotor_speed": 1032},
    "Sensors": {"vt_lag": 0.2, "q_lag": 0.05, "q_true": 0.1, "psi_lag": 0.5, "psi_true": 0.3},
    # flying north along the paper path's first line 10 m to its right, drifting further right
    # (the ramp of pos_e below); no state, the progress held
    "FixedWingGuidance": {"pos_n": 10, "pos_e": 10, "vel_n": 156, "vt": 156, "alpha": 0.04, "theta": 0.04},
    # hovering 1 m off the hold (the mission's one item), moving: the velocity command's lag
    # and the integrator move
    "VtolGuidance": {"mission": "hover 100", "vel_n": 0.2, "psi": 0.3},
    # the mean wind and a gust: the field alone (no state)
    "Wind": {"mean_speed": 3, "gust_start": 1, "gust_length": 4, "gust_amplitude": 5, "gust_down": 1},
}
# inputs that change: a ramp of each's (fmusim interpolates it in ME, holds it in CS)
ME_RAMPS = {"Sensors": ("vt_true", 150.0, 160.0), "FixedWingGuidance": ("pos_e", 10.0, 40.0),
            "VtolGuidance": ("pos_n", 1.0, 1.0)}
# measured: the largest difference of an output between ME (CVODE at 1e-8) and CS (the default
# communication step) relative to the larger of 1 and the output, with margin
ME_AGAINST_CS = {"FixedWingAutopilot": 1e-3, "VtolAttitude": 2e-2, "Sensors": 1e-4, "FixedWingGuidance": 2e-3,
                 "VtolGuidance": 1e-2, "Wind": 1e-12}


@pytest.mark.parametrize("name", ME_CONTROLLERS)
def test_fmusim_integrates_the_controller_as_model_exchange_as_it_runs_in_co_simulation(name, tmp_path):
    """fmusim's CVODE on a controller's Model Exchange interface over its default experiment, off
    trim, with no message at level warning: every output finite to the stop time and within the
    communication step's discretization of fmusim's own Co-Simulation run."""
    fmusim = importer("FMUSIM")
    fmu = dist(f"{name}.fmu")
    stop, step = default_experiment(fmu)
    starts = [a for k, v in ME_START[name].items()
              for a in ("--start-value", k, v if isinstance(v, str) else repr(float(v)))]
    ramp = None
    if name in ME_RAMPS:
        variable, first, last = ME_RAMPS[name]
        ramp = np.array([(0.0, first), (stop, last)], dtype=[("time", float), (variable, float)])
    inputs = input_file(ramp, tmp_path / "in.csv")
    runs = {}
    for kind in ("me", "cs"):
        out = tmp_path / f"{kind}.csv"
        solver = ["--solver", "cvode", "--tolerance", "1e-8"] if kind == "me" else []
        p = run([fmusim, "--interface-type", kind, *solver, "--stop-time", repr(stop), "--output-interval", repr(step),
                 "--log-level", "warning", *starts, *(["--input-file", *inputs] if inputs else []),
                 "--output-file", str(out), fmu], tmp_path, tmp_path)
        assert p.returncode == 0 and not p.stdout.strip() and not p.stderr.strip(), p.stdout + p.stderr
        runs[kind] = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    me, cs = runs["me"], runs["cs"]
    np.testing.assert_allclose(me["time"][-1], stop)
    outputs = [n for n in cs.dtype.names if n != "time"]
    assert all(np.isfinite(me[n]).all() for n in outputs)
    at = [np.searchsorted(me["time"], t + 1e-9, side="right") - 1 for t in cs["time"]]
    worst, where = max((np.max(np.abs(me[n][at] - cs[n]) / np.maximum(1.0, np.abs(cs[n]))), n) for n in outputs)
    moved = max(np.ptp(cs[n]) for n in outputs)
    print(f"{name} in fmusim, ME (CVODE at 1e-8) against CS ({step} s): largest difference {worst:.1e} at {where}")
    assert moved > 1e-3, "off trim, the outputs move"
    assert worst < ME_AGAINST_CS[name], (where, worst)


# --- fmusim -------------------------------------------------------------------------------------

@pytest.mark.parametrize("version", ARCHIVE)
@pytest.mark.parametrize("name", FMUS)
def test_fmusim_simulates_it_with_the_numbers_of_fmpy(name, version, tmp_path):
    """A CS run over the default experiment (the F16 at its trim), with no message at level
    warning: the same outputs as fmpy's simulate_fmu, row by row (fmusim writes 16 significant
    digits), in both FMI versions."""
    fmusim = importer("FMUSIM")
    fmu = ARCHIVE[version](f"{name}.fmu")
    stop, step = default_experiment(fmu)
    trim = trim_inputs(name, stop)
    inputs = input_file(trim, tmp_path / "in.csv")
    out = tmp_path / "out.csv"
    p = run([fmusim, "--interface-type", "cs", "--stop-time", repr(stop), "--output-interval", repr(step),
             "--log-level", "warning", *(["--input-file", *inputs] if inputs else []), "--output-file", str(out),
             fmu], tmp_path, tmp_path)
    assert p.returncode == 0 and not p.stdout.strip() and not p.stderr.strip(), p.stdout + p.stderr
    theirs = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    ours = simulate_fmu(fmu, stop_time=stop, output_interval=step, fmi_type="CoSimulation", input=trim)
    assert len(theirs) == len(ours) == round(stop / step) + 1
    np.testing.assert_allclose(theirs["time"], ours["time"], rtol=0, atol=1e-9)
    outputs = [v.name for v in read_model_description(fmu).modelVariables
               if v.causality == "output" and v.type in ("Real", "Integer", "Boolean", "Float64", "Int32")]
    assert outputs
    for output in outputs:
        np.testing.assert_allclose(theirs[output], ours[output].astype(float), rtol=1e-12, atol=1e-12,
                                   err_msg=output)


# --- OMSimulator --------------------------------------------------------------------------------

def ssd_of(ssp: str) -> ET.Element:
    with zipfile.ZipFile(ssp) as z:
        return ET.fromstring(z.read("SystemStructure.ssd"))


def plant_of(ssd: ET.Element) -> str:
    names = [c.get("name") for c in ssd.iter(f"{SSD}Component")]
    return next(n for n in names if n in ("F16", "DuctedFan"))


def libcosim_final_position(ssp: str, plant: str, stop: float, step: float) -> list[float]:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    execution = CosimExecution.from_ssp_file(ssp_path=ssp, step_size=int(round(step * 1e9)))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    index = next(s.index for s in execution.slave_infos() if s.name.decode() == plant)
    vr = {v.name: v.valueReference for v in read_model_description(dist(f"{plant}.fmu")).modelVariables}
    assert execution.simulate_until(target_time=int(round(stop * 1e9)))
    return observer.last_real_values(slave_index=index, variable_references=[vr["pos_n"], vr["pos_e"], vr["h"]])


@pytest.mark.parametrize("name", SSPS)
def test_omsimulator_flies_the_system_as_libcosim_does(name, tmp_path):
    """OMSimulator 2.1.3 runs the SSP to its stop time (which it must be given: it ignores the
    SSD's default experiment), from a working directory that is not the repository's, with not
    one error or warning line in its log (its exit status is 0 even then); the plant ends where
    it ends in libcosim: within 3.3e-9 m measured, about the 12 significant digits of
    OMSimulator's result file (1e-6 m asserted)."""
    oms = importer("OMSIMULATOR")
    ssp = dist(f"{name}.ssp")
    ssd = ssd_of(ssp)
    experiment = ssd.find(f"{SSD}DefaultExperiment")
    stop = float(experiment.get("stopTime"))
    step = float(next(e for e in experiment.iter() if e.tag.endswith("FixedStepAlgorithm")).get("baseStepSize"))
    out = tmp_path / "out.csv"
    p = run([oms, f"--stopTime={stop!r}", f"--resultFile={out}", ssp], tmp_path, tmp_path)
    log = p.stdout + p.stderr
    assert p.returncode == 0, log
    problems = [line for line in log.splitlines() if re.match(r"\s*(error|warning)\b", line)]
    assert not problems, log
    with open(out) as f:
        rows = list(csv.DictReader(f))
    assert math.isclose(float(rows[-1]["time"]), stop, abs_tol=1e-9), rows[-1]["time"]
    plant = plant_of(ssd)
    system = ssd.find(f"{SSD}System").get("name")
    prefix = f"{ssd.get('name')}.{system}.{plant}."
    theirs = [float(rows[-1][prefix + v]) for v in ("pos_n", "pos_e", "h")]
    ours = libcosim_final_position(ssp, plant, stop, step)
    assert np.abs(np.subtract(theirs, ours)).max() < 1e-6, (theirs, ours)
    assert not [d for d in os.listdir(tmp_path) if d.startswith(ssd.get("name") + "-")], "a working folder left"
