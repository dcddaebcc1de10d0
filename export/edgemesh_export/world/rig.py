"""The sensor rig: pinhole cameras and a spinning LiDAR with poses on the robot.

Default rig is modelled on the thesis's Spot: a 128-beam LiDAR on the body (about 0.6 m
high, at the rear), RGB and IR cameras side by side on the arm (about 1.1 m high), pitched
slightly down. Poses are ``T_world_from_sensor`` 4x4 with the robot base at the world origin.
Camera frames are OpenCV (x right, y down, z forward); the LiDAR frame is x forward, y left,
z up (STCrowd).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

# Camera frame axes expressed in the world frame when the camera looks along world +x.
_CAM_AXES_IN_WORLD = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


def rotation_z(angle_rad: float) -> np.ndarray:
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_y(angle_rad: float) -> np.ndarray:
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rigid(rotation: np.ndarray, translation: np.ndarray) -> np.ndarray:
    """4x4 from a rotation (3, 3) and a translation (3,)."""
    T = np.eye(4)
    T[:3, :3] = rotation
    T[:3, 3] = translation
    return T


def invert_rigid(T: np.ndarray) -> np.ndarray:
    """Inverse of a rigid 4x4."""
    R, t = T[:3, :3], T[:3, 3]
    return rigid(R.T, -R.T @ t)


def camera_pose(position_m: np.ndarray, yaw_rad: float = 0.0, pitch_down_rad: float = 0.0) -> np.ndarray:
    """T_world_from_cam of a camera at ``position_m`` looking along +x turned by yaw, tilted down."""
    R = rotation_z(yaw_rad) @ rotation_y(pitch_down_rad) @ _CAM_AXES_IN_WORLD
    return rigid(R, np.asarray(position_m, dtype=np.float64))


def intrinsics(width: int, height: int, hfov_deg: float) -> np.ndarray:
    """Square-pixel K for a horizontal field of view, principal point at the image centre."""
    f = (width / 2.0) / np.tan(np.radians(hfov_deg) / 2.0)
    return np.array([[f, 0.0, (width - 1) / 2.0], [0.0, f, (height - 1) / 2.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class Camera:
    """A pinhole camera. K (3, 3); T_world_from_cam (4, 4)."""

    name: str
    width: int
    height: int
    K: np.ndarray
    T_world_from_cam: np.ndarray

    @property
    def hw(self) -> tuple[int, int]:
        return (self.height, self.width)

    def with_pose(self, T_world_from_cam: np.ndarray) -> Camera:
        return replace(self, T_world_from_cam=np.asarray(T_world_from_cam, dtype=np.float64))

    def world_to_cam(self, points_world: np.ndarray) -> np.ndarray:
        """(..., 3) world points into this camera's frame."""
        T = invert_rigid(self.T_world_from_cam)
        return points_world @ T[:3, :3].T + T[:3, 3]


@dataclass(frozen=True)
class Lidar:
    """A spinning multi-beam LiDAR with uniformly spaced beams. T_world_from_lidar (4, 4)."""

    T_world_from_lidar: np.ndarray
    beams: int = 128  # rows, as the STCrowd scanner
    azimuth_steps: int = 1024  # columns per revolution (0.35 degrees at 1024)
    elevation_min_deg: float = -22.5  # lowest beam (Ouster OS1-128: +-22.5 degrees)
    elevation_max_deg: float = 22.5
    min_range_m: float = 0.5  # closer returns are the robot itself
    max_range_m: float = 60.0  # farther surfaces give no return
    range_noise_m: float = 0.015  # 1-sigma range noise (datasheet-like +-1.5 cm)
    dropout_prob: float = 0.02  # random missing returns (edges, multipath)
    far_dropout_prob: float = 0.3  # extra dropout at max range on dark surfaces, fading with range**2

    def elevations_rad(self) -> np.ndarray:
        return np.radians(np.linspace(self.elevation_max_deg, self.elevation_min_deg, self.beams))

    def azimuths_rad(self) -> np.ndarray:
        return -np.arange(self.azimuth_steps) * (2 * np.pi / self.azimuth_steps)  # clockwise seen from above


@dataclass(frozen=True)
class Rig:
    """RGB camera, IR camera and LiDAR on one robot."""

    rgb: Camera
    ir: Camera
    lidar: Lidar
    extras: dict = field(default_factory=dict)  # free-form notes written to the calibration

    @property
    def T_lidar_to_cam(self) -> np.ndarray:
        """Maps LiDAR points into the RGB camera frame (4, 4)."""
        return invert_rigid(self.rgb.T_world_from_cam) @ self.lidar.T_world_from_lidar

    @property
    def T_rgb_to_ir(self) -> np.ndarray:
        """Maps RGB-camera points into the IR camera frame (4, 4)."""
        return invert_rigid(self.ir.T_world_from_cam) @ self.rgb.T_world_from_cam

    def moved(self, T_world_from_base: np.ndarray) -> Rig:
        """The same rig with the robot base at ``T_world_from_base``."""
        T = np.asarray(T_world_from_base, dtype=np.float64)
        return replace(
            self,
            rgb=self.rgb.with_pose(T @ self.rgb.T_world_from_cam),
            ir=self.ir.with_pose(T @ self.ir.T_world_from_cam),
            lidar=replace(self.lidar, T_world_from_lidar=T @ self.lidar.T_world_from_lidar),
        )

    def with_arm(self, height_m: float, pitch_down_rad: float) -> Rig:
        """Move the arm head (both cameras) to another height and pitch, keeping their offset."""
        rgb_T = camera_pose([ARM_X_M, 0.0, height_m], 0.0, pitch_down_rad)
        return replace(self, rgb=self.rgb.with_pose(rgb_T), ir=self.ir.with_pose(rgb_T @ invert_rigid(self.T_rgb_to_ir)))


# Default Spot-like geometry.
LIDAR_POSITION_M = (-0.25, 0.0, 0.62)  # on the body, rear
ARM_X_M = 0.45  # arm head ahead of the base origin
ARM_HEIGHT_M = 1.1
ARM_PITCH_DOWN_DEG = 8.0
IR_OFFSET_IN_RGB_M = (-0.06, 0.0, 0.0)  # IR sits 6 cm to the RGB camera's left
IR_TOE_IN_DEG = 0.5  # small yaw between the two cameras, as on a real bracket


def default_rig(beams: int = 128, azimuth_steps: int = 1024) -> Rig:
    """The Spot-like default: RGB 640x480 (70 deg), IR 320x256 (56 deg), 128-beam LiDAR."""
    rgb_T = camera_pose([ARM_X_M, 0.0, ARM_HEIGHT_M], 0.0, np.radians(ARM_PITCH_DOWN_DEG))
    ir_in_rgb = rigid(rotation_y(np.radians(IR_TOE_IN_DEG)), np.array(IR_OFFSET_IN_RGB_M))  # camera y is down
    rgb = Camera("rgb", 640, 480, intrinsics(640, 480, 70.0), rgb_T)
    ir = Camera("ir", 320, 256, intrinsics(320, 256, 56.0), rgb_T @ ir_in_rgb)
    lidar = Lidar(rigid(np.eye(3), np.array(LIDAR_POSITION_M)), beams=beams, azimuth_steps=azimuth_steps)
    return Rig(rgb=rgb, ir=ir, lidar=lidar)


def _matrix(m: np.ndarray) -> list[list[float]]:
    return [[round(float(v), 9) for v in row] for row in np.asarray(m)]


def calibration_dict(rig: Rig) -> dict:
    """The content of ``calibration.yaml`` (see docs/recording_format.md)."""
    lidar = rig.lidar
    return {
        "format": "edgemesh-calibration",
        "version": 1,
        "T_lidar_to_cam": _matrix(rig.T_lidar_to_cam),
        "rgb": {"width": rig.rgb.width, "height": rig.rgb.height, "K": _matrix(rig.rgb.K)},
        "ir": {
            "width": rig.ir.width,
            "height": rig.ir.height,
            "K": _matrix(rig.ir.K),
            "T_rgb_to_ir": _matrix(rig.T_rgb_to_ir),
        },
        "lidar": {
            "beams": lidar.beams,
            "azimuth_steps": lidar.azimuth_steps,
            "elevation_min_deg": lidar.elevation_min_deg,
            "elevation_max_deg": lidar.elevation_max_deg,
            "min_range_m": lidar.min_range_m,
            "max_range_m": lidar.max_range_m,
        },
        "T_world_from_rgb": _matrix(rig.rgb.T_world_from_cam),
        "T_world_from_lidar": _matrix(lidar.T_world_from_lidar),
    }
