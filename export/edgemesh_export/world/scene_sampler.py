"""Random static scenes: 1-6 people on the ground in front of the robot, occluders, light."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh_export.world import occluders as occ
from edgemesh_export.world.materials import GROUND_SURFACES
from edgemesh_export.world.people import place_person, sample_appearance, sample_betas, world_orientation
from edgemesh_export.world.posture import POSTURES, sample_posture
from edgemesh_export.world.render_mesh import RenderTopology
from edgemesh_export.world.rig import Rig
from edgemesh_export.world.scene import PersonInScene, Scene, build_background, build_scene, sample_lighting

DEFAULT_POSTURE_WEIGHTS = {
    "standing": 0.14, "walking": 0.14, "sitting": 0.14, "lying_supine": 0.12,
    "lying_prone": 0.11, "lying_side": 0.11, "kneeling": 0.11, "arms_raised": 0.13,
}


@dataclass(frozen=True)
class SceneConfig:
    """How random scenes are drawn."""

    people_range: tuple[int, int] = (1, 6)  # inclusive
    distance_range_m: tuple[float, float] = (2.0, 25.0)  # sensor head to person
    bearing_margin_deg: float = 4.0  # people stand within the RGB field of view widened by this
    occluder_range: tuple[int, int] = (0, 5)  # near occluders per scene, inclusive
    occluder_on_sightline_prob: float = 0.6  # an occluder goes between the robot and a person
    building_range: tuple[int, int] = (0, 3)  # distant background blocks, inclusive
    night_prob: float = 0.5
    person_clearance_m: float = 0.1  # smallest gap between two footprints (no interpenetration)
    placement_tries: int = 30  # attempts per person or occluder before giving up on it
    posture_weights: dict[str, float] = field(default_factory=lambda: dict(DEFAULT_POSTURE_WEIGHTS))
    arm_height_range_m: tuple[float, float] = (0.9, 1.3)  # Spot's arm head height
    arm_pitch_down_range_deg: tuple[float, float] = (0.0, 18.0)


def _footprint(vertices: np.ndarray) -> tuple[np.ndarray, float]:
    lo, hi = vertices[:, :2].min(0), vertices[:, :2].max(0)
    center = 0.5 * (lo + hi)
    return center, float(np.linalg.norm(vertices[:, :2] - center, axis=1).max())


def _clear(center: np.ndarray, radius: float, taken: list[tuple[np.ndarray, float]], gap: float) -> bool:
    return all(np.linalg.norm(center - c) > radius + r + gap for c, r in taken)


def _polar(rng: np.random.Generator, rig: Rig, distance_m: float, margin_deg: float) -> np.ndarray:
    hfov = 2 * np.degrees(np.arctan(rig.rgb.width / 2 / rig.rgb.K[0, 0]))
    bearing = np.radians(rng.uniform(-hfov / 2 - margin_deg, hfov / 2 + margin_deg))
    head = rig.rgb.T_world_from_cam[:2, 3]
    return head + distance_m * np.array([np.cos(bearing), np.sin(bearing)])


def sample_person(
    model: BodyModel,
    rng: np.random.Generator,
    rig: Rig,
    config: SceneConfig,
    posture: str | None = None,
    vertex_index: np.ndarray | None = None,
) -> PersonInScene:
    names = list(config.posture_weights)
    weights = np.array([config.posture_weights[n] for n in names], dtype=np.float64)
    posture = posture or str(rng.choice(names, p=weights / weights.sum()))
    body_pose, root = sample_posture(posture, rng)
    position = _polar(rng, rig, rng.uniform(*config.distance_range_m), config.bearing_margin_deg)
    body = place_person(
        model, sample_betas(rng, 10), body_pose, world_orientation(root, rng.uniform(0, 2 * np.pi)), position,
        vertex_index=vertex_index,
    )
    return PersonInScene(appearance=sample_appearance(rng), body=body, posture=posture)


def _sample_occluders(rng, rig, config, taken) -> list[occ.OccluderMesh]:
    kinds = list(occ.OCCLUDER_WEIGHTS)
    p = np.array([occ.OCCLUDER_WEIGHTS[k] for k in kinds])
    people = list(taken)
    out = []
    for _ in range(int(rng.integers(config.occluder_range[0], config.occluder_range[1] + 1))):
        for _try in range(config.placement_tries):
            kind = str(rng.choice(kinds, p=p / p.sum()))
            if people and rng.random() < config.occluder_on_sightline_prob:
                target, _ = people[int(rng.integers(len(people)))]
                head = rig.rgb.T_world_from_cam[:2, 3]
                ray = target - head
                side = np.array([-ray[1], ray[0]]) / max(np.linalg.norm(ray), 1e-6)
                center = head + ray * rng.uniform(0.3, 0.85) + side * rng.normal(0, 0.6)
            else:
                center = _polar(rng, rig, rng.uniform(3.0, 30.0), 15.0)
            mesh = occ.BUILDERS[kind](rng, center, rng.uniform(0, 2 * np.pi))
            if np.linalg.norm(center - rig.rgb.T_world_from_cam[:2, 3]) > mesh.radius_m + 1.0 and _clear(
                mesh.center_xy, mesh.radius_m, taken, config.person_clearance_m
            ):
                out.append(mesh)
                taken.append((mesh.center_xy, mesh.radius_m))
                break
    for _ in range(int(rng.integers(config.building_range[0], config.building_range[1] + 1))):
        center = _polar(rng, rig, rng.uniform(32.0, 55.0), 25.0)
        out.append(occ.building(rng, center, rng.uniform(0, 2 * np.pi)))
    return out


def sample_rig_pose(rng: np.random.Generator, rig: Rig, config: SceneConfig) -> Rig:
    """The arm at a random height and pitch (the cameras move with it, the LiDAR stays)."""
    return rig.with_arm(rng.uniform(*config.arm_height_range_m), np.radians(rng.uniform(*config.arm_pitch_down_range_deg)))


def sample_scene(
    model: BodyModel,
    rng: np.random.Generator,
    rig: Rig,
    config: SceneConfig = SceneConfig(),
    night: bool | None = None,
    topology: RenderTopology | None = None,
) -> Scene:
    """A random static scene in front of ``rig``. ``night`` None draws it with ``config.night_prob``;
    ``topology`` renders people with a lighter mesh (training samples)."""
    night = bool(rng.random() < config.night_prob) if night is None else night
    lighting = sample_lighting(rng, night)
    people, taken = [], []
    for _ in range(int(rng.integers(config.people_range[0], config.people_range[1] + 1))):
        for _try in range(config.placement_tries):
            person = sample_person(model, rng, rig, config, vertex_index=None if topology is None else topology.vertex_index)
            center, radius = _footprint(person.body.vertices)
            if _clear(center, radius, taken, config.person_clearance_m):
                people.append(person)
                taken.append((center, radius))
                break
    occluders = _sample_occluders(rng, rig, config, taken)
    ground = GROUND_SURFACES[int(rng.integers(len(GROUND_SURFACES)))]
    background = build_background(occluders, ground, lighting, rng)
    return build_scene(model, people, background, lighting, occluders, topology)


__all__ = ["POSTURES", "SceneConfig", "sample_person", "sample_rig_pose", "sample_scene"]
