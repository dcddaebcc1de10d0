"""Validation and normalisation of pose sequences for the motor-alertness classifier.

Accepted pose layouts, T frames (SMPL joint order, pelvis = joint 0):
- ``(T, 24, 3, 3)`` rotation matrices of all 24 joints (global orient + body_pose),
- ``(T, 23, 3, 3)`` body_pose rotation matrices only (joint j is row j - 1),
- ``(T, 72)`` / ``(T, 24, 3)`` axis-angle of all 24 joints,
- ``(T, 69)`` / ``(T, 23, 3)`` axis-angle of body_pose only.
Rotations are the local (parent-relative) ones, as SMPL's ``body_pose`` stores them.
"""

from __future__ import annotations

import numpy as np

from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.errors import InputError

SMPL_JOINT_COUNT = 24
BODY_POSE_JOINT_COUNT = 23
POSE_LAYOUTS = "(T, 24, 3, 3), (T, 23, 3, 3), (T, 72), (T, 24, 3), (T, 69) or (T, 23, 3)"


def check_timestamps(timestamps_s: np.ndarray, name: str = "timestamps_s") -> np.ndarray:
    """Return ``timestamps_s`` (T,) as float64; raise InputError unless finite and strictly increasing."""
    ts = np.asarray(timestamps_s)
    if ts.ndim != 1 or not (np.issubdtype(ts.dtype, np.number) or ts.dtype == bool):
        raise InputError(f"{name}: expected a 1-D array of numbers (T,), got shape {ts.shape} dtype {ts.dtype}")
    ts = ts.astype(np.float64)
    bad = np.flatnonzero(~np.isfinite(ts))
    if bad.size:
        raise InputError(f"{name}: expected finite values, got {name}[{bad[0]}]={ts[bad[0]]}")
    steps = np.diff(ts)
    bad = np.flatnonzero(steps <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        kind = "duplicate" if steps[i - 1] == 0 else "unsorted"
        raise InputError(
            f"{name}: expected strictly increasing times, got {name}[{i}]={float(ts[i])!r} "
            f"after {name}[{i - 1}]={float(ts[i - 1])!r} ({kind})"
        )
    return ts


def joint_rotations(
    pose: np.ndarray, joint_indices: tuple[int, ...], rotation_tolerance: float, name: str = "rotations"
) -> np.ndarray:
    """Pick the SMPL joints ``joint_indices`` out of a pose sequence in any layout of POSE_LAYOUTS.

    Returns (T, J, 3, 3) float64 local rotation matrices. Raises InputError on a wrong shape,
    NaN/inf, or a matrix that is not a rotation within ``rotation_tolerance``.
    """
    pose = np.asarray(pose)
    if not np.issubdtype(pose.dtype, np.number):
        raise InputError(f"{name}: expected numbers, got dtype {pose.dtype}")
    pose = pose.astype(np.float64)
    given_shape = pose.shape
    if pose.ndim == 2 and pose.shape[1] in (3 * SMPL_JOINT_COUNT, 3 * BODY_POSE_JOINT_COUNT):
        pose = pose.reshape(pose.shape[0], pose.shape[1] // 3, 3)
    is_matrix = pose.ndim == 4 and pose.shape[2:] == (3, 3)
    is_axis_angle = pose.ndim == 3 and pose.shape[2] == 3
    if not (is_matrix or is_axis_angle) or pose.shape[1] not in (SMPL_JOINT_COUNT, BODY_POSE_JOINT_COUNT):
        raise InputError(f"{name}: expected {POSE_LAYOUTS}, got {given_shape}")
    _check_finite(pose, name)
    offset = SMPL_JOINT_COUNT - pose.shape[1]  # 1 when the pelvis (global orient) is left out
    rows = np.asarray(joint_indices, dtype=np.int64) - offset
    if rows.size and rows.min() < 0:
        raise InputError(
            f"{name}: joints {list(joint_indices)} include the pelvis (joint 0), "
            f"which a body_pose-only input {given_shape} does not carry"
        )
    if is_axis_angle:
        return axis_angle_to_matrix(pose[:, rows])
    check_rotation_matrices(pose, rotation_tolerance, name)
    return pose[:, rows]


def check_rotation_matrices(rotations: np.ndarray, tolerance: float, name: str = "rotations") -> None:
    """Raise InputError unless every (T, N, 3, 3) matrix is orthonormal with det +1 within ``tolerance``."""
    gram = np.einsum("tnki,tnkj->tnij", rotations, rotations)  # t frame, n joint: R^T R
    orth_err = np.abs(gram - np.eye(3)).max(axis=(-2, -1))  # (T, N)
    det_err = np.abs(np.linalg.det(rotations) - 1.0)  # (T, N)
    bad = np.argwhere((orth_err > tolerance) | (det_err > tolerance))
    if bad.size:
        t, n = (int(v) for v in bad[0])
        raise InputError(
            f"{name}[{t}, {n}]: expected a rotation matrix (orthonormal, det +1, within {tolerance}), "
            f"got det={np.linalg.det(rotations[t, n]):.4f}, max |R^T R - I|={orth_err[t, n]:.4f}"
        )


def _check_finite(pose: np.ndarray, name: str) -> None:
    finite = np.isfinite(pose).all(axis=tuple(range(2, pose.ndim)))  # (T, N)
    bad = np.argwhere(~finite)
    if bad.size:
        t, n = (int(v) for v in bad[0])
        raise InputError(f"{name}[{t}, {n}]: expected finite values, got {pose[t, n].ravel().tolist()}")
