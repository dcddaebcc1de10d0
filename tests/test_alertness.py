"""Motor alertness, thesis Algorithm 2: labels, thresholds, 1-FPS sampling by time, input checks."""

from __future__ import annotations

import json

import numpy as np
import pytest

from edgemesh.alertness import MotorAlertnessConfig, MotorLabel, classify_motor, select_samples
from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.errors import ConfigError, InputError

LEFT_KNEE, RIGHT_KNEE, LEFT_ELBOW, RIGHT_ELBOW = 4, 5, 18, 19


def still_pose_aa(num_frames: int) -> np.ndarray:
    return np.zeros((num_frames, 24, 3))


def swing(t: np.ndarray, freq_hz: float, amplitude_deg: float = 30.0) -> np.ndarray:
    """(T, 24, 3) axis-angle: knees about x and elbows about y swing in antiphase like a walk."""
    aa = still_pose_aa(t.size)
    s = np.deg2rad(amplitude_deg) * np.sin(2 * np.pi * freq_hz * t)
    aa[:, LEFT_KNEE, 0], aa[:, RIGHT_KNEE, 0] = s, -s
    aa[:, LEFT_ELBOW, 1], aa[:, RIGHT_ELBOW, 1] = s, -s
    return aa


def test_walking_casualty_is_normal():
    t = np.arange(121) / 10.0  # 10 Hz for 12 s
    result = classify_motor(t, swing(t, freq_hz=0.85))  # stride a little slower than 1 Hz
    assert result.label is MotorLabel.NORMAL
    assert result.count_strong >= 3
    assert result.reason.startswith("Normal: ")
    np.testing.assert_array_equal(result.sample_timestamps_s, np.arange(13.0))
    assert result.angles_deg.shape == (12, 8)


def test_swing_at_the_sampling_rate_aliases_to_absent():
    """Known limit of Algorithm 2 as written: a 1 Hz swing sampled at 1 FPS shows the same
    phase at every sample. Pinned so that a fix (e.g. in-between frames) is a deliberate change."""
    t = np.arange(121) / 10.0
    result = classify_motor(t, swing(t, freq_hz=1.0))
    assert result.label is MotorLabel.ABSENT
    assert np.nanmax(result.angles_deg) < 1e-3


def test_one_joint_moving_once_is_abnormal():
    t = np.arange(0.0, 10.0, 0.1)
    aa = still_pose_aa(t.size)
    aa[t >= 4.5, LEFT_KNEE, 0] = np.deg2rad(20.0)  # one 20 deg bend between samples 4 and 5
    result = classify_motor(t, aa)
    assert result.label is MotorLabel.ABNORMAL
    assert (result.count_strong, result.count_mild) == (1, 0)
    assert np.argwhere(result.strong).tolist() == [[4, 2]]  # pair 4->5, joint column 2 = left_knee
    assert "left_knee 20.0 deg at t=4.0-5.0 s" in result.reason


def random_rotations(rng: np.random.Generator, shape: tuple[int, ...], max_deg: float) -> np.ndarray:
    axis = rng.normal(size=(*shape, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    angle = np.deg2rad(rng.uniform(0.0, max_deg, size=(*shape, 1)))
    return axis_angle_to_matrix(axis * angle)


def test_jitter_under_three_degrees_is_absent():
    rng = np.random.default_rng(0)
    t = np.arange(0.0, 20.0, 1.0 / 15.0)
    rotations = random_rotations(rng, (t.size, 24), max_deg=1.5)  # any two frames differ by <= 3 deg
    result = classify_motor(t, rotations)
    assert result.label is MotorLabel.ABSENT
    assert 0.5 < np.nanmax(result.angles_deg) < 3.0
    assert result.reason.startswith("Absent: no limb movement > 15 deg and 0 between 10 and 15 deg")


def stepped_about_axis(steps_deg: list[float], axis: np.ndarray, base_deg: float = 37.0) -> np.ndarray:
    """(S, 3, 3) rotations about one fixed axis whose consecutive relative angles are ``steps_deg``."""
    angles = np.deg2rad(base_deg + np.concatenate([[0.0], np.cumsum(steps_deg)]))
    return axis_angle_to_matrix(angles[:, None] * (axis / np.linalg.norm(axis)))


@pytest.mark.parametrize("axis", [np.array([1.0, 0.0, 0.0]), np.array([1.0, 2.0, -3.0])])
def test_threshold_edges_15_is_mild_10_is_mild_9_99_is_nothing(axis):
    steps = [15.0, 10.0, 9.99, 15.01, 0.0]
    rotations = np.tile(np.eye(3), (len(steps) + 1, 24, 1, 1))
    rotations[:, LEFT_ELBOW] = stepped_about_axis(steps, axis)
    result = classify_motor(np.arange(len(steps) + 1, dtype=float), rotations)
    elbow = result.joint_names.index("left_elbow")
    np.testing.assert_array_equal(result.angles_deg[:, elbow], steps)  # exact after rounding to 1e-6 deg
    assert result.mild[:, elbow].tolist() == [True, True, False, False, False]
    assert result.strong[:, elbow].tolist() == [False, False, False, True, False]
    assert (result.count_strong, result.count_mild) == (1, 2)
    assert result.label is MotorLabel.ABNORMAL


def test_three_mild_movements_are_abnormal_two_are_absent():
    t = np.arange(7, dtype=float)
    rotations = np.tile(np.eye(3), (7, 24, 1, 1))
    rotations[:, RIGHT_KNEE] = stepped_about_axis([12.0, 0.0, 12.0, 0.0, 12.0, 0.0], np.array([1.0, 0.0, 0.0]))
    assert classify_motor(t, rotations).label is MotorLabel.ABNORMAL
    rotations[:, RIGHT_KNEE] = stepped_about_axis([12.0, 0.0, 12.0, 0.0, 0.0, 0.0], np.array([1.0, 0.0, 0.0]))
    result = classify_motor(t, rotations)
    assert (result.label, result.count_mild) == (MotorLabel.ABSENT, 2)


@pytest.mark.parametrize(("strong_steps", "label"), [(3, MotorLabel.NORMAL), (2, MotorLabel.ABNORMAL),
                                                     (1, MotorLabel.ABNORMAL), (0, MotorLabel.ABSENT)])
def test_strong_counts_at_their_thresholds(strong_steps, label):
    steps = [20.0] * strong_steps + [0.0] * (6 - strong_steps)
    rotations = np.tile(np.eye(3), (7, 24, 1, 1))
    rotations[:, LEFT_KNEE] = stepped_about_axis(steps, np.array([0.0, 0.0, 1.0]))
    result = classify_motor(np.arange(7, dtype=float), rotations)
    assert (result.label, result.count_strong) == (label, strong_steps)


def nearest_by_brute_force(ts: np.ndarray, tolerance_s: float) -> list[tuple[int, int]]:
    """(frame, grid index) for integer-second grid points from ts[0], found by a plain loop."""
    chosen = []
    for k in range(int(ts[-1] - ts[0]) + 2):
        g = ts[0] + k
        i = min(range(ts.size), key=lambda n: (abs(ts[n] - g), n))
        if abs(ts[i] - g) <= tolerance_s:
            chosen.append((i, k))
    return chosen


def test_irregular_timestamps_are_sampled_by_time_not_index():
    rng = np.random.default_rng(1)
    fast = np.arange(0.0, 4.3, 1 / 7) + rng.uniform(-0.03, 0.03, 31)  # 7 Hz with jitter
    slow = np.arange(6.9, 12.0, 1 / 3)  # a 2.7 s dropout, then 3 Hz
    ts = np.sort(np.concatenate([fast, slow]))
    frame, grid = select_samples(ts, sample_rate_hz=1.0, sample_tolerance_s=0.4)
    assert list(zip(frame.tolist(), grid.tolist())) == nearest_by_brute_force(ts, 0.4)
    assert 5 not in grid and 6 not in grid and 7 in grid  # the dropout leaves grid points 5 and 6 empty
    assert np.abs(ts[frame] - (ts[0] + grid)).max() <= 1 / 6  # within half the slowest frame period

    t = np.arange(ts.size, dtype=float)  # same frames, a regular clock: sampling must differ
    aa = swing(ts, freq_hz=0.3)
    result = classify_motor(ts, aa)
    np.testing.assert_array_equal(result.sample_timestamps_s, ts[frame])
    gap_pair = int(np.flatnonzero(grid == 7)[0]) - 1  # pair 4 -> 7 spans the dropout
    assert np.isnan(result.angles_deg[gap_pair]).all() and not result.pair_compared[gap_pair]
    assert classify_motor(t, aa).sample_timestamps_s.size != result.sample_timestamps_s.size


def test_jittery_1fps_stream_keeps_every_grid_point():
    """The mesh pipeline runs at about 1 FPS on a Jetson: frames early or late by 0.3 s still count."""
    ts = np.arange(12.0) + np.random.default_rng(2).uniform(-0.3, 0.3, 12)
    _, grid = select_samples(ts, 1.0, 0.4, grid_origin_s=0.0)
    assert grid.tolist() == list(range(12))


def test_body_pose_only_and_axis_angle_layouts_agree():
    t = np.arange(0.0, 8.0, 0.2)
    aa = swing(t, freq_hz=0.4)
    mats = axis_angle_to_matrix(aa)
    full = classify_motor(t, mats)
    for layout in (mats[:, 1:], aa, aa.reshape(t.size, 72), aa[:, 1:].reshape(t.size, 69)):
        other = classify_motor(t, layout)
        np.testing.assert_allclose(other.angles_deg, full.angles_deg, atol=1e-6)
        assert other.label is full.label


def test_too_short_sequence_is_not_testable():
    t = np.arange(0.0, 1.5, 0.1)
    aa = still_pose_aa(t.size)
    aa[:, LEFT_KNEE, 0] = np.deg2rad(40.0) * t  # strong motion, but only two 1-FPS samples
    result = classify_motor(t, aa)
    assert result.label is MotorLabel.NOT_TESTABLE
    assert "2 samples" in result.reason and "needs >= 3 samples" in result.reason
    empty = classify_motor(np.zeros(0), np.zeros((0, 72)))
    assert empty.label is MotorLabel.NOT_TESTABLE and empty.angles_deg.shape == (0, 8)


@pytest.mark.parametrize(
    ("timestamps", "message"),
    [
        ([0.0, 1.0, 0.5, 2.0], r"timestamps_s\[2\]=0.5 after timestamps_s\[1\]=1.0 \(unsorted\)"),
        ([0.0, 1.0, 1.0, 2.0], r"timestamps_s\[2\]=1.0 after timestamps_s\[1\]=1.0 \(duplicate\)"),
        ([0.0, np.nan, 2.0, 3.0], r"expected finite values, got timestamps_s\[1\]=nan"),
    ],
)
def test_bad_timestamps_are_rejected_naming_the_index(timestamps, message):
    with pytest.raises(InputError, match=message):
        classify_motor(np.array(timestamps), still_pose_aa(4))


def test_bad_poses_are_rejected():
    t = np.arange(4.0)
    with pytest.raises(InputError, match=r"expected \(T, 24, 3, 3\).*got \(4, 24, 3, 2\)"):
        classify_motor(t, np.zeros((4, 24, 3, 2)))
    with pytest.raises(InputError, match=r"expected 4 frames to match timestamps_s, got 5"):
        classify_motor(t, still_pose_aa(5))
    aa = still_pose_aa(4)
    aa[2, 7, 1] = np.inf
    with pytest.raises(InputError, match=r"rotations\[2, 7\]: expected finite values"):
        classify_motor(t, aa)
    mats = np.tile(np.eye(3), (4, 24, 1, 1))
    mats[3, 10] *= 1.01  # scaled: not orthonormal
    with pytest.raises(InputError, match=r"rotations\[3, 10\]: expected a rotation matrix"):
        classify_motor(t, mats)
    mats[3, 10] = np.diag([1.0, 1.0, -1.0])  # a reflection, det -1
    with pytest.raises(InputError, match=r"det=-1.0000"):
        classify_motor(t, mats)


def test_config_is_validated():
    with pytest.raises(ConfigError, match="sample_tolerance_s"):
        MotorAlertnessConfig(sample_tolerance_s=0.5)
    with pytest.raises(ConfigError, match="mild_low_deg <= mild_high_deg <= strong_deg"):
        MotorAlertnessConfig(mild_low_deg=12.0, mild_high_deg=11.0)
    with pytest.raises(ConfigError, match="joints"):
        MotorAlertnessConfig(joints=(("a", 4), ("b", 4)))


def test_to_dict_is_json_with_null_for_uncompared_pairs():
    ts = np.array([0.0, 1.0, 2.0, 5.0, 6.0, 7.0])
    result = classify_motor(ts, swing(ts, 0.3))
    data = json.loads(json.dumps(result.to_dict()))
    assert data["label"] == result.label.value
    assert data["angles_deg"][2] == [None] * 8 and data["angles_deg"][0][2] == pytest.approx(result.angles_deg[0, 2])
