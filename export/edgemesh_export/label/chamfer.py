"""The geometric terms of Algorithm 1 on padded batches: chamfer (eq. 3.4), robust scale (eq. 3.6),
front-facing vertices. Point sets of different sizes are padded to (B, M, 3) with a mask (B, M)."""

from __future__ import annotations

import numpy as np
import torch

from edgemesh.errors import InputError


def pad_points(points: list[np.ndarray], device: torch.device | str = "cpu") -> tuple[torch.Tensor, torch.Tensor]:
    """list of (N_i, 3) -> points (B, M, 3) float32 (padding repeats a real point) and mask (B, M) bool."""
    if not points:
        raise InputError("points: expected at least one person's point set, got an empty list")
    sizes = []
    for i, p in enumerate(points):
        if p.ndim != 2 or p.shape[1] != 3 or len(p) == 0:
            raise InputError(f"points[{i}]: expected (N, 3) with N >= 1, got {p.shape}")
        sizes.append(len(p))
    m = max(sizes)
    out = np.stack([np.concatenate([p, np.repeat(p[:1], m - len(p), axis=0)]) for p in points]).astype(np.float32)
    mask = np.arange(m)[None, :] < np.asarray(sizes)[:, None]
    return torch.from_numpy(out).to(device), torch.from_numpy(mask).to(device)


def chamfer(vertices: torch.Tensor, vertex_mask: torch.Tensor, points: torch.Tensor,
            point_mask: torch.Tensor) -> torch.Tensor:
    """Eq. 3.4 per person (B,): mean over masked vertices (B, V) of the squared distance to the
    nearest point, plus the mean over masked points (B, M) of the squared distance to the nearest
    vertex (any vertex). Nearest neighbours are found without gradient, then the distances of the
    matched pairs are differentiated (the same gradient as through the min, far less memory)."""
    with torch.no_grad():
        d = torch.cdist(vertices, points)  # (B, V, M)
        to_point = d.masked_fill(~point_mask[:, None, :], float("inf")).argmin(dim=2)  # (B, V)
        to_vertex = d.argmin(dim=1)  # (B, M)
    b = torch.arange(vertices.shape[0], device=vertices.device)[:, None]
    v2p = ((vertices - points[b, to_point]) ** 2).sum(-1)  # (B, V)
    p2v = ((points - vertices[b, to_vertex]) ** 2).sum(-1)  # (B, M)
    vm, pm = vertex_mask.to(v2p.dtype), point_mask.to(p2v.dtype)
    return (v2p * vm).sum(1) / vm.sum(1).clamp(min=1) + (p2v * pm).sum(1) / pm.sum(1).clamp(min=1)


def front_facing(vertices: torch.Tensor, faces: torch.Tensor) -> torch.Tensor:
    """(B, V) bool: vertices whose area-weighted normal faces a camera at the origin. vertices (B, V, 3),
    faces (F, 3). Self-occlusion is ignored (a front-facing arm behind the torso still counts)."""
    with torch.no_grad():
        a, b, c = (vertices[:, faces[:, k]] for k in range(3))  # (B, F, 3) each
        face_normal = torch.cross(b - a, c - a, dim=-1)
        normal = torch.zeros_like(vertices)
        for k in range(3):
            normal.index_add_(1, faces[:, k], face_normal)
        return (normal * vertices).sum(-1) < 0  # normal . (v - camera) < 0


def extents(points: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Bounding boxes of masked point sets (B, M, 3): (centre (B, 3), size (B, 3))."""
    big = torch.finfo(points.dtype).max
    lo = points.masked_fill(~mask[..., None], big).amin(dim=1)
    hi = points.masked_fill(~mask[..., None], -big).amax(dim=1)
    return (lo + hi) / 2, hi - lo


def robust_scale(lidar_size: torch.Tensor, mesh_size: torch.Tensor, eps: float) -> torch.Tensor:
    """Eq. 3.6: s = median over the 3 axes of e_lidar / (e_mesh + eps). sizes (B, 3) -> (B,).
    The median ignores the depth axis, where a one-sided scan is much thinner than the mesh."""
    return (lidar_size / (mesh_size + eps)).median(dim=1).values
