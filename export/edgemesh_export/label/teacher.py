"""The teacher: initial SMPL parameters per person crop, through the runtime's own crop and graph code.

Two sources share one contract (the runtime's mesh-graph ONNX contract): an RGB input
``rgb`` (B, 3, H, W) float32 normalised as the runtime does, outputs ``pred_rotmat``
(B, 24, 3, 3), ``pred_betas`` (B, >=10) and ``pred_cam`` (B, 3) weak-perspective (s, tx, ty).
- An edgemesh export folder: its manifest gives crop size, box scale, focal length and
  normalisation; the ``rgb`` mesh graph runs through ``GraphPool`` (hash-checked).
- A user's ONNX file under that contract: crop size from its input shape, the rest given
  (defaults: HMR 2.0's box scale 1.2 and focal 5000 px per 256 crop pixels).
``preprocess -> infer -> postprocess``, composed by ``__call__``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import onnxruntime as ort

from edgemesh.errors import InputError, ManifestError
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.stages.crops import CropSpec
from edgemesh.runtime.stages.decode import cam_crop_to_full
from edgemesh.vision.crop import DEFAULT_BOX_SCALE, crop_box_from_xyxy, crop_images, crop_intrinsics
from edgemesh.vision.normalise import DEFAULT_NORMALISATION, Normalisation, normalise_rgb

HMR2_FOCAL_PER_CROP_PX = 5000.0 / 256.0  # HMR 2.0: focal 5000 px for its 256-px crop
OUTPUTS = ("pred_rotmat", "pred_betas", "pred_cam")


@dataclass(frozen=True)
class TeacherOutput:
    """P people: ``rotmat`` (P,24,3,3) global orientation in the camera, ``betas`` (P,10),
    ``transl_cam`` (P,3) metres, ``crop_K`` (P,3,3), ``center`` (P,2) and ``size`` (P,2) of each crop."""

    rotmat: np.ndarray
    betas: np.ndarray
    transl_cam: np.ndarray
    crop_K: np.ndarray
    center: np.ndarray
    size: np.ndarray


class Teacher:
    def __init__(self, spec: CropSpec, infer: Callable[[np.ndarray], dict[str, np.ndarray]], source: str) -> None:
        self.spec, self._infer, self.source = spec, infer, source

    @classmethod
    def from_export(cls, folder: str | Path, precision: str = "fp32", intra_op_threads: int = 1) -> Teacher:
        """The ``rgb`` mesh graph of an edgemesh export folder (``edgemesh export``)."""
        pool = GraphPool(folder, intra_op_threads=intra_op_threads, precisions=(precision,))
        subsets = ["+".join(m.value for m in s) for s in pool.manifest.subsets("mesh", precision)]
        if "rgb" not in subsets:
            raise ManifestError(f"{folder}: the teacher needs an 'rgb' mesh graph at {precision}, the manifest has {subsets}")
        return cls(CropSpec.from_manifest(pool.manifest), lambda x: pool.run("rgb", precision, {"rgb": x}),
                   f"export:{Path(folder)}:{precision}")

    @classmethod
    def from_onnx(cls, path: str | Path, focal_px: float | None = None, box_scale: float = DEFAULT_BOX_SCALE,
                  normalisation: Normalisation = DEFAULT_NORMALISATION, intra_op_threads: int = 1) -> Teacher:
        """A user's ONNX model under the mesh-graph contract."""
        options = ort.SessionOptions()
        options.intra_op_num_threads = intra_op_threads
        session = ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
        inputs = session.get_inputs()
        outputs = [o.name for o in session.get_outputs()]
        shape = inputs[0].shape if len(inputs) == 1 else None
        if len(inputs) != 1 or inputs[0].name != "rgb" or len(shape) != 4 or shape[1] != 3 \
                or not all(isinstance(d, int) for d in shape[2:]):
            got = [(i.name, i.shape) for i in inputs]
            raise InputError(f"{path}: expected one input 'rgb' of shape (B, 3, H, W) with fixed H, W, got {got}")
        missing = [k for k in OUTPUTS if k not in outputs]
        if missing:
            raise InputError(f"{path}: expected outputs {list(OUTPUTS)}, missing {missing} (has {outputs})")
        crop_hw = (int(shape[2]), int(shape[3]))
        focal = HMR2_FOCAL_PER_CROP_PX * crop_hw[0] if focal_px is None else float(focal_px)
        spec = CropSpec(crop_hw, float(box_scale), focal, normalisation)
        return cls(spec, lambda x: dict(zip(OUTPUTS, session.run(list(OUTPUTS), {"rgb": x}))), f"onnx:{Path(path)}")

    def preprocess(self, image_rgb: np.ndarray, boxes_xyxy: np.ndarray, K: np.ndarray):
        """image (H, W, 3) uint8 RGB, boxes (P, 4), K (3, 3) -> (crops (P,3,h,w) f32, crop_K, center, size)."""
        if image_rgb.ndim != 3 or image_rgb.shape[2] != 3 or image_rgb.dtype != np.uint8:
            raise InputError(f"image_rgb: expected (H, W, 3) uint8, got {image_rgb.shape} {image_rgb.dtype}")
        boxes = np.asarray(boxes_xyxy, np.float64).reshape(-1, 4)
        center, size = crop_box_from_xyxy(boxes, self.spec.crop_hw, self.spec.box_scale)
        crops = normalise_rgb(crop_images(image_rgb, center, size, self.spec.crop_hw), self.spec.normalisation)
        return crops.astype(np.float32), crop_intrinsics(K, center, size, self.spec.crop_hw), center, size

    def postprocess(self, raw: dict[str, np.ndarray], crop_K: np.ndarray, center: np.ndarray,
                    size: np.ndarray) -> TeacherOutput:
        rotmat, betas, cam = (np.asarray(raw[k], np.float32) for k in OUTPUTS)
        p = len(crop_K)
        if rotmat.shape != (p, 24, 3, 3) or betas.ndim != 2 or betas.shape[1] < 10 or cam.shape != (p, 3):
            raise InputError(f"teacher {self.source}: expected pred_rotmat ({p}, 24, 3, 3), pred_betas ({p}, >=10), "
                             f"pred_cam ({p}, 3), got {rotmat.shape}, {betas.shape}, {cam.shape}")
        transl = cam_crop_to_full(cam, crop_K, self.spec.focal_px, self.spec.crop_hw).astype(np.float32)
        return TeacherOutput(rotmat, betas[:, :10], transl, crop_K.astype(np.float32), center, size)

    def __call__(self, image_rgb: np.ndarray, boxes_xyxy: np.ndarray, K: np.ndarray) -> TeacherOutput:
        crops, crop_K, center, size = self.preprocess(image_rgb, boxes_xyxy, K)
        if len(crops) == 0:
            z = np.zeros((0,), np.float32)
            return TeacherOutput(z.reshape(0, 24, 3, 3), z.reshape(0, 10), z.reshape(0, 3), crop_K, center, size)
        return self.postprocess(self._infer(crops), crop_K, center, size)
