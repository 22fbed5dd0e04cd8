"""The FMI 3.0 archives (dist/fmi3/) against the FMI 2.0 ones (dist/), from the same model code:
each FMU alone through fmpy in its reference scenario (flightfmu.reference: the F-16 from trim
with the doublet, the ducted fan's hover step, ...) gives the same outputs to 1e-12; the
runner flies the FMI 3.0 systems, and systems mixing FMI 2.0 and FMI 3.0 components (our
FMI 3.0 plant under another vendor's FMI 2.0 controller, pythonfmu's), as the FMI 2.0 systems
to 1e-9; the native engine refuses an FMI 3.0 component by name; a campaign and the
linearizer take FMI 3.0 FMUs and systems. Each test prints the largest difference it measured.

dist/fmi3/ is written by `cargo xtask dist`; without it these tests are skipped, except in CI
(CI=true), where they fail."""

import os
import shutil
import zipfile

import numpy as np
import pytest
from conftest import ROOT, dist, dist3

from flightfmu import reference
from flightfmu.runner import RunError, read_ssd, run
from flightfmu.runner.master import Master
from test_runner_failures import controller_fmu, system  # noqa: F401 (the fixture, and the SSP writer)

FMUS = ["F16", "DuctedFan", "FixedWingGuidance", "FixedWingAutopilot", "Sensors", "Wind", "VtolAttitude",
        "VtolGuidance"]
SYSTEMS = ["F16PaperPath", "DuctedFanPaperAttitude", "F16OpenLoop", "DuctedFanMission"]


def largest_difference(a: np.ndarray, b: np.ndarray, columns=None) -> tuple[float, str]:
    """The largest |a - b| over the columns of two runs, and where."""
    assert a.dtype.names == b.dtype.names
    worst, where = 0.0, f"all {len(a.dtype.names)} columns identical"
    for name in columns or a.dtype.names:
        d = float(np.max(np.abs(a[name].astype(float) - b[name].astype(float))))
        if d > worst:
            worst, where = d, name
    return worst, where


@pytest.mark.parametrize("name", FMUS)
def test_each_fmu_gives_the_same_outputs_through_fmi_2_and_fmi_3(name):
    columns, rows2 = reference.simulate(dist(f"{name}.fmu"), reference.SCENARIOS[name])
    columns3, rows3 = reference.simulate(dist3(f"{name}.fmu"), reference.SCENARIOS[name])
    assert columns3 == columns
    a, b = np.array(rows2), np.array(rows3)
    assert a.shape == b.shape
    scale = np.maximum(1.0, np.abs(a))
    worst = np.unravel_index(np.argmax(np.abs(a - b) / scale), a.shape)
    print(f"{name}: largest FMI 2.0 vs 3.0 difference {abs(a - b)[worst]:.3g} " +
          (f"({columns[worst[1]]} at t = {a[worst[0], 0]:g} s)" if a[worst] != b[worst] else
           f"(all {len(columns)} columns identical over {len(a)} rows)"))
    np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("system", SYSTEMS)
def test_the_runner_flies_the_fmi_3_systems_as_the_fmi_2_ones(system):
    ours = run(dist(f"{system}.ssp"))
    theirs = run(dist3(f"{system}.ssp"))
    assert theirs.dtype.names == ours.dtype.names
    worst, where = largest_difference(ours, theirs)
    print(f"{system}: largest FMI 2.0 vs 3.0 difference {worst:.3g} ({where})")
    for column in ours.dtype.names:
        np.testing.assert_allclose(theirs[column].astype(float), ours[column].astype(float), rtol=1e-9, atol=1e-9,
                                   err_msg=column)


def swapped(ssp: str, component: str, fmu: str, work) -> str:
    """The system of `ssp` unpacked in `work` with `component`'s FMU replaced by `fmu`."""
    directory = os.path.join(work, os.path.basename(ssp)[:-4])
    with zipfile.ZipFile(ssp) as z:
        z.extractall(directory)
    source = next(c.source for c in read_ssd(directory).components if c.name == component)
    shutil.copy(fmu, source)
    return directory


def mixed(system: str, components: list[str], work) -> str:
    """The FMI 2.0 `system` with its `components` taken from the FMI 3.0 one (their FMUs as
    that SSP carries them: the guidance's with its mission in its resources)."""
    fmi3 = os.path.join(work, "fmi3")
    with zipfile.ZipFile(dist3(f"{system}.ssp")) as z:
        z.extractall(fmi3)
    sources = {c.name: c.source for c in read_ssd(fmi3).components}
    directory = os.path.join(work, "fmi2")
    with zipfile.ZipFile(dist(f"{system}.ssp")) as z:
        z.extractall(directory)
    for c in read_ssd(directory).components:
        if c.name in components:
            shutil.copy(sources[c.name], c.source)
    return directory


@pytest.mark.parametrize("system, components", [
    ("F16PaperPath", ["F16"]), ("DuctedFanPaperAttitude", ["DuctedFan"]),
    ("F16PaperPath", ["Guidance", "Autopilot"]),  # FMI 3.0 controllers flying the FMI 2.0 plant
    ("DuctedFanMission", ["Guidance"]),  # its Int32 phase and Boolean landed into FMI 2.0 inputs
    ("DuctedFanMission", ["DuctedFan", "Sensors"]),
])
def test_systems_mixing_fmi_2_and_fmi_3_components_fly_as_the_fmi_2_system(system, components, tmp_path):
    directory = mixed(system, components, str(tmp_path))
    versions = {c.name: c.version for c in Master(read_ssd(directory), str(tmp_path / "work")).components.values()}
    assert {n for n, v in versions.items() if v == "3.0"} == set(components) and "2.0" in versions.values()
    ours = run(dist(f"{system}.ssp"))
    theirs = run(directory)
    worst, where = largest_difference(ours, theirs)
    print(f"{system} with {', '.join(components)} FMI 3.0: largest difference {worst:.3g} ({where})")
    for column in ours.dtype.names:
        np.testing.assert_allclose(theirs[column].astype(float), ours[column].astype(float), rtol=1e-9, atol=1e-9,
                                   err_msg=column)


def test_another_vendors_fmi_2_controller_with_our_fmi_3_plant_flies_as_with_our_fmi_2_plant(controller_fmu,
                                                                                               tmp_path):
    """pythonfmu's FMI 2.0 controller of test_runner_failures (elevator_cmd = k·alpha) in the
    loop of the FMI 2.0 and of the FMI 3.0 F-16."""
    def flown(f16: str, name: str):
        ssp = system(tmp_path / f"{name}.ssp", {"F16": "resources/F16.fmu", "Controller": "resources/Controller.fmu"},
                     ["F16.alpha Controller.u", "Controller.y F16.elevator_cmd"],
                     {"resources/F16.fmu": f16, "resources/Controller.fmu": controller_fmu})
        return run(ssp, stop=5.0, step=0.01, overrides={"Controller.k": 0.5})

    ours, theirs = flown(dist("F16.fmu"), "Fmi2"), flown(dist3("F16.fmu"), "Mixed")
    assert np.ptp(ours["Controller.y"]) > 1e-4  # the controller moved the elevator
    worst, where = largest_difference(ours, theirs)
    print(f"pythonfmu's controller with the FMI 3.0 F16: largest difference {worst:.3g} ({where})")
    for column in ours.dtype.names:
        np.testing.assert_allclose(theirs[column].astype(float), ours[column].astype(float), rtol=1e-9, atol=1e-9,
                                   err_msg=column)


def test_an_fmi_3_failure_is_reported_as_an_fmi_2_one(tmp_path):
    """A --set value out of range: the same RunError, with the FMI 3.0 call's name and what the
    FMU logged through its logger callback."""
    def failure(ssp):
        with pytest.raises(RunError) as e:
            run(ssp, stop=1.0, overrides={"F16.xcg": 5.0})
        return str(e.value)

    two, three = failure(dist("F16PaperPath.ssp")), failure(dist3("F16PaperPath.ssp"))
    assert "fmi2" in two and "fmi3" in three, (two, three)
    assert "xcg" in three and "the FMU logged" in three, three
    assert three.replace("fmi3", "fmi2").replace("Float64", "Real").splitlines()[1:] == two.splitlines()[1:], \
        (two, three)


def test_the_native_engine_refuses_an_fmi_3_component_by_name(tmp_path):
    from flightfmu.runner.native import Native

    master = Master(read_ssd(swapped(dist("F16PaperPath.ssp"), "F16", dist3("F16.fmu"), tmp_path)),
                    str(tmp_path / "work"))
    try:
        with pytest.raises(RunError, match=r"component F16: F16 is FMI 3\.0; the native engine flies FMI 2\.0 FMUs "
                                           "only: fly the system with engine='python'"):
            Native(master)
    finally:
        master.free()


def test_a_campaign_flies_the_fmi_3_system_as_the_fmi_2_one(tmp_path):
    from flightfmu import campaign
    from test_campaign import SHORT

    text = SHORT.replace("runs = 4", "runs = 2").replace("stop = 3.0", "stop = 2.0")
    rows = {}
    for version, ssp in (("2.0", dist("F16PaperPath.ssp")), ("3.0", dist3("F16PaperPath.ssp"))):
        path = tmp_path / f"fmi{version}.toml"
        path.write_text(text.replace(dist("F16PaperPath.ssp"), ssp))
        rows[version] = campaign.fly(str(path), workers=1, figures=False).rows
    assert [r["status"] for r in rows["3.0"]] == ["ok", "ok"], rows["3.0"]
    worst = 0.0
    for a, b in zip(rows["2.0"], rows["3.0"]):
        assert a.keys() == b.keys()
        for key in ("max_path_error", "rms_path_error", "highest"):
            worst = max(worst, abs(a[key] - b[key]))
            assert b[key] == pytest.approx(a[key], rel=1e-9, abs=1e-9), key
    print(f"campaign: largest FMI 2.0 vs 3.0 difference of a metric {worst:.3g}")


@pytest.mark.parametrize("name", ["F16", "DuctedFan"])
def test_the_linearizer_gives_the_fmi_2_model_from_the_fmi_3_plant(name):
    from flightfmu.linearize import linearize

    ours, theirs = linearize(dist(f"{name}.fmu")), linearize(dist3(f"{name}.fmu"))
    assert theirs.derivatives == "fmi3GetDirectionalDerivative (exact)"
    assert (theirs.states, theirs.inputs, theirs.outputs) == (ours.states, ours.inputs, ours.outputs)
    pairs = list(zip((ours.A, ours.B, ours.C, ours.D), (theirs.A, theirs.B, theirs.C, theirs.D)))
    worst = max(float(np.max(np.abs(x - y))) for x, y in pairs)
    print(f"{name} linearized: largest FMI 2.0 vs 3.0 difference {worst:.3g}")
    for x, y in pairs:
        np.testing.assert_allclose(y, x, rtol=1e-12, atol=1e-12)


def test_the_linearizer_gives_the_fmi_2_loops_from_the_fmi_3_plant_under_the_fmi_2_autopilot(tmp_path):
    """The F-16 with its autopilot (test_linear_analysis's system), the F-16 FMI 3.0 there."""
    from flightfmu.linearize.closed_loop import analyze
    from test_linear_analysis import AUTOPILOT, AUTOPILOT_VALUES, write_system

    components = {"F16": "F16.fmu", "Autopilot": "FixedWingAutopilot.fmu"}
    ssp2 = write_system(tmp_path / "fmi2", "F16Autopilot", components, AUTOPILOT, AUTOPILOT_VALUES)
    ssp3 = write_system(tmp_path / "mixed", "F16Autopilot", components, AUTOPILOT, AUTOPILOT_VALUES)
    shutil.copy(dist3("F16.fmu"), os.path.join(ssp3, "resources", "F16.fmu"))
    ours, theirs = analyze(ssp2), analyze(ssp3)
    assert [p.derivatives for p in theirs.wiring.parts] == ["fmi3GetDirectionalDerivative (exact)",
                                                            "fmi2GetDirectionalDerivative (exact)"]
    a = np.array([p.eigenvalue for p in ours.poles])
    b = np.array([p.eigenvalue for p in theirs.poles])
    worst = float(np.max(np.abs(a - b)))
    np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-9)
    for x, y in zip(ours.loops, theirs.loops):
        assert y.name == x.name
        for m in "ABCD":
            np.testing.assert_allclose(getattr(y.L, m), getattr(x.L, m), rtol=1e-9, atol=1e-9, err_msg=y.name)
            worst = max(worst, float(np.max(np.abs(getattr(y.L, m) - getattr(x.L, m)), initial=0.0)))
    print(f"F16Autopilot linearized: largest FMI 2.0 vs 3.0 difference {worst:.3g}")


@pytest.mark.parametrize("system", ["F16PaperPath", "DuctedFanPaperAttitude"])
def test_the_linearizer_gives_the_fmi_2_paper_systems_poles_from_the_fmi_3_ones(system):
    """test_linear_analysis's paper systems, every component Model Exchange (none held),
    FMI 3.0 against FMI 2.0."""
    from flightfmu.linearize.closed_loop import analyze
    from test_linear_analysis import QUIET

    held = [c.name for c in read_ssd(swapped_dir(dist(f"{system}.ssp"))).components
            if zipfile.ZipFile(c.source).read("modelDescription.xml").count(b"<ModelExchange") == 0]
    assert held == [], "every component of a paper system is Model Exchange"
    ours = analyze(dist(f"{system}.ssp"), QUIET, hold=held)
    theirs = analyze(dist3(f"{system}.ssp"), QUIET, hold=held)
    assert [p.derivatives.split(" ")[0] for p in theirs.wiring.parts] == \
        [p.derivatives.split(" ")[0].replace("fmi2", "fmi3") for p in ours.wiring.parts]
    a = np.array([p.eigenvalue for p in ours.poles])
    b = np.array([p.eigenvalue for p in theirs.poles])
    print(f"{system} linearized whole: largest FMI 2.0 vs 3.0 difference of a pole "
          f"{float(np.max(np.abs(a - b))):.3g}")
    np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-9)


def swapped_dir(ssp: str) -> str:
    """`ssp` unpacked in a directory of its own (removed at exit)."""
    import atexit
    import tempfile

    directory = tempfile.mkdtemp(prefix="fmi3-test-")
    atexit.register(shutil.rmtree, directory, ignore_errors=True)
    with zipfile.ZipFile(ssp) as z:
        z.extractall(directory)
    return directory


def test_an_fmi_3_plants_state_is_taken_and_restored_through_the_component_interface(tmp_path):
    master = Master(read_ssd(swapped_dir(dist3("F16OpenLoop.ssp"))), str(tmp_path / "work"))
    try:
        values = master.start_values([])
        master.set_up(0.0, 10.0, values)
        master.initialize(values)
        f16 = master.components["F16"]
        assert f16.version == "3.0"
        vt = [f16.variables["vt"].valueReference]
        elevator = {"Real": ([f16.variables["elevator_cmd"].valueReference], [0.1])}
        f16.do_step(0.0, 0.01)
        trim = f16.get_values("Real", vt)
        state = f16.get_state()
        f16.set_values(elevator)
        for k in (1, 2, 3):
            f16.do_step(0.01 * k, 0.01)
        moved = f16.get_values("Real", vt)
        assert moved != trim
        f16.set_state(state)
        assert f16.get_values("Real", vt) == trim
        f16.set_values(elevator)
        for k in (1, 2, 3):
            f16.do_step(0.01 * k, 0.01)
        assert f16.get_values("Real", vt) == moved
        f16.free_state(state)
        master.terminate()
    finally:
        master.free()
