"""``edgemesh train CONFIG``: two-phase training of the multimodal mesh model (torch inside run).

One process by default; under ``torchrun --nproc_per_node N`` (WORLD_SIZE > 1) it trains with
torch DDP (nccl on CUDA, gloo on CPU).
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "train",
        help="train the multimodal mesh recovery model from a YAML config",
        description=("Train the multimodal mesh model (thesis chapter 4): phase 1 with the head frozen, "
                     "phase 2 everything; writes OUT/ckpt.pt and OUT/state.pt after every epoch."),
    )
    parser.add_argument("config", type=Path, help="training config YAML (e.g. export/configs/tiny.yaml)")
    parser.add_argument("--out", type=Path, default=None, help="output folder (default runs/<config name>)")
    parser.add_argument("--resume", action="store_true", help="continue from OUT/state.pt")
    parser.add_argument("--data", type=Path, default=None, help="override the config's data_dir")
    parser.add_argument("--stop-after", type=int, default=None, metavar="N",
                        help="train at most N epochs in this call (resume later with --resume)")
    parser.set_defaults(func=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from edgemesh.errors import ConfigError
    from edgemesh_export.train.config import load_train_config
    from edgemesh_export.train.loop import train

    try:
        cfg = load_train_config(args.config, data_dir=str(args.data) if args.data else None)
    except (ConfigError, FileNotFoundError) as exc:
        print(f"edgemesh train: error: {exc}", file=sys.stderr)
        return 2
    out = args.out or Path("runs") / args.config.stem
    command = shlex.join(["edgemesh", *sys.argv[1:]]) if sys.argv[1:2] == ["train"] else shlex.join(sys.argv)
    ckpt = train(cfg, out, resume=args.resume, command=command, stop_after=args.stop_after)
    print(f"checkpoint: {ckpt}")
    return 0
