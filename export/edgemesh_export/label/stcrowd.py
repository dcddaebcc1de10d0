"""STCrowd reader: ``split.json``, ``anno/<seq>.json``, ``left/<seq>/*.jpg``, ``pcd/<seq>/*.bin``
and ``camera.json`` (facts in ../shared/REFERENCE.md "Datasets").

Quirks handled: ``number`` is an int or a string (normalised to a string); the image box's
origin (centre or top-left) is decided per annotation file from the 8 projected corners
(``image_boxes``), or given; 3D and image items are matched by ``id``. Every malformed file
raises ``InputError`` naming the file and the field.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edgemesh.errors import InputError
from edgemesh_export.label.fields import integer, matrix, need, number, text_id, xyz
from edgemesh_export.label.image_boxes import BoxOriginConfig, BoxOriginDecision, box_xyxy, decide_origin
from edgemesh_export.label.types import Box3D, StcrowdCalibration, StcrowdFrame, StcrowdPerson

IMAGE_SUFFIX = ".jpg"
PCD_SUFFIX = ".bin"
PCD_COLUMNS = 4  # float32 x, y, z, intensity


def _read_json(path: Path) -> Any:
    if not path.is_file():
        raise InputError(f"{path}: expected a JSON file, none there")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: not valid JSON ({exc})") from None


def read_split(root: str | Path) -> dict[str, list[str]]:
    """``split.json``: split name -> sequence ids (as strings)."""
    path = Path(root) / "split.json"
    raw = _read_json(path)
    if not isinstance(raw, dict) or not raw:
        raise InputError(f"{path}: expected an object of split name -> list of sequence ids, got {str(raw)[:60]}")
    out = {}
    for split, seqs in raw.items():
        if not isinstance(seqs, list):
            raise InputError(f"{path}: field {split!r}: expected a list of sequence ids, got {type(seqs).__name__}")
        out[split] = [text_id(s, f"{path}: {split}[{i}]") for i, s in enumerate(seqs)]
    return out


def read_calibration(root: str | Path) -> StcrowdCalibration:
    """``camera.json``: ``p`` (3, 4), ``r`` (4, 4) or (3, 3), ``t`` (4, 4) LiDAR -> camera.

    A pixel is ``p @ r @ t @ [X; 1]``. K is ``p[:, :3]``; a non-zero ``p[:, 3]`` (a stereo
    baseline) is the camera-frame offset ``K^-1 p[:, 3]`` folded into ``T_lidar_to_cam``.
    """
    path = Path(root) / "camera.json"
    raw = _read_json(path)
    p = matrix(need(raw, "p", str(path)), (3, 4), f"{path}: p")
    r_raw = np.asarray(need(raw, "r", str(path)), dtype=object)
    r = np.eye(4)
    if r_raw.size == 9:
        r[:3, :3] = matrix(r_raw.tolist(), (3, 3), f"{path}: r")
    else:
        r = matrix(r_raw.tolist(), (4, 4), f"{path}: r")
    t = matrix(need(raw, "t", str(path)), (4, 4), f"{path}: t")
    K = p[:, :3]
    if abs(np.linalg.det(K)) < 1e-9 or K[2, 2] == 0:
        raise InputError(f"{path}: p: expected an invertible 3x3 left block (intrinsics), got {K.tolist()}")
    offset = np.eye(4)
    offset[:3, 3] = np.linalg.solve(K, p[:, 3])
    return StcrowdCalibration(K=K / K[2, 2], T_lidar_to_cam=offset @ r @ t)


def read_points(path: str | Path) -> np.ndarray:
    """``pcd/<seq>/<frame>.bin``: float32 (N, 4) x, y, z, intensity in the LiDAR frame."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: expected a point-cloud .bin file, none there")
    data = np.fromfile(path, dtype=np.float32)
    if data.size % PCD_COLUMNS:
        raise InputError(f"{path}: expected float32 N x {PCD_COLUMNS} (x, y, z, intensity), "
                         f"got {data.size} floats ({data.size % PCD_COLUMNS} left over)")
    return data.reshape(-1, PCD_COLUMNS)


@dataclass(frozen=True)
class _ImageItem:
    number: str
    occlusion: int | None
    position: np.ndarray  # (2,)
    dimension: np.ndarray  # (2,)
    corners: np.ndarray | None  # (8, 2)


def _corners(value: Any, where: str) -> np.ndarray | None:
    if value is None or (isinstance(value, list) and not value):
        return None
    if not isinstance(value, list) or len(value) != 8:
        raise InputError(f"{where}: expected 8 projected corners, got {str(value)[:60]}")
    pts = [xyz(p, f"{where}[{i}]", ("x", "y")) if isinstance(p, dict) else matrix(p, (1, 2), f"{where}[{i}]")[0]
           for i, p in enumerate(value)]
    return np.stack(pts)


def _image_items(frame: dict, where: str) -> tuple[str | None, dict[str, _ImageItem]]:
    images = frame.get("images") or []
    if not isinstance(images, list):
        raise InputError(f"{where}.images: expected a list, got {type(images).__name__}")
    name, items = None, {}
    for k, image in enumerate(images[:1]):  # the left camera: the first image entry
        w = f"{where}.images[{k}]"
        name = str(need(image, "image_name", w))
        for i, it in enumerate(need(image, "items", w)):
            wi = f"{w}.items[{i}]"
            occ = it.get("occlusion") if isinstance(it, dict) else None
            items[text_id(need(it, "id", wi), f"{wi}.id")] = _ImageItem(
                number=text_id(need(it, "number", wi), f"{wi}.number"),
                occlusion=None if occ is None else integer(occ, f"{wi}.occlusion"),
                position=xyz(need(it, "boundingbox", wi), f"{wi}.boundingbox", ("x", "y")),
                dimension=xyz(need(it, "dimension", wi), f"{wi}.dimension", ("x", "y")),
                corners=_corners(it.get("points"), f"{wi}.points"))
    return name, items


def _yaw(value: Any, where: str) -> float:
    return number(need(value, "z", where), f"{where}.z") if isinstance(value, dict) else number(value, where)


def _person(it: dict, image_item: _ImageItem | None, origin: str | None, where: str) -> StcrowdPerson:
    box = Box3D(xyz(need(it, "position", where), f"{where}.position"),
                xyz(need(it, "boundingbox", where), f"{where}.boundingbox"),
                _yaw(need(it, "rotation", where), f"{where}.rotation"))
    if np.any(box.size_m <= 0):
        raise InputError(f"{where}.boundingbox: expected positive sizes, got {box.size_m.tolist()}")
    box_2d = None
    if image_item is not None and origin is not None:
        box_2d = box_xyxy(image_item.position, image_item.dimension, origin)
    return StcrowdPerson(
        item_id=text_id(need(it, "id", where), f"{where}.id"),
        number=text_id(need(it, "number", where), f"{where}.number"),
        category=str(it.get("category", "")),
        box3d=box,
        occlusion=integer(need(it, "occlusion", where), f"{where}.occlusion"),
        point_count=integer(need(it, "pointCount", where), f"{where}.pointCount"),
        box_xyxy=box_2d,
        image_occlusion=None if image_item is None else image_item.occlusion,
    )


def _decide(path: Path, parsed: list[tuple[str | None, dict[str, _ImageItem]]], given: str | None,
            config: BoxOriginConfig) -> BoxOriginDecision:
    if given is not None:
        return BoxOriginDecision(given, {}, 0, "given")
    voters = [it for _, items in parsed for it in items.values() if it.corners is not None]
    if not voters:
        return decide_origin(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros((0, 8, 2)), str(path), config)
    return decide_origin(np.stack([v.position for v in voters]), np.stack([v.dimension for v in voters]),
                         np.stack([v.corners for v in voters]), str(path), config)


def read_sequence(root: str | Path, sequence: str, box_origin: str | None = None,
                  config: BoxOriginConfig = BoxOriginConfig()) -> tuple[list[StcrowdFrame], BoxOriginDecision]:
    """Frames of ``anno/<sequence>.json`` and the image-box origin used for them."""
    root = Path(root)
    path = root / "anno" / f"{sequence}.json"
    raw = _read_json(path)
    frames_raw = need(raw, "frames", str(path))
    if not isinstance(frames_raw, list):
        raise InputError(f"{path}: frames: expected a list, got {type(frames_raw).__name__}")
    parsed = [_image_items(f, f"{path}: frames[{i}]") for i, f in enumerate(frames_raw)]
    decision = _decide(path, parsed, box_origin, config)
    frames = []
    for i, (frame, (image_name, image_items)) in enumerate(zip(frames_raw, parsed)):
        where = f"{path}: frames[{i}]"
        frame_name = str(need(frame, "frame_name", where))
        items_raw = need(frame, "items", where)
        if not isinstance(items_raw, list):
            raise InputError(f"{where}.items: expected a list, got {type(items_raw).__name__}")
        people = []
        for k, it in enumerate(items_raw):
            w = f"{where}.items[{k}]"
            people.append(_person(it, image_items.get(text_id(need(it, "id", w), f"{w}.id")), decision.origin, w))
        image_stem = Path(image_name).name if image_name else Path(frame_name).stem + IMAGE_SUFFIX
        if not Path(image_stem).suffix:
            image_stem += IMAGE_SUFFIX
        frames.append(StcrowdFrame(sequence, frame_name, root / "left" / sequence / image_stem,
                                   root / "pcd" / sequence / (Path(frame_name).stem + PCD_SUFFIX), tuple(people)))
    return frames, decision


def iter_frames(root: str | Path, splits: tuple[str, ...] | None = None, box_origin: str | None = None,
                config: BoxOriginConfig = BoxOriginConfig()) -> Iterator[tuple[StcrowdFrame, BoxOriginDecision]]:
    """Every frame of the sequences that ``split.json`` lists (all splits, or those named)."""
    split = read_split(root)
    unknown = [s for s in (splits or ()) if s not in split]
    if unknown:
        raise InputError(f"{Path(root) / 'split.json'}: expected splits {sorted(split)}, asked for {unknown}")
    sequences = dict.fromkeys(s for name in (splits or tuple(split)) for s in split[name])
    for sequence in sequences:
        frames, decision = read_sequence(root, sequence, box_origin, config)
        for frame in frames:
            yield frame, decision
