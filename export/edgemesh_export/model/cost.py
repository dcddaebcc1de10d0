"""Parameter counts, forward FLOPs and eager CPU forward latency per size (batch 1).

FLOPs (torch.utils.flop_counter, matmuls/convs/attention) do not depend on machine load;
latencies do: on a shared machine report the minimum of several runs and the load.

    python -m edgemesh_export.model.cost --sizes tiny small base hmr2 --threads 2
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import torch

from .network import build_model
from .sizes import SIZES, model_config

SUBSETS = {"rgb": (True, False, False), "rgb+lidar+ir": (True, True, True)}


def parameter_counts(size: str) -> dict[str, int]:
    """Parameters of the whole model, the encoder (embedding + blocks) and the head (meta device)."""
    with torch.device("meta"):
        model = build_model(model_config(size))
    counts = {"total": 0, "encoder": 0, "head": 0}
    for name, p in model.named_parameters():
        counts["total"] += p.numel()
        counts["head" if name.startswith("head.") else "encoder"] += p.numel()
    return counts


def _inputs(model, subset: str) -> tuple[list[torch.Tensor | None], torch.Tensor]:
    h, w = model.cfg.crop_hw
    flags = SUBSETS[subset]
    channels = (3, 2, 1)
    inputs = [torch.randn(1, c, h, w) if on else None for c, on in zip(channels, flags)]
    return inputs, torch.tensor([flags])


@torch.no_grad()
def forward_gflops(model, subset: str) -> float:
    """GFLOPs of one forward of one crop (one counted run)."""
    from torch.utils.flop_counter import FlopCounterMode

    inputs, presence = _inputs(model, subset)
    with FlopCounterMode(display=False) as counter:
        model(*inputs, presence)
    return counter.get_total_flops() / 1e9


@torch.no_grad()
def forward_latency_ms(model, subset: str, repeats: int, warmup: int = 1) -> list[float]:
    """Eager forward times (ms) of one crop; absent modalities are left out of the graph (None)."""
    inputs, presence = _inputs(model, subset)
    times = []
    for i in range(warmup + repeats):
        t0 = time.perf_counter()
        model(*inputs, presence)
        if i >= warmup:
            times.append(1000 * (time.perf_counter() - t0))
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", default=list(SIZES), choices=list(SIZES))
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=10, help="timed runs per size (hmr2: 1)")
    parser.add_argument("--no-latency", action="store_true", help="parameters and FLOPs only")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    rows = []
    for size in args.sizes:
        repeats, warmup = (1, 0) if size == "hmr2" else (args.repeats, 2)
        row = {"size": size, "params": parameter_counts(size), "threads": args.threads}
        torch.manual_seed(0)
        model = build_model(model_config(size)).eval()
        for subset in SUBSETS:
            row[f"gflops_{subset}"] = round(forward_gflops(model, subset), 2)
            if not args.no_latency:
                times = forward_latency_ms(model, subset, repeats, warmup)
                row[f"ms_{subset}"] = {"median": statistics.median(times), "min": min(times)}
        rows.append(row)
        print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
