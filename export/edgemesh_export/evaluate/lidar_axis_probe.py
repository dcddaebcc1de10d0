"""Probe: does a lying body's LiDAR give its long axis better than the mesh model's root?

    python -m edgemesh_export.evaluate.lidar_axis_probe export/checkpoints/default/ckpt.pt --data data/samples_64

On the lying crops of a split that have LiDAR: the principal axis of the crop's returns, back-projected
through the crop's K and kept within ``DEPTH_WINDOW_M`` of their median depth, against the body's true
long axis (its root's +Y), sign-free; beside it the model's predicted root's +Y. The returns come from
one of two regions: ``joints`` (the box of the true 2D joints: the body's returns, the ground beside it
mostly left out; an upper bound for a runtime that can tell body from ground) or ``box`` (the detector
box inside the crop, as the runtime would cut it: the ground beside the body included). Session 16
(TRAINING.md): 15.7 deg against the model's 40.1 on ``joints``, 35.8 on ``box``.
"""

from __future__ import annotations

import numpy as np
import torch

from edgemesh.body import load_body_model
from edgemesh.vision.crop import DEFAULT_BOX_SCALE
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.evaluate.predict import predict
from edgemesh_export.evaluate.runner import load_models
from edgemesh_export.evaluate.split_args import split_parser
from edgemesh_export.train.dataset import ShardDataset

DEPTH_WINDOW_M = 1.2  # returns this far from the median depth belong to the body's surroundings, not to it
MIN_RETURNS = 8
LYING = ("lying_supine", "lying_prone", "lying_side")
DISTANCE_BANDS_M = ((0.0, 8.0), (8.0, 14.0), (14.0, 40.0))


def returns_axis(depth_m: np.ndarray, K: np.ndarray, region: tuple[float, float, float, float]
                 ) -> tuple[np.ndarray, int, float] | None:
    """(H, W) sparse depth (0: none), its (3, 3) K, a pixel region (x0, y0, x1, y1) -> (unit principal
    axis (3,) of the region's returns near their median depth, returns used, median depth), or None
    with fewer than MIN_RETURNS."""
    v, u = np.nonzero(depth_m > 0)
    x0, y0, x1, y1 = region
    inside = (u >= x0) & (u <= x1) & (v >= y0) & (v <= y1)
    depth = depth_m[v[inside], u[inside]].astype(np.float64)
    if len(depth) < MIN_RETURNS:
        return None
    median = float(np.median(depth))
    near = np.abs(depth - median) < DEPTH_WINDOW_M
    if near.sum() < MIN_RETURNS:
        return None
    pixels = np.stack([u[inside][near], v[inside][near], np.ones(int(near.sum()))]).astype(np.float64)
    points = (np.linalg.inv(K) @ pixels) * depth[near]
    centred = points - points.mean(axis=1, keepdims=True)
    _, vectors = np.linalg.eigh(centred @ centred.T)
    return vectors[:, -1], int(near.sum()), median


def axis_error_deg(a: np.ndarray, b: np.ndarray) -> float:
    """Angle between two axes, sign-free (0-90 deg)."""
    cos = abs(float(a @ b)) / (np.linalg.norm(a) * np.linalg.norm(b))
    return float(np.degrees(np.arccos(min(1.0, cos))))


def main(argv: list[str] | None = None) -> int:
    args = split_parser(__doc__, "nothing (prints its table)").parse_args(argv)
    torch.set_num_threads(args.threads)
    [entry] = load_models({"model": args.checkpoint}, load_body_model(), torch.device("cpu"), args.root_readout)
    dataset = ShardDataset(args.data, args.split, Normalisation.from_dict(entry.ckpt["normalisation"]), None)
    names = list(dataset.meta.get("posture_names", []))
    lying = {names.index(n) for n in LYING if n in names}
    pred = predict(entry.model, dataset, np.arange(len(dataset)), lambda b, r: torch.zeros(len(b), 24, 3), None, 64,
                   torch.device("cpu"))
    h, w = entry.model.cfg.crop_hw
    inner = ((w - w / DEFAULT_BOX_SCALE) / 2, (h - h / DEFAULT_BOX_SCALE) / 2)
    for region_name in ("joints", "box"):
        rows = []
        for i in range(len(dataset)):
            item = dataset[i]
            if int(item["posture"]) not in lying or not bool(item["available"][1]):
                continue
            joints_px = (item["joints_2d"] + 0.5) * np.array([w, h])
            region = ((*(joints_px.min(0) - 2), *(joints_px.max(0) + 2)) if region_name == "joints"
                      else (inner[0], inner[1], w - inner[0], h - inner[1]))
            found = returns_axis(dataset.lidar_depth_m(i), item["crop_K"].astype(np.float64), region)
            if found is None:
                continue
            axis, _, median = found
            truth = item["rotmat"][0][:, 1]
            rows.append((axis_error_deg(axis, truth), axis_error_deg(pred["pred_rotmat"][i][0][:, 1], truth), median))
        r = np.array(rows)
        print(f"{region_name}: {len(r)} lying crops with LiDAR; long axis error (sign-free, median deg) "
              f"returns {np.median(r[:, 0]):.1f}, model {np.median(r[:, 1]):.1f}")
        for lo, hi in DISTANCE_BANDS_M:
            s = (r[:, 2] >= lo) & (r[:, 2] < hi)
            if s.any():
                print(f"  {lo:g}-{hi:g} m ({s.sum()}): returns {np.median(r[s, 0]):.1f}, model {np.median(r[s, 1]):.1f}, "
                      f"returns better on {(r[s, 0] < r[s, 1]).mean():.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
