"""A track's LiDAR depth, carried through a LiDAR gap by the change in the person's box size.

A person's image size scales as 1 / depth, so a depth ``d0`` measured by LiDAR when the box's
size was ``s0`` predicts ``d0 * s0 / s`` for a later box of size ``s`` (the box's diagonal: it
is defined for standing and lying people alike). The image-only depth of a weak-perspective
camera can be metres off; this keeps the LiDAR's metric anchor for ``max_age_s`` after the last
return. Only depths that actually refined the mesh are stored, so an occluder's depth rejected
by the decoder's ratio check is never carried.

Boxes from different detectors differ in size for the same person (a LiDAR cluster's box is
wider than an IR blob's), so a size ratio is only taken between boxes from the same source
(``box_source``: any hashable, e.g. the modalities that found the person). When the source
changes, the depth is carried unscaled for that frame and the new box becomes the reference.
Box sizes jitter by 10-15 % from frame to frame (an IR blob's edge), so the ratio uses the
median of the last ``SIZE_WINDOW`` boxes of the current source, and the carried depth moves at
most ``max_rate_mps`` per second away from the LiDAR's (a person walking, the robot driving).
A box whose aspect ratio changed by more than ``MAX_ASPECT_CHANGE`` no longer outlines the body
the depth was measured on (the person got up, or the track switched to someone else behind an
occlusion): the anchor is dropped and the decoder's own fallbacks take over.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

SIZE_WINDOW = 5  # boxes whose median diagonal is the current size
MAX_ASPECT_CHANGE = 2.0  # factor in width / height beyond which a box outlines another body


def box_aspect(box_xyxy: np.ndarray) -> np.ndarray:
    """(P, 4) boxes -> (P,) width / height (inf for a zero height)."""
    b = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    with np.errstate(divide="ignore", invalid="ignore"):
        return (b[:, 2] - b[:, 0]) / (b[:, 3] - b[:, 1])


def box_diagonal(box_xyxy: np.ndarray) -> np.ndarray:
    """(P, 4) boxes -> (P,) diagonal lengths in pixels."""
    b = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    return np.hypot(b[:, 2] - b[:, 0], b[:, 3] - b[:, 1])


@dataclass
class _Anchor:
    depth_m: float  # at the reference box
    diagonal_px: float  # the reference box's diagonal
    t: float  # when LiDAR measured it
    source: object  # the reference box's source
    aspect: float  # the measured box's width / height
    recent: deque = field(default_factory=lambda: deque(maxlen=SIZE_WINDOW))  # this source's latest diagonals


class DepthMemory:
    """``fill`` NaN depths of tracks with a recent anchor; ``store`` the depths that were used."""

    def __init__(self, max_age_s: float, max_rate_mps: float = 2.0) -> None:
        if not max_age_s >= 0.0:
            raise ValueError(f"max_age_s: expected >= 0, got {max_age_s}")
        if not max_rate_mps > 0.0:
            raise ValueError(f"max_rate_mps: expected > 0, got {max_rate_mps}")
        self.max_age_s, self.max_rate_mps = float(max_age_s), float(max_rate_mps)
        self._anchors: dict[int, _Anchor] = {}

    def fill(self, track_id: np.ndarray, box_xyxy: np.ndarray, depth_m: np.ndarray, t: float | None,
             box_source: list | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(P,) ids, (P, 4) boxes, (P,) depths with NaN for none, frame time, (P,) box sources ->
        (depths with the carried ones filled in, (P,) bool: carried)."""
        depth = np.asarray(depth_m, np.float32).copy()
        carried = np.zeros(len(depth), bool)
        if t is None or not self._anchors:
            return depth, carried
        diag, aspect = box_diagonal(box_xyxy), box_aspect(box_xyxy)
        sources = [None] * len(depth) if box_source is None else list(box_source)
        for i, tid in enumerate(np.asarray(track_id).tolist()):
            a = self._anchors.get(int(tid))
            if a is None or np.isfinite(depth[i]) or not diag[i] > 0 or t - a.t > self.max_age_s:
                continue
            change = aspect[i] / a.aspect
            if not 1.0 / MAX_ASPECT_CHANGE <= change <= MAX_ASPECT_CHANGE:
                del self._anchors[int(tid)]  # another outline: the measured depth no longer applies
                continue
            if sources[i] != a.source:  # another detector's box: measure from this box on
                a.diagonal_px, a.source = float(diag[i]), sources[i]
                a.recent.clear()
            a.recent.append(float(diag[i]))
            reach = self.max_rate_mps * max(t - a.t, 0.0)
            scaled = a.depth_m * a.diagonal_px / float(np.median(a.recent))
            depth[i] = float(np.clip(scaled, a.depth_m - reach, a.depth_m + reach))
            carried[i] = True
        return depth, carried

    def store(self, track_id: np.ndarray, box_xyxy: np.ndarray, depth_m: np.ndarray, used: np.ndarray,
              t: float | None, box_source: list | None = None) -> None:
        """Anchor every track whose measured (not carried) depth ``used`` refined its mesh."""
        if t is None:
            return
        diag, aspect = box_diagonal(box_xyxy), box_aspect(box_xyxy)
        sources = [None] * len(diag) if box_source is None else list(box_source)
        for i, tid in enumerate(np.asarray(track_id).tolist()):
            if used[i] and np.isfinite(depth_m[i]) and diag[i] > 0 and 0 < aspect[i] < np.inf:
                anchor = _Anchor(float(depth_m[i]), float(diag[i]), float(t), sources[i], float(aspect[i]))
                anchor.recent.append(float(diag[i]))
                self._anchors[int(tid)] = anchor

    def forget(self, live_ids: list[int]) -> None:
        """Drop the anchors of tracks that no longer exist."""
        live = set(live_ids)
        for tid in [k for k in self._anchors if k not in live]:
            del self._anchors[tid]
