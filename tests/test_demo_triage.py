"""The bundled defaults end to end: the demo recording through the committed mesh graphs and the
committed learned detector under ``cpu-2core``, as the README's main command runs it.

The demo shows two casualties for 10 s: one walking (ground truth ``normal``) and one lying still
(``absent``), with the LiDAR gone for frames 40-59. The triage report must hold exactly those two
casualties, with those labels. This depends on the committed models: retraining either can make
it fail, which is the point. Session 13's default (64 x 48, export/configs/tiny64_merged.yaml) is the
first mesh model that also reads both right with the true boxes handed in (session 5's model read
the walker ``absent`` there: its label rested on the detector's box jitter, session 7). With RGB and
LiDAR alone both read right with session 31's box refiner; with session 30's and session 32's the still casualty
reads abnormal (an expected failure), and before session 29 a two-frame phantom track was listed). The labels of one recording are fragile: ``edgemesh triage-score`` over many recordings is the arbiter of
a model's motion labels.
"""

from __future__ import annotations

import dataclasses
from collections import Counter, defaultdict

import pytest

from edgemesh.cli.run import DEMO_DIR
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.pipeline import Pipeline
from edgemesh.runtime.sources import RecordingSource
from pipeline_fixtures import match_ground_truth

# LiDAR refines depth to decimetres; through the LiDAR gap the track's carried depth was 0.1-1.3 m
# off and the size fallback (no LiDAR yet, an implausible image depth) 1.6 m: the weak model's own
# image-only depth was 25-32 m off.
PELVIS_DEPTH_BOUND_M = 2.5


def _run_demo(sensors=MODALITIES):
    """The demo under cpu-2core with ``sensors``, its frame budget lifted: on a loaded machine the
    budget policy (detect less often) would make the run depend on the machine's speed, not on the models."""
    source = RecordingSource(DEMO_DIR, sensors)
    config = load_runtime_config("cpu-2core")
    config = dataclasses.replace(config, budget=dataclasses.replace(config.budget, frame_budget_ms=1e9))
    pipeline = Pipeline(config, source.calibration, sensors=sensors)
    votes: dict[int, Counter] = defaultdict(Counter)  # track id -> ground-truth ids it matched
    results = []
    for i, frame in enumerate(source):
        result = pipeline.process(frame)
        results.append(result)
        for gt_id, person in match_ground_truth(result.persons, source.ground_truth(i)["people"]).items():
            votes[person.track_id][gt_id] += 1
    return source, results, pipeline.finish(), votes


@pytest.fixture(scope="module")
def demo_run():
    return _run_demo()


def _assert_truth_labels(demo) -> None:
    source, results, report, votes = demo
    assert not any(r.skipped for r in results)
    truth = {p["id"]: p["motor_label"] for p in source.ground_truth(0)["people"]}
    assert truth == {0: "normal", 1: "absent"}
    labels = {}
    for casualty in report.casualties:
        track = casualty["track_id"]
        assert track in votes, f"track {track} ({casualty['label']}) never matched a casualty: a phantom"
        gt_id, _ = votes[track].most_common(1)[0]
        labels[gt_id] = casualty["label"]
    assert len(report.casualties) == 2, [(c["track_id"], c["label"]) for c in report.casualties]
    assert labels == truth


def test_the_demo_yields_the_walker_normal_and_the_still_casualty_absent(demo_run):
    _assert_truth_labels(demo_run)


@pytest.mark.xfail(strict=True, reason="with session 32's box refiner the demo's still casualty reads abnormal from "
                   "RGB and LiDAR alone (every sensor: both right); over 43 triage recordings it is level with session "
                   "31's and lists fewer still casualties as normal (edgemesh/models/box_refiner/README.md, session 32); "
                   "so too with the zoom on (session 33) and with the box rescorer (session 34)")
def test_the_demo_labels_hold_with_rgb_and_lidar_alone():
    """Without IR too (an expected failure until session 28: session 25's detector listed a two-frame phantom
    track; session 29's did not, and its boxes read both right; with session 30's refiner the still casualty read
    abnormal, an expected failure again; session 31's refiner read both right; session 32's reads it abnormal)."""
    _assert_truth_labels(_run_demo((Modality.RGB, Modality.LIDAR)))


def _run_demo_with_truth_boxes():
    """The demo with the ground truth's RGB boxes handed in as caller boxes: detection out of the question.
    -> source, results, the finished pipeline, votes (track id -> ground-truth ids it matched)."""
    source = RecordingSource(DEMO_DIR)
    config = load_runtime_config("cpu-2core")
    config = dataclasses.replace(config, budget=dataclasses.replace(config.budget, frame_budget_ms=1e9),
                                 detector=dataclasses.replace(config.detector, kind="caller", fallbacks=()))
    pipeline = Pipeline(config, source.calibration)
    votes: dict[int, Counter] = defaultdict(Counter)
    results = []
    for i, frame in enumerate(source):
        people = [p for p in source.ground_truth(i)["people"] if p["rgb"]["box_xyxy"] is not None]
        result = pipeline.process(frame, boxes=[p["rgb"]["box_xyxy"] for p in people])
        results.append(result)
        for gt_id, person in match_ground_truth(result.persons, people).items():
            votes[person.track_id][gt_id] += 1
    return source, results, pipeline, votes


@pytest.fixture(scope="module")
def truth_boxes_run():
    return _run_demo_with_truth_boxes()


def test_the_demo_labels_hold_with_the_true_boxes(truth_boxes_run):
    """Detection taken out of the question: the labels come from the mesh model seeing the walker move."""
    source, results, pipeline, votes = truth_boxes_run
    _assert_truth_labels((source, results, pipeline.finish(), votes))


def test_the_demo_places_both_casualties_in_depth(demo_run):
    source, results, _, _ = demo_run
    for i, result in enumerate(results[5:], start=5):
        people = source.ground_truth(i)["people"]
        found = match_ground_truth(result.persons, people)
        for gt in people:
            # A partly hidden casualty (occlusion 1: frames ~55-63, the walker in front of the lying
            # one) takes the occluder's LiDAR depth: a known limit of the box-core depth, not tested here.
            if gt["id"] in found and gt["rgb"]["occlusion"] == 0:
                depth = found[gt["id"]].joints_cam[0][2]
                assert abs(depth - gt["transl_cam"][2]) < PELVIS_DEPTH_BOUND_M, (i, gt["id"], depth,
                                                                                 found[gt["id"]].depth_source)


def test_the_casualty_the_walker_hides_is_kept_out_of_its_evidence(truth_boxes_run):
    """The demo with the ground truth's boxes as caller boxes (detection taken out of the question):
    while the walker passes in front of the lying casualty (ground truth occlusion >= 1) the casualty
    is flagged ``occluded`` and those frames never become alertness samples; before the walker comes
    near (frames 5-40) nobody is flagged."""
    source, results, pipeline, _ = truth_boxes_run
    hidden, flagged, occluded_times = 0, 0, defaultdict(set)
    for i, result in enumerate(results):
        people = [p for p in source.ground_truth(i)["people"] if p["rgb"]["box_xyxy"] is not None]
        found = match_ground_truth(result.persons, people)
        if 5 <= i <= 40:
            assert not any(p.occluded for p in result.persons), i
        for gt in people:
            if gt["id"] in found and found[gt["id"]].occluded:
                occluded_times[found[gt["id"]].track_id].add(result.timestamp_s)
            if gt["rgb"]["occlusion"] >= 1 and gt["id"] in found:
                hidden += 1
                flagged += found[gt["id"]].occluded
    assert hidden >= 5 and flagged >= 0.8 * hidden, (hidden, flagged)
    for track, times in occluded_times.items():
        samples = pipeline.alertness.trackers[track].result().sample_timestamps_s
        assert not times & set(samples.tolist()), (track, sorted(times & set(samples.tolist())))
