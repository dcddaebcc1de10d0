"""Motor alertness triage from SMPL local joint rotations (thesis section 6.2, Algorithm 2)."""

from __future__ import annotations

from edgemesh.alertness.io import PoseSequence, load_sequence
from edgemesh.alertness.motor import (
    SMPL_MOTOR_JOINTS,
    MotorAlertnessConfig,
    MotorAlertnessResult,
    MotorLabel,
    classify_motor,
    classify_samples,
)
from edgemesh.alertness.sampling import select_samples
from edgemesh.alertness.tracker import MotorAlertnessTracker

__all__ = [
    "SMPL_MOTOR_JOINTS",
    "MotorAlertnessConfig",
    "MotorAlertnessResult",
    "MotorAlertnessTracker",
    "MotorLabel",
    "PoseSequence",
    "classify_motor",
    "classify_samples",
    "load_sequence",
    "select_samples",
]
