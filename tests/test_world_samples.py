"""Training samples: layout of ARCHITECTURE.md, determinism over workers, a fixed test split,
and crop intrinsics that reproduce the 2D joints."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from edgemesh_export.world.sample_crops import CropConfig
from edgemesh_export.world.samples import SamplesConfig, write_samples

TINY = SamplesConfig(count=6, val_fraction=0.34, test_fraction=0.34, shard_size=4, workers=1, progress=False,
                     beams=32, crop=CropConfig(crop_hw=(64, 48)))


def _load(root, split):
    shards = sorted((root / split).glob("shard_*.npz"))
    arrays = [dict(np.load(p, allow_pickle=False)) for p in shards]
    return {k: np.concatenate([a[k] for a in arrays]) for k in arrays[0]}


@pytest.fixture(scope="module")
def samples(tmp_path_factory):
    root = tmp_path_factory.mktemp("samples") / "a"
    write_samples(root, TINY)
    return root


def test_layout_dtypes_and_meta(samples):
    meta = yaml.safe_load((samples / "meta.yaml").read_text())
    assert meta["counts"] == {"train": 2, "val": 2, "test": 2} and meta["crop_hw"] == [64, 48]
    assert "rgb_mean" in meta["normalisation"] and len(meta["posture_names"]) == 8
    d = _load(samples, "train")
    expected = {"rgb": ((2, 64, 48, 3), np.uint8), "ir": ((2, 64, 48), np.uint8), "lidar_depth_m": ((2, 64, 48), np.float16),
                "available": ((2, 3), np.bool_), "pose_aa": ((2, 24, 3), np.float32), "betas": ((2, 10), np.float32),
                "transl_cam": ((2, 3), np.float32), "joints_cam": ((2, 24, 3), np.float32),
                "joints_2d_crop": ((2, 24, 2), np.float32), "crop_K": ((2, 3, 3), np.float32), "box_xyxy": ((2, 4), np.float32),
                "night": ((2,), np.bool_), "posture": ((2,), np.int8), "occlusion": ((2,), np.int8),
                "visible_fraction": ((2,), np.float32), "lidar_point_count": ((2,), np.int32)}
    for key, (shape, dtype) in expected.items():
        assert d[key].shape == shape and d[key].dtype == dtype, key
    assert d["rgb"].std() > 5 and (d["lidar_depth_m"] > 0).any()


def test_crop_intrinsics_reproduce_the_2d_joints(samples):
    d = _load(samples, "val")
    uvw = np.einsum("nij,nkj->nki", d["crop_K"].astype(np.float64), d["joints_cam"].astype(np.float64))  # n sample, k joint
    px = uvw[..., :2] / uvw[..., 2:]
    np.testing.assert_allclose(px / np.array([48, 64]) - 0.5, d["joints_2d_crop"], atol=1e-3)


def test_workers_do_not_change_the_output_and_the_test_split_is_fixed(samples, tmp_path):
    other = tmp_path / "b"
    write_samples(other, SamplesConfig(**{**TINY.__dict__, "workers": 2}))
    for split in ("train", "val", "test"):
        a, b = _load(samples, split), _load(other, split)
        assert all(np.array_equal(a[k], b[k]) for k in a), split
    reseeded = tmp_path / "c"
    write_samples(reseeded, SamplesConfig(**{**TINY.__dict__, "seed": 1}))
    test_a, test_c = _load(samples, "test"), _load(reseeded, "test")
    assert all(np.array_equal(test_a[k], test_c[k]) for k in test_a)
    assert not np.array_equal(_load(samples, "train")["rgb"], _load(reseeded, "train")["rgb"])
