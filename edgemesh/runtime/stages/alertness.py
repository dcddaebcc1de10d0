"""Stage 8: motor alertness (thesis Algorithm 2) per track, updated as its meshes arrive.

One ``MotorAlertnessTracker`` per track id; its verdict is ``not_testable`` until the track
has enough 1-FPS samples. Frames on which a nearer person covers the person's box
(``occluded_by_nearer``, ``alertness.occluded_fraction``) are not fed to it: they count as a
dropout, so no movement is read across them. Trackers of tracks the tracker has deleted are
dropped (their last verdict lives on in the triage report).
"""

from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from edgemesh.alertness.motor import MotorAlertnessConfig
from edgemesh.alertness.tracker import MotorAlertnessTracker
from edgemesh.detect.types import cover_matrix


def occluded_by_nearer(box_xyxy: np.ndarray, depth_m: np.ndarray, fraction: float) -> np.ndarray:
    """(P,) True where a nearer person's box covers at least ``fraction`` of the person's box.

    ``box_xyxy`` (P,4) in one image's pixels; ``depth_m`` (P,) camera depth, NaN unknown. Nearer:
    the smaller depth where both are known, else the lower box bottom (people on the ground: lower
    in the image is nearer the camera)."""
    boxes = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    depth = np.asarray(depth_m, np.float64).reshape(len(boxes))
    if len(boxes) < 2:
        return np.zeros(len(boxes), bool)
    cover = cover_matrix(boxes, boxes)  # row: the covered person, column: the other
    both = np.isfinite(depth)[:, None] & np.isfinite(depth)[None]
    nearer = np.where(both, depth[None] < depth[:, None], boxes[None, :, 3] > boxes[:, None, 3])
    np.fill_diagonal(nearer, False)
    return ((cover >= fraction) & nearer).any(axis=1)


class AlertnessBook:
    """``update(track_id, timestamp_s, rotmat (24,3,3)) -> result dict``; ``forget(alive_ids)``."""

    def __init__(self, config: MotorAlertnessConfig) -> None:
        self.config = config
        self.trackers: dict[int, MotorAlertnessTracker] = {}
        # Set to {} to keep every accepted update, track id -> [(time s, rotmat copy)]: what
        # `edgemesh triage-score --calibrate` replays at other thresholds (edgemesh/alertness/calibrate.py).
        self.log: dict[int, list[tuple[float, np.ndarray]]] | None = None

    def update(self, track_id: int, timestamp_s: float, rotmat: np.ndarray) -> dict[str, Any]:
        tracker = self.trackers.setdefault(int(track_id), MotorAlertnessTracker(self.config))
        tracker.update(timestamp_s, rotmat)  # raises on a bad frame: then nothing is logged either
        if self.log is not None:
            self.log.setdefault(int(track_id), []).append((float(timestamp_s), np.array(rotmat)))
        return tracker.result().to_dict()

    def current(self, track_id: int) -> dict[str, Any] | None:
        """The verdict of a track without a new frame (None: never had a mesh)."""
        tracker = self.trackers.get(int(track_id))
        return None if tracker is None else tracker.result().to_dict()

    def forget(self, alive_ids: Iterable[int]) -> None:
        alive = {int(i) for i in alive_ids}
        for track_id in [t for t in self.trackers if t not in alive]:
            del self.trackers[track_id]
