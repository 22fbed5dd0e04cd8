"""The ducted fan's flights as co-simulations of separate FMUs: the paper's attitude scenario
(dist/DuctedFanPaperAttitude.ssp) and a waypoint mission in wind with sensor noise
(dist/DuctedFanMission.ssp); and libcosim gives the runner's numbers."""

import numpy as np
import pytest
from conftest import assert_libcosim_matches, dist

from flightfmu import vtol


@pytest.fixture(scope="module")
def attitude():
    dist(vtol.ATTITUDE_SSP)
    return vtol.fly(vtol.ATTITUDE_SSP)


@pytest.fixture(scope="module")
def mission():
    dist(vtol.MISSION_SSP)
    return vtol.fly(vtol.MISSION_SSP)


def test_each_attitude_step_is_quick_with_little_overshoot(attitude):
    f = vtol.attitude_figures(attitude)
    print(vtol.attitude_report(f))
    assert f["pitch_rise"] < 0.5 and f["roll_rise"] < 0.5
    assert f["pitch_overshoot"] < 0.10 and f["roll_overshoot"] < 0.10


def test_altitude_and_heading_are_held_while_the_attitude_steps(attitude):
    f = vtol.attitude_figures(attitude)
    assert f["max_altitude_deviation"] < 0.2
    assert f["max_yaw_deviation"] < 1.0
    # Pitched nose up it moves backwards (south), rolled right it moves right (east).
    t = attitude["time"]
    assert attitude["DuctedFan.vel_n"][np.searchsorted(t, 5.0)] < -0.3
    assert attitude["DuctedFan.vel_e"][np.searchsorted(t, 9.0)] > 0.3


def test_the_mission_hovers_on_each_waypoint_and_touches_down_softly(mission):
    f = vtol.mission_figures(mission)
    print(vtol.mission_report(f))
    for hover in f["hovers"]:
        assert hover["duration"] > 1.9
        assert hover["max"] < 0.5, hover
    assert [h["waypoint"][:2] for h in f["hovers"]] == [[10, -10], [30, -10], [30, 10], [10, 10], [0, 0]]
    assert f["touchdown"] is not None and 0.0 < f["touchdown"]["speed"] < 0.5
    assert f["landed"]
    # It stays where it landed, upright, the rotor stopped.
    assert abs(mission["DuctedFan.pos_n"][-1]) < 0.5 and abs(mission["DuctedFan.pos_e"][-1]) < 0.5
    assert abs(mission["DuctedFan.theta"][-1]) < 0.05 and mission["DuctedFan.rotor_speed"][-1] < 100.0


@pytest.mark.parametrize("ssp, stop", [(vtol.ATTITUDE_SSP, 15.0), (vtol.MISSION_SSP, 100.0)])
def test_libcosim_gives_the_runners_numbers_with_the_jacobi_algorithm(ssp, stop):
    ours = vtol.fly(ssp, algorithm="jacobi", stop=stop)  # the whole flight
    assert_libcosim_matches(dist(ssp), ours, {
        "DuctedFan": ("DuctedFan.fmu", ["theta", "phi", "h", "pos_n", "rotor_speed"]),
        "Attitude": ("VtolAttitude.fmu", ["vane1_cmd", "rotor_speed_cmd"]),
        "Guidance": ("VtolGuidance.fmu", ["theta_cmd", "h_cmd"])}, step=0.01, stop=stop)
