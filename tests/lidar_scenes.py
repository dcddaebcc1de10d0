"""Synthetic LiDAR scenes built with numpy: ground plane, person-shaped boxes, clutter.

LiDAR frame: x forward, y left, z up; the sensor is ``SENSOR_HEIGHT_M`` above flat ground.
The camera sits at the LiDAR and looks along its x axis (OpenCV axes).
"""

from __future__ import annotations

import numpy as np

from edgemesh.detect.camera import CameraView, project_points, transform_points
from edgemesh.modality import Modality

SENSOR_HEIGHT_M = 1.2
# LiDAR (x fwd, y left, z up) -> camera (x right, y down, z fwd).
T_LIDAR_TO_CAM = np.array([[0, -1, 0, 0], [0, 0, -1, 0], [1, 0, 0, 0], [0, 0, 0, 1]], np.float64)
K_RGB = np.array([[600.0, 0, 320], [0, 600, 240], [0, 0, 1]])


def rgb_view() -> CameraView:
    return CameraView(Modality.RGB, K_RGB, 640, 480, T_LIDAR_TO_CAM)


def ground(rng: np.random.Generator, n: int = 20000, extent_m: float = 25.0, noise_m: float = 0.01) -> np.ndarray:
    """Ground returns (n,3) over x in [0.5, extent], y in [-extent/2, extent/2]."""
    x = rng.uniform(0.5, extent_m, n)
    y = rng.uniform(-extent_m / 2, extent_m / 2, n)
    z = -SENSOR_HEIGHT_M + rng.normal(0, noise_m, n)
    return np.stack([x, y, z], axis=1)


def box_surface(rng: np.random.Generator, centre_xy: tuple[float, float], size_xyz: tuple[float, float, float],
                yaw_rad: float = 0.0, n: int = 400) -> np.ndarray:
    """Points (n,3) on the surface of an upright box standing on the ground."""
    sx, sy, sz = size_xyz
    local = rng.uniform(-0.5, 0.5, (n, 3)) * [sx, sy, sz]
    face = rng.integers(0, 3, n)
    local[np.arange(n), face] = np.sign(local[np.arange(n), face]) * np.array([sx, sy, sz])[face] / 2
    c, s = np.cos(yaw_rad), np.sin(yaw_rad)
    xy = local[:, :2] @ np.array([[c, s], [-s, c]])
    z = local[:, 2] + sz / 2 - SENSOR_HEIGHT_M
    return np.stack([xy[:, 0] + centre_xy[0], xy[:, 1] + centre_xy[1], z], axis=1)


def standing_person(rng: np.random.Generator, centre_xy=(8.0, 1.0), n: int = 400) -> np.ndarray:
    return box_surface(rng, centre_xy, (0.3, 0.5, 1.75), n=n)


def lying_person(rng: np.random.Generator, centre_xy=(6.0, -2.0), yaw_rad: float = 0.6, n: int = 400) -> np.ndarray:
    return box_surface(rng, centre_xy, (1.75, 0.5, 0.3), yaw_rad=yaw_rad, n=n)


def scanned_front(rng: np.random.Generator, centre_xy: tuple[float, float], width_m: float, height_m: float,
                  step_deg: float = 0.35, noise_m: float = 0.015) -> np.ndarray:
    """A scanner's returns (M,3) off the sensor-facing side of an upright box: a regular grid with
    the spacing a 128-beam LiDAR has at that range (``range * step``), plus range noise."""
    rng_m = float(np.hypot(*centre_xy))
    step = rng_m * np.radians(step_deg)
    ys = np.arange(-width_m / 2, width_m / 2 + 1e-9, step) + centre_xy[1]
    zs = np.arange(0.0, height_m + 1e-9, step) - SENSOR_HEIGHT_M
    yy, zz = np.meshgrid(ys, zs)
    xx = np.full_like(yy, centre_xy[0]) + rng.normal(0, noise_m, yy.shape)
    return np.stack([xx.ravel(), yy.ravel(), zz.ravel()], axis=1)


def projected_box(points_lidar: np.ndarray, view: CameraView) -> np.ndarray:
    """Tight pixel box (4,) of the points' projection, clipped to the image."""
    uv = project_points(transform_points(view.T_lidar_to_camera, points_lidar), view.K)
    box = np.concatenate([uv.min(axis=0), uv.max(axis=0)])
    return np.clip(box, 0, [view.width - 1, view.height - 1, view.width - 1, view.height - 1])


def contains(outer: np.ndarray, inner: np.ndarray, slack_px: float = 1.0) -> bool:
    return bool(outer[0] <= inner[0] + slack_px and outer[1] <= inner[1] + slack_px
                and outer[2] >= inner[2] - slack_px and outer[3] >= inner[3] - slack_px)
