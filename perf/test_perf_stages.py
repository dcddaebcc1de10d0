"""Per-stage speed on the demo, each stage as the runtime config builds it, against that config's budget.

Run: pytest perf/test_perf_stages.py -s   (prints each median and the budget it is held to)

Stages: LiDAR projection of a 128-beam sweep (131,072 returns) into every camera; the detection
stage's primary detector and its fallbacks on a demo frame (association included); person crops
of every modality for one and four people; SMPL decoding (joints only, and with the 6,890
vertices) for one and four people; the tracker update and the motor-alertness updates of four
tracks. Budgets: ``perf_helpers.stage_budget`` (the config's ``budget.stages.*``, else its frame
budget), asserted with ``NOISE_MARGIN``.
"""

from __future__ import annotations

import dataclasses
import itertools
from types import SimpleNamespace

import numpy as np
import pytest

from edgemesh.runtime.inputs import validate_frame
from edgemesh.runtime.pipeline import DEFAULT_DETECTOR_DIR, DEFAULT_MODELS_DIR, Pipeline
from edgemesh.runtime.stages.crops import People
from edgemesh.runtime.stages.decode import Decoder
from edgemesh.runtime.stages.depth import lidar_depths
from perf_helpers import Budget, DEMO_FRAME, demo_source, demo_views, perf_config, persons, record_and_check, \
    stage_budget, sweep_128_beams

pytestmark = pytest.mark.skipif(not (DEFAULT_MODELS_DIR / "manifest.yaml").is_file(),
                                reason=f"no committed graphs in {DEFAULT_MODELS_DIR}")
PEOPLE = (1, 4)
FRAME_PERIOD_S = 0.1  # tracker and alertness updates are fed at the demo's 10 Hz
ALERTNESS_WARMUP_FRAMES = 320  # > window_s (30 s) at 10 Hz: the window is full and sliding when timed


@pytest.fixture(scope="module")
def demo():
    """The demo rig under the perf profile: pipeline (its stages), a validated frame, views, depths, people."""
    source = demo_source()
    config = perf_config()
    pipeline = Pipeline(config, source.calibration)
    frame, _ = validate_frame(source[DEMO_FRAME], source.calibration, config.inputs)
    views = demo_views(source, frame)
    depths = lidar_depths(frame.lidar_points, views)
    det = pipeline.detection.run(frame, views, depths, None, True, [])
    assert det is not None and len(det.proposals) >= 1, "the demo frame should show at least one person"
    return SimpleNamespace(source=source, config=config, pipeline=pipeline, frame=frame, views=views,
                           depths=depths, det=det)


def people_of(det, count: int) -> People:
    """``count`` people from the frame's proposals, repeated when it shows fewer (cost is per person)."""
    rows = np.resize(np.arange(len(det.proposals)), count)
    return People(np.arange(1, count + 1), det.proposals.box_xyxy[rows], det.ir_box_xyxy[rows],
                  det.proposals.depth_m[rows], rows.astype(np.int64))


def test_lidar_projection_128_beams(benchmark, demo):
    points = sweep_128_beams(np.random.default_rng(0))
    assert points.shape == (131_072, 4)
    out = benchmark(lidar_depths, points, demo.views)
    assert set(out) == set(demo.views) and all(d.points_cam.shape[0] > 1000 for d in out.values())
    record_and_check(benchmark, f"LiDAR projection, {points.shape[0]} returns into {len(out)} cameras",
                     stage_budget(demo.config, "lidar_projection_ms"), points=int(points.shape[0]))



@pytest.mark.parametrize("case", ["primary", "fallbacks", "learned"])
def test_detection_stage(benchmark, demo, case):
    """The detect stage on the demo frame: the config's primary detector, its fallbacks, or the learned one."""
    pipeline, config = demo.pipeline, demo.config
    if case == "learned":
        if not (DEFAULT_DETECTOR_DIR / "manifest.yaml").is_file():
            pytest.skip(f"no committed learned detector in {DEFAULT_DETECTOR_DIR}")
        config = dataclasses.replace(config, detector=dataclasses.replace(config.detector, kind="onnx"))
        pipeline = Pipeline(config, demo.source.calibration)
    if case == "fallbacks":  # time the fallbacks as they run between primary frames when configured to
        config = dataclasses.replace(config, detector=dataclasses.replace(config.detector,
                                                                          fallbacks_between_primary=True))
        pipeline = Pipeline(config, demo.source.calibration)
    stage = pipeline.detection
    due = case != "fallbacks"
    names = stage.plan(demo.frame, None, due)
    det = benchmark(stage.run, demo.frame, demo.views, demo.depths, None, due, [])
    assert det is not None and set(det.ran) == set(names), f"expected detectors {names} to run, got {det}"
    field = {"primary": f"detect_{config.detector.kind}_ms", "fallbacks": "detect_fallbacks_ms",
             "learned": "detect_onnx_ms"}[case]
    refined = field == "detect_onnx_ms" and config.detector.box_refiner  # the profile refines the learned boxes
    if refined:
        field = "detect_refined_ms"
    budget = stage_budget(config, field)
    zoomed = field in ("detect_onnx_ms", "detect_refined_ms") and config.detector.zoom.enabled
    if zoomed:  # the profile's zoom windows run in the same stage: their own budget is added
        zoom = stage_budget(config, "detect_zoom_ms")
        budget = Budget(budget.value + zoom.value, f"{budget.source} + {zoom.source}", budget.scaled)
    record_and_check(benchmark, f"detect ({case}: {'+'.join(names)}{' + box refiner' if refined else ''}"
                                f"{' + zoom' if zoomed else ''}), {len(det.proposals)} proposals", budget, detectors=names)


@pytest.mark.parametrize("people", PEOPLE)
def test_crops(benchmark, demo, people):
    crops = benchmark(demo.pipeline.crops, demo.frame, people_of(demo.det, people), demo.views, demo.depths)
    assert crops.valid.shape == (people, 3) and crops.valid.any(axis=1).all()
    record_and_check(benchmark, f"crops of every modality, {persons(people)}",
                     stage_budget(demo.config, "crop_ms_per_person", people), people=people)


@pytest.fixture(scope="module")
def mesh_outputs(demo):
    """Graph outputs (rotmat, betas, cam, crop_K, depth) for four people of the demo frame."""
    crops = demo.pipeline.crops(demo.frame, people_of(demo.det, max(PEOPLE)), demo.views, demo.depths)
    mesh = demo.pipeline.mesh(crops.inputs, crops.valid, [])
    assert mesh.ran().all()
    return mesh.rotmat, mesh.betas, mesh.cam, crops.crop_K, crops.person_depth_m


@pytest.mark.parametrize("people", PEOPLE)
@pytest.mark.parametrize("vertices", [False, True], ids=["joints_only", "with_vertices"])
def test_decode(benchmark, demo, mesh_outputs, vertices, people):
    spec = demo.pipeline.crops.spec
    decoder = Decoder(demo.pipeline.body, spec.focal_px, spec.crop_hw, demo.config.mesh, return_vertices=vertices)
    args = [a[:people] for a in mesh_outputs]
    out = benchmark(decoder, *args)
    assert out.joints_cam.shape == (people, 24, 3) and np.isfinite(out.joints_cam).all()
    assert (out.vertices_cam is not None) == vertices
    field = "decode_vertices_ms_per_person" if vertices else "decode_ms_per_person"
    record_and_check(benchmark, f"SMPL decode {'with vertices' if vertices else 'joints only'}, {persons(people)}",
                     stage_budget(demo.config, field, people), people=people)


def test_tracker_update_four_people(benchmark, demo):
    from edgemesh.track.tracker import Tracker

    tracker = Tracker(demo.config.tracker)
    boxes = np.array([[100, 100, 160, 260], [300, 120, 350, 250], [420, 300, 600, 360], [20, 320, 200, 380]],
                     np.float64)
    centroids = np.array([[-2, 0, 6], [0, 0, 8], [2, 1, 5], [-3, 1, 5]], np.float64)
    step = itertools.count()

    def update():
        k = next(step)
        return tracker.update(boxes + 2.0 * k, k * FRAME_PERIOD_S, centroids)

    for _ in range(5):
        update()
    snap = benchmark(update)
    assert len(snap.confirmed()) == 4
    record_and_check(benchmark, "tracker update, 4 detections on 4 tracks", stage_budget(demo.config, "track_ms"))


def test_alertness_updates_four_people(benchmark, demo, mesh_outputs):
    from edgemesh.runtime.stages.alertness import AlertnessBook

    book = AlertnessBook(demo.config.alertness)
    rotmat = mesh_outputs[0]
    step = itertools.count()

    def update_all():
        t = next(step) * FRAME_PERIOD_S
        return [book.update(tid, t, rotmat[tid % len(rotmat)]) for tid in range(4)]

    for _ in range(ALERTNESS_WARMUP_FRAMES):
        update_all()
    out = benchmark(update_all)
    assert len(out) == 4 and all(r["label"] != "not_testable" for r in out), out[0]
    record_and_check(benchmark, "motor alertness updates, 4 tracks (30 s window full)",
                     stage_budget(demo.config, "alertness_ms_per_person", 4), people=4)
