"""Score triage reports against recordings' ground truth, as the DARPA Triage Challenge scores motor
alertness (../shared/REFERENCE.md): reports are matched to casualties by Hungarian assignment on
position within a tolerance (2 m); a matched report with the right motor label scores +1, a wrong
label -1, ``not_testable`` (an abstention) 0. A casualty no report matches scores 0 (missed); a
report that matches no casualty is a phantom (counted, 0 points).

Positions: the report's mean pelvis position in the RGB camera frame against the ground truth's mean
pelvis position over the frames where the casualty is in the RGB image. An ``oracle`` label per
casualty, Algorithm 2 on the ground-truth poses at the recording's timestamps, shows what a perfect
mesh model would score with the same alertness rules. A casualty never at least 25 % visible in the
RGB image (``visible_fraction``, the detector metrics' gate) and not matched is counted ``hidden``,
apart from ``missed``: no camera-based system could have reported it.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import asdict, dataclass
from typing import Any, Sequence

import numpy as np

from edgemesh.alertness import classify_motor
from edgemesh.track.assignment import linear_assignment

TOLERANCE_M = 2.0  # DARPA's location tolerance
LABELS = ("normal", "abnormal", "absent")
ABSTAIN = "not_testable"
PELVIS = 0
MIN_VISIBLE = 0.25  # a casualty never this visible in RGB is hidden (the detector metrics' gate)


@dataclass(frozen=True)
class TruthCasualty:
    gt_id: int
    motor_label: str
    position_cam_m: np.ndarray  # (3,) mean pelvis position
    oracle_label: str  # Algorithm 2 on the true poses
    visible_max: float = 1.0  # largest visible fraction in the RGB image over the recording


@dataclass(frozen=True)
class ScoredCasualty:
    gt_id: int
    truth: str
    oracle: str
    reported: str | None  # None: no report matched (missed, or hidden when never visible enough)
    track_id: int | None
    distance_m: float | None
    points: int
    hidden: bool = False


def truth_casualties(ground_truth: Sequence[dict]) -> list[TruthCasualty]:
    """Casualties of a recording from its per-frame ground truth (``Recording.ground_truth(i)`` dicts)."""
    positions: dict[int, list] = {}
    rotations: dict[int, list] = {}
    times: dict[int, list] = {}
    labels: dict[int, str] = {}
    visible: dict[int, float] = {}
    for frame in ground_truth:
        for p in frame["people"]:
            i = int(p["id"])
            labels[i] = p["motor_label"]
            times.setdefault(i, []).append(float(frame["timestamp_s"]))
            rotations.setdefault(i, []).append(np.asarray(p["pose_aa"], np.float64).reshape(72))
            visible[i] = max(visible.get(i, 0.0), float(p["rgb"].get("visible_fraction", 1.0) or 0.0))
            if p["rgb"]["box_xyxy"] is not None:
                positions.setdefault(i, []).append(np.asarray(p["joints_cam"][PELVIS], np.float64))
    out = []
    for i in sorted(labels):
        seen = positions.get(i) or [np.full(3, np.nan)]
        oracle = classify_motor(np.asarray(times[i]), np.stack(rotations[i])).label
        out.append(TruthCasualty(i, labels[i], np.mean(seen, axis=0), str(oracle), visible[i]))
    return out


def _points(truth: str, reported: str | None) -> int:
    if reported is None or reported == ABSTAIN:
        return 0
    return 1 if reported == truth else -1


def score_report(casualties: Sequence[dict[str, Any]], truth: Sequence[TruthCasualty],
                 tolerance_m: float = TOLERANCE_M) -> dict[str, Any]:
    """``casualties``: a ``TriageReport``'s rows (``label``, ``track_id``, ``mean_position_cam_m``)."""
    reports = [c for c in casualties if c.get("mean_position_cam_m") is not None]
    cost = np.full((len(truth), len(reports)), np.inf)
    for a, t in enumerate(truth):
        for b, c in enumerate(reports):
            d = float(np.linalg.norm(np.asarray(c["mean_position_cam_m"], np.float64) - t.position_cam_m))
            cost[a, b] = d if np.isfinite(d) else np.inf
    pairs = {int(a): int(b) for a, b in linear_assignment(cost, max_cost=tolerance_m)}
    scored = []
    for a, t in enumerate(truth):
        b = pairs.get(a)
        c = reports[b] if b is not None else None
        reported = c["label"] if c is not None else None
        scored.append(ScoredCasualty(t.gt_id, t.motor_label, t.oracle_label, reported,
                                     None if c is None else int(c["track_id"]),
                                     None if b is None else round(float(cost[a, b]), 3), _points(t.motor_label, reported),
                                     c is None and t.visible_max < MIN_VISIBLE))
    matched = set(pairs.values())
    phantoms = [int(c["track_id"]) for b, c in enumerate(reports) if b not in matched]
    phantoms += [int(c["track_id"]) for c in casualties if c.get("mean_position_cam_m") is None]
    return {"casualties": [asdict(s) for s in scored], "phantom_tracks": sorted(phantoms),
            "points": sum(s.points for s in scored), "oracle_points": sum(_points(t.motor_label, t.oracle_label) for t in truth),
            **tally(scored)}


def tally(scored: Sequence[ScoredCasualty]) -> dict[str, int]:
    """right / wrong / abstained / missed counts."""
    right = sum(s.points == 1 for s in scored)
    wrong = sum(s.points == -1 for s in scored)
    abstained = sum(s.reported == ABSTAIN for s in scored)
    missed = sum(s.reported is None and not s.hidden for s in scored)
    return {"right": right, "wrong": wrong, "abstained": abstained, "missed": missed,
            "hidden": sum(s.hidden for s in scored), "casualties_n": len(scored)}


def confusion(rows: Sequence[dict[str, Any]]) -> dict[str, dict[str, int]]:
    """truth label -> reported label (``missed`` / ``hidden`` where none matched) -> count, over scored casualties."""
    table: dict[str, Counter] = {}
    for r in rows:
        table.setdefault(r["truth"], Counter())[r["reported"] or ("hidden" if r.get("hidden") else "missed")] += 1
    return {k: dict(v) for k, v in sorted(table.items())}
