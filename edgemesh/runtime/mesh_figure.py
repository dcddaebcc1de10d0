"""A contact sheet of scored people: the runtime's mesh (orange) beside the true one (green) on the RGB image.

``edgemesh mesh-score --out DIR`` writes ``mesh_score_examples.png``: per recording one frame's matched
people, lying ones first, each a tile cut around its true box with both meshes drawn through the RGB
camera, captioned with its posture and MPJPE. Drawn with OpenCV only (``edgemesh.body.render``).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edgemesh.body.lbs import lbs
from edgemesh.body.model import BodyModel
from edgemesh.body.render import RenderStyle, overlay_mesh

TILE_HW = (180, 240)
PRED_STYLE = RenderStyle(colour_bgr=(60, 140, 240), alpha=0.6)
TRUE_STYLE = RenderStyle(colour_bgr=(90, 200, 90), alpha=0.6)


@dataclass(frozen=True)
class Example:
    """One scored person-frame: the RGB image (H,W,3) RGB order, its camera K, the reported and true
    camera-frame vertices (V,3), the true box, a caption and the body model's faces (F,3)."""

    rgb: np.ndarray
    K: np.ndarray
    pred_vertices: np.ndarray
    true_vertices: np.ndarray
    box_xyxy: np.ndarray
    caption: str
    faces: np.ndarray


def true_vertices(body: BodyModel, gt: dict) -> np.ndarray:
    """A ground-truth person's camera-frame vertices (V,3) from its pose, shape and translation."""
    out = lbs(body, np.asarray(gt["betas"], np.float64)[None], np.asarray(gt["pose_aa"], np.float64).reshape(1, 24, 3),
              np.asarray(gt["transl_cam"], np.float64)[None], return_vertices=True)
    return out.vertices[0]


def tile(example: Example) -> np.ndarray:
    """Reported mesh (left) and true mesh (right) around the true box, each TILE_HW, BGR, captioned."""
    bgr = np.ascontiguousarray(example.rgb[..., ::-1])
    x0, y0, x1, y1 = example.box_xyxy
    cx, cy, side = (x0 + x1) / 2, (y0 + y1) / 2, max(x1 - x0, (y1 - y0) * TILE_HW[1] / TILE_HW[0]) * 1.4
    h, w = bgr.shape[:2]
    half_w, half_h = side / 2, side * TILE_HW[0] / TILE_HW[1] / 2
    a, b = int(np.clip(cx - half_w, 0, w - 1)), int(np.clip(cx + half_w, 1, w))
    c, d = int(np.clip(cy - half_h, 0, h - 1)), int(np.clip(cy + half_h, 1, h))
    panels = []
    for vertices, style in ((example.pred_vertices, PRED_STYLE), (example.true_vertices, TRUE_STYLE)):
        drawn = overlay_mesh(bgr, vertices, example.faces, example.K, style)[c:d, a:b]
        panels.append(cv2.resize(drawn, (TILE_HW[1], TILE_HW[0]), interpolation=cv2.INTER_AREA))
    out = np.concatenate(panels, axis=1)
    cv2.putText(out, example.caption, (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (255, 255, 255), 1, cv2.LINE_AA)
    return out


def contact_sheet(examples: list[Example], columns: int = 2) -> np.ndarray:
    """Tiles of ``examples`` in rows of ``columns`` (BGR); a blank tile fills the last row."""
    if not examples:
        raise ValueError("contact sheet: expected at least one example, got none")
    tiles = [tile(e) for e in examples]
    tiles += [np.zeros_like(tiles[0])] * (-len(tiles) % columns)
    rows = [np.concatenate(tiles[i:i + columns], axis=1) for i in range(0, len(tiles), columns)]
    return np.concatenate(rows, axis=0)
