"""``edgemesh detector data``: full frames of random world scenes as npz shards.

Layout: ``DIR/{train,val,test}/shard_NNNN.npz`` (np.load(allow_pickle=False)) plus
``DIR/meta.yaml``. Arrays per shard, N frames, grid h x w, P = max people:
``rgb`` uint8 (N,h,w,3), ``ir`` uint8 (N,h,w) (warped onto the grid), ``lidar_depth_m`` float16
(N,h,w) (0 = no return), ``available`` bool (N,3), ``night`` bool (N,), ``people`` int8 (N,);
per person (N,P,...): ``gt_valid``, ``gt_box`` (grid px), ``gt_ir_box`` (IR px), ``gt_ir_in_view``,
``gt_visible``, ``gt_ir_visible``, ``gt_occlusion``, ``gt_posture`` (index into meta's
``posture_names``), ``gt_distance_m``, ``gt_lidar_points``, ``gt_in_image``; on the splits in
``baseline_splits`` also the runtime's cheap detectors (``lidar_cluster_box``/``_score``,
``ir_warm_box``/``_score`` in grid px, ``ir_warm_irpx_box``/``_score`` in IR px, and where the OpenCV
has HOG ``hog_box``/``_score`` in grid px; score -1 = none).

Frame ``i`` of a split draws everything from ``SeedSequence(entropy, spawn_key=(split_code, i))``
with the test split on its own fixed entropy, so the held-out frames are the same whatever the
training seed, and output does not depend on the worker count.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import cv2
import numpy as np
import yaml
from tqdm import tqdm

from edgemesh.detect.learned_input import DetectorInputSpec
from edgemesh_export.world.posture import POSTURES
from edgemesh_export.world.jobs import job_seed, split_counts, worker_state
from edgemesh_export.world.rig import calibration_dict, default_rig
from edgemesh_export.world.scene_sampler import SceneConfig, sample_rig_pose, sample_scene

from .frames import render_detector_frame

TEST_SPLIT_SEED = 9_100_017  # the held-out frames' fixed entropy (split code 2: never a training stream)
POSTURE_GROUPS: dict[str, tuple[str, ...]] = {
    "standing": ("standing", "walking", "arms_raised"),
    "sitting": ("sitting", "kneeling"),
    "lying": ("lying_supine", "lying_prone", "lying_side"),
}


@dataclass(frozen=True)
class DetectorDataConfig:
    frames: int = 3000  # frames over all splits
    val_fraction: float = 0.03
    test_fraction: float = 0.1
    seed: int = 0
    shard_size: int = 250
    workers: int = 2
    beams: int = 128
    azimuth_steps: int = 1024
    render_faces: int | None = 3000  # people ray-cast with a decimated mesh (4x faster scene builds)
    full_res_splits: tuple[str, ...] = ("test",)  # RGB rendered at 640x480 and resized by the runtime code
    baseline_splits: tuple[str, ...] = ("test",)  # run the LiDAR-cluster and IR warm detectors here
    spec: DetectorInputSpec = field(default_factory=DetectorInputSpec)
    lidar_height: bool = False  # also store lidar_height_m (height above ground per return) for the height channel
    scene: SceneConfig = field(default_factory=SceneConfig)
    progress: bool = True

    def split_counts(self) -> dict[str, int]:
        return split_counts(self.frames, self.val_fraction, self.test_fraction)

    @property
    def max_people(self) -> int:
        return int(self.scene.people_range[1])


_WORKER: dict = {}


def _init_worker(config: DetectorDataConfig) -> None:
    _WORKER.update(worker_state(config))


def frame_seed(split: str, index: int, seed: int) -> np.random.SeedSequence:
    return job_seed(split, index, seed, TEST_SPLIT_SEED)


def make_frame(job: tuple[str, int]) -> dict[str, np.ndarray]:
    """Frame ``index`` of ``split`` (runs in a worker)."""
    split, index = job
    model, config = _WORKER["model"], _WORKER["config"]
    rng = np.random.default_rng(frame_seed(split, index, config.seed))
    rig = sample_rig_pose(rng, _WORKER["rig"], config.scene)
    scene = sample_scene(model, rng, rig, config.scene, topology=_WORKER["topology"])
    return render_detector_frame(model, scene, rig, rng, config.spec, config.max_people,
                                 split in config.full_res_splits, split in config.baseline_splits, config.lidar_height)


def _write_split(out: Path, split: str, count: int, config: DetectorDataConfig, pool) -> None:
    (out / split).mkdir(parents=True, exist_ok=True)
    for old in (out / split).glob("shard_*.npz"):
        old.unlink()
    jobs = [(split, i) for i in range(count)]
    frames = pool.imap(make_frame, jobs, chunksize=2) if pool is not None else map(make_frame, jobs)
    buffer, shard = [], 0
    for frame in tqdm(frames, total=count, desc=f"detector frames {split}", disable=not config.progress):
        buffer.append(frame)
        if len(buffer) == config.shard_size or (shard * config.shard_size + len(buffer)) == count:
            stacked = {k: np.stack([f[k] for f in buffer]) for k in buffer[0]}
            np.savez_compressed(out / split / f"shard_{shard:04d}.npz", **stacked)
            shard, buffer = shard + 1, []


def write_detector_data(out_dir: str | Path, config: DetectorDataConfig = DetectorDataConfig(), command: str = "") -> dict:
    """Render every split into ``out_dir``; returns the meta dict (also ``meta.yaml``)."""
    out = Path(out_dir)
    timings = {}
    start_all = time.perf_counter()
    pool = mp.get_context("fork").Pool(config.workers, _init_worker, (config,)) if config.workers > 1 else None
    if pool is None:
        _init_worker(config)
    try:
        for split, count in config.split_counts().items():
            start = time.perf_counter()
            if count:
                _write_split(out, split, count, config, pool)
            timings[split] = round(time.perf_counter() - start, 2)
    finally:
        if pool is not None:
            pool.terminate()
            pool.join()
    meta = {
        "format": "edgemesh-detector-frames",
        "version": 1,
        "counts": config.split_counts(),
        "seed": config.seed,
        "test_seed": TEST_SPLIT_SEED,
        "command": command,
        "spec": config.spec.to_dict(),
        "max_people": config.max_people,
        "posture_names": list(POSTURES),
        "posture_groups": {k: list(v) for k, v in POSTURE_GROUPS.items()},
        "full_res_splits": list(config.full_res_splits),
        "baseline_splits": list(config.baseline_splits),
        "lidar_height": config.lidar_height,
        "opencv": cv2.__version__,  # HOG, a baseline, exists only in OpenCV 4.x
        "scene": _plain(asdict(config.scene)),
        "rig": calibration_dict(default_rig(config.beams, config.azimuth_steps)),
        "rig_note": "arm height and pitch vary per frame (SceneConfig.arm_*)",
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
