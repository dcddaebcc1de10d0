"""The per-track root flip guard (edgemesh.track.root_guard) and its place in the pipeline's output."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from edgemesh.body.rotations import geodesic_angle
from edgemesh.track.root_guard import RootFlipGuard

DEMO = Path(__file__).resolve().parents[1] / "edgemesh" / "data" / "demo"


def _yaw(deg: float) -> np.ndarray:
    a = np.radians(deg)
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]], np.float32)


def _pose(yaw_deg: float) -> np.ndarray:
    rot = np.tile(np.eye(3, dtype=np.float32), (1, 24, 1, 1))
    rot[0, 0] = _yaw(yaw_deg)
    rot[0, 5] = _yaw(30.0)  # a bent limb the guard must leave alone
    return rot


def _run(guard: RootFlipGuard, yaws: list[float], track: int = 7) -> tuple[list[float], list[bool]]:
    out, held = [], []
    for y in yaws:
        rot = _pose(y)
        h = guard(np.array([track]), rot, np.array([True]))
        out.append(float(np.degrees(geodesic_angle(_yaw(0.0), rot[0, 0]))))
        held.append(bool(h[0]))
        np.testing.assert_allclose(rot[0, 5], _yaw(30.0))
    return out, held


def test_a_single_frame_flip_is_held_and_a_lasting_turn_is_accepted():
    guard = RootFlipGuard(max_turn_deg=90.0, confirm_frames=3)
    yaws = [0, 5, 180, 10, 178, 179, 181, 182]  # two one-frame flips, then a heading that lasts
    got, held = _run(guard, yaws)
    assert held == [False, False, True, False, True, True, False, False]
    assert got[2] == pytest.approx(5.0, abs=1e-3) and got[4] == pytest.approx(10.0, abs=1e-3)  # the accepted root
    assert got[6] == pytest.approx(179.0, abs=1e-3)  # third frame of the new heading: accepted


def test_slow_turns_pass_and_zero_turns_the_guard_off():
    guard = RootFlipGuard(90.0, 3)
    _, held = _run(guard, [0, 40, 80, 120, 160, 200])  # 40 deg a frame: a real turn, never held
    assert not any(held)
    off = RootFlipGuard(0.0, 3)
    got, held = _run(off, [0, 180, 0])
    assert not any(held) and got[1] == pytest.approx(180.0, abs=1e-3)


def test_tracks_are_separate_and_forgotten():
    guard = RootFlipGuard(90.0, 3)
    _run(guard, [0], track=1)
    _, held = _run(guard, [180], track=2)  # a new track accepts its first root
    assert held == [False]
    guard.forget([2])
    _, held = _run(guard, [180], track=1)  # track 1 was forgotten: its next root is its first
    assert held == [False]
    with pytest.raises(ValueError, match="root flip guard"):
        RootFlipGuard(-1.0, 3)


def _root_jumps(results) -> tuple[int, int]:
    """Over a run's results: (consecutive-frame root turns > 90 deg summed over tracks, frames held)."""
    last, jumps, held = {}, 0, 0
    for r in results:
        for p in r.persons:
            if p.pose_rotmat is None:
                continue
            held += p.root_held
            if p.track_id in last and geodesic_angle(last[p.track_id], p.pose_rotmat[0]) > np.pi / 2:
                jumps += 1
            last[p.track_id] = p.pose_rotmat[0]
    return jumps, held


def test_the_demos_headings_flip_less_with_the_guard():
    import dataclasses

    from edgemesh.modality import Modality
    from edgemesh.runtime.config import load_runtime_config
    from edgemesh.runtime.pipeline import Pipeline
    from edgemesh.runtime.results import PersonResult
    from edgemesh.runtime.sources import RecordingSource

    # RGB and LiDAR alone, as the profile runs them: the demo's tracks turn their root by more than 90 deg
    # between frames 28 times with the guard off and 6 with it on (session 25's detector; session 4's: 41 and
    # 4). With all three sensors the headings do not flip on the demo, nor, since session 25's detector,
    # without the box refiner: nothing to hold there.
    source = RecordingSource(DEMO, (Modality.RGB, Modality.LIDAR))
    frames = [source[i] for i in range(len(source))]
    on = load_runtime_config("cpu-2core")
    off = dataclasses.replace(on, mesh=dataclasses.replace(on.mesh, root_flip_max_turn_deg=0.0))
    runs = {}
    for name, cfg in (("on", on), ("off", off)):
        pipe = Pipeline(cfg, source.calibration)
        runs[name] = [pipe.process(f) for f in frames]
    jumps_on, held_on = _root_jumps(runs["on"])
    jumps_off, held_off = _root_jumps(runs["off"])
    assert held_off == 0 and held_on > 0
    assert jumps_on < jumps_off  # the model's heading bin flips; the guard holds most of them back
    person = next(p for r in runs["on"] for p in r.persons if p.root_held)
    assert PersonResult.from_dict(person.to_dict()).root_held
