"""Far people at twice the pixels: the learned detector's zoom windows (opt-in, ``detector.zoom``).

On the detector's 320 x 240 grid a person lying 18-25 m away is a strip 6-12 px tall, and the main
graph misses or mis-sizes many of them (edgemesh/models/detector/README.md). Every such person lies in
a band of the image around the horizon. A second detector export, trained on windows cut from that
band at the camera's own resolution (``edgemesh/models/detector_zoom``), runs on a few such windows:
each is the zoom graph's input size in image pixels (240 x 320: at a 640 x 480 camera twice the main
grid's pixels per metre), the windows spread evenly across the band. Its voted peaks whose centre lies
in their window and whose box is shorter than ``max_grid_height_px`` on the main grid join the main
graph's peaks, their scores times ``score_factor``, before the runtime's NMS and the box refiner.

The windows' sensor data is drawn by ``full_res_grids`` (the detector's own code at scale 1) on the
band's rectangle only; a camera smaller than a window in either side has no zoom windows.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.detect.box_refine_input import FullResGrids
from edgemesh.detect.learned_input import network_inputs
from edgemesh.errors import InputError
from edgemesh.modality import Modality
from edgemesh.runtime.schema import param


@dataclass(frozen=True)
class ZoomParams:
    enabled: bool = param(
        False, "run the zoom detector on windows of the horizon band at full resolution and add its far people: "
               "+2 to +4 AP50 points on far and lying people, one wider detector pass (15 ms on a 2-core AVX2 EPYC) "
               "(edgemesh/models/detector_zoom/README.md)")
    models_dir: str | None = param(None, "export folder of the zoom detector; null: edgemesh/models/detector_zoom")
    band_top: float = param(
        0.125, "top of the windows as a fraction of the image height (60 px of 480: the world's far people lie "
               "in rows 71-277)", lo=0.0, hi=1.0)
    windows: int = param(3, "windows across the band, evenly spaced from the left edge to the right", lo=1, hi=8)
    max_grid_height_px: float = param(
        14.0, "a zoom peak is kept where its box is shorter than this on the main grid: taller people the main "
              "graph sees well", lo=0.0)
    score_factor: float = param(
        0.8, "zoom peaks' scores are multiplied by this: lower keeps their false alarms below the operating "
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
                     to_grid, params: ZoomParams) -> tuple[np.ndarray, np.ndarray]:
    """Main-grid peaks (K, 4), (K,) plus the zoom peaks (image px; ``to_grid`` maps boxes onto the main grid)
    shorter there than ``max_grid_height_px``, their scores times ``score_factor``."""
    zb = to_grid(zoom_boxes)
    short = (zb[:, 3] - zb[:, 1]) < params.max_grid_height_px
    return (np.concatenate([boxes, zb[short]]).astype(np.float32),
            np.concatenate([scores, zoom_scores[short] * params.score_factor]).astype(np.float32))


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
            inside = (cx >= 0) & (cx < ww) & (cy >= 0) & (cy < wh) & np.isfinite(s)
            boxes.append(b[inside] + np.array([x0, y0, x0, y0], np.float32))
            scores.append(s[inside])
        if not boxes:
            return np.zeros((0, 4), np.float32), np.zeros(0, np.float32)
        return np.concatenate(boxes).astype(np.float32), np.concatenate(scores).astype(np.float32)
