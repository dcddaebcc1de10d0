"""Speed of the whole frame loop on the bundled demo recording, one and four people, INT8.

Run: pytest perf/test_perf_pipeline.py -s          (prints the median time per stage)
     EDGEMESH_PERF_MODELS=DIR pytest perf/...      (an export folder other than edgemesh/models/default)

Frames are read from disk before timing (``process`` only) and replayed with rising
timestamps. Detection is cpu-2core's fallbacks on every frame (LiDAR clusters, IR warm regions;
the primary set to ``caller`` and given no boxes), so the number of people meshed is exactly
``inputs.max_people_per_frame`` whatever learned detector is installed (that one has its own
benchmark, perf/test_perf_learned_detector.py). Issue 6's targets: 30 FPS for one person, 10 for four.
"""

from __future__ import annotations

import dataclasses
import itertools
import os
from pathlib import Path

import numpy as np
import pytest

from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.pipeline import DEFAULT_MODELS_DIR, Pipeline
from edgemesh.runtime.sources import RecordingSource
from perf_helpers import Budget, perf_config, stage_budget

DEMO = Path(__file__).resolve().parents[1] / "edgemesh" / "data" / "demo"
MODELS = Path(os.environ.get("EDGEMESH_PERF_MODELS") or DEFAULT_MODELS_DIR)
FRAMES = 40  # demo frames replayed (the first 40 have every sensor)
WARMUP = 10  # frames before timing: sessions, caches, tracks confirmed
# Median frame time per people count: the profile's budget.stages.frame_one_person_ms (30 FPS) and
# budget.frame_budget_ms (10 FPS for four), x NOISE_MARGIN.
TARGET = {1: stage_budget(perf_config(), "frame_one_person_ms"),
          4: Budget(perf_config().budget.frame_budget_ms, "budget.frame_budget_ms")}

pytestmark = pytest.mark.skipif(not (MODELS / "manifest.yaml").is_file(),
                                reason=f"no export at {MODELS}: set EDGEMESH_PERF_MODELS or run `edgemesh export`")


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


def stage_medians(pipeline: Pipeline, frames, count: int) -> tuple[dict[str, float], float]:
    """Median ms per stage over ``count`` frames and the mean people meshed per frame."""
    times: dict[str, list[float]] = {}
    people = []
    for _ in range(count):
        result = pipeline.process(next(frames))
        people.append(sum(p.joints_cam is not None for p in result.persons))
        for name, ms in result.stage_times_ms.items():
            times.setdefault(name, []).append(ms)
    return {k: float(np.median(v)) for k, v in times.items()}, float(np.mean(people))


@pytest.mark.parametrize("people", [1, 4])
def test_frame_loop_on_the_demo(benchmark, people):
    pipeline, frames = make_pipeline(people)
    medians, meshed = stage_medians(pipeline, frames, 40)
    print(f"\n{people} people (meshed {meshed:.1f}/frame): "
          + ", ".join(f"{k} {v:.1f}" for k, v in medians.items()) + " ms (medians)")
    benchmark.pedantic(lambda: pipeline.process(next(frames)), rounds=30, iterations=1)
    assert meshed >= people - 0.5  # the demo shows enough people to mesh this many
    assert benchmark.stats.stats.median * 1000 <= TARGET[people].limit, (
        f"median frame {benchmark.stats.stats.median * 1000:.1f} ms > {TARGET[people].limit:.1f} ms "
        f"({TARGET[people].source} x margin) for {people} people")
