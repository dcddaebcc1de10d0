"""What the world's batch writers share: split sizes, per-job seeds and worker set-up.

Used by the training-sample writer (``world/samples.py``) and the detector's frame writer
(``detector/data.py``), which render scenes in worker processes, one job per scene.
"""

from __future__ import annotations

from typing import Any

import numpy as np

SPLIT_CODES = {"train": 0, "val": 1, "test": 2}  # spawn-key prefix: no two splits share a stream


def split_counts(total: int, val_fraction: float, test_fraction: float) -> dict[str, int]:
    """Items per split; val and test are rounded, train takes the rest."""
    test = int(round(total * test_fraction))
    val = int(round(total * val_fraction))
    return {"train": total - val - test, "val": val, "test": test}


def job_seed(split: str, index: int, seed: int, test_entropy: int) -> np.random.SeedSequence:
    """Seed of job ``index`` of ``split``: the test split always draws from ``test_entropy``, so it is
    the same whatever training seed is chosen."""
    entropy = test_entropy if split == "test" else seed
    return np.random.SeedSequence(entropy=entropy, spawn_key=(SPLIT_CODES[split], index))


def worker_state(config: Any) -> dict[str, Any]:
    """Body model, default rig and render topology for a worker; ``config`` carries ``beams``,
    ``azimuth_steps`` and ``render_faces`` (None: render the full mesh)."""
    from edgemesh.body import load_body_model

    from .render_mesh import render_topology
    from .rig import default_rig

    model = load_body_model()
    topology = None if config.render_faces is None else render_topology(model, config.render_faces)
    return {"model": model, "rig": default_rig(config.beams, config.azimuth_steps), "config": config,
            "topology": topology}
