"""Person-centred training crops of one scene, made with the runtime's crop code.

Each modality is rendered straight at crop resolution with the crop's intrinsics
(``edgemesh.vision.crop.crop_intrinsics``) instead of cropping a full frame. Where a person
covers fewer sensor pixels than the crop has, the crop is rendered at the sensor's own
resolution and upsampled, so far people look as soft as they would in a real crop. Pixels of
the crop outside the sensor image are black, as the runtime's ``crop_image`` pads them. The
LiDAR scan is cast once per scene and projected into each crop with
``edgemesh.vision.lidar_projection.project_lidar_to_depth`` and the crop's K.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh.vision.crop import crop_affine, crop_box_from_xyxy, crop_intrinsics, normalise_crop_points, transform_points
from edgemesh.vision.lidar_projection import project_lidar_to_depth
from edgemesh_export.world.camera_render import View, render_ir, render_rgb
from edgemesh_export.world.groundtruth import box_of, occlusion_level, project, visibility
from edgemesh_export.world.lidar_scan import LidarScan
from edgemesh_export.world.people import to_camera
from edgemesh_export.world.rig import Camera, Rig, invert_rigid
from edgemesh_export.world.scene import Scene


@dataclass(frozen=True)
class CropConfig:
    crop_hw: tuple[int, int] = (128, 96)  # (H, W) of every modality's crop (tiny model)
    box_scale: float = 1.2  # crop_box_from_xyxy enlargement, as the runtime uses
    jitter_scale: float = 0.08  # 1-sigma relative crop size jitter (detector box noise)
    jitter_shift: float = 0.05  # 1-sigma crop centre shift as a fraction of the crop size
    min_visible_fraction: float = 0.15  # people hidden more than this in RGB are not sampled
    min_box_side_px: float = 16.0  # people whose RGB box is smaller than this on both sides are not sampled


@dataclass(frozen=True)
class Crop:
    center: np.ndarray  # (2,) full-image pixels
    size: np.ndarray  # (2,) full-image pixels
    K: np.ndarray  # (3, 3) intrinsics at crop resolution
    affine: np.ndarray  # (2, 3) full image -> crop pixels


def make_crop(box: np.ndarray, camera: Camera, config: CropConfig, rng: np.random.Generator) -> Crop:
    center, size = crop_box_from_xyxy(box, config.crop_hw, config.box_scale)
    size = size * float(np.exp(rng.normal(0.0, config.jitter_scale)))
    center = center + rng.normal(0.0, config.jitter_shift, 2) * size
    K = crop_intrinsics(camera.K, center, size, config.crop_hw)
    return Crop(center.astype(np.float64), size.astype(np.float64), K, crop_affine(center, size, config.crop_hw))


def _inside_sensor(crop: Crop, camera: Camera, hw: tuple[int, int]) -> np.ndarray:
    """(h, w) bool: which pixels of a render of the crop at size hw fall inside the sensor image."""
    h, w = hw
    sx, sy = crop.size[0] / w, crop.size[1] / h  # sensor px per render px
    u = crop.center[0] + (np.arange(w) - (w - 1) / 2) * sx
    v = crop.center[1] + (np.arange(h) - (h - 1) / 2) * sy
    inside_u = (u >= -0.5) & (u < camera.width - 0.5)
    inside_v = (v >= -0.5) & (v < camera.height - 0.5)
    return inside_v[:, None] & inside_u[None, :]


def render_crop(
    scene: Scene,
    camera: Camera,
    crop: Crop,
    config: CropConfig,
    rng: np.random.Generator,
    kind: str,
    person_object: int,
    box: np.ndarray,
    measure_visibility: bool = True,
) -> tuple[np.ndarray, float]:
    """Render one modality's crop (kind "rgb" or "ir"). Returns (image at crop_hw, visible fraction,
    NaN unless ``measure_visibility``)."""
    H, W = config.crop_hw
    native = min(1.0, crop.size[1] / H)  # sensor px per crop px, capped: never render above crop size
    hw = (max(4, int(round(H * native))), max(3, int(round(W * native))))
    K = crop_intrinsics(camera.K, crop.center, crop.size, hw)
    view = View(K, camera.T_world_from_cam, hw, pixel_scale=hw[0] / crop.size[1])
    out = render_rgb(scene, view, rng) if kind == "rgb" else render_ir(scene, view, rng)
    visible = float("nan")
    if measure_visibility:
        box_render = transform_points(box.reshape(2, 2), crop_affine(crop.center, crop.size, hw)).reshape(4)
        visible = visibility(scene, view, out.object_id, person_object, box_render).visible_fraction
    inside = _inside_sensor(crop, camera, hw)
    image = out.image * (inside[..., None] if out.image.ndim == 3 else inside)
    if hw != (H, W):
        image = cv2.resize(image, (W, H), interpolation=cv2.INTER_LINEAR)
    return image, visible


def person_sample(
    model: BodyModel, scene: Scene, rig: Rig, scan: LidarScan, index: int, config: CropConfig, rng: np.random.Generator
) -> dict | None:
    """One training sample (a dict of arrays, see docs/ARCHITECTURE.md) or None if unusable."""
    person = scene.people[index]
    obj = scene.person_object_id(index)
    rgb_view = View(rig.rgb.K, rig.rgb.T_world_from_cam, rig.rgb.hw)
    box = box_of(project(person.body.vertices, rgb_view)[0], rig.rgb.hw)
    if box is None or max(box[2] - box[0], box[3] - box[1]) < config.min_box_side_px:
        return None
    crop = make_crop(box, rig.rgb, config, rng)
    rgb, visible = render_crop(scene, rig.rgb, crop, config, rng, "rgb", obj, box)
    if visible < config.min_visible_fraction:
        return None
    ir_view = View(rig.ir.K, rig.ir.T_world_from_cam, rig.ir.hw)
    ir_box = box_of(project(person.body.vertices, ir_view)[0], rig.ir.hw)
    H, W = config.crop_hw
    if ir_box is not None:
        ir_crop = make_crop(ir_box, rig.ir, config, rng)
        ir, _ = render_crop(scene, rig.ir, ir_crop, config, rng, "ir", obj, ir_box, measure_visibility=False)
        ir_K, ir_box_out = ir_crop.K, ir_box
    else:
        ir, ir_K, ir_box_out = np.zeros((H, W), np.uint8), np.zeros((3, 3)), np.zeros(4)
    depth = project_lidar_to_depth(scan.points, rig.T_lidar_to_cam, crop.K, config.crop_hw).depth_m
    depth = depth * _inside_sensor(crop, rig.rgb, config.crop_hw)
    T_cw = invert_rigid(rig.rgb.T_world_from_cam)
    pose_cam, transl_cam = to_camera(model, person.body, T_cw)
    joints_cam = person.body.joints @ T_cw[:3, :3].T + T_cw[:3, 3]
    joints_2d = transform_points(project(person.body.joints, rgb_view)[0], crop.affine)
    if not np.isfinite(joints_2d).all():  # a joint behind the camera plane: no usable 2D target
        return None
    return {
        "rgb": rgb,
        "ir": ir,
        "lidar_depth_m": depth.astype(np.float16),
        "available": np.array([True, True, ir_box is not None]),
        "pose_aa": pose_cam.astype(np.float32),
        "betas": person.body.betas.astype(np.float32),
        "transl_cam": transl_cam.astype(np.float32),
        "joints_cam": joints_cam.astype(np.float32),
        "joints_2d_crop": normalise_crop_points(joints_2d, config.crop_hw).astype(np.float32),
        "crop_K": crop.K.astype(np.float32),
        "box_xyxy": box.astype(np.float32),
        "ir_crop_K": np.asarray(ir_K, np.float32),
        "ir_box_xyxy": np.asarray(ir_box_out, np.float32),
        "night": np.bool_(scene.lighting.night),
        "posture": person.posture,
        "occlusion": np.int8(occlusion_level(visible)),
        "visible_fraction": np.float32(visible),
        "lidar_point_count": np.int32(scan.count_on(obj)),
    }
