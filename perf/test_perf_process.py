"""Memory and start-up of the runtime process: peak RSS of ``edgemesh run`` on the demo, cold start.

Run: pytest perf/test_perf_process.py -s

- Peak RSS: ``edgemesh run --rgb --lidar --ir`` on the bundled demo in a child process, its
  ``ru_maxrss`` (through a small wrapper, see ``_rusage_run``). CI's short mode runs SHORT_FRAMES frames.
- Cold start: a fresh interpreter that imports the runtime and builds a ``Pipeline`` under the
  perf profile (which verifies and opens every graph that profile serves), timed from spawn to
  ready by the parent's clock; its first frame is timed too. Median of COLD_START_RUNS.
The limits are the config's ``budget.stages.max_rss_mb`` / ``cold_start_s`` when the schema has
them, else the issue's targets (perf/perf_targets.py), times NOISE_MARGIN.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from perf_helpers import DEMO, MODELS, PROFILE, REPO, Budget, is_short_mode, perf_config, record_and_check, \
    stage_budget
from perf_targets import TARGETS

pytestmark = pytest.mark.skipif(not (MODELS / "manifest.yaml").is_file(), reason=f"no committed graphs in {MODELS}")
SHORT_FRAMES = 20  # demo frames in CI's short mode (the whole demo in full mode)
COLD_START_RUNS = {"short": 1, "full": 3}  # fresh processes timed
CHILD_TIMEOUT_S = 300  # a child process that takes longer has hung

COLD_START_CHILD = """
import json, sys, time
t0 = time.perf_counter()
from edgemesh.runtime.pipeline import Pipeline
from edgemesh.runtime.sources import RecordingSource
t_import = time.perf_counter()
source = RecordingSource(sys.argv[2])
pipeline = Pipeline(sys.argv[1], source.calibration)
ready = time.time()
t_ready = time.perf_counter()
pipeline.process(source[0])
t_frame = time.perf_counter()
print(json.dumps({"ready_wall": ready, "import_s": t_import - t0, "load_s": t_ready - t_import,
                  "first_frame_s": t_frame - t_ready, "graphs": pipeline.mesh.pool.loaded}))
"""


RUSAGE_WRAPPER = """
import json, resource, subprocess, sys
code = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL).returncode
print(json.dumps({"returncode": code, "maxrss_kb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss}))
"""


def target_budget(name: str) -> Budget:
    """Issue 7's target ``name`` as the budget while the config has no field for it."""
    target = TARGETS[name]
    return Budget(target.value, f"issue 7 target ({target.what})")


def edgemesh_command() -> list[str]:
    exe = Path(sys.executable).with_name("edgemesh")
    return [str(exe)] if exe.is_file() else [shutil.which("edgemesh") or "edgemesh"]


def test_peak_rss_edgemesh_run(benchmark, request, tmp_path):
    frames = SHORT_FRAMES if is_short_mode(request) else None
    cmd = edgemesh_command() + ["run", "--rgb", "--lidar", "--ir", "--config", PROFILE, "--out", str(tmp_path / "run")]
    cmd += ["--max-frames", str(frames)] if frames else []
    result = {}
    benchmark.pedantic(lambda: result.update(_rusage_run(cmd)), rounds=1, iterations=1)
    assert result["returncode"] == 0, f"edgemesh run failed ({result['returncode']}): {result['err'][-2000:]}"
    assert (tmp_path / "run" / "triage.json").is_file()
    rss_mb = result["maxrss_kb"] / 1024.0
    budget = stage_budget(perf_config(), "max_rss_mb", fallback=target_budget("rss_mb"))
    record_and_check(benchmark, f"peak RSS of edgemesh run on the demo ({frames or 'all'} frames)", budget,
                     value=rss_mb, unit="MB", frames=frames or "all", wall_s=result["wall_s"])


def _rusage_run(cmd: list[str]) -> dict:
    """Run ``cmd`` under a small wrapper interpreter; its exit code, stderr, wall time and peak RSS (KiB, Linux).

    The wrapper matters: a child's ``ru_maxrss`` starts at the RSS of the process that forked it (the
    kernel folds the old address space's high-water mark in at exec), so forked straight from pytest
    (torch and graphs loaded) it would report pytest's size. The wrapper is ~10 MB, below any runtime."""
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", RUSAGE_WRAPPER, *cmd], cwd=REPO, capture_output=True, text=True,
                          timeout=CHILD_TIMEOUT_S)
    if proc.returncode != 0 or not proc.stdout.strip():
        return {"returncode": proc.returncode or 1, "err": proc.stderr, "wall_s": time.perf_counter() - t0}
    record = json.loads(proc.stdout.strip().splitlines()[-1])
    return record | {"err": proc.stderr, "wall_s": time.perf_counter() - t0}


def test_cold_start(benchmark, request):
    runs = COLD_START_RUNS["short" if is_short_mode(request) else "full"]
    records = []

    def start_once():
        spawn = time.time()
        proc = subprocess.run([sys.executable, "-c", COLD_START_CHILD, PROFILE, str(DEMO)], cwd=REPO,
                              capture_output=True, text=True, timeout=CHILD_TIMEOUT_S)
        assert proc.returncode == 0, f"cold start child failed: {proc.stderr[-2000:]}"
        record = json.loads(proc.stdout.strip().splitlines()[-1])
        record["cold_start_s"] = record["ready_wall"] - spawn
        records.append(record)

    benchmark.pedantic(start_once, rounds=runs, iterations=1)
    best = sorted(records, key=lambda r: r["cold_start_s"])[len(records) // 2]  # the median run
    assert best["graphs"], "the pipeline opened no graph"
    budget = stage_budget(perf_config(), "cold_start_s", fallback=target_budget("cold_start_s"))
    record_and_check(benchmark, f"cold start ({len(best['graphs'])} graphs), median of {runs}", budget,
                     value=best["cold_start_s"], unit="s", import_s=best["import_s"], load_s=best["load_s"],
                     first_frame_s=best["first_frame_s"], graphs=best["graphs"])
