"""Stage 4: person crops of every modality, normalised as in training, batched across people.

The crop size, box enlargement and normalisation constants come from the export manifest
(``crop`` and ``normalisation``), never from code, and the crops are cut with the same
functions the synthetic world used for the training samples (``edgemesh.vision``):
- RGB: ``crop_box_from_xyxy`` of the person box, ``crop_images`` (bilinear, black outside the
  image), ``normalise_rgb``. The crop's intrinsics (``crop_intrinsics``) are the camera the
  mesh graph's weak-perspective camera belongs to.
- LiDAR: the returns in the box-space camera projected with the RGB crop's intrinsics into a
  sparse depth crop (nearest return per pixel), ``normalise_lidar`` (its ``ref_m`` kept).
- IR: the same crop box rule on the person's IR-camera box, ``normalise_ir``.
A modality is valid for a person when its sensor is present and its crop holds enough of
the person (``MeshParams``): the graph is then chosen from the valid modalities.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.detect.camera import CameraView
from edgemesh.detect.lidar_cluster import LidarClusterParams
from edgemesh.errors import ManifestError
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.inputs import SensorFrame
from edgemesh.runtime.manifest import Manifest
from edgemesh.runtime.stages.box_surfaces import person_surface_depths
from edgemesh.runtime.stages.depth import IDENTITY, CameraDepth, person_box_depths
from edgemesh.runtime.stages.detection import boxes_to_ir
from edgemesh.runtime.stages.ground_contact import ground_contact_depths, heights_above_ground
from edgemesh.runtime.stages.onnx_detectors import image_uint8
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.vision.crop import crop_box_from_xyxy, crop_images, crop_intrinsics
from edgemesh.vision.lidar_projection import project_lidar_to_depth
from edgemesh.vision.normalise import Normalisation, normalise_ir, normalise_lidar, normalise_rgb

CHANNELS = {Modality.RGB: 3, Modality.LIDAR: 2, Modality.IR: 1}


@dataclass(frozen=True)
class CropSpec:
    """The manifest's crop entry: size ``crop_hw`` (H, W), ``box_scale``, ``focal_px`` of the crop camera."""

    crop_hw: tuple[int, int]
    box_scale: float
    focal_px: float
    normalisation: Normalisation

    @classmethod
    def from_manifest(cls, manifest: Manifest) -> "CropSpec":
        crop = manifest.crop
        missing = [k for k in ("height", "width", "box_scale", "focal_px") if k not in crop]
        if missing:
            raise ManifestError(f"manifest crop: expected height, width, box_scale, focal_px, missing {missing}")
        return cls((int(crop["height"]), int(crop["width"])), float(crop["box_scale"]), float(crop["focal_px"]),
                   Normalisation.from_dict(manifest.normalisation))


@dataclass(frozen=True)
class People:
    """P people to reconstruct: ``track_id`` (P,), ``box_xyxy`` (P,4) box-space pixels,
    ``ir_box_xyxy`` (P,4) IR pixels or NaN, ``lidar_depth_m`` (P,) the LiDAR cluster's camera
    depth or NaN, ``proposal_index`` (P,) row in this frame's proposals or -1 (tracker prediction)."""

    track_id: np.ndarray
    box_xyxy: np.ndarray
    ir_box_xyxy: np.ndarray
    lidar_depth_m: np.ndarray
    proposal_index: np.ndarray

    def __len__(self) -> int:
        return int(self.track_id.shape[0])


@dataclass(frozen=True)
class PersonCrops:
    """Crops of P people: ``inputs`` name -> (P,C,H,W) float32 (zeros where invalid), ``valid``
    (P,3) bool (rgb, lidar, ir), ``crop_K`` (P,3,3) of the box-space crop, ``lidar_returns`` (P,),
    ``person_depth_m`` (P,) LiDAR depth of the person or NaN, ``ir_box_xyxy`` (P,4) used (NaN: none),
    ``ground_contact`` (P,) bool: that depth is where the box meets the LiDAR's ground (no returns on the
    person: ``edgemesh.runtime.stages.ground_contact``), ``lidar_heights_m`` (M,) the box-space camera's
    returns' heights above the ground where this stage needed them (else None)."""

    inputs: dict[str, np.ndarray]
    valid: np.ndarray
    crop_K: np.ndarray
    lidar_returns: np.ndarray
    person_depth_m: np.ndarray
    ir_box_xyxy: np.ndarray
    ground_contact: np.ndarray
    lidar_heights_m: np.ndarray | None = None


def longest_side(box_xyxy: np.ndarray) -> np.ndarray:
    """(P,) longest side of boxes (P,4), 0 where a box is not finite."""
    side = np.max(box_xyxy[:, 2:] - box_xyxy[:, :2], axis=1)
    return np.where(np.isfinite(side), side, 0.0)


class CropStage:
    """``__call__(frame, people, views, depths) -> PersonCrops``."""

    def __init__(self, spec: CropSpec, calib: Calibration, params: MeshParams, box_space: Modality,
                 ir_depth_guess_m: float, ground: LidarClusterParams | None = None) -> None:
        self.spec, self.calib, self.params, self.box_space = spec, calib, params, box_space
        self.ir_depth_guess_m = ir_depth_guess_m
        self.ground = LidarClusterParams() if ground is None else ground

    def _boxes(self, box_xyxy: np.ndarray, view: CameraView) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        center, size = crop_box_from_xyxy(box_xyxy, self.spec.crop_hw, self.spec.box_scale)
        return center, size, crop_intrinsics(view.K, center, size, self.spec.crop_hw)

    def __call__(self, frame: SensorFrame, people: People, views: dict[Modality, CameraView],
                 depths: dict[Modality, CameraDepth]) -> PersonCrops:
        p, (h, w), norm, params = len(people), self.spec.crop_hw, self.spec.normalisation, self.params
        inputs = {m.value: np.zeros((p, CHANNELS[m], h, w), np.float32) for m in MODALITIES}
        valid = np.zeros((p, 3), bool)
        center, size, crop_K = self._boxes(people.box_xyxy, views[self.box_space])
        big_enough = longest_side(people.box_xyxy) >= params.min_box_side_px
        if frame.rgb is not None and self.box_space is Modality.RGB:
            valid[:, 0] = big_enough
            inputs["rgb"] = normalise_rgb(crop_images(frame.rgb, center, size, (h, w)), norm)
        returns, contact, heights = np.zeros(p, np.int64), np.full(p, np.nan), None
        person_depth = people.lidar_depth_m.astype(np.float32).copy()
        lidar = depths.get(self.box_space) if frame.lidar_points is not None else None
        if lidar is not None:
            crops = np.stack([project_lidar_to_depth(lidar.points_cam, IDENTITY, crop_K[i], (h, w)).depth_m
                              for i in range(p)]) if p else np.zeros((0, h, w), np.float32)
            inputs["lidar"], _ref_m = normalise_lidar(crops, norm)
            returns = (crops > 0).reshape(p, -1).sum(axis=1)
            valid[:, 1] = big_enough & (returns >= params.min_lidar_valid_pixels)
            core, contact, heights = self._depths(lidar, views[self.box_space], people.box_xyxy, np.isnan(person_depth))
            person_depth = np.where(np.isnan(person_depth), core, person_depth)
            person_depth = np.where(np.isfinite(contact), contact, person_depth).astype(np.float32)
        ir_box = self._ir_boxes(people, person_depth, views)
        if frame.ir is not None and Modality.IR in views:
            ir_ok = longest_side(ir_box) >= params.min_box_side_px
            valid[:, 2] = ir_ok
            if ir_ok.any():
                ir_center, ir_size = crop_box_from_xyxy(np.where(ir_ok[:, None], ir_box, 0.0), (h, w),
                                                        self.spec.box_scale)
                crops = crop_images(image_uint8(frame.ir), ir_center, ir_size, (h, w))
                inputs["ir"] = normalise_ir(crops, norm) * ir_ok[:, None, None, None]
        for k, m in enumerate(MODALITIES):
            inputs[m.value] *= valid[:, k, None, None, None]
        return PersonCrops(inputs, valid, crop_K, returns, person_depth, ir_box, np.isfinite(contact), heights)

    def _depths(self, lidar: CameraDepth, view: CameraView, box_xyxy: np.ndarray,
                missing: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """For the people ``missing`` a LiDAR cluster's depth (NaN for the others): (P,) their box core's LiDAR
        depth (``box_surfaces.person_surface_depths``, or ``person_box_depths`` with ``mesh.box_surface_ring``
        0) and (P,) the ground-contact depth of those without one there either (``mesh.ground_contact``);
        and the returns' heights above the ground (None when no one was missing a depth)."""
        params, clearance = self.params, self.ground.ground_clearance_m
        core, contact = np.full(len(box_xyxy), np.nan), np.full(len(box_xyxy), np.nan)
        if not missing.any() or not len(lidar.points_cam):
            return core, contact, None
        heights, boxes = heights_above_ground(lidar.points_cam, view, self.ground), box_xyxy[missing]
        if params.box_surface_ring > 0:
            core[missing] = person_surface_depths(lidar.depth.depth_m, lidar.points_cam, heights, view, boxes, params,
                                                  clearance)
        else:
            core[missing] = person_box_depths(lidar.depth.depth_m, boxes, params)
        still = missing & np.isnan(core)
        if params.ground_contact and still.any():
            contact[still] = ground_contact_depths(lidar.points_cam, heights, view, box_xyxy[still], params, clearance)
        return core, contact, heights

    def _ir_boxes(self, people: People, depth_m: np.ndarray, views: dict[Modality, CameraView]) -> np.ndarray:
        """Each person's IR box: the detectors' where known, else the box-space box moved at its depth."""
        if self.box_space is Modality.IR:
            return people.box_xyxy.astype(np.float32)
        out = people.ir_box_xyxy.astype(np.float32).copy()
        missing = ~np.isfinite(out).all(axis=1)
        if missing.any() and Modality.IR in views and self.calib.T_rgb_to_ir is not None:
            depth = np.where(np.isfinite(depth_m), depth_m, self.ir_depth_guess_m)[missing]
            out[missing] = boxes_to_ir(people.box_xyxy[missing], depth, views, self.calib.T_rgb_to_ir)
        return out
