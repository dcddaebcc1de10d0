"""Score the runtime's meshes against a recording's ground truth, person by person and frame by frame.

The model's own evaluation (``edgemesh eval``) scores crops cut from true boxes; this scores what
the runtime reports (its boxes, tracks, graph choice, root guard and LiDAR root axis included).
Each frame's reconstructed people are matched to the ground truth's by their fused box against
the true RGB box (Hungarian on IoU, at least ``MIN_IOU``). Per matched person:

- ``mpjpe_mm``: the 24 joints, pelvis-centred (the model's convention, ../shared/REFERENCE.md);
- ``root_deg``: the angle of the reported root rotation against the true one (camera frame);
- ``axis_ground_deg``: the direction over the ground of the body's long axis (the root's +Y,
  pelvis to head) against the truth's, 0-180 (180: head and feet swapped); the ground's normal in
  the camera frame comes from the truth (its world root against its camera root). Only where
  the true long axis lies within ``FLAT_AXIS_DEG`` of the ground (a lying body: upright ones have
  no direction over the ground);
- ``pelvis_error_m``: the distance of the reported pelvis from the true one (camera frame, metres: where
  the runtime placed the body, its box depth and translation) and ``depth_error_m``, that error along
  the camera's optical axis (positive: placed too far).

``summarise`` gives per posture group (upright, sitting, lying) the count, median and mean of each,
and the share of flat bodies whose direction over the ground is more than 90 deg off.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from edgemesh.body.rotations import axis_angle_to_matrix, geodesic_angle
from edgemesh.detect.types import iou_matrix
from edgemesh.track.assignment import linear_assignment

MIN_IOU = 0.3
FLAT_AXIS_DEG = 30.0  # a true long axis this close to the ground has a direction over it
POSTURE_GROUPS = {"upright": ("standing", "walking", "arms_raised"), "sitting": ("sitting", "kneeling"),
                  "lying": ("lying_supine", "lying_prone", "lying_side")}
UP_WORLD = np.array([0.0, 0.0, 1.0])
MISPLACED_M = 0.8  # a pelvis farther than this from the truth counts as misplaced in ``summarise``


def posture_group(posture: str) -> str:
    """The group (upright, sitting, lying) of a ground-truth posture name; ``other`` for an unknown one."""
    return next((g for g, names in POSTURE_GROUPS.items() if posture in names), "other")


def true_up_in_camera(gt_person: dict) -> np.ndarray:
    """The world's up (3,) in the RGB camera frame from a ground-truth person's root in both frames."""
    R_cam = axis_angle_to_matrix(np.asarray(gt_person["pose_aa"][0], np.float64))
    R_world = axis_angle_to_matrix(np.asarray(gt_person["world"]["global_orient_aa"], np.float64))
    return R_cam @ R_world.T @ UP_WORLD


def ground_direction_deg(axis_a: np.ndarray, axis_b: np.ndarray, up: np.ndarray) -> float:
    """Angle (0-180 deg) between two directions' projections onto the plane normal to ``up``."""
    a, b = (v - (v @ up) * up for v in (np.asarray(axis_a, np.float64), np.asarray(axis_b, np.float64)))
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na < 1e-9 or nb < 1e-9:
        return float("nan")
    return float(np.degrees(np.arccos(np.clip(a @ b / (na * nb), -1.0, 1.0))))


def person_errors(person: Any, gt: dict) -> dict[str, Any]:
    """Errors of one reported person (a ``PersonResult`` with its mesh) against its ground truth."""
    pred = np.asarray(person.joints_cam, np.float64)
    true = np.asarray(gt["joints_cam"], np.float64)
    mpjpe = float(np.linalg.norm((pred - pred[0]) - (true - true[0]), axis=1).mean() * 1000.0)
    R_true = axis_angle_to_matrix(np.asarray(gt["pose_aa"][0], np.float64))
    R_pred = np.asarray(person.pose_rotmat[0], np.float64)
    up = true_up_in_camera(gt)
    flat = abs(float(R_true[:, 1] @ up)) < np.sin(np.radians(FLAT_AXIS_DEG))
    return {"gt_id": int(gt["id"]), "track_id": int(person.track_id), "posture": gt["posture"],
            "group": posture_group(gt["posture"]), "mpjpe_mm": mpjpe,
            "root_deg": float(np.degrees(geodesic_angle(R_pred, R_true))),
            "pelvis_error_m": float(np.linalg.norm(pred[0] - true[0])), "depth_error_m": float(pred[0, 2] - true[0, 2]),
            "axis_ground_deg": ground_direction_deg(R_pred[:, 1], R_true[:, 1], up) if flat else float("nan"),
            "depth_source": getattr(person, "depth_source", None),
            "root_held": bool(getattr(person, "root_held", False)),
            "root_from_lidar": bool(getattr(person, "root_from_lidar", False))}


def match_people(persons: Sequence[Any], gt_people: Sequence[dict], min_iou: float = MIN_IOU) -> list[tuple[Any, dict]]:
    """(reported person, ground-truth person) pairs: reported people with a mesh against true people in
    the RGB image, by IoU of the fused box with the true box, one to one, IoU >= ``min_iou``."""
    meshed = [p for p in persons if p.joints_cam is not None]
    seen = [g for g in gt_people if g["rgb"]["box_xyxy"] is not None]
    if not meshed or not seen:
        return []
    iou = iou_matrix(np.asarray([g["rgb"]["box_xyxy"] for g in seen], np.float64),
                     np.stack([np.asarray(p.fused_box_xyxy, np.float64) for p in meshed]))
    pairs = linear_assignment(1.0 - iou, max_cost=1.0 - min_iou)
    return [(meshed[int(b)], seen[int(a)]) for a, b in pairs]


def score_frames(results: Sequence[Any], truth_frames: Sequence[dict], min_iou: float = MIN_IOU) -> list[dict]:
    """One row (``person_errors`` plus ``frame``) per matched person of every frame's ``FrameResult``."""
    rows = []
    for result, truth in zip(results, truth_frames):
        for person, gt in match_people(result.persons, truth["people"], min_iou):
            rows.append({"frame": int(truth["frame"]), **person_errors(person, gt)})
    return rows


def summarise(rows: Sequence[dict]) -> dict[str, dict[str, float]]:
    """Per posture group and ``all``: ``n``, median / mean MPJPE and root angle; per person (a recording's
    ground-truth id: ``people_n``) the median and mean of each one's median MPJPE; for the flat bodies the
    median ground-direction error and the share of it over 90 deg (``axis_flipped_share``); the median
    pelvis and signed depth errors and the share of people-frames misplaced by over ``MISPLACED_M``."""
    groups = {g: [r for r in rows if r["group"] == g] for g in (*POSTURE_GROUPS, "other")}
    out = {}
    for name, members in {**groups, "all": list(rows)}.items():
        if not members:
            continue
        mpjpe = np.array([r["mpjpe_mm"] for r in members])
        root = np.array([r["root_deg"] for r in members])
        axis = np.array([r["axis_ground_deg"] for r in members])
        axis = axis[np.isfinite(axis)]
        placed = np.array([r["pelvis_error_m"] for r in members])
        depth_error = np.array([r["depth_error_m"] for r in members])
        people: dict[tuple, list[float]] = {}
        for r in members:  # one casualty: its recording's ground-truth id (rows of several recordings)
            people.setdefault((r.get("recording"), r["gt_id"]), []).append(r["mpjpe_mm"])
        per_person = np.array([np.median(v) for v in people.values()])
        out[name] = {"n": len(members), "mpjpe_median_mm": float(np.median(mpjpe)), "mpjpe_mean_mm": float(mpjpe.mean()),
                     "people_n": len(per_person), "person_mpjpe_median_mm": float(np.median(per_person)),
                     "person_mpjpe_mean_mm": float(per_person.mean()),
                     "root_median_deg": float(np.median(root)), "root_mean_deg": float(root.mean()),
                     "flat_n": int(axis.size),
                     "axis_ground_median_deg": float(np.median(axis)) if axis.size else float("nan"),
                     "axis_flipped_share": float((axis > 90.0).mean()) if axis.size else float("nan"),
                     "root_from_lidar_share": float(np.mean([r["root_from_lidar"] for r in members])),
                     "pelvis_error_median_m": float(np.median(placed)), "depth_error_median_m": float(np.median(depth_error)),
                     "misplaced_share": float((placed > MISPLACED_M).mean())}
    return out


def summary_table(summary: dict[str, dict[str, float]]) -> str:
    """``summarise``'s dict as a markdown table."""
    lines = ["| postures | people-frames | MPJPE median / mean (mm) | people | per person median / mean (mm) | "
             "root median / mean (deg) | flat bodies | ground direction median (deg) | > 90 deg | root from LiDAR | "
             f"pelvis error median (m) | depth error median (m) | pelvis > {MISPLACED_M} m |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, s in summary.items():
        flat = (f"{s['axis_ground_median_deg']:.1f} | {s['axis_flipped_share']:.2f}" if s["flat_n"] else "- | -")
        lines.append(f"| {name} | {s['n']} | {s['mpjpe_median_mm']:.1f} / {s['mpjpe_mean_mm']:.1f} | {s['people_n']} | "
                     f"{s['person_mpjpe_median_mm']:.1f} / {s['person_mpjpe_mean_mm']:.1f} | {s['root_median_deg']:.1f} / {s['root_mean_deg']:.1f} | {s['flat_n']} | {flat} | "
                     f"{s['root_from_lidar_share']:.2f} | {s['pelvis_error_median_m']:.2f} | {s['depth_error_median_m']:+.2f} | "
                     f"{s['misplaced_share']:.2f} |")
    return "\n".join(lines) + "\n"
