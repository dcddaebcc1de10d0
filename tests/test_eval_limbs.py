"""The limb-rotation check of the mesh evaluation on hand-made rotations."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from edgemesh.body.model import SMPL_JOINT_NAMES
from edgemesh_export.evaluate.limbs import (geodesic_deg, heading_summary, limb_table, readout_heading_summary,
                                           rotation_angle_deg)
from edgemesh_export.model.root_bins import heading_deg


def _poses(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    knee = SMPL_JOINT_NAMES.index("left_knee")
    rot = np.broadcast_to(np.eye(3), (n, 24, 3, 3)).copy()
    angles = rng.uniform(0.0, 1.5, n)  # knee flexion about x, 0-86 deg
    rot[:, knee] = Rotation.from_rotvec(np.stack([angles, 0 * angles, 0 * angles], 1)).as_matrix()
    return rot


def test_angles_and_geodesics_equal_hand_values():
    r = Rotation.from_euler("z", [[90.0], [30.0]], degrees=True).as_matrix()
    assert rotation_angle_deg(r) == pytest.approx([90.0, 30.0])
    assert geodesic_deg(r[:1], r[1:]) == pytest.approx([60.0])


def test_a_perfect_model_beats_the_mean_pose_and_a_constant_one_equals_it():
    gt = _poses(200, 0)
    row = {r["joint"]: r for r in limb_table(gt.copy(), gt)}["left_knee"]
    assert row["error_deg"] == pytest.approx(0.0, abs=1e-4) and row["angle_corr"] == pytest.approx(1.0)
    assert row["mean_pose_error_deg"] > 15.0
    mean = Rotation.from_matrix(gt[:, SMPL_JOINT_NAMES.index("left_knee")]).mean().as_matrix()
    constant = gt.copy()
    constant[:, SMPL_JOINT_NAMES.index("left_knee")] = mean
    row = {r["joint"]: r for r in limb_table(constant, gt)}["left_knee"]
    assert row["error_deg"] == pytest.approx(row["mean_pose_error_deg"], rel=1e-6)
    assert row["pred_angle_sd_deg"] == pytest.approx(0.0, abs=1e-6) and row["angle_corr"] == 0.0


def test_heading_summary_counts_upright_bodies_and_folds_front_and_back():
    facing = np.diag([1.0, -1.0, -1.0])  # upright, facing the camera
    turns = Rotation.from_euler("y", [[0.0], [40.0], [180.0]], degrees=True).as_matrix()
    gt = np.stack([facing, facing, facing, Rotation.from_euler("x", 90, degrees=True).as_matrix() @ facing])
    pred = np.stack([turns[0] @ facing, turns[1] @ facing, turns[2] @ facing, facing])  # 0, 40, 180 deg off
    s = heading_summary(pred, gt)
    assert s["upright"] == 3  # the last body lies
    assert s["heading_error_deg"] == pytest.approx((0 + 40 + 180) / 3)
    assert s["heading_error_half_turn_deg"] == pytest.approx((0 + 40 + 0) / 3)


def test_readout_heading_summary_scores_both_pairs_on_upright_bodies_only():
    facing = np.diag([1.0, -1.0, -1.0])  # upright, facing the camera
    gt = np.stack([facing, Rotation.from_euler("y", 90, degrees=True).as_matrix() @ facing,
                   Rotation.from_euler("x", 90, degrees=True).as_matrix() @ facing])  # the last one lies
    h = np.radians(heading_deg(gt))
    readout = np.stack([np.cos(h), np.sin(h), np.cos(2 * h), np.sin(2 * h)], axis=1)
    readout[1, :2] *= -1  # the second body's full-turn pair points the other way; its half-turn pair is right
    readout[2] = [1.0, 0.0, 1.0, 0.0]  # anything on the lying body counts for nothing
    s = readout_heading_summary(readout, gt)
    assert s["readout_heading_error_deg"] == pytest.approx(90.0, abs=1e-6)  # (0 + 180) / 2
    assert s["readout_heading_half_turn_deg"] == pytest.approx(0.0, abs=1e-6)
