"""The learned detector end to end on tiny real artifacts: rendered frames, a model trained for
seconds, its ONNX export (FP32 + INT8, shared weights), the runtime wrapper and the manifest checks."""

from __future__ import annotations

import dataclasses
import json

import shutil
import subprocess
import sys

import numpy as np
import onnx
import pytest
import torch
from onnx import numpy_helper

from detector_fixtures import TINY_NET, placed_frame, rig_of, tiny_data, tiny_export, tiny_train_config
from edgemesh.body import load_body_model
from edgemesh.detect.box_vote import vote_boxes
from edgemesh.detect.hog import hog_available
from edgemesh.detect.learned import LearnedDetector, LearnedDetectorParams
from edgemesh.errors import InputError, ManifestError
from edgemesh.modality import Modality, parse_subset
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import load_manifest
from edgemesh_export.detector.dataset import DetectorFrames, load_split
from edgemesh_export.detector.evaluate import evaluate_export
from edgemesh_export.detector.int8 import quantise_detector
from edgemesh_export.detector.metrics import EvalConfig, counted_people
from edgemesh_export.detector.report import write_report
from edgemesh_export.detector.network import SubsetGraph
from edgemesh_export.detector.parity import feeds, torch_parity
from edgemesh_export.detector.train import load_detector, train_detector


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory):
    root = tmp_path_factory.mktemp("detector")
    data = tiny_data(root / "data")
    out = tiny_export(data, root / "run", root / "onnx")
    return {"root": root, "data": data, "onnx": out, "ckpt": root / "run" / "ckpt.pt"}


@pytest.fixture(scope="module")
def frame():
    return placed_frame(load_body_model(), [("lying_supine", 7.0, 0.5, 0.4), ("standing", 10.0, -1.5, 1.0)], night=False)


def test_checkpoint_loads_weights_only_and_manifest_lists_every_graph(artifacts):
    ckpt = torch.load(artifacts["ckpt"], map_location="cpu", weights_only=True)
    assert ckpt["format"] == "edgemesh-detector/1" and ckpt["seed"] == 0
    manifest = load_manifest(artifacts["onnx"])
    names = sorted(g.name for g in manifest.graphs)
    assert names == ["detector-rgb+lidar+ir-fp32", "detector-rgb+lidar+ir-int8", "detector-rgb-fp32", "detector-rgb-int8"]
    assert [w["file"] for w in manifest.raw["weights"]["files"]] == ["weights.bin"]
    for g in manifest.graphs:
        assert g.task == "detector" and g.outputs == ("boxes", "scores", "head_maps")
        if g.precision == "fp32":
            assert g.extra["parity"]["peaks_compared"] > 0
        else:
            assert g.extra["quantisation"]["excluded"]  # the read-out conv stays float


def _int8_conv_weights(path) -> list[np.ndarray]:
    model = onnx.load(str(path))  # the shared weights.bin beside it is read in
    dequantised = {n.input[0] for n in model.graph.node if n.op_type == "DequantizeLinear"}
    return [numpy_helper.to_array(t) for t in model.graph.initializer
            if t.name in dequantised and t.data_type == onnx.TensorProto.INT8]


def test_int8_weights_keep_to_7_bits_unless_the_full_range_is_asked_for(artifacts, tmp_path):
    """x86 cores without VNNI sum U8 x S8 pairs in saturating int16: with 8-bit weights the committed RGB graph
    found 0.77 of FP32's boxes on an AVX2 EPYC (0.97 with 7 bits), so 7 bits are the export's default."""
    default = _int8_conv_weights(artifacts["onnx"] / "detector_rgb_int8.onnx")
    assert default and max(int(np.abs(w).max()) for w in default) <= 64
    check = DetectorFrames(artifacts["data"], "val", TINY_NET.output_stride, augment=False)
    full = tmp_path / "full.onnx"
    info = quantise_detector(artifacts["onnx"] / "detector_rgb_fp32.onnx", full, check, ("rgb",), 2, "u8",
                             reduce_range=False)
    assert info["weights"] == "s8_per_channel"
    assert max(int(np.abs(w).max()) for w in _int8_conv_weights(full)) == 127
    graphs = {g.name: g for g in load_manifest(artifacts["onnx"]).graphs}
    assert graphs["detector-rgb-int8"].extra["quantisation"]["weights"] == "s7_per_channel"


@pytest.mark.parametrize("subset", [("rgb",), ("rgb", "lidar", "ir")])
def test_onnx_boxes_equal_pytorch(artifacts, subset):
    model, _ = load_detector(artifacts["ckpt"])
    pool = GraphPool(artifacts["onnx"], task="detector")
    check = DetectorFrames(artifacts["data"], "test", model.cfg.output_stride, augment=False)
    graph = SubsetGraph(model, subset).eval()
    for feed in feeds(check, subset, 2, random=2, seed=3):
        with torch.no_grad():
            tb, ts, traw = (t.numpy()[0] for t in graph(*(torch.from_numpy(feed[m]) for m in subset)))
        out = pool.run("+".join(subset), "fp32", feed)
        ob, os_ = out["boxes"][0], out["scores"][0]
        np.testing.assert_allclose(out["head_maps"][0], traw, atol=1e-4)  # the raw maps box voting reads
        # The top half of the 16 peaks: at the 16th place a barely trained heatmap has near-ties (2e-6
        # apart) that float rounding may resolve either way, swapping which peak makes the cut.
        assert ob.shape == tb.shape == (16, 4) and np.allclose(np.sort(os_)[-8:], np.sort(ts)[-8:], atol=1e-6)
    # Peak by peak (paired by content: a barely trained heatmap has exact ties top-k may order either way).
    fig = torch_parity(model, subset, pool.graph("+".join(subset), "fp32").session, check)
    assert fig["peaks_compared"] > 0 and fig["max_abs_boxes_px"] < 1e-3 and fig["max_abs_scores"] < 1e-5


def test_runtime_wrapper_on_a_full_frame(artifacts, frame):
    rendered, rig = frame
    det = LearnedDetector.from_manifest(artifacts["onnx"], rig_of(rig), LearnedDetectorParams(score_threshold=0.0))
    out = det(rgb=rendered.rgb.image, points=rendered.lidar.points, ir=rendered.ir.image)
    assert out.space is Modality.RGB and out.modality is Modality.RGB and 0 < len(out) <= 16
    assert (out.box_xyxy[:, [0, 2]] >= -0.5).all() and (out.box_xyxy[:, [0, 2]] <= 639.5).all()
    assert len(det(rgb=rendered.rgb.image)) > 0
    with pytest.raises(ManifestError, match="no graph detector:lidar:int8"):
        det(points=rendered.lidar.points)  # this tiny export has only rgb and rgb+lidar+ir
    with pytest.raises(InputError, match="at least one"):
        det()


def test_tampered_weights_or_detector_block_are_refused(artifacts, frame, tmp_path):
    rendered, rig = frame
    bad = tmp_path / "onnx"
    shutil.copytree(artifacts["onnx"], bad)
    blob = bytearray((bad / "weights.bin").read_bytes())
    blob[100] ^= 0xFF
    (bad / "weights.bin").write_bytes(bytes(blob))
    with pytest.raises(ManifestError, match="shared weights"):
        LearnedDetector.from_manifest(bad, rig_of(rig))(rgb=rendered.rgb.image)
    shutil.copy(artifacts["onnx"] / "weights.bin", bad / "weights.bin")
    text = (bad / "manifest.yaml").read_text().replace("ir_plane_depth_m: 6.0", "ir_plane_depth_m: 7.0")
    (bad / "manifest.yaml").write_text(text)
    with pytest.raises(ManifestError, match="edgemesh.detector"):
        LearnedDetector.from_manifest(bad, rig_of(rig))(rgb=rendered.rgb.image)


def test_resumed_training_equals_a_straight_run(artifacts, tmp_path):
    cfg = tiny_train_config(artifacts["data"], epochs=2)
    straight = train_detector(cfg, tmp_path / "straight")
    train_detector(cfg, tmp_path / "resumed", stop_after=1)
    resumed = train_detector(cfg, tmp_path / "resumed", resume=True)
    a = torch.load(straight, weights_only=True)["state_dict"]
    b = torch.load(resumed, weights_only=True)["state_dict"]
    assert all(torch.equal(a[k], b[k]) for k in a)


def test_fine_tuning_starts_from_the_checkpoint_and_refuses_another_network(artifacts, tmp_path):
    start = torch.load(artifacts["ckpt"], weights_only=True)["state_dict"]
    cfg = dataclasses.replace(tiny_train_config(artifacts["data"]), init_checkpoint=str(artifacts["ckpt"]), lr=0.0)
    tuned = torch.load(train_detector(cfg, tmp_path / "tuned"), weights_only=True)["state_dict"]
    weights = [k for k in start if start[k].is_floating_point() and "running" not in k]
    assert all(torch.equal(start[k], tuned[k]) for k in weights)  # lr 0: the start's weights, unchanged
    fresh = torch.load(train_detector(dataclasses.replace(cfg, init_checkpoint=None), tmp_path / "fresh"),
                       weights_only=True)["state_dict"]
    assert not all(torch.equal(start[k], fresh[k]) for k in weights)
    other = dataclasses.replace(cfg, model=dataclasses.replace(TINY_NET, head_channels=16))
    with pytest.raises(ValueError, match="init_checkpoint .*expected network config"):
        train_detector(other, tmp_path / "other")


def test_cli_module_imports_without_torch():
    code = "import sys, edgemesh_export.cli.detector as d; assert 'torch' not in sys.modules, 'torch imported'"
    subprocess.run([sys.executable, "-c", code], check=True)


def test_evaluation_scores_every_subset_and_the_baselines_hog_included_where_opencv_has_it(artifacts, tmp_path):
    results = evaluate_export(artifacts["onnx"], artifacts["data"], precision="fp32")
    assert set(results["learned"]) == {"rgb", "rgb+lidar+ir"}
    cell = results["learned"]["rgb+lidar+ir"]["lying"]["night"]
    assert {"ap50", "recall"} <= set(cell)
    expected = {"lidar_cluster", "ir_warm", "ir_warm_in_ir_pixels"} | ({"hog"} if hog_available() else set())
    assert set(results["baselines"]) == expected
    stored = load_split(artifacts["data"], "test", ("hog_score",)) if hog_available() else {}
    if hog_available():  # HOG ran on the 640x480 renders: a score per kept box, -1 padding
        assert stored["hog_score"].shape == (2, 16) and ((stored["hog_score"] == -1) | (stored["hog_score"] >= 0)).all()
        assert results["hog"].startswith("run on the sensor-resolution RGB")
    else:
        assert "not available" in results["hog"]
    _, md = write_report(results, tmp_path)
    assert "| hog |" in md.read_text() or not hog_available()


def test_a_looser_match_iou_is_labelled_and_leaves_the_ap50_goals_unjudged(artifacts, tmp_path):
    strict = evaluate_export(artifacts["onnx"], artifacts["data"], precision="fp32")
    loose = evaluate_export(artifacts["onnx"], artifacts["data"], precision="fp32", cfg=EvalConfig(iou_threshold=0.3))
    assert all(g["met"] is None for g in loose["goals"]) and all(isinstance(g["met"], bool) for g in strict["goals"])
    everyone = [(r["learned"]["rgb"]["all"]["all"]["recall"]) for r in (strict, loose)]
    assert everyone[1] >= everyone[0]  # more boxes count as hits, never fewer
    voted = evaluate_export(artifacts["onnx"], artifacts["data"], precision="fp32",
                            params=LearnedDetectorParams(box_vote_radius=1))
    assert voted["box_vote_radius"] == 1 and strict["box_vote_radius"] == 0
    _, md = write_report(loose, tmp_path)
    text = md.read_text()
    assert "Cells: AP30 (a hit overlaps its person by IoU >= 0.3)" in text and "not judged here" in text


def test_a_stricter_visibility_gate_counts_fewer_people_and_leaves_the_goals_unjudged(artifacts, tmp_path):
    strict = evaluate_export(artifacts["onnx"], artifacts["data"], precision="fp32",
                             cfg=EvalConfig(min_visible_fraction=0.9))
    default = evaluate_export(artifacts["onnx"], artifacts["data"], precision="fp32")
    people = [r["learned"]["rgb"]["all"]["all"]["people"] for r in (default, strict)]
    hidden = default_hidden_people(artifacts["data"])
    assert hidden > 0 and people[1] == people[0] - hidden  # the partly hidden ones become ignore regions
    assert all(g["met"] is None for g in strict["goals"]) and all(isinstance(g["met"], bool) for g in default["goals"])
    _, md = write_report(strict, tmp_path)
    assert "'min_visible_fraction': 0.9" in md.read_text() and "not judged here" in md.read_text()


def default_hidden_people(data_dir) -> int:
    """Test-split people the default gates count whose visible share is under 0.9."""
    gt = load_split(data_dir, "test")
    return sum(int((counted_people(gt, i, EvalConfig())[0] & (gt["gt_visible"][i] < 0.9)).sum())
               for i in range(len(gt["gt_valid"])))


@pytest.mark.parametrize("value", ["-0.1", "1.5"])
def test_the_eval_refuses_a_visibility_gate_outside_0_1(tmp_path, value):
    from edgemesh.cli.main import main

    with pytest.raises(SystemExit) as e:  # before any frame is read: the folders need not exist
        main(["detector", "eval", "--model", str(tmp_path / "model"), "--data", str(tmp_path / "grid"),
              "--out", str(tmp_path / "out"), "--min-visible", value])
    assert "--min-visible" in str(e.value) and value in str(e.value)
    assert not (tmp_path / "out").exists()


def test_box_voting_of_the_graph_maps_is_the_graphs_decode_at_radius_0(artifacts):
    pool = GraphPool(artifacts["onnx"], task="detector")
    model, _ = load_detector(artifacts["ckpt"])
    check = DetectorFrames(artifacts["data"], "test", model.cfg.output_stride, augment=False)
    for feed in feeds(check, ("rgb",), 2, random=0, seed=1):
        out = pool.run("rgb", "fp32", feed)
        boxes, scores = vote_boxes(out["head_maps"], model.cfg.output_stride, model.cfg.max_log_size,
                                   out["boxes"].shape[1], radius=0)
        assert np.allclose(np.sort(scores)[-8:], np.sort(out["scores"][0])[-8:], atol=1e-6)
        top = np.argsort(-out["scores"][0])[:4]  # clear peaks: the same cells, the same boxes
        np.testing.assert_allclose(boxes[:4], out["boxes"][0][top], atol=1e-3)


def _as_before_head_maps(folder):
    """Rewrite an export as graphs exported before session 6 were: no head_maps output."""
    import onnx

    from edgemesh.detect.learned import DETECTOR_METADATA_KEY
    from edgemesh.runtime.manifest import METADATA_KEY, sha256_file, write_manifest
    from edgemesh_export.exporter.onnx_meta import set_metadata_prop

    raw = load_manifest(folder).raw
    raw["detector"]["outputs"].pop("head_maps")
    raw["detector"].pop("max_log_size")
    for g in raw["graphs"]:
        model = onnx.load(str(folder / g["file"]), load_external_data=False)
        inner = "/model/head/head.5/Conv_output_0"
        for node in model.graph.node:
            node.input[:] = [inner if x == "head_maps" else x for x in node.input]
            node.output[:] = [inner if x == "head_maps" else x for x in node.output]
        kept = [o for o in model.graph.output if o.name != "head_maps"]
        del model.graph.output[:]
        model.graph.output.extend(kept)
        meta = json.loads(next(p.value for p in model.metadata_props if p.key == METADATA_KEY))
        set_metadata_prop(model, METADATA_KEY, meta | {"outputs": ["boxes", "scores"]})
        set_metadata_prop(model, DETECTOR_METADATA_KEY, raw["detector"])
        onnx.save(model, str(folder / g["file"]))
        g["outputs"], g["sha256"] = ["boxes", "scores"], sha256_file(folder / g["file"])
    write_manifest(folder, raw)


def test_an_old_export_is_upgraded_to_output_head_maps_with_its_decode_unchanged(artifacts, tmp_path):
    from edgemesh_export.detector.add_head_maps import upgrade

    old = tmp_path / "old"
    shutil.copytree(artifacts["onnx"], old)
    _as_before_head_maps(old)
    feed = feeds(DetectorFrames(artifacts["data"], "test", 4, augment=False), ("rgb",), 1)[0]
    before = GraphPool(old, task="detector").run("rgb", "fp32", feed)
    assert "head_maps" not in before
    assert len(upgrade(old)) == len(load_manifest(artifacts["onnx"]).graphs)
    after = GraphPool(old, task="detector").run("rgb", "fp32", feed)  # hashes and metadata verified
    reference = GraphPool(artifacts["onnx"], task="detector").run("rgb", "fp32", feed)
    for key in ("boxes", "scores"):
        np.testing.assert_array_equal(after[key], before[key])
    np.testing.assert_allclose(after["head_maps"], reference["head_maps"], atol=1e-6)
    assert load_manifest(old).raw["upgrades"] and upgrade(old) == []  # recorded; a second run has nothing to do


def test_eval_cli_takes_the_operating_threshold(artifacts, tmp_path):
    import json

    from edgemesh.cli.main import main

    args = ["detector", "eval", "--model", str(artifacts["onnx"]), "--data", str(artifacts["data"]), "--precision",
            "fp32"]
    assert main(args + ["--out", str(tmp_path / "plain")]) == 0
    assert main(args + ["--out", str(tmp_path / "strict"), "--score-threshold", "0.9"]) == 0
    plain, strict = (json.loads((tmp_path / d / "metrics.json").read_text()) for d in ("plain", "strict"))
    assert plain["operating_threshold"] == LearnedDetectorParams().score_threshold and strict["operating_threshold"] == 0.9
    cell = lambda r: r["learned"]["rgb"]["all"]["all"]  # noqa: E731
    assert cell(strict)["ap50"] == cell(plain)["ap50"] and cell(strict)["hits"] <= cell(plain)["hits"]
    with pytest.raises(SystemExit, match="--score-threshold"):
        main(args + ["--out", str(tmp_path / "bad"), "--score-threshold", "1.5"])


def test_eval_scores_only_the_subsets_asked_for_and_names_a_graph_the_export_lacks(artifacts, tmp_path):
    import json

    from edgemesh.cli.main import main

    args = ["detector", "eval", "--model", str(artifacts["onnx"]), "--data", str(artifacts["data"]), "--precision",
            "fp32"]
    assert main(args + ["--out", str(tmp_path / "one"), "--subsets", "rgb"]) == 0
    one = json.loads((tmp_path / "one" / "metrics.json").read_text())
    full = evaluate_export(artifacts["onnx"], artifacts["data"], precision="fp32", progress=False)
    assert set(one["learned"]) == {"rgb"}
    np.testing.assert_equal(one["learned"]["rgb"], full["learned"]["rgb"])  # the same cells (NaN where nobody counts)
    assert all(np.isnan(g["ap50"]) and g["met"] is False for g in one["goals"])  # their rgb+lidar graph: not scored
    with pytest.raises(ValueError, match=r"expected fp32 graphs for \['lidar'\]"):  # this export has rgb, rgb+lidar+ir
        evaluate_export(artifacts["onnx"], artifacts["data"], precision="fp32", subsets=[parse_subset("lidar")])
    with pytest.raises(SystemExit, match="--subsets"):
        main(args + ["--out", str(tmp_path / "bad"), "--subsets", "rgb+sonar"])
