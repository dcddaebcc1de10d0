"""Held-out crops for INT8: calibration rows and disjoint accuracy rows per subset.

Two sources (``--calibration``): a samples folder written by ``edgemesh world samples``
(docs/ARCHITECTURE.md, "Training samples"), split ``test`` by default, normalised with the
checkpoint's constants (this module); or an edgemesh recording (docs/recording_format.md),
cut into person crops by the runtime's own stages (``recording_heldout.py``). A row serves a
subset only when all of the subset's modalities are available for it. Accuracy rows never
overlap the calibration rows; for a recording they come from later frames than any
calibration row (consecutive frames of one person are near copies).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from edgemesh.modality import MODALITIES, Modality, subset_name
from edgemesh.runtime.sources import is_recording
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.train.dataset import ShardDataset

from .errors import ExportError
from .options import ExportLimits, ExportOptions

CROP_KEYS = tuple(m.value for m in MODALITIES)
SAMPLES, RECORDING = "samples", "recording"  # kinds of calibration source


@dataclass(frozen=True)
class SubsetRows:
    """Row indices into HeldOut arrays: calibration first, then disjoint accuracy rows."""

    calibration: np.ndarray  # (n_cal,) int
    accuracy: np.ndarray  # (n_acc,) int


@dataclass(frozen=True)
class HeldOut:
    folder: Path
    split: str | None  # samples: the split read; recording: None
    crops: dict[str, np.ndarray]  # rgb (N, 3, H, W), lidar (N, 2, H, W), ir (N, 1, H, W) float32
    available: np.ndarray  # (N, 3) bool, canonical order
    joints_cam: np.ndarray | None  # (N, 24, 3) float32 ground truth; None: INT8 is scored against FP32
    rows: dict[tuple[Modality, ...], SubsetRows]
    kind: str = SAMPLES
    boxes: str | None = None  # recording: where the person boxes came from
    frames: np.ndarray | None = None  # (N,) recording frame of each row

    def describe(self) -> dict:
        out = {"kind": self.kind, "folder": str(self.folder), "split": self.split,
               "accuracy_reference": "ground_truth" if self.joints_cam is not None else "fp32_predictions"}
        if self.kind == RECORDING:
            out["boxes"] = self.boxes
            out["frames_with_crops"] = int(len(np.unique(self.frames))) if self.frames is not None else 0
        out["per_subset"] = {subset_name(s): self._rows_facts(r) for s, r in self.rows.items()}
        return out

    def _rows_facts(self, r: SubsetRows) -> dict:
        facts = {"calibration": int(len(r.calibration)), "accuracy": int(len(r.accuracy))}
        if self.frames is not None and len(r.calibration) and len(r.accuracy):
            facts["calibration_frames"] = [int(self.frames[r.calibration].min()), int(self.frames[r.calibration].max())]
            facts["accuracy_frames"] = [int(self.frames[r.accuracy].min()), int(self.frames[r.accuracy].max())]
        return facts


@dataclass(frozen=True)
class CalibrationSource:
    """What ``--calibration`` names: a samples folder or a recording, and how many rows calibrate."""

    kind: str
    folder: Path
    count: int


def resolve_calibration(opts: ExportOptions, ckpt: dict) -> CalibrationSource:
    """``--calibration N`` (the checkpoint's data_dir), ``DIR`` (samples) or ``RECORDING``."""
    spec = str(opts.calibration)
    if spec.isdigit():
        data_dir = (ckpt.get("train_config") or {}).get("data_dir")
        if not data_dir:
            raise ExportError(f"--calibration {spec}: the checkpoint records no training data_dir to draw "
                              "held-out samples from; pass --calibration SAMPLES_DIR|RECORDING")
        folder, count = Path(data_dir), int(spec)
    else:
        folder = Path(spec)
        count = opts.calibration_count or opts.limits.default_calibration_samples
    if count < opts.limits.min_calibration_samples:
        raise ExportError(f"--calibration: expected at least {opts.limits.min_calibration_samples} calibration "
                          f"samples (ExportLimits.min_calibration_samples), got {count}")
    if not spec.isdigit() and folder.is_dir() and is_recording(folder):
        return CalibrationSource(RECORDING, folder, count)
    if not (folder / opts.calibration_split).is_dir():
        raise ExportError(f"--calibration {spec}: expected a samples folder with {folder / opts.calibration_split}/"
                          "shard_NNNN.npz (written by `edgemesh world samples`) or a recording with "
                          "timestamps.jsonl (docs/recording_format.md), found neither")
    return CalibrationSource(SAMPLES, folder, count)


def covers(available: np.ndarray, subset: tuple[Modality, ...]) -> np.ndarray:
    """(N,) bool: rows of ``available`` (N, 3) with every modality of ``subset``."""
    cols = [MODALITIES.index(m) for m in subset]
    return available[:, cols].all(axis=1)


def split_rows(available: np.ndarray, subsets: tuple[tuple[Modality, ...], ...], count: int, limits: ExportLimits,
               where: str, frames: np.ndarray | None = None) -> dict[tuple[Modality, ...], SubsetRows]:
    """Per subset: its first ``count`` rows calibrate, later ones (later frames, with ``frames``) score.

    Raises ExportError naming the subset, the counts wanted and found.
    """
    rows = {}
    for s in subsets:
        idx = np.flatnonzero(covers(available, s))
        cal, rest = idx[:count], idx[count:]
        if frames is not None and len(cal):
            rest = rest[frames[rest] > frames[cal[-1]]]
        acc = rest[:limits.max_accuracy_samples]
        if len(cal) < count or len(acc) < limits.min_accuracy_samples:
            later = " from later frames" if frames is not None else ""
            raise ExportError(
                f"--calibration: too few held-out samples for subset {subset_name(s)} in {where}: expected at "
                f"least {count} to calibrate + {limits.min_accuracy_samples} to score{later} "
                f"(ExportLimits.min_accuracy_samples) with {subset_name(s)} available, found {len(idx)} "
                f"({len(cal)} to calibrate + {len(acc)} to score)")
        rows[s] = SubsetRows(calibration=cal, accuracy=acc)
    return rows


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
        serves = [s for s in subsets if have[s] < need and covers(avail_all[i:i + 1], s)[0]]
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
    rows = split_rows(available, subsets, count, limits, f"{folder}/{split}")
    return HeldOut(folder=folder, split=split, crops=crops, available=available, joints_cam=joints, rows=rows)
