"""How far the baked SMPL-layout model is from Anny itself, posed alike.

Held-out phenotypes are T-posed by Anny, mapped onto the baked vertices through the bake's
barycentric correspondence and projected onto the baked shape space (betas). Both models
are then posed with the same random SMPL rotations (Anny's merged bones follow their joint)
and compared vertex by vertex and joint by joint. The LBS here is a small, independent
numpy version of SMPL's (no pose blend shapes), kept apart from the runtime's on purpose so
that each checks the other.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Mapping

import numpy as np
import scipy.sparse
from scipy.spatial.transform import Rotation
from tqdm import tqdm

from edgemesh_export.body import anny_rig
from edgemesh_export.body.shape_space import betas_of


@dataclass(frozen=True)
class CheckConfig:
    n_phenotypes: int = 16  # held-out phenotypes: more is a tighter estimate, slower
    n_poses: int = 8  # random poses per phenotype (besides the zero pose)
    pose_std_rad: float = 0.3  # std of each axis-angle component, all 24 joints
    seed: int = 1  # phenotypes and poses; differs from the bake's seed (held out)
    age_min_years: float = 18.0  # same adult range as the bake
    age_max_years: float = 80.0


@dataclass(frozen=True)
class BakeError:
    vertex_err_mean_mm: float
    vertex_err_max_mm: float
    vertex_err_p99_mm: float  # 99th percentile over all compared vertices
    joint_err_mean_mm: float
    joint_err_max_mm: float
    rest_vertex_err_mean_mm: float  # zero pose only: shape-space (PCA) error
    rest_joint_err_mean_mm: float  # zero pose only: regressor and PCA error
    n_meshes: int  # posed meshes compared
    worst_vertex_joint: str  # joint with the largest skinning weight at the worst vertex

    def figures(self) -> dict[str, float | int]:
        """The numeric fields."""
        return {k: v for k, v in asdict(self).items() if not isinstance(v, str)}


def smpl_lbs(asset: Mapping[str, np.ndarray], betas: np.ndarray,
             rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """SMPL LBS without pose blend shapes: betas (B, K), local rotations rot (B, 24, 3, 3).
    Returns vertices (B, V, 3) and joints (B, 24, 3)."""
    v_shaped = asset["v_template"] + np.einsum("vck,bk->bvc", asset["shapedirs"], betas)
    joints = np.einsum("jv,bvc->bjc", asset["J_regressor"], v_shaped)  # j: joint, v: vertex
    motion = anny_rig.smpl_chain(rot, joints, np.asarray(asset["parents"]))
    blend = np.einsum("vj,bjrc->bvrc", asset["weights"], motion)  # r, c: 4x4 row, column
    verts = np.einsum("bvrc,bvc->bvr", blend[..., :3, :3], v_shaped) + blend[..., :3, 3]
    posed_joints = np.einsum("bjrc,bjc->bjr", motion[..., :3, :3], joints) + motion[..., :3, 3]
    return verts, posed_joints


def random_rotations(n: int, std_rad: float, rng: np.random.Generator) -> np.ndarray:
    """(n, 24, 3, 3) rotations from axis-angles with N(0, std_rad^2) components."""
    aa = rng.normal(0.0, std_rad, size=(n * 24, 3))
    return Rotation.from_rotvec(aa).as_matrix().reshape(n, 24, 3, 3)


def anny_transfer(asset: Mapping[str, np.ndarray], model) -> scipy.sparse.csr_matrix:
    """(V', V_anny) barycentric map from Anny's vertices onto the baked ones."""
    faces = model.faces.numpy()
    face = np.asarray(asset["bake_anny_face"], np.int64)
    bary = np.asarray(asset["bake_anny_barycentric"], np.float64)
    rows = np.repeat(np.arange(len(face)), 3)
    shape = (len(face), model.template_vertices.shape[0])
    return scipy.sparse.csr_matrix((bary.ravel(), (rows, faces[face].ravel())), shape=shape)


def _to_baked(transfer: scipy.sparse.csr_matrix, verts: np.ndarray) -> np.ndarray:
    return np.stack([transfer @ v for v in verts])


def measure_bake_error(asset: Mapping[str, np.ndarray], model,
                       cfg: CheckConfig = CheckConfig()) -> BakeError:
    """Baked model against Anny (see the module docstring); errors in millimetres."""
    rmap = anny_rig.rig_map(model)
    transfer = anny_transfer(asset, model)
    pheno = anny_rig.sample_adult_phenotypes(model, cfg.n_phenotypes, cfg.seed,
                                             cfg.age_min_years, cfg.age_max_years)
    rng = np.random.default_rng(cfg.seed)
    v_err, j_err, rest_v, rest_j = [], [], [], []
    for i in tqdm(range(cfg.n_phenotypes), desc="bake check", unit="phenotype"):
        one = anny_rig.take_phenotypes(pheno, slice(i, i + 1))
        rest_anny, _ = anny_rig.tpose(model, one)
        rest = _to_baked(transfer, rest_anny @ anny_rig.SMPL_FROM_ANNY.T)
        betas = betas_of(asset["v_template"], asset["shapedirs"], rest)
        rots = np.concatenate([np.eye(3) * np.ones((1, 24, 1, 1)),
                               random_rotations(cfg.n_poses, cfg.pose_std_rad, rng)])
        batch = {k: v.expand(len(rots)) for k, v in one.items()}
        verts_anny, joints_anny = anny_rig.pose_anny(model, rmap, batch, rots)
        verts_bake, joints_bake = smpl_lbs(asset, np.repeat(betas, len(rots), 0), rots)
        dv = np.linalg.norm(verts_bake - _to_baked(transfer, verts_anny), axis=-1) * 1e3
        dj = np.linalg.norm(joints_bake - joints_anny, axis=-1) * 1e3
        rest_v.append(dv[0]), rest_j.append(dj[0]), v_err.append(dv[1:]), j_err.append(dj[1:])
    v_err, j_err = np.concatenate(v_err), np.concatenate(j_err)
    worst = int(np.unravel_index(np.argmax(v_err), v_err.shape)[1])
    return BakeError(
        vertex_err_mean_mm=float(v_err.mean()), vertex_err_max_mm=float(v_err.max()),
        vertex_err_p99_mm=float(np.percentile(v_err, 99)),
        joint_err_mean_mm=float(j_err.mean()), joint_err_max_mm=float(j_err.max()),
        rest_vertex_err_mean_mm=float(np.mean(rest_v)),
        rest_joint_err_mean_mm=float(np.mean(rest_j)),
        n_meshes=int(len(v_err)),
        worst_vertex_joint=str(asset["joint_names"][np.argmax(asset["weights"][worst])]),
    )
