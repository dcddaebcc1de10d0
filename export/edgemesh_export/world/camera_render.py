"""RGB and thermal cameras: cast one ray per pixel, shade, then apply the sensor model.

RGB: Lambert shading under sun (with cast shadows), sky and the robot's lamp, procedural
textures, then exposure from the scene's light, shot and read noise, blur and gamma; at
night the gain is high, so the image is dark, noisy and soft. Thermal: per-face temperature
with a view-angle emissivity falloff, mapped through a fixed span, blurred and noisy,
independent of visible light. A ``View`` is any pinhole: a full camera or a person crop
(crop K from ``edgemesh.vision.crop.crop_intrinsics``); ``pixel_scale`` is the view's pixels
per sensor pixel, so blur is the sensor's own whatever the render size.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edgemesh_export.world.materials import SKY_TEMPERATURE_C, THERMAL_SPAN_C, garment_pattern, triplanar_noise
from edgemesh_export.world.raycast import Hits, cached_camera_rays
from edgemesh_export.world.scene import Scene

SHADOW_BIAS_M = 2e-3  # shadow rays start this far off the surface (no self-shadowing acne)


@dataclass(frozen=True)
class RgbSensor:
    """Noise and optics of the RGB camera."""

    full_well: float = 20000.0  # electrons at unit radiance and gain 1: sets shot noise (day: ~1 level)
    read_noise: float = 0.002  # read noise in units of full scale at gain 1
    lens_blur_px: float = 0.5  # Gaussian sigma of the optics in sensor pixels
    night_blur_px: float = 1.6  # extra sigma at maximum gain (long exposure, motion, focus)
    gamma: float = 2.2


@dataclass(frozen=True)
class ThermalSensor:
    """Noise and optics of the thermal camera."""

    netd_c: float = 0.15  # per-pixel temperature noise, 1 sigma (uncooled microbolometers: 0.05-0.1)
    blur_px: float = 0.9  # Gaussian sigma of the optics in sensor pixels
    emissivity: float = 0.95  # of skin, cloth and most ground materials
    grazing_loss: float = 0.3  # fraction of emissivity lost at grazing view angles


@dataclass(frozen=True)
class View:
    """A pinhole view. K (3, 3), T_world_from_cam (4, 4), hw (H, W); pixel_scale: view px per sensor px."""

    K: np.ndarray
    T_world_from_cam: np.ndarray
    hw: tuple[int, int]
    pixel_scale: float = 1.0


@dataclass(frozen=True)
class ViewHits:
    """First hits of a view's rays, as images. depth_m: camera z (0 = sky)."""

    hits: Hits
    origin: np.ndarray  # (3,)
    directions: np.ndarray  # (H*W, 3)
    depth_m: np.ndarray  # (H, W) f32
    object_id: np.ndarray  # (H, W) i32, -1 = sky
    hw: tuple[int, int]


def cast_view(scene: Scene, view: View) -> ViewHits:
    origin, directions, z_per_m = cached_camera_rays(view.K, view.T_world_from_cam, view.hw)
    hits = scene.ray_scene.cast(origin, directions)
    depth = np.where(hits.hit, hits.distance_m * z_per_m, 0.0).astype(np.float32)
    return ViewHits(hits, origin, directions, depth.reshape(view.hw), hits.object_id.reshape(view.hw), view.hw)


def _texture(scene: Scene, vh: ViewHits, points: np.ndarray, index: np.ndarray) -> np.ndarray:
    """Albedo factor (M,) at hit points ``points`` of the hits ``index``."""
    hits = vh.hits
    factor = np.ones(len(index), dtype=np.float32)
    objects = hits.object_id[index]
    for obj_id in np.unique(objects):
        sel = np.flatnonzero(objects == obj_id)
        obj = scene.objects[obj_id]
        faces = hits.face_id[index[sel]]
        if obj.texture_scale_m > 0:
            noise = triplanar_noise(points[sel], hits.normal[index[sel]], obj.texture_scale_m)
            factor[sel] *= 1.0 + obj.texture_strength * noise
        if obj.rest_vertices is not None and obj.face_pattern is not None:
            uv = hits.bary_uv[index[sel]]
            tri = obj.rest_vertices[obj.faces[faces]]  # (M, 3, 3)
            w = np.stack([1 - uv[:, 0] - uv[:, 1], uv[:, 0], uv[:, 1]], axis=1)
            rest = np.einsum("mk,mkc->mc", w, tri)  # m hit, k corner, c coordinate
            factor[sel] *= garment_pattern(rest, obj.face_pattern[faces], np.full(len(sel), obj.pattern_frequency))
    return factor


def shade_rgb(scene: Scene, vh: ViewHits, shadows: bool = True) -> np.ndarray:
    """Linear radiance (H, W, 3) f32 of a view."""
    light = scene.lighting
    hits, d = vh.hits, vh.directions
    radiance = np.empty((len(d), 3), dtype=np.float32)
    up = np.clip(d[:, 2], 0.0, 1.0)[:, None]
    t = np.clip(up * 3.0, 0.0, 1.0)
    sky = (1 - t) * light.sky_horizon_rgb + t * light.sky_zenith_rgb
    radiance[:] = sky
    index = np.flatnonzero(hits.hit)
    if index.size:
        points = vh.origin + d[index] * hits.distance_m[index, None]
        normal = hits.normal[index]
        faces = scene.face_offsets[hits.object_id[index]] + hits.face_id[index]
        albedo = scene.face_albedo[faces] * _texture(scene, vh, points, index)[:, None]
        cos_sun = np.clip(normal @ light.sun_direction, 0.0, None)
        if shadows and light.sun_rgb.max() > 0:
            lit = np.flatnonzero(cos_sun > 0)
            origins = points[lit] + normal[lit] * SHADOW_BIAS_M
            sun = np.broadcast_to(light.sun_direction.astype(np.float32), origins.shape)
            cos_sun[lit[scene.ray_scene.occluded(origins, sun)]] = 0.0
        sky_view = 0.6 + 0.4 * np.clip(normal[:, 2], 0.0, 1.0)  # surfaces facing up see more sky
        cos_lamp = np.clip(-np.einsum("ij,ij->i", normal, d[index]), 0.0, None)  # i hit; lamp at the camera
        lamp = light.lamp_rgb[None] * (cos_lamp / np.maximum(hits.distance_m[index], 1.0) ** 2)[:, None]
        irradiance = light.sky_rgb[None] * sky_view[:, None] + light.sun_rgb[None] * cos_sun[:, None] + lamp
        radiance[index] = albedo * irradiance
    return radiance.reshape(vh.hw + (3,))


def _blur(image: np.ndarray, sigma_px: float) -> np.ndarray:
    if sigma_px < 0.3:
        return image
    return cv2.GaussianBlur(image, (0, 0), sigmaX=float(sigma_px), borderType=cv2.BORDER_REFLECT)


def rgb_sensor(
    radiance: np.ndarray, gain: float, rng: np.random.Generator, pixel_scale: float = 1.0, sensor: RgbSensor = RgbSensor()
) -> np.ndarray:
    """Radiance (H, W, 3) -> uint8 RGB (H, W, 3) through exposure, noise, blur and gamma."""
    night_blur = sensor.night_blur_px * np.log(gain) / np.log(40.0)
    sigma = np.hypot(sensor.lens_blur_px, night_blur) * pixel_scale
    signal = _blur(radiance.astype(np.float32), sigma)
    noise_sd = np.sqrt(np.maximum(signal, 0.0) / sensor.full_well + sensor.read_noise**2)
    signal = gain * (signal + noise_sd * rng.standard_normal(signal.shape, dtype=np.float32))
    out = np.clip(signal, 0.0, 1.0) ** (1.0 / sensor.gamma)
    return np.round(out * 255.0).astype(np.uint8)


def shade_thermal(scene: Scene, vh: ViewHits, sensor: ThermalSensor = ThermalSensor()) -> np.ndarray:
    """Apparent temperature (H, W) f32 in degrees C of a view."""
    hits = vh.hits
    temperature = np.full(len(vh.directions), SKY_TEMPERATURE_C, dtype=np.float32)
    index = np.flatnonzero(hits.hit)
    if index.size:
        faces = scene.face_offsets[hits.object_id[index]] + hits.face_id[index]
        cos_view = np.clip(-np.einsum("ij,ij->i", hits.normal[index], vh.directions[index]), 0.0, 1.0)  # i hit
        emissivity = sensor.emissivity * (1.0 - sensor.grazing_loss * (1.0 - cos_view) ** 2)
        reflected = 0.5 * (SKY_TEMPERATURE_C + scene.lighting.ambient_temperature_c)  # what the surface mirrors
        temperature[index] = emissivity * scene.face_temperature_c[faces] + (1 - emissivity) * reflected
    return temperature.reshape(vh.hw)


def ir_sensor(
    temperature_c: np.ndarray, rng: np.random.Generator, pixel_scale: float = 1.0, sensor: ThermalSensor = ThermalSensor()
) -> np.ndarray:
    """Apparent temperature (H, W) -> uint8 (H, W) over THERMAL_SPAN_C, with blur and noise."""
    lo, hi = THERMAL_SPAN_C
    t = _blur(temperature_c.astype(np.float32), sensor.blur_px * pixel_scale)
    t = t + sensor.netd_c * rng.standard_normal(t.shape, dtype=np.float32)
    return np.round(np.clip((t - lo) / (hi - lo), 0.0, 1.0) * 255.0).astype(np.uint8)


@dataclass(frozen=True)
class CameraImage:
    """A rendered view: the sensor image plus its exact per-pixel truth."""

    image: np.ndarray  # (H, W, 3) uint8 RGB or (H, W) uint8 thermal
    depth_m: np.ndarray  # (H, W) f32 camera z, 0 = sky
    object_id: np.ndarray  # (H, W) i32, -1 = sky
    view_hits: ViewHits


NOISELESS_RGB = RgbSensor(full_well=float("inf"), read_noise=0.0)  # optics only (small shipped demo PNGs)


def render_rgb(
    scene: Scene, view: View, rng: np.random.Generator, shadows: bool = True, sensor: RgbSensor = RgbSensor()
) -> CameraImage:
    vh = cast_view(scene, view)
    image = rgb_sensor(shade_rgb(scene, vh, shadows), scene.lighting.exposure_gain, rng, view.pixel_scale, sensor)
    return CameraImage(image, vh.depth_m, vh.object_id, vh)


def render_ir(scene: Scene, view: View, rng: np.random.Generator) -> CameraImage:
    vh = cast_view(scene, view)
    image = ir_sensor(shade_thermal(scene, vh), rng, view.pixel_scale)
    return CameraImage(image, vh.depth_m, vh.object_id, vh)
