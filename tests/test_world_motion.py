"""Postures stay within joint limits and on the ground; motions match their motor labels."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from edgemesh_export.world.people import place_person, world_orientation
from edgemesh_export.world.posture import JOINT_LIMITS_DEG, POSTURES, sample_posture, sample_posture_euler
from edgemesh_export.world.sequence import sample_casualty
from world_fixtures import body_model

LIMB_JOINTS = (4, 5, 7, 8, 18, 19, 20, 21)  # knees, ankles, elbows, wrists (thesis Algorithm 2)


@pytest.mark.parametrize("posture", POSTURES)
def test_postures_are_within_limits_and_rest_on_the_ground(posture):
    rng = np.random.default_rng(3)
    euler, _ = sample_posture_euler(posture, rng)
    assert (euler[1:] >= JOINT_LIMITS_DEG[1:, :, 0] - 1e-9).all() and (euler[1:] <= JOINT_LIMITS_DEG[1:, :, 1] + 1e-9).all()
    pose, root = sample_posture(posture, rng)
    body = place_person(body_model(), np.zeros(10, np.float32), pose, world_orientation(root, 0.4), np.array([5.0, 1.0]))
    assert abs(body.vertices[:, 2].min()) < 0.01
    pelvis_height = body.joints[0, 2]
    if posture.startswith("lying"):
        assert pelvis_height < 0.3
    elif posture in ("standing", "walking", "arms_raised"):
        assert pelvis_height > 0.75
    np.testing.assert_allclose(body.joints[0, :2], [5.0, 1.0], atol=1e-5)


def _per_second_changes_deg(motion, seconds: int = 10) -> np.ndarray:
    """Angular change of each limb joint between 1 s samples: (seconds, 8)."""
    eulers = np.stack([motion.state_at(float(t)).body_euler_deg[list(LIMB_JOINTS)] for t in range(seconds + 1)])
    R = Rotation.from_euler("XYZ", eulers.reshape(-1, 3), degrees=True).as_matrix().reshape(seconds + 1, len(LIMB_JOINTS), 3, 3)
    rel = np.einsum("tjab,tjcb->tjac", R[1:], R[:-1])  # t step, j joint: R_{t+1} R_t^T
    return np.degrees(np.arccos(np.clip((np.trace(rel, axis1=2, axis2=3) - 1) / 2, -1, 1)))


@pytest.mark.parametrize("seed", range(4))
def test_motions_follow_their_motor_labels(seed):
    rng = np.random.default_rng(seed)
    normal = _per_second_changes_deg(sample_casualty(rng, "normal", np.array([8.0, 0.0]), 10.0))
    abnormal = _per_second_changes_deg(sample_casualty(rng, "abnormal", np.array([8.0, 0.0]), 10.0))
    absent = _per_second_changes_deg(sample_casualty(rng, "absent", np.array([8.0, 0.0]), 10.0))
    assert (normal > 15).sum() >= 3
    assert (abnormal > 15).sum() < 3 and abnormal.max() > 3
    assert absent.max() < 3


@pytest.mark.parametrize("label", ["normal", "abnormal", "absent"])
def test_each_casualty_reads_as_its_label_under_algorithm_2_on_its_true_poses(label):
    from edgemesh.alertness import classify_motor

    for seed in range(6):
        motion = sample_casualty(np.random.default_rng(seed), label, np.array([8.0, 0.0]), 10.0)
        times = np.arange(0.1, 10.0, 0.1)  # the recordings' 10 Hz from 0.1 s: another grid than the draw's check
        eulers = np.stack([motion.state_at(float(t)).body_euler_deg for t in times])
        R = Rotation.from_euler("XYZ", eulers.reshape(-1, 3), degrees=True).as_matrix().reshape(len(times), 24, 3, 3)
        assert str(classify_motor(times, R).label) == label, (seed, motion.activity)


def test_a_motion_that_never_reads_as_its_label_is_refused_and_a_short_one_is_not_checked(monkeypatch):
    import edgemesh_export.world.sequence as sequence

    monkeypatch.setattr(sequence, "SMALL_MOTION_AMPLITUDE_DEG", (0.1, 0.2))  # far below Algorithm 2's bands
    with pytest.raises(ValueError, match="no draw of 50 reads as abnormal"):
        sample_casualty(np.random.default_rng(0), "abnormal", np.array([8.0, 0.0]), 10.0, activity="small_motions")
    # 1.5 s is too short to judge (not testable): the first draw is kept, as before the check existed
    short = sample_casualty(np.random.default_rng(0), "abnormal", np.array([8.0, 0.0]), 1.5, activity="small_motions")
    assert short.params["amplitude"] < 0.2
