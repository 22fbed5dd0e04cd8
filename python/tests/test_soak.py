"""The soak, short (python -m flightfmu.soak, cargo xtask soak, runs the full hour): three
simulated minutes of the paper's F-16 system and of the ducted fan hovering through the runner
stay finite, on their reference, and in flat memory."""

import os

from conftest import ROOT, dist

from flightfmu import soak

MINUTES = 3.0


def test_the_f16_flies_level_on_its_path_and_in_flat_memory():
    dist("F16PaperPath.ssp")
    f = soak.f16(os.path.join(ROOT, "dist"), 60.0 * MINUTES)
    assert f["finite"]
    assert f["path_error_max_m"] < 5.0 and f["h_range_m"] < 1.0, f
    assert f["vt_error_max"] < 0.5 and f["phi_max_deg"] < 2.0, f
    assert f["rss_end"] <= 1.05 * f["rss_first_minute"], soak.report("F16", f)


def test_the_ducted_fan_hovers_in_place_and_in_flat_memory():
    dist("DuctedFanPaperAttitude.ssp")
    f = soak.ducted_fan(os.path.join(ROOT, "dist"), 60.0 * MINUTES)
    assert f["finite"]
    assert f["h_error_max_m"] < 1e-6 and f["attitude_max_deg"] < 1e-6 and f["drift_m"] < 1e-6, f
    assert f["rss_end"] <= 1.05 * f["rss_first_minute"], soak.report("DuctedFan", f)
