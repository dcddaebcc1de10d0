"""edgemesh.body.rotations against scipy's Rotation, and the torch twins against numpy."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from edgemesh.body.rotations import (
    axis_angle_to_matrix,
    geodesic_angle,
    matrix_to_axis_angle,
    matrix_to_quaternion,
    matrix_to_rot6d,
    quaternion_to_matrix,
    rot6d_to_matrix,
)
from edgemesh_export.body import rotations_torch


def _axis(rng: np.random.Generator, n: int) -> np.ndarray:
    v = rng.standard_normal((n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def _angle_cases(rng: np.random.Generator) -> np.ndarray:
    """Axis-angle vectors at 0, tiny, ordinary, exactly pi and just below pi."""
    angles = np.concatenate([[0.0, 1e-12, 1e-8, 1e-5, 1e-3, 9.9e-3, 1.01e-2], rng.uniform(0, np.pi, 40),
                             [np.pi - 1e-3, np.pi - 1e-6, np.pi - 1e-9, np.pi] * 3])
    return _axis(rng, len(angles)) * angles[:, None]


def test_axis_angle_to_matrix_matches_scipy() -> None:
    aa = _angle_cases(np.random.default_rng(0))
    got = axis_angle_to_matrix(aa)
    np.testing.assert_allclose(got, Rotation.from_rotvec(aa).as_matrix(), atol=1e-14)
    got32 = axis_angle_to_matrix(aa.astype(np.float32))
    assert got32.dtype == np.float32
    np.testing.assert_allclose(got32, Rotation.from_rotvec(aa).as_matrix(), atol=1e-6)


def test_axis_angle_round_trip_including_pi() -> None:
    aa = _angle_cases(np.random.default_rng(1))
    back = matrix_to_axis_angle(axis_angle_to_matrix(aa))
    # Same rotation (r and -r are the same at pi), angle in [0, pi].
    np.testing.assert_allclose(axis_angle_to_matrix(back), axis_angle_to_matrix(aa), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(back, axis=1), np.linalg.norm(aa, axis=1), atol=1e-9)
    below_pi = np.linalg.norm(aa, axis=1) < np.pi - 1e-6
    np.testing.assert_allclose(back[below_pi], aa[below_pi], atol=1e-9)


def test_matrix_to_axis_angle_matches_scipy_and_exact_pi() -> None:
    rng = np.random.default_rng(2)
    mats = Rotation.random(50, random_state=3).as_matrix()
    np.testing.assert_allclose(matrix_to_axis_angle(mats), Rotation.from_matrix(mats).as_rotvec(), atol=1e-12)
    # Exact half turns about the axes and a diagonal: R = 2 n n^T - I.
    for n in [*np.eye(3), _axis(rng, 1)[0]]:
        half_turn = 2.0 * np.outer(n, n) - np.eye(3)
        aa = matrix_to_axis_angle(half_turn)
        assert abs(np.linalg.norm(aa) - np.pi) < 1e-12
        assert min(np.abs(aa - np.pi * n).max(), np.abs(aa + np.pi * n).max()) < 1e-12
    tiny = axis_angle_to_matrix(np.array([[1e-9, -2e-9, 3e-9]]))
    np.testing.assert_allclose(matrix_to_axis_angle(tiny), [[1e-9, -2e-9, 3e-9]], rtol=1e-6, atol=1e-18)
    assert matrix_to_axis_angle(np.eye(3, dtype=np.float32)).dtype == np.float32


def test_batched_shapes() -> None:
    aa = np.random.default_rng(4).standard_normal((2, 5, 24, 3))
    mats = axis_angle_to_matrix(aa)
    assert mats.shape == (2, 5, 24, 3, 3)
    assert matrix_to_axis_angle(mats).shape == (2, 5, 24, 3)
    assert matrix_to_rot6d(mats).shape == (2, 5, 24, 6)
    assert geodesic_angle(mats, mats[:, :1]).shape == (2, 5, 24)
    with pytest.raises(ValueError, match=r"axis_angle: expected \(\.\.\., 3\), got \(4, 2\)"):
        axis_angle_to_matrix(np.zeros((4, 2)))


def test_rot6d_is_hmr2_layout_and_orthonormal() -> None:
    rng = np.random.default_rng(5)
    x = rng.standard_normal((100, 6))
    mats = rot6d_to_matrix(x)
    np.testing.assert_allclose(mats @ np.swapaxes(mats, -1, -2), np.broadcast_to(np.eye(3), mats.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(mats), 1.0, atol=1e-12)
    # HMR 2.0: first column is normalize(x[0:3]).
    np.testing.assert_allclose(mats[:, :, 0], x[:, :3] / np.linalg.norm(x[:, :3], axis=1, keepdims=True), atol=1e-12)
    rots = Rotation.random(30, random_state=6).as_matrix()
    np.testing.assert_allclose(rot6d_to_matrix(matrix_to_rot6d(rots)), rots, atol=1e-12)
    np.testing.assert_allclose(matrix_to_rot6d(rots), np.concatenate([rots[:, :, 0], rots[:, :, 1]], 1))


def _hmr2_rot6d_to_rotmat(x: torch.Tensor) -> torch.Tensor:
    """HMR 2.0's function as published (hmr2/utils/geometry.py), as the reference."""
    x = x.reshape(-1, 2, 3).permute(0, 2, 1).contiguous()
    a1, a2 = x[:, :, 0], x[:, :, 1]
    b1 = torch.nn.functional.normalize(a1)
    b2 = torch.nn.functional.normalize(a2 - torch.einsum("bi,bi->b", b1, a2).unsqueeze(-1) * b1)
    b3 = torch.linalg.cross(b1, b2)
    return torch.stack((b1, b2, b3), dim=-1)


def test_rot6d_numpy_and_torch_equal_hmr2_reference() -> None:
    x = torch.randn(64, 6, generator=torch.Generator().manual_seed(7), dtype=torch.float64)
    ref = _hmr2_rot6d_to_rotmat(x)
    np.testing.assert_allclose(rot6d_to_matrix(x.numpy()), ref.numpy(), atol=1e-12)
    np.testing.assert_allclose(rotations_torch.rot6d_to_matrix(x.reshape(8, 8, 6)).reshape(-1, 3, 3), ref, atol=1e-12)
    np.testing.assert_allclose(rotations_torch.matrix_to_rot6d(ref).numpy(), matrix_to_rot6d(ref.numpy()))


def test_torch_axis_angle_matches_numpy_with_finite_gradients() -> None:
    aa = _angle_cases(np.random.default_rng(8))
    got = rotations_torch.axis_angle_to_matrix(torch.from_numpy(aa))
    np.testing.assert_allclose(got.numpy(), axis_angle_to_matrix(aa), atol=1e-13)
    zero = torch.zeros(2, 3, dtype=torch.float64, requires_grad=True)
    rotations_torch.axis_angle_to_matrix(zero).sum().backward()
    assert torch.isfinite(zero.grad).all()


def test_geodesic_angle_against_scipy_near_zero_and_pi() -> None:
    rng = np.random.default_rng(9)
    angles = np.concatenate([[0.0, 1e-10, 1e-7, 1e-4], rng.uniform(0, np.pi, 50), [np.pi - 1e-7, np.pi - 1e-4, np.pi, np.pi]])
    base = Rotation.random(len(angles), random_state=10)
    delta = Rotation.from_rotvec(_axis(rng, len(angles)) * angles[:, None])
    r1, r2 = base.as_matrix(), (base * delta).as_matrix()
    expected = (base.inv() * Rotation.from_matrix(r2)).magnitude()  # scipy's angle of r1^T r2
    got = geodesic_angle(r1, r2)
    np.testing.assert_allclose(got, expected, atol=1e-9)
    np.testing.assert_allclose(got[:4], angles[:4], rtol=1e-6, atol=1e-15)  # arccos would give ~1e-8 here
    assert geodesic_angle(r1.astype(np.float32), r2.astype(np.float32)).dtype == np.float32
    np.testing.assert_allclose(geodesic_angle(r1.astype(np.float32), r2.astype(np.float32)), expected, atol=2e-3)


def test_quaternion_to_matrix_matches_scipy_and_inverts_matrix_to_quaternion() -> None:
    rng = np.random.default_rng(3)
    q = rng.standard_normal((50, 4)) * rng.uniform(0.1, 5.0, (50, 1))  # unnormalised: normalised inside
    ours = quaternion_to_matrix(q)
    ref = Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix()  # scipy is (x, y, z, w)
    np.testing.assert_allclose(ours, ref, atol=1e-12)
    np.testing.assert_allclose(quaternion_to_matrix(matrix_to_quaternion(ours)), ours, atol=1e-12)
    assert quaternion_to_matrix(q.astype(np.float32)).dtype == np.float32
    with pytest.raises(ValueError, match="non-zero"):
        quaternion_to_matrix(np.zeros(4))
