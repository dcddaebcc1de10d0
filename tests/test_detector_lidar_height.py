"""The LiDAR height channel (session 24, training side only): each return's height above the local ground on
the detector's grid, stored by `edgemesh detector data --lidar-height`, and a trained detector grown to read it
without changing its outputs."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from detector_fixtures import TINY_NET, placed_frame, tiny_data, tiny_train_config
from edgemesh.body import load_body_model
from edgemesh.detect.learned_input import (DetectorInputSpec, InputGrid, lidar_height_on_grid, lidar_on_grid,
                                           lidar_projection_on_grid, network_inputs, normalise_lidar_height)
from edgemesh.errors import InputError
from edgemesh_export.detector.data import DetectorDataConfig, write_detector_data
from edgemesh_export.detector.dataset import DetectorFrames, load_split
from edgemesh_export.detector.export import DetectorExportOptions, ExportError, export_detector
from edgemesh_export.detector.network import CenterNetDetector
from edgemesh_export.detector.train import init_weights, load_detector, train_detector

WITH_HEIGHT = dataclasses.replace(TINY_NET, lidar_height=True)


@pytest.fixture(scope="module")
def lying_and_standing():
    """A day frame: a supine person 7 m ahead and a standing one 6 m ahead, on flat dirt, and its grid."""
    rendered, rig = placed_frame(load_body_model(), [("lying_supine", 7.0, 0.8, 0.3), ("standing", 6.0, -1.2, 1.0)],
                                 night=False)
    return rendered, rig, InputGrid.fit(rig.rgb.hw, DetectorInputSpec().input_hw)


def test_returns_on_the_ground_read_zero_and_on_people_their_height(lying_and_standing):
    rendered, rig, grid = lying_and_standing
    projection = lidar_projection_on_grid(rendered.lidar.points, rig.T_lidar_to_cam, rig.rgb.K, grid)
    height = lidar_height_on_grid(rendered.lidar.points, projection)
    depth = lidar_on_grid(rendered.lidar.points, rig.T_lidar_to_cam, rig.rgb.K, grid)
    np.testing.assert_array_equal(projection.depth_m, depth)  # the runtime's depth grid, from the same projection
    assert height.shape == depth.shape == grid.input_hw and not height[depth == 0].any()
    inside = []
    for person in rendered.people:  # the returns in each person's box (on the grid)
        x0, y0, x1, y1 = np.round(grid.boxes_to_grid(np.array([person["rgb"]["box_xyxy"]]))[0]).astype(int)
        mask = np.zeros(grid.input_hw, bool)
        mask[max(y0, 0):y1 + 1, max(x0, 0):x1 + 1] = True
        inside.append(mask & (depth > 0))
    lying, standing = inside
    assert lying.sum() > 20 and standing.sum() > 20
    assert 0.1 < np.percentile(height[lying], 90) < 0.6  # a body on the ground: a hand's breadth to a forearm high
    assert 1.4 < height[standing].max() < 2.1  # a standing adult's head
    elsewhere = (depth > 0) & ~lying & ~standing
    assert np.percentile(np.abs(height[elsewhere]), 90) < 0.05  # the rest of this scene is flat ground


def test_the_height_channel_is_third_and_a_grid_of_another_shape_is_refused():
    depth = np.zeros((2, 6, 8), np.float32)
    depth[:, 2, 3] = 10.0
    height = np.full((2, 6, 8), 1.0, np.float32)
    x = network_inputs(None, depth, None, DetectorInputSpec(), lidar_height_m=height)
    assert x["lidar"].shape == (2, 3, 6, 8)
    assert x["lidar"][:, 2, 2, 3].tolist() == [0.5, 0.5] and x["lidar"][:, 2].sum() == 1.0  # only where a return is
    with pytest.raises(InputError, match=r"lidar height: expected the depth grid's shape \(2, 6, 8\), got \(6, 8\)"):
        normalise_lidar_height(height[0], depth)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    root = tmp_path_factory.mktemp("height")
    data = tiny_data(root / "data")  # frames without heights
    return {"root": root, "data": data, "ckpt": train_detector(tiny_train_config(data), root / "run")}


def test_a_detector_grown_with_the_channel_starts_with_the_checkpoints_outputs(trained):
    start, _ = load_detector(trained["ckpt"])
    grown = CenterNetDetector(WITH_HEIGHT).eval()
    init_weights(grown, trained["ckpt"])
    g = torch.Generator().manual_seed(0)
    h, w = TINY_NET.input_hw
    x = {m: torch.rand(2, c, h, w, generator=g) for m, c in (("rgb", 3), ("lidar", 2), ("ir", 1))}
    x3 = dict(x, lidar=torch.cat([x["lidar"], torch.rand(2, 1, h, w, generator=g)], dim=1))
    presence = torch.tensor([[1.0, 1.0, 0.0], [0.0, 1.0, 1.0]])
    with torch.no_grad():
        a, b = start(x, presence), grown(x3, presence)
    assert all(torch.equal(a[k], b[k]) for k in a)
    with pytest.raises(ValueError, match="without lidar_height"):  # a channel is never dropped from a trained one
        torch.save({**torch.load(trained["ckpt"], weights_only=True), "model_config": WITH_HEIGHT.to_dict(),
                    "state_dict": grown.state_dict()}, trained["root"] / "grown.pt")
        init_weights(CenterNetDetector(TINY_NET), trained["root"] / "grown.pt")


def test_frames_store_heights_on_request_and_training_needs_them(trained, tmp_path):
    with pytest.raises(ValueError, match="--lidar-height"):
        DetectorFrames(trained["data"], "train", 4, augment=False, lidar_height=True)
    data = tmp_path / "with_height"
    write_detector_data(data, DetectorDataConfig(frames=4, val_fraction=0.25, test_fraction=0.25, shard_size=4,
                                                 workers=1, progress=False, lidar_height=True))
    stored = load_split(data, "train")
    valid = stored["lidar_depth_m"] > 0
    assert stored["lidar_height_m"].shape == stored["lidar_depth_m"].shape and not stored["lidar_height_m"][~valid].any()
    frames = DetectorFrames(data, "train", 4, augment=True, lidar_height=True)
    assert frames[0]["lidar"].shape == (3, *DetectorInputSpec().input_hw)
    cfg = dataclasses.replace(tiny_train_config(data), model=WITH_HEIGHT, init_checkpoint=str(trained["ckpt"]))
    ckpt = train_detector(cfg, tmp_path / "run")
    with pytest.raises(ExportError, match="LiDAR height channel"):  # the runtime feeds two LiDAR channels
        export_detector(DetectorExportOptions(checkpoint=ckpt, out_dir=tmp_path / "onnx", calibration_dir=data,
                                              calibration_frames=2, measure_latency=False))
