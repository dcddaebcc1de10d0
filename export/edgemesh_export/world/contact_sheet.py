"""Contact sheets for the docs: RGB, LiDAR depth and IR of a scene, raw and with the
ground-truth mesh, boxes and joints drawn over them (``edgemesh.body.render.overlay_mesh``)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh.body.render import RenderStyle, overlay_mesh
from edgemesh.vision.lidar_projection import project_lidar_to_depth
from edgemesh_export.world.frame_render import render_frame
from edgemesh_export.world.recording import RecordingConfig, SequenceWorld
from edgemesh_export.world.rig import invert_rigid

PANEL_HW = (360, 480)  # each panel of the sheet
MESH_STYLE = RenderStyle(colour_bgr=(90, 200, 255), alpha=0.55)
DEPTH_RANGE_M = (2.0, 20.0)  # colour map span of the LiDAR panel


def depth_colour(depth_m: np.ndarray) -> np.ndarray:
    """Sparse depth (H, W) -> BGR (H, W, 3): near red to far blue, black where empty; dilated to be seen."""
    lo, hi = DEPTH_RANGE_M
    scaled = np.clip((depth_m - lo) / (hi - lo), 0, 1)
    colour = cv2.applyColorMap((255 * (1 - scaled)).astype(np.uint8), cv2.COLORMAP_JET)
    colour[depth_m <= 0] = 0
    return cv2.dilate(colour, np.ones((2, 2), np.uint8))


def _label(image: np.ndarray, text: str) -> np.ndarray:
    out = cv2.resize(image, PANEL_HW[::-1], interpolation=cv2.INTER_AREA)
    cv2.putText(out, text, (8, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 2, cv2.LINE_AA)
    return out


def _annotate(image: np.ndarray, people: list[dict], camera: str) -> None:
    for p in people:
        box = p[camera]["box_xyxy"]
        if box is None:
            continue
        x0, y0, x1, y1 = (int(round(v)) for v in box)
        cv2.rectangle(image, (x0, y0), (x1, y1), (0, 255, 0), 1)
        for u, v in p[camera]["joints_2d"]:
            cv2.circle(image, (int(round(u)), int(round(v))), 2, (0, 0, 255), -1)
        label = f"{p['posture']} occ{p[camera].get('occlusion', '-')}"
        cv2.putText(image, label, (x0, max(10, y0 - 4)), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 255, 0), 1)


def contact_sheet(model: BodyModel, config: RecordingConfig, t: float = 0.0) -> np.ndarray:
    """A 2 x 3 sheet (raw row, overlay row) of one instant of a recording config."""
    world = SequenceWorld(model, config)
    scene = world.scene_at(t)
    rig = world.rig
    frame = render_frame(model, scene, rig, np.random.default_rng(config.seed))
    rgb = cv2.cvtColor(frame.rgb.image, cv2.COLOR_RGB2BGR)
    ir = frame.ir.image
    depth = project_lidar_to_depth(frame.lidar.points, rig.T_lidar_to_cam, rig.rgb.K, rig.rgb.hw).depth_m
    lidar = depth_colour(depth)
    overlays = {"rgb": rgb.copy(), "lidar": lidar.copy(), "ir": cv2.cvtColor(ir, cv2.COLOR_GRAY2BGR)}
    for person in scene.people:
        for name, cam, K in (("rgb", rig.rgb, rig.rgb.K), ("lidar", rig.rgb, rig.rgb.K), ("ir", rig.ir, rig.ir.K)):
            T = invert_rigid(cam.T_world_from_cam)
            vertices_cam = person.body.vertices @ T[:3, :3].T + T[:3, 3]
            overlays[name] = overlay_mesh(overlays[name], vertices_cam, model.faces, K, MESH_STYLE)
    _annotate(overlays["rgb"], frame.people, "rgb")
    _annotate(overlays["ir"], frame.people, "ir")
    light = "night" if scene.lighting.night else "day"
    top = [_label(rgb, f"RGB 640x480 ({light})"), _label(lidar, f"LiDAR {rig.lidar.beams} beams -> RGB depth"),
           _label(cv2.cvtColor(ir, cv2.COLOR_GRAY2BGR), "IR 320x256 (thermal)")]
    bottom = [_label(overlays["rgb"], "RGB + GT mesh, boxes, joints"), _label(overlays["lidar"], "LiDAR + GT mesh"),
              _label(overlays["ir"], "IR + GT mesh, boxes, joints")]
    return np.vstack([np.hstack(top), np.hstack(bottom)])


SHEETS = {
    "world_day.png": dict(night=False, people=3, motor_labels=("normal", "absent", "abnormal"), occluder_range=(2, 3)),
    "world_night.png": dict(night=True, people=3, motor_labels=("normal", "absent", "abnormal"), occluder_range=(1, 2)),
}


def write_contact_sheets(
    out_dir: str | Path, model: BodyModel, seed: int = 3, samples_shard: str | Path | None = None
) -> list[Path]:
    """Write the day and night sheets (and a crops sheet from ``samples_shard`` when given)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    if samples_shard is not None:
        path = out / "world_samples.png"
        cv2.imwrite(str(path), samples_sheet(samples_shard), [cv2.IMWRITE_PNG_COMPRESSION, 9])
        paths.append(path)
    for name, overrides in SHEETS.items():
        config = RecordingConfig(frames=1, seed=seed, distance_range_m=(4.0, 12.0), progress=False, **overrides)
        path = out / name
        cv2.imwrite(str(path), contact_sheet(model, config), [cv2.IMWRITE_PNG_COMPRESSION, 9])
        paths.append(path)
    return paths


def samples_sheet(shard_path: str | Path, count: int = 12, columns: int = 4) -> np.ndarray:
    """Training crops of one shard: per sample RGB with 2D joints, IR, LiDAR depth (relative to its median)."""
    with np.load(shard_path, allow_pickle=False) as data:
        rgb, ir = data["rgb"][:count], data["ir"][:count]
        depth, joints = data["lidar_depth_m"][:count], data["joints_2d_crop"][:count]
    h, w = rgb.shape[1:3]
    tiles = []
    for i in range(len(rgb)):
        colour = np.ascontiguousarray(cv2.cvtColor(rgb[i], cv2.COLOR_RGB2BGR))
        for u, v in (joints[i] + 0.5) * np.array([w, h]):
            cv2.circle(colour, (int(u), int(v)), 1, (0, 255, 0), -1)
        d = depth[i].astype(np.float32)
        valid = d > 0
        rel = np.zeros_like(d)
        if valid.any():
            rel[valid] = d[valid] - np.median(d[valid]) + 0.5 * (DEPTH_RANGE_M[1] - DEPTH_RANGE_M[0]) + DEPTH_RANGE_M[0]
        tiles.append(np.hstack([colour, cv2.cvtColor(ir[i], cv2.COLOR_GRAY2BGR), depth_colour(np.where(valid, rel, 0))]))
    rows = [np.hstack(tiles[r:r + columns]) for r in range(0, len(tiles) - len(tiles) % columns, columns)]
    return cv2.resize(np.vstack(rows), None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST)
