"""The SSPs in dist/ and the runner: schema validity, both master algorithms, the same numbers
as libcosim, overrides, errors with the FMU's message, reproducible seeds, and an SSP written
by another tool's conventions (.ssv file, system-level binding, linear transformation)."""

import glob
import math
import os
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from conftest import ROOT, dist
from fmpy import read_model_description
from lxml import etree

from flightfmu.runner import RunError, RunWarning, read_ssd, run, signal_flow_order

SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "schema", "ssp1.0")
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
STEP = 0.01


@pytest.fixture(scope="module")
def ssp():
    return dist("F16OpenLoop.ssp")


@pytest.fixture(scope="module")
def gauss_seidel(ssp):
    return run(ssp, stop=30.0, step=STEP)


@pytest.fixture(scope="module")
def jacobi(ssp):
    return run(ssp, stop=30.0, step=STEP, algorithm="jacobi")


def runner(*args):
    """The command line, as a user types it; returns (exit status, stderr)."""
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
    p = subprocess.run([sys.executable, "-m", "flightfmu.runner", *args], capture_output=True, text=True, env=env,
                       cwd=ROOT, timeout=300)
    return p.returncode, p.stderr


def all_ssps():
    paths = sorted(glob.glob(os.path.join(ROOT, "dist", "*.ssp")))
    assert paths, "no dist/*.ssp: run `cargo xtask dist`"
    return paths


@pytest.mark.parametrize("name", ["Sensors", "Wind"])
def test_fmpy_validates_the_sensors_and_wind_fmus(name):
    from fmpy.validation import validate_fmu
    assert validate_fmu(dist(f"{name}.fmu")) == []


def test_every_ssd_and_parameter_set_validates_against_the_ssp_1_0_schema():
    ssd_schema = etree.XMLSchema(file=os.path.join(SCHEMA, "SystemStructureDescription.xsd"))
    ssv_schema = etree.XMLSchema(file=os.path.join(SCHEMA, "SystemStructureParameterValues.xsd"))
    for path in all_ssps():
        with zipfile.ZipFile(path) as z:
            ssd = etree.fromstring(z.read("SystemStructure.ssd"))
            assert ssd_schema.validate(ssd), f"{path}: {ssd_schema.error_log}"
            # The 1.0 schema takes inline parameter sets as xs:any: check them on their own.
            for parameter_set in ssd.iter(f"{SSV}ParameterSet"):
                assert ssv_schema.validate(etree.ElementTree(parameter_set)), f"{path}: {ssv_schema.error_log}"
            for name in z.namelist():
                if name.endswith(".ssv"):
                    assert ssv_schema.validate(etree.fromstring(z.read(name))), f"{path} {name}: {ssv_schema.error_log}"


def test_every_ssp_carries_the_fmus_its_components_use(tmp_path):
    for i, path in enumerate(all_ssps()):
        with zipfile.ZipFile(path) as z:
            z.extractall(tmp_path / str(i))
        spec = read_ssd(str(tmp_path / str(i)))
        for c in spec.components:
            assert os.path.isfile(c.source), f"{path}: {c.name} -> {c.source}"
            assert read_model_description(c.source).coSimulation is not None


def test_the_open_loop_f16_flies_its_trim_until_the_wind_step(gauss_seidel):
    rows = gauss_seidel
    t = rows["time"]
    before = t < 19.995
    assert np.all(rows["Wind.wind_n"][before] == 0.0) and np.all(rows["Wind.wind_n"][~before] == -30.0)
    assert np.ptp(rows["F16.h"][before]) < 0.1 and np.ptp(rows["F16.vt"][before]) < 0.01
    # The headwind adds 30 m/s of airspeed at once; the ground speed does not jump.
    k = int(round(20.0 / STEP))
    assert rows["F16.vt"][k] - rows["F16.vt"][k - 1] == pytest.approx(30.0, abs=0.1)
    assert abs(rows["F16.vel_n"][k] - rows["F16.vel_n"][k - 1]) < 0.1


def test_gauss_seidel_passes_values_within_the_step_and_jacobi_one_step_later(gauss_seidel, jacobi):
    k = int(round(20.0 / STEP))
    # Gauss-Seidel: the F16 steps after the wind, so it flies the wind of the step's end.
    assert gauss_seidel["F16.vt"][k] - gauss_seidel["F16.vt"][k - 1] > 29.0
    assert jacobi["F16.vt"][k] - jacobi["F16.vt"][k - 1] < 0.1
    assert jacobi["F16.vt"][k + 1] - jacobi["F16.vt"][k] > 29.0
    # A transparent sensor channel: the same value (Gauss-Seidel), the previous one (Jacobi).
    np.testing.assert_array_equal(gauss_seidel["Sensors.h"], gauss_seidel["F16.h"])
    np.testing.assert_array_equal(jacobi["Sensors.h"][1:], jacobi["F16.h"][:-1])
    assert jacobi["Sensors.h"][0] == jacobi["F16.h"][0]
    # The two algorithms fly the same flight to within the one-step shift.
    assert np.max(np.abs(gauss_seidel["F16.h"] - jacobi["F16.h"])) < 0.5


def test_the_sensors_are_wired_with_the_ssd_bindings(gauss_seidel):
    rows = gauss_seidel
    noise = rows["Sensors.vt"] - rows["F16.vt"]
    assert np.std(noise) == pytest.approx(0.2, rel=0.1)  # vt_noise = 0.2
    # psi_lag 0.05 s: the measured heading trails the true one.
    assert np.max(np.abs(rows["Sensors.psi"] - rows["F16.psi"])) > 0
    assert np.max(np.abs(rows["Sensors.psi"] - rows["F16.psi"])) < 1e-3


def test_libcosim_runs_the_ssp_with_the_numbers_of_the_runner_in_jacobi_mode(ssp, jacobi):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    # libcosim passes each step size as the difference of two communication points in double
    # (0.03 - 0.02 = 0.009999999999999998): results agree to about 1e-11, not bit for bit.
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssp, step_size=int(round(STEP * 1e9)))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    names = sorted({c.split(".")[0] for c in jacobi.dtype.names[1:]})
    slaves = {}
    for name in names:
        index = execution.slave_index_from_instance_name(name)
        assert index is not None, name
        md = read_model_description(dist(f"{name}.fmu"))  # in F16OpenLoop, instances are named as their FMUs
        vr = {v.name: v.valueReference for v in md.modelVariables}
        columns = [c for c in jacobi.dtype.names[1:] if c.startswith(name + ".")]
        slaves[name] = (index, columns, [vr[c.split(".", 1)[1]] for c in columns])
    for k in range(1, len(jacobi)):
        assert execution.step(), f"libcosim step {k} failed"
        for name, (index, columns, vrs) in slaves.items():
            values = observer.last_real_values(slave_index=index, variable_references=vrs)
            expected = [jacobi[c][k] for c in columns]
            np.testing.assert_allclose(values, expected, rtol=1e-9, atol=1e-12,
                                       err_msg=f"{name} at t = {jacobi['time'][k]}")


def test_a_parameter_override_from_the_command_line_takes_effect(ssp, tmp_path):
    out = tmp_path / "results.csv"
    status, err = runner(ssp, "--stop", "21", "--step", "0.02", "--algorithm", "jacobi", "--set", "Wind.step_speed=10",
                         "--set", "Wind.step_from=1.5707963267948966", "--record", "Wind.wind_e,F16.vt,F16.xcg",
                         "--out", str(out), "--quiet")
    assert status == 0, err
    assert err == ""
    rows = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    assert list(rows.dtype.names) == ["time", "Wind.wind_e", "F16.vt", "F16.xcg"]
    assert len(rows) == 1051 and rows["time"][-1] == 21.0
    assert rows["Wind.wind_e"][-1] == pytest.approx(-10.0, abs=1e-12)  # 10 m/s from the east
    assert np.all(rows["F16.xcg"] == 0.30)  # the SSD's binding, recorded though a parameter


def test_the_results_file_reads_back_bit_for_bit(ssp, tmp_path):
    out = tmp_path / "r.csv"
    status, err = runner(ssp, "--stop", "1", "--out", str(out), "--quiet")
    assert status == 0, err
    rows = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    reference = run(ssp, stop=1.0)
    assert rows.dtype.names == reference.dtype.names
    for name in reference.dtype.names:
        np.testing.assert_array_equal(rows[name], reference[name], err_msg=name)


def test_a_value_the_fmu_refuses_stops_the_run_with_the_fmus_message(ssp):
    status, err = runner(ssp, "--set", "F16.xcg=0.9", "--quiet")
    assert status == 1
    assert "F16: fmi2SetReal returned Error" in err
    assert "xcg = 0.9 is outside its valid range [0.1, 0.6]" in err


def test_a_failing_step_stops_the_run_with_the_fmus_message_and_the_rows_so_far(ssp, tmp_path):
    # A tailwind as fast as the aircraft (153 m/s) leaves it with no airspeed: its step fails.
    out = tmp_path / "partial.csv"
    status, err = runner(ssp, "--stop", "25", "--set", "Wind.step_speed=153", "--set", "Wind.step_from=3.14159",
                         "--out", str(out), "--quiet")
    assert status == 1, err
    assert "F16: fmi2DoStep returned Error at t = 19.99 s" in err, err
    assert "airspeed" in err and "the F-16 model is defined only above" in err
    rows = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    assert rows["time"][-1] == pytest.approx(19.99)
    with pytest.raises(RunError) as e:
        run(ssp, stop=25.0, overrides={"Wind.step_speed": 153.0, "Wind.step_from": math.pi})
    assert len(e.value.results) == 2000


def test_mistakes_in_the_command_are_named_before_anything_runs(ssp):
    status, err = runner(ssp, "--set", "F16.xcgg=0.3")
    assert status == 2 and "F16 (F16) has no variable xcgg" in err
    status, err = runner(ssp, "--set", "Sensors.seed=1.5")
    assert status == 2 and "'1.5' is not an Integer" in err
    status, err = runner(ssp, "--set", "F16.vt=3")
    assert status == 2 and "only parameters and inputs can be set" in err
    status, err = runner(ssp, "--record", "Nope.x")
    assert status == 2 and "there is no component Nope" in err


def test_the_same_seed_reproduces_the_noise_and_another_seed_changes_it(ssp):
    def noise(seed):
        rows = run(ssp, stop=2.0, overrides={"Sensors.seed": seed, "Sensors.alpha_noise": 0.01},
                   record=["Sensors.alpha", "F16.alpha"])
        return rows["Sensors.alpha"] - rows["F16.alpha"]

    a, b, c = noise(5), noise(5), noise(6)
    np.testing.assert_array_equal(a, b)
    assert np.all(a[1:] != c[1:])
    assert np.std(a) == pytest.approx(0.01, rel=0.2)


def test_signal_flow_order_sorts_topologically_and_breaks_cycles_in_ssd_order():
    assert signal_flow_order(["S", "P", "W"], [("W", "P"), ("P", "S"), ("P", "P")]) == ["W", "P", "S"]
    # A controller C and a plant P in a loop, the wind W into P: the cycle breaks at C, first in the SSD.
    assert signal_flow_order(["C", "P", "W"], [("C", "P"), ("P", "C"), ("W", "P")]) == ["W", "C", "P"]


SSD_BY_HAND = """<?xml version="1.0" encoding="UTF-8"?>
<SystemStructureDescription xmlns="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:c="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="ByHand">
  <System name="ByHand">
    <ParameterBindings>
      <ParameterBinding>
        <ParameterValues>
          <ParameterSet xmlns="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="sys">
            <Parameters>
              <Parameter name="gust.gust_length"><Real value="2"/></Parameter>
              <Parameter name="meter.h_bias"><Real value="0.5"/></Parameter>
              <Parameter name="meter.no_such_thing"><Real value="1"/></Parameter>
            </Parameters>
          </ParameterSet>
        </ParameterValues>
      </ParameterBinding>
    </ParameterBindings>
    <Elements>
      <Component name="gust" source="fmus/Wind.fmu">
        <ParameterBindings>
          <ParameterBinding source="params/gust.ssv" prefix="gust_"/>
        </ParameterBindings>
      </Component>
      <Component name="meter" source="fmus/Sensors.fmu"/>
    </Elements>
    <Connections>
      <Connection startElement="gust" startConnector="wind_d" endElement="meter" endConnector="h_true" suppressUnitConversion="true">
        <c:LinearTransformation factor="-2" offset="100"/>
      </Connection>
    </Connections>
  </System>
  <DefaultExperiment startTime="0" stopTime="4"/>
</SystemStructureDescription>
"""

SSV_BY_HAND = """<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="gust">
  <ssv:Parameters>
    <ssv:Parameter name="gust_gust_start"><ssv:Real value="1"/></ssv:Parameter>
    <ssv:Parameter name="gust_gust_length"><ssv:Real value="10"/></ssv:Parameter>
    <ssv:Parameter name="gust_gust_down"><ssv:Real value="3"/></ssv:Parameter>
    <ssv:Parameter name="other_tool_setting"><ssv:Real value="1"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"""


def test_an_ssp_in_other_conventions_runs(tmp_path):
    """Default namespaces, an .ssv file with a prefix, a system-level binding that wins over
    the component's, a linear transformation on a connection, no connectors, no step size."""
    path = tmp_path / "ByHand.ssp"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("SystemStructure.ssd", SSD_BY_HAND)
        z.writestr("params/gust.ssv", SSV_BY_HAND)
        z.write(dist("Wind.fmu"), "fmus/Wind.fmu")
        z.write(dist("Sensors.fmu"), "fmus/Sensors.fmu")
    ssd_schema = etree.XMLSchema(file=os.path.join(SCHEMA, "SystemStructureDescription.xsd"))
    assert ssd_schema.validate(etree.fromstring(SSD_BY_HAND.encode())), ssd_schema.error_log
    with pytest.raises(RunError, match="no default step size"):
        run(str(path))
    with pytest.warns(RunWarning, match="meter.no_such_thing"):
        rows = run(str(path), step=0.5)
    assert rows["time"][-1] == 4.0
    # gust_length 2 (the system's binding), start 1: the peak of 3 m/s down at t = 2.
    np.testing.assert_allclose(rows["gust.wind_d"], [0, 0, 0, 1.5, 3, 1.5, 0, 0, 0], atol=1e-12)
    # h = -2·wind_d + 100 + bias 0.5; Gauss-Seidel steps the gust first: the same instant.
    np.testing.assert_allclose(rows["meter.h"], -2 * rows["gust.wind_d"] + 100.5, atol=1e-12)
