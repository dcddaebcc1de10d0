"""A detector whose boxes are moved by a small seeded random amount: how the triage score's own noise is
measured (``edgemesh triage-score --box-jitter-px``).

A triage score follows the crops the mesh model sees, so boxes a fraction of a pixel apart, which no detector
metric tells apart, can flip the labels of casualties whose limb motion sits near Algorithm 2's threshold.
Scoring the same runtime with its primary detector's boxes jittered, over a few seeds, gives the spread a
change of detector or mesh model must exceed (``edgemesh/models/detector/README.md``, session 28).
"""

from __future__ import annotations

import dataclasses
from typing import Any, Callable

import numpy as np

from edgemesh.detect.types import Detections


class JitteredDetector:
    """``inner`` with every box corner moved by N(0, ``sigma_px``) pixels per coordinate, drawn from ``rng``;
    other attributes (``sensor``, ``choose``, ...) are ``inner``'s."""

    def __init__(self, inner: Callable[..., Detections], sigma_px: float, rng: np.random.Generator) -> None:
        if not sigma_px > 0:
            raise ValueError(f"expected a jitter sigma above 0 px, got {sigma_px!r}")
        self.inner, self.sigma_px, self.rng = inner, float(sigma_px), rng

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    def __call__(self, *args: Any, **kwargs: Any) -> Detections:
        det = self.inner(*args, **kwargs)
        if len(det.score) == 0:
            return det
        moved = det.box_xyxy + self.rng.normal(0.0, self.sigma_px, det.box_xyxy.shape)
        moved = np.sort(moved.reshape(-1, 2, 2), axis=1).reshape(-1, 4)  # x1 <= x2, y1 <= y2 still
        return dataclasses.replace(det, box_xyxy=moved.astype(np.float32))


def jitter_primary(detection_stage: Any, sigma_px: float, seed: int) -> bool:
    """Wrap the stage's primary detector in a ``JitteredDetector``; False when it has none to wrap (caller boxes,
    or the primary could not be built)."""
    name = detection_stage.primary
    if name is None or name not in detection_stage.detectors:
        return False
    detection_stage.detectors[name] = JitteredDetector(detection_stage.detectors[name], sigma_px,
                                                       np.random.default_rng(seed))
    return True
