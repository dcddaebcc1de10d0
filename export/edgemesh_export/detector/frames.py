"""One full training/evaluation frame of the world on the detector's input grid, with its truth.

RGB is rendered either at the grid's resolution straight away (``full_res=False``: 4x fewer rays,
for training) or at the sensor's and then put on the grid by the runtime's own code
(``full_res=True``: the held-out split, so evaluation sees exactly what the robot would).
IR is always rendered at its sensor resolution and warped by the runtime's code; the LiDAR is
scanned over the cameras' sector and projected by the runtime's code.

Per person (up to ``max_people``, padded): grid box, IR box, visible fractions, occlusion,
posture index, distance, LiDAR returns. On request the cheap runtime detectors run on the same
sensor data (``baselines``): LiDAR clusters and IR warm regions, and on full-resolution frames
OpenCV's HOG people detector where the installed OpenCV has it; boxes stored in grid pixels.
"""

from __future__ import annotations

import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh.detect.camera import CameraView
from edgemesh.detect.hog import HogDetector, HogParams, hog_available
from edgemesh.detect.ir_warm import IrWarmDetector, ir_box_depths, ir_boxes_to_rgb
from edgemesh.detect.learned_input import (DetectorInputSpec, InputGrid, ir_homography, ir_on_grid, lidar_height_on_grid,
                                           lidar_projection_on_grid, rgb_on_grid)
from edgemesh.detect.lidar_cluster import LidarClusterDetector
from edgemesh.modality import Modality
from edgemesh_export.world.camera_render import View, render_ir, render_rgb
from edgemesh_export.world.groundtruth import camera_truth
from edgemesh_export.world.lidar_scan import scan_lidar
from edgemesh_export.world.posture import POSTURES
from edgemesh_export.world.rig import Rig, invert_rigid
from edgemesh_export.world.scene import Scene

LIDAR_SECTOR_MARGIN_DEG = 12.0  # the scan covers the RGB field of view plus this on each side
MAX_BASELINE_BOXES = 16  # baseline detections kept per frame (best first)


def _person_arrays(scene: Scene, rig: Rig, views: dict[str, View], maps: dict[str, np.ndarray], scan,
                   grid: InputGrid, full_res: bool, max_people: int) -> dict[str, np.ndarray]:
    p = max_people
    out = {
        "gt_valid": np.zeros(p, bool), "gt_box": np.zeros((p, 4), np.float32), "gt_ir_box": np.zeros((p, 4), np.float32),
        "gt_ir_in_view": np.zeros(p, bool), "gt_visible": np.zeros(p, np.float32), "gt_ir_visible": np.zeros(p, np.float32),
        "gt_occlusion": np.zeros(p, np.int8), "gt_posture": np.zeros(p, np.int8), "gt_distance_m": np.zeros(p, np.float32),
        "gt_lidar_points": np.zeros(p, np.int32), "gt_in_image": np.zeros(p, np.float32),
    }
    T_cw = invert_rigid(rig.rgb.T_world_from_cam)
    for i, person in enumerate(scene.people[:p]):
        rgb = camera_truth(scene, i, views["rgb"], maps["rgb"], person.body.joints)
        if rgb["box_xyxy"] is None:
            continue  # not in the RGB image at all: no box to find
        ir = camera_truth(scene, i, views["ir"], maps["ir"], person.body.joints)
        box = np.asarray(rgb["box_xyxy"], np.float32)
        out["gt_valid"][i] = True
        out["gt_box"][i] = grid.boxes_to_grid(box[None])[0] if full_res else box
        out["gt_visible"][i] = rgb["visible_fraction"]
        out["gt_occlusion"][i] = rgb["occlusion"]
        out["gt_in_image"][i] = rgb["in_image_fraction"]
        if ir["box_xyxy"] is not None:
            out["gt_ir_box"][i] = ir["box_xyxy"]
            out["gt_ir_in_view"][i] = True
            out["gt_ir_visible"][i] = ir["visible_fraction"]
        out["gt_posture"][i] = POSTURES.index(person.posture)
        out["gt_distance_m"][i] = float(np.linalg.norm(T_cw[:3, :3] @ person.body.joints[0] + T_cw[:3, 3]))
        out["gt_lidar_points"][i] = scan.count_on(scene.person_object_id(i))
    return out


def _padded(boxes: np.ndarray, scores: np.ndarray, prefix: str) -> dict[str, np.ndarray]:
    k = min(len(scores), MAX_BASELINE_BOXES)
    order = np.argsort(-scores, kind="stable")[:k]
    b = np.zeros((MAX_BASELINE_BOXES, 4), np.float32)
    s = np.full(MAX_BASELINE_BOXES, -1.0, np.float32)  # -1: no box
    b[:k], s[:k] = boxes[order], scores[order]
    return {f"{prefix}_box": b, f"{prefix}_score": s}


def baseline_arrays(rig: Rig, points: np.ndarray, ir_image: np.ndarray, grid: InputGrid,
                    rgb_image: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """LiDAR-cluster boxes and IR warm-region boxes (moved into RGB pixels at LiDAR depth), in grid pixels.

    IR warm boxes are also kept in IR pixels (``ir_warm_irpx_*``), scored there against IR truth.
    Given the sensor-resolution RGB image and an OpenCV with HOG, HOG's boxes too (``hog_*``, every
    box: no score threshold), as the runtime's ``hog`` option would see the frame.
    """
    rgb_view = CameraView(Modality.RGB, rig.rgb.K, rig.rgb.width, rig.rgb.height, rig.T_lidar_to_cam)
    ir_view = CameraView(Modality.IR, rig.ir.K, rig.ir.width, rig.ir.height, rig.T_rgb_to_ir @ rig.T_lidar_to_cam)
    lidar = LidarClusterDetector()(points, rgb_view, ir_view)
    ir = IrWarmDetector()(ir_image)
    depth = ir_box_depths(ir, lidar, IrWarmDetector().params.depth_guess_m)
    ir_rgb = ir_boxes_to_rgb(ir, ir_view, rgb_view, rig.T_rgb_to_ir, depth)
    out = _padded(grid.boxes_to_grid(lidar.box_xyxy), lidar.score, "lidar_cluster")
    out |= _padded(grid.boxes_to_grid(ir_rgb.box_xyxy), ir_rgb.score, "ir_warm")
    out |= _padded(ir.box_xyxy, ir.score, "ir_warm_irpx")
    if rgb_image is not None and hog_available():
        hog = HogDetector(HogParams(score_threshold=0.0))(rgb_image)
        out |= _padded(grid.boxes_to_grid(hog.box_xyxy), hog.score, "hog")
    return out


def render_detector_frame(model: BodyModel, scene: Scene, rig: Rig, rng: np.random.Generator,
                          spec: DetectorInputSpec, max_people: int, full_res: bool, baselines: bool,
                          lidar_height: bool = False) -> dict[str, np.ndarray]:
    """All arrays of one frame (see the module docstring); sensor images on the grid as uint8 / float16; with
    ``lidar_height`` also ``lidar_height_m``, each return's height above the local ground on the same grid."""
    grid = InputGrid.fit(rig.rgb.hw, spec.input_hw)
    if full_res:
        rgb_view = View(rig.rgb.K, rig.rgb.T_world_from_cam, rig.rgb.hw)
    else:
        rgb_view = View(grid.intrinsics(rig.rgb.K), rig.rgb.T_world_from_cam, spec.input_hw, pixel_scale=grid.scale_xy[0])
    ir_view = View(rig.ir.K, rig.ir.T_world_from_cam, rig.ir.hw)
    rgb = render_rgb(scene, rgb_view, rng)
    ir = render_ir(scene, ir_view, rng)
    half_fov = np.degrees(np.arctan(rig.rgb.width / 2 / rig.rgb.K[0, 0]))
    scan = scan_lidar(scene, rig.lidar, rng, sector_deg=half_fov + LIDAR_SECTOR_MARGIN_DEG)
    H = ir_homography(rig.ir.K, rig.T_rgb_to_ir, rig.rgb.K, grid, spec.ir_plane_depth_m)
    lidar = lidar_projection_on_grid(scan.points, rig.T_lidar_to_cam, rig.rgb.K, grid)
    frame = {
        "rgb": rgb_on_grid(rgb.image, grid, spec.rgb_pad) if full_res else rgb.image,
        "ir": ir_on_grid(ir.image, H, grid, spec.ir_fill),
        "lidar_depth_m": lidar.depth_m.astype(np.float16),
        "available": np.ones(3, bool),
        "night": np.bool_(scene.lighting.night),
        "people": np.int8(len(scene.people)),
    }
    if lidar_height:
        frame["lidar_height_m"] = lidar_height_on_grid(scan.points, lidar).astype(np.float16)
    frame |= _person_arrays(scene, rig, {"rgb": rgb_view, "ir": ir_view}, {"rgb": rgb.object_id, "ir": ir.object_id},
                            scan, grid, full_res, max_people)
    if baselines:
        frame |= baseline_arrays(rig, scan.points, ir.image, grid, rgb.image if full_res else None)
    return frame
