"""Inputs of the learned detector: every modality on one grid, the RGB camera's, scaled.

The grid is the RGB image resized (aspect kept, centred, padded) to ``input_hw`` (320x240 for
the default 640x480 camera: an exact halving, no padding). On it:
- RGB: the resized image (``cv2.INTER_AREA`` when shrinking), ImageNet-normalised, 3 channels.
- LiDAR: points projected with the grid's intrinsics (``project_lidar_to_depth``), nearest return
  per pixel, as 2 channels: ``clip(ln(depth_m / lidar_log_ref_m) / lidar_log_scale, -1, 1)``
  where valid (0 elsewhere) and the validity mask. Full frames span 1-60 m, so the crop
  convention (median-relative, +-2 m) would clip most of the scene; log depth keeps near and
  far people apart at the same relative resolution.
- LiDAR height (optional, ``lidar_height_on_grid``; a network trained with ``lidar_height``): each return's
  height above the local ground (the LiDAR detector's ground grid, ``LidarClusterParams.ground_heights``) on the
  pixel its return wins, as a third channel ``clip(height_m / LIDAR_HEIGHT_SCALE_M, -0.5, 1.5)`` (0 where no
  return): depth alone tells a body lying on the ground from the ground behind it only by its edge.
- IR: the thermal image warped onto the grid by the homography of a fronto-parallel plane at
  ``ir_plane_depth_m`` in front of the RGB camera, then IR-normalised, 1 channel. The two
  cameras are centimetres apart, so the parallax left is ``f_grid * baseline * |1/d - 1/d_plane|``
  (6 cm at 6 m: 4.6 px at 2 m, 1.7 px at 25 m on the 320-wide grid, under half an output cell).
  Grid pixels the IR camera does not see are ``ir_fill`` (mid-grey, 0 after normalisation).

Pixel convention everywhere: centres at integer coordinates; a grid pixel x_in maps to image
``(x_in - left + 0.5) / scale_x - 0.5`` (what ``cv2.resize`` does).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import cv2
import numpy as np

from edgemesh.detect.lidar_cluster import LidarClusterParams
from edgemesh.errors import InputError, ManifestError
from edgemesh.vision.lidar_projection import DepthProjection, project_lidar_to_depth
from edgemesh.vision.normalise import DEFAULT_NORMALISATION, Normalisation, normalise_ir, normalise_rgb


def spec_fields(cls: type, d: Any, what: str) -> dict[str, Any]:
    """A copy of ``d`` when its keys are exactly the fields of the dataclass ``cls``; else ManifestError."""
    expected = set(asdict(cls()))
    if not isinstance(d, dict) or set(d) != expected:
        got = sorted(d) if isinstance(d, dict) else type(d).__name__
        raise ManifestError(f"{what}: expected keys {sorted(expected)}, got {got}")
    return dict(d)


@dataclass(frozen=True)
class DetectorInputSpec:
    """What the detector graphs were trained on; written to the manifest's ``detector`` block."""

    input_hw: tuple[int, int] = (240, 320)  # (H, W) of the grid every modality is drawn on
    lidar_log_ref_m: float = 8.0  # depth mapped to 0 in the LiDAR channel (mid-range of 2-25 m)
    lidar_log_scale: float = math.log(8.0)  # ln-depth span to +-1: 1 m .. 64 m; wider loses near detail
    ir_plane_depth_m: float = 6.0  # depth of the plane the IR warp is exact at: sets where parallax is zero
    ir_fill: int = 128  # grey level of grid pixels the IR camera does not see (0 after normalisation)
    rgb_pad: int = 0  # grey level of letterbox padding (none for 4:3 cameras at 320x240)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["input_hw"] = list(self.input_hw)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> DetectorInputSpec:
        v = spec_fields(cls, d, "detector input spec")
        v["input_hw"] = tuple(int(x) for x in v["input_hw"])
        return cls(**v)


@dataclass(frozen=True)
class InputGrid:
    """How an image of ``image_hw`` lies on the input grid: per-axis scale and (left, top) padding."""

    image_hw: tuple[int, int]
    input_hw: tuple[int, int]
    scale_xy: tuple[float, float]
    left: int
    top: int

    @classmethod
    def fit(cls, image_hw: tuple[int, int], input_hw: tuple[int, int]) -> InputGrid:
        """Aspect-keeping fit of ``image_hw`` into ``input_hw``, centred."""
        h, w = int(image_hw[0]), int(image_hw[1])
        in_h, in_w = int(input_hw[0]), int(input_hw[1])
        if min(h, w, in_h, in_w) <= 0:
            raise InputError(f"input grid: expected positive sizes, got image {image_hw} input {input_hw}")
        s = min(in_w / w, in_h / h)
        new_w, new_h = max(1, round(w * s)), max(1, round(h * s))
        return cls((h, w), (in_h, in_w), (new_w / w, new_h / h), (in_w - new_w) // 2, (in_h - new_h) // 2)

    @property
    def resized_wh(self) -> tuple[int, int]:
        return round(self.image_hw[1] * self.scale_xy[0]), round(self.image_hw[0] * self.scale_xy[1])

    def affine(self) -> np.ndarray:
        """(3, 3) image pixels -> grid pixels (homogeneous)."""
        sx, sy = self.scale_xy
        return np.array([[sx, 0.0, 0.5 * sx - 0.5 + self.left], [0.0, sy, 0.5 * sy - 0.5 + self.top], [0, 0, 1.0]])

    def intrinsics(self, K: np.ndarray) -> np.ndarray:
        """The grid's K (3, 3) for the image camera's K (3, 3)."""
        return self.affine() @ np.asarray(K, dtype=np.float64)

    def boxes_to_image(self, box_xyxy: np.ndarray) -> np.ndarray:
        """Boxes (N, 4) from grid pixels to image pixels, clipped to the image (float32)."""
        sx, sy = self.scale_xy
        b = np.asarray(box_xyxy, dtype=np.float64).reshape(-1, 4)
        x = (b[:, [0, 2]] - self.left + 0.5) / sx - 0.5
        y = (b[:, [1, 3]] - self.top + 0.5) / sy - 0.5
        h, w = self.image_hw
        out = np.stack([x[:, 0], y[:, 0], x[:, 1], y[:, 1]], axis=1)
        out[:, [0, 2]] = np.clip(out[:, [0, 2]], -0.5, w - 0.5)
        out[:, [1, 3]] = np.clip(out[:, [1, 3]], -0.5, h - 0.5)
        return out.astype(np.float32)

    def boxes_to_grid(self, box_xyxy: np.ndarray) -> np.ndarray:
        """Boxes (N, 4) from image pixels to grid pixels (float32)."""
        A = self.affine()
        b = np.asarray(box_xyxy, dtype=np.float64).reshape(-1, 4)
        return np.stack([b[:, 0] * A[0, 0] + A[0, 2], b[:, 1] * A[1, 1] + A[1, 2],
                         b[:, 2] * A[0, 0] + A[0, 2], b[:, 3] * A[1, 1] + A[1, 2]], axis=1).astype(np.float32)


def rgb_on_grid(rgb: np.ndarray, grid: InputGrid, pad: int) -> np.ndarray:
    """RGB image (H, W, 3) uint8 -> (h, w, 3) uint8 on the grid."""
    img = np.asarray(rgb)
    if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8 or img.shape[:2] != grid.image_hw:
        raise InputError(f"rgb: expected {grid.image_hw + (3,)} uint8, got {img.shape} {img.dtype}")
    new_w, new_h = grid.resized_wh
    shrink = new_w < img.shape[1]
    resized = cv2.resize(img, (new_w, new_h), interpolation=cv2.INTER_AREA if shrink else cv2.INTER_LINEAR)
    in_h, in_w = grid.input_hw
    return cv2.copyMakeBorder(resized, grid.top, in_h - new_h - grid.top, grid.left, in_w - new_w - grid.left,
                              cv2.BORDER_CONSTANT, value=(pad, pad, pad))


def lidar_projection_on_grid(points: np.ndarray, T_lidar_to_cam: np.ndarray, rgb_K: np.ndarray,
                             grid: InputGrid) -> DepthProjection:
    """LiDAR points (N, 3|4) projected onto the grid: sparse depth (h, w) and the point that won each pixel."""
    return project_lidar_to_depth(points, T_lidar_to_cam, grid.intrinsics(rgb_K), grid.input_hw)


def lidar_on_grid(points: np.ndarray, T_lidar_to_cam: np.ndarray, rgb_K: np.ndarray, grid: InputGrid) -> np.ndarray:
    """LiDAR points (N, 3|4) -> sparse depth (h, w) float32 on the grid, 0 = no return."""
    return lidar_projection_on_grid(points, T_lidar_to_cam, rgb_K, grid).depth_m


LIDAR_HEIGHT_SCALE_M = 2.0  # height above ground mapped to 1 in the height channel (a standing adult's)


def lidar_height_on_grid(points: np.ndarray, projection: DepthProjection,
                         ground: LidarClusterParams = LidarClusterParams()) -> np.ndarray:
    """LiDAR points (N, 3|4), LiDAR frame with z up, and their ``lidar_projection_on_grid`` -> (h, w) float32: the
    height above the local ground of the return that won each pixel, 0 where none (and beyond the ground grid)."""
    won = projection.point_index >= 0
    out = np.zeros(projection.depth_m.shape, np.float32)
    if won.any():  # the ground from every return (those beside a body too), read at the winners
        xyz = np.ascontiguousarray(np.asarray(points, np.float32)[:, :3].T)
        height = ground.ground_heights(xyz)[projection.point_index[won]]
        out[won] = np.where(np.isfinite(height), height, 0.0)
    return out


def normalise_lidar_height(height_m: np.ndarray, depth_m: np.ndarray) -> np.ndarray:
    """Heights above ground (B, h, w) or (h, w) and the depth grid they go with -> (B, 1, h, w) float32."""
    h = np.asarray(height_m, np.float32)
    d = np.asarray(depth_m, np.float32)
    if h.shape != d.shape:
        raise InputError(f"lidar height: expected the depth grid's shape {d.shape}, got {h.shape}")
    h, d = (h[None], d[None]) if h.ndim == 2 else (h, d)
    return np.where(d > 0, np.clip(h / LIDAR_HEIGHT_SCALE_M, -0.5, 1.5), 0.0).astype(np.float32)[:, None]


def ir_homography(ir_K: np.ndarray, T_rgb_to_ir: np.ndarray, rgb_K: np.ndarray, grid: InputGrid,
                  plane_depth_m: float) -> np.ndarray:
    """(3, 3) grid pixels -> IR pixels through the plane z = plane_depth_m of the RGB camera."""
    T = np.asarray(T_rgb_to_ir, dtype=np.float64)
    n = np.array([[0.0, 0.0, 1.0]])
    H = np.asarray(ir_K, np.float64) @ (T[:3, :3] + T[:3, 3:4] @ n / plane_depth_m) @ np.linalg.inv(grid.intrinsics(rgb_K))
    return H / H[2, 2]


def ir_on_grid(ir: np.ndarray, H_grid_to_ir: np.ndarray, grid: InputGrid, fill: int) -> np.ndarray:
    """IR image (Hi, Wi) uint8 -> (h, w) uint8 on the grid (``fill`` where the IR camera sees nothing)."""
    img = np.asarray(ir)
    if img.ndim != 2 or img.dtype != np.uint8:
        raise InputError(f"ir: expected (H, W) uint8, got {img.shape} {img.dtype}")
    in_h, in_w = grid.input_hw
    return cv2.warpPerspective(img, H_grid_to_ir, (in_w, in_h), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                               borderMode=cv2.BORDER_CONSTANT, borderValue=int(fill))


def normalise_lidar_log(depth_m: np.ndarray, spec: DetectorInputSpec) -> np.ndarray:
    """Sparse depth (B, h, w) or (h, w), 0 = none -> (B, 2, h, w) float32: log depth, validity."""
    d = np.asarray(depth_m, dtype=np.float32)
    d = d[None] if d.ndim == 2 else d
    if d.ndim != 3:
        raise InputError(f"lidar depth: expected (h, w) or (B, h, w), got {np.shape(depth_m)}")
    out = np.zeros((d.shape[0], 2) + d.shape[1:], dtype=np.float32)
    valid = np.isfinite(d) & (d > 0)
    b, y, x = np.nonzero(valid)  # sparse: the log runs on the returns only
    rel = np.log(d[b, y, x] * (1.0 / spec.lidar_log_ref_m)) * (1.0 / spec.lidar_log_scale)
    out[b, 0, y, x] = np.clip(rel, -1.0, 1.0)
    out[:, 1] = valid
    return out


def network_inputs(rgb: np.ndarray | None, lidar_depth_m: np.ndarray | None, ir: np.ndarray | None,
                   spec: DetectorInputSpec, norm: Normalisation = DEFAULT_NORMALISATION,
                   lidar_height_m: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Grid images (B, h, w[, 3]) uint8 / float depth -> float32 tensors by modality name, absent ones left out;
    with ``lidar_height_m`` (a network trained with the height channel) the LiDAR tensor has it third."""
    out = {}
    if rgb is not None:
        out["rgb"] = normalise_rgb(rgb, norm)
    if lidar_depth_m is not None:
        out["lidar"] = normalise_lidar_log(lidar_depth_m, spec)
        if lidar_height_m is not None:
            out["lidar"] = np.concatenate([out["lidar"], normalise_lidar_height(lidar_height_m, lidar_depth_m)], axis=1)
    if ir is not None:
        out["ir"] = normalise_ir(ir, norm)
    return out
