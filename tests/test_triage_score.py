"""DARPA-style triage scoring: hand-made reports against hand-made truth, the demo's own ground truth
(its oracle labels), and the CLI end to end on the first frames of the demo."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from edgemesh.cli.run import DEMO_DIR
from edgemesh.runtime.sources import RecordingSource
from edgemesh.runtime.triage_score import TruthCasualty, confusion, score_report, truth_casualties


def _truth():
    return [TruthCasualty(0, "normal", np.array([0.0, 0.0, 5.0]), "normal"),
            TruthCasualty(1, "absent", np.array([3.0, 0.0, 8.0]), "absent"),
            TruthCasualty(2, "abnormal", np.array([-4.0, 0.0, 12.0]), "normal")]


def _report(track, label, pos):
    return {"track_id": track, "label": label, "mean_position_cam_m": pos}


def test_right_wrong_abstained_missed_and_phantoms_score_as_darpa():
    reports = [_report(7, "normal", [0.3, 0.1, 5.4]),  # casualty 0, right: +1
               _report(8, "normal", [3.5, 0.0, 7.0]),  # casualty 1 (1.1 m off), wrong: -1
               _report(9, "not_testable", [-4.0, 0.2, 13.5]),  # casualty 2, abstained: 0
               _report(10, "absent", [10.0, 0.0, 20.0]),  # nobody within 2 m: a phantom
               _report(11, "absent", None)]  # never meshed: no position, a phantom
    s = score_report(reports, _truth())
    by_id = {c["gt_id"]: c for c in s["casualties"]}
    assert [by_id[i]["points"] for i in range(3)] == [1, -1, 0]
    assert by_id[1]["track_id"] == 8 and by_id[1]["distance_m"] == pytest.approx(np.hypot(0.5, 1.0), abs=1e-3)
    assert s["points"] == 0 and (s["right"], s["wrong"], s["abstained"], s["missed"]) == (1, 1, 1, 0)
    assert s["phantom_tracks"] == [10, 11]
    assert s["oracle_points"] == 1  # oracle: right, right, wrong
    assert confusion(s["casualties"]) == {"abnormal": {"not_testable": 1}, "absent": {"normal": 1},
                                          "normal": {"normal": 1}}


def test_matching_is_one_to_one_and_bounded_by_the_tolerance():
    truth = _truth()[:2]
    # both reports sit nearest casualty 0; Hungarian gives the second one to nobody (casualty 1 is 3.9 m away)
    s = score_report([_report(1, "normal", [0.0, 0.0, 5.2]), _report(2, "absent", [0.5, 0.0, 5.0])], truth)
    assert [c["reported"] for c in s["casualties"]] == ["normal", None] and s["phantom_tracks"] == [2]
    assert s["missed"] == 1 and s["points"] == 1
    far = score_report([_report(1, "normal", [0.0, 0.0, 7.01])], truth, tolerance_m=2.0)
    assert far["casualties"][0]["reported"] is None and far["phantom_tracks"] == [1]


def test_a_casualty_never_visible_enough_and_not_found_is_hidden_not_missed():
    hidden = TruthCasualty(5, "absent", np.array([1.0, 0.0, 9.0]), "absent", visible_max=0.1)
    seen = TruthCasualty(6, "normal", np.array([-1.0, 0.0, 9.0]), "normal", visible_max=0.9)
    s = score_report([], [hidden, seen])
    assert (s["hidden"], s["missed"], s["points"]) == (1, 1, 0)
    assert confusion(s["casualties"]) == {"absent": {"hidden": 1}, "normal": {"missed": 1}}
    found = score_report([_report(1, "absent", [1.0, 0.0, 9.5])], [hidden])  # found anyway: scored as usual
    assert (found["hidden"], found["right"], found["points"]) == (0, 1, 1)


def test_the_demo_truth_gives_each_casualty_its_label_and_an_oracle_that_agrees():
    source = RecordingSource(DEMO_DIR)
    truth = truth_casualties([source.ground_truth(i) for i in range(len(source))])
    assert [(t.gt_id, t.motor_label) for t in truth] == [(0, "normal"), (1, "absent")]
    assert [t.oracle_label for t in truth] == ["normal", "absent"]  # Algorithm 2 on the true poses
    assert all(t.visible_max > 0.5 for t in truth)
    lying = truth[1].position_cam_m
    assert 2.0 < lying[2] < 15.0  # the lying casualty's pelvis, metres in front of the camera


def test_cli_scores_a_recording_and_writes_its_tables(tmp_path):
    # the demo's first 25 frames: 2.5 s, too short to judge (not testable) -> 0 points, nobody wrong
    short = tmp_path / "demo_short"
    short.mkdir()
    for name in ("calibration.yaml", "recording.yaml"):
        (short / name).write_bytes((DEMO_DIR / name).read_bytes())
    for name in ("gt.jsonl", "timestamps.jsonl"):
        lines = (DEMO_DIR / name).read_text().splitlines()[:25]
        (short / name).write_text("\n".join(lines) + "\n")
    for sensor in ("rgb", "lidar", "ir"):
        (short / sensor).symlink_to(DEMO_DIR / sensor)
    out = tmp_path / "score"
    proc = subprocess.run([sys.executable, "-m", "edgemesh.cli.main", "triage-score", str(short), "--out", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    doc = json.loads((out / "triage_score.json").read_text())
    assert doc["totals"]["casualties_n"] == 2 and doc["totals"]["wrong"] == 0
    assert doc["totals"]["points"] == doc["totals"]["right"] - doc["totals"]["wrong"]
    assert "| truth | normal |" in (out / "triage_score.md").read_text()
    # again with the boxes jittered, against the first run: still too short to judge, so difference 0, within noise
    again = subprocess.run([sys.executable, "-m", "edgemesh.cli.main", "triage-score", str(short), "--compare",
                            str(out / "triage_score.json"), "--box-jitter-px", "0.5", "--jitter-seed", "3",
                            "--out", str(tmp_path / "again")], capture_output=True, text=True)
    assert again.returncode == 0, again.stderr[-2000:]
    doc2 = json.loads((tmp_path / "again" / "triage_score.json").read_text())
    assert doc2["box_jitter"] == {"sigma_px": 0.5, "seed": 3}
    assert (doc2["compared"]["difference"], doc2["compared"]["recordings_changed"], doc2["compared"]["p_value"]) == (0, 0, 1.0)
    assert "within the score's noise" in again.stdout
    negative = subprocess.run([sys.executable, "-m", "edgemesh.cli.main", "triage-score", str(short), "--box-jitter-px",
                               "-1"], capture_output=True, text=True)
    assert negative.returncode == 2 and "expected a sigma of 0 px (off) or more, got -1" in negative.stderr
    other = subprocess.run([sys.executable, "-m", "edgemesh.cli.main", "triage-score", str(DEMO_DIR), "--compare",
                            str(out / "triage_score.json")], capture_output=True, text=True)
    assert other.returncode == 2 and "expected the same recordings" in other.stderr  # refused before the run
    bad = subprocess.run([sys.executable, "-m", "edgemesh.cli.main", "triage-score", str(tmp_path / "nowhere")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "nowhere" in bad.stderr


def test_box_refiner_flags_turn_the_refiner_on_and_off_in_the_scored_config():
    import argparse

    from edgemesh.cli import triage_score
    from edgemesh.runtime.config import load_runtime_config

    parser = argparse.ArgumentParser()
    triage_score.add_parser(parser.add_subparsers())
    plain = triage_score.scoring_config(parser.parse_args(["triage-score", "rec"]))
    off = triage_score.scoring_config(parser.parse_args(["triage-score", "rec", "--no-box-refiner"]))
    bundled = triage_score.scoring_config(parser.parse_args(["triage-score", "rec", "--box-refiner"]))
    other = triage_score.scoring_config(parser.parse_args(["triage-score", "rec", "--box-refiner", "some/dir"]))
    assert plain.detector.box_refiner == load_runtime_config("cpu-2core").detector.box_refiner  # the profile's
    assert not off.detector.box_refiner and not off.detector.box_rescorer and off.alertness == plain.alertness
    assert plain.detector.box_rescorer  # cpu-2core's
    no_rescorer = triage_score.scoring_config(parser.parse_args(["triage-score", "rec", "--no-box-rescorer"]))
    assert no_rescorer.detector.box_refiner and not no_rescorer.detector.box_rescorer
    assert bundled.detector.box_refiner and bundled.detector.box_refiner_dir is None
    assert other.detector.box_refiner and other.detector.box_refiner_dir == "some/dir"
    assert bundled.alertness == plain.alertness and bundled.budget.frame_budget_ms == 1e9
    with pytest.raises(SystemExit):  # on and off at once: argparse refuses
        parser.parse_args(["triage-score", "rec", "--box-refiner", "--no-box-refiner"])
