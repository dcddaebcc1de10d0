"""Occluder meshes on the ground: crates, concrete barriers, vehicle-sized blocks, rubble.

Each builder returns (vertices (V, 3), faces (F, 3)) in the world frame, standing on z = 0
at ``center_xy`` turned by ``yaw``, and the footprint radius used to keep people clear.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from edgemesh_export.world.materials import Surface


@dataclass(frozen=True)
class OccluderMesh:
    vertices: np.ndarray  # (V, 3) world
    faces: np.ndarray  # (F, 3)
    surface: Surface
    center_xy: np.ndarray  # (2,)
    radius_m: float  # footprint radius (bounding circle in xy)


# Unit shapes built once: a trimesh constructor costs about 1 ms, a scene has dozens of parts.
_UNIT_BOX = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
_BOX_VERTICES, _BOX_FACES = np.asarray(_UNIT_BOX.vertices), np.asarray(_UNIT_BOX.faces)
_UNIT_STONE = trimesh.creation.icosphere(subdivisions=1, radius=1.0)
_STONE_VERTICES, _STONE_FACES = np.asarray(_UNIT_STONE.vertices), np.asarray(_UNIT_STONE.faces)


def _box(extents: np.ndarray, center: np.ndarray, rotation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return (_BOX_VERTICES * extents) @ rotation.T + center, _BOX_FACES


def _merge(parts: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    vertices, faces, offset = [], [], 0
    for v, f in parts:
        vertices.append(v)
        faces.append(f + offset)
        offset += len(v)
    return np.concatenate(vertices), np.concatenate(faces)


def _yaw(angle: float) -> np.ndarray:
    return Rotation.from_euler("z", angle).as_matrix()


def _finish(parts, surface: Surface, center_xy: np.ndarray) -> OccluderMesh:
    vertices, faces = _merge(parts)
    radius = float(np.linalg.norm(vertices[:, :2] - center_xy, axis=1).max())
    return OccluderMesh(vertices.astype(np.float32), faces.astype(np.int32), surface, np.asarray(center_xy), radius)


def crate(rng: np.random.Generator, center_xy: np.ndarray, yaw: float) -> OccluderMesh:
    """A box 0.4-1.2 m on a side, sometimes a stack of two."""
    size = rng.uniform(0.4, 1.2, size=3)
    parts = [_box(size, np.array([*center_xy, size[2] / 2]), _yaw(yaw))]
    if rng.random() < 0.3:
        top = size * rng.uniform(0.6, 1.0, size=3)
        parts.append(_box(top, np.array([*center_xy, size[2] + top[2] / 2]), _yaw(yaw + rng.normal(0, 0.2))))
    return _finish(parts, Surface.CRATE, center_xy)


def barrier(rng: np.random.Generator, center_xy: np.ndarray, yaw: float) -> OccluderMesh:
    """A concrete barrier or wall segment 1.5-4 m long, 0.8-2.2 m high."""
    size = np.array([rng.uniform(1.5, 4.0), rng.uniform(0.3, 0.6), rng.uniform(0.8, 2.2)])
    return _finish([_box(size, np.array([*center_xy, size[2] / 2]), _yaw(yaw))], Surface.CONCRETE, center_xy)


def vehicle(rng: np.random.Generator, center_xy: np.ndarray, yaw: float) -> OccluderMesh:
    """A car-sized block: body on a ground clearance plus a cabin."""
    length, width = rng.uniform(3.8, 5.0), rng.uniform(1.7, 2.0)
    clearance, body_h, cabin_h = 0.25, rng.uniform(0.7, 0.9), rng.uniform(0.5, 0.8)
    R = _yaw(yaw)
    body = _box(np.array([length, width, body_h]), np.array([*center_xy, clearance + body_h / 2]), R)
    cabin_offset = R @ np.array([-0.15 * length, 0.0, 0.0])
    cabin = _box(
        np.array([0.5 * length, 0.92 * width, cabin_h]),
        np.array([center_xy[0] + cabin_offset[0], center_xy[1] + cabin_offset[1], clearance + body_h + cabin_h / 2]),
        R,
    )
    wheels = []
    for sx in (-0.35, 0.35):
        for sy in (-0.5, 0.5):
            c = R @ np.array([sx * length, sy * width, 0.0])
            wheel_h = clearance + 0.15
            wheels.append(_box(np.array([0.6, 0.25, wheel_h]), np.array([center_xy[0] + c[0], center_xy[1] + c[1], wheel_h / 2]), R))
    return _finish([body, cabin, *wheels], Surface.VEHICLE, center_xy)


def rubble(rng: np.random.Generator, center_xy: np.ndarray, yaw: float) -> OccluderMesh:
    """A low heap of 6-14 broken blocks and stones within about 1.5 m."""
    parts = []
    for _ in range(int(rng.integers(6, 15))):
        offset = rng.normal(0.0, 0.5, size=2)
        if rng.random() < 0.5:
            vertices, faces = _BOX_VERTICES * rng.uniform(0.15, 0.7, size=3), _BOX_FACES
        else:
            vertices = _STONE_VERTICES * rng.uniform(0.1, 0.35) * rng.uniform(0.6, 1.2, size=3)
            faces = _STONE_FACES
        R = Rotation.random(random_state=rng).as_matrix()
        v = vertices @ R.T
        v[:, 2] -= v[:, 2].min() + rng.uniform(0.0, 0.1)  # rests on (or sinks into) the ground
        v[:, :2] += center_xy + offset
        parts.append((v, faces))
    return _finish(parts, Surface.RUBBLE, center_xy)


def building(rng: np.random.Generator, center_xy: np.ndarray, yaw: float) -> OccluderMesh:
    """Distant background clutter: a block 4-12 m wide and 3-10 m tall."""
    size = np.array([rng.uniform(4, 12), rng.uniform(4, 12), rng.uniform(3, 10)])
    return _finish([_box(size, np.array([*center_xy, size[2] / 2]), _yaw(yaw))], Surface.CONCRETE, center_xy)


BUILDERS = {"crate": crate, "barrier": barrier, "vehicle": vehicle, "rubble": rubble}
OCCLUDER_WEIGHTS = {"crate": 0.4, "barrier": 0.2, "vehicle": 0.15, "rubble": 0.25}  # how often each kind is drawn
