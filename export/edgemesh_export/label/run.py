"""The labelling loop shared by both datasets: resumable, with progress, overlays and a summary."""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from tqdm import tqdm

from edgemesh.errors import InputError
from edgemesh_export.label.annotations import plain
from edgemesh_export.label.config import LabelConfig
from edgemesh_export.label.store import FrameStore, pack


@dataclass
class FrameResult:
    """What labelling one frame gave: samples and records of kept people, drop reasons, overlay meshes."""

    samples: list[dict] = field(default_factory=list)
    records: list[dict] = field(default_factory=list)
    dropped: Counter = field(default_factory=Counter)
    overlay: Callable[[Path], Any] | None = None  # draws this frame's overlay PNG to the given path


def read_gray(path: Path) -> np.ndarray:
    image = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise InputError(f"{path}: expected a readable image, OpenCV could not decode it")
    return image


def is_night(rgb: np.ndarray, config: LabelConfig) -> bool:
    return float(cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).mean()) < config.night_max_mean_luma


def run_labelling(out: str | Path, frames: Iterable[tuple[str, str, Any]], label_frame: Callable[[Any], FrameResult],
                  dataset: str, config: LabelConfig, extra_meta: dict, summary_extra: dict | None = None,
                  total: int | None = None) -> dict:
    """frames: (key, split unit, frame) in order; ``label_frame`` labels one. ``extra_meta`` goes to
    meta.yaml, ``summary_extra`` (read after the loop) to summary.json. Returns the summary."""
    store = FrameStore(out)
    done = store.done()
    overlays = sorted((store.out / "overlays").glob("*.png")) if (store.out / "overlays").exists() else []
    drawn, new = len(overlays), 0
    skipped = 0
    with tqdm(total=total, desc=f"label {dataset}", disable=not config.progress, unit="frame") as bar:
        for key, unit, frame in frames:
            bar.update(1)
            if key in done:
                skipped += 1
                continue
            if config.limit_frames is not None and new >= config.limit_frames:
                break
            result = label_frame(frame)
            if result.overlay is not None and result.records and drawn < config.overlays:
                result.overlay(store.out / "overlays" / f"{key}.png")
                drawn += 1
            store.write(key, unit, result.samples, result.records, result.dropped)
            new += 1
            bar.set_postfix(kept=len(result.records), dropped=sum(result.dropped.values()))
    summary = pack(store, config.split, dataset, config.crop.crop_hw, extra_meta)
    summary.update(frames_new=new, frames_skipped_done=skipped, overlays=drawn, **(summary_extra or {}))
    (store.out / "summary.json").write_text(json.dumps(plain(summary), indent=1))
    return summary


def format_summary(summary: dict) -> str:
    lines = [f"{summary['dataset']}: {summary['frames']} frames ({summary['frames_new']} new, "
             f"{summary['frames_skipped_done']} already done), people kept {summary['people_kept']}, "
             f"dropped {summary['people_dropped']}",
             "  splits: " + ", ".join(f"{k} {v}" for k, v in summary["counts"].items())]
    lines += [f"  dropped: {reason}: {n}" for reason, n in summary["dropped_by_reason"].items()]
    return "\n".join(lines)
