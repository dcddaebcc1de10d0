"""Stage 6: SMPL decoding and the body's translation in the camera.

The graph's weak-perspective camera (s, tx, ty) belongs to a normalised crop camera whose
focal length is the manifest's ``crop.focal_px`` for the crop height (the training side's
``edgemesh_export.model.camera``): translation ``(tx, ty, 2 f / (crop_h s))`` there. HMR 2.0's
``cam_crop_to_full`` moves it into the full image; with the crop's own intrinsics
``crop_K`` (``crop_intrinsics`` of the full camera) that is ``cam_crop_to_full`` below, a
numpy twin of ``translation_in_camera`` (held equal to it by a test). When the person has a
LiDAR depth, the body is then slid along its viewing ray so its centre sits that depth
(plus the surface offset) from the camera: its image projection is unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.body.lbs import lbs
from edgemesh.body.model import BodyModel
from edgemesh.runtime.stages.params import MeshParams

# Smallest s used in tz = 2 f / (crop_h s): keeps the translation finite (the training side's MIN_CAM_SCALE).
MIN_CAM_SCALE = 0.05


def cam_crop_to_full(pred_cam: np.ndarray, crop_K: np.ndarray, focal_px: float, crop_hw: tuple[int, int]) -> np.ndarray:
    """Weak-perspective cameras (B,3) (s, tx, ty) and crop intrinsics (B,3,3) -> body translation
    (B,3) in the camera of the crop (metres). Depth scales by fx / focal_px; x, y shift by the
    real principal point's offset from the crop centre (normalised crop 0 is pixel W/2)."""
    cam = np.asarray(pred_cam, np.float64)
    K = np.asarray(crop_K, np.float64)
    s = np.maximum(cam[:, 0], MIN_CAM_SCALE)
    h, w = crop_hw
    tz = 2.0 * focal_px / (h * s)
    fx, fy, cx, cy = K[:, 0, 0], K[:, 1, 1], K[:, 0, 2], K[:, 1, 2]
    z = tz * fx / focal_px
    x = cam[:, 1] + (w / 2.0 - cx) * z / fx
    y = cam[:, 2] + (h / 2.0 - cy) * z / fy
    return np.stack([x, y, z], axis=-1)


def _centres(transl: np.ndarray, joints_body: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The joint centroid (B, 3) in the body frame and in the camera (with ``transl``)."""
    centre_body = joints_body.mean(axis=1).astype(np.float64)
    return centre_body, centre_body + transl


def refine_with_depth(transl: np.ndarray, joints_body: np.ndarray, depth_m: np.ndarray,
                      params: MeshParams, trusted: np.ndarray | None = None,
                      near_side: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Slide each body (B) along the ray through its joint centroid so the centroid's depth becomes
    ``depth_m + lidar_surface_offset_m`` (blended by ``lidar_refine_weight``), or, where ``near_side`` (B,)
    says the depth is the body's nearest point (where its box meets the ground: ``ground_contact``), so
    that its nearest joint sits at that depth; an image depth beyond
    ``max_image_depth_m`` takes LiDAR's depth whatever the ratio, or without LiDAR is pulled in to
    ``max_image_depth_m``. transl (B,3),
    joints_body (B,24,3) without translation, depth_m (B,) NaN = none -> (transl (B,3), refined (B,) bool)."""
    centre_body, centre = _centres(transl, joints_body)
    offset = np.full(len(centre), params.lidar_surface_offset_m)
    if near_side is not None:  # the centroid lies behind the nearest joint by their depth difference
        behind = centre_body[:, 2] - np.asarray(joints_body, np.float64)[:, :, 2].min(axis=1)
        offset = np.where(np.asarray(near_side, bool), behind, offset)
    target = np.asarray(depth_m, np.float64) + offset
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = target / centre[:, 2]
    in_front = centre[:, 2] > 0
    implausible = in_front & (centre[:, 2] > params.max_image_depth_m)  # an image estimate LiDAR should overrule
    agrees = (ratio > 1 / params.lidar_refine_max_ratio) & (ratio < params.lidar_refine_max_ratio)
    if trusted is not None:
        agrees = agrees | np.asarray(trusted, bool)
    ok = np.isfinite(ratio) & (target > 0) & in_front & (agrees | implausible)
    scale = np.where(ok, 1.0 + params.lidar_refine_weight * (ratio - 1.0), 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        pull_in = np.where(implausible & ~ok, params.max_image_depth_m / centre[:, 2], 1.0)
    return centre * (scale * pull_in)[:, None] - centre_body, ok


# Added to the joints' extent for the body's outline in the image: the head's top above the head
# joint and the soles below the ankles.
BODY_OUTLINE_MARGIN_M = 0.2


def size_depth(joints_body: np.ndarray, box_long_px: np.ndarray, fx_px: float) -> np.ndarray:
    """The depth (B,) at which each body's longest joint extent (plus BODY_OUTLINE_MARGIN_M) spans
    its box's longest side: fx * L / l. Exact for a body seen side-on; too far for one
    foreshortened along the view (it then spans fewer pixels)."""
    extent = np.ptp(np.asarray(joints_body, np.float64), axis=1).max(axis=1) + BODY_OUTLINE_MARGIN_M
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.asarray(box_long_px) > 0, fx_px * extent / np.asarray(box_long_px, np.float64), np.nan)


def size_fallback(transl: np.ndarray, joints_body: np.ndarray, sized_m: np.ndarray, params: MeshParams,
                  refined: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Slide a body in front of the camera and not ``refined`` by LiDAR along its ray to its size
    depth ``sized_m``: every such body with ``depth_without_lidar: size``; with ``model`` only one
    whose image-only depth is implausible (beyond ``max_image_depth_m``, or off its size depth by
    more than ``lidar_refine_max_ratio``) -> (transl (B,3), moved (B,) bool)."""
    centre_body, centre = _centres(transl, joints_body)
    z = centre[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = sized_m / z
    moved = np.isfinite(ratio) & (sized_m > 0) & (z > 0)
    if refined is not None:
        moved &= ~np.asarray(refined, bool)
    if params.depth_without_lidar == "model":
        r = params.lidar_refine_max_ratio
        moved &= (z > params.max_image_depth_m) | ~((ratio > 1 / r) & (ratio < r))
    return np.where(moved[:, None], centre * ratio[:, None] - centre_body, transl), moved


@dataclass(frozen=True)
class Decoded:
    """Q people: ``joints_cam`` (Q,24,3), ``cam_t`` (Q,3), ``vertices_cam`` (Q,V,3) or None,
    ``lidar_refined`` (Q,) bool, ``size_placed`` (Q,) bool: moved to its size depth
    (:func:`size_fallback`)."""

    joints_cam: np.ndarray
    cam_t: np.ndarray
    vertices_cam: np.ndarray | None
    lidar_refined: np.ndarray
    size_placed: np.ndarray


class Decoder:
    """``__call__(rotmat, betas, cam, crop_K, depth_m, trusted) -> Decoded`` in the box-space camera."""

    def __init__(self, body: BodyModel, focal_px: float, crop_hw: tuple[int, int], params: MeshParams,
                 return_vertices: bool = False) -> None:
        self.body, self.focal_px, self.crop_hw = body, focal_px, crop_hw
        self.params, self.return_vertices = params, return_vertices

    def __call__(self, rotmat: np.ndarray, betas: np.ndarray, cam: np.ndarray, crop_K: np.ndarray,
                 depth_m: np.ndarray, trusted: np.ndarray | None = None, box_long_px: np.ndarray | None = None,
                 fx_px: float | None = None, near_side: np.ndarray | None = None) -> Decoded:
        """``trusted`` and ``near_side`` as in :func:`refine_with_depth`; with ``box_long_px`` (Q,) and the full
        camera's ``fx_px``, :func:`size_fallback` sets the no-LiDAR estimate first, and LiDAR then
        refines that (its occluder check compares against the size depth, not a weak camera's)."""
        out = lbs(self.body, betas, rotmat, return_vertices=self.return_vertices)  # body frame, no translation
        transl = cam_crop_to_full(cam, crop_K, self.focal_px, self.crop_hw)
        placed = np.zeros(len(transl), bool)
        if box_long_px is not None and fx_px is not None:
            # The no-LiDAR estimate first, so that LiDAR's occluder check compares against it.
            sized = size_depth(out.joints, box_long_px, fx_px)
            transl, placed = size_fallback(transl, out.joints, sized, self.params)
        transl, refined = refine_with_depth(transl, out.joints, depth_m, self.params, trusted, near_side)
        placed &= ~refined
        transl = transl.astype(np.float32)
        vertices = None if out.vertices is None else out.vertices + transl[:, None]
        return Decoded(out.joints + transl[:, None], transl, vertices, refined, placed)
