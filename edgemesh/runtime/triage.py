"""The per-casualty triage report and the run's statistics, gathered from FrameResults.

``TriageBook.add(result)`` after each frame; ``report()`` gives a ``TriageReport`` with one
row per track (first/last seen, frames, motor label and its evidence, mean 3D position of
the pelvis in the camera frame, modalities used, label changes over time) and the run's
counts (frames, skipped with reasons, FPS, mean time per stage). JSON and CSV writers.
"""

from __future__ import annotations

import csv
import json
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from edgemesh.runtime.results import FrameResult

REPORT_FORMAT = "edgemesh-triage/1"
CSV_COLUMNS = ("track_id", "first_seen_s", "last_seen_s", "frames", "mesh_frames", "label", "count_strong",
               "count_mild", "mean_x_m", "mean_y_m", "mean_z_m", "modalities", "reason")
REASON_CHARS = 90  # skip reasons are grouped by their first characters, numbers masked


def reason_key(stage: str, sensor: str, reason: str) -> str:
    """A skip reason with its numbers masked, for counting alike reasons together."""
    text = re.sub(r"[-+]?\d+(\.\d+)?(e[-+]?\d+)?", "#", reason)
    return f"{stage}/{sensor}: {text[:REASON_CHARS]}"


@dataclass
class Casualty:
    """What the run learned about one track."""

    track_id: int
    first_seen_s: float
    last_seen_s: float
    frames: int = 0
    mesh_frames: int = 0
    alertness: dict[str, Any] | None = None
    position_sum: np.ndarray = field(default_factory=lambda: np.zeros(3))
    modalities: Counter = field(default_factory=Counter)
    timeline: list[tuple[float, str]] = field(default_factory=list)  # (time, label) at each label change

    @property
    def label(self) -> str:
        return "not_testable" if self.alertness is None else str(self.alertness["label"])

    def mean_position(self) -> list[float] | None:
        return None if not self.mesh_frames else (self.position_sum / self.mesh_frames).round(3).tolist()

    def to_dict(self) -> dict[str, Any]:
        a = self.alertness or {}
        return {
            "track_id": self.track_id, "first_seen_s": self.first_seen_s, "last_seen_s": self.last_seen_s,
            "frames": self.frames, "mesh_frames": self.mesh_frames, "label": self.label,
            "reason": a.get("reason", "no mesh yet"), "count_strong": a.get("count_strong", 0),
            "count_mild": a.get("count_mild", 0), "mean_position_cam_m": self.mean_position(),
            "modalities": dict(self.modalities),
            "timeline": [{"t_s": t, "label": label} for t, label in self.timeline],
        }


@dataclass
class TriageReport:
    casualties: list[dict[str, Any]]
    run: dict[str, Any]
    notes: list[str]

    def to_dict(self) -> dict[str, Any]:
        return {"format": REPORT_FORMAT, "run": self.run, "notes": self.notes, "casualties": self.casualties}

    def write(self, out_dir: str | Path) -> tuple[Path, Path]:
        """``triage.json`` and ``triage.csv`` in ``out_dir``; returns their paths."""
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        json_path, csv_path = out / "triage.json", out / "triage.csv"
        json_path.write_text(json.dumps(self.to_dict(), indent=2, allow_nan=False) + "\n", encoding="utf-8")
        with open(csv_path, "w", newline="", encoding="utf-8") as fh:
            writer = csv.writer(fh)
            writer.writerow(CSV_COLUMNS)
            for c in self.casualties:
                pos = c["mean_position_cam_m"] or [None] * 3
                mods = ";".join(f"{k}={v}" for k, v in c["modalities"].items())
                writer.writerow([c["track_id"], c["first_seen_s"], c["last_seen_s"], c["frames"], c["mesh_frames"],
                                 c["label"], c["count_strong"], c["count_mild"], *pos, mods, c["reason"]])
        return json_path, csv_path


class TriageBook:
    """Accumulates FrameResults into casualties and run statistics."""

    def __init__(self) -> None:
        self.casualties: dict[int, Casualty] = {}
        self.frames = 0
        self.skipped = 0
        self.reasons: Counter = Counter()
        self.stage_ms: Counter = Counter()
        self.stage_count: Counter = Counter()
        self.subsets: Counter = Counter()
        self.budget_actions: Counter = Counter()
        self.detector_runs: Counter = Counter()

    def add(self, result: FrameResult) -> None:
        self.frames += 1
        self.skipped += int(result.skipped)
        for s in result.skip_records:
            self.reasons[reason_key(s.stage, s.sensor.value if s.sensor else "frame", s.reason)] += 1
        for name, ms in result.stage_times_ms.items():
            self.stage_ms[name] += ms
            self.stage_count[name] += 1
        self.detector_runs.update(result.detectors)
        for a in result.budget_actions:
            self.budget_actions[f"{a.action}={a.value}" if a.action != "over_budget" else a.action] += 1
        t = float(result.timestamp_s) if result.timestamp_s is not None else float(result.frame_index)
        for p in result.persons:
            c = self.casualties.setdefault(p.track_id, Casualty(p.track_id, t, t))
            c.last_seen_s, c.frames = t, c.frames + 1
            if p.joints_cam is not None:
                c.mesh_frames += 1
                c.position_sum += p.joints_cam[0]
                name = "+".join(m.value for m in p.modalities_used)
                c.modalities[name] += 1
                self.subsets[name] += 1
            if p.alertness is not None:
                c.alertness = p.alertness
                if not c.timeline or c.timeline[-1][1] != c.label:
                    c.timeline.append((t, c.label))

    def run_stats(self) -> dict[str, Any]:
        total_ms = self.stage_ms.get("total", 0.0)
        return {
            "frames": self.frames, "skipped_frames": self.skipped,
            "fps": round(1000.0 * self.stage_count.get("total", 0) / total_ms, 2) if total_ms > 0 else None,
            "mean_stage_ms": {k: round(v / self.stage_count[k], 3) for k, v in self.stage_ms.items()},
            "skip_reasons": dict(self.reasons.most_common()),
            "graph_subsets": dict(self.subsets),
            "detector_runs": dict(self.detector_runs),
            "budget_actions": dict(self.budget_actions),
        }

    def report(self, notes: list[str] | None = None) -> TriageReport:
        rows = [c.to_dict() for c in sorted(self.casualties.values(), key=lambda c: c.track_id)]
        return TriageReport(rows, self.run_stats(), list(notes or []))
