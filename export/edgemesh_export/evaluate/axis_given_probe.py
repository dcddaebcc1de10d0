"""Probe: given a lying body's long axis (sign-free, as its LiDAR returns give it), which root should the
mesh model answer?

    python -m edgemesh_export.evaluate.axis_given_probe export/checkpoints/default/ckpt.pt --data data/samples_64

On the lying crops of a split that have LiDAR, the true long axis (the root's +Y), optionally turned by
``--noise-deg`` (Gaussian, about a random perpendicular: the LiDAR direction's own error), stands in for
the runtime's. Two decisions, each turned onto that axis by the smaller turn as the runtime does
(``edgemesh.runtime.stages.lidar_root``): ``turned`` the graph's own root (least expected error over every
bin), ``end`` the graph's own root turned onto the end of the axis that holds more of the posterior weighed
by each bin's fit to the axis (``head_end_given_axis``, width ``--sigma-deg``; the runtime's
``lidar_root_decision: end``), ``bin`` the bin of least expected error under that weighed posterior
(``root_given_axis``; ``lidar_root_decision: bin``). Printed: how often the head end
comes out right, MPJPE (mean, median) with the model's articulation and shape, and without any turn.
Here the axis is compared in 3D (the crops carry no ground plane; ``up=None``), the runtime compares
directions over the ground.
"""

from __future__ import annotations

import numpy as np
import torch

from edgemesh.body import load_body_model
from edgemesh.body.root_bins import head_end_given_axis, risk_matrix, root_given_axis
from edgemesh.body.rotations import axis_angle_to_matrix
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.evaluate.lidar_axis_probe import LYING
from edgemesh_export.evaluate.metrics import mpjpe_mm
from edgemesh_export.evaluate.predict import predict
from edgemesh_export.evaluate.runner import load_models
from edgemesh_export.evaluate.split_args import split_parser
from edgemesh_export.train.dataset import ShardDataset


DECISIONS = ("turned", "end", "bin")


def turn_onto(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(3,3) the smallest rotation taking direction ``u`` onto ``v`` (about u x v)."""
    u, v = u / np.linalg.norm(u), v / np.linalg.norm(v)
    axis = np.cross(u, v)
    s = float(np.linalg.norm(axis))
    if s < 1e-12:
        return np.eye(3)
    return axis_angle_to_matrix(axis / s * np.arctan2(s, float(u @ v)))


def perpendicular(a: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A random unit vector perpendicular to unit ``a``."""
    p = np.cross(a, rng.normal(size=3))
    return p / np.linalg.norm(p)


def onto_axis(root: np.ndarray, axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``root`` turned so that its +Y lies along ``axis`` or its opposite, whichever is nearer; and that end."""
    target = axis if float(root[:, 1] @ axis) >= 0 else -axis
    return turn_onto(root[:, 1], target) @ root, target


def decide(pred: dict[str, np.ndarray], truth_axes: np.ndarray, centres: np.ndarray, cost: np.ndarray,
           noise_deg: float, sigma_deg: float, seed: int = 0) -> dict[str, np.ndarray]:
    """Per sample: ``turned``, ``end`` and ``bin`` roots (N,3,3) and whether each put the head end right."""
    rng = np.random.default_rng(seed)
    out = {k: [] for name in DECISIONS for k in (name, f"{name}_right")}
    for i, truth in enumerate(truth_axes):
        axis = truth
        if noise_deg:
            axis = turn_onto(truth, truth + np.tan(np.radians(rng.normal(0.0, noise_deg))) * perpendicular(truth, rng)) @ truth
        graph = pred["pred_rotmat"][i, 0].astype(np.float64)
        logits, residual = pred["root_logits"][i], pred["root_residual"][i]
        head = head_end_given_axis(logits, residual, centres, axis, None, sigma_deg)
        roots = {"turned": onto_axis(graph, axis), "end": (turn_onto(graph[:, 1], head) @ graph, head),
                 "bin": onto_axis(root_given_axis(logits, residual, centres, cost, axis, None, sigma_deg), axis)}
        for name, (root, end) in roots.items():
            out[name].append(root)
            out[f"{name}_right"].append(float(end @ truth) > 0)
    return {k: np.array(v) for k, v in out.items()}


def main(argv: list[str] | None = None) -> int:
    parser = split_parser(__doc__, "nothing (prints its table)")
    parser.add_argument("--noise-deg", type=float, nargs="+", default=[0.0, 10.0])
    parser.add_argument("--sigma-deg", type=float, default=30.0)
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    body_model = load_body_model()
    body = TorchBodyModel(body_model)
    [entry] = load_models({"model": args.checkpoint}, body_model, torch.device("cpu"), args.root_readout)
    if not entry.model.cfg.root_bins:
        parser.error(f"{args.checkpoint}: expected a root-bin model (model.root_bins > 0)")
    dataset = ShardDataset(args.data, args.split, Normalisation.from_dict(entry.ckpt["normalisation"]), None)
    names = list(dataset.meta.get("posture_names", []))
    lying = {names.index(n) for n in LYING if n in names}
    keep = np.array([i for i in range(len(dataset)) if int(dataset[i]["posture"]) in lying
                     and bool(dataset[i]["available"][1])])
    pred = predict(entry.model, dataset, keep, lambda b, r: body(b, r).joints, None, 64, torch.device("cpu"))
    gt_rot = np.stack([dataset[int(i)]["rotmat"] for i in pred["index"]])
    centres = entry.model.root_centres.numpy().astype(np.float64)
    cost = risk_matrix(centres, body_model.J_template)

    def score(roots: np.ndarray) -> str:
        rot = pred["pred_rotmat"].copy()
        rot[:, 0] = roots
        with torch.no_grad():
            joints = body(torch.as_tensor(pred["pred_betas"]), torch.as_tensor(rot, dtype=torch.float32)).joints.numpy()
        m = mpjpe_mm(joints, pred["gt_joints_cam"])
        return f"MPJPE {m.mean():.1f} mean, {np.median(m):.1f} median"

    print(f"{len(keep)} lying {args.split} crops with LiDAR; no turn: {score(pred['pred_rotmat'][:, 0])}")
    for noise in args.noise_deg:
        got = decide(pred, gt_rot[:, 0][:, :, 1], centres, cost, noise, args.sigma_deg)
        for name in DECISIONS:
            print(f"  axis noise {noise:g} deg, {name}: head end right {got[f'{name}_right'].mean():.3f}, "
                  f"{score(got[name])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
