"""Anny's `cmu_mb` rig seen as SMPL's 24 joints: build, shape sampling, T-pose, posing.

Anny (NAVER LABS, Apache-2.0, MakeHuman/MPFB2 assets CC0) rests in an A-pose, Z up, facing
-Y. SMPL's frame is Y up, facing +Z, T-pose at zero pose. `SMPL_FROM_ANNY` is the proper
rotation (x, y, z) -> (x, z, -y) between the two; it keeps x, so anny's `Left*` bones (the
body's own left) stay at +x, which is SMPL's left when facing +Z.
All arrays returned here are numpy float64 in **Anny's frame** unless a name says `smpl`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from scipy.spatial.transform import Rotation

ANNY_RIG = "cmu_mb"
ANNY_TOPOLOGY = "anny-noeyes-notongue"
TPOSE_FILE = "data/mpfb2/poses/cmu_mb_fk/t-pose.json"

SMPL_JOINT_NAMES = (
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2",
    "left_ankle", "right_ankle", "spine3", "left_foot", "right_foot", "neck", "left_collar",
    "right_collar", "head", "left_shoulder", "right_shoulder", "left_elbow", "right_elbow",
    "left_wrist", "right_wrist", "left_hand", "right_hand",
)
SMPL_PARENTS = np.array(
    [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21],
    dtype=np.int64,
)
# SMPL joint -> cmu_mb bones; the first bone's head is the joint, the others are merged into
# it (their skinning weights add to the joint and they move rigidly with it).
SMPL_TO_CMU_BONES = {
    "pelvis": ("Hips", "LHipJoint", "RHipJoint"),
    "left_hip": ("LeftUpLeg",), "right_hip": ("RightUpLeg",),
    "spine1": ("LowerBack",),
    "left_knee": ("LeftLeg",), "right_knee": ("RightLeg",),
    "spine2": ("Spine",),
    "left_ankle": ("LeftFoot",), "right_ankle": ("RightFoot",),
    "spine3": ("Spine1",),
    "left_foot": ("LeftToeBase",), "right_foot": ("RightToeBase",),
    "neck": ("Neck", "Neck1"),
    "left_collar": ("LeftShoulder",), "right_collar": ("RightShoulder",),
    "head": ("Head",),
    "left_shoulder": ("LeftArm",), "right_shoulder": ("RightArm",),
    "left_elbow": ("LeftForeArm",), "right_elbow": ("RightForeArm",),
    "left_wrist": ("LeftHand", "LThumb", "LeftFingerBase"),
    "right_wrist": ("RightHand", "RThumb", "RightFingerBase"),
    "left_hand": ("LeftHandFinger1",), "right_hand": ("RightHandFinger1",),
}
SMPL_FROM_ANNY = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


@dataclass(frozen=True)
class RigMap:
    """Index tables between the Anny model's bones and SMPL's joints."""

    bone_to_joint: np.ndarray  # (31,) SMPL joint of each Anny bone
    joint_bone: np.ndarray  # (24,) Anny bone whose head is each SMPL joint


def build_anny(cache_dir: str | Path):
    """The Anny model the bake uses (LBS, local-ref pose parameters), cached in `cache_dir`."""
    import anny
    import anny.paths

    anny.paths.set_anny_cache_path(Path(cache_dir))
    return anny.Anny(rig=ANNY_RIG, topology=ANNY_TOPOLOGY,
                     pose_parameterization="local-ref", skinning_method="lbs")


def rig_map(model) -> RigMap:
    """Checks that the model's bones are exactly the mapped cmu_mb bones and indexes them."""
    labels = list(model.bone_labels)
    mapped = {b: j for j, name in enumerate(SMPL_JOINT_NAMES) for b in SMPL_TO_CMU_BONES[name]}
    if sorted(mapped) != sorted(labels):
        raise ValueError(f"anny bones: expected {sorted(mapped)}, got {sorted(labels)}")
    bone_to_joint = np.array([mapped[b] for b in labels], dtype=np.int64)
    joint_bone = np.array([labels.index(SMPL_TO_CMU_BONES[n][0]) for n in SMPL_JOINT_NAMES])
    parents = np.asarray(model.bone_parents)
    for j, b in enumerate(joint_bone):  # SMPL's tree must be the rig's tree, merged
        p = bone_to_joint[parents[b]] if parents[b] >= 0 else -1
        if p != SMPL_PARENTS[j]:
            name = SMPL_JOINT_NAMES[j]
            raise ValueError(f"parent of {name}: expected {SMPL_PARENTS[j]}, got {p}")
    return RigMap(bone_to_joint=bone_to_joint, joint_bone=joint_bone)


def merged_weights(model, rmap: RigMap) -> np.ndarray:
    """Anny's dense skinning weights summed onto SMPL's joints: (V, 24), rows sum to 1."""
    dense = model.dense_vertex_bone_weights.detach().cpu().numpy()
    out = np.zeros((dense.shape[0], len(SMPL_JOINT_NAMES)))
    np.add.at(out.T, rmap.bone_to_joint, dense.T)
    return out


def sample_adult_phenotypes(model, n: int, seed: int, age_min_years: float,
                            age_max_years: float) -> dict[str, torch.Tensor]:
    """`n` phenotypes from Anny's calibrated shape distribution, morphological age uniform
    in [age_min_years, age_max_years]; deterministic in `seed`, global RNG untouched."""
    from anny.shape_distribution import SimpleShapeDistribution

    dtype = model.dtype
    ages = torch.distributions.Uniform(torch.tensor(age_min_years, dtype=dtype),
                                       torch.tensor(age_max_years, dtype=dtype))
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        _, phenotypes = SimpleShapeDistribution(model, ages).sample(n)
    return phenotypes


def tpose_deltas(model) -> torch.Tensor:
    """The rig's shipped T-pose as 'local-bone' deltas (1, 31, 4, 4).

    MPFB stores Blender `rotation_euler` in mode XYZ: X first, then Y, then Z about the bone's
    rest axes, R = Rz Ry Rx, which is scipy's extrinsic "xyz". Anny's 'blender' bone frames
    are Blender's, so 'local-bone' deltas are Blender's `matrix_basis`.
    """
    import anny.paths

    pose = json.loads((anny.paths.get_anny_root_dir() / TPOSE_FILE).read_text())
    labels = list(model.bone_labels)
    deltas = torch.eye(4, dtype=model.dtype).repeat(1, len(labels), 1, 1)
    for bone, euler in pose["bone_rotations"].items():
        if bone not in labels:
            raise ValueError(f"T-pose bone {bone!r}: expected one of {labels}")
        rot = Rotation.from_euler("xyz", euler).as_matrix()
        deltas[0, labels.index(bone), :3, :3] = torch.as_tensor(rot, dtype=model.dtype)
    if pose["bone_translations"]:
        raise ValueError(f"T-pose: expected no bone translations, got {pose['bone_translations']}")
    return deltas


def take_phenotypes(phenotypes: dict[str, torch.Tensor], sl: slice) -> dict[str, torch.Tensor]:
    """The phenotypes `sl` selects (each value a (B,) tensor)."""
    return {k: v[sl] for k, v in phenotypes.items()}


@torch.no_grad()
def tpose(model, phenotypes: dict[str, torch.Tensor]) -> tuple[np.ndarray, np.ndarray]:
    """T-posed meshes (B, V, 3) and bone poses (B, 31, 4, 4); the pelvis head is at 0."""
    n = len(next(iter(phenotypes.values())))
    deltas = tpose_deltas(model).expand(n, -1, -1, -1)
    out = model(pose_parameters=deltas, phenotype_kwargs=phenotypes,
                pose_parameterization="local-bone")
    return out["vertices"].numpy(), out["bone_poses"].numpy()


def smpl_chain(rot: np.ndarray, joints: np.ndarray, parents: np.ndarray) -> np.ndarray:
    """SMPL's kinematic chain: per-joint rigid motions (B, J, 4, 4) from the rest (joints
    (B, J, 3)) to the pose given by local rotations rot (B, J, 3, 3) about each joint."""
    b, j = joints.shape[:2]
    local = np.zeros((b, j, 4, 4))
    local[..., :3, :3] = rot
    local[..., 3, 3] = 1.0
    rel = joints.copy()
    rel[:, 1:] -= joints[:, parents[1:]]
    local[..., :3, 3] = rel
    world = [local[:, 0]]
    for k in range(1, j):
        world.append(world[parents[k]] @ local[:, k])
    world = np.stack(world, axis=1)
    rest_inv = np.eye(4) * np.ones((b, j, 1, 1))
    rest_inv[..., :3, 3] = -joints
    return world @ rest_inv


@torch.no_grad()
def pose_anny(model, rmap: RigMap, phenotypes: dict[str, torch.Tensor],
              rot_smpl: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Anny posed from its T-pose by SMPL local rotations rot_smpl (B, 24, 3, 3), given in
    SMPL's frame; merged bones keep their T-pose offset to their joint.
    Returns vertices (B, V, 3) and joints (B, 24, 3), both in SMPL's frame."""
    c = SMPL_FROM_ANNY
    _, bone_poses_t = tpose(model, phenotypes)
    joints_t = bone_poses_t[:, rmap.joint_bone][..., :3, 3]
    rot_anny = np.einsum("ji,bkjl,lm->bkim", c, rot_smpl, c)  # c^T R c, k: joint
    motion = smpl_chain(rot_anny, joints_t, SMPL_PARENTS)
    world = motion[:, rmap.bone_to_joint] @ bone_poses_t
    out = model(pose_parameters=torch.as_tensor(world), phenotype_kwargs=phenotypes,
                pose_parameterization="world")
    joints = world[:, rmap.joint_bone][..., :3, 3]
    return out["vertices"].numpy() @ c.T, joints @ c.T
