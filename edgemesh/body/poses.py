"""Named body poses and pose files, as (24, 3) axis-angle in SMPL's frame.

Rest frames are aligned with the body frame (Y up, facing +Z, left = +X), so at a joint
whose parents are unrotated, (a, 0, 0) turns about X, (0, 0, c) about Z. Hand-made values.
"""

from __future__ import annotations

import json
from pathlib import Path
from types import MappingProxyType

import numpy as np

from edgemesh.body.model import NUM_JOINTS, SMPL_JOINT_NAMES

_JOINT = {name: i for i, name in enumerate(SMPL_JOINT_NAMES)}
ARMS_DOWN_RAD = 1.25  # shoulder turn about Z that lowers T-pose arms to the sides
POSE_FILE_KEYS = ("pose", "pose_aa", "body_pose")  # array names tried in .npz / .json objects


def _pose(**joints: tuple[float, float, float]) -> np.ndarray:
    pose = np.zeros((NUM_JOINTS, 3), dtype=np.float32)
    for name, axis_angle in joints.items():
        pose[_JOINT[name]] = axis_angle
    pose.setflags(write=False)
    return pose


_ARMS_DOWN = {"left_shoulder": (0.0, 0.0, -ARMS_DOWN_RAD), "right_shoulder": (0.0, 0.0, ARMS_DOWN_RAD)}

NAMED_POSES = MappingProxyType(
    {
        "tpose": _pose(),
        "apose": _pose(left_shoulder=(0.0, 0.0, -0.75), right_shoulder=(0.0, 0.0, 0.75)),
        "walking": _pose(
            left_hip=(-0.45, 0.0, 0.0), right_hip=(0.35, 0.0, 0.0), left_knee=(0.15, 0.0, 0.0),
            right_knee=(0.6, 0.0, 0.0), left_ankle=(0.1, 0.0, 0.0), left_elbow=(0.0, -0.35, 0.0),
            right_elbow=(0.0, 0.35, 0.0), **_ARMS_DOWN,
        ),
        "sitting": _pose(
            left_hip=(-1.5, 0.0, 0.05), right_hip=(-1.5, 0.0, -0.05), left_knee=(1.5, 0.0, 0.0),
            right_knee=(1.5, 0.0, 0.0), left_elbow=(0.0, -1.0, 0.0), right_elbow=(0.0, 1.0, 0.0),
            **_ARMS_DOWN,
        ),
        "arms_raised": _pose(
            left_collar=(0.0, 0.0, 0.25), right_collar=(0.0, 0.0, -0.25),
            left_shoulder=(0.0, 0.0, 1.1), right_shoulder=(0.0, 0.0, -1.1),
        ),
        "lying": _pose(pelvis=(-np.pi / 2, 0.0, 0.0), **_ARMS_DOWN),  # on the back, face up (+Y)
    }
)


def _as_pose(values: object, source: str) -> np.ndarray:
    pose = np.asarray(values, dtype=np.float32)
    if pose.size != NUM_JOINTS * 3 or pose.shape not in ((NUM_JOINTS * 3,), (NUM_JOINTS, 3), (1, NUM_JOINTS * 3), (1, NUM_JOINTS, 3)):
        raise ValueError(f"pose {source}: expected 72 numbers or 24 x 3 axis-angle, got shape {pose.shape}")
    if not np.isfinite(pose).all():
        raise ValueError(f"pose {source}: expected finite values, got NaN/inf")
    return pose.reshape(NUM_JOINTS, 3)


def _pick(mapping: dict, source: str) -> object:
    keys = [k for k in POSE_FILE_KEYS if k in mapping]
    if keys:
        return mapping[keys[0]]
    if len(mapping) == 1:
        return next(iter(mapping.values()))
    raise ValueError(f"pose {source}: expected one array or a key in {POSE_FILE_KEYS}, got keys {sorted(mapping)}")


def load_pose(spec: str | Path) -> np.ndarray:
    """A pose name from NAMED_POSES or a .npy/.npz/.json file of 72 numbers or 24 x 3 -> (24, 3)."""
    if str(spec) in NAMED_POSES:
        return NAMED_POSES[str(spec)].copy()
    path = Path(spec)
    if not path.is_file():
        raise ValueError(f"pose: expected one of {sorted(NAMED_POSES)} or a .npy/.npz/.json file, got {str(spec)!r}")
    suffix = path.suffix.lower()
    if suffix == ".npy":
        return _as_pose(np.load(path, allow_pickle=False), str(path))
    if suffix == ".npz":
        with np.load(path, allow_pickle=False) as data:
            return _as_pose(_pick({k: data[k] for k in data.files}, str(path)), str(path))
    if suffix == ".json":
        content = json.loads(path.read_text())
        return _as_pose(_pick(content, str(path)) if isinstance(content, dict) else content, str(path))
    raise ValueError(f"pose file: expected suffix .npy, .npz or .json, got {path.suffix!r} ({path})")
