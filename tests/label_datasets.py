"""Tiny STCrowd and LLVIP folders in the real formats, written by the tests.

The STCrowd fixture is built from the synthetic label scene (tests/label_fixtures.py): its
real LiDAR scan becomes ``pcd/<seq>/*.bin``, the rig's calibration ``camera.json``, each
person's true mesh gives the 3D box (LiDAR frame) and the image box with its 8 projected
corners. One extra annotated person has occlusion 2 and one stands where there are no returns.
"""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np

from edgemesh.vision.lidar_projection import project_points
from label_fixtures import WorldPeople

IMAGE_HW = (480, 640)


def _image(rng: np.random.Generator, hw=IMAGE_HW) -> np.ndarray:
    base = cv2.resize(rng.integers(40, 220, (hw[0] // 16, hw[1] // 16, 3), dtype=np.uint8), (hw[1], hw[0]))
    return base


def _corners(center: np.ndarray, size: np.ndarray) -> np.ndarray:
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], np.float64)
    return center + signs * size / 2


def _to_cam(T: np.ndarray, x: np.ndarray) -> np.ndarray:
    return x @ T[:3, :3].T + T[:3, 3]


def _person_items(index: int, center: np.ndarray, size: np.ndarray, occlusion: int, point_count: int,
                  wp: WorldPeople, origin: str, vertices: np.ndarray | None) -> tuple[dict, dict]:
    """(3D item, image item) with ``number`` alternating int and string."""
    number = index + 1 if index % 2 == 0 else str(index + 1)
    item3d = {"id": f"p{index}", "number": number, "category": "person",
              "position": dict(zip("xyz", map(float, center))), "boundingbox": dict(zip("xyz", map(float, size))),
              "rotation": 0.0, "occlusion": occlusion, "pointCount": point_count}
    corners = project_points(_to_cam(wp.T_lidar_to_cam, _corners(center, size)), wp.K)
    source = _to_cam(wp.T_lidar_to_cam, vertices) if vertices is not None else _to_cam(wp.T_lidar_to_cam, _corners(center, size))
    uv = project_points(source, wp.K)
    lo, hi = uv.min(axis=0), uv.max(axis=0)
    pos = (lo + hi) / 2 if origin == "center" else lo
    item2d = {"id": f"p{index}", "number": number, "occlusion": occlusion,
              "boundingbox": {"x": float(pos[0]), "y": float(pos[1])},
              "dimension": {"x": float(hi[0] - lo[0]), "y": float(hi[1] - lo[1])},
              "points": [{"x": float(u), "y": float(v)} for u, v in corners]}
    return item3d, item2d


def write_stcrowd(root: Path, wp: WorldPeople, frames: int = 3, origin: str = "center", seq: str = "1") -> Path:
    """A one-sequence STCrowd folder with ``frames`` copies of the scan (different images)."""
    rng = np.random.default_rng(3)
    for sub in ("anno", f"left/{seq}", f"pcd/{seq}"):
        (root / sub).mkdir(parents=True, exist_ok=True)
    (root / "split.json").write_text(json.dumps({"train": [int(seq)], "val": []}))
    p = np.concatenate([wp.K, np.zeros((3, 1))], axis=1)
    (root / "camera.json").write_text(json.dumps({"p": p.tolist(), "r": np.eye(4).tolist(), "t": wp.T_lidar_to_cam.tolist()}))
    items3d, items2d = [], []
    for i, (verts, obj) in enumerate(zip(wp.vertices_lidar, wp.person_ids)):
        lo, hi = verts.min(axis=0), verts.max(axis=0)
        a, b = _person_items(i, (lo + hi) / 2, hi - lo, 0, int((wp.object_id == obj).sum()), wp, origin, verts)
        items3d.append(a)
        items2d.append(b)
    extra = [((6.0, -3.0, -0.3), 2), ((9.0, 5.5, -0.3), 0)]  # occluded person; person where no returns are
    for k, (c, occ) in enumerate(extra, start=len(items3d)):
        a, b = _person_items(k, np.array(c), np.array([0.5, 0.6, 1.7]), occ, 0, wp, origin, None)
        items3d.append(a)
        items2d.append(b)
    anno_frames = []
    for f in range(frames):
        name = f"{f:06d}"
        cv2.imwrite(str(root / "left" / seq / f"{name}.jpg"), _image(rng))
        wp.points_lidar.astype(np.float32).tofile(root / "pcd" / seq / f"{name}.bin")
        anno_frames.append({"frameId": f, "frame_name": f"{name}.bin", "items": items3d,
                            "images": [{"image_name": f"left/{seq}/{name}.jpg", "items": items2d}]})
    (root / "anno" / f"{seq}.json").write_text(json.dumps({"group_id": int(seq), "total_number": len(items3d),
                                                          "frames": anno_frames}))
    return root


def voc_xml(hw: tuple[int, int], boxes: list[tuple[int, int, int, int]], name: str = "person") -> str:
    objects = "".join(f"<object><name>{name}</name><bndbox><xmin>{b[0]}</xmin><ymin>{b[1]}</ymin>"
                      f"<xmax>{b[2]}</xmax><ymax>{b[3]}</ymax></bndbox></object>" for b in boxes)
    return (f"<annotation><filename>x.jpg</filename><size><width>{hw[1]}</width><height>{hw[0]}</height>"
            f"<depth>3</depth></size>{objects}</annotation>")


def write_llvip(root: Path, frames: int = 3, hw: tuple[int, int] = (256, 320)) -> Path:
    """An LLVIP folder: ``frames`` visible/infrared pairs (train) with two people each."""
    rng = np.random.default_rng(4)
    for sub in ("Annotations", "visible/train", "infrared/train"):
        (root / sub).mkdir(parents=True, exist_ok=True)
    for f in range(frames):
        stem = f"{190001 + f:06d}"
        boxes = [(40 + 10 * f, 60, 90 + 10 * f, 200), (200, 50, 240, 150), (300, 10, 304, 14)]  # last: too small
        (root / "Annotations" / f"{stem}.xml").write_text(voc_xml(hw, boxes))
        cv2.imwrite(str(root / "visible" / "train" / f"{stem}.jpg"), _image(rng, hw))
        cv2.imwrite(str(root / "infrared" / "train" / f"{stem}.jpg"), _image(rng, hw)[..., 0])
    return root
