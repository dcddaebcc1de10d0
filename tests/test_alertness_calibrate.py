"""Algorithm 2's thresholds calibrated on recordings: replaying logged rotations at each threshold,
choosing the best setting, and ``edgemesh triage-score --calibrate`` end to end on the demo."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
import yaml

from edgemesh.alertness.calibrate import best_setting, held_out_points, relabel, replay_labels, threshold_grid
from edgemesh.alertness.motor import MotorAlertnessConfig
from edgemesh.cli.run import DEMO_DIR
from edgemesh.errors import InputError
from edgemesh.runtime.stages.alertness import AlertnessBook
from edgemesh.runtime.triage_score import TruthCasualty, score_report

LEFT_KNEE = 4


def _knee_turning(deg_per_s: float, seconds: float = 6.0, rate_hz: float = 10.0) -> list[tuple[float, np.ndarray]]:
    """Frames of a body whose left knee turns steadily about x: deg_per_s between 1-s samples."""
    frames = []
    for t in np.arange(0.0, seconds + 1e-9, 1.0 / rate_hz):
        a = np.deg2rad(deg_per_s * t)
        rot = np.tile(np.eye(3), (24, 1, 1))
        rot[LEFT_KNEE] = [[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]]
        frames.append((float(t), rot))
    return frames


def test_a_movement_between_the_thresholds_reads_by_the_grid_setting():
    updates = {7: _knee_turning(12.0), 8: _knee_turning(0.0)}
    thesis = MotorAlertnessConfig()
    grid = {c.strong_deg: c for c in threshold_grid(thesis)}
    assert grid[15.0].mild_low_deg == 10.0 and grid[15.0].mild_high_deg == 15.0
    assert replay_labels(updates, thesis)[7]["label"] == "abnormal"  # 12 deg: mild at the thesis's 10-15
    assert replay_labels(updates, grid[10.0])[7]["label"] == "normal"  # strong above 10
    assert replay_labels(updates, grid[20.0])[7]["label"] == "absent"  # 12 deg is below the 13.3 deg mild band
    assert {replay_labels(updates, c)[8]["label"] for c in grid.values()} == {"absent"}  # still: absent at every setting


def test_relabelled_reports_score_and_the_best_setting_wins_ties_near_the_thesis():
    truth = [TruthCasualty(0, "normal", np.array([0.0, 0.0, 5.0]), "normal")]
    report = [{"track_id": 7, "label": "abnormal", "count_strong": 0, "count_mild": 6,
               "mean_position_cam_m": [0.1, 0.0, 5.0]}]
    assert score_report(report, truth)["points"] == -1
    fixed = relabel(report, replay_labels({7: _knee_turning(12.0)}, threshold_grid(MotorAlertnessConfig(), [10.0])[0]))
    assert fixed[0]["label"] == "normal" and fixed[0]["count_strong"] == 6 and report[0]["label"] == "abnormal"
    assert score_report(fixed, truth)["points"] == 1
    rows = [{"strong_deg": s, "points": p, "wrong": w} for s, p, w in ((8.0, 2, 1), (12.0, 2, 1), (20.0, 2, 0), (5.0, 1, 0))]
    assert best_setting(rows)["strong_deg"] == 20.0  # fewest wrong among the most points
    rows[2]["wrong"] = 1
    assert best_setting(rows)["strong_deg"] == 12.0  # then nearest 15 deg


def _grid(points_per_recording):
    return [{"strong_deg": s, "points_per_recording": list(p), "wrong_per_recording": [0] * len(p)}
            for s, p in zip((5.0, 10.0, 15.0), points_per_recording)]


def test_held_out_points_equal_the_in_sample_best_when_one_setting_wins_everywhere_and_fall_on_noise():
    clear = _grid([[0] * 6, [1] * 6, [-1] * 6])  # 10 deg best on every recording
    h = held_out_points(clear, folds=2, repeats=20)
    assert (h["mean_points"], h["sd_points"]) == (6.0, 0.0)
    rng = np.random.default_rng(3)
    noise = _grid(rng.choice([-1, 0, 1], size=(3, 30)))  # no setting is better: picking one on half overfits
    in_sample = max(sum(r["points_per_recording"]) for r in noise)
    assert held_out_points(noise, folds=2, repeats=50)["mean_points"] < in_sample
    with pytest.raises(ValueError, match="at least 2 recordings"):
        held_out_points(_grid([[1], [0], [0]]), folds=2)


def test_cli_calibrates_on_the_demo_and_its_running_row_is_the_plain_score(tmp_path):
    out = tmp_path / "cal"
    proc = subprocess.run([sys.executable, "-m", "edgemesh.cli.main", "triage-score", str(DEMO_DIR), "--calibrate",
                           "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    plain = json.loads((out / "triage_score.json").read_text())["totals"]
    doc = json.loads((out / "alertness_calibration.json").read_text())
    running = next(r for r in doc["rows"] if r["strong_deg"] == MotorAlertnessConfig().strong_deg)
    assert (running["points"], running["right"], running["wrong"]) == (plain["points"], plain["right"], plain["wrong"])
    assert doc["best"]["points"] == max(r["points"] for r in doc["rows"])
    assert all(sum(r["points_per_recording"]) == r["points"] and len(r["points_per_recording"]) == 1 for r in doc["rows"])
    # Both demo casualties were replayed from logged rotations (with the default mesh model their labels
    # hold over the whole grid, so the points alone cannot show it).
    assert doc["replayed_per_recording"] == [2]
    section = yaml.safe_load((out / "alertness.yaml").read_text())["alertness"]
    assert section == {k: doc["best"][k] for k in ("strong_deg", "mild_low_deg", "mild_high_deg")}
    assert (out / "alertness_calibration.png").stat().st_size > 0 and "(best)" in (out / "alertness_calibration.md").read_text()


def test_the_alertness_book_logs_accepted_updates_only_when_asked():
    book = AlertnessBook(MotorAlertnessConfig())
    frames = _knee_turning(12.0, seconds=2.0)
    book.update(1, *frames[0])
    assert book.log is None
    book.log = {}
    for t, rot in frames[1:4]:
        book.update(1, t, rot)
    with pytest.raises(InputError):
        book.update(1, frames[2][0], frames[2][1])  # not after the previous frame: refused, not logged
    assert [t for t, _ in book.log[1]] == [f[0] for f in frames[1:4]]
    frames[1][1][LEFT_KNEE, 0, 0] = 5.0  # the log holds copies
    assert book.log[1][0][1][LEFT_KNEE, 0, 0] == 1.0
