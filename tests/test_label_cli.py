"""End to end: ``edgemesh label stcrowd`` and ``edgemesh label llvip`` on fixture folders write shards
that the training loader reads, an annotation file, overlays and a summary; reruns resume."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest
import torch

from edgemesh_export.cli import label as label_cli
from edgemesh_export.label.annotations import read_annotations
from edgemesh_export.train.dataset import SPLITS, ShardDataset
from label_datasets import write_llvip, write_stcrowd
from label_fixtures import world_people

torch.set_num_threads(1)


def _parse(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="edgemesh")
    label_cli.add_parser(parser.add_subparsers(dest="command"))
    return parser.parse_args(argv)


def _check_shards(out, kept: int) -> list[dict]:
    sizes = {split: len(ShardDataset(out, split)) for split in SPLITS}
    assert sum(sizes.values()) == kept and all(n > 0 for n in sizes.values())
    item = ShardDataset(out, "train")[0]
    assert item["rgb"].shape == (3, 128, 96) and item["rotmat"].shape == (24, 3, 3)
    assert np.isfinite(item["joints_cam"]).all() and np.abs(item["joints_2d"]).max() < 2
    records = list(read_annotations(out / "annotations.jsonl"))
    assert len(records) == kept
    for r in records[:3]:
        with np.load(out / r["shard"], allow_pickle=False) as z:
            np.testing.assert_allclose(z["joints_cam"][r["row"]], r["joints_cam"], atol=1e-5)
    return records


def test_label_stcrowd_end_to_end_and_resume(tmp_path):
    root = write_stcrowd(tmp_path / "stcrowd", world_people(), frames=3)
    out = tmp_path / "out"
    args = _parse(["label", "stcrowd", str(root), "--out", str(out), "--steps", "8", "--overlays", "1", "--no-progress"])
    assert args.func(args) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["frames"] == 3 and summary["people_kept"] == 9
    assert summary["dropped_by_reason"] == {"lidar_points<=70": 3, "occlusion_2": 3}
    assert summary["box_origin"]["1"]["origin"] == "center"
    records = _check_shards(out, 9)
    r = records[0]
    assert r["dataset"] == "stcrowd-mesh" and r["lidar_points"] > 70 and r["chamfer_m2"]["final"] < r["chamfer_m2"]["initial"]
    with np.load(out / r["shard"], allow_pickle=False) as z:
        assert z["available"][r["row"]].tolist() == [True, True, False] and (z["lidar_depth_m"][r["row"]] > 0).sum() > 20
    assert len(list((out / "overlays").glob("*.png"))) == 1
    again = _parse(["label", "stcrowd", str(root), "--out", str(out), "--steps", "8", "--no-progress"])
    assert again.func(again) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["frames_new"] == 0 and summary["frames_skipped_done"] == 3 and summary["people_kept"] == 9


def test_label_llvip_end_to_end(tmp_path):
    root = write_llvip(tmp_path / "llvip", frames=3)
    out = tmp_path / "out"
    args = _parse(["label", "llvip", str(root), "--out", str(out), "--overlays", "2", "--no-progress"])
    assert args.func(args) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["people_kept"] == 6 and summary["dropped_by_reason"] == {"box_too_small": 3}
    records = _check_shards(out, 6)
    r = records[0]
    with np.load(out / r["shard"], allow_pickle=False) as z:
        row = r["row"]
        assert z["available"][row].tolist() == [True, False, True]
        assert z["ir"][row].any() and np.array_equal(z["ir_crop_K"][row], z["crop_K"][row])
    assert len(list((out / "overlays").glob("*.png"))) == 2


def test_label_parser_needs_a_dataset():
    with pytest.raises(SystemExit):
        _parse(["label"])
