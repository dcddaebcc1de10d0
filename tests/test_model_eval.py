"""``edgemesh eval``: tables per subset and day/night, JSON, markdown and the mesh PNG."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest
import torch

from edgemesh.body import load_body_model
from edgemesh_export.cli import eval as eval_cli
from edgemesh_export.evaluate.runner import model_subsets, summarise
from edgemesh_export.evaluate.tables import findings
from edgemesh_export.train.config import TrainConfig
from edgemesh_export.train.loop import train

from model_shards import MICRO_MODEL, write_body_model, write_shards

torch.set_num_threads(2)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    root = tmp_path_factory.mktemp("eval")
    write_body_model(root / "body.npz")
    write_shards(root / "data", load_body_model(root / "body.npz"))
    base = dict(data_dir=str(root / "data"), model=MICRO_MODEL, body_model=str(root / "body.npz"), batch_size=4,
                phase1_epochs=0, phase2_epochs=1, warmup_steps=1, max_val_samples=4)
    rgb = train(TrainConfig.from_dict({**base, "modalities": ["rgb"]}), root / "rgb")
    main = train(TrainConfig.from_dict({**base, "phase1_epochs": 1, "init_checkpoint": str(rgb)}), root / "main")
    return root, main, rgb


def test_subsets_follow_the_trained_modalities():
    assert model_subsets(("rgb",)) == ["rgb"]
    assert model_subsets(("rgb", "lidar", "ir")) == ["rgb", "lidar", "ir", "rgb+lidar", "rgb+ir", "lidar+ir",
                                                      "rgb+lidar+ir"]


def test_summarise_splits_day_and_night():
    night = np.array([True, False, False, True])
    s = summarise({"mpjpe_24": np.array([10.0, 20.0, 30.0, 50.0])}, night)
    assert s["all"]["mpjpe_24"] == 27.5 and s["day"]["mpjpe_24"] == 25.0 and s["night"]["mpjpe_24"] == 30.0
    assert s["night"]["n"] == 2
    assert "night" not in summarise({"mpjpe_24": np.array([1.0])}, np.array([False]))


def test_findings_compute_the_thesis_checks():
    def res(rgb, rgb_lidar, night_rgb, night_rgb_ir):
        return {"rgb": {"all": {"mpjpe_24": rgb}, "night": {"mpjpe_24": night_rgb}},
                "rgb+lidar": {"all": {"mpjpe_24": rgb_lidar}}, "rgb+ir": {"night": {"mpjpe_24": night_rgb_ir}}}
    doc = {"models": {"ours": {"results": res(100.0, 86.0, 120.0, 110.0)},
                      "rgb-only": {"results": {"rgb": {"all": {"mpjpe_24": 97.0}}}}}}
    rows = findings(doc, "ours", "rgb-only")
    assert rows[0]["relative"] == pytest.approx(-0.14) and rows[0]["holds"]
    assert rows[1]["holds"]
    assert rows[2]["relative"] == pytest.approx(100 / 97 - 1) and rows[2]["holds"]
    assert findings(doc, "ours", None)[2]["holds"] is None


def test_eval_cli_writes_tables_json_and_png(trained, tmp_path, capsys):
    root, main, rgb = trained
    parser = argparse.ArgumentParser()
    eval_cli.add_parser(parser.add_subparsers())
    args = parser.parse_args(["eval", str(main), "--data", str(root / "data"), "--out", str(tmp_path),
                              "--baseline", f"rgb-only={rgb}", "--body-model", str(root / "body.npz")])
    assert args.func(args) == 0
    doc = json.loads((tmp_path / "results.json").read_text())
    ours, base = doc["models"]["multimodal"]["results"], doc["models"]["rgb-only"]["results"]
    assert set(base) == {"rgb"}
    assert "rgb+lidar" in ours and set(ours["rgb"]["all"]) >= {"mpjpe_24", "pa_mpjpe_24", "mpjpe_14",
                                                              "pa_mpjpe_14", "root_error", "n"}
    assert ours["rgb"]["all"]["n"] == ours["rgb"]["day"]["n"] + ours["rgb"]["night"]["n"]
    assert len(doc["findings"]) == 3
    md = (tmp_path / "results.md").read_text()
    assert "MPJPE (mm, 24 SMPL joints" in md and "| rgb-only | all |" in md and "–" in md
    assert (tmp_path / "meshes.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "PA-MPJPE" in capsys.readouterr().out


def test_eval_cli_refuses_a_missing_checkpoint(tmp_path, capsys):
    parser = argparse.ArgumentParser()
    eval_cli.add_parser(parser.add_subparsers())
    args = parser.parse_args(["eval", str(tmp_path / "nope.pt"), "--data", str(tmp_path)])
    assert args.func(args) == 2
    assert "expected a file" in capsys.readouterr().err
