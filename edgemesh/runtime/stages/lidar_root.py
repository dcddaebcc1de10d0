"""A lying body's direction over the ground from its LiDAR returns, put into the mesh's root.

The mesh model reads a lying body's long axis (pelvis to head) close to the ground plane but its
direction over the ground poorly: at 10 m the ground is seen at a few degrees, and a 64 x 48 crop
shows the body as a strip (export/checkpoints/default/TRAINING.md, session 16: median 40 deg off,
sign-free, where the principal axis of the body's returns is 15.7 deg off). The LiDAR sees that
direction from above the ground plane's grazing angle, so:

1. ``body_axes`` (front half, with the crops): per person, the box-space camera's returns inside the
   person's box, within ``lidar_root_depth_window_m`` of the person's depth (the LiDAR's, else their
   median), and higher above the local
   ground than ``lidar_root_clearance_m`` (``edgemesh.detect.lidar_segment.ground_heights`` on the
   returns in view: the ground beside a lying body is not the body). Their principal direction over the
   ground is the body's axis when they stay low (90 % below ``lidar_root_max_height_m``), span at least
   ``lidar_root_min_length_m`` along it and at least ``lidar_root_min_elongation`` times their spread
   across it; else NaN (upright and sitting bodies, short or hidden ones).
2. ``apply_axes`` (back half, after the mesh): a person whose graph put its long axis within
   ``lidar_root_max_tilt_deg`` of the ground (the model says it lies) and whose returns gave an axis
   has its root turned about the ground's normal onto that axis. The axis has no sign: the head goes to
   the end that holds more of the graph's root-bin posterior weighed by each bin's fit to the axis
   (``edgemesh.body.root_bins``, ``lidar_root_sigma_deg``, ``lidar_root_decision: end``), or, with graphs
   that give no posterior or ``lidar_root_sigma_deg`` 0, the end nearer the graph's root (the smaller
   turn). On 45 rendered recordings the lying bodies' MPJPE falls from 474 to 313 mm (median; the smaller
   turn alone: 368), TRAINING.md session 17. Limb rotations are untouched; only joint 0 changes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.body.root_bins import head_end_given_axis, risk_matrix, root_given_axis
from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.detect.camera import CameraView
from edgemesh.detect.lidar_cluster import LidarClusterParams
from edgemesh.errors import ManifestError
from edgemesh.runtime.stages.ground_contact import heights_above_ground, up_in_camera
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.vision.lidar_projection import project_points

TRIM = 0.05  # the body's length is read between these quantiles of its returns along the axis


def ground_basis(up: np.ndarray) -> np.ndarray:
    """(2, 3) orthonormal directions spanning the plane normal to unit ``up``."""
    seed = np.array([1.0, 0.0, 0.0]) if abs(up[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = seed - (seed @ up) * up
    e1 /= np.linalg.norm(e1)
    return np.stack([e1, np.cross(up, e1)])


def principal_ground_axis(points_cam: np.ndarray, up: np.ndarray, params: MeshParams) -> np.ndarray | None:
    """Unit direction (3,) over the ground of the returns (n,3), or None when they are not a lying body's
    (too few, too short along it, too round)."""
    if len(points_cam) < params.lidar_root_min_returns:
        return None
    basis = ground_basis(up)
    flat = points_cam.astype(np.float64) @ basis.T  # (n, 2) coordinates over the ground
    centred = flat - flat.mean(axis=0)
    values, vectors = np.linalg.eigh(centred.T @ centred / len(flat))
    along = centred @ vectors[:, 1]
    lo, hi = np.quantile(along, [TRIM, 1.0 - TRIM])
    across = max(float(np.sqrt(max(values[0], 0.0))), 1e-6)
    if hi - lo < params.lidar_root_min_length_m or np.sqrt(max(values[1], 0.0)) / across < params.lidar_root_min_elongation:
        return None
    return vectors[:, 1] @ basis


def body_axes(points_cam: np.ndarray, view: CameraView, box_xyxy: np.ndarray, depth_m: np.ndarray,
              params: MeshParams, ground: LidarClusterParams, height_m: np.ndarray | None = None) -> np.ndarray:
    """(P, 3) each person's long axis over the ground in ``view``'s frame from its returns, NaN where none.

    ``points_cam`` (M,3) the returns inside ``view``'s image (``CameraDepth.points_cam``), ``box_xyxy``
    (P,4) the people's boxes there, ``depth_m`` (P,) their LiDAR depths (NaN: the median of the box's
    returns above the ground stands in); ``height_m`` (M,) the returns' heights above the ground when
    already known (``heights_above_ground``; the crop stage's), else computed here."""
    out = np.full((len(box_xyxy), 3), np.nan)
    todo = np.isfinite(box_xyxy).all(axis=1)
    if not todo.any() or len(points_cam) == 0:
        return out
    height = heights_above_ground(points_cam, view, ground) if height_m is None else np.asarray(height_m)
    keep = height >= params.lidar_root_clearance_m
    above, above_m = points_cam[keep], height[keep]
    uv = project_points(above, np.asarray(view.K, np.float32))
    up = up_in_camera(view)
    for i in np.flatnonzero(todo).tolist():
        x0, y0, x1, y1 = box_xyxy[i]
        inside = (uv[:, 0] >= x0) & (uv[:, 0] <= x1) & (uv[:, 1] >= y0) & (uv[:, 1] <= y1)
        body, body_m = above[inside], above_m[inside]
        if len(body) < params.lidar_root_min_returns:
            continue
        depth = float(depth_m[i]) if np.isfinite(depth_m[i]) else float(np.median(body[:, 2]))
        near = np.abs(body[:, 2] - depth) < params.lidar_root_depth_window_m
        if near.sum() < params.lidar_root_min_returns or np.quantile(body_m[near], 0.9) >= params.lidar_root_max_height_m:
            continue  # too few, or too tall for a lying body (sitting with the legs out)
        axis = principal_ground_axis(body[near], up, params)
        if axis is not None:
            out[i] = axis
    return out


@dataclass(frozen=True)
class BinPosterior:
    """A root-bin model's centres (K,3,3) and bin cost (K,K) (``edgemesh.body.root_bins``), with the width
    ``sigma_deg`` of the LiDAR direction's weight; ``from_manifest`` gives None for graphs without bins."""

    centres: np.ndarray
    cost: np.ndarray
    sigma_deg: float
    decision: str = "end"  # MeshParams.lidar_root_decision

    @classmethod
    def from_manifest(cls, model_section: dict, joints: np.ndarray, sigma_deg: float,
                      decision: str = "end") -> "BinPosterior | None":
        centres = model_section.get("root_centres")
        if centres is None or sigma_deg <= 0:
            return None
        c = np.asarray(centres, np.float64)
        if c.ndim != 3 or c.shape[1:] != (3, 3):
            raise ManifestError(f"manifest model.root_centres: expected (K, 3, 3) rotations, got shape {c.shape}")
        return cls(c, risk_matrix(c, joints), float(sigma_deg), decision)


def _over_ground(direction: np.ndarray, up: np.ndarray) -> np.ndarray:
    return direction - (direction @ up) * up


def _nearer_end(root: np.ndarray, axis: np.ndarray, up: np.ndarray) -> np.ndarray:
    """``axis`` or its opposite, whichever is nearer ``root``'s long axis over the ground."""
    return axis if float(axis @ _over_ground(root[:, 1], up)) >= 0 else -axis


def apply_axes(rotmat: np.ndarray, axes: np.ndarray, up: np.ndarray, ran: np.ndarray, max_tilt_deg: float,
               posterior: BinPosterior | None = None, logits: np.ndarray | None = None,
               residual: np.ndarray | None = None) -> np.ndarray:
    """Turn the roots ``rotmat[i, 0]`` (P,24,3,3, in place) of the people ``ran`` (P,) whose axis (P,3) is
    known and whose root's +Y lies within ``max_tilt_deg`` of the ground onto that axis; (P,) bool: turned.
    The head goes to the axis's end nearer the graph's root; with a ``posterior`` and the graphs' ``logits``
    (P,K) and ``residual`` (P,3,3), to the end the weighed posterior holds (``decision`` "end"), or the root
    turned is the bin of least expected error under it (``decision`` "bin")."""
    turned = np.zeros(len(rotmat), bool)
    for i in np.flatnonzero(ran & np.isfinite(axes).all(axis=1)).tolist():
        root = rotmat[i, 0].astype(np.float64)
        if abs(float(root[:, 1] @ up)) >= np.sin(np.radians(max_tilt_deg)):
            continue
        target = _nearer_end(root, axes[i], up)
        if posterior is not None and logits is not None and np.isfinite(logits[i]).all():
            args = (logits[i], residual[i], posterior.centres)
            if posterior.decision == "bin":
                root = root_given_axis(*args, posterior.cost, axes[i], up, posterior.sigma_deg)
                target = _nearer_end(root, axes[i], up)
            else:
                target = head_end_given_axis(*args, axes[i], up, posterior.sigma_deg)
        flat = _over_ground(root[:, 1], up)
        angle = np.arctan2(float(np.cross(flat, target) @ up), float(flat @ target))
        rotmat[i, 0] = (axis_angle_to_matrix(up * angle) @ root).astype(rotmat.dtype)
        turned[i] = True
    return turned
