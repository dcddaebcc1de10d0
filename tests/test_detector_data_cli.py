"""``edgemesh detector data --input-hw``: frames for a detector with another input grid."""

from __future__ import annotations

import numpy as np

from edgemesh.cli.main import main
from edgemesh_export.detector.dataset import read_meta


def test_frames_are_rendered_on_the_requested_grid(tmp_path):
    out = tmp_path / "frames"
    code = main(["detector", "data", "--out", str(out), "--frames", "2", "--val-fraction", "0.5",
                 "--test-fraction", "0", "--workers", "1", "--input-hw", "96", "128"])
    assert code == 0
    assert read_meta(out)["spec"]["input_hw"] == [96, 128]
    for split in ("train", "val"):
        shard = np.load(next((out / split).glob("shard_*.npz")))
        assert shard["rgb"].shape[1:] == (96, 128, 3)
        assert shard["lidar_depth_m"].shape[1:] == (96, 128)
        assert shard["ir"].shape[1:] == (96, 128)


def test_a_grid_the_network_cannot_take_is_refused_before_rendering(tmp_path, capsys):
    out = tmp_path / "frames"
    code = main(["detector", "data", "--out", str(out), "--frames", "2", "--workers", "1", "--input-hw", "100", "128"])
    assert code == 2
    err = capsys.readouterr().err
    assert "--input-hw" in err and "multiples of 16" in err and "(100, 128)" in err
    assert not out.exists()
