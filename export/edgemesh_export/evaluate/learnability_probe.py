"""Learnability probe: can a small CNN learn pose from these crops, directly or through SMPL?

A diagnostic, not a model: a 5-stage CNN (BatchNorm, ReLU) on RGB crops average-pooled by
``--pool``, trained for ``--minutes`` on one thread, scored on the val split every
``--every`` steps (MPJPE, pelvis-centred, overall and per posture). Modes:

- ``direct``: 72 numbers, the pelvis-centred joints, L1;
- ``smpl``: 24 x 6D rotations (from the upright mean, as the mesh head) and 10 betas, through
  the body model's LBS, L1 on the joints plus ``--rot-weight`` x the rotation-matrix MSE;
- ``smpl-aux``: ``smpl`` plus a direct-joint read-out (the mesh model's ``aux_joints``).

``python -m edgemesh_export.evaluate.learnability_probe --data data/samples_tiny --mode smpl``.
Its figures are in ``export/checkpoints/default/TRAINING.md`` ("Session 3").
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

from edgemesh.body import load_body_model
from edgemesh.vision.normalise import normalise_rgb
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.body.rotations_torch import axis_angle_to_matrix, rot6d_to_matrix
from edgemesh_export.model.mean_params import mean_pose_6d
from edgemesh_export.train.dataset import shard_paths

MODES = ("direct", "smpl", "smpl-aux")
KEYS = ("rgb", "joints_cam", "pose_aa", "betas", "posture")


def load_split(data_dir: str | Path, split: str, max_shards: int | None, pool: int) -> dict[str, torch.Tensor]:
    """The split's crops (normalised, pooled), pelvis-centred joints, rotations, betas, postures."""
    parts: dict[str, list[np.ndarray]] = {k: [] for k in KEYS}
    for path in shard_paths(data_dir, split)[:max_shards]:
        with np.load(path) as z:
            for k in KEYS:
                parts[k].append(z[k])
    d = {k: np.concatenate(v) for k, v in parts.items()}
    image = torch.from_numpy(normalise_rgb(d["rgb"]))
    if pool > 1:
        image = nn.functional.avg_pool2d(image, pool)
    joints = torch.from_numpy(d["joints_cam"])
    return {"image": image, "joints": joints - joints[:, :1],
            "rotmat": axis_angle_to_matrix(torch.from_numpy(d["pose_aa"]).reshape(-1, 3)).reshape(-1, 24, 3, 3),
            "betas": torch.from_numpy(d["betas"]), "posture": torch.from_numpy(d["posture"].astype(np.int64))}


def _stage(c_in: int, c_out: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(c_in, c_out, 3, 2, 1), nn.BatchNorm2d(c_out), nn.ReLU(),
                         nn.Conv2d(c_out, c_out, 3, 1, 1), nn.BatchNorm2d(c_out), nn.ReLU())


class ProbeNet(nn.Module):
    """CNN -> (joints (B, 24, 3), rotmat (B, 24, 3, 3) or None, betas or None, aux joints or None)."""

    def __init__(self, mode: str, body: TorchBodyModel) -> None:
        super().__init__()
        self.mode, self.body = mode, body
        outputs = {"direct": 72, "smpl": 154, "smpl-aux": 154 + 72}[mode]
        widths = (3, 32, 64, 128, 192, 256)
        self.net = nn.Sequential(*(_stage(a, b) for a, b in zip(widths, widths[1:])), nn.AdaptiveAvgPool2d(1),
                                 nn.Flatten(), nn.Linear(256, 512), nn.ReLU(), nn.Linear(512, outputs))
        self.register_buffer("mean_pose", torch.from_numpy(mean_pose_6d(24)))

    def forward(self, x: torch.Tensor):
        y = self.net(x)
        if self.mode == "direct":
            return y.view(-1, 24, 3), None, None, None
        rot = rot6d_to_matrix((y[:, :144] + self.mean_pose).view(-1, 24, 6))
        betas = y[:, 144:154]
        joints = self.body(betas, rot).joints
        aux = y[:, 154:].view(-1, 24, 3) if self.mode == "smpl-aux" else None
        return joints - joints[:, :1], rot, betas, aux


def evaluate(model: ProbeNet, val: dict[str, torch.Tensor], postures: int = 8) -> tuple[float, list[float]]:
    """Val MPJPE in mm, overall and per posture index (NaN where a posture is absent)."""
    model.eval()
    with torch.no_grad():
        err = torch.cat([torch.linalg.norm(model(val["image"][i:i + 250])[0] - val["joints"][i:i + 250], dim=-1)
                         .mean(-1) for i in range(0, len(val["image"]), 250)]) * 1000.0
    model.train()
    per = [float(err[val["posture"] == p].mean()) if (val["posture"] == p).any() else float("nan")
           for p in range(postures)]
    return float(err.mean()), per


def run_probe(data_dir: str | Path, mode: str, minutes: float, pool: int = 2, batch: int = 64, lr: float = 1e-3,
              rot_weight: float = 0.2, every: int = 250, max_shards: int | None = 12, max_steps: int | None = None,
              seed: int = 0) -> list[dict]:
    """Train and score; returns one record per evaluation: the start, every ``every`` steps, the end."""
    if mode not in MODES:
        raise ValueError(f"mode: expected one of {MODES}, got {mode!r}")
    torch.manual_seed(seed)
    train, val = load_split(data_dir, "train", max_shards, pool), load_split(data_dir, "val", None, pool)
    model = ProbeNet(mode, TorchBodyModel(load_body_model()))
    opt = torch.optim.AdamW(model.parameters(), lr, weight_decay=1e-4)
    gen = torch.Generator().manual_seed(seed)
    step, t0 = 0, time.time()
    records = [_record(model, val, step, t0, torch.tensor(float("nan")))]  # the untrained start
    while time.time() - t0 < minutes * 60 and (max_steps is None or step < max_steps):
        idx = torch.randint(0, len(train["image"]), (batch,), generator=gen)
        joints, rot, betas, aux = model(train["image"][idx])
        loss = (joints - train["joints"][idx]).abs().sum((1, 2)).mean()
        if rot is not None:
            loss = loss + rot_weight * ((rot - train["rotmat"][idx]) ** 2).sum((1, 2, 3)).mean()
            loss = loss + 0.1 * ((betas - train["betas"][idx]) ** 2).sum(1).mean()
        if aux is not None:
            loss = loss + (aux - train["joints"][idx]).abs().sum((1, 2)).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        step += 1
        if step % every == 0:
            records.append(_record(model, val, step, t0, loss))
    if step % every:
        records.append(_record(model, val, step, t0, loss))
    return records


def _record(model: ProbeNet, val: dict[str, torch.Tensor], step: int, t0: float, loss: torch.Tensor) -> dict:
    mean, per = evaluate(model, val)
    rec = {"step": step, "seconds": round(time.time() - t0, 1), "loss": float(loss.detach()), "val_mpjpe_mm": mean,
           "per_posture_mm": per}
    print(f"step {step} {rec['seconds']:.0f}s loss {rec['loss']:.3f} val {mean:.1f} mm "
          f"per posture {[round(p) if p == p else None for p in per]}", flush=True)
    return rec


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", required=True, help="a folder written by `edgemesh world samples`")
    parser.add_argument("--mode", choices=MODES, default="smpl")
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--pool", type=int, default=2, help="average-pool factor of the crops (2: 128x96 -> 64x48)")
    parser.add_argument("--rot-weight", type=float, default=0.2)
    parser.add_argument("--every", type=int, default=250)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    run_probe(args.data, args.mode, args.minutes, pool=args.pool, rot_weight=args.rot_weight, every=args.every)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
