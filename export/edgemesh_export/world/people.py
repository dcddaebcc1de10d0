"""People in the world: appearance, body-part labels, posing and placement on the ground.

A person is the open body model with sampled betas and a posture; ``place_person`` poses it
in the world frame (z up) standing, sitting or lying on the ground plane at a position and
heading, and ``to_camera`` expresses the same body in a camera frame for the ground truth.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.spatial.transform import Rotation

from edgemesh.body.lbs import (
    batch_rigid_transform,
    blend_shapes,
    lbs,
    pose_to_rot_mats,
    prepare_betas,
    shaped_joints,
    skin,
)
from edgemesh.body.model import BodyModel
from edgemesh_export.world import materials as mat
from edgemesh_export.world.materials import BodyPart, Pattern

BETA_CLIP = 2.5  # betas ~ N(0, 1) clipped: keeps shapes inside the model's trained range
GROUND_SINK_M = 0.005  # the lowest vertex sits this far into the ground (contact, no gap)
# SMPL frame (Y up, facing +Z) -> world (Z up): body up = world +z, body facing = world -x at yaw 0.
R_WORLD_FROM_SMPL = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])

# Body regions by dominant skinning joint (SMPL joint order).
_REGION_OF_JOINT = np.array(
    ["legs", "legs", "legs", "torso", "legs", "legs", "torso", "feet", "feet", "torso", "feet", "feet",
     "neck", "torso", "torso", "head", "torso", "torso", "forearms", "forearms", "hands", "hands", "hands", "hands"]
)
HAIR_ABOVE_HEAD_JOINT_M = 0.07  # head vertices this far above the head joint are hair
HAIR_BEHIND_HEAD_JOINT_M = -0.04  # ...and those behind it (z below) above the ears


@dataclass(frozen=True)
class Appearance:
    """How one person looks and how warm they are (fixed over a sequence)."""

    skin_rgb: np.ndarray
    hair_rgb: np.ndarray
    top_rgb: np.ndarray
    bottom_rgb: np.ndarray
    shoes_rgb: np.ndarray
    top_pattern: Pattern
    bottom_pattern: Pattern
    pattern_frequency: float  # cycles per metre on the rest-pose body
    short_sleeves: bool
    skin_temperature_c: float
    insulation: float  # clothing temperature = ambient + insulation * (skin - ambient)


def sample_appearance(rng: np.random.Generator) -> Appearance:
    colours = mat.CLOTHING_COLOURS
    jitter = lambda c: np.clip(c * rng.uniform(0.8, 1.2, 3), 0.01, 0.9)  # noqa: E731
    return Appearance(
        skin_rgb=jitter(mat.SKIN_TONES[rng.integers(len(mat.SKIN_TONES))]),
        hair_rgb=jitter(mat.HAIR_COLOURS[rng.integers(len(mat.HAIR_COLOURS))]),
        top_rgb=jitter(colours[rng.integers(len(colours))]),
        bottom_rgb=jitter(colours[rng.integers(len(colours))]),
        shoes_rgb=jitter(colours[rng.integers(2)]),
        top_pattern=Pattern(int(rng.choice(3, p=[0.5, 0.3, 0.2]))),
        bottom_pattern=Pattern(int(rng.choice(3, p=[0.8, 0.1, 0.1]))),
        pattern_frequency=float(rng.uniform(4.0, 12.0)),
        short_sleeves=bool(rng.random() < 0.3),
        skin_temperature_c=float(rng.uniform(*mat.SKIN_TEMPERATURE_C)),
        insulation=float(rng.uniform(*mat.CLOTHING_INSULATION)),
    )


def sample_betas(rng: np.random.Generator, num_betas: int = 10) -> np.ndarray:
    return np.clip(rng.standard_normal(num_betas), -BETA_CLIP, BETA_CLIP).astype(np.float32)


@lru_cache(maxsize=4)
def _vertex_regions(model: BodyModel) -> np.ndarray:
    region = _REGION_OF_JOINT[np.argmax(model.weights, axis=1)].astype(object)
    head_joint = model.J_template[15]
    rel = model.v_template - head_joint
    hair = (region == "head") & (
        (rel[:, 1] > HAIR_ABOVE_HEAD_JOINT_M) | ((rel[:, 2] < HAIR_BEHIND_HEAD_JOINT_M) & (rel[:, 1] > 0.0))
    )
    region[hair] = "hair"
    return region.astype(str)


def face_parts(model: BodyModel, appearance: Appearance, faces: np.ndarray | None = None) -> np.ndarray:
    """Body part (F,) int8 per face (``faces`` indexed into the model's vertices, default the
    model's own) for a person's clothing (short sleeves or not)."""
    faces = model.faces if faces is None else faces
    region = _vertex_regions(model)[faces[:, 0]]
    parts = np.full(len(region), BodyPart.TOP, dtype=np.int8)
    parts[np.isin(region, ["legs"])] = BodyPart.BOTTOM
    parts[np.isin(region, ["feet"])] = BodyPart.SHOES
    parts[np.isin(region, ["head", "neck", "hands"])] = BodyPart.SKIN
    parts[region == "hair"] = BodyPart.HAIR
    if appearance.short_sleeves:
        parts[region == "forearms"] = BodyPart.SKIN
    return parts


def part_colours(appearance: Appearance) -> np.ndarray:
    """(5, 3) linear RGB indexed by BodyPart."""
    return np.stack([appearance.skin_rgb, appearance.hair_rgb, appearance.top_rgb, appearance.bottom_rgb, appearance.shoes_rgb])


def part_temperatures(appearance: Appearance, ambient_c: float) -> np.ndarray:
    """(5,) surface temperature per BodyPart in degrees C."""
    skin = appearance.skin_temperature_c
    cloth = ambient_c + appearance.insulation * (skin - ambient_c)
    hair = ambient_c + 0.7 * (skin - ambient_c)
    shoes = ambient_c + 0.2 * (skin - ambient_c)
    return np.array([skin, hair, cloth, cloth - 0.5, shoes])


@dataclass(frozen=True)
class PlacedPerson:
    """A posed body in the world frame. pose_world_aa (24, 3): row 0 = world orientation."""

    betas: np.ndarray  # (10,)
    pose_world_aa: np.ndarray  # (24, 3)
    transl_world: np.ndarray  # (3,) the lbs translation giving these vertices
    vertices: np.ndarray  # (V, 3) world, or (Vd, 3): the model vertices ``vertex_index``
    joints: np.ndarray  # (24, 3) world
    vertex_index: np.ndarray | None = None  # None: all model vertices


def world_orientation(posture_root: np.ndarray, yaw_rad: float) -> np.ndarray:
    """Root rotation (3, 3) in the world: posture root (SMPL frame), to z up, turned by yaw."""
    yaw = Rotation.from_euler("z", yaw_rad).as_matrix()
    return yaw @ R_WORLD_FROM_SMPL @ posture_root


def posed_vertices(
    model: BodyModel, betas: np.ndarray, pose_aa: np.ndarray, vertex_index: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """LBS of one body: vertices (V, 3) or only ``vertex_index`` (Vd, 3), and joints (24, 3).

    Skinning a subset (the samples' render mesh) costs a fifth of the full mesh.
    """
    if vertex_index is None:
        out = lbs(model, betas[None], pose_aa[None].astype(np.float32), None, return_vertices=True)
        return out.vertices[0], out.joints[0]
    rot_mats = pose_to_rot_mats(pose_aa[None].astype(np.float32))
    b = prepare_betas(model, betas[None])
    joints, A = batch_rigid_transform(rot_mats, shaped_joints(model, b), model.parents, model.levels)
    v_posed = model.v_template[vertex_index] + blend_shapes(b, model.shapedirs[vertex_index])
    if model.posedirs_active:
        dirs = model.posedirs.reshape(model.num_vertices, 3, -1)[vertex_index].reshape(-1, model.posedirs.shape[1])
        v_posed = v_posed + ((rot_mats[:, 1:] - np.eye(3, dtype=np.float32)).reshape(1, -1) @ dirs.T).reshape(1, -1, 3)
    return skin(model.weights[vertex_index], A, v_posed)[0], joints[0]


def place_person(
    model: BodyModel,
    betas: np.ndarray,
    body_pose_aa: np.ndarray,
    R_world_root: np.ndarray,
    position_xy: np.ndarray,
    on_ground: bool = True,
    height_m: float | None = None,
    vertex_index: np.ndarray | None = None,
) -> PlacedPerson:
    """Pose a body with its pelvis above ``position_xy``; its lowest vertex on the ground.

    body_pose_aa (24, 3) (row 0 ignored), R_world_root (3, 3). With ``height_m`` given the
    lowest vertex is put at that height instead (sequences keep a fixed height so that
    breathing-scale motion does not make the body bob). ``vertex_index`` poses only those
    model vertices (the ground contact is then found on them).
    """
    pose = np.array(body_pose_aa, dtype=np.float64).reshape(24, 3)
    pose[0] = Rotation.from_matrix(R_world_root).as_rotvec()
    vertices, joints = posed_vertices(model, np.asarray(betas, np.float32), pose, vertex_index)
    shift = np.zeros(3, dtype=np.float32)
    shift[:2] = np.asarray(position_xy, dtype=np.float32) - joints[0, :2]
    if height_m is not None:
        shift[2] = height_m
    elif on_ground:
        shift[2] = -vertices[:, 2].min() - GROUND_SINK_M
    return PlacedPerson(
        betas=np.asarray(betas, np.float32),
        pose_world_aa=pose.astype(np.float32),
        transl_world=shift,
        vertices=vertices + shift,
        joints=joints + shift,
        vertex_index=vertex_index,
    )


def ground_height(model: BodyModel, betas: np.ndarray, body_pose_aa: np.ndarray, R_world_root: np.ndarray) -> float:
    """The lbs z translation that puts this pose's lowest vertex on the ground."""
    return float(place_person(model, betas, body_pose_aa, R_world_root, np.zeros(2)).transl_world[2])


def to_camera(model: BodyModel, person: PlacedPerson, T_cam_from_world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The same body in a camera frame: pose_cam_aa (24, 3) and transl_cam (3,).

    lbs(betas, pose_cam_aa, transl_cam) equals the world body moved by T_cam_from_world:
    the root rotates about the rest pelvis J0, so transl_cam = R (J0 + t_w) + t - J0.
    """
    R, t = T_cam_from_world[:3, :3], T_cam_from_world[:3, 3]
    J0 = shaped_joints(model, prepare_betas(model, person.betas[None]))[0, 0].astype(np.float64)
    pose_cam = person.pose_world_aa.astype(np.float64).copy()
    R_root = Rotation.from_rotvec(pose_cam[0]).as_matrix()
    pose_cam[0] = Rotation.from_matrix(R @ R_root).as_rotvec()
    transl_cam = R @ (J0 + person.transl_world) + t - J0
    return pose_cam.astype(np.float32), transl_cam.astype(np.float32)
