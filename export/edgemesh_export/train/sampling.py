"""Deterministic sample order and modality dropout, both functions of (seed, epoch)."""

from __future__ import annotations

import numpy as np
import torch


class ShardOrderSampler(torch.utils.data.Sampler):
    """Shuffles shards, then samples within each shard, so reads stay shard by shard.

    The order depends only on (seed, epoch): a resumed run sees the samples a straight run
    would. With ``world_size`` > 1 each rank takes every world_size-th index of the same order
    (truncated to a multiple of world_size so ranks step together).
    """

    def __init__(self, shard_of_index: np.ndarray, seed: int, shuffle: bool = True,
                 rank: int = 0, world_size: int = 1) -> None:
        self.shard_of_index = np.asarray(shard_of_index)
        self.seed, self.shuffle, self.rank, self.world_size = seed, shuffle, rank, world_size
        self.epoch = 0

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    def order(self) -> np.ndarray:
        idx = np.arange(len(self.shard_of_index))
        if self.shuffle:
            rng = np.random.default_rng([self.seed, self.epoch])
            shards = rng.permutation(np.unique(self.shard_of_index))
            idx = np.concatenate([rng.permutation(idx[self.shard_of_index == s]) for s in shards])
        usable = len(idx) - len(idx) % self.world_size
        return idx[:usable][self.rank::self.world_size]

    def __iter__(self):
        return iter(self.order().tolist())

    def __len__(self) -> int:
        return len(self.shard_of_index) // self.world_size


def modality_dropout(available: torch.Tensor, p: float, generator: torch.Generator) -> torch.Tensor:
    """Drop each available modality with probability p, never all of a sample's.

    available (B, 3) bool -> presence (B, 3) bool, a subset of ``available`` with at least one
    True per row (rows of ``available`` must each have one True). Where every available
    modality was dropped, one of them, chosen uniformly, is kept.
    """
    if available.ndim != 2 or not bool(available.any(dim=1).all()):
        raise ValueError(f"available: expected (B, M) bool with a True in every row, got "
                         f"{tuple(available.shape)} with {int((~available.any(dim=1)).sum())} empty rows")
    keep = torch.rand(available.shape, generator=generator) >= p
    presence = available & keep
    # Random priority among the available modalities; the top one is the fallback.
    priority = torch.rand(available.shape, generator=generator).masked_fill(~available, -1.0)
    fallback = torch.nn.functional.one_hot(priority.argmax(dim=1), available.shape[1]).bool()
    empty = ~presence.any(dim=1, keepdim=True)
    return torch.where(empty, fallback, presence)
