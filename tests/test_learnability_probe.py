"""The learnability probe (export/edgemesh_export/evaluate/learnability_probe.py) trains and scores."""

from __future__ import annotations

import math

import pytest
import torch

from edgemesh_export.evaluate.learnability_probe import main, run_probe
from model_shards import write_body_model, write_shards

torch.set_num_threads(2)


@pytest.fixture(scope="module")
def samples(tmp_path_factory):
    root = tmp_path_factory.mktemp("probe")
    body = write_body_model(root / "body.npz")
    return write_shards(root / "samples", body, {"train": 64, "val": 16, "test": 8}, per_shard=32)


@pytest.mark.parametrize("mode", ["direct", "smpl-aux"])
def test_the_probe_fits_its_training_crops_and_scores_val(samples, mode):
    records = run_probe(samples, mode, minutes=5.0, pool=1, batch=16, every=15, max_steps=30)
    assert [r["step"] for r in records] == [0, 15, 30]
    assert math.isnan(records[0]["loss"]) and records[-1]["loss"] > 0
    assert records[-1]["val_mpjpe_mm"] < records[0]["val_mpjpe_mm"], records  # it learns the mean body at least
    per = records[-1]["per_posture_mm"]
    assert len(per) == 8 and any(not math.isnan(p) for p in per)


def test_unknown_mode_is_refused(samples):
    with pytest.raises(ValueError, match=r"mode: expected one of \('direct', 'smpl', 'smpl-aux'\), got 'vit'"):
        run_probe(samples, "vit", minutes=0.1)


def test_cli_runs(samples, capsys):
    assert main(["--data", str(samples), "--mode", "smpl", "--minutes", "0.02", "--pool", "1", "--every", "5"]) == 0
    assert "val" in capsys.readouterr().out
