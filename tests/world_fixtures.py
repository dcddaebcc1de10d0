"""Small hand-placed scenes for the world tests (real body model, real Embree scenes)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from edgemesh.body import load_body_model
from edgemesh_export.world import occluders
from edgemesh_export.world.materials import Surface
from edgemesh_export.world.people import place_person, sample_appearance, world_orientation
from edgemesh_export.world.posture import sample_posture
from edgemesh_export.world.rig import default_rig
from edgemesh_export.world.scene import PersonInScene, Scene, build_background, build_scene, sample_lighting

# (posture, x metres ahead, y metres to the left, yaw) of the fixture's people
PEOPLE = (("standing", 6.0, 0.8, 0.3), ("walking", 9.0, -1.5, 2.0), ("lying_supine", 12.0, 2.5, 1.0), ("sitting", 18.0, 4.0, 0.0))


@lru_cache(maxsize=1)
def body_model():
    return load_body_model()


def placed_people(model, placements, rng) -> list:
    """PersonInScene per (posture, x, y, yaw): a sampled pose and appearance, betas clipped to +-2."""
    people = []
    for posture, x, y, yaw in placements:
        pose, root = sample_posture(posture, rng)
        body = place_person(model, np.clip(rng.standard_normal(10), -2, 2).astype(np.float32), pose,
                            world_orientation(root, yaw), np.array([x, y]))
        people.append(PersonInScene(sample_appearance(rng), body, posture))
    return people


def fixture_scene(night: bool = False, beams: int = 64, azimuth_steps: int = 1024) -> tuple[Scene, object]:
    """Four people at 6-20 m, a crate half hiding the walker; day or night. Returns (scene, rig)."""
    model = body_model()
    rng = np.random.default_rng(11)
    rig = default_rig(beams=beams, azimuth_steps=azimuth_steps)
    people = placed_people(model, PEOPLE, rng)
    crate = occluders.crate(rng, np.array([5.0, -0.85]), 0.2)
    lighting = sample_lighting(rng, night)
    background = build_background([crate], Surface.GROUND_DIRT, lighting, rng)
    return build_scene(model, people, background, lighting, [crate]), rig
