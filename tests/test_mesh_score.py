"""Scoring the runtime's meshes against ground truth (edgemesh.runtime.mesh_score, `edgemesh mesh-score`)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.cli.main import main
from edgemesh.runtime.mesh_score import (ground_direction_deg, match_people, person_errors, posture_group, summarise,
                                         true_up_in_camera)
from edgemesh.runtime.results import PersonResult
from edgemesh.runtime.sources import RecordingSource
from test_demo_triage import DEMO_DIR


@pytest.fixture(scope="module")
def demo_truth():
    return RecordingSource(DEMO_DIR).ground_truth(0)["people"]


def _as_reported(gt: dict, track_id: int, root_turn_deg: float = 0.0, box_shift_px: float = 0.0,
                 moved_m=(0.0, 0.0, 0.0)) -> PersonResult:
    """A PersonResult carrying the ground truth's own mesh, its root turned about the world's up by ``root_turn_deg``
    and the whole body moved by ``moved_m`` (camera frame)."""
    up = true_up_in_camera(gt)
    R = axis_angle_to_matrix(np.asarray(gt["pose_aa"], np.float64).reshape(24, 3))
    turn = axis_angle_to_matrix(up * np.radians(root_turn_deg))
    joints = np.asarray(gt["joints_cam"], np.float64)
    joints = (joints - joints[0]) @ turn.T + joints[0] + np.asarray(moved_m)
    R[0] = turn @ R[0]
    box = np.asarray(gt["rgb"]["box_xyxy"]) + box_shift_px
    return PersonResult(track_id, {}, box, (), {}, pose_rotmat=R, betas=np.asarray(gt["betas"]),
                        cam_t=np.asarray(gt["transl_cam"]), joints_cam=joints)


def test_the_truth_scores_zero_and_a_swapped_lying_body_180(demo_truth):
    walker, lying = demo_truth
    assert (posture_group(walker["posture"]), posture_group(lying["posture"])) == ("upright", "lying")
    exact = person_errors(_as_reported(lying, 3), lying)
    assert exact["mpjpe_mm"] < 1e-3 and exact["root_deg"] < 1e-2 and exact["axis_ground_deg"] < 1e-2
    swapped = person_errors(_as_reported(lying, 3, 180.0), lying)
    assert swapped["axis_ground_deg"] == pytest.approx(180.0, abs=0.1)
    assert swapped["root_deg"] == pytest.approx(180.0, abs=0.1) and swapped["mpjpe_mm"] > 300.0
    turned = person_errors(_as_reported(lying, 3, 40.0), lying)
    assert turned["axis_ground_deg"] == pytest.approx(40.0, abs=0.1)
    assert np.isnan(person_errors(_as_reported(walker, 4, 40.0), walker)["axis_ground_deg"])  # upright: no direction
    assert exact["pelvis_error_m"] < 1e-6 and turned["pelvis_error_m"] < 1e-6  # turned about the pelvis: in place
    far = person_errors(_as_reported(lying, 3, moved_m=(0.3, 0.0, 1.2)), lying)
    assert far["pelvis_error_m"] == pytest.approx(np.hypot(0.3, 1.2)) and far["depth_error_m"] == pytest.approx(1.2)
    assert far["mpjpe_mm"] < 1e-3  # pelvis-centred: placement does not count there
    up = true_up_in_camera(lying)
    assert np.isnan(ground_direction_deg(up, np.array([1.0, 0.0, 0.0]), up))  # a vertical axis has no direction


def test_people_match_one_to_one_by_box_and_summaries_count_them(demo_truth):
    walker, lying = demo_truth
    reported = [_as_reported(lying, 7, 30.0, box_shift_px=2.0), _as_reported(walker, 8)]
    pairs = match_people(reported, demo_truth)
    assert sorted((p.track_id, g["id"]) for p, g in pairs) == [(7, lying["id"]), (8, walker["id"])]
    assert match_people([_as_reported(walker, 9, box_shift_px=500.0)], demo_truth) == []  # no overlap: unmatched
    rows = [person_errors(p, g) for p, g in pairs]
    summary = summarise(rows)
    assert summary["all"]["n"] == 2 and summary["lying"]["flat_n"] == 1 and summary["upright"]["flat_n"] == 0
    lying_row = next(r for r in rows if r["group"] == "lying")
    misplaced = summarise([person_errors(_as_reported(walker, 8, moved_m=(0.0, 0.0, -1.0)), walker), lying_row])
    assert misplaced["all"]["misplaced_share"] == 0.5 and misplaced["upright"]["depth_error_median_m"] == pytest.approx(-1.0)
    assert summary["lying"]["axis_ground_median_deg"] == pytest.approx(30.0, abs=0.1)
    assert summary["lying"]["axis_flipped_share"] == 0.0
    assert summary["all"]["people_n"] == 2
    assert summary["all"]["person_mpjpe_mean_mm"] == pytest.approx(np.mean([r["mpjpe_mm"] for r in rows]))
    again = summarise(rows + [dict(rows[0], mpjpe_mm=rows[0]["mpjpe_mm"] + 10.0), dict(rows[0], recording="other")])
    assert again["all"]["people_n"] == 3  # the same id in another recording is another person


def test_the_command_scores_the_demo_with_true_boxes(tmp_path, capsys):
    assert main(["mesh-score", str(DEMO_DIR), "--true-boxes", "--lidar-root", "--out", str(tmp_path)]) == 0
    doc = json.loads((tmp_path / "mesh_score.json").read_text())
    assert doc["true_boxes"] and doc["lidar_root"]
    assert {"upright", "lying", "all"} <= set(doc["summary"])
    assert doc["summary"]["all"]["n"] == len(doc["rows"]) > 150  # two people, most of 100 frames
    assert doc["summary"]["lying"]["root_from_lidar_share"] > 0.5
    assert "| lying |" in (tmp_path / "mesh_score.md").read_text()
    # The contact sheet: one frame's two people, lying first, reported mesh beside the true one.
    import cv2

    from edgemesh.runtime.mesh_figure import TILE_HW, contact_sheet

    sheet = cv2.imread(str(tmp_path / "mesh_score_examples.png"))
    assert sheet.shape == (TILE_HW[0], 4 * TILE_HW[1], 3)
    left, right = sheet[:, : 2 * TILE_HW[1]], sheet[:, 2 * TILE_HW[1]:]
    assert left.std() > 10 and right.std() > 10  # both tiles drawn
    first_pred, first_true = sheet[:, : TILE_HW[1]].astype(int), sheet[:, TILE_HW[1]: 2 * TILE_HW[1]].astype(int)
    assert ((first_pred[..., 2] - first_pred[..., 0]) > 60).mean() > 0.01  # the reported mesh, orange (BGR)
    assert ((first_true[..., 1] - first_true[..., 2]) > 40).mean() > 0.01  # the true one, green
    with pytest.raises(ValueError, match="expected at least one example"):
        contact_sheet([])
    assert main(["mesh-score", str(tmp_path / "nowhere")]) == 2
    assert "error" in capsys.readouterr().err
