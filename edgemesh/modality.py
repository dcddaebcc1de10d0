"""The closed set of sensing modalities and presence patterns over them."""

from __future__ import annotations

import enum
from itertools import combinations


class Modality(str, enum.Enum):
    """A sensing modality. Canonical order: rgb, lidar, ir."""

    RGB = "rgb"
    LIDAR = "lidar"
    IR = "ir"


MODALITIES: tuple[Modality, ...] = (Modality.RGB, Modality.LIDAR, Modality.IR)


def parse_modality(name: str) -> Modality:
    """Return the modality called ``name``; raise naming the allowed values otherwise."""
    try:
        return Modality(name.strip().lower())
    except ValueError:
        allowed = ", ".join(m.value for m in MODALITIES)
        raise ValueError(f"unknown modality {name!r}: expected one of {allowed}") from None


def subset_name(subset: tuple[Modality, ...] | frozenset[Modality]) -> str:
    """Canonical name of a modality subset, e.g. ``rgb+lidar``."""
    ordered = [m for m in MODALITIES if m in set(subset)]
    if not ordered:
        raise ValueError("empty modality subset: at least one modality must be present")
    return "+".join(m.value for m in ordered)


def parse_subset(name: str) -> tuple[Modality, ...]:
    """Parse ``rgb+lidar`` into the canonical tuple (rgb, lidar)."""
    parts = {parse_modality(p) for p in name.split("+") if p.strip()}
    if not parts:
        raise ValueError(f"empty modality subset {name!r}: expected e.g. 'rgb+lidar'")
    return tuple(m for m in MODALITIES if m in parts)


def all_subsets() -> list[tuple[Modality, ...]]:
    """The seven non-empty subsets, singles first, in canonical order."""
    return [c for k in (1, 2, 3) for c in combinations(MODALITIES, k)]


def presence_vector(subset: tuple[Modality, ...]) -> list[bool]:
    """Presence flags in canonical order for ``subset``."""
    return [m in subset for m in MODALITIES]
