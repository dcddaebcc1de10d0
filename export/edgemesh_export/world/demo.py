"""The demo recording shipped in ``edgemesh/data/demo`` (the runtime's default run).

Ten seconds at 10 Hz of two casualties, one walking (motor: normal) and one lying still
(motor: absent), with the LiDAR giving no data for 20 frames in the middle. To stay under
20 MB (18.8 MB) the demo's RGB camera is noiseless (sensor noise does not compress) and its
LiDAR uses 384 azimuth steps, keeps returns within +-40 degrees of straight ahead (the cameras
see +-35) and within 25 m. Regenerate with ``edgemesh world demo``.
"""

from __future__ import annotations

from pathlib import Path

from edgemesh_export.world.recording import RecordingConfig

DEMO_CONFIG = RecordingConfig(
    frames=100,
    rate_hz=10.0,
    people=2,
    seed=2025,
    night=False,
    beams=128,
    azimuth_steps=384,
    motor_labels=("normal", "absent"),
    activities=("walking", "still"),
    postures=("walking", "lying_supine"),
    distance_range_m=(6.0, 11.0),
    occluder_range=(1, 2),
    missing=(("lidar", 40, 59),),
    lidar_max_range_m=25.0,
    lidar_sector_deg=40.0,
    rgb_noise=False,
    progress=True,
)


def default_demo_dir() -> Path:
    """``edgemesh/data/demo`` inside the installed (editable) package."""
    import edgemesh

    return Path(edgemesh.__file__).resolve().parent / "data" / "demo"
