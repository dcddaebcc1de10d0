"""Training samples: person-centred crops of random scenes, written as npz shards.

Layout (docs/ARCHITECTURE.md "Training samples"): ``DIR/{train,val,test}/shard_NNNN.npz``
plus ``DIR/meta.yaml``. Scene ``i`` of a split draws everything from
``SeedSequence(entropy=seed, spawn_key=(split_code, i))`` and scenes are consumed in index
order, so output is the same for any worker count. The test split always uses
``TEST_SPLIT_SEED``: whatever ``--seed`` training uses, the held-out scenes are the same and
come from a stream (split code 2) that train and val never draw from.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import yaml
from tqdm import tqdm

from edgemesh.vision.normalise import DEFAULT_NORMALISATION
from edgemesh_export.world import groundtruth
from edgemesh_export.world.lidar_scan import scan_lidar
from edgemesh_export.world.posture import POSTURES
from edgemesh_export.world.render_mesh import render_topology
from edgemesh_export.world.rig import calibration_dict, default_rig
from edgemesh_export.world.sample_crops import CropConfig, person_sample
from edgemesh_export.world.scene_sampler import SceneConfig, sample_rig_pose, sample_scene

SPLIT_CODES = {"train": 0, "val": 1, "test": 2}
LIDAR_SECTOR_MARGIN_DEG = 12.0  # the sample scan covers the RGB field of view plus this on each side
TEST_SPLIT_SEED = 7_000_003  # the held-out split's fixed seed (never a training stream: split code 2)
ARRAY_KEYS = (
    "rgb", "ir", "lidar_depth_m", "available", "pose_aa", "betas", "transl_cam", "joints_cam", "joints_2d_crop",
    "crop_K", "box_xyxy", "ir_crop_K", "ir_box_xyxy", "night", "posture", "occlusion", "visible_fraction",
    "lidar_point_count",
)


@dataclass(frozen=True)
class SamplesConfig:
    count: int = 20000  # samples over all splits
    val_fraction: float = 0.05
    test_fraction: float = 0.05
    seed: int = 0
    shard_size: int = 1000
    workers: int = 2
    beams: int = 128
    azimuth_steps: int = 1024
    compress: bool = True  # np.savez_compressed: about 3x smaller shards, a little slower
    render_faces: int | None = 3000  # people rendered with a decimated mesh (about 1.3 mm off): 4x faster scene builds
    crop: CropConfig = field(default_factory=CropConfig)
    scene: SceneConfig = field(default_factory=SceneConfig)
    progress: bool = True

    def split_counts(self) -> dict[str, int]:
        test = int(round(self.count * self.test_fraction))
        val = int(round(self.count * self.val_fraction))
        return {"train": self.count - val - test, "val": val, "test": test}


_WORKER: dict = {}


def _init_worker(config: SamplesConfig) -> None:
    from edgemesh.body import load_body_model

    _WORKER["model"] = load_body_model()
    _WORKER["rig"] = default_rig(config.beams, config.azimuth_steps)
    _WORKER["config"] = config
    _WORKER["topology"] = None if config.render_faces is None else render_topology(_WORKER["model"], config.render_faces)


def scene_seed(split: str, index: int, seed: int) -> np.random.SeedSequence:
    entropy = TEST_SPLIT_SEED if split == "test" else seed
    return np.random.SeedSequence(entropy=entropy, spawn_key=(SPLIT_CODES[split], index))


def scene_samples(job: tuple[str, int]) -> list[dict]:
    """All usable person samples of one scene (runs in a worker)."""
    split, index = job
    model, base_rig, config = _WORKER["model"], _WORKER["rig"], _WORKER["config"]
    rng = np.random.default_rng(scene_seed(split, index, config.seed))
    rig = sample_rig_pose(rng, base_rig, config.scene)
    scene = sample_scene(model, rng, rig, config.scene, topology=_WORKER["topology"])
    half_fov = np.degrees(np.arctan(rig.rgb.width / 2 / rig.rgb.K[0, 0]))
    scan = scan_lidar(scene, rig.lidar, rng, sector_deg=half_fov + LIDAR_SECTOR_MARGIN_DEG)
    out = []
    for i in range(len(scene.people)):
        sample = person_sample(model, scene, rig, scan, i, config.crop, rng)
        if sample is not None:
            sample["posture"] = np.int8(POSTURES.index(sample["posture"]))
            out.append(sample)
    return out


def _stack(samples: list[dict]) -> dict[str, np.ndarray]:
    return {key: np.stack([s[key] for s in samples]) for key in ARRAY_KEYS}


def _split_stream(pool, split: str, config: SamplesConfig) -> Iterator[dict]:
    jobs = ((split, i) for i in range(10**9))
    mapper = pool.imap(scene_samples, jobs, chunksize=4) if pool is not None else map(scene_samples, jobs)
    for samples in mapper:
        yield from samples


def write_samples(out_dir: str | Path, config: SamplesConfig = SamplesConfig()) -> dict:
    """Write all splits; returns the meta dict (also written to ``meta.yaml``)."""
    out = Path(out_dir)
    counts = config.split_counts()
    timings = {}
    start_all = time.perf_counter()
    for split, count in counts.items():
        (out / split).mkdir(parents=True, exist_ok=True)
        for old in (out / split).glob("shard_*.npz"):
            old.unlink()
        start = time.perf_counter()
        pool = mp.get_context("fork").Pool(config.workers, _init_worker, (config,)) if config.workers > 1 else None
        if pool is None:
            _init_worker(config)
        try:
            buffer, shard, written = [], 0, 0
            bar = tqdm(total=count, desc=f"samples {split}", disable=not config.progress)
            for sample in _split_stream(pool, split, config):
                if written + len(buffer) >= count:
                    break
                buffer.append(sample)
                bar.update(1)
                if len(buffer) == config.shard_size or written + len(buffer) == count:
                    save = np.savez_compressed if config.compress else np.savez
                    save(out / split / f"shard_{shard:04d}.npz", **_stack(buffer))
                    written += len(buffer)
                    shard, buffer = shard + 1, []
            bar.close()
        finally:
            if pool is not None:
                pool.terminate()
                pool.join()
        timings[split] = round(time.perf_counter() - start, 2)
    meta = {
        "format": "edgemesh-samples",
        "version": 1,
        "crop_hw": list(config.crop.crop_hw),
        "counts": counts,
        "seed": config.seed,
        "test_seed": TEST_SPLIT_SEED,
        "shard_size": config.shard_size,
        "posture_names": list(POSTURES),
        "occlusion_levels": {
            "0": f"visible_fraction >= {groundtruth.OCCLUSION_NONE_MIN_VISIBLE}",
            "1": f"visible_fraction >= {groundtruth.OCCLUSION_PARTIAL_MIN_VISIBLE}",
            "2": "heavier occlusion",
        },
        "normalisation": DEFAULT_NORMALISATION.to_dict(),
        "rgb_channel_order": "RGB",
        "crop": asdict(config.crop),
        "rig": calibration_dict(default_rig(config.beams, config.azimuth_steps)),
        "rig_note": "arm height and pitch vary per scene (SceneConfig.arm_*); crop_K and box_xyxy are per sample",
        "generation_seconds": {**timings, "total": round(time.perf_counter() - start_all, 2)},
        "workers": config.workers,
    }
    (out / "meta.yaml").write_text(yaml.safe_dump(_plain(meta), sort_keys=False))
    return meta


def _plain(value):
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value
