"""Any single-image ONNX person detector under one documented contract.

Contract of the graph:
- one input, float32 NCHW ``(1, C, H, W)``, C = 3 (RGB order) or 1 (IR), values
  ``(pixel / 255 - mean) / std`` with ``mean``/``std`` from :class:`OnnxDetectorParams`;
  H and W are read from the graph when static, else taken from ``input_hw``;
- two outputs, in this order: ``boxes`` ``(N, 4)`` float32 x1 y1 x2 y2 in input pixels and
  ``scores`` ``(N,)`` float32 in [0, 1] (a leading batch axis of 1 is accepted and dropped).
The image is letterboxed (aspect kept, centred, padded with ``pad_value``) into the input,
and boxes are mapped back, scored, suppressed with ``cv2.dnn.NMSBoxes`` and clipped.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edgemesh.detect.types import Detections, nms
from edgemesh.errors import InputError, ManifestError
from edgemesh.modality import Modality
from edgemesh.runtime.schema import param


@dataclass(frozen=True)
class OnnxDetectorParams:
    model_path: str | None = param(
        None, "a generic ONNX detector file; null: the detector graph listed in the export manifest")
    score_threshold: float = param(
        0.4, "boxes scoring lower are dropped: lower finds more casualties, more false alarms", lo=0.0, hi=1.0)
    nms_iou_threshold: float = param(
        0.5, "a box overlapping a better one by more is suppressed: higher keeps people in groups, and "
             "duplicates", lo=0.0, hi=1.0)
    max_detections: int = param(20, "most boxes kept per image, best first: bounds work downstream", lo=1)
    pad_value: int = param(114, "letterbox padding grey level (match what the detector was trained with)", lo=0, hi=255)
    mean: tuple[float, ...] = param((0.0, 0.0, 0.0), "per-channel mean subtracted after /255 (as trained)")
    std: tuple[float, ...] = param(
        (1.0, 1.0, 1.0), "per-channel std divided after the mean (as trained)", lo=0.0, lo_open=True)


@dataclass(frozen=True)
class Letterbox:
    """How an image of ``image_hw`` went into the input: ``input = image * scale + (left, top)``."""

    scale: float
    left: int
    top: int
    image_hw: tuple[int, int]


def letterbox(image: np.ndarray, input_hw: tuple[int, int], pad_value: int) -> tuple[np.ndarray, Letterbox]:
    """Resize ``image`` (H,W[,C]) into ``input_hw`` keeping its aspect, centred; returns (padded, Letterbox)."""
    h, w = image.shape[:2]
    in_h, in_w = input_hw
    scale = min(in_w / w, in_h / h)
    new_w, new_h = max(1, round(w * scale)), max(1, round(h * scale))
    resized = cv2.resize(image, (new_w, new_h), interpolation=cv2.INTER_LINEAR)
    left, top = (in_w - new_w) // 2, (in_h - new_h) // 2
    padded = cv2.copyMakeBorder(
        resized, top, in_h - new_h - top, left, in_w - new_w - left, cv2.BORDER_CONSTANT,
        value=(pad_value,) * (image.shape[2] if image.ndim == 3 else 1),
    )
    return padded.reshape(in_h, in_w, -1), Letterbox(scale, left, top, (h, w))


def unletterbox(box_xyxy: np.ndarray, lb: Letterbox) -> np.ndarray:
    """Boxes (N,4) from input pixels back to image pixels, clipped to the image."""
    out = (np.asarray(box_xyxy, np.float64) - [lb.left, lb.top, lb.left, lb.top]) / lb.scale
    h, w = lb.image_hw
    out[:, [0, 2]] = np.clip(out[:, [0, 2]], 0, w - 1)
    out[:, [1, 3]] = np.clip(out[:, [1, 3]], 0, h - 1)
    return out.astype(np.float32)


class OnnxDetector:
    """``image (H,W,3) uint8 RGB or (H,W) IR -> Detections``: preprocess -> inference -> postprocess."""

    def __init__(self, session, params: OnnxDetectorParams | None = None, modality: Modality = Modality.RGB,
                 input_hw: tuple[int, int] | None = None) -> None:
        """``session``: an ``onnxruntime.InferenceSession`` (see ``edgemesh.runtime.session``)."""
        self.session, self.params, self.modality = session, params or OnnxDetectorParams(), modality
        inputs, outputs = session.get_inputs(), session.get_outputs()
        if len(inputs) != 1 or len(outputs) < 2:
            raise ManifestError(f"ONNX detector: expected 1 input and 2 outputs (boxes, scores), "
                                f"got {len(inputs)} inputs and {len(outputs)} outputs")
        shape = inputs[0].shape
        if len(shape) != 4:
            raise ManifestError(f"ONNX detector input {inputs[0].name!r}: expected NCHW, got shape {shape}")
        self.channels = shape[1] if isinstance(shape[1], int) else (3 if modality is Modality.RGB else 1)
        static = all(isinstance(d, int) for d in shape[2:])
        if not static and input_hw is None:
            raise ManifestError(f"ONNX detector input {inputs[0].name!r} has dynamic size {shape}: pass input_hw")
        self.input_hw = tuple(int(d) for d in shape[2:]) if static else tuple(input_hw)
        self.input_name = inputs[0].name
        self.output_names = [outputs[0].name, outputs[1].name]
        if len(self.params.mean) != self.channels or len(self.params.std) != self.channels:
            raise ManifestError(f"ONNX detector: expected {self.channels} mean/std values, "
                                f"got {len(self.params.mean)}/{len(self.params.std)}")

    def preprocess(self, image: np.ndarray) -> tuple[np.ndarray, Letterbox]:
        """(1,C,H,W) float32 input tensor and the letterbox to undo."""
        img = np.asarray(image)
        want = (3,) if self.channels == 3 else (1,)
        if img.ndim == 2:
            img = img[:, :, None]
        if img.ndim != 3 or img.shape[2] not in want or img.dtype != np.uint8:
            raise InputError(f"ONNX detector image: expected (H, W, {want[0]}) uint8, got {image.shape} {image.dtype}")
        padded, lb = letterbox(img, self.input_hw, self.params.pad_value)
        x = (padded.astype(np.float32) / 255.0 - np.float32(self.params.mean)) / np.float32(self.params.std)
        return np.ascontiguousarray(x.transpose(2, 0, 1)[None]), lb

    def inference(self, tensor: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        boxes, scores = self.session.run(self.output_names, {self.input_name: tensor})
        boxes, scores = np.asarray(boxes, np.float32), np.asarray(scores, np.float32)
        if boxes.ndim == 3 and boxes.shape[0] == 1:
            boxes, scores = boxes[0], scores.reshape(-1)
        if boxes.ndim != 2 or boxes.shape[1] != 4 or scores.reshape(-1).shape[0] != boxes.shape[0]:
            raise ManifestError(f"ONNX detector outputs: expected boxes (N, 4) and scores (N,), "
                                f"got {boxes.shape} and {scores.shape}")
        return boxes, scores.reshape(-1)

    def postprocess(self, boxes: np.ndarray, scores: np.ndarray, lb: Letterbox) -> Detections:
        p = self.params
        finite = np.isfinite(boxes).all(axis=1) & np.isfinite(scores)
        boxes = np.sort(boxes[finite].reshape(-1, 2, 2), axis=1).reshape(-1, 4)  # x1 <= x2, y1 <= y2
        scores = np.clip(scores[finite], 0.0, 1.0)  # the contract says [0, 1]; guards a sloppy export's rounding
        keep = nms(boxes, scores, p.score_threshold, p.nms_iou_threshold)[: p.max_detections]
        return Detections(unletterbox(boxes[keep], lb), scores[keep], self.modality, self.modality)

    def __call__(self, image: np.ndarray) -> Detections:
        tensor, lb = self.preprocess(image)
        return self.postprocess(*self.inference(tensor), lb)
