"""perf/machines.py: one record per CPU, replaced by a later run on the same CPU, all in one table."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "perf"))

from machines import machine_slug, machines_table, read_records, write_record  # noqa: E402

INFO = {"cpu": "Intel(R) Xeon(R) Processor @ 2.00GHz", "logical_cpus": 2, "int8_flags": ["avx2", "avx512f"],
        "date": "2026-12-16T17:00:00", "calibration_ms": 29.14, "onnxruntime": "1.32.0"}


def targets(fps: str, verdict: str) -> list[dict]:
    return [{"name": "fps_1_person", "figure": fps, "verdict": verdict},
            {"name": "rss_mb", "figure": "190 MB", "verdict": "met"}]


def test_a_later_run_on_the_same_cpu_replaces_its_record_and_other_cpus_stay(tmp_path):
    assert machine_slug(INFO) == "intel-xeon-processor-2-00ghz_avx2-avx512f"
    write_record(INFO, targets("20.1 FPS", "missed"), tmp_path)
    write_record(INFO | {"date": "2026-12-17T09:00:00"}, targets("24.0 FPS", "missed"), tmp_path)
    other = INFO | {"cpu": "AMD EPYC 9R14", "int8_flags": ["avx2", "avx512_vnni", "avx512f"]}
    write_record(other, targets("71.0 FPS", "met"), tmp_path)
    records = read_records(tmp_path)
    assert len(records) == 2
    rows = machines_table(records, ["fps_1_person", "rss_mb", "cold_start_s"])
    assert len(rows) == 4  # header, rule, two machines
    xeon = next(r for r in rows if "Xeon" in r)
    assert "24.0 FPS (missed)" in xeon and "20.1" not in xeon and "2026-12-17" in xeon
    assert xeon.rstrip(" |").endswith("-")  # a target that machine's record lacks
    assert "71.0 FPS |" in next(r for r in rows if "EPYC" in r)


def test_the_committed_records_read_back_with_every_target():
    records = read_records()
    assert records, "perf/machines/ holds no record"
    for r in records:
        assert {"fps_1_person", "int8_vs_fp32", "rss_mb"} <= set(r["targets"]), r["file"]


def _ratio_benchmarks(int8_ratio: float, ceiling: float | None) -> list[dict]:
    from report_tables import CEILING_CASE, TOKENS_CASE

    cases = [{"name": f"test_engines_round_robin[rgb-{b}]",
              "extra_info": {"label": f"engines rgb batch {b}", "int8_vs_fp32": int8_ratio, "ort_fp32_vs_torch": 2.5}}
             for b in (1, 4)]
    if ceiling is not None:
        cases += [{"name": f"test_int8_matmul_ceiling[{c}]", "extra_info": {"int8_kernel_vs_fp32": ceiling}}
                  for c in (CEILING_CASE, TOKENS_CASE)]
    return cases


def test_the_int8_target_names_the_cpus_kernel_ceiling_when_it_is_below_the_target(tmp_path):
    from report_tables import judge_targets

    avx2 = next(t for t in judge_targets(_ratio_benchmarks(0.97, 1.04)) if t["name"] == "int8_vs_fp32")
    assert avx2["verdict"] == "missed" and avx2["note"] == "CPU kernel ceiling 1.04x"
    assert "1.04x FP32 at 1024^3" in avx2["how"] and "above what this CPU" in avx2["how"]
    vnni = next(t for t in judge_targets(_ratio_benchmarks(2.0, 3.1)) if t["name"] == "int8_vs_fp32")
    assert vnni["verdict"] == "met" and "note" not in vnni and "3.10x FP32" in vnni["how"]
    older = next(t for t in judge_targets(_ratio_benchmarks(1.5, None)) if t["name"] == "int8_vs_fp32")
    assert older["verdict"] == "missed" and "note" not in older  # a run without the ceiling benchmark
    write_record(INFO, [avx2], tmp_path)
    row = machines_table(read_records(tmp_path), ["int8_vs_fp32"])[-1]
    assert "0.97 x (missed; CPU kernel ceiling 1.04x)" in row
