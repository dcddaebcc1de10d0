"""Figures measured at export (and by ``--check``): parity, INT8 accuracy, latency.

numpy + onnxruntime + the numpy body model; torch only where a PyTorch reference is run.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import onnxruntime as ort

from edgemesh.body import BodyModel, lbs
from edgemesh.body.root_bins import ROOT_OUTPUT_KEYS
from edgemesh.body.rotations import geodesic_angle
from edgemesh_export.evaluate.metrics import mpjpe_mm, pa_mpjpe_mm

OUTPUTS = ("pred_rotmat", "pred_betas", "pred_cam", "confidences")
ROOT_FLIP_RAD = np.pi / 2  # INT8's root rotation this far from FP32's: the body faces another way (a flipped bin)
Runner = Callable[[dict[str, np.ndarray]], dict[str, np.ndarray]]


def open_session(path: Path, threads: int) -> ort.InferenceSession:
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = threads
    opts.inter_op_num_threads = 1
    opts.log_severity_level = 3
    return ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])


def ort_runner(sess: ort.InferenceSession) -> Runner:
    names = [o.name for o in sess.get_outputs()]
    return lambda feed: dict(zip(names, sess.run(None, feed)))


def max_abs_diff(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> dict[str, float]:
    """Per output ``max_abs_<name>`` of a - b (outputs (B, ...) of the same graph family)."""
    keys = OUTPUTS + tuple(k for k in ROOT_OUTPUT_KEYS if k in a and k in b)
    return {f"max_abs_{k.removeprefix('pred_')}": float(np.max(np.abs(a[k] - b[k]))) for k in keys}


def _merge_max(rows: list[dict[str, float]]) -> dict[str, float]:
    return {k: max(r[k] for r in rows) for k in rows[0]}


def parity(reference: Runner, candidate: Runner, feed: dict[str, np.ndarray]) -> dict[str, float]:
    """Max abs differences at batch 1 (first row) and batch B (all rows); proves the batch axis symbolic."""
    rows = []
    for part in ({k: v[:1] for k, v in feed.items()}, feed):
        rows.append(max_abs_diff(reference(part), candidate(part)))
    out = _merge_max(rows)
    out["batches"] = [1, int(len(next(iter(feed.values()))))]
    return out


def joints(body: BodyModel, outputs: dict[str, np.ndarray]) -> np.ndarray:
    """Body-frame joints (B, 24, 3) from pred_betas (B, 10) and pred_rotmat (B, 24, 3, 3)."""
    return lbs(body, outputs["pred_betas"], outputs["pred_rotmat"]).joints


def batched(run: Runner, feed: dict[str, np.ndarray], batch: int) -> dict[str, np.ndarray]:
    n = len(next(iter(feed.values())))
    parts = [run({k: v[s:s + batch] for k, v in feed.items()}) for s in range(0, n, batch)]
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


def int8_accuracy(fp32: Runner, int8: Runner, feed: dict[str, np.ndarray], body: BodyModel,
                  gt_joints: np.ndarray | None, batch: int) -> dict[str, float]:
    """INT8 vs FP32 joints (MPJPE / PA-MPJPE, 24 joints, mm) and, with ground truth, each vs truth.

    The median and the share of samples whose root turns by more than 90 degrees are kept beside
    the mean: with root bins (ModelConfig.root_bins) a few samples whose heading is ambiguous flip
    to another bin under any small perturbation and move by hundreds of mm, which sets the mean;
    a broken graph moves every sample, which sets the median.
    """
    out_f, out_q = batched(fp32, feed, batch), batched(int8, feed, batch)
    j_f, j_q = joints(body, out_f), joints(body, out_q)
    per_sample = mpjpe_mm(j_q, j_f)
    root_turn = geodesic_angle(out_q["pred_rotmat"][:, 0], out_f["pred_rotmat"][:, 0])
    res = {"samples": int(len(j_f)), "joints": 24,
           "mpjpe_vs_fp32_mm": float(per_sample.mean()),
           "median_mpjpe_vs_fp32_mm": float(np.median(per_sample)),
           "pa_mpjpe_vs_fp32_mm": float(pa_mpjpe_mm(j_q, j_f).mean()),
           "root_flip_share_vs_fp32": float(np.mean(root_turn > ROOT_FLIP_RAD))}
    res.update({k + "_vs_fp32": v for k, v in max_abs_diff(out_q, out_f).items()})
    if gt_joints is not None:
        for name, j in (("fp32", j_f), ("int8", j_q)):
            res[f"mpjpe_gt_{name}_mm"] = float(mpjpe_mm(j, gt_joints).mean())
            res[f"pa_mpjpe_gt_{name}_mm"] = float(pa_mpjpe_mm(j, gt_joints).mean())
        res["mpjpe_delta_mm"] = res["mpjpe_gt_int8_mm"] - res["mpjpe_gt_fp32_mm"]
        res["pa_mpjpe_delta_mm"] = res["pa_mpjpe_gt_int8_mm"] - res["pa_mpjpe_gt_fp32_mm"]
    return res


def latency_ms(sessions: dict[str, ort.InferenceSession], feeds: dict[int, dict[str, np.ndarray]],
               warmup: int, repeats: int, clock=time.perf_counter, prefix: str = "") -> dict[str, dict[str, float]]:
    """Median and min time per session and batch, runs interleaved across sessions.

    Interleaving (fp32, int8, fp32, int8, ...) gives both precisions the same share of any load
    other processes put on the cores; the min is the least disturbed run. ``clock``:
    ``time.perf_counter`` (wall) or ``time.thread_time`` (CPU time of this thread: with a
    one-thread session onnxruntime computes on the calling thread, so this is the compute
    cost whatever else runs on the machine).
    Returns ``{precision: {f"{prefix}batch_1": median, f"{prefix}batch_1_min": min, ...}}``.
    """
    out: dict[str, dict[str, float]] = {k: {} for k in sessions}
    for batch, feed in feeds.items():
        times: dict[str, list[float]] = {k: [] for k in sessions}
        for _ in range(warmup):
            for sess in sessions.values():
                sess.run(None, feed)
        for _ in range(repeats):
            for k, sess in sessions.items():
                t0 = clock()
                sess.run(None, feed)
                times[k].append(1000.0 * (clock() - t0))
        for k, t in times.items():
            out[k][f"{prefix}batch_{batch}"] = round(float(np.median(t)), 3)
            out[k][f"{prefix}batch_{batch}_min"] = round(float(np.min(t)), 3)
    return out
