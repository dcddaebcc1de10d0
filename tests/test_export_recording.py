"""`edgemesh export --int8 --calibration RECORDING`: crops cut by the runtime's stages from a rendered recording.

The recording is the pipeline tests' six frames of two casualties (tests/pipeline_fixtures.py),
the model the export tests' seconds-trained one (32x32 crops). Limits are lowered to fit six
frames: 4 crops calibrate, crops of later frames score.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from edgemesh.modality import Modality
from edgemesh.runtime.manifest import load_manifest
from edgemesh_export.exporter.errors import ExportError
from edgemesh_export.exporter.options import ExportLimits, parse_subsets
from pipeline_fixtures import rendered_recording
from test_export import FAST_LATENCY, export_options, trained_run

SMALL_LIMITS = ExportLimits(min_calibration_samples=4, min_accuracy_samples=2, **FAST_LATENCY)
SUBSETS = "rgb,rgb+lidar+ir"


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> dict[str, Path]:
    return trained_run(tmp_path_factory.mktemp("export_run_recording"))


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> Path:
    return rendered_recording(tmp_path_factory)


@pytest.fixture(scope="module")
def recording_without_gt(recording, tmp_path_factory) -> Path:
    """The same frames without gt.jsonl (links to the sensor files)."""
    out = tmp_path_factory.mktemp("rec_no_gt") / "rec"
    out.mkdir()
    for item in recording.iterdir():
        if item.name != "gt.jsonl":
            (out / item.name).symlink_to(item)
    return out


def _export(run, out: Path, recording: Path, **overrides) -> Path:
    from edgemesh_export.exporter.export import export_checkpoint

    kw = dict(calibration=str(recording), calibration_count=4, subsets=parse_subsets(SUBSETS), measure_latency=False,
              limits=SMALL_LIMITS)
    return export_checkpoint(export_options(run, out, **{**kw, **overrides}))


def test_recording_with_ground_truth_calibrates_and_scores_on_later_frames(run, recording, tmp_path):
    manifest = load_manifest(_export(run, tmp_path / "out", recording))
    cal = manifest.raw["calibration"]
    assert cal["kind"] == "recording" and cal["boxes"] == "ground_truth" and cal["split"] is None
    assert cal["accuracy_reference"] == "ground_truth" and cal["folder"] == str(recording)
    for name in SUBSETS.split(","):
        rows = cal["per_subset"][name]
        assert rows["calibration"] == 4 and rows["accuracy"] >= 2, (name, rows)
        assert rows["calibration_frames"][1] < rows["accuracy_frames"][0], rows  # disjoint in time
    for entry in (g for g in manifest.graphs if g.precision == "int8"):
        acc = entry.extra["accuracy"]
        assert acc["reference"] == "ground_truth" and "mpjpe_delta_mm" in acc
        assert acc["samples"] == cal["per_subset"][entry.name.split("-")[1]]["accuracy"]
        assert np.isfinite(acc["mpjpe_gt_int8_mm"]) and 0.0 <= acc["mpjpe_vs_fp32_mm"] < 25.0
        assert entry.extra["quantisation"]["calibration_samples"] == 4


def test_recording_crops_are_cut_with_the_checkpoint_crop_and_normalisation(run, recording):
    from edgemesh.io import Recording
    from edgemesh.vision.crop import crop_box_from_xyxy, crop_images
    from edgemesh.vision.normalise import normalise_rgb
    from edgemesh_export.exporter.heldout import CalibrationSource
    from edgemesh_export.exporter.recording_heldout import load_recording_heldout
    from edgemesh_export.exporter.source import load_source

    source = load_source(run["ckpt"], run["body"])
    held = load_recording_heldout(CalibrationSource("recording", recording, 4), parse_subsets("rgb"), source,
                                  "cpu-2core", SMALL_LIMITS)
    rec = Recording(recording)
    gt = rec.ground_truth(0)
    boxes = np.asarray([p["rgb"]["box_xyxy"] for p in gt["people"] if p["rgb"]["box_xyxy"] is not None], np.float32)
    first = np.flatnonzero(held.frames == 0)
    assert len(first) == len(boxes) > 0 and held.crops["rgb"].shape[1:] == (3, 32, 32)
    centre, size = crop_box_from_xyxy(boxes, (32, 32), source.box_scale)
    want = normalise_rgb(crop_images(rec[0].rgb, centre, size, (32, 32)), source.normalisation)
    np.testing.assert_allclose(held.crops["rgb"][first], want, atol=1e-6)
    joints = np.asarray([p["joints_cam"] for p in gt["people"] if p["rgb"]["box_xyxy"] is not None], np.float32)
    np.testing.assert_array_equal(held.joints_cam[first], joints)
    lidar = held.crops["lidar"][held.available[:, 1]]
    assert lidar.shape[0] > 0 and np.all(lidar[:, 1].reshape(len(lidar), -1).sum(1) >= 8)  # mask: enough returns


def test_recording_without_ground_truth_uses_the_detectors_and_scores_against_fp32(run, recording_without_gt,
                                                                                   tmp_path):
    manifest = load_manifest(_export(run, tmp_path / "out", recording_without_gt, subsets=parse_subsets("rgb")))
    cal = manifest.raw["calibration"]
    assert cal["boxes"] == "detectors: lidar_cluster, ir_warm"
    assert cal["accuracy_reference"] == "fp32_predictions"
    acc = manifest.find("mesh", (Modality.RGB,), "int8").extra["accuracy"]
    assert acc["reference"] == "fp32_predictions" and "mpjpe_delta_mm" not in acc and "mpjpe_gt_int8_mm" not in acc
    assert "no ground truth" in acc["goal_basis"]
    assert acc["meets_goal"] == (acc["mpjpe_vs_fp32_mm"] <= acc["goal_mpjpe_delta_mm"])


def test_recording_with_too_few_people_is_refused_naming_the_count(run, recording, tmp_path):
    out = tmp_path / "out"
    with pytest.raises(ExportError, match=r"too few held-out samples for subset rgb in recording .*6 frames, "
                                          r"12 person crops.*expected at least 32 to calibrate \+ 2 to score "
                                          r"from later frames.* found 12 \(12 to calibrate \+ 0 to score\)"):
        _export(run, out, recording, calibration_count=32)
    assert not out.exists() and not [p for p in tmp_path.iterdir() if p.name.startswith(".out.")]
    with pytest.raises(ExportError, match=r"at least 32 calibration samples .*got 4"):
        _export(run, out, recording, limits=ExportLimits(**FAST_LATENCY))


def test_a_folder_that_is_neither_samples_nor_recording_is_refused(run, tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(ExportError, match=r"expected a samples folder .* or a recording with timestamps\.jsonl"):
        _export(run, tmp_path / "out", tmp_path / "empty")
