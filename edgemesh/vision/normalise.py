"""Per-modality input normalisation (docs/ARCHITECTURE.md, "Input normalisation").

- RGB: ``(x / 255 - mean) / std`` with ImageNet mean and std, channels first.
- IR: ``(x / 255 - mean) / std`` with mean 0.5 and std 0.25, one channel.
- LiDAR: two channels. Depth: ``clip((depth_m - ref_m) / depth_scale_m, -1, 1)`` on valid
  pixels, where ``ref_m`` is the median valid depth of the crop, 0 elsewhere; mask: 1 valid.
  With ``lidar_fill_px`` k > 1 the returns are first spread to their k x k neighbourhood, the
  nearest return winning (a min filter over depth), so that a sparse scan becomes a coarse depth
  silhouette a convolution can see; ``ref_m`` stays the median of the returns themselves.

The constants live in one frozen ``Normalisation``; the exporter writes ``to_dict()`` into
the manifest and the runtime rebuilds it with ``Normalisation.from_dict``. All functions are
batched: a leading batch axis is optional on input and always present on output.
"""

from __future__ import annotations

import functools
from dataclasses import asdict, dataclass

import cv2
import numpy as np

from edgemesh.errors import ConfigError, InputError


@dataclass(frozen=True)
class Normalisation:
    """Constants of the input normalisation."""

    rgb_mean: tuple[float, float, float] = (0.485, 0.456, 0.406)  # ImageNet, RGB order
    rgb_std: tuple[float, float, float] = (0.229, 0.224, 0.225)
    ir_mean: float = 0.5
    ir_std: float = 0.25
    # Metres of depth around the crop's median that map to [-1, 1]: a body is about 0.6 m deep,
    # wider keeps occluders distinguishable in front of it.
    lidar_depth_scale_m: float = 2.0
    lidar_clip: float = 1.0  # bound of the normalised depth channel
    # Window (pixels, odd) over which each return fills the empty pixels around it, nearest return
    # first; 0 or 1: returns only. Manifests written before this field existed mean 0.
    lidar_fill_px: int = 0

    def to_dict(self) -> dict:
        """Plain dict (lists, floats) for a manifest."""
        out = asdict(self)
        out["rgb_mean"] = list(self.rgb_mean)
        out["rgb_std"] = list(self.rgb_std)
        return out

    @classmethod
    def from_dict(cls, data: dict) -> Normalisation:
        """Rebuild from ``to_dict()``'s output; unknown or missing keys raise ConfigError
        (except ``lidar_fill_px``, absent from older manifests, which then means 0)."""
        expected = set(asdict(cls()).keys())
        data = {"lidar_fill_px": 0, **data}
        got = set(data.keys())
        if got != expected:
            raise ConfigError(
                f"normalisation: expected keys {sorted(expected)}, got missing {sorted(expected - got)}, "
                f"unknown {sorted(got - expected)}"
            )
        values = dict(data)
        for key in ("rgb_mean", "rgb_std"):
            if len(values[key]) != 3:
                raise ConfigError(f"normalisation.{key}: expected 3 values, got {values[key]}")
            values[key] = tuple(float(v) for v in values[key])
        for key in ("ir_mean", "ir_std", "lidar_depth_scale_m", "lidar_clip"):
            values[key] = float(values[key])
        fill = values["lidar_fill_px"]
        if isinstance(fill, bool) or not isinstance(fill, int) or fill < 0 or (fill > 1 and fill % 2 == 0):
            raise ConfigError(f"normalisation.lidar_fill_px: expected 0, 1 or an odd window in pixels, got {fill!r}")
        return cls(**values)


DEFAULT_NORMALISATION = Normalisation()


def _batched(images: np.ndarray, per_item_ndim: int, name: str, shape_text: str) -> np.ndarray:
    images = np.asarray(images)
    if images.ndim == per_item_ndim:
        images = images[None]
    if images.ndim != per_item_ndim + 1:
        raise InputError(f"{name}: expected {shape_text} or with a leading batch axis, got {images.shape}")
    return images


@functools.lru_cache(maxsize=8)
def _uint8_tables(norm: Normalisation) -> tuple[np.ndarray, np.ndarray]:
    """Look-up tables uint8 -> normalised float32: RGB (3, 256) per channel, IR (256,)."""
    levels = np.arange(256, dtype=np.float32)
    mean = np.asarray(norm.rgb_mean, dtype=np.float32)[:, None]
    scale = 1.0 / (255.0 * np.asarray(norm.rgb_std, dtype=np.float32))[:, None]
    rgb = (levels[None] - 255.0 * mean) * scale
    ir = (levels * (1.0 / 255.0) - norm.ir_mean) * (1.0 / norm.ir_std)
    return rgb.astype(np.float32), ir.astype(np.float32)


def normalise_rgb(rgb: np.ndarray, norm: Normalisation = DEFAULT_NORMALISATION) -> np.ndarray:
    """uint8 RGB (B, H, W, 3) or (H, W, 3) -> float32 (B, 3, H, W).

    uint8 input goes through a per-channel look-up table (a quarter of the arithmetic's time on a
    detector grid); other dtypes are normalised arithmetically, to the same values."""
    rgb = _batched(rgb, 3, "rgb", "(H, W, 3)")
    if rgb.shape[-1] != 3:
        raise InputError(f"rgb: expected 3 channels last, got {rgb.shape}")
    if rgb.dtype == np.uint8:
        table = _uint8_tables(norm)[0]
        planes = np.ascontiguousarray(rgb.transpose(0, 3, 1, 2))  # (B, 3, H, W) uint8: a cheap copy
        out = np.empty(planes.shape, dtype=np.float32)
        for c in range(3):
            np.take(table[c], planes[:, c], out=out[:, c])
        return out
    mean = np.asarray(norm.rgb_mean, dtype=np.float32)
    scale = 1.0 / (255.0 * np.asarray(norm.rgb_std, dtype=np.float32))
    out = (rgb.astype(np.float32) - 255.0 * mean) * scale  # (B, H, W, 3)
    return np.ascontiguousarray(out.transpose(0, 3, 1, 2))


def normalise_ir(ir: np.ndarray, norm: Normalisation = DEFAULT_NORMALISATION) -> np.ndarray:
    """uint8 IR (B, H, W) or (H, W) -> float32 (B, 1, H, W) (uint8 through a look-up table)."""
    ir = _batched(ir, 2, "ir", "(H, W)")
    if ir.dtype == np.uint8:
        return _uint8_tables(norm)[1][ir[:, None]]
    out = (ir.astype(np.float32) * (1.0 / 255.0) - norm.ir_mean) * (1.0 / norm.ir_std)
    return out[:, None]


def normalise_lidar(
    depth_m: np.ndarray, norm: Normalisation = DEFAULT_NORMALISATION
) -> tuple[np.ndarray, np.ndarray]:
    """Sparse depth (B, H, W) or (H, W), 0 = no return -> (x (B, 2, H, W) float32, ref_m (B,) float32).

    Channel 0 is the clipped depth relative to ``ref_m``, channel 1 the validity mask.
    ``ref_m`` is the median valid depth per crop, 0 for a crop with no return.
    """
    depth = _batched(depth_m, 2, "depth_m", "(H, W)").astype(np.float32)
    valid = np.isfinite(depth) & (depth > 0)
    masked = np.where(valid, depth, np.nan).reshape(len(depth), -1)
    has_any = valid.reshape(len(depth), -1).any(axis=1)
    ref = np.zeros(len(depth), dtype=np.float32)
    if has_any.any():
        ref[has_any] = np.nanmedian(masked[has_any], axis=1)
    if norm.lidar_fill_px > 1:
        depth, valid = fill_nearest_return(depth, valid, norm.lidar_fill_px)
    rel = (depth - ref[:, None, None]) * (1.0 / norm.lidar_depth_scale_m)
    rel = np.clip(rel, -norm.lidar_clip, norm.lidar_clip)
    out = np.stack([np.where(valid, rel, 0.0), valid], axis=1).astype(np.float32)
    return out, ref


_NO_RETURN = np.float32(1e9)  # stands for "no return" in the min filter (larger than any depth)


def fill_nearest_return(depth: np.ndarray, valid: np.ndarray, window: int) -> tuple[np.ndarray, np.ndarray]:
    """(B, H, W) depth and validity -> the same with every pixel taking the nearest (smallest)
    valid depth within the ``window`` x ``window`` square around it; pixels with no return in
    reach stay invalid."""
    kernel = np.ones((window, window), np.uint8)
    filled = np.empty_like(depth)
    for i in range(len(depth)):
        filled[i] = cv2.erode(np.where(valid[i], depth[i], _NO_RETURN), kernel,
                              borderType=cv2.BORDER_CONSTANT, borderValue=float(_NO_RETURN))
    reached = filled < _NO_RETURN
    return np.where(reached, filled, 0.0).astype(np.float32), reached
