"""The box refiner's quality read-out (session 18): learnt on rendered frames from the people's proposals and
every box the committed detector keeps, exported beside the deltas, and mixed into the learned detector's
score at run time (``detector.learned.refiner_score_weight``)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from edgemesh.detect.box_refine import BoxRefiner
from edgemesh.detect.box_refine_input import FullResGrids, refine_windows, refiner_crops
from edgemesh.detect.learned import LearnedDetector, LearnedDetectorParams, mixed_score
from edgemesh.detect.learned_input import DetectorInputSpec
from edgemesh.detect.types import paired_iou
from edgemesh.modality import Modality
from edgemesh_export.detector.data import DetectorDataConfig, write_detector_data
from edgemesh_export.detector.refiner_data import (DetectorBoxSamples, RefinerSamples, detector_boxes_path,
                                                   proposals_path)
from edgemesh_export.detector.refiner_eval import FrameRefiner
from edgemesh_export.detector.refiner_export import export_refiner
from edgemesh_export.detector.refiner_network import BoxRefinerNet, RefinerNetConfig, RefinerSubsetGraph
from edgemesh_export.detector.refiner_proposals import detector_proposals
from edgemesh_export.detector.refiner_train import (RefinerTrainConfig, auc, load_refiner, refined_iou,
                                                    train_refiner)

from detector_fixtures import DEFAULT_MODEL_DIR, lying_and_standing_at_night, rig_of

FULL_RES = DetectorInputSpec(input_hw=(480, 640))
TINY = RefinerNetConfig(crop_px=32, stem_channels=(8, 8), trunk_channels=(8, 16), hidden=16)
TINY_Q = dataclasses.replace(TINY, quality_head=True)
EVERY = (Modality.RGB, Modality.LIDAR, Modality.IR)


@pytest.fixture(scope="module")
def quality(tmp_path_factory):
    """12 scenes at full resolution and at the detector's grid, the committed detector's boxes on them, a tiny
    refiner without the read-out, one grown from it with the read-out, and the latter's export."""
    root = tmp_path_factory.mktemp("refiner_quality")
    frames = dict(frames=12, val_fraction=0.25, test_fraction=0.0, shard_size=6, workers=1, progress=False, seed=5)
    write_detector_data(root / "full", DetectorDataConfig(**frames, spec=FULL_RES))
    write_detector_data(root / "grid", DetectorDataConfig(**frames))
    for split in ("train", "val"):
        people, every = detector_proposals(DEFAULT_MODEL_DIR, root / "grid", root / "full", split,
                                           LearnedDetectorParams(box_vote_radius=1), seed=0, progress=False)
        np.savez(proposals_path(root / "full", split), **people)
        np.savez(detector_boxes_path(root / "full", split), **every)
    base = RefinerTrainConfig(data_dir=str(root / "full"), epochs=1, batch_size=8, warmup_steps=1, threads=1, model=TINY)
    plain = train_refiner(base, root / "plain")
    grown = dataclasses.replace(base, epochs=2, model=TINY_Q, init_checkpoint=str(plain), quality_boxes_per_epoch=16)
    ckpt = train_refiner(grown, root / "quality")
    return {"root": root, "full": root / "full", "plain": plain, "ckpt": ckpt,
            "onnx": export_refiner(ckpt, root / "onnx", root / "full", measure_latency=False),
            "plain_onnx": export_refiner(plain, root / "plain_onnx", root / "full", measure_latency=False)}


def test_mixed_score_is_the_weighted_geometric_mean():
    s, q = np.array([0.8, 0.4, 0.9]), np.array([0.5, 1.0, 0.0])
    np.testing.assert_allclose(mixed_score(s, q, 0.5), np.sqrt(s * q), rtol=1e-6)
    np.testing.assert_allclose(mixed_score(s, q, 0.0), s, rtol=1e-6)
    np.testing.assert_allclose(mixed_score(s, q, 1.0), q, rtol=1e-6)


def test_auc_counts_pairs_ranked_right():
    assert auc(np.array([0.9, 0.8, 0.1, 0.2]), np.array([True, True, False, False])) == 1.0
    assert auc(np.array([0.1, 0.9, 0.5]), np.array([True, False, False])) == 0.0
    assert auc(np.array([0.5, 0.5]), np.array([True, False])) == 0.5
    assert np.isnan(auc(np.array([0.5]), np.array([True])))


@pytest.mark.parametrize("own_hidden", [0, 12])
def test_a_grown_quality_head_leaves_the_deltas_as_they_were(own_hidden):
    torch.manual_seed(0)
    net = BoxRefinerNet(TINY)
    torch.nn.init.normal_(net.readout[-1].weight, std=0.1)
    x = {m: torch.randn(3, c, 32, 32) for m, c in (("rgb", 3), ("lidar", 2), ("ir", 1))}
    net.eval()
    before = net(x, torch.ones(3, 3))
    net.add_quality_head(own_hidden)
    deltas, logits = net.forward_both(x, torch.ones(3, 3))
    assert net.cfg.quality_head and net.cfg.quality_hidden == own_hidden and logits.shape == (3,)
    assert torch.equal(deltas, before)
    assert BoxRefinerNet(net.cfg).load_state_dict(net.state_dict()) is not None  # the grown config rebuilds it


@pytest.mark.parametrize("augment", [False, True])
def test_refined_iou_reaches_the_person_and_is_zero_on_nobody(quality, augment):
    _, ckpt = load_refiner(quality["ckpt"])
    samples = RefinerSamples(quality["full"], "train", load_spec(ckpt), augment=augment, seed=0)
    boxes = DetectorBoxSamples(samples, detector_boxes_path(quality["full"], "train"))
    assert boxes.has_truth.any() and len(boxes) >= len(samples) // 2
    rows = [samples[i] for i in range(len(samples))] + [boxes[k] for k in range(len(boxes))]
    batch = torch.utils.data.default_collate(rows)
    # Predicting the target deltas reaches the person exactly; boxes on nobody score 0 whatever is predicted.
    np.testing.assert_allclose(refined_iou(batch["deltas"], batch, samples.spec).numpy(),
                               batch["has_truth"].numpy().astype(np.float32), atol=1e-5)
    keep = torch.zeros_like(batch["deltas"])  # no move: the proposal's own IoU with its truth
    got = refined_iou(keep, batch, samples.spec).numpy()
    prop, truth = batch["proposal"].numpy(), batch["truth"].numpy()
    has = batch["has_truth"].numpy()
    want = paired_iou(prop, truth) * has
    # A mirrored sample's deltas reach its truth mirrored about the window's centre (within a pixel of the
    # proposal's centre), so its IoU is the proposal's with that mirrored box, which for a small box is a few
    # points off the unmirrored one.
    window = batch["window"].numpy()
    centre = window[:, 0] + (window[:, 2] - 1) / 2
    mirrored = truth.copy()
    mirrored[:, 0], mirrored[:, 2] = 2 * centre - truth[:, 2], 2 * centre - truth[:, 0]
    want_mirrored = paired_iou(prop, mirrored) * has
    if augment:
        want = np.where(np.abs(got - want) <= np.abs(got - want_mirrored), want, want_mirrored)
    # The deltas' size changes are clamped at x e (max_log_size_change): a detector box over e times too tall or
    # wide cannot reach its truth, and its target is the nearest box it can reach (session 25's detector put one
    # such box on these frames). The others reach it.
    reachable = (np.abs(batch["deltas"].numpy()[:, 2:]) <= samples.spec.max_log_size_change).all(axis=1)
    assert reachable.mean() > 0.9
    np.testing.assert_allclose(got[reachable], want[reachable], atol=2e-3)  # float32 deltas


def load_spec(ckpt):
    from edgemesh.detect.box_refine_input import RefinerSpec

    return RefinerSpec.from_dict(ckpt["spec"])


def test_training_scores_the_val_boxes_and_the_quality_loss_falls(quality):
    model, ckpt = load_refiner(quality["ckpt"])
    row = ckpt["metrics"][-1]
    assert {"val_quality_auc", "val_quality_mae", "val_boxes_iou50", "val_iou50_all"} <= set(row)
    assert 0.0 <= row["val_quality_mae"] <= 1.0
    # Overfit a few samples' quality: the BCE against the refined IoU falls to the targets' own entropy (its
    # floor for soft targets; the deltas stay at zero here, so the targets stay put).
    spec = load_spec(ckpt)
    samples = RefinerSamples(quality["full"], "train", spec, augment=False)
    boxes = DetectorBoxSamples(samples, detector_boxes_path(quality["full"], "train"))
    batch = torch.utils.data.default_collate([samples[i] for i in range(6)] + [boxes[k] for k in range(6)])
    torch.manual_seed(0)
    net = BoxRefinerNet(TINY_Q)
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    losses = []
    for _ in range(60):
        deltas, logits = net.forward_both({m: batch[m] for m in ("rgb", "lidar", "ir")}, torch.ones(12, 3))
        target = refined_iou(deltas, batch, spec)
        loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, target)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
    t = target.clamp(1e-6, 1 - 1e-6)
    floor = float(-(t * t.log() + (1 - t) * (1 - t).log()).mean())
    assert losses[-1] - floor < 0.2 * (losses[0] - floor), (floor, losses[::10])


def test_the_grown_refiners_deltas_started_from_the_plain_one(quality):
    plain, _ = load_refiner(quality["plain"])
    grown, ckpt = load_refiner(quality["ckpt"])
    assert ckpt["train_config"]["init_checkpoint"] == str(quality["plain"]) and grown.cfg.quality_head
    with pytest.raises(ValueError, match="expected network config"):  # a start of another shape is refused
        cfg = RefinerTrainConfig(data_dir=str(quality["full"]), epochs=1, batch_size=8, threads=1,
                                 model=dataclasses.replace(TINY_Q, hidden=32), init_checkpoint=str(quality["plain"]))
        train_refiner(cfg, quality["root"] / "refused")


def test_the_export_gives_the_quality_and_the_runtime_reads_it(quality):
    model, _ = load_refiner(quality["ckpt"])
    runtime = BoxRefiner.from_manifest(quality["onnx"], intra_op_threads=1)
    assert runtime.has_quality and not BoxRefiner.from_manifest(quality["plain_onnx"], intra_op_threads=1).has_quality
    val = RefinerSamples(quality["full"], "val", runtime.spec, augment=False)
    a = val.arrays
    f, p = (int(v) for v in val.people[0])
    box = a["gt_box"][f, p][None] + np.array([[-3, 2, 4, -1], [20, -10, 30, 5]], np.float32)
    grids = FullResGrids(a["rgb"][f], a["lidar_depth_m"][f], a["ir"][f])
    boxes, q = runtime.refine(grids, EVERY, box)
    crops = refiner_crops(grids, refine_windows(box, runtime.spec), runtime.spec, ("rgb", "lidar", "ir"))
    with torch.no_grad():
        _, want = RefinerSubsetGraph(model, ("rgb", "lidar", "ir"))(*(torch.from_numpy(crops[m]) for m in crops))
    np.testing.assert_allclose(q, want.numpy(), atol=1e-4)
    assert q.shape == (2,) and ((q >= 0) & (q <= 1)).all()
    np.testing.assert_array_equal(boxes, runtime(grids, EVERY, box))
    empty_boxes, empty_q = runtime.refine(grids, EVERY, np.zeros((0, 4), np.float32))
    assert empty_boxes.shape == (0, 4) and empty_q.shape == (0,)


def test_the_learned_detector_mixes_the_quality_into_its_scores(quality):
    from edgemesh.detect.box_refine_input import full_res_grids

    rendered, rig, sensors, plain = lying_and_standing_at_night()
    refiner = BoxRefiner.from_manifest(quality["onnx"], intra_op_threads=1)
    params = dataclasses.replace(plain.params, refine_passes=1, score_threshold=0.0, rescore_min_score=0.0)
    unmixed = LearnedDetector(plain.pool, plain.spec, plain.rig, params, "fp32", refiner=refiner)
    assert not unmixed.rescores
    before = unmixed(**sensors)
    weighted = dataclasses.replace(params, refiner_score_weight=0.5)
    mixed = LearnedDetector(plain.pool, plain.spec, plain.rig, weighted, "fp32", refiner=refiner)
    assert mixed.rescores
    after = mixed(**sensors)
    d = rig_of(rig)
    grids = full_res_grids(rendered.rgb.image, rendered.lidar.points, rendered.ir.image, d.rgb_K, d.rgb_hw,
                           d.T_lidar_to_cam, d.ir_K, d.T_rgb_to_ir, plain.spec)
    subset, feed = plain.preprocess(rendered.rgb.image, rendered.lidar.points, rendered.ir.image)
    kept = plain.postprocess(*plain.inference(subset, feed), subset, 0.0)
    refined, q = refiner.refine(grids, EVERY, kept.box_xyxy)
    refined = np.clip(refined, -0.5, [639.5, 479.5] * 2)
    assert len(after) >= 1 and len(before) >= 1
    for box, score in zip(after.box_xyxy, after.score):  # each kept box is a refined one, scored by the mix
        k = int(np.argmin(np.abs(refined - box).max(axis=1)))
        np.testing.assert_allclose(refined[k], box, atol=1e-3)
        assert score == pytest.approx(float(mixed_score(kept.score[k:k + 1], q[k:k + 1], 0.5)[0]), abs=1e-5)
    assert not np.allclose(np.sort(after.score), np.sort(before.score)[:len(after)])
    # The threshold applies to the mixed score; peaks down to rescore_min_score get the chance.
    strict = dataclasses.replace(weighted, score_threshold=float(np.median(after.score)) + 1e-6)
    assert (LearnedDetector(plain.pool, plain.spec, plain.rig, strict, "fp32", refiner=refiner)(**sensors).score
            >= strict.score_threshold).all()
    # Without the read-out the weight changes nothing.
    no_q = BoxRefiner.from_manifest(quality["plain_onnx"], intra_op_threads=1)
    assert not LearnedDetector(plain.pool, plain.spec, plain.rig, weighted, "fp32", refiner=no_q).rescores


def test_eval_rescoring_needs_the_read_out(quality):
    from edgemesh_export.detector.dataset import load_split

    truth = load_split(quality["root"] / "grid", "val")
    with pytest.raises(ValueError, match="quality read-out"):
        FrameRefiner(quality["plain_onnx"], quality["full"], "val", DetectorInputSpec(), truth, intra_op_threads=1,
                     score_weight=0.5)
    scored = FrameRefiner(quality["onnx"], quality["full"], "val", DetectorInputSpec(), truth, intra_op_threads=1,
                          score_weight=0.5)
    boxes = np.array([[10, 10, 40, 80], [100, 100, 120, 110]], np.float32)
    out_b, out_s = scored(0, EVERY, boxes, np.array([0.9, 0.05], np.float32), 0.5)
    assert np.isclose(out_s, 0.05).sum() == 1  # below REFINE_MIN_SCORE: neither refined nor rescored
    assert not np.isclose(out_s, 0.9).any()  # the refined one was rescored
    # As the runtime (which refines only peaks >= min(score_threshold, rescore_min_score)): a fainter peak is
    # rescored for AP's ranking but held under the operating threshold, however good its quality.
    lenient = FrameRefiner(quality["onnx"], quality["full"], "val", DetectorInputSpec(), truth, intra_op_threads=1,
                           score_weight=1.0)
    faint = np.array([[10, 10, 40, 80]], np.float32)
    _, free = lenient(0, EVERY, faint, np.array([0.2], np.float32), 0.5)
    assert free[0] > 0  # its quality alone
    threshold = float(free[0]) / 2  # an operating threshold the quality would clear
    runtime = FrameRefiner(quality["onnx"], quality["full"], "val", DetectorInputSpec(), truth, intra_op_threads=1,
                           score_weight=1.0, keep_min_score=0.35, threshold=threshold)
    _, held = runtime(0, EVERY, faint, np.array([0.2], np.float32), 0.5)
    assert held[0] < threshold and held[0] == pytest.approx(threshold, abs=1e-6)
    _, strong = runtime(0, EVERY, faint, np.array([0.5], np.float32), 0.5)
    _, strong_free = lenient(0, EVERY, faint, np.array([0.5], np.float32), 0.5)
    assert strong[0] == strong_free[0]  # peaks the runtime rescores score as it scores them
    # The floor both use: the lower of the threshold and rescore_min_score.
    assert LearnedDetectorParams(score_threshold=0.4, rescore_min_score=0.35).rescore_floor == 0.35
    assert LearnedDetectorParams(score_threshold=0.3, rescore_min_score=0.35).rescore_floor == 0.3


def test_a_profile_turns_the_rescoring_on(quality):
    from edgemesh.runtime.calibration import Calibration
    from edgemesh.runtime.config import DetectorConfig, InferenceConfig
    from edgemesh.runtime.manifest import load_manifest
    from edgemesh.runtime.stages.onnx_detectors import build_onnx_detector

    calib = Calibration.load(DEFAULT_MODEL_DIR.parents[1] / "data" / "demo" / "calibration.yaml")
    for folder, weight, rescores in ((quality["onnx"], 0.5, True), (quality["onnx"], 0.0, False),
                                     (quality["plain_onnx"], 0.5, False)):
        config = DetectorConfig(box_refiner=True, box_refiner_dir=str(folder),
                                learned=LearnedDetectorParams(refiner_score_weight=weight))
        adapter, why = build_onnx_detector(config, calib, InferenceConfig(intra_op_threads=1),
                                           load_manifest(DEFAULT_MODEL_DIR))
        assert why is None and adapter.detector.rescores is rescores, (folder, weight)


def test_quality_only_training_keeps_every_other_weight(quality):
    own = dataclasses.replace(TINY_Q, quality_hidden=8)  # its own hidden layer on the frozen trunk
    cfg = RefinerTrainConfig(data_dir=str(quality["full"]), epochs=1, batch_size=8, warmup_steps=1, threads=1,
                             model=own, init_checkpoint=str(quality["plain"]), quality_only=True,
                             quality_boxes_per_epoch=16)
    grown, _ = load_refiner(train_refiner(cfg, quality["root"] / "quality_only"))
    plain, _ = load_refiner(quality["plain"])
    torch.manual_seed(cfg.seed)  # the read-out the trainer started from (its first draw after seeding)
    start = BoxRefinerNet(own).state_dict()
    for name, value in grown.state_dict().items():
        if name.startswith("quality."):
            continue
        assert torch.equal(value, plain.state_dict()[name]), name  # batch-norm statistics included
    assert grown.cfg.quality_hidden == 8
    assert all(not torch.equal(grown.state_dict()[k], start[k]) for k in start if k.startswith("quality."))
    with pytest.raises(ValueError, match="quality_only"):
        train_refiner(dataclasses.replace(cfg, model=TINY), quality["root"] / "refused_quality_only")


def test_training_and_the_figure_command_draw_the_quality_against_the_refined_iou(quality, tmp_path):
    import cv2

    from edgemesh_export.detector.refiner_quality_figure import main as figure_main
    from edgemesh_export.detector.refiner_train import QUALITY_FIGURE

    drawn = cv2.imread(str(quality["ckpt"].parent / QUALITY_FIGURE))  # refiner-train wrote it beside ckpt.pt
    assert drawn is not None and drawn.shape[0] > 200 and drawn.shape[1] > 400
    assert not (quality["plain"].parent / QUALITY_FIGURE).exists()  # no read-out, no figure
    out = tmp_path / "q.png"
    assert figure_main([str(quality["ckpt"]), "--data", str(quality["full"]), "--out", str(out)]) == 0
    assert cv2.imread(str(out)) is not None
    with pytest.raises(SystemExit, match="quality read-out"):
        figure_main([str(quality["plain"]), "--data", str(quality["full"]), "--out", str(tmp_path / "no.png")])


def test_eval_cli_takes_the_runtimes_rescore_floor(quality, tmp_path):
    """`detector eval --rescore-min-score` scores as a profile with that detector.learned.rescore_min_score would."""
    import json

    from edgemesh.cli.main import main

    args = ["detector", "eval", "--model", str(DEFAULT_MODEL_DIR), "--data", str(quality["root"] / "grid"), "--split",
            "val", "--precision", "fp32", "--subsets", "rgb+lidar", "--refiner", str(quality["onnx"]),
            "--full-res-data", str(quality["full"]), "--refiner-score-weight", "0.5", "--score-threshold", "0.4"]
    assert main(args + ["--out", str(tmp_path / "low"), "--rescore-min-score", "0.2"]) == 0
    report = json.loads((tmp_path / "low" / "metrics.json").read_text())
    assert report["box_refiner"]["keep_min_score"] == 0.2 and report["operating_threshold"] == 0.4
    assert "peaks scoring >= 0.2 can pass" in (tmp_path / "low" / "metrics.md").read_text()
    with pytest.raises(SystemExit, match="--rescore-min-score"):
        main(args + ["--out", str(tmp_path / "bad"), "--rescore-min-score", "-0.1"])
