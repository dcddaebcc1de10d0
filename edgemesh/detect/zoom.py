"""Far people at twice the pixels: the learned detector's zoom windows (opt-in, ``detector.zoom``).

On the detector's 320 x 240 grid a person lying 18-25 m away is a strip 6-12 px tall, and the main
graph misses or mis-sizes many of them (edgemesh/models/detector/README.md). Every such person lies in
a band of the image around the horizon. A second detector export, trained on windows cut from that
band at the camera's own resolution (``edgemesh/models/detector_zoom``), runs on a few such windows:
each is the zoom graph's input size in image pixels (240 x 320: at a 640 x 480 camera twice the main
grid's pixels per metre), the windows spread evenly across the band. Its voted peaks whose centre lies
in their window, and whose box the window does not cut (``edge_margin_px``), join the main graph's peaks before the runtime's NMS and the box refiner: with
``merge: fuse`` (the default since session 21) a zoom peak that overlaps a main peak merges with it, the
box their score-weighted mean (weighted box fusion, Solovyev et al. 2021, for two detectors) and the score
the main peak's (``fused_score: main``) or the two's mean, and the others are added with their scores
times ``score_factor``; with
``merge: add`` (session 20) every zoom peak shorter than ``max_grid_height_px`` on the main grid is added,
its score scaled.

The windows' sensor data is drawn by ``full_res_grids`` (the detector's own code at scale 1) on the
band's rectangle only; a camera smaller than a window in either side has no zoom windows.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from edgemesh.detect.box_refine_input import FullResGrids
from edgemesh.detect.learned_input import network_inputs
from edgemesh.detect.types import iou_matrix, nms
from edgemesh.errors import InputError
from edgemesh.modality import Modality
from edgemesh.runtime.schema import param


@dataclass(frozen=True)
class ZoomParams:
    enabled: bool = param(
        False, "run the zoom detector on the horizon band at full resolution and fuse its peaks with the main "
               "graph's: +1 to +6 AP50 points on the held-out frames (RGB+LiDAR at night with session 25's detector: "
               "standing 0.883 -> 0.895, lying 0.684 -> 0.723), one wider detector pass (12-15 ms on a 2-core AVX2 "
               "EPYC); off by default, on in cpu-2core since session 33: with session 32's box refiner lying 0.791 -> 0.813 "
               "on the 800 held-out frames and 0.746 -> 0.758 on 600 fresh ones, triage level or better in three runs "
               "(edgemesh/models/detector_zoom/README.md)")
    models_dir: str | None = param(None, "export folder of the zoom detector; null: edgemesh/models/detector_zoom")
    band_top: float = param(
        0.125, "top of the windows as a fraction of the image height (60 px of 480: the world's far people lie "
               "in rows 71-277)", lo=0.0, hi=1.0)
    windows: int = param(3, "windows across the band, evenly spaced from the left edge to the right", lo=1, hi=8)
    merge: Literal["fuse", "add"] = param(
        "fuse", "how zoom peaks join the main graph's: fuse (a zoom peak on a main peak merges with it, boxes "
                "averaged by score, the score as fused_score says; the rest are added) or add (every kept zoom peak "
                "is added, session 20): fuse raised RGB+LiDAR night standing AP50 0.868 -> 0.905 on the held-out "
                "frames")
    fuse_iou: float = param(
        0.5, "with merge: fuse, a zoom peak and a main peak overlapping by at least this IoU are one person",
        lo=0.0, hi=1.0, lo_open=True)
    fused_score: Literal["mean", "main"] = param(
        "main", "a fused peak's score: main (the main graph's, never lowered by a weak zoom peak) or mean (of the "
                "two graphs': +0.5-1.5 AP50 points on the held-out frames, but on recordings a weak zoom peak dragged "
                "casualties the main graph alone keeps under the threshold); the box is fused either way")
    max_grid_height_px: float | None = param(
        None, "zoom peaks that fuse with no main peak are added where their box is shorter than this on the main "
              "grid (14: only far people, session 20's setting); null: every one", lo=0.0)
    edge_margin_px: float | None = param(
        2.0, "zoom peaks whose box comes within this many image px of a window edge inside the image are dropped: "
             "the band cuts that person, whom the main graph sees whole (a cut box fused with the main one shrinks "
             "it); null keeps them", lo=0.0)
    score_factor: float = param(
        0.8, "added zoom peaks' scores are multiplied by this: lower keeps their false alarms below the operating "
             "threshold, higher ranks their people sooner", lo=0.0, hi=1.0)


def window_origins(image_hw: tuple[int, int], window_hw: tuple[int, int], params: ZoomParams) -> list[tuple[int, int]]:
    """Top-left image pixels (x0, y0) of the windows, left to right, none twice; none where the image is smaller
    than a window."""
    h, w = int(image_hw[0]), int(image_hw[1])
    wh, ww = int(window_hw[0]), int(window_hw[1])
    if h < wh or w < ww:
        return []
    y0 = min(int(round(params.band_top * h)), h - wh)
    if params.windows == 1:
        return [((w - ww) // 2, y0)]
    xs = np.unique(np.linspace(0, w - ww, params.windows).round().astype(int))  # a window as wide as the image: one
    return [(int(x), y0) for x in xs]


def band_roi(origins: list[tuple[int, int]], window_hw: tuple[int, int]) -> tuple[int, int, int, int]:
    """The image rectangle (x0, y0, x1, y1), end exclusive, that holds every window."""
    wh, ww = window_hw
    return (min(x for x, _ in origins), min(y for _, y in origins),
            max(x for x, _ in origins) + ww, max(y for _, y in origins) + wh)


def merge_zoom_peaks(boxes: np.ndarray, scores: np.ndarray, zoom_boxes: np.ndarray, zoom_scores: np.ndarray,
                     to_grid, params: ZoomParams, nms_iou_threshold: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Main-grid peaks (K, 4), (K,) joined by the zoom peaks (image px; ``to_grid`` maps boxes onto the main
    grid) as ``params.merge`` says. With ``fuse`` each side's peaks go through NMS (``nms_iou_threshold``)
    first, so that a person is one peak a side."""
    zb, zs = np.asarray(to_grid(zoom_boxes), np.float32).reshape(-1, 4), np.asarray(zoom_scores, np.float32)
    if params.merge == "add":
        short = _short(zb, params)
        return (np.concatenate([boxes, zb[short]]).astype(np.float32),
                np.concatenate([scores, zs[short] * params.score_factor]).astype(np.float32))
    b, s = _distinct(boxes, scores, nms_iou_threshold)
    zb, zs = _distinct(zb, zs, nms_iou_threshold)
    partner = fuse_partners(zb, zs, b, params.fuse_iou)
    q = np.flatnonzero(partner >= 0)
    j = partner[q]
    w_main, w_zoom = s[j, None], zs[q, None]
    b[j] = (w_main * b[j] + w_zoom * zb[q]) / np.maximum(w_main + w_zoom, 1e-6)
    if params.fused_score == "mean":
        s[j] = (s[j] + zs[q]) / 2.0
    added = (partner < 0) & _short(zb, params)
    return (np.concatenate([b, zb[added]]).astype(np.float32),
            np.concatenate([s, zs[added] * params.score_factor]).astype(np.float32))


def fuse_partners(zoom_boxes: np.ndarray, zoom_scores: np.ndarray, boxes: np.ndarray, min_iou: float) -> np.ndarray:
    """For each zoom peak (Z,) the index of the main peak it fuses with, or -1: greedily, best zoom score first,
    each main peak taken once, the free main peak of highest IoU if at least ``min_iou``."""
    partner = np.full(len(zoom_boxes), -1, np.int64)
    if not len(zoom_boxes) or not len(boxes):
        return partner
    iou = iou_matrix(zoom_boxes, boxes)
    free = np.ones(len(boxes), bool)
    for q in np.argsort(-zoom_scores, kind="stable"):
        cand = np.where(free, iou[q], -1.0)
        j = int(np.argmax(cand))
        if cand[j] >= min_iou:
            partner[q], free[j] = j, False
    return partner


def _distinct(boxes: np.ndarray, scores: np.ndarray, iou_threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """The finite peaks NMS keeps, as float32 copies."""
    boxes, scores = np.asarray(boxes, np.float32).reshape(-1, 4), np.asarray(scores, np.float32)
    finite = np.isfinite(boxes).all(axis=1) & np.isfinite(scores)
    boxes, scores = boxes[finite], scores[finite]
    keep = nms(boxes, scores, 0.0, iou_threshold)
    return boxes[keep].copy(), scores[keep].copy()


def _short(grid_boxes: np.ndarray, params: ZoomParams) -> np.ndarray:
    if params.max_grid_height_px is None:
        return np.ones(len(grid_boxes), bool)
    return (grid_boxes[:, 3] - grid_boxes[:, 1]) < params.max_grid_height_px


class ZoomWindows:
    """The zoom export's graphs on the band's windows -> candidate peaks in image pixels.

    ``detector``: a ``LearnedDetector`` over the zoom export (its ``inference`` runs a subset's verified
    graph and votes its boxes), with the main detector's rig."""

    def __init__(self, detector, params: ZoomParams) -> None:
        self.detector, self.params = detector, params
        self.window_hw = tuple(detector.spec.input_hw)
        self.origins = window_origins(detector.rig.rgb_hw, self.window_hw, params)
        self.roi = band_roi(self.origins, self.window_hw) if self.origins else None
        self._subsets = set(detector.subsets())

    def _whole(self, b: np.ndarray, x0: int, y0: int) -> np.ndarray:
        """(K,) whether each window box (window px) stays ``edge_margin_px`` clear of the window's edges that lie
        inside the image (a person the window cuts has a cut box)."""
        m = self.params.edge_margin_px
        keep = np.ones(len(b), bool)
        if m is None:
            return keep
        (wh, ww), (h, w) = self.window_hw, self.detector.rig.rgb_hw
        lo_x, hi_x = (-np.inf if x0 == 0 else m - 0.5), (np.inf if x0 + ww >= w else ww - 0.5 - m)
        lo_y, hi_y = (-np.inf if y0 == 0 else m - 0.5), (np.inf if y0 + wh >= h else wh - 0.5 - m)
        return keep & (b[:, 0] >= lo_x) & (b[:, 2] <= hi_x) & (b[:, 1] >= lo_y) & (b[:, 3] <= hi_y)

    def covers(self, subset: tuple[Modality, ...]) -> bool:
        """Whether there are windows and the zoom export has ``subset``'s graph."""
        return bool(self.origins) and subset in self._subsets

    def peaks(self, subset: tuple[Modality, ...], grids: FullResGrids) -> tuple[np.ndarray, np.ndarray]:
        """Every window's peaks with their centre inside it: boxes (K, 4) image px and raw scores (K,);
        ``grids`` holds ``roi`` (or more) of the image."""
        ox, oy = grids.origin
        wh, ww = self.window_hw
        given = {Modality.RGB: grids.rgb, Modality.LIDAR: grids.lidar_depth_m, Modality.IR: grids.ir}
        missing = [m.value for m in subset if given[m] is None]
        if missing:
            raise InputError(f"zoom windows: expected the {'+'.join(m.value for m in subset)} grids, "
                             f"got none for {', '.join(missing)}")
        used = {m: (given[m] if m in subset else None) for m in given}
        boxes, scores = [], []
        for x0, y0 in self.origins:
            cut = (slice(y0 - oy, y0 - oy + wh), slice(x0 - ox, x0 - ox + ww))
            rgb, depth, ir = (None if v is None else v[cut] for v in used.values())
            feed = network_inputs(rgb, None if depth is None else depth.astype(np.float32), ir,
                                  self.detector.spec, self.detector.norm)
            b, s = self.detector.inference(subset, feed)
            cx, cy = (b[:, 0] + b[:, 2]) / 2, (b[:, 1] + b[:, 3]) / 2
            inside = (cx >= 0) & (cx < ww) & (cy >= 0) & (cy < wh) & np.isfinite(s) & self._whole(b, x0, y0)
            boxes.append(b[inside] + np.array([x0, y0, x0, y0], np.float32))
            scores.append(s[inside])
        if not boxes:
            return np.zeros((0, 4), np.float32), np.zeros(0, np.float32)
        return np.concatenate(boxes).astype(np.float32), np.concatenate(scores).astype(np.float32)
