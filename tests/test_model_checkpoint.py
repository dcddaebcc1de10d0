"""ckpt.pt round trip (weights_only=True), validation, init from a checkpoint, ONNX smoke export."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from edgemesh.vision.normalise import DEFAULT_NORMALISATION
from edgemesh_export.model.checkpoint import checkpoint_dict, load_checkpoint, save_checkpoint
from edgemesh_export.model.network import build_model
from edgemesh_export.model.sizes import model_config
from edgemesh_export.train.init_weights import init_from_checkpoint

from model_shards import MICRO_MODEL

torch.set_num_threads(2)


def _inputs(batch: int = 2):
    g = torch.Generator().manual_seed(5)
    return (torch.randn(batch, 3, 32, 32, generator=g), torch.randn(batch, 2, 32, 32, generator=g),
            torch.randn(batch, 1, 32, 32, generator=g))


def _save(model, path, identity="abc123"):
    ckpt = checkpoint_dict(model, body_model_identity=identity, normalisation=DEFAULT_NORMALISATION,
                           modalities=("rgb", "lidar", "ir"), metrics=[{"epoch": 1.0, "val_mpjpe_24": 99.5}],
                           seed=7, command="edgemesh train x.yaml", train_config={"lr": 3e-4, "model": {"size": "tiny"}})
    save_checkpoint(path, ckpt)
    return path


def test_round_trip_with_weights_only(tmp_path):
    torch.manual_seed(0)
    model = build_model(model_config(**MICRO_MODEL)).eval()
    path = _save(model, tmp_path / "ckpt.pt")
    raw = torch.load(path, weights_only=True)  # nothing pickled beyond tensors and plain types
    assert raw["seed"] == 7 and raw["metrics"][0]["val_mpjpe_24"] == 99.5
    loaded, ckpt = load_checkpoint(path, expected_body_identity="abc123")
    assert ckpt["model_config"] == model.cfg.to_dict()
    x = _inputs()
    presence = torch.tensor([[True, False, True], [False, True, False]])
    with torch.no_grad():
        a, b = model(*x, presence), loaded(*x, presence)
    for k in a:
        assert torch.equal(a[k], b[k]), k


def test_checkpoint_validation(tmp_path):
    model = build_model(model_config(**MICRO_MODEL))
    path = _save(model, tmp_path / "ckpt.pt")
    with pytest.raises(ValueError, match="trained on body model 'abc123', expected 'other'"):
        load_checkpoint(path, expected_body_identity="other")
    torch.save({"format": "something-else"}, tmp_path / "bad.pt")
    with pytest.raises(ValueError, match="expected checkpoint format"):
        load_checkpoint(tmp_path / "bad.pt")
    with pytest.raises(FileNotFoundError, match="expected a file"):
        load_checkpoint(tmp_path / "missing.pt")


@pytest.mark.parametrize("stem", ["linear", "conv"])
def test_separate_embedding_starts_as_the_shared_checkpoint(tmp_path, stem):
    torch.manual_seed(0)
    micro = {**MICRO_MODEL, "stem": stem}
    shared = build_model(model_config(**micro)).eval()
    with torch.no_grad():  # non-trivial adapters (a conv stem's zero padding would see a bias)
        for adapter in shared.embed.adapters.values():
            adapter.weight.normal_()
            if stem == "linear":
                adapter.bias.normal_()
    path = _save(shared, tmp_path / "shared.pt")
    separate = build_model(model_config(**micro, patch_embed="separate")).eval()
    report = init_from_checkpoint(separate, path)
    assert report["left"] == []
    x = _inputs()
    presence = torch.tensor([[True, True, True], [False, True, True]])
    with torch.no_grad():
        a, b = shared(*x, presence), separate(*x, presence)
    assert torch.allclose(a["pred_rotmat"], b["pred_rotmat"], atol=1e-5)


def test_onnx_export_smoke(tmp_path):
    """The forward traces to ONNX for one subset (rgb+ir) with presence as a graph input."""
    ort = pytest.importorskip("onnxruntime")
    torch.manual_seed(0)
    model = build_model(model_config(**MICRO_MODEL)).eval()
    rgb, _, ir = _inputs(1)
    presence = torch.tensor([[True, False, True]])
    path = tmp_path / "model.onnx"
    torch.onnx.export(model, (rgb, None, ir, presence), str(path), dynamo=True,
                      input_names=["rgb", "ir", "presence"],
                      output_names=["pred_rotmat", "pred_betas", "pred_cam", "confidences"])
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    names = [i.name for i in session.get_inputs()]
    feeds = dict(zip(names, [rgb.numpy(), ir.numpy(), presence.numpy()]))
    got = session.run(None, feeds)
    with torch.no_grad():
        want = model(rgb, None, ir, presence)
    np.testing.assert_allclose(got[0], want["pred_rotmat"].numpy(), atol=1e-4)
    # Presence is an input, not a constant: IR marked absent gives the RGB-only result.
    rgb_only = session.run(None, {**feeds, names[2]: np.array([[True, False, False]])})
    with torch.no_grad():
        want_rgb = model(rgb, None, ir, torch.tensor([[True, False, False]]))
    np.testing.assert_allclose(rgb_only[2], want_rgb["pred_cam"].numpy(), atol=1e-4)


@pytest.mark.parametrize("flag, prefix", [("aux_joints", "head.decaux."), ("aux_heading", "head.decheading.")])
def test_auxiliary_readout_stays_out_of_the_exported_graph(tmp_path, flag, prefix):
    """A model trained with an auxiliary read-out exports the same four outputs, and no aux weights."""
    ort = pytest.importorskip("onnxruntime")
    from edgemesh.modality import Modality
    from edgemesh_export.exporter.fp32 import export_fp32
    from edgemesh_export.model.network import OUTPUT_KEYS

    torch.manual_seed(0)
    model = build_model(model_config(**{**MICRO_MODEL, flag: True})).eval()
    path = export_fp32(model, (Modality.RGB,), tmp_path / "rgb.onnx", opset=17)
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    assert [o.name for o in session.get_outputs()] == list(OUTPUT_KEYS)
    rgb = _inputs(1)[0]
    got = session.run(None, {"rgb": rgb.numpy()})
    with torch.no_grad():
        want = model(rgb, None, None, torch.tensor([[True, False, False]]))
    np.testing.assert_allclose(got[0], want["pred_rotmat"].numpy(), atol=1e-4)
    import onnx
    plain = build_model(model_config(**MICRO_MODEL)).eval()
    plain.load_state_dict({k: v for k, v in model.state_dict().items() if not k.startswith(prefix)})
    plain_path = export_fp32(plain, (Modality.RGB,), tmp_path / "plain.onnx", opset=17)
    weights = lambda p: sum(int(np.prod(i.dims)) for i in onnx.load(str(p)).graph.initializer)  # noqa: E731
    assert weights(path) == weights(plain_path)  # the aux read-out's weights are not in the graph


def test_half_precision_copy_halves_the_file_and_loads_into_the_float32_model(tmp_path):
    from edgemesh_export.model.half_copy import main as half_copy

    torch.manual_seed(0)
    model = build_model(model_config(**{**MICRO_MODEL, "stem": "cnn", "patch_embed": "separate"}))
    for m in model.modules():  # running statistics away from their 0 / 1 start, as after training
        if isinstance(m, torch.nn.BatchNorm2d):
            m.running_mean.uniform_(-0.5, 0.5)
            m.running_var.uniform_(0.5, 2.0)
            m.num_batches_tracked.fill_(123)
    model.eval()
    src = _save(model, tmp_path / "ckpt.pt")
    assert half_copy([str(src), str(tmp_path / "half.pt")]) == 0
    assert (tmp_path / "half.pt").stat().st_size < 0.6 * src.stat().st_size
    raw = torch.load(tmp_path / "half.pt", weights_only=True)
    assert raw["weights_dtype"] == "float16" and raw["seed"] == 7
    assert {v.dtype for v in raw["state_dict"].values()} == {torch.float16, torch.int64}
    loaded, _ = load_checkpoint(tmp_path / "half.pt", expected_body_identity="abc123")
    assert {p.dtype for p in loaded.parameters()} == {torch.float32}
    bn = next(m for m in loaded.modules() if isinstance(m, torch.nn.BatchNorm2d))
    assert int(bn.num_batches_tracked) == 123
    x = _inputs()
    presence = torch.tensor([[True, True, True], [True, False, False]])
    with torch.no_grad():
        a, b = model(*x, presence), loaded(*x, presence)
    for k in ("pred_rotmat", "pred_betas", "pred_cam", "confidences"):
        err = float((a[k] - b[k]).abs().max())
        assert 0.0 < err < 2e-2, f"{k}: {err}"  # rounded, not lost
    with pytest.raises(SystemExit):
        half_copy([str(src), str(src)])  # never overwrites its source
