"""The embeddable API: plain numpy arrays in, ``FrameResult`` out, a triage report at the end.

    from edgemesh import EdgeMesh
    mesh = EdgeMesh({"K_rgb": K, "rgb_size": (640, 480), "T_lidar_to_cam": T}, config="cpu-2core",
                    models_dir="path/to/export")
    result = mesh.process(rgb=image, lidar=points, timestamp_s=t)    # (H,W,3) uint8 RGB, (N,4) float32
    for person in result.persons:
        person.track_id, person.joints_cam, (person.alertness or {}).get("label")
    report = mesh.report()                                           # per casualty, JSON-ready

Bad input never raises from ``process``: it comes back as ``result.skip_records``. ``submit`` takes
the same arguments and returns the previous frame's result while this frame's mesh runs on a
second thread (``flush()`` gives the last): the same results, more of them a second.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh.modality import Modality, parse_modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import RuntimeConfig
from edgemesh.runtime.inputs import SensorFrame
from edgemesh.runtime.pipeline import Pipeline
from edgemesh.runtime.results import FrameResult
from edgemesh.runtime.triage import TriageReport

CALIBRATION_KEYS = ("K_rgb", "rgb_size", "T_lidar_to_cam", "K_ir", "ir_size", "T_rgb_to_ir")


def as_calibration(calibration: Calibration | Mapping[str, Any] | str | Path) -> Calibration:
    """A Calibration from itself, a ``calibration.yaml`` path, the file's mapping, or keyword arrays
    (``K_rgb`` (3,3), ``rgb_size`` (w, h), ``T_lidar_to_cam`` (4,4), ``K_ir``, ``ir_size``, ``T_rgb_to_ir``)."""
    if isinstance(calibration, Calibration):
        return calibration
    if isinstance(calibration, (str, Path)):
        return Calibration.load(calibration)
    if isinstance(calibration, Mapping):
        if set(calibration) <= set(CALIBRATION_KEYS):
            return Calibration(**calibration)
        return Calibration.from_dict(dict(calibration))
    raise TypeError(f"calibration: expected a Calibration, a path or a mapping, got {type(calibration).__name__}")


class EdgeMesh:
    """A robot stack's handle on the runtime (one calibrated rig)."""

    def __init__(self, calibration: Calibration | Mapping[str, Any] | str | Path,
                 config: RuntimeConfig | str | Path = "cpu-2core", models_dir: str | Path | None = None,
                 body_model: BodyModel | str | Path | None = None,
                 sensors: Sequence[str | Modality] = ("rgb", "lidar", "ir"), return_vertices: bool = False) -> None:
        self.pipeline = Pipeline(config, as_calibration(calibration), models_dir=models_dir, body_model=body_model,
                                 sensors=sensors, return_vertices=return_vertices)
        self._next_index = 0

    def process(self, rgb: np.ndarray | None = None, lidar: np.ndarray | None = None, ir: np.ndarray | None = None,
                timestamp_s: float | None = None, T_lidar_to_cam: np.ndarray | None = None, boxes: Any = None,
                sensor_timestamps_s: Mapping[str | Modality, float] | None = None) -> FrameResult:
        """One frame: ``rgb`` (H,W,3) uint8 RGB order, ``lidar`` (N,3|4) float LiDAR frame, ``ir`` (H,W)
        uint8/uint16; ``T_lidar_to_cam`` (4,4) this frame's transform (else the calibration's);
        ``boxes`` (N,4|5) person boxes in RGB pixels from the caller's own detector."""
        frame = self._frame(rgb, lidar, ir, timestamp_s, T_lidar_to_cam, sensor_timestamps_s)
        return self.pipeline.process(frame, boxes=boxes)

    def submit(self, rgb: np.ndarray | None = None, lidar: np.ndarray | None = None, ir: np.ndarray | None = None,
               timestamp_s: float | None = None, T_lidar_to_cam: np.ndarray | None = None, boxes: Any = None,
               sensor_timestamps_s: Mapping[str | Modality, float] | None = None) -> FrameResult | None:
        """``process``'s arguments; returns the previous frame's result (None for the first) while this
        frame's mesh, decode and alertness run on a second thread (``Pipeline.submit``): more frames a
        second on two or more cores, each result one call later. ``flush()`` returns the last one."""
        frame = self._frame(rgb, lidar, ir, timestamp_s, T_lidar_to_cam, sensor_timestamps_s)
        return self.pipeline.submit(frame, boxes=boxes)

    def flush(self) -> FrameResult | None:
        """The last submitted frame's result (None when none is pending)."""
        return self.pipeline.flush()

    def _frame(self, rgb, lidar, ir, timestamp_s, T_lidar_to_cam, sensor_timestamps_s) -> SensorFrame:
        stamps = {parse_modality(k) if isinstance(k, str) else k: float(v)
                  for k, v in (sensor_timestamps_s or {}).items()}
        frame = SensorFrame(self._next_index, timestamp_s, rgb=rgb, lidar_points=lidar, ir=ir,
                            T_lidar_to_cam=T_lidar_to_cam, sensor_timestamps_s=stamps)
        self._next_index += 1
        return frame

    def report(self) -> TriageReport:
        """Per-casualty triage report so far (``.to_dict()``, ``.write(folder)``)."""
        return self.pipeline.finish()
