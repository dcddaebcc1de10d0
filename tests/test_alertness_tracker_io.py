"""Motor alertness: incremental tracker equals the batch function; file loading; the CLI."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from edgemesh.alertness import MotorAlertnessConfig, MotorAlertnessTracker, MotorLabel, classify_motor, load_sequence
from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.cli import alertness as alertness_cli
from edgemesh.errors import InputError


def irregular_stream(seed: int, duration_s: float = 25.0) -> tuple[np.ndarray, np.ndarray]:
    """About 7 Hz with jitter and two dropouts; knees and elbows move in bursts. -> (T,), (T, 24, 3, 3)."""
    rng = np.random.default_rng(seed)
    ts = np.cumsum(rng.uniform(0.09, 0.2, int(duration_s * 8)))
    ts = ts[(ts < duration_s) & ~((ts > 6.2) & (ts < 8.9)) & ~((ts > 15.0) & (ts < 16.6))]
    aa = np.zeros((ts.size, 24, 3))
    burst = (np.sin(ts / 3.0) > 0.3)[:, None]  # moves for a while, then lies still
    aa[:, [4, 5, 18, 19], 0] = burst * np.deg2rad(25.0) * np.sin(2 * np.pi * 0.37 * ts)[:, None]
    aa += rng.normal(scale=np.deg2rad(0.5), size=aa.shape)  # estimator jitter
    return ts, axis_angle_to_matrix(aa)


def assert_same_result(a, b):
    assert a.label is b.label
    np.testing.assert_array_equal(a.sample_timestamps_s, b.sample_timestamps_s)
    np.testing.assert_array_equal(a.angles_deg, b.angles_deg)  # NaN == NaN here
    assert (a.count_strong, a.count_mild, a.reason, a.frame_count) == (b.count_strong, b.count_mild, b.reason, b.frame_count)


@pytest.mark.parametrize("seed", [0, 1])
def test_tracker_equals_batch_over_a_sliding_window(seed):
    ts, rots = irregular_stream(seed)
    config = MotorAlertnessConfig(window_s=8.0)
    tracker = MotorAlertnessTracker(config)
    labels = set()
    for i, (t, rot) in enumerate(zip(ts, rots)):
        tracker.update(t, rot)
        window = ts[: i + 1] >= tracker.window_start_s
        expected = classify_motor(ts[: i + 1][window], rots[: i + 1][window], config, tracker.grid_origin_s)
        assert_same_result(tracker.result(), expected)
        labels.add(expected.label)
    assert {MotorLabel.NOT_TESTABLE, MotorLabel.NORMAL} <= labels  # the stream exercised several verdicts
    assert tracker.result().sample_timestamps_s.size <= 9  # window of 8 s at 1 FPS keeps <= 9 samples


def test_tracker_with_a_long_window_equals_batch_on_everything():
    ts, rots = irregular_stream(3)
    tracker = MotorAlertnessTracker(MotorAlertnessConfig(window_s=1000.0))
    for t, rot in zip(ts, rots):
        tracker.update(t, rot)
    assert_same_result(tracker.result(), classify_motor(ts, rots, MotorAlertnessConfig(window_s=1000.0)))


def test_long_dropout_is_cheap_and_still_equal():
    ts, rots = irregular_stream(5, duration_s=12.0)
    ts = np.where(ts > 6.0, ts + 3.0e7, ts)  # a year-long gap: no per-grid-point work across it
    tracker = MotorAlertnessTracker(MotorAlertnessConfig(window_s=1e9))
    for t, rot in zip(ts, rots):
        tracker.update(t, rot)
    assert_same_result(tracker.result(), classify_motor(ts, rots, MotorAlertnessConfig(window_s=1e9)))
    assert tracker.result().sample_timestamps_s.size == 12


def test_tracker_and_batch_break_ties_to_the_earlier_frame():
    ts = np.array([0.0, 0.75, 1.25, 2.0, 3.0])  # 0.75 and 1.25 are both 0.25 s from grid point 1
    rots = axis_angle_to_matrix(np.zeros((5, 24, 3)))
    tracker = MotorAlertnessTracker()
    for t, rot in zip(ts, rots):
        tracker.update(t, rot)
    np.testing.assert_array_equal(tracker.result().sample_timestamps_s, [0.0, 0.75, 2.0, 3.0])
    assert_same_result(tracker.result(), classify_motor(ts, rots))


def test_tracker_rejects_bad_frames_and_keeps_its_state():
    ts, rots = irregular_stream(4, duration_s=6.0)
    tracker = MotorAlertnessTracker()
    for t, rot in zip(ts, rots):
        tracker.update(t, rot)
    before = tracker.result()
    with pytest.raises(InputError, match=r"timestamp_s: expected after the previous frame's"):
        tracker.update(ts[-1], rots[-1])
    bad = rots[-1].copy()
    bad[4, 0, 0] = np.nan
    with pytest.raises(InputError, match=r"rotations\[0, 4\]: expected finite values"):
        tracker.update(ts[-1] + 0.1, bad)
    with pytest.raises(InputError, match=r"frame at t=.* got \(1, 24, 2\)"):
        tracker.update(ts[-1] + 0.1, np.zeros((24, 2)))
    assert_same_result(tracker.result(), before)
    tracker.update(ts[-1] + 0.1, np.zeros(72))  # axis-angle frames are accepted too


def sequence_arrays(duration_s: float = 6.0) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(int(duration_s * 10) + 1) / 10.0
    aa = np.zeros((t.size, 24, 3))
    aa[:, 4, 0] = np.deg2rad(30.0) * np.sin(2 * np.pi * 0.4 * t)
    return t, aa


def test_load_sequence_npz_and_json(tmp_path):
    t, aa = sequence_arrays()
    np.savez(tmp_path / "a.npz", timestamps_s=t, rotations=axis_angle_to_matrix(aa))
    (tmp_path / "a.json").write_text(json.dumps({"timestamps_s": t.tolist(), "pose_aa": aa.reshape(-1, 72).tolist()}))
    from_npz, from_json = load_sequence(tmp_path / "a.npz"), load_sequence(tmp_path / "a.json")
    assert (from_npz.pose_key, from_npz.pose.shape) == ("rotations", (t.size, 24, 3, 3))
    assert (from_json.pose_key, from_json.pose.shape) == ("pose_aa", (t.size, 72))
    a = classify_motor(from_npz.timestamps_s, from_npz.pose)
    b = classify_motor(from_json.timestamps_s, from_json.pose)
    np.testing.assert_allclose(a.angles_deg, b.angles_deg, atol=1e-6)


def test_load_sequence_errors(tmp_path):
    np.savez(tmp_path / "no_time.npz", pose_aa=np.zeros((3, 72)))
    with pytest.raises(InputError, match=r"expected key 'timestamps_s', got keys \['pose_aa'\]"):
        load_sequence(tmp_path / "no_time.npz")
    (tmp_path / "both.json").write_text(json.dumps({"timestamps_s": [0], "pose_aa": [[0] * 72], "rotations": []}))
    with pytest.raises(InputError, match=r"exactly one of \['rotations', 'pose_aa'\]"):
        load_sequence(tmp_path / "both.json")
    np.savez(tmp_path / "pickled.npz", timestamps_s=np.arange(2.0), pose_aa=np.array([None, {}], dtype=object))
    with pytest.raises(InputError, match="expected plain numeric arrays"):
        load_sequence(tmp_path / "pickled.npz")
    (tmp_path / "ragged.json").write_text(json.dumps({"timestamps_s": [0, 1], "pose_aa": [[0] * 72, [0] * 3]}))
    with pytest.raises(InputError, match="pose_aa: expected a rectangular array of numbers"):
        load_sequence(tmp_path / "ragged.json")
    with pytest.raises(FileNotFoundError, match="not found"):
        load_sequence(tmp_path / "missing.npz")


def run_cli(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="edgemesh")
    alertness_cli.add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(argv)
    return args.func(args)


def test_cli_prints_label_table_and_reason(tmp_path, capsys):
    t, aa = sequence_arrays()
    np.savez(tmp_path / "walk.npz", timestamps_s=t, pose_aa=aa.reshape(-1, 72))
    assert run_cli(["alertness", str(tmp_path / "walk.npz")]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == "motor alertness: normal"
    assert "left_knee" in out and "right_wrist" in out and "**" in out
    assert "samples: 7 at 1 Hz over 6.0 s (from 61 frames)" in out
    assert "reason: Normal: " in out


def test_cli_json_and_min_samples(tmp_path, capsys):
    t, aa = sequence_arrays(duration_s=2.0)  # 3 samples at 1 FPS
    (tmp_path / "short.json").write_text(json.dumps({"timestamps_s": t.tolist(), "pose_aa": aa.reshape(-1, 72).tolist()}))
    assert run_cli(["alertness", str(tmp_path / "short.json"), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["label"] != "not_testable" and len(data["sample_timestamps_s"]) == 3
    assert run_cli(["alertness", str(tmp_path / "short.json"), "--json", "--min-samples", "4"]) == 0
    assert json.loads(capsys.readouterr().out)["label"] == "not_testable"


def test_cli_reports_bad_input_without_a_traceback(tmp_path, capsys):
    np.savez(tmp_path / "bad.npz", timestamps_s=np.array([0.0, 2.0, 1.0]), pose_aa=np.zeros((3, 72)))
    assert run_cli(["alertness", str(tmp_path / "bad.npz")]) == 2
    assert "error: timestamps_s: expected strictly increasing" in capsys.readouterr().err
