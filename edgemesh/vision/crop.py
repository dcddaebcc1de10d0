"""Person crops: boxes, affine warps and the intrinsics of a crop (HMR 2.0 style).

A crop is given by a centre ``(cx, cy)`` and a size ``(w, h)`` in full-image pixels, with
``w / h`` equal to the output aspect ``W / H``. Pixel centres sit at integer coordinates, so
crop pixel ``(u', v')`` and image pixel ``(u, v)`` relate by
``u' = (W / w) * (u - cx) + (W - 1) / 2`` (same for v). Everything is batched over leading
axes where the docstring says so.
"""

from __future__ import annotations

import cv2
import numpy as np

from edgemesh.errors import InputError

# HMR 2.0 enlarges the detector box before cropping so the whole body and some context fit.
DEFAULT_BOX_SCALE = 1.2


def _as_hw(out_hw: tuple[int, int]) -> tuple[int, int]:
    if len(out_hw) != 2 or int(out_hw[0]) <= 0 or int(out_hw[1]) <= 0:
        raise InputError(f"out_hw: expected (H, W) with positive sizes, got {tuple(out_hw)}")
    return int(out_hw[0]), int(out_hw[1])


def crop_box_from_xyxy(
    box_xyxy: np.ndarray, aspect_hw: tuple[int, int] = (256, 192), scale: float = DEFAULT_BOX_SCALE
) -> tuple[np.ndarray, np.ndarray]:
    """Crop centre and size for a person box: centre it, enlarge by ``scale``, extend to the aspect.

    box_xyxy: (..., 4) x0, y0, x1, y1 in pixels. aspect_hw: (H, W) of the crop.
    Returns center_xy (..., 2) and size_wh (..., 2) float32, with size_w / size_h = W / H.
    """
    box = np.asarray(box_xyxy, dtype=np.float64)
    if box.shape[-1:] != (4,):
        raise InputError(f"box_xyxy: expected (..., 4), got {box.shape}")
    if scale <= 0:
        raise InputError(f"scale: expected > 0, got {scale}")
    out_h, out_w = _as_hw(aspect_hw)
    center = 0.5 * (box[..., :2] + box[..., 2:])
    wh = np.abs(box[..., 2:] - box[..., :2]) * scale
    aspect = out_w / out_h  # width over height of the crop
    w = np.maximum(wh[..., 0], wh[..., 1] * aspect)
    w = np.maximum(w, 1.0)  # a degenerate box still gives a one-pixel crop
    size = np.stack([w, w / aspect], axis=-1)
    return center.astype(np.float32), size.astype(np.float32)


def crop_affine(center_xy: np.ndarray, size_wh: np.ndarray, out_hw: tuple[int, int]) -> np.ndarray:
    """The affine map from image pixels to crop pixels.

    center_xy, size_wh: (..., 2). Returns (..., 2, 3) float64: ``[u', v'] = A @ [u, v, 1]``.
    """
    out_h, out_w = _as_hw(out_hw)
    center = np.asarray(center_xy, dtype=np.float64)
    size = np.asarray(size_wh, dtype=np.float64)
    if center.shape[-1:] != (2,) or size.shape[-1:] != (2,):
        raise InputError(f"center_xy, size_wh: expected (..., 2), got {center.shape} and {size.shape}")
    if np.any(size <= 0):
        raise InputError(f"size_wh: expected positive sizes, got min {size.min()}")
    center, size = np.broadcast_arrays(center, size)
    sx = out_w / size[..., 0]
    sy = out_h / size[..., 1]
    affine = np.zeros(center.shape[:-1] + (2, 3), dtype=np.float64)
    affine[..., 0, 0] = sx
    affine[..., 0, 2] = (out_w - 1) / 2.0 - sx * center[..., 0]
    affine[..., 1, 1] = sy
    affine[..., 1, 2] = (out_h - 1) / 2.0 - sy * center[..., 1]
    return affine


def crop_intrinsics(K: np.ndarray, center_xy: np.ndarray, size_wh: np.ndarray, out_hw: tuple[int, int]) -> np.ndarray:
    """Intrinsics of the crop: the crop's affine applied after K.

    K: (3, 3); center_xy, size_wh: (..., 2). Returns (..., 3, 3) float64.
    """
    K = np.asarray(K, dtype=np.float64)
    if K.shape != (3, 3):
        raise InputError(f"K: expected (3, 3), got {K.shape}")
    affine = crop_affine(center_xy, size_wh, out_hw)
    full = np.zeros(affine.shape[:-2] + (3, 3), dtype=np.float64)
    full[..., :2, :] = affine
    full[..., 2, 2] = 1.0
    return full @ K  # (..., 3, 3) @ (3, 3)


def transform_points(points_xy: np.ndarray, affine: np.ndarray) -> np.ndarray:
    """Apply a (2, 3) affine to points (..., 2); returns float64 (..., 2)."""
    points = np.asarray(points_xy, dtype=np.float64)
    affine = np.asarray(affine, dtype=np.float64)
    return points @ affine[..., :2].T + affine[..., 2]


def normalise_crop_points(points_crop_px: np.ndarray, out_hw: tuple[int, int]) -> np.ndarray:
    """Crop pixels (..., 2) to HMR 2.0's [-0.5, 0.5] range: ``x / W - 0.5``, ``y / H - 0.5``."""
    out_h, out_w = _as_hw(out_hw)
    points = np.asarray(points_crop_px, dtype=np.float64)
    return points / np.array([out_w, out_h], dtype=np.float64) - 0.5


def crop_image(
    image: np.ndarray,
    center_xy: np.ndarray,
    size_wh: np.ndarray,
    out_hw: tuple[int, int],
    interpolation: int = cv2.INTER_LINEAR,
    border_value: float = 0.0,
) -> np.ndarray:
    """Cut one crop out of ``image`` (H, W) or (H, W, C); returns (out_H, out_W[, C]), same dtype.

    Pixels outside the image get ``border_value``. Use ``cv2.INTER_NEAREST`` for depth images.
    """
    image = np.asarray(image)
    if image.ndim not in (2, 3) or image.shape[0] == 0 or image.shape[1] == 0:
        raise InputError(f"image: expected (H, W) or (H, W, C) with H, W > 0, got {image.shape}")
    out_h, out_w = _as_hw(out_hw)
    affine = crop_affine(center_xy, size_wh, out_hw)
    if affine.shape != (2, 3):
        raise InputError(f"crop_image takes one box: expected center (2,), got affine {affine.shape}")
    channels = image.shape[2] if image.ndim == 3 else 1
    crop = cv2.warpAffine(
        image,
        affine,
        (out_w, out_h),
        flags=interpolation,
        borderMode=cv2.BORDER_CONSTANT,
        borderValue=(border_value,) * min(channels, 4),
    )
    return crop.reshape((out_h, out_w) + image.shape[2:])  # cv2 drops a trailing channel of 1


def crop_images(
    image: np.ndarray,
    centers_xy: np.ndarray,
    sizes_wh: np.ndarray,
    out_hw: tuple[int, int],
    interpolation: int = cv2.INTER_LINEAR,
    border_value: float = 0.0,
) -> np.ndarray:
    """Several crops of one image. centers_xy, sizes_wh: (N, 2). Returns (N, out_H, out_W[, C])."""
    centers = np.asarray(centers_xy, dtype=np.float64).reshape(-1, 2)
    sizes = np.asarray(sizes_wh, dtype=np.float64).reshape(-1, 2)
    if len(centers) != len(sizes):
        raise InputError(f"centers_xy and sizes_wh: expected the same N, got {len(centers)} and {len(sizes)}")
    out_h, out_w = _as_hw(out_hw)
    image = np.asarray(image)
    shape = (len(centers), out_h, out_w) + tuple(image.shape[2:])
    crops = np.empty(shape, dtype=image.dtype)
    for i in range(len(centers)):
        crops[i] = crop_image(image, centers[i], sizes[i], out_hw, interpolation, border_value)
    return crops
