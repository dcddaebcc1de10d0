"""One frame of sensor input and its validation into a clean frame plus skip records.

``validate_frame`` never raises on bad sensor data: each bad input is dropped from the frame
with a :class:`SkipRecord` (sensor, reason) and the rest goes on; a frame left with nothing
valid gets a frame-level record (``sensor=None``) and is reported as skipped.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from edgemesh.errors import InputError
from edgemesh.modality import MODALITIES, Modality, parse_modality
from edgemesh.runtime.calibration import Calibration, check_rigid
from edgemesh.runtime.config import InputLimits

__all__ = ["Calibration", "SensorFrame", "SkipRecord", "validate_frame"]


@dataclass(frozen=True)
class SkipRecord:
    """Why an input was left out: ``sensor`` None means the whole frame; ``dropped`` False means
    the input was kept after cleaning (e.g. NaN points removed); ``stage`` names the pipeline
    stage that met the problem (``validate`` for input checks, else e.g. ``detect``, ``mesh``)."""

    sensor: Modality | None
    reason: str
    dropped: bool = True
    stage: str = "validate"

    def to_dict(self) -> dict[str, Any]:
        return {"sensor": self.sensor.value if self.sensor else "frame", "reason": self.reason, "dropped": self.dropped,
                "stage": self.stage}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "SkipRecord":
        sensor = None if d["sensor"] == "frame" else parse_modality(d["sensor"])
        return cls(sensor, str(d["reason"]), bool(d.get("dropped", True)), str(d.get("stage", "validate")))


@dataclass(frozen=True)
class SensorFrame:
    """Inputs of one frame; any sensor may be None. Not checked here: see :func:`validate_frame`.

    - ``timestamp_s``: the frame's reference time (None: taken from the sensors, see InputLimits).
    - ``rgb`` (H,W,3) uint8, RGB order. ``ir`` (H,W) uint8 or uint16.
    - ``lidar_points`` (N,3) or (N,4) float, LiDAR frame (x forward, y left, z up), 4th column intensity.
    - ``T_lidar_to_cam`` (4,4): this frame's LiDAR->RGB-camera transform (e.g. Spot's arm moving),
      replacing the static calibration's; the source composes static and dynamic parts.
    - ``sensor_timestamps_s``: capture time per sensor; a sensor without one has the frame's.
    - ``source_skips``: problems the source met reading this frame (an unreadable file).
    """

    frame_index: int
    timestamp_s: float | None = None
    rgb: np.ndarray | None = None
    lidar_points: np.ndarray | None = None
    ir: np.ndarray | None = None
    T_lidar_to_cam: np.ndarray | None = None
    sensor_timestamps_s: dict[Modality, float] = field(default_factory=dict)
    source_skips: tuple[SkipRecord, ...] = ()

    def data(self, modality: Modality) -> np.ndarray | None:
        return {Modality.RGB: self.rgb, Modality.LIDAR: self.lidar_points, Modality.IR: self.ir}[modality]

    def present(self) -> tuple[Modality, ...]:
        """Sensors with data, canonical order."""
        return tuple(m for m in MODALITIES if self.data(m) is not None)

    def sensor_time(self, modality: Modality) -> float | None:
        t = self.sensor_timestamps_s.get(modality, self.sensor_timestamps_s.get(modality.value))  # type: ignore[call-overload]
        return self.timestamp_s if t is None else float(t)


def _check_image(m: Modality, img: Any, size: tuple[int, int] | None, limits: InputLimits) -> np.ndarray:
    """The image, checked; raise InputError with the reason."""
    if not isinstance(img, np.ndarray):
        raise InputError(f"expected a numpy array, got {type(img).__name__}")
    if m is Modality.IR and img.ndim == 3 and img.shape[2] == 1:
        img = img[:, :, 0]
    want = "(H, W, 3) uint8" if m is Modality.RGB else "(H, W) uint8 or uint16"
    shape_ok = img.ndim == 3 and img.shape[2] == 3 if m is Modality.RGB else img.ndim == 2
    dtype_ok = img.dtype == np.uint8 or (m is Modality.IR and img.dtype == np.uint16)
    if not shape_ok:
        raise InputError(f"wrong shape: expected {want}, got {img.shape}")
    if not dtype_ok:
        raise InputError(f"wrong dtype: expected {want}, got {img.dtype}")
    h, w = img.shape[:2]
    if min(h, w) < 2 or max(h, w) > limits.max_image_side_px or h * w > limits.max_image_pixels:
        raise InputError(f"image size {w}x{h} out of bounds: expected sides 2..{limits.max_image_side_px} "
                         f"and at most {limits.max_image_pixels} pixels")
    if size is None:
        raise InputError("no intrinsics for this camera in the calibration")
    if (w, h) != tuple(size):
        raise InputError(f"image size {w}x{h} differs from the calibration's {size[0]}x{size[1]}")
    return img


def _check_points(pts: Any, limits: InputLimits) -> tuple[np.ndarray, SkipRecord | None]:
    """Points as (N,3|4) float32 with garbage rows removed, and a record when rows were removed."""
    if not isinstance(pts, np.ndarray):
        raise InputError(f"expected a numpy array, got {type(pts).__name__}")
    if pts.ndim != 2 or pts.shape[1] not in (3, 4):
        raise InputError(f"wrong shape: expected (N, 3) or (N, 4), got {pts.shape}")
    if not np.issubdtype(pts.dtype, np.floating):
        raise InputError(f"wrong dtype: expected float32 or float64, got {pts.dtype}")
    n = pts.shape[0]
    if n == 0:
        raise InputError("empty point cloud")
    if n > limits.max_points:
        raise InputError(f"too many points: expected at most {limits.max_points}, got {n}")
    pts = np.asarray(pts, dtype=np.float32)
    with np.errstate(invalid="ignore"):
        good = np.isfinite(pts).all(axis=1) & (np.abs(pts[:, :3]) <= limits.max_abs_coordinate_m).all(axis=1)
    bad = n - int(good.sum())
    if bad == 0:
        return np.ascontiguousarray(pts), None
    reason = f"{bad} of {n} points non-finite or beyond {limits.max_abs_coordinate_m:g} m"
    if bad > limits.max_nonfinite_fraction * n:
        raise InputError(f"{reason}: more than {limits.max_nonfinite_fraction:.0%}")
    return np.ascontiguousarray(pts[good]), SkipRecord(Modality.LIDAR, f"removed {reason}", dropped=False)


def _reference_time(frame: SensorFrame, limits: InputLimits) -> float | None:
    if frame.timestamp_s is not None:
        return float(frame.timestamp_s)
    order = [parse_modality(limits.reference_sensor)] + list(MODALITIES)
    for m in order:
        if frame.data(m) is not None and frame.sensor_time(m) is not None:
            return frame.sensor_time(m)
    return None


def validate_frame(frame: SensorFrame, calib: Calibration, limits: InputLimits) -> tuple[SensorFrame, list[SkipRecord]]:
    """(clean frame, skip records). The clean frame holds only valid sensors, a resolved
    ``timestamp_s`` and the effective ``T_lidar_to_cam`` (per-frame one, else the static one)."""
    skips = list(frame.source_skips)
    ref = _reference_time(frame, limits)
    if ref is None or not np.isfinite(ref):
        reason = "no timestamp" if ref is None else f"non-finite frame timestamp {ref}"
        skips.append(SkipRecord(None, f"no valid sensor input: {reason}"))
        return dataclasses.replace(frame, rgb=None, lidar_points=None, ir=None, timestamp_s=ref), skips
    clean: dict[str, Any] = {"rgb": None, "lidar_points": None, "ir": None, "T_lidar_to_cam": None}
    tol_s = limits.timestamp_tolerance_ms / 1000.0
    for m in frame.present():
        try:
            t = frame.sensor_time(m)
            if t is None or not np.isfinite(t):
                raise InputError(f"non-finite timestamp {t}")
            if abs(t - ref) > tol_s:
                raise InputError(f"stale: {t - ref:+.3f} s from the frame time (tolerance {tol_s:.3f} s)")
            if m is Modality.LIDAR:
                T = frame.T_lidar_to_cam if frame.T_lidar_to_cam is not None else calib.T_lidar_to_cam
                if T is None:
                    raise InputError("no LiDAR->camera transform (calibration or frame)")
                which = "frame T_lidar_to_cam" if frame.T_lidar_to_cam is not None else "calibration T_lidar_to_cam"
                clean["T_lidar_to_cam"] = check_rigid(which, T, limits.rotation_tolerance)
                clean["lidar_points"], note = _check_points(frame.lidar_points, limits)
                if note is not None:
                    skips.append(note)
            else:
                size = calib.rgb_size if m is Modality.RGB else calib.ir_size
                clean[m.value] = _check_image(m, frame.data(m), size, limits)
        except InputError as exc:
            skips.append(SkipRecord(m, str(exc)))
            if m is Modality.LIDAR:
                clean["lidar_points"] = clean["T_lidar_to_cam"] = None
    out = dataclasses.replace(frame, timestamp_s=ref, source_skips=(), **clean)
    if not out.present():
        reasons = "; ".join(f"{s.sensor.value if s.sensor else 'frame'}: {s.reason}" for s in skips) or "no sensor data"
        skips.append(SkipRecord(None, f"no valid sensor input ({reasons})"))
    return out, skips
