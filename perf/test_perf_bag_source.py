"""Reading a ROS bag against reading the recording folder it was written from, per frame.

Run: pytest perf/test_perf_bag_source.py -s   (prints both medians, their ratio, and the budget)

The bag (ROS 2, MCAP) holds the demo's first frames as rgb8 Images, PointCloud2 sweeps and mono8 IR Images
(edgemesh.io.bag_writer). Budget: a tenth of the profile's frame budget for a frame's read and decode once the
bag is open, the input's share of a frame; opening (the bag's metadata and message types, once a run) and the
ratio to the folder's read (PNG decoding) are printed from the same run.
"""

from __future__ import annotations

import itertools
import time

import numpy as np
import pytest

pytest.importorskip("rosbags")

from edgemesh.io.bag_writer import recording_bag  # noqa: E402
from edgemesh.io.bag_source import BagSource  # noqa: E402
from perf_helpers import Budget, demo_source, perf_config, record_and_check  # noqa: E402

FRAMES = 10
INPUT_SHARE = 0.1  # of the frame budget: what reading one frame's sensors may take


def _times_ms(source) -> tuple[float, float]:
    """(the first frame, opening included; the further frames, mean) in ms."""
    marks = [time.perf_counter()]
    for _ in source:
        marks.append(time.perf_counter())
    steps = np.diff(marks) * 1e3
    return float(steps[0]), float(steps[1:].mean())


def test_bag_frame_read(benchmark, tmp_path):
    demo = demo_source()
    bag = BagSource(recording_bag(demo, tmp_path / "demo", FRAMES), calibration=demo.calibration)
    runs = []
    benchmark.pedantic(lambda: runs.append(_times_ms(bag)), rounds=3, iterations=1)
    first, per_frame = min(r[0] for r in runs), min(r[1] for r in runs)
    folder = min(_times_ms(itertools.islice(demo, FRAMES))[1] for _ in range(3))
    config = perf_config()
    budget = Budget(config.budget.frame_budget_ms * INPUT_SHARE,
                    f"{config.name}: budget.frame_budget_ms x {INPUT_SHARE:g} (a frame's input)")
    print(f"\nbag: opening and the first frame {first:.1f} ms, then {per_frame:.2f} ms a frame; recording folder "
          f"{folder:.2f} ms a frame (bag / folder {per_frame / folder:.2f}x)")
    record_and_check(benchmark, "ROS 2 bag read, one demo frame (rgb, lidar, ir)", budget, value=per_frame,
                     folder_ms=folder, open_and_first_ms=first)
