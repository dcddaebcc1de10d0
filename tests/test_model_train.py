"""Training: dataset over world shards, modality dropout, two phases, determinism and resume."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import torch

from edgemesh.body import load_body_model
from edgemesh.vision.normalise import (DEFAULT_NORMALISATION, Normalisation, normalise_ir, normalise_lidar,
                                       normalise_rgb)
from edgemesh_export.model.network import build_model
from edgemesh_export.model.sizes import model_config
from edgemesh_export.train.config import TrainConfig, load_train_config
from edgemesh_export.train.dataset import ShardDataset
from edgemesh_export.train.loop import train
from edgemesh_export.train.sampling import ShardOrderSampler, modality_dropout

from model_shards import MICRO_MODEL, write_body_model, write_shards

torch.set_num_threads(2)


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    root = tmp_path_factory.mktemp("world")
    write_body_model(root / "body.npz")
    body = load_body_model(root / "body.npz")
    write_shards(root / "data", body)
    return root


def _cfg(world, **kw) -> TrainConfig:
    base = dict(data_dir=str(world / "data"), model=MICRO_MODEL, body_model=str(world / "body.npz"),
                batch_size=4, phase1_epochs=1, phase2_epochs=1, warmup_steps=2, max_val_samples=8)
    return TrainConfig.from_dict({**base, **kw})


def test_dataset_items_follow_the_shard_format(world):
    ds = ShardDataset(world / "data", "train")
    assert len(ds) == 16
    item = ds[9]
    raw = np.load(world / "data" / "train" / "shard_0001.npz")
    assert item["rgb"].shape == (3, 32, 32) and item["lidar"].shape == (2, 32, 32) and item["ir"].shape == (1, 32, 32)
    np.testing.assert_array_equal(item["rgb"], normalise_rgb(raw["rgb"][1])[0])
    np.testing.assert_array_equal(item["ir"], normalise_ir(raw["ir"][1])[0])
    lidar, ref = normalise_lidar(raw["lidar_depth_m"][1].astype(np.float32))
    np.testing.assert_array_equal(item["lidar"], lidar[0])
    assert item["lidar_ref_m"] == ref[0]
    assert item["rotmat"].shape == (24, 3, 3) and item["joints_2d"].shape == (24, 2)
    np.testing.assert_array_equal(item["available"], raw["available"][1])


def test_missing_shards_name_the_folder(tmp_path):
    with pytest.raises(FileNotFoundError, match="train/shard_NNNN.npz"):
        ShardDataset(tmp_path, "train")


def test_modality_dropout_respects_available_and_never_drops_all():
    g = torch.Generator().manual_seed(0)
    available = torch.rand(20000, 3, generator=g) < 0.7
    available[~available.any(1), 1] = True
    presence = modality_dropout(available, 0.4, g)
    assert not (presence & ~available).any()
    assert presence.any(1).all()
    full = available.all(1)  # rows with all three: each kept with p = 0.6 except the rescue of empty rows
    kept = presence[full].float().mean().item()
    assert 0.6 < kept < 0.68
    single = available.sum(1) == 1
    assert torch.equal(presence[single], available[single])
    with pytest.raises(ValueError, match="a True in every row"):
        modality_dropout(torch.zeros(2, 3, dtype=torch.bool), 0.4, g)


def test_sampler_is_deterministic_shard_grouped_and_splits_ranks():
    shard_of = np.repeat(np.arange(4), 10)
    a = ShardOrderSampler(shard_of, seed=3)
    a.set_epoch(2)
    b = ShardOrderSampler(shard_of, seed=3)
    b.set_epoch(2)
    assert list(a) == list(b)
    order = np.array(list(a))
    assert len(np.flatnonzero(np.diff(shard_of[order]))) == 3  # one run per shard
    ranks = [set(ShardOrderSampler(shard_of, 3, rank=r, world_size=3)) for r in range(3)]
    assert sum(len(r) for r in ranks) == 39 and not (ranks[0] & ranks[1] or ranks[1] & ranks[2])


def test_two_phase_training_writes_a_complete_checkpoint(world, tmp_path):
    cfg = _cfg(world, phase1_epochs=1, phase2_epochs=1)
    path = train(cfg, tmp_path / "run", command="edgemesh train test.yaml")
    ckpt = torch.load(path, weights_only=True)
    assert ckpt["body_model_identity"] == load_body_model(world / "body.npz").identity
    assert ckpt["seed"] == 0 and ckpt["command"] == "edgemesh train test.yaml"
    assert [m["phase"] for m in ckpt["metrics"]] == [1.0, 2.0]
    for key in ("train_keypoints_3d", "train_adversarial", "train_discriminator", "val_mpjpe_24"):
        assert np.isfinite(ckpt["metrics"][-1][key])
    assert ckpt["normalisation"]["ir_std"] == 0.25 and ckpt["model_config"]["dim"] == 32


def test_phase_one_keeps_the_head_frozen(world, tmp_path):
    train(_cfg(world, phase1_epochs=1, phase2_epochs=0), tmp_path / "p1")
    trained = torch.load(tmp_path / "p1" / "ckpt.pt", weights_only=True)["state_dict"]
    torch.manual_seed(0)  # the run's seed: the same initial weights
    fresh = build_model(model_config(**MICRO_MODEL)).state_dict()
    head = [k for k in fresh if k.startswith("head.")]
    encoder = [k for k in fresh if k.startswith("blocks.")]
    assert head and all(torch.equal(trained[k], fresh[k]) for k in head)
    assert any(not torch.equal(trained[k], fresh[k]) for k in encoder)


def test_resume_equals_a_straight_run(world, tmp_path):
    cfg = _cfg(world, phase1_epochs=1, phase2_epochs=1)
    straight = torch.load(train(cfg, tmp_path / "a"), weights_only=True)
    train(cfg, tmp_path / "b", stop_after=1)
    assert len(torch.load(tmp_path / "b" / "ckpt.pt", weights_only=True)["metrics"]) == 1
    resumed = torch.load(train(cfg, tmp_path / "b", resume=True), weights_only=True)
    for k, v in straight["state_dict"].items():
        assert torch.equal(v, resumed["state_dict"][k]), k
    assert [m["train_loss"] for m in straight["metrics"]] == [m["train_loss"] for m in resumed["metrics"]]
    with pytest.raises(ValueError, match="different config"):
        train(_cfg(world, lr=1e-2), tmp_path / "b", resume=True)


def test_restricted_modalities_train_a_baseline(world, tmp_path):
    ckpt = torch.load(train(_cfg(world, modalities=["ir"], phase1_epochs=0), tmp_path / "ir"), weights_only=True)
    assert ckpt["modalities"] == ["ir"]


def test_yaml_configs_load():
    from pathlib import Path

    folder = Path(__file__).parents[1] / "export" / "configs"
    configs = sorted(p for p in folder.glob("*.yaml") if not p.name.startswith(("detector", "box_refiner")))
    assert len(configs) >= 7, configs
    for path in configs:
        cfg = load_train_config(path)
        model_config(**cfg.model)  # every config names a valid model
        Normalisation.from_dict({**DEFAULT_NORMALISATION.to_dict(), **cfg.normalisation})  # and valid overrides
    with pytest.raises(Exception, match="unknown keys"):
        TrainConfig.from_dict({"data_dir": "x", "epochz": 3})


def test_cli_parser_does_not_import_torch():
    code = ("import sys, argparse; import edgemesh_export.cli.train as t, edgemesh_export.cli.eval as e; "
            "p = argparse.ArgumentParser(); s = p.add_subparsers(); t.add_parser(s); e.add_parser(s); "
            "a = p.parse_args(['train', 'c.yaml', '--resume']); assert a.resume; "
            "assert 'torch' not in sys.modules, 'torch imported'")
    subprocess.run([sys.executable, "-c", code], check=True)


@pytest.mark.slow
def test_torchrun_ddp_on_cpu(world, tmp_path):
    """Two gloo processes under torchrun train the two phases and write one checkpoint."""
    from pathlib import Path

    script = tmp_path / "ddp_train.py"
    script.write_text(
        "import sys\n"
        f"sys.path.insert(0, {str(Path(__file__).parent)!r})\n"
        "from model_shards import MICRO_MODEL\n"
        "from edgemesh_export.train.config import TrainConfig\n"
        "from edgemesh_export.train.loop import train\n"
        f"cfg = TrainConfig.from_dict(dict(data_dir={str(world / 'data')!r}, model=MICRO_MODEL, "
        f"body_model={str(world / 'body.npz')!r}, batch_size=4, phase1_epochs=1, phase2_epochs=1, "
        "warmup_steps=2, max_val_samples=8, threads=1))\n"
        f"train(cfg, {str(tmp_path / 'run')!r})\n")
    torchrun = Path(sys.executable).with_name("torchrun")
    subprocess.run([str(torchrun), "--nproc_per_node", "2", str(script)], check=True, timeout=300)
    ckpt = torch.load(tmp_path / "run" / "ckpt.pt", weights_only=True)
    assert [m["phase"] for m in ckpt["metrics"]] == [1.0, 2.0]


def test_config_normalisation_overrides_reach_the_checkpoint(world, tmp_path):
    """normalisation: {lidar_fill_px: 3} in the config is what the run trains on and records."""
    ckpt = torch.load(train(_cfg(world, phase1_epochs=0, phase2_epochs=1, normalisation={"lidar_fill_px": 3}),
                            tmp_path / "fill"), weights_only=True)
    assert ckpt["normalisation"]["lidar_fill_px"] == 3 and ckpt["normalisation"]["ir_std"] == 0.25
    with pytest.raises(Exception, match="lidar_fill_px"):
        train(_cfg(world, normalisation={"lidar_fill_px": 4}), tmp_path / "bad")


def test_bf16_autocast_runs_the_network_in_bfloat16_and_returns_float32():
    from edgemesh_export.train.loop import forward

    torch.manual_seed(0)
    model = build_model(model_config(**MICRO_MODEL)).eval()
    h, w = model.cfg.crop_hw
    batch = {"rgb": torch.randn(2, 3, h, w), "lidar": torch.randn(2, 2, h, w), "ir": torch.randn(2, 1, h, w)}
    presence = torch.ones(2, 3, dtype=torch.bool)
    with torch.no_grad():
        plain = forward(model, batch, presence, "off", "cpu")
        mixed = forward(model, batch, presence, "bf16", "cpu")
    assert set(plain) == set(mixed)
    for k, v in mixed.items():
        if torch.is_floating_point(v):
            assert v.dtype == torch.float32, k
    rot, rot16 = plain["pred_rotmat"], mixed["pred_rotmat"]
    assert not torch.equal(rot, rot16)  # autocast took effect
    assert (rot - rot16).abs().max() < 0.1  # bfloat16 rounding, not another network


def test_bf16_autocast_trains_with_float32_weights(world, tmp_path):
    cfg = _cfg(world, phase1_epochs=0, phase2_epochs=1)
    plain = torch.load(train(cfg, tmp_path / "fp32"), weights_only=True)
    mixed = torch.load(train(_cfg(world, phase1_epochs=0, phase2_epochs=1, autocast="bf16"), tmp_path / "bf16"),
                       weights_only=True)
    assert mixed["train_config"]["autocast"] == "bf16"
    assert all(v.dtype == plain["state_dict"][k].dtype for k, v in mixed["state_dict"].items())
    assert np.isfinite(mixed["metrics"][-1]["train_loss"]) and np.isfinite(mixed["metrics"][-1]["val_mpjpe_24"])
    assert any(not torch.equal(v, plain["state_dict"][k]) for k, v in mixed["state_dict"].items())
    with pytest.raises(Exception, match="autocast"):
        _cfg(world, autocast="fp16")
