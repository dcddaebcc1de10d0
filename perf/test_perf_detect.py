"""Speed of the cheap detectors on sensor-sized inputs.

Run: pytest perf/test_perf_detect.py -s   (prints the medians; pytest-benchmark's table follows)

The LiDAR cloud is 128-beam sized: 128 beams x 1024 azimuth steps = 131,072 returns, of
which most hit the ground, some walls, four people and rubble.
"""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.detect.camera import CameraView
from edgemesh.detect.ir_warm import IrWarmDetector, IrWarmParams
from edgemesh.detect.lidar_cluster import LidarClusterDetector
from edgemesh.modality import Modality
from perf_helpers import perf_config, stage_budget

# Budgets: the profile's budget.stages.detect_lidar_cluster_ms / detect_ir_warm_ms, x NOISE_MARGIN.
LIDAR_BUDGET = stage_budget(perf_config(), "detect_lidar_cluster_ms")
IR_BUDGET = stage_budget(perf_config(), "detect_ir_warm_ms")
SENSOR_HEIGHT_M = 0.6
T_LIDAR_TO_CAM = np.array([[0, -1, 0, 0], [0, 0, -1, 0.5], [1, 0, 0, 0], [0, 0, 0, 1]], np.float64)


def sweep_128_beams(rng: np.random.Generator) -> np.ndarray:
    """(131072, 4) float32: ground, two walls, four people (two lying), rubble."""
    parts = [np.stack([rng.uniform(-60, 60, 95_000), rng.uniform(-60, 60, 95_000),
                       rng.normal(-SENSOR_HEIGHT_M, 0.02, 95_000)], axis=1)]
    for x0, length in ((15.0, 20.0), (-20.0, 30.0)):
        n = 14_000
        parts.append(np.stack([np.full(n, x0) + rng.normal(0, 0.02, n), rng.uniform(-length / 2, length / 2, n),
                               rng.uniform(-SENSOR_HEIGHT_M, 3.0, n)], axis=1))
    for cx, cy, sx, sy, sz in ((6, 1, 0.3, 0.5, 1.75), (9, -3, 0.4, 0.5, 1.2), (7, 4, 1.8, 0.5, 0.3), (12, -1, 0.5, 1.7, 0.35)):
        n = 800
        parts.append(np.stack([rng.uniform(-sx / 2, sx / 2, n) + cx, rng.uniform(-sy / 2, sy / 2, n) + cy,
                               rng.uniform(0, sz, n) - SENSOR_HEIGHT_M], axis=1))
    used = sum(p.shape[0] for p in parts)
    parts.append(np.stack([rng.uniform(-30, 30, 131_072 - used), rng.uniform(-30, 30, 131_072 - used),
                           rng.uniform(0, 0.25, 131_072 - used) - SENSOR_HEIGHT_M], axis=1))  # rubble
    xyz = np.concatenate(parts)
    return np.concatenate([xyz, rng.uniform(0, 1, (xyz.shape[0], 1))], axis=1).astype(np.float32)


@pytest.fixture(scope="module")
def view() -> CameraView:
    return CameraView(Modality.RGB, np.array([[600.0, 0, 320], [0, 600, 240], [0, 0, 1]]), 640, 480, T_LIDAR_TO_CAM)


def test_lidar_cluster_128_beam_sweep(benchmark, view):
    points = sweep_128_beams(np.random.default_rng(0))
    assert points.shape == (131_072, 4)
    detector = LidarClusterDetector()
    det = benchmark(detector, points, view)
    assert len(det) >= 3  # the people in view (the one at y=-3 m is near the image edge)
    if benchmark.stats is None:
        return
    median_s = benchmark.stats.stats.median
    print(f"\nLiDAR clustering, {points.shape[0]} points: median {median_s * 1e3:.2f} ms, {len(det)} people")
    assert median_s * 1e3 < LIDAR_BUDGET.limit, (f"expected median < {LIDAR_BUDGET.limit:.0f} ms "
        f"({LIDAR_BUDGET.source} {LIDAR_BUDGET.how}), got {median_s * 1e3:.2f} ms")


def test_ir_warm_640x512(benchmark):
    rng = np.random.default_rng(0)
    ir = rng.normal(29_300, 40, (512, 640)).astype(np.uint16)
    ir[200:380, 300:350] = 30_700  # a standing person
    ir[420:460, 100:260] = 30_600  # a lying one
    detector = IrWarmDetector(IrWarmParams(min_contrast=300.0))
    det = benchmark(detector, ir)
    assert len(det) == 2
    if benchmark.stats is None:
        return
    median_s = benchmark.stats.stats.median
    print(f"\nIR warm regions, 640x512 uint16: median {median_s * 1e3:.2f} ms")
    assert median_s * 1e3 < IR_BUDGET.limit, (f"expected median < {IR_BUDGET.limit:.0f} ms "
                                              f"({IR_BUDGET.source} {IR_BUDGET.how}), "
                                              f"got {median_s * 1e3:.2f} ms")
