"""The paper's F-16 path flight as a co-simulation of separate FMUs (dist/F16PaperPath.ssp):
the runner flies it as the paper reports, and libcosim (libcosimpy) gives the runner's numbers."""

import math

import pytest
from conftest import assert_libcosim_matches, dist

from flightfmu import paper_path


@pytest.fixture(scope="module")
def flight():
    dist(paper_path.SSP)
    return paper_path.fly()


def test_the_path_is_flown_closely(flight):
    f = paper_path.figures(flight)
    print(paper_path.report(f))
    assert f["max_path_error"] < 15.0
    assert f["rms_path_error"] < 5.0


def test_the_speed_drops_in_the_climb_and_recovers(flight):
    f = paper_path.figures(flight)
    assert 90.0 < f["lowest_airspeed"] < 150.0
    assert f["recovery_time"] < 30.0
    assert abs(flight["F16.vt"][-1] - paper_path.PATH_SPEED) < 2.0


def test_after_the_wind_step_the_path_barely_moves_and_the_nose_turns_into_the_wind(flight):
    f = paper_path.figures(flight)
    assert f["wind_step_path_move"] < 10.0
    assert 78.0 < f["psi_settled"] < 80.0 and f["psi_settled_range"] < 0.5
    # The crab angle is the one the wind triangle gives: asin(30/156) from east.
    assert abs((90.0 - f["psi_settled"]) - math.degrees(math.asin(30.0 / 156.0))) < 0.5


def test_libcosim_gives_the_runners_numbers_with_the_jacobi_algorithm():
    stop, step = 60.0, 0.01  # the whole flight
    ours = paper_path.fly(algorithm="jacobi", stop=stop, step=step)
    assert_libcosim_matches(dist(paper_path.SSP), ours, {
        "F16": ("F16.fmu", ["vt", "alpha", "theta", "pos_n", "h", "q"]),
        "Guidance": ("FixedWingGuidance.fmu", ["nz_cmd", "path_error"]),
        "Autopilot": ("FixedWingAutopilot.fmu", ["elevator_cmd", "throttle_cmd"])}, step=step, stop=stop)


def test_a_path_of_our_own_from_a_file_is_flown_with_no_change_of_code():
    import os
    from conftest import ROOT

    rows = paper_path.fly(stop=100.0, overrides={"Guidance.path_file": os.path.join(ROOT, "paths", "tour.path"),
                                                 "F16.h_0": 1000.0, "Wind.step_speed": 0.0})
    f = paper_path.figures(rows)
    assert f["max_path_error"] < 15.0 and f["rms_path_error"] < 5.0
    assert rows["Guidance.path_s"][-1] > 12_000.0
    # It turned east, descended, climbed and turned south.
    assert rows["F16.h"].min() < 800.0 and rows["F16.h"].max() > 1100.0
    assert abs(rows["F16.psi"][-1]) > 3.0


def test_a_malformed_path_stops_the_run_with_the_line_it_is_on():
    from flightfmu.runner import RunError

    with pytest.raises(RunError) as failure:
        paper_path.fly(stop=1.0, overrides={"Guidance.path": "start 0 0 0 heading 0 gamma 0 speed 156\nline -3"})
    assert "path line 2" in str(failure.value) and "length" in str(failure.value)
