"""Pictures of a run, drawn with OpenCV only: overlays, an MP4, the alertness timeline.

- ``overlay_image``: each person's mesh (or, without vertices, its skeleton) drawn over the
  RGB image, or the IR image when the frame has no RGB, with its track id and motor label.
- ``VideoSink``: overlays into an MP4 (``cv2.VideoWriter``, fourcc ``mp4v``).
- ``timeline_image``: one row per casualty over the run's time, coloured by motor label.
matplotlib is not a runtime dependency, hence the hand-drawn plot.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import cv2
import numpy as np

from edgemesh.body.model import SMPL_PARENTS
from edgemesh.body.render import overlay_mesh, project_pinhole
from edgemesh.modality import Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.inputs import SensorFrame
from edgemesh.runtime.results import FrameResult
from edgemesh.runtime.stages.onnx_detectors import image_uint8

LABEL_BGR = {"normal": (80, 175, 76), "abnormal": (0, 152, 255), "absent": (54, 67, 244),
             "not_testable": (158, 158, 158)}
FONT = cv2.FONT_HERSHEY_SIMPLEX
MIN_DEPTH_M = 0.05  # joints nearer the camera than this are not drawn (perspective divide)


def _label(person: Any) -> str:
    return (person.alertness or {}).get("label", "not_testable")


def _canvas(frame: SensorFrame, calib: Calibration, box_space: Modality):
    """(BGR image, K, T from the box-space camera to the image's camera) or None without an image."""
    if frame.rgb is not None and box_space is Modality.RGB:
        return cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR), calib.K_rgb, np.eye(4)
    if frame.ir is not None and calib.K_ir is not None:
        T = np.eye(4) if box_space is Modality.IR else calib.T_rgb_to_ir
        if T is None:
            return None
        return cv2.cvtColor(image_uint8(frame.ir), cv2.COLOR_GRAY2BGR), calib.K_ir, T
    return None


def _move(points: np.ndarray, T: np.ndarray) -> np.ndarray:
    return points @ T[:3, :3].T + T[:3, 3]  # n i, j i -> n j


def draw_skeleton(image: np.ndarray, joints_cam: np.ndarray, K: np.ndarray, colour: tuple[int, int, int]) -> None:
    """Bones of the 24 joints (24,3) in camera frame, drawn in place."""
    uv = project_pinhole(joints_cam, K)
    front = joints_cam[:, 2] > MIN_DEPTH_M
    for j, parent in enumerate(SMPL_PARENTS):
        if parent >= 0 and front[j] and front[parent]:
            a, b = np.round(uv[j]).astype(int), np.round(uv[parent]).astype(int)
            cv2.line(image, tuple(int(v) for v in a), tuple(int(v) for v in b), colour, 2, cv2.LINE_AA)


def overlay_image(frame: SensorFrame, result: FrameResult, calib: Calibration, faces: np.ndarray | None,
                  box_space: Modality = Modality.RGB) -> np.ndarray | None:
    """(H,W,3) BGR picture of one frame's people, or None when the frame has no image."""
    found = _canvas(frame, calib, box_space)
    if found is None:
        return None
    image, K, T = found
    for person in result.persons:
        colour = LABEL_BGR.get(_label(person), LABEL_BGR["not_testable"])
        if person.vertices_cam is not None and faces is not None:
            image = overlay_mesh(image, _move(person.vertices_cam, T), faces, K)
        if person.joints_cam is not None:
            joints = _move(person.joints_cam, T)
            draw_skeleton(image, joints, K, colour)
            anchor = project_pinhole(joints[15:16], K)[0] if joints[15, 2] > MIN_DEPTH_M else None  # the head
        else:
            anchor = None
        if np.allclose(T, np.eye(4)):  # the image is the box space's: draw the box
            x1, y1, x2, y2 = (int(round(v)) for v in person.fused_box_xyxy)
            cv2.rectangle(image, (x1, y1), (x2, y2), colour, 1)
            anchor = np.array([x1, y1 - 4.0]) if anchor is None else anchor
        if anchor is not None and np.isfinite(anchor).all():
            text = f"#{person.track_id} {_label(person)}"
            cv2.putText(image, text, (int(anchor[0]), int(anchor[1]) - 6), FONT, 0.45, colour, 1, cv2.LINE_AA)
    stamp = f"frame {result.frame_index}" + ("" if result.timestamp_s is None else f"  t={result.timestamp_s:.2f}s")
    cv2.putText(image, stamp, (6, 16), FONT, 0.45, (255, 255, 255), 1, cv2.LINE_AA)
    return image


class VideoSink:
    """Frames (H,W,3) BGR into an MP4 at ``fps``; every frame is resized to the first one's size."""

    def __init__(self, path: str | Path, fps: float) -> None:
        self.path, self.fps = Path(path), float(fps)
        self._writer: cv2.VideoWriter | None = None
        self._size: tuple[int, int] | None = None
        self.frames = 0

    def write(self, image: np.ndarray) -> None:
        if self._writer is None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._size = (image.shape[1], image.shape[0])
            self._writer = cv2.VideoWriter(str(self.path), cv2.VideoWriter_fourcc(*"mp4v"), self.fps, self._size)
            if not self._writer.isOpened():
                raise OSError(f"video: expected OpenCV to open {self.path} for mp4v writing, it refused")
        if (image.shape[1], image.shape[0]) != self._size:
            image = cv2.resize(image, self._size, interpolation=cv2.INTER_LINEAR)
        self._writer.write(image)
        self.frames += 1

    def close(self) -> None:
        if self._writer is not None:
            self._writer.release()
            self._writer = None


def timeline_image(casualties: Sequence[dict[str, Any]], width_px: int = 900, row_px: int = 26) -> np.ndarray:
    """(H,W,3) BGR plot: per casualty (triage report rows) a bar from first to last seen, coloured by label."""
    left, right, top = 90, 20, 40
    rows = max(len(casualties), 1)
    height = top + rows * row_px + 50
    image = np.full((height, width_px, 3), 255, np.uint8)
    t0 = min((c["first_seen_s"] for c in casualties), default=0.0)
    t1 = max((c["last_seen_s"] for c in casualties), default=1.0)
    span = max(t1 - t0, 1e-6)

    def x_of(t: float) -> int:
        return int(round(left + (t - t0) / span * (width_px - left - right)))

    cv2.putText(image, "motor alertness per casualty", (left, 22), FONT, 0.55, (40, 40, 40), 1, cv2.LINE_AA)
    for r, c in enumerate(casualties):
        y = top + r * row_px
        cv2.putText(image, f"#{c['track_id']}", (10, y + row_px - 9), FONT, 0.5, (40, 40, 40), 1, cv2.LINE_AA)
        changes = [(c["first_seen_s"], "not_testable")] + [(e["t_s"], e["label"]) for e in c.get("timeline", [])]
        for k, (t, label) in enumerate(changes):
            end = changes[k + 1][0] if k + 1 < len(changes) else c["last_seen_s"]
            x_a, x_b = x_of(t), max(x_of(end), x_of(t) + 1)
            cv2.rectangle(image, (x_a, y + 4), (x_b, y + row_px - 4), LABEL_BGR.get(label, (0, 0, 0)), -1)
    axis_y = top + rows * row_px + 6
    cv2.line(image, (left, axis_y), (width_px - right, axis_y), (60, 60, 60), 1)
    step = max(1.0, float(np.ceil(span / 10)))
    for t in np.arange(np.ceil(t0 / step) * step, t1 + 1e-9, step):
        cv2.line(image, (x_of(t), axis_y), (x_of(t), axis_y + 4), (60, 60, 60), 1)
        cv2.putText(image, f"{t:g}s", (x_of(t) - 10, axis_y + 18), FONT, 0.4, (60, 60, 60), 1, cv2.LINE_AA)
    x = left
    for label, colour in LABEL_BGR.items():
        cv2.rectangle(image, (x, height - 16), (x + 12, height - 6), colour, -1)
        cv2.putText(image, label, (x + 16, height - 6), FONT, 0.4, (40, 40, 40), 1, cv2.LINE_AA)
        x += 24 + 8 * len(label)
    return image
