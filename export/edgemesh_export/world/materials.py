"""Surface materials: visible albedo, LiDAR reflectivity and temperature, and textures.

Temperatures are in degrees Celsius relative to nothing: the thermal camera maps a fixed
span (``THERMAL_SPAN_C``) to 0..255, like a radiometric camera with fixed gain. Body parts
take their temperature from skin and ambient air (clothing sits between the two).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

# The thermal camera's fixed span: cold clear sky saturates low, skin sits high.
THERMAL_SPAN_C = (-10.0, 40.0)
SKY_TEMPERATURE_C = -20.0  # apparent temperature of a clear sky (below the span: black)
SKIN_TEMPERATURE_C = (33.0, 35.5)  # surface skin temperature range of a person
BACKGROUND_MAX_C = 30.0  # sun-heated surfaces are capped below skin: people stay the warmest objects
CLOTHING_INSULATION = (0.35, 0.65)  # clothing temperature = ambient + k * (skin - ambient)


class BodyPart(enum.IntEnum):
    """Surface classes of a body mesh (from its skinning weights)."""

    SKIN = 0
    HAIR = 1
    TOP = 2
    BOTTOM = 3
    SHOES = 4


class Surface(enum.IntEnum):
    """Background surface kinds."""

    GROUND_ASPHALT = 0
    GROUND_GRASS = 1
    GROUND_DIRT = 2
    CRATE = 3
    CONCRETE = 4
    VEHICLE = 5
    RUBBLE = 6


@dataclass(frozen=True)
class SurfaceMaterial:
    albedo_rgb: tuple[float, float, float]  # linear reflectance in visible light
    albedo_jitter: float  # per-object random scale of the albedo (+-)
    reflectivity: float  # LiDAR (near-infrared) reflectivity 0..1
    sun_heating_c: float  # warming above ambient in full daylight
    texture_scale_m: float  # size of one noise texel
    texture_strength: float  # albedo modulation amplitude of the noise texture


SURFACES: dict[Surface, SurfaceMaterial] = {
    Surface.GROUND_ASPHALT: SurfaceMaterial((0.09, 0.09, 0.10), 0.3, 0.12, 12.0, 0.05, 0.35),
    Surface.GROUND_GRASS: SurfaceMaterial((0.10, 0.20, 0.06), 0.3, 0.45, 4.0, 0.04, 0.45),
    Surface.GROUND_DIRT: SurfaceMaterial((0.28, 0.21, 0.14), 0.3, 0.30, 8.0, 0.08, 0.40),
    Surface.CRATE: SurfaceMaterial((0.45, 0.33, 0.18), 0.4, 0.50, 6.0, 0.03, 0.25),
    Surface.CONCRETE: SurfaceMaterial((0.45, 0.45, 0.43), 0.3, 0.40, 7.0, 0.06, 0.25),
    Surface.VEHICLE: SurfaceMaterial((0.30, 0.30, 0.32), 0.8, 0.70, 10.0, 0.5, 0.08),
    Surface.RUBBLE: SurfaceMaterial((0.38, 0.36, 0.33), 0.4, 0.35, 7.0, 0.04, 0.45),
}
GROUND_SURFACES = (Surface.GROUND_ASPHALT, Surface.GROUND_GRASS, Surface.GROUND_DIRT)

SKIN_TONES = np.array(
    [[0.60, 0.42, 0.33], [0.50, 0.33, 0.24], [0.36, 0.22, 0.15], [0.22, 0.13, 0.09], [0.68, 0.50, 0.40]]
)  # linear RGB, light to dark
HAIR_COLOURS = np.array([[0.03, 0.02, 0.015], [0.12, 0.07, 0.03], [0.35, 0.25, 0.12], [0.30, 0.30, 0.30]])
CLOTHING_COLOURS = np.array(
    [
        [0.05, 0.05, 0.06], [0.50, 0.50, 0.50], [0.70, 0.70, 0.68], [0.05, 0.10, 0.30],
        [0.35, 0.03, 0.03], [0.05, 0.20, 0.06], [0.40, 0.30, 0.12], [0.60, 0.35, 0.03],
        [0.15, 0.20, 0.35], [0.20, 0.15, 0.10], [0.55, 0.55, 0.05], [0.30, 0.05, 0.25],
    ]
)  # linear RGB: dark, greys, navy, red, green, khaki, orange (hi-vis), denim, brown, yellow, purple
PART_REFLECTIVITY = {BodyPart.SKIN: 0.55, BodyPart.HAIR: 0.15, BodyPart.TOP: 0.5, BodyPart.BOTTOM: 0.45, BodyPart.SHOES: 0.2}


class Pattern(enum.IntEnum):
    """Garment patterns, evaluated on the body's rest-pose coordinates so they move with it."""

    PLAIN = 0
    STRIPES = 1
    CHECK = 2


_NOISE_TILE_SIZE = 128


def _noise_tile() -> np.ndarray:
    """A fixed, smooth, tileable value-noise texture in [-1, 1] (the same in every process)."""
    rng = np.random.default_rng(20240611)
    tile = np.zeros((_NOISE_TILE_SIZE, _NOISE_TILE_SIZE), dtype=np.float64)
    for octave, weight in ((8, 0.5), (16, 0.3), (64, 0.2)):
        coarse = rng.standard_normal((octave, octave))
        spectrum = np.fft.fft2(coarse)
        padded = np.zeros((_NOISE_TILE_SIZE, _NOISE_TILE_SIZE), dtype=complex)
        half = octave // 2
        padded[:half, :half] = spectrum[:half, :half]
        padded[:half, -half:] = spectrum[:half, -half:]
        padded[-half:, :half] = spectrum[-half:, :half]
        padded[-half:, -half:] = spectrum[-half:, -half:]
        layer = np.real(np.fft.ifft2(padded))  # band-limited upsampling keeps it tileable
        tile += weight * layer / (np.abs(layer).max() + 1e-12)
    return (tile / np.abs(tile).max()).astype(np.float32)


NOISE_TILE = _noise_tile()


def noise_at(uv: np.ndarray) -> np.ndarray:
    """Noise in [-1, 1] at texel coordinates uv (N, 2) (wraps; nearest texel)."""
    ij = np.floor(uv).astype(np.int64) % _NOISE_TILE_SIZE
    return NOISE_TILE[ij[:, 1], ij[:, 0]]


def triplanar_noise(points: np.ndarray, normals: np.ndarray, scale_m: float) -> np.ndarray:
    """Noise (N,) on a surface: sample the plane across the normal's dominant axis."""
    axis = np.argmax(np.abs(normals), axis=1)
    planes = np.array([[1, 2], [0, 2], [0, 1]])[axis]  # the two coordinates orthogonal to it
    uv = np.take_along_axis(points, planes, axis=1) / scale_m
    return noise_at(uv + 17.0 * axis[:, None])


def garment_pattern(rest_points: np.ndarray, pattern: np.ndarray, frequency: np.ndarray) -> np.ndarray:
    """Albedo factor (N,) of garments at rest-pose points (N, 3) with per-point pattern and frequency."""
    y, x = rest_points[:, 1], rest_points[:, 0]
    stripes = 0.5 + 0.5 * np.sign(np.sin(2 * np.pi * frequency * y))
    check = 0.5 + 0.5 * np.sign(np.sin(2 * np.pi * frequency * x) * np.sin(2 * np.pi * frequency * y))
    out = np.ones(len(rest_points), dtype=np.float32)
    out = np.where(pattern == Pattern.STRIPES, 0.6 + 0.5 * stripes, out)
    out = np.where(pattern == Pattern.CHECK, 0.65 + 0.45 * check, out)
    return out.astype(np.float32)
