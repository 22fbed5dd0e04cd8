"""dist/F16.fmu through real importers: fmpy (validate, its own master, FMU2Slave) and
libcosim (libcosimpy), with the same numbers from each."""

import math

import numpy as np
import pytest
from conftest import dist
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from flightfmu.f16 import OUTPUTS, doublet, fly

STEP = 0.01


@pytest.fixture(scope="module")
def fmu():
    return dist("F16.fmu")


@pytest.fixture(scope="module")
def trimmed(fmu):
    return fly(fmu, stop_time=60.0, step=STEP)


@pytest.fixture(scope="module")
def doublet_run(fmu):
    return fly(fmu, parameters={"xcg": 0.30}, stop_time=20.0, step=STEP, elevator=doublet)


def test_fmpy_validates_the_fmu_without_a_problem(fmu):
    assert validate_fmu(fmu) == []


def test_the_description_declares_the_interface(fmu):
    md = read_model_description(fmu)
    variables = {v.name: v for v in md.modelVariables}
    for name in ["throttle_cmd", "elevator_cmd", "aileron_cmd", "rudder_cmd", "wind_n", "wind_e", "wind_d"]:
        assert variables[name].causality == "input"
    for name in OUTPUTS + ["mach", "qbar", "vel_n", "vel_e", "vel_d", "u", "v", "w", "ax", "ay", "az"]:
        assert variables[name].causality == "output", name
    assert variables["trim_throttle"].variability == "discrete"
    assert variables["alpha"].unit == "rad" and variables["alpha"].declaredType is None
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert all(v.description for v in md.modelVariables)


def test_the_trimmed_f16_flies_level_for_60_s(trimmed):
    rows, trim = trimmed
    assert trim["trim_throttle"] == pytest.approx(0.1385, abs=5e-5)
    assert math.degrees(trim["trim_elevator"]) == pytest.approx(-0.7588, abs=5e-5)
    assert abs(rows["h"][-1] - rows["h"][0]) < 1.0
    assert abs(rows["vt"][-1] - rows["vt"][0]) < 0.1


def test_the_doublet_pitches_nose_up_then_down_and_recovers(doublet_run):
    rows, _ = doublet_run
    t = rows["time"]
    nz_up = rows["nz"][(t > 1.0) & (t < 2.0)].max()
    nz_down = rows["nz"][(t > 2.0) & (t < 3.0)].min()
    assert nz_up > 1.5 and nz_down < 0.5, (nz_up, nz_down)
    # At xcg 0.30 the airframe is stable: the short period has died out by 20 s.
    assert abs(rows["q"][-1]) < math.radians(0.5)




@pytest.mark.parametrize("run", ["trimmed", "doublet_run"])
def test_fmpy_simulate_fmu_gives_the_same_flight(fmu, run, request):
    rows, trim = request.getfixturevalue(run)
    parameters = {"xcg": 0.30} if run == "doublet_run" else {}
    signals = np.zeros(len(rows), dtype=[(n, float) for n in ["time", "throttle_cmd", "elevator_cmd", "aileron_cmd",
                                                               "rudder_cmd", "wind_n", "wind_e", "wind_d"]])
    signals["time"] = rows["time"]
    signals["throttle_cmd"] = trim["trim_throttle"]
    signals["elevator_cmd"] = np.append(rows["elevator_cmd"][1:], rows["elevator_cmd"][-1])
    signals["aileron_cmd"] = trim["trim_aileron"]
    signals["rudder_cmd"] = trim["trim_rudder"]
    result = simulate_fmu(fmu, start_values=parameters, input=signals, output=OUTPUTS, step_size=STEP,
                          output_interval=STEP, stop_time=rows["time"][-1], fmi_type="CoSimulation")
    assert len(result) == len(rows)
    for name in OUTPUTS:
        np.testing.assert_allclose(result[name][1:], rows[name][1:], rtol=1e-12, atol=1e-12, err_msg=name)


@pytest.mark.parametrize("run", ["trimmed", "doublet_run"])
def test_libcosim_gives_the_same_numbers_as_fmpy(fmu, run, request):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    rows, trim = request.getfixturevalue(run)
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    nanos = int(round(STEP * 1e9))
    execution = CosimExecution.from_step_size(step_size=nanos)
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="f16"))
    manipulator = CosimManipulator.create_override()
    observer = CosimObserver.create_last_value()
    assert execution.add_manipulator(manipulator=manipulator)
    assert execution.add_observer(observer=observer)
    if run == "doublet_run":
        assert execution.real_initial_value(slave_index=index, variable_reference=vr["xcg"], value=0.30)
    for control, trim_name in [("throttle_cmd", "trim_throttle"), ("aileron_cmd", "trim_aileron"),
                               ("rudder_cmd", "trim_rudder"), ("elevator_cmd", "trim_elevator")]:
        assert execution.real_initial_value(slave_index=index, variable_reference=vr[control], value=trim[trim_name])
    output_vrs = [vr[n] for n in OUTPUTS]
    for k in range(len(rows) - 1):
        assert manipulator.slave_real_values(index, [vr["elevator_cmd"]], [float(rows["elevator_cmd"][k + 1])])
        assert execution.step(), f"libcosim step {k} failed"
        values = observer.last_real_values(slave_index=index, variable_references=output_vrs)
        np.testing.assert_allclose(values, [rows[n][k + 1] for n in OUTPUTS], rtol=1e-12, atol=1e-12,
                                   err_msg=f"step {k}")
