"""Cost of the committed box rescorer on a four-person night frame, RGB+LiDAR: what it adds to the refiner's call.

Run: pytest perf/test_perf_box_rescorer.py -s   (prints the figures; pytest-benchmark's table follows)

Timed: ``LearnedDetector.refine`` with the rescorer (features of every refined box, one FP32 graph run) as the
pipeline runs it, given the depth stage's LiDAR image, with the runtime config's ``detector.learned`` and threads;
beside it in the same process the same call without the rescorer, the two timed in turn. The detector call plus the rescoring refine is
held to ``budget.stages.detect_refined_ms`` (as the refiner alone is, perf/test_perf_box_refiner.py), and the
rescorer may add at most ``MAX_ADDED_SHARE`` of the refine call it joins (a ratio of one run: these machines are
noisy).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from edgemesh.runtime.config import load_runtime_config
from perf_helpers import median_ms_without, perf_config, record_and_check, rendered_scene, stage_budget

REPO = Path(__file__).resolve().parents[1]
MODELS = REPO / "edgemesh" / "models"
STAGE_BUDGET = stage_budget(perf_config(), "detect_refined_ms")
MAX_ADDED_SHARE = 0.35  # session 34: 1.27 ms on 5.81 ms (22 %) on the 2-core EPYC, three boxes

pytestmark = pytest.mark.skipif(not (MODELS / "box_rescorer" / "manifest.yaml").is_file(),
                                reason=f"no committed rescorer in {MODELS / 'box_rescorer'}")


def interleaved_ms(det, args, rounds: int = 40) -> tuple[float, float]:
    """Median ms of ``det.refine(*args)`` with and without its rescorer, the two timed in turn (drift on a busy
    machine falls on both alike)."""
    rescorer, times = det.rescorer, ([], [])
    try:
        for _ in range(rounds):
            for k, r in enumerate((rescorer, None)):
                det.rescorer = r
                t0 = time.perf_counter()
                det.refine(*args)
                times[k].append(time.perf_counter() - t0)
    finally:
        det.rescorer = rescorer
    return float(np.median(times[0])) * 1e3, float(np.median(times[1])) * 1e3


def test_rescorer_cost_beside_the_refiner(benchmark):
    from edgemesh.detect.box_refine import BoxRefiner
    from edgemesh.detect.box_rescore import BoxRescorer
    from edgemesh.detect.camera import CameraView
    from edgemesh.detect.learned import DetectorRig, LearnedDetector
    from edgemesh.modality import Modality
    from edgemesh.runtime.stages.depth import lidar_in_camera

    rendered, rig = rendered_scene(4, night=True)
    profile = load_runtime_config("cpu-2core")
    threads = profile.detector.learned_threads(profile.inference)
    det = LearnedDetector.from_manifest(MODELS / "detector", DetectorRig(rig.rgb.K, rig.rgb.hw, rig.T_lidar_to_cam,
                                                                         rig.ir.K, rig.T_rgb_to_ir),
                                        profile.detector.learned, precision="fp32", intra_op_threads=threads)
    det.refiner = BoxRefiner.from_manifest(MODELS / "box_refiner", intra_op_threads=threads)
    det.rescorer = BoxRescorer.from_manifest(MODELS / "box_rescorer")
    sensors = {"rgb": rendered.rgb.image, "points": rendered.lidar.points}
    subset, found = det.candidates(**sensors)
    assert subset == (Modality.RGB, Modality.LIDAR) and det.rescorer.covers(subset) and len(found) >= 1
    view = CameraView(Modality.RGB, rig.rgb.K, rig.rgb.width, rig.rgb.height, rig.T_lidar_to_cam)
    depth = lidar_in_camera(sensors["points"], view).depth.depth_m
    args = (found, subset, sensors["rgb"], sensors["points"], None, depth)
    det.refine(*args)
    benchmark.pedantic(det.refine, args, rounds=30, warmup_rounds=3)
    detector_ms = median_ms_without(det, "refiner", lambda: det(**sensors))
    if benchmark.stats is None:
        return
    with_ms, without_ms = interleaved_ms(det, args)
    added = with_ms - without_ms
    print(f"\nrefine on {len(found)} boxes with the rescorer {with_ms:.2f} ms, without {without_ms:.2f} ms: the rescorer "
          f"adds {added:.2f} ms ({added / without_ms:.0%}); the detector call alone {detector_ms:.2f} ms, {threads} threads")
    record_and_check(benchmark, f"learned detector + box refiner + rescorer ({len(found)} boxes), RGB+LiDAR",
                     STAGE_BUDGET, value=with_ms + detector_ms, refine_ms=with_ms, refine_without_rescorer_ms=without_ms,
                     detector_ms=detector_ms, boxes=len(found))
    assert added <= MAX_ADDED_SHARE * without_ms, (
        f"box rescorer: expected to add <= {MAX_ADDED_SHARE:.0%} of the refine call ({without_ms:.2f} ms), "
        f"added {added:.2f} ms")
