"""Checks and conversions of body-model arrays; every error names what was expected and what came."""

from __future__ import annotations

from typing import Any

import numpy as np

from edgemesh.errors import BodyModelError

# Skinning weights of a vertex must sum to 1 within this: looser admits baked weights with
# rounding, tighter rejects files stored in float16.
WEIGHT_SUM_TOLERANCE = 1e-3


def _first_bad(mask: np.ndarray) -> tuple[int, ...]:
    return tuple(int(i) for i in np.argwhere(mask)[0])


def to_float_array(name: str, value: Any, expected: str, ndim: int) -> np.ndarray:
    """Contiguous float32 copy of ``value`` with ``ndim`` axes and finite entries."""
    try:
        array = np.array(value, dtype=np.float32, order="C")
    except (TypeError, ValueError) as exc:
        got = type(value).__name__ if not hasattr(value, "dtype") else f"dtype {value.dtype}"
        raise BodyModelError(f"{name}: expected a float array {expected}, got {got} ({exc})") from exc
    if array.ndim != ndim:
        raise BodyModelError(f"{name}: expected {expected}, got {array.shape}")
    bad = ~np.isfinite(array)
    if bad.any():
        raise BodyModelError(
            f"{name}: expected finite values, got {int(bad.sum())} NaN/inf entries (first at {_first_bad(bad)})"
        )
    return array


def to_posedirs(value: Any, num_vertices: int, num_basis: int) -> np.ndarray | None:
    """posedirs as (V*3, 207) float32 (accepts SMPL's (V, 3, 207)), or None."""
    if value is None:
        return None
    expected = f"({num_vertices * 3}, {num_basis}) or ({num_vertices}, 3, {num_basis})"
    array = np.asarray(value)
    if array.shape == (num_vertices, 3, num_basis):
        array = array.reshape(num_vertices * 3, num_basis)
    if array.shape != (num_vertices * 3, num_basis):
        raise BodyModelError(f"posedirs: expected {expected}, got {array.shape}")
    return to_float_array("posedirs", array, expected, 2)


def to_weights(value: Any, num_vertices: int, num_joints: int) -> np.ndarray:
    """Skinning weights (V, J) float32, non-negative, each row summing to 1."""
    expected = f"({num_vertices}, {num_joints})"
    weights = to_float_array("weights", value, expected, 2)
    if weights.shape != (num_vertices, num_joints):
        raise BodyModelError(f"weights: expected {expected}, got {weights.shape}")
    if (weights < -WEIGHT_SUM_TOLERANCE).any():
        first = _first_bad(weights < -WEIGHT_SUM_TOLERANCE)
        raise BodyModelError(f"weights: expected non-negative values, got {weights[first]:.4g} at {first}")
    sums = weights.sum(axis=1)
    off = np.abs(sums - 1.0) > WEIGHT_SUM_TOLERANCE
    if off.any():
        v = int(np.argmax(off))
        raise BodyModelError(
            f"weights: expected rows summing to 1 (+-{WEIGHT_SUM_TOLERANCE}), got {sums[v]:.6g} "
            f"at vertex {v} ({int(off.sum())} rows off)"
        )
    return weights


def check_parents(value: Any, num_joints: int) -> np.ndarray:
    """Kinematic tree (J,) int64 with parents[0] = -1 and 0 <= parents[i] < i (so no cycles)."""
    raw = np.asarray(value)
    if raw.shape != (num_joints,):
        raise BodyModelError(f"parents: expected ({num_joints},), got {raw.shape}")
    if raw.dtype.kind not in "iuf" or (raw.dtype.kind == "f" and not np.all(np.mod(raw, 1) == 0)):
        raise BodyModelError(f"parents: expected integer joint indices, got dtype {raw.dtype} values {raw.tolist()}")
    parents = raw.astype(np.int64)
    if parents[0] != -1:
        raise BodyModelError(f"parents: expected parents[0] = -1 (the root), got {int(parents[0])}")
    for i in range(1, num_joints):
        if not 0 <= parents[i] < i:
            raise BodyModelError(
                f"parents: expected 0 <= parents[{i}] < {i} (a tree listed parents first, no cycles), "
                f"got parents[{i}] = {int(parents[i])}"
            )
    return parents


def to_faces(value: Any, num_vertices: int) -> np.ndarray:
    """Triangles (F, 3) int64 indexing the V vertices."""
    raw = np.asarray(value)
    if raw.ndim != 2 or raw.shape[1] != 3 or raw.shape[0] < 1:
        raise BodyModelError(f"faces: expected (F, 3) with F >= 1, got {raw.shape}")
    if raw.dtype.kind not in "iu":
        raise BodyModelError(f"faces: expected integer vertex indices, got dtype {raw.dtype}")
    faces = raw.astype(np.int64)
    bad = (faces < 0) | (faces >= num_vertices)
    if bad.any():
        first = _first_bad(bad)
        raise BodyModelError(
            f"faces: expected indices in [0, {num_vertices}), got {int(faces[first])} at {first}"
        )
    return np.ascontiguousarray(faces)


def check_joint_names(value: Any, num_joints: int) -> tuple[str, ...]:
    """Joint names as a tuple of ``num_joints`` strings."""
    names = tuple(str(n) for n in value)
    if len(names) != num_joints:
        raise BodyModelError(f"joint_names: expected {num_joints} names, got {len(names)}")
    return names


def kinematic_levels(parents: np.ndarray) -> tuple[np.ndarray, ...]:
    """Non-root joints grouped by depth in the tree: forward kinematics runs one level at a time."""
    depth = np.zeros(len(parents), dtype=np.int64)
    for i in range(1, len(parents)):
        depth[i] = depth[parents[i]] + 1
    return tuple(np.flatnonzero(depth == d) for d in range(1, int(depth.max()) + 1))
