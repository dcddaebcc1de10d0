"""Whether STCrowd's image ``boundingbox`` is the box centre or its top-left corner.

The format does not say. Each image item also carries ``points``, the 3D box's 8 projected
corners: the tight box around them has a centre that the annotated box's centre must match.
Under the centre hypothesis the annotated centre is ``boundingbox``; under the top-left one it
is ``boundingbox + dimension / 2``. Every item of a file votes with its error under both (the
distance of centres over the box's longer side); the file's convention is the hypothesis
whose median error is small while the other's is not. Anything else is ambiguous and raises,
asking for an explicit ``box_origin``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.errors import InputError

ORIGINS = ("center", "top_left")


@dataclass(frozen=True)
class BoxOriginConfig:
    max_error: float = 0.2  # median centre mismatch (over the box's longer side) the winning hypothesis may have
    min_items: int = 1  # fewest items with corners needed to decide (more resist a single bad label)


@dataclass(frozen=True)
class BoxOriginDecision:
    origin: str  # "center" or "top_left"
    median_error: dict[str, float]  # per hypothesis
    items: int  # items that voted
    decided_by: str  # "corners" or "given"


def corner_box(points_xy: np.ndarray) -> np.ndarray:
    """(8, 2) projected corners -> (4,) tight xyxy box."""
    return np.concatenate([points_xy.min(axis=0), points_xy.max(axis=0)])


def box_xyxy(position_xy: np.ndarray, dimension_xy: np.ndarray, origin: str) -> np.ndarray:
    """(..., 2) ``boundingbox`` and ``dimension`` -> (..., 4) xyxy under the given origin."""
    if origin not in ORIGINS:
        raise InputError(f"box_origin: expected one of {ORIGINS}, got {origin!r}")
    lo = position_xy - dimension_xy / 2.0 if origin == "center" else position_xy
    return np.concatenate([lo, lo + dimension_xy], axis=-1)


def origin_errors(position_xy: np.ndarray, dimension_xy: np.ndarray, corners_xy: np.ndarray) -> dict[str, np.ndarray]:
    """position, dimension (N, 2), corners (N, 8, 2) -> per hypothesis (N,) centre errors / longer side."""
    tight = np.concatenate([corners_xy.min(axis=1), corners_xy.max(axis=1)], axis=1)
    centre = (tight[:, :2] + tight[:, 2:]) / 2.0
    side = np.maximum(np.max(np.abs(dimension_xy), axis=1), 1e-6)
    out = {}
    for origin in ORIGINS:
        box = box_xyxy(position_xy, dimension_xy, origin)
        out[origin] = np.linalg.norm((box[:, :2] + box[:, 2:]) / 2.0 - centre, axis=1) / side
    return out


def decide_origin(position_xy: np.ndarray, dimension_xy: np.ndarray, corners_xy: np.ndarray, where: str,
                  config: BoxOriginConfig = BoxOriginConfig()) -> BoxOriginDecision:
    """The file's convention from its items' boxes (N, 2), (N, 2) and corners (N, 8, 2)."""
    n = len(position_xy)
    if n < config.min_items:
        raise InputError(f"{where}: cannot tell whether image boundingbox is the centre or the top-left corner: "
                         f"expected at least {config.min_items} image items with 8 'points', got {n}; "
                         "pass box_origin='center' or 'top_left'")
    errors = {k: float(np.median(v)) for k, v in origin_errors(position_xy, dimension_xy, corners_xy).items()}
    ok = [k for k in ORIGINS if errors[k] <= config.max_error]
    if len(ok) != 1:
        raise InputError(f"{where}: image boundingbox origin is ambiguous: median centre error against the projected "
                         f"corners is {errors['center']:.3f} as centre and {errors['top_left']:.3f} as top-left "
                         f"(expected exactly one <= {config.max_error}); pass box_origin='center' or 'top_left'")
    return BoxOriginDecision(ok[0], errors, n, "corners")
