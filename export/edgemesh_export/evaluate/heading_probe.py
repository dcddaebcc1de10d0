"""Heading probe: can a small CNN read which way an upright body faces from its RGB crop?

A diagnostic beside the learnability probe (same crops, same CNN stages): the mesh models have
never learnt the root's heading (TRAINING.md, session 9), and this asks whether the pixels carry
it. Upright bodies only (true up axis within 30 deg of the camera's), day and night; the CNN
regresses (cos h, sin h, cos 2h, sin 2h) of the heading h, so the second pair can be right even
where front and back are confused. Scored on the val split: mean heading error over the full
turn (chance 90 deg) and folded to a half turn (chance 45 deg).

``python -m edgemesh_export.evaluate.heading_probe --data data/samples_tiny --minutes 6``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

from edgemesh_export.model.root_bins import heading_deg, upright

from .learnability_probe import _stage, load_split


def upright_headings(split: dict[str, torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor]:
    """Images and headings (rad, 0 facing away from the camera) of the upright bodies of a split."""
    root = split["rotmat"][:, 0].numpy()
    up = upright(root)
    return split["image"][torch.from_numpy(up)], torch.from_numpy(np.radians(heading_deg(root[up]))).float()


def heading_targets(h: torch.Tensor) -> torch.Tensor:
    return torch.stack([torch.cos(h), torch.sin(h), torch.cos(2 * h), torch.sin(2 * h)], dim=1)


def heading_errors_deg(out: torch.Tensor, h: torch.Tensor) -> tuple[float, float]:
    """Mean error of the full-turn read-out and of the half-turn one (folded), degrees."""
    full = torch.remainder(torch.atan2(out[:, 1], out[:, 0]) - h + torch.pi, 2 * torch.pi) - torch.pi
    half = torch.remainder(torch.atan2(out[:, 3], out[:, 2]) - 2 * h + torch.pi, 2 * torch.pi) - torch.pi
    return float(torch.rad2deg(full).abs().mean()), float(torch.rad2deg(half).abs().mean() / 2)


def run_heading_probe(data_dir: str | Path, minutes: float, pool: int = 2, batch: int = 64, lr: float = 1e-3,
                      every: int = 200, max_shards: int | None = None, max_steps: int | None = None,
                      seed: int = 0) -> list[dict]:
    """Train and score; one record per evaluation (the start, every ``every`` steps, the end)."""
    torch.manual_seed(seed)
    x_train, h_train = upright_headings(load_split(data_dir, "train", max_shards, pool))
    x_val, h_val = upright_headings(load_split(data_dir, "val", None, pool))
    widths = (3, 24, 48, 96, 128)
    net = nn.Sequential(*(_stage(a, b) for a, b in zip(widths, widths[1:])), nn.AdaptiveAvgPool2d(1), nn.Flatten(),
                        nn.Linear(widths[-1], 4))
    opt = torch.optim.AdamW(net.parameters(), lr, weight_decay=1e-4)
    gen = torch.Generator().manual_seed(seed)

    def record(step: int, t0: float) -> dict:
        net.eval()
        with torch.no_grad():
            out = torch.cat([net(x_val[i:i + 256]) for i in range(0, len(x_val), 256)])
        net.train()
        full, half = heading_errors_deg(out, h_val)
        print(f"step {step} {time.time() - t0:.0f}s: val heading error {full:.1f} deg (chance 90), "
              f"{half:.1f} folded (chance 45), {len(x_val)} upright bodies", flush=True)
        return {"step": step, "seconds": round(time.time() - t0, 1), "heading_error_deg": full,
                "heading_error_half_turn_deg": half}

    step, t0 = 0, time.time()
    records = [record(step, t0)]
    while time.time() - t0 < minutes * 60 and (max_steps is None or step < max_steps):
        idx = torch.randint(0, len(x_train), (batch,), generator=gen)
        loss = ((net(x_train[idx]) - heading_targets(h_train[idx])) ** 2).sum(dim=1).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        step += 1
        if step % every == 0:
            records.append(record(step, t0))
    if step % every:
        records.append(record(step, t0))
    return records


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", required=True, help="a folder written by `edgemesh world samples`")
    parser.add_argument("--minutes", type=float, default=6.0)
    parser.add_argument("--pool", type=int, default=2, help="average-pool factor of the crops (2: 128x96 -> 64x48)")
    parser.add_argument("--every", type=int, default=200)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    run_heading_probe(args.data, args.minutes, pool=args.pool, every=args.every)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
