"""cProfile of ``edgemesh run --rgb --lidar --ir`` on the demo: where the frame loop's time goes.

    python perf/profile_loop.py                     # prints the top functions, writes perf/.results/
    python perf/profile_loop.py --top 30 --json out.json

The run is in this process (cProfile sees the Python side; onnxruntime's work shows as
``InferenceSession.run``). Functions are ranked by own time (tottime) and the pipeline's
stages by cumulative time; ``--json`` writes both for perf/report.py.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import pstats
import sys
import tempfile
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / ".results"
STAGE_FUNCTIONS = {  # (file suffix, function) -> the pipeline stage it is
    ("runtime/pipeline.py", "_validate"): "validate",
    ("runtime/stages/depth.py", "lidar_depths"): "depth",
    ("runtime/stages/detection.py", "run"): "detect",
    ("runtime/pipeline.py", "_track"): "track",
    ("runtime/stages/crops.py", "__call__"): "crop",
    ("runtime/stages/lidar_root.py", "body_axes"): "lidar_root",
    ("runtime/stages/mesh.py", "__call__"): "mesh",
    ("runtime/stages/decode.py", "__call__"): "decode",
    ("runtime/pipeline.py", "_results"): "alertness",
    ("runtime/results.py", "write"): "write frames.jsonl",
    ("runtime/sources.py", "__iter__"): "read sensors",
}


def profile_run(out_dir: Path, extra: list[str]) -> tuple[pstats.Stats, float]:
    """Profile ``edgemesh run --rgb --lidar --ir --out out_dir`` (+ ``extra``); the stats and wall seconds."""
    from edgemesh.cli.main import main

    profiler = cProfile.Profile()
    t0 = time.perf_counter()
    code = profiler.runcall(main, ["run", "--rgb", "--lidar", "--ir", "--out", str(out_dir), *extra])
    wall = time.perf_counter() - t0
    if code != 0:
        raise SystemExit(f"edgemesh run exited with {code}")
    return pstats.Stats(profiler), wall


def _where(key: tuple[str, int, str]) -> str:
    file, line, func = key
    parts = Path(file).parts
    short = "/".join(parts[-3:]) if file.startswith("/") else file
    return f"{short}:{line}({func})" if line else func


def summarise(stats: pstats.Stats, top: int) -> dict:
    """Top functions by own time, and cumulative seconds of each pipeline stage's function."""
    raw = stats.stats  # key -> (calls, primitive calls, tottime, cumtime, callers)
    total = max(sum(v[2] for v in raw.values()), 1e-9)
    by_own = sorted(raw.items(), key=lambda kv: kv[1][2], reverse=True)[:top]
    functions = [{"function": _where(k), "calls": v[0], "own_s": v[2], "cum_s": v[3], "own_share": v[2] / total}
                 for k, v in by_own]
    stages = {}
    for (file, _line, func), v in raw.items():
        for (suffix, name), stage in STAGE_FUNCTIONS.items():
            if file.endswith(suffix) and func == name:
                stages[stage] = stages.get(stage, 0.0) + v[3]
    return {"profiled_s": total, "functions": functions, "stages_cum_s": stages}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--top", type=int, default=20, help="functions listed (by own time)")
    parser.add_argument("--json", type=Path, default=RESULTS / "profile.json", help="summary written here")
    parser.add_argument("--max-frames", type=int, default=None, help="stop the demo run after N frames")
    args = parser.parse_args(argv)
    extra = ["--max-frames", str(args.max_frames)] if args.max_frames else []
    with tempfile.TemporaryDirectory() as tmp:
        stats, wall = profile_run(Path(tmp) / "run", extra)
    command = "edgemesh run --rgb --lidar --ir " + " ".join(extra)
    summary = summarise(stats, args.top) | {"wall_s": wall, "command": command.strip()}
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(summary, indent=1))
    print(f"profiled {summary['command']}: {wall:.2f} s wall, {summary['profiled_s']:.2f} s in profiled functions")
    print("stages (cumulative s): " + ", ".join(f"{k} {v:.2f}" for k, v in summary["stages_cum_s"].items()))
    for f in summary["functions"]:
        print(f"{f['own_s']:8.3f} s own {100 * f['own_share']:5.1f}%  {f['cum_s']:8.3f} s cum  {f['calls']:7d}  "
              f"{f['function']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
