"""One command for the performance report: run every benchmark in full mode, profile the loop, write
perf/README.md and perf/stage_times.png.

    python perf/report.py                   # ~5 min on an idle 2-core machine (hmr2 included)
    python perf/report.py --from-json F     # rewrite the README from an earlier run's JSON (no benchmarks)

Steps: ``pytest perf -m "slow or not slow" --benchmark-json`` (pytest-benchmark's default full
mode; failures are reported, not fatal), ``perf/profile_loop.py`` in a fresh process, then the
figures against the runtime config's budgets and issue 7's targets (perf/perf_targets.py).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
RESULTS = HERE / ".results"
README = HERE / "README.md"
PLOT = HERE / "stage_times.png"
KEY_SUBSET = "rgb+lidar+ir"  # the mesh graph drawn beside the stages (the demo's usual one)
sys.path.insert(0, str(HERE))

from machines import read_records, write_record  # noqa: E402
from report_tables import judge_targets, markdown_report  # noqa: E402


def machine() -> dict:
    """CPU model, cores, flags that matter for INT8, memory, load, library versions."""
    info = {"python": platform.python_version(), "platform": platform.platform()}
    cpuinfo = Path("/proc/cpuinfo").read_text() if Path("/proc/cpuinfo").is_file() else ""
    lines = [ln.split(":", 1) for ln in cpuinfo.splitlines() if ":" in ln]
    fields = {}
    for k, v in lines:
        fields.setdefault(k.strip(), v.strip())
    info["cpu"] = fields.get("model name", platform.processor() or "unknown")
    info["logical_cpus"] = sum(1 for k, _ in lines if k.strip() == "processor") or os.cpu_count()
    flags = set(fields.get("flags", "").split())
    info["int8_flags"] = sorted(flags & {"avx2", "avx512f", "avx512_vnni", "avx_vnni", "amx_int8"})
    meminfo = Path("/proc/meminfo").read_text() if Path("/proc/meminfo").is_file() else ""
    for line in meminfo.splitlines():
        if line.startswith("MemTotal:"):
            info["memory_gb"] = round(int(line.split()[1]) / 2**20, 1)
    info["loadavg"] = Path("/proc/loadavg").read_text().split()[:3] if Path("/proc/loadavg").is_file() else []
    import onnxruntime

    from machine_speed import calibration_ms, speed_factor
    from perf_helpers import perf_config

    info["calibration_ms"] = calibration_ms()
    info["reference_calibration_ms"] = perf_config().budget.stages.machine_calibration_ms
    info["machine_factor"] = speed_factor(info["reference_calibration_ms"])
    info["onnxruntime"] = onnxruntime.__version__
    info["numpy"] = np.__version__
    try:
        import torch

        info["torch"] = torch.__version__
    except ModuleNotFoundError:
        info["torch"] = "not installed"
    return info


def run_benchmarks(json_path: Path) -> dict:
    cmd = [sys.executable, "-m", "pytest", str(HERE), "-p", "no:cacheprovider", "-q", "-m", "slow or not slow",
           f"--benchmark-json={json_path}", "-rfEs"]
    print("running:", " ".join(cmd), flush=True)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=HERE.parent, capture_output=True, text=True)
    tail = proc.stdout.strip().splitlines()[-12:]
    print("\n".join(tail), flush=True)
    return {"returncode": proc.returncode, "summary": tail[-1] if tail else "", "wall_s": time.perf_counter() - t0,
            "failures": [ln for ln in proc.stdout.splitlines() if ln.startswith(("FAILED", "ERROR", "SKIPPED"))]}


def run_profile(json_path: Path) -> dict:
    cmd = [sys.executable, str(HERE / "profile_loop.py"), "--json", str(json_path), "--top", "15"]
    print("running:", " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, cwd=HERE.parent, capture_output=True, text=True)
    if proc.returncode != 0:
        return {"error": proc.stderr[-2000:]}
    return json.loads(json_path.read_text())


def plot(benchmarks: list[dict], path: Path) -> None:
    """Left: the demo loop's median time per stage (1 and 4 people); right: every stage benchmark's median."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    loops = {b["extra_info"]["people"]: b["extra_info"]["stage_median_ms"] for b in benchmarks
             if "stage_median_ms" in b.get("extra_info", {})}
    def drawn(e: dict) -> bool:
        return e.get("unit") == "ms" and "stage_median_ms" not in e and e.get("precision", "int8") == "int8" \
            and e.get("subset") in (None, KEY_SUBSET)

    stages = [b for b in benchmarks if drawn(b.get("extra_info", {}))]
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.5), gridspec_kw={"width_ratios": [1, 1.4]})
    names = [k for k in next(iter(loops.values()), {}) if k != "total"]
    bottom = np.zeros(len(loops))
    labels = [f"{p} {'person' if p == 1 else 'people'}" for p in sorted(loops)]
    for name in names:
        values = np.array([loops[p].get(name, 0.0) for p in sorted(loops)])
        left.bar(labels, values, bottom=bottom, label=name)
        bottom += values
    left.set_ylabel("median ms per frame (stacked stages)")
    left.set_title("demo frame loop, INT8")
    left.legend(fontsize=8)
    order = sorted(stages, key=lambda b: b["extra_info"]["value"])
    right.barh([b["extra_info"]["label"][:60] for b in order], [b["extra_info"]["value"] for b in order])
    right.set_xscale("log")
    right.set_xlabel("median ms (log)")
    right.set_title("stage benchmarks")
    right.tick_params(axis="y", labelsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--from-json", type=Path, default=None, help="benchmark JSON of an earlier run")
    parser.add_argument("--out", type=Path, default=HERE,
                        help="folder for README.md and stage_times.png (default perf/)")
    args = parser.parse_args(argv)
    readme, plot_path = args.out / README.name, args.out / PLOT.name
    RESULTS.mkdir(exist_ok=True)
    before = machine()
    bench_json = args.from_json or RESULTS / "benchmarks.json"
    outcome = {"summary": f"(read from {bench_json})", "failures": []}
    if args.from_json is None:
        outcome = run_benchmarks(bench_json)
    profile = run_profile(RESULTS / "profile.json")
    data = json.loads(bench_json.read_text())
    benchmarks = data["benchmarks"]
    plot(benchmarks, plot_path)
    info = before | {"loadavg_after": machine()["loadavg"], "date": data.get("datetime", "")}
    targets = judge_targets(benchmarks)
    record = write_record(info, targets)
    readme.write_text(markdown_report(info, outcome, benchmarks, targets, profile, plot_path.name, read_records()))
    print(f"wrote {record}")
    print(f"wrote {readme} and {plot_path}")
    for t in targets:
        print(f"  {t['name']}: {t['figure']} -> {t['verdict']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
