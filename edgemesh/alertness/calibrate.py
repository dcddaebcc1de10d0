"""Algorithm 2's angle thresholds chosen for one mesh model on recordings with ground truth.

The thesis's thresholds (a joint turning more than 15 deg between 1-s samples is a strong movement,
10-15 deg a mild one) suit the estimator they were set with. Another model reads limb motion with
its own noise and its own damping (edgemesh's tiny models predict knee angles with half the truth's
spread), so the same limb motion crosses other thresholds. Calibration replays each track's logged
mesh rotations through Algorithm 2 at every threshold on a grid and keeps the setting whose triage
reports score best on calibration recordings, which must not be the recordings it is judged on.

``replay_labels(updates, config)`` is exact: with the config the pipeline ran under it gives the
labels the pipeline reported (``edgemesh alertness-calibrate`` checks this on every recording).
"""

from __future__ import annotations

import dataclasses
from typing import Any, Iterable, Sequence

import numpy as np

from edgemesh.alertness.motor import MotorAlertnessConfig
from edgemesh.alertness.tracker import MotorAlertnessTracker

THESIS_STRONG_DEG = 15.0
STRONG_GRID_DEG = (4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 15.0, 17.0, 20.0)
MILD_RATIO = 10.0 / 15.0  # the mild band's lower end as a share of the strong threshold (the thesis's 10 of 15)

Updates = dict[int, list[tuple[float, np.ndarray]]]  # track id -> [(time s, rotmat (24, 3, 3))] in order


def threshold_grid(base: MotorAlertnessConfig, strong_deg: Iterable[float] = STRONG_GRID_DEG) -> list[MotorAlertnessConfig]:
    """``base`` with strong threshold s and mild band [s * 10/15, s] for each s (counts and timing kept)."""
    return [dataclasses.replace(base, strong_deg=float(s), mild_low_deg=round(float(s) * MILD_RATIO, 3),
                                mild_high_deg=float(s)) for s in strong_deg]


def replay_labels(updates: Updates, config: MotorAlertnessConfig) -> dict[int, dict[str, Any]]:
    """Each track's verdict after all its updates, as ``MotorAlertnessResult.to_dict()``."""
    out = {}
    for track_id, frames in updates.items():
        tracker = MotorAlertnessTracker(config)
        for t, rotmat in frames:
            tracker.update(t, rotmat)
        out[int(track_id)] = tracker.result().to_dict()
    return out


def relabel(casualties: Sequence[dict[str, Any]], verdicts: dict[int, dict[str, Any]]) -> list[dict[str, Any]]:
    """Report rows with each meshed track's label and counts replaced by ``verdicts`` (others kept)."""
    out = []
    for c in casualties:
        v = verdicts.get(int(c["track_id"]))
        out.append(c if v is None else {**c, "label": v["label"], "count_strong": v["count_strong"],
                                        "count_mild": v["count_mild"]})
    return out


def best_setting(rows: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """The grid row with the most points; ties go to fewer wrong labels, then to the threshold nearest the thesis's."""
    return max(rows, key=lambda r: (r["points"], -r["wrong"], -abs(r["strong_deg"] - THESIS_STRONG_DEG)))


def held_out_points(rows: Sequence[dict[str, Any]], folds: int = 2, repeats: int = 200,
                    seed: int = 0) -> dict[str, float]:
    """What the calibration is worth on recordings it did not see: the recordings split at random into
    ``folds`` parts, the best setting (``best_setting``) picked on all parts but one and scored on that one,
    the held-out points summed over the parts; mean and SD over ``repeats`` splits. ``rows`` carry
    ``points_per_recording`` and ``wrong_per_recording`` (R,) lists, the same recordings in each row."""
    points = np.array([r["points_per_recording"] for r in rows], dtype=np.int64)  # (S, R)
    wrong = np.array([r["wrong_per_recording"] for r in rows], dtype=np.int64)
    n = points.shape[1]
    if n < folds:
        raise ValueError(f"expected at least {folds} recordings to hold {folds} folds out, got {n}")
    rng = np.random.default_rng(seed)
    totals = []
    for _ in range(repeats):
        parts = np.array_split(rng.permutation(n), folds)
        total = 0
        for part in parts:
            fit = np.setdiff1d(np.arange(n), part)
            fitted = [{**r, "points": int(points[i, fit].sum()), "wrong": int(wrong[i, fit].sum()), "row": i}
                      for i, r in enumerate(rows)]
            total += int(points[best_setting(fitted)["row"], part].sum())
        totals.append(total)
    return {"folds": folds, "repeats": repeats, "mean_points": float(np.mean(totals)), "sd_points": float(np.std(totals))}
