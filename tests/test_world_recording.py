"""Recordings: the same seed gives the same bytes, and missing sensors load as missing."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from edgemesh.io import Recording
from edgemesh.modality import Modality
from edgemesh_export.world.recording import RecordingConfig, write_recording
from world_fixtures import body_model

TINY = RecordingConfig(frames=3, people=2, seed=5, beams=16, azimuth_steps=256, missing=(("lidar", 1, 1),), progress=False)


def _files(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> Path:
    return write_recording(tmp_path_factory.mktemp("rec") / "a", body_model(), TINY)


def test_same_seed_gives_the_same_bytes_and_another_seed_does_not(recording, tmp_path):
    again = write_recording(tmp_path / "b", body_model(), TINY)
    first, second = _files(recording), _files(again)
    assert first.keys() == second.keys()
    assert [k for k in first if first[k] != second[k]] == []
    other = write_recording(tmp_path / "c", body_model(), RecordingConfig(**{**TINY.__dict__, "seed": 6}))
    assert _files(other)["rgb/000000.png"] != first["rgb/000000.png"]


def test_layout_calibration_and_ground_truth(recording):
    assert sorted(p.name for p in (recording / "lidar").iterdir()) == ["000000.bin", "000002.bin"]
    calib = yaml.safe_load((recording / "calibration.yaml").read_text())
    assert np.asarray(calib["T_lidar_to_cam"]).shape == (4, 4) and calib["ir"]["width"] == 320
    lines = (recording / "gt.jsonl").read_text().splitlines()
    assert len(lines) == 3
    frame = json.loads(lines[1])
    assert frame["available"] == {"rgb": True, "lidar": False, "ir": True}
    person = frame["people"][0]
    assert np.asarray(person["pose_aa"]).shape == (24, 3) and np.asarray(person["joints_cam"]).shape == (24, 3)
    assert person["motor_label"] in ("normal", "absent", "abnormal")
    stamps = [json.loads(line) for line in (recording / "timestamps.jsonl").read_text().splitlines()]
    assert stamps[1]["lidar"] is None and abs(stamps[1]["rgb"] - 0.2) < 0.02 and stamps[1]["rgb"] != stamps[1]["ir"]


def test_missing_and_broken_sensor_files_load_marked_missing(recording, tmp_path):
    copy = tmp_path / "broken"
    for name, data in _files(recording).items():
        (copy / name).parent.mkdir(parents=True, exist_ok=True)
        (copy / name).write_bytes(data)
    (copy / "rgb" / "000002.png").unlink()  # sensor file lost
    (copy / "ir" / "000000.png").write_bytes(b"not a png")  # sensor file corrupt
    rec = Recording(copy)
    assert len(rec) == 3
    frames = list(rec)
    assert frames[0].presence == (True, True, False) and "decode" in frames[0].missing[Modality.IR]
    assert frames[1].presence == (True, False, True) and frames[1].lidar is None
    assert frames[2].presence == (False, True, True) and "absent" in frames[2].missing[Modality.RGB]
    assert frames[0].rgb.shape == (480, 640, 3) and frames[0].lidar.shape[1] == 4
    assert frames[2].ir.shape == (256, 320) and frames[2].timestamps_s[Modality.LIDAR] is not None
    assert rec.ground_truth(2)["frame"] == 2
    written = yaml.safe_load((copy / "calibration.yaml").read_text())
    np.testing.assert_allclose(rec.calibration.T_lidar_to_cam, written["T_lidar_to_cam"])
