"""LLVIP reader: Pascal VOC ``Annotations/<stem>.xml`` (one file for both modalities),
``visible/{train,test}/<stem>.jpg`` and ``infrared/{train,test}/<stem>.jpg``.

XML is parsed with defusedxml (entity-expansion and external-entity attacks refused).
Malformed files raise ``InputError`` naming the file and the field.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from xml.etree.ElementTree import Element, ParseError

import numpy as np
from defusedxml import ElementTree as SafeET

from edgemesh.errors import InputError
from edgemesh_export.label.fields import number
from edgemesh_export.label.types import LlvipFrame, LlvipPerson

SOURCE_SPLITS = ("train", "test")
PERSON_NAMES = ("person",)  # VOC object names kept


def _text(node: Element, tag: str, where: str) -> str:
    child = node.find(tag)
    if child is None or child.text is None or not child.text.strip():
        raise InputError(f"{where}: missing field <{tag}>")
    return child.text.strip()


def read_annotation(path: str | Path) -> tuple[tuple[int, int], tuple[LlvipPerson, ...]]:
    """One VOC file -> (image (H, W), people). Boxes are xmin, ymin, xmax, ymax in pixels."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: expected a Pascal VOC annotation file, none there")
    try:
        root = SafeET.parse(path).getroot()
    except ParseError as exc:
        raise InputError(f"{path}: not valid XML ({exc})") from None
    size = root.find("size")
    if size is None:
        raise InputError(f"{path}: missing field <size>")
    hw = tuple(int(number(_text(size, k, f"{path}: size"), f"{path}: size/{k}")) for k in ("height", "width"))
    if min(hw) <= 0:
        raise InputError(f"{path}: size: expected positive width and height, got {hw[1]} x {hw[0]}")
    people = []
    for i, obj in enumerate(root.findall("object")):
        where = f"{path}: object[{i}]"
        if _text(obj, "name", where) not in PERSON_NAMES:
            continue
        bnd = obj.find("bndbox")
        if bnd is None:
            raise InputError(f"{where}: missing field <bndbox>")
        box = np.array([number(_text(bnd, k, f"{where}/bndbox"), f"{where}/bndbox/{k}")
                        for k in ("xmin", "ymin", "xmax", "ymax")], np.float64)
        if box[2] <= box[0] or box[3] <= box[1]:
            raise InputError(f"{where}/bndbox: expected xmin < xmax and ymin < ymax, got {box.tolist()}")
        people.append(LlvipPerson(box))
    return (hw[0], hw[1]), tuple(people)


def iter_frames(root: str | Path, source_splits: tuple[str, ...] = SOURCE_SPLITS) -> Iterator[LlvipFrame]:
    """Every visible image with its infrared twin and annotation, in name order."""
    root = Path(root)
    found = False
    for split in source_splits:
        folder = root / "visible" / split
        if not folder.is_dir():
            continue
        for visible in sorted(folder.glob("*.jpg")):
            found = True
            infrared = root / "infrared" / split / visible.name
            if not infrared.is_file():
                raise InputError(f"{visible}: expected its infrared twin {infrared}, none there")
            hw, people = read_annotation(root / "Annotations" / f"{visible.stem}.xml")
            yield LlvipFrame(visible.stem, split, visible, infrared, hw, people)
    if not found:
        raise InputError(f"{root}: expected images in visible/{{{','.join(source_splits)}}}/*.jpg, found none")
