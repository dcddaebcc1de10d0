"""Losses, camera conventions and the discriminator: each loss term falls on a tiny overfit."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.body.synthetic import synthetic_body_model
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.body.rotations_torch import axis_angle_to_matrix as aa_torch
from edgemesh_export.model.camera import cam_to_translation, project_to_crop, translation_in_camera
from edgemesh_export.model.discriminator import Discriminator
from edgemesh_export.model.losses import (discriminator_loss, generator_adversarial, loss_terms, token_grid,
                                         token_joint_kl, token_joint_targets, weighted_total)
from edgemesh_export.model.network import build_model
from edgemesh_export.model.sizes import model_config
from edgemesh_export.train.config import LossWeights

from model_shards import CROP_HW, MICRO_MODEL, make_samples

torch.set_num_threads(2)


@pytest.fixture(scope="module")
def body():
    return synthetic_body_model(num_vertices=700)


def _batch(body, n: int) -> dict[str, torch.Tensor]:
    s = make_samples(body, n, seed=3)
    return {"rotmat": torch.from_numpy(axis_angle_to_matrix(s["pose_aa"])), "betas": torch.from_numpy(s["betas"]),
            "joints_cam": torch.from_numpy(s["joints_cam"]), "joints_2d": torch.from_numpy(s["joints_2d_crop"]),
            "transl_cam": torch.from_numpy(s["transl_cam"]), "crop_K": torch.from_numpy(s["crop_K"])}


def test_projection_matches_the_shard_convention(body):
    """With the crop's own focal length, projecting the true joints gives joints_2d_crop."""
    b = _batch(body, 4)
    f = float(b["crop_K"][0, 0, 0])
    tbm = TorchBodyModel(body)
    joints = tbm(b["betas"], b["rotmat"]).joints
    uv = project_to_crop(joints, b["transl_cam"], f, CROP_HW)
    assert torch.allclose(uv, b["joints_2d"], atol=1e-4)


def test_camera_round_trip():
    cam = torch.tensor([[0.8, 0.1, -0.05], [1.2, 0.0, 0.2]])
    t = cam_to_translation(cam, 2500.0, 128)
    assert torch.allclose(t[:, 2], 2 * 2500.0 / (128 * cam[:, 0]))
    K = torch.tensor([[[2500.0, 0, 48], [0, 2500.0, 64], [0, 0, 1]]]).expand(2, 3, 3)
    # A crop camera equal to the normalised one leaves the translation as it is.
    assert torch.allclose(translation_in_camera(cam, K, 2500.0, (128, 96)), t)
    # Half the focal length: same apparent size at half the depth.
    assert torch.allclose(translation_in_camera(cam, K / torch.tensor([2.0, 2.0, 1.0])[:, None], 2500.0, (128, 96))[:, 2],
                          t[:, 2] / 2, rtol=1e-5)


def _overfit(body, steps: int, objective, upright_roots: bool = False,
             **model_overrides) -> tuple[dict[str, float], dict[str, float]]:
    """Train a micro model on 6 fixed samples; returns the terms before and after.
    ``upright_roots``: the samples' roots are upright bodies turned to six headings."""
    torch.manual_seed(0)
    model = build_model(model_config(**{**MICRO_MODEL, **model_overrides}))
    tbm = TorchBodyModel(body)
    batch = _batch(body, 6)
    if upright_roots:
        turns = torch.tensor([[0.0, t, 0.0] for t in np.radians([0, 60, 120, 180, 240, 300])], dtype=torch.float32)
        batch["rotmat"][:, 0] = aa_torch(turns) @ aa_torch(torch.tensor([[np.pi, 0.0, 0.0]]))
    g = torch.Generator().manual_seed(0)
    x = {k: torch.randn(6, c, *CROP_HW, generator=g) for k, c in (("rgb", 3), ("lidar", 2), ("ir", 1))}
    presence = torch.tensor([[True, True, True], [True, False, False], [False, True, False]] * 2)
    opt = torch.optim.AdamW(model.parameters(), lr=2e-3)

    def terms():
        out = model(**x, presence=presence)
        return loss_terms(out, batch, lambda be, r: tbm(be, r).joints, model.cfg.focal_px, model.cfg.crop_hw)

    with torch.no_grad():
        first = {k: float(v) for k, v in terms().items()}
    for _ in range(steps):
        loss = objective(terms())
        opt.zero_grad()
        loss.backward()
        opt.step()
    with torch.no_grad():
        last = {k: float(v) for k, v in terms().items()}
    return first, last


@pytest.mark.parametrize("term", ["keypoints_3d", "keypoints_2d", "global_orient", "body_pose", "betas"])
def test_each_loss_term_falls_on_a_tiny_overfit(body, term):
    first, last = _overfit(body, 30, lambda t: t[term])
    assert set(first) == {"keypoints_3d", "keypoints_2d", "global_orient", "body_pose", "betas", "local_keypoints_3d"}
    assert last[term] < 0.7 * first[term], f"{term}: {first[term]:.4f} -> {last[term]:.4f}"


@pytest.mark.parametrize("term", ["aux_keypoints_3d", "aux_keypoints_2d"])
def test_auxiliary_joint_terms_fall(body, term):
    first, last = _overfit(body, 30, lambda t: t[term], aux_joints=True)
    assert {"aux_keypoints_3d", "aux_keypoints_2d"} <= set(first)
    assert last[term] < 0.7 * first[term], f"{term}: {first[term]:.4f} -> {last[term]:.4f}"


def test_local_keypoints_see_the_articulation_and_not_the_heading(body):
    """With the true body pose and betas but a root turned 180 deg, keypoints_3d is large and
    local_keypoints_3d is zero; bending one elbow moves local_keypoints_3d."""
    b = _batch(body, 4)
    tbm = TorchBodyModel(body)
    turn = aa_torch(torch.tensor([[0.0, np.pi, 0.0]]))
    rot = b["rotmat"].clone()
    rot[:, 0] = turn @ rot[:, 0]
    out = {"pred_rotmat": rot, "pred_betas": b["betas"], "pred_cam": torch.tensor([[0.9, 0.0, 0.0]]).expand(4, 3)}
    joints_fn = lambda be, r: tbm(be, r).joints  # noqa: E731
    terms = loss_terms(out, b, joints_fn, 2500.0, CROP_HW)
    assert terms["keypoints_3d"] > 1.0 and terms["local_keypoints_3d"] < 1e-4
    bent = rot.clone()
    bent[:, 18] = aa_torch(torch.tensor([[0.0, 0.0, 1.0]])) @ bent[:, 18]  # left elbow, 57 deg
    assert loss_terms({**out, "pred_rotmat": bent}, b, joints_fn, 2500.0, CROP_HW)["local_keypoints_3d"] > 0.05


def test_local_keypoints_term_falls(body):
    first, last = _overfit(body, 30, lambda t: t["local_keypoints_3d"])
    assert last["local_keypoints_3d"] < 0.7 * first["local_keypoints_3d"]


def test_token_targets_follow_the_patch_order():
    """A joint at a cell's centre peaks on that cell in row-major order; one outside is masked."""
    rows, cols = token_grid((128, 96), 48)
    assert (rows, cols) == (8, 6)
    # Cell (row 2, col 4) has its centre at x = 4.5 / 6 - 0.5, y = 2.5 / 8 - 0.5.
    joints = torch.tensor([[[4.5 / 6 - 0.5, 2.5 / 8 - 0.5], [0.1, 0.6], [-0.49, 0.49]]])
    target, visible = token_joint_targets(joints, (rows, cols))
    assert target.shape == (1, 48, 3)
    assert torch.allclose(target.sum(dim=1), torch.ones(1, 3))
    assert int(target[0, :, 0].argmax()) == 2 * 6 + 4
    assert int(target[0, :, 2].argmax()) == 7 * 6 + 0
    assert visible.tolist() == [[True, False, True]]
    # The divergence is 0 for logits that match the target, and ignores the masked joint.
    matched = torch.log(target)
    assert float(token_joint_kl(matched, joints, (128, 96))) == pytest.approx(0.0, abs=1e-5)
    assert token_joint_kl(torch.zeros(1, 48, 3), joints, (128, 96)) > 1.0
    assert torch.equal(token_joint_kl(matched, joints, (128, 96)),
                       token_joint_kl(torch.cat([matched[..., :1], torch.randn(1, 48, 1), matched[..., 2:]], -1),
                                      joints, (128, 96)))
    with pytest.raises(ValueError, match="token grid"):
        token_grid((128, 96), 50)


def test_token_joint_term_falls(body):
    first, last = _overfit(body, 30, lambda t: t["aux_token_joints"], aux_token_joints=True)
    assert last["aux_token_joints"] < 0.7 * first["aux_token_joints"]


def test_weighted_total_falls_with_hmr2_weights(body):
    weights = LossWeights()
    first, last = _overfit(body, 30, lambda t: weighted_total(t, weights))
    total = lambda d: sum(getattr(weights, k) * v for k, v in d.items())  # noqa: E731
    assert total(last) < 0.7 * total(first)
    assert last["keypoints_3d"] < 0.7 * first["keypoints_3d"]  # the dominant term under HMR 2.0's ratios


def test_adversarial_terms_fall(body):
    torch.manual_seed(0)
    disc = Discriminator(full_pose_hidden=64)
    real = _batch(body, 8)
    fake_rot = torch.from_numpy(axis_angle_to_matrix(np.random.default_rng(0).normal(0, 1.5, (8, 24, 3)).astype(np.float32)))
    fake_betas = 3 * torch.randn(8, 10)
    d_opt = torch.optim.Adam(disc.parameters(), lr=1e-3)
    d_first = discriminator_loss(disc, fake_rot, fake_betas, real["rotmat"], real["betas"]).item()
    for _ in range(30):
        d = discriminator_loss(disc, fake_rot, fake_betas, real["rotmat"], real["betas"])
        d_opt.zero_grad()
        d.backward()
        d_opt.step()
    assert discriminator_loss(disc, fake_rot, fake_betas, real["rotmat"], real["betas"]).item() < 0.5 * d_first
    # With the discriminator fixed, the generator term falls when the prediction moves.
    disc.requires_grad_(False)
    pose = torch.zeros(8, 24, 3, requires_grad=True)
    betas = fake_betas.clone().requires_grad_(True)
    g_opt = torch.optim.Adam([pose, betas], lr=3e-2)
    g_first = generator_adversarial(disc, aa_torch(pose), betas).item()
    for _ in range(30):
        g = generator_adversarial(disc, aa_torch(pose), betas)
        g_opt.zero_grad()
        g.backward()
        g_opt.step()
    assert generator_adversarial(disc, aa_torch(pose), betas).item() < 0.8 * g_first


def test_discriminator_output_layout():
    out = Discriminator()(torch.eye(3).expand(2, 23, 3, 3), torch.zeros(2, 10))
    assert out.shape == (2, 25)


def test_heading_readout_term_falls(body):
    first, last = _overfit(body, 30, lambda t: t["aux_heading"], aux_heading=True, upright_roots=True)
    assert first["aux_heading"] > 0.1
    assert last["aux_heading"] < 0.7 * first["aux_heading"], f"{first['aux_heading']:.4f} -> {last['aux_heading']:.4f}"
