"""The multimodal network: shapes, masking of absent modalities, unifier eq. 4.1, presence errors."""

from __future__ import annotations

import pytest
import torch

from edgemesh.errors import ConfigError
from edgemesh_export.model.attention import EncoderBlock
from edgemesh_export.model.network import build_model
from edgemesh_export.model.sizes import SIZES, model_config
from edgemesh_export.model.unifier import unify

from model_shards import MICRO_MODEL

torch.set_num_threads(2)


def _micro(**overrides):
    torch.manual_seed(0)
    return build_model(model_config(**{**MICRO_MODEL, **overrides})).eval()


def _inputs(cfg, batch: int, seed: int = 1) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    h, w = cfg.crop_hw
    return {"rgb": torch.randn(batch, 3, h, w, generator=g), "lidar": torch.randn(batch, 2, h, w, generator=g),
            "ir": torch.randn(batch, 1, h, w, generator=g)}


@pytest.mark.parametrize("stem", ["linear", "conv"])
@pytest.mark.parametrize("patch_embed", ["shared", "separate"])
def test_output_shapes_and_keys(patch_embed, stem):
    model = _micro(patch_embed=patch_embed, stem=stem)
    x = _inputs(model.cfg, 3)
    presence = torch.tensor([[True, True, True], [True, False, False], [False, True, True]])
    with torch.no_grad():
        out = model(**x, presence=presence)
    assert set(out) == {"pred_rotmat", "pred_betas", "pred_cam", "confidences"}
    assert out["pred_rotmat"].shape == (3, 24, 3, 3)
    assert out["pred_betas"].shape == (3, 10)
    assert out["pred_cam"].shape == (3, 3)
    assert out["confidences"].shape == (3, 3)
    rot = out["pred_rotmat"]
    eye = torch.eye(3).expand_as(rot)
    assert torch.allclose(rot @ rot.transpose(-1, -2), eye, atol=1e-5)  # proper rotations
    assert torch.all(out["confidences"][~presence] == 0)
    assert torch.all((out["confidences"][presence] > 0) & (out["confidences"][presence] < 1))


@pytest.mark.parametrize("flag, prefix, shapes", [
    ("aux_joints", "head.decaux.", {"aux_joints_3d": (2, 24, 3), "aux_joints_2d": (2, 24, 2)}),
    ("aux_token_joints", "token_joints.", {"aux_token_logits": (2, 4, 24)}),
    ("aux_heading", "head.decheading.", {"aux_heading": (2, 4)}),
])
def test_auxiliary_readouts_are_extra_outputs_that_change_nothing_else(flag, prefix, shapes):
    aux = _micro(**{flag: True})
    plain = _micro()
    state = {k: v for k, v in aux.state_dict().items() if not k.startswith(prefix)}
    plain.load_state_dict(state)  # strict: the aux model is the plain model plus its read-out
    x = _inputs(aux.cfg, 2)
    presence = torch.tensor([[True, False, True], [False, True, False]])
    with torch.no_grad():
        got, want = aux(**x, presence=presence), plain(**x, presence=presence)
    assert {k: tuple(got[k].shape) for k in set(got) - set(want)} == shapes
    for k, v in want.items():
        assert torch.equal(got[k], v), k


def test_tiny_size_shapes():
    model = build_model(model_config("tiny")).eval()
    x = _inputs(model.cfg, 1)
    with torch.no_grad():
        out = model(**x, presence=torch.tensor([[True, False, True]]))
    assert out["pred_rotmat"].shape == (1, 24, 3, 3)
    assert model.cfg.tokens_per_modality == 48


def test_conv_stem_gives_the_patch_grid_and_checks_its_stride():
    model = build_model(model_config("tiny", stem="conv")).eval()
    tokens = model.embed(torch.zeros(2, 2, 128, 96), "lidar")
    assert tokens.shape == (2, 48, 192)
    with pytest.raises(ConfigError, match="expected patch 8"):
        model_config("tiny", stem="conv", stem_channels=[24, 48])
    with pytest.raises(ConfigError, match="stem: expected one of"):
        model_config("tiny", stem="resnet")


def test_absent_modality_values_do_not_change_output():
    model = _micro()
    x = _inputs(model.cfg, 2)
    presence = torch.tensor([[True, False, True], [False, True, False]])
    with torch.no_grad():
        ref = model(**x, presence=presence)
        changed = dict(x)
        changed["lidar"] = x["lidar"].clone()
        changed["lidar"][0] = 1e4 * torch.randn_like(x["lidar"][0])  # lidar absent in sample 0
        changed["rgb"] = x["rgb"].clone()
        changed["rgb"][1] = float("nan")  # rgb absent in sample 1
        changed["ir"] = x["ir"].clone()
        changed["ir"][1] = -7.0
        out = model(**changed, presence=presence)
    for k in ref:
        assert torch.equal(ref[k], out[k]), k
    # and a present modality does change it
    changed["rgb"][0] += 1.0
    with torch.no_grad():
        moved = model(**changed, presence=presence)
    assert not torch.allclose(moved["pred_cam"][0], ref["pred_cam"][0])


def test_key_mask_hides_masked_tokens_from_present_tokens():
    torch.manual_seed(0)
    block = EncoderBlock(16, 2, 2.0).eval()
    x = torch.randn(2, 7, 16)
    mask = torch.tensor([[True, True, True, False, False, True, True]] * 2)
    y = block(x, key_mask=mask)
    x2 = x.clone()
    x2[:, 3:5] = 100.0 * torch.randn(2, 2, 16)
    y2 = block(x2, key_mask=mask)
    assert torch.allclose(y[:, mask[0]], y2[:, mask[0]], atol=1e-6)
    assert not torch.allclose(block(x2), block(x))  # without the mask they would leak in


def test_omitted_modality_equals_masked_modality():
    model = _micro()
    x = _inputs(model.cfg, 2)
    presence = torch.tensor([[True, False, True], [True, False, False]])
    with torch.no_grad():
        masked = model(**x, presence=presence)
        omitted = model(x["rgb"], None, x["ir"], presence)
    for k in masked:
        assert torch.allclose(masked[k], omitted[k], atol=1e-5), k


def test_batch_samples_are_independent():
    model = _micro()
    x = _inputs(model.cfg, 3)
    presence = torch.tensor([[True, False, True], [True, True, True], [False, False, True]])
    with torch.no_grad():
        full = model(**x, presence=presence)
        one = model(**{k: v[1:2] for k, v in x.items()}, presence=presence[1:2])
    assert torch.allclose(full["pred_rotmat"][1:2], one["pred_rotmat"], atol=1e-5)


def test_unifier_equals_eq_4_1_on_hand_made_tensors():
    # B=1, M=3, N=2, C=2
    tokens = torch.tensor([[[[1.0, 2.0], [3.0, 4.0]], [[10.0, 20.0], [30.0, 40.0]], [[5.0, 5.0], [7.0, 9.0]]]])
    conf = torch.tensor([[0.5, 0.25, 0.9]])
    presence = torch.tensor([[True, True, False]])
    maa = torch.tensor([[100.0, -100.0]])
    got = unify(tokens, conf, presence, maa)
    # (0.5 * X_rgb + 0.25 * X_lidar) / 2 + x_MAA, IR absent
    want = torch.tensor([[[(0.5 * 1 + 0.25 * 10) / 2 + 100, (0.5 * 2 + 0.25 * 20) / 2 - 100],
                          [(0.5 * 3 + 0.25 * 30) / 2 + 100, (0.5 * 4 + 0.25 * 40) / 2 - 100]]])
    assert torch.allclose(got, want)
    tokens_nan = tokens.clone()
    tokens_nan[0, 2] = float("nan")  # an absent modality's tokens never leak in
    assert torch.allclose(unify(tokens_nan, conf, presence, maa), want)


def test_unifier_all_absent_in_graph_is_finite():
    tokens = torch.randn(1, 3, 4, 8)
    out = unify(tokens, torch.rand(1, 3), torch.zeros(1, 3, dtype=torch.bool), torch.ones(1, 8))
    assert torch.isfinite(out).all() and torch.allclose(out, torch.ones(1, 4, 8))


def test_all_absent_raises():
    model = _micro()
    x = _inputs(model.cfg, 2)
    with pytest.raises(ValueError, match="at least one modality present per sample, samples \\[1\\]"):
        model(**x, presence=torch.tensor([[True, False, False], [False, False, False]]))


def test_presence_errors_name_the_problem():
    model = _micro()
    x = _inputs(model.cfg, 1)
    with pytest.raises(ValueError, match="lidar is marked present but no lidar input"):
        model(x["rgb"], None, x["ir"], torch.tensor([[True, True, False]]))
    with pytest.raises(ValueError, match=r"presence: expected \(B, 3\) bool"):
        model(**x, presence=torch.ones(1, 3))
    with pytest.raises(ValueError, match=r"rgb: expected \(1, 3, 32, 32\)"):
        model(torch.zeros(1, 3, 16, 16), None, None, torch.tensor([[True, False, False]]))


def test_hmr2_size_matches_hmr2_dimensions():
    cfg = model_config("hmr2")
    assert (cfg.dim, cfg.depth, cfg.heads, cfg.crop_hw, cfg.patch) == (1280, 32, 16, (256, 192), 16)
    assert (cfg.head_dim, cfg.head_depth, cfg.head_heads, cfg.head_dim_head, cfg.head_mlp_dim) == (1024, 6, 8, 64, 1024)
    assert cfg.tokens_per_modality == 192
    with torch.device("meta"):
        model = build_model(cfg)
    backbone = sum(p.numel() for n, p in model.named_parameters() if not n.startswith(("head.", "scorenet.")))
    assert 625e6 < backbone < 640e6  # HMR 2.0's ViT-H: about 631M
    assert set(SIZES) == {"tiny", "small", "base", "hmr2"}
