"""The runner's FMI 3.0 side against an FMI 3.0 FMU of another make than ours: Gain3
(python/tests/fmi3_gain/, C, built here with the C compiler), y = k·u in each step as
pythonfmu's FMI 2.0 controller of test_runner_failures.py. In the loop of our FMI 2.0 F-16 the
two controllers give the same flight to the bit; the steps through ctypes arrays pass the bits
of fmpy's FMU3Slave wrappers; Float64, Int32, Boolean and String are exchanged, a Float32 is
refused by name; the FMU's errors and warnings come through its logger callback as an FMI 2.0
FMU's do; terminateSimulation stops the run; the FMU state is taken and restored; the native
engine refuses the FMU by name."""

import os
import shutil
import subprocess
import sys
import warnings
import zipfile

import fmpy
import numpy as np
import pytest
from conftest import ROOT, dist

import flightfmu.runner.component as component_module
from flightfmu.runner import RunError, RunWarning, System, read_ssd, run
from flightfmu.runner.master import Master
from test_runner_failures import controller_fmu, system  # noqa: F401 (the fixture, and the SSP writer)

SOURCE = os.path.join(ROOT, "python", "tests", "fmi3_gain")


@pytest.fixture(scope="module")
def gain3(tmp_path_factory) -> str:
    """Gain3.fmu for this platform, compiled from Gain3.c with fmpy's FMI 3.0 headers."""
    compiler = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if compiler is None or sys.platform == "win32":
        if os.environ.get("CI") == "true":
            pytest.fail("no C compiler (cc or gcc) to build Gain3.fmu")
        pytest.skip("Gain3 tests skipped: no C compiler (cc or gcc)")
    work = tmp_path_factory.mktemp("gain3")
    library = work / f"Gain3{fmpy.sharedLibraryExtension}"
    headers = os.path.join(os.path.dirname(fmpy.__file__), "c-code")
    subprocess.run([compiler, "-shared", "-fPIC", "-O1", "-I", headers, "-o", str(library),
                    os.path.join(SOURCE, "Gain3.c")], check=True, capture_output=True)
    fmu = work / "Gain3.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(os.path.join(SOURCE, "modelDescription.xml"), "modelDescription.xml")
        z.write(library, f"binaries/{fmpy.platform_tuple}/{library.name}")
    return str(fmu)


def loop(tmp_path, controller: str, name: str) -> str:
    """Our FMI 2.0 F-16 with `controller` in its loop: alpha -> u, y -> elevator_cmd."""
    return system(tmp_path / f"{name}.ssp", {"F16": "resources/F16.fmu", "Controller": "resources/Controller.fmu"},
                  ["F16.alpha Controller.u", "Controller.y F16.elevator_cmd"],
                  {"resources/F16.fmu": dist("F16.fmu"), "resources/Controller.fmu": controller})


def alone(tmp_path, gain3: str) -> str:
    return system(tmp_path / "Gain.ssp", {"Gain": "resources/Gain3.fmu"}, [], {"resources/Gain3.fmu": gain3})


def test_an_fmi_3_controller_flies_our_fmi_2_plant_as_pythonfmus_fmi_2_controller_does(gain3, controller_fmu,
                                                                                       tmp_path):
    settings = {"Controller.k": 0.5}
    ours = run(loop(tmp_path, controller_fmu, "Fmi2"), stop=5.0, step=0.01, overrides=settings)
    mixed = run(loop(tmp_path, gain3, "Mixed"), stop=5.0, step=0.01, overrides=settings)
    assert np.ptp(ours["Controller.y"]) > 1e-4  # the controller moved the elevator
    common = [n for n in ours.dtype.names if n in mixed.dtype.names]
    assert set(n for n in common if n.startswith("F16.")) == set(n for n in ours.dtype.names if n.startswith("F16."))
    assert "Controller.y" in common and "Controller.stepping" in common
    worst = max(float(np.max(np.abs(ours[n].astype(float) - mixed[n].astype(float)))) for n in common)
    print(f"the FMI 3.0 controller against pythonfmu's FMI 2.0 one: largest difference {worst:.3g}")
    for n in common:
        np.testing.assert_array_equal(mixed[n], ours[n], err_msg=n)
    np.testing.assert_array_equal(mixed["Controller.steps"], np.arange(len(mixed)))


class FMU3Wrapped(component_module.FMU3Slave):  # "FMU3": fmpy finds the FMI 3.0 functions by the name
    """fmpy's slave with wrappers that are not fmpy's own, so that the runner calls them."""
    steps = 0

    def doStep(self, *args, **kwargs):
        FMU3Wrapped.steps += 1
        return super().doStep(*args, **kwargs)

    def setFloat64(self, vr, values):
        return super().setFloat64(vr, values)

    def getFloat64(self, vr, nValues=None):
        return super().getFloat64(vr, nValues)

    def getInt32(self, vr, nValues=None):
        return super().getInt32(vr, nValues)


def test_the_fmi_3_steps_through_arrays_pass_the_bits_that_fmpys_wrappers_pass(gain3, tmp_path, monkeypatch):
    ssp = loop(tmp_path, gain3, "Mixed")
    arrays = run(ssp, stop=2.0, step=0.01, overrides={"Controller.k": 0.5})
    with monkeypatch.context() as m:
        m.setattr(component_module, "FMU3Slave", FMU3Wrapped)
        wrapped = run(ssp, stop=2.0, step=0.01, overrides={"Controller.k": 0.5})
    assert FMU3Wrapped.steps == 200
    for n in arrays.dtype.names:
        np.testing.assert_array_equal(wrapped[n], arrays[n], err_msg=n)


def test_each_exchanged_type_is_set_and_got_and_a_float32_is_refused_by_name(gain3, tmp_path):
    ssp = alone(tmp_path, gain3)
    rows = run(ssp, stop=0.05, step=0.01, overrides={"Gain.u": 3.0, "Gain.k": 2.0, "Gain.on": False,
                                                     "Gain.note": "hello"})
    assert rows.dtype.names == ("time", "Gain.y", "Gain.steps", "Gain.stepping")
    np.testing.assert_array_equal(rows["Gain.y"], [0.0] + [6.0] * 5)
    np.testing.assert_array_equal(rows["Gain.steps"], np.arange(6))
    assert rows["Gain.stepping"].dtype == bool and not rows["Gain.stepping"].any()
    assert run(ssp, stop=0.05, step=0.01)["Gain.stepping"][1:].all()  # on starts true
    with pytest.raises(RunError, match=r"--set Gain.x32: Gain.x32 is a Float32, which the runner does not "
                                       r"exchange \(FMI 3.0: Float64, Int32, Boolean, String\)"):
        run(ssp, stop=0.05, step=0.01, overrides={"Gain.x32": 1.0})
    with pytest.raises(RunError, match="--record Gain.x32: Gain.x32 is a Float32"):
        run(ssp, stop=0.05, step=0.01, record=["Gain.x32"])


def test_a_refused_value_is_reported_with_the_call_and_what_the_fmu_logged(gain3, tmp_path):
    with pytest.raises(RunError) as e:
        run(alone(tmp_path, gain3), stop=0.05, step=0.01, overrides={"Gain.k": -1.0})
    assert str(e.value) == ("Gain: fmi3SetFloat64 returned Error at t = 0 s; the FMU logged:\n"
                            "  [Error] logStatusError: k = -1 is below 0 (its range: 0 to inf)")


def test_a_warning_is_reported_once_and_counted(gain3, tmp_path):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        run(alone(tmp_path, gain3), stop=0.05, step=0.01, overrides={"Gain.u": 200.0})
    texts = [str(w.message) for w in caught if issubclass(w.category, RunWarning)]
    assert texts == ["Gain: u = 200 is above 100 (fmi3Warning in fmi3DoStep at t = 0 s)",
                     "Gain: u = 200 is above 100 (fmi3Warning, 5 times in all)"], texts


def test_terminate_simulation_stops_the_run_with_the_rows_before_it(gain3, tmp_path):
    with pytest.raises(RunError) as e:
        run(alone(tmp_path, gain3), stop=1.0, step=0.1, overrides={"Gain.stop_time": 0.35, "Gain.u": 1.0})
    assert str(e.value).startswith("Gain: fmi3DoStep set terminateSimulation: the FMU ended the simulation at "
                                   "t = 0.3 s; the FMU logged:\n  [OK] logEvents: stop_time 0.35 reached"), str(e.value)
    np.testing.assert_allclose(e.value.results["time"], [0.0, 0.1, 0.2, 0.3])


def test_the_fmu_state_is_taken_and_restored_through_the_component_interface(gain3, tmp_path):
    directory = tmp_path / "unpacked"
    with zipfile.ZipFile(alone(tmp_path, gain3)) as z:
        z.extractall(directory)
    master = Master(read_ssd(str(directory)), str(tmp_path / "work"))
    try:
        values = master.start_values([("Gain.u", 2.0), ("Gain.k", 2.0)])
        master.set_up(0.0, 1.0, values)
        master.initialize(values)
        gain = master.components["Gain"]
        gain.do_step(0.0, 0.1)
        state = gain.get_state()
        gain.set_values({"Real": ([1], [5.0])})
        gain.do_step(0.1, 0.1)
        assert gain.get_values("Real", [3]) == [10.0] and gain.get_values("Integer", [4]) == [2]
        gain.set_state(state)
        assert gain.get_values("Real", [1, 3]) == [2.0, 4.0] and gain.get_values("Integer", [4]) == [1]
        gain.free_state(state)
        master.terminate()
    finally:
        master.free()


def test_a_system_flown_again_instantiates_the_fmi_3_fmu_anew(gain3, tmp_path):
    with System(alone(tmp_path, gain3), keep_libraries=True) as s:
        first = s.run(stop=0.05, step=0.01, overrides={"Gain.u": 1.0})
        again = s.run(stop=0.05, step=0.01, overrides={"Gain.u": 1.0})
    for n in first.dtype.names:
        np.testing.assert_array_equal(again[n], first[n])


def test_the_native_engine_refuses_the_fmi_3_fmu_by_name(gain3, tmp_path):
    from flightfmu.runner.native import Native

    directory = tmp_path / "unpacked"
    with zipfile.ZipFile(loop(tmp_path, gain3, "Mixed")) as z:
        z.extractall(directory)
    master = Master(read_ssd(str(directory)), str(tmp_path / "work"))
    try:
        with pytest.raises(RunError, match=r"^component Controller: Gain3 is FMI 3\.0; the native engine flies FMI "
                                           r"2\.0 FMUs only: fly the system with engine='python'"):
            Native(master)
    finally:
        master.free()


def test_engine_auto_flies_a_system_with_an_fmi_3_fmu_in_python(gain3, tmp_path):
    ssp = alone(tmp_path, gain3)
    with System(ssp, engine="auto") as s:
        assert s.engine == "python" and s.native is None
        rows = s.run(stop=0.05, step=0.01, overrides={"Gain.u": 1.0})
    np.testing.assert_array_equal(rows["Gain.y"], [0.0] + [1.0] * 5)
