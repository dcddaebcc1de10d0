"""MPJPE and PA-MPJPE (mm) with 24-joint and 14-joint (LSP-like) variants.

Conventions (REFERENCE.md): MPJPE is the mean joint distance after subtracting the pelvis
from prediction and truth; PA-MPJPE first aligns the prediction to the truth by a similarity
transform (rotation with det +1, scale, translation), computed as 4D-Humans'
``compute_similarity_transform``. Inputs are metres, outputs millimetres, per sample.
"""

from __future__ import annotations

import numpy as np

PELVIS = 0
# SMPL joints that stand in for the 14 LSP joints image HMR papers score: r/l ankle, knee,
# hip, wrist, elbow, shoulder, then neck and head. SMPL has no LSP "head top"; its head joint
# (15) stands in.
LSP14_FROM_SMPL = (8, 5, 2, 1, 4, 7, 21, 19, 17, 16, 18, 20, 12, 15)
JOINT_SETS: dict[str, tuple[int, ...]] = {"24": tuple(range(24)), "14": LSP14_FROM_SMPL}


def _check_pair(pred: np.ndarray, gt: np.ndarray) -> None:
    if pred.shape != gt.shape or pred.ndim != 3 or pred.shape[-1] != 3:
        raise ValueError(f"joints: expected pred and gt both (B, J, 3), got {pred.shape} and {gt.shape}")


def similarity_transform(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Align src (B, N, 3) to dst (B, N, 3) by s R src + t minimising squared error -> (B, N, 3).

    Orthogonal Procrustes with scale (Umeyama): K = X1 X2^T of the centred points,
    R = V Z U^T from the SVD K = U S V^T with Z fixing det(R) = +1, s = trace(R K) / |X1|^2.
    """
    _check_pair(src, dst)
    s1, s2 = src.astype(np.float64), dst.astype(np.float64)
    mu1, mu2 = s1.mean(axis=1, keepdims=True), s2.mean(axis=1, keepdims=True)
    x1, x2 = s1 - mu1, s2 - mu2
    var1 = np.sum(x1 ** 2, axis=(1, 2))  # (B,)
    # b: batch, n: point, i/j: coordinate
    k = np.einsum("bni,bnj->bij", x1, x2)  # (B, 3, 3) = X1 X2^T with points as columns
    u, _, vt = np.linalg.svd(k)
    v = np.swapaxes(vt, 1, 2)
    z = np.tile(np.eye(3), (len(k), 1, 1))
    z[:, 2, 2] = np.sign(np.linalg.det(v @ np.swapaxes(u, 1, 2)))
    r = v @ z @ np.swapaxes(u, 1, 2)  # (B, 3, 3)
    scale = np.einsum("bii->b", r @ k) / np.maximum(var1, 1e-12)  # trace(R K) / |X1|^2
    aligned = scale[:, None, None] * np.einsum("bij,bnj->bni", r, x1) + mu2
    return aligned.astype(src.dtype if src.dtype == np.float32 else np.float64)


def mpjpe_mm(pred: np.ndarray, gt: np.ndarray, joints: tuple[int, ...] = JOINT_SETS["24"]) -> np.ndarray:
    """Per-sample MPJPE (B,) in mm after pelvis-centring both (B, 24, 3) in metres."""
    _check_pair(pred, gt)
    p = pred - pred[:, PELVIS:PELVIS + 1]
    g = gt - gt[:, PELVIS:PELVIS + 1]
    idx = list(joints)
    return 1000.0 * np.linalg.norm(p[:, idx] - g[:, idx], axis=-1).mean(axis=-1)


def pa_mpjpe_mm(pred: np.ndarray, gt: np.ndarray, joints: tuple[int, ...] = JOINT_SETS["24"]) -> np.ndarray:
    """Per-sample PA-MPJPE (B,) in mm: Procrustes-align the chosen joints, then mean distance."""
    _check_pair(pred, gt)
    idx = list(joints)
    aligned = similarity_transform(pred[:, idx], gt[:, idx])
    return 1000.0 * np.linalg.norm(aligned - gt[:, idx], axis=-1).mean(axis=-1)


def joint_errors_mm(pred: np.ndarray, gt: np.ndarray) -> dict[str, np.ndarray]:
    """All per-sample metrics: ``mpjpe_24``, ``pa_mpjpe_24``, ``mpjpe_14``, ``pa_mpjpe_14``."""
    out = {}
    for name, joints in JOINT_SETS.items():
        out[f"mpjpe_{name}"] = mpjpe_mm(pred, gt, joints)
        out[f"pa_mpjpe_{name}"] = pa_mpjpe_mm(pred, gt, joints)
    return out
