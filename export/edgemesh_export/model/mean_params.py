"""Mean SMPL parameters the head's read-outs are residuals on (HMR 2.0 ``smpl_mean_params``).

HMR 2.0 ships means fitted to its training data; we train from scratch on a synthetic world, so
the means are chosen, not fitted: every body joint at identity, betas 0, camera (0.9, 0, 0),
and the global orientation that stands the body model (Y up, facing +Z) upright facing an
OpenCV camera (y down, z forward): a half turn about x, diag(1, -1, -1).
"""

from __future__ import annotations

import numpy as np

from edgemesh.body.rotations import matrix_to_rot6d

# Body model frame -> camera frame for an upright person facing the camera.
UPRIGHT_FACING_CAMERA = np.diag([1.0, -1.0, -1.0]).astype(np.float32)


def mean_pose_6d(num_joints: int) -> np.ndarray:
    """(num_joints * 6,) float32: global orient UPRIGHT_FACING_CAMERA, body joints identity."""
    rot = np.repeat(np.eye(3, dtype=np.float32)[None], num_joints, axis=0)
    rot[0] = UPRIGHT_FACING_CAMERA
    return matrix_to_rot6d(rot).reshape(-1).astype(np.float32)


def mean_betas(num_betas: int) -> np.ndarray:
    """(num_betas,) float32 zeros: the template shape."""
    return np.zeros(num_betas, np.float32)
