"""LBS speed for one body: joints only (the runtime's per-frame path) and with the mesh.

Run: pytest perf/test_perf_lbs.py -s   (prints the medians; pytest-benchmark's table follows)
"""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.body.lbs import lbs
from edgemesh.body.model import BodyModel, bundled_model_path, load_body_model
from edgemesh.body.synthetic import synthetic_body_model
from perf_helpers import perf_config, stage_budget

# Budgets per body: the profile's budget.stages.decode_ms_per_person (joints only: every
# detection, every frame) and decode_vertices_ms_per_person (the mesh for overlays), x NOISE_MARGIN.
JOINTS_ONLY_BUDGET = stage_budget(perf_config(), "decode_ms_per_person")
WITH_VERTICES_BUDGET = stage_budget(perf_config(), "decode_vertices_ms_per_person")
# With pose blend shapes (official SMPL files) each call streams the 17 MB posedirs from
# memory: bandwidth-bound and at the mercy of neighbours on a shared machine, so the figure
# is printed, not asserted (the bundled model's posedirs are zero and skipped).
WITH_POSEDIRS_BUDGET = None
SMPL_VERTEX_COUNT = 6890


def _bundled_or_synthetic() -> BodyModel:
    if bundled_model_path().is_file():
        return load_body_model()
    return synthetic_body_model(num_vertices=SMPL_VERTEX_COUNT, seed=0)


CASES = {
    "joints_only": (False, False, JOINTS_ONLY_BUDGET),
    "with_vertices": (True, False, WITH_VERTICES_BUDGET),
    "with_vertices_posedirs": (True, True, WITH_POSEDIRS_BUDGET),  # an SMPL-like model with pose blend shapes
}


@pytest.mark.parametrize("case", list(CASES))
def test_lbs_one_body(benchmark, case: str) -> None:
    """Median time of ``lbs`` for one body, against the case's budget (None: report only)."""
    return_vertices, posedirs, budget = CASES[case]
    model = synthetic_body_model(SMPL_VERTEX_COUNT, seed=0, with_posedirs=True) if posedirs else _bundled_or_synthetic()
    rng = np.random.default_rng(0)
    betas = rng.standard_normal((1, 10)).astype(np.float32)
    pose = rng.uniform(-0.5, 0.5, (1, 72)).astype(np.float32)
    transl = np.array([[0.0, 0.0, 4.0]], np.float32)
    out = benchmark(lbs, model, betas, pose, transl, return_vertices)
    assert out.joints.shape == (1, 24, 3)
    assert (out.vertices is not None) == return_vertices
    if benchmark.stats is None:  # --benchmark-disable: ran once, nothing to time
        return
    median_s = benchmark.stats.stats.median
    print(f"\nLBS {case} on {model.name} (V={model.num_vertices}): median {median_s * 1e3:.3f} ms")
    if budget is not None:
        assert median_s * 1e3 < budget.limit, (f"LBS {case}: expected median < {budget.limit:.2f} ms "
                                               f"({budget.source} {budget.how}), got {median_s * 1e3:.3f} ms")
