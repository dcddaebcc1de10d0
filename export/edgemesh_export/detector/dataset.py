"""Frames of a detector data folder as torch samples: normalised grids plus CenterNet targets.

A split is read whole into memory (uint8 / float16 as stored; about 0.45 MB a frame), or memory-mapped from
plain .npy copies of its shards (``mapped_split``, for frames past the memory). Training
samples are flipped and RGB-gain-jittered with a generator seeded by (seed, epoch, index), so a
resumed run sees what a straight one would. Normalisation is the runtime's own
(``edgemesh.detect.learned_input.network_inputs``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
import yaml
from tqdm import tqdm

from edgemesh.detect.learned_input import DetectorInputSpec, network_inputs

from .targets import TargetConfig, frame_targets, positives

FRAME_KEYS = ("rgb", "ir", "lidar_depth_m", "available", "night", "gt_valid", "gt_box", "gt_visible", "gt_in_image",
              "gt_posture", "gt_occlusion", "gt_distance_m", "gt_lidar_points")


def read_meta(data_dir: str | Path) -> dict:
    path = Path(data_dir) / "meta.yaml"
    if not path.is_file():
        raise FileNotFoundError(f"detector data: expected {path} (make it with `edgemesh detector data --out DIR`)")
    return yaml.safe_load(path.read_text())


def load_split(data_dir: str | Path, split: str, keys: tuple[str, ...] | None = None) -> dict[str, np.ndarray]:
    """Every shard of ``split`` concatenated: arrays (N, ...) by key (all keys when ``keys`` is None)."""
    return load_splits((data_dir,), split, keys)


def split_shards(data_dirs: tuple[str | Path, ...], split: str) -> list[Path]:
    """The shards of ``split`` in every folder in turn, in order; a folder without any is refused."""
    shards = []
    for d in data_dirs:
        found = sorted((Path(d) / split).glob("shard_*.npz"))
        if not found:
            raise FileNotFoundError(f"detector data: no {split} shards in {Path(d) / split}")
        shards += found
    return shards


def shard_frames(shards: list[Path], keys: tuple[str, ...] | None) -> tuple[list[int], tuple[str, ...]]:
    """(frames in each shard, from its small ``available`` array, the keys to read: ``keys`` or the last shard's
    every array), each shard checked to hold those keys: sizes the arrays before the frames load."""
    counts: list[int] = []
    for shard in shards:
        with np.load(shard, allow_pickle=False) as z:
            counts.append(len(z["available"]))
            names = keys or tuple(z.files)
            missing = [k for k in names if k not in z.files]
            if missing:
                raise KeyError(f"{shard}: expected arrays {list(names)}, missing {missing}")
    return counts, names


def load_splits(data_dirs: tuple[str | Path, ...], split: str,
                keys: tuple[str, ...] | None = None) -> dict[str, np.ndarray]:
    """``split`` of every folder in turn: all their shards in one array per key, filled shard by shard into
    arrays sized from the shards' frame counts, so the frames are held once (a concatenation of per-shard
    parts would hold them twice at its peak)."""
    shards = split_shards(data_dirs, split)
    counts, names = shard_frames(shards, keys)
    out: dict[str, np.ndarray] = {}
    start = 0
    for shard, n in zip(shards, counts):
        with np.load(shard, allow_pickle=False) as z:
            for k in names:
                part = z[k]
                if len(part) != n:
                    raise ValueError(f"{shard}: {k} holds {len(part)} frames, 'available' {n}")
                if k not in out:
                    out[k] = np.empty((sum(counts), *part.shape[1:]), part.dtype)
                elif part.shape[1:] != out[k].shape[1:]:
                    raise ValueError(f"{shard}: {k} has frames of shape {part.shape[1:]}, the shards before "
                                     f"{out[k].shape[1:]}")
                out[k][start:start + n] = part
        start += n
    return out


UNPACKED_DIR = "unpacked"  # beside a split's shards: its arrays as plain .npy files, read memory-mapped
UNPACKED_FORMAT = "edgemesh-detector-unpacked/1"


def mapped_split(data_dir: str | Path, split: str, keys: tuple[str, ...]) -> dict[str, np.ndarray]:
    """``split``'s arrays by key, read-only and memory-mapped from ``SPLIT/unpacked/KEY.npy``: the operating
    system pages in only the rows a crop reads, so a folder bigger than the memory can be trained on. The
    files are written once, shard by shard (one shard in memory), and again whenever the shards they came
    from change (``unpacked/source.yaml`` lists their names, sizes and times)."""
    shards = split_shards((data_dir,), split)
    out_dir = Path(data_dir) / split / UNPACKED_DIR
    stamp = {"format": UNPACKED_FORMAT, "shards": [{"name": p.name, "bytes": p.stat().st_size,
                                                      "mtime_ns": p.stat().st_mtime_ns} for p in shards]}
    source = out_dir / "source.yaml"
    done = yaml.safe_load(source.read_text()) if source.is_file() else None
    have = set(done.get("keys", [])) if isinstance(done, dict) and done.get("shards") == stamp["shards"] else set()
    todo = [k for k in keys if k not in have or not (out_dir / f"{k}.npy").is_file()]
    if todo:
        _unpack(shards, out_dir, todo)
        source.write_text(yaml.safe_dump({**stamp, "keys": sorted(have | set(todo))}, sort_keys=False))
    return {k: np.load(out_dir / f"{k}.npy", mmap_mode="r", allow_pickle=False) for k in keys}


def _unpack(shards: list[Path], out_dir: Path, keys: list[str]) -> None:
    out_dir.mkdir(exist_ok=True)
    counts, _ = shard_frames(shards, tuple(keys))
    files: dict[str, np.ndarray] = {}
    start = 0
    for shard, n in tqdm(list(zip(shards, counts)), desc=f"unpacking {out_dir.parent}", unit="shard", leave=False):
        with np.load(shard, allow_pickle=False) as z:
            for k in keys:
                part = z[k]
                if k not in files:
                    files[k] = np.lib.format.open_memmap(out_dir / f"{k}.npy.part", "w+", part.dtype,
                                                         (sum(counts), *part.shape[1:]))
                files[k][start:start + n] = part
        start += n
    for k in list(files):
        files.pop(k).flush()
        (out_dir / f"{k}.npy.part").replace(out_dir / f"{k}.npy")


class DetectorFrames(torch.utils.data.Dataset):
    """``split`` of ``data_dir`` (then of each of ``extra_dirs``, whose input spec must be the same)."""

    def __init__(self, data_dir: str | Path, split: str, stride: int, augment: bool, seed: int = 0,
                 flip_prob: float = 0.5, rgb_gain_range: tuple[float, float] = (1.0, 1.0),
                 targets: TargetConfig = TargetConfig(), lidar_height: bool = False,
                 extra_dirs: tuple[str | Path, ...] = ()) -> None:
        dirs = (data_dir, *extra_dirs)
        metas = [read_meta(d) for d in dirs]
        self.spec = DetectorInputSpec.from_dict(metas[0]["spec"])
        for d, meta in zip(dirs, metas):
            if DetectorInputSpec.from_dict(meta["spec"]) != self.spec or meta["max_people"] != metas[0]["max_people"]:
                raise ValueError(f"{d}: expected frames with {data_dir}'s input spec {metas[0]['spec']} and "
                                 f"max_people {metas[0]['max_people']}, got {meta['spec']} and {meta['max_people']}")
            if lidar_height and not meta.get("lidar_height", False):
                raise ValueError(f"{d}: expected frames with lidar_height_m for a network with the LiDAR height "
                                 "channel (make them with `edgemesh detector data --lidar-height`), got frames without")
        self.metas = dict(zip((str(d) for d in dirs), metas))  # each folder's meta.yaml, data_dir's first
        self.lidar_height = lidar_height
        self.arrays = load_splits(dirs, split, FRAME_KEYS + (("lidar_height_m",) if lidar_height else ()))
        self.stride, self.augment, self.seed = stride, augment, seed
        self.flip_prob, self.rgb_gain_range, self.targets = flip_prob, rgb_gain_range, targets
        self.epoch = 0
        h, w = self.spec.input_hw
        self.out_hw = (h // stride, w // stride)

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    def __len__(self) -> int:
        return len(self.arrays["rgb"])

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        a = self.arrays
        rgb, ir, depth, box = a["rgb"][i], a["ir"][i], a["lidar_depth_m"][i].astype(np.float32), a["gt_box"][i].copy()
        height = a["lidar_height_m"][i].astype(np.float32) if self.lidar_height else None
        if self.augment:
            rng = np.random.default_rng([self.seed, self.epoch, i])
            if rng.random() < self.flip_prob:
                rgb, ir, depth = rgb[:, ::-1], ir[:, ::-1], depth[:, ::-1]
                height = None if height is None else height[:, ::-1]
                w = self.spec.input_hw[1]
                box[:, [0, 2]] = (w - 1) - box[:, [2, 0]]
            gain = rng.uniform(*self.rgb_gain_range)
            rgb = np.clip(rgb.astype(np.float32) * gain, 0, 255).astype(np.uint8)
        t = self.targets
        pos, ign = positives(a["gt_valid"][i], box, a["gt_visible"][i], a["gt_in_image"][i],
                             t.min_visible_fraction, t.min_in_image_fraction, t.min_box_side_px)
        x = network_inputs(np.ascontiguousarray(rgb), np.ascontiguousarray(depth), np.ascontiguousarray(ir), self.spec,
                           lidar_height_m=None if height is None else np.ascontiguousarray(height))
        sample = {k: torch.from_numpy(v[0]) for k, v in x.items()}
        sample |= {k: torch.from_numpy(v) for k, v in frame_targets(box, pos, ign, self.out_hw, self.stride, t).items()}
        sample["available"] = torch.from_numpy(a["available"][i].copy())
        sample["index"] = torch.tensor(i)
        return sample
