"""Frame sources for the runtime: a recording folder, a folder of images and point clouds, or a ROS bag.

``open_source(path, sensors)`` picks by layout: a folder with ``timestamps.jsonl`` or
``recording.yaml`` is an edgemesh recording (``edgemesh.io.recording``), a ROS 1 ``.bag`` file or a
ROS 2 bag (``metadata.yaml`` folder, ``.mcap``, ``.db3``) a ``BagSource`` (``edgemesh.io.bag_source``;
needs the ``bag`` extra and a calibration file), any other folder a ``FolderSource`` (``rgb/``,
``lidar/``, ``ir/`` files matched by stem). The two folders carry their ``calibration.yaml``. A recording's sensor without data in a frame (null timestamp) is simply
absent; a file that is missing or does not decode becomes a skip record on its frame.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterator, Protocol, Sequence

from edgemesh.errors import InputError
from edgemesh.io.bag_source import BagSource, is_bag
from edgemesh.io.folder_source import FolderSource
from edgemesh.io.recording import Frame, Recording
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.inputs import SensorFrame, SkipRecord


class Source(Protocol):
    calibration: Calibration

    def __len__(self) -> int: ...

    def __iter__(self) -> Iterator[SensorFrame]: ...


def sensor_frame(frame: Frame, sensors: Sequence[Modality] = MODALITIES) -> SensorFrame:
    """A recording Frame as a SensorFrame: per-sensor timestamps, unreadable files as skip records."""
    data = {m: (frame.rgb, frame.lidar, frame.ir)[k] for k, m in enumerate(MODALITIES)}
    skips = tuple(SkipRecord(m, reason, stage="source") for m, reason in frame.missing.items()
                  if m in sensors and frame.timestamps_s.get(m) is not None)
    stamps = {m: t for m, t in frame.timestamps_s.items() if t is not None and m in sensors}
    keep = {m: (data[m] if m in sensors else None) for m in MODALITIES}
    return SensorFrame(frame_index=frame.index, timestamp_s=None, rgb=keep[Modality.RGB],
                       lidar_points=keep[Modality.LIDAR], ir=keep[Modality.IR], sensor_timestamps_s=stamps,
                       source_skips=skips)


class RecordingSource:
    """SensorFrames of an edgemesh recording; ``ground_truth(i)`` and ``meta`` pass through."""

    def __init__(self, path: str | Path, sensors: Sequence[Modality] = MODALITIES) -> None:
        self.recording = Recording(path)
        self.sensors = tuple(sensors)
        self.calibration = self.recording.calibration
        self.meta = self.recording.meta
        self.rate_hz = float(self.meta.get("rate_hz", 10.0))

    def __len__(self) -> int:
        return len(self.recording)

    def __getitem__(self, index: int) -> SensorFrame:
        return sensor_frame(self.recording[index], self.sensors)

    def __iter__(self) -> Iterator[SensorFrame]:
        for i in range(len(self)):
            yield self[i]

    def ground_truth(self, index: int) -> dict | None:
        return self.recording.ground_truth(index)


def is_recording(path: Path) -> bool:
    return (path / "timestamps.jsonl").is_file() or (path / "recording.yaml").is_file()


def open_source(path: str | Path, sensors: Sequence[Modality] = MODALITIES, rate_hz: float = 10.0,
                calibration: str | Path | None = None, topics: dict[Modality, str] | None = None,
                sync_tolerance_s: float = 0.05) -> Source:
    """A recording, a sensor folder or a ROS bag at ``path``, reading only ``sensors``; ``rate_hz`` and
    ``calibration`` (default ``path/calibration.yaml``) serve a sensor folder, ``calibration`` (required),
    ``topics`` and ``sync_tolerance_s`` a bag."""
    root = Path(path)
    if is_bag(root):
        return BagSource(root, sensors, calibration, topics, sync_tolerance_s)
    if not root.is_dir():
        raise InputError(f"input {root}: expected a recording folder, a folder of rgb/, lidar/, ir/ files or a ROS "
                         "bag, none exists there")
    if is_recording(root):
        return RecordingSource(root, sensors)
    return FolderSource(root, sensors, rate_hz=rate_hz, calibration=calibration)
