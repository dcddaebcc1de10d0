"""The root as rotation bins (numpy, shared by training and runtime): the graphs' bin outputs, the
expected-error cost between bins, and the bin decision given a direction the body's long axis must take.

A root-bin model reads the root as one of K centre rotations times a residual (``ModelConfig.root_bins``).
Its graphs give ``root_logits`` (B, K) and ``root_residual`` (B, 3, 3) beside ``pred_rotmat``, whose root
is the bin of least expected error (``root_readout: min_risk``). Where the runtime knows a lying body's
long axis up to its sign (its LiDAR returns, ``edgemesh.runtime.stages.lidar_root``), the same decision
is taken under the posterior multiplied by how well each bin's long axis fits that direction.
"""

from __future__ import annotations

import numpy as np

ROOT_OUTPUT_KEYS = ("root_logits", "root_residual")
LONG_AXIS = 1  # the body's +Y, pelvis to head


def risk_matrix(centres: np.ndarray, joints: np.ndarray) -> np.ndarray:
    """(K, 3, 3) rotations, (J, 3) body-frame joints -> (K, K) mean joint distance (m) between the
    joints turned by centre k and by centre j, both about the first joint (the pelvis)."""
    c = np.asarray(centres, np.float64)
    j = np.asarray(joints, np.float64)
    j = j - j[:1]
    turned = np.einsum("kab,nb->kna", c, j)  # (K, J, 3)
    return np.linalg.norm(turned[:, None] - turned[None], axis=-1).mean(axis=-1)


def softmax(logits: np.ndarray) -> np.ndarray:
    z = np.asarray(logits, np.float64)
    e = np.exp(z - z.max(axis=-1, keepdims=True))
    return e / e.sum(axis=-1, keepdims=True)


def _axis_weights(logits: np.ndarray, residual: np.ndarray, centres: np.ndarray, axis: np.ndarray,
                  up: np.ndarray | None, sigma_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """Every candidate root (K,3,3) (centre times ``residual``) and its posterior weight (K,) given the axis."""
    candidates = np.asarray(centres, np.float64) @ np.asarray(residual, np.float64)  # (K, 3, 3)
    long = candidates[:, :, LONG_AXIS]
    flat = long if up is None else long - np.outer(long @ up, up)
    norm = np.maximum(np.linalg.norm(flat, axis=1), 1e-9)
    d = np.degrees(np.arccos(np.clip(np.abs(flat @ axis) / norm, 0.0, 1.0)))
    weights = softmax(logits) * np.exp(-0.5 * (d / sigma_deg) ** 2)
    return candidates, weights / max(float(weights.sum()), 1e-300)


def root_given_axis(logits: np.ndarray, residual: np.ndarray, centres: np.ndarray, cost: np.ndarray,
                    axis: np.ndarray, up: np.ndarray | None, sigma_deg: float) -> np.ndarray:
    """One body's root (3, 3) given its long axis's direction over the ground ``axis`` (3,), sign-free:
    the bin of least expected error under softmax(``logits``) (K,) times exp(-d^2 / 2 sigma^2), d the
    angle between each candidate's (centre times ``residual``) long axis over the ground (normal ``up``;
    None: the long axis itself, in 3D) and the axis."""
    candidates, weights = _axis_weights(logits, residual, centres, axis, up, sigma_deg)
    return candidates[int(np.argmin(cost @ weights))]


def head_end_given_axis(logits: np.ndarray, residual: np.ndarray, centres: np.ndarray, axis: np.ndarray,
                        up: np.ndarray | None, sigma_deg: float) -> np.ndarray:
    """``axis`` or its opposite (3,): the end of the axis that holds the head under the same weighted posterior
    as ``root_given_axis`` (the end whose side holds more of its mass)."""
    candidates, weights = _axis_weights(logits, residual, centres, axis, up, sigma_deg)
    towards = float(weights @ np.sign(candidates[:, :, LONG_AXIS] @ axis))
    return np.asarray(axis, np.float64) if towards >= 0 else -np.asarray(axis, np.float64)
