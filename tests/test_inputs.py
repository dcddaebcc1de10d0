"""Sensor frames: calibration loading and per-sensor validation into skip records."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from edgemesh.errors import InputError
from edgemesh.modality import Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import InputLimits
from edgemesh.runtime.inputs import SensorFrame, SkipRecord, validate_frame

T_LIDAR_TO_CAM = [[0, -1, 0, 0.0], [0, 0, -1, 0.5], [1, 0, 0, 0.2], [0, 0, 0, 1]]
T_RGB_TO_IR = [[1, 0, 0, 0.06], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]


def calibration_dict() -> dict:
    """The synthetic world's calibration.yaml layout (docs/recording_format.md)."""
    return {
        "format": "edgemesh-calibration", "version": 1,
        "T_lidar_to_cam": T_LIDAR_TO_CAM,
        "rgb": {"width": 64, "height": 48, "K": [[50, 0, 31.5], [0, 50, 23.5], [0, 0, 1]]},
        "ir": {"width": 32, "height": 24, "K": [[25, 0, 15.5], [0, 25, 11.5], [0, 0, 1]], "T_rgb_to_ir": T_RGB_TO_IR},
        "lidar": {"beams": 128},
        "T_world_from_rgb": np.eye(4).tolist(),
    }


@pytest.fixture
def calib() -> Calibration:
    return Calibration.from_dict(calibration_dict())


def good_frame(**changes) -> SensorFrame:
    rng = np.random.default_rng(0)
    base = dict(
        frame_index=7, timestamp_s=1.0,
        rgb=rng.integers(0, 255, (48, 64, 3), dtype=np.uint8),
        lidar_points=rng.normal(0, 3, (500, 4)).astype(np.float32),
        ir=rng.integers(0, 4000, (24, 32), dtype=np.uint16),
        sensor_timestamps_s={Modality.RGB: 1.0, Modality.LIDAR: 1.02, Modality.IR: 0.99},
    )
    base.update(changes)
    return SensorFrame(**base)


def reasons(skips: list[SkipRecord], sensor: Modality | None) -> list[str]:
    return [s.reason for s in skips if s.sensor is sensor]


def test_calibration_from_world_format_and_file(tmp_path: Path, calib: Calibration):
    assert calib.rgb_size == (64, 48) and calib.ir_size == (32, 24)
    np.testing.assert_array_equal(calib.T_lidar_to_cam, T_LIDAR_TO_CAM)
    assert calib.extras["lidar"] == {"beams": 128}
    path = tmp_path / "calibration.yaml"
    path.write_text(yaml.safe_dump(calib.to_dict()))
    again = Calibration.load(path)
    np.testing.assert_array_equal(again.K_ir, calib.K_ir)
    np.testing.assert_array_equal(again.T_rgb_to_ir, calib.T_rgb_to_ir)
    ir = calib.ir_view()
    np.testing.assert_allclose(ir.T_lidar_to_camera, np.array(T_RGB_TO_IR) @ np.array(T_LIDAR_TO_CAM))


@pytest.mark.parametrize("change, fragment", [
    (lambda d: d["rgb"].update(K=[[50, 0, 31.5], [0, 50, 23.5]]), "rgb.K: expected shape (3, 3)"),
    (lambda d: d["rgb"].update(width=-3), "rgb: expected positive integer width"),
    (lambda d: d.update(T_lidar_to_cam=(np.eye(4) * 2).tolist()), "T_lidar_to_cam: expected a rigid transform"),
    (lambda d: d.update(format="kitti"), "expected format edgemesh-calibration"),
])
def test_bad_calibration_raises_naming_the_field(change, fragment):
    data = calibration_dict()
    change(data)
    with pytest.raises(InputError, match=fragment.replace("(", r"\(").replace(")", r"\)")):
        Calibration.from_dict(data)


def test_good_frame_passes_untouched(calib):
    frame = good_frame()
    clean, skips = validate_frame(frame, calib, InputLimits())
    assert skips == []
    assert clean.present() == (Modality.RGB, Modality.LIDAR, Modality.IR)
    assert clean.lidar_points.dtype == np.float32
    np.testing.assert_array_equal(clean.T_lidar_to_cam, T_LIDAR_TO_CAM)  # the static one


@pytest.mark.parametrize("changes, sensor, fragment", [
    ({"rgb": np.zeros((48, 64, 3), np.float32)}, Modality.RGB, "wrong dtype"),
    ({"rgb": np.zeros((48, 64), np.uint8)}, Modality.RGB, "wrong shape"),
    ({"rgb": np.zeros((2, 5000, 3), np.uint8)}, Modality.RGB, "out of bounds"),
    ({"rgb": np.zeros((40, 64, 3), np.uint8)}, Modality.RGB, "differs from the calibration"),
    ({"rgb": [[1, 2, 3]]}, Modality.RGB, "expected a numpy array"),
    ({"ir": np.zeros((24, 32), np.float64)}, Modality.IR, "wrong dtype"),
    ({"lidar_points": np.zeros((10, 5), np.float32)}, Modality.LIDAR, "wrong shape"),
    ({"lidar_points": np.zeros((10, 3), np.int32)}, Modality.LIDAR, "wrong dtype"),
    ({"lidar_points": np.zeros((0, 4), np.float32)}, Modality.LIDAR, "empty point cloud"),
    ({"lidar_points": np.full((10, 4), np.nan, np.float32)}, Modality.LIDAR, "non-finite"),
    ({"sensor_timestamps_s": {Modality.LIDAR: 1.2}}, Modality.LIDAR, "stale"),
    ({"sensor_timestamps_s": {Modality.IR: float("nan")}}, Modality.IR, "non-finite timestamp"),
    ({"T_lidar_to_cam": np.diag([1.0, 1.0, 2.0, 1.0])}, Modality.LIDAR, "frame T_lidar_to_cam: expected a rigid"),
    ({"T_lidar_to_cam": np.eye(3)}, Modality.LIDAR, "expected shape (4, 4)"),
])
def test_each_bad_input_drops_only_its_sensor(calib, changes, sensor, fragment):
    clean, skips = validate_frame(good_frame(**changes), calib, InputLimits())
    assert any(fragment in r for r in reasons(skips, sensor)), skips
    assert sensor not in clean.present()
    assert len(clean.present()) == 2  # the other sensors go on
    assert reasons(skips, None) == []


def test_too_many_points_is_bounded(calib):
    clean, skips = validate_frame(good_frame(), calib, InputLimits(max_points=100))
    assert any("too many points" in r for r in reasons(skips, Modality.LIDAR))


def test_some_nan_points_are_removed_and_reported(calib):
    pts = np.random.default_rng(1).normal(0, 3, (100, 4)).astype(np.float32)
    pts[::10, 1] = np.nan
    pts[5, 0] = 1e7  # a garbage coordinate
    clean, skips = validate_frame(good_frame(lidar_points=pts), calib, InputLimits())
    assert clean.lidar_points.shape == (89, 4)
    assert np.isfinite(clean.lidar_points).all()
    (record,) = [s for s in skips if s.sensor is Modality.LIDAR]
    assert not record.dropped and "11 of 100" in record.reason


def test_dynamic_transform_replaces_static(calib):
    T = np.eye(4)
    T[:3, 3] = [0.1, 0.2, 0.3]
    clean, skips = validate_frame(good_frame(T_lidar_to_cam=T), calib, InputLimits())
    assert skips == []
    np.testing.assert_array_equal(clean.T_lidar_to_cam, T)


def test_missing_calibration_drops_that_sensor():
    calib = Calibration(K_rgb=np.array(calibration_dict()["rgb"]["K"]), rgb_size=(64, 48))
    clean, skips = validate_frame(good_frame(), calib, InputLimits())
    assert clean.present() == (Modality.RGB,)
    assert any("no LiDAR->camera transform" in r for r in reasons(skips, Modality.LIDAR))
    assert any("no intrinsics" in r for r in reasons(skips, Modality.IR))


def test_frame_with_nothing_valid_is_skipped_with_reasons(calib):
    frame = good_frame(rgb=np.zeros((48, 64), np.uint8), lidar_points=None, ir=np.zeros((2, 2, 2), np.uint8))
    clean, skips = validate_frame(frame, calib, InputLimits())
    assert clean.present() == ()
    (frame_record,) = reasons(skips, None)
    assert "no valid sensor input" in frame_record and "rgb: wrong shape" in frame_record and "ir:" in frame_record
    empty, skips = validate_frame(SensorFrame(frame_index=0, timestamp_s=0.0), calib, InputLimits())
    assert "no valid sensor input" in reasons(skips, None)[0]


def test_reference_time_from_sensors_when_frame_has_none(calib):
    frame = good_frame(timestamp_s=None, sensor_timestamps_s={Modality.RGB: 5.0, Modality.LIDAR: 5.03, Modality.IR: 4.9})
    clean, skips = validate_frame(frame, calib, InputLimits(reference_sensor="lidar"))
    assert clean.timestamp_s == 5.03
    assert [s.sensor for s in skips] == [Modality.IR]  # 0.13 s off the LiDAR time
    nothing, skips = validate_frame(good_frame(timestamp_s=None, sensor_timestamps_s={}), calib, InputLimits())
    assert nothing.present() == () and "no timestamp" in reasons(skips, None)[0]


def test_source_skips_pass_through(calib):
    record = SkipRecord(Modality.IR, "ir/000003.png: unreadable image file")
    clean, skips = validate_frame(good_frame(ir=None, source_skips=(record,)), calib, InputLimits())
    assert skips == [record] and clean.source_skips == ()
    assert SkipRecord.from_dict(record.to_dict()) == record
