"""Point-cloud segmentation steps of the LiDAR detector: ground heights, voxels, Euclidean clusters.

Pure numpy/cv2 functions, vectorised; see ``edgemesh.detect.lidar_cluster`` for how they
compose. LiDAR frame: x forward, y left, z up.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


def ground_heights(xyz: np.ndarray, max_range_m: float, cell_m: float, window_cells: int, max_slope: float) -> np.ndarray:
    """Height above the local ground (N,) of points ``xyz`` (3,N) float32 columns (LiDAR frame, z up).

    A cell's ground is its own lowest return, but no higher than the lowest return around it
    (``window_cells``) plus ``max_slope`` times the window's reach: on a slope the cell keeps
    its own ground, under a body it borrows the ground seen beside it. The grid is centred on
    the sensor and spans ``max_range_m``; points beyond it get +inf.
    """
    x, y, z = xyz
    n = int(np.ceil(2 * max_range_m / cell_m)) + 1
    with np.errstate(invalid="ignore"):
        i = ((x + max_range_m) * (1.0 / cell_m)).astype(np.int32)  # non-negative in range: truncation is floor
        j = ((y + max_range_m) * (1.0 / cell_m)).astype(np.int32)
    in_range = (x * x + y * y) <= max_range_m**2
    cell = np.where(in_range, i * n + j, n * n)  # out of range: a spare cell that stays +inf
    lowest = np.full(n * n + 1, np.inf, np.float32)
    np.minimum.at(lowest, cell[in_range], z[in_range])
    if window_cells > 0:
        kernel = np.ones((2 * window_cells + 1, 2 * window_cells + 1), np.uint8)
        around = cv2.erode(lowest[:-1].reshape(n, n), kernel, borderType=cv2.BORDER_REPLICATE).reshape(-1)
        lowest[:-1] = np.minimum(lowest[:-1], around + np.float32(max_slope * window_cells * cell_m))
    return np.where(in_range, z - lowest[cell], np.inf)


@dataclass(frozen=True)
class Voxels:
    """Occupied voxels: ``centre`` (V,3) LiDAR frame, ``height_m`` (V,) above ground, ``count`` (V,)."""

    centre: np.ndarray
    height_m: np.ndarray
    count: np.ndarray


def voxelize(points: np.ndarray, height_m: np.ndarray, voxel_m: float) -> Voxels:
    """One entry per occupied voxel of points (N,3+) with heights above ground (N,)."""
    if points.shape[0] == 0:
        return Voxels(np.zeros((0, 3)), np.zeros(0), np.zeros(0, np.int64))
    key3 = np.floor(points[:, :3] / voxel_m).astype(np.int64)
    key3 -= key3.min(axis=0)
    span = key3.max(axis=0) + 1
    key = (key3[:, 0] * span[1] + key3[:, 1]) * span[2] + key3[:, 2]
    unique, inverse, count = np.unique(key, return_inverse=True, return_counts=True)
    centre = np.stack([np.bincount(inverse, points[:, k]) for k in range(3)], axis=1) / count[:, None]
    height = np.bincount(inverse, height_m) / count
    return Voxels(centre, height, count)


# Grids up to this many cells (16 MB of int32) get a dense lookup table; larger ones binary search.
DENSE_LOOKUP_MAX_CELLS = 4_000_000
# The 13 "forward" offsets of the 26-neighbourhood: each neighbour pair is visited once.
_FORWARD_OFFSETS = np.array([(i, j, k) for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1)
                             if (i, j, k) > (0, 0, 0)], np.int64)


def connected_components(n: int, edges_a: np.ndarray, edges_b: np.ndarray) -> np.ndarray:
    """Component label (n,) 0..C-1 of a graph given as edge lists, by vectorised union-find.

    Each round hooks the larger root of every split edge onto its smaller root, then pointer
    jumping flattens the trees; a handful of rounds for the compact clusters of a LiDAR scene.
    """
    parent = np.arange(n)
    while True:
        ra, rb = parent[edges_a], parent[edges_b]
        differ = ra != rb
        if not differ.any():
            break
        lo, hi = np.minimum(ra[differ], rb[differ]), np.maximum(ra[differ], rb[differ])
        parent[hi] = lo  # roots only, onto a smaller root: no cycles; where several, any one wins
        while True:  # pointer jumping: every node straight to its root
            grand = parent[parent]
            if np.array_equal(grand, parent):
                break
            parent = grand
    return np.unique(parent, return_inverse=True)[1]


def cluster_voxels(voxels: Voxels, gap_m: float) -> np.ndarray:
    """Cluster label (V,) per voxel, 0..C-1: 26-connected components of ``gap_m`` cells in 3D.

    Voxels whose cells touch (face, edge or corner) join; so points closer than ``gap_m``
    always join and none farther than ``2 * sqrt(3) * gap_m`` do. In 3D, unlike a bird's-eye
    grid, a person lying under a table or standing under a branch stays their own cluster.
    """
    if voxels.centre.shape[0] == 0:
        return np.zeros(0, np.int64)
    cell = np.floor(voxels.centre / max(gap_m, 1e-6)).astype(np.int64)
    cell -= cell.min(axis=0) - 1  # a margin of one cell so that neighbours never go negative
    span = cell.max(axis=0) + 2
    pack = lambda c: (c[..., 0] * span[1] + c[..., 1]) * span[2] + c[..., 2]  # noqa: E731
    keys, inverse = np.unique(pack(cell), return_inverse=True)
    coords = np.stack(np.unravel_index(keys, tuple(span)), axis=1)
    cells = int(np.prod(span))
    if cells <= DENSE_LOOKUP_MAX_CELLS:  # a dense cell -> index table: direct lookups
        table = np.full(cells, -1, np.int32)
        table[keys] = np.arange(keys.size, dtype=np.int32)
        find = lambda k: table[k]  # noqa: E731
    else:  # a sparse, huge grid: binary search in the sorted keys
        def find(k: np.ndarray) -> np.ndarray:
            at = np.minimum(np.searchsorted(keys, k), keys.size - 1)
            return np.where(keys[at] == k, at, -1)
    a_list, b_list = [], []
    for offset in _FORWARD_OFFSETS:
        at = find(pack(coords + offset))
        hit = at >= 0
        a_list.append(np.flatnonzero(hit))
        b_list.append(at[hit])
    labels = connected_components(keys.size, np.concatenate(a_list), np.concatenate(b_list))
    return labels[inverse.reshape(-1)]
