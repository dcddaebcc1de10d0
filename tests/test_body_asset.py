"""The committed open body model `edgemesh/body/assets/anny_smpl.npz`: layout and geometry.

Fast and numpy-only: reads the npz as shipped. The comparison against Anny itself is the
slow `tests/test_bake_anny.py`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

ASSETS = Path(__file__).resolve().parents[1] / "edgemesh" / "body" / "assets"
ASSET = ASSETS / "anny_smpl.npz"
MAX_BYTES = 3 * 1024 * 1024  # ships in the wheel
ARMS_LEVEL_M = 0.05  # T-pose: wrists within this height of the shoulders
ARM_SPAN_M = 0.35  # ... and this far out from them
HEIGHT_RANGE_M = (1.5, 2.0)  # an adult at betas = 0
SMPL_PARENTS = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21]
SMPL_JOINT_NAMES = [
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2",
    "left_ankle", "right_ankle", "spine3", "left_foot", "right_foot", "neck", "left_collar",
    "right_collar", "head", "left_shoulder", "right_shoulder", "left_elbow", "right_elbow",
    "left_wrist", "right_wrist", "left_hand", "right_hand",
]
ERROR_KEYS = ["bake_vertex_err_mean_mm", "bake_vertex_err_max_mm", "bake_joint_err_mean_mm",
              "bake_joint_err_max_mm"]


@pytest.fixture(scope="module")
def asset() -> dict[str, np.ndarray]:
    with np.load(ASSET, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def _joint(asset, name: str) -> np.ndarray:
    rest_joints = asset["J_regressor"] @ asset["v_template"]  # (24, V) @ (V, 3)
    return rest_joints[SMPL_JOINT_NAMES.index(name)]


def test_file_is_small_and_pickle_free():
    assert ASSET.stat().st_size <= MAX_BYTES
    with np.load(ASSET, allow_pickle=False) as data:
        assert all(data[k].dtype != object for k in data.files)


def test_keys_shapes_dtypes(asset):
    v = asset["v_template"].shape[0]
    expected = {
        "v_template": ((v, 3), np.float32), "shapedirs": ((v, 3, 10), np.float32),
        "J_regressor": ((24, v), np.float32), "weights": ((v, 24), np.float32),
        "kintree_table": ((2, 24), np.int64), "parents": ((24,), np.int64),
    }
    for key, (shape, dtype) in expected.items():
        assert asset[key].shape == shape, key
        assert asset[key].dtype == dtype, key
    assert asset["f"].dtype == np.int64 and asset["f"].shape[1] == 3
    assert 6000 <= v <= 8000
    assert "posedirs" not in asset


def test_metadata(asset):
    assert str(asset["name"]) == "edgemesh-anny-smpl-v1"
    assert str(asset["licence"]) == "Apache-2.0 (code) / CC0-1.0 (MakeHuman/MPFB2 assets)"
    assert "anny" in str(asset["source"])
    assert list(asset["joint_names"]) == SMPL_JOINT_NAMES
    for key in ERROR_KEYS:
        assert asset[key].dtype.kind == "f" and np.isfinite(asset[key]) and asset[key] > 0


def test_kinematic_tree(asset):
    assert asset["parents"].tolist() == SMPL_PARENTS
    assert asset["kintree_table"][0].tolist() == [2**32 - 1] + SMPL_PARENTS[1:]
    assert asset["kintree_table"][1].tolist() == list(range(24))


def test_regressor_and_weights_rows_sum_to_one(asset):
    np.testing.assert_allclose(asset["J_regressor"].sum(axis=1), 1.0, atol=1e-4)
    np.testing.assert_allclose(asset["weights"].sum(axis=1), 1.0, atol=1e-4)
    assert asset["weights"].min() >= 0.0


def test_faces_index_a_closed_outward_mesh(asset):
    f, v = asset["f"], asset["v_template"].astype(np.float64)
    assert f.min() == 0 and f.max() == len(v) - 1
    assert np.all((f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2]))
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert np.all(counts == 2)  # every edge shared by two faces: closed
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    signed_volume = np.einsum("fi,fi->f", a, np.cross(b, c)).sum() / 6.0
    assert 0.04 < signed_volume < 0.12  # m^3, positive: normals point out


def test_t_pose_arms_horizontal(asset):
    for side in ("left", "right"):
        shoulder, wrist = _joint(asset, f"{side}_shoulder"), _joint(asset, f"{side}_wrist")
        assert abs(wrist[1] - shoulder[1]) < ARMS_LEVEL_M
        assert abs(wrist[0] - shoulder[0]) > ARM_SPAN_M
        assert abs(wrist[2] - shoulder[2]) < ARMS_LEVEL_M


def test_left_is_plus_x_and_body_faces_plus_z(asset):
    for name in SMPL_JOINT_NAMES:
        x = _joint(asset, name)[0]
        if name.startswith("left_"):
            assert x > 0.02, name
            np.testing.assert_allclose(_joint(asset, "right_" + name[5:]) * [-1, 1, 1],
                                       _joint(asset, name), atol=5e-3)
        elif name.startswith("right_"):
            assert x < -0.02, name
    for side in ("left", "right"):  # toes ahead of the ankles: facing +Z
        assert _joint(asset, f"{side}_foot")[2] > _joint(asset, f"{side}_ankle")[2] + 0.05
    assert _joint(asset, "head")[1] > _joint(asset, "pelvis")[1] > _joint(asset, "left_knee")[1]


def test_height_at_zero_betas(asset):
    y = asset["v_template"][:, 1]
    assert HEIGHT_RANGE_M[0] <= y.max() - y.min() <= HEIGHT_RANGE_M[1]


def test_shapedirs_are_scaled_principal_directions(asset):
    d = asset["shapedirs"].astype(np.float64).reshape(-1, 10)
    gram = d.T @ d
    norms = np.sqrt(np.diag(gram))
    assert np.all(np.diff(norms) < 0)  # decreasing standard deviations
    off = gram / np.outer(norms, norms) - np.eye(10)
    assert np.abs(off).max() < 1e-3  # orthogonal
    tall = asset["v_template"] + 3 * asset["shapedirs"][:, :, 0]  # 3 sigma still a person
    assert 1.3 < np.ptp(tall[:, 1]) < 2.2


def test_licence_and_credit_ship_beside(asset):
    licence = (ASSETS / "LICENSE-anny.txt").read_text()
    assert "Apache License" in licence and "Version 2.0" in licence
    assert "CC0 1.0" in licence and "TERMS AND CONDITIONS" in licence
    credit = (ASSETS / "CREDIT.md").read_text()
    assert "NAVER LABS" in credit and "MPFB2" in credit and "--seed" in credit
    report = (ASSETS / "BAKE_REPORT.md").read_text()
    assert f"{float(asset['bake_vertex_err_mean_mm']):.2f}" in report
