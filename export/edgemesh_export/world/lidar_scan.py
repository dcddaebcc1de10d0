"""The spinning multi-beam LiDAR: one ray per beam and azimuth step against the scene.

Returns STCrowd's layout (float32 x, y, z, intensity in the LiDAR frame, x forward, y left,
z up) ordered beam-major like an organised scan, after dropouts and range noise, and keeps
the clean (noise-free) points and the id of the object each return came from for ground
truth. The sweep is treated as instantaneous (no motion skew within a revolution).
Intensity is reflectivity times the cosine of incidence, in [0, 1].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh_export.world.rig import Lidar
from edgemesh_export.world.scene import Scene


@dataclass(frozen=True)
class LidarScan:
    """N returns. points (N, 4) f32; clean_xyz (N, 3) f32 before noise; object_id (N,) i32;
    beam (N,) i16 ring index (0 = top beam)."""

    points: np.ndarray
    clean_xyz: np.ndarray
    object_id: np.ndarray
    beam: np.ndarray

    def count_on(self, object_id: int) -> int:
        return int(np.count_nonzero(self.object_id == object_id))


def beam_directions(lidar: Lidar, sector_deg: float | None = None) -> np.ndarray:
    """(beams * steps, 3) unit directions in the LiDAR frame, beam-major; steps = azimuth_steps,
    or only those within +-sector_deg of straight ahead (x)."""
    el = lidar.elevations_rad()[:, None]
    az = lidar.azimuths_rad()
    if sector_deg is not None:
        az = az[np.abs(np.angle(np.exp(1j * az), deg=True)) <= sector_deg]
    az = az[None, :]
    d = np.stack(np.broadcast_arrays(np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)), axis=-1)
    return d.reshape(-1, 3).astype(np.float32)


def scan_lidar(
    scene: Scene, lidar: Lidar, rng: np.random.Generator, noise: bool = True, sector_deg: float | None = None
) -> LidarScan:
    """Cast the scan. ``noise`` False keeps every in-range return at its exact position.

    ``sector_deg`` casts only the azimuths within +-sector_deg of the LiDAR's x axis: the
    training crops need only what the cameras see (4-5x fewer rays).
    """
    dirs_l = beam_directions(lidar, sector_deg)
    steps = len(dirs_l) // lidar.beams
    T = lidar.T_world_from_lidar
    dirs_w = dirs_l @ T[:3, :3].T.astype(np.float32)
    hits = scene.ray_scene.cast(T[:3, 3], dirs_w)
    distance = hits.distance_m
    keep = hits.hit & (distance >= lidar.min_range_m) & (distance <= lidar.max_range_m)
    index = np.flatnonzero(keep)
    faces = scene.face_offsets[hits.object_id[index]] + hits.face_id[index]
    reflect = scene.face_reflectivity[faces]
    cos_inc = np.clip(-np.einsum("ij,ij->i", hits.normal[index], dirs_w[index]), 0.0, 1.0)  # i return
    intensity = (reflect * cos_inc).astype(np.float32)
    r = distance[index]
    if noise:
        drop = lidar.dropout_prob + lidar.far_dropout_prob * (r / lidar.max_range_m) ** 2 * (1.0 - intensity)
        survive = rng.random(len(index)) >= drop
        index, r, intensity = index[survive], r[survive], intensity[survive]
        r_noisy = r + lidar.range_noise_m * rng.standard_normal(len(r)).astype(np.float32)
    else:
        r_noisy = r
    clean = dirs_l[index] * r[:, None]
    xyz = dirs_l[index] * r_noisy[:, None]
    beam = (index // steps).astype(np.int16)
    return LidarScan(
        points=np.concatenate([xyz, intensity[:, None]], axis=1).astype(np.float32),
        clean_xyz=clean.astype(np.float32),
        object_id=hits.object_id[index].astype(np.int32),
        beam=beam,
    )
