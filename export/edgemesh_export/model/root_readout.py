"""How the root's bin is chosen at inference: the most likely bin, or the bin of least expected error.

A root-bin model's logits often split between neighbouring bins, or between a body and its
mirror (front and back, head left and right): the most likely bin alone was the true one for 15 %
of the test crops, one of the five likeliest for 46-74 % (TRAINING.md, session 16). Scored by
MPJPE, the Bayes decision is the bin ``k`` with the least expected joint distance
``sum_j p_j D[k, j]``, where ``p = softmax(logits)`` and ``D[k, j]`` is the mean distance between the
body's pelvis-centred rest joints turned by centre ``k`` and by centre ``j``. "min_risk" puts that
decision into the network (and so into its ONNX graphs: a softmax, a (K, K) matmul and an argmin).
"""

from __future__ import annotations

import numpy as np
import torch

from edgemesh.body import BodyModel
from edgemesh.body.root_bins import risk_matrix  # noqa: F401 (re-exported: the bin cost lives with the runtime)

from .config import ROOT_READOUTS
from .network import MultimodalHMR


def resolve_readout(model: MultimodalHMR, readout: str) -> str:
    """"auto" is "min_risk" for a root-bin model, else "argmax"; raises on an unknown name or on
    "min_risk" without bins."""
    if readout not in ROOT_READOUTS:
        raise ValueError(f"root readout: expected one of {list(ROOT_READOUTS)}, got {readout!r}")
    if readout == "auto":
        return "min_risk" if model.cfg.root_bins else "argmax"
    if readout == "min_risk" and not model.cfg.root_bins:
        raise ValueError("root readout min_risk: expected a model with root bins (model.root_bins > 0), got 0")
    return readout


def apply_root_readout(model: MultimodalHMR, readout: str, body: BodyModel) -> str:
    """Set ``model``'s bin decision; returns the resolved name ("argmax" or "min_risk")."""
    resolved = resolve_readout(model, readout)
    cost = None
    if resolved == "min_risk":
        cost = torch.from_numpy(risk_matrix(model.root_centres.detach().cpu().numpy(), body.J_template)).float()
    model.set_root_cost(cost)
    return resolved
