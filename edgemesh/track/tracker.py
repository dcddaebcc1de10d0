"""Multi-person tracker over image boxes (and LiDAR centroids when present).

- Motion: constant velocity per track, filtered with an alpha-beta filter (the steady-state
  Kalman filter of that model: one gain for position, one for velocity), in pixels for the
  box centre and in metres for the 3D centroid; box size is smoothed, not extrapolated.
- Matching: cost ``1 - IoU + centre_weight * centre distance / predicted box diagonal``,
  gated (IoU >= ``min_iou`` or centre distance <= ``max_centre_distance`` diagonals, and the
  centroids within ``max_distance_3d_m`` where both exist, and width and height within
  ``max_size_ratio`` of the track's), solved exactly by the Hungarian
  method (``edgemesh.track.assignment``) in two rounds, as DeepSORT's matching cascade does:
  confirmed and lost tracks first, then tentative tracks on the detections left. A tentative
  track born of a second box on a person thus cannot take that person's detection from the
  person's own track.
- States: ``tentative`` until ``min_hits`` matches (deleted on its first miss), then
  ``confirmed``; a missed confirmed track is ``lost`` and keeps its id while it is unseen for
  at most ``max_age_s`` seconds and ``max_age_frames`` updates (occlusions, sensor dropouts).
- A centroid not measured for ``max_centroid_age_s`` (LiDAR gone) is forgotten: the 3D gate
  stops judging matches on a stale extrapolation, and the next LiDAR centroid starts afresh.
Frames on which no detector ran call :meth:`Tracker.predict`, which neither ages nor updates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.detect.types import iou_matrix
from edgemesh.errors import InputError
from edgemesh.runtime.schema import param
from edgemesh.track.assignment import linear_assignment

TENTATIVE, CONFIRMED, LOST, DELETED = "tentative", "confirmed", "lost", "deleted"


@dataclass(frozen=True)
class TrackerParams:
    min_hits: int = param(3, "matches before a track is confirmed: higher rejects flicker, reports people later", lo=1)
    max_age_s: float = param(
        2.0, "a lost track unseen longer is deleted: longer bridges occlusions, risks re-using an id for a "
             "newcomer", lo=0.0)
    max_age_frames: int = param(60, "the same limit in tracker updates (whichever comes first)", lo=0)
    min_iou: float = param(
        0.1, "overlap that alone admits a match: lower follows fast motion, risks swaps", lo=0.0, hi=1.0)
    max_centre_distance: float = param(
        1.0, "centre distance in predicted-box diagonals that alone admits a match", lo=0.0)
    max_distance_3d_m: float = param(
        1.5, "LiDAR centroids farther apart never match: smaller separates neighbours, breaks on depth "
             "noise", lo=0.0, lo_open=True)
    max_centroid_age_s: float = param(
        0.5, "a LiDAR centroid not measured for longer is forgotten (3D gate off until LiDAR returns): longer "
             "keeps the gate through short gaps on an ever staler extrapolation", lo=0.0)
    max_size_ratio: float = param(
        3.0, "a box more than this factor wider or taller (or narrower, shorter) than a track's never matches it: "
             "keeps a track on a large box (debris, a group) from jumping to a small one nearby; lower breaks "
             "tracks on occlusions that halve a box", lo=1.0)
    centre_weight: float = param(1.0, "weight of centre distance against 1 - IoU in the matching cost", lo=0.0)
    position_gain: float = param(
        0.7, "alpha: how far a match pulls the position: higher follows faster, passes on more jitter", lo=0.0, hi=1.0)
    velocity_gain: float = param(
        0.3, "beta: how far a match pulls the velocity: higher reacts to turns, amplifies jitter", lo=0.0, hi=1.0)
    size_gain: float = param(0.5, "how far a match pulls the box size", lo=0.0, hi=1.0)


@dataclass
class Track:
    """One track's filter state: centre (2,) px, velocity (2,) px/s, size (2,) px, centroid (3,) m or NaN."""

    track_id: int
    centre: np.ndarray
    velocity: np.ndarray
    size: np.ndarray
    centroid: np.ndarray
    velocity_3d: np.ndarray
    last_update_s: float
    last_centroid_s: float = -np.inf  # when the centroid was last measured
    state: str = TENTATIVE
    hits: int = 1
    misses: int = 0

    def predicted(self, timestamp_s: float) -> tuple[np.ndarray, np.ndarray]:
        """(box_xyxy (4,), centroid (3,)) extrapolated to ``timestamp_s``."""
        dt = timestamp_s - self.last_update_s
        c = self.centre + self.velocity * dt
        return np.concatenate([c - self.size / 2, c + self.size / 2]), self.centroid + self.velocity_3d * dt


@dataclass(frozen=True)
class TrackSnapshot:
    """Tracks after an update, T rows: ``track_id`` (T,), ``box_xyxy`` (T,4), ``centroid_cam`` (T,3)
    NaN without LiDAR, ``state`` (T,) str, ``hits`` (T,), ``detection_index`` (T,) row of this
    frame's detections or -1; ``track_of_detection`` (N,) track id per input detection."""

    track_id: np.ndarray
    box_xyxy: np.ndarray
    centroid_cam: np.ndarray
    state: np.ndarray
    hits: np.ndarray
    detection_index: np.ndarray
    track_of_detection: np.ndarray

    def __len__(self) -> int:
        return int(self.track_id.shape[0])

    def confirmed(self) -> np.ndarray:
        """Row indices of confirmed tracks matched or coasting this frame (not lost)."""
        return np.flatnonzero(self.state == CONFIRMED)


class Tracker:
    """``update(box_xyxy (N,4), timestamp_s, centroid_cam (N,3)|None) -> TrackSnapshot``."""

    def __init__(self, params: TrackerParams | None = None) -> None:
        self.params = params or TrackerParams()
        self.tracks: list[Track] = []
        self._next_id = 1

    def cost(self, box_xyxy: np.ndarray, centroid: np.ndarray, timestamp_s: float) -> np.ndarray:
        """Gated matching cost (T,N): inf where a pair is not allowed."""
        p = self.params
        if not self.tracks or box_xyxy.shape[0] == 0:
            return np.zeros((len(self.tracks), box_xyxy.shape[0]))
        pred = [t.predicted(timestamp_s) for t in self.tracks]
        pred_box = np.stack([b for b, _ in pred])
        pred_c3 = np.stack([c for _, c in pred])
        stale = np.array([timestamp_s - t.last_centroid_s > p.max_centroid_age_s for t in self.tracks])
        pred_c3[stale] = np.nan
        iou = iou_matrix(pred_box, box_xyxy)
        diag = np.linalg.norm(pred_box[:, 2:] - pred_box[:, :2], axis=1)[:, None]
        centre = lambda b: (b[..., :2] + b[..., 2:]) / 2  # noqa: E731
        dist = np.linalg.norm(centre(pred_box)[:, None] - centre(box_xyxy)[None], axis=2) / np.maximum(diag, 1.0)
        d3 = np.linalg.norm(pred_c3[:, None] - centroid[None], axis=2)  # NaN where either lacks LiDAR
        size = lambda b: np.maximum(b[..., 2:] - b[..., :2], 1e-6)  # noqa: E731
        ratio = np.abs(np.log(size(pred_box)[:, None] / size(box_xyxy)[None])).max(axis=2)  # (T, N) worst side
        allowed = (((iou >= p.min_iou) | (dist <= p.max_centre_distance)) & ~(d3 > p.max_distance_3d_m)
                   & (ratio <= np.log(p.max_size_ratio)))
        return np.where(allowed, 1.0 - iou + p.centre_weight * dist, np.inf)

    def update(self, box_xyxy: np.ndarray, timestamp_s: float, centroid_cam: np.ndarray | None = None) -> TrackSnapshot:
        """Match this frame's detections to the tracks, update, age, spawn and delete."""
        boxes = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
        n = boxes.shape[0]
        cen = np.full((n, 3), np.nan) if centroid_cam is None else np.asarray(centroid_cam, np.float64).reshape(n, 3)
        if not np.isfinite(timestamp_s) or not np.isfinite(boxes).all():
            raise InputError(f"tracker update: expected finite boxes and timestamp, got timestamp {timestamp_s}")
        if self.tracks and timestamp_s < max(t.last_update_s for t in self.tracks):
            raise InputError(f"tracker update: timestamps must not go back, got {timestamp_s}")
        det_index = self._match(self.cost(boxes, cen, timestamp_s))
        for track, d in zip(self.tracks, det_index):
            if d >= 0:
                self._correct(track, boxes[d], cen[d], timestamp_s)
            else:
                self._miss(track, timestamp_s)
        matched = set(det_index[det_index >= 0].tolist())
        new = [d for d in range(n) if d not in matched]
        for d in new:
            self.tracks.append(self._spawn(boxes[d], cen[d], timestamp_s))
        det_index = np.concatenate([det_index, np.array(new, np.int64)])
        alive = [k for k, t in enumerate(self.tracks) if t.state != DELETED]
        self.tracks = [self.tracks[k] for k in alive]
        return self._snapshot(timestamp_s, det_index[alive], n)

    def _match(self, cost: np.ndarray) -> np.ndarray:
        """(T,) detection row per track or -1: confirmed and lost tracks are matched first, tentative
        ones only to the detections left (a second box on a person never outbids its track)."""
        det_index = np.full(len(self.tracks), -1, np.int64)
        tentative = np.array([t.state == TENTATIVE for t in self.tracks], bool)
        free = np.ones(cost.shape[1], bool)
        for group in (np.flatnonzero(~tentative), np.flatnonzero(tentative)):
            cols = np.flatnonzero(free)
            if group.size == 0 or cols.size == 0:
                continue
            pairs = linear_assignment(cost[np.ix_(group, cols)])
            det_index[group[pairs[:, 0]]] = cols[pairs[:, 1]]
            free[cols[pairs[:, 1]]] = False
        return det_index

    def predict(self, timestamp_s: float) -> TrackSnapshot:
        """Tracks extrapolated to ``timestamp_s`` without a detector: nothing ages or updates."""
        return self._snapshot(timestamp_s, np.full(len(self.tracks), -1, np.int64), 0)

    def _spawn(self, box: np.ndarray, centroid: np.ndarray, t: float) -> Track:
        track = Track(self._next_id, (box[:2] + box[2:]) / 2, np.zeros(2), box[2:] - box[:2],
                      centroid.copy(), np.zeros(3), t)
        self._next_id += 1
        if np.isfinite(centroid).all():
            track.last_centroid_s = t
        if self.params.min_hits <= 1:
            track.state = CONFIRMED
        return track

    def _correct(self, track: Track, box: np.ndarray, centroid: np.ndarray, t: float) -> None:
        p = self.params
        dt = t - track.last_update_s
        pred_box, pred_c3 = track.predicted(t)
        residual = (box[:2] + box[2:]) / 2 - (pred_box[:2] + pred_box[2:]) / 2
        track.centre = (pred_box[:2] + pred_box[2:]) / 2 + p.position_gain * residual
        if dt > 0:
            track.velocity = track.velocity + p.velocity_gain * residual / dt
        track.size = track.size + p.size_gain * ((box[2:] - box[:2]) - track.size)
        fresh = t - track.last_centroid_s <= p.max_centroid_age_s
        if np.isfinite(centroid).all():
            track.last_centroid_s = t
            if np.isfinite(pred_c3).all() and fresh:
                r3 = centroid - pred_c3
                track.centroid = pred_c3 + p.position_gain * r3
                track.velocity_3d = track.velocity_3d + (p.velocity_gain * r3 / dt if dt > 0 else 0.0)
            else:
                track.centroid, track.velocity_3d = centroid.copy(), np.zeros(3)
        elif fresh:  # no LiDAR this frame: carry the centroid forward on its own velocity
            track.centroid = pred_c3
        else:  # no LiDAR for too long: forget the 3D state
            track.centroid, track.velocity_3d = np.full(3, np.nan), np.zeros(3)
        track.last_update_s, track.hits, track.misses = t, track.hits + 1, 0
        if track.state == LOST or (track.state == TENTATIVE and track.hits >= p.min_hits):
            track.state = CONFIRMED

    def _miss(self, track: Track, t: float) -> None:
        p = self.params
        track.misses += 1
        if track.state == TENTATIVE:
            track.state = DELETED
        elif t - track.last_update_s > p.max_age_s or track.misses > p.max_age_frames:
            track.state = DELETED
        else:
            track.state = LOST

    def _snapshot(self, t: float, det_index: np.ndarray, n: int) -> TrackSnapshot:
        pred = [tr.predicted(t) for tr in self.tracks]
        of_det = np.full(n, -1, np.int64)
        ids = np.array([tr.track_id for tr in self.tracks], np.int64)
        hit = det_index >= 0
        of_det[det_index[hit]] = ids[hit]
        return TrackSnapshot(
            ids,
            np.stack([b for b, _ in pred]).astype(np.float32) if pred else np.zeros((0, 4), np.float32),
            np.stack([c for _, c in pred]).astype(np.float32) if pred else np.zeros((0, 3), np.float32),
            np.array([tr.state for tr in self.tracks], dtype="U9"),
            np.array([tr.hits for tr in self.tracks], np.int64),
            det_index, of_det,
        )
