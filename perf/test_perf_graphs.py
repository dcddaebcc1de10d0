"""Every committed mesh graph (each modality subset, FP32 and INT8) at batch 1 and 4, one ``session.run``.

Run: pytest perf/test_perf_graphs.py -s   (prints each median and the budget it is held to)

Sessions are the runtime's own (``MeshStage``: the perf profile's threads, spinning off), the
inputs crop-shaped normal noise (a graph's time does not depend on the values). Budget:
``mesh_ms_per_person`` x batch of the profile (``perf_helpers.stage_budget``), for both precisions.
"""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.modality import all_subsets, subset_name
from perf_helpers import MODELS, graph_feed, mesh_stage, perf_config, record_and_check, stage_budget

pytestmark = pytest.mark.skipif(not (MODELS / "manifest.yaml").is_file(), reason=f"no committed graphs in {MODELS}")
SUBSETS = {subset_name(s): s for s in all_subsets()}


@pytest.mark.parametrize("batch", [1, 4])
@pytest.mark.parametrize("precision", ["fp32", "int8"])
@pytest.mark.parametrize("subset", list(SUBSETS))
def test_mesh_graph(benchmark, subset, precision, batch):
    stage = mesh_stage(precision)
    if SUBSETS[subset] not in stage.subsets:
        pytest.skip(f"the committed export has no {subset} graph at {precision}")
    feed = graph_feed(stage.pool.manifest, SUBSETS[subset], batch)
    out = benchmark(stage.pool.run, subset, precision, feed)
    assert out["pred_rotmat"].shape == (batch, 24, 3, 3) and np.isfinite(out["pred_rotmat"]).all()
    record_and_check(benchmark, f"mesh graph {subset} {precision} batch {batch}",
                     stage_budget(perf_config(precision=precision), "mesh_ms_per_person", batch),
                     subset=subset, precision=precision, batch=batch)
