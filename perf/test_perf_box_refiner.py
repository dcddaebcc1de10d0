"""Cost of the committed box refiner on a four-person frame: what it adds to the learned detector's stage.

Run: pytest perf/test_perf_box_refiner.py -s   (prints the figures; pytest-benchmark's table follows)

Timed: ``LearnedDetector.refine`` for the frame's kept boxes as the pipeline runs it, with the runtime
config's ``detector.learned`` (with ``refiner_score_weight`` the boxes down to ``rescore_min_score``; given the depth
stage's LiDAR image of the RGB camera; the IR warp of the crops' rectangle, the crops, one FP32 graph run
for all boxes, NMS), every sensor present, the runtime config's threads; printed too, the refiner
projecting the LiDAR itself. Printed beside it: the detector call without the refiner, in the same process, and the ratio.
Detector plus refiner (``refine_passes`` of the runtime's default, 2) is held to
``budget.stages.detect_refined_ms``; the detector alone keeps ``detect_onnx_ms`` (perf/test_perf_detect.py).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from edgemesh.runtime.config import load_runtime_config
from perf_helpers import median_ms_without, perf_config, record_and_check, rendered_scene, stage_budget

REPO = Path(__file__).resolve().parents[1]
REFINER_DIR = REPO / "edgemesh" / "models" / "box_refiner"
DETECTOR_DIR = REPO / "edgemesh" / "models" / "detector"
STAGE_BUDGET = stage_budget(perf_config(), "detect_refined_ms")

pytestmark = pytest.mark.skipif(not (REFINER_DIR / "manifest.yaml").is_file(), reason=f"no committed refiner in {REFINER_DIR}")


@pytest.fixture(scope="module")
def frame():
    return rendered_scene(4, night=True)


def test_refiner_cost_beside_the_detector(benchmark, frame):
    from edgemesh.detect.box_refine import BoxRefiner
    from edgemesh.detect.learned import DetectorRig, LearnedDetector
    from edgemesh.detect.camera import CameraView
    from edgemesh.modality import MODALITIES, Modality
    from edgemesh.runtime.stages.depth import lidar_in_camera

    rendered, rig = frame
    profile = load_runtime_config("cpu-2core")
    threads = profile.detector.learned_threads(profile.inference)
    det = LearnedDetector.from_manifest(DETECTOR_DIR, DetectorRig(rig.rgb.K, rig.rgb.hw, rig.T_lidar_to_cam, rig.ir.K,
                                                                rig.T_rgb_to_ir), profile.detector.learned,
                                        precision="fp32", intra_op_threads=threads)
    det.refiner = BoxRefiner.from_manifest(REFINER_DIR, intra_op_threads=threads)
    sensors = {"rgb": rendered.rgb.image, "points": rendered.lidar.points, "ir": rendered.ir.image}
    _, found = det.candidates(**sensors)  # the boxes LearnedDetector.__call__ refines
    refiner = det.refiner
    assert len(found) >= 1
    view = CameraView(Modality.RGB, rig.rgb.K, rig.rgb.width, rig.rgb.height, rig.T_lidar_to_cam)
    stage_depth = lidar_in_camera(sensors["points"], view).depth.depth_m  # what the pipeline's depth stage hands on
    refine = (found, tuple(MODALITIES), sensors["rgb"], sensors["points"], sensors["ir"], stage_depth)
    det.refine(*refine)
    benchmark.pedantic(det.refine, refine, rounds=30, warmup_rounds=3)
    own = []
    for _ in range(20):  # the refiner projecting the LiDAR itself (a caller without the depth stage)
        t0 = time.perf_counter()
        det.refine(*refine[:-1])
        own.append(time.perf_counter() - t0)
    plain_ms = median_ms_without(det, "refiner", lambda: det(**sensors))
    if benchmark.stats is None:
        return
    median_ms = benchmark.stats.stats.median * 1e3
    own_ms = float(np.median(own)) * 1e3
    print(f"\nbox refiner on {len(found)} boxes, given the depth stage's image: median {median_ms:.2f} ms (min "
          f"{benchmark.stats.stats.min * 1e3:.2f}; projecting the LiDAR itself {own_ms:.2f}); the detector call alone "
          f"{plain_ms:.2f} ms, {threads} threads")
    record_and_check(benchmark, f"learned detector + box refiner ({len(found)} boxes), every sensor", STAGE_BUDGET,
                     value=median_ms + plain_ms, refiner_ms=median_ms, detector_ms=plain_ms,
                     refiner_projecting_itself_ms=own_ms, boxes=len(found))
