"""A frame source over a folder of images and point clouds with a calibration file.

Layout (each sensor folder optional; files matched across folders by stem)::

    ROOT/calibration.yaml        # edgemesh.runtime.calibration format
    ROOT/rgb/<stem>.png|jpg      # colour images (read as RGB)
    ROOT/lidar/<stem>.bin|pcd|npy
    ROOT/ir/<stem>.png           # 8- or 16-bit single channel
    ROOT/timestamps.csv          # optional: stem,timestamp_s[,rgb_timestamp_s,lidar_timestamp_s,ir_timestamp_s]

Without ``timestamps.csv`` frame k is at ``k / rate_hz``. Frames come in natural stem order
(``frame_2`` before ``frame_10``). A file that cannot be read becomes a skip record on its
frame (``SensorFrame.source_skips``), never an exception in the loop.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path
from typing import Iterator, Sequence

import cv2
import numpy as np

from edgemesh.errors import InputError
from edgemesh.io.ir_image import single_channel_ir
from edgemesh.io.pointcloud import POINT_CLOUD_SUFFIXES, read_point_cloud
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.inputs import SensorFrame, SkipRecord

SUFFIXES = {Modality.RGB: (".png", ".jpg", ".jpeg"), Modality.LIDAR: POINT_CLOUD_SUFFIXES, Modality.IR: (".png", ".tif", ".tiff")}
TIMESTAMPS_FILE = "timestamps.csv"
CALIBRATION_FILE = "calibration.yaml"


def natural_key(stem: str) -> list:
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", stem)]


def _index_folder(folder: Path, suffixes: Sequence[str]) -> dict[str, Path]:
    files: dict[str, Path] = {}
    for path in folder.iterdir() if folder.is_dir() else ():
        if path.is_file() and path.suffix.lower() in suffixes:
            if path.stem in files:
                raise InputError(f"{folder}: two files share the stem {path.stem!r}: {files[path.stem].name}, {path.name}")
            files[path.stem] = path
    return files


def _read_timestamps(path: Path, stems: list[str]) -> dict[str, dict[str, float]]:
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    if not rows or "stem" not in rows[0] or "timestamp_s" not in rows[0]:
        raise InputError(f"{path}: expected a header with columns stem,timestamp_s[,rgb_timestamp_s,...]")
    table: dict[str, dict[str, float]] = {}
    for lineno, row in enumerate(rows, 2):
        try:
            table[row["stem"]] = {k: float(v) for k, v in row.items() if k != "stem" and v not in (None, "")}
        except ValueError:
            raise InputError(f"{path}:{lineno}: expected numbers, got {row}") from None
    missing = [s for s in stems if s not in table]
    if missing:
        raise InputError(f"{path}: no row for stem(s) {', '.join(missing[:5])}{' ...' if len(missing) > 5 else ''}")
    return table


def read_rgb(path: Path) -> np.ndarray:
    img = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if img is None:
        raise InputError(f"{path}: unreadable image file")
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def read_ir(path: Path) -> np.ndarray:
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise InputError(f"{path}: unreadable image file")
    return single_channel_ir(img, str(path))


class FolderSource:
    """Iterate SensorFrames over ``root``; ``modalities`` picks the sensors read (the others stay None)."""

    def __init__(self, root: str | Path, modalities: Sequence[Modality] = MODALITIES, rate_hz: float = 10.0,
                 calibration: Calibration | str | Path | None = None) -> None:
        self.root = Path(root)
        if not self.root.is_dir():
            raise InputError(f"{self.root}: expected a folder of rgb/, lidar/, ir/ files, none exists there")
        if not rate_hz > 0:
            raise InputError(f"rate_hz: expected > 0, got {rate_hz}")
        self.rate_hz = float(rate_hz)
        self.modalities = tuple(m for m in MODALITIES if m in set(modalities))
        self.files = {m: _index_folder(self.root / m.value, SUFFIXES[m]) for m in self.modalities}
        self.stems = sorted({s for files in self.files.values() for s in files}, key=natural_key)
        if not self.stems:
            raise InputError(f"{self.root}: no {', '.join(m.value for m in self.modalities)} files found "
                             f"(expected e.g. rgb/000000.png, lidar/000000.bin)")
        if isinstance(calibration, Calibration):
            self.calibration = calibration
        else:
            self.calibration = Calibration.load(Path(calibration) if calibration else self.root / CALIBRATION_FILE)
        ts_path = self.root / TIMESTAMPS_FILE
        self.timestamps = _read_timestamps(ts_path, self.stems) if ts_path.is_file() else None

    def __len__(self) -> int:
        return len(self.stems)

    def frame(self, index: int) -> SensorFrame:
        stem = self.stems[index]
        data: dict[Modality, np.ndarray | None] = {m: None for m in MODALITIES}
        skips: list[SkipRecord] = []
        readers = {Modality.RGB: read_rgb, Modality.LIDAR: read_point_cloud, Modality.IR: read_ir}
        for m in self.modalities:
            path = self.files[m].get(stem)
            if path is None:
                continue
            try:
                data[m] = readers[m](path)
            except InputError as exc:
                skips.append(SkipRecord(m, str(exc)))
        row = self.timestamps[stem] if self.timestamps else {"timestamp_s": index / self.rate_hz}
        sensor_t = {m: row[f"{m.value}_timestamp_s"] for m in MODALITIES if f"{m.value}_timestamp_s" in row}
        return SensorFrame(
            frame_index=index, timestamp_s=row.get("timestamp_s"), rgb=data[Modality.RGB],
            lidar_points=data[Modality.LIDAR], ir=data[Modality.IR],
            sensor_timestamps_s=sensor_t, source_skips=tuple(skips),
        )

    def __iter__(self) -> Iterator[SensorFrame]:
        for index in range(len(self.stems)):
            yield self.frame(index)
