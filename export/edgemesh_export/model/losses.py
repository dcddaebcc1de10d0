"""HMR 2.0's losses (4D-Humans ``hmr2/models/losses.py``) on the model's output dict.

Every term is summed over joints / elements per sample and averaged over the batch; HMR 2.0
sums over the batch too, which only scales all terms alike (see ``LossWeights``).
"""

from __future__ import annotations

from collections.abc import Callable

import torch

from .camera import cam_to_translation, project_to_crop
from .discriminator import Discriminator
from .heading import heading_mse
from .root_bins import compose_root, nearest_bin

PELVIS = 0
# joints_fn(betas (B, 10), rotmat (B, 24, 3, 3)) -> joints (B, 24, 3) in the body frame (no translation)
JointsFn = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]
TERMS = ("keypoints_3d", "keypoints_2d", "global_orient", "body_pose", "betas", "adversarial",
         "aux_keypoints_3d", "aux_keypoints_2d", "local_keypoints_3d", "aux_token_joints",
         "root_bin", "root_risk", "aux_heading")
# Width (in patch cells) of the Gaussian that spreads a 2D joint over the token grid.
TOKEN_TARGET_SIGMA_CELLS = 0.75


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


def token_grid(crop_hw: tuple[int, int], tokens: int) -> tuple[int, int]:
    """Rows, cols of a square-patch grid with ``tokens`` cells over a crop of ``crop_hw``."""
    h, w = crop_hw
    patch = (h * w / tokens) ** 0.5
    rows, cols = round(h / patch), round(w / patch)
    if rows * cols != tokens:
        raise ValueError(f"token grid: expected {tokens} square patches over {crop_hw}, got {rows} x {cols}")
    return rows, cols


def token_joint_targets(joints_2d: torch.Tensor, grid_hw: tuple[int, int]) -> tuple[torch.Tensor, torch.Tensor]:
    """Crop 2D joints (B, J, 2) -> soft targets over the tokens (B, N, J) and a visibility mask
    (B, J): a Gaussian of ``TOKEN_TARGET_SIGMA_CELLS`` around each joint, over the cell centres
    in the patch embedding's row-major order; joints outside the crop are masked out."""
    rows, cols = grid_hw
    dev, dt = joints_2d.device, joints_2d.dtype
    cy = torch.arange(rows, device=dev, dtype=dt) + 0.5
    cx = torch.arange(cols, device=dev, dtype=dt) + 0.5
    centres = torch.stack(torch.meshgrid(cx, cy, indexing="xy"), dim=-1).reshape(-1, 2)  # (N, 2) x, y
    cells = (joints_2d + 0.5) * torch.tensor([cols, rows], device=dev, dtype=dt)  # (B, J, 2) in cells
    d2 = ((centres[None, :, None, :] - cells[:, None, :, :]) ** 2).sum(dim=-1)  # (B, N, J)
    target = torch.softmax(-d2 / (2.0 * TOKEN_TARGET_SIGMA_CELLS ** 2), dim=1)
    visible = (joints_2d.abs() < 0.5).all(dim=-1)
    return target, visible


def token_joint_kl(logits: torch.Tensor, joints_2d: torch.Tensor, crop_hw: tuple[int, int]) -> torch.Tensor:
    """KL divergence from the soft targets to the softmax over tokens of per-token joint logits
    (B, N, J) (cross-entropy less the targets' entropy, so 0 at the optimum), summed over the
    visible joints per sample, batch mean ()."""
    target, visible = token_joint_targets(joints_2d, token_grid(crop_hw, logits.shape[1]))
    kl = (target * (torch.log(target.clamp(min=1e-12)) - torch.log_softmax(logits, dim=1))).sum(dim=1)  # (B, J)
    return torch.where(visible, kl, torch.zeros_like(kl)).sum(dim=1).mean()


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
                     crop_hw: tuple[int, int], rotmat: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """Body-frame joints (B, 24, 3) of the prediction (or of ``rotmat`` with its betas) and their
    crop projection (B, 24, 2)."""
    joints = joints_fn(output["pred_betas"], output["pred_rotmat"] if rotmat is None else rotmat)
    t = cam_to_translation(output["pred_cam"], focal_px, crop_hw[0])
    return joints, project_to_crop(joints, t, focal_px, crop_hw)


def loss_terms(output: dict[str, torch.Tensor], batch: dict[str, torch.Tensor], joints_fn: JointsFn,
               focal_px: float, crop_hw: tuple[int, int],
               disc: Discriminator | None = None) -> dict[str, torch.Tensor]:
    """Unweighted terms named as in ``TERMS``; ``adversarial`` only when ``disc`` is given, the
    ``aux_*`` terms only when the model has the auxiliary read-outs.

    batch: ``rotmat (B, 24, 3, 3)``, ``betas (B, 10)``, ``joints_cam (B, 24, 3)``,
    ``joints_2d (B, 24, 2)`` (crop-normalised). With root bins (``root_logits`` in the output) the
    terms see the root of the true bin and ``root_bin`` is the bin's cross-entropy; with the min-risk
    read-out's cost (``root_cost``) also ``root_risk``, the expected mean joint distance (m) between
    the true bin and a bin drawn from the predicted probabilities.
    """
    rot, gt_rot = output["pred_rotmat"], batch["rotmat"]
    bins = {}
    if "root_logits" in output:
        # Root bins: the bin nearest the truth, its residual, for every other term (teacher forcing);
        # the bin itself is learnt by cross-entropy.
        centres = output["root_centres"]
        true_bin = nearest_bin(centres, gt_rot[:, 0])
        root = compose_root(centres, true_bin, output["root_residual"])
        rot = torch.cat([root[:, None], rot[:, 1:]], dim=1)
        bins["root_bin"] = torch.nn.functional.cross_entropy(output["root_logits"], true_bin)
        if "root_cost" in output:  # the min-risk read-out's cost: expected joint distance of the bin (m)
            p = torch.softmax(output["root_logits"], dim=1)
            bins["root_risk"] = (p * output["root_cost"][:, true_bin].T).sum(dim=1).mean()
    joints, joints_2d = predicted_joints(output, joints_fn, focal_px, crop_hw, rot)
    terms = bins | {
        "keypoints_3d": keypoints_3d_l1(joints, batch["joints_cam"]),
        "keypoints_2d": keypoints_2d_l1(joints_2d, batch["joints_2d"]),
        "global_orient": rotmat_mse(rot[:, :1], gt_rot[:, :1]),
        "body_pose": rotmat_mse(rot[:, 1:], gt_rot[:, 1:]),
        "betas": ((output["pred_betas"] - batch["betas"]) ** 2).sum(dim=1).mean(),
    }
    # The articulation alone: the predicted body pose under the true root rotation, so a wrong
    # heading (the largest error here) cannot hide what the limbs do.
    local_rot = torch.cat([gt_rot[:, :1], rot[:, 1:]], dim=1)
    terms["local_keypoints_3d"] = keypoints_3d_l1(joints_fn(output["pred_betas"], local_rot), batch["joints_cam"])
    if "aux_token_logits" in output:
        terms["aux_token_joints"] = token_joint_kl(output["aux_token_logits"], batch["joints_2d"], crop_hw)
    if "aux_joints_3d" in output:
        terms["aux_keypoints_3d"] = keypoints_3d_l1(output["aux_joints_3d"], batch["joints_cam"])
        terms["aux_keypoints_2d"] = keypoints_2d_l1(output["aux_joints_2d"], batch["joints_2d"])
    if "aux_heading" in output:
        terms["aux_heading"] = heading_mse(output["aux_heading"], gt_rot[:, 0])
    if disc is not None:
        terms["adversarial"] = generator_adversarial(disc, rot, output["pred_betas"])
    return terms


def weighted_total(terms: dict[str, torch.Tensor], weights) -> torch.Tensor:
    """sum_k weight_k * term_k * weights.scale (``weights``: a LossWeights)."""
    total = sum(getattr(weights, k) * v for k, v in terms.items())
    return weights.scale * total
