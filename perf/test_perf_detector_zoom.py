"""Cost of the zoom windows (detector.zoom): what they add to the learned detector's stage.

Run: pytest perf/test_perf_detector_zoom.py -s   (prints the figures; pytest-benchmark's table follows)

Timed: ``LearnedDetector.with_zoom`` as ``candidates`` runs it on a four-person night frame, every sensor present,
given the depth stage's LiDAR image of the RGB camera (the band's IR warp, its windows through the zoom export's
FP32 graph with box voting, the merge), the runtime config's threads. Printed beside it: the detector's own
``candidates`` without the zoom, in the same process, and the ratio. Held to ``budget.stages.detect_zoom_ms``.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from edgemesh.runtime.config import load_runtime_config
from perf_helpers import median_ms_without, perf_config, record_and_check, rendered_scene, stage_budget

REPO = Path(__file__).resolve().parents[1]
ZOOM_DIR = REPO / "edgemesh" / "models" / "detector_zoom"
DETECTOR_DIR = REPO / "edgemesh" / "models" / "detector"
STAGE_BUDGET = stage_budget(perf_config(), "detect_zoom_ms")

pytestmark = pytest.mark.skipif(not (ZOOM_DIR / "manifest.yaml").is_file(), reason=f"no committed zoom export in {ZOOM_DIR}")


def test_zoom_cost_beside_the_detector(benchmark):
    from edgemesh.detect.camera import CameraView
    from edgemesh.detect.learned import DetectorRig, LearnedDetector
    from edgemesh.detect.zoom import ZoomParams, ZoomWindows
    from edgemesh.modality import MODALITIES, Modality
    from edgemesh.runtime.stages.depth import lidar_in_camera

    rendered, rig = rendered_scene(4, night=True)
    profile = load_runtime_config("cpu-2core")
    threads = profile.detector.learned_threads(profile.inference)
    d_rig = DetectorRig(rig.rgb.K, rig.rgb.hw, rig.T_lidar_to_cam, rig.ir.K, rig.T_rgb_to_ir)
    det = LearnedDetector.from_manifest(DETECTOR_DIR, d_rig, profile.detector.learned, precision="fp32",
                                        intra_op_threads=threads)
    zoom = ZoomWindows(LearnedDetector.from_manifest(ZOOM_DIR, d_rig, profile.detector.learned, precision="fp32",
                                                     intra_op_threads=threads), ZoomParams(enabled=True))
    sensors = {"rgb": rendered.rgb.image, "points": rendered.lidar.points, "ir": rendered.ir.image}
    view = CameraView(Modality.RGB, rig.rgb.K, rig.rgb.width, rig.rgb.height, rig.T_lidar_to_cam)
    stage_depth = lidar_in_camera(sensors["points"], view).depth.depth_m  # what the pipeline's depth stage hands on
    subset, feed = det.preprocess(**sensors)
    boxes, scores = det.inference(subset, feed)
    det.zoom = zoom
    args = (tuple(MODALITIES), boxes, scores, sensors["rgb"], sensors["points"], sensors["ir"], stage_depth)
    merged = det.with_zoom(*args)
    assert len(merged[1]) > len(scores)  # the windows added peaks
    benchmark.pedantic(det.with_zoom, args, rounds=30, warmup_rounds=3)
    plain_ms = median_ms_without(det, "zoom", lambda: det.candidates(**sensors))
    if benchmark.stats is None:
        return
    median_ms = benchmark.stats.stats.median * 1e3
    print(f"\nzoom windows ({len(zoom.origins)} of {zoom.window_hw[1]}x{zoom.window_hw[0]}): median {median_ms:.2f} ms "
          f"(min {benchmark.stats.stats.min * 1e3:.2f}); the detector's candidates alone {plain_ms:.2f} ms "
          f"({median_ms / plain_ms:.2f}x), {threads} threads")
    record_and_check(benchmark, f"zoom windows ({len(zoom.origins)}), every sensor", STAGE_BUDGET, value=median_ms,
                     zoom_ms=median_ms, detector_ms=plain_ms, windows=len(zoom.origins))
