"""How exported detector graphs compare: FP32 ONNX vs PyTorch, INT8 vs FP32 (numpy + onnxruntime)."""

from __future__ import annotations

import numpy as np
import torch

from edgemesh.detect.types import iou_matrix, nms

from .dataset import DetectorFrames
from .network import CenterNetDetector, decode

PARITY_FRAMES = 8  # held-out frames in the FP32 parity run (plus RANDOM_INPUTS random ones)
RANDOM_INPUTS = 2
MIN_COMPARED_SCORE = 1e-6  # peaks below this are suppressed cells whose top-k order is arbitrary
AGREEMENT_NMS_IOU = 0.5  # NMS before INT8 and FP32 boxes are matched (the runtime's default)
AGREEMENT_MATCH_IOU = 0.5  # an INT8 box on an FP32 box counts as the same detection


def feeds(check: DetectorFrames, subset: tuple[str, ...], count: int, random: int = 0, seed: int = 0) -> list[dict]:
    """Inputs (1, C, h, w) float32 by name: ``count`` held-out frames, then ``random`` normal ones."""
    out = []
    for i in range(min(count, len(check))):
        sample = check[i]
        out.append({m: sample[m][None].numpy() for m in subset})
    rng = np.random.default_rng(seed)
    for _ in range(random):
        out.append({m: rng.standard_normal(out[0][m].shape).astype(np.float32) for m in subset})
    return out


def stable_peaks(heatmap: torch.Tensor, scores: np.ndarray, index: np.ndarray, tol: float) -> np.ndarray:
    """(K,) bool: peaks that rounding cannot move or reorder: above each neighbour and above the
    last kept peak by more than ``tol`` (an untrained, flat heatmap has few; a trained one most)."""
    heat = torch.sigmoid(heatmap[0, 0])
    padded = torch.nn.functional.pad(heat, (1, 1, 1, 1), value=-1.0)
    h, w = heat.shape
    ys, xs = index // w, index % w
    window = torch.stack([padded[ys + dy, xs + dx] for dy in range(3) for dx in range(3) if (dy, dx) != (1, 1)])
    margin = heat[ys, xs].numpy() - window.max(dim=0).values.numpy()
    return (margin > tol) & (scores - scores.min() > tol) & (scores >= MIN_COMPARED_SCORE)


def torch_parity(model: CenterNetDetector, subset: tuple[str, ...], sess, check: DetectorFrames,
                 margin_tol: float = 1e-6, score_tol: float = 1e-5) -> dict:
    """Largest box (grid px) and score differences of the decoded peaks, FP32 ONNX vs PyTorch.

    Peaks are paired by content, not rank, and only stable ones (``stable_peaks``) are compared:
    near-ties (margin under ``margin_tol``, about 10x float32 rounding of a score) may legitimately
    come out of max-pool and top-k differently. A stable PyTorch peak with no ONNX peak of the same
    score (within ``score_tol``) counts as an infinite difference.
    """
    box_diff, score_diff, compared, skipped = 0.0, 0.0, 0, 0
    for feed in feeds(check, subset, PARITY_FRAMES, RANDOM_INPUTS):
        inputs = {m: torch.from_numpy(feed[m]) for m in subset}
        with torch.no_grad():
            raw = model(inputs, torch.ones(1, len(subset)), subset)
            tb, ts, ti = (t.numpy()[0] for t in decode(raw["heatmap"], raw["size"], raw["offset"],
                                                       model.cfg.output_stride, model.cfg.top_k, return_index=True))
        ob, os_ = (x[0] for x in sess.run(["boxes", "scores"], feed))
        stable = stable_peaks(raw["heatmap"], ts, ti, margin_tol)
        skipped += int((~stable).sum())
        for b, s in zip(tb[stable], ts[stable]):
            near = np.abs(os_ - s) <= score_tol
            dist = np.abs(ob[near] - b).max(axis=1) if near.any() else np.array([np.inf])
            j = int(np.argmin(dist))
            box_diff = max(box_diff, float(dist[j]))
            score_diff = max(score_diff, float(np.abs(os_[near][j] - s)) if near.any() else np.inf)
            compared += 1
    return {"vs": "torch", "inputs": f"{min(PARITY_FRAMES, len(check))} held-out + {RANDOM_INPUTS} random",
            "max_abs_boxes_px": box_diff, "max_abs_scores": score_diff, "peaks_compared": compared,
            "peaks_skipped_near_ties": skipped}


def _kept(sess, feed: dict, threshold: float) -> tuple[np.ndarray, np.ndarray]:
    b, s = (x[0] for x in sess.run(["boxes", "scores"], feed))
    keep = nms(b, s, threshold, AGREEMENT_NMS_IOU)
    return b[keep], s[keep]


def int8_agreement(fp32, int8, subset: tuple[str, ...], check: DetectorFrames, threshold: float,
                   frames: int = 32) -> dict:
    """Share of FP32's boxes (>= ``threshold``, after NMS) that INT8 also finds, their mean IoU and score gap."""
    found, total, ious, gaps, extra = 0, 0, [], [], 0
    for feed in feeds(check, subset, frames):
        fb, fs = _kept(fp32, feed, threshold)
        qb, qs = _kept(int8, feed, threshold)
        total += len(fb)
        if len(fb) and len(qb):
            iou = iou_matrix(fb, qb)
            best = iou.argmax(axis=1)
            ok = iou[np.arange(len(fb)), best] >= AGREEMENT_MATCH_IOU
            found += int(ok.sum())
            ious += iou[np.arange(len(fb)), best][ok].tolist()
            gaps += np.abs(fs[ok] - qs[best[ok]]).tolist()
        extra += max(0, len(qb) - len(fb))
    return {"vs": "fp32", "threshold": threshold, "frames": min(frames, len(check)), "fp32_boxes": total,
            "recall_of_fp32": found / total if total else 1.0,
            "mean_iou": float(np.mean(ious)) if ious else float("nan"),
            "max_score_gap": float(np.max(gaps)) if gaps else 0.0, "extra_int8_boxes": extra}
