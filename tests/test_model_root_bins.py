"""The root rotation as bins plus a residual (ModelConfig.root_bins): clustering, the forward's
argmax, the teacher-forced loss, fitting at train time and an exported graph equal to torch."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from edgemesh.errors import ConfigError
from edgemesh_export.model.losses import loss_terms
from edgemesh_export.model.network import build_model
from edgemesh_export.model.root_bins import fit_root_centres, heading_deg, nearest_bin
from edgemesh_export.model.sizes import model_config

from micro_runs import onnx_and_torch, train_micro
from model_shards import MICRO_MODEL

torch.set_num_threads(2)
BINS = 4


def _angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.degrees((Rotation.from_matrix(a).inv() * Rotation.from_matrix(b)).magnitude())


def test_centres_find_three_clusters_of_rotations():
    truth = Rotation.from_euler("xyz", [[180, 0, 0], [180, 90, 0], [90, 0, 30]], degrees=True).as_matrix()
    rng = np.random.default_rng(0)
    noise = Rotation.from_rotvec(np.radians(5) * rng.standard_normal((3, 200, 3)) / np.sqrt(3))
    samples = np.concatenate([(Rotation.from_matrix(truth[i]) * noise[i]).as_matrix() for i in range(3)])
    centres = fit_root_centres(samples, 3, seed=1)
    assert np.allclose(np.linalg.det(centres), 1, atol=1e-5)
    nearest = [_angle_deg(np.broadcast_to(t, centres.shape), centres).min() for t in truth]
    assert max(nearest) < 2.0, nearest
    with pytest.raises(ValueError, match="expected at least 5 rotations to cluster, got 3"):
        fit_root_centres(truth, 5)


def test_heading_is_180_facing_the_camera_and_90_facing_right():
    facing = np.diag([1.0, -1.0, -1.0])  # upright, facing an OpenCV camera
    right = Rotation.from_euler("y", -90, degrees=True).as_matrix() @ facing  # turned to the camera's +x
    assert heading_deg(np.stack([facing, right])) == pytest.approx([180, 90])


def _micro(bins: int = BINS):
    torch.manual_seed(0)
    model = build_model(model_config(**MICRO_MODEL, root_bins=bins)).eval()
    with torch.no_grad():
        model.root_centres.copy_(torch.from_numpy(Rotation.random(bins, random_state=3).as_matrix()).float())
    return model


def _inputs(model, b: int = 3, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    h, w = model.cfg.crop_hw
    return (torch.randn(b, 3, h, w, generator=g), torch.randn(b, 2, h, w, generator=g),
            torch.randn(b, 1, h, w, generator=g), torch.ones(b, 3, dtype=torch.bool))


def test_predicted_root_is_the_likeliest_centre_times_the_residual():
    model = _micro()
    with torch.no_grad():
        model.head.decroot.bias[6 + 2] = 5.0  # bin 2 wins for every input
        out = model(*_inputs(model))
    assert out["root_logits"].shape == (3, BINS) and out["root_residual"].shape == (3, 3, 3)
    want = model.root_centres[2] @ out["root_residual"]
    torch.testing.assert_close(out["pred_rotmat"][:, 0], want)
    # Near the start the residual is near identity, so the root is near the centre.
    assert _angle_deg(out["pred_rotmat"][:, 0].numpy(), np.broadcast_to(model.root_centres[2].numpy(), (3, 3, 3))).max() < 5
    with pytest.raises(ConfigError, match="root_bins: expected 0 .off. or at least 2, got 1"):
        model_config(**MICRO_MODEL, root_bins=1)


def test_loss_uses_the_true_bin_and_its_cross_entropy():
    model = _micro()
    out = model(*_inputs(model))
    centres = model.root_centres
    gt_root = (centres[[1, 3, 0]] @ out["root_residual"]).detach()  # exactly the residual of each true bin
    assert nearest_bin(centres, gt_root).tolist() == [1, 3, 0]
    rotmat = out["pred_rotmat"].detach().clone()
    rotmat[:, 0] = gt_root
    batch = {"rotmat": rotmat, "betas": torch.zeros(3, 10), "joints_cam": torch.zeros(3, 24, 3),
             "joints_2d": torch.zeros(3, 24, 2)}
    terms = loss_terms(out, batch, lambda b, r: r[..., 0] + 0 * b[:, :1, None], model.cfg.focal_px, model.cfg.crop_hw)
    # The root the other terms see is the true bin's centre times the residual: no root error,
    # whatever bin the logits favour.
    assert float(terms["global_orient"]) < 1e-10
    want = torch.nn.functional.cross_entropy(out["root_logits"], torch.tensor([1, 3, 0]))
    torch.testing.assert_close(terms["root_bin"], want)
    terms["root_bin"].backward()
    assert model.head.decroot.weight.grad.abs().sum() > 0


@pytest.fixture(scope="module")
def binned_run(tmp_path_factory):
    return train_micro(tmp_path_factory.mktemp("root_bins"), {**MICRO_MODEL, "root_bins": BINS}, phase2_epochs=2,
                       lr=3e-3, loss={"root_bin": 1.0})


def test_training_fits_the_centres_and_learns_the_bin(binned_run):
    ckpt = torch.load(binned_run["ckpt"], weights_only=True)
    centres = ckpt["state_dict"]["root_centres"].numpy()
    assert np.allclose(centres @ centres.transpose(0, 2, 1), np.eye(3), atol=1e-5)
    assert not np.allclose(centres, np.eye(3))  # fitted, not the placeholder
    first, last = (m["train_root_bin"] for m in (ckpt["metrics"][0], ckpt["metrics"][-1]))
    assert last < first


def test_exported_graph_picks_the_same_bin_as_torch(binned_run, tmp_path):
    got, want = onnx_and_torch(binned_run, "rgb+lidar", tmp_path / "onnx", count=6, seed=11)
    np.testing.assert_allclose(got["pred_rotmat"], want["pred_rotmat"], atol=1e-4, rtol=0)
