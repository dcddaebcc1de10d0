"""The committed body model against Anny itself (slow: builds Anny, about 1 min the first
time with an empty cache, then seconds). Run with `pytest -m slow tests/test_bake_anny.py`."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("anny")

from edgemesh_export.body import anny_rig, bake_anny  # noqa: E402
from edgemesh_export.body.bake_check import CheckConfig, measure_bake_error  # noqa: E402

pytestmark = pytest.mark.slow

ASSET = Path(__file__).resolve().parents[1] / "edgemesh" / "body" / "assets" / "anny_smpl.npz"
REL_MARGIN = 0.02  # the check is deterministic: only BLAS round-off may move the figures
ABS_MARGIN_MM = 0.05
FIGURES = ["vertex_err_mean_mm", "vertex_err_max_mm", "joint_err_mean_mm", "joint_err_max_mm"]


@pytest.fixture(scope="module")
def model():
    return anny_rig.build_anny(os.environ.get("ANNY_CACHE_DIR", bake_anny.DEFAULT_CACHE_DIR))


@pytest.fixture(scope="module")
def asset() -> dict[str, np.ndarray]:
    with np.load(ASSET, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def test_committed_asset_within_reported_error(model, asset):
    err = measure_bake_error(asset, model, CheckConfig())
    for name in FIGURES:
        reported = float(asset[f"bake_{name}"])
        assert getattr(err, name) <= reported * (1 + REL_MARGIN) + ABS_MARGIN_MM, name
    assert err.vertex_err_mean_mm < 2.0 and err.joint_err_mean_mm < 2.0


def test_other_phenotypes_and_poses_stay_close(model, asset):
    err = measure_bake_error(asset, model, CheckConfig(n_phenotypes=6, n_poses=3, seed=7))
    assert err.vertex_err_mean_mm < 2.0 * float(asset["bake_vertex_err_mean_mm"])
    assert err.joint_err_mean_mm < 2.0 * float(asset["bake_joint_err_mean_mm"])


def test_merged_weights_and_rig_map(model):
    rmap = anny_rig.rig_map(model)
    weights = anny_rig.merged_weights(model, rmap)
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-9)
    labels = list(model.bone_labels)
    assert labels[rmap.joint_bone[anny_rig.SMPL_JOINT_NAMES.index("left_wrist")]] == "LeftHand"
    _, bone_poses = anny_rig.tpose(model, anny_rig.sample_adult_phenotypes(model, 2, 0, 18, 80))
    left_arm = bone_poses[:, labels.index("LeftArm"), :3, 3] @ anny_rig.SMPL_FROM_ANNY.T
    assert np.all(left_arm[:, 0] > 0.1)  # Anny's Left* is SMPL's left, +x


def test_small_bake_end_to_end(model, tmp_path):
    out = tmp_path / "small.npz"
    err = bake_anny.bake(out, n_phenotypes=150, target_vertices=3000, seed=3,
                         cache_dir=os.environ.get("ANNY_CACHE_DIR", bake_anny.DEFAULT_CACHE_DIR))
    with np.load(out, allow_pickle=False) as data:
        assert abs(data["v_template"].shape[0] - 3000) <= 30
        assert float(data["bake_vertex_err_mean_mm"]) == pytest.approx(err.vertex_err_mean_mm)
    assert err.vertex_err_mean_mm < 3.0 and err.joint_err_mean_mm < 3.0
    for name in ("LICENSE-anny.txt", "CREDIT.md", "BAKE_REPORT.md"):
        assert (tmp_path / name).stat().st_size > 0
