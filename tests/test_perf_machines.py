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
