"""``edgemesh detector rescorer-train``: the box rescorer (``edgemesh.detect.box_rescore``), trained and exported.

1. Candidates (``candidate_table``): the shipped two-stage pipeline (detector with box voting, zoom windows,
   refiner with its quality mixed in) runs on a detector data folder's frames and their full-resolution
   twins; every box it keeps after NMS gets its ``box_features`` and a label from the frame truth under the
   goals' gates (1: on a counted person at IoU >= 0.5, greedy by score; 0: a false alarm; ignored: on a
   person the gates leave out). Written to ``OUT/candidates.npz``.
2. Training: an MLP (two hidden layers) on standardised features, binary cross-entropy, Adam, on the
   candidates of 80 % of the frames (seeded); the other 20 % choose the operating threshold (the one letting
   through as many false alarms as the pipeline's own score does at its threshold, finding more people; or
   keeping as many hits: the same recall, fewer false alarms) and
   give the validation figures (AUC, hits and false alarms kept, the best-F1 threshold).
3. Export: one FP32 ONNX graph (standardisation inside) per subset the candidates came from, held to
   PyTorch (``PARITY_MAX_DIFF``), with the manifest of ``edgemesh.runtime.manifest`` and a ``box_rescorer``
   block (feature names, operating threshold, validation figures) embedded in the graph too.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
import onnx
import onnxruntime as ort
import torch
from tqdm import tqdm

from edgemesh.detect.box_rescore import (FEATURE_NAMES, FEATURES, PRECISION, PROBABILITY, RESCORER_METADATA_KEY,
                                         TASK)
from edgemesh.detect.learned import LearnedDetectorParams, detector_spec
from edgemesh.detect.zoom import ZoomParams
from edgemesh.modality import Modality, parse_subset, subset_name
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import (MANIFEST_FORMAT, METADATA_KEY, GraphEntry, TensorSpec, embedded_metadata,
                                       load_manifest, sha256_file, write_manifest)
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.exporter.errors import ExportError
from edgemesh_export.exporter.onnx_meta import check_onnx, set_metadata_prop
from edgemesh_export.exporter.staging import staged_folder, tool_versions

from .dataset import load_split, read_meta
from .evaluate import zoomed_peaks
from .export import OPSET, trace_onnx
from .metrics import GOAL_CONFIG, counted_people, match_frame
from .refiner_eval import FrameRefiner
from .refiner_train import auc
from .zoom_eval import FrameZoom

CANDIDATES_FILE = "candidates.npz"
THRESHOLD_RULES = ("false_alarms", "recall")
PARITY_MAX_DIFF = 1e-5


@dataclasses.dataclass(frozen=True)
class RescorerTrainConfig:
    hidden: int = 64
    epochs: int = 40
    batch: int = 512
    lr: float = 3e-3
    weight_decay: float = 1e-4
    val_fraction: float = 0.2
    seed: int = 0
    # the operating threshold keeps, on the held-out frames, the pipeline's false alarms (and finds more people:
    # session 34's triage missed casualties at the other rule's threshold) or its recall (fewer false alarms)
    threshold_rule: str = "false_alarms"

    def __post_init__(self) -> None:
        if self.threshold_rule not in THRESHOLD_RULES:
            raise ValueError(f"threshold_rule: expected one of {THRESHOLD_RULES}, got {self.threshold_rule!r}")


def candidate_table(model_dir: Path, refiner_dir: Path, zoom_dir: Path | None, data_dir: Path, full_res_dir: Path,
                    split: str, subset: tuple[Modality, ...], params: LearnedDetectorParams,
                    progress: bool = True) -> dict[str, np.ndarray]:
    """Every kept box of the pipeline on ``split``: features (N, F), label (N,) 1 / 0 / -1 (ignored),
    frame (N,), the pipeline's own score (N,) and the box (N, 4) in grid px."""
    manifest = load_manifest(model_dir)
    spec, norm = detector_spec(manifest), Normalisation.from_dict(manifest.normalisation)
    data = load_split(data_dir, split)
    pool = GraphPool(manifest, intra_op_threads=2, task="detector")
    refine = FrameRefiner(refiner_dir, full_res_dir, split, spec, data, passes=params.refine_passes,
                          score_weight=params.refiner_score_weight, keep_min_score=params.rescore_floor,
                          threshold=params.score_threshold)
    zoom = None if zoom_dir is None else FrameZoom(zoom_dir, refine.data, read_meta(full_res_dir), refine.grid,
                                                   params, ZoomParams(enabled=True))
    rows: dict[str, list] = {"features": [], "label": [], "frame": [], "score": [], "box": []}
    for i in tqdm(range(len(data["rgb"])), desc=f"rescorer candidates {subset_name(subset)}", unit="frame",
                  disable=not progress):
        b, s = zoomed_peaks(pool, subset, "fp32", data, i, spec, norm, params, zoom)
        boxes, scores, feats, _ = refine.candidates(i, subset, b, s, params.nms_iou_threshold, features=True)
        if feats is None:
            raise ValueError(f"rescorer candidates: subset {subset_name(subset)} gives no features (it needs LiDAR "
                             "and a refiner with the quality read-out)")
        counted, ignored = counted_people(data, i, GOAL_CONFIG)
        order = np.argsort(-scores, kind="stable")
        m = match_frame(boxes[order], scores[order], data["gt_box"][i], counted, ignored, GOAL_CONFIG.iou_threshold)
        label = np.full(len(scores), -1, np.int8)
        label[order] = np.where(m.hit, 1, np.where(m.false_alarm, 0, -1))
        rows["features"].append(feats)
        rows["label"].append(label)
        rows["frame"].append(np.full(len(scores), i, np.int32))
        rows["score"].append(scores.astype(np.float32))
        rows["box"].append(boxes.astype(np.float32))
    return {k: np.concatenate(v) if v else np.zeros(0) for k, v in rows.items()}


class RescorerNet(torch.nn.Module):
    """Standardise, two hidden ReLU layers, a sigmoid: (N, F) features -> (N,) probability."""

    def __init__(self, n_features: int, hidden: int, mean: np.ndarray, std: np.ndarray) -> None:
        super().__init__()
        self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(std, dtype=torch.float32))
        self.mlp = torch.nn.Sequential(torch.nn.Linear(n_features, hidden), torch.nn.ReLU(),
                                       torch.nn.Linear(hidden, hidden), torch.nn.ReLU(), torch.nn.Linear(hidden, 1))

    def logits(self, x: torch.Tensor) -> torch.Tensor:
        return self.mlp((x - self.mean) / self.std)[:, 0]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.sigmoid(self.logits(x))


def split_frames(frames: np.ndarray, val_fraction: float, seed: int) -> np.ndarray:
    """Whether each row's frame is a validation frame (a seeded share of the distinct frames)."""
    distinct = np.unique(frames)
    rng = np.random.default_rng(seed)
    val = rng.choice(distinct, size=max(1, int(round(val_fraction * len(distinct)))), replace=False)
    return np.isin(frames, val)


def best_f1_threshold(score: np.ndarray, label: np.ndarray) -> tuple[float, float]:
    """(threshold, F1) maximising F1 of ``score >= threshold`` among candidate rows (positives: ``label``)."""
    order = np.argsort(-score, kind="stable")
    tp = np.cumsum(label[order])
    fp = np.cumsum(~label[order])
    f1 = 2 * tp / np.maximum(tp + fp + label.sum(), 1)
    k = int(np.argmax(f1))
    return float(score[order][k]), float(f1[k])


def recall_matched_threshold(score: np.ndarray, hit: np.ndarray, passes_now: np.ndarray, can_pass: np.ndarray
                             ) -> float:
    """The highest threshold at which ``score`` keeps as many hits as the pipeline keeps now (``passes_now``
    (N,) bool), counting only rows that ``can_pass`` (the runtime refines only peaks above its floor)."""
    wanted = int((hit & passes_now).sum())
    ranked = np.sort(score[hit & can_pass])[::-1]
    if wanted == 0 or len(ranked) == 0:
        return 1.0
    return float(ranked[min(wanted, len(ranked)) - 1])


def false_alarm_matched_threshold(score: np.ndarray, hit: np.ndarray, passes_now: np.ndarray, can_pass: np.ndarray
                                  ) -> float:
    """The lowest threshold at which ``score`` lets through no more false alarms than the pipeline does now
    (``passes_now`` (N,) bool), among rows that ``can_pass``."""
    allowed = int((~hit & passes_now).sum())
    alarms = np.sort(score[~hit & can_pass].astype(np.float32))[::-1]
    if len(alarms) <= allowed:
        return 0.0
    return float(np.nextafter(alarms[allowed], np.float32(np.inf)))


def fit(x: np.ndarray, y: np.ndarray, cfg: RescorerTrainConfig, progress: bool = True) -> RescorerNet:
    torch.manual_seed(cfg.seed)
    net = RescorerNet(x.shape[1], cfg.hidden, x.mean(0), x.std(0) + 1e-6)
    opt = torch.optim.Adam(net.parameters(), cfg.lr, weight_decay=cfg.weight_decay)
    xt, yt = torch.from_numpy(x.astype(np.float32)), torch.from_numpy(y.astype(np.float32))
    gen = torch.Generator().manual_seed(cfg.seed)
    bar = tqdm(range(cfg.epochs), desc="rescorer train", unit="epoch", disable=not progress)
    for _ in bar:
        perm = torch.randperm(len(xt), generator=gen)
        total = 0.0
        for start in range(0, len(xt), cfg.batch):
            idx = perm[start:start + cfg.batch]
            loss = torch.nn.functional.binary_cross_entropy_with_logits(net.logits(xt[idx]), yt[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(idx)
        bar.set_postfix(loss=f"{total / len(xt):.4f}")
    return net.eval()


def predict(net: RescorerNet, x: np.ndarray) -> np.ndarray:
    with torch.no_grad():
        return net(torch.from_numpy(x.astype(np.float32))).numpy()


def train_rescorer(table: dict[str, np.ndarray], cfg: RescorerTrainConfig, progress: bool = True,
                   pipeline_threshold: float = 0.4, floor: float = 0.35) -> tuple[RescorerNet, dict[str, Any]]:
    """The rescorer fitted on the table's training frames, and its validation figures and operating threshold:
    by ``cfg.threshold_rule`` the one at which it lets through as many of the held-out frames' false alarms as
    the pipeline's own score does at ``pipeline_threshold`` (more people found), or keeps as many hits (the same
    recall, fewer false alarms); peaks under the runtime's ``floor`` can never pass. The best-F1 threshold is
    reported beside it."""
    used = table["label"] >= 0
    x, y, frames = table["features"][used], table["label"][used] == 1, table["frame"][used]
    if x.shape[1:] != (len(FEATURE_NAMES),):
        raise ValueError(f"rescorer training: expected features (N, {len(FEATURE_NAMES)}), got {x.shape}")
    val = split_frames(frames, cfg.val_fraction, cfg.seed)
    if y[~val].all() or not y[~val].any():
        raise ValueError(f"rescorer training: expected both hits and false alarms among the training candidates, "
                         f"got {int(y[~val].sum())} hits of {int((~val).sum())}")
    net = fit(x[~val], y[~val], cfg, progress)
    p = predict(net, x[val])
    f1_threshold, f1 = best_f1_threshold(p, y[val])
    old = table["score"][used][val]
    can_pass = x[val][:, FEATURE_NAMES.index("score")] >= floor
    rule = false_alarm_matched_threshold if cfg.threshold_rule == "false_alarms" else recall_matched_threshold
    threshold = rule(p, y[val], old >= pipeline_threshold, can_pass)
    kept, was = (p >= threshold) & can_pass, old >= pipeline_threshold
    metrics = {"train_candidates": int((~val).sum()), "train_hits": int(y[~val].sum()),
               "val_candidates": int(val.sum()), "val_hits": int(y[val].sum()),
               "val_auc": auc(p, y[val]), "val_auc_pipeline_score": auc(old, y[val]),
               "val_best_f1": f1, "val_best_f1_threshold": f1_threshold, "operating_threshold": threshold,
               "rescore_min_score": floor,
               "val_hits_kept": int((kept & y[val]).sum()), "val_false_alarms_kept": int((kept & ~y[val]).sum()),
               "val_hits_kept_by_pipeline": int((was & y[val]).sum()),
               "val_false_alarms_kept_by_pipeline": int((was & ~y[val]).sum())}
    return net, metrics


def export_rescorer(net: RescorerNet, subsets: list[tuple[Modality, ...]], out_dir: Path, metrics: dict[str, Any],
                    info: dict[str, Any], check_features: np.ndarray) -> Path:
    """One FP32 graph per subset with the manifest, written to ``out_dir`` (replaced atomically)."""
    block = {"feature_names": list(FEATURE_NAMES), "operating_threshold": float(metrics["operating_threshold"]),
             "rescore_min_score": float(metrics["rescore_min_score"]),
             "outputs": {PROBABILITY: "(N,) probability that each box is on a person at IoU >= 0.5"}}
    facts = {"crop": {}, "normalisation": {}, "body_model": {}, "opset": OPSET, "source_checkpoint": {},
             "weights": None}
    check = check_features[: 256].astype(np.float32)
    with staged_folder(Path(out_dir)) as tmp:
        entries = []
        for subset in subsets:
            name = subset_name(subset)
            entry = GraphEntry(name=f"{TASK}-{name}-{PRECISION}", task=TASK, subset=parse_subset(name),
                               precision=PRECISION, file=f"{TASK}_{name.replace('+', '_')}_{PRECISION}.onnx", sha256="",
                               inputs=(TensorSpec(FEATURES, ("n", len(FEATURE_NAMES)), "float32"),),
                               outputs=(PROBABILITY,))
            path = tmp / entry.file
            trace_onnx(net, (torch.zeros(2, len(FEATURE_NAMES)),), path, [FEATURES], [PROBABILITY],
                       {FEATURES: {0: "n"}, PROBABILITY: {0: "n"}})
            model = onnx.load(str(path))
            set_metadata_prop(model, RESCORER_METADATA_KEY, block)
            set_metadata_prop(model, METADATA_KEY, embedded_metadata(entry, facts))
            onnx.save(model, str(path))
            check_onnx(path)
            got = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"]).run(
                [PROBABILITY], {FEATURES: check})[0]
            diff = float(np.abs(got - predict(net, check)).max())
            if diff > PARITY_MAX_DIFF:
                raise ExportError(f"graph {entry.name}: ONNX vs PyTorch probabilities differ by {diff:.2e}; "
                                  f"expected <= {PARITY_MAX_DIFF}")
            entries.append(dataclasses.replace(entry, sha256=sha256_file(path),
                                               extra={"parity": {"max_abs_probability": diff, "rows": len(check)}}))
        raw = {"format": MANIFEST_FORMAT, **facts, TASK: block, "model": {**info, "metrics": metrics},
               "created_by": {"tool": "edgemesh detector rescorer-train", "command": info.get("command", ""),
                              **tool_versions()},
               "graphs": [e.to_dict() for e in entries]}
        write_manifest(tmp, raw)
    return Path(out_dir)
