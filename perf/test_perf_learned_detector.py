"""Speed of the committed learned detector's INT8 graphs at their input size (320x240), batch 1.

Run: pytest perf/test_perf_learned_detector.py -s   (prints the medians; pytest-benchmark's table follows)

Timed: one ``session.run`` of the INT8 graph on a real preprocessed frame (2 intra-op threads, as
``cpu-2core``), and, printed beside it, the whole ``LearnedDetector.__call__`` (resize, LiDAR
projection, IR warp, normalisation, graph, NMS) on a 640x480 frame.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from edgemesh.runtime.config import load_runtime_config
from perf_helpers import perf_config, rendered_scene, stage_budget

MODEL_DIR = Path(__file__).resolve().parents[1] / "edgemesh" / "models" / "detector"
INT8_BUDGET = stage_budget(perf_config(), "detect_onnx_ms")  # issue 9: 8 ms per frame with INT8, x NOISE_MARGIN

pytestmark = pytest.mark.skipif(not (MODEL_DIR / "manifest.yaml").is_file(), reason=f"no committed detector in {MODEL_DIR}")


@pytest.fixture(scope="module")
def frame():
    return rendered_scene(4, night=False)


@pytest.mark.parametrize("subset", ["rgb", "rgb+lidar", "rgb+lidar+ir"])
def test_int8_graph_latency(benchmark, frame, subset):
    from edgemesh.detect.learned import DetectorRig, LearnedDetector

    rendered, rig = frame
    profile = load_runtime_config("cpu-2core")
    threads = profile.detector.learned_threads(profile.inference)  # as the runtime runs the detector
    det = LearnedDetector.from_manifest(MODEL_DIR, DetectorRig(rig.rgb.K, rig.rgb.hw, rig.T_lidar_to_cam, rig.ir.K,
                                                               rig.T_rgb_to_ir), intra_op_threads=threads)
    sensors = {"rgb": rendered.rgb.image, "points": rendered.lidar.points if "lidar" in subset else None,
               "ir": rendered.ir.image if "ir" in subset else None}
    names, feed = det.preprocess(**sensors)
    session = det.pool.graph(names, "int8").session
    session.run(None, feed)
    benchmark.pedantic(session.run, (None, feed), rounds=50, warmup_rounds=5)
    whole = []
    for _ in range(20):
        t0 = time.perf_counter()
        det(**sensors)
        whole.append(time.perf_counter() - t0)
    if benchmark.stats is None:
        return
    median_s = benchmark.stats.stats.median
    print(f"\nlearned detector INT8 {subset} at {det.spec.input_hw[1]}x{det.spec.input_hw[0]}: graph median "
          f"{median_s * 1e3:.2f} ms (min {benchmark.stats.stats.min * 1e3:.2f}), whole call median "
          f"{np.median(whole) * 1e3:.2f} ms, {threads} threads")
    assert median_s * 1e3 <= INT8_BUDGET.limit, (f"expected median <= {INT8_BUDGET.limit:.0f} ms "
        f"({INT8_BUDGET.source} {INT8_BUDGET.how}), got {median_s * 1e3:.2f} ms")
