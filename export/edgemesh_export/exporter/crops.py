"""Model inputs for parity runs: seeded generated crops, normalised as the runtime normalises.

numpy only (``--check`` rebuilds the same crops from the seed in the manifest). Raw sensor
images are drawn (uint8 RGB/IR, sparse depth) and passed through ``edgemesh.vision.normalise``,
so the values span the ranges real inputs have, including LiDAR's zeros and clipped depths.
"""

from __future__ import annotations

import numpy as np

from edgemesh.modality import Modality
from edgemesh.vision.normalise import Normalisation, normalise_ir, normalise_lidar, normalise_rgb

LIDAR_RETURN_FRACTION = 0.3  # share of crop pixels with a LiDAR return in generated depth
LIDAR_DEPTH_RANGE_M = (2.0, 9.0)  # generated depths: a person a few metres from the robot


def generated_crops(n: int, crop_hw: tuple[int, int], norm: Normalisation, seed: int) -> dict[str, np.ndarray]:
    """n crops of every modality: ``rgb (n, 3, H, W)``, ``lidar (n, 2, H, W)``, ``ir (n, 1, H, W)`` float32."""
    rng = np.random.default_rng(seed)
    h, w = crop_hw
    rgb = rng.integers(0, 256, (n, h, w, 3), dtype=np.uint8)
    ir = rng.integers(0, 256, (n, h, w), dtype=np.uint8)
    depth_m = rng.uniform(*LIDAR_DEPTH_RANGE_M, (n, h, w)) * (rng.random((n, h, w)) < LIDAR_RETURN_FRACTION)
    lidar, _ = normalise_lidar(depth_m.astype(np.float32), norm)
    return {"rgb": normalise_rgb(rgb, norm), "lidar": lidar, "ir": normalise_ir(ir, norm)}


def subset_feed(crops: dict[str, np.ndarray], subset: tuple[Modality, ...],
                rows: slice | np.ndarray = slice(None)) -> dict[str, np.ndarray]:
    """The onnxruntime feed of ``subset``: its modalities' crops (rows selected), contiguous."""
    return {m.value: np.ascontiguousarray(crops[m.value][rows]) for m in subset}
