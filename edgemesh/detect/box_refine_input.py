"""Inputs of the box refiner: a window around each detector box (square, or up to the spec's aspect), cut from full-resolution grids.

The learned detector sees the scene on a 320x240 grid, where a person lying 15 m away is a strip
6-12 px tall: it finds most of them but its box misses by more than IoU 0.5 allows
(edgemesh/models/detector/README.md). The refiner looks again at each box at the RGB camera's own
resolution and regresses a correction (``edgemesh.detect.box_refine``). Its inputs:

- full-resolution grids: the RGB image itself, the LiDAR projected into it (sparse depth) and the
  IR image warped onto it, exactly as ``edgemesh.detect.learned_input`` draws them on the
  detector's grid, with that grid at scale 1 (``full_res_grids``);
- per box a window centred on it, ``side = max(context * longer box side, min_side_px)`` square for the
  committed refiner; with ``max_window_aspect`` A > 1 each axis is ``context`` times the box's side along it,
  but at least the longer side over A (and ``min_side_px``), so a wide strip of a lying person keeps more of its
  rows in the crop. Rounded to whole pixels (``refine_windows``), cut with padding (the spec's fill values
  outside the image) and resized to ``crop_px`` square (``INTER_AREA`` when shrinking, linear when growing);
- normalised as the detector's inputs: RGB and IR by the normalisation constants, LiDAR as log
  depth plus validity (``normalise_lidar_log``) before the resize, so a shrunk window averages
  returns into a density.

Boxes and windows are in RGB image pixels, centres at integers (x1 y1 x2 y2; window x0 y0 side_x side_y:
it covers pixels x0 .. x0 + side_x - 1 and y0 .. y0 + side_y - 1).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import cv2
import numpy as np

from edgemesh.detect.learned_input import (DetectorInputSpec, InputGrid, ir_homography, ir_on_grid,
                                           normalise_lidar_log, spec_fields)
from edgemesh.errors import InputError, ManifestError
from edgemesh.vision.lidar_projection import project_lidar_to_depth
from edgemesh.vision.normalise import DEFAULT_NORMALISATION, Normalisation, normalise_ir, normalise_rgb


@dataclass(frozen=True)
class RefinerSpec:
    """What the refiner graphs were trained on; the manifest's ``box_refiner`` block holds it."""

    crop_px: int = 64  # side of the square crop the network sees
    context: float = 2.0  # window side over the box's longer side: room for a box that is too small
    min_side_px: int = 32  # smallest window (image px): tiny boxes keep some surroundings
    delta_scale: tuple[float, float, float, float] = (0.1, 0.1, 0.2, 0.2)  # read-out units (the graph outputs deltas)
    max_log_size_change: float = 1.0  # |log w or h change| is clamped to this (x e at most)
    lidar: DetectorInputSpec = DetectorInputSpec()  # the detector's input spec: log-depth constants, fill values
    max_window_aspect: float = 1.0  # window's longer side over its shorter at most this (1: square windows)

    def __post_init__(self) -> None:
        if not self.max_window_aspect >= 1.0:
            raise ManifestError(f"box refiner spec: expected max_window_aspect >= 1 (1: square windows), "
                                f"got {self.max_window_aspect}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["delta_scale"] = list(self.delta_scale)
        d["lidar"] = self.lidar.to_dict()
        return d

    @classmethod
    def from_dict(cls, d: dict) -> RefinerSpec:
        if isinstance(d, dict):
            d = {"max_window_aspect": 1.0, **d}  # exports before session 30 cut square windows
        v = spec_fields(cls, d, "box refiner spec")
        v["max_window_aspect"] = float(v["max_window_aspect"])
        v["delta_scale"] = tuple(float(x) for x in v["delta_scale"])
        v["lidar"] = DetectorInputSpec.from_dict(v["lidar"])
        return cls(**v)


@dataclass(frozen=True)
class FullResGrids:
    """The sensors on the RGB camera's own pixel grid, or on a rectangle of it whose top-left image pixel
    is ``origin`` (x, y); a modality not given is None."""

    rgb: np.ndarray | None  # (H, W, 3) uint8
    lidar_depth_m: np.ndarray | None  # (H, W) float32 (or float16), 0 = no return
    ir: np.ndarray | None  # (H, W) uint8
    origin: tuple[int, int] = (0, 0)


def windows_roi(windows: np.ndarray, image_hw: tuple[int, int]) -> tuple[int, int, int, int]:
    """The image rectangle (x0, y0, x1, y1), end exclusive, that holds every window's pixels inside the image."""
    w = np.asarray(windows, np.int64).reshape(-1, 4)
    h_img, w_img = image_hw
    x0, y0 = max(int(w[:, 0].min()), 0), max(int(w[:, 1].min()), 0)
    x1, y1 = min(int((w[:, 0] + w[:, 2]).max()), w_img), min(int((w[:, 1] + w[:, 3]).max()), h_img)
    return x0, y0, max(x1, x0 + 1), max(y1, y0 + 1)


def full_res_grids(rgb: np.ndarray | None, points: np.ndarray | None, ir: np.ndarray | None, rgb_K: np.ndarray,
                   rgb_hw: tuple[int, int], T_lidar_to_cam: np.ndarray, ir_K: np.ndarray, T_rgb_to_ir: np.ndarray,
                   spec: DetectorInputSpec, roi: tuple[int, int, int, int] | None = None,
                   lidar_depth_m: np.ndarray | None = None) -> FullResGrids:
    """Sensor data -> ``FullResGrids`` by the detector's own drawing code at scale 1, on the image rectangle
    ``roi`` (x0, y0, x1, y1; None: the whole image). A rectangle holds the same values as the whole grid
    there: the LiDAR is projected and the IR warped straight into it (a shifted camera, a shifted homography).
    ``lidar_depth_m`` (H, W): the LiDAR's sparse depth image in the RGB camera when the caller has made it
    already (the runtime's depth stage), used in place of projecting ``points`` again."""
    h, w = int(rgb_hw[0]), int(rgb_hw[1])
    x0, y0, x1, y1 = (0, 0, w, h) if roi is None else (int(v) for v in roi)
    if not (0 <= x0 < x1 <= w and 0 <= y0 < y1 <= h):
        raise InputError(f"box refiner roi: expected 0 <= x0 < x1 <= {w} and 0 <= y0 < y1 <= {h}, got {roi}")
    if rgb is not None and tuple(np.shape(rgb)[:2]) != (h, w):
        raise InputError(f"box refiner rgb: expected {(h, w)} pixels, got {np.shape(rgb)}")
    grid = InputGrid.fit((h, w), (h, w))
    shift = np.array([[1.0, 0.0, -x0], [0.0, 1.0, -y0], [0.0, 0.0, 1.0]])  # image px -> rectangle px
    part = InputGrid((h, w), (y1 - y0, x1 - x0), (1.0, 1.0), 0, 0)
    if points is None:
        depth = None
    elif lidar_depth_m is not None:
        if tuple(np.shape(lidar_depth_m)) != (h, w):
            raise InputError(f"box refiner lidar depth: expected {(h, w)}, got {np.shape(lidar_depth_m)}")
        depth = lidar_depth_m[y0:y1, x0:x1]
    else:
        depth = project_lidar_to_depth(points, T_lidar_to_cam, shift @ grid.intrinsics(rgb_K), part.input_hw).depth_m
    ir_part = None
    if ir is not None:
        H = ir_homography(ir_K, T_rgb_to_ir, rgb_K, grid, spec.ir_plane_depth_m) @ np.linalg.inv(shift)
        ir_part = ir_on_grid(ir, H, part, spec.ir_fill)
    return FullResGrids(None if rgb is None else rgb[y0:y1, x0:x1], depth, ir_part, (x0, y0))


def refine_windows(box_xyxy: np.ndarray, spec: RefinerSpec) -> np.ndarray:
    """Boxes (N, 4) -> windows (N, 4) int64: x0, y0, side_x, side_y (image px; square where the spec's
    ``max_window_aspect`` is 1)."""
    b = np.asarray(box_xyxy, dtype=np.float64).reshape(-1, 4)
    cx, cy = (b[:, 0] + b[:, 2]) / 2, (b[:, 1] + b[:, 3]) / 2
    bw, bh = _sizes(b)
    shortest = np.maximum(bw, bh) / spec.max_window_aspect
    side_x = np.maximum(np.round(spec.context * np.maximum(bw, shortest)), spec.min_side_px)
    side_y = np.maximum(np.round(spec.context * np.maximum(bh, shortest)), spec.min_side_px)
    x0, y0 = np.round(cx - (side_x - 1) / 2), np.round(cy - (side_y - 1) / 2)
    return np.stack([x0, y0, side_x, side_y], axis=1).astype(np.int64)


def padded_window(image: np.ndarray, window: np.ndarray, fill: float) -> np.ndarray:
    """The pixels of one window (x0, y0, side_x, side_y) of an (H, W[, C]) array, ``fill`` where it leaves the
    array."""
    x0, y0, side_x, side_y = (int(v) for v in window)
    h, w = image.shape[:2]
    canvas = np.full((side_y, side_x) + image.shape[2:], fill, dtype=image.dtype)
    xa, ya, xb, yb = max(x0, 0), max(y0, 0), min(x0 + side_x, w), min(y0 + side_y, h)
    if xb > xa and yb > ya:
        canvas[ya - y0:yb - y0, xa - x0:xb - x0] = image[ya:yb, xa:xb]
    return canvas


def _resized(canvas: np.ndarray, size: int) -> np.ndarray:
    interp = cv2.INTER_AREA if max(canvas.shape[:2]) > size else cv2.INTER_LINEAR
    return cv2.resize(canvas, (size, size), interpolation=interp)


def cut_window(image: np.ndarray, window: np.ndarray, size: int, fill: float) -> np.ndarray:
    """One window of an (H, W[, C]) image, padded with ``fill``, resized to (size, size[, C])."""
    return _resized(padded_window(image, window, fill), size)


def lidar_window(depth_m: np.ndarray, window: np.ndarray, size: int, spec: DetectorInputSpec) -> np.ndarray:
    """One window of a sparse depth grid as (2, size, size) float32: log depth and validity, resized after
    normalising (a shrunk window averages the returns it holds; their density is the second channel)."""
    maps = normalise_lidar_log(padded_window(depth_m, window, 0.0), spec)[0].transpose(1, 2, 0)  # (side, side, 2)
    return np.ascontiguousarray(_resized(np.ascontiguousarray(maps), size).transpose(2, 0, 1))


def refiner_crops(grids: FullResGrids, windows: np.ndarray, spec: RefinerSpec, names: tuple[str, ...],
                  norm: Normalisation = DEFAULT_NORMALISATION) -> dict[str, np.ndarray]:
    """Normalised crops (N, C, crop, crop) float32 by modality name, for the modalities ``names``."""
    s, n = spec.crop_px, len(windows)
    windows = np.asarray(windows, np.int64).reshape(-1, 4) - np.array([grids.origin[0], grids.origin[1], 0, 0])
    out: dict[str, np.ndarray] = {}
    if "rgb" in names:
        if grids.rgb is None:
            raise InputError("box refiner: expected an rgb grid for the rgb crops, got none")
        pad = spec.lidar.rgb_pad
        crops = np.stack([cut_window(grids.rgb, win, s, pad) for win in windows]) if n else np.zeros((0, s, s, 3), np.uint8)
        out["rgb"] = normalise_rgb(crops, norm)
    if "lidar" in names:
        if grids.lidar_depth_m is None:
            raise InputError("box refiner: expected a lidar grid for the lidar crops, got none")
        depth = np.asarray(grids.lidar_depth_m)  # float16 frames stay so: only each window is converted
        crops = [lidar_window(depth, win, s, spec.lidar) for win in windows]
        out["lidar"] = np.stack(crops) if n else np.zeros((0, 2, s, s), np.float32)
    if "ir" in names:
        if grids.ir is None:
            raise InputError("box refiner: expected an ir grid for the ir crops, got none")
        crops = np.stack([cut_window(grids.ir, win, s, spec.lidar.ir_fill) for win in windows]) if n \
            else np.zeros((0, s, s), np.uint8)
        out["ir"] = normalise_ir(crops, norm)
    return out


def box_deltas(box_xyxy: np.ndarray, target_xyxy: np.ndarray, windows: np.ndarray) -> np.ndarray:
    """The deltas (N, 4) that take ``box_xyxy`` to ``target_xyxy``: centre shift over the window's side along
    each axis, log size ratio."""
    b = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    t = np.asarray(target_xyxy, np.float64).reshape(-1, 4)
    side = np.asarray(windows, np.float64).reshape(-1, 4)
    bw, bh = _sizes(b)
    tw, th = _sizes(t)
    dx = ((t[:, 0] + t[:, 2]) - (b[:, 0] + b[:, 2])) / (2 * side[:, 2])
    dy = ((t[:, 1] + t[:, 3]) - (b[:, 1] + b[:, 3])) / (2 * side[:, 3])
    return np.stack([dx, dy, np.log(tw / bw), np.log(th / bh)], axis=1).astype(np.float32)


def apply_deltas(box_xyxy: np.ndarray, deltas: np.ndarray, windows: np.ndarray, spec: RefinerSpec) -> np.ndarray:
    """Boxes (N, 4) moved by ``deltas`` (N, 4) (``box_deltas``'s inverse; size changes clamped) -> (N, 4) float32."""
    b = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    d = np.asarray(deltas, np.float64).reshape(-1, 4)
    if d.shape != b.shape or not np.isfinite(d).all():
        raise InputError(f"box refiner: expected finite deltas {b.shape}, got {d.shape}")
    side = np.asarray(windows, np.float64).reshape(-1, 4)
    lim = spec.max_log_size_change
    bw, bh = _sizes(b)
    w, h = bw * np.exp(np.clip(d[:, 2], -lim, lim)), bh * np.exp(np.clip(d[:, 3], -lim, lim))
    cx = (b[:, 0] + b[:, 2]) / 2 + d[:, 0] * side[:, 2]
    cy = (b[:, 1] + b[:, 3]) / 2 + d[:, 1] * side[:, 3]
    return np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], axis=1).astype(np.float32)


def _sizes(b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Widths and heights of boxes (N, 4), at least a pixel (a box is x2 - x1 wide)."""
    return np.maximum(b[:, 2] - b[:, 0], 1.0), np.maximum(b[:, 3] - b[:, 1], 1.0)
