"""The realistic camera at work: any rotation about its axis, mirrored or not, tilted,
distorted, unevenly lit, with the whole hand in the picture; the LEDs stay in view and
the vision strategy still grasps."""

import math

import numpy as np
import pytest
import tomllib
import vgrasp
from vgrasp import _core


def realistic_camera(**override):
    cam = tomllib.loads(_core.camera_profile_toml("realistic"))["camera"]
    cam.update(override)
    return cam


def test_profile_values_are_the_documented_ones():
    cam = realistic_camera()
    assert cam["yaw_max_deg"] == 180 and cam["tilt_max_deg"] == 10
    assert cam["focal_jitter"] == pytest.approx(0.10) and cam["principal_jitter_px"] == 20
    assert cam["mirror_probability"] == 0.5 and cam["hand_silhouette"] is True
    with pytest.raises(vgrasp.ConfigError, match="camera profile"):
        _core.camera_profile_toml("foggy")


@pytest.mark.slow
def test_any_yaw_keeps_the_leds_in_view_and_grasps():
    trials = vgrasp.simulate("hexagon", "vision", trials=10, random_seed=3,
                             config={"camera": realistic_camera()}, jobs=2)
    yaws = []
    for t in trials:
        r = np.asarray(t.outcome.camera.R)
        # The image's x axis in the table's plane: how far the camera is turned about its axis.
        yaws.append(abs(math.degrees(math.atan2(r[0, 1], r[0, 0]))))
        assert "LED" not in (t.report.failure or ""), t.report.failure
        assert t.report.led_search_steps == 0
    assert max(yaws) > 90  # some cameras are turned far round
    assert any(np.linalg.det(np.asarray(t.outcome.camera.R)) < 0 for t in trials)  # some mirrored
    held = sum(t.outcome.held for t in trials)
    failures = [f"{t.index}: {t.report.failure}" for t in trials if not t.outcome.held]
    assert held >= 9, failures
