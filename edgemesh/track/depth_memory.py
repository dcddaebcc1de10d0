"""A track's LiDAR depth, carried through a LiDAR gap by the change in the person's box size.

A person's image size scales as 1 / depth, so a depth ``d0`` measured by LiDAR when the box's
size was ``s0`` predicts ``d0 * s0 / s`` for a later box of size ``s`` (the box's diagonal: it
is defined for standing and lying people alike). The image-only depth of a weak-perspective
camera can be metres off; this keeps the LiDAR's metric anchor for ``max_age_s`` after the last
return. Only depths that actually refined the mesh are stored, so an occluder's depth rejected
by the decoder's ratio check is never carried.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def box_diagonal(box_xyxy: np.ndarray) -> np.ndarray:
    """(P, 4) boxes -> (P,) diagonal lengths in pixels."""
    b = np.asarray(box_xyxy, np.float64).reshape(-1, 4)
    return np.hypot(b[:, 2] - b[:, 0], b[:, 3] - b[:, 1])


@dataclass
class _Anchor:
    depth_m: float
    diagonal_px: float
    t: float


class DepthMemory:
    """``fill`` NaN depths of tracks with a recent anchor; ``store`` the depths that were used."""

    def __init__(self, max_age_s: float) -> None:
        if not max_age_s >= 0.0:
            raise ValueError(f"max_age_s: expected >= 0, got {max_age_s}")
        self.max_age_s = float(max_age_s)
        self._anchors: dict[int, _Anchor] = {}

    def fill(self, track_id: np.ndarray, box_xyxy: np.ndarray, depth_m: np.ndarray, t: float | None
             ) -> tuple[np.ndarray, np.ndarray]:
        """(P,) ids, (P, 4) boxes, (P,) depths with NaN for none, frame time -> (depths with the
        carried ones filled in, (P,) bool: carried)."""
        depth = np.asarray(depth_m, np.float32).copy()
        carried = np.zeros(len(depth), bool)
        if t is None or not self._anchors:
            return depth, carried
        diag = box_diagonal(box_xyxy)
        for i, tid in enumerate(np.asarray(track_id).tolist()):
            a = self._anchors.get(int(tid))
            if a is None or np.isfinite(depth[i]) or not diag[i] > 0 or t - a.t > self.max_age_s:
                continue
            depth[i] = a.depth_m * a.diagonal_px / diag[i]
            carried[i] = True
        return depth, carried

    def store(self, track_id: np.ndarray, box_xyxy: np.ndarray, depth_m: np.ndarray, used: np.ndarray,
              t: float | None) -> None:
        """Anchor every track whose measured (not carried) depth ``used`` refined its mesh."""
        if t is None:
            return
        diag = box_diagonal(box_xyxy)
        for i, tid in enumerate(np.asarray(track_id).tolist()):
            if used[i] and np.isfinite(depth_m[i]) and diag[i] > 0:
                self._anchors[int(tid)] = _Anchor(float(depth_m[i]), float(diag[i]), float(t))

    def forget(self, live_ids: list[int]) -> None:
        """Drop the anchors of tracks that no longer exist."""
        live = set(live_ids)
        for tid in [k for k in self._anchors if k not in live]:
            del self._anchors[tid]
