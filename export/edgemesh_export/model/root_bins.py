"""The root rotation as a class over fixed rotation bins plus a residual.

A body's heading in the camera is spread evenly over the full turn, and seen from the side a
body faces one of two ways. A regressed 6D rotation hedges between such cases: its columns
average towards zero and Gram-Schmidt turns them into an arbitrary rotation (TRAINING.md,
sessions 3 and 8: the root stayed ~100 deg off, as far as the mean rotation). 3D detectors
classify yaw over bins and regress a residual instead; this does the same for the whole root:
``root = centre[k] @ residual``, with ``k`` a class over ``K`` rotations clustered from the
training set's roots, trained by cross-entropy to the bin nearest the truth. In session 9 this
taught the tilt (upright against lying) but not the heading (TRAINING.md, session 9).
"""

from __future__ import annotations

import numpy as np
import torch

# Bodies whose up axis is within this of the camera's up count as upright for heading figures.
UPRIGHT_MAX_TILT_DEG = 30.0


def project_to_rotation(m: np.ndarray) -> np.ndarray:
    """Nearest rotations (Frobenius) to (..., 3, 3) matrices, by SVD with det +1."""
    u, _, vt = np.linalg.svd(m)
    d = np.sign(np.linalg.det(u @ vt))
    u[..., :, -1] *= d[..., None]
    return u @ vt


def fit_root_centres(rotmats: np.ndarray, k: int, seed: int = 0, iterations: int = 30) -> np.ndarray:
    """K-means under the chordal distance: (N, 3, 3) rotations -> (k, 3, 3) float32 centres.

    k-means++ start (seeded: each next centre drawn with probability proportional to its squared
    chordal distance from the nearest chosen one, so dense regions such as upright bodies get
    more bins than a farthest-point start gives them), then alternate nearest-centre assignment
    (largest trace of C^T R) and the chordal mean (SVD projection of the sum).
    """
    r = np.asarray(rotmats, np.float64).reshape(-1, 3, 3)
    if len(r) < k:
        raise ValueError(f"root bins: expected at least {k} rotations to cluster, got {len(r)}")
    flat = r.reshape(len(r), 9)
    rng = np.random.default_rng(seed)
    chosen = [int(rng.integers(len(r)))]
    best = flat @ flat[chosen[0]]  # trace(C^T R) to the nearest chosen centre
    for _ in range(k - 1):
        d2 = np.clip(6.0 - 2.0 * best, 0.0, None)  # squared chordal distance ||C - R||_F^2
        chosen.append(int(rng.choice(len(r), p=d2 / d2.sum())))
        best = np.maximum(best, flat @ flat[chosen[-1]])
    centres = r[chosen]
    for _ in range(iterations):
        label = np.argmax(flat @ centres.reshape(k, 9).T, axis=1)
        for j in range(k):
            members = r[label == j]
            if len(members):
                centres[j] = project_to_rotation(members.sum(axis=0))
    return centres.astype(np.float32)


def nearest_bin(centres: torch.Tensor, rotmat: torch.Tensor) -> torch.Tensor:
    """(K, 3, 3) centres, (B, 3, 3) rotations -> (B,) index of the nearest centre."""
    return torch.einsum("kij,bij->bk", centres, rotmat).argmax(dim=1)


def compose_root(centres: torch.Tensor, index: torch.Tensor, residual: torch.Tensor) -> torch.Tensor:
    """centre[index] @ residual: (K, 3, 3), (B,) long, (B, 3, 3) -> (B, 3, 3)."""
    return centres[index] @ residual


def upright(rotmat: np.ndarray, max_tilt_deg: float = UPRIGHT_MAX_TILT_DEG) -> np.ndarray:
    """(N, 3, 3) roots -> (N,) bool: the body's up axis (body +Y) within ``max_tilt_deg`` of the
    camera's up (OpenCV camera: -y)."""
    return np.degrees(np.arccos(np.clip(-np.asarray(rotmat)[:, 1, 1], -1.0, 1.0))) < max_tilt_deg


def heading_deg(rotmat: np.ndarray) -> np.ndarray:
    """Heading of the body's forward axis (body +Z) about the camera's vertical: (N, 3, 3) -> (N,)
    degrees in (-180, 180], 180 facing the camera (OpenCV camera, body Y up)."""
    fwd = np.asarray(rotmat)[:, :, 2]
    return np.degrees(np.arctan2(fwd[:, 0], fwd[:, 2]))
