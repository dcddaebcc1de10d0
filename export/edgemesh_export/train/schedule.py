"""Learning rate per step: linear warm-up then cosine decay, restarted at each phase."""

from __future__ import annotations

import math


def phase_of(epoch: int, phase1_epochs: int) -> int:
    """1 while the head is frozen (epoch < phase1_epochs), 2 afterwards."""
    return 1 if epoch < phase1_epochs else 2


def learning_rate(step_in_phase: int, steps_in_phase: int, peak: float, warmup_steps: int,
                  min_ratio: float) -> float:
    """LR at ``step_in_phase`` of ``steps_in_phase``: warm-up to ``peak``, cosine to min_ratio*peak."""
    if warmup_steps > 0 and step_in_phase < warmup_steps:
        return peak * (step_in_phase + 1) / warmup_steps
    span = max(1, steps_in_phase - warmup_steps)
    progress = min(1.0, (step_in_phase - warmup_steps) / span)
    return peak * (min_ratio + (1.0 - min_ratio) * 0.5 * (1.0 + math.cos(math.pi * progress)))
