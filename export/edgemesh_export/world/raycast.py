"""The ray engine of the world: Intel Embree through ``embreex``.

Why Embree: one engine casts camera rays (RGB, IR, crops) and LiDAR beams alike, so every
sensor sees exactly the same geometry; it gives exact hit distances, triangle ids and
barycentrics, which serve as a z-buffer and as ground truth (which person, which body part);
it needs no GL context, so it runs headless on CI; and it is fast (measured here: about
10 M rays/s on one core for camera rays against six 20k-face meshes). We call ``embreex``
directly rather than trimesh's ``RayMeshIntersector`` because one Embree scene holds many
meshes and reports which one each ray hit (``geomID``), which trimesh's single-mesh wrapper
hides. Building costs about 1 microsecond per triangle, so a scene is built once per frame.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from embreex import mesh_construction, rtcore, rtcore_scene

# Continuation rays start this far past a hit so they do not hit the same surface again.
CONTINUATION_EPS_M = 1e-4

_DEVICE: rtcore.EmbreeDevice | None = None


def _device() -> rtcore.EmbreeDevice:
    global _DEVICE
    if _DEVICE is None:  # one Embree device per process: creating one costs milliseconds
        _DEVICE = rtcore.EmbreeDevice()
    return _DEVICE


@dataclass(frozen=True)
class Hits:
    """First hits of N rays. Misses: distance inf, object_id -1, face_id -1, normal 0.

    distance_m (N,) f32 along the unit direction, object_id (N,) i32, face_id (N,) i32 (in the
    hit object's own face list), normal (N, 3) f32 unit geometric normal turned to face the
    ray, bary_uv (N, 2) f32 Embree barycentrics (point = (1-u-v) a + u b + v c).
    """

    distance_m: np.ndarray
    object_id: np.ndarray
    face_id: np.ndarray
    normal: np.ndarray
    bary_uv: np.ndarray

    @property
    def hit(self) -> np.ndarray:
        return self.object_id >= 0

    def points(self, origins: np.ndarray, directions: np.ndarray) -> np.ndarray:
        """(N, 3) hit points (inf for misses)."""
        return origins + directions * self.distance_m[:, None]


class RayScene:
    """Triangle meshes, each tagged with an object id, in one Embree scene.

    meshes: sequence of (vertices (V, 3), faces (F, 3)) in one frame (world or camera);
    object_ids: one int >= 0 per mesh (several meshes may share an id).
    """

    def __init__(self, meshes: Sequence[tuple[np.ndarray, np.ndarray]], object_ids: Sequence[int]) -> None:
        if len(meshes) != len(object_ids):
            raise ValueError(f"object_ids: expected one per mesh ({len(meshes)}), got {len(object_ids)}")
        if any(int(i) < 0 for i in object_ids):
            raise ValueError(f"object_ids: expected ids >= 0, got {list(object_ids)}")
        self._scene = rtcore_scene.EmbreeScene(_device())
        for vertices, faces in meshes:
            vertices = np.ascontiguousarray(vertices, dtype=np.float32)
            faces = np.ascontiguousarray(faces, dtype=np.int32)
            if vertices.ndim != 2 or vertices.shape[1] != 3 or faces.ndim != 2 or faces.shape[1] != 3:
                raise ValueError(f"mesh: expected vertices (V, 3) and faces (F, 3), got {vertices.shape}, {faces.shape}")
            mesh_construction.TriangleMesh(self._scene, vertices, faces)
        # geomID -> object id; one extra slot maps Embree's miss (-1) to -1
        self._object_of_geom = np.append(np.asarray(object_ids, dtype=np.int32), -1)
        self.num_meshes = len(meshes)

    def cast(self, origins: np.ndarray, directions: np.ndarray) -> Hits:
        """First hits of rays. origins (N, 3) or (3,), directions (N, 3) unit vectors."""
        directions = np.ascontiguousarray(directions, dtype=np.float32).reshape(-1, 3)
        origins = np.ascontiguousarray(np.broadcast_to(np.asarray(origins, np.float32), directions.shape))
        n = len(directions)
        if n == 0 or self.num_meshes == 0:
            return _misses(n)
        result = self._scene.run(origins, directions, output=1)
        geom = result["geomID"]
        hit = geom >= 0
        distance = np.where(hit, result["tfar"], np.float32(np.inf)).astype(np.float32)
        normal = result["Ng"].astype(np.float32)
        length = np.linalg.norm(normal, axis=1, keepdims=True)
        normal = np.where(length > 0, normal / np.maximum(length, 1e-30), 0.0)
        facing = np.einsum("ij,ij->i", normal, directions) > 0  # i ray; normals turned to face it
        normal[facing] *= -1
        return Hits(
            distance_m=distance,
            object_id=self._object_of_geom[geom],
            face_id=np.where(hit, result["primID"], -1).astype(np.int32),
            normal=normal.astype(np.float32),
            bary_uv=np.stack([result["u"], result["v"]], axis=1).astype(np.float32),
        )

    def occluded(self, origins: np.ndarray, directions: np.ndarray) -> np.ndarray:
        """(N,) bool: does anything lie along each ray (shadow rays)."""
        directions = np.ascontiguousarray(directions, dtype=np.float32).reshape(-1, 3)
        origins = np.ascontiguousarray(np.broadcast_to(np.asarray(origins, np.float32), directions.shape))
        if len(directions) == 0 or self.num_meshes == 0:
            return np.zeros(len(directions), dtype=bool)
        return self._scene.run(origins, directions, query="OCCLUDED") != -1

    def distance_to_object(
        self, origins: np.ndarray, directions: np.ndarray, object_id: int, max_layers: int = 4
    ) -> np.ndarray:
        """Distance (N,) to the first surface of ``object_id`` along each ray, through anything else.

        Rays are continued past other objects up to ``max_layers`` times; inf where the object
        is not reached. Used for visible fractions (how much of a person others hide).
        """
        directions = np.ascontiguousarray(directions, dtype=np.float32).reshape(-1, 3)
        origins = np.array(np.broadcast_to(np.asarray(origins, np.float32), directions.shape))
        travelled = np.zeros(len(directions), dtype=np.float32)
        out = np.full(len(directions), np.inf, dtype=np.float32)
        active = np.arange(len(directions))
        for _ in range(max_layers + 1):
            if active.size == 0:
                break
            hits = self.cast(origins[active], directions[active])
            found = hits.object_id == object_id
            out[active[found]] = travelled[active[found]] + hits.distance_m[found]
            again = hits.hit & ~found
            active = active[again]
            step = hits.distance_m[again] + CONTINUATION_EPS_M
            origins[active] += directions[active] * step[:, None]
            travelled[active] += step
        return out


def _misses(n: int) -> Hits:
    return Hits(
        distance_m=np.full(n, np.inf, np.float32),
        object_id=np.full(n, -1, np.int32),
        face_id=np.full(n, -1, np.int32),
        normal=np.zeros((n, 3), np.float32),
        bary_uv=np.zeros((n, 2), np.float32),
    )


def camera_rays(K: np.ndarray, T_world_from_cam: np.ndarray, hw: tuple[int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rays through every pixel centre of a camera (K with zero skew).

    Returns origin (3,), directions (H*W, 3) f32 unit in the world frame, and z_per_m (H*W,):
    the camera-frame depth per metre along the ray (depth_m = distance_m * z_per_m).
    """
    height, width = hw
    if abs(K[0, 1]) > 1e-9:
        raise ValueError(f"K: expected zero skew, got K[0, 1] = {K[0, 1]}")
    x = ((np.arange(width) - K[0, 2]) / K[0, 0]).astype(np.float32)  # (W,)
    y = ((np.arange(height) - K[1, 2]) / K[1, 1]).astype(np.float32)  # (H,)
    inv_norm = 1.0 / np.sqrt(x[None, :] ** 2 + y[:, None] ** 2 + 1.0)  # (H, W) = z per metre
    R = np.asarray(T_world_from_cam[:3, :3], dtype=np.float32)
    directions = np.empty((height, width, 3), dtype=np.float32)
    for row in range(3):  # world = R @ (x, y, 1) / norm, by broadcasting (no BLAS on 300k x 3)
        directions[..., row] = (R[row, 0] * x[None, :] + R[row, 1] * y[:, None] + R[row, 2]) * inv_norm
    origin = np.asarray(T_world_from_cam[:3, 3], dtype=np.float64).copy()
    return origin, directions.reshape(-1, 3), inv_norm.reshape(-1).astype(np.float32)


@lru_cache(maxsize=8)
def _cached_rays(K: tuple, T: tuple, hw: tuple[int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rays = camera_rays(np.array(K).reshape(3, 3), np.array(T).reshape(4, 4), hw)
    for array in rays:
        array.setflags(write=False)
    return rays


def cached_camera_rays(
    K: np.ndarray, T_world_from_cam: np.ndarray, hw: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``camera_rays`` memoised for full-frame views that repeat every frame (read-only arrays)."""
    return _cached_rays(tuple(np.asarray(K, float).ravel()), tuple(np.asarray(T_world_from_cam, float).ravel()), tuple(hw))
