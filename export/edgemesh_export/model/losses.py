"""HMR 2.0's losses (4D-Humans ``hmr2/models/losses.py``) on the model's output dict.

Every term is summed over joints / elements per sample and averaged over the batch; HMR 2.0
sums over the batch too, which only scales all terms alike (see ``LossWeights``).
"""

from __future__ import annotations

from collections.abc import Callable

import torch

from .camera import cam_to_translation, project_to_crop
from .discriminator import Discriminator

PELVIS = 0
# joints_fn(betas (B, 10), rotmat (B, 24, 3, 3)) -> joints (B, 24, 3) in the body frame (no translation)
JointsFn = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]
TERMS = ("keypoints_3d", "keypoints_2d", "global_orient", "body_pose", "betas", "adversarial",
         "aux_keypoints_3d", "aux_keypoints_2d")


def rotmat_mse(pred: torch.Tensor, gt: torch.Tensor) -> torch.Tensor:
    """(B, J, 3, 3) pair -> squared error summed per sample, batch mean ()."""
    return ((pred - gt) ** 2).flatten(1).sum(dim=1).mean()


def keypoints_3d_l1(pred: torch.Tensor, gt: torch.Tensor) -> torch.Tensor:
    """Pelvis-centred L1: (B, J, 3) pair -> ()."""
    pred = pred - pred[:, PELVIS:PELVIS + 1]
    gt = gt - gt[:, PELVIS:PELVIS + 1]
    return (pred - gt).abs().flatten(1).sum(dim=1).mean()


def keypoints_2d_l1(pred: torch.Tensor, gt: torch.Tensor) -> torch.Tensor:
    """L1 in crop-normalised coordinates ([-0.5, 0.5]): (B, J, 2) pair -> ()."""
    return (pred - gt).abs().flatten(1).sum(dim=1).mean()


def generator_adversarial(disc: Discriminator, rotmat: torch.Tensor, betas: torch.Tensor) -> torch.Tensor:
    """LSGAN generator term: sum_k (D_k(theta, beta) - 1)^2 (thesis eq. 4.5), batch mean."""
    return ((disc(rotmat[:, 1:], betas) - 1.0) ** 2).sum(dim=1).mean()


def discriminator_loss(disc: Discriminator, fake_rotmat: torch.Tensor, fake_betas: torch.Tensor,
                       real_rotmat: torch.Tensor, real_betas: torch.Tensor) -> torch.Tensor:
    """LSGAN discriminator loss: predictions (detached) towards 0, ground truth towards 1.

    Fake and real go through the discriminator as one batch: one forward per backward, as
    DistributedDataParallel requires.
    """
    b = fake_rotmat.shape[0]
    rot = torch.cat([fake_rotmat[:, 1:].detach(), real_rotmat[:, 1:]])
    scores = disc(rot, torch.cat([fake_betas.detach(), real_betas]))
    fake, real = scores[:b], scores[b:]
    return (fake ** 2).sum(dim=1).mean() + ((real - 1.0) ** 2).sum(dim=1).mean()


def predicted_joints(output: dict[str, torch.Tensor], joints_fn: JointsFn, focal_px: float,
                     crop_hw: tuple[int, int]) -> tuple[torch.Tensor, torch.Tensor]:
    """Body-frame joints (B, 24, 3) of the prediction and their crop projection (B, 24, 2)."""
    joints = joints_fn(output["pred_betas"], output["pred_rotmat"])
    t = cam_to_translation(output["pred_cam"], focal_px, crop_hw[0])
    return joints, project_to_crop(joints, t, focal_px, crop_hw)


def loss_terms(output: dict[str, torch.Tensor], batch: dict[str, torch.Tensor], joints_fn: JointsFn,
               focal_px: float, crop_hw: tuple[int, int],
               disc: Discriminator | None = None) -> dict[str, torch.Tensor]:
    """Unweighted terms named as in ``TERMS``; ``adversarial`` only when ``disc`` is given, the
    ``aux_*`` terms only when the model has the auxiliary joint read-out.

    batch: ``rotmat (B, 24, 3, 3)``, ``betas (B, 10)``, ``joints_cam (B, 24, 3)``,
    ``joints_2d (B, 24, 2)`` (crop-normalised).
    """
    joints, joints_2d = predicted_joints(output, joints_fn, focal_px, crop_hw)
    rot, gt_rot = output["pred_rotmat"], batch["rotmat"]
    terms = {
        "keypoints_3d": keypoints_3d_l1(joints, batch["joints_cam"]),
        "keypoints_2d": keypoints_2d_l1(joints_2d, batch["joints_2d"]),
        "global_orient": rotmat_mse(rot[:, :1], gt_rot[:, :1]),
        "body_pose": rotmat_mse(rot[:, 1:], gt_rot[:, 1:]),
        "betas": ((output["pred_betas"] - batch["betas"]) ** 2).sum(dim=1).mean(),
    }
    if "aux_joints_3d" in output:
        terms["aux_keypoints_3d"] = keypoints_3d_l1(output["aux_joints_3d"], batch["joints_cam"])
        terms["aux_keypoints_2d"] = keypoints_2d_l1(output["aux_joints_2d"], batch["joints_2d"])
    if disc is not None:
        terms["adversarial"] = generator_adversarial(disc, rot, output["pred_betas"])
    return terms


def weighted_total(terms: dict[str, torch.Tensor], weights) -> torch.Tensor:
    """sum_k weight_k * term_k * weights.scale (``weights``: a LossWeights)."""
    total = sum(getattr(weights, k) * v for k, v in terms.items())
    return weights.scale * total
