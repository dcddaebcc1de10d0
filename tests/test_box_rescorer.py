"""The box rescorer (session 34): box features, training on a candidate table, the exported graph read by the
runtime, the learned detector scoring its refined RGB+LiDAR boxes by it, and the candidates of rendered frames."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import yaml

from edgemesh.detect.box_refine import BoxRefiner
from edgemesh.detect.box_rescore import FEATURE_NAMES, BoxRescorer, box_features
from edgemesh.detect.learned import LearnedDetector, LearnedDetectorParams
from edgemesh.errors import ConfigError, InputError, ManifestError
from edgemesh.modality import Modality
from edgemesh.runtime.config import runtime_config_from_dict
from edgemesh_export.detector.rescorer_train import (RescorerTrainConfig, best_f1_threshold, export_rescorer,
                                                     false_alarm_matched_threshold, predict,
                                                     recall_matched_threshold, train_rescorer)

from detector_fixtures import DEFAULT_MODEL_DIR, lying_and_standing_at_night

REFINER_DIR = DEFAULT_MODEL_DIR.parent / "box_refiner"
RGB_LIDAR = (Modality.RGB, Modality.LIDAR)
EVERY = (Modality.RGB, Modality.LIDAR, Modality.IR)
F = len(FEATURE_NAMES)


def synthetic_table(n: int = 3000, seed: int = 0) -> dict[str, np.ndarray]:
    """Candidates whose label follows their quality and LiDAR returns, with noise, over 300 frames."""
    rng = np.random.default_rng(seed)
    x = rng.normal(0, 1, (n, F)).astype(np.float32)
    logit = 2.5 * x[:, FEATURE_NAMES.index("quality")] + 1.5 * x[:, FEATURE_NAMES.index("log_returns")] - 1.0
    label = (rng.random(n) < 1 / (1 + np.exp(-logit))).astype(np.int8)
    label[rng.random(n) < 0.05] = -1  # ignored rows
    return {"features": x, "label": label, "frame": rng.integers(0, 300, n).astype(np.int32),
            "score": x[:, 0].copy()}


@pytest.fixture(scope="module")
def rescorer(tmp_path_factory):
    table = synthetic_table()
    net, metrics = train_rescorer(table, RescorerTrainConfig(epochs=8), progress=False, floor=0.2)
    out = export_rescorer(net, [RGB_LIDAR], tmp_path_factory.mktemp("rescorer") / "export", metrics,
                          {"command": "test"}, table["features"])
    return {"net": net, "metrics": metrics, "dir": out, "table": table}


def test_features_read_the_lidar_returns_and_brightness_inside_each_box():
    depth = np.zeros((48, 64), np.float32)
    depth[10:20, 10:30:2] = 8.0  # 100 returns at 8 m in the first box (one of them 12 m below)
    depth[12, 12] = 12.0
    rgb = np.full((48, 64, 3), 40, np.uint8)
    rgb[10:20, 10:30] = 200
    boxes = np.array([[10, 10, 30, 20], [40, 30, 50, 45]], np.float32)
    one = np.ones(2, np.float32)
    f = box_features(boxes, boxes + 1, one * 0.6, one * 0.7, one * 0.65, depth, rgb)
    col = {n: f[:, k] for k, n in enumerate(FEATURE_NAMES)}
    assert f.shape == (2, F) and np.isfinite(f).all()
    assert col["log_returns"][0] == pytest.approx(np.log1p(100)) and col["log_returns"][1] == 0.0
    assert col["return_fraction"][0] == pytest.approx(100 / 200)
    assert col["log_depth"][0] == pytest.approx(np.log(8.5))  # the median, not the stray 12 m return
    assert col["log_metric_h"][0] == pytest.approx(np.log(10) + np.log(8.5))
    assert col["bottom"][1] == pytest.approx(45 / 48)
    assert col["move"][0] == pytest.approx(4 / 30)
    assert col["box_lum"][0] == pytest.approx(200 / 255, abs=1e-3)
    assert col["box_lum"][0] > col["frame_lum"][0] > col["box_lum"][1] == pytest.approx(40 / 255, abs=1e-3)
    assert (box_features(boxes, boxes, one, one, one, depth, None)[:, FEATURE_NAMES.index("frame_lum")] == 0).all()


def test_features_name_what_they_expected():
    box = np.array([[0, 0, 4, 4]], np.float32)
    one = np.ones(1, np.float32)
    with pytest.raises(InputError, match=r"depth image \(H, W\)"):
        box_features(box, box, one, one, one, np.zeros((2, 3, 4)), None)
    with pytest.raises(InputError, match="RGB image at the depth image's"):
        box_features(box, box, one, one, one, np.zeros((8, 8)), np.zeros((4, 4, 3), np.uint8))
    with pytest.raises(InputError, match="quality for each of the 1 boxes, got 2"):
        box_features(box, box, one, np.ones(2), one, np.zeros((8, 8)), None)


def test_training_learns_the_label_and_picks_its_threshold_on_held_out_frames(rescorer):
    m = rescorer["metrics"]
    assert m["val_auc"] > 0.85 > m["val_auc_pipeline_score"] + 0.2  # the table's own score is noise
    assert m["rescore_min_score"] == 0.2 and BoxRescorer.from_manifest(rescorer["dir"]).floor == 0.2
    assert 0.0 < m["operating_threshold"] < 1.0 and m["val_candidates"] + m["train_candidates"] == \
        int((rescorer["table"]["label"] >= 0).sum())
    score = np.array([0.9, 0.8, 0.3, 0.2])
    assert best_f1_threshold(score, np.array([True, True, False, False])) == (0.8, 1.0)
    # the default threshold lets through no more false alarms than the pipeline's score, and finds more people
    assert m["val_false_alarms_kept"] <= m["val_false_alarms_kept_by_pipeline"]
    assert m["val_hits_kept"] > m["val_hits_kept_by_pipeline"]


def test_the_operating_threshold_keeps_as_many_hits_as_the_pipeline():
    p = np.array([0.9, 0.7, 0.6, 0.5, 0.4, 0.2])
    hit = np.array([True, False, True, True, False, True])
    now = np.array([True, True, False, True, False, False])  # the pipeline keeps 2 hits
    can = np.array([True, True, True, True, True, False])
    assert recall_matched_threshold(p, hit, now, can) == 0.6
    assert recall_matched_threshold(p, hit, np.ones(6, bool), can) == 0.5  # 4 wanted, 3 can pass: all of them
    assert recall_matched_threshold(p, hit, np.zeros(6, bool), can) == 1.0
    # One false alarm allowed: the threshold sits just above the second-best one (0.4), letting 0.7 through.
    th = false_alarm_matched_threshold(p, hit, now & ~np.array([1, 0, 0, 0, 0, 0], bool) | (p == 0.7), can)
    assert 0.4 < th <= 0.5 and ((p >= th) & ~hit).sum() == 1
    assert false_alarm_matched_threshold(p, hit, np.ones(6, bool), can) == 0.0  # more allowed than there are
    with pytest.raises(ValueError, match="threshold_rule"):
        RescorerTrainConfig(threshold_rule="best")


def test_the_export_is_the_trained_net_and_is_checked(rescorer, tmp_path):
    graph = BoxRescorer.from_manifest(rescorer["dir"])
    x = rescorer["table"]["features"][:50]
    np.testing.assert_allclose(graph(RGB_LIDAR, x), predict(rescorer["net"], x), atol=1e-5)
    assert graph.covers(RGB_LIDAR) and not graph.covers((Modality.RGB,))
    assert graph.threshold == pytest.approx(rescorer["metrics"]["operating_threshold"])
    assert graph(RGB_LIDAR, np.zeros((0, F), np.float32)).shape == (0,)
    with pytest.raises(InputError, match=f"features \\(N, {F}\\)"):
        graph(RGB_LIDAR, np.zeros((3, F - 1), np.float32))
    # A manifest trained on other features is refused, naming both lists.
    import shutil

    other = tmp_path / "other"
    shutil.copytree(rescorer["dir"], other)
    raw = yaml.safe_load((other / "manifest.yaml").read_text())
    raw["box_rescorer"]["feature_names"] = list(FEATURE_NAMES[:-1])
    (other / "manifest.yaml").write_text(yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(ManifestError, match="trained on features"):
        BoxRescorer.from_manifest(other)
    del raw["box_rescorer"]["rescore_min_score"]
    (other / "manifest.yaml").write_text(yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(ManifestError, match="rescore_min_score"):
        BoxRescorer.from_manifest(other)


def test_training_refuses_a_table_of_one_class():
    table = synthetic_table(400)
    table["label"][:] = 1
    with pytest.raises(ValueError, match="both hits and false alarms"):
        train_rescorer(table, RescorerTrainConfig(epochs=1), progress=False)


class Recording(BoxRescorer):
    """The real graph, keeping what it was asked and what it answered."""

    calls: list

    def __call__(self, subset, features):
        p = super().__call__(subset, features)
        self.calls.append((subset, features, p))
        return p


def test_the_learned_detector_scores_its_rgb_lidar_boxes_by_the_rescorer(rescorer):
    rendered, rig, sensors, plain = lying_and_standing_at_night()
    refiner = BoxRefiner.from_manifest(REFINER_DIR, intra_op_threads=1)
    graph = Recording.from_manifest(rescorer["dir"])
    graph.calls = []
    params = dataclasses.replace(plain.params, box_vote_radius=1, refiner_score_weight=0.5, score_threshold=0.4)
    det = LearnedDetector(plain.pool, plain.spec, plain.rig, params, "fp32", refiner=refiner, rescorer=graph)
    out = det(rgb=rendered.rgb.image, points=rendered.lidar.points)
    assert len(graph.calls) == 1
    subset, feats, p = graph.calls[0]
    assert subset == RGB_LIDAR and feats.shape == (len(p), F) and len(p) >= 1
    np.testing.assert_allclose(out.score, p[p >= graph.threshold], atol=1e-6)
    # Peaks down to the rescorer's floor were refined and rescored; every sensor keeps the profile's floor.
    assert det.rescore_floor(RGB_LIDAR) == graph.floor and det.rescore_floor(EVERY) == params.rescore_floor
    # Every sensor: not a subset the rescorer was trained for, so the refiner's mixed score stays.
    every = det(**sensors)
    assert len(graph.calls) == 1 and ((every.score >= params.score_threshold).all())


def test_a_profile_needs_the_rescoring_refiner_for_the_rescorer():
    base = {"detector": {"box_refiner": True, "box_rescorer": True, "learned": {"refiner_score_weight": 0.5}}}
    assert runtime_config_from_dict(base).detector.box_rescorer
    with pytest.raises(ConfigError, match="box_rescorer: expected box_refiner true"):
        runtime_config_from_dict({"detector": {"box_refiner": False, "box_rescorer": True}})
    with pytest.raises(ConfigError, match="refiner_score_weight 0.0"):
        runtime_config_from_dict({"detector": {"box_refiner": True, "box_rescorer": True}})


@pytest.fixture(scope="module")
def frames(tmp_path_factory):
    """8 rendered scenes at full resolution and at the detector's grid (seeded)."""
    from edgemesh.detect.learned_input import DetectorInputSpec
    from edgemesh_export.detector.data import DetectorDataConfig, write_detector_data

    root = tmp_path_factory.mktemp("rescorer_frames")
    cfg = dict(frames=8, val_fraction=1.0, test_fraction=0.0, shard_size=8, workers=1, progress=False, seed=9)
    write_detector_data(root / "full", DetectorDataConfig(**cfg, spec=DetectorInputSpec(input_hw=(480, 640))))
    write_detector_data(root / "grid", DetectorDataConfig(**cfg))
    return root


def test_candidates_of_rendered_frames_are_the_pipelines_boxes_labelled_by_the_truth(frames, tmp_path):
    from edgemesh_export.detector.rescorer_train import candidate_table

    params = LearnedDetectorParams(box_vote_radius=1, refiner_score_weight=0.5, score_threshold=0.4)
    table = candidate_table(DEFAULT_MODEL_DIR, REFINER_DIR, None, frames / "grid", frames / "full", "val", RGB_LIDAR,
                            params, progress=False)
    n = len(table["label"])
    assert table["features"].shape == (n, F) and np.isfinite(table["features"]).all()
    assert set(np.unique(table["label"])) <= {-1, 0, 1} and (table["label"] == 1).sum() >= 4
    assert set(np.unique(table["frame"])) <= set(range(8))
    hits = table["label"] == 1
    assert table["score"][hits].mean() > table["score"][table["label"] == 0].mean()  # hits score higher
    with pytest.raises(ValueError, match="gives no features"):
        candidate_table(DEFAULT_MODEL_DIR, REFINER_DIR, None, frames / "grid", frames / "full", "val",
                        (Modality.RGB,), params, progress=False)


def test_the_command_trains_on_two_folders_and_eval_scores_with_the_export(frames, tmp_path):
    """`detector rescorer-train` on two frame folders (the same one twice: frames kept apart by folder), then
    `detector eval --rescorer` reads the export; the eval refuses a rescorer without the quality mixed in."""
    import json

    from edgemesh.cli.main import main

    out, cand = tmp_path / "rescorer", tmp_path / "cand.npz"
    data = ["--data", str(frames / "grid"), str(frames / "grid"), "--full-res-data", str(frames / "full"),
            str(frames / "full")]
    assert main(["detector", "rescorer-train", *data, "--out", str(out), "--candidates", str(cand), "--epochs", "3",
                 "--val-fraction", "0.25"]) == 0
    with np.load(cand) as z:
        assert len(np.unique(z["frame"])) > 8 and (z["frame"] >= 1_000_000).any()
    raw = yaml.safe_load((out / "manifest.yaml").read_text())
    assert raw["model"]["data"]["grid"] == [str(frames / "grid")] * 2 and raw["box_rescorer"]["feature_names"] == \
        list(FEATURE_NAMES)
    # Retraining on the kept table gives the same export.
    again = tmp_path / "again"
    assert main(["detector", "rescorer-train", *data, "--out", str(again), "--candidates", str(cand), "--epochs", "3",
                 "--val-fraction", "0.25", "--reuse-candidates"]) == 0
    assert yaml.safe_load((again / "manifest.yaml").read_text())["box_rescorer"] == raw["box_rescorer"]
    ev = ["detector", "eval", "--model", str(DEFAULT_MODEL_DIR), "--data", str(frames / "grid"), "--split", "val",
          "--precision", "fp32", "--subsets", "rgb+lidar", "--refiner", str(REFINER_DIR), "--full-res-data",
          str(frames / "full"), "--rescorer", str(out)]
    assert main(ev + ["--refiner-score-weight", "0.5", "--out", str(tmp_path / "ev")]) == 0
    report = json.loads((tmp_path / "ev" / "metrics.json").read_text())
    facts = report["box_refiner"]["rescorer"]
    assert facts["model_dir"] == str(out) and facts["subsets"] == ["rgb+lidar"]
    assert facts["threshold"] == pytest.approx(raw["box_rescorer"]["operating_threshold"])
    assert f"operating threshold is {facts['threshold']:.3f}" in (tmp_path / "ev" / "metrics.md").read_text()
    with pytest.raises(SystemExit, match="--rescorer: expected with --refiner and --refiner-score-weight"):
        main(ev + ["--out", str(tmp_path / "bad")])
    with pytest.raises(SystemExit, match="one folder per --data folder"):
        main(["detector", "rescorer-train", "--data", str(frames / "grid"), "--full-res-data", str(frames / "full"),
              str(frames / "full"), "--out", str(tmp_path / "x"), "--candidates", str(tmp_path / "x.npz")])
