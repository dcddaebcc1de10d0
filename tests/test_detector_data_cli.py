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


def test_full_res_splits_make_twins_of_the_same_scenes_at_two_grids(tmp_path):
    from edgemesh.detect.learned_input import InputGrid
    from edgemesh_export.detector.dataset import load_split
    from edgemesh_export.detector.refiner_eval import same_scenes

    args = ["--frames", "2", "--val-fraction", "1.0", "--test-fraction", "0", "--workers", "1", "--seed", "3",
            "--full-res-splits", "val", "--baseline-splits", "none"]
    assert main(["detector", "data", "--out", str(tmp_path / "grid"), *args]) == 0
    assert main(["detector", "data", "--out", str(tmp_path / "full"), *args, "--input-hw", "480", "640"]) == 0
    grid, full = load_split(tmp_path / "grid", "val"), load_split(tmp_path / "full", "val")
    assert read_meta(tmp_path / "grid")["full_res_splits"] == ["val"] and read_meta(tmp_path / "grid")["baseline_splits"] == []
    assert same_scenes(full, grid, InputGrid.fit((480, 640), (240, 320))) and grid["gt_valid"].any()
    assert "lidar_cluster_box" not in grid


def test_a_split_list_names_only_train_val_test(tmp_path, capsys):
    import pytest

    with pytest.raises(SystemExit):
        main(["detector", "data", "--out", str(tmp_path / "x"), "--frames", "2", "--full-res-splits", "tset"])
    assert "train, val, test" in capsys.readouterr().err


def test_scene_options_place_only_the_asked_postures_at_the_asked_distances(tmp_path):
    from edgemesh_export.detector.dataset import load_split
    from edgemesh_export.world.posture import POSTURES

    others = [f"--posture-weight={name}=0" for name in POSTURES if name != "lying_side"]
    out = tmp_path / "far_lying"
    code = main(["detector", "data", "--out", str(out), "--frames", "3", "--val-fraction", "1.0", "--test-fraction",
                 "0", "--workers", "1", "--seed", "5", "--baseline-splits", "none", "--distance-range", "14", "20",
                 "--night-prob", "1.0", *others])
    assert code == 0
    meta = read_meta(out)
    assert meta["scene"]["distance_range_m"] == [14.0, 20.0] and meta["scene"]["night_prob"] == 1.0
    frames = load_split(out, "val")
    real = frames["gt_valid"]
    assert real.any() and frames["night"].all()
    assert (frames["gt_posture"][real] == POSTURES.index("lying_side")).all()
    # distance is the root joint's from the camera: the ground distance plus the camera's height above a lying body
    distance = frames["gt_distance_m"][real]
    assert distance.min() >= 13.5 and distance.max() <= 21.0, distance


def test_a_bad_scene_option_is_refused_with_what_was_expected(tmp_path, capsys):
    base = ["detector", "data", "--out", str(tmp_path / "x"), "--frames", "2", "--workers", "1"]
    assert main([*base, "--posture-weight", "lying=2"]) == 2
    assert "NAME=W" in capsys.readouterr().err
    assert main([*base, "--distance-range", "20", "10"]) == 2
    assert "0 < NEAR < FAR" in capsys.readouterr().err
    assert main([*base, "--night-prob", "1.5"]) == 2
    assert "[0, 1]" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
