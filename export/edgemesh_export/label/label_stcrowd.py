"""STCrowd-Mesh: teacher meshes per RGB crop, refined on each person's LiDAR returns (Algorithm 1)."""

from __future__ import annotations

from functools import partial
from pathlib import Path

import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh.body.rotations import matrix_to_axis_angle
from edgemesh_export.label.config import LabelConfig
from edgemesh_export.label.lidar_filter import person_points
from edgemesh_export.label.overlay import write_overlay
from edgemesh_export.label.records import MeshLabel, SensorCrops, training_sample
from edgemesh_export.label.refine import RefineResult, refine
from edgemesh.io.folder_source import read_rgb
from edgemesh_export.label.run import FrameResult, is_night, run_labelling
from edgemesh_export.label.stcrowd import iter_frames, read_calibration, read_points
from edgemesh_export.label.teacher import Teacher
from edgemesh_export.label.types import StcrowdCalibration, StcrowdFrame, StcrowdPerson

DATASET = "stcrowd-mesh"


def _keep(person: StcrowdPerson, config: LabelConfig) -> str | None:
    """None if the person passes the pre-fit filters, else the drop reason."""
    if person.occlusion not in config.allowed_occlusion:
        return f"occlusion_{person.occlusion}"
    if person.box_xyxy is None:
        return "no_image_box"
    if float(np.max(person.box_xyxy[2:] - person.box_xyxy[:2])) < config.min_box_side_px:
        return "box_too_small"
    return None


def _refine_all(rotmat: np.ndarray, betas: np.ndarray, points: list[np.ndarray], model: BodyModel,
                config: LabelConfig) -> list[RefineResult]:
    n = config.refine_batch
    return [refine(rotmat[i:i + n], betas[i:i + n], points[i:i + n], model, config.refine) for i in range(0, len(points), n)]


def _record(frame: StcrowdFrame, root: Path, person: StcrowdPerson, origin: str, label: MeshLabel, scale: float,
            teacher: tuple, chamfer: np.ndarray, n_points: int, night: bool, K: np.ndarray) -> dict:
    return {
        "dataset": DATASET, "frame": frame.key, "sequence": frame.sequence, "frame_name": frame.frame_name,
        "image": str(frame.image_path.relative_to(root)), "points": str(frame.pcd_path.relative_to(root)),
        "person": person.number, "item_id": person.item_id, "box_xyxy": person.box_xyxy, "box_origin": origin,
        "occlusion": person.occlusion, "annotation_point_count": person.point_count, "lidar_points": n_points,
        "night": night, "K": K,
        "smpl": {"pose_aa": matrix_to_axis_angle(label.rotmat), "betas": label.betas, "transl_cam": label.transl_cam,
                 "scale": scale},
        "joints_cam": label.joints_cam,
        "teacher": {"pose_aa": matrix_to_axis_angle(teacher[0]), "betas": teacher[1], "transl_cam": teacher[2]},
        "chamfer_m2": {"initial": chamfer[0], "final": chamfer[-1]},
    }


def label_frame(item: tuple[StcrowdFrame, object], root: Path, calib: StcrowdCalibration, teacher: Teacher,
                model: BodyModel, config: LabelConfig) -> FrameResult:
    frame, decision = item
    result = FrameResult()
    rgb = read_rgb(frame.image_path)
    scan = read_points(frame.pcd_path)
    people, points = [], []
    for person in frame.people:
        reason = _keep(person, config)
        if reason is None:
            pts = person_points(scan, person.box3d, calib.T_lidar_to_cam, calib.K, rgb.shape[:2], config.filter)
            reason = None if len(pts) > config.min_points else f"lidar_points<={config.min_points}"
        if reason is not None:
            result.dropped[reason] += 1
            continue
        people.append(person)
        points.append(pts)
    if not people:
        return result
    boxes = np.stack([p.box_xyxy for p in people])
    init = teacher(rgb, boxes, calib.K)
    fits = _refine_all(init.rotmat, init.betas, points, model, config)
    night = is_night(rgb, config)
    sensors = SensorCrops(points_lidar=scan, T_lidar_to_cam=calib.T_lidar_to_cam)
    initial, refined, i = [], [], 0
    for fit in fits:
        for b in range(len(fit.betas)):
            person = people[i]
            label = MeshLabel(fit.rotmat[b], fit.betas[b], fit.transl[b], fit.joints[b])
            result.samples.append(training_sample(rgb, calib.K, person.box_xyxy, label, config.crop, sensors,
                                                  person.occlusion, len(points[i]), night))
            result.records.append(_record(frame, root, person, decision.origin, label, float(fit.scale[b]),
                                          (init.rotmat[i], init.betas[i], init.transl_cam[i]),
                                          fit.chamfer_history[:, b], len(points[i]), night, calib.K))
            initial.append(fit.init_vertices[b])
            refined.append(fit.vertices[b])
            i += 1
    bgr = np.ascontiguousarray(rgb[..., ::-1])
    result.overlay = lambda path: write_overlay(path, [bgr], calib.K, model.faces, initial, refined)
    return result


def label_stcrowd(root: str | Path, out: str | Path, teacher: Teacher, model: BodyModel,
                  config: LabelConfig = LabelConfig(), splits: tuple[str, ...] | None = None) -> dict:
    """Label every frame of the listed sequences into ``out`` (resumable); returns the summary."""
    root = Path(root)
    calib = read_calibration(root)
    decisions: dict[str, dict] = {}

    def frames():
        for frame, decision in iter_frames(root, splits, config.given_box_origin, config.box_origin):
            decisions[frame.sequence] = {"origin": decision.origin, "decided_by": decision.decided_by,
                                         "median_error": decision.median_error, "items": decision.items}
            unit = frame.key if config.split.unit == "frame" else frame.sequence
            yield frame.key, unit, (frame, decision)

    extra = {"teacher": teacher.source, "refine": vars(config.refine), "filter": vars(config.filter),
             "thesis_filters": {"occlusion": list(config.allowed_occlusion), "lidar_points_more_than": config.min_points}}
    extra["box_origin"] = decisions  # filled while the frames are read
    return run_labelling(out, frames(), partial(label_frame, root=root, calib=calib, teacher=teacher, model=model,
                                                config=config), DATASET, config, extra, {"box_origin": decisions})
