"""Render one instant of a scene through the whole rig, with its ground truth."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.body.model import BodyModel
from edgemesh_export.world.camera_render import CameraImage, RgbSensor, View, render_ir, render_rgb
from edgemesh_export.world.groundtruth import person_truth
from edgemesh_export.world.lidar_scan import LidarScan, scan_lidar
from edgemesh_export.world.rig import Rig
from edgemesh_export.world.scene import Scene

SENSORS: tuple[str, ...] = ("rgb", "lidar", "ir")


def rig_views(rig: Rig) -> dict[str, View]:
    return {
        "rgb": View(rig.rgb.K, rig.rgb.T_world_from_cam, rig.rgb.hw),
        "ir": View(rig.ir.K, rig.ir.T_world_from_cam, rig.ir.hw),
    }


@dataclass(frozen=True)
class RenderedFrame:
    """Sensor data (None where the sensor gave nothing) and per-person ground truth."""

    rgb: CameraImage | None
    ir: CameraImage | None
    lidar: LidarScan | None
    people: list[dict]


def render_frame(
    model: BodyModel,
    scene: Scene,
    rig: Rig,
    rng: np.random.Generator,
    available: dict[str, bool] | None = None,
    person_ids: list[int] | None = None,
    lidar_noise: bool = True,
    rgb_sensor: RgbSensor = RgbSensor(),
) -> RenderedFrame:
    """All sensors that are ``available`` (default all), then the ground truth of every person.

    Visibility is measured in every camera even when its frame is dropped (the truth exists,
    the data does not): a missing camera is rendered for the truth and not returned.
    """
    available = {s: True for s in SENSORS} | dict(available or {})
    views = rig_views(rig)
    rgb = render_rgb(scene, views["rgb"], rng, sensor=rgb_sensor)
    ir = render_ir(scene, views["ir"], rng)
    scan = scan_lidar(scene, rig.lidar, rng, noise=lidar_noise)
    maps = {"rgb": rgb.object_id, "ir": ir.object_id}
    people = [
        person_truth(model, scene, i, views, maps, scan, None if person_ids is None else person_ids[i])
        for i in range(len(scene.people))
    ]
    for record in people:
        if not available["lidar"]:
            record["lidar_point_count"] = 0
    return RenderedFrame(
        rgb=rgb if available["rgb"] else None,
        ir=ir if available["ir"] else None,
        lidar=scan if available["lidar"] else None,
        people=people,
    )
