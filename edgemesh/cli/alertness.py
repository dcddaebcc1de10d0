"""``edgemesh alertness FILE``: motor alertness (thesis Algorithm 2) of one pose sequence file."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

from edgemesh.alertness import MotorAlertnessConfig, MotorAlertnessResult, classify_motor, load_sequence
from edgemesh.errors import EdgemeshError


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "alertness",
        help="judge motor alertness (normal/abnormal/absent/not_testable) from a pose sequence",
        description=(
            "Subsample a pose sequence to 1 FPS by timestamps and count limb rotations between "
            "samples (thesis Algorithm 2). FILE is .npz or .json with timestamps_s and "
            "rotations (T, 24, 3, 3) or pose_aa (T, 72)."
        ),
    )
    parser.add_argument("file", type=Path, help="pose sequence (.npz or .json)")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.add_argument("--min-samples", type=int, default=None,
                        help=f"fewest 1-FPS samples to judge (default {MotorAlertnessConfig.min_samples})")
    parser.set_defaults(func=run)
    return parser


def run(args: argparse.Namespace) -> int:
    try:
        config = MotorAlertnessConfig()
        if args.min_samples is not None:
            config = dataclasses.replace(config, min_samples=args.min_samples)
        sequence = load_sequence(args.file)
        result = classify_motor(sequence.timestamps_s, sequence.pose, config)
    except (EdgemeshError, FileNotFoundError) as exc:
        print(f"edgemesh alertness: error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result.to_dict(), indent=2))
    else:
        print(format_result(result))
    return 0


def format_result(result: MotorAlertnessResult) -> str:
    """Label, evidence table (one row per sample pair, one column per joint) and reason."""
    ts = result.sample_timestamps_s
    span = float(ts[-1] - ts[0]) if ts.size else 0.0
    lines = [
        f"motor alertness: {result.label.value}",
        f"samples: {ts.size} at {result.sample_rate_hz:g} Hz over {span:.1f} s (from {result.frame_count} frames)",
    ]
    if result.angles_deg.size:
        width = max(9, *(len(n) for n in result.joint_names)) + 1
        lines.append(f"{'pair t (s)':>13}" + "".join(f"{n:>{width}}" for n in result.joint_names))
        for p, row in enumerate(result.angles_deg):
            cells = [_cell(a, s, m) for a, s, m in zip(row, result.strong[p], result.mild[p])]
            lines.append(f"{ts[p]:>6.1f}-{ts[p + 1]:<6.1f}" + "".join(f"{c:>{width}}" for c in cells))
        lines.append("angles in deg; ** strong (> threshold), * mild band, - not compared (gap)")
    lines.append(f"counts: strong {result.count_strong}, mild {result.count_mild}")
    lines.append(f"reason: {result.reason}")
    return "\n".join(lines)


def _cell(angle: float, strong: bool, mild: bool) -> str:
    if np.isnan(angle):
        return "-"
    return f"{angle:.1f}" + ("**" if strong else "* " if mild else "  ")  # keeps the decimal points aligned
