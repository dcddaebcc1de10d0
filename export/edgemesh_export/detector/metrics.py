"""Box detection metrics: greedy IoU matching with ignore regions, AP at IoU 0.5, recall at a threshold.

Which people count: ``EvalConfig`` gates (visible, in the image, big enough, in the group being
scored); other people in the frame are ignore regions: a prediction on one (IoU >= the match
threshold) is neither a hit nor a false alarm. A prediction on nobody is a false alarm in every
group. AP is the area under the all-point interpolated precision-recall curve (VOC 2010+).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.detect.types import iou_matrix


@dataclass(frozen=True)
class EvalConfig:
    iou_threshold: float = 0.5  # AP50: a hit overlaps its person by at least this
    min_visible_fraction: float = 0.25  # more hidden people are ignore regions (CityPersons' "reasonable" asks 0.65)
    min_in_image_fraction: float = 0.5  # people mostly outside the image are ignore regions
    min_box_side_px: float = 6.0  # longer grid-box side (12 px at 640x480) below which people are ignored


GOAL_CONFIG = EvalConfig()  # the gates issue 9's goals are judged under


@dataclass
class FrameMatch:
    """Per prediction (K,): score, hit, false alarm; plus the number of counted people."""

    score: np.ndarray
    hit: np.ndarray
    false_alarm: np.ndarray
    counted: int


def match_frame(box: np.ndarray, score: np.ndarray, gt_box: np.ndarray, counted: np.ndarray,
                ignored: np.ndarray, iou_threshold: float) -> FrameMatch:
    """Greedy matching, best score first. box (K,4), score (K,), gt_box (G,4), counted/ignored (G,) bool."""
    order = np.argsort(-score, kind="stable")
    box, score = np.asarray(box)[order], np.asarray(score)[order]
    hit = np.zeros(len(score), bool)
    false_alarm = np.zeros(len(score), bool)
    if len(score) == 0:
        return FrameMatch(score, hit, false_alarm, int(counted.sum()))
    iou = iou_matrix(box, gt_box) if len(gt_box) else np.zeros((len(score), 0))
    free = counted.copy()
    for k in range(len(score)):
        cand = np.where(free, iou[k], -1.0)
        j = int(np.argmax(cand)) if cand.size else -1
        if j >= 0 and cand[j] >= iou_threshold:
            hit[k], free[j] = True, False
        elif not (iou[k][ignored] >= iou_threshold).any():
            false_alarm[k] = True  # on nobody, or a second box on a person already found
    return FrameMatch(score, hit, false_alarm, int(counted.sum()))


def average_precision(matches: list[FrameMatch]) -> float:
    """All-point interpolated AP over frames; NaN when nobody counted."""
    total = sum(m.counted for m in matches)
    if total == 0:
        return float("nan")
    score = np.concatenate([m.score for m in matches]) if matches else np.zeros(0)
    hit = np.concatenate([m.hit for m in matches]) if matches else np.zeros(0, bool)
    fa = np.concatenate([m.false_alarm for m in matches]) if matches else np.zeros(0, bool)
    keep = hit | fa
    order = np.argsort(-score[keep], kind="stable")
    tp, fp = np.cumsum(hit[keep][order]), np.cumsum(fa[keep][order])
    recall = tp / total
    precision = tp / np.maximum(tp + fp, 1)
    r = np.concatenate([[0.0], recall, [recall[-1] if len(recall) else 0.0]])
    p = np.concatenate([[1.0], precision, [0.0]])
    p = np.maximum.accumulate(p[::-1])[::-1]
    return float(np.sum((r[1:] - r[:-1]) * p[1:]))


def at_threshold(matches: list[FrameMatch], threshold: float) -> dict[str, float]:
    """Recall, precision and counts using only predictions scoring >= ``threshold``."""
    total = sum(m.counted for m in matches)
    hits = sum(int((m.hit & (m.score >= threshold)).sum()) for m in matches)
    fas = sum(int((m.false_alarm & (m.score >= threshold)).sum()) for m in matches)
    return {"recall": hits / total if total else float("nan"),
            "precision": hits / (hits + fas) if hits + fas else float("nan"),
            "people": int(total), "hits": hits, "false_alarms": fas}


def counted_people(gt: dict[str, np.ndarray], i: int, cfg: EvalConfig, group: np.ndarray | None = None
                   ) -> tuple[np.ndarray, np.ndarray]:
    """(counted (P,), ignored (P,)) of frame ``i``: the gates, then membership of ``group`` (N, P) bool if given."""
    box = gt["gt_box"][i]
    side = np.maximum(box[:, 2] - box[:, 0], box[:, 3] - box[:, 1])
    valid = gt["gt_valid"][i]
    ok = valid & (gt["gt_visible"][i] >= cfg.min_visible_fraction) & (gt["gt_in_image"][i] >= cfg.min_in_image_fraction) \
        & (side >= cfg.min_box_side_px)
    if group is not None:
        ok &= group[i]
    return ok, valid & ~ok


def score_frames(preds: list[tuple[np.ndarray, np.ndarray]], gt: dict[str, np.ndarray], frames: np.ndarray,
                 cfg: EvalConfig, threshold: float, group: np.ndarray | None = None) -> dict[str, float]:
    """AP50 and the threshold figures of predictions (per frame (boxes (K,4), scores (K,))) on ``frames``,
    counting the people of ``group`` (N, P) bool (None: everyone)."""
    matches = frame_matches(preds, gt, frames, cfg, group)
    return {"ap50": average_precision(matches), **at_threshold(matches, threshold)}


def frame_matches(preds: list[tuple[np.ndarray, np.ndarray]], gt: dict[str, np.ndarray], frames: np.ndarray,
                  cfg: EvalConfig, group: np.ndarray | None = None) -> list[FrameMatch]:
    """Each of ``frames``' predictions matched to its counted people (``group``: None, everyone)."""
    matches = []
    for i in (int(f) for f in frames):
        counted, ignored = counted_people(gt, i, cfg, group)
        b, s = preds[i]
        matches.append(match_frame(b, s, gt["gt_box"][i], counted, ignored, cfg.iou_threshold))
    return matches
