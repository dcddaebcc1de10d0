"""The root-bin centres of a model with ``root_bins`` (``model/root_bins.py``), fitted once on the
training split's true roots before training and saved with the weights from then on."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh_export.model.network import MultimodalHMR
from edgemesh_export.model.root_bins import fit_root_centres

from .dataset import shard_paths


def training_roots(data_dir: str | Path) -> np.ndarray:
    """(N, 3, 3) root rotations (camera frame) of every training sample."""
    parts = []
    for path in shard_paths(data_dir, "train"):
        with np.load(path, allow_pickle=False) as shard:
            parts.append(shard["pose_aa"][:, 0].astype(np.float64))
    return axis_angle_to_matrix(np.concatenate(parts))


def set_root_centres(model: MultimodalHMR, data_dir: str | Path, seed: int) -> None:
    """Fit the model's ``root_centres`` buffer to the training roots of ``data_dir``."""
    centres = fit_root_centres(training_roots(data_dir), model.cfg.root_bins, seed)
    with torch.no_grad():
        model.root_centres.copy_(torch.from_numpy(centres))
