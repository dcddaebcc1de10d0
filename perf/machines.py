"""Issue 7's target figures per machine: one JSON per CPU in perf/machines/, and their table.

``perf/report.py`` writes this machine's record after each full run (same CPU and INT8 flags:
the record is replaced) and lists every record in perf/README.md, so figures from the different
machines of the same "2-core" kind stay side by side.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

MACHINES = Path(__file__).resolve().parent / "machines"


def machine_slug(info: dict) -> str:
    """File name of a machine: its CPU model and INT8 flags, e.g. ``intel-xeon-processor-2-00ghz_avx2-avx512f``."""
    cpu = re.sub(r"\((r|tm)\)|@", " ", info["cpu"].lower())
    cpu = re.sub(r"[^a-z0-9]+", "-", cpu).strip("-")
    return f"{cpu}_{'-'.join(info['int8_flags']) or 'no-int8-flags'}"


def write_record(info: dict, targets: list[dict], folder: Path = MACHINES) -> Path:
    """This run's machine and target figures as ``folder/<slug>.json``."""
    folder.mkdir(parents=True, exist_ok=True)
    record = {"cpu": info["cpu"], "logical_cpus": info["logical_cpus"], "int8_flags": info["int8_flags"],
              "date": info.get("date", ""), "calibration_ms": round(float(info["calibration_ms"]), 2),
              "onnxruntime": info["onnxruntime"],
              "targets": {t["name"]: {"figure": t["figure"], "verdict": t["verdict"]}
                          | ({"note": t["note"]} if t.get("note") else {}) for t in targets}}
    path = folder / f"{machine_slug(info)}.json"
    path.write_text(json.dumps(record, indent=1) + "\n")
    return path


def read_records(folder: Path = MACHINES) -> list[dict[str, Any]]:
    return [json.loads(p.read_text()) | {"file": p.name} for p in sorted(folder.glob("*.json"))]


def machines_table(records: list[dict[str, Any]], names: list[str]) -> list[str]:
    """Markdown rows: a machine per row, a target per column (figure, and `(missed)` where missed)."""
    header = ["machine", "INT8 flags", "run", "calibration ms", *names]
    rows = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in records:
        cells = []
        for n in names:
            t = r["targets"].get(n, {})
            missed = f" (missed{'; ' + t['note'] if t.get('note') else ''})" if t.get("verdict") == "missed" else ""
            cells.append(t.get("figure", "-") + missed)
        rows.append("| " + " | ".join([r["cpu"], ", ".join(r["int8_flags"]) or "none", r["date"][:10],
                                       f"{r['calibration_ms']:g}" if r.get("calibration_ms") else "-", *cells]) + " |")
    return rows
