"""Bake the open SMPL-layout body model from Anny: `edgemesh/body/assets/anny_smpl.npz`.

Recipe (shared/REFERENCE.md, "An open SMPL-layout body model from Anny"): Anny's cmu_mb rig
re-posed to its shipped T-pose, adult phenotypes sampled from Anny's shape distribution,
axes turned to SMPL's, the mean mesh decimated to SMPL's size, every sample carried onto it
barycentrically, PCA to 10 betas ~ N(0, 1), skinning weights merged onto SMPL's 24 joints,
a fitted joint regressor, no pose blend shapes. Then the result is checked against Anny.

    python -m edgemesh_export.body.bake_anny --out edgemesh/body/assets/anny_smpl.npz
"""

from __future__ import annotations

import argparse
import os
from dataclasses import dataclass, field
from importlib.metadata import version
from pathlib import Path

import numpy as np
from tqdm import tqdm

from edgemesh_export.body import anny_rig, asset_docs, mesh_transfer
from edgemesh_export.body.bake_check import BakeError, CheckConfig, measure_bake_error
from edgemesh_export.body.shape_space import RegressorConfig, fit_joint_regressor, pca_shape_space

REPO_ROOT = Path(__file__).resolve().parents[3]
DEFAULT_CACHE_DIR = REPO_ROOT / ".anny_cache"  # git-ignored; about 800 MB after the first build
DEFAULT_OUT = REPO_ROOT / "edgemesh" / "body" / "assets" / "anny_smpl.npz"
ASSET_NAME = "edgemesh-anny-smpl-v1"
LICENCE = "Apache-2.0 (code) / CC0-1.0 (MakeHuman/MPFB2 assets)"
MAX_ASSET_BYTES = 3 * 1024 * 1024  # the asset ships in the wheel: keep it small


@dataclass(frozen=True)
class BakeConfig:
    n_phenotypes: int = 2000  # shape samples for PCA and regressor: more is steadier, slower
    target_vertices: int = 6890  # SMPL's vertex count; fewer loses detail, more costs runtime
    seed: int = 0  # phenotype sampling
    n_components: int = 10  # betas, as SMPL
    age_min_years: float = 18.0  # adult morphological ages only (casualties are adults)
    age_max_years: float = 80.0
    batch_size: int = 100  # phenotypes per Anny forward: bounds memory (about 130 MB each)
    regressor: RegressorConfig = field(default_factory=RegressorConfig)
    check: CheckConfig = field(default_factory=CheckConfig)


def _tposed_samples(model, rmap: anny_rig.RigMap, cfg: BakeConfig) -> tuple[np.ndarray, np.ndarray]:
    """T-posed meshes (N, V, 3) float32 and SMPL joints (N, 24, 3), SMPL's frame."""
    pheno = anny_rig.sample_adult_phenotypes(model, cfg.n_phenotypes, cfg.seed,
                                             cfg.age_min_years, cfg.age_max_years)
    c = anny_rig.SMPL_FROM_ANNY
    verts, joints = [], []
    for start in tqdm(range(0, cfg.n_phenotypes, cfg.batch_size), desc="T-pose samples",
                      unit="batch"):
        part = anny_rig.take_phenotypes(pheno, slice(start, start + cfg.batch_size))
        v, bone_poses = anny_rig.tpose(model, part)
        verts.append((v @ c.T).astype(np.float32))
        joints.append(bone_poses[:, rmap.joint_bone][..., :3, 3] @ c.T)
    return np.concatenate(verts), np.concatenate(joints)


def bake_arrays(model, cfg: BakeConfig) -> dict[str, np.ndarray]:
    """Every array of the asset but the error figures (see the module docstring)."""
    rmap = anny_rig.rig_map(model)
    faces_full = model.faces.numpy()
    verts_full, joints = _tposed_samples(model, rmap, cfg)
    mean_full = verts_full.mean(axis=0, dtype=np.float64)
    dec_v, faces = mesh_transfer.decimate(mean_full, faces_full, cfg.target_vertices)
    corr = mesh_transfer.closest_surface_points(mean_full, faces_full, dec_v)
    transfer = corr.transfer(faces_full, len(mean_full))
    verts = np.stack([transfer @ v.astype(np.float64)
                      for v in tqdm(verts_full, desc="transfer", unit="mesh")])
    del verts_full
    space = pca_shape_space(verts, cfg.n_components)
    weights = transfer @ anny_rig.merged_weights(model, rmap)
    regressor = fit_joint_regressor(verts, joints, weights, anny_rig.SMPL_PARENTS, cfg.regressor)
    parents = anny_rig.SMPL_PARENTS
    kintree = np.stack([np.where(parents < 0, 2**32 - 1, parents), np.arange(24)])
    return {
        "v_template": space.v_template.astype(np.float32),
        "shapedirs": space.shapedirs.astype(np.float32),
        "J_regressor": regressor.astype(np.float32),
        "weights": weights.astype(np.float32),
        "kintree_table": kintree.astype(np.int64),
        "parents": parents.astype(np.int64),
        "f": faces.astype(np.int64),
        "joint_names": np.array(anny_rig.SMPL_JOINT_NAMES),
        "name": np.array(ASSET_NAME),
        "licence": np.array(LICENCE),
        "source": np.array(_source(cfg)),
        "bake_anny_face": corr.face_index.astype(np.int32),
        "bake_anny_barycentric": corr.barycentric.astype(np.float32),
        "bake_explained_variance": space.explained_variance.astype(np.float32),
        "bake_decimation_distance_mm_max": np.array(corr.distance_m.max() * 1e3, np.float32),
    }


def _source(cfg: BakeConfig) -> str:
    return (f"anny {version('anny')} rig={anny_rig.ANNY_RIG} topology={anny_rig.ANNY_TOPOLOGY}, "
            f"re-posed to {anny_rig.TPOSE_FILE}; {cfg.n_phenotypes} adult phenotypes "
            f"(ages {cfg.age_min_years:g}-{cfg.age_max_years:g}, seed {cfg.seed}); "
            f"PCA {cfg.n_components}; fast-simplification {version('fast-simplification')} "
            f"to {cfg.target_vertices} vertices; no pose blend shapes")


def error_arrays(err: BakeError) -> dict[str, np.ndarray]:
    """The measured error figures as the asset's float arrays (`bake_*`)."""
    return {f"bake_{k}": np.array(v, np.float32 if isinstance(v, float) else np.int64)
            for k, v in err.figures().items()}


def bake(out_path: str | Path = DEFAULT_OUT, n_phenotypes: int = 2000,
         target_vertices: int = 6890, seed: int = 0,
         cache_dir: str | Path = DEFAULT_CACHE_DIR) -> BakeError:
    """Bakes, checks and writes the asset with LICENSE-anny.txt, CREDIT.md, BAKE_REPORT.md
    beside it. Returns the measured error."""
    cfg = BakeConfig(n_phenotypes=n_phenotypes, target_vertices=target_vertices, seed=seed)
    model = anny_rig.build_anny(cache_dir)
    arrays = bake_arrays(model, cfg)
    err = measure_bake_error(arrays, model, cfg.check)
    arrays.update(error_arrays(err))
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out_path, **arrays)
    size = out_path.stat().st_size
    if size > MAX_ASSET_BYTES:
        raise ValueError(f"{out_path}: expected at most {MAX_ASSET_BYTES} bytes, got {size}")
    shown = out_path.resolve()
    shown = shown.relative_to(REPO_ROOT) if shown.is_relative_to(REPO_ROOT) else shown
    command = (f"python -m edgemesh_export.body.bake_anny --out {shown} "
               f"--n-phenotypes {n_phenotypes} --target-vertices {target_vertices} --seed {seed}")
    asset_docs.write_docs(out_path, arrays, err, cfg, command)
    return err


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=DEFAULT_OUT, help="npz to write")
    p.add_argument("--n-phenotypes", type=int, default=2000)
    p.add_argument("--target-vertices", type=int, default=6890)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--cache-dir", type=Path,
                   default=Path(os.environ.get("ANNY_CACHE_DIR", DEFAULT_CACHE_DIR)))
    a = p.parse_args(argv)
    err = bake(a.out, a.n_phenotypes, a.target_vertices, a.seed, a.cache_dir)
    print(f"wrote {a.out}: " + ", ".join(f"{k}={v:.3g}" for k, v in err.figures().items()))


if __name__ == "__main__":
    main()
