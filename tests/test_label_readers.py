"""STCrowd / LLVIP readers on fixture files in the real formats, malformed ones included; LiDAR filter."""

from __future__ import annotations

import json

import numpy as np
import pytest

from edgemesh.errors import InputError
from edgemesh_export.label import llvip, stcrowd
from edgemesh_export.label.image_boxes import decide_origin
from edgemesh_export.label.lidar_filter import person_points
from edgemesh_export.label.types import Box3D
from label_datasets import voc_xml, write_llvip, write_stcrowd
from label_fixtures import world_people


@pytest.fixture(scope="module")
def wp():
    return world_people()


@pytest.fixture(scope="module")
def st_root(tmp_path_factory, wp):
    return write_stcrowd(tmp_path_factory.mktemp("stcrowd"), wp, frames=2)


def test_stcrowd_frames_people_and_quirks(st_root, wp):
    frames = list(stcrowd.iter_frames(st_root))
    assert len(frames) == 2
    frame, decision = frames[0]
    assert decision.origin == "center" and decision.decided_by == "corners"
    assert [p.number for p in frame.people] == ["1", "2", "3", "4", "5"]  # int and string numbers alike
    assert frame.image_path.is_file() and frame.pcd_path.is_file()
    assert frame.key == "1__000000"
    assert [p.occlusion for p in frame.people][-2:] == [2, 0]
    points = stcrowd.read_points(frame.pcd_path)
    assert points.shape == wp.points_lidar.shape and points.dtype == np.float32


def test_top_left_boxes_are_detected_and_read_the_same(tmp_path, st_root, wp):
    write_stcrowd(tmp_path, wp, frames=1, origin="top_left")
    (frame_tl, decision), = stcrowd.iter_frames(tmp_path)
    frame_c, _ = next(stcrowd.iter_frames(st_root))
    assert decision.origin == "top_left"
    for a, b in zip(frame_tl.people, frame_c.people):
        np.testing.assert_allclose(a.box_xyxy, b.box_xyxy, atol=1e-6)
    # forcing the wrong origin shifts every box by half its size
    (forced, _), = stcrowd.iter_frames(tmp_path, box_origin="center")
    assert not np.allclose(forced.people[0].box_xyxy, frame_c.people[0].box_xyxy, atol=5)


def test_ambiguous_or_undecidable_origin_raises(tmp_path, wp):
    write_stcrowd(tmp_path, wp, frames=1)
    path = tmp_path / "anno" / "1.json"
    raw = json.loads(path.read_text())
    for item in raw["frames"][0]["images"][0]["items"]:
        item.pop("points")
    path.write_text(json.dumps(raw))
    with pytest.raises(InputError, match=r"1\.json.*centre or the top-left"):
        list(stcrowd.iter_frames(tmp_path))
    pos, dim = np.array([[10.0, 10.0]]), np.array([[4.0, 4.0]])
    corners = np.array([[[9.0, 9.0]] * 4 + [[13.0, 13.0]] * 4])  # centre 11: between both hypotheses
    with pytest.raises(InputError, match="ambiguous"):
        decide_origin(pos, dim, corners, "x.json")


def test_calibration_folds_the_projection_offset(tmp_path, st_root, wp):
    calib = stcrowd.read_calibration(st_root)
    np.testing.assert_allclose(calib.K, wp.K)
    np.testing.assert_allclose(calib.T_lidar_to_cam, wp.T_lidar_to_cam, atol=1e-12)
    p = np.concatenate([wp.K, np.array([[-50.0], [3.0], [0.0]])], axis=1)
    (tmp_path / "camera.json").write_text(json.dumps({"p": p.tolist(), "r": np.eye(3).tolist(), "t": np.eye(4).tolist()}))
    calib = stcrowd.read_calibration(tmp_path)
    x = np.array([1.0, -0.5, 7.0])
    cam = calib.T_lidar_to_cam[:3, :3] @ x + calib.T_lidar_to_cam[:3, 3]
    uvw = p @ np.append(x, 1.0)
    np.testing.assert_allclose((calib.K @ cam)[:2] / cam[2], uvw[:2] / uvw[2], atol=1e-9)


@pytest.mark.parametrize("edit, match", [
    (lambda raw: raw["frames"][0]["items"][0].pop("pointCount"), r"1\.json: frames\[0\]\.items\[0\]: missing field 'pointCount'"),
    (lambda raw: raw["frames"][0]["items"][1].update(occlusion="heavy"), r"items\[1\]\.occlusion: expected a number, got 'heavy'"),
    (lambda raw: raw["frames"][0]["items"][0]["position"].pop("y"), r"items\[0\]\.position: missing field 'y'"),
    (lambda raw: raw["frames"][0]["items"][0].update(number=None), r"items\[0\]\.number: expected an int or string id"),
    (lambda raw: raw["frames"][0]["images"][0]["items"][0].update(points=[[1, 2]]), r"points: expected 8 projected corners"),
    (lambda raw: raw.pop("frames"), r"1\.json: missing field 'frames'"),
])
def test_malformed_annotation_names_file_and_field(tmp_path, wp, edit, match):
    write_stcrowd(tmp_path, wp, frames=1)
    path = tmp_path / "anno" / "1.json"
    raw = json.loads(path.read_text())
    edit(raw)
    path.write_text(json.dumps(raw))
    with pytest.raises(InputError, match=match):
        list(stcrowd.iter_frames(tmp_path))


def test_malformed_calibration_points_and_json(tmp_path, wp):
    write_stcrowd(tmp_path, wp, frames=1)
    (tmp_path / "camera.json").write_text(json.dumps({"p": [[1, 0, 0], [0, 1, 0]], "r": np.eye(4).tolist(), "t": np.eye(4).tolist()}))
    with pytest.raises(InputError, match=r"camera\.json: p: expected a 3x4 matrix"):
        stcrowd.read_calibration(tmp_path)
    bad = tmp_path / "pcd" / "1" / "000000.bin"
    np.arange(5, dtype=np.float32).tofile(bad)
    with pytest.raises(InputError, match=r"000000\.bin: expected float32 N x 4"):
        stcrowd.read_points(bad)
    (tmp_path / "split.json").write_text("{not json")
    with pytest.raises(InputError, match=r"split\.json: not valid JSON"):
        stcrowd.read_split(tmp_path)


def test_lidar_filter_keeps_the_persons_returns(wp):
    """Eq. 3.2 with the true mesh's box keeps nearly all of its returns and almost nothing else."""
    for verts, obj, pts_true in zip(wp.vertices_lidar, wp.person_ids, wp.points_cam):
        lo, hi = verts.min(axis=0), verts.max(axis=0)
        kept = person_points(wp.points_lidar, Box3D((lo + hi) / 2, hi - lo, 0.0), wp.T_lidar_to_cam, wp.K, wp.image_hw)
        assert len(kept) >= 0.85 * len(pts_true)
        d = np.linalg.norm(kept[:, None] - pts_true[None], axis=-1).min(axis=1)
        assert np.mean(d < 1e-4) >= 0.95  # kept points are the person's own returns


def test_llvip_reader_and_malformed_xml(tmp_path):
    write_llvip(tmp_path, frames=2)
    frames = list(llvip.iter_frames(tmp_path))
    assert [f.stem for f in frames] == ["190001", "190002"] and frames[0].image_hw == (256, 320)
    np.testing.assert_array_equal(frames[1].people[0].box_xyxy, [50, 60, 100, 200])
    assert len(frames[0].people) == 3
    ann = tmp_path / "Annotations"
    (ann / "190001.xml").write_text(voc_xml((256, 320), [(1, 2, 30, 40)], name="car"))
    assert llvip.read_annotation(ann / "190001.xml")[1] == ()  # non-person objects are skipped
    (ann / "190001.xml").write_text(voc_xml((256, 320), [(1, 2, 30, 40)]).replace("<ymax>40</ymax>", ""))
    with pytest.raises(InputError, match=r"190001\.xml: object\[0\]/bndbox: missing field <ymax>"):
        llvip.read_annotation(ann / "190001.xml")
    (ann / "190001.xml").write_text(voc_xml((256, 320), [(30, 2, 10, 40)]))
    with pytest.raises(InputError, match="expected xmin < xmax"):
        llvip.read_annotation(ann / "190001.xml")
    (ann / "190001.xml").write_text("<annotation><size>")
    with pytest.raises(InputError, match=r"190001\.xml: not valid XML"):
        llvip.read_annotation(ann / "190001.xml")
    (ann / "190001.xml").write_text(voc_xml((256, 320), [(1, 2, 30, 40)]))
    (tmp_path / "infrared" / "train" / "190002.jpg").unlink()
    with pytest.raises(InputError, match="infrared twin"):
        list(llvip.iter_frames(tmp_path))
