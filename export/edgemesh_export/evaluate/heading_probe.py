"""Heading probe: can a small CNN read which way an upright body faces from its RGB crop?

A diagnostic beside the learnability probe (same crops, same CNN stages): the mesh models have
never learnt the root's heading (TRAINING.md, session 9), and this asks whether the pixels carry
it. Upright bodies only (true up axis within 30 deg of the camera's), day and night; the CNN
regresses (cos h, sin h, cos 2h, sin 2h) of the heading h, so the second pair can be right even
where front and back are confused. Scored on the val split: mean heading error over the full
turn (chance 90 deg) and folded to a half turn (chance 45 deg).

``--network`` swaps the CNN for parts of the mesh network on the same crops and target (session
10): ``mesh-conv`` / ``mesh-cnn`` is the whole encoder and decoder (RGB only, read out from the
head's query token) with the GroupNorm conv stem / the BatchNorm CNN stem, ``stem-conv`` /
``stem-cnn`` the stem alone, its tokens averaged. Crops are ``--pool``ed first, so the mesh
network runs at the pooled size.

``python -m edgemesh_export.evaluate.heading_probe --data data/samples_tiny --minutes 6``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

from edgemesh_export.model.heading import heading_errors_deg, heading_targets
from edgemesh_export.model.network import build_model
from edgemesh_export.model.root_bins import heading_deg, upright
from edgemesh_export.model.sizes import model_config

from .learnability_probe import _stage, load_split

NETWORKS = ("cnn", "mesh-conv", "mesh-cnn", "stem-conv", "stem-cnn")


def upright_headings(split: dict[str, torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor]:
    """Images and headings (rad, 0 facing away from the camera) of the upright bodies of a split."""
    root = split["rotmat"][:, 0].numpy()
    up = upright(root)
    return split["image"][torch.from_numpy(up)], torch.from_numpy(np.radians(heading_deg(root[up]))).float()


class MeshHeadingNet(nn.Module):
    """The tiny mesh network's stem (``whole=False``) or encoder and decoder (``whole=True``) on RGB
    crops of ``crop_hw``, read out to the four heading targets through a LayerNorm and a Linear."""

    def __init__(self, stem: str, crop_hw: tuple[int, int], whole: bool) -> None:
        super().__init__()
        self.whole = whole
        self.model = build_model(model_config("tiny", stem=stem, crop_hw=crop_hw,
                                              patch_embed="separate" if stem == "cnn" else "shared"))
        width = self.model.cfg.head_dim if whole else self.model.cfg.dim
        self.out = nn.Sequential(nn.LayerNorm(width), nn.Linear(width, 4))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if not self.whole:
            return self.out(self.model.embed(x, "rgb").mean(dim=1))
        presence = torch.tensor([[True, False, False]]).expand(x.shape[0], 3)
        fused, _ = self.model.encode({"rgb": x, "lidar": None, "ir": None}, presence, all_present=True)
        return self.out(self.model.head.query(fused))


def heading_network(network: str, crop_hw: tuple[int, int]) -> nn.Module:
    """One of NETWORKS (checked by the caller) for crops of ``crop_hw``."""
    if network == "cnn":
        widths = (3, 24, 48, 96, 128)
        return nn.Sequential(*(_stage(a, b) for a, b in zip(widths, widths[1:])), nn.AdaptiveAvgPool2d(1),
                             nn.Flatten(), nn.Linear(widths[-1], 4))
    part, stem = network.split("-")
    return MeshHeadingNet(stem, crop_hw, whole=part == "mesh")


def run_heading_probe(data_dir: str | Path, minutes: float, pool: int = 2, batch: int = 64, lr: float = 1e-3,
                      every: int = 200, max_shards: int | None = None, max_steps: int | None = None,
                      seed: int = 0, network: str = "cnn") -> list[dict]:
    """Train and score; one record per evaluation (the start, every ``every`` steps, the end)."""
    if network not in NETWORKS:  # before the crops are read
        raise ValueError(f"network: expected one of {NETWORKS}, got {network!r}")
    torch.manual_seed(seed)
    x_train, h_train = upright_headings(load_split(data_dir, "train", max_shards, pool))
    x_val, h_val = upright_headings(load_split(data_dir, "val", None, pool))
    net = heading_network(network, tuple(x_train.shape[-2:]))
    opt = torch.optim.AdamW(net.parameters(), lr, weight_decay=1e-4)
    gen = torch.Generator().manual_seed(seed)

    def record(step: int, t0: float) -> dict:
        net.eval()
        with torch.no_grad():
            out = torch.cat([net(x_val[i:i + 256]) for i in range(0, len(x_val), 256)])
        net.train()
        full, half = heading_errors_deg(out, h_val)
        print(f"{network} step {step} {time.time() - t0:.0f}s: val heading error {full:.1f} deg (chance 90), "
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
    parser.add_argument("--network", choices=NETWORKS, default="cnn")
    parser.add_argument("--batch", type=int, default=64)
    parser.add_argument("--lr", type=float, default=1e-3)
    parser.add_argument("--max-steps", type=int, default=None)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    run_heading_probe(args.data, args.minutes, pool=args.pool, batch=args.batch, lr=args.lr, every=args.every,
                      max_steps=args.max_steps, network=args.network)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
