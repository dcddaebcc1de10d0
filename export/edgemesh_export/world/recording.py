"""Write synthetic recordings in the edgemesh recording format (docs/recording_format.md).

A recording is a static background and rig with casualties moving by ``sequence``; each
frame is posed at its time, rendered through the rig and written with its ground truth.
Every random draw comes from ``seed`` (scene draws and per-frame noise on separate
streams), so the same config gives the same bytes. The reader is ``edgemesh.io.recording``.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np
import yaml
from scipy.spatial.transform import Rotation
from threadpoolctl import threadpool_limits
from tqdm import tqdm

from edgemesh.body.model import BodyModel
from edgemesh_export.world import occluders as occ
from edgemesh_export.world.camera_render import NOISELESS_RGB, RgbSensor
from edgemesh_export.world.frame_render import SENSORS, render_frame
from edgemesh_export.world.materials import GROUND_SURFACES
from edgemesh_export.world.people import ground_height, place_person, sample_appearance, sample_betas, world_orientation
from edgemesh_export.world.posture import euler_to_axis_angle
from edgemesh_export.world.rig import Rig, calibration_dict, default_rig
from edgemesh_export.world.scene import PersonInScene, build_background, build_scene, sample_lighting
from edgemesh_export.world.sequence import MOTOR_LABELS, CasualtyMotion, sample_casualty

FORMAT_VERSION = 1
PNG_COMPRESSION = 9  # smallest files; decoding speed does not depend on the level


@dataclass(frozen=True)
class RecordingConfig:
    frames: int = 50
    rate_hz: float = 10.0
    people: int = 2
    seed: int = 0
    night: bool = False
    beams: int = 128
    azimuth_steps: int = 1024
    motor_labels: tuple[str, ...] | None = None  # one per person; None cycles normal, absent, abnormal
    activities: tuple[str | None, ...] | None = None  # one per person (None: drawn for the label)
    postures: tuple[str | None, ...] | None = None
    distance_range_m: tuple[float, float] = (5.0, 14.0)  # casualty centres from the sensor head
    occluder_range: tuple[int, int] = (0, 3)
    missing: tuple[tuple[str, int, int], ...] = ()  # (sensor, first frame, last frame) with no data
    missing_prob: float = 0.0  # per sensor and frame: random failures on top of ``missing``
    timestamp_jitter_s: float = 0.002  # 1-sigma clock jitter per sensor stamp
    start_time_s: float = 0.1  # stamp of frame 0: keeps stamps positive despite offsets and jitter
    sensor_offsets_s: tuple[tuple[str, float], ...] = (("rgb", 0.0), ("lidar", -0.011), ("ir", 0.007))
    lidar_max_range_m: float | None = None  # None: the rig's own
    lidar_sector_deg: float | None = None  # keep only returns within +-this of straight ahead (demo size)
    rgb_noise: bool = True  # False: a noiseless RGB sensor (PNG size; the shipped demo)
    progress: bool = True


def _rng(seed: int, *stream: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=tuple(stream)))


def _labels(config: RecordingConfig) -> list[str]:
    if config.motor_labels is not None:
        if len(config.motor_labels) != config.people:
            raise ValueError(f"motor_labels: expected {config.people} (one per person), got {len(config.motor_labels)}")
        return list(config.motor_labels)
    cycle = ("normal", "absent", "abnormal")
    return [cycle[i % 3] for i in range(config.people)]


OCCLUDER_TRIES = 30  # placements tried per occluder before it is left out
CASUALTY_TRIES = 50  # placements tried per casualty for a spot clear of the others


def _keep_clear_m(motion: CasualtyMotion) -> float:
    """Free radius around a casualty's centre: a walker's whole circle, else a lying body."""
    return (motion.params["radius"] + 1.0) if motion.activity == "walking" else 1.3


def _place_casualties(rng: np.random.Generator, rig: Rig, config: RecordingConfig, duration_s: float) -> list[CasualtyMotion]:
    """Casualties in front of the rig, each clear of the others' space (a walker's whole circle)."""
    hfov = 2 * np.arctan(rig.rgb.width / 2 / rig.rgb.K[0, 0])
    labels = _labels(config)
    motions: list[CasualtyMotion] = []
    for i in range(config.people):
        act = None if config.activities is None else config.activities[i]
        post = None if config.postures is None else config.postures[i]
        for _try in range(CASUALTY_TRIES):
            d = rng.uniform(*config.distance_range_m)
            b = rng.uniform(-0.3 * hfov, 0.3 * hfov)
            centre = rig.rgb.T_world_from_cam[:2, 3] + d * np.array([np.cos(b), np.sin(b)])
            motion = sample_casualty(rng, labels[i], centre, duration_s, act, post)
            if all(np.linalg.norm(centre - m.center_xy) > _keep_clear_m(m) + _keep_clear_m(motion) for m in motions):
                break
        motions.append(motion)  # the last try if none was clear: crowded configs still run
    return motions


class SequenceWorld:
    """The static part of a recording (rig, light, background, who is who) and its motions."""

    def __init__(self, model: BodyModel, config: RecordingConfig, rig: Rig | None = None) -> None:
        self.model, self.config = model, config
        self.rig = rig or default_rig(config.beams, config.azimuth_steps)
        rng = _rng(config.seed, 0)
        self.lighting = sample_lighting(rng, config.night)
        self.motions = _place_casualties(rng, self.rig, config, config.frames / config.rate_hz)
        self.appearances = [sample_appearance(rng) for _ in self.motions]
        self.betas = [sample_betas(rng) for _ in self.motions]
        self.heights = [self._rest_height(i) for i in range(len(self.motions))]
        kinds = list(occ.OCCLUDER_WEIGHTS)
        occluders = []
        for _ in range(int(rng.integers(config.occluder_range[0], config.occluder_range[1] + 1))):
            for _try in range(OCCLUDER_TRIES):
                centre = self.motions[int(rng.integers(len(self.motions)))].center_xy
                spot = centre * rng.uniform(0.35, 0.75) + rng.normal(0, 1.0, 2)  # between robot and a casualty
                mesh = occ.BUILDERS[str(rng.choice(kinds))](rng, spot, rng.uniform(0, 2 * np.pi))
                if np.linalg.norm(spot) > mesh.radius_m + 1.5 and all(
                    np.linalg.norm(mesh.center_xy - m.center_xy) > mesh.radius_m + _keep_clear_m(m) for m in self.motions
                ):
                    occluders.append(mesh)
                    break
        self.occluders = occluders
        ground = GROUND_SURFACES[int(rng.integers(len(GROUND_SURFACES)))]
        self.background = build_background(occluders, ground, self.lighting, rng)

    def _rest_height(self, i: int) -> float:
        state = self.motions[i].state_at(0.0)
        R = world_orientation(Rotation.from_euler("XYZ", state.root_euler_deg, degrees=True).as_matrix(), state.yaw_rad)
        return ground_height(self.model, self.betas[i], euler_to_axis_angle(state.body_euler_deg), R)

    def scene_at(self, t: float):
        people = []
        for i, motion in enumerate(self.motions):
            state = motion.state_at(t)
            R = world_orientation(Rotation.from_euler("XYZ", state.root_euler_deg, degrees=True).as_matrix(), state.yaw_rad)
            body = place_person(
                self.model, self.betas[i], euler_to_axis_angle(state.body_euler_deg), R, state.position_xy,
                on_ground=True, height_m=None if state.on_ground else self.heights[i],
            )
            people.append(PersonInScene(self.appearances[i], body, motion.posture, motion.motor_label))
        return build_scene(self.model, people, self.background, self.lighting, self.occluders)


def _availability(config: RecordingConfig, frame: int, rng: np.random.Generator) -> dict[str, bool]:
    available = {s: bool(rng.random() >= config.missing_prob) for s in SENSORS}
    for sensor, first, last in config.missing:
        if sensor not in SENSORS:
            raise ValueError(f"missing: expected a sensor in {SENSORS}, got {sensor!r}")
        if first <= frame <= last:
            available[sensor] = False
    return available


def _write_png(path: Path, image: np.ndarray) -> None:
    if image.ndim == 3:
        image = cv2.cvtColor(image, cv2.COLOR_RGB2BGR)
    ok, data = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, PNG_COMPRESSION])
    if not ok:
        raise RuntimeError(f"PNG encoding failed for {path}")
    path.write_bytes(data.tobytes())


def _lidar_points(scan, config: RecordingConfig) -> np.ndarray:
    points = scan.points
    keep = np.ones(len(points), dtype=bool)
    rng_m = np.linalg.norm(points[:, :3], axis=1)
    if config.lidar_max_range_m is not None:
        keep &= rng_m <= config.lidar_max_range_m
    if config.lidar_sector_deg is not None:
        keep &= np.abs(np.degrees(np.arctan2(points[:, 1], points[:, 0]))) <= config.lidar_sector_deg
    return np.ascontiguousarray(points[keep], dtype="<f4")


def write_recording(out_dir: str | Path, model: BodyModel, config: RecordingConfig = RecordingConfig()) -> Path:
    """Write a recording folder; returns its path. Existing frame files are overwritten."""
    with threadpool_limits(limits=1):  # small matrices: one BLAS thread is faster on a busy machine
        return _write_recording(Path(out_dir), model, config)


def _write_recording(out: Path, model: BodyModel, config: RecordingConfig) -> Path:
    for sub in SENSORS:
        (out / sub).mkdir(parents=True, exist_ok=True)
        for stale in list((out / sub).glob("[0-9]" * 6 + ".*")):  # frames of an earlier recording here
            stale.unlink()
    world = SequenceWorld(model, config)
    (out / "calibration.yaml").write_text(yaml.safe_dump(calibration_dict(world.rig), sort_keys=False))
    offsets = dict(config.sensor_offsets_s)
    stamps_lines, gt_lines = [], []
    for k in tqdm(range(config.frames), desc="world frames", disable=not config.progress):
        t = k / config.rate_hz  # scene time; stamps add start_time_s
        stamp = config.start_time_s + t
        frame_rng = _rng(config.seed, 1, k)
        available = _availability(config, k, frame_rng)
        scene = world.scene_at(t)
        sensor = RgbSensor() if config.rgb_noise else NOISELESS_RGB
        frame = render_frame(model, scene, world.rig, frame_rng, available, rgb_sensor=sensor)
        name = f"{k:06d}"
        if frame.rgb is not None:
            _write_png(out / "rgb" / f"{name}.png", frame.rgb.image)
        if frame.ir is not None:
            _write_png(out / "ir" / f"{name}.png", frame.ir.image)
        if frame.lidar is not None:
            (out / "lidar" / f"{name}.bin").write_bytes(_lidar_points(frame.lidar, config).tobytes())
        jitter = frame_rng.normal(0.0, config.timestamp_jitter_s, size=len(SENSORS))
        stamps = {"frame": k}
        for s, j in zip(SENSORS, jitter):
            stamps[s] = round(stamp + offsets.get(s, 0.0) + float(j), 6) if available[s] else None
        stamps_lines.append(json.dumps(stamps))
        gt_lines.append(json.dumps({"frame": k, "timestamp_s": round(stamp, 6), "night": scene.lighting.night,
                                    "available": available, "people": frame.people}, separators=(",", ":")))
    (out / "timestamps.jsonl").write_text("\n".join(stamps_lines) + "\n")
    (out / "gt.jsonl").write_text("\n".join(gt_lines) + "\n")
    meta = {
        "format": "edgemesh-recording",
        "version": FORMAT_VERSION,
        "frames": config.frames,
        "rate_hz": config.rate_hz,
        "generator": "edgemesh world",
        "seed": config.seed,
        "night": config.night,
        "casualties": [
            {"id": i, "motor_label": m.motor_label, "activity": m.activity, "posture": m.posture}
            for i, m in enumerate(world.motions)
        ],
        "config": {k: v for k, v in asdict(config).items() if k != "progress"},
    }
    (out / "recording.yaml").write_text(yaml.safe_dump(_plain(meta), sort_keys=False))
    return out


def _plain(value):
    """Tuples to lists so yaml.safe_dump writes plain YAML."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


__all__ = ["MOTOR_LABELS", "RecordingConfig", "SequenceWorld", "write_recording"]
