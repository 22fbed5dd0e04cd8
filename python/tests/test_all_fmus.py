"""Every FMU in dist/ passes fmpy's validation, and describes every variable."""

import glob
import os

import pytest
from conftest import ROOT
from fmpy import read_model_description
from fmpy.validation import validate_fmu

FMUS = sorted(glob.glob(os.path.join(ROOT, "dist", "*.fmu")))


def test_dist_holds_every_fmu():
    # modelDescription/<id>.xml: one for each FMU of flightfmu::models::FMUS (the Rust test
    # tests/checked_in_descriptions.rs holds them to that list).
    listed = {os.path.basename(f)[:-4] + ".fmu" for f in glob.glob(os.path.join(ROOT, "modelDescription", "*.xml"))}
    names = {os.path.basename(f) for f in FMUS}
    assert listed and names >= listed, (names, listed)


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_fmpy_validates_it_without_a_problem(fmu):
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu)
    assert md.coSimulation is not None and md.coSimulation.canGetAndSetFMUstate
    assert all(v.description for v in md.modelVariables)
