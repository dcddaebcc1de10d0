"""Refine blocks on the detector's output-stride features: a trained detector grows them without
changing its outputs, they then learn, and they export to ONNX like the rest of the network."""

from __future__ import annotations

import dataclasses

import pytest
import torch

from detector_fixtures import TINY_NET, tiny_data, tiny_train_config
from edgemesh.errors import ConfigError
from edgemesh.runtime.graphs import GraphPool
from edgemesh_export.detector.config import DetectorNetConfig
from edgemesh_export.detector.dataset import DetectorFrames
from edgemesh_export.detector.export import DetectorExportOptions, export_detector
from edgemesh_export.detector.network import CenterNetDetector
from edgemesh_export.detector.parity import torch_parity
from edgemesh_export.detector.train import init_weights, load_detector, train_detector

GROWN = dataclasses.replace(TINY_NET, refine_blocks=2)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    root = tmp_path_factory.mktemp("refine")
    data = tiny_data(root / "data")
    return {"root": root, "data": data, "ckpt": train_detector(tiny_train_config(data), root / "run")}


def _inputs(seed: int) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    h, w = TINY_NET.input_hw
    return {m: torch.rand(2, c, h, w, generator=g) for m, c in (("rgb", 3), ("lidar", 2), ("ir", 1))}


def test_a_grown_network_starts_with_the_checkpoints_outputs(trained):
    start, _ = load_detector(trained["ckpt"])
    grown = CenterNetDetector(GROWN).eval()
    assert init_weights(grown, trained["ckpt"]) is False
    presence = torch.tensor([[1.0, 1.0, 0.0], [1.0, 0.0, 1.0]])
    with torch.no_grad():
        a, b = start(_inputs(0), presence), grown(_inputs(0), presence)
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert any(k.startswith("refine.1.") for k in grown.state_dict())  # the blocks exist, as the identity


def test_growing_refuses_fewer_blocks_or_another_change(trained, tmp_path):
    grown = CenterNetDetector(GROWN)
    init_weights(grown, trained["ckpt"])
    torch.save({**torch.load(trained["ckpt"], weights_only=True), "model_config": GROWN.to_dict(),
                "state_dict": grown.state_dict()}, tmp_path / "grown.pt")
    with pytest.raises(ValueError, match="fewer refine_blocks"):
        init_weights(CenterNetDetector(TINY_NET), tmp_path / "grown.pt")  # shrinking would drop trained blocks
    wider = dataclasses.replace(GROWN, head_channels=16)
    with pytest.raises(ValueError, match="init_checkpoint .*expected network config"):
        init_weights(CenterNetDetector(wider), trained["ckpt"])
    with pytest.raises(ConfigError, match="refine_blocks"):
        DetectorNetConfig(refine_blocks=-1)


def test_the_added_blocks_learn_and_export_with_parity(trained):
    cfg = dataclasses.replace(tiny_train_config(trained["data"]), init_checkpoint=str(trained["ckpt"]), model=GROWN,
                              lr=1e-2)
    ckpt = train_detector(cfg, trained["root"] / "grown")
    state = torch.load(ckpt, weights_only=True)["state_dict"]
    assert float(state["refine.0.out.weight"].abs().max()) > 0  # the zero-initialised conv got gradients
    out = export_detector(DetectorExportOptions(checkpoint=ckpt, out_dir=trained["root"] / "onnx",
                                                calibration_dir=trained["data"], calibration_frames=2,
                                                subsets="rgb+lidar", measure_latency=False))
    model, _ = load_detector(ckpt)
    assert model.cfg.refine_blocks == 2
    pool = GraphPool(out, task="detector")
    check = DetectorFrames(trained["data"], "test", model.cfg.output_stride, augment=False)
    fig = torch_parity(model, ("rgb", "lidar"), pool.graph("rgb+lidar", "fp32").session, check)
    assert fig["peaks_compared"] > 0 and fig["max_abs_boxes_px"] < 1e-3 and fig["max_abs_scores"] < 1e-5
