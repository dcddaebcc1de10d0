"""The root-bin decision given a lying body's direction over the ground (edgemesh.body.root_bins)."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.body.root_bins import risk_matrix, root_given_axis, softmax

UP = np.array([0.0, -1.0, 0.0])  # an OpenCV camera looking level: up is -y


def _lying(heading_deg: float, roll_deg: float = 0.0) -> np.ndarray:
    """A root whose +Y (pelvis to head) lies on the ground (x-z plane) at ``heading_deg`` from +x; the
    body's front (+Z) up (supine) when ``roll_deg`` is 0."""
    a = np.radians(heading_deg)
    y = np.array([np.cos(a), 0.0, np.sin(a)])
    z = UP.copy()
    r = np.radians(roll_deg)
    x = np.cross(y, z)
    z = np.cos(r) * z + np.sin(r) * x  # rolled about the long axis
    return np.stack([np.cross(y, z), y, z], axis=1)


JOINTS = np.array([[0.0, 0.0, 0.0], [0.0, 0.6, 0.0], [0.2, -0.8, 0.1], [-0.2, -0.8, 0.1], [0.0, 0.2, 0.15]])
CENTRES = np.stack([_lying(0.0), _lying(180.0), _lying(90.0), _lying(270.0), _lying(95.0, 180.0)])
COST = risk_matrix(CENTRES, JOINTS)


def test_the_axis_keeps_the_bins_along_it_and_the_posterior_picks_among_them():
    # Most mass on bin 2 (heading 90), but the LiDAR says the body lies along 0/180: bins 0 and 1 remain,
    # and the posterior prefers 1 (head at 180) to 0.
    p = np.array([0.1, 0.2, 0.6, 0.05, 0.05])
    logits = np.log(p)
    axis = np.array([1.0, 0.0, 0.0])
    root = root_given_axis(logits, np.eye(3), CENTRES, COST, axis, UP, sigma_deg=20.0)
    np.testing.assert_allclose(root, CENTRES[1], atol=1e-12)
    # Sign-free: the axis's opposite direction gives the same decision.
    np.testing.assert_allclose(root_given_axis(logits, np.eye(3), CENTRES, COST, -axis, UP, 20.0), CENTRES[1])
    # Along 90/270 the likeliest, bin 2, stays; its supine twin (bin 4, 5 deg off) is not preferred.
    np.testing.assert_allclose(root_given_axis(logits, np.eye(3), CENTRES, COST, np.array([0.0, 0.0, 1.0]), UP, 20.0),
                               CENTRES[2], atol=1e-12)


def test_a_wide_sigma_gives_back_the_plain_least_expected_error_and_the_residual_applies():
    p = np.array([0.1, 0.2, 0.6, 0.05, 0.05])
    plain = CENTRES[int(np.argmin(COST @ p))]
    np.testing.assert_allclose(root_given_axis(np.log(p), np.eye(3), CENTRES, COST, np.array([1.0, 0.0, 0.0]), UP,
                                               sigma_deg=1e6), plain, atol=1e-12)
    c, s = np.cos(0.1), np.sin(0.1)
    residual = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    root = root_given_axis(np.log(p), residual, CENTRES, COST, np.array([1.0, 0.0, 0.0]), UP, sigma_deg=20.0)
    np.testing.assert_allclose(root, CENTRES[1] @ residual, atol=1e-12)
    assert softmax(np.array([0.0, np.log(3.0)])) == pytest.approx([0.25, 0.75])
