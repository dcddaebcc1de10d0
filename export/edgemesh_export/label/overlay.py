"""Overlay PNGs like the thesis's Figure 3.1: the teacher's initial mesh in red, the refined one in green."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from edgemesh.body.render import RenderStyle, overlay_mesh, save_png

INITIAL = RenderStyle(colour_bgr=(40, 40, 230), alpha=0.45)  # red
REFINED = RenderStyle(colour_bgr=(40, 200, 40), alpha=0.55)  # green


def draw_people(image: np.ndarray, K: np.ndarray, faces: np.ndarray, meshes: list[np.ndarray],
                style: RenderStyle) -> np.ndarray:
    """Camera-frame meshes (V, 3) over image (H, W, 3) BGR or (H, W) uint8 -> (H, W, 3) BGR."""
    out = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR) if image.ndim == 2 else image
    for vertices in meshes:
        out = overlay_mesh(out, vertices, faces, K, style)
    return out


def write_overlay(path: str | Path, images: list[np.ndarray], K: np.ndarray, faces: np.ndarray,
                  initial: list[np.ndarray], refined: list[np.ndarray] | None) -> Path:
    """One PNG: each image (RGB as BGR, or IR) left to right, initial meshes red then refined green."""
    panels = []
    for image in images:
        panel = draw_people(image, K, faces, initial, INITIAL)
        if refined is not None:
            panel = draw_people(panel, K, faces, refined, REFINED)
        panels.append(panel)
    return save_png(path, np.concatenate(panels, axis=1))
