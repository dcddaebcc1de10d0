"""What the loop produces besides FrameResults: tracker prediction between detector runs, the
triage report (JSON, CSV), overlays on RGB or IR, the MP4 and the alertness timeline."""

from __future__ import annotations

import csv
import dataclasses
import json

import cv2
import numpy as np
import pytest

from edgemesh.modality import Modality
from edgemesh.runtime.budget import BudgetParams
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.inputs import SkipRecord
from edgemesh.runtime.outputs import LABEL_BGR, VideoSink, overlay_image, timeline_image
from edgemesh.runtime.pipeline import Pipeline
from edgemesh.runtime.results import FrameResult, PersonResult
from edgemesh.runtime.triage import TriageBook, reason_key
from edgemesh.track.tracker import TrackerParams
from pipeline_fixtures import fallback_config, models


@pytest.fixture(scope="module")
def run(recording, tmp_path_factory):
    """A pipeline with vertices over the recording: (pipeline, frames, results)."""
    export, body = models(tmp_path_factory)
    p = Pipeline(fallback_config(), recording.calibration, export, body_model=body, return_vertices=True)
    frames = list(recording)
    return p, frames, [p.process(f) for f in frames]


def test_detector_every_third_frame_and_tracker_prediction_between(recording, tmp_path_factory):
    export, body = models(tmp_path_factory)
    config = load_runtime_config("cpu-2core")
    config = dataclasses.replace(
        config, detector=dataclasses.replace(config.detector, kind="lidar_cluster", fallbacks=(), detect_every_n_frames=3),
        tracker=TrackerParams(min_hits=1), budget=BudgetParams(frame_budget_ms=60_000.0))
    p = Pipeline(config, recording.calibration, export, body_model=body)
    results = [p.process(f) for f in recording]
    for k, r in enumerate(results):
        assert r.persons, k
        detected = [bool(person.boxes_xyxy) for person in r.persons]
        assert all(detected) if k % 3 == 0 else not any(detected), (k, detected)  # predicted boxes carry no detection
        assert all(person.joints_cam is not None for person in r.persons)
        assert r.detectors == (("lidar_cluster",) if k % 3 == 0 else ())
    assert p.finish().run["detector_runs"] == {"lidar_cluster": 2}
    assert {p_.track_id for p_ in results[1].persons} <= {p_.track_id for p_ in results[0].persons}


def test_triage_book_counts_frames_labels_and_reasons(tmp_path):
    book = TriageBook()
    rot = np.tile(np.eye(3, dtype=np.float32), (24, 1, 1))

    def person(track_id: int, label: str, x: float) -> PersonResult:
        joints = np.zeros((24, 3), np.float32) + [x, 0, 5]
        return PersonResult(track_id, {Modality.LIDAR: np.array([0, 0, 10, 20])}, np.array([0, 0, 10, 20]),
                            (Modality.LIDAR,), {Modality.LIDAR: 0.9}, rot, np.zeros(10), np.array([x, 0, 5]), joints,
                            alertness={"label": label, "reason": f"{label} because", "count_strong": 0, "count_mild": 0})

    for k, label in enumerate(["not_testable", "not_testable", "absent", "normal"]):
        skips = (SkipRecord(Modality.IR, f"stale: +0.{k}20 s from the frame time"),)
        book.add(FrameResult(k, 0.1 * k, (person(1, label, 1.0), person(2, "absent", -1.0)),
                             {"total": 10.0 + k, "mesh": 2.0}, skip_records=skips))
    book.add(FrameResult(4, 0.4, skipped=True, skip_records=(SkipRecord(None, "no valid sensor input"),)))
    report = book.report(["a note"])
    run = report.run
    assert run["frames"] == 5 and run["skipped_frames"] == 1 and run["mean_stage_ms"]["mesh"] == 2.0
    assert run["skip_reasons"]["validate/ir: stale: # s from the frame time"] == 4  # numbers masked, counted together
    first = report.casualties[0]
    assert first["label"] == "normal" and first["frames"] == 4 and first["mean_position_cam_m"] == [1.0, 0.0, 5.0]
    assert [e["label"] for e in first["timeline"]] == ["not_testable", "absent", "normal"]
    json_path, csv_path = report.write(tmp_path)
    assert json.loads(json_path.read_text())["notes"] == ["a note"]
    rows = list(csv.DictReader(csv_path.open()))
    assert [r["track_id"] for r in rows] == ["1", "2"] and rows[1]["label"] == "absent" and rows[0]["mean_z_m"] == "5.0"
    assert reason_key("detect", "rgb", "onnx: 3 of 10 rows") == "detect/rgb: onnx: # of # rows"


def test_overlay_draws_meshes_on_rgb_or_on_ir_without_rgb(run, recording):
    p, frames, results = run
    frame, result = frames[-1], results[-1]
    assert all(person.vertices_cam is not None for person in result.persons)
    image = overlay_image(frame, result, p.calib, p.body.faces)
    rgb_bgr = cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR)
    assert image.shape == rgb_bgr.shape and (image != rgb_bgr).any(axis=2).mean() > 0.005
    no_rgb = dataclasses.replace(frame, rgb=None)
    ir_image = overlay_image(no_rgb, result, p.calib, p.body.faces)
    assert ir_image.shape == (*frame.ir.shape, 3)
    assert (ir_image != cv2.cvtColor(frame.ir, cv2.COLOR_GRAY2BGR)).any(axis=2).mean() > 0.005
    assert overlay_image(dataclasses.replace(no_rgb, ir=None), result, p.calib, p.body.faces) is None


def test_video_and_timeline_pictures(run, tmp_path):
    p, frames, results = run
    sink = VideoSink(tmp_path / "v.mp4", fps=10.0)
    for f, r in zip(frames[:3], results[:3]):
        sink.write(overlay_image(f, r, p.calib, p.body.faces))
    sink.write(np.zeros((100, 100, 3), np.uint8))  # another size is resized to the first
    sink.close()
    capture = cv2.VideoCapture(str(tmp_path / "v.mp4"))
    count = 0
    while capture.read()[0]:
        count += 1
    assert count == 4
    casualties = [{"track_id": 1, "first_seen_s": 0.0, "last_seen_s": 10.0,
                   "timeline": [{"t_s": 3.0, "label": "absent"}, {"t_s": 6.0, "label": "normal"}]},
                  {"track_id": 2, "first_seen_s": 5.0, "last_seen_s": 10.0, "timeline": []}]
    image = timeline_image(casualties)
    row = image[40 + 13]  # the middle of the first row
    colours = {tuple(int(c) for c in px) for px in row}
    assert {LABEL_BGR["not_testable"], LABEL_BGR["absent"], LABEL_BGR["normal"]} <= colours
    assert LABEL_BGR["abnormal"] not in colours


def test_a_folder_of_images_and_point_clouds_runs_like_a_recording(recording, tmp_path_factory, tmp_path):
    import shutil

    from edgemesh.io.folder_source import FolderSource
    from edgemesh.runtime.sources import open_source

    folder = tmp_path / "sensors"
    shutil.copytree(recording.recording.path, folder, ignore=shutil.ignore_patterns("*.jsonl", "recording.yaml"))
    source = open_source(folder, rate_hz=10.0)
    assert isinstance(source, FolderSource) and len(source) == len(recording)
    export, body = models(tmp_path_factory)
    p = Pipeline(fallback_config(), source.calibration, export, body_model=body)
    results = [p.process(f) for f in source]
    assert not any(r.skipped for r in results) and results[-1].timestamp_s == pytest.approx(0.5)
    assert len(results[-1].persons) >= 2
