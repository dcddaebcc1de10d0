"""Box voting for the learned CenterNet detector: each peak's box from its neighbourhood's boxes.

The graph decodes a box from the peak cell alone. Every cell near a person's centre was trained to
predict that person's box, so each peak's box here is the heat-weighted mean of the boxes the
cells of its (2r+1) x (2r+1) window predict. Only cells with heat >= ``min_rel`` x the peak's heat
take part, weighted by heat ** ``power``. Box precision is what the detector lacked. On the 240
validation frames, r = 1, min_rel 0.3 and power 2 raised rgb+lidar AP50 from 0.744 to 0.763 (lying
0.518 to 0.552); on the 800 test frames from 0.710 to 0.745 (`edgemesh/models/detector/README.md`).

``head_maps`` is the graph's raw head output (1, 5, h, w): heatmap logit, log width and log height
in cells, and the centre offset (x, y) in cells, as ``edgemesh_export.detector.network`` defines
them. The peaks are the graph's own (3x3 maximum, top-k), so a radius of 0 gives the graph's boxes.
"""

from __future__ import annotations

import numpy as np


def dense_boxes(head_maps: np.ndarray, stride: int, max_log_size: float) -> tuple[np.ndarray, np.ndarray]:
    """(1, 5, h, w) raw maps -> heat (h, w) in [0, 1] and every cell's box (h, w, 4) x1 y1 x2 y2 grid px."""
    maps = np.asarray(head_maps, np.float32)[0]
    heat = 1.0 / (1.0 + np.exp(-maps[0]))
    size = np.exp(np.clip(maps[1:3], -max_log_size, max_log_size)) * stride
    h, w = heat.shape
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    cx = (xs + maps[3] + 0.5) * stride - 0.5
    cy = (ys + maps[4] + 0.5) * stride - 0.5
    boxes = np.stack([cx - size[0] / 2, cy - size[1] / 2, cx + size[0] / 2, cy + size[1] / 2], axis=-1)
    return heat, boxes


def peaks(heat: np.ndarray, top_k: int) -> np.ndarray:
    """Flat indices (K,) of the 3x3 local maxima with the highest heat, best first (the graph's decode)."""
    h, w = heat.shape
    padded = np.pad(heat, 1, constant_values=-np.inf)
    window = np.lib.stride_tricks.sliding_window_view(padded, (3, 3)).max(axis=(2, 3))
    kept = np.where(heat >= window, heat, 0.0).ravel()
    k = min(top_k, h * w)
    index = np.argpartition(-kept, k - 1)[:k]
    return index[np.argsort(-kept[index], kind="stable")]


def vote_boxes(head_maps: np.ndarray, stride: int, max_log_size: float, top_k: int, radius: int = 1,
               min_rel: float = 0.3, power: float = 2.0) -> tuple[np.ndarray, np.ndarray]:
    """Boxes (K, 4) grid px and scores (K,) of the heatmap's top-k peaks, each box voted by its window."""
    heat, boxes = dense_boxes(head_maps, stride, max_log_size)
    h, w = heat.shape
    index = peaks(heat, top_k)
    py, px = np.divmod(index, w)
    scores = heat[py, px]
    if radius <= 0:
        return boxes[py, px], scores
    dy, dx = np.mgrid[-radius:radius + 1, -radius:radius + 1].reshape(2, -1)  # (2, n) window offsets
    wy, wx = py[:, None] + dy[None], px[:, None] + dx[None]  # (K, n)
    inside = (wy >= 0) & (wy < h) & (wx >= 0) & (wx < w)
    wy, wx = np.clip(wy, 0, h - 1), np.clip(wx, 0, w - 1)
    near = heat[wy, wx]
    weight = np.where(inside & (near >= min_rel * scores[:, None]), near, 0.0) ** power  # the peak itself is in
    voted = (boxes[wy, wx] * weight[..., None]).sum(axis=1) / weight.sum(axis=1, keepdims=True)
    return voted.astype(np.float32), scores.astype(np.float32)
