"""Training samples from the world's npz shards (docs/ARCHITECTURE.md, "Training samples").

Samples are normalised here, on numpy arrays, with ``edgemesh.vision.normalise`` - the same
functions the runtime uses - so training and deployment share one source of the maths.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.errors import InputError
from edgemesh.vision.normalise import (DEFAULT_NORMALISATION, Normalisation, normalise_ir,
                                       normalise_lidar, normalise_rgb)

SPLITS = ("train", "val", "test")
# Shard arrays this loader needs, with their per-sample shapes (H, W filled in per shard).
REQUIRED_ARRAYS = ("rgb", "ir", "lidar_depth_m", "available", "pose_aa", "betas", "transl_cam",
                   "joints_cam", "joints_2d_crop", "crop_K", "night")
SHARDS_CACHED = 2  # shards kept decoded in memory: samples are read shard by shard (ShardOrderSampler)


def shard_paths(data_dir: str | Path, split: str) -> list[Path]:
    """Sorted ``DIR/split/shard_NNNN.npz``; raises naming the folder when there are none."""
    if split not in SPLITS:
        raise ValueError(f"split: expected one of {SPLITS}, got {split!r}")
    folder = Path(data_dir) / split
    paths = sorted(folder.glob("shard_*.npz"))
    if not paths:
        raise FileNotFoundError(f"no shards: expected {folder}/shard_NNNN.npz (write them with "
                                f"`edgemesh world samples --out {data_dir}`)")
    return paths


def read_meta(data_dir: str | Path) -> dict:
    """``DIR/meta.yaml`` as a dict ({} when absent)."""
    path = Path(data_dir) / "meta.yaml"
    if not path.exists():
        return {}
    with open(path) as f:
        return yaml.safe_load(f) or {}


def _load_shard(path: Path) -> dict[str, np.ndarray]:
    with np.load(path, allow_pickle=False) as z:
        missing = [k for k in REQUIRED_ARRAYS if k not in z.files]
        if missing:
            raise InputError(f"{path}: expected arrays {list(REQUIRED_ARRAYS)}, missing {missing}")
        arrays = {k: z[k] for k in z.files}
    n = len(arrays["rgb"])
    for k in REQUIRED_ARRAYS:
        if len(arrays[k]) != n:
            raise InputError(f"{path}: {k} has {len(arrays[k])} samples, rgb has {n}")
    return arrays


class ShardDataset:
    """Map-style dataset over the shards of one split.

    Item: dict of numpy arrays - ``rgb (3, H, W)``, ``lidar (2, H, W)``, ``ir (1, H, W)`` float32
    normalised, ``lidar_ref_m ()``, ``available (3,)`` bool, ``rotmat (24, 3, 3)``,
    ``betas (10,)``, ``joints_cam (24, 3)``, ``joints_2d (24, 2)``, ``transl_cam (3,)``,
    ``crop_K (3, 3)``, ``night ()`` bool, ``posture ()`` int64, ``index ()`` int64.
    """

    def __init__(self, data_dir: str | Path, split: str, norm: Normalisation = DEFAULT_NORMALISATION,
                 max_samples: int | None = None, allowed: np.ndarray | None = None) -> None:
        """``allowed`` (3,) bool: keep only samples with at least one of these modalities
        available (a model restricted to IR never sees a sample without IR)."""
        self.paths = shard_paths(data_dir, split)
        self.norm = norm
        self.meta = read_meta(data_dir)
        sizes, available = [], []
        for p in self.paths:
            with np.load(p, allow_pickle=False) as z:
                if "available" not in z.files:
                    raise InputError(f"{p}: expected an 'available' (N, 3) bool array")
                available.append(z["available"].astype(bool))
                sizes.append(len(available[-1]))
        allowed = np.ones(3, bool) if allowed is None else np.asarray(allowed, bool)
        rows = [(s, r) for s, n in enumerate(sizes) for r in range(n) if (available[s][r] & allowed).any()]
        if max_samples is not None:
            rows = rows[:max_samples]
        if not rows:
            raise InputError(f"{data_dir}/{split}: no sample has any of the modalities {allowed.tolist()} available")
        self.rows = np.asarray(rows, dtype=np.int64)  # (N, 2) shard, row
        self.available = np.concatenate(available)[[sum(sizes[:s]) + r for s, r in rows]]
        self._cache: dict[int, dict[str, np.ndarray]] = {}

    def __len__(self) -> int:
        return len(self.rows)

    def shard_of(self, index: int) -> int:
        return int(self.rows[index, 0])

    def _shard(self, s: int) -> dict[str, np.ndarray]:
        if s not in self._cache:
            if len(self._cache) >= SHARDS_CACHED:
                self._cache.pop(next(iter(self._cache)))
            self._cache[s] = _load_shard(self.paths[s])
        return self._cache[s]

    def lidar_depth_m(self, index: int) -> np.ndarray:
        """Sample ``index``'s sparse LiDAR depth crop (H, W) in metres (0: no return), unnormalised."""
        s, r = (int(v) for v in self.rows[index])
        return self._shard(s)["lidar_depth_m"][r]

    def __getitem__(self, index: int) -> dict[str, np.ndarray]:
        s, r = (int(v) for v in self.rows[index])
        a = self._shard(s)
        lidar, ref_m = normalise_lidar(a["lidar_depth_m"][r].astype(np.float32), self.norm)
        posture = a["posture"][r] if "posture" in a else -1
        return {
            "rgb": normalise_rgb(a["rgb"][r], self.norm)[0],
            "lidar": lidar[0],
            "ir": normalise_ir(a["ir"][r], self.norm)[0],
            "lidar_ref_m": ref_m[0],
            "available": a["available"][r].astype(bool),
            "rotmat": axis_angle_to_matrix(a["pose_aa"][r].astype(np.float32)),
            "betas": a["betas"][r].astype(np.float32),
            "joints_cam": a["joints_cam"][r].astype(np.float32),
            "joints_2d": a["joints_2d_crop"][r].astype(np.float32),
            "transl_cam": a["transl_cam"][r].astype(np.float32),
            "crop_K": a["crop_K"][r].astype(np.float32),
            "night": np.bool_(a["night"][r]),
            "posture": np.int64(posture),
            "index": np.int64(index),
        }
