"""``edgemesh detector refiner-train CONFIG``: the box refiner, trained on full-resolution detector frames.

Writes ``OUT/ckpt.pt`` (weights, network config, crop spec, metrics: ``torch.load(weights_only=True)``)
after every epoch. Loss: smooth L1 of the deltas in ``delta_scale`` units. Modality dropout is the
mesh model's. Validation (every epoch, the val split, one fixed proposal per person, every sensor
and RGB alone): the share of proposals at IoU >= 0.5 with the truth before and after refinement.

With ``model.quality_head`` the refiner also learns each refined box's IoU with its person (binary cross
entropy on the IoU of the refined box, detached, as a soft target; 0 for boxes on nobody), on the people's
proposals and on every box the detector kept in the training frames (``refiner_proposals``'
``detector_boxes_SPLIT.npz``, ``quality_boxes_per_epoch`` of them drawn each epoch); val reports how well
it ranks the val frames' detector boxes (``val_quality_auc``: refined IoU >= 0.5 against the rest).

``extra_data_dirs`` adds more full-resolution folders' train splits (each with its own ``refiner_proposals``
files where the config uses them); validation is always ``data_dir``'s val split.
"""

from __future__ import annotations

import copy
import dataclasses
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml
from scipy.stats import rankdata
from torch.nn import functional as F
from torch.utils.data import DataLoader
from tqdm import tqdm

from edgemesh.detect.box_refine_input import RefinerSpec, apply_deltas
from edgemesh.detect.learned_input import DetectorInputSpec
from edgemesh.detect.types import paired_iou
from edgemesh.vision.normalise import DEFAULT_NORMALISATION
from edgemesh_export.checkpoint_io import load_typed, save_atomic
from edgemesh_export.train.sampling import modality_dropout
from edgemesh_export.train.schedule import learning_rate

from .config import _typed
from .dataset import read_meta
from .refiner_data import (DetectorBoxSamples, ProposalJitter, RefinerSamples, detector_boxes_path, load_detector_boxes,
                           proposals_path)
from .refiner_network import BoxRefinerNet, RefinerNetConfig
from .refiner_quality_figure import quality_figure

CHECKPOINT_FORMAT = "edgemesh-box-refiner/1"
QUALITY_FIGURE = "quality_val.png"  # written beside ckpt.pt when a quality read-out was trained and val boxes exist
MIN_LR_RATIO = 0.02


@dataclass(frozen=True)
class RefinerTrainConfig:
    data_dir: str = "data/refiner_480x640"
    # More full-resolution folders whose train splits (and their refiner_proposals files) join data_dir's;
    # validation stays data_dir's val split.
    extra_data_dirs: tuple[str, ...] = ()
    seed: int = 0
    epochs: int = 12
    batch_size: int = 128
    lr: float = 1e-3
    weight_decay: float = 1e-4
    warmup_steps: int = 50
    threads: int = 2
    modality_dropout_p: float = 0.4
    context: float = 2.0
    min_side_px: int = 32
    # Windows' longer side over their shorter at most this (RefinerSpec.max_window_aspect; 1: square). A fine-tune
    # from a square-window checkpoint may set it: the network sees the same crop size, its boxes squeezed.
    max_window_aspect: float = 1.0
    centre_sigma: float = 0.15
    log_size_sigma: float = 0.3
    fine_fraction: float = 0.0
    fine_scale: float = 0.35
    smooth_l1_beta: float = 0.5
    init_checkpoint: str | None = None  # start from this refiner checkpoint's weights (same network config)
    # The detector's own boxes (refiner_proposals: DATA/detector_proposals_SPLIT.npz) proposed for this share
    # of the training people that have one (the rest jittered); val is scored on them too (val_det_*) when
    # the val file is there. 0: jitter only.
    detector_fraction: float = 0.0
    quality_loss_weight: float = 1.0  # the quality read-out's BCE against the delta loss (model.quality_head)
    quality_boxes_per_epoch: int = 0  # detector boxes drawn each epoch for the quality read-out (0: all)
    # Train the quality read-out alone on the start's frozen features (batch norms in eval mode too): the
    # deltas, and so every box, stay exactly the start's.
    quality_only: bool = False
    # Read the training folders' images memory-mapped from plain .npy copies written beside their shards (once,
    # 1.8 MB a frame on disk at 480 x 640) instead of holding them in memory: folders whose frames together
    # pass the memory (12,550 at 480 x 640 fill 23 GB) train at once. Validation frames stay in memory. Where the
    # copies pass the page cache too, each step waits on the disk: 1.27 s against 0.46 s (session 33, 32 GB).
    frames_on_disk: bool = False
    model: RefinerNetConfig = field(default_factory=RefinerNetConfig)

    def to_dict(self) -> dict[str, Any]:
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self) if f.name != "model"}
        return {**d, "model": self.model.to_dict()}

    def spec(self, data_spec: DetectorInputSpec) -> RefinerSpec:
        return RefinerSpec(crop_px=self.model.crop_px, context=self.context, min_side_px=self.min_side_px,
                           delta_scale=self.model.delta_scale, lidar=data_spec, max_window_aspect=self.max_window_aspect)


def load_refiner_train_config(path: str | Path) -> RefinerTrainConfig:
    raw = dict(yaml.safe_load(Path(path).read_text(encoding="utf-8")) or {})
    model = RefinerNetConfig.from_dict(raw.pop("model", {}) or {})
    return RefinerTrainConfig(**_typed(RefinerTrainConfig, raw, str(path)), model=model)


def load_refiner(path: str | Path) -> tuple[BoxRefinerNet, dict[str, Any]]:
    ckpt = load_typed(path, CHECKPOINT_FORMAT, "train one with `edgemesh detector refiner-train`")
    model = BoxRefinerNet(RefinerNetConfig.from_dict(ckpt["model_config"]))
    model.load_state_dict(ckpt["state_dict"])
    return model.eval(), ckpt


def refiner_loss(pred: torch.Tensor, target: torch.Tensor, scale: torch.Tensor, beta: float) -> torch.Tensor:
    """Smooth L1 of predicted against true deltas (N, 4), both divided by ``scale`` (4,)."""
    return F.smooth_l1_loss(pred / scale, target / scale, beta=beta)


def refined_iou(pred: torch.Tensor, batch: dict[str, torch.Tensor], spec: RefinerSpec) -> torch.Tensor:
    """(N,) IoU of each proposal moved by ``pred`` with the box its target deltas reach (0 where the sample
    has no truth). Both deltas share the sample's mirroring, so the IoU is the unmirrored one."""
    prop, windows = batch["proposal"].numpy(), batch["window"].numpy()
    refined = apply_deltas(prop, pred.detach().numpy(), windows, spec)
    target = apply_deltas(prop, batch["deltas"].numpy(), windows, spec)
    iou = paired_iou(refined, target) * batch["has_truth"].numpy()
    return torch.from_numpy(iou.astype(np.float32))


def auc(score: np.ndarray, positive: np.ndarray) -> float:
    """Probability that a random positive outscores a random negative (ties half); NaN without both."""
    pos, neg = score[positive], score[~positive]
    if len(pos) == 0 or len(neg) == 0:
        return float("nan")
    ranks = rankdata(np.concatenate([pos, neg]))  # ties get their mean rank (Mann-Whitney U)
    return float((ranks[: len(pos)].sum() - len(pos) * (len(pos) + 1) / 2) / (len(pos) * len(neg)))


@torch.no_grad()
def quality_pairs(model: BoxRefinerNet, boxes: DetectorBoxSamples) -> tuple[np.ndarray, np.ndarray]:
    """(predicted quality (N,), refined IoU (N,)) of ``boxes``, each on its own modalities."""
    model.eval()
    q, iou = [], []
    for b in DataLoader(boxes, batch_size=256, shuffle=False):
        deltas, logits = model.forward_both(_inputs(b), b["available"].float())
        q.append(torch.sigmoid(logits).numpy())
        iou.append(refined_iou(deltas, b, boxes.samples.spec).numpy())
    return np.concatenate(q), np.concatenate(iou)


def validate_quality(model: BoxRefinerNet, boxes: DetectorBoxSamples) -> dict[str, float]:
    """On the val frames' detector boxes (their own modalities): AUC of the quality for refined IoU >= 0.5,
    and its mean absolute error against the refined IoU."""
    q, iou = quality_pairs(model, boxes)
    return {"val_quality_auc": auc(q, iou >= 0.5), "val_quality_mae": float(np.abs(q - iou).mean()),
            "val_boxes_iou50": float((iou >= 0.5).mean())}


def _inputs(batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    return {m: batch[m] for m in ("rgb", "lidar", "ir")}


@torch.no_grad()
def validate(model: BoxRefinerNet, val: RefinerSamples, found_only: bool = False) -> dict[str, float]:
    """Share of val proposals at IoU >= 0.5 before and after, with every sensor and with RGB alone
    (``found_only``: only the people with a detector box)."""
    model.eval()
    rows: dict[str, list[np.ndarray]] = {"before": [], "all": [], "rgb": []}
    data = val
    if found_only:
        data = torch.utils.data.Subset(val, np.flatnonzero(np.isfinite(val.detector_boxes[:, 0])).tolist())
    for b in DataLoader(data, batch_size=256, shuffle=False):
        prop, truth = b["proposal"].numpy(), b["truth"].numpy()
        windows = b["window"].numpy()
        rows["before"].append(paired_iou(prop, truth))
        for name, presence in (("all", (1.0, 1.0, 1.0)), ("rgb", (1.0, 0.0, 0.0))):
            p = torch.tensor(presence).expand(len(prop), 3)
            deltas = model(_inputs(b), p).numpy()
            rows[name].append(paired_iou(apply_deltas(prop, deltas, windows, val.spec), truth))
    return {f"val_iou50_{k}": float((np.concatenate(v) >= 0.5).mean()) for k, v in rows.items()} | \
        {f"val_mean_iou_{k}": float(np.concatenate(v).mean()) for k, v in rows.items()}


def checkpoint_dict(model: BoxRefinerNet, cfg: RefinerTrainConfig, spec: RefinerSpec, metrics: list[dict],
                    command: str, elapsed_s: float, meta: dict) -> dict[str, Any]:
    return {"format": CHECKPOINT_FORMAT, "state_dict": {k: v.detach().clone() for k, v in model.state_dict().items()},
            "model_config": model.cfg.to_dict(), "spec": spec.to_dict(), "normalisation": DEFAULT_NORMALISATION.to_dict(),
            "seed": int(cfg.seed), "command": command, "train_config": cfg.to_dict(), "metrics": metrics,
            "elapsed_s": float(elapsed_s), "data": {"dir": cfg.data_dir, "counts": meta["counts"], "seed": meta["seed"],
                                                    "extra": {d: {"counts": m["counts"], "seed": m["seed"]}
                                                              for d, m in meta["extra"].items()}}}


def training_folder(data_dir: str, cfg: RefinerTrainConfig, spec: RefinerSpec, jitter: ProposalJitter
                    ) -> tuple[RefinerSamples, DetectorBoxSamples | None]:
    """One folder's train people (proposing the detector's own boxes to ``detector_fraction`` of them) and,
    with the quality read-out, every detector box kept in its frames."""
    train = RefinerSamples(data_dir, "train", spec, True, cfg.seed, jitter, frames_on_disk=cfg.frames_on_disk)
    if cfg.detector_fraction > 0:  # the same frames (no second copy), proposing the detector's boxes too
        train.use_detector_boxes(load_detector_boxes(proposals_path(data_dir, "train"), train.people),
                                 cfg.detector_fraction)
    boxes = DetectorBoxSamples(train, detector_boxes_path(data_dir, "train")) if cfg.model.quality_head else None
    return train, boxes


def train_refiner(cfg: RefinerTrainConfig, out_dir: str | Path, command: str = "") -> Path:
    """Train; returns the path of ``ckpt.pt``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(cfg.threads)
    meta = {**read_meta(cfg.data_dir), "extra": {d: read_meta(d) for d in cfg.extra_data_dirs}}
    spec = cfg.spec(DetectorInputSpec.from_dict(meta["spec"]))
    jitter = ProposalJitter(cfg.centre_sigma, cfg.log_size_sigma, cfg.fine_fraction, cfg.fine_scale)
    folders = [training_folder(d, cfg, spec, jitter) for d in (cfg.data_dir, *cfg.extra_data_dirs)]
    parts = [samples for samples, _ in folders]
    train = parts[0] if len(parts) == 1 else torch.utils.data.ConcatDataset(parts)
    boxes = None if folders[0][1] is None else torch.utils.data.ConcatDataset([b for _, b in folders])
    val = RefinerSamples(cfg.data_dir, "val", spec, False, cfg.seed + 1, jitter)
    val_det = val_boxes = None
    if cfg.detector_fraction > 0 and proposals_path(cfg.data_dir, "val").is_file():
        val_det = copy.copy(val)
        val_det.use_detector_boxes(load_detector_boxes(proposals_path(cfg.data_dir, "val"), val.people), 1.0)
    if cfg.model.quality_head and detector_boxes_path(cfg.data_dir, "val").is_file():
        val_boxes = DetectorBoxSamples(val, detector_boxes_path(cfg.data_dir, "val"))
    tqdm.write(f"refiner: {len(train)} train people in {len(parts)} folders, {len(val)} val people"
               + ("" if boxes is None else f", {len(boxes)} detector boxes for the quality read-out"))
    model = BoxRefinerNet(cfg.model)
    if cfg.init_checkpoint is not None:
        start, ckpt = load_refiner(cfg.init_checkpoint)
        if cfg.model.quality_head and not start.cfg.quality_head and dataclasses.replace(
                start.cfg, quality_head=True, quality_hidden=cfg.model.quality_hidden) == cfg.model:
            start.add_quality_head(cfg.model.quality_hidden)  # a trained refiner grows the read-out; deltas as they were
            start.quality.load_state_dict(model.quality.state_dict())
        if start.cfg != cfg.model:
            raise ValueError(f"init_checkpoint {cfg.init_checkpoint}: expected network config {cfg.model.to_dict()}, "
                             f"got {ckpt['model_config']}")
        model.load_state_dict(start.state_dict())
    if cfg.quality_only and model.quality is None:
        raise ValueError("quality_only: expected model.quality_head true")
    trained = model.quality.parameters() if cfg.quality_only else model.parameters()
    if cfg.quality_only:
        for name, weight in model.named_parameters():
            weight.requires_grad_(name.startswith("quality."))
    opt = torch.optim.AdamW(trained, lr=cfg.lr, weight_decay=cfg.weight_decay)
    scale = torch.tensor(cfg.model.delta_scale)
    n_boxes = 0 if boxes is None else (len(boxes) if cfg.quality_boxes_per_epoch <= 0
                                       else min(len(boxes), cfg.quality_boxes_per_epoch))
    steps_per_epoch = (len(train) + n_boxes) // cfg.batch_size
    metrics: list[dict] = []
    elapsed = 0.0
    for epoch in range(cfg.epochs):
        t0 = time.perf_counter()
        for part in parts:
            part.set_epoch(epoch)
        order = torch.Generator().manual_seed(cfg.seed * 1_000_003 + epoch)
        drop = torch.Generator().manual_seed(cfg.seed * 7919 + epoch)
        epoch_data: torch.utils.data.Dataset = train
        if boxes is not None:  # their frames are the parts' (epoch set above)
            pick = torch.randperm(len(boxes), generator=order)[:n_boxes].tolist()
            epoch_data = torch.utils.data.ConcatDataset([train, torch.utils.data.Subset(boxes, pick)])
        loader = DataLoader(epoch_data, batch_size=cfg.batch_size, shuffle=True, generator=order, drop_last=True)
        model.train(not cfg.quality_only)  # frozen features keep their batch-norm statistics
        total = 0.0
        bar = tqdm(loader, desc=f"refiner epoch {epoch + 1}/{cfg.epochs}", leave=False)
        for i, batch in enumerate(bar):
            lr = learning_rate(epoch * steps_per_epoch + i, steps_per_epoch * cfg.epochs, cfg.lr, cfg.warmup_steps,
                               MIN_LR_RATIO)
            for group in opt.param_groups:
                group["lr"] = lr
            presence = modality_dropout(batch["available"], cfg.modality_dropout_p, drop)
            pred, logits = model.forward_both(_inputs(batch), presence)
            person = batch["person"]
            # a batch of detector boxes on nobody alone (small batches) has no delta loss, not a NaN one
            loss = refiner_loss(pred[person], batch["deltas"][person], scale, cfg.smooth_l1_beta) \
                if person.any() else pred.sum() * 0.0
            if cfg.quality_only:
                loss = loss.detach()  # reported; only the read-out learns
            if logits is not None:
                target = refined_iou(pred, batch, spec)
                loss = loss + cfg.quality_loss_weight * F.binary_cross_entropy_with_logits(logits, target)
            if not torch.isfinite(loss):
                raise FloatingPointError(f"refiner epoch {epoch + 1} step {i}: loss {loss.item()}")
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            total += float(loss.detach())
            bar.set_postfix(loss=f"{total / (i + 1):.4f}")
        elapsed += time.perf_counter() - t0
        row = {"epoch": epoch + 1, "steps": i + 1, "lr": lr, "train_loss": total / (i + 1), **validate(model, val)}
        if val_det is not None:  # the people the detector found, proposed its own box
            row |= {k.replace("val_", "val_det_"): v for k, v in validate(model, val_det, found_only=True).items()}
        if val_boxes is not None:
            row |= validate_quality(model, val_boxes)
        row["elapsed_s"] = round(elapsed, 1)
        metrics.append(row)
        tqdm.write(" ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items()))
        save_atomic(out / "ckpt.pt", checkpoint_dict(model, cfg, spec, metrics, command, elapsed, meta))
    if val_boxes is not None:  # how the read-out's quality tracks the refined IoU, as a picture
        quality_figure(*quality_pairs(model, val_boxes), out / QUALITY_FIGURE,
                       f"{out.name}: {len(val_boxes)} val detector boxes, epoch {cfg.epochs}")
    return out / "ckpt.pt"
