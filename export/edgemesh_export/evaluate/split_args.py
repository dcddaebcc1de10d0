"""The command line the per-split diagnostics share (``limbs``, ``root_error``): a checkpoint scored on
one split of a samples folder."""

from __future__ import annotations

import argparse
from pathlib import Path

from edgemesh_export.model.config import ROOT_READOUTS


def split_parser(doc: str, outputs: str) -> argparse.ArgumentParser:
    """CHECKPOINT --data DIR [--split] [--root-readout] [--threads] [--out DIR] (``outputs``: what --out holds)."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("checkpoint", type=Path)
    parser.add_argument("--data", type=Path, required=True, help="samples folder (edgemesh world samples)")
    parser.add_argument("--split", default="test")
    parser.add_argument("--root-readout", default="auto", choices=ROOT_READOUTS,
                        help="root-bin models: the likeliest bin or the least expected error (auto: min_risk)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--out", type=Path, default=None, help=f"folder for {outputs}")
    return parser
