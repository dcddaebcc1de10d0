"""The root rotation as bins plus a residual (ModelConfig.root_bins): clustering, the forward's
argmax or least-expected-error decision, the teacher-forced loss, fitting at train time and an
exported graph equal to torch."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from edgemesh.errors import ConfigError
from edgemesh.modality import parse_subset
from edgemesh_export.model.losses import loss_terms
from edgemesh_export.model.network import build_model
from edgemesh_export.model.root_bins import fit_root_centres, heading_deg, nearest_bin
from edgemesh_export.model.root_readout import apply_root_readout, resolve_readout, risk_matrix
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
    from edgemesh.runtime.manifest import load_manifest

    got, want = onnx_and_torch(binned_run, "rgb+lidar", tmp_path / "onnx", count=6, seed=11)
    np.testing.assert_allclose(got["pred_rotmat"], want["pred_rotmat"], atol=1e-4, rtol=0)
    # The bin posterior's parts come out too (the runtime's LiDAR-conditioned decision), and the centres
    # are in the manifest: the graph's root is the chosen centre times the residual.
    np.testing.assert_allclose(got["root_logits"], want["root_logits"], atol=1e-4, rtol=0)
    np.testing.assert_allclose(got["root_residual"], want["root_residual"], atol=1e-4, rtol=0)
    manifest = load_manifest(tmp_path / "onnx")
    assert manifest.find("mesh", parse_subset("rgb+lidar"), "fp32").outputs[-2:] == ("root_logits", "root_residual")
    centres = np.asarray(manifest.raw["model"]["root_centres"])
    ckpt = torch.load(binned_run["ckpt"], weights_only=True)
    np.testing.assert_allclose(centres, ckpt["state_dict"]["root_centres"].numpy(), atol=1e-6)
    chosen = centres[None] @ got["root_residual"][:, None]  # (B, K, 3, 3) every candidate
    gap = np.abs(chosen - got["pred_rotmat"][:, None, 0]).max(axis=(2, 3)).min(axis=1)
    assert gap.max() < 1e-4


# The root bin's decision (model/root_readout.py): the likeliest bin, or the least expected joint error.

def test_risk_matrix_is_the_mean_joint_distance_between_turned_bodies():
    centres = np.stack([np.eye(3), Rotation.from_euler("y", 180, degrees=True).as_matrix()])
    joints = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 2.0, 0.0]])  # pelvis, one joint on x, one on y
    d = risk_matrix(centres, joints)
    # Half a turn about y moves the x joint by 2 m and leaves the pelvis and the y joint: mean 2/3 m.
    np.testing.assert_allclose(d, [[0.0, 2 / 3], [2 / 3, 0.0]], atol=1e-12)
    np.testing.assert_allclose(risk_matrix(centres, joints + 5.0), d, atol=1e-12)  # about the pelvis


def _micro_with_probabilities(p: list[float]):
    """A micro root-bin model whose bin probabilities are ``p`` for every input; centres 1 and 2 lie
    10 deg apart, half a turn from centre 0, centre 3 a quarter turn from all."""
    model = _micro(len(p))
    turn = lambda deg, axis="y": Rotation.from_euler(axis, deg, degrees=True).as_matrix()
    centres = np.stack([np.eye(3), turn(180), turn(170), turn(90, "x")])
    with torch.no_grad():
        model.root_centres.copy_(torch.from_numpy(centres).float())
        model.head.decroot.weight[6:] = 0.0
        model.head.decroot.bias[6:] = torch.log(torch.tensor(p))
    return model


def test_min_risk_picks_the_bin_of_least_expected_error_not_the_likeliest():
    from edgemesh.body import load_body_model

    body = load_body_model()
    p = [0.4, 0.33, 0.26, 0.01]
    model = _micro_with_probabilities(p)
    inputs = _inputs(model)
    assert resolve_readout(model, "auto") == "min_risk"
    with torch.no_grad():
        argmax = model(*inputs)
        assert apply_root_readout(model, "min_risk", body) == "min_risk"
        risk = model(*inputs)
    centres = model.root_centres.numpy()
    turned = lambda out: out["pred_rotmat"][:, 0].numpy() @ np.linalg.inv(out["root_residual"].numpy())  # the centre
    # The likeliest bin is 0; but 1 and 2 together hold 0.59 of the mass half a turn away, so the least
    # expected error is one of them: 1 (0.4 x far + 0.26 x 10 deg beats 2's 0.4 x far + 0.33 x 10 deg).
    expected = np.array(p) @ risk_matrix(centres, body.J_template).T
    assert int(np.argmin(expected)) == 1 and expected[1] < expected[0] - 0.05
    np.testing.assert_allclose(turned(argmax), np.broadcast_to(centres[0], (3, 3, 3)), atol=1e-5)
    np.testing.assert_allclose(turned(risk), np.broadcast_to(centres[1], (3, 3, 3)), atol=1e-5)
    model.set_root_cost(None)  # back to the likeliest bin
    with torch.no_grad():
        torch.testing.assert_close(model(*inputs)["pred_rotmat"], argmax["pred_rotmat"])


def test_root_readout_names_are_checked():
    from edgemesh.body import load_body_model

    plain = build_model(model_config(**MICRO_MODEL))
    assert apply_root_readout(plain, "auto", load_body_model()) == "argmax"
    with pytest.raises(ValueError, match="min_risk: expected a model with root bins"):
        resolve_readout(plain, "min_risk")
    with pytest.raises(ValueError, match="expected one of .*'auto'.*got 'best'"):
        resolve_readout(_micro(), "best")
    with pytest.raises(ValueError, match=r"root cost: expected \(4, 4\) for root_bins 4, got \(3, 3\)"):
        _micro().set_root_cost(torch.zeros(3, 3))


def test_export_records_the_readout_and_check_reapplies_it(binned_run, tmp_path):
    from edgemesh.runtime.manifest import load_manifest
    from edgemesh_export.exporter.check import check_export_dir
    from edgemesh_export.exporter.export import export_checkpoint
    from edgemesh_export.exporter.options import ExportOptions

    for readout in ("argmax", "min_risk"):
        out = export_checkpoint(ExportOptions(checkpoint=binned_run["ckpt"], out_dir=tmp_path / readout,
                                              subsets=(parse_subset("rgb"),), body_model=binned_run["body"],
                                              root_readout=readout, measure_latency=False), command="pytest")
        assert load_manifest(out).raw["model"]["root_readout"] == readout
        report = check_export_dir(out, body_model=binned_run["body"])
        assert not report.failures, report.failures


def test_root_risk_loss_is_the_expected_joint_distance_and_spares_near_bins():
    from edgemesh.body import load_body_model

    body = load_body_model()
    risks, entropies = [], []
    for p in ([0.05, 0.05, 0.85, 0.05], [0.85, 0.05, 0.05, 0.05]):  # the mass 10 deg off, or half a turn off
        model = _micro_with_probabilities(p)
        apply_root_readout(model, "min_risk", body)
        out = model(*_inputs(model))
        gt_root = model.root_centres[[1, 1, 1]].detach()  # the truth is bin 1 for every sample
        batch = {"rotmat": out["pred_rotmat"].detach().clone(), "betas": torch.zeros(3, 10),
                 "joints_cam": torch.zeros(3, 24, 3), "joints_2d": torch.zeros(3, 24, 2)}
        batch["rotmat"][:, 0] = gt_root
        terms = loss_terms(out, batch, lambda b, r: r[..., 0] + 0 * b[:, :1, None], model.cfg.focal_px,
                           model.cfg.crop_hw)
        cost = risk_matrix(model.root_centres.numpy(), body.J_template)
        assert float(terms["root_risk"]) == pytest.approx(float(np.array(p) @ cost[:, 1]), rel=1e-5)
        risks.append(float(terms["root_risk"]))
        entropies.append(float(terms["root_bin"]))
    # The cross-entropy cannot tell a near miss from the mirror; the expected distance can.
    assert entropies[0] == pytest.approx(entropies[1], rel=1e-5)
    assert risks[0] < 0.3 * risks[1]
    without_cost = {k: v for k, v in out.items() if k != "root_cost"}  # the argmax read-out: no risk term
    assert "root_risk" not in loss_terms(without_cost, batch, lambda b, r: r[..., 0] + 0 * b[:, :1, None],
                                         model.cfg.focal_px, model.cfg.crop_hw)
