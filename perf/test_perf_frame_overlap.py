"""The demo frame loop with ``Pipeline.stream`` (``inference.overlap_frames``): each frame's mesh,
decode and alertness on a second thread while the next frame is validated, detected and cropped.

Run: pytest perf/test_perf_frame_overlap.py -s

Same loop as perf/test_perf_frame_stages.py (perf/demo_loop.py: the perf profile, detection by the
fallbacks on every frame, exactly N people meshed). Throughput is frames / wall time over a chunk of
frames; chunks of ``process`` (one thread) run interleaved with the ``stream`` chunks on a second
pipeline, so the ratio is measured in one run. The frame time per chunk is held to the same budget
as the sequential loop's median frame.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from demo_loop import MODELS, make_pipeline
from perf_helpers import Budget, is_short_mode, perf_config, persons, record_and_check, stage_budget

pytestmark = pytest.mark.skipif(not (MODELS / "manifest.yaml").is_file(), reason=f"no export at {MODELS}")
CHUNK = 40  # frames per timed chunk (a stream starts and drains once per chunk: its first and last frame do not overlap)
ROUNDS = {"short": 3, "full": 10}


def _chunk(run, frames) -> float:
    """Seconds per frame of ``run`` over the next CHUNK frames."""
    batch = [next(frames) for _ in range(CHUNK)]
    t0 = time.perf_counter()
    results = run(batch)
    assert len(results) == CHUNK
    return (time.perf_counter() - t0) / CHUNK


@pytest.mark.parametrize("people", [1, 4])
def test_frame_loop_overlapped(benchmark, request, people):
    streamed, frames_a = make_pipeline(people)
    straight, frames_b = make_pipeline(people)
    sequential = []

    def setup():  # untimed: a sequential chunk for the ratio, then the frames the timed round streams
        sequential.append(_chunk(lambda b: [straight.process(f) for f in b], frames_b))
        return ([next(frames_a) for _ in range(CHUNK)],), {}

    def overlapped(batch) -> None:
        assert len(list(streamed.stream(iter(batch)))) == CHUNK

    rounds = ROUNDS["short" if is_short_mode(request) else "full"]
    benchmark.pedantic(overlapped, setup=setup, iterations=1, rounds=rounds)
    if benchmark.stats is None:
        return
    per_frame_ms = benchmark.stats.stats.median / CHUNK * 1e3
    sequential_ms = float(np.median(sequential)) * 1e3
    config = perf_config()
    budget = stage_budget(config, "frame_one_person_ms") if people == 1 else \
        Budget(config.budget.frame_budget_ms, f"{config.name}: budget.frame_budget_ms")
    print(f"\n{persons(people)}: overlapped {per_frame_ms:.2f} ms a frame ({1e3 / per_frame_ms:.1f} FPS), "
          f"sequential {sequential_ms:.2f} ms ({1e3 / sequential_ms:.1f} FPS), "
          f"speed-up {sequential_ms / per_frame_ms:.2f}x (same run, interleaved chunks of {CHUNK})")
    record_and_check(benchmark, f"frame loop on the demo, {persons(people)}, overlapped (stream)", budget,
                     value=per_frame_ms, people=people, fps=1e3 / per_frame_ms, sequential_ms=sequential_ms,
                     sequential_fps=1e3 / sequential_ms, overlap_speedup=sequential_ms / per_frame_ms,
                     mesh_precision=streamed.mesh.precision)
