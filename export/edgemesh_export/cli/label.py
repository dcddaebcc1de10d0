"""``edgemesh label``: STCrowd-Mesh and LLVIP-Mesh training sets from the real datasets (thesis chapter 3).

    edgemesh label stcrowd ROOT --out DIR [--teacher EXPORT_DIR|MODEL.onnx] [--steps 150] [--box-origin auto]
    edgemesh label llvip ROOT --out DIR [--teacher EXPORT_DIR|MODEL.onnx] [--focal-px F]

Both are resumable (frames listed in DIR/work/done.txt are skipped) and end with a summary;
``edgemesh train CONFIG --data DIR`` then trains on the result (docs/label_format.md).
Torch is imported inside the run functions.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

from edgemesh_export.cli.arg_types import crop_hw, positive_int



def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("root", type=Path, help="dataset folder")
    p.add_argument("--out", type=Path, required=True, help="output folder (shards, annotations.jsonl, overlays)")
    p.add_argument("--teacher", type=Path, default=None,
                   help="edgemesh export folder or an ONNX file under the mesh-graph contract (default: the bundled model)")
    p.add_argument("--teacher-focal-px", type=float, default=None, help="ONNX teacher: crop focal (default HMR 2.0's)")
    p.add_argument("--body-model", type=Path, default=None, help="body model file (default: the bundled open model)")
    p.add_argument("--crop", type=crop_hw, default=(128, 96), metavar="HxW", help="crop size of the written samples")
    p.add_argument("--seed", type=int, default=0, help="split seed")
    p.add_argument("--overlays", type=int, default=4, help="frames drawn as overlay PNGs")
    p.add_argument("--limit", type=positive_int, default=None, help="label at most this many new frames")
    p.add_argument("--no-progress", action="store_true")


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("label", help="SMPL pseudo-labels for STCrowd / LLVIP (training shards)",
                                   description="Thesis chapter 3: STCrowd-Mesh and LLVIP-Mesh (docs/label_format.md).")
    modes = parser.add_subparsers(dest="label_dataset", metavar="DATASET")
    modes.required = True
    st = modes.add_parser("stcrowd", help="STCrowd: teacher + LiDAR-guided refinement (Algorithm 1)")
    _common(st)
    st.add_argument("--steps", type=positive_int, default=150, help="Adam steps of the refinement")
    st.add_argument("--box-origin", choices=("auto", "center", "top_left"), default="auto",
                    help="image boundingbox origin (auto: decided from the projected corners)")
    st.add_argument("--split-unit", choices=("frame", "sequence"), default="frame")
    st.add_argument("--splits", nargs="*", default=None, help="split.json splits to read (default: all)")
    st.add_argument("--device", default="auto", help="torch device of the refinement (auto: CUDA when present)")
    st.set_defaults(func=run_stcrowd)
    ll = modes.add_parser("llvip", help="LLVIP: teacher meshes, shared by the visible and infrared crops")
    _common(ll)
    ll.add_argument("--focal-px", type=float, default=None, help="LLVIP intrinsics (default: HMR 2.0's convention)")
    ll.set_defaults(func=run_llvip)
    return parser


def _setup(args: argparse.Namespace):
    from edgemesh.body import load_body_model
    from edgemesh_export.label.config import LabelConfig
    from edgemesh_export.label.teacher import Teacher
    from edgemesh_export.world.sample_crops import CropConfig

    from edgemesh.runtime.pipeline import DEFAULT_MODELS_DIR

    teacher_path = args.teacher or DEFAULT_MODELS_DIR
    if teacher_path.suffix == ".onnx":
        teacher = Teacher.from_onnx(teacher_path, focal_px=args.teacher_focal_px)
    else:
        teacher = Teacher.from_export(teacher_path)
    config = LabelConfig(crop=CropConfig(crop_hw=args.crop), overlays=args.overlays, limit_frames=args.limit,
                         progress=not args.no_progress)
    config = replace(config, split=replace(config.split, seed=args.seed))
    return teacher, load_body_model(args.body_model), config


def run_stcrowd(args: argparse.Namespace) -> int:
    from edgemesh_export.label.label_stcrowd import label_stcrowd
    from edgemesh_export.label.run import format_summary

    teacher, model, config = _setup(args)
    config = replace(config, refine=replace(config.refine, steps=args.steps, device=args.device),
                     given_box_origin=None if args.box_origin == "auto" else args.box_origin,
                     split=replace(config.split, unit=args.split_unit))
    summary = label_stcrowd(args.root, args.out, teacher, model, config, tuple(args.splits) if args.splits else None)
    print(format_summary(summary))
    for seq, d in summary["box_origin"].items():
        print(f"  sequence {seq}: image boxes read as {d['origin']} ({d['decided_by']}, median errors {d['median_error']})")
    return 0


def run_llvip(args: argparse.Namespace) -> int:
    from edgemesh_export.label.label_llvip import label_llvip
    from edgemesh_export.label.run import format_summary

    teacher, model, config = _setup(args)
    summary = label_llvip(args.root, args.out, teacher, model, replace(config, llvip_focal_px=args.focal_px))
    print(format_summary(summary))
    return 0
