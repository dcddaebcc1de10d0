"""Real artifacts for the pipeline tests: a recording rendered by the synthetic world and a
seconds-trained model exported to ONNX (the export tests' session-wide builder, shared).

``RECORDING``: six frames at 10 Hz of two casualties 5-9 m ahead, one walking and one lying
still, no occluders; ``replayed`` ping-pongs its frames into a longer sequence with
continuous motion (0 1 2 3 4 5 4 3 ... ) for the dropout test.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from edgemesh.detect.types import iou_matrix
from edgemesh.runtime.config import RuntimeConfig, load_runtime_config
from edgemesh.runtime.inputs import SensorFrame
from edgemesh.runtime.sources import RecordingSource
from edgemesh_export.world.recording import RecordingConfig, write_recording
from test_export import exported_dir, trained_run
from world_fixtures import body_model

RECORDING = RecordingConfig(frames=6, people=2, seed=7, beams=64, azimuth_steps=512, motor_labels=("normal", "absent"),
                            activities=("walking", "still"), postures=("walking", "lying_supine"),
                            distance_range_m=(5.0, 9.0), occluder_range=(0, 0), lidar_sector_deg=40.0,
                            progress=False)
_CACHE: dict[str, object] = {}


def fallback_config() -> RuntimeConfig:
    """cpu-2core with the LiDAR-cluster and IR warm-region detectors on every frame, whatever learned
    detector is installed: the primary is ``caller``, and without caller boxes the fallbacks run."""
    config = load_runtime_config("cpu-2core")
    detector = dataclasses.replace(config.detector, kind="caller", fallbacks=("lidar_cluster", "ir_warm"))
    return dataclasses.replace(config, detector=detector)


def learned_primary_config() -> RuntimeConfig:
    """cpu-2core with the learned detector as primary and both cheap detectors as fallbacks."""
    config = load_runtime_config("cpu-2core")
    detector = dataclasses.replace(config.detector, kind="onnx", fallbacks=("lidar_cluster", "ir_warm"))
    return dataclasses.replace(config, detector=detector)


def rendered_recording(tmp_path_factory) -> Path:
    if "recording" not in _CACHE:
        _CACHE["recording"] = write_recording(tmp_path_factory.mktemp("pipeline_rec") / "rec", body_model(), RECORDING)
    return _CACHE["recording"]


def models(tmp_path_factory) -> tuple[Path, Path]:
    """(export folder, body model file the graphs were trained with)."""
    out = exported_dir(tmp_path_factory)
    return out, trained_run(None)["body"]


def replay_index(k: int, n: int) -> int:
    """Source frame shown at replayed frame ``k`` of a ping-pong over ``n`` frames."""
    i = k % (2 * n - 2)
    return i if i < n else 2 * n - 2 - i


def replayed(source: RecordingSource, count: int) -> list[SensorFrame]:
    """``count`` frames ping-ponging over the source's frames, 0.1 s apart, with new indices."""
    frames = []
    for k in range(count):
        i = replay_index(k, len(source))
        f = source[i]
        shift = (k - i) / source.rate_hz  # every sensor keeps its offset from the frame time
        stamps = {m: t + shift for m, t in f.sensor_timestamps_s.items()}
        frames.append(dataclasses.replace(f, frame_index=k, sensor_timestamps_s=stamps))
    return frames


def match_ground_truth(persons, people_gt: list[dict], min_iou: float = 0.3) -> dict[int, object]:
    """GT person id -> the reconstructed person whose fused box overlaps its RGB box most (IoU >= min_iou)."""
    out = {}
    boxes = [p.fused_box_xyxy for p in persons]
    for gt in people_gt:
        box = gt["rgb"]["box_xyxy"]
        if box is None or not boxes:
            continue
        iou = iou_matrix(np.asarray([box]), np.stack(boxes))[0]
        if iou.max() >= min_iou:
            out[gt["id"]] = persons[int(iou.argmax())]
    return out
