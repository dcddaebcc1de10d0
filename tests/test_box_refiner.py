"""The box refiner: window geometry and crops (runtime code), a refiner trained for seconds on rendered
full-resolution frames, its ONNX export against PyTorch, the manifest checks, and the eval hook."""

from __future__ import annotations

import dataclasses
import shutil

import numpy as np
import pytest
import torch

from edgemesh.detect.box_refine import BoxRefiner
from edgemesh.detect.box_refine_input import (FullResGrids, RefinerSpec, apply_deltas, box_deltas, cut_window,
                                              lidar_window, refine_windows, refiner_crops)
from edgemesh.detect.learned_input import DetectorInputSpec
from edgemesh.errors import ManifestError
from edgemesh.modality import Modality
from edgemesh_export.detector.data import DetectorDataConfig, write_detector_data
from edgemesh_export.detector.refiner_data import ProposalJitter, RefinerSamples, jitter_boxes
from edgemesh_export.detector.refiner_eval import FrameRefiner
from edgemesh_export.detector.refiner_export import export_refiner
from edgemesh_export.detector.refiner_network import BoxRefinerNet, RefinerNetConfig, RefinerSubsetGraph
from edgemesh_export.detector.refiner_train import RefinerTrainConfig, load_refiner, refiner_loss, train_refiner

FULL_RES = DetectorInputSpec(input_hw=(480, 640))
TINY = RefinerNetConfig(crop_px=32, stem_channels=(8, 8), trunk_channels=(8, 16), hidden=16)


def test_deltas_round_trip_and_windows_hold_their_boxes():
    spec = RefinerSpec()
    boxes = np.array([[100, 200, 160, 215], [0, 0, 20, 50], [600, 400, 639, 479]], np.float32)
    truth = np.array([[95, 196, 170, 221], [2, 3, 25, 60], [590, 380, 639, 470]], np.float32)
    win = refine_windows(boxes, spec)
    assert (win[:, 2] >= spec.min_side_px).all()
    assert (win[:, 0] <= boxes[:, 0]).all() and (win[:, 0] + win[:, 2] >= boxes[:, 2]).all()
    assert (win[:, 1] <= boxes[:, 1]).all() and (win[:, 1] + win[:, 3] >= boxes[:, 3]).all()
    assert (win[:, 2] == win[:, 3]).all()  # square: the committed refiner's windows
    np.testing.assert_allclose(apply_deltas(boxes, box_deltas(boxes, truth, win), win, spec), truth, atol=1e-3)
    big = np.array([[0.0, 0.0, 0.0, 5.0]], np.float32)  # a size change past the clamp stops at e^1
    moved = apply_deltas(boxes[:1], big, win[:1], spec)
    assert moved[0, 3] - moved[0, 1] == pytest.approx(15 * np.e, rel=1e-4)


def test_windows_pad_outside_the_image_and_lidar_keeps_its_returns():
    image = np.full((10, 10), 7, np.uint8)
    crop = cut_window(image, np.array([-5, -5, 10, 10]), 10, 128)
    assert crop[0, 0] == 128 and crop[9, 9] == 7
    depth = np.zeros((40, 40), np.float32)
    depth[10, 10] = 8.0  # one return at the log reference depth: value 0, validity 1
    depth[20, 20] = 64.0  # log(64 / 8) / log(8) = 1
    maps = lidar_window(depth, np.array([0, 0, 40, 40]), 20, FULL_RES)  # shrunk 2x: each return averaged over 2x2
    assert maps.shape == (2, 20, 20)
    assert maps[1].sum() == pytest.approx(0.5, rel=1e-5) and maps[0].max() == pytest.approx(0.25, rel=1e-5)


def test_wide_boxes_get_wide_windows_with_an_aspect_limit_and_deltas_use_each_axis_side():
    boxes = np.array([[100, 200, 160, 215], [300, 100, 320, 190], [10, 10, 40, 40]], np.float32)  # 4:1, 1:4.5, 1:1
    square = refine_windows(boxes, RefinerSpec())
    np.testing.assert_array_equal(square[:, 2:], [[120, 120], [180, 180], [60, 60]])
    wide = refine_windows(boxes, RefinerSpec(max_window_aspect=2.0))
    np.testing.assert_array_equal(wide[:, 2:], [[120, 60], [90, 180], [60, 60]])  # the shorter axis >= longer / 2
    assert (wide[:, 0] <= boxes[:, 0]).all() and (wide[:, 0] + wide[:, 2] >= boxes[:, 2]).all()
    assert (wide[:, 1] <= boxes[:, 1]).all() and (wide[:, 1] + wide[:, 3] >= boxes[:, 3]).all()
    truth = boxes + np.array([[3, 2, 3, 4]], np.float32)
    d = box_deltas(boxes, truth, wide)
    assert d[0, 1] == pytest.approx(3.0 / 60) and d[0, 0] == pytest.approx(3.0 / 120)  # y shift over the 60-px side
    np.testing.assert_allclose(apply_deltas(boxes, d, wide, RefinerSpec(max_window_aspect=2.0)), truth, atol=1e-3)
    image = np.arange(480 * 640, dtype=np.float32).reshape(480, 640)
    crop = cut_window(image, wide[0], 64, 0.0)  # the 120 x 60 window resized to the network's 64 x 64
    assert crop.shape == (64, 64)
    assert RefinerSpec.from_dict({k: v for k, v in RefinerSpec().to_dict().items() if k != "max_window_aspect"}) \
        == RefinerSpec()  # an export from before the field reads square
    with pytest.raises(ManifestError, match="expected max_window_aspect >= 1"):
        RefinerSpec(max_window_aspect=0.5)


def test_crops_have_the_network_shapes_for_any_subset():
    rng = np.random.default_rng(0)
    grids = FullResGrids(rng.integers(0, 255, (480, 640, 3), dtype=np.uint8), np.zeros((480, 640), np.float16),
                         rng.integers(0, 255, (480, 640), dtype=np.uint8))
    spec = RefinerSpec(crop_px=32)
    win = refine_windows(np.array([[10, 20, 50, 200], [300, 300, 400, 330]], np.float32), spec)
    crops = refiner_crops(grids, win, spec, ("rgb", "ir"))
    assert sorted(crops) == ["ir", "rgb"] and crops["rgb"].shape == (2, 3, 32, 32) and crops["ir"].shape == (2, 1, 32, 32)
    assert all(c.dtype == np.float32 for c in crops.values())


def test_jittered_proposals_spread_as_configured():
    truth = np.tile(np.array([[100, 100, 200, 140]], np.float32), (4000, 1))
    prop = jitter_boxes(truth, np.random.default_rng(0), ProposalJitter(0.1, 0.3))
    log_h = np.log((prop[:, 3] - prop[:, 1]) / 40)
    assert abs(log_h.mean()) < 0.02 and 0.26 < log_h.std() < 0.32
    centre_x = (prop[:, 0] + prop[:, 2]) / 2 - 150
    assert 8 < centre_x.std() < 11  # 0.1 of the 100-px width


@pytest.fixture(scope="module")
def refiner(tmp_path_factory):
    root = tmp_path_factory.mktemp("refiner")
    data = root / "data"
    write_detector_data(data, DetectorDataConfig(frames=10, val_fraction=0.2, test_fraction=0.2, shard_size=5,
                                                 workers=1, progress=False, spec=FULL_RES))
    cfg = RefinerTrainConfig(data_dir=str(data), epochs=2, batch_size=4, warmup_steps=1, threads=1, model=TINY)
    ckpt = train_refiner(cfg, root / "run")
    out = export_refiner(ckpt, root / "onnx", data, measure_latency=False)
    return {"root": root, "data": data, "ckpt": ckpt, "onnx": out, "cfg": cfg}


def test_the_loss_falls_when_overfitting_a_few_people(refiner):
    model, ckpt = load_refiner(refiner["ckpt"])
    spec = RefinerSpec.from_dict(ckpt["spec"])
    batch = torch.utils.data.default_collate(list(RefinerSamples(refiner["data"], "train", spec, augment=False)))
    torch.manual_seed(0)
    net = BoxRefinerNet(TINY)
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    scale = torch.tensor(TINY.delta_scale)
    losses = []
    for _ in range(60):
        loss = refiner_loss(net({m: batch[m] for m in ("rgb", "lidar", "ir")}, torch.ones(len(batch["rgb"]), 3)),
                            batch["deltas"], scale, 0.5)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
    assert losses[-1] < 0.3 * losses[0], losses[::10]
    assert [row["epoch"] for row in ckpt["metrics"]] == [1, 2] and "val_iou50_all" in ckpt["metrics"][-1]


def test_every_subset_graph_equals_pytorch_and_the_runtime_refines_with_it(refiner):
    model, ckpt = load_refiner(refiner["ckpt"])
    assert ckpt["spec"]["crop_px"] == 32
    runtime = BoxRefiner.from_manifest(refiner["onnx"], intra_op_threads=1)
    assert len(runtime.subsets()) == 7
    val = RefinerSamples(refiner["data"], "val", runtime.spec, augment=False)
    a = val.arrays
    f, p = (int(v) for v in val.people[0])
    box = a["gt_box"][f, p][None] + np.array([[-3, 2, 4, -1]], np.float32)
    for subset in runtime.subsets():
        names = tuple(m.value for m in subset)
        grids = FullResGrids(a["rgb"][f] if "rgb" in names else None,
                             a["lidar_depth_m"][f] if "lidar" in names else None, a["ir"][f] if "ir" in names else None)
        got = runtime(grids, subset, box)
        win = refine_windows(box, runtime.spec)
        crops = refiner_crops(grids, win, runtime.spec, names)
        with torch.no_grad():
            deltas = RefinerSubsetGraph(model, names)(*(torch.from_numpy(crops[m]) for m in names)).numpy()
        np.testing.assert_allclose(got, apply_deltas(box, deltas, win, runtime.spec), atol=1e-3)
    assert runtime(grids, subset, np.zeros((0, 4), np.float32)).shape == (0, 4)


def test_a_tampered_refiner_export_is_refused(refiner, tmp_path):
    bad = tmp_path / "bad"
    shutil.copytree(refiner["onnx"], bad)
    manifest = (bad / "manifest.yaml").read_text()
    (bad / "manifest.yaml").write_text(manifest.replace("context: 2.0", "context: 3.0"))
    runtime = BoxRefiner.from_manifest(bad, intra_op_threads=1)
    grids = FullResGrids(np.zeros((480, 640, 3), np.uint8), None, None)
    with pytest.raises(ManifestError, match="box_refiner"):
        runtime(grids, (Modality.RGB,), np.array([[10, 10, 50, 90]], np.float32))
    weights = bad / "weights.bin"
    data = bytearray(weights.read_bytes())
    data[100] ^= 0xFF
    weights.write_bytes(bytes(data))
    with pytest.raises(ManifestError, match="sha256"):
        BoxRefiner.from_manifest(bad, intra_op_threads=1).pool.graph((Modality.RGB,), "fp32")


def test_eval_refuses_full_res_frames_of_other_scenes(refiner):
    truth = {"gt_box": np.zeros((2, 6, 4), np.float32), "gt_valid": np.zeros((2, 6), bool)}
    with pytest.raises(ValueError, match="not the scored frames"):
        FrameRefiner(refiner["onnx"], refiner["data"], "test", DetectorInputSpec(), truth, intra_op_threads=1)


def test_untrained_refiner_keeps_the_box():
    net = BoxRefinerNet(TINY)
    x = {m: torch.randn(3, c, 32, 32) for m, c in (("rgb", 3), ("lidar", 2), ("ir", 1))}
    assert torch.equal(net(x, torch.ones(3, 3)), torch.zeros(3, 4))


def test_the_learned_detector_refines_its_kept_boxes(refiner):
    from detector_fixtures import lying_and_standing_at_night, rig_of
    from edgemesh.detect.box_refine_input import full_res_grids
    from edgemesh.detect.learned import LearnedDetector

    rendered, rig, sensors, plain = lying_and_standing_at_night()
    runtime = BoxRefiner.from_manifest(refiner["onnx"], intra_op_threads=1)
    before = plain(**sensors)
    assert len(before) >= 1
    d = rig_of(rig)
    grids = full_res_grids(rendered.rgb.image, rendered.lidar.points, rendered.ir.image, d.rgb_K, d.rgb_hw,
                           d.T_lidar_to_cam, d.ir_K, d.T_rgb_to_ir, plain.spec)
    want = before.box_xyxy
    for passes in (1, 2):  # each pass refines the last one's boxes, in windows cut around them
        want = np.clip(runtime(grids, (Modality.RGB, Modality.LIDAR, Modality.IR), want), -0.5, [639.5, 479.5] * 2)
        params = dataclasses.replace(plain.params, refine_passes=passes)
        after = LearnedDetector(plain.pool, plain.spec, plain.rig, params, "fp32", refiner=runtime)(**sensors)
        assert len(after) <= len(before)
        np.testing.assert_allclose(after.box_xyxy, want[:len(after)], atol=1e-3, err_msg=f"{passes} passes")
        assert not np.allclose(after.box_xyxy, before.box_xyxy[:len(after)])  # the trained read-out moved them


def test_a_pipeline_config_turns_the_refiner_on(refiner):
    from edgemesh.runtime.config import DetectorConfig, InferenceConfig
    from edgemesh.runtime.stages.onnx_detectors import build_onnx_detector
    from edgemesh.runtime.manifest import load_manifest
    from detector_fixtures import DEFAULT_MODEL_DIR
    from edgemesh.runtime.calibration import Calibration

    calib = Calibration.load(DEFAULT_MODEL_DIR.parents[1] / "data" / "demo" / "calibration.yaml")
    adapter, why = build_onnx_detector(DetectorConfig(box_refiner=True, box_refiner_dir=str(refiner["onnx"])), calib,
                                       InferenceConfig(intra_op_threads=1), load_manifest(DEFAULT_MODEL_DIR))
    assert why is None and adapter.detector.refiner is not None and len(adapter.detector.refiner.subsets()) == 7
    # Its sessions follow inference.allow_spinning like the detector's (busy-waiting workers slow the loop).
    for pool in (adapter.detector.pool, adapter.detector.refiner.pool):
        options = pool._options()
        assert options.get_session_config_entry("session.intra_op.allow_spinning") == "0"


def test_crops_from_the_windows_rectangle_equal_crops_from_the_whole_grid():
    from detector_fixtures import placed_frame, rig_of
    from edgemesh.body import load_body_model
    from edgemesh.detect.box_refine_input import full_res_grids, windows_roi

    rendered, rig = placed_frame(load_body_model(), [("lying_side", 11.0, 0.5, 0.4)], night=False, seed=2)
    d = rig_of(rig)
    args = (rendered.rgb.image, rendered.lidar.points, rendered.ir.image, d.rgb_K, d.rgb_hw, d.T_lidar_to_cam, d.ir_K,
            d.T_rgb_to_ir, FULL_RES)
    spec = RefinerSpec()
    win = refine_windows(np.array([[250, 260, 330, 285], [600, 300, 639, 479]], np.float32), spec)
    roi = windows_roi(win, d.rgb_hw)
    assert roi[2] == 640 and roi[3] == 480 and roi[0] > 0
    whole, part = full_res_grids(*args), full_res_grids(*args, roi=roi)
    assert part.ir.shape == (roi[3] - roi[1], roi[2] - roi[0]) and (part.lidar_depth_m > 0).any()
    names = ("rgb", "lidar", "ir")
    for k, v in refiner_crops(whole, win, spec, names).items():
        np.testing.assert_array_equal(refiner_crops(part, win, spec, names)[k], v)


def test_the_shipped_refiner_configs_load_and_the_fine_tune_starts_from_the_first_run(tmp_path):
    from pathlib import Path

    from edgemesh_export.detector.refiner_train import load_refiner_train_config

    folder = Path(__file__).parents[1] / "export" / "configs"
    first = load_refiner_train_config(folder / "box_refiner.yaml")
    fine = load_refiner_train_config(folder / "box_refiner_fine.yaml")
    assert first.model == fine.model and fine.init_checkpoint == "runs/box_refiner/ckpt.pt" and fine.fine_fraction > 0
    with pytest.raises(Exception, match="unknown keys"):
        (tmp_path / "bad.yaml").write_text("epochz: 3\n")
        load_refiner_train_config(tmp_path / "bad.yaml")


@pytest.mark.parametrize("name, start, aspect", [("box_refiner_round2.yaml", "box_refiner", 1.0),
                                                ("box_refiner_wide.yaml", "box_refiner", 2.0),
                                                ("box_refiner_wide_more.yaml", "box_refiner_wide", 2.0),
                                                ("box_refiner_far_lying.yaml", "box_refiner_wide_more", 2.0),
                                                ("box_refiner_far_lying2.yaml", "box_refiner_far_lying", 2.0),
                                                ("box_refiner_all_folders.yaml", "box_refiner_far_lying", 2.0)])
def test_the_whole_refiner_fine_tunes_fit_the_committed_refiners_network(name, start, aspect):
    """Sessions 26's, 30's, 31's, 32's (two) and 33's whole-refiner fine-tunes start from a committed checkpoint; a config whose
    model block differed from that checkpoint's network would fail at its first step."""
    from detector_fixtures import REPO
    from edgemesh.detect.box_refine_input import DetectorInputSpec
    from edgemesh_export.detector.refiner_train import load_refiner_train_config

    cfg = load_refiner_train_config(REPO / "export" / "configs" / name)
    committed, _ = load_refiner(REPO / "export" / "checkpoints" / start / "ckpt.pt")
    assert cfg.init_checkpoint == f"export/checkpoints/{start}/ckpt.pt"
    assert cfg.model == committed.cfg and cfg.model.quality_head
    assert not cfg.quality_only and cfg.detector_fraction > 0
    assert cfg.spec(DetectorInputSpec()).max_window_aspect == aspect


@pytest.mark.parametrize("aspect", [1.0, 2.0])
def test_a_mirrored_training_sample_reaches_the_mirrored_truth_in_any_window(aspect):
    from edgemesh_export.detector.refiner_data import crop_sample

    rng = np.random.default_rng(3)
    arrays = {"rgb": rng.integers(0, 255, (1, 480, 640, 3), dtype=np.uint8),
              "lidar_depth_m": np.zeros((1, 480, 640), np.float32), "ir": rng.integers(0, 255, (1, 480, 640), np.uint8)}
    spec = RefinerSpec(max_window_aspect=aspect)
    proposal = np.array([[203.0, 301.0, 281.0, 322.0]], np.float32)  # a lying person's wide box, off the truth
    truth = np.array([[195.0, 296.0, 290.0, 319.0]], np.float32)
    available = np.ones(3, bool)
    plain = crop_sample(arrays, 0, proposal, truth, spec, available, False, 0, person=True)
    flipped = crop_sample(arrays, 0, proposal, truth, spec, available, True, 0, person=True)
    np.testing.assert_array_equal(flipped["rgb"].numpy(), plain["rgb"].numpy()[..., ::-1])
    window = plain["window"].numpy()
    assert (window[2] > window[3]) == (aspect > 1)  # a wide window for the wide box where the spec allows it
    reached = apply_deltas(proposal, plain["deltas"].numpy()[None], window[None], spec)
    np.testing.assert_allclose(reached, truth, atol=1e-3)
    # The network sees the mirrored crop with the proposal at its centre, as in the plain one; its deltas, applied
    # to the proposal as stored, reach the truth mirrored about the window's centre column (refined_iou's reading).
    centre = window[0] + (window[2] - 1) / 2
    mirrored_truth = np.stack([2 * centre - truth[:, 2], truth[:, 1], 2 * centre - truth[:, 0], truth[:, 3]], axis=1)
    reached_m = apply_deltas(proposal, flipped["deltas"].numpy()[None], window[None], spec)
    np.testing.assert_allclose(reached_m, mirrored_truth, atol=1e-3)


def test_the_pipelines_depth_image_gives_the_refiner_the_lidar_it_would_project():
    from detector_fixtures import placed_frame, rig_of
    from edgemesh.body import load_body_model
    from edgemesh.detect.box_refine_input import full_res_grids, windows_roi
    from edgemesh.detect.camera import CameraView
    from edgemesh.runtime.stages.depth import lidar_in_camera

    rendered, rig = placed_frame(load_body_model(), [("lying_supine", 9.0, 0.0, 0.2)], night=True, seed=3)
    d = rig_of(rig)
    view = CameraView(Modality.RGB, d.rgb_K, d.rgb_hw[1], d.rgb_hw[0], d.T_lidar_to_cam)
    stage_depth = lidar_in_camera(rendered.lidar.points, view).depth.depth_m  # what the depth stage hands on
    win = refine_windows(np.array([[200, 250, 420, 300]], np.float32), RefinerSpec())
    roi = windows_roi(win, d.rgb_hw)
    args = (None, rendered.lidar.points, None, d.rgb_K, d.rgb_hw, d.T_lidar_to_cam, d.ir_K, d.T_rgb_to_ir, FULL_RES, roi)
    own, reused = full_res_grids(*args), full_res_grids(*args, lidar_depth_m=stage_depth)
    assert (own.lidar_depth_m > 0).sum() > 50
    np.testing.assert_array_equal(own.lidar_depth_m > 0, reused.lidar_depth_m > 0)
    np.testing.assert_allclose(own.lidar_depth_m, reused.lidar_depth_m, atol=1e-4)


def test_the_refiner_runs_on_a_frame_without_rgb(refiner):
    from detector_fixtures import DEFAULT_MODEL_DIR, placed_frame, rig_of
    from edgemesh.body import load_body_model
    from edgemesh.detect.learned import LearnedDetector, LearnedDetectorParams

    rendered, rig = placed_frame(load_body_model(), [("standing", 8.0, 0.0, 0.0)], night=True, seed=5)
    plain = LearnedDetector.from_manifest(DEFAULT_MODEL_DIR, rig_of(rig), LearnedDetectorParams(score_threshold=0.1),
                                          precision="fp32")
    refined = LearnedDetector(plain.pool, plain.spec, plain.rig, plain.params, "fp32",
                              refiner=BoxRefiner.from_manifest(refiner["onnx"], intra_op_threads=1))
    before = plain(points=rendered.lidar.points, ir=rendered.ir.image)
    after = refined(points=rendered.lidar.points, ir=rendered.ir.image)
    assert len(before) >= 1 and 1 <= len(after) <= len(before) and after.modality is Modality.LIDAR


def test_frames_on_disk_give_the_same_samples_and_follow_their_shards(refiner, tmp_path):
    """The memory-mapped images (frames_on_disk) are the shards' own: the same samples as frames held in memory; a
    changed shard rewrites the copies, and a training run reads them."""
    data = tmp_path / "data"
    shutil.copytree(refiner["data"], data)
    spec = RefinerSpec.from_dict(torch.load(refiner["ckpt"], weights_only=True)["spec"])
    held = RefinerSamples(data, "train", spec, augment=True, seed=3)
    mapped = RefinerSamples(data, "train", spec, augment=True, seed=3, frames_on_disk=True)
    assert isinstance(mapped.arrays["rgb"], np.memmap) and not isinstance(held.arrays["rgb"], np.memmap)
    for i in range(len(held)):
        a, b = held[i], mapped[i]
        assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    shard = sorted((data / "train").glob("shard_*.npz"))[0]
    z = dict(np.load(shard))
    z["rgb"] = 255 - z["rgb"]
    np.savez(shard, **z)
    again = RefinerSamples(data, "train", spec, augment=False, frames_on_disk=True)
    np.testing.assert_array_equal(again.arrays["rgb"][: len(z["rgb"])], z["rgb"])
    cfg = dataclasses.replace(refiner["cfg"], data_dir=str(data), epochs=1, frames_on_disk=True)
    ckpt = torch.load(train_refiner(cfg, tmp_path / "run"), weights_only=True)
    assert ckpt["train_config"]["frames_on_disk"] and len(ckpt["metrics"]) == 1
