"""The BatchNorm CNN stem (ModelConfig stem "cnn"): grid, config checks, present-only batch statistics, export."""

from __future__ import annotations

import pytest
import torch

from edgemesh.errors import ConfigError
from edgemesh_export.model.network import build_model
from edgemesh_export.model.sizes import model_config

from micro_runs import onnx_and_torch, train_micro
from model_shards import MICRO_MODEL

torch.set_num_threads(2)
CNN = {**MICRO_MODEL, "stem": "cnn", "patch_embed": "separate"}


def test_cnn_stem_gives_the_patch_grid_and_needs_separate_embeddings():
    model = build_model(model_config("tiny", stem="cnn", patch_embed="separate")).eval()
    assert model.embed(torch.zeros(2, 1, 128, 96), "ir").shape == (2, 48, 192)
    assert any(isinstance(m, torch.nn.BatchNorm2d) for m in model.embed.stems["rgb"])
    with pytest.raises(ConfigError, match="stem cnn: expected patch_embed 'separate'"):
        model_config("tiny", stem="cnn")
    with pytest.raises(ConfigError, match="stem cnn: expected patch 8"):
        model_config("tiny", stem="cnn", patch_embed="separate", stem_channels=[24, 48])


def _batch(seed: int) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    return {"rgb": torch.randn(4, 3, 32, 32, generator=g), "lidar": torch.randn(4, 2, 32, 32, generator=g),
            "ir": torch.randn(4, 1, 32, 32, generator=g)}


def test_training_batch_statistics_see_only_present_samples():
    torch.manual_seed(0)
    model = build_model(model_config(**CNN)).train()
    presence = torch.tensor([[True, True, False], [True, False, True], [False, True, True], [True, True, True]])
    a, b = _batch(1), _batch(2)
    for m, i in (("rgb", 0), ("lidar", 1), ("ir", 2)):  # b: a with other values where absent
        b[m] = torch.where(presence[:, i, None, None, None], a[m], b[m])
    out_a = model(**a, presence=presence)
    stats_a = {k: v.clone() for k, v in model.state_dict().items() if "running" in k}
    model.load_state_dict({**model.state_dict(), **{k: torch.zeros_like(v) if "mean" in k else torch.ones_like(v)
                                                     for k, v in stats_a.items()}})
    out_b = model(**b, presence=presence)
    stats_b = {k: v for k, v in model.state_dict().items() if "running" in k}
    # The absent samples' placeholder images change neither the outputs nor the running statistics.
    torch.testing.assert_close(out_a["pred_rotmat"], out_b["pred_rotmat"])
    torch.testing.assert_close(out_a["confidences"], out_b["confidences"])
    for k in stats_a:
        torch.testing.assert_close(stats_a[k], stats_b[k])


def test_eval_mode_absent_values_do_not_change_output():
    torch.manual_seed(0)
    model = build_model(model_config(**CNN)).eval()
    presence = torch.tensor([[True, False, True], [False, True, False]])
    a = {k: v[:2] for k, v in _batch(1).items()}
    b = {**a, "lidar": torch.where(presence[:, 1, None, None, None], a["lidar"], torch.full_like(a["lidar"], 1e6))}
    with torch.no_grad():
        torch.testing.assert_close(model(**a, presence=presence)["pred_rotmat"],
                                   model(**b, presence=presence)["pred_rotmat"])


@pytest.fixture(scope="module")
def cnn_run(tmp_path_factory):
    return train_micro(tmp_path_factory.mktemp("cnn_stem"), CNN, phase2_epochs=1, lr=3e-3)


def test_trained_stem_keeps_running_statistics_and_exports_to_torch_parity(cnn_run, tmp_path):
    ckpt = torch.load(cnn_run["ckpt"], weights_only=True)
    running = ckpt["state_dict"]["embed.stems.lidar.1.running_var"]
    assert not torch.allclose(running, torch.ones_like(running))  # trained, not the initial statistics
    got, want = onnx_and_torch(cnn_run, "rgb+lidar", tmp_path / "onnx", count=5, seed=3)
    for name in ("pred_rotmat", "pred_betas", "pred_cam"):
        assert abs(got[name] - want[name]).max() < 1e-4, name
