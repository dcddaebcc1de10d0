"""Where a frame's time goes: the demo frame loop for one and four people, time per stage, INT8.

Run: pytest perf/test_perf_frame_stages.py -s

The loop is perf/demo_loop.py's (``make_pipeline``: the perf profile, detection by the
fallbacks on every frame so exactly N people are meshed); here every frame's ``stage_times_ms``
is kept, the median per stage recorded for the report's plot, and the median frame held to the
profile's budget: ``budget.frame_budget_ms`` for four people (the profile budgets that case) and
``budget.stages.frame_one_person_ms`` for one when the schema has it.
"""

from __future__ import annotations

import numpy as np
import pytest

from perf_helpers import Budget, is_short_mode, perf_config, persons, record_and_check, stage_budget
from demo_loop import MODELS, make_pipeline

pytestmark = pytest.mark.skipif(not (MODELS / "manifest.yaml").is_file(), reason=f"no export at {MODELS}")
ROUNDS = {"short": 15, "full": 100}  # frames timed after make_pipeline's warm-up


@pytest.mark.parametrize("people", [1, 4])
def test_frame_loop_stages(benchmark, request, people):
    pipeline, frames = make_pipeline(people)
    results = []
    benchmark.pedantic(lambda: results.append(pipeline.process(next(frames))), iterations=1,
                       rounds=ROUNDS["short" if is_short_mode(request) else "full"])
    stages: dict[str, list[float]] = {}
    for r in results:
        for name, ms in r.stage_times_ms.items():
            stages.setdefault(name, []).append(ms)
    medians = {k: float(np.median(v)) for k, v in stages.items()}
    meshed = float(np.mean([sum(p.joints_cam is not None for p in r.persons) for r in results]))
    assert meshed >= people - 0.5, f"expected {people} people meshed per frame, got {meshed:.1f}"
    config = perf_config()
    budget = stage_budget(config, "frame_one_person_ms") if people == 1 else \
        Budget(config.budget.frame_budget_ms, f"{config.name}: budget.frame_budget_ms")
    print("\n" + ", ".join(f"{k} {v:.2f}" for k, v in medians.items()) + " ms (medians per stage)")
    record_and_check(benchmark, f"frame loop on the demo, {persons(people)}", budget, people=people,
                     meshed_per_frame=meshed, stage_median_ms=medians,
                     fps=1.0 / benchmark.stats.stats.median if benchmark.stats else None)
