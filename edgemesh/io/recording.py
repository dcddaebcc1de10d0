"""Read an edgemesh recording folder frame by frame (numpy, OpenCV and PyYAML only).

Layout (docs/recording_format.md): ``calibration.yaml``, ``timestamps.jsonl`` (one line per
frame: per-sensor timestamps, null = no data), ``rgb/NNNNNN.png``, ``lidar/NNNNNN.bin``
(float32 N x 4), ``ir/NNNNNN.png``, optional ``gt.jsonl`` and ``recording.yaml``.
A sensor is missing in a frame when its timestamp is null, its file is absent, or its file
does not decode; the frame still loads, with the reason in ``Frame.missing``. RGB comes
back in RGB channel order. The calibration is the runtime's ``edgemesh.runtime.calibration``.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from edgemesh.errors import InputError
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.safe_yaml import safe_load

LIDAR_FIELDS = 4  # x, y, z, intensity (STCrowd's layout)
_FILES = {Modality.RGB: ("rgb", ".png"), Modality.LIDAR: ("lidar", ".bin"), Modality.IR: ("ir", ".png")}


@dataclass(frozen=True)
class Frame:
    """One frame. Data is None for a missing sensor; ``missing`` maps it to the reason."""

    index: int
    timestamps_s: dict[Modality, float | None]
    rgb: np.ndarray | None  # (H, W, 3) uint8, RGB order
    lidar: np.ndarray | None  # (N, 4) float32, LiDAR frame
    ir: np.ndarray | None  # (H, W) uint8
    missing: dict[Modality, str]

    def available(self, modality: Modality) -> bool:
        return modality not in self.missing

    @property
    def presence(self) -> tuple[bool, bool, bool]:
        """Availability in canonical order (rgb, lidar, ir)."""
        return tuple(self.available(m) for m in MODALITIES)  # type: ignore[return-value]


def _read_lidar(path: Path) -> np.ndarray:
    raw = np.fromfile(path, dtype="<f4")
    if raw.size % LIDAR_FIELDS:
        raise InputError(f"{path}: expected float32 N x {LIDAR_FIELDS}, got {raw.size} floats")
    return raw.reshape(-1, LIDAR_FIELDS).astype(np.float32, copy=False)


def _read_image(path: Path, colour: bool) -> np.ndarray:
    data = np.fromfile(path, dtype=np.uint8)
    image = cv2.imdecode(data, cv2.IMREAD_COLOR if colour else cv2.IMREAD_GRAYSCALE) if data.size else None
    if image is None:
        raise InputError(f"{path}: expected a decodable image, got {data.size} bytes that do not decode")
    return cv2.cvtColor(image, cv2.COLOR_BGR2RGB) if colour else image


class Recording:
    """A recording on disk. ``len``, indexing and iteration give ``Frame`` objects."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        if not self.path.is_dir():
            raise InputError(f"recording: expected a folder at {self.path}, found none")
        self.calibration = Calibration.load(self.path / "calibration.yaml")
        meta_path = self.path / "recording.yaml"
        self.meta: dict = safe_load(meta_path.read_text(encoding="utf-8")) if meta_path.is_file() else {}
        self._stamps = self._read_stamps()
        self._gt: list[dict] | None = None

    def _read_stamps(self) -> list[dict[Modality, float | None]]:
        path = self.path / "timestamps.jsonl"
        if not path.is_file():  # no stamps: frames are the union of the file names, untimed
            stems = sorted({p.stem for sub, ext in _FILES.values() for p in (self.path / sub).glob(f"*{ext}")})
            indices = [int(s) for s in stems if s.isdigit()]
            count = max(indices) + 1 if indices else 0
            return [{m: None for m in MODALITIES} for _ in range(count)]
        stamps = []
        for line_no, line in enumerate(path.read_text(encoding="utf-8").splitlines()):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
            except json.JSONDecodeError as exc:
                raise InputError(f"{path}:{line_no + 1}: expected a JSON object per line, got {exc}") from None
            if row.get("frame") != len(stamps):
                raise InputError(f"{path}:{line_no + 1}: expected frame {len(stamps)}, got {row.get('frame')!r}")
            stamps.append({m: (None if row.get(m.value) is None else float(row[m.value])) for m in MODALITIES})
        return stamps

    def __len__(self) -> int:
        return len(self._stamps)

    def __iter__(self) -> Iterator[Frame]:
        for i in range(len(self)):
            yield self[i]

    def file_of(self, index: int, modality: Modality) -> Path:
        sub, ext = _FILES[modality]
        return self.path / sub / f"{index:06d}{ext}"

    def __getitem__(self, index: int) -> Frame:
        if not 0 <= index < len(self):
            raise IndexError(f"frame index: expected 0..{len(self) - 1}, got {index}")
        stamps = self._stamps[index]
        data: dict[Modality, np.ndarray | None] = {m: None for m in MODALITIES}
        missing: dict[Modality, str] = {}
        timed = (self.path / "timestamps.jsonl").is_file()
        for m in MODALITIES:
            path = self.file_of(index, m)
            if timed and stamps[m] is None:
                missing[m] = "no timestamp (sensor gave no data)"
            elif not path.is_file():
                missing[m] = f"file absent: {path.name}"
            else:
                try:
                    data[m] = _read_lidar(path) if m is Modality.LIDAR else _read_image(path, m is Modality.RGB)
                except InputError as exc:
                    missing[m] = str(exc)
        return Frame(index, stamps, data[Modality.RGB], data[Modality.LIDAR], data[Modality.IR], missing)

    def ground_truth(self, index: int) -> dict | None:
        """The ``gt.jsonl`` record of a frame, None when the recording has no ground truth."""
        if self._gt is None:
            path = self.path / "gt.jsonl"
            if not path.is_file():
                return None
            self._gt = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
        return self._gt[index] if index < len(self._gt) else None
