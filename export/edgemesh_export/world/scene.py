"""A scene: people, occluders, ground and light, and the surface arrays the sensors read.

``SceneObject`` carries one mesh in the world frame with its per-face albedo, LiDAR
reflectivity and temperature; ``Scene`` holds them all plus the lighting and builds one
Embree ``RayScene`` (object id = index in ``objects``). People are ``PersonInScene``
(state + appearance + posed body); ``sample_scene`` draws a random static scene.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh_export.world import materials as mat
from edgemesh_export.world.materials import BodyPart, Surface
from edgemesh_export.world.occluders import OccluderMesh
from edgemesh_export.world.people import (
    Appearance,
    PlacedPerson,
    face_parts,
    part_colours,
    part_temperatures,
)
from edgemesh_export.world.raycast import RayScene
from edgemesh_export.world.render_mesh import RenderTopology

GROUND_HALF_SIZE_M = 150.0  # the ground quad reaches beyond the LiDAR's range in every direction


@dataclass(frozen=True)
class Lighting:
    """Light of a scene, from full day (light_level 1) to night (0)."""

    light_level: float  # 1 day, 0 night: scales sun and sky
    sun_direction: np.ndarray  # (3,) unit, towards the sun (world)
    sun_rgb: np.ndarray  # (3,) irradiance from the sun
    sky_rgb: np.ndarray  # (3,) ambient irradiance from the sky dome
    sky_zenith_rgb: np.ndarray  # (3,) radiance of the sky seen straight up
    sky_horizon_rgb: np.ndarray  # (3,) radiance of the sky at the horizon
    lamp_rgb: np.ndarray  # (3,) robot lamp irradiance at 1 m (on at night)
    ambient_temperature_c: float

    def __post_init__(self) -> None:
        for name in ("sun_direction", "sun_rgb", "sky_rgb", "sky_zenith_rgb", "sky_horizon_rgb", "lamp_rgb"):
            object.__setattr__(self, name, np.asarray(getattr(self, name), dtype=np.float32))

    @property
    def night(self) -> bool:
        return self.light_level < NIGHT_LIGHT_LEVEL

    @property
    def exposure_gain(self) -> float:
        """Camera gain from the light of the scene (not from image content: crops expose like frames)."""
        luminance = float(np.mean(self.sky_rgb + 0.6 * self.sun_rgb)) + 0.02 * float(np.mean(self.lamp_rgb))
        return float(np.clip(EXPOSURE_TARGET / max(luminance, 1e-6), 1.0, MAX_EXPOSURE_GAIN))


NIGHT_LIGHT_LEVEL = 0.2  # below this light level a scene counts as night
EXPOSURE_TARGET = 0.5  # mean radiance * gain the auto-exposure aims at
MAX_EXPOSURE_GAIN = 40.0  # the camera's top analog gain: darker scenes stay dark


def sample_lighting(rng: np.random.Generator, night: bool) -> Lighting:
    level = float(rng.uniform(0.0, 0.08) if night else rng.uniform(0.45, 1.0))
    elevation = np.radians(rng.uniform(15, 70))
    azimuth = rng.uniform(0, 2 * np.pi)
    sun_dir = np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])
    warm = np.array([1.0, 0.95, 0.85])
    sky = np.array([0.55, 0.65, 0.85])
    ambient = float(rng.uniform(2, 16) if night else rng.uniform(10, 28))
    return Lighting(
        light_level=level,
        sun_direction=sun_dir,
        sun_rgb=(0.0 if night else 1.0) * level * warm * rng.uniform(0.6, 1.0),
        sky_rgb=level * sky * 0.45 + (0.002 if night else 0.0),
        sky_zenith_rgb=level * np.array([0.25, 0.40, 0.80]) + 0.0003,  # night: faint sky glow
        sky_horizon_rgb=level * np.array([0.70, 0.78, 0.90]) + 0.0008,
        lamp_rgb=(np.array([1.0, 0.97, 0.9]) * rng.uniform(2.0, 8.0)) if night and rng.random() < 0.7 else np.zeros(3),
        ambient_temperature_c=ambient,
    )


@dataclass(frozen=True)
class SceneObject:
    """One mesh and its surface properties. Arrays per face are (F,) or (F, 3)."""

    kind: str  # "person", "ground" or "occluder"
    vertices: np.ndarray  # (V, 3) world
    faces: np.ndarray  # (F, 3) int32
    face_albedo: np.ndarray  # (F, 3) linear RGB
    face_reflectivity: np.ndarray  # (F,) LiDAR reflectivity
    face_temperature_c: np.ndarray  # (F,)
    texture_scale_m: float = 0.0  # triplanar noise texel size (0: no noise texture)
    texture_strength: float = 0.0
    rest_vertices: np.ndarray | None = None  # (V, 3) body rest pose: garment patterns follow the body
    face_pattern: np.ndarray | None = None  # (F,) Pattern
    pattern_frequency: float = 0.0
    person_index: int = -1


@dataclass(frozen=True)
class PersonInScene:
    """A person: who they are (appearance, betas), what they do (posture, motor label), where."""

    appearance: Appearance
    body: PlacedPerson
    posture: str
    motor_label: str | None = None  # "normal" / "abnormal" / "absent" in sequences


def person_object(
    model: BodyModel, person: PersonInScene, ambient_c: float, index: int, topology: RenderTopology | None = None
) -> SceneObject:
    """The person's mesh: the full model, or a lighter ``topology`` for fast sample renders."""
    if topology is None:
        vertices, faces, rest = person.body.vertices, model.faces.astype(np.int32), model.v_template
        parts = face_parts(model, person.appearance)
    else:
        same = person.body.vertex_index is not None and np.array_equal(person.body.vertex_index, topology.vertex_index)
        vertices = person.body.vertices if same else person.body.vertices[topology.vertex_index]
        faces, rest = topology.faces, model.v_template[topology.vertex_index]
        parts = face_parts(model, person.appearance, topology.faces_in_model)
    colours = part_colours(person.appearance)
    reflect = np.array([mat.PART_REFLECTIVITY[BodyPart(i)] for i in range(len(BodyPart))])
    temps = part_temperatures(person.appearance, ambient_c)
    pattern = np.zeros(len(parts), dtype=np.int8)
    pattern[parts == BodyPart.TOP] = person.appearance.top_pattern
    pattern[parts == BodyPart.BOTTOM] = person.appearance.bottom_pattern
    return SceneObject(
        kind="person",
        vertices=vertices,
        faces=faces,
        face_albedo=colours[parts].astype(np.float32),
        face_reflectivity=reflect[parts].astype(np.float32),
        face_temperature_c=temps[parts].astype(np.float32),
        texture_scale_m=0.02,
        texture_strength=0.08,
        rest_vertices=rest,
        face_pattern=pattern,
        pattern_frequency=person.appearance.pattern_frequency,
        person_index=index,
    )


def surface_object(
    kind: str, vertices: np.ndarray, faces: np.ndarray, surface: Surface, lighting: Lighting, rng: np.random.Generator
) -> SceneObject:
    m = mat.SURFACES[surface]
    albedo = np.asarray(m.albedo_rgb) * rng.uniform(1 - m.albedo_jitter, 1 + m.albedo_jitter)
    if surface == Surface.VEHICLE:  # paint colour
        albedo = mat.CLOTHING_COLOURS[rng.integers(len(mat.CLOTHING_COLOURS))] * rng.uniform(0.7, 1.2)
    n = len(faces)
    heated = lighting.ambient_temperature_c + m.sun_heating_c * lighting.light_level * rng.uniform(0.5, 1.0)
    temperature = min(heated, max(mat.BACKGROUND_MAX_C, lighting.ambient_temperature_c))
    return SceneObject(
        kind=kind,
        vertices=np.asarray(vertices, np.float32),
        faces=np.asarray(faces, np.int32),
        face_albedo=np.tile(np.clip(albedo, 0.01, 0.95), (n, 1)).astype(np.float32),
        face_reflectivity=np.full(n, m.reflectivity, np.float32),
        face_temperature_c=np.full(n, temperature, np.float32),
        texture_scale_m=m.texture_scale_m,
        texture_strength=m.texture_strength,
    )


def ground_mesh() -> tuple[np.ndarray, np.ndarray]:
    s = GROUND_HALF_SIZE_M
    vertices = np.array([[-s, -s, 0.0], [s, -s, 0.0], [s, s, 0.0], [-s, s, 0.0]], np.float32)
    return vertices, np.array([[0, 1, 2], [0, 2, 3]], np.int32)


@dataclass
class Scene:
    """Everything the sensors see at one instant. objects[i] has object id i in ``ray_scene``."""

    people: list[PersonInScene]
    objects: list[SceneObject]
    lighting: Lighting
    occluders: list[OccluderMesh] = field(default_factory=list)

    @cached_property
    def ray_scene(self) -> RayScene:
        return RayScene([(o.vertices, o.faces) for o in self.objects], list(range(len(self.objects))))

    @cached_property
    def face_offsets(self) -> np.ndarray:
        """(num_objects + 1,) start of each object's faces in the concatenated face arrays."""
        return np.concatenate([[0], np.cumsum([len(o.faces) for o in self.objects])]).astype(np.int64)

    def concatenated(self, name: str) -> np.ndarray:
        """A per-face array of all objects, concatenated in object order."""
        return np.concatenate([getattr(o, name) for o in self.objects])

    @cached_property
    def face_albedo(self) -> np.ndarray:
        return self.concatenated("face_albedo")

    @cached_property
    def face_reflectivity(self) -> np.ndarray:
        return self.concatenated("face_reflectivity")

    @cached_property
    def face_temperature_c(self) -> np.ndarray:
        return self.concatenated("face_temperature_c")

    def person_object_id(self, person_index: int) -> int:
        return next(i for i, o in enumerate(self.objects) if o.person_index == person_index)


def build_background(
    occluders: list[OccluderMesh], ground: Surface, lighting: Lighting, rng: np.random.Generator
) -> list[SceneObject]:
    """The static objects: the ground, then the occluders (built once per scene or sequence)."""
    objects = [surface_object("ground", *ground_mesh(), ground, lighting, rng)]
    for occ in occluders:
        objects.append(surface_object("occluder", occ.vertices, occ.faces, occ.surface, lighting, rng))
    return objects


def build_scene(
    model: BodyModel,
    people: list[PersonInScene],
    background: list[SceneObject],
    lighting: Lighting,
    occluders: list[OccluderMesh] | None = None,
    topology: RenderTopology | None = None,
) -> Scene:
    """Scene objects: people first (object id = person index), then the background."""
    objects = [person_object(model, p, lighting.ambient_temperature_c, i, topology) for i, p in enumerate(people)]
    return Scene(people=people, objects=objects + list(background), lighting=lighting, occluders=list(occluders or []))
