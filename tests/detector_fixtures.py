"""Tiny real artifacts for the learned-detector tests: a few rendered frames, a model trained for
seconds, its ONNX export; and hand-placed full frames (a lying person, nobody)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from edgemesh.detect.learned import DetectorRig
from edgemesh_export.detector.config import DetectorNetConfig, DetectorTrainConfig
from edgemesh_export.detector.data import DetectorDataConfig, write_detector_data
from edgemesh_export.detector.export import DetectorExportOptions, export_detector
from edgemesh_export.detector.train import train_detector
from edgemesh_export.world.frame_render import render_frame
from edgemesh_export.world.materials import Surface
from edgemesh_export.world.people import place_person, sample_appearance, sample_betas, world_orientation
from edgemesh_export.world.posture import sample_posture
from edgemesh_export.world.rig import Rig, default_rig
from edgemesh_export.world.scene import PersonInScene, build_background, build_scene, sample_lighting

TINY_NET = DetectorNetConfig(stem_channels=(8, 8), stage_channels=(8, 8, 8), neck_channels=8, head_channels=8, top_k=16)
REPO = Path(__file__).resolve().parents[1]
DEFAULT_MODEL_DIR = REPO / "edgemesh" / "models" / "detector"


def tiny_data(folder: Path) -> Path:
    """8 frames: 4 train, 2 val (grid-resolution renders), 2 test (640x480 renders, with baselines)."""
    write_detector_data(folder, DetectorDataConfig(frames=8, val_fraction=0.25, test_fraction=0.25, shard_size=4,
                                                   workers=1, progress=False))
    return folder


def tiny_train_config(data: Path, epochs: int = 1) -> DetectorTrainConfig:
    return DetectorTrainConfig(data_dir=str(data), epochs=epochs, batch_size=2, warmup_steps=1, threads=1,
                               eval_every=100, model=TINY_NET)


def tiny_export(data: Path, run: Path, out: Path, subsets: str = "rgb,rgb+lidar+ir") -> Path:
    ckpt = train_detector(tiny_train_config(data), run)
    return export_detector(DetectorExportOptions(checkpoint=ckpt, out_dir=out, calibration_dir=data,
                                                 calibration_frames=2, subsets=subsets, measure_latency=False))


def rig_of(rig: Rig) -> DetectorRig:
    return DetectorRig(rig.rgb.K, rig.rgb.hw, rig.T_lidar_to_cam, rig.ir.K, rig.T_rgb_to_ir)


def placed_frame(model, postures_at: list[tuple[str, float, float, float]], night: bool, seed: int = 0):
    """A full 640x480 frame of the default rig with people (posture, x ahead m, y left m, yaw) on dirt."""
    rng = np.random.default_rng(seed)
    rig = default_rig()
    people = []
    for posture, x, y, yaw in postures_at:
        pose, root = sample_posture(posture, rng)
        body = place_person(model, sample_betas(rng, 10), pose, world_orientation(root, yaw), np.array([x, y]))
        people.append(PersonInScene(sample_appearance(rng), body, posture))
    lighting = sample_lighting(rng, night)
    background = build_background([], Surface.GROUND_DIRT, lighting, rng)
    scene = build_scene(model, people, background, lighting, [])
    return render_frame(model, scene, rig, rng), rig


def lying_and_standing_at_night():
    """A night frame with a supine person at 12 m and a standing one at 9 m, its sensors by the learned
    detector's argument names, and the committed detector (FP32) on its rig: (rendered, rig, sensors, detector)."""
    from edgemesh.body import load_body_model
    from edgemesh.detect.learned import LearnedDetector

    rendered, rig = placed_frame(load_body_model(), [("lying_supine", 12.0, 0.5, 0.4), ("standing", 9.0, -1.5, 1.0)],
                                 night=True)
    sensors = {"rgb": rendered.rgb.image, "points": rendered.lidar.points, "ir": rendered.ir.image}
    return rendered, rig, sensors, LearnedDetector.from_manifest(DEFAULT_MODEL_DIR, rig_of(rig), precision="fp32")
