"""The FMI 3.0 archives of `dist/fmi3/` through importers that share no code with ours: fmpy
(its FMI 3.0 schema validation, simulate_fmu in Co-Simulation for all eight and in Model
Exchange with CVode for the plants), each clean; the Reference FMUs' fmusim runs both versions'
archives in test_importers.py. fmpy's FMI 3.0 Co-Simulation gives the FMI 2.0 archive's outputs
to the bit (the same model code behind both)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import dist, dist3
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from test_importers import FMUS, PLANTS, default_experiment, trim_inputs


def real_outputs(fmu: str) -> list[str]:
    return [v.name for v in read_model_description(fmu).modelVariables
            if v.causality == "output" and v.type in ("Float64", "Real")]


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_finds_no_problem_in_the_fmi3_archive(name):
    fmu = dist3(f"{name}.fmu")
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu)
    assert md.fmiVersion == "3.0"
    assert md.coSimulation is not None
    assert (md.modelExchange is not None) == (read_model_description(dist(f"{name}.fmu")).modelExchange is not None)
    independent = [v for v in md.modelVariables if v.causality == "independent"]
    assert [v.name for v in independent] == ["time"]


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_co_simulates_the_fmi3_archive_as_the_fmi2_one_to_the_bit(name):
    fmu3, fmu2 = dist3(f"{name}.fmu"), dist(f"{name}.fmu")
    stop, step = default_experiment(fmu2)
    trim = trim_inputs(name, stop)
    ours = simulate_fmu(fmu3, stop_time=stop, output_interval=step, fmi_type="CoSimulation", input=trim)
    theirs = simulate_fmu(fmu2, stop_time=stop, output_interval=step, fmi_type="CoSimulation", input=trim)
    assert len(ours) == len(theirs) == round(stop / step) + 1
    outputs = real_outputs(fmu3)
    assert outputs
    for output in outputs:
        np.testing.assert_array_equal(ours[output], theirs[output], err_msg=output)


@pytest.mark.parametrize("name", PLANTS)
def test_fmpy_integrates_the_fmi3_plant_as_model_exchange_with_cvode(name):
    fmu = dist3(f"{name}.fmu")
    stop, step = default_experiment(fmu)
    trim = trim_inputs(name, stop)
    me = simulate_fmu(fmu, stop_time=stop, output_interval=step, fmi_type="ModelExchange", solver="CVode",
                      relative_tolerance=1e-8, input=trim)
    cs = simulate_fmu(fmu, stop_time=stop, output_interval=step, fmi_type="CoSimulation", input=trim)
    np.testing.assert_allclose(me["time"][-1], stop)
    for output in ("h", "theta", "vt"):
        difference = np.abs(me[output] - cs[output]).max()
        print(f"{name} FMI 3.0 in fmpy, ME (CVode) against CS: {output} {difference:.1e}")
        assert difference < 1e-5, (output, difference)
