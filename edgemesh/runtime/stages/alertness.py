"""Stage 8: motor alertness (thesis Algorithm 2) per track, updated as its meshes arrive.

One ``MotorAlertnessTracker`` per track id; its verdict is ``not_testable`` until the track
has enough 1-FPS samples. Trackers of tracks the tracker has deleted are dropped (their last
verdict lives on in the triage report).
"""

from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from edgemesh.alertness.motor import MotorAlertnessConfig
from edgemesh.alertness.tracker import MotorAlertnessTracker


class AlertnessBook:
    """``update(track_id, timestamp_s, rotmat (24,3,3)) -> result dict``; ``forget(alive_ids)``."""

    def __init__(self, config: MotorAlertnessConfig) -> None:
        self.config = config
        self.trackers: dict[int, MotorAlertnessTracker] = {}

    def update(self, track_id: int, timestamp_s: float, rotmat: np.ndarray) -> dict[str, Any]:
        tracker = self.trackers.setdefault(int(track_id), MotorAlertnessTracker(self.config))
        tracker.update(timestamp_s, rotmat)
        return tracker.result().to_dict()

    def current(self, track_id: int) -> dict[str, Any] | None:
        """The verdict of a track without a new frame (None: never had a mesh)."""
        tracker = self.trackers.get(int(track_id))
        return None if tracker is None else tracker.result().to_dict()

    def forget(self, alive_ids: Iterable[int]) -> None:
        alive = {int(i) for i in alive_ids}
        for track_id in [t for t in self.trackers if t not in alive]:
            del self.trackers[track_id]
