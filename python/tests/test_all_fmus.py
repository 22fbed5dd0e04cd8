"""Every FMU in dist/ passes fmpy's validation, and describes every variable."""

import glob
import os

import pytest
from conftest import ROOT
from fmpy import read_model_description
from fmpy.validation import validate_fmu

FMUS = sorted(glob.glob(os.path.join(ROOT, "dist", "*.fmu")))


def test_dist_holds_every_fmu():
    names = {os.path.basename(f) for f in FMUS}
    assert names >= {"F16.fmu", "FixedWingGuidance.fmu", "FixedWingAutopilot.fmu", "Sensors.fmu", "Wind.fmu",
                     "DuctedFan.fmu", "VtolGuidance.fmu", "VtolAttitude.fmu"}, names


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_fmpy_validates_it_without_a_problem(fmu):
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu)
    assert md.coSimulation is not None and md.coSimulation.canGetAndSetFMUstate
    assert all(v.description for v in md.modelVariables)
