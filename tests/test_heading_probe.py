"""The heading probe (export/edgemesh_export/evaluate/heading_probe.py): its scoring and its fit."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from edgemesh_export.evaluate.heading_probe import run_heading_probe
from edgemesh_export.model.heading import heading_errors_deg, heading_targets
from model_shards import make_samples, write_body_model

torch.set_num_threads(2)
FACING_CAMERA = np.diag([1.0, -1.0, -1.0])


def test_errors_fold_front_and_back_together():
    h = torch.tensor([0.3, -2.0, 1.0])
    assert heading_errors_deg(heading_targets(h), h) == pytest.approx((0.0, 0.0), abs=1e-4)
    flipped = heading_targets(h + torch.pi)  # front and back swapped: wrong by a half turn, right folded
    full, half = heading_errors_deg(flipped, h)
    assert full == pytest.approx(180.0, abs=1e-3) and half == pytest.approx(0.0, abs=1e-3)


@pytest.fixture(scope="module")
def heading_world(tmp_path_factory):
    """Shards whose crops show the heading (a brightness pattern) of upright, turned bodies."""
    root = tmp_path_factory.mktemp("heading")
    body = write_body_model(root / "body.npz")
    for split, n, seed in (("train", 256, 0), ("val", 64, 1)):
        s = make_samples(body, n, seed)
        h = np.random.default_rng(seed).uniform(-np.pi, np.pi, n)
        turn = Rotation.from_euler("y", (h - np.pi)[:, None]) * Rotation.from_matrix(FACING_CAMERA)  # heading h
        s["pose_aa"][:, 0] = turn.as_rotvec()
        left, right = (np.cos(h) + 1) * 127, (np.sin(h) + 1) * 127
        s["rgb"][:, :, :16] = left[:, None, None, None].astype(np.uint8)
        s["rgb"][:, :, 16:] = right[:, None, None, None].astype(np.uint8)
        (root / split).mkdir()
        np.savez_compressed(root / split / "shard_0000.npz", **s)
    return root


def test_the_probe_learns_a_visible_heading(heading_world):
    records = run_heading_probe(heading_world, minutes=5.0, pool=1, batch=32, every=50, max_steps=150)
    assert [r["step"] for r in records] == [0, 50, 100, 150]
    assert records[-1]["heading_error_deg"] < 30.0 < records[0]["heading_error_deg"], records


@pytest.mark.parametrize("network", ["mesh-cnn", "stem-cnn"])
def test_the_mesh_network_with_the_cnn_stem_learns_a_visible_heading(heading_world, network):
    records = run_heading_probe(heading_world, minutes=5.0, pool=1, batch=32, lr=3e-4, every=150, max_steps=150,
                                network=network)
    assert records[-1]["heading_error_deg"] < 30.0 < records[0]["heading_error_deg"], records


def test_unknown_network_is_refused(heading_world):
    with pytest.raises(ValueError, match="network: expected one of"):
        run_heading_probe(heading_world, minutes=1.0, pool=1, max_steps=1, network="resnet")
