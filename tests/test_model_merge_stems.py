"""merge_stems: a start whose per-modality stems come from the runs that learnt them."""

from __future__ import annotations

import pytest
import torch

from edgemesh.errors import ConfigError
from edgemesh_export.model.merge_stems import merge_stems
from edgemesh_export.model.network import build_model
from edgemesh_export.model.sizes import model_config

from model_shards import MICRO_MODEL

CNN = {"patch_embed": "separate", "stem": "cnn", "stem_channels": [4, 4, 8]}  # as the default, small


def _ckpt(seed: int, **overrides) -> dict:
    torch.manual_seed(seed)
    model = build_model(model_config(**{**MICRO_MODEL, **CNN, **overrides}))
    return {"state_dict": {k: v.clone() for k, v in model.state_dict().items()}, "seed": seed}


def test_named_stems_come_from_their_runs_and_everything_else_from_the_base():
    base, rgb, ir = _ckpt(0), _ckpt(1), _ckpt(2)
    merged = merge_stems(base, {"rgb": rgb, "ir": ir}, {"rgb": "rgb.pt", "ir": "ir.pt"})
    assert merged["merged_stems"] == {"rgb": "rgb.pt", "ir": "ir.pt"} and merged["seed"] == 0
    state = merged["state_dict"]
    assert set(state) == set(base["state_dict"])
    for k, v in state.items():
        source = rgb if k.startswith("embed.stems.rgb.") else ir if k.startswith("embed.stems.ir.") else base
        assert torch.equal(v, source["state_dict"][k]), k
    assert any(not torch.equal(state[k], base["state_dict"][k]) for k in state if k.startswith("embed.stems.rgb."))
    model = build_model(model_config(**{**MICRO_MODEL, **CNN}))
    model.load_state_dict(state)  # loads into the network unchanged


def test_a_shared_embedding_or_another_width_is_refused():
    with pytest.raises(ConfigError, match=r"--stem rgb: expected the keys embed.stems.rgb.\* or embed.projs.rgb.\*"):
        merge_stems(_ckpt(0), {"rgb": _ckpt(1, patch_embed="shared", stem="conv")}, {"rgb": "x.pt"})
    base = _ckpt(0)
    wide = _ckpt(1)
    key = next(k for k in wide["state_dict"] if k.startswith("embed.stems.rgb.") and k.endswith("weight"))
    wide["state_dict"][key] = torch.zeros(*wide["state_dict"][key].shape[:-1], wide["state_dict"][key].shape[-1] + 1)
    with pytest.raises(ConfigError, match=f"--stem rgb: {key} is"):
        merge_stems(base, {"rgb": wide}, {"rgb": "x.pt"})
