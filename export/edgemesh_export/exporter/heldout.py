"""Held-out synthetic crops for INT8: calibration rows and disjoint accuracy rows per subset.

Read from a samples folder written by ``edgemesh world samples`` (docs/ARCHITECTURE.md,
"Training samples"), split ``test`` by default, normalised with the checkpoint's constants.
A sample serves a subset only when all of the subset's sensors were available in its frame.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from edgemesh.modality import MODALITIES, Modality, subset_name
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.train.dataset import ShardDataset

from .errors import ExportError
from .options import ExportLimits, ExportOptions

CROP_KEYS = tuple(m.value for m in MODALITIES)


@dataclass(frozen=True)
class SubsetRows:
    """Row indices into HeldOut arrays: calibration first, then disjoint accuracy rows."""

    calibration: np.ndarray  # (n_cal,) int
    accuracy: np.ndarray  # (n_acc,) int


@dataclass(frozen=True)
class HeldOut:
    folder: Path
    split: str
    crops: dict[str, np.ndarray]  # rgb (N, 3, H, W), lidar (N, 2, H, W), ir (N, 1, H, W) float32
    available: np.ndarray  # (N, 3) bool, canonical order
    joints_cam: np.ndarray  # (N, 24, 3) float32 ground truth
    rows: dict[tuple[Modality, ...], SubsetRows]

    def describe(self) -> dict:
        return {"folder": str(self.folder), "split": self.split,
                "per_subset": {subset_name(s): {"calibration": int(len(r.calibration)),
                                                "accuracy": int(len(r.accuracy))} for s, r in self.rows.items()}}


def resolve_calibration(opts: ExportOptions, ckpt: dict) -> tuple[Path, int]:
    """``--calibration N`` (the checkpoint's data_dir) or ``--calibration DIR`` -> (folder, count)."""
    spec = str(opts.calibration)
    if spec.isdigit():
        data_dir = (ckpt.get("train_config") or {}).get("data_dir")
        if not data_dir:
            raise ExportError(f"--calibration {spec}: the checkpoint records no training data_dir to draw "
                              "held-out samples from; pass --calibration SAMPLES_DIR")
        folder, count = Path(data_dir), int(spec)
    else:
        folder = Path(spec)
        count = opts.calibration_count or opts.limits.default_calibration_samples
    if count < opts.limits.min_calibration_samples:
        raise ExportError(f"--calibration: expected at least {opts.limits.min_calibration_samples} calibration "
                          f"samples (ExportLimits.min_calibration_samples), got {count}")
    if not (folder / opts.calibration_split).is_dir():
        raise ExportError(f"--calibration {spec}: expected a samples folder with {folder / opts.calibration_split}/"
                          "shard_NNNN.npz (written by `edgemesh world samples`); recordings are not read yet")
    return folder, count


def _covers(available: np.ndarray, subset: tuple[Modality, ...]) -> np.ndarray:
    cols = [MODALITIES.index(m) for m in subset]
    return available[:, cols].all(axis=1)


def load_heldout(folder: Path, split: str, count: int, subsets: tuple[tuple[Modality, ...], ...],
                 norm: Normalisation, crop_hw: tuple[int, int], limits: ExportLimits) -> HeldOut:
    """Read enough held-out samples for every subset; raise ExportError naming a subset with too few."""
    try:
        dataset = ShardDataset(folder, split, norm)
    except (FileNotFoundError, ValueError) as exc:
        raise ExportError(f"--calibration: {exc}") from None
    need = count + limits.max_accuracy_samples
    avail_all = dataset.available.astype(bool)
    chosen: list[int] = []
    have = {s: 0 for s in subsets}
    for i in range(len(dataset)):
        serves = [s for s in subsets if have[s] < need and _covers(avail_all[i:i + 1], s)[0]]
        if serves:
            chosen.append(i)
            for s in serves:
                have[s] += 1
        if all(v >= need for v in have.values()):
            break
    items = [dataset[i] for i in tqdm(chosen, desc="held-out crops", leave=False)]
    if items and items[0]["rgb"].shape[1:] != tuple(crop_hw):
        raise ExportError(f"--calibration {folder}: crops are {items[0]['rgb'].shape[1:]}, the checkpoint's "
                          f"model takes {tuple(crop_hw)}")
    crops = {k: np.stack([it[k] for it in items]).astype(np.float32) if items else np.zeros((0,))
             for k in CROP_KEYS}
    available = np.stack([it["available"] for it in items]) if items else np.zeros((0, 3), bool)
    joints = np.stack([it["joints_cam"] for it in items]) if items else np.zeros((0, 24, 3), np.float32)
    rows = {}
    for s in subsets:
        idx = np.flatnonzero(_covers(available, s))
        if len(idx) < count + limits.min_accuracy_samples:
            raise ExportError(
                f"--calibration: too few held-out samples for subset {subset_name(s)} in {folder}/{split}: "
                f"expected at least {count} to calibrate + {limits.min_accuracy_samples} to score "
                f"(ExportLimits.min_accuracy_samples) with {subset_name(s)} available, found {len(idx)}")
        rows[s] = SubsetRows(calibration=idx[:count], accuracy=idx[count:need])
    return HeldOut(folder=folder, split=split, crops=crops, available=available, joints_cam=joints, rows=rows)
