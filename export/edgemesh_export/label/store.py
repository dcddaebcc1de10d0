"""Resumable labelling output: per-frame results under ``OUT/work/``, packed into training shards.

Each finished frame leaves ``work/frames/<key>.npz`` (its kept people's samples, if any) and
``work/frames/<key>.json`` (their annotation records and the drop reasons); its key is then
appended to ``work/done.txt``. A rerun skips the keys listed there. ``pack`` splits the done
frames (seeded, 75/25 train/test as the thesis, val carved out of train), writes
``{train,val,test}/shard_NNNN.npz`` in the world samples' format, ``annotations.jsonl``,
``meta.yaml`` and ``summary.json``; it is rerun after every labelling run.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from edgemesh.vision.normalise import DEFAULT_NORMALISATION
from edgemesh_export.label.annotations import AnnotationWriter, plain
from edgemesh_export.world.samples import ARRAY_KEYS, save_npz


@dataclass(frozen=True)
class SplitConfig:
    test_fraction: float = 0.25  # thesis: 75 % train, 25 % evaluation
    val_fraction: float = 0.05  # of all units, taken out of the thesis's 75 % (training needs a val split)
    seed: int = 0
    unit: str = "frame"  # "frame" or "sequence": what is kept together in one split (sequence avoids near-duplicates)
    shard_size: int = 1000
    compress_level: int = 1  # zlib level of the npz members, as the world samples


class FrameStore:
    def __init__(self, out: str | Path) -> None:
        self.out = Path(out)
        self.frames = self.out / "work" / "frames"
        self.frames.mkdir(parents=True, exist_ok=True)
        self.done_path = self.out / "work" / "done.txt"

    def done(self) -> set[str]:
        return set(self.done_path.read_text().split()) if self.done_path.exists() else set()

    def write(self, key: str, unit: str, samples: list[dict], records: list[dict], dropped: Counter) -> None:
        """One finished frame (atomic per file; the key is listed last)."""
        if samples:
            tmp = self.frames / f"{key}.tmp.npz"
            save_npz(tmp, {k: np.stack([s[k] for s in samples]) for k in ARRAY_KEYS}, 1)
            os.replace(tmp, self.frames / f"{key}.npz")
        tmp = self.frames / f"{key}.json.tmp"
        tmp.write_text(json.dumps(plain({"key": key, "unit": unit, "people": records, "dropped": dict(dropped)})))
        os.replace(tmp, self.frames / f"{key}.json")
        with open(self.done_path, "a") as f:
            f.write(key + "\n")

    def done_keys(self) -> list[str]:
        """Done keys in order, once each."""
        return list(dict.fromkeys(self.done_path.read_text().split())) if self.done_path.exists() else []


def assign_splits(units: list[str], config: SplitConfig) -> dict[str, str]:
    """unit -> split. Units are ordered by a seeded hash; the first test_fraction go to test, the next
    val_fraction to val (each at least one unit when there are 3 or more), the rest to train."""
    order = sorted(units, key=lambda u: hashlib.sha256(f"{config.seed}:{u}".encode()).hexdigest())
    n = len(order)
    n_test = int(round(config.test_fraction * n))
    n_val = int(round(config.val_fraction * n))
    if n >= 3:
        n_test, n_val = max(1, n_test), max(1, n_val)
    return {u: ("test" if i < n_test else "val" if i < n_test + n_val else "train") for i, u in enumerate(order)}


def pack(store: FrameStore, config: SplitConfig, dataset: str, crop_hw: tuple[int, int], extra_meta: dict) -> dict:
    """Write shards, annotations.jsonl, meta.yaml and summary.json from the done frames; returns the summary."""
    frames = [json.loads((store.frames / f"{k}.json").read_text()) for k in store.done_keys()]
    split_of = assign_splits(list(dict.fromkeys(f["unit"] for f in frames)), config)
    dropped, counts = Counter(), Counter()
    buffers: dict[str, list] = {s: [] for s in ("train", "val", "test")}
    for f in frames:
        dropped.update(f["dropped"])
        if f["people"]:
            buffers[split_of[f["unit"]]].append(f)
    for split in buffers:
        (store.out / split).mkdir(parents=True, exist_ok=True)
        for old in (store.out / split).glob("shard_*.npz"):
            old.unlink()
    with AnnotationWriter(store.out / "annotations.jsonl") as writer:
        for split, split_frames in buffers.items():
            counts[split] = _write_split(store, split, split_frames, config, writer)
    summary = {"dataset": dataset, "frames": len(frames), "people_kept": sum(counts.values()),
               "people_dropped": sum(dropped.values()), "dropped_by_reason": dict(sorted(dropped.items())),
               "counts": dict(counts), "split": {"unit": config.unit, "seed": config.seed,
                                                 "test_fraction": config.test_fraction, "val_fraction": config.val_fraction}}
    meta = {"format": "edgemesh-samples", "version": 1, "source": dataset, "crop_hw": list(crop_hw),
            "counts": dict(counts), "seed": config.seed, "shard_size": config.shard_size, "posture_names": [],
            "normalisation": DEFAULT_NORMALISATION.to_dict(), "rgb_channel_order": "RGB",
            "annotations": "annotations.jsonl (docs/label_format.md)", **extra_meta}
    (store.out / "meta.yaml").write_text(yaml.safe_dump(plain(meta), sort_keys=False))
    (store.out / "summary.json").write_text(json.dumps(plain(summary), indent=1))
    return summary


def _write_split(store: FrameStore, split: str, frames: list[dict], config: SplitConfig, writer: AnnotationWriter) -> int:
    buffer: dict[str, list] = {k: [] for k in ARRAY_KEYS}
    shard, rows, total = 0, 0, 0

    def flush() -> None:
        nonlocal shard, rows, buffer
        if rows:
            save_npz(store.out / split / f"shard_{shard:04d}.npz",
                     {k: np.concatenate(v) for k, v in buffer.items()}, config.compress_level)
            shard, rows, buffer = shard + 1, 0, {k: [] for k in ARRAY_KEYS}

    for f in frames:
        with np.load(store.frames / f"{f['key']}.npz", allow_pickle=False) as z:
            arrays = {k: z[k] for k in ARRAY_KEYS}
        for i, record in enumerate(f["people"]):
            if rows == config.shard_size:
                flush()
            for k in ARRAY_KEYS:
                buffer[k].append(arrays[k][i:i + 1])
            writer.write({**record, "split": split, "shard": f"{split}/shard_{shard:04d}.npz", "row": rows})
            rows, total = rows + 1, total + 1
    flush()
    return total
