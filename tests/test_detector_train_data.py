"""Detector training on several frame folders at once, and in channels-last layout (session 29)."""

from __future__ import annotations

import dataclasses
import shutil

import numpy as np
import pytest
import torch
import yaml

from detector_fixtures import tiny_data, tiny_train_config
from edgemesh.errors import ConfigError
from edgemesh_export.detector.config import load_detector_train_config, train_config_from_dict
from edgemesh_export.detector.dataset import DetectorFrames, load_split, load_splits
from edgemesh_export.detector.train import load_detector, train_detector


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    root = tmp_path_factory.mktemp("detector_folders")
    first = tiny_data(root / "first")
    second = root / "second"
    shutil.copytree(first, second)
    z = dict(np.load(second / "train" / "shard_0000.npz"))  # a second folder whose frames differ: the RGB inverted
    z["rgb"] = 255 - z["rgb"]
    np.savez(second / "train" / "shard_0000.npz", **z)
    return first, second


def test_extra_folders_join_the_train_split_and_validation_stays_the_first_folders(folders, tmp_path):
    first, second = folders
    one = DetectorFrames(first, "train", 4, augment=False)
    both = DetectorFrames(first, "train", 4, augment=False, extra_dirs=(second,))
    assert len(both) == len(one) + len(load_split(second, "train")["rgb"])
    np.testing.assert_array_equal(both.arrays["rgb"][len(one):], load_split(second, "train")["rgb"])
    np.testing.assert_array_equal(both.arrays["gt_box"][:len(one)], one.arrays["gt_box"])
    cfg = dataclasses.replace(tiny_train_config(first), extra_data_dirs=(str(second),))
    ckpt = torch.load(train_detector(cfg, tmp_path / "run"), weights_only=True)
    assert ckpt["data"]["extra"] == {str(second): {"counts": yaml.safe_load((second / "meta.yaml").read_text())["counts"],
                                                   "seed": 0}}
    assert ckpt["metrics"][-1]["steps"] == len(both) // cfg.batch_size  # one epoch over both folders' frames
    assert train_config_from_dict(ckpt["train_config"]) == cfg


def test_a_folder_with_another_input_spec_is_refused_naming_it(folders, tmp_path):
    first, _ = folders
    other = tmp_path / "other"
    shutil.copytree(first, other)
    meta = yaml.safe_load((other / "meta.yaml").read_text())
    meta["spec"]["ir_fill"] = 0
    (other / "meta.yaml").write_text(yaml.safe_dump(meta))
    with pytest.raises(ValueError, match=f"{other}: expected frames with .*input spec"):
        DetectorFrames(first, "train", 4, augment=False, extra_dirs=(other,))


def test_channels_last_training_computes_the_same_and_saves_ordinary_weights(folders, tmp_path):
    """lr 0 keeps the weights at their seeded start, so both layouts see the same network on the same batches:
    the losses and the batch-norm statistics they learn agree to float rounding."""
    first, _ = folders
    cfg = dataclasses.replace(tiny_train_config(first), lr=0.0)
    plain = torch.load(train_detector(cfg, tmp_path / "plain"), weights_only=True)
    nhwc_path = train_detector(dataclasses.replace(cfg, channels_last=True), tmp_path / "nhwc")
    nhwc = torch.load(nhwc_path, weights_only=True)
    assert all(v.is_contiguous() for v in nhwc["state_dict"].values())
    for k, v in plain["state_dict"].items():
        torch.testing.assert_close(nhwc["state_dict"][k], v, rtol=1e-4, atol=1e-5)
    assert nhwc["metrics"][-1]["train_total"] == pytest.approx(plain["metrics"][-1]["train_total"], rel=1e-4)
    model, _ = load_detector(nhwc_path)
    assert all(p.is_contiguous() for p in model.parameters())


def test_extra_data_dirs_must_be_a_list_of_paths(tmp_path):
    path = tmp_path / "cfg.yaml"
    path.write_text("data_dir: data/a\nextra_data_dirs: data/b\n")  # one path, not a list
    with pytest.raises(ConfigError, match="extra_data_dirs: expected a list of folder paths, got 'data/b'"):
        load_detector_train_config(path)
    path.write_text("data_dir: data/a\nextra_data_dirs: [data/b, data/c]\n")
    assert load_detector_train_config(path).extra_data_dirs == ("data/b", "data/c")


def test_load_splits_fills_every_shard_in_order_and_refuses_shards_that_disagree(folders, tmp_path):
    first, second = folders
    both = load_splits((first, second), "train", ("rgb", "gt_box", "available"))
    shards = [np.load(p) for d in (first, second) for p in sorted((d / "train").glob("shard_*.npz"))]
    for k in ("rgb", "gt_box", "available"):
        np.testing.assert_array_equal(both[k], np.concatenate([z[k] for z in shards]))
        assert both[k].dtype == shards[0][k].dtype
    odd = tmp_path / "odd"
    shutil.copytree(second, odd)
    z = dict(np.load(odd / "train" / "shard_0000.npz"))
    z["rgb"] = z["rgb"][:, ::2]  # half the rows: not the first folder's frames
    np.savez(odd / "train" / "shard_0000.npz", **z)
    with pytest.raises(ValueError, match="rgb has frames of shape"):
        load_splits((first, odd), "train", ("rgb",))
    del z["gt_box"]
    np.savez(odd / "train" / "shard_0000.npz", **z)
    with pytest.raises(KeyError, match="missing \\['gt_box'\\]"):
        load_splits((first, odd), "train", ("rgb", "gt_box"))
