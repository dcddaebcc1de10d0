"""Tiny real artifacts for the model tests: a procedural body model file and world-format shards.

Shards follow docs/ARCHITECTURE.md "Training samples" exactly; images are random but the
targets are consistent (joints from LBS of the pose, 2D joints projected with crop_K).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from edgemesh.body import BodyModel, lbs
from edgemesh.body.synthetic import synthetic_body_model

# A model small enough for CPU tests in seconds: 32x32 crops, 4 tokens per modality.
MICRO_MODEL = dict(size="tiny", crop_hw=[32, 32], patch=16, dim=32, depth=1, heads=2,
                   head_dim=32, head_depth=1, head_heads=2, head_dim_head=16, head_mlp_dim=64)
CROP_HW = (32, 32)
POSTURES = ("standing", "lying")


def write_body_model(path: Path, num_vertices: int = 700) -> BodyModel:
    """Save a procedural body model as an .npz with SMPL key names; returns it."""
    model = synthetic_body_model(num_vertices=num_vertices)
    np.savez(path, v_template=model.v_template, shapedirs=model.shapedirs, J_regressor=model.J_regressor,
             weights=model.weights, f=model.faces, parents=model.parents, name=np.array(model.name))
    return model


def make_samples(body: BodyModel, n: int, seed: int, crop_hw: tuple[int, int] = CROP_HW) -> dict[str, np.ndarray]:
    """n samples in the world's shard format."""
    rng = np.random.default_rng(seed)
    h, w = crop_hw
    pose = 0.3 * rng.standard_normal((n, 24, 3)).astype(np.float32)
    pose[:, 0] = np.array([np.pi, 0, 0], np.float32) + 0.2 * rng.standard_normal((n, 3)).astype(np.float32)
    betas = 0.5 * rng.standard_normal((n, 10)).astype(np.float32)
    transl = np.stack([rng.uniform(-0.2, 0.2, n), rng.uniform(-0.2, 0.2, n), rng.uniform(4, 6, n)], 1)
    transl = transl.astype(np.float32)
    joints = lbs(body, betas, pose, transl).joints.astype(np.float32)
    f = h * 5.0 / 2.0  # a 2 m tall body at 5 m spans the crop height
    K = np.array([[f, 0, w / 2], [0, f, h / 2], [0, 0, 1]], np.float32)
    uv = joints[..., :2] / joints[..., 2:] * f + np.array([w / 2, h / 2], np.float32)
    available = rng.random((n, 3)) < 0.7
    available[~available.any(1), 0] = True
    depth = rng.uniform(4, 6, (n, h, w)) * (rng.random((n, h, w)) < 0.3)
    return {
        "rgb": rng.integers(0, 256, (n, h, w, 3), dtype=np.uint8),
        "ir": rng.integers(0, 256, (n, h, w), dtype=np.uint8),
        "lidar_depth_m": depth.astype(np.float16),
        "available": available,
        "pose_aa": pose, "betas": betas, "transl_cam": transl, "joints_cam": joints,
        "joints_2d_crop": (uv / np.array([w, h], np.float32) - 0.5).astype(np.float32),
        "crop_K": np.repeat(K[None], n, 0),
        "box_xyxy": np.tile(np.array([0, 0, w, h], np.float32), (n, 1)),
        "night": rng.random(n) < 0.5,
        "posture": rng.integers(0, len(POSTURES), n).astype(np.int8),
        "occlusion": np.zeros(n, np.int8),
        "visible_fraction": np.ones(n, np.float32),
        "lidar_point_count": (depth > 0).reshape(n, -1).sum(1).astype(np.int32),
    }


def write_shards(root: Path, body: BodyModel, counts: dict[str, int] | None = None, per_shard: int = 8,
                 seed: int = 0) -> Path:
    """``root/{train,val,test}/shard_NNNN.npz`` plus ``root/meta.yaml``; returns root."""
    counts = counts or {"train": 16, "val": 8, "test": 8}
    for s, (split, n) in enumerate(counts.items()):
        (root / split).mkdir(parents=True, exist_ok=True)
        samples = make_samples(body, n, seed + 17 * s)
        for k, start in enumerate(range(0, n, per_shard)):
            np.savez_compressed(root / split / f"shard_{k:04d}.npz",
                                **{key: v[start:start + per_shard] for key, v in samples.items()})
    meta = {"crop_hw": list(CROP_HW), "counts": counts, "seed": seed, "posture_names": list(POSTURES)}
    (root / "meta.yaml").write_text(yaml.safe_dump(meta))
    return root
