"""The closed-loop linear analysis (``python -m flightfmu.linearize SYSTEM.ssp``) proved in the
time domain: the co-simulation flown with a loop's gain scaled at its break point (the
runner's ``scales``) is stable at 0.8 × the predicted gain margin and diverges at 1.25 ×,
oscillating near the predicted phase-crossover frequency; the poles identified from a flown
response are the predicted dominant ones.

The co-simulation is the sampled loop (inputs held over h, Gauss-Seidel's delay on the back
edges), so the flown gains are checked against the sampled loop's margins; the continuous
loop's are beside them in the JSON and the docs (docs/linear-analysis.md)."""

import json
import math
import os
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from conftest import ROOT, dist
from flightfmu.linearize.closed_loop import analyze
from flightfmu.linearize.system import sampled
from flightfmu.runner import RunError, run
from flightfmu.runner.native import available as native_available

PITCH_DAMPER = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="PitchDamper">
 <ssd:System name="PitchDamper">
  <ssd:Elements>
   <ssd:Component name="F16" type="application/x-fmu-sharedlibrary" source="resources/F16.fmu"/>
  </ssd:Elements>
  <ssd:Connections>
   <ssd:Connection startElement="F16" startConnector="q" endElement="F16" endConnector="elevator_cmd"
     suppressUnitConversion="true"><ssc:LinearTransformation factor="2.0" offset="-0.0132432"/></ssd:Connection>
  </ssd:Connections>
 </ssd:System>
 <ssd:DefaultExperiment startTime="0.0" stopTime="10.0"><ssd:Annotations>
  <ssc:Annotation type="org.ssp-standard.FixedStepAlgorithm"><ssc:FixedStepAlgorithm baseStepSize="0.01"/>
  </ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""


@pytest.fixture(scope="module")
def pitch_damper(tmp_path_factory):
    """The F-16 alone with a pitch damper wired as a connection: q → elevator_cmd, 2 rad per
    rad/s about the trim elevator (the one F-16 is Model Exchange with exact derivatives)."""
    folder = tmp_path_factory.mktemp("pitch-damper")
    os.makedirs(folder / "resources")
    shutil.copy(dist("F16.fmu"), folder / "resources" / "F16.fmu")
    (folder / "SystemStructure.ssd").write_text(PITCH_DAMPER)
    return str(folder)


def high_passed(y: np.ndarray, window: int = 20) -> np.ndarray:
    """y less its running mean over `window` samples: the oscillation without the drift."""
    return y - np.convolve(y, np.ones(window) / window, mode="same")


def envelope(y: np.ndarray, pieces: int) -> np.ndarray:
    """The largest |y| in each of `pieces` equal parts (the ends, where the running mean is
    cut, left out)."""
    return np.array([np.abs(part).max() for part in np.array_split(y[20:-20], pieces)])


def oscillation_frequency(y: np.ndarray, h: float, part: int = 2) -> float:
    """rad/s, from the zero crossings of y after its first `part` thirds."""
    tail = y[len(y) * part // 3:-20]
    crossings = np.nonzero(np.sign(tail[1:]) * np.sign(tail[:-1]) < 0)[0]
    assert len(crossings) >= 4, "no oscillation to measure"
    return math.pi / (np.diff(crossings).mean() * h)


def fly_scaled(ssp, target, factor, stop, record, overrides=()):
    rows = run(ssp, stop=stop, scales={target: factor}, record=[record], overrides=list(overrides))
    return rows[record]


def test_the_pitch_damper_margins_hold_in_flight(pitch_damper):
    cl = analyze(pitch_damper)
    (loop,) = cl.loops
    assert loop.name == "F16.elevator_cmd" and loop.source == "F16.q"
    assert loop.continuous.gain_margin == math.inf  # the servo and short period lag 180 deg only at infinity
    m = loop.sampled  # the one-step delay of the self-connection makes it finite
    assert 5.0 < m.gain_margin < 30.0 and 20.0 < m.phase_crossover < 157.0
    # The sampled loop scaled by its gain margin has a pole on the unit circle at the phase crossover.
    w = cl.wiring
    w.M[w.row("F16", "elevator_cmd")] *= m.gain_margin
    z = np.linalg.eigvals(sampled(w)[0])
    edge = z[np.argmin(np.abs(np.angle(z) - m.phase_crossover * cl.h))]
    assert abs(edge) == pytest.approx(1.0, abs=1e-6) and np.angle(edge) / cl.h == pytest.approx(m.phase_crossover)
    stable = high_passed(fly_scaled(pitch_damper, "F16.elevator_cmd", 0.8 * m.gain_margin, 8.0, "F16.q"))
    unstable = high_passed(fly_scaled(pitch_damper, "F16.elevator_cmd", 1.25 * m.gain_margin, 8.0, "F16.q"))
    grows, holds = envelope(unstable, 8), envelope(stable, 8)
    assert grows[-1] > 100 * grows[0] and holds[-1] < 10 * holds[0], (grows, holds)
    assert oscillation_frequency(unstable, cl.h) == pytest.approx(m.phase_crossover, rel=0.15)


def test_a_scaled_connection_passes_its_operating_value_plus_k_times_the_deviation(pitch_damper):
    held = fly_scaled(pitch_damper, "F16.elevator_cmd", 0.0, 1.0, "F16.elevator_cmd")
    assert np.all(held == held[0])
    with pytest.raises(RunError, match="--scale F16.q: not a Real input that a connection drives"):
        run(pitch_damper, stop=0.1, scales={"F16.q": 2.0})


@pytest.mark.skipif(not native_available(), reason="the native engine is not built: cargo xtask demo")
def test_the_native_engine_refuses_a_scaled_connection_and_auto_flies_it_in_python(pitch_damper):
    with pytest.raises(RunError, match="scaled connections .* are the Python engine's"):
        run(pitch_damper, stop=0.1, scales={"F16.elevator_cmd": 2.0}, engine="native")
    assert len(run(pitch_damper, stop=0.1, scales={"F16.elevator_cmd": 2.0}, engine="auto")) == 11


def test_the_json_names_every_field_and_null_where_a_margin_is_infinite(pitch_damper, tmp_path):
    out, png = tmp_path / "cl.json", tmp_path / "loops.png"
    done = subprocess.run([sys.executable, "-m", "flightfmu.linearize", pitch_damper, "--out", str(out),
                           "--figure", str(png)], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    data = json.loads(out.read_text())
    assert set(data) >= {"system", "time", "states", "A", "poles", "loops"}
    assert len(data["A"]) == len(data["states"]) and data["states"][0].startswith("F16.")
    assert all(set(p) >= {"re", "im", "mode", "component"} for p in data["poles"])
    (loop,) = data["loops"]
    assert loop["break"] == "F16.elevator_cmd" and loop["gain_margin_db"] is None
    assert loop["phase_crossover_rad_s"] is None and "never crosses -180" in loop["why_null"][0]
    assert loop["phase_margin_deg"] > 45 and loop["sampled"]["gain_margin_db"] > 6
    assert "Jacobians by fmi2GetDirectionalDerivative (exact)" in done.stdout
    assert png.stat().st_size > 10_000


def pencil_poles(y: np.ndarray, dt: float, order: int) -> tuple[np.ndarray, np.ndarray]:
    """The poles λ (1/s) and amplitudes of y ≈ Σ c·e^{λt} by the matrix pencil method (Hua and
    Sarkar 1990): the `order` largest singular directions of y's Hankel matrix."""
    n = len(y)
    rows = n // 2
    H = np.array([y[i:i + n - rows + 1] for i in range(rows)])
    Y0, Y1 = H[:, :-1], H[:, 1:]
    U, S, Vh = np.linalg.svd(Y0, full_matrices=False)
    U, S, V = U[:, :order], S[:order], Vh[:order].conj().T
    z = np.linalg.eigvals(np.diag(1 / S) @ U.conj().T @ Y1 @ V)
    powers = z[None, :] ** np.arange(n)[:, None]
    c = np.linalg.lstsq(powers, y.astype(complex), rcond=None)[0]
    return np.log(z) / dt, c


def test_the_matrix_pencil_finds_a_damped_oscillation():
    t = np.arange(0, 10, 0.05)
    y = 2 * np.exp(-0.3 * t) * np.cos(1.7 * t + 0.4) + 0.5 * np.exp(-1.1 * t) + 0.1
    poles, amplitudes = pencil_poles(y, 0.05, 4)
    oscillating = poles[np.argmax(np.where(poles.imag > 0, np.abs(amplitudes), 0))]
    assert oscillating == pytest.approx(-0.3 + 1.7j, rel=1e-6)


# The F-16 with its autopilot, wired directly (the paper path's plant and autopilot without its
# sensors, wind and guidance; the autopilot's commands bound: 1 g, wings level, 156 m/s).
AUTOPILOT = [("F16", v, "Autopilot", v) for v in ("nz", "vt", "beta", "p", "q", "r", "trim_throttle", "trim_elevator")]
AUTOPILOT += [("Autopilot", v, "F16", v) for v in ("throttle_cmd", "elevator_cmd", "aileron_cmd", "rudder_cmd")]
AUTOPILOT_VALUES = {"F16.vt_0": ("Real", 156.0), "F16.h_0": ("Real", 0.0), "F16.trim_mode": ("Integer", 1),
                    "Autopilot.nz_cmd": ("Real", 1.0), "Autopilot.vt_cmd": ("Real", 156.0),
                    "Autopilot.bank_error": ("Real", 0.0)}


def write_system(folder, name: str, components: dict[str, str], connections, values) -> str:
    """An unpacked SSP of the dist FMUs `components` (name: file), wired and bound."""
    os.makedirs(folder / "resources")
    for fmu in components.values():
        shutil.copy(dist(fmu), folder / "resources" / fmu)
    elements = "\n".join(f'<ssd:Component name="{c}" type="application/x-fmu-sharedlibrary" source="resources/{f}"/>'
                         for c, f in components.items())
    wires = "\n".join(f'<ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
                      for a, b, c, d in connections)
    bound = "\n".join(f'<ssv:Parameter name="{n}"><ssv:{t} value="{v}"/></ssv:Parameter>' for n, (t, v) in values.items())
    (folder / "SystemStructure.ssd").write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{name}">
 <ssd:System name="{name}">
  <ssd:Elements>{elements}</ssd:Elements>
  <ssd:Connections>{wires}</ssd:Connections>
  <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="values">
   <ssv:Parameters>{bound}</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>
  </ssd:ParameterBindings>
 </ssd:System>
 <ssd:DefaultExperiment startTime="0.0" stopTime="10.0"><ssd:Annotations>
  <ssc:Annotation type="org.ssp-standard.FixedStepAlgorithm"><ssc:FixedStepAlgorithm baseStepSize="0.01"/>
  </ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
""")
    return str(folder)


@pytest.fixture(scope="module")
def f16_autopilot(tmp_path_factory):
    ssp = write_system(tmp_path_factory.mktemp("f16-autopilot"), "F16Autopilot",
                       {"F16": "F16.fmu", "Autopilot": "FixedWingAutopilot.fmu"}, AUTOPILOT, AUTOPILOT_VALUES)
    return ssp, analyze(ssp)


# The ducted fan with its attitude controller, wired directly, hovering (the paper's attitude
# system without sensors, wind and guidance; the commands bound to hold the hover).
ATTITUDE = [("DuctedFan", v, "Attitude", v) for v in ("phi", "theta", "psi", "p", "q", "r", "h", "vel_d", "vt",
                                                       "alpha", "beta", "trim_rotor_speed", "rotor_speed")]
ATTITUDE += [("Attitude", v, "DuctedFan", v) for v in ("vane1_cmd", "vane2_cmd", "vane3_cmd", "vane4_cmd",
                                                       "rotor_speed_cmd")]
ATTITUDE_VALUES = {"DuctedFan.trim_mode": ("Integer", 1), "DuctedFan.h_0": ("Real", 0.0),
                   "DuctedFan.ground_height": ("Real", -10.0)}


@pytest.fixture(scope="module")
def fan_attitude(tmp_path_factory):
    ssp = write_system(tmp_path_factory.mktemp("fan-attitude"), "DuctedFanAttitude",
                       {"DuctedFan": "DuctedFan.fmu", "Attitude": "VtolAttitude.fmu"}, ATTITUDE, ATTITUDE_VALUES)
    return ssp, analyze(ssp)


def flown_pole(ssp, command: list[str], record: str, stop: float, h: float) -> complex:
    """The oscillatory pole (Im > 0.3 rad/s) with the largest amplitude in the difference the
    small `command` makes to the flight, by the matrix pencil (order 8, every 5th sample)."""
    base = run(ssp, stop=stop, record=[record])[record]
    moved = run(ssp, stop=stop, record=[record], overrides=command)[record]
    poles, amplitudes = pencil_poles((moved - base)[::5], 5 * h, 8)
    return poles[np.argmax(np.where(poles.imag > 0.3, np.abs(amplitudes), 0))]


@pytest.mark.parametrize("system, command, record", [("f16_autopilot", "Autopilot.nz_cmd=1.02", "F16.q"),
                                                     ("f16_autopilot", "Autopilot.bank_error=0.01", "F16.p"),
                                                     ("f16_autopilot", "Autopilot.bank_error=0.01", "F16.beta"),
                                                     ("fan_attitude", "Attitude.h_cmd=0.1", "DuctedFan.vel_d")])
def test_the_dominant_closed_loop_poles_predict_the_response_to_a_small_command(system, command, record, request):
    ssp, cl = request.getfixturevalue(system)
    flown = flown_pole(ssp, [command], record, 8.0, cl.h)
    predicted = min((p.eigenvalue for p in cl.poles if p.eigenvalue.imag > 0.3), key=lambda lam: abs(lam - flown))
    assert -flown.real == pytest.approx(-predicted.real, rel=0.10), (flown, predicted)
    assert flown.imag == pytest.approx(predicted.imag, rel=0.10), (flown, predicted)


@pytest.mark.parametrize("system, loop", [("f16_autopilot", "F16.elevator_cmd"), ("f16_autopilot", "F16.aileron_cmd"),
                                          ("f16_autopilot", "F16.rudder_cmd"), ("fan_attitude", "DuctedFan.vane1_cmd"),
                                          ("fan_attitude", "DuctedFan.rotor_speed_cmd")])
def test_the_sampled_gain_margins_hold_in_flight(system, loop, request):
    """0.8 × the sampled gain margin stays stable, 1.25 × diverges, oscillating at the
    phase-crossover frequency (measured while the oscillation grows, before the servo's limits
    bound it)."""
    ssp, cl = request.getfixturevalue(system)
    m = next(l for l in cl.loops if l.name == loop).sampled
    stable = high_passed(fly_scaled(ssp, loop, 0.8 * m.gain_margin, 6.0, loop))
    unstable = high_passed(fly_scaled(ssp, loop, 1.25 * m.gain_margin, 6.0, loop))
    grows, holds = envelope(unstable, 6), envelope(stable, 6)
    assert grows.max() > 100 * grows[0] and holds[-1] < holds[0], (grows, holds)
    assert growing_frequency(unstable, cl.h) == pytest.approx(m.phase_crossover, rel=0.15)


def growing_frequency(y: np.ndarray, h: float) -> float:
    """rad/s, from the zero crossings while |y| grows from 1 % to 30 % of its largest value."""
    y = y[20:-20]  # the running mean's ends
    top = np.abs(y).max()
    first = np.argmax(np.abs(y) > 0.01 * top)
    last = np.argmax(np.abs(y) > 0.3 * top)
    return oscillation_frequency(y[first:last + 20], h, part=0)


# The paper systems, flown as shipped but for the sensors' noise (their Model Exchange has
# none); linearized at their start with every component closed (each is Model Exchange with
# exact directional derivatives; the guidances' path piece and mission item held, the wind the
# field alone). Neither starts steady (the F-16 pulls into the paper's loop with its elevator
# servo at its rate limit; the ducted fan takes its first attitude command with two vanes at
# their limit), so the loops checked are those that work at the start. The F-16's elevator
# loop works from about 0.5 s (GM 14.9 dB at 15.6 rad/s there), but flown at 1.25 x its
# margin it grows only to the servo's rate limit and oscillates at 8.3 rad/s (the rate limit's
# describing function): no test of a linear margin (docs/linear-analysis.md).
SENSED = ["vt", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r", "pos_n", "pos_e", "h", "vel_n", "vel_e",
          "vel_d", "ax", "ay", "az", "nz"]
QUIET = [f"Sensors.{s}_noise=0" for s in SENSED]


@pytest.fixture(scope="module", params=["F16PaperPath", "DuctedFanPaperAttitude"])
def paper(request):
    ssp = dist(f"{request.param}.ssp")
    with zipfile.ZipFile(ssp) as z:
        components = [c.name for c in read_ssd_of(z)]
        assert all(b"<ModelExchange" in zipfile.ZipFile(z.open(c.uri)).read("modelDescription.xml")
                   for c in read_ssd_of(z)), "every component is Model Exchange: nothing is held"
    return request.param, ssp, analyze(ssp, QUIET), components


def read_ssd_of(z: zipfile.ZipFile):
    """The components of an SSP archive (name and the archive path of its FMU)."""
    import xml.etree.ElementTree as ET
    root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"

    class C:
        def __init__(self, e):
            self.name, self.uri = e.get("name"), e.get("source")
    return [C(e) for e in root.iter(ns + "Component")]


def test_the_paper_systems_loops_are_every_plant_command(paper):
    name, ssp, cl, components = paper
    expected = {"F16PaperPath": {"F16.elevator_cmd", "F16.aileron_cmd", "F16.rudder_cmd", "F16.throttle_cmd"},
                "DuctedFanPaperAttitude": {"DuctedFan.vane1_cmd", "DuctedFan.vane2_cmd", "DuctedFan.vane3_cmd",
                                           "DuctedFan.vane4_cmd", "DuctedFan.rotor_speed_cmd"}}[name]
    assert {l.name for l in cl.loops} == expected
    # At the start the saturated actuators open their loops, and the linearization says so.
    opened = {"F16PaperPath": {"F16.elevator_cmd"},
              "DuctedFanPaperAttitude": {"DuctedFan.vane1_cmd", "DuctedFan.vane3_cmd"}}[name]
    assert {l.name for l in cl.loops if l.continuous.zero} == opened
    notes = " ".join(cl.notes)
    assert all(f"{c}: Jacobians by fmi2GetDirectionalDerivative (exact)" in notes for c in components), notes


@pytest.mark.parametrize("paper", ["DuctedFanPaperAttitude"], indirect=True)
def test_the_ducted_fans_heave_predicts_its_response_to_a_small_gust_in_hover(paper):
    """The closed loop's heave pole (the altitude loop with the guidance's altitude command and
    the wind in it) against the response to a small downdraft, decay rate and frequency within
    10 %. The F-16's poles change faster than they decay in its pull-up (measured at 0.5, 1 and
    2 s: the dutch roll -1.57 +- 3.74j, -3.04 +- 3.43j, -5.76 +- 6.79j; the path's heading mode
    -0.46 +- 1.46j, -0.30 +- 1.40j, -0.22 +- 1.21j), so no pole of its start predicts a
    response there (docs/linear-analysis.md)."""
    name, ssp, cl, components = paper
    gust = ["Wind.gust_start=1", "Wind.gust_length=0.5", "Wind.gust_down=0.3"]
    base = run(ssp, stop=4.9, record=["DuctedFan.vel_d"], overrides=QUIET)["DuctedFan.vel_d"]
    moved = run(ssp, stop=4.9, record=["DuctedFan.vel_d"], overrides=QUIET + gust)["DuctedFan.vel_d"]
    poles, amplitudes = pencil_poles((moved - base)[150::5], 5 * cl.h, 8)
    flown = poles[np.argmax(np.where(poles.imag > 0.3, np.abs(amplitudes), 0))]
    heave = next(p.eigenvalue for p in cl.poles if p.mode == "heave")
    assert -flown.real == pytest.approx(-heave.real, rel=0.10) and flown.imag == pytest.approx(heave.imag, rel=0.10)


PAPER_LOOPS = {"F16PaperPath": ["F16.aileron_cmd", "F16.rudder_cmd"],
               "DuctedFanPaperAttitude": ["DuctedFan.vane2_cmd", "DuctedFan.rotor_speed_cmd"]}


def test_the_paper_systems_sampled_gain_margins_hold_in_flight(paper):
    """Scaled from the start: 0.8 × the sampled gain margin decays, 1.25 × ends a hundred times
    larger (growing, or bounded by the actuator's limits), oscillating at the phase crossover."""
    name, ssp, cl, components = paper
    for loop in PAPER_LOOPS[name]:
        m = next(l for l in cl.loops if l.name == loop).sampled
        flown = {f: high_passed(fly_scaled(ssp, loop, f * m.gain_margin, 4.0, loop, QUIET)) for f in (0.8, 1.25)}
        grows, holds = envelope(flown[1.25], 6), envelope(flown[0.8], 6)
        assert holds[-1] < holds[0] and grows[-1] > 100 * holds[-1], (loop, grows, holds)
        assert growing_frequency(flown[1.25], cl.h) == pytest.approx(m.phase_crossover, rel=0.15), loop


def test_central_differences_stand_in_for_missing_directional_derivatives_and_say_so(f16_autopilot, monkeypatch):
    """An FMU of another vendor may provide no directional derivatives: the same closed loop
    from central differences, said in the output."""
    from flightfmu.linearize import plant as plant_module

    ssp, exact = f16_autopilot
    original = plant_module.Plant.__init__

    def without_derivatives(self, *args, **kwargs):
        original(self, *args, **kwargs)
        self.exact = False
    monkeypatch.setattr(plant_module.Plant, "__init__", without_derivatives)
    cl = analyze(ssp)
    assert "F16: Jacobians by central differences" in " ".join(cl.notes)
    assert "Autopilot: Jacobians by central differences" in " ".join(cl.notes)
    for a, b in zip(sorted((p.eigenvalue for p in exact.poles if abs(p.eigenvalue) > 1e-2), key=abs),
                    sorted((p.eigenvalue for p in cl.poles if abs(p.eigenvalue) > 1e-2), key=abs)):
        assert abs(a - b) < 1e-4 * max(1.0, abs(a)), (a, b)
    elevator = next(l for l in cl.loops if l.name == "F16.elevator_cmd").sampled
    assert elevator.gain_margin == pytest.approx(next(l for l in exact.loops if l.name == "F16.elevator_cmd")
                                                 .sampled.gain_margin, rel=1e-4)


def test_at_a_later_time_and_a_component_without_model_exchange(pitch_damper, tmp_path):
    later = analyze(pitch_damper, at=1.0)
    assert later.time == 1.0 and "flown to t = 1 s" in " ".join(later.notes)
    # The pitch damper whose F16.fmu declares Co-Simulation only.
    folder = tmp_path / "cs-only"
    shutil.copytree(pitch_damper, folder)
    fmu = folder / "resources" / "F16.fmu"
    with zipfile.ZipFile(dist("F16.fmu")) as z, zipfile.ZipFile(fmu, "w") as out:
        for item in z.infolist():
            data = z.read(item)
            if item.filename == "modelDescription.xml":
                start = data.index(b"<ModelExchange")
                data = data[:start] + data[data.index(b"/>", start) + 2:]
            out.writestr(item, data)
    done = subprocess.run([sys.executable, "-m", "flightfmu.linearize", str(folder)],
                          capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr
    assert "component F16: F16.fmu has no Model Exchange interface" in done.stderr and "--hold F16" in done.stderr
