"""``edgemesh detector train CONFIG``: seeded, resumable CenterNet training on detector frames.

Writes ``OUT/ckpt.pt`` (weights and config, ``torch.load(weights_only=True)``) and ``OUT/state.pt``
(optimiser, epoch, metrics: ``--resume`` continues from it) after every epoch, and when
``max_minutes`` of training wall time is spent (the run then stops; resume finishes it).
Modality dropout is the mesh model's (``edgemesh_export.train.sampling.modality_dropout``).
"""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch.utils.data import DataLoader
from tqdm import tqdm

from edgemesh.vision.normalise import DEFAULT_NORMALISATION
from edgemesh_export.checkpoint_io import load_typed, save_atomic
from edgemesh_export.train.sampling import modality_dropout
from edgemesh_export.train.schedule import learning_rate

from .config import DetectorNetConfig, DetectorTrainConfig, train_config_from_dict
from .dataset import DetectorFrames
from .losses import detector_loss
from .network import CenterNetDetector, decode
from .metrics import EvalConfig, score_frames

CHECKPOINT_FORMAT = "edgemesh-detector/1"
CKPT_FILE, STATE_FILE = "ckpt.pt", "state.pt"
MIN_LR_RATIO = 0.02  # cosine decay floor as a fraction of the peak learning rate
VAL_THRESHOLD = 0.3  # score threshold of the recall printed during training


def checkpoint_dict(model: CenterNetDetector, cfg: DetectorTrainConfig, metrics: list[dict], command: str,
                    elapsed_s: float, data_meta: dict, batchnorm_folded: bool = False) -> dict[str, Any]:
    state = {k: v.detach().cpu().contiguous().clone() for k, v in model.state_dict().items()}  # NCHW whatever the training layout
    return {"format": CHECKPOINT_FORMAT, "state_dict": state,
            "model_config": model.cfg.to_dict(), "input_spec": data_meta["spec"],
            "normalisation": DEFAULT_NORMALISATION.to_dict(), "seed": int(cfg.seed), "command": command,
            "train_config": cfg.to_dict(), "metrics": metrics, "elapsed_s": float(elapsed_s),
            "data": {"dir": cfg.data_dir, "counts": data_meta["counts"], "seed": data_meta["seed"],
                     **({"extra": data_meta["extra"]} if "extra" in data_meta else {})},
            "batchnorm_folded": bool(batchnorm_folded), "init_checkpoint": cfg.init_checkpoint}


def load_detector(path: str | Path) -> tuple[CenterNetDetector, dict[str, Any]]:
    """Rebuild the model (eval mode) from ``ckpt.pt``; returns (model, checkpoint dict)."""
    ckpt = load_typed(path, CHECKPOINT_FORMAT, "train one with `edgemesh detector train`")
    model = CenterNetDetector(DetectorNetConfig.from_dict(ckpt["model_config"]))
    model.load_state_dict(ckpt["state_dict"])
    return model.eval(), ckpt


LIDAR_STEM_WEIGHT = "stems.lidar.s2.0.weight"  # the first conv of the LiDAR stem (input channels on dim 1)


def init_weights(model: CenterNetDetector, path: str | Path, freeze_batchnorm: bool = False) -> bool:
    """Load a detector checkpoint's weights into ``model``; its network config must equal the model's, or
    differ only by fewer ``refine_blocks`` (the added blocks start as the identity) or by the LiDAR height
    channel the model adds (its stem weights start at zero): the grown network starts with the checkpoint's
    outputs. One whose batch norms are folded into the convs trains only with ``freeze_batchnorm``. Returns
    whether they are folded (a checkpoint trained from it inherits that)."""
    ckpt = load_typed(path, CHECKPOINT_FORMAT, "train one with `edgemesh detector train`")
    source = DetectorNetConfig.from_dict(ckpt["model_config"])
    more_blocks = source.refine_blocks < model.cfg.refine_blocks
    adds_height = model.cfg.lidar_height and not source.lidar_height
    same_but_grown = dataclasses.replace(source, refine_blocks=model.cfg.refine_blocks,
                                         lidar_height=model.cfg.lidar_height) == model.cfg
    if not (same_but_grown and source.refine_blocks <= model.cfg.refine_blocks
            and source.lidar_height <= model.cfg.lidar_height):  # only blocks or the height channel may be added
        raise ValueError(f"init_checkpoint {path}: expected network config {model.cfg.to_dict()} (or the same with "
                         f"fewer refine_blocks or without lidar_height), got {ckpt['model_config']}")
    if ckpt.get("batchnorm_folded", False) and not freeze_batchnorm:
        raise ValueError(f"init_checkpoint {path}: its batch norms are folded into the convs (recovered from "
                         "exported graphs); expected freeze_batchnorm: true in the training config, got false")
    state = dict(ckpt["state_dict"])
    if adds_height:  # the height channel's input weights start at zero: the same outputs as the checkpoint's
        w = state[LIDAR_STEM_WEIGHT]
        state[LIDAR_STEM_WEIGHT] = torch.cat([w, torch.zeros_like(w[:, :1])], dim=1)
    missing, unexpected = model.load_state_dict(state, strict=not more_blocks)
    new_blocks = tuple(f"refine.{i}." for i in range(source.refine_blocks, model.cfg.refine_blocks))
    if unexpected or any(not k.startswith(new_blocks) for k in missing):  # only the added blocks start afresh
        raise ValueError(f"init_checkpoint {path}: weights do not fit the network: missing "
                         f"{[k for k in missing if not k.startswith(new_blocks)]}, unexpected {unexpected}")
    return bool(ckpt.get("batchnorm_folded", False))


def train_mode(model: CenterNetDetector, freeze_batchnorm: bool) -> None:
    """``model.train()``, with its batch norms left in eval mode when ``freeze_batchnorm``."""
    model.train()
    if freeze_batchnorm:
        for m in model.modules():
            if isinstance(m, torch.nn.BatchNorm2d):
                m.eval()


@torch.no_grad()
def predict_frames(model: CenterNetDetector, data: DetectorFrames, presence: tuple[bool, bool, bool],
                   batch: int = 32) -> list[tuple[np.ndarray, np.ndarray]]:
    """Decoded peaks per frame (boxes (K,4) grid px, scores (K,)) with the modalities in ``presence``."""
    model.eval()
    out = []
    loader = DataLoader(data, batch_size=batch, shuffle=False)
    for b in loader:
        p = torch.tensor(presence, dtype=torch.float32).expand(len(b["rgb"]), 3)
        raw = model({"rgb": b["rgb"], "lidar": b["lidar"], "ir": b["ir"]}, p)
        boxes, scores = decode(raw["heatmap"], raw["size"], raw["offset"], model.cfg.output_stride, model.cfg.top_k)
        out += [(bx.numpy(), sc.numpy()) for bx, sc in zip(boxes, scores)]
    return out


def validate(model: CenterNetDetector, data: DetectorFrames) -> dict[str, float]:
    """AP50 / recall on ``data`` with all modalities and with RGB alone."""
    frames = np.arange(len(data))
    res = {}
    for name, presence in (("all", (True, True, True)), ("rgb", (True, False, False))):
        s = score_frames(predict_frames(model, data, presence), data.arrays, frames, EvalConfig(), VAL_THRESHOLD)
        res[f"val_ap50_{name}"], res[f"val_recall_{name}"] = s["ap50"], s["recall"]
    return res


def train_detector(cfg: DetectorTrainConfig, out_dir: str | Path, resume: bool = False, command: str = "",
                   stop_after: int | None = None) -> Path:
    """Train; returns the path of ``ckpt.pt``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(cfg.threads)
    stride = cfg.model.output_stride
    height = cfg.model.lidar_height
    train = DetectorFrames(cfg.data_dir, "train", stride, True, cfg.seed, cfg.flip_prob, cfg.rgb_gain_range,
                           lidar_height=height, extra_dirs=cfg.extra_data_dirs)
    val = DetectorFrames(cfg.data_dir, "val", stride, False, lidar_height=height) \
        if (Path(cfg.data_dir) / "val").is_dir() else None
    meta = {"spec": train.spec.to_dict(), **_data_facts(train.metas)}
    model = CenterNetDetector(cfg.model)
    folded = False
    if cfg.init_checkpoint is not None:
        folded = init_weights(model, cfg.init_checkpoint, cfg.freeze_batchnorm)
    layout = torch.channels_last if cfg.channels_last else torch.contiguous_format
    model = model.to(memory_format=layout)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    start_epoch, metrics, elapsed = 0, [], 0.0
    if resume and (out / STATE_FILE).is_file():
        state = torch.load(out / STATE_FILE, map_location="cpu", weights_only=True)
        if train_config_from_dict(state["config"]) != cfg:
            raise ValueError(f"--resume: {out / STATE_FILE} was written with another config; expected the same or a fresh --out")
        model.load_state_dict(state["model"])
        opt.load_state_dict(state["opt"])
        start_epoch, metrics, elapsed = state["epoch"] + 1, state["metrics"], state["elapsed_s"]
    steps_per_epoch = len(train) // cfg.batch_size
    total_steps = steps_per_epoch * cfg.epochs
    end_epoch = cfg.epochs if stop_after is None else min(cfg.epochs, start_epoch + stop_after)
    for epoch in range(start_epoch, end_epoch):
        t0 = time.perf_counter()
        train.set_epoch(epoch)
        order = torch.Generator().manual_seed(cfg.seed * 1_000_003 + epoch)
        loader = DataLoader(train, batch_size=cfg.batch_size, shuffle=True, generator=order, drop_last=True)
        drop = torch.Generator().manual_seed(cfg.seed * 7919 + epoch)
        train_mode(model, cfg.freeze_batchnorm)
        sums: dict[str, float] = {}
        out_of_time = False
        bar = tqdm(loader, desc=f"detector epoch {epoch + 1}/{cfg.epochs}", leave=False)
        for i, batch in enumerate(bar):
            lr = learning_rate(epoch * steps_per_epoch + i, total_steps, cfg.lr, cfg.warmup_steps, MIN_LR_RATIO)
            for group in opt.param_groups:
                group["lr"] = lr
            presence = modality_dropout(batch["available"], cfg.modality_dropout_p, drop)
            raw = model({m: batch[m].contiguous(memory_format=layout) for m in ("rgb", "lidar", "ir")}, presence)
            terms = detector_loss(raw, batch, cfg.size_loss_weight, cfg.offset_loss_weight, cfg.giou_loss_weight)
            if not torch.isfinite(terms["total"]):
                raise FloatingPointError(f"epoch {epoch + 1} step {i}: loss {terms['total'].item()}")
            opt.zero_grad(set_to_none=True)
            terms["total"].backward()
            opt.step()
            for k, v in terms.items():
                sums[k] = sums.get(k, 0.0) + float(v.detach())
            bar.set_postfix(loss=f"{sums['total'] / (i + 1):.3f}")
            if cfg.max_minutes is not None and elapsed + time.perf_counter() - t0 > 60 * cfg.max_minutes:
                out_of_time = True
                break
        n = max(1, i + 1)
        row = {"epoch": epoch + 1, "steps": n, "lr": lr, **{f"train_{k}": v / n for k, v in sums.items()}}
        elapsed += time.perf_counter() - t0
        if val is not None and ((epoch + 1) % cfg.eval_every == 0 or epoch + 1 == cfg.epochs or out_of_time):
            row |= validate(model, val)
        row["elapsed_s"] = round(elapsed, 1)
        metrics.append(row)
        tqdm.write(" ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items()))
        save_atomic(out / CKPT_FILE, checkpoint_dict(model, cfg, metrics, command, elapsed, meta, folded))
        save_atomic(out / STATE_FILE, {"model": model.state_dict(), "opt": opt.state_dict(), "epoch": epoch,
                                 "metrics": metrics, "elapsed_s": elapsed, "config": cfg.to_dict()})
        if out_of_time:
            tqdm.write(f"stopped after {elapsed / 60:.1f} min (max_minutes {cfg.max_minutes})")
            break
    return out / CKPT_FILE


def _data_facts(metas: dict[str, dict]) -> dict:
    """Frame counts and seed of the first folder (``data_dir``) and, under ``extra``, of each other one, by path."""
    facts = [{"counts": m["counts"], "seed": m["seed"]} for m in metas.values()]
    extra = dict(zip(list(metas)[1:], facts[1:]))
    return facts[0] | ({"extra": extra} if extra else {})
