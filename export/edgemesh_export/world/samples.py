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
import zipfile
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import yaml
from threadpoolctl import threadpool_limits
from tqdm import tqdm

from edgemesh.vision.normalise import DEFAULT_NORMALISATION
from edgemesh_export.world import groundtruth
from edgemesh_export.world.lidar_scan import scan_lidar
from edgemesh_export.world.posture import POSTURES
from edgemesh_export.world.jobs import job_seed, split_counts, worker_state
from edgemesh_export.world.render_mesh import render_topology
from edgemesh_export.world.rig import calibration_dict, default_rig
from edgemesh_export.world.sample_crops import CropConfig, person_sample
from edgemesh_export.world.scene_sampler import SceneConfig, sample_rig_pose, sample_scene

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
    compress_level: int = 1  # zlib level of the npz members (0 stores): level 1 is 4x faster than numpy's 6
    render_faces: int | None = 3000  # people rendered with a decimated mesh (about 1.3 mm off): 4x faster scene builds
    crop: CropConfig = field(default_factory=CropConfig)
    scene: SceneConfig = field(default_factory=SceneConfig)
    progress: bool = True

    def split_counts(self) -> dict[str, int]:
        return split_counts(self.count, self.val_fraction, self.test_fraction)


_WORKER: dict = {}


def _init_worker(config: SamplesConfig) -> None:
    _WORKER.update(worker_state(config))


def _init_pool_worker(config: SamplesConfig) -> None:
    # The world's matrices are small ((N, 3) x (3, 3), 24 joints): multithreaded BLAS only
    # fights the other worker for the two cores (measured 10x slower under load).
    threadpool_limits(limits=1)
    _init_worker(config)


def scene_seed(split: str, index: int, seed: int) -> np.random.SeedSequence:
    return job_seed(split, index, seed, TEST_SPLIT_SEED)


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


def save_npz(path: Path, arrays: dict[str, np.ndarray], compress_level: int) -> None:
    """An ``np.load``-compatible npz with a chosen zlib level (numpy's savez_compressed fixes 6)."""
    method = zipfile.ZIP_DEFLATED if compress_level > 0 else zipfile.ZIP_STORED
    with zipfile.ZipFile(path, "w", compression=method, compresslevel=compress_level or None) as archive:
        for key, value in arrays.items():
            with archive.open(f"{key}.npy", "w", force_zip64=True) as member:
                np.lib.format.write_array(member, np.ascontiguousarray(value), allow_pickle=False)


def _stack(samples: list[dict]) -> dict[str, np.ndarray]:
    return {key: np.stack([s[key] for s in samples]) for key in ARRAY_KEYS}


def _split_stream(pool, split: str, config: SamplesConfig) -> Iterator[dict]:
    jobs = ((split, i) for i in range(10**9))
    mapper = pool.imap(scene_samples, jobs, chunksize=4) if pool is not None else map(scene_samples, jobs)
    for samples in mapper:
        yield from samples


def _write_split(out: Path, split: str, count: int, config: SamplesConfig) -> float:
    """Write one split's shards; returns the seconds it took."""
    (out / split).mkdir(parents=True, exist_ok=True)
    for old in (out / split).glob("shard_*.npz"):
        old.unlink()
    start = time.perf_counter()
    pool = mp.get_context("fork").Pool(config.workers, _init_pool_worker, (config,)) if config.workers > 1 else None
    if pool is None:
        _init_worker(config)
    try:
        buffer, shard, written = [], 0, 0
        with tqdm(total=count, desc=f"samples {split}", disable=not config.progress) as bar:
            for sample in _split_stream(pool, split, config):
                if written >= count:
                    break
                buffer.append(sample)
                bar.update(1)
                if len(buffer) == config.shard_size or written + len(buffer) == count:
                    save_npz(out / split / f"shard_{shard:04d}.npz", _stack(buffer), config.compress_level)
                    written += len(buffer)
                    shard, buffer = shard + 1, []
    finally:
        if pool is not None:
            pool.terminate()
            pool.join()
    return round(time.perf_counter() - start, 2)


def write_samples(out_dir: str | Path, config: SamplesConfig = SamplesConfig()) -> dict:
    """Write all splits; returns the meta dict (also written to ``meta.yaml``)."""
    out = Path(out_dir)
    counts = config.split_counts()
    start_all = time.perf_counter()
    with threadpool_limits(limits=1):  # in-process generation (workers=1) gets one BLAS thread too
        timings = {split: _write_split(out, split, count, config) for split, count in counts.items() if count > 0}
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
        "render_mesh": _render_mesh_note(config),
        "lidar_scan": f"RGB field of view +-{LIDAR_SECTOR_MARGIN_DEG} degrees (counts are returns in that sector)",
        "generation_seconds": {**timings, "total": round(time.perf_counter() - start_all, 2)},
        "workers": config.workers,
    }
    (out / "meta.yaml").write_text(yaml.safe_dump(_plain(meta), sort_keys=False))
    return meta


def _render_mesh_note(config: SamplesConfig) -> dict:
    if config.render_faces is None:
        return {"faces": "full body model"}
    from edgemesh.body import load_body_model

    topology = render_topology(load_body_model(), config.render_faces)
    return {"faces": int(len(topology.faces)), "surface_error_mm": topology.surface_error_mm}


def _plain(value):
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value
