"""``edgemesh world``: synthetic multimodal recordings, training samples and the demo.

    edgemesh world --out DIR --frames N --people K --seed S [--night] [--rate-hz 10] [--beams 128]
    edgemesh world samples --out DIR --count N --seed S [--workers 2] [--crop 128x96]
    edgemesh world demo [--out edgemesh/data/demo]
    edgemesh world sheets [--out docs/img]

Heavy modules (embreex, scipy, trimesh) are imported inside the run functions.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from edgemesh_export.cli.arg_types import crop_hw, positive_int



def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "world",
        help="render synthetic RGB/LiDAR/IR recordings, training samples or the demo",
        description="Synthetic multimodal world with exact SMPL ground truth (docs/recording_format.md).",
    )
    parser.add_argument("--out", type=Path, help="recording folder to write")
    parser.add_argument("--frames", type=positive_int, default=50)
    parser.add_argument("--people", type=positive_int, default=2, help="casualties (motor labels cycle normal, absent, abnormal)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--night", action="store_true", help="night light: dark, noisy RGB; IR unaffected")
    parser.add_argument("--rate-hz", type=float, default=10.0)
    parser.add_argument("--beams", type=positive_int, default=128)
    parser.add_argument("--azimuth-steps", type=positive_int, default=1024)
    parser.add_argument("--missing-prob", type=float, default=0.0, help="random per-sensor frame drops")
    parser.add_argument("--distance-range", type=float, nargs=2, default=(5.0, 14.0), metavar=("NEAR", "FAR"),
                        help="casualty centres from the sensor head, metres (default 5 14)")
    parser.set_defaults(func=run_recording)
    modes = parser.add_subparsers(dest="world_mode", metavar="MODE")

    samples = modes.add_parser("samples", help="person-centred training shards (train/val/test + meta.yaml)")
    samples.add_argument("--out", type=Path, required=True)
    samples.add_argument("--count", type=positive_int, required=True, help="samples over all splits")
    samples.add_argument("--seed", type=int, default=0, help="train/val seed (the test split is fixed)")
    samples.add_argument("--workers", type=positive_int, default=2)
    samples.add_argument("--crop", type=crop_hw, default=(128, 96), metavar="HxW")
    samples.add_argument("--shard-size", type=positive_int, default=1000)
    samples.add_argument("--val-fraction", type=float, default=0.05)
    samples.add_argument("--test-fraction", type=float, default=0.05)
    samples.set_defaults(func=run_samples)

    demo = modes.add_parser("demo", help="regenerate the shipped demo recording")
    demo.add_argument("--out", type=Path, default=None, help="default: the package's edgemesh/data/demo")
    demo.set_defaults(func=run_demo)

    sheets = modes.add_parser("sheets", help="contact sheets of the three modalities with the GT mesh")
    sheets.add_argument("--out", type=Path, default=Path("docs/img"))
    sheets.add_argument("--seed", type=int, default=3)
    sheets.add_argument("--samples-shard", type=Path, default=None, help="also draw crops of this shard")
    sheets.set_defaults(func=run_sheets)
    return parser


def run_recording(args: argparse.Namespace) -> int:
    if args.out is None:
        print("edgemesh world: error: --out DIR is required (or use a mode: samples, demo, sheets)", file=sys.stderr)
        return 2
    near, far = args.distance_range
    if not 0.0 < near < far:
        print(f"edgemesh world: error: --distance-range: expected 0 < NEAR < FAR metres, got {near:g} {far:g}",
              file=sys.stderr)
        return 2
    from edgemesh.body import load_body_model
    from edgemesh_export.world.recording import RecordingConfig, write_recording

    config = RecordingConfig(
        frames=args.frames, rate_hz=args.rate_hz, people=args.people, seed=args.seed, night=args.night,
        beams=args.beams, azimuth_steps=args.azimuth_steps, missing_prob=args.missing_prob,
        distance_range_m=tuple(args.distance_range),
    )
    out = write_recording(args.out, load_body_model(), config)
    print(f"recording: {out} ({args.frames} frames)")
    return 0


def run_samples(args: argparse.Namespace) -> int:
    from edgemesh_export.world.sample_crops import CropConfig
    from edgemesh_export.world.samples import SamplesConfig, write_samples

    config = SamplesConfig(
        count=args.count, seed=args.seed, workers=args.workers, shard_size=args.shard_size,
        val_fraction=args.val_fraction, test_fraction=args.test_fraction, crop=CropConfig(crop_hw=args.crop),
    )
    meta = write_samples(args.out, config)
    seconds = meta["generation_seconds"]["total"]
    print(f"samples: {args.out} {meta['counts']} in {seconds:.0f} s ({args.count / max(seconds, 1e-9):.1f} samples/s)")
    return 0


def run_demo(args: argparse.Namespace) -> int:
    from edgemesh.body import load_body_model
    from edgemesh_export.world.demo import DEMO_CONFIG, default_demo_dir
    from edgemesh_export.world.recording import write_recording

    out = write_recording(args.out or default_demo_dir(), load_body_model(), DEMO_CONFIG)
    size_mb = sum(p.stat().st_size for p in out.rglob("*") if p.is_file()) / 1e6
    print(f"demo recording: {out} ({size_mb:.1f} MB)")
    return 0


def run_sheets(args: argparse.Namespace) -> int:
    from edgemesh.body import load_body_model
    from edgemesh_export.world.contact_sheet import write_contact_sheets

    for path in write_contact_sheets(args.out, load_body_model(), seed=args.seed, samples_shard=args.samples_shard):
        print(f"contact sheet: {path}")
    return 0
