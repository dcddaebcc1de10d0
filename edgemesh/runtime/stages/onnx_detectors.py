"""The ``onnx`` detector kind on a frame: the learned multimodal detector or a generic one.

- ``detector.onnx.model_path`` set: a generic single-image detector under
  ``edgemesh.detect.onnx_detector``'s contract (3 input channels: RGB; 1: IR).
- Otherwise the learned multimodal detector (``edgemesh.detect.learned``, issue 9) from the
  detector export the pipeline found: the largest exported subset of the frame's sensors runs.
Both adapters give ``choose(frame)`` (the sensors they would use, None when they cannot run),
``sensor`` (named in skip records) and ``__call__(frame, rgb_depth=None) -> Detections`` (``rgb_depth``:
the depth stage's LiDAR in the RGB camera, which the learned detector's box refiner reads).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import cv2
import numpy as np

from edgemesh.detect.box_refine import PRECISION as REFINER_PRECISION
from edgemesh.detect.box_refine import TASK as REFINER_TASK
from edgemesh.detect.box_refine import BoxRefiner
from edgemesh.detect.box_rescore import PRECISION as RESCORER_PRECISION
from edgemesh.detect.box_rescore import TASK as RESCORER_TASK
from edgemesh.detect.box_rescore import BoxRescorer
from edgemesh.detect.learned import TASK, DetectorRig, LearnedDetector, detector_spec
from edgemesh.detect.onnx_detector import OnnxDetector
from edgemesh.detect.types import Detections
from edgemesh.detect.zoom import ZoomWindows
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import DetectorConfig, InferenceConfig
from edgemesh.runtime.cpu_features import resolve_precision
from edgemesh.runtime.inputs import SensorFrame
from edgemesh.runtime.manifest import Manifest, load_manifest
from edgemesh.runtime.stages.depth import CameraDepth
from edgemesh.runtime.session import create_session


DEFAULT_REFINER_DIR = Path(__file__).resolve().parents[2] / "models" / "box_refiner"
DEFAULT_RESCORER_DIR = Path(__file__).resolve().parents[2] / "models" / "box_rescorer"
DEFAULT_ZOOM_DIR = Path(__file__).resolve().parents[2] / "models" / "detector_zoom"


def image_uint8(image: np.ndarray) -> np.ndarray:
    """IR (H,W) uint16 stretched min-max to uint8 (detectors and crops take 8 bits); uint8 as is."""
    if image.dtype == np.uint8:
        return image
    return cv2.normalize(image, None, 0, 255, cv2.NORM_MINMAX, dtype=cv2.CV_8U)


class GenericOnFrame:
    """A single-image ONNX detector on the frame's image of its modality."""

    def __init__(self, detector: OnnxDetector) -> None:
        self.detector, self.sensor = detector, detector.modality

    def choose(self, frame: SensorFrame) -> tuple[Modality, ...] | None:
        return (self.sensor,) if frame.data(self.sensor) is not None else None

    def __call__(self, frame: SensorFrame, rgb_depth: CameraDepth | None = None) -> Detections:
        """``rgb_depth`` is the depth stage's LiDAR image, which a single-image detector has no use for."""
        return self.detector(image_uint8(frame.data(self.sensor)))


class LearnedOnFrame:
    """The learned detector on the largest exported subset of the frame's sensors (RGB-pixel boxes)."""

    sensor = None

    def __init__(self, detector: LearnedDetector) -> None:
        self.detector, self.rig = detector, detector.rig
        self.subsets = detector.subsets()

    def choose(self, frame: SensorFrame) -> tuple[Modality, ...] | None:
        present = set(frame.present())
        inside = [s for s in self.subsets if set(s) <= present]
        return max(inside, key=len) if inside else None

    def __call__(self, frame: SensorFrame, rgb_depth: CameraDepth | None = None) -> Detections:
        """``rgb_depth``: the depth stage's LiDAR in the RGB camera (the box refiner reuses its depth image)."""
        subset = self.choose(frame)
        T = frame.T_lidar_to_cam
        # the detector reads its rig's transform: this frame's (e.g. Spot's moving arm) when it has one
        self.detector.rig = self.rig if T is None else dataclasses.replace(self.rig, T_lidar_to_cam=np.asarray(T))
        data = {m: (frame.data(m) if m in subset else None) for m in MODALITIES}
        ir = data[Modality.IR]
        depth = None if rgb_depth is None or data[Modality.LIDAR] is None else rgb_depth.depth.depth_m
        return self.detector(rgb=data[Modality.RGB], points=data[Modality.LIDAR],
                             ir=None if ir is None else image_uint8(ir), lidar_depth_m=depth)


def detector_rig(calib: Calibration) -> DetectorRig:
    """The learned detector's rig from a calibration with an RGB camera (identity where a sensor is absent)."""
    w, h = calib.rgb_size
    eye = np.eye(4)
    return DetectorRig(calib.K_rgb, (h, w), eye if calib.T_lidar_to_cam is None else calib.T_lidar_to_cam,
                       calib.K_rgb if calib.K_ir is None else calib.K_ir,  # without an IR camera IR never arrives
                       eye if calib.T_rgb_to_ir is None else calib.T_rgb_to_ir)


def build_onnx_detector(config: DetectorConfig, calib: Calibration, inference: InferenceConfig,
                        manifest: Manifest | None) -> tuple[GenericOnFrame | LearnedOnFrame | None, str | None]:
    """(adapter, None) or (None, the reason it is unavailable)."""
    if config.onnx.model_path is not None:
        session = create_session(config.onnx.model_path, inference)
        modality = Modality.IR if session.get_inputs()[0].shape[1] == 1 else Modality.RGB
        return GenericOnFrame(OnnxDetector(session, config.onnx, modality)), None
    if manifest is None:
        return None, ("detector.kind 'onnx': no learned detector export found (detector.learned_models_dir, the "
                      "mesh export, edgemesh/models/detector) and detector.onnx.model_path is null")
    if calib.K_rgb is None:
        return None, ("the learned detector draws every sensor on the RGB camera's grid: the calibration has "
                      "no RGB camera")
    from edgemesh.runtime.stages.mesh import SpinControlledPool

    rig = detector_rig(calib)
    threads = config.learned_threads(inference)
    precision = config.learned_precision or resolve_precision(inference.precision).value
    learned = dataclasses.replace(inference, intra_op_threads=threads)  # the detector's, its refiner's and zoom's
    pool = SpinControlledPool(manifest, learned, task=TASK)
    refiner = None
    if config.box_refiner:
        root = DEFAULT_REFINER_DIR if config.box_refiner_dir is None else Path(config.box_refiner_dir).expanduser()
        # spin-controlled like the detector's own pool: busy-waiting workers would slow the frame loop 1.2-2x
        refiner = BoxRefiner(SpinControlledPool(load_manifest(root), learned, task=REFINER_TASK,
                                                precisions=(REFINER_PRECISION,)))
    rescorer = None
    if config.box_rescorer:
        root = DEFAULT_RESCORER_DIR if config.box_rescorer_dir is None else Path(config.box_rescorer_dir).expanduser()
        rescorer = BoxRescorer(SpinControlledPool(load_manifest(root), learned, task=RESCORER_TASK,
                                                  precisions=(RESCORER_PRECISION,)))
    zoom = None
    if config.zoom.enabled:
        root = DEFAULT_ZOOM_DIR if config.zoom.models_dir is None else Path(config.zoom.models_dir).expanduser()
        zoom_manifest = load_manifest(root)
        zoom_pool = SpinControlledPool(zoom_manifest, learned, task=TASK)
        # the main detector's precision where the zoom export has it (an FP32-only export runs FP32)
        zoom_precision = precision if zoom_manifest.subsets(TASK, precision) else "fp32"
        zoom = ZoomWindows(LearnedDetector(zoom_pool, detector_spec(zoom_manifest), rig, config.learned,
                                           zoom_precision), config.zoom)
    detector = LearnedDetector(pool, detector_spec(manifest), rig, config.learned, precision, refiner=refiner,
                               zoom=zoom, rescorer=rescorer)
    if not detector.subsets():
        return None, f"the detector export {manifest.root} has no {precision} graphs"
    return LearnedOnFrame(detector), None
