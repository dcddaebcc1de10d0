"""LLVIP-Mesh: teacher meshes per visible crop, the same label for the pixel-aligned infrared crop.

LLVIP has no LiDAR, so there is nothing to refine on (thesis section 3.2): the teacher's
mesh is the label. LLVIP ships no intrinsics either: K uses ``LabelConfig.llvip_focal_px``
(default HMR 2.0's convention, 5000 / 256 times the longest image side) and the image centre.
"""

from __future__ import annotations

from functools import partial
from pathlib import Path

import numpy as np

from edgemesh.body.lbs import lbs
from edgemesh.body.model import BodyModel
from edgemesh.body.rotations import matrix_to_axis_angle
from edgemesh.errors import InputError
from edgemesh_export.label.config import LabelConfig
from edgemesh_export.label.llvip import iter_frames
from edgemesh_export.label.overlay import write_overlay
from edgemesh_export.label.records import MeshLabel, SensorCrops, training_sample
from edgemesh.io.folder_source import read_rgb
from edgemesh_export.label.run import FrameResult, is_night, read_gray, run_labelling
from edgemesh_export.label.teacher import HMR2_FOCAL_PER_CROP_PX, Teacher
from edgemesh_export.label.types import LlvipFrame

DATASET = "llvip-mesh"
UNKNOWN_OCCLUSION = -1  # LLVIP boxes carry no occlusion level


def llvip_intrinsics(image_hw: tuple[int, int], focal_px: float | None) -> np.ndarray:
    """(3, 3) assumed intrinsics: the given focal (or HMR 2.0's) and the image centre."""
    h, w = image_hw
    f = HMR2_FOCAL_PER_CROP_PX * max(h, w) if focal_px is None else float(focal_px)
    return np.array([[f, 0.0, (w - 1) / 2.0], [0.0, f, (h - 1) / 2.0], [0.0, 0.0, 1.0]])


def label_frame(frame: LlvipFrame, root: Path, teacher: Teacher, model: BodyModel, config: LabelConfig) -> FrameResult:
    result = FrameResult()
    rgb, ir = read_rgb(frame.visible_path), read_gray(frame.infrared_path)
    for name, image in (("visible", rgb), ("infrared", ir)):
        if image.shape[:2] != frame.image_hw:
            raise InputError(f"{frame.visible_path if name == 'visible' else frame.infrared_path}: expected "
                             f"{frame.image_hw[1]} x {frame.image_hw[0]} as its annotation's <size>, got "
                             f"{image.shape[1]} x {image.shape[0]}")
    people = []
    for person in frame.people:
        if float(np.max(person.box_xyxy[2:] - person.box_xyxy[:2])) < config.min_box_side_px:
            result.dropped["box_too_small"] += 1
        else:
            people.append(person)
    if not people:
        return result
    K = llvip_intrinsics(frame.image_hw, config.llvip_focal_px)
    out = teacher(rgb, np.stack([p.box_xyxy for p in people]), K)
    body = lbs(model, out.betas, out.rotmat, out.transl_cam, return_vertices=True)
    night = is_night(rgb, config)
    sensors = SensorCrops(ir=ir)
    for i, person in enumerate(people):
        label = MeshLabel(out.rotmat[i], out.betas[i], out.transl_cam[i], body.joints[i])
        result.samples.append(training_sample(rgb, K, person.box_xyxy, label, config.crop, sensors,
                                              UNKNOWN_OCCLUSION, 0, night))
        result.records.append({
            "dataset": DATASET, "frame": frame.key, "source_split": frame.source_split,
            "image": str(frame.visible_path.relative_to(root)), "ir_image": str(frame.infrared_path.relative_to(root)),
            "person": str(i), "box_xyxy": person.box_xyxy, "night": night, "K": K, "K_assumed": True,
            "smpl": {"pose_aa": matrix_to_axis_angle(label.rotmat), "betas": label.betas,
                     "transl_cam": label.transl_cam, "scale": 1.0},
            "joints_cam": label.joints_cam,
        })
    meshes = list(body.vertices)
    bgr = np.ascontiguousarray(rgb[..., ::-1])
    result.overlay = lambda path: write_overlay(path, [bgr, ir], K, model.faces, [], meshes)
    return result


def label_llvip(root: str | Path, out: str | Path, teacher: Teacher, model: BodyModel,
                config: LabelConfig = LabelConfig()) -> dict:
    """Label every LLVIP pair into ``out`` (resumable); returns the summary."""
    root = Path(root)
    frames = ((f.key, f.key, f) for f in iter_frames(root))
    total = sum(1 for split in ("train", "test") for _ in (root / "visible" / split).glob("*.jpg"))
    extra = {"teacher": teacher.source, "ir_label": "the visible crop's label (pixel-aligned pair)",
             "intrinsics": "assumed: llvip_focal_px or 5000/256 x longest side, image centre"}
    return run_labelling(out, frames, partial(label_frame, root=root, teacher=teacher, model=model, config=config),
                         DATASET, config, extra, total=total)
