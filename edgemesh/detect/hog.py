"""OpenCV's HOG people detector, where the installed OpenCV still has it (4.x; gone in 5.x).

Built for upright pedestrians: it misses lying and sitting casualties, and costs about 48 ms
per 640x480 frame on 2 cores. An option, never the default.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edgemesh.detect.types import Detections, nms
from edgemesh.errors import InputError
from edgemesh.modality import Modality
from edgemesh.runtime.schema import param


def hog_available() -> bool:
    """Whether this OpenCV build has ``cv2.HOGDescriptor`` (4.x has it, 5.x does not)."""
    return hasattr(cv2, "HOGDescriptor")


@dataclass(frozen=True)
class HogParams:
    win_stride_px: int = param(8, "sliding-window step: larger is faster, misses more", lo=1)
    scale_step: float = param(1.05, "image pyramid factor: larger is faster, misses sizes between levels", lo=1.01)
    score_threshold: float = param(
        0.3, "SVM margin squashed to (0,1) below which boxes are dropped: lower finds more, more false "
             "alarms", lo=0.0, hi=1.0)
    nms_iou_threshold: float = param(0.5, "overlap above which the weaker box is suppressed", lo=0.0, hi=1.0)
    # HOG's 64x128 window pads the person; OpenCV's peopledetect sample trims 15 % / 5 % before drawing.
    # On the detector benchmark's test frames the trim lifts HOG's standing AP50 from 0.04 to 0.13.
    box_trim_x: float = param(0.15, "fraction of the window's width trimmed from each side: tighter boxes "
                                    "match the person, too much cuts off arms", lo=0.0, hi=0.45)
    box_trim_y: float = param(0.05, "fraction of the window's height trimmed from top and bottom", lo=0.0, hi=0.45)


class HogDetector:
    """``image (H,W,3) uint8 RGB -> Detections``. Raises at construction where OpenCV lacks HOG."""

    def __init__(self, params: HogParams | None = None) -> None:
        if not hog_available():
            raise RuntimeError(
                f"detector 'hog': expected cv2.HOGDescriptor, but the installed OpenCV {cv2.__version__} has none "
                "(removed in OpenCV 5.x); choose detector kind 'onnx', 'lidar_cluster' or 'ir_warm', "
                "or install opencv-python-headless<5"
            )
        self.params = params or HogParams()
        self._hog = cv2.HOGDescriptor()
        self._hog.setSVMDetector(cv2.HOGDescriptor_getDefaultPeopleDetector())

    def __call__(self, image: np.ndarray) -> Detections:
        if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
            raise InputError(f"HOG image: expected (H, W, 3) uint8, got {image.shape} {image.dtype}")
        p = self.params
        gray = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
        rects, weights = self._hog.detectMultiScale(gray, winStride=(p.win_stride_px,) * 2, scale=p.scale_step)
        rects = np.asarray(rects, np.float32).reshape(-1, 4)
        trim = rects[:, 2:] * np.array([p.box_trim_x, p.box_trim_y], np.float32)
        boxes = np.concatenate([rects[:, :2] + trim, rects[:, :2] + rects[:, 2:] - trim], axis=1)
        score = 1.0 / (1.0 + np.exp(-np.asarray(weights, np.float32).reshape(-1)))  # SVM margin -> (0, 1)
        keep = nms(boxes, score, p.score_threshold, p.nms_iou_threshold)
        return Detections(boxes[keep], score[keep], Modality.RGB, Modality.RGB)
