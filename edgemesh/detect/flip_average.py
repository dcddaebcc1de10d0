"""Left-right flip averaging for the learned detector: its head maps from a frame and from the frame mirrored.

The synthetic world, like a real scene, is as likely mirrored as not, so the network's maps for the
mirrored grids, mirrored back, are a second look at the same people. Averaging the two is CenterNet's
flip test. The mirrored run's maps come back as follows:

- each map is flipped along its width;
- the centre's x offset changes sign. A cell j of the mirrored map is cell w - 1 - j of the frame's, and a
  centre (j + ox + 0.5) x stride - 0.5 there lies at (w - 1 - j - ox + 0.5) x stride - 0.5 here, for a grid
  width of w x stride, which the network's output stride divides;
- the log sizes and the y offset are unchanged.

The heat is averaged as a probability (sigmoid, mean, back to a logit), the other channels as they come.
It costs a second run of the graph per frame.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from edgemesh.errors import ManifestError

HEAT, OFFSET_X = 0, 3  # channels of the (1, 5, h, w) head maps (edgemesh.detect.box_vote.dense_boxes)
_EPS = 1e-6


def mirrored(feed: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Every (B, C, h, w) input grid flipped left-right (contiguous, as onnxruntime wants)."""
    return {name: np.ascontiguousarray(grid[..., ::-1]) for name, grid in feed.items()}


def unmirrored(head_maps: np.ndarray) -> np.ndarray:
    """The mirrored run's head maps (1, 5, h, w) in the frame's own cells."""
    maps = np.array(head_maps[..., ::-1], dtype=np.float32)
    maps[:, OFFSET_X] *= -1.0
    return maps


def averaged(head_maps: np.ndarray, mirrored_maps: np.ndarray) -> np.ndarray:
    """The mean of a frame's head maps and its mirrored run's (both raw, (1, 5, h, w)); heat as a probability."""
    a, b = np.asarray(head_maps, np.float32), unmirrored(mirrored_maps)
    if a.shape != b.shape:
        raise ManifestError(f"flip averaging: expected the mirrored run's head maps to be {a.shape}, got {b.shape}")
    out = 0.5 * (a + b)
    p = 0.5 * (1.0 / (1.0 + np.exp(-a[:, HEAT])) + 1.0 / (1.0 + np.exp(-b[:, HEAT])))
    p = np.clip(p, _EPS, 1.0 - _EPS)
    out[:, HEAT] = np.log(p) - np.log1p(-p)
    return out.astype(np.float32)


def flip_averaged_maps(run: Callable[[dict[str, np.ndarray]], np.ndarray], feed: dict[str, np.ndarray],
                       head_maps: np.ndarray) -> np.ndarray:
    """``head_maps`` (the graph's on ``feed``) averaged with ``run``'s head maps on the mirrored feed."""
    return averaged(head_maps, run(mirrored(feed)))
