"""Shape space of the bake: PCA of T-posed meshes and the joint regressor.

`pca_shape_space` turns N sampled rest meshes into SMPL's `v_template` and `shapedirs`,
scaled so that the betas of the samples are about N(0, 1). `fit_joint_regressor` fits
SMPL's `J_regressor`: each joint a sum-one combination of the vertices around it, by
ridge-regularised least squares over the samples (optionally non-negative).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import nnls
from tqdm import tqdm


@dataclass(frozen=True)
class ShapeSpace:
    v_template: np.ndarray  # (V, 3) mean rest mesh
    shapedirs: np.ndarray  # (V, 3, K) principal directions times their standard deviation
    explained_variance: np.ndarray  # (K,) fraction of the total variance of each component


def pca_shape_space(vertices: np.ndarray, n_components: int) -> ShapeSpace:
    """PCA of rest meshes (N, V, 3). Each component is signed so that its largest entry is
    positive (a deterministic sign) and scaled by its standard deviation (ddof 1)."""
    n, v, _ = vertices.shape
    if n <= n_components:
        raise ValueError(f"PCA samples: expected > {n_components}, got {n}")
    flat = vertices.reshape(n, v * 3).astype(np.float64)
    mean = flat.mean(axis=0)
    centred = flat - mean
    gram = centred @ centred.T  # (N, N): cheaper than the SVD of (N, 3V) for N << 3V
    eigval, eigvec = np.linalg.eigh(gram)
    order = np.argsort(eigval)[::-1][:n_components]
    eigval, eigvec = eigval[order], eigvec[:, order]
    dirs = centred.T @ eigvec / np.sqrt(eigval)  # (3V, K) orthonormal principal directions
    sign = np.sign(dirs[np.argmax(np.abs(dirs), axis=0), np.arange(n_components)])
    std = np.sqrt(eigval / (n - 1))
    shapedirs = (dirs * sign * std).reshape(v, 3, n_components)
    explained = eigval / np.trace(gram)
    return ShapeSpace(v_template=mean.reshape(v, 3), shapedirs=shapedirs,
                      explained_variance=explained)


def betas_of(space_template: np.ndarray, shapedirs: np.ndarray,
             vertices: np.ndarray) -> np.ndarray:
    """Least-squares betas (N, K) of rest meshes (N, V, 3) in a shape space."""
    k = shapedirs.shape[-1]
    a = shapedirs.reshape(-1, k)
    b = (vertices - space_template).reshape(len(vertices), -1).T
    return np.linalg.lstsq(a, b, rcond=None)[0].T


@dataclass(frozen=True)
class RegressorConfig:
    # A vertex is a candidate for a joint when its skinning weight on the joint, its parent
    # and its children adds up to this: lower takes wider rings (more support, slower).
    min_neighbourhood_weight: float = 0.5
    # Candidates farther than this from the mean joint are dropped: larger reaches vertices
    # whose motion tells little about the joint.
    max_distance_m: float = 0.25
    # At most this many candidates (the nearest) per joint: bounds the solve's size.
    max_candidates: int = 600
    # Ridge on the weights relative to the data's mean squared scale. Anny's joints sit on
    # interior helper geometry that surface vertices follow only with cancelling weights.
    # Measured on 600 samples (posed joint error against Anny / largest negative mass of a
    # row): 1e-6: 0.8 mm / 38; 1e-5: 1.0 mm / 27; 1e-4: 1.8 mm / 16; 1e-3: 3.3 mm.
    ridge: float = 1e-5
    # True: non-negative least squares (SMPL's regressor is non-negative) with the ridge and
    # a sum-to-one penalty; it cannot follow Anny's joints closer than about 5 mm
    # at rest (8.8 mm posed).
    non_negative: bool = False
    # Weight of the sum-to-one row in the non-negative fit, relative to the data scale.
    sum_weight: float = 10.0


def _children(parents: np.ndarray) -> list[list[int]]:
    kids: list[list[int]] = [[] for _ in parents]
    for j, p in enumerate(parents):
        if p >= 0:
            kids[p].append(j)
    return kids


def candidate_vertices(mean_vertices: np.ndarray, mean_joint: np.ndarray,
                       weights: np.ndarray, neighbourhood: list[int],
                       cfg: RegressorConfig) -> np.ndarray:
    """Indices of the vertices (V, 3) that may carry one joint (3,)."""
    score = weights[:, neighbourhood].sum(axis=1)
    dist = np.linalg.norm(mean_vertices - mean_joint, axis=1)
    cand = np.flatnonzero((score >= cfg.min_neighbourhood_weight) & (dist <= cfg.max_distance_m))
    if len(cand) < 4:
        raise ValueError(f"joint regressor candidates: expected >= 4, got {len(cand)}")
    return cand[np.argsort(dist[cand])[: cfg.max_candidates]]


def _solve(data: np.ndarray, cfg: RegressorConfig) -> np.ndarray:
    """Weights (K,) minimising |data @ w|^2 + ridge * scale * |w|^2 with sum(w) = 1, for the
    offsets data (R, K); the sum is exact in the closed form, a penalty under non_negative."""
    k = data.shape[1]
    gram = data.T @ data
    scale = np.trace(gram) / k
    if not cfg.non_negative:  # Lagrange: w ~ (G + lambda I)^-1 1
        return np.linalg.solve(gram + cfg.ridge * scale * np.eye(k), np.ones(k))
    root = np.sqrt(scale)
    a = np.vstack([data, np.sqrt(cfg.ridge) * root * np.eye(k),
                   cfg.sum_weight * root * np.ones((1, k))])
    b = np.zeros(len(a))
    b[-1] = cfg.sum_weight * root
    return nnls(a, b, maxiter=50 * k)[0]


def fit_joint_regressor(vertices: np.ndarray, joints: np.ndarray, weights: np.ndarray,
                        parents: np.ndarray, cfg: RegressorConfig = RegressorConfig()
                        ) -> np.ndarray:
    """J_regressor (J, V) from rest meshes (N, V, 3), their joints (N, J, 3) and skinning
    weights (V, J). Rows sum to 1 (and are non-negative under cfg.non_negative).

    With sum(w) = 1, `vertices @ w - joint` = `(vertices - joint) @ w`, so the data term is
    fitted on offsets from the joint, which makes the fit translation invariant.
    """
    n, v, _ = vertices.shape
    out = np.zeros((joints.shape[1], v))
    kids = _children(parents)
    mean_v = vertices.mean(axis=0)
    for j in tqdm(range(joints.shape[1]), desc="joint regressor", unit="joint"):
        hood = [j] + ([int(parents[j])] if parents[j] >= 0 else []) + kids[j]
        cand = candidate_vertices(mean_v, joints[:, j].mean(axis=0), weights, hood, cfg)
        offsets = vertices[:, cand, :] - joints[:, j, None, :]  # (N, K, 3)
        data = offsets.transpose(0, 2, 1).reshape(n * 3, len(cand))  # rows: (sample, axis)
        w = _solve(data, cfg)
        if not np.isfinite(w).all() or abs(w.sum()) < 1e-12:
            raise ValueError(f"joint {j} regressor: expected finite weights summing to 1, "
                             f"got sum {w.sum()}")
        out[j, cand] = w / w.sum()
    return out
