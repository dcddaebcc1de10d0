"""The detector's own boxes as box-refiner proposals: the committed detector run on the grid twins of
rendered full-resolution frames, matched to the people the refiner counts, and a refiner trained on them."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.detect.learned import LearnedDetectorParams
from edgemesh.detect.learned_input import DetectorInputSpec
from edgemesh.detect.types import iou_matrix
from edgemesh.modality import parse_subset
from edgemesh_export.detector.data import DetectorDataConfig, write_detector_data
from edgemesh_export.detector.dataset import load_split
from edgemesh_export.detector.refiner_data import (RefinerSamples, counted_people, detector_boxes_path,
                                                   load_detector_boxes, proposals_path)
from edgemesh_export.detector.refiner_network import RefinerNetConfig
from edgemesh_export.detector.refiner_proposals import MIN_MATCH_IOU, detector_proposals
from edgemesh_export.detector.refiner_train import RefinerTrainConfig, load_refiner, train_refiner

from detector_fixtures import DEFAULT_MODEL_DIR

FULL_RES = DetectorInputSpec(input_hw=(480, 640))
TINY = RefinerNetConfig(crop_px=32, stem_channels=(8, 8), trunk_channels=(8, 16), hidden=16)


@pytest.fixture(scope="module")
def twins(tmp_path_factory):
    """The same 10 scenes at full resolution and at the detector's grid, with the detector's proposals."""
    root = tmp_path_factory.mktemp("refiner_proposals")
    frames = dict(frames=10, val_fraction=0.2, test_fraction=0.0, shard_size=5, workers=1, progress=False, seed=3)
    write_detector_data(root / "full", DetectorDataConfig(**frames, spec=FULL_RES))
    write_detector_data(root / "grid", DetectorDataConfig(**frames))
    params = LearnedDetectorParams(box_vote_radius=1)
    made = {split: detector_proposals(DEFAULT_MODEL_DIR, root / "grid", root / "full", split, params, seed=0,
                                      progress=False) for split in ("train", "val")}
    arrays, every = {k: v[0] for k, v in made.items()}, {k: v[1] for k, v in made.items()}
    for split in made:
        np.savez(proposals_path(root / "full", split), **arrays[split])
        np.savez(detector_boxes_path(root / "full", split), **every[split])
    return {"root": root, "full": root / "full", "grid": root / "grid", "arrays": arrays, "every": every}


def test_every_counted_person_gets_the_best_detector_box_or_none(twins):
    a = twins["arrays"]["train"]
    full = load_split(twins["full"], "train")
    np.testing.assert_array_equal(a["people"], counted_people(full))
    found = np.isfinite(a["box"][:, 0])
    assert found.sum() >= len(found) // 2, f"the committed detector found {found.sum()} of {len(found)}"
    for row in np.flatnonzero(found):
        f, p = a["people"][row]
        iou = iou_matrix(full["gt_box"][f, p][None].astype(np.float64), a["box"][row][None].astype(np.float64))[0, 0]
        assert iou == pytest.approx(a["iou"][row], abs=1e-5) and iou >= MIN_MATCH_IOU
        assert a["score"][row] >= 0.1
        # The subset drawn for the frame uses only modalities the frame has.
        assert all(full["available"][f][["rgb", "lidar", "ir"].index(m.value)] for m in parse_subset(a["subset"][row]))
    assert not a["iou"][~found].any()


def test_every_kept_box_is_listed_with_each_persons_best(twins):
    """detector_boxes_SPLIT holds every box after NMS scoring >= 0.1, the persons' best boxes among them."""
    a, every = twins["arrays"]["train"], twins["every"]["train"]
    assert len(every["frame"]) >= np.isfinite(a["box"][:, 0]).sum()
    assert (every["score"] >= 0.1).all() and every["box"].shape == (len(every["frame"]), 4)
    for row in np.flatnonzero(np.isfinite(a["box"][:, 0])):
        f = a["people"][row][0]
        mine = every["box"][every["frame"] == f]  # the person's best peak, or the kept box that suppressed it
        assert iou_matrix(a["box"][row][None].astype(np.float64), mine.astype(np.float64)).max() > 0.5 - 1e-6
        assert set(every["subset"][every["frame"] == f]) == {a["subset"][row]}
    for f in np.unique(every["frame"]):  # NMS ran: no two kept boxes of a frame overlap by more than 0.5
        iou = iou_matrix(every["box"][every["frame"] == f].astype(np.float64), every["box"][every["frame"] == f].astype(np.float64))
        assert (iou[~np.eye(len(iou), dtype=bool)] <= 0.5 + 1e-6).all()


def test_samples_propose_the_detector_box_at_the_configured_share(twins):
    spec = load_refiner_spec()
    plain = RefinerSamples(twins["full"], "train", spec, augment=True)
    boxes = load_detector_boxes(proposals_path(twins["full"], "train"), plain.people)
    always = RefinerSamples(twins["full"], "train", spec, augment=True, detector_boxes=boxes, detector_fraction=1.0)
    for i in range(len(always)):
        prop = always.proposal(i)[0][0]
        if np.isfinite(boxes[i]).all():
            np.testing.assert_array_equal(prop, boxes[i])
        else:  # nobody found: a jittered box as before
            np.testing.assert_array_equal(prop, plain.proposal(i)[0][0])
    with pytest.raises(ValueError, match=r"detector boxes: expected \(\d+, 4\)"):
        RefinerSamples(twins["full"], "train", spec, augment=True, detector_boxes=boxes[:1], detector_fraction=0.5)
    with pytest.raises(ValueError, match="lists .* people, not the"):
        load_detector_boxes(proposals_path(twins["full"], "train"), plain.people[:1])
    with pytest.raises(FileNotFoundError, match="write it with .*refiner_proposals"):
        load_detector_boxes(proposals_path(twins["full"], "test"), plain.people)


def load_refiner_spec():
    return RefinerTrainConfig(model=TINY).spec(FULL_RES)


def test_a_refiner_trains_on_them_and_is_scored_on_the_val_people_found(twins):
    cfg = RefinerTrainConfig(data_dir=str(twins["full"]), epochs=1, batch_size=4, warmup_steps=1, threads=1,
                             model=TINY, detector_fraction=0.5)
    _, ckpt = load_refiner(train_refiner(cfg, twins["root"] / "run"))
    row = ckpt["metrics"][-1]
    assert {"val_iou50_all", "val_det_iou50_before", "val_det_iou50_all"} <= set(row)
    # The val people the detector found were proposed its boxes: their IoU before refining is theirs.
    a = twins["arrays"]["val"]
    found = np.isfinite(a["box"][:, 0])
    assert row["val_det_mean_iou_before"] == pytest.approx(float(a["iou"][found].mean()), abs=1e-4)
    assert ckpt["train_config"]["detector_fraction"] == 0.5


def test_extra_folders_join_the_training_people_and_their_detector_boxes(twins, tmp_path):
    """extra_data_dirs: a second full-resolution folder (here a copy of the first) doubles the train people and
    the quality read-out's boxes; validation stays on data_dir's val split; the checkpoint names the folder."""
    import shutil
    extra = tmp_path / "extra"
    shutil.copytree(twins["full"], extra)
    quality = RefinerNetConfig(**{**TINY.to_dict(), "quality_head": True, "quality_hidden": 8})
    base = dict(data_dir=str(twins["full"]), epochs=1, batch_size=4, warmup_steps=1, threads=1, model=quality,
                detector_fraction=0.5)
    _, one = load_refiner(train_refiner(RefinerTrainConfig(**base), tmp_path / "one"))
    _, two = load_refiner(train_refiner(RefinerTrainConfig(**base, extra_data_dirs=(str(extra),)), tmp_path / "two"))
    people = len(RefinerSamples(twins["full"], "train", load_refiner_spec(), augment=True))
    boxes = len(twins["every"]["train"]["frame"])
    assert one["metrics"][-1]["steps"] == (people + boxes) // 4
    assert two["metrics"][-1]["steps"] == (2 * people + 2 * boxes) // 4
    assert two["data"]["extra"] == {str(extra): {"counts": one["data"]["counts"], "seed": one["data"]["seed"]}}
    assert one["data"]["extra"] == {}
    # Validation is data_dir's in both: the val proposals before refining are the same people's.
    assert two["metrics"][-1]["val_iou50_before"] == one["metrics"][-1]["val_iou50_before"]
    shutil.rmtree(extra / "train")
    with pytest.raises(FileNotFoundError, match="no train shards"):
        train_refiner(RefinerTrainConfig(**base, extra_data_dirs=(str(extra),)), tmp_path / "three")
