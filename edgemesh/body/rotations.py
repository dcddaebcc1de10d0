"""Rotation conversions for the runtime (numpy only).

scipy's ``Rotation`` would do most of this, but the runtime may not import scipy; the tests
hold these functions equal to scipy. All functions are batched over leading axes and keep
float32 inputs float32 (they compute in float64 internally); other inputs give float64.
"""

from __future__ import annotations

import numpy as np

# Below this angle (radians) Rodrigues' coefficients use their Taylor series: the closed
# forms lose digits to cancellation, the series error is below angle**6 / 5040.
SMALL_ANGLE_RAD = 1e-2
# Gram-Schmidt divides by max(norm, eps), as torch.nn.functional.normalize does in HMR 2.0.
NORMALIZE_EPS = 1e-12


def _out_dtype(x: np.ndarray) -> np.dtype:
    return np.dtype(np.float32) if x.dtype == np.float32 else np.dtype(np.float64)


def _check_last(x: np.ndarray, shape: tuple[int, ...], name: str) -> None:
    if x.ndim < len(shape) or x.shape[x.ndim - len(shape):] != shape:
        dims = ", ".join(str(s) for s in shape)
        raise ValueError(f"{name}: expected (..., {dims}), got {x.shape}")


def skew(v: np.ndarray) -> np.ndarray:
    """Cross-product matrices ``[v]_x`` of vectors ``v (..., 3)`` -> ``(..., 3, 3)``."""
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    o = np.zeros_like(x)
    rows = (np.stack([o, -z, y], -1), np.stack([z, o, -x], -1), np.stack([-y, x, o], -1))
    return np.stack(rows, axis=-2)


def axis_angle_to_matrix(axis_angle: np.ndarray) -> np.ndarray:
    """Rodrigues: axis-angle vectors ``(..., 3)`` (angle = norm, radians) -> ``(..., 3, 3)``."""
    aa = np.asarray(axis_angle)
    _check_last(aa, (3,), "axis_angle")
    r = aa.astype(np.float64)
    theta2 = np.sum(r * r, axis=-1)[..., None, None]
    theta = np.sqrt(theta2)
    small = theta < SMALL_ANGLE_RAD
    safe = np.where(small, 1.0, theta)
    sin_over = np.where(small, 1.0 - theta2 / 6.0 + theta2**2 / 120.0, np.sin(safe) / safe)
    cos_over = np.where(
        small, 0.5 - theta2 / 24.0 + theta2**2 / 720.0, (1.0 - np.cos(safe)) / (safe * safe)
    )
    k = skew(r)
    rot = np.eye(3) + sin_over * k + cos_over * (k @ k)
    return rot.astype(_out_dtype(aa))


def matrix_to_quaternion(matrix: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` -> unit quaternions ``(..., 4)`` as (w, x, y, z), w >= 0.

    Shepperd's method: of the four algebraically equal forms, each rotation uses the one
    with the largest pivot, so it stays exact near angle 0 and near pi.
    """
    m = np.asarray(matrix)
    _check_last(m, (3, 3), "matrix")
    r = m.astype(np.float64)
    m00, m11, m22 = r[..., 0, 0], r[..., 1, 1], r[..., 2, 2]
    trace = m00 + m11 + m22
    d21, d02, d10 = r[..., 2, 1] - r[..., 1, 2], r[..., 0, 2] - r[..., 2, 0], r[..., 1, 0] - r[..., 0, 1]
    s01, s02, s12 = r[..., 0, 1] + r[..., 1, 0], r[..., 0, 2] + r[..., 2, 0], r[..., 1, 2] + r[..., 2, 1]
    candidates = np.stack(
        [
            np.stack([1.0 + trace, d21, d02, d10], -1),
            np.stack([d21, 1.0 + 2 * m00 - trace, s01, s02], -1),
            np.stack([d02, s01, 1.0 + 2 * m11 - trace, s12], -1),
            np.stack([d10, s02, s12, 1.0 + 2 * m22 - trace], -1),
        ],
        axis=-2,
    )  # (..., 4 forms, 4 components)
    pivot = np.argmax(np.stack([trace, m00, m11, m22], -1), axis=-1)
    q = np.take_along_axis(candidates, pivot[..., None, None], axis=-2)[..., 0, :]
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0, -q, q)


def quaternion_to_matrix(quaternion: np.ndarray) -> np.ndarray:
    """Quaternions ``(..., 4)`` as (w, x, y, z), normalised here, -> rotation matrices ``(..., 3, 3)``."""
    q = np.asarray(quaternion)
    _check_last(q, (4,), "quaternion")
    norm = np.linalg.norm(q.astype(np.float64), axis=-1, keepdims=True)
    if not (norm > 0).all():
        raise ValueError("quaternion: expected non-zero quaternions, got a zero one")
    w, x, y, z = np.moveaxis(q / norm, -1, 0)
    m = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                  2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                  2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)
    return m.reshape(q.shape[:-1] + (3, 3)).astype(_out_dtype(q))


def matrix_to_axis_angle(matrix: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` -> axis-angle ``(..., 3)`` with angle in [0, pi]."""
    m = np.asarray(matrix)
    q = matrix_to_quaternion(m)
    w, v = q[..., 0], q[..., 1:]
    s = np.linalg.norm(v, axis=-1)
    theta = 2.0 * np.arctan2(s, w)
    # theta / s -> 2 / w as s -> 0 (w -> 1): series of 2 atan(u) / s with u = s / w.
    small = s < SMALL_ANGLE_RAD
    w_small = np.where(small, w, 1.0)  # w is near 1 where s is small; avoids 1 / 0 elsewhere
    u2 = np.square(s / w_small)
    series = 2.0 / w_small * (1.0 - u2 / 3.0 + u2 * u2 / 5.0)
    scale = np.where(small, series, theta / np.where(small, 1.0, s))
    return (v * scale[..., None]).astype(_out_dtype(m))


def rot6d_to_matrix(rot6d: np.ndarray) -> np.ndarray:
    """HMR 2.0 ``rot6d_to_rotmat``: 6D ``(..., 6)`` -> rotation matrices ``(..., 3, 3)``.

    HMR 2.0 reshapes to (2, 3) and transposes, so ``rot6d[..., 0:3]`` is the first column
    ``a1`` and ``rot6d[..., 3:6]`` the second ``a2``; Gram-Schmidt gives b1, b2, b3 = b1 x b2
    as the columns.
    """
    x = np.asarray(rot6d)
    _check_last(x, (6,), "rot6d")
    pairs = x.astype(np.float64).reshape(*x.shape[:-1], 2, 3)
    a1, a2 = pairs[..., 0, :], pairs[..., 1, :]
    b1 = a1 / np.maximum(np.linalg.norm(a1, axis=-1, keepdims=True), NORMALIZE_EPS)
    u2 = a2 - np.sum(b1 * a2, axis=-1, keepdims=True) * b1
    b2 = u2 / np.maximum(np.linalg.norm(u2, axis=-1, keepdims=True), NORMALIZE_EPS)
    b3 = np.cross(b1, b2)
    return np.stack([b1, b2, b3], axis=-1).astype(_out_dtype(x))


def matrix_to_rot6d(matrix: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rot6d_to_matrix`: ``(..., 3, 3)`` -> ``(..., 6)`` = [col 0, col 1]."""
    m = np.asarray(matrix)
    _check_last(m, (3, 3), "matrix")
    cols = np.swapaxes(m[..., :, :2], -1, -2)  # (..., 2, 3): rows are columns 0 and 1
    return cols.reshape(*m.shape[:-2], 6).astype(_out_dtype(m))


def geodesic_angle(rot_a: np.ndarray, rot_b: np.ndarray) -> np.ndarray:
    """Angle in radians ``(...)`` of the relative rotation ``rot_a^T rot_b`` (both ``(..., 3, 3)``).

    ``atan2(sin, cos)`` with sin from the skew part and cos from the trace is exact near 0
    and near pi, unlike ``arccos((trace - 1) / 2)``.
    """
    a, b = np.asarray(rot_a), np.asarray(rot_b)
    _check_last(a, (3, 3), "rot_a")
    _check_last(b, (3, 3), "rot_b")
    rel = np.swapaxes(a.astype(np.float64), -1, -2) @ b.astype(np.float64)
    skew_part = rel - np.swapaxes(rel, -1, -2)
    vee = np.stack([skew_part[..., 2, 1], skew_part[..., 0, 2], skew_part[..., 1, 0]], -1)
    sin = 0.5 * np.linalg.norm(vee, axis=-1)
    cos = 0.5 * (np.trace(rel, axis1=-2, axis2=-1) - 1.0)
    dtype = np.float32 if a.dtype == np.float32 and b.dtype == np.float32 else np.float64
    return np.arctan2(sin, cos).astype(dtype)
