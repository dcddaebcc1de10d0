"""Point cloud files (.bin, .npy, .pcd) and the folder source."""

from __future__ import annotations

import csv
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from edgemesh.errors import InputError
from edgemesh.io.folder_source import FolderSource, read_ir
from edgemesh.io.pointcloud import read_pcd, read_point_cloud, write_pcd
from edgemesh.modality import Modality
from edgemesh.runtime.config import InputLimits
from edgemesh.runtime.inputs import validate_frame


@pytest.fixture
def points() -> np.ndarray:
    pts = np.random.default_rng(0).normal(0, 10, (257, 4)).astype(np.float32)
    pts[3, 0] = np.nan  # ROS clouds with is_dense=False carry NaNs: the reader keeps them
    return pts


def test_bin_round_trip_and_bad_size(tmp_path: Path, points):
    path = tmp_path / "000001.bin"
    points.tofile(path)
    np.testing.assert_array_equal(read_point_cloud(path), points)
    with open(path, "ab") as fh:
        fh.write(b"\0\0\0\0")
    with pytest.raises(InputError, match="000001.bin.*rows of 4 values"):
        read_point_cloud(path)
    five = tmp_path / "nuscenes.bin"
    np.concatenate([points, points[:, :1]], axis=1).tofile(five)
    np.testing.assert_array_equal(read_point_cloud(five, bin_columns=5), points)


def test_npy_round_trip_and_refusals(tmp_path: Path, points):
    path = tmp_path / "a.npy"
    np.save(path, points[:, :3].astype(np.float64))
    out = read_point_cloud(path)
    assert out.dtype == np.float32 and out.shape == (257, 3)
    np.save(tmp_path / "obj.npy", np.array([{"x": 1}], dtype=object), allow_pickle=True)
    with pytest.raises(InputError, match="obj.npy"):
        read_point_cloud(tmp_path / "obj.npy")
    np.save(tmp_path / "flat.npy", np.zeros(12, np.float32))
    with pytest.raises(InputError, match=r"flat.npy: expected an \(N, 3\) or \(N, 4\)"):
        read_point_cloud(tmp_path / "flat.npy")


@pytest.mark.parametrize("data", ["ascii", "binary"])
def test_pcd_round_trip(tmp_path: Path, points, data):
    path = tmp_path / f"cloud_{data}.pcd"
    write_pcd(path, points, data=data)
    np.testing.assert_array_equal(read_pcd(path), points)
    write_pcd(path, points[:, :3], data=data)
    np.testing.assert_array_equal(read_point_cloud(path), points[:, :3])


@pytest.mark.parametrize("encoding", ["ascii", "binary", "binary_compressed"])
def test_pcd_written_by_pypcd4_reads_back(tmp_path: Path, points, encoding):
    pypcd4 = pytest.importorskip("pypcd4")
    pc = pypcd4.PointCloud.from_points(
        [points[:, 0], points[:, 1], points[:, 2], points[:, 3], np.arange(257, dtype=np.uint16)],
        ("x", "y", "z", "intensity", "ring"), (np.float32, np.float32, np.float32, np.float32, np.uint16))
    path = tmp_path / f"ros_{encoding}.pcd"
    pc.save(path, encoding=pypcd4.Encoding(encoding))
    np.testing.assert_allclose(read_pcd(path), points, rtol=1e-6)


def test_pcd_written_here_reads_in_pypcd4(tmp_path: Path, points):
    pypcd4 = pytest.importorskip("pypcd4")
    write_pcd(tmp_path / "x.pcd", points, data="binary")
    np.testing.assert_array_equal(pypcd4.PointCloud.from_path(tmp_path / "x.pcd").numpy(), points)


def test_pcd_errors_name_file_and_problem(tmp_path: Path, points):
    path = tmp_path / "short.pcd"
    write_pcd(path, points, data="binary")
    path.write_bytes(path.read_bytes()[:-8])
    with pytest.raises(InputError, match="short.pcd: PCD binary data: expected"):
        read_pcd(path)
    header = "VERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n"
    (tmp_path / "noxyz.pcd").write_text(header)
    with pytest.raises(InputError, match="noxyz.pcd: PCD fields: expected x, y, z, got a, b, c"):
        read_pcd(tmp_path / "noxyz.pcd")
    (tmp_path / "lzx.pcd").write_text(header.replace("FIELDS a b c", "FIELDS x y z").replace("DATA ascii", "DATA lzx"))
    with pytest.raises(InputError, match="expected ascii, binary or binary_compressed, got 'lzx'"):
        read_pcd(tmp_path / "lzx.pcd")
    with pytest.raises(InputError, match="expected a point cloud ending in"):
        read_point_cloud(tmp_path / "cloud.ply")


def _write_folder(root: Path, with_timestamps: bool) -> None:
    rng = np.random.default_rng(3)
    for sub in ("rgb", "lidar", "ir"):
        (root / sub).mkdir(parents=True)
    calib = {"format": "edgemesh-calibration", "version": 1, "T_lidar_to_cam": np.eye(4).tolist(),
             "rgb": {"width": 40, "height": 30, "K": [[30, 0, 19.5], [0, 30, 14.5], [0, 0, 1]]},
             "ir": {"width": 20, "height": 16, "K": [[15, 0, 9.5], [0, 15, 7.5], [0, 0, 1]]}}
    (root / "calibration.yaml").write_text(yaml.safe_dump(calib))
    for k, stem in enumerate(["frame_2", "frame_10", "frame_1"]):
        rgb = rng.integers(0, 255, (30, 40, 3), dtype=np.uint8)
        cv2.imwrite(str(root / "rgb" / f"{stem}.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        np.save(root / "rgb" / f"../rgb_{stem}.npy", rgb)
        if stem != "frame_10":  # LiDAR missing on one frame
            pts = rng.normal(0, 5, (50, 4)).astype(np.float32)
            if stem == "frame_1":
                write_pcd(root / "lidar" / f"{stem}.pcd", pts)
            else:
                pts.tofile(root / "lidar" / f"{stem}.bin")
        cv2.imwrite(str(root / "ir" / f"{stem}.png"), rng.integers(0, 60000, (16, 20), dtype=np.uint16))
    (root / "ir" / "frame_1.png").write_bytes(b"not a png")
    if with_timestamps:
        with open(root / "timestamps.csv", "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["stem", "timestamp_s", "lidar_timestamp_s"])
            w.writerows([["frame_1", 0.5, 0.52], ["frame_2", 0.6, 0.7], ["frame_10", 1.5, ""]])


def test_folder_source_matches_by_stem_in_natural_order(tmp_path: Path):
    _write_folder(tmp_path, with_timestamps=True)
    source = FolderSource(tmp_path)
    assert source.stems == ["frame_1", "frame_2", "frame_10"]
    frames = list(source)
    assert [f.timestamp_s for f in frames] == [0.5, 0.6, 1.5]
    assert frames[0].sensor_timestamps_s == {Modality.LIDAR: 0.52}
    np.testing.assert_array_equal(frames[1].rgb, np.load(tmp_path / "rgb_frame_2.npy"))  # RGB order kept
    assert frames[2].lidar_points is None and frames[2].ir.dtype == np.uint16
    assert frames[0].lidar_points.shape == (50, 4)
    (bad,) = frames[0].source_skips
    assert bad.sensor is Modality.IR and "unreadable" in bad.reason
    clean, skips = validate_frame(frames[1], source.calibration, InputLimits())
    assert clean.present() == (Modality.RGB, Modality.IR)
    assert any("stale" in s.reason for s in skips if s.sensor is Modality.LIDAR)


def test_folder_source_rate_and_modality_choice(tmp_path: Path):
    _write_folder(tmp_path, with_timestamps=False)
    source = FolderSource(tmp_path, modalities=(Modality.LIDAR,), rate_hz=4.0)
    frames = list(source)
    assert [f.timestamp_s for f in frames] == [0.0, 0.25]  # frame_10 has no LiDAR file
    assert all(f.rgb is None and f.ir is None for f in frames)
    with pytest.raises(InputError, match="expected a folder"):
        FolderSource(tmp_path / "nowhere")


def test_a_false_colour_ir_file_is_refused_and_a_grey_one_read(tmp_path):
    grey = np.arange(48, dtype=np.uint8).reshape(6, 8)
    cv2.imwrite(str(tmp_path / "grey.png"), np.dstack([grey] * 3))  # saved as 3 equal channels
    np.testing.assert_array_equal(read_ir(tmp_path / "grey.png"), grey)
    cv2.imwrite(str(tmp_path / "palette.png"), cv2.applyColorMap(grey, cv2.COLORMAP_JET))
    with pytest.raises(InputError, match=r"palette.png: expected a single-channel IR image, got 3 differing channels"):
        read_ir(tmp_path / "palette.png")
