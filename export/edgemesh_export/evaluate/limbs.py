"""Does the mesh model see the limbs? Per-joint rotation error against the mean pose.

    python -m edgemesh_export.evaluate.limbs export/checkpoints/default/ckpt.pt --data data/samples_test --split test

Motor alertness (Algorithm 2) counts changes of the limbs' local rotations, so a model whose knee
and elbow rotations sit at the dataset's mean pose cannot tell a walker from a still casualty,
however good its MPJPE. For each limb joint, on every sample of a split with the modalities it has:
the geodesic error of the predicted local rotation, the same for the dataset's mean rotation of
that joint (scipy's chordal mean), and the correlation between predicted and true rotation angles.
A model that sees a joint has an error well under the mean pose's and a high correlation.
"""

from __future__ import annotations

import json

import numpy as np
import torch
from scipy.spatial.transform import Rotation

from edgemesh.body import load_body_model
from edgemesh.body.model import SMPL_JOINT_NAMES
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.evaluate.predict import predict
from edgemesh_export.evaluate.runner import load_models
from edgemesh_export.evaluate.split_args import split_parser
from edgemesh_export.model.heading import heading_errors_deg
from edgemesh_export.model.root_bins import heading_deg, upright
from edgemesh_export.train.dataset import ShardDataset

# The pelvis row is the root rotation in the camera frame (the body's heading and lean), which
# MPJPE counts and Algorithm 2 does not; the others are local rotations.
LIMB_JOINTS = ("pelvis", "left_hip", "right_hip", "left_knee", "right_knee", "left_shoulder", "right_shoulder",
               "left_elbow", "right_elbow")


def rotation_angle_deg(rotmat: np.ndarray) -> np.ndarray:
    """(..., 3, 3) -> (...) rotation angle in degrees."""
    flat = np.asarray(rotmat, np.float64).reshape(-1, 3, 3)
    return np.degrees(Rotation.from_matrix(flat).magnitude()).reshape(np.shape(rotmat)[:-2])


def geodesic_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle of a^T b per item: (N, 3, 3) x2 -> (N,) degrees."""
    return rotation_angle_deg(np.einsum("nji,njk->nik", a, b))


def limb_table(pred_rotmat: np.ndarray, gt_rotmat: np.ndarray, joints: tuple[str, ...] = LIMB_JOINTS) -> list[dict]:
    """pred/gt (N, 24, 3, 3) local rotations -> one row per joint."""
    rows = []
    for name in joints:
        j = SMPL_JOINT_NAMES.index(name)
        gt, pred = gt_rotmat[:, j], pred_rotmat[:, j]
        mean = Rotation.from_matrix(gt).mean().as_matrix()
        a_gt, a_pred = rotation_angle_deg(gt), rotation_angle_deg(pred)
        constant = min(a_pred.std(), a_gt.std()) < 1e-6  # a constant angle has no correlation
        corr = 0.0 if constant else float(np.corrcoef(a_gt, a_pred)[0, 1])
        rows.append({"joint": name, "error_deg": float(geodesic_deg(pred, gt).mean()),
                     "mean_pose_error_deg": float(geodesic_deg(np.broadcast_to(mean, gt.shape), gt).mean()),
                     "angle_corr": corr, "true_angle_sd_deg": float(a_gt.std()), "pred_angle_sd_deg": float(a_pred.std())})
    return rows


def heading_summary(pred_root: np.ndarray, gt_root: np.ndarray) -> dict:
    """Heading of upright bodies (``root_bins.upright`` on the true root): mean absolute error over
    the full turn (chance 90 deg) and folded to a half turn (front and back confused; chance 45
    deg), and how many bodies count as upright."""
    up = upright(gt_root)
    err = np.abs((heading_deg(pred_root[up]) - heading_deg(gt_root[up]) + 180.0) % 360.0 - 180.0)
    return {"upright": int(up.sum()), "heading_error_deg": float(err.mean()) if up.any() else float("nan"),
            "heading_error_half_turn_deg": float(np.minimum(err, 180.0 - err).mean()) if up.any() else float("nan")}


def readout_heading_summary(readout: np.ndarray, gt_root: np.ndarray) -> dict:
    """The heading read-out (``ModelConfig.aux_heading``, (N, 4)) on the upright bodies: mean error
    of its full-turn pair (chance 90 deg) and of its half-turn pair (chance 45 deg)."""
    up = upright(gt_root)
    if not up.any():
        return {"readout_heading_error_deg": float("nan"), "readout_heading_half_turn_deg": float("nan")}
    h = torch.from_numpy(np.radians(heading_deg(gt_root[up])))
    full, half = heading_errors_deg(torch.from_numpy(readout[up]).double(), h)
    return {"readout_heading_error_deg": full, "readout_heading_half_turn_deg": half}


def markdown(rows: list[dict], header: str, heading: dict | None = None) -> str:
    lines = [header, "", "| joint | error deg | mean pose's error deg | angle correlation | true angle sd | predicted angle sd |",
             "|---|---|---|---|---|---|"]
    lines += [f"| {r['joint']} | {r['error_deg']:.1f} | {r['mean_pose_error_deg']:.1f} | {r['angle_corr']:.2f} | "
              f"{r['true_angle_sd_deg']:.1f} | {r['pred_angle_sd_deg']:.1f} |" for r in rows]
    if heading is not None:
        lines += ["", f"Heading of the {heading['upright']} upright bodies: error {heading['heading_error_deg']:.1f} deg "
                      f"(chance 90), {heading['heading_error_half_turn_deg']:.1f} deg with front and back folded "
                      "together (chance 45)."]
        if "readout_heading_error_deg" in heading:
            lines += [f"The head's heading read-out (aux_heading) on the same bodies: {heading['readout_heading_error_deg']:.1f} "
                      f"deg over the full turn, {heading['readout_heading_half_turn_deg']:.1f} deg from its half-turn pair."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    args = split_parser(__doc__, "limbs.md and limbs.json").parse_args(argv)
    torch.set_num_threads(args.threads)
    [entry] = load_models({"model": args.checkpoint}, load_body_model(), torch.device("cpu"), args.root_readout)
    dataset = ShardDataset(args.data, args.split, Normalisation.from_dict(entry.ckpt["normalisation"]), None)
    res = predict(entry.model, dataset, np.arange(len(dataset)), lambda b, r: torch.zeros(len(b), 24, 3), None, 64,
                  torch.device("cpu"))
    gt = np.stack([dataset[int(i)]["rotmat"] for i in res["index"]])
    rows = limb_table(res["pred_rotmat"], gt)
    heading = heading_summary(res["pred_rotmat"][:, 0], gt[:, 0])
    if "aux_heading" in res:
        heading |= readout_heading_summary(res["aux_heading"], gt[:, 0])
    text = markdown(rows, f"Limb rotations of {args.checkpoint} on {len(gt)} {args.split} samples of {args.data} "
                          "(each with the modalities it has)", heading)
    print(text, end="")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "limbs.md").write_text(text, encoding="utf-8")
        (args.out / "limbs.json").write_text(json.dumps({"checkpoint": str(args.checkpoint), "rows": rows,
                                                         "heading": heading}, indent=1),
                                             encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
