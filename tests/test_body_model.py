"""BodyModel validation, identity, the npz loader and the bundled asset."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import edgemesh.body.model as model_module
from edgemesh.body.lbs import lbs
from edgemesh.body.model import SMPL_JOINT_NAMES, BodyModel, bundled_model_path, load_body_model
from edgemesh.body.synthetic import synthetic_body_model
from edgemesh.errors import BodyModelError


@pytest.fixture(scope="module")
def model() -> BodyModel:
    return synthetic_body_model(num_vertices=800, seed=1, with_posedirs=True)


def _smpl_npz(model: BodyModel, path: Path, **extra: np.ndarray) -> Path:
    kintree = np.stack([model.parents, np.arange(24)]).astype(np.uint32)
    kintree[0, 0] = 2**32 - 1  # as the SMPL files store the root
    np.savez_compressed(
        path, v_template=model.v_template, shapedirs=model.shapedirs,
        posedirs=model.posedirs.reshape(-1, 3, 207), J_regressor=model.J_regressor, weights=model.weights,
        kintree_table=kintree, f=model.faces.astype(np.int32), **extra,
    )
    return path


def test_arrays_are_converted_frozen_and_identified(model: BodyModel) -> None:
    assert model.v_template.dtype == np.float32 and model.faces.dtype == np.int64 and model.parents.dtype == np.int64
    assert (model.num_vertices, model.num_betas, model.num_joints) == (800, 10, 24)
    with pytest.raises(ValueError):
        model.v_template[0, 0] = 1.0  # read-only
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.name = "other"  # type: ignore[misc]
    assert len(model.identity) == 16
    again = synthetic_body_model(num_vertices=800, seed=1, with_posedirs=True)
    assert again.identity == model.identity
    shifted = dataclasses.replace(model, v_template=model.v_template + 1e-3)
    assert shifted.identity != model.identity
    assert dataclasses.replace(model, name="renamed").identity == model.identity  # names are not maths


def test_npz_round_trip_with_metadata(model: BodyModel, tmp_path: Path) -> None:
    path = _smpl_npz(
        model, tmp_path / "body.npz", name=np.array("test body"), source=np.array("unit test"),
        licence=np.array("CC0-1.0"), joint_names=np.array(SMPL_JOINT_NAMES),
        bake_vertex_mean_mm=np.array(1.5), bake_joint_mean_mm=np.array(1.25),
    )
    loaded = load_body_model(path)
    assert loaded.identity == model.identity
    np.testing.assert_array_equal(loaded.posedirs, model.posedirs)
    assert (loaded.name, loaded.source, loaded.licence) == ("test body", "unit test", "CC0-1.0")
    assert loaded.joint_names == SMPL_JOINT_NAMES
    assert loaded.bake_metrics_mm == {"bake_vertex_mean_mm": 1.5, "bake_joint_mean_mm": 1.25}
    betas = np.random.default_rng(0).standard_normal((2, 10))
    pose = np.random.default_rng(1).uniform(-1, 1, (2, 72))
    np.testing.assert_array_equal(lbs(loaded, betas, pose, return_vertices=True).vertices,
                                  lbs(model, betas, pose, return_vertices=True).vertices)


def test_npz_with_parents_key_and_no_posedirs(model: BodyModel, tmp_path: Path) -> None:
    path = tmp_path / "plain.npz"
    np.savez(path, v_template=model.v_template, shapedirs=model.shapedirs, J_regressor=model.J_regressor,
             weights=model.weights, parents=model.parents, f=model.faces)
    loaded = load_body_model(path)
    assert loaded.posedirs is None and not loaded.posedirs_active and loaded.name == "plain"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda m: {"v_template": m.v_template[:, :2]}, r"v_template: expected \(V, 3\), got \(800, 2\)"),
        (lambda m: {"shapedirs": m.shapedirs[:-1]}, r"shapedirs: expected \(800, 3, L >= 1\), got \(799, 3, 10\)"),
        (lambda m: {"J_regressor": m.J_regressor[:23]}, r"J_regressor: expected \(24, 800\), got \(23, 800\)"),
        (lambda m: {"weights": m.weights[:, :23]}, r"weights: expected \(800, 24\), got \(800, 23\)"),
        (lambda m: {"weights": m.weights * 2}, r"weights: expected rows summing to 1 \(\+-0\.001\), got 2 at vertex 0"),
        (lambda m: {"posedirs": np.zeros((800, 207))}, r"posedirs: expected \(2400, 207\) or \(800, 3, 207\), got \(800, 207\)"),
        (lambda m: {"parents": np.r_[m.parents[:3], 5, m.parents[4:]]},
         r"parents: expected 0 <= parents\[3\] < 3 \(a tree listed parents first, no cycles\), got parents\[3\] = 5"),
        (lambda m: {"parents": np.r_[0, m.parents[1:]]}, r"parents: expected parents\[0\] = -1 \(the root\), got 0"),
        (lambda m: {"parents": m.parents[:20]}, r"parents: expected \(24,\), got \(20,\)"),
        (lambda m: {"faces": np.r_[m.faces, [[0, 1, 800]]]}, r"faces: expected indices in \[0, 800\), got 800 at \(\d+, 2\)"),
        (lambda m: {"faces": m.faces.astype(np.float32)}, r"faces: expected integer vertex indices, got dtype float32"),
        (lambda m: {"joint_names": SMPL_JOINT_NAMES[:5]}, r"joint_names: expected 24 names, got 5"),
        (lambda m: {"v_template": np.full((800, 3), "a")}, r"v_template: expected a float array \(V, 3\), got dtype <U1"),
    ],
)
def test_validation_errors_name_expected_and_got(model: BodyModel, change, message: str) -> None:
    with pytest.raises(BodyModelError, match=message):
        dataclasses.replace(model, **change(model))


def test_nan_is_refused_with_location(model: BodyModel) -> None:
    shapedirs = model.shapedirs.copy()
    shapedirs[12, 1, 4] = np.nan
    with pytest.raises(BodyModelError, match=r"shapedirs: expected finite values, got 1 NaN/inf entries \(first at \(12, 1, 4\)\)"):
        dataclasses.replace(model, shapedirs=shapedirs)


def test_loader_errors(model: BodyModel, tmp_path: Path) -> None:
    with pytest.raises(BodyModelError, match="expected an existing .npz or .pkl file, got .*missing.npz"):
        load_body_model(tmp_path / "missing.npz")
    (tmp_path / "body.obj").write_text("v 0 0 0\n")
    with pytest.raises(BodyModelError, match=r"expected suffix .npz or .pkl, got '.obj'"):
        load_body_model(tmp_path / "body.obj")
    np.savez(tmp_path / "partial.npz", v_template=model.v_template, f=model.faces)
    with pytest.raises(BodyModelError, match=r"missing \['shapedirs', 'J_regressor', 'weights', 'parents or kintree_table'\]"):
        load_body_model(tmp_path / "partial.npz")
    np.savez(tmp_path / "objects.npz", v_template=np.array([None, 1], dtype=object))
    with pytest.raises(BodyModelError, match="expected plain numeric/string arrays"):
        load_body_model(tmp_path / "objects.npz")


@pytest.mark.skipif(not bundled_model_path().is_file(),
                    reason=f"bundled asset not baked yet: {bundled_model_path()} is absent")
def test_bundled_asset_loads_without_argument() -> None:
    body = load_body_model()
    assert body.num_vertices > 1000 and body.num_faces > 1000 and body.num_betas >= 10
    assert body.name and body.source and body.licence
    assert body.joint_names == SMPL_JOINT_NAMES
    out = lbs(body, np.zeros((1, 10)), np.zeros((1, 72)), return_vertices=True)
    height_m = np.ptp(out.vertices[0, :, 1])
    assert 1.3 < height_m < 2.1, f"T-pose height {height_m:.2f} m: expected an adult in metres, Y up"
    assert np.ptp(out.vertices[0, :, 0]) > np.ptp(out.vertices[0, :, 2]), "T-pose arms should span X"


def test_missing_bundled_asset_says_where(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(model_module, "BUNDLED_ASSET", "not_baked.npz")  # as if the bake never ran
    with pytest.raises(BodyModelError, match="bundled body model missing: expected .*assets/not_baked.npz .*bake_anny"):
        load_body_model()


def test_runtime_body_code_imports_without_torch_or_scipy() -> None:
    code = ("import sys, edgemesh.body, edgemesh.body.render, edgemesh.body.smpl_pickle, edgemesh.cli.body; "
            "bad = [m for m in ('torch', 'scipy', 'trimesh', 'edgemesh_export') if m in sys.modules]; "
            "assert not bad, bad")
    subprocess.run([sys.executable, "-c", code], check=True)
