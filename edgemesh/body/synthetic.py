"""A procedural SMPL-layout body model for tests and benchmarks when no baked asset exists.

Tubes along the 23 bones and a small octahedron at each joint, skinned rigidly to the bone's
parent joint with a blend near the child; the J_regressor averages each joint's octahedron,
so the regressed rest joints are exactly ``SYNTHETIC_REST_JOINTS``.
"""

from __future__ import annotations

import numpy as np

from edgemesh.body.model import NUM_JOINTS, NUM_POSE_BASIS, SMPL_PARENTS, BodyModel

# Approximate SMPL neutral T-pose joints (metres, Y up, facing +Z, left = +X).
SYNTHETIC_REST_JOINTS = np.array(
    [
        [0.0, 0.0, 0.0], [0.06, -0.09, 0.0], [-0.06, -0.09, 0.0], [0.0, 0.11, -0.01],
        [0.1, -0.47, 0.0], [-0.1, -0.47, 0.0], [0.0, 0.25, 0.0], [0.09, -0.87, -0.04],
        [-0.09, -0.87, -0.04], [0.0, 0.3, 0.02], [0.12, -0.93, 0.08], [-0.12, -0.93, 0.08],
        [0.0, 0.52, -0.01], [0.08, 0.42, 0.0], [-0.08, 0.42, 0.0], [0.0, 0.6, 0.05],
        [0.17, 0.45, -0.01], [-0.17, 0.45, -0.01], [0.43, 0.43, -0.03], [-0.43, 0.43, -0.03],
        [0.68, 0.44, -0.03], [-0.68, 0.44, -0.03], [0.76, 0.43, -0.04], [-0.76, 0.43, -0.04],
    ],
    dtype=np.float64,
)
_OCTAHEDRON = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
_OCTAHEDRON_FACES = np.array(
    [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]]
)
JOINT_RADIUS_M = 0.03
TUBE_RADIUS_M = 0.045
BLEND_START = 0.7  # fraction along a bone where its weight starts moving to the child joint


def _tube(start: np.ndarray, end: np.ndarray, rings: int, sides: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Open cylinder from start to end: vertices (rings*sides, 3), faces, fraction along the bone."""
    axis = end - start
    length = max(np.linalg.norm(axis), 1e-6)
    direction = axis / length
    helper = np.array([0.0, 0.0, 1.0]) if abs(direction[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(direction, helper)
    u /= np.linalg.norm(u)
    w = np.cross(direction, u)
    t = np.linspace(0.0, 1.0, rings)
    phi = np.linspace(0.0, 2 * np.pi, sides, endpoint=False)
    circle = np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * w  # (sides, 3)
    verts = start + t[:, None, None] * axis + TUBE_RADIUS_M * circle[None]
    r, s = np.meshgrid(np.arange(rings - 1), np.arange(sides), indexing="ij")
    a, b = r * sides + s, r * sides + (s + 1) % sides
    c, d = a + sides, b + sides
    faces = np.concatenate([np.stack([a, b, c], -1), np.stack([b, d, c], -1)]).reshape(-1, 3)
    return verts.reshape(-1, 3), faces, np.repeat(t, sides)


def synthetic_body_model(
    num_vertices: int = 2000,
    num_betas: int = 10,
    seed: int = 0,
    with_posedirs: bool = False,
) -> BodyModel:
    """Procedural model with max(num_vertices, 696) vertices: rings per tube as many as fit,
    the remainder padded with copies of a pelvis vertex."""
    rng = np.random.default_rng(seed)
    parents = np.array(SMPL_PARENTS, dtype=np.int64)
    sides = 12
    joint_verts = NUM_JOINTS * len(_OCTAHEDRON)
    rings = max(2, (num_vertices - joint_verts) // ((NUM_JOINTS - 1) * sides))
    verts, faces, weights, regressor_rows = [], [], [], []
    offset = 0
    for j in range(NUM_JOINTS):
        verts.append(SYNTHETIC_REST_JOINTS[j] + JOINT_RADIUS_M * _OCTAHEDRON)
        faces.append(_OCTAHEDRON_FACES + offset)
        w = np.zeros((len(_OCTAHEDRON), NUM_JOINTS))
        w[:, j] = 1.0
        weights.append(w)
        regressor_rows.append((j, np.arange(offset, offset + len(_OCTAHEDRON))))
        offset += len(_OCTAHEDRON)
    for child in range(1, NUM_JOINTS):
        parent = parents[child]
        v, f, t = _tube(SYNTHETIC_REST_JOINTS[parent], SYNTHETIC_REST_JOINTS[child], rings, sides)
        blend = 0.5 * np.clip((t - BLEND_START) / (1.0 - BLEND_START), 0.0, 1.0)
        w = np.zeros((len(v), NUM_JOINTS))
        w[:, parent] = 1.0 - blend
        w[:, child] = blend
        verts.append(v)
        faces.append(f + offset)
        weights.append(w)
        offset += len(v)
    v_template = np.concatenate(verts)
    pad = num_vertices - len(v_template)
    if pad > 0:  # extra points on the pelvis octahedron, outside every face and regressor row
        v_template = np.concatenate([v_template, np.repeat(v_template[:1], pad, axis=0)])
        extra = np.zeros((pad, NUM_JOINTS))
        extra[:, 0] = 1.0
        weights.append(extra)
    num_v = len(v_template)
    j_regressor = np.zeros((NUM_JOINTS, num_v))
    for j, rows in regressor_rows:
        j_regressor[j, rows] = 1.0 / len(rows)
    shapedirs = 0.01 * rng.standard_normal((num_v, 3, num_betas))
    shapedirs[:, :, 0] = 0.05 * v_template  # beta 0: overall size
    posedirs = 0.01 * rng.standard_normal((num_v * 3, NUM_POSE_BASIS)) if with_posedirs else None
    return BodyModel(
        v_template=v_template,
        shapedirs=shapedirs,
        posedirs=posedirs,
        J_regressor=j_regressor,
        weights=np.concatenate(weights),
        parents=parents,
        faces=np.concatenate(faces),
        name=f"synthetic-{num_v}",
        source="edgemesh.body.synthetic (procedural tubes and octahedra)",
        licence="Apache-2.0 (generated)",
    )
