"""``edgemesh export CKPT`` / ``edgemesh export --check DIR`` (torch imported only inside run)."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from edgemesh_export.exporter.options import (ACTIVATION_TYPES, CALIBRATION_METHODS, DEFAULT_OPSET, INT8_MODES,
                                              SUPPORTED_OPSETS, ExportLimits)
from edgemesh_export.model.config import ROOT_READOUTS


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    limits = ExportLimits()
    lo, hi = SUPPORTED_OPSETS
    parser = subparsers.add_parser(
        "export",
        help="export a checkpoint to ONNX graphs (one per modality subset, FP32 and INT8) with a manifest",
        description=("Write one ONNX graph per non-empty modality subset with a dynamic batch axis, each "
                     "checked against PyTorch, optionally an INT8 unifier variant calibrated on held-out "
                     "crops, and manifest.yaml describing them. --check DIR re-verifies an export folder."),
    )
    parser.add_argument("checkpoint", type=Path, nargs="?", help="ckpt.pt written by `edgemesh train`")
    parser.add_argument("--check", type=Path, metavar="DIR", help="re-verify an export folder instead")
    parser.add_argument("-o", "--out", type=Path, default=None, help="output folder (default CKPT_DIR/onnx)")
    parser.add_argument("--subsets", default=None,
                        help="'all' or a comma list such as 'rgb,rgb+lidar' (default: every subset of the "
                             "checkpoint's trained modalities)")
    parser.add_argument("--int8", action="store_true", help="also write INT8 graphs (needs --calibration)")
    parser.add_argument("--calibration", default=None, metavar="N|SAMPLES_DIR|RECORDING",
                        help="N held-out samples from the checkpoint's training data_dir, a folder written "
                             "by `edgemesh world samples`, or an edgemesh recording (docs/recording_format.md: "
                             "crops cut by the runtime's crop stage, boxes from gt.jsonl or the LiDAR-cluster/IR "
                             f"detectors); at least {limits.min_calibration_samples}")
    parser.add_argument("--calibration-count", type=int, default=None, metavar="N",
                        help="with a folder or recording: samples to calibrate on "
                             f"(default {limits.default_calibration_samples})")
    parser.add_argument("--calibration-profile", default="cpu-2core",
                        help="runtime config whose crop stage and detectors cut a recording's crops")
    parser.add_argument("--int8-mode", default="static_full", choices=INT8_MODES,
                        help="static_full (default): calibrated QDQ of the conv stem and of the blocks' and head's "
                             "MatMuls, U8 activations; mixed: the stem's QDQ plus dynamic MatMuls, as fast; "
                             "static: calibrated QDQ of the fusion blocks only; dynamic: the MatMuls only, no "
                             "calibration (docs/int8_findings.md)")
    parser.add_argument("--no-int8-pre-process", action="store_true",
                        help="skip onnxruntime's quant_pre_process before quantising (docs/int8_findings.md)")
    parser.add_argument("--no-simplify", action="store_true",
                        help="write the graphs as traced, without onnxruntime-independent simplification (onnxslim)")
    parser.add_argument("--calibration-split", default="test", help="held-out split of the folder (default test)")
    parser.add_argument("--calibration-method", default="minmax", choices=CALIBRATION_METHODS)
    parser.add_argument("--activations", default="s8", choices=ACTIVATION_TYPES,
                        help="INT8 activation type (default s8: as fast as u8 or faster here, see exporter/int8.py)")
    parser.add_argument("--opset", type=int, default=DEFAULT_OPSET,
                        help=f"ONNX opset, {lo}..{hi} (default {DEFAULT_OPSET})")
    parser.add_argument("--no-shared-weights", action="store_true",
                        help="self-contained graph files instead of shared, deduplicated weights files "
                             "(weights.bin, weights_1.bin, ...)")
    parser.add_argument("--body-model", type=Path, default=None,
                        help="body model the checkpoint was trained on (default: the bundled open model)")
    parser.add_argument("--root-readout", default="auto", choices=ROOT_READOUTS,
                        help="root-bin models: the graphs pick the likeliest root bin (argmax) or the bin of least "
                             "expected joint error (min_risk; auto picks it for root-bin models)")
    parser.add_argument("--overwrite", action="store_true", help="replace an existing output folder")
    parser.add_argument("--no-latency", action="store_true", help="skip the latency measurement")
    parser.set_defaults(func=run)
    return parser


def _fail(message: str) -> int:
    print(f"edgemesh export: error: {message}", file=sys.stderr)
    return 2


def run_check(args: argparse.Namespace) -> int:
    from edgemesh_export.exporter.check import check_export_dir

    report = check_export_dir(args.check, body_model=args.body_model)
    for line in report.lines:
        print(f"ok    {line}")
    for line in report.failures:
        print(f"FAIL  {line}")
    print(f"{args.check}: {'passed' if report.ok else f'{len(report.failures)} problem(s)'}")
    return 0 if report.ok else 1


def run(args: argparse.Namespace) -> int:
    from edgemesh_export.exporter.errors import ExportError
    from edgemesh_export.exporter.options import ExportOptions, parse_subsets

    if (args.check is None) == (args.checkpoint is None):
        return _fail("expected a checkpoint to export or --check DIR, exactly one of them")
    if args.check is not None:
        return run_check(args)
    try:
        opts = ExportOptions(
            checkpoint=args.checkpoint, out_dir=args.out,
            subsets=None if args.subsets is None else parse_subsets(args.subsets),
            int8=args.int8, calibration=args.calibration, calibration_count=args.calibration_count,
            calibration_split=args.calibration_split, calibration_method=args.calibration_method,
            int8_activation=args.activations, opset=args.opset, body_model=args.body_model,
            calibration_profile=args.calibration_profile, int8_mode=args.int8_mode,
            int8_pre_process=not args.no_int8_pre_process, simplify=not args.no_simplify,
            root_readout=args.root_readout, overwrite=args.overwrite, measure_latency=not args.no_latency,
            share_weights=not args.no_shared_weights)
        from edgemesh_export.exporter.export import export_checkpoint  # torch from here on

        out = export_checkpoint(opts, command=shlex.join(["edgemesh", *sys.argv[1:]]))
    except ExportError as exc:
        return _fail(str(exc))
    print(f"wrote {out / 'manifest.yaml'}")
    return 0
