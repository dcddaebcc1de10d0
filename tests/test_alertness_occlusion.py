"""Frames on which a nearer person covers a casualty are left out of its motor-alertness evidence."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.alertness import MotorAlertnessConfig
from edgemesh.errors import ConfigError
from edgemesh.runtime.stages.alertness import occluded_by_nearer

LYING = [240.0, 215.0, 345.0, 241.0]  # the demo's lying casualty, 7.4 m away
WALKER_IN_FRONT = [250.0, 140.0, 310.0, 290.0]  # covers 57 % of it


def test_a_nearer_person_over_the_box_occludes_it_and_not_the_reverse():
    boxes = np.array([LYING, WALKER_IN_FRONT])
    assert occluded_by_nearer(boxes, np.array([7.4, 6.0]), 0.25).tolist() == [True, False]
    # the walker farther away: the lying one is in front, and its flat box covers 17 % of the walker's
    assert occluded_by_nearer(boxes, np.array([7.4, 9.0]), 0.25).tolist() == [False, False]
    assert occluded_by_nearer(boxes, np.array([7.4, 9.0]), 0.15).tolist() == [False, True]


def test_without_depth_the_lower_box_bottom_is_nearer():
    boxes = np.array([LYING, WALKER_IN_FRONT])  # the walker's feet are lower in the image
    assert occluded_by_nearer(boxes, np.array([np.nan, 6.0]), 0.25).tolist() == [True, False]


def test_little_cover_or_one_person_is_no_occlusion():
    side = [330.0, 140.0, 390.0, 290.0]  # covers 14 % of the lying box
    assert occluded_by_nearer(np.array([LYING, side]), np.array([7.4, 6.0]), 0.25).tolist() == [False, False]
    assert occluded_by_nearer(np.array([LYING, side]), np.array([7.4, 6.0]), 0.1).tolist() == [True, False]
    assert occluded_by_nearer(np.array([LYING]), np.array([7.4]), 0.25).tolist() == [False]
    assert occluded_by_nearer(np.zeros((0, 4)), np.zeros(0), 0.25).shape == (0,)


@pytest.mark.parametrize("bad", [0.0, 1.5])
def test_the_fraction_is_checked(bad):
    with pytest.raises(ConfigError, match="occluded_fraction"):
        MotorAlertnessConfig(occluded_fraction=bad)
