"""The learned detector's zoom windows (edgemesh.detect.zoom): far people on full-resolution windows of the
horizon band, found by the committed zoom export and merged with the main graph's peaks."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from detector_fixtures import DEFAULT_MODEL_DIR, placed_frame, rig_of
from edgemesh.detect.box_refine_input import full_res_grids
from edgemesh.detect.learned import LearnedDetector, LearnedDetectorParams, detector_spec, voted_peaks
from edgemesh.detect.learned_input import network_inputs
from edgemesh.detect.types import iou_matrix
from edgemesh.detect.zoom import ZoomParams, ZoomWindows, band_roi, fuse_partners, merge_zoom_peaks, window_origins
from edgemesh.modality import Modality
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import load_manifest

ZOOM_DIR = DEFAULT_MODEL_DIR.parent / "detector_zoom"
RGB_LIDAR = (Modality.RGB, Modality.LIDAR)
PARAMS = LearnedDetectorParams(box_vote_radius=1)


def _detector(root, rig, params=PARAMS) -> LearnedDetector:
    manifest = load_manifest(root)
    return LearnedDetector(GraphPool(manifest, intra_op_threads=1, task="detector"), detector_spec(manifest), rig,
                           params, "fp32")


@pytest.fixture(scope="module")
def far_frame():
    from edgemesh.body import load_body_model

    # a casualty lying 21 m ahead at night (10 px tall on the main grid) and one standing 6 m ahead
    rendered, rig = placed_frame(load_body_model(), [("lying_supine", 21.0, -1.0, 0.3), ("standing", 6.0, 1.5, 0.0)],
                                 night=True, seed=4)
    return rendered, rig_of(rig)


def test_windows_spread_across_the_band_and_vanish_on_small_images():
    p = ZoomParams()
    assert window_origins((480, 640), (240, 320), p) == [(0, 60), (160, 60), (320, 60)]
    assert band_roi(window_origins((480, 640), (240, 320), p), (240, 320)) == (0, 60, 640, 300)
    assert window_origins((480, 640), (240, 320), dataclasses.replace(p, windows=1)) == [(160, 60)]
    assert window_origins((480, 640), (240, 320), dataclasses.replace(p, band_top=0.9)) == [(0, 240), (160, 240), (320, 240)]
    assert window_origins((720, 1280), (240, 320), dataclasses.replace(p, windows=2)) == [(0, 90), (960, 90)]
    assert window_origins((200, 640), (240, 320), p) == [] and window_origins((480, 300), (240, 320), p) == []
    assert window_origins((480, 640), (240, 640), p) == [(0, 60)]  # a graph as wide as the image runs once


def test_zoom_peaks_are_each_windows_graph_peaks_moved_into_the_image(far_frame):
    rendered, rig = far_frame
    zoom = ZoomWindows(_detector(ZOOM_DIR, rig), ZoomParams(enabled=True, edge_margin_px=None))  # cut boxes too
    sensors = (rendered.rgb.image, rendered.lidar.points, rendered.ir.image, rig.rgb_K, rig.rgb_hw, rig.T_lidar_to_cam,
               rig.ir_K, rig.T_rgb_to_ir, zoom.detector.spec)
    boxes, scores = zoom.peaks(RGB_LIDAR, full_res_grids(*sensors, roi=zoom.roi))
    whole = full_res_grids(*sensors)  # the whole image at scale 1, cut here window by window
    pool, block = zoom.detector.pool, zoom.detector.pool.manifest.raw["detector"]
    want_b, want_s = [], []
    wh, ww = zoom.window_hw
    for x0, y0 in zoom.origins:
        feed = network_inputs(whole.rgb[y0:y0 + wh, x0:x0 + ww], whole.lidar_depth_m[y0:y0 + wh, x0:x0 + ww],
                              None, zoom.detector.spec, zoom.detector.norm)
        b, s = voted_peaks(pool.run(RGB_LIDAR, "fp32", feed)["head_maps"], block, 32, PARAMS)
        c = (b[:, :2] + b[:, 2:]) / 2
        inside = (c[:, 0] >= 0) & (c[:, 0] < ww) & (c[:, 1] >= 0) & (c[:, 1] < wh)
        want_b.append(b[inside] + [x0, y0, x0, y0])
        want_s.append(s[inside])
    np.testing.assert_allclose(boxes, np.concatenate(want_b), atol=1e-3)
    np.testing.assert_allclose(scores, np.concatenate(want_s), atol=1e-5)
    centre_y = (boxes[:, 1] + boxes[:, 3]) / 2
    assert ((centre_y >= 60) & (centre_y < 300)).all() and len(boxes) >= 16


def test_boxes_the_band_cuts_are_left_to_the_main_graph(far_frame):
    _, rig = far_frame
    zoom = ZoomWindows(_detector(ZOOM_DIR, rig), ZoomParams(enabled=True))
    wh, ww = zoom.window_hw
    boxes = np.array([[10, 20, 30, 60],  # well inside the window
                      [10, -0.5, 30, 40], [10, 200, 30, wh - 1.0],  # cut by the band's top, by its bottom
                      [-0.5, 20, 30, 60], [ww - 20, 20, ww - 0.5, 60]], np.float32)  # at the image's left / right
    x0, y0 = zoom.origins[0]
    assert y0 > 0 and y0 + wh < rig.rgb_hw[0]
    inner = ww < rig.rgb_hw[1]  # a window narrower than the image has an edge inside it on the right
    assert zoom._whole(boxes, x0, y0).tolist() == [True, False, False, True, not inner]
    loose = ZoomWindows(zoom.detector, ZoomParams(enabled=True, edge_margin_px=None))
    assert loose._whole(boxes, x0, y0).all()


def test_the_zoom_windows_find_the_far_casualty_and_keep_the_near_one(far_frame):
    rendered, rig = far_frame
    sensors = {"rgb": rendered.rgb.image, "points": rendered.lidar.points}
    plain, with_zoom = _detector(DEFAULT_MODEL_DIR, rig), _detector(DEFAULT_MODEL_DIR, rig)
    with_zoom.zoom = ZoomWindows(_detector(ZOOM_DIR, rig), ZoomParams(enabled=True))
    far, near = (np.array(p["rgb"]["box_xyxy"], np.float32) for p in rendered.people)
    assert (with_zoom.grid.boxes_to_grid(far[None])[0, 3] - with_zoom.grid.boxes_to_grid(far[None])[0, 1]) < 14
    _, main = plain.candidates(**sensors)
    _, both = with_zoom.candidates(**sensors)
    zb, zs = with_zoom.zoom.peaks(RGB_LIDAR, full_res_grids(
        rendered.rgb.image, rendered.lidar.points, None, rig.rgb_K, rig.rgb_hw, rig.T_lidar_to_cam, rig.ir_K,
        rig.T_rgb_to_ir, with_zoom.spec, roi=with_zoom.zoom.roi))
    on_far = zs[iou_matrix(far[None], zb)[0] >= 0.5]
    assert len(on_far) and on_far.max() * ZoomParams().score_factor >= PARAMS.score_threshold  # the zoom graph has it
    assert iou_matrix(far[None], both.box_xyxy).max() >= 0.5
    for found in (main, both):  # the main graph's near casualty stays
        assert iou_matrix(near[None], found.box_xyxy).max() >= 0.5
    assert len(both.score) >= len(main.score)


def _same(a, b) -> None:
    np.testing.assert_allclose(a, b, rtol=1e-6, atol=1e-5)


MAIN_B = np.array([[10, 10, 20, 50], [100, 20, 110, 60], [11, 11, 21, 51]], np.float32)  # the third: a duplicate
MAIN_S = np.array([0.6, 0.3, 0.2], np.float32)
ZOOM_B = np.array([[12, 10, 22, 50], [200, 30, 240, 40], [300, 10, 320, 80], [13, 10, 23, 50]], np.float32)
ZOOM_S = np.array([0.9, 0.5, 0.7, 0.4], np.float32)  # on the first main peak (twice), a short one, a tall one


def test_fusing_averages_the_boxes_both_graphs_put_on_a_person_and_adds_the_rest():
    identity = lambda b: b  # noqa: E731 (zoom boxes already in grid px)
    boxes, scores = merge_zoom_peaks(MAIN_B, MAIN_S, ZOOM_B, ZOOM_S, identity, ZoomParams(enabled=True))
    # the duplicates of each side go (NMS), the first main peak fuses with the better zoom peak on it
    _same(boxes[0], (0.6 * MAIN_B[0] + 0.9 * ZOOM_B[0]) / 1.5)
    _same(scores[:2], [0.6, 0.3])  # the main graph's scores
    mean = merge_zoom_peaks(MAIN_B, MAIN_S, ZOOM_B, ZOOM_S, identity, ZoomParams(enabled=True, fused_score="mean"))
    _same(mean[0], boxes)
    _same(mean[1][:2], [0.75, 0.3])  # the fused peak scores the mean of the two
    _same(boxes[1], MAIN_B[1])
    f = ZoomParams().score_factor
    _same(scores[2:], [0.7 * f, 0.5 * f])  # the zoom peaks on nobody the main graph found, scaled
    _same(boxes[2:], ZOOM_B[[2, 1]])
    capped = merge_zoom_peaks(MAIN_B, MAIN_S, ZOOM_B, ZOOM_S, identity, ZoomParams(enabled=True, max_grid_height_px=14))
    _same(capped[0], boxes[[0, 1, 3]])  # the tall unfused zoom peak left out, the fusion kept
    none = merge_zoom_peaks(MAIN_B, MAIN_S, ZOOM_B[:0], ZOOM_S[:0], identity, ZoomParams(enabled=True))
    _same(none[0], MAIN_B[:2])
    _same(none[1], MAIN_S[:2])


def test_adding_keeps_every_peak_of_both_and_scales_the_short_zoom_ones():
    params = ZoomParams(enabled=True, merge="add", max_grid_height_px=14)
    boxes, scores = merge_zoom_peaks(MAIN_B, MAIN_S, ZOOM_B, ZOOM_S, lambda b: b, params)
    _same(boxes, np.concatenate([MAIN_B, ZOOM_B[[1]]]))
    _same(scores, np.concatenate([MAIN_S, [0.5 * params.score_factor]]))


def test_fuse_partners_take_each_main_peak_once_best_zoom_score_first():
    zoom = np.array([[0, 0, 10, 10], [1, 0, 11, 10], [50, 50, 60, 60]], np.float32)
    main = np.array([[0, 0, 10, 10], [49, 49, 61, 61]], np.float32)
    assert fuse_partners(zoom, np.array([0.2, 0.9, 0.5]), main, 0.5).tolist() == [-1, 0, 1]
    assert fuse_partners(zoom, np.array([0.2, 0.9, 0.5]), main, 0.9).tolist() == [0, -1, -1]  # only exact overlaps
    assert fuse_partners(zoom, np.zeros(3), main[:0], 0.5).tolist() == [-1, -1, -1]


def test_zero_score_factor_changes_nothing_above_the_threshold_when_adding(far_frame):
    rendered, rig = far_frame
    sensors = {"rgb": rendered.rgb.image, "points": rendered.lidar.points, "ir": rendered.ir.image}
    plain = _detector(DEFAULT_MODEL_DIR, rig)
    silent = _detector(DEFAULT_MODEL_DIR, rig)
    silent.zoom = ZoomWindows(_detector(ZOOM_DIR, rig), ZoomParams(enabled=True, merge="add", score_factor=0.0))
    a, b = plain(**sensors), silent(**sensors)
    np.testing.assert_allclose(a.box_xyxy, b.box_xyxy, atol=1e-4)
    np.testing.assert_allclose(a.score, b.score, atol=1e-6)


def test_a_runtime_config_turns_the_zoom_on_and_the_pipeline_runs_it():
    from edgemesh.runtime.calibration import Calibration
    from edgemesh.runtime.config import DetectorConfig, InferenceConfig, load_runtime_config
    from edgemesh.runtime.pipeline import Pipeline
    from edgemesh.runtime.sources import RecordingSource
    from edgemesh.runtime.stages.onnx_detectors import build_onnx_detector

    demo = DEFAULT_MODEL_DIR.parents[1] / "data" / "demo"
    calib = Calibration.load(demo / "calibration.yaml")
    adapter, why = build_onnx_detector(DetectorConfig(zoom=ZoomParams(enabled=True)), calib,
                                       InferenceConfig(intra_op_threads=1), load_manifest(DEFAULT_MODEL_DIR))
    zoom = adapter.detector.zoom  # the committed export's windows: three 320 wide, or the whole band at 640
    assert why is None and zoom.origins == {320: [(0, 60), (160, 60), (320, 60)], 640: [(0, 60)]}[zoom.window_hw[1]]
    assert adapter.detector.zoom.detector.pool._options().get_session_config_entry(
        "session.intra_op.allow_spinning") == "0"
    config = load_runtime_config("cpu-2core")
    config = dataclasses.replace(config, detector=dataclasses.replace(config.detector, zoom=ZoomParams(enabled=True)))
    source = RecordingSource(demo)
    pipeline = Pipeline(config, source.calibration)
    assert pipeline.detection.detectors["onnx"].detector.zoom is not None
    for k, frame in zip(range(3), source):
        result = pipeline.process(frame)
        assert not result.skipped and result.skip_records == (), k


@pytest.fixture(scope="module")
def twin_frames(tmp_path_factory):
    """Two held-out frames on the detector's grid and at the camera's resolution (the same scenes)."""
    from edgemesh.detect.learned_input import DetectorInputSpec
    from edgemesh_export.detector.data import DetectorDataConfig, write_detector_data

    root = tmp_path_factory.mktemp("zoom_eval")
    for name, spec in (("grid", DetectorInputSpec()), ("full", DetectorInputSpec(input_hw=(480, 640)))):
        write_detector_data(root / name, DetectorDataConfig(frames=2, val_fraction=0.0, test_fraction=1.0, workers=1,
                                                            baseline_splits=(), progress=False, spec=spec))
    return root / "grid", root / "full"


def test_the_eval_adds_the_zoom_peaks_and_names_them(twin_frames):
    from edgemesh_export.detector.evaluate import evaluate_export
    from edgemesh_export.detector.report import markdown

    grid, full = twin_frames
    run = dict(split="test", precision="fp32", params=dataclasses.replace(PARAMS, score_threshold=0.0))  # every box
    plain = evaluate_export(DEFAULT_MODEL_DIR, grid, **run)
    zoomed = evaluate_export(DEFAULT_MODEL_DIR, grid, **run, full_res_dir=full, zoom_dir=ZOOM_DIR)
    none_kept = evaluate_export(DEFAULT_MODEL_DIR, grid, **run, full_res_dir=full, zoom_dir=ZOOM_DIR,
                                zoom_params=ZoomParams(enabled=True, merge="add", max_grid_height_px=0.0))
    same = lambda a, b: json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)  # noqa: E731 (NaN cells)
    assert same(none_kept["learned"], plain["learned"])  # no zoom peak is shorter than 0 px: the frames' own peaks
    assert zoomed["zoom"]["score_factor"] == ZoomParams().score_factor and plain["zoom"] is None
    assert zoomed["zoom"]["merge"] == "fuse" and none_kept["zoom"]["merge"] == "add"
    assert "Zoom windows: " in markdown(zoomed) and "Zoom windows" not in markdown(plain)
    assert "fused with the main peaks" in markdown(zoomed) and "peaks under 0 grid px added" in markdown(none_kept)
    boxes = lambda r, s: r["learned"][s]["all"]["all"]["hits"] + r["learned"][s]["all"]["all"]["false_alarms"]  # noqa: E731
    assert boxes(zoomed, "rgb+lidar") > boxes(plain, "rgb+lidar")  # the zoom export's subsets gain boxes
    with pytest.raises(ValueError, match="full_res_dir"):
        evaluate_export(DEFAULT_MODEL_DIR, grid, **run, zoom_dir=ZOOM_DIR)


def test_training_windows_are_the_runtimes_windows_with_their_people(twin_frames, tmp_path):
    from edgemesh_export.detector.dataset import DetectorFrames, load_split, read_meta
    from edgemesh_export.detector.zoom_windows import write_zoom_windows

    _, full = twin_frames
    assert write_zoom_windows(full, "test", tmp_path, "train") == 6  # 2 frames x 3 windows
    src, win = load_split(full, "test"), load_split(tmp_path, "train")
    assert win["rgb"].shape == (6, 240, 320, 3) and read_meta(tmp_path)["spec"]["input_hw"] == [240, 320]
    seen = 0
    for k, (x0, y0) in enumerate([(0, 60), (160, 60), (320, 60)] * 2):
        i = k // 3
        np.testing.assert_array_equal(win["lidar_depth_m"][k], src["lidar_depth_m"][i][y0:y0 + 240, x0:x0 + 320])
        box = src["gt_box"][i]
        inside = src["gt_valid"][i] & (box[:, 0] >= x0) & (box[:, 2] <= x0 + 320) & (box[:, 1] >= y0) & (box[:, 3] <= y0 + 240)
        np.testing.assert_allclose(win["gt_box"][k][inside], box[inside] - [x0, y0, x0, y0], atol=1e-4)
        np.testing.assert_allclose(win["gt_in_image"][k][inside], src["gt_in_image"][i][inside])
        assert (win["gt_in_image"][k] <= src["gt_in_image"][i] + 1e-6).all()
        seen += int(inside.sum())
    assert seen > 0  # someone lay wholly inside a window
    assert len(DetectorFrames(tmp_path, "train", 4, augment=False)) == 6  # the trainer reads them


def test_the_zoom_checkpoint_exports_at_the_bands_width_and_runs_once(twin_frames, tmp_path, far_frame):
    import torch

    from edgemesh_export.detector.export import DetectorExportOptions, export_detector
    from edgemesh_export.detector.train import load_detector
    from edgemesh_export.detector.zoom_windows import write_zoom_windows
    from edgemesh_export.exporter.errors import ExportError

    _, full = twin_frames
    ckpt = DEFAULT_MODEL_DIR.parents[2] / "export" / "checkpoints" / "detector_zoom" / "ckpt.pt"
    write_zoom_windows(full, "test", tmp_path / "wide", "val", window_hw=(240, 640))
    opts = DetectorExportOptions(checkpoint=ckpt, out_dir=tmp_path / "onnx", int8=False, calibration_dir=tmp_path / "wide",
                                 calibration_frames=2, subsets="rgb+lidar", measure_latency=False, input_hw=(240, 640))
    out = export_detector(opts)
    manifest = load_manifest(out)
    assert detector_spec(manifest).input_hw == (240, 640) and manifest.raw["model"]["config"]["input_hw"] == [240, 640]
    rendered, rig = far_frame
    zoom = ZoomWindows(_detector(out, rig), ZoomParams(enabled=True))
    assert zoom.origins == [(0, 60)] and zoom.roi == (0, 60, 640, 300)  # the whole band in one pass
    grids = full_res_grids(rendered.rgb.image, rendered.lidar.points, None, rig.rgb_K, rig.rgb_hw, rig.T_lidar_to_cam,
                           rig.ir_K, rig.T_rgb_to_ir, zoom.detector.spec, roi=zoom.roi)
    feed = network_inputs(grids.rgb, grids.lidar_depth_m.astype(np.float32), None, zoom.detector.spec, zoom.detector.norm)
    model, _ = load_detector(ckpt)
    with torch.no_grad():  # the same weights in torch at the wider input: the raw head maps the graph gives
        raw = model.head(model.features({k: torch.from_numpy(v) for k, v in feed.items()}, torch.ones(1, 2),
                                        ("rgb", "lidar")))
    maps = zoom.detector.pool.run(RGB_LIDAR, "fp32", feed)["head_maps"]
    assert maps.shape == (1, 5, 60, 160)
    np.testing.assert_allclose(raw.numpy(), maps, atol=2e-3)
    with pytest.raises(ExportError, match=r"\(240, 640\)"):  # check frames of another size are refused
        export_detector(dataclasses.replace(opts, out_dir=tmp_path / "bad", calibration_dir=full, calibration_split="test"))


@pytest.mark.parametrize("flag, value, named", [("--zoom-fuse-iou", "0", "detector.zoom.fuse_iou"),
                                                ("--zoom-score-factor", "2", "detector.zoom.score_factor")])
def test_the_eval_refuses_zoom_settings_the_runtime_config_refuses(tmp_path, flag, value, named):
    from edgemesh.cli.main import main

    with pytest.raises(SystemExit) as e:  # before any frame is read: the folders need not exist
        main(["detector", "eval", "--model", str(DEFAULT_MODEL_DIR), "--data", str(tmp_path / "grid"),
              "--out", str(tmp_path / "out"), "--zoom", str(ZOOM_DIR), "--full-res-data", str(tmp_path / "full"),
              flag, value])
    assert named in str(e.value) and value in str(e.value)
    assert not (tmp_path / "out").exists()
