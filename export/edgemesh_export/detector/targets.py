"""CenterNet training targets of one frame, on the output grid (numpy).

Each positive person puts an elliptical Gaussian on the heatmap at the cell holding its box
centre (peak exactly 1 there, sigma per axis ``gaussian_alpha * side / 6`` as in TTFNet, so
lying people get wide, flat blobs); cells where that Gaussian is at least ``reg_min_heat``
regress the person's log box size (cells) and its centre offset from the cell, weighted by the
Gaussian (more cells than CenterNet's one: faster training). Smaller people are drawn last and
win shared cells. People too hidden, too small or mostly outside the image are neither positives
nor negatives: the heatmap loss ignores the cells their Gaussian covers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TargetConfig:
    gaussian_alpha: float = 0.54  # Gaussian sigma = alpha * box side / 6 (TTFNet): larger blurs neighbours together
    min_sigma_cells: float = 0.5  # floor of sigma: far people still cover their centre cell's neighbours
    reg_min_heat: float = 0.3  # cells with at least this Gaussian value regress size and offset
    ignore_min_heat: float = 0.05  # an ignored person's Gaussian above this masks the heatmap loss
    min_visible_fraction: float = 0.1  # less visible (occluded) people are ignored, not positives
    min_in_image_fraction: float = 0.25  # people mostly outside the image are ignored
    min_box_side_px: float = 4.0  # people whose longer grid-box side is shorter are ignored


def positives(gt_valid: np.ndarray, gt_box: np.ndarray, visible: np.ndarray, in_image: np.ndarray,
              min_visible: float, min_in_image: float, min_side_px: float) -> tuple[np.ndarray, np.ndarray]:
    """(positive (P,), ignored (P,)) of a frame's people: ignored = valid but failing a gate."""
    side = np.maximum(gt_box[:, 2] - gt_box[:, 0], gt_box[:, 3] - gt_box[:, 1])
    ok = gt_valid & (visible >= min_visible) & (in_image >= min_in_image) & (side >= min_side_px)
    return ok, gt_valid & ~ok


def _gaussian(cx: int, cy: int, sx: float, sy: float, h: int, w: int) -> np.ndarray:
    xs = np.arange(w, dtype=np.float32)[None, :]
    ys = np.arange(h, dtype=np.float32)[:, None]
    return np.exp(-((xs - cx) ** 2 / (2 * sx * sx) + (ys - cy) ** 2 / (2 * sy * sy))).astype(np.float32)


def frame_targets(box_xyxy: np.ndarray, positive: np.ndarray, ignored: np.ndarray, out_hw: tuple[int, int],
                  stride: int, cfg: TargetConfig) -> dict[str, np.ndarray]:
    """Boxes (P, 4) grid px -> ``heat`` (1,h,w), ``size`` (2,h,w) log cells, ``offset`` (2,h,w) cells,
    ``reg_weight`` (1,h,w), ``ignore`` (1,h,w) float 0/1."""
    h, w = out_hw
    heat = np.zeros((h, w), np.float32)
    owner_heat = np.zeros((h, w), np.float32)
    size = np.zeros((2, h, w), np.float32)
    offset = np.zeros((2, h, w), np.float32)
    reg = np.zeros((h, w), np.float32)
    ignore = np.zeros((h, w), bool)
    b = np.asarray(box_xyxy, np.float32)
    cx_f = ((b[:, 0] + b[:, 2]) / 2 + 0.5) / stride - 0.5
    cy_f = ((b[:, 1] + b[:, 3]) / 2 + 0.5) / stride - 0.5
    w_f = np.maximum((b[:, 2] - b[:, 0]) / stride, 1e-3)
    h_f = np.maximum((b[:, 3] - b[:, 1]) / stride, 1e-3)
    for i in np.argsort(-(w_f * h_f)):  # largest first: smaller people overwrite shared cells
        if not (positive[i] or ignored[i]):
            continue
        cx = int(np.clip(np.floor(cx_f[i] + 0.5), 0, w - 1))
        cy = int(np.clip(np.floor(cy_f[i] + 0.5), 0, h - 1))
        sx = max(cfg.gaussian_alpha * w_f[i] / 6, cfg.min_sigma_cells)
        sy = max(cfg.gaussian_alpha * h_f[i] / 6, cfg.min_sigma_cells)
        g = _gaussian(cx, cy, sx, sy, h, w)
        if ignored[i]:
            ignore |= g >= cfg.ignore_min_heat
            continue
        heat = np.maximum(heat, g)
        mine = (g >= cfg.reg_min_heat) & (g >= owner_heat)
        mine[cy, cx] = True
        owner_heat = np.where(mine, g, owner_heat)
        ys, xs = np.nonzero(mine)
        size[0, ys, xs], size[1, ys, xs] = np.log(w_f[i]), np.log(h_f[i])
        offset[0, ys, xs] = cx_f[i] - xs
        offset[1, ys, xs] = cy_f[i] - ys
        reg[ys, xs] = g[ys, xs]
    ignore &= heat < 1.0  # a positive's own centre is never ignored
    return {"heat": heat[None], "size": size, "offset": offset, "reg_weight": reg[None],
            "ignore": ignore[None].astype(np.float32)}
