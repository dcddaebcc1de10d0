"""Per-track guard against single-frame flips of the body's root rotation (its heading).

The mesh model reads the root's heading as one of 48 bins; on crops whose heading is ambiguous the
chosen bin jumps to another under any small change (one grey level of camera noise flips 1-3 % of
held-out crops in FP32, INT8 a few more: docs/int8_findings.md, session 15). On the demo the walker's
root turned by more than 90 degrees between consecutive frames 16 times in 90 frames (session 15's
graphs, which answered the likeliest bin; since session 16 they answer the bin of least expected error
and it turns twice, with the box refiner's boxes not at all), a body spinning round at 10 Hz, which no
casualty does. So a track keeps the root it last accepted, and a frame whose
root has turned from it by more than ``max_turn_deg`` keeps the accepted one instead, unless the new
heading has held (within ``max_turn_deg`` of itself) for ``confirm_frames`` frames in a row: then the
body did turn, or the model settled, and the new heading is accepted. Only the root (joint 0) is
touched; the local limb rotations that motor alertness reads are the model's as they came.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.body.rotations import geodesic_angle


@dataclass
class _TrackRoot:
    accepted: np.ndarray  # (3, 3) the root the track's output carries
    pending: np.ndarray | None = None  # (3, 3) a turned root seen in the last frames, not yet accepted
    pending_frames: int = 0


class RootFlipGuard:
    """``__call__(track_ids, rotmat, ran)`` holds flipped roots in place; ``forget(alive)`` drops dead tracks.

    ``max_turn_deg`` 0 turns the guard off (every root passes through).
    """

    def __init__(self, max_turn_deg: float = 90.0, confirm_frames: int = 3) -> None:
        if max_turn_deg < 0 or confirm_frames < 1:
            raise ValueError(f"root flip guard: expected max_turn_deg >= 0 and confirm_frames >= 1, "
                             f"got {max_turn_deg}, {confirm_frames}")
        self.max_turn_rad = np.radians(max_turn_deg)
        self.confirm_frames = confirm_frames
        self._tracks: dict[int, _TrackRoot] = {}

    def __call__(self, track_ids: np.ndarray, rotmat: np.ndarray, ran: np.ndarray) -> np.ndarray:
        """Replace, in ``rotmat`` (P, 24, 3, 3), the root of each person whose root flipped; returns
        (P,) bool: True where the frame's root was held back. Rows with ``ran`` False are skipped."""
        held = np.zeros(len(track_ids), bool)
        if self.max_turn_rad == 0:
            return held
        for i in np.flatnonzero(ran):
            tid, root = int(track_ids[i]), np.array(rotmat[i, 0], np.float64)
            state = self._tracks.get(tid)
            if state is None or geodesic_angle(state.accepted, root) <= self.max_turn_rad:
                self._tracks[tid] = _TrackRoot(root)
                continue
            if state.pending is not None and geodesic_angle(state.pending, root) <= self.max_turn_rad:
                state.pending_frames += 1
            else:
                state.pending, state.pending_frames = root, 1
            if state.pending_frames >= self.confirm_frames:
                self._tracks[tid] = _TrackRoot(root)
                continue
            rotmat[i, 0] = state.accepted
            held[i] = True
        return held

    def forget(self, alive: list[int]) -> None:
        """Drop the state of tracks not in ``alive``."""
        keep = set(alive)
        for tid in [t for t in self._tracks if t not in keep]:
            del self._tracks[tid]
