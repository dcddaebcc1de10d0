"""Subsampling a pose stream to the classifier's rate by timestamps, not by frame index.

Grid: points ``g_k = origin + k / sample_rate_hz`` (origin: the first frame unless given).
Each grid point takes the frame nearest to it in time if that frame is within
``sample_tolerance_s``; ties go to the earlier frame; grid points with no frame that close
are left out (a gap). Nearest-within-tolerance was chosen over "first frame at or after the
grid point" because the mesh pipeline itself runs at about 1 FPS on a Jetson (thesis 7.1): with
input near the sampling rate, "first at or after" skips a grid point whenever a frame comes a
little early, while "nearest" keeps it. Since the tolerance is below half a period, no frame
serves two grid points. The incremental tracker applies the same rule frame by frame.
"""

from __future__ import annotations

import numpy as np


def grid_time_s(origin_s: float, k: int | np.ndarray, sample_rate_hz: float) -> float | np.ndarray:
    """Time of grid point ``k``; the one formula both the batch and the incremental path use."""
    return origin_s + k / sample_rate_hz


def select_samples(
    timestamps_s: np.ndarray, sample_rate_hz: float, sample_tolerance_s: float, grid_origin_s: float | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Pick the frames that stand for the grid points.

    timestamps_s: (T,) strictly increasing seconds.
    Returns ``frame_index`` (S,) int64 into the frames and ``grid_index`` (S,) int64, both increasing.
    """
    ts = np.asarray(timestamps_s, dtype=np.float64)
    if ts.size == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    origin = float(ts[0]) if grid_origin_s is None else float(grid_origin_s)
    # Only the grid points on either side of some frame can have a frame within the tolerance;
    # taking just those (<= 2T) keeps long dropouts cheap. The distance test below decides.
    position = (ts - origin) * sample_rate_hz
    k = np.unique(np.concatenate([np.floor(position), np.ceil(position)])).astype(np.int64)
    g = grid_time_s(origin, k, sample_rate_hz)  # (K,)
    right = np.searchsorted(ts, g, side="left")  # first frame at or after g_k
    left = right - 1  # last frame before g_k
    d_right = np.where(right < ts.size, ts[np.minimum(right, ts.size - 1)] - g, np.inf)
    d_left = np.where(left >= 0, g - ts[np.maximum(left, 0)], np.inf)
    frame = np.where(d_left <= d_right, left, right)  # tie -> earlier frame
    keep = np.minimum(d_left, d_right) <= sample_tolerance_s
    return frame[keep].astype(np.int64), k[keep]
