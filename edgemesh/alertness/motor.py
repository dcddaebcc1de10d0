"""Motor alertness from SMPL local joint rotations: thesis section 6.2, Algorithm 2.

The stream is subsampled to 1 FPS by timestamps (``sampling.py``). For each joint of interest
(ankles, knees, elbows, wrists) and each consecutive sample pair, theta is the geodesic angle of
``R_rel = R_{t+1} R_t^T``. theta > 15 deg counts as strong; 10 <= theta <= 15 as mild. Normal if
strong >= 3; abnormal if strong >= 1 or mild >= 3; otherwise absent. The DTC scorer also takes
"not testable"; we answer that when there is too little to judge (an omitted answer scores 0, a
wrong one -1).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

import numpy as np

from edgemesh.alertness.inputs import check_timestamps, joint_rotations
from edgemesh.body.rotations import geodesic_angle
from edgemesh.alertness.sampling import select_samples
from edgemesh.errors import ConfigError, InputError

# (name, SMPL joint index); the rotation at a joint turns the bone below it relative to its parent.
SMPL_MOTOR_JOINTS: tuple[tuple[str, int], ...] = (
    ("left_ankle", 7), ("right_ankle", 8), ("left_knee", 4), ("right_knee", 5),
    ("left_elbow", 18), ("right_elbow", 19), ("left_wrist", 20), ("right_wrist", 21),
)


class MotorLabel(StrEnum):
    NORMAL = "normal"
    ABNORMAL = "abnormal"
    ABSENT = "absent"
    NOT_TESTABLE = "not_testable"


@dataclass(frozen=True)
class MotorAlertnessConfig:
    # Thesis: 1 FPS. Higher rates split a movement into smaller steps, lower ones alias gait-rate swings.
    sample_rate_hz: float = 1.0
    # A grid point takes the nearest frame only this close (< half a period); larger bridges jittery
    # clocks at the cost of timing error.
    sample_tolerance_s: float = 0.4
    # Compare a pair only if its grid points are at most this many steps apart: 1 lets a dropout break
    # the chain; 2+ compares across gaps, where slow drift adds up into one "movement".
    max_grid_step: int = 1
    joints: tuple[tuple[str, int], ...] = SMPL_MOTOR_JOINTS  # ankles, knees, elbows, wrists (thesis 6.2)
    strong_deg: float = 15.0  # theta > this is strong; lower catches weak movers, admits mesh jitter
    mild_low_deg: float = 10.0  # mild band is [mild_low_deg, mild_high_deg], inclusive (Algorithm 2)
    mild_high_deg: float = 15.0  # upper end of the mild band; keep <= strong_deg
    # Strong movements needed for normal; higher resists jitter spikes (the thesis's 3 false normals).
    normal_min_strong: int = 3
    abnormal_min_strong: int = 1  # strong movements that make at least abnormal
    abnormal_min_mild: int = 3  # mild movements that make at least abnormal; lower flags jitter
    min_samples: int = 3  # fewer samples -> not_testable; lower answers sooner, on thinner evidence
    min_duration_s: float = 2.0  # first-to-last sample span below this -> not_testable
    min_compared_pairs: int = 2  # fewer pairs actually compared (gaps excluded) -> not_testable
    # Angles are rounded to 1e-6 deg before thresholding, so an exact 15 deg is not pushed over by
    # float error; far below any mesh estimator's precision.
    angle_decimals: int = 6
    # Max |R^T R - I| and |det - 1|; looser accepts float16 outputs, tighter rejects unnormalised blends.
    rotation_tolerance: float = 1e-3
    # Tracker only: samples older than this are dropped; longer gathers evidence but remembers
    # movement the casualty made long ago.
    window_s: float = 30.0
    # Runtime only: a frame on which a nearer person's box covers at least this fraction of the
    # person's box is left out of the evidence, as a dropout is (the occluder's limbs in the crop
    # read as movement: the demo's still casualty "moved" 87 deg while the walker passed). Lower
    # drops more frames; 1 keeps every frame but full cover.
    occluded_fraction: float = 0.25

    def __post_init__(self) -> None:
        if not self.sample_rate_hz > 0:
            raise ConfigError(f"sample_rate_hz: expected > 0, got {self.sample_rate_hz}")
        if not 0 <= self.sample_tolerance_s < 0.5 / self.sample_rate_hz:
            raise ConfigError(
                f"sample_tolerance_s: expected in [0, {0.5 / self.sample_rate_hz}) (half a period), "
                f"got {self.sample_tolerance_s}"
            )
        indices = [j for _, j in self.joints]
        if not self.joints or len(set(indices)) != len(indices) or not all(0 <= j < 24 for j in indices):
            raise ConfigError(f"joints: expected distinct SMPL joint indices in [0, 24), got {list(self.joints)}")
        if not self.mild_low_deg <= self.mild_high_deg <= self.strong_deg:
            raise ConfigError(
                "expected mild_low_deg <= mild_high_deg <= strong_deg, got "
                f"{self.mild_low_deg}, {self.mild_high_deg}, {self.strong_deg}"
            )
        for name in ("max_grid_step", "normal_min_strong", "abnormal_min_strong", "abnormal_min_mild",
                     "min_samples", "min_compared_pairs"):
            if getattr(self, name) < 1:
                raise ConfigError(f"{name}: expected >= 1, got {getattr(self, name)}")
        if not 0 < self.occluded_fraction <= 1:
            raise ConfigError(f"occluded_fraction: expected in (0, 1], got {self.occluded_fraction}")
        if not 0 <= self.min_duration_s <= self.window_s:
            raise ConfigError(f"expected 0 <= min_duration_s <= window_s, got {self.min_duration_s}, {self.window_s}")

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(name for name, _ in self.joints)

    @property
    def joint_indices(self) -> tuple[int, ...]:
        return tuple(j for _, j in self.joints)


@dataclass(frozen=True)
class MotorAlertnessResult:
    """One verdict with its evidence; arrays are parallel (S samples, J joints)."""

    label: MotorLabel
    sample_timestamps_s: np.ndarray  # (S,) times of the frames that stood for the grid points
    angles_deg: np.ndarray  # (max(S-1, 0), J) theta per consecutive sample pair and joint; NaN where not compared
    strong: np.ndarray  # (max(S-1, 0), J) bool, theta > strong_deg
    mild: np.ndarray  # (max(S-1, 0), J) bool, mild_low_deg <= theta <= mild_high_deg
    joint_names: tuple[str, ...]
    count_strong: int
    count_mild: int
    reason: str  # one sentence a medic can read
    sample_rate_hz: float = 1.0
    frame_count: int = field(default=0)  # frames the samples were drawn from

    def __post_init__(self) -> None:
        s, j = self.sample_timestamps_s.shape[0], len(self.joint_names)
        expected = (max(s - 1, 0), j)
        for name in ("angles_deg", "strong", "mild"):
            if getattr(self, name).shape != expected:
                raise ValueError(f"{name}: expected {expected}, got {getattr(self, name).shape}")

    @property
    def pair_compared(self) -> np.ndarray:
        """(S-1,) bool: the pair was compared (False across a gap)."""
        return ~np.isnan(self.angles_deg).any(axis=1) if self.angles_deg.size else np.zeros(0, bool)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict; NaN angles (pairs across a gap) become null."""
        angles = [[None if np.isnan(a) else float(a) for a in row] for row in self.angles_deg]
        return {
            "label": self.label.value,
            "reason": self.reason,
            "count_strong": self.count_strong,
            "count_mild": self.count_mild,
            "sample_rate_hz": self.sample_rate_hz,
            "frame_count": self.frame_count,
            "joint_names": list(self.joint_names),
            "sample_timestamps_s": self.sample_timestamps_s.tolist(),
            "angles_deg": angles,
        }


def classify_motor(
    timestamps_s: np.ndarray,
    rotations: np.ndarray,
    config: MotorAlertnessConfig | None = None,
    grid_origin_s: float | None = None,
) -> MotorAlertnessResult:
    """Algorithm 2 on a whole sequence.

    timestamps_s: (T,) strictly increasing seconds. rotations: local SMPL rotations in any layout
    of ``inputs.POSE_LAYOUTS``, e.g. (T, 24, 3, 3) or (T, 72) axis-angle. grid_origin_s: time of
    the first 1-FPS grid point (default: the first timestamp).
    """
    config = config or MotorAlertnessConfig()
    ts = check_timestamps(timestamps_s)
    rots = joint_rotations(rotations, config.joint_indices, config.rotation_tolerance)  # (T, J, 3, 3)
    if rots.shape[0] != ts.shape[0]:
        raise InputError(f"rotations: expected {ts.shape[0]} frames to match timestamps_s, got {rots.shape[0]}")
    frame, grid = select_samples(ts, config.sample_rate_hz, config.sample_tolerance_s, grid_origin_s)
    return classify_samples(ts[frame], grid, rots[frame], config, frame_count=ts.shape[0])


def classify_samples(
    sample_timestamps_s: np.ndarray,
    grid_index: np.ndarray,
    sample_rotations: np.ndarray,
    config: MotorAlertnessConfig,
    frame_count: int = 0,
) -> MotorAlertnessResult:
    """Algorithm 2 on already subsampled, validated frames: (S,) times, (S,) grid indices and
    (S, J, 3, 3) rotations of ``config.joints``. Shared by ``classify_motor`` and the tracker."""
    num_joints = len(config.joints)
    if sample_rotations.shape[0] >= 2:
        # geodesic_angle takes R_t^T R_{t+1}, a conjugate of Algorithm 2's R_{t+1} R_t^T: same angle.
        theta = np.degrees(geodesic_angle(sample_rotations[:-1], sample_rotations[1:]))  # (S-1, J)
        theta = np.round(theta, config.angle_decimals)
        theta[np.diff(grid_index) > config.max_grid_step] = np.nan  # pairs across a gap
    else:
        theta = np.zeros((0, num_joints))
    strong = theta > config.strong_deg  # NaN compares False
    mild = ~strong & (theta >= config.mild_low_deg) & (theta <= config.mild_high_deg)
    n_strong, n_mild = int(strong.sum()), int(mild.sum())
    compared = int((~np.isnan(theta[:, 0])).sum()) if theta.size else 0
    span_s = float(sample_timestamps_s[-1] - sample_timestamps_s[0]) if sample_timestamps_s.size else 0.0
    common = dict(
        sample_timestamps_s=np.asarray(sample_timestamps_s, np.float64), angles_deg=theta, strong=strong, mild=mild,
        joint_names=config.joint_names, count_strong=n_strong, count_mild=n_mild,
        sample_rate_hz=config.sample_rate_hz, frame_count=frame_count,
    )
    if (sample_timestamps_s.size < config.min_samples or span_s < config.min_duration_s
            or compared < config.min_compared_pairs):
        reason = (
            f"Not testable: {sample_timestamps_s.size} samples at {config.sample_rate_hz:g} Hz over {span_s:.1f} s "
            f"with {compared} compared pairs (from {frame_count} frames); needs >= {config.min_samples} samples, "
            f">= {config.min_duration_s:g} s and >= {config.min_compared_pairs} pairs."
        )
        return MotorAlertnessResult(label=MotorLabel.NOT_TESTABLE, reason=reason, **common)
    label = _label(n_strong, n_mild, config)
    return MotorAlertnessResult(label=label, reason=_reason(label, theta, strong, mild, sample_timestamps_s, config),
                                **common)


def _label(n_strong: int, n_mild: int, config: MotorAlertnessConfig) -> MotorLabel:
    if n_strong >= config.normal_min_strong:
        return MotorLabel.NORMAL
    if n_strong >= config.abnormal_min_strong or n_mild >= config.abnormal_min_mild:
        return MotorLabel.ABNORMAL
    return MotorLabel.ABSENT


def _movements(theta: np.ndarray, mask: np.ndarray, ts: np.ndarray, names: tuple[str, ...], limit: int = 4) -> str:
    """'left_knee 22.1 deg at t=3.0-4.0 s, ...' for the largest ``limit`` entries of ``mask``."""
    pairs = np.argwhere(mask)
    pairs = pairs[np.argsort(-theta[mask], kind="stable")]
    parts = [f"{names[j]} {theta[p, j]:.1f} deg at t={ts[p]:.1f}-{ts[p + 1]:.1f} s" for p, j in pairs[:limit]]
    if len(pairs) > limit:
        parts.append(f"{len(pairs) - limit} more")
    return ", ".join(parts)


def _reason(label: MotorLabel, theta: np.ndarray, strong: np.ndarray, mild: np.ndarray, ts: np.ndarray,
            config: MotorAlertnessConfig) -> str:
    names, hi, lo, top = config.joint_names, config.strong_deg, config.mild_low_deg, config.mild_high_deg
    n_strong, n_mild = int(strong.sum()), int(mild.sum())
    over = f"{n_strong} limb movement{'s' if n_strong != 1 else ''} > {hi:g} deg"
    band = f"{n_mild} between {lo:g} and {top:g} deg"
    if label is MotorLabel.NORMAL:
        return f"Normal: {over} ({_movements(theta, strong, ts, names)}); {config.normal_min_strong} needed."
    if label is MotorLabel.ABNORMAL:
        if n_strong >= config.abnormal_min_strong:
            evidence = f"{over} ({_movements(theta, strong, ts, names)})"
        else:
            evidence = f"{band} ({_movements(theta, mild, ts, names)})"
        return f"Abnormal: {evidence}; fewer than {config.normal_min_strong} movements > {hi:g} deg."
    finite = np.where(np.isnan(theta), -np.inf, theta)
    p, j = np.unravel_index(int(np.argmax(finite)), theta.shape)
    over = over if n_strong else f"no limb movement > {hi:g} deg"
    return (f"Absent: {over} and {band} ({config.abnormal_min_mild} needed); largest change "
            f"{theta[p, j]:.1f} deg ({names[j]} at t={ts[p]:.1f}-{ts[p + 1]:.1f} s).")
