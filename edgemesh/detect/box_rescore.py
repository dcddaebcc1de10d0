"""The box rescorer: a learned second opinion on each refined box, from what the box shows around it.

    rescorer = BoxRescorer.from_manifest("edgemesh/models/box_rescorer")
    feats = box_features(boxes, unrefined, score, quality, mixed, depth_m, rgb)   # (N, F) float32
    p = rescorer(subset, feats)                                                     # (N,) in [0, 1]

The detector's peak score and the refiner's quality each judge a box from its own crop. The rescorer
(a small MLP, one FP32 graph per modality subset it was trained for, task ``box_rescorer``) reads those
two and the box's context: its size and place in the image, the LiDAR returns inside it (how many, how
far, how spread; the box's metric height and width at that depth; its bottom row against the depth, which
on flat ground ties a standing or lying body to where it touches the floor), how far the refiner moved it
and how bright the frame and the box are. It returns the probability that the box is on a person at IoU
>= 0.5, which becomes the box's score (``LearnedDetector.refine``; the manifest's ``operating_threshold``
applies to it, and its ``rescore_min_score`` replaces ``detector.learned.rescore_min_score`` for the subsets
it covers: peaks down to it are refined and rescored). Trained on the synthetic world's frames by ``edgemesh detector rescorer-train``
(``edgemesh_export.detector.rescorer_train``); the features are this module's, at training and at run time.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from edgemesh.errors import InputError, ManifestError
from edgemesh.modality import Modality
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import Manifest, check_embedded_block, load_manifest

TASK = "box_rescorer"
RESCORER_METADATA_KEY = "edgemesh.box_rescorer"
FEATURES, PROBABILITY = "features", "probability"
PRECISION = "fp32"  # a few rows of 20 numbers a frame
FEATURE_NAMES = (
    "score", "quality", "mixed", "log_w", "log_h", "log_aspect", "cx", "cy", "bottom",
    "log_returns", "return_fraction", "log_depth", "depth_spread", "log_metric_h", "log_metric_w", "ground",
    "move", "frame_lum", "box_lum",
)
BLOCK_KEYS = ("feature_names", "operating_threshold", "rescore_min_score")
LUM = np.array([0.299, 0.587, 0.114], np.float32)
FRAME_LUM_STEP = 8  # the frame's brightness from every 8th pixel each way


def _brightness(pixels: np.ndarray) -> float:
    """Mean luminance in [0, 1] of RGB ``pixels`` (..., 3) uint8 (each channel averaged first)."""
    return float(pixels.reshape(-1, 3).mean(axis=0) @ LUM) / 255.0


def box_features(boxes: np.ndarray, unrefined: np.ndarray, score: np.ndarray, quality: np.ndarray,
                 mixed: np.ndarray, depth_m: np.ndarray, rgb: np.ndarray | None) -> np.ndarray:
    """(N, len(FEATURE_NAMES)) float32 for refined ``boxes`` (N, 4) RGB image px, the detector's boxes before
    refinement ``unrefined`` (N, 4), its ``score`` (N,), the refiner's ``quality`` (N,), their ``mixed`` score
    (N,), the LiDAR depth image in the RGB camera ``depth_m`` (H, W) (0: no return) and the RGB image
    (H, W, 3) uint8 or None (brightness features read 0)."""
    boxes = np.asarray(boxes, np.float32).reshape(-1, 4)
    n = len(boxes)
    depth_m = np.asarray(depth_m)
    if depth_m.ndim == 3 and depth_m.shape[-1] == 1:
        depth_m = depth_m[..., 0]
    if depth_m.ndim != 2:
        raise InputError(f"box rescorer: expected the LiDAR depth image (H, W), got shape {depth_m.shape}")
    h, w = depth_m.shape
    if rgb is not None and np.shape(rgb)[:2] != (h, w):
        raise InputError(f"box rescorer: expected the RGB image at the depth image's {(h, w)}, got {np.shape(rgb)}")
    for name, a in (("unrefined", unrefined), ("score", score), ("quality", quality), ("mixed", mixed)):
        if len(a) != n:
            raise InputError(f"box rescorer: expected {name} for each of the {n} boxes, got {len(a)}")
    out = np.zeros((n, len(FEATURE_NAMES)), np.float32)
    frame_lum = 0.0 if rgb is None else _brightness(rgb[::FRAME_LUM_STEP, ::FRAME_LUM_STEP])
    for k, (box, raw) in enumerate(zip(boxes, np.asarray(unrefined, np.float32).reshape(-1, 4))):
        x0, y0, x1, y1 = (float(v) for v in box)
        bw, bh = max(x1 - x0, 1.0), max(y1 - y0, 1.0)
        c0, c1 = int(np.clip(np.floor(x0), 0, w - 1)), int(np.clip(np.ceil(x1), 1, w))
        r0, r1 = int(np.clip(np.floor(y0), 0, h - 1)), int(np.clip(np.ceil(y1), 1, h))
        c1, r1 = max(c1, c0 + 1), max(r1, r0 + 1)
        patch = depth_m[r0:r1, c0:c1]
        hits = patch[patch > 0]
        q1, d, q3 = (float(v) for v in np.percentile(hits, (25, 50, 75))) if len(hits) else (0.0, 0.0, 0.0)
        spread = q3 - q1 if len(hits) > 3 else 0.0  # the median as percentile 50: np.median to float rounding
        log_d = float(np.log(d + 0.5))
        box_lum = 0.0 if rgb is None else _brightness(rgb[r0:r1, c0:c1])
        out[k] = (score[k], quality[k], mixed[k], np.log(bw), np.log(bh), np.log(bw / bh), (x0 + x1) / 2 / w,
                  (y0 + y1) / 2 / h, y1 / h, np.log1p(len(hits)), len(hits) / patch.size, log_d, spread / (d + 0.5),
                  np.log(bh) + log_d, np.log(bw) + log_d, y1 / h * (d + 0.5),
                  float(np.abs(box - raw).sum()) / (bw + bh), frame_lum, box_lum)
    return out


def rescorer_block(manifest: Manifest) -> dict:
    """The manifest's ``box_rescorer`` block: feature names, the operating threshold and the rescore floor."""
    block = manifest.raw.get(TASK)
    if not isinstance(block, dict) or not all(k in block for k in BLOCK_KEYS):
        raise ManifestError(f"{manifest.root}: expected a '{TASK}' block with {', '.join(BLOCK_KEYS)}, got {block!r}")
    if tuple(block["feature_names"]) != FEATURE_NAMES:
        raise ManifestError(f"{manifest.root}: the rescorer was trained on features {block['feature_names']}, "
                            f"this runtime computes {list(FEATURE_NAMES)}")
    return block


class BoxRescorer:
    """``(subset, features (N, F)) -> probability (N,)`` that each box is on a person at IoU >= 0.5."""

    def __init__(self, pool: GraphPool) -> None:
        self.pool = pool
        self._block = rescorer_block(pool.manifest)
        self.threshold = float(self._block["operating_threshold"])
        # the faintest detector score a peak may have to be refined and rescored, in the subsets covered
        self.floor = float(self._block["rescore_min_score"])
        self._checked: set[tuple[Modality, ...]] = set()

    @classmethod
    def from_manifest(cls, root: str | Path, providers: tuple = ("CPUExecutionProvider",),
                      intra_op_threads: int = 1) -> BoxRescorer:
        return cls(GraphPool(load_manifest(root), providers, intra_op_threads=intra_op_threads, task=TASK,
                             precisions=(PRECISION,)))

    def covers(self, subset: tuple[Modality, ...]) -> bool:
        """Whether a graph was trained for ``subset`` (other subsets keep the refiner's mixed score)."""
        return tuple(subset) in self.pool.manifest.subsets(TASK, PRECISION)

    def _check_block(self, subset: tuple[Modality, ...]) -> None:
        if subset in self._checked:
            return
        check_embedded_block(self.pool.graph(subset, PRECISION), RESCORER_METADATA_KEY, self._block, TASK)
        self._checked.add(subset)

    def __call__(self, subset: tuple[Modality, ...], features: np.ndarray) -> np.ndarray:
        features = np.asarray(features, np.float32)
        if features.ndim != 2 or features.shape[1] != len(FEATURE_NAMES):
            raise InputError(f"box rescorer: expected features (N, {len(FEATURE_NAMES)}), got {features.shape}")
        if len(features) == 0:
            return np.zeros(0, np.float32)
        self._check_block(subset)
        p = np.asarray(self.pool.run(subset, PRECISION, {FEATURES: features})[PROBABILITY], np.float32).reshape(-1)
        if p.shape != (len(features),) or not np.isfinite(p).all():
            raise ManifestError(f"box rescorer graph {subset}: expected {PROBABILITY} ({len(features)},) finite, "
                                f"got {p.shape}")
        return np.clip(p, 0.0, 1.0)
