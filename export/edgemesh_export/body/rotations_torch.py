"""Differentiable torch twins of ``edgemesh.body.rotations`` for training and export.

Only elementwise ops, reshapes and reductions are used (the cross product is spelled out)
so that the functions trace into ONNX graphs. Batched over leading axes.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from edgemesh.body.rotations import NORMALIZE_EPS, SMALL_ANGLE_RAD


def _cross(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Cross product of ``(..., 3)`` vectors."""
    ax, ay, az = a.unbind(-1)
    bx, by, bz = b.unbind(-1)
    return torch.stack([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx], dim=-1)


def rot6d_to_matrix(rot6d: torch.Tensor) -> torch.Tensor:
    """HMR 2.0 ``rot6d_to_rotmat`` batched: ``(..., 6)`` -> ``(..., 3, 3)``.

    ``rot6d[..., 0:3]`` is the first column a1, ``rot6d[..., 3:6]`` the second a2 (HMR 2.0's
    reshape(-1, 2, 3).permute(0, 2, 1)); Gram-Schmidt gives the columns b1, b2, b1 x b2.
    """
    if rot6d.shape[-1] != 6:
        raise ValueError(f"rot6d: expected (..., 6), got {tuple(rot6d.shape)}")
    a1, a2 = rot6d[..., 0:3], rot6d[..., 3:6]
    b1 = F.normalize(a1, dim=-1, eps=NORMALIZE_EPS)
    b2 = F.normalize(a2 - (b1 * a2).sum(-1, keepdim=True) * b1, dim=-1, eps=NORMALIZE_EPS)
    return torch.stack([b1, b2, _cross(b1, b2)], dim=-1)


def matrix_to_rot6d(matrix: torch.Tensor) -> torch.Tensor:
    """Inverse of :func:`rot6d_to_matrix`: ``(..., 3, 3)`` -> ``(..., 6)`` = [col 0, col 1]."""
    if matrix.shape[-2:] != (3, 3):
        raise ValueError(f"matrix: expected (..., 3, 3), got {tuple(matrix.shape)}")
    return matrix[..., :, :2].transpose(-1, -2).reshape(*matrix.shape[:-2], 6)


def skew(v: torch.Tensor) -> torch.Tensor:
    """Cross-product matrices ``(..., 3)`` -> ``(..., 3, 3)``."""
    x, y, z = v.unbind(-1)
    o = torch.zeros_like(x)
    return torch.stack(
        [torch.stack([o, -z, y], -1), torch.stack([z, o, -x], -1), torch.stack([-y, x, o], -1)], dim=-2
    )


def axis_angle_to_matrix(axis_angle: torch.Tensor) -> torch.Tensor:
    """Rodrigues ``(..., 3)`` -> ``(..., 3, 3)``, with finite gradients at angle 0."""
    if axis_angle.shape[-1] != 3:
        raise ValueError(f"axis_angle: expected (..., 3), got {tuple(axis_angle.shape)}")
    theta2 = (axis_angle * axis_angle).sum(-1)[..., None, None]
    small = theta2 < SMALL_ANGLE_RAD**2
    theta = torch.sqrt(torch.where(small, torch.ones_like(theta2), theta2))
    sin_over = torch.where(small, 1.0 - theta2 / 6.0 + theta2 * theta2 / 120.0, torch.sin(theta) / theta)
    cos_over = torch.where(
        small, 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0, (1.0 - torch.cos(theta)) / (theta * theta)
    )
    k = skew(axis_angle)
    eye = torch.eye(3, dtype=axis_angle.dtype, device=axis_angle.device)
    return eye + sin_over * k + cos_over * (k @ k)
