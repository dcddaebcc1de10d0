"""The heading read-out's target and loss (model/heading.py), against root_bins' numpy figures."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh_export.model.heading import heading_mse, heading_targets, root_heading
from edgemesh_export.model.root_bins import heading_deg, upright

# Camera from body: body Y up is camera -y (a rotation of pi about x), then turns about the vertical.
UPRIGHT_BASE = axis_angle_to_matrix(np.array([np.pi, 0.0, 0.0]))


def _roots(turns_deg, tilt_deg: float = 0.0) -> torch.Tensor:
    turns = [axis_angle_to_matrix(np.array([0.0, np.radians(t), 0.0])) for t in turns_deg]
    tilt = axis_angle_to_matrix(np.array([0.0, 0.0, np.radians(tilt_deg)]))
    return torch.tensor(np.stack([tilt @ t @ UPRIGHT_BASE for t in turns]), dtype=torch.float32)


def test_root_heading_matches_the_numpy_figures():
    roots = torch.cat([_roots([0, 40, -135, 180]), _roots([10, 90], tilt_deg=80)])
    h, up = root_heading(roots)
    np.testing.assert_allclose(np.degrees(h.numpy()), heading_deg(roots.numpy()), atol=1e-4)
    assert up.tolist() == upright(roots.numpy()).tolist() == [True] * 4 + [False] * 2


def test_heading_loss_is_zero_at_the_truth_four_for_a_half_turn_and_ignores_lying_bodies():
    roots = torch.cat([_roots([30, -100]), _roots([50], tilt_deg=85)])
    h, _ = root_heading(roots)
    truth = heading_targets(h)
    assert float(heading_mse(truth, roots)) == pytest.approx(0.0, abs=1e-10)
    # Front and back swapped on the first body: (cos, sin) off by 2 each way, the 2h pair exact.
    turned = truth.clone()
    turned[0] = heading_targets(h[:1] + torch.pi)[0]
    assert float(heading_mse(turned, roots)) == pytest.approx(4.0 / 3, rel=1e-5)
    # Anything on the lying body costs nothing: its heading is not defined.
    lying_wrong = truth.clone()
    lying_wrong[2] = 5.0
    assert float(heading_mse(lying_wrong, roots)) == pytest.approx(0.0, abs=1e-10)
