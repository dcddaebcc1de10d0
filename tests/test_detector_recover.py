"""The GIoU box loss, and a trainable checkpoint rebuilt from exported graphs (batch norms folded),
fine-tuned with its batch norms frozen: on a tiny real export."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from detector_fixtures import REPO, tiny_data, tiny_export, tiny_train_config
from edgemesh_export.detector.dataset import DetectorFrames
from edgemesh_export.detector.losses import cell_boxes, detector_loss, giou, giou_loss
from edgemesh_export.detector.network import MODALITY_NAMES
from edgemesh_export.detector.recover import recover
from edgemesh_export.detector.train import load_detector, train_detector


@pytest.fixture(scope="module")
def export(tmp_path_factory):
    root = tmp_path_factory.mktemp("recover")
    data = tiny_data(root / "data")
    onnx_dir = tiny_export(data, root / "run", root / "onnx")
    return {"data": data, "onnx": onnx_dir, "ckpt": root / "run" / "ckpt.pt", "root": root}


def _box(x1, y1, x2, y2):
    return torch.tensor([x1, y1, x2, y2], dtype=torch.float32)[None, :, None, None]


def test_giou_equals_hand_computed_cases():
    assert float(giou(_box(0, 0, 2, 2), _box(0, 0, 2, 2))) == pytest.approx(1.0, abs=1e-6)
    # overlap 1, union 7, enclosing hull 9
    assert float(giou(_box(0, 0, 2, 2), _box(1, 1, 3, 3))) == pytest.approx(1 / 7 - 2 / 9, abs=1e-6)
    # disjoint: IoU 0, hull 3 x 1 around a union of 2 -> -1/3
    assert float(giou(_box(0, 0, 1, 1), _box(2, 0, 3, 1))) == pytest.approx(-1 / 3, abs=1e-6)
    # cell boxes: log size and offset in cells; a box of 2 x 4 cells centred half a cell right
    b = cell_boxes(torch.log(torch.tensor([2.0, 4.0]))[None, :, None, None], torch.tensor([0.5, 0.0])[None, :, None, None])
    assert b.flatten().tolist() == pytest.approx([-0.5, -2.0, 1.5, 2.0])


def test_giou_loss_is_zero_on_the_targets_and_weighs_thin_boxes_by_overlap():
    size = torch.log(torch.tensor([6.0, 1.5]))[None, :, None, None].expand(1, 2, 2, 2).clone()
    offset = torch.zeros(1, 2, 2, 2)
    batch = {"size": size, "offset": offset, "reg_weight": torch.ones(1, 1, 2, 2)}
    assert float(giou_loss({"size": size, "offset": offset}, batch)) == pytest.approx(0.0, abs=1e-6)
    # the same half-cell vertical miss costs a thin (lying) box more than a tall one
    down = offset + torch.tensor([0.0, 0.5])[None, :, None, None]
    thin = float(giou_loss({"size": size, "offset": down}, batch))
    tall = torch.log(torch.tensor([1.5, 6.0]))[None, :, None, None].expand(1, 2, 2, 2).clone()
    tall_batch = dict(batch, size=tall)
    assert thin > 2 * float(giou_loss({"size": tall, "offset": down}, tall_batch)) > 0


def test_the_giou_term_joins_the_total_only_when_weighted_and_falls_when_overfitting(export):
    data = DetectorFrames(export["data"], "train", 4, augment=False)
    batch = {k: torch.stack([data[i][k] for i in range(2)]) for k in ("rgb", "lidar", "ir", "heat", "size", "offset",
                                                                       "reg_weight", "ignore")}
    model, _ = load_detector(export["ckpt"])
    model.train()
    presence = torch.ones(2, 3)
    inputs = {m: batch[m] for m in MODALITY_NAMES}
    assert "giou" not in detector_loss(model(inputs, presence), batch, 1.0, 1.0)
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    losses = []
    for _ in range(25):
        terms = detector_loss(model(inputs, presence), batch, 1.0, 1.0, giou_weight=2.0)
        opt.zero_grad()
        terms["total"].backward()
        opt.step()
        losses.append(float(terms["giou"].detach()))
    assert losses[-1] < 0.7 * losses[0]


def test_a_checkpoint_recovered_from_the_graphs_computes_what_the_trained_one_does(export, tmp_path):
    ckpt = recover(export["onnx"], tmp_path / "ckpt.pt")
    assert ckpt["batchnorm_folded"] and ckpt["recovered_from"]["max_abs_head_maps"] < 1e-3
    rebuilt, saved = load_detector(tmp_path / "ckpt.pt")
    trained, original = load_detector(export["ckpt"])
    assert saved["model_config"] == original["model_config"] and saved["input_spec"] == original["input_spec"]
    frames = DetectorFrames(export["data"], "val", 4, augment=False)
    inputs = {m: torch.stack([frames[i][m] for i in range(len(frames))]) for m in MODALITY_NAMES}
    for presence in ((1.0, 1.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 1.0)):
        p = torch.tensor(presence).expand(len(frames), 3)
        with torch.no_grad():
            a, b = rebuilt(inputs, p), trained(inputs, p)
        for k in a:
            np.testing.assert_allclose(a[k].numpy(), b[k].numpy(), atol=1e-4)


def test_a_recovered_checkpoint_fine_tunes_only_with_frozen_batch_norm(export, tmp_path):
    recover(export["onnx"], tmp_path / "rec.pt")
    cfg = dataclasses.replace(tiny_train_config(export["data"]), init_checkpoint=str(tmp_path / "rec.pt"))
    with pytest.raises(ValueError, match="freeze_batchnorm: true"):
        train_detector(cfg, tmp_path / "unfrozen")
    cfg = dataclasses.replace(cfg, freeze_batchnorm=True, giou_loss_weight=2.0)
    tuned = torch.load(train_detector(cfg, tmp_path / "tuned"), weights_only=True)
    start = torch.load(tmp_path / "rec.pt", weights_only=True)["state_dict"]
    stats = [k for k in start if "running" in k]
    assert stats and all(torch.equal(start[k], tuned["state_dict"][k]) for k in stats)  # frozen statistics
    assert not all(torch.equal(start[k], tuned["state_dict"][k]) for k in start if k.endswith("weight"))  # it trained
    assert tuned["batchnorm_folded"] and "train_giou" in tuned["metrics"][-1]


def test_recovery_refuses_a_folder_without_an_every_modality_graph(tmp_path):
    root = tmp_path
    data = tiny_data(root / "data")
    onnx_dir = tiny_export(data, root / "run", root / "onnx", subsets="rgb")
    with pytest.raises(ValueError, match="no FP32 detector graph of rgb\\+lidar\\+ir"):
        recover(onnx_dir, root / "ckpt.pt")


@pytest.mark.parametrize("recipe", ["detector_onehour", "detector_onehour_mix"])
def test_the_one_hour_checkpoints_are_their_configs_results_from_random_weights(recipe):
    """Sessions 27 and 29's recipes: each committed one-hour checkpoint was trained by export/configs/RECIPE.yaml
    (the config's every field, from random weights) on the detector's network, inside the hour."""
    from edgemesh_export.detector.config import load_detector_train_config, train_config_from_dict

    cfg = load_detector_train_config(REPO / "export" / "configs" / f"{recipe}.yaml")
    model, ckpt = load_detector(REPO / "export" / "checkpoints" / recipe / "ckpt.pt")
    committed, _ = load_detector(REPO / "export" / "checkpoints" / "detector_round2" / "ckpt.pt")
    assert cfg.init_checkpoint is None and not cfg.freeze_batchnorm
    assert train_config_from_dict(ckpt["train_config"]) == cfg
    assert model.cfg == cfg.model == committed.cfg
    assert ckpt["elapsed_s"] < 60 * 60 and cfg.max_minutes is not None and cfg.max_minutes < 60
    assert [row["epoch"] for row in ckpt["metrics"]][-1] == cfg.epochs  # the schedule ran to its end
    frames = ckpt["data"]["counts"]["train"] + sum(d["counts"]["train"] for d in ckpt["data"].get("extra", {}).values())
    assert [row["steps"] for row in ckpt["metrics"]] == [frames // cfg.batch_size] * cfg.epochs  # no epoch cut short
    assert sorted(ckpt["data"].get("extra", {})) == sorted(cfg.extra_data_dirs)


def test_the_session_31_zoom_fine_tune_starts_from_the_committed_one_hour_detector():
    """export/configs/detector_zoom_mix.yaml (measured, not adopted: edgemesh/models/detector_zoom/README.md) fine-tunes
    the committed detector's checkpoint with its batch norms frozen; a model block that differed from that
    checkpoint's network would fail at its first step."""
    from edgemesh_export.detector.config import load_detector_train_config

    cfg = load_detector_train_config(REPO / "export" / "configs" / "detector_zoom_mix.yaml")
    start, ckpt = load_detector(REPO / cfg.init_checkpoint)
    assert cfg.init_checkpoint == "export/checkpoints/detector_onehour_mix/ckpt.pt"
    assert cfg.model == start.cfg and cfg.freeze_batchnorm and not ckpt.get("batchnorm_folded", False)
    assert cfg.data_dir == "data/zoom_windows31" and cfg.extra_data_dirs == ()
