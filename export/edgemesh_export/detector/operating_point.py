"""``edgemesh detector threshold``: the operating score threshold, chosen on held-out frames.

The runtime keeps a learned-detector box when its score reaches ``detector.learned.score_threshold``.
This sweeps that threshold over the validation split (never the test split the metrics are
reported on), with every sensor and with the runtime's NMS, and reports precision, recall and F1
(people counted and ignore regions as in ``metrics.py``) at each value; the suggested threshold is
the one with the highest F1. Changing the runtime config stays a deliberate step.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from edgemesh.detect.learned import TASK, LearnedDetectorParams, detector_spec
from edgemesh.modality import Modality
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import load_manifest
from edgemesh.vision.normalise import Normalisation

from .dataset import load_split
from .evaluate import learned_predictions
from .metrics import EvalConfig, at_threshold, frame_matches

SUBSET = (Modality.RGB, Modality.LIDAR, Modality.IR)
THRESHOLDS = tuple(np.round(np.arange(0.20, 0.651, 0.025), 3))


def sweep(preds: list[tuple[np.ndarray, np.ndarray]], gt: dict[str, np.ndarray], thresholds=THRESHOLDS,
          cfg: EvalConfig = EvalConfig()) -> list[dict[str, float]]:
    """Precision, recall and F1 of per-frame predictions (boxes (K,4), scores (K,)) at each threshold."""
    matches = frame_matches(preds, gt, np.arange(len(preds)), cfg)
    rows = []
    for t in thresholds:
        r = at_threshold(matches, float(t))
        p, q = r["precision"], r["recall"]
        f1 = 2 * p * q / (p + q) if p + q > 0 and np.isfinite(p) else 0.0
        rows.append({"threshold": float(t), **r, "f1": float(f1)})
    return rows


def threshold_sweep(model_dir: str | Path, data_dir: str | Path, split: str = "val", precision: str = "fp32",
                    params: LearnedDetectorParams = LearnedDetectorParams()) -> dict[str, Any]:
    """The sweep on ``split`` with every sensor; ``best`` is the row with the highest F1."""
    manifest = load_manifest(model_dir)
    data = load_split(data_dir, split)
    pool = GraphPool(manifest, intra_op_threads=2, task=TASK)
    preds = learned_predictions(pool, SUBSET, precision, data, detector_spec(manifest),
                                Normalisation.from_dict(manifest.normalisation), params)
    rows = sweep(preds, data)
    best = max(rows, key=lambda r: r["f1"])
    return {"split": split, "frames": int(len(preds)), "precision": precision, "rows": rows, "best": best,
            "current": params.score_threshold}


def sweep_markdown(result: dict[str, Any]) -> str:
    lines = [f"Learned detector, every sensor, {result['precision']}, split `{result['split']}` "
             f"({result['frames']} frames): precision / recall / F1 per score threshold.", "",
             "| threshold | precision | recall | F1 | hits | false alarms |", "|---|---|---|---|---|---|"]
    for r in result["rows"]:
        mark = " **best F1**" if r is result["best"] else ""
        lines.append(f"| {r['threshold']:.3f}{mark} | {r['precision']:.3f} | {r['recall']:.3f} | {r['f1']:.3f} | "
                     f"{r['hits']} | {r['false_alarms']} |")
    return "\n".join(lines) + "\n"
