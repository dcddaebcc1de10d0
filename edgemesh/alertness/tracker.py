"""Per-track incremental motor alertness: frames in one at a time, a verdict on demand.

The tracker applies the rule of ``sampling.py`` frame by frame: the grid starts at the track's
first frame; grid point ``g_k`` is decided as soon as a frame at or after it arrives, between
that frame and the one before it (nearest within the tolerance, ties to the earlier). The
grid point after the newest frame is still open: ``result()`` counts the newest frame for it
provisionally, exactly as the batch function would at the end of a sequence.

Only the chosen samples' rotations of the joints of interest are kept, and only those whose
time is within ``config.window_s`` of the newest frame. ``result()`` equals
``classify_motor(frames from window_start_s on, grid_origin_s=tracker.grid_origin_s)``.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from edgemesh.alertness.inputs import check_timestamps, joint_rotations
from edgemesh.alertness.motor import MotorAlertnessConfig, MotorAlertnessResult, classify_samples
from edgemesh.alertness.sampling import grid_time_s
from edgemesh.errors import InputError


class MotorAlertnessTracker:
    """Sliding-window Algorithm 2 for one tracked person."""

    def __init__(self, config: MotorAlertnessConfig | None = None) -> None:
        self.config = config or MotorAlertnessConfig()
        self.reset()

    def reset(self) -> None:
        self._origin_s: float | None = None
        self._next_k = 0  # first grid index not decided yet
        self._last: tuple[float, np.ndarray] | None = None  # newest frame (time, (J, 3, 3))
        self._samples: deque[tuple[float, int, np.ndarray]] = deque()  # (time, grid index, (J, 3, 3))
        self._window_frames: deque[float] = deque()  # frame times since the first kept sample

    @property
    def grid_origin_s(self) -> float | None:
        return self._origin_s

    @property
    def window_start_s(self) -> float | None:
        """Time of the oldest sample ``result()`` uses, or None before the first frame."""
        samples = self._current_samples()
        return samples[0][0] if samples else None

    def update(self, timestamp_s: float, rotations: np.ndarray) -> None:
        """Add one frame: ``rotations`` is one frame of any layout in ``inputs.POSE_LAYOUTS``
        without the T axis, e.g. (24, 3, 3) or (72,). Raises InputError and leaves the tracker
        unchanged if the frame is malformed or not newer than the previous one."""
        t = float(check_timestamps(np.array([timestamp_s], dtype=np.float64), name="timestamp_s")[0])
        try:
            rot = joint_rotations(np.asarray(rotations)[None], self.config.joint_indices,
                                  self.config.rotation_tolerance)[0]  # (J, 3, 3)
        except InputError as exc:
            raise InputError(f"frame at t={t!r} s (checked as T = 1): {exc}") from None
        if self._last is not None and not t > self._last[0]:
            raise InputError(f"timestamp_s: expected after the previous frame's {self._last[0]!r}, got {t!r}")
        cfg = self.config
        if self._origin_s is None:
            self._origin_s = t
        while (g := grid_time_s(self._origin_s, self._next_k, cfg.sample_rate_hz)) <= t:
            d_new = t - g
            d_last = g - self._last[0] if self._last is not None else np.inf
            if min(d_last, d_new) <= cfg.sample_tolerance_s:
                self._samples.append((self._last[0], self._next_k, self._last[1]) if d_last <= d_new
                                     else (t, self._next_k, rot))
            elif d_last > cfg.sample_tolerance_s:  # a dropout: jump over grid points no frame is near
                skip_to = math.floor((t - cfg.sample_tolerance_s - self._origin_s) * cfg.sample_rate_hz) - 1
                self._next_k = max(self._next_k, skip_to)
            self._next_k += 1
        self._last = (t, rot)
        self._window_frames.append(t)
        while self._samples and self._samples[0][0] < t - cfg.window_s:
            self._samples.popleft()
        oldest = self._samples[0][0] if self._samples else t
        while self._window_frames and self._window_frames[0] < oldest:
            self._window_frames.popleft()

    def result(self) -> MotorAlertnessResult:
        """The verdict on the current window (not_testable before enough samples)."""
        samples = self._current_samples()
        times = np.array([s[0] for s in samples], dtype=np.float64)
        grid = np.array([s[1] for s in samples], dtype=np.int64)
        rots = np.stack([s[2] for s in samples]) if samples else np.zeros((0, len(self.config.joints), 3, 3))
        frames = sum(1 for f in self._window_frames if not samples or f >= samples[0][0])
        return classify_samples(times, grid, rots, self.config, frame_count=frames)

    def _current_samples(self) -> list[tuple[float, int, np.ndarray]]:
        """Decided samples plus the newest frame for the open grid point, if it is close enough."""
        samples = list(self._samples)
        if self._last is not None:
            g = grid_time_s(self._origin_s, self._next_k, self.config.sample_rate_hz)
            if g - self._last[0] <= self.config.sample_tolerance_s:
                samples.append((self._last[0], self._next_k, self._last[1]))
        return samples
