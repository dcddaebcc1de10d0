"""One labelled person -> one training sample (the dict of arrays of docs/ARCHITECTURE.md
"Training samples", keys ``world.samples.ARRAY_KEYS``), cut with the runtime's crop code
(``edgemesh.vision``) exactly as the runtime will cut it: no jitter, the annotated box."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edgemesh.body.rotations import matrix_to_axis_angle
from edgemesh.vision.crop import (crop_box_from_xyxy, crop_image, crop_intrinsics, normalise_crop_points)
from edgemesh.vision.lidar_projection import project_lidar_to_depth, project_points
from edgemesh_export.world.sample_crops import CropConfig

NO_POSTURE = -1  # real datasets carry no posture class (meta posture_names is empty)


@dataclass(frozen=True)
class MeshLabel:
    """A person's SMPL label in the RGB camera frame: ``rotmat`` (24,3,3), ``betas`` (10,),
    ``transl_cam`` (3,), ``joints_cam`` (24,3)."""

    rotmat: np.ndarray
    betas: np.ndarray
    transl_cam: np.ndarray
    joints_cam: np.ndarray


@dataclass(frozen=True)
class SensorCrops:
    """What one frame offers besides RGB: ``ir`` (H, W) uint8 pixel-aligned with RGB (LLVIP),
    ``points_lidar`` (N, 3|4) with ``T_lidar_to_cam`` (4, 4) (STCrowd)."""

    ir: np.ndarray | None = None
    points_lidar: np.ndarray | None = None
    T_lidar_to_cam: np.ndarray | None = None


def inside_image(image_hw: tuple[int, int], center: np.ndarray, size: np.ndarray, crop_hw: tuple[int, int]) -> np.ndarray:
    """(h, w) bool: crop pixels that fall inside the full image."""
    ones = np.ones(image_hw, np.uint8)
    return crop_image(ones, center, size, crop_hw, interpolation=cv2.INTER_NEAREST) > 0


def training_sample(rgb: np.ndarray, K: np.ndarray, box_xyxy: np.ndarray, label: MeshLabel, crop: CropConfig,
                    sensors: SensorCrops, occlusion: int, lidar_point_count: int, night: bool) -> dict[str, np.ndarray]:
    """rgb (H, W, 3) uint8 RGB, K (3, 3), box_xyxy (4,) -> one sample's arrays."""
    hw = crop.crop_hw
    center, size = crop_box_from_xyxy(box_xyxy, hw, crop.box_scale)
    crop_K = crop_intrinsics(K, center, size, hw)
    rgb_crop = crop_image(rgb, center, size, hw)
    depth = np.zeros(hw, np.float32)
    if sensors.points_lidar is not None:
        depth = project_lidar_to_depth(sensors.points_lidar, sensors.T_lidar_to_cam, crop_K, hw).depth_m
        depth = depth * inside_image(rgb.shape[:2], center, size, hw)
    ir_crop = np.zeros(hw, np.uint8) if sensors.ir is None else crop_image(sensors.ir, center, size, hw)
    joints_2d = project_points(label.joints_cam.astype(np.float64), crop_K)
    return {
        "rgb": rgb_crop,
        "ir": ir_crop,
        "lidar_depth_m": depth.astype(np.float16),
        "available": np.array([True, bool((depth > 0).any()), sensors.ir is not None]),
        "pose_aa": matrix_to_axis_angle(label.rotmat.astype(np.float32)).astype(np.float32),
        "betas": label.betas.astype(np.float32),
        "transl_cam": label.transl_cam.astype(np.float32),
        "joints_cam": label.joints_cam.astype(np.float32),
        "joints_2d_crop": normalise_crop_points(joints_2d, hw).astype(np.float32),
        "crop_K": crop_K.astype(np.float32),
        "box_xyxy": np.asarray(box_xyxy, np.float32),
        "ir_crop_K": (crop_K if sensors.ir is not None else np.zeros((3, 3))).astype(np.float32),
        "ir_box_xyxy": np.asarray(box_xyxy if sensors.ir is not None else np.zeros(4), np.float32),
        "night": np.bool_(night),
        "posture": np.int8(NO_POSTURE),
        "occlusion": np.int8(occlusion),
        "visible_fraction": np.float32(np.nan),
        "lidar_point_count": np.int32(lidar_point_count),
    }
