"""The runner with other vendors' FMUs that fail: a controller written with pythonfmu (built
here) that raises in its step (fmi2Fatal) or refuses it (fmi2Discard) at a chosen time, flown
with F16.fmu; F16 failing a step is fmi2Error (test_runner.py). The FMU's own message reaches
the user, nothing is called on an FMU after fmi2Fatal, the rows computed before the failure
are written, the exit status is 1. And the SSPs the runner refuses before any FMU is called
(exit status 2, nothing written): an FMU that is not there, one that is not FMI 2.0
Co-Simulation, connections between incompatible types or units, a cycle no component can
break."""

import os
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from conftest import ROOT, dist
from fmpy.fmi2 import FMU2Slave

from flightfmu.runner import RunError, run

CONTROLLER = '''
from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real


class Controller(Fmi2Slave):
    """y = k u; from fail_time on, its step raises (mode 1) or is refused (mode 2)."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.y = 0.0
        self.k = 1.0
        self.fail_time = 1e9
        self.mode = 1
        self.stepping = False
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Boolean("stepping", causality=Fmi2Causality.output))
        self.register_variable(Real("y", causality=Fmi2Causality.output))
        for name in ("k", "fail_time"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.tunable))
        self.register_variable(Integer("mode", causality=Fmi2Causality.parameter,
                                       variability=Fmi2Variability.tunable))

    def do_step(self, current_time, step_size):
        if current_time + step_size > self.fail_time + 1e-9:
            if self.mode == 1:
                raise ValueError(f"the controller gave up at t = {current_time:.2f} s")
            return False
        self.y = self.k * self.u
        self.stepping = True
        return True
'''

SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="Failing">
  <ssd:System name="Failing">
    <ssd:Elements>
{components}
    </ssd:Elements>
    <ssd:Connections>
{connections}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"""


def system(path, components: dict[str, str], connections: list[str], files: dict[str, str]) -> str:
    """An SSP at `path` with `components` ({name: source}), `connections` ("a.x b.u") and
    `files` ({name in the SSP: file on disk})."""
    elements = "\n".join(f'      <ssd:Component name="{name}" source="{source}" '
                         f'type="application/x-fmu-sharedlibrary"/>' for name, source in components.items())
    lines = []
    for c in connections:
        start, end = (x.split(".") for x in c.split())
        lines.append(f'      <ssd:Connection startElement="{start[0]}" startConnector="{start[1]}" '
                     f'endElement="{end[0]}" endConnector="{end[1]}"/>')
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("SystemStructure.ssd", SSD.format(components=elements, connections="\n".join(lines)))
        for name, file in files.items():
            z.write(file, name)
    return str(path)


@pytest.fixture(scope="module")
def controller_fmu(tmp_path_factory):
    """Controller.fmu, built with pythonfmu from the script above."""
    work = tmp_path_factory.mktemp("pythonfmu")
    (work / "Controller.py").write_text(CONTROLLER)
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", "Controller.py", "-d", str(work)],
                   cwd=work, check=True, capture_output=True)
    return str(work / "Controller.fmu")


@pytest.fixture(scope="module")
def flight(controller_fmu, tmp_path_factory):
    """F16 flown with the controller in its loop: alpha -> Controller -> elevator_cmd (k = 0)."""
    return system(tmp_path_factory.mktemp("ssp") / "Failing.ssp",
                  {"F16": "resources/F16.fmu", "Controller": "resources/Controller.fmu"},
                  ["F16.alpha Controller.u", "Controller.y F16.elevator_cmd"],
                  {"resources/F16.fmu": dist("F16.fmu"), "resources/Controller.fmu": controller_fmu})


def runner(*args):
    """The command line, as a user types it; returns (exit status, stderr)."""
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
    p = subprocess.run([sys.executable, "-m", "flightfmu.runner", *args], capture_output=True, text=True, env=env,
                       cwd=ROOT, timeout=300)
    return p.returncode, p.stderr


def failing(mode: int) -> list[str]:
    return ["--step", "0.1", "--set", "Controller.k=0", "--set", f"Controller.mode={mode}",
            "--set", "Controller.fail_time=0.5", "--quiet"]


def test_a_controller_that_raises_is_reported_with_its_exception_and_the_rows_before_it_are_kept(flight, tmp_path):
    out = tmp_path / "rows.csv"
    status, err = runner(flight, *failing(1), "--out", str(out))
    assert status == 1, err
    assert "Controller: fmi2DoStep returned Fatal at t = 0.5 s" in err, err
    # pythonfmu logs the exception only with logging on: the runner instantiates so.
    assert "ValueError('the controller gave up at t = 0.50 s')" in err, err
    rows = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    np.testing.assert_allclose(rows["time"], np.arange(6) * 0.1, atol=1e-12)
    assert np.isfinite(rows["F16.vt"]).all()


def test_nothing_is_called_on_an_fmu_after_it_returned_fatal(flight, monkeypatch):
    calls = []
    for method in ("freeInstance", "terminate", "reset", "doStep", "getReal", "setReal", "freeLibrary"):
        original = getattr(FMU2Slave, method)

        def recorded(self, *args, _original=original, _method=method, **kwargs):
            calls.append((self.instanceName, _method))
            return _original(self, *args, **kwargs)

        monkeypatch.setattr(FMU2Slave, method, recorded)
    with pytest.raises(RunError, match="Controller: fmi2DoStep returned Fatal") as e:
        run(flight, step=0.1, overrides={"Controller.k": 0.0, "Controller.mode": 1, "Controller.fail_time": 0.5})
    assert len(e.value.results) == 6
    fatal = calls.index(("Controller", "doStep"), len(calls) - calls[::-1].index(("Controller", "doStep")) - 1)
    assert [c for c in calls[fatal + 1:] if c[0] == "Controller"] == [], calls[fatal:]
    assert ("F16", "freeInstance") in calls[fatal + 1:], "the other FMUs are freed as usual"


def test_a_controller_that_refuses_a_step_stops_the_run_with_the_rows_so_far(flight, tmp_path):
    out = tmp_path / "rows.csv"
    status, err = runner(flight, *failing(2), "--out", str(out))
    assert status == 1, err
    assert "Controller: fmi2DoStep returned Discard at t = 0.5 s" in err, err
    rows = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    assert rows["time"][-1] == pytest.approx(0.5) and len(rows) == 6


def test_the_same_flight_without_a_failure_runs_to_the_end(flight):
    rows = run(flight, step=0.1, overrides={"Controller.k": 0.0})
    assert rows["time"][-1] == pytest.approx(1.0)
    np.testing.assert_allclose(rows["Controller.y"], 0.0)


# --- Refused before any FMU is called: exit status 2, nothing written -------------------------

def refused(ssp: str, tmp_path) -> str:
    out = tmp_path / "never.csv"
    status, err = runner(ssp, "--step", "0.1", "--out", str(out), "--quiet")
    assert status == 2, err
    assert not out.exists() and not (tmp_path / "never.csv.part").exists()
    return err


def test_an_fmu_that_is_not_in_the_ssp_is_named(tmp_path):
    ssp = system(tmp_path / "Missing.ssp", {"F16": "resources/F16.fmu", "Pilot": "resources/Pilot.fmu"}, [],
                 {"resources/F16.fmu": dist("F16.fmu")})
    err = refused(ssp, tmp_path)
    assert "component Pilot: its FMU resources/Pilot.fmu (the source the SSD names) does not exist" in err, err


def test_an_fmu_that_is_not_fmi_2_co_simulation_is_named(tmp_path):
    # Wind.fmu made Model Exchange only.
    fmu = tmp_path / "Old.fmu"
    with zipfile.ZipFile(dist("Wind.fmu")) as z, zipfile.ZipFile(fmu, "w") as out:
        for item in z.infolist():
            data = z.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b"<CoSimulation", b"<ModelExchange").replace(b"</CoSimulation", b"</ModelExchange")
            out.writestr(item, data)
    ssp = system(tmp_path / "Old.ssp", {"Wind": "resources/Old.fmu"}, [], {"resources/Old.fmu": str(fmu)})
    err = refused(ssp, tmp_path)
    assert "component Wind: Old.fmu is FMI 2.0 without Co-Simulation; the runner runs FMI 2.0 and 3.0 " \
        "Co-Simulation FMUs" in err, err


def test_connections_between_incompatible_types_or_units_are_named(controller_fmu, tmp_path):
    files = {"resources/F16.fmu": dist("F16.fmu"), "resources/Controller.fmu": controller_fmu}
    components = {"F16": "resources/F16.fmu", "Controller": "resources/Controller.fmu"}
    ssp = system(tmp_path / "Types.ssp", components, ["Controller.stepping F16.throttle_cmd"], files)
    err = refused(ssp, tmp_path)
    assert "connection Controller.stepping -> F16.throttle_cmd: a Boolean cannot drive a Real" in err, err
    # F16.h is in m, the other F16's elevator_cmd in rad.
    ssp = system(tmp_path / "Units.ssp", {"F16": "resources/F16.fmu", "Other": "resources/F16.fmu"},
                 ["F16.h Other.elevator_cmd"], files)
    err = refused(ssp, tmp_path)
    assert "connection F16.h -> Other.elevator_cmd: unit m cannot be converted to rad" in err, err


def test_a_cycle_that_no_component_can_break_is_named(controller_fmu, tmp_path):
    # pythonfmu declares no dependencies: every output depends on every input. Two such
    # controllers feeding each other are an algebraic loop.
    ssp = system(tmp_path / "Loop.ssp", {"A": "resources/Controller.fmu", "B": "resources/Controller.fmu"},
                 ["A.y B.u", "B.y A.u"], {"resources/Controller.fmu": controller_fmu})
    err = refused(ssp, tmp_path)
    assert "the cycle of A, B has no component that can break it" in err, err
    # With F16 on the loop (its outputs depend on no input) it runs, F16 going first.
    ssp = system(tmp_path / "Broken.ssp",
                 {"A": "resources/Controller.fmu", "F16": "resources/F16.fmu", "B": "resources/Controller.fmu"},
                 ["A.y B.u", "B.y F16.elevator_cmd", "F16.alpha A.u"],
                 {"resources/Controller.fmu": controller_fmu, "resources/F16.fmu": dist("F16.fmu")})
    rows = run(ssp, step=0.1, overrides={"A.k": 0.0})
    assert rows["time"][-1] == pytest.approx(1.0)
