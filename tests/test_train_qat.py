"""Quantisation-aware stem fine-tuning (TrainConfig.qat_stem): folding, rounding as onnxruntime, a run."""

from __future__ import annotations

import copy

import numpy as np
import onnxruntime as ort
import pytest
import torch
from torch import nn

from edgemesh.runtime.cpu_features import this_cpu_int8_dot_product
from edgemesh_export.model.network import build_model
from edgemesh_export.model.sizes import model_config
from edgemesh_export.train.qat import FoldedBatchNorm, QuantStemConv, RangeObserver, prepare_qat_stem

from micro_runs import train_micro
from model_shards import MICRO_MODEL

torch.set_num_threads(2)
CNN = {**MICRO_MODEL, "stem": "cnn", "patch_embed": "separate"}


def _batch(seed: int, n: int = 4) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    return {"rgb": torch.randn(n, 3, 32, 32, generator=g), "lidar": torch.randn(n, 2, 32, 32, generator=g),
            "ir": torch.randn(n, 1, 32, 32, generator=g)}


def _trained_bn_model() -> nn.Module:
    """A micro CNN-stem model whose BatchNorms hold non-trivial running statistics and affine terms."""
    torch.manual_seed(0)
    model = build_model(model_config(**CNN))
    with torch.no_grad():
        for m in model.modules():
            if isinstance(m, nn.BatchNorm2d):
                m.running_mean.normal_(0, 0.3)
                m.running_var.uniform_(0.5, 2.0)
                m.weight.uniform_(0.5, 1.5)
                m.bias.normal_(0, 0.2)
    return model.eval()


def test_folded_state_dict_is_the_plain_architecture_with_the_same_function():
    model = _trained_bn_model()
    qat = copy.deepcopy(model)
    paths = prepare_qat_stem(qat)
    assert len(paths) == 3 * 9 and all(isinstance(qat.get_submodule(p), QuantStemConv) for p in paths)
    assert set(qat.state_dict()) == set(model.state_dict())  # no new persistent keys
    plain = build_model(model_config(**CNN)).eval()
    plain.load_state_dict(qat.state_dict())
    x, presence = _batch(1), torch.ones(4, 3, dtype=torch.bool)
    with torch.no_grad():
        want, got = model(**x, presence=presence), plain(**x, presence=presence)
    torch.testing.assert_close(got["pred_rotmat"], want["pred_rotmat"], atol=1e-5, rtol=1e-5)
    bn = qat.embed.stems["lidar"][1]
    assert isinstance(bn, FoldedBatchNorm) and not bn.weight.requires_grad


def test_qat_stem_rejects_a_linear_patch_embedding():
    with pytest.raises(ValueError, match="qat_stem: expected a conv stem"):
        prepare_qat_stem(build_model(model_config(**MICRO_MODEL)))


def _qdq_conv_graph(conv: nn.Sequential, calib: np.ndarray, tmp_path) -> ort.InferenceSession:
    """``conv`` exported and statically quantised as the exporter's mixed mode does its stem convs."""
    from onnxruntime.quantization import CalibrationMethod, QuantFormat, QuantType, quantize_static

    from edgemesh_export.exporter.int8 import CropReader

    fp32, int8 = tmp_path / "conv.onnx", tmp_path / "conv_int8.onnx"
    torch.onnx.export(conv, torch.from_numpy(calib[:1]), str(fp32), input_names=["x"], output_names=["y"],
                      dynamic_axes={"x": {0: "b"}}, opset_version=17, dynamo=False)
    quantize_static(str(fp32), str(int8), CropReader({"x": calib}, 8, "calibration"), quant_format=QuantFormat.QDQ,
                    per_channel=True, reduce_range=False, activation_type=QuantType.QUInt8,
                    weight_type=QuantType.QInt8, op_types_to_quantize=["Conv"],
                    calibrate_method=CalibrationMethod.MinMax)
    return ort.InferenceSession(str(int8), providers=["CPUExecutionProvider"])


@pytest.mark.skipif(this_cpu_int8_dot_product() is None,
                    reason="this CPU has no integer dot product: onnxruntime's u8 x s8 convs saturate here, so they are "
                           "not the quantised arithmetic the fake quantisation mimics (edgemesh/runtime/cpu_features.py)")
def test_fake_quantised_convs_round_as_onnxruntime_qlinearconv(tmp_path):
    torch.manual_seed(0)
    float_net = nn.Sequential(nn.Conv2d(2, 8, 3, stride=2, padding=1), nn.ReLU(), nn.Conv2d(8, 16, 3, padding=1)).eval()
    calib = torch.randn(32, 2, 16, 16).numpy()
    calib[:, 1] = (calib[:, 1] > 0)  # a LiDAR-like validity channel beside the depth
    sess = _qdq_conv_graph(float_net, calib, tmp_path)
    qat = copy.deepcopy(float_net)
    qat[0], qat[2] = QuantStemConv(qat[0]), QuantStemConv(qat[2])
    qat.train()
    with torch.no_grad():  # one pass over the whole calibration set: each observer's range is its min/max
        qat(torch.from_numpy(calib))
    qat.eval()
    x = torch.randn(4, 2, 16, 16).clamp(-2, 2)
    x[:, 1] = (x[:, 1] > 0).float()
    with torch.no_grad():
        want_float, got = float_net(x).numpy(), qat(x).numpy()
    onnx_int8 = sess.run(None, {"x": x.numpy()})[0]
    step = float((qat[2].out.hi - qat[2].out.lo) / 255)
    # The fake-quantised network departs from the float one as much as onnxruntime's INT8 graph does
    # (the rounding noise training has to live with), and lands within a couple of output steps of it.
    # Its grid is not exactly onnxruntime's: that calibrates each output range on the float network.
    ratio = np.abs(got - want_float).mean() / np.abs(onnx_int8 - want_float).mean()
    assert 0.6 < ratio < 1.6, ratio
    assert np.abs(got - onnx_int8).max() <= 2.5 * step


def test_range_observer_keeps_zero_inside_and_leaves_unobserved_tensors_alone():
    obs = RangeObserver()
    x = torch.linspace(0.5, 2.0, 11)
    torch.testing.assert_close(obs.eval()(x), x)  # nothing observed yet: float
    obs.train()(x)
    assert float(obs.lo) == 0.0 and float(obs.hi) == pytest.approx(2.0)
    y = obs.eval()(x)
    assert (y - x).abs().max() <= 2.0 / 255 / 2 + 1e-6 and not torch.equal(y, x)


def test_training_with_qat_stem_writes_a_plain_checkpoint_with_folded_batch_norm(tmp_path):
    run = train_micro(tmp_path, CNN, phase2_epochs=1, lr=1e-3, qat_stem=True)
    ckpt = torch.load(run["ckpt"], weights_only=True)
    sd = ckpt["state_dict"]
    assert ckpt["train_config"]["qat_stem"] is True
    for m in ("rgb", "lidar", "ir"):
        torch.testing.assert_close(sd[f"embed.stems.{m}.1.weight"].float(), torch.ones(sd[f"embed.stems.{m}.1.weight"].shape))
        torch.testing.assert_close(sd[f"embed.stems.{m}.1.running_mean"].float(),
                                   torch.zeros(sd[f"embed.stems.{m}.1.running_mean"].shape))
    model = build_model(model_config(**CNN)).eval()
    model.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in sd.items()})
    with torch.no_grad():
        out = model(**_batch(2), presence=torch.ones(4, 3, dtype=torch.bool))
    assert torch.isfinite(out["pred_rotmat"]).all()
