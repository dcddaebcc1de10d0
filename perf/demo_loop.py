"""The demo frame loop that perf/test_perf_frame_stages.py times, one and four people, INT8.

Frames are read from disk before timing (``process`` only) and replayed with rising
timestamps. Detection is cpu-2core's fallbacks on every frame (LiDAR clusters, IR warm regions;
the primary set to ``caller`` and given no boxes), so the number of people meshed is exactly
``inputs.max_people_per_frame`` whatever learned detector is installed (that one has its own
benchmark, perf/test_perf_learned_detector.py). ``EDGEMESH_PERF_MODELS=DIR`` times an export
folder other than edgemesh/models/default.
"""

from __future__ import annotations

import dataclasses
import itertools
import os
from pathlib import Path

from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.pipeline import DEFAULT_MODELS_DIR, Pipeline
from edgemesh.runtime.sources import RecordingSource
from perf_helpers import DEMO

MODELS = Path(os.environ.get("EDGEMESH_PERF_MODELS") or DEFAULT_MODELS_DIR)
FRAMES = 40  # demo frames replayed (the first 40 have every sensor)
WARMUP = 10  # frames before timing: sessions, caches, tracks confirmed


def looping_frames(source: RecordingSource, count: int):
    """Endless frames cycling over the first ``count`` of ``source``, timestamps rising by the period."""
    frames = [source[i] for i in range(count)]
    period = 1.0 / source.rate_hz
    for k in itertools.count():
        f = frames[k % count]
        shift = (k - k % count) * period
        yield dataclasses.replace(f, frame_index=k,
                                  sensor_timestamps_s={m: t + shift for m, t in f.sensor_timestamps_s.items()})


def make_pipeline(people: int) -> tuple[Pipeline, object]:
    source = RecordingSource(DEMO)
    config = load_runtime_config("cpu-2core")
    config = dataclasses.replace(config, inputs=dataclasses.replace(config.inputs, max_people_per_frame=people),
                                 detector=dataclasses.replace(config.detector, kind="caller"))
    pipeline = Pipeline(config, source.calibration, MODELS)
    frames = looping_frames(source, FRAMES)
    for _ in range(WARMUP):
        pipeline.process(next(frames))
    return pipeline, frames
