"""Where the mesh model's MPJPE goes: the root rotation against the articulation, per posture.

    python -m edgemesh_export.evaluate.root_error export/checkpoints/default/ckpt.pt --data data/samples_64 --split test

MPJPE is pelvis-centred but not rotation-aligned, so a body facing the wrong way counts every joint's
swing. On every sample of a split (with the modalities it has), per posture: MPJPE as predicted; with
the true root rotation put in (what the articulation and shape alone cost); with the true articulation
and shape under the predicted root (what the root alone costs); the root's geodesic error and the share
of roots more than 90 deg off. For root-bin models also how often the chosen bin is the truth's nearest
(top 1, and the truth among the five likeliest) and the root error if the truth's own bin had been
chosen (with the predicted residual: the bins' floor).
"""

from __future__ import annotations

import json

import numpy as np
import torch

from edgemesh.body import load_body_model
from edgemesh.body.rotations import geodesic_angle
from edgemesh.vision.normalise import Normalisation
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.evaluate.metrics import mpjpe_mm
from edgemesh_export.evaluate.predict import predict
from edgemesh_export.evaluate.runner import load_models
from edgemesh_export.evaluate.split_args import split_parser
from edgemesh_export.train.dataset import ShardDataset

TOP_K = 5
FLIP_DEG = 90.0


def _joints(body: TorchBodyModel, betas: np.ndarray, rotmat: np.ndarray) -> np.ndarray:
    with torch.no_grad():
        return body(torch.as_tensor(betas, dtype=torch.float32), torch.as_tensor(rotmat, dtype=torch.float32)).joints.numpy()


def root_rows(pred: dict[str, np.ndarray], gt_rotmat: np.ndarray, gt_betas: np.ndarray, posture: np.ndarray,
              names: list[str], body: TorchBodyModel, centres: np.ndarray | None) -> list[dict]:
    """One row per posture (and "all"): MPJPE splits and root errors, as the module docstring says."""
    gt_joints = pred["gt_joints_cam"]
    true_root = pred["pred_rotmat"].copy()
    true_root[:, 0] = gt_rotmat[:, 0]
    pred_root = gt_rotmat.copy()
    pred_root[:, 0] = pred["pred_rotmat"][:, 0]
    per = {"mpjpe": mpjpe_mm(pred["pred_joints"], gt_joints),
           "mpjpe_true_root": mpjpe_mm(_joints(body, pred["pred_betas"], true_root), gt_joints),
           "mpjpe_true_articulation": mpjpe_mm(_joints(body, gt_betas, pred_root), gt_joints),
           "root_error_deg": np.degrees(geodesic_angle(pred["pred_rotmat"][:, 0], gt_rotmat[:, 0]))}
    if centres is not None and "root_logits" in pred:
        residual = pred["root_residual"]
        nearest = np.argmax(np.einsum("kij,bij->bk", centres, gt_rotmat[:, 0]), axis=1)
        # The chosen bin: the centre that, times the residual, is the predicted root.
        chosen = np.argmax(np.einsum("kij,bij->bk", centres, pred["pred_rotmat"][:, 0] @ np.linalg.inv(residual)), axis=1)
        per["bin_top1"] = (chosen == nearest).astype(float)
        top = np.argsort(-pred["root_logits"], axis=1)[:, :TOP_K]
        per[f"bin_top{TOP_K}"] = (top == nearest[:, None]).any(axis=1).astype(float)
        per["oracle_bin_root_error_deg"] = np.degrees(geodesic_angle(centres[nearest] @ residual, gt_rotmat[:, 0]))
    rows = []
    for label, mask in [("all", np.ones(len(posture), bool))] + [(n, posture == i) for i, n in enumerate(names)]:
        if mask.any():
            row = {"posture": label, "n": int(mask.sum())} | {k: float(v[mask].mean()) for k, v in per.items()}
            row["root_median_deg"] = float(np.median(per["root_error_deg"][mask]))
            row["root_over_90_share"] = float((per["root_error_deg"][mask] > FLIP_DEG).mean())
            rows.append(row)
    return rows


COLUMNS = (("n", "samples", "{:d}"), ("mpjpe", "MPJPE", "{:.1f}"), ("mpjpe_true_root", "with the true root", "{:.1f}"),
           ("mpjpe_true_articulation", "true articulation, predicted root", "{:.1f}"),
           ("root_error_deg", "root error deg (mean)", "{:.1f}"), ("root_median_deg", "median", "{:.1f}"),
           ("root_over_90_share", "> 90 deg", "{:.2f}"), ("bin_top1", "bin right", "{:.2f}"),
           (f"bin_top{TOP_K}", f"truth in top {TOP_K}", "{:.2f}"),
           ("oracle_bin_root_error_deg", "root error with the truth's bin", "{:.1f}"))


def markdown(rows: list[dict], title: str) -> str:
    cols = [c for c in COLUMNS if c[0] in rows[0]]
    lines = [f"# {title}", "", "MPJPE in mm (24 joints, pelvis-centred); root errors geodesic.", "",
             "| posture | " + " | ".join(c[1] for c in cols) + " |", "|---" * (len(cols) + 1) + "|"]
    lines += ["| " + r["posture"] + " | " + " | ".join(f.format(r[k]) for k, _, f in cols) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    args = split_parser(__doc__, "root_error.md and root_error.json").parse_args(argv)
    torch.set_num_threads(args.threads)
    body_model = load_body_model()
    body = TorchBodyModel(body_model)
    [entry] = load_models({"model": args.checkpoint}, body_model, torch.device("cpu"), args.root_readout)
    dataset = ShardDataset(args.data, args.split, Normalisation.from_dict(entry.ckpt["normalisation"]), None)
    pred = predict(entry.model, dataset, np.arange(len(dataset)), lambda b, r: body(b, r).joints, None, 64,
                   torch.device("cpu"))
    items = [dataset[int(i)] for i in pred["index"]]
    names = list(dataset.meta.get("posture_names", []))
    posture = np.array([it["posture"] for it in items])
    names = names or [str(i) for i in range(int(posture.max()) + 1)]
    centres = entry.model.root_centres.numpy() if entry.model.cfg.root_bins else None
    rows = root_rows(pred, np.stack([it["rotmat"] for it in items]), np.stack([it["betas"] for it in items]),
                     posture, names, body, centres)
    text = markdown(rows, f"Root against articulation: {args.checkpoint} ({entry.root_readout}) on {len(items)} "
                          f"{args.split} samples of {args.data}")
    print(text, end="")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "root_error.md").write_text(text, encoding="utf-8")
        (args.out / "root_error.json").write_text(json.dumps({"checkpoint": str(args.checkpoint),
                                                              "root_readout": entry.root_readout, "rows": rows},
                                                             indent=1), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
