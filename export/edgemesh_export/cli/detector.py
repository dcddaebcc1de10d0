"""``edgemesh detector``: the learned person detector's data, training, export and evaluation.

    edgemesh detector data --out DIR --frames N --seed S [--workers 2] [--distance-range 8 25] [--night-prob 0.7]
        [--posture-weight lying_side=0.3 ...]
    edgemesh detector train CONFIG [--out DIR] [--resume] [--data DIR] [--stop-after N]
    edgemesh detector export CKPT --out DIR --calibration DATA_DIR [--no-int8] [--subsets all]
    edgemesh detector eval --model DIR --data DIR --out REPORT_DIR [--precision int8]
    edgemesh detector threshold --model DIR --data DIR [--split val] [--out DIR]
    edgemesh detector refiner-train CONFIG [--out DIR]
    edgemesh detector refiner-export CKPT --out DIR [--data FULL_RES_DATA_DIR]
    edgemesh detector rescorer-train --data DIR --full-res-data DIR --out DIR [--profile cpu-2core]

torch and the world's heavy modules are imported inside the run functions.
"""

from __future__ import annotations

import argparse
import dataclasses
import shlex
import sys
from pathlib import Path


def _positive(text: str) -> int:
    value = int(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text}")
    return value


def _command() -> str:
    argv = sys.argv[1:]
    return shlex.join(["edgemesh", *argv]) if argv[:1] == ["detector"] else shlex.join(sys.argv)


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "detector", help="learned multimodal person detector: data, train, export, eval",
        description="A small CenterNet-style person detector on RGB, LiDAR depth and IR, trained on the world.")
    modes = parser.add_subparsers(dest="detector_mode", metavar="MODE")
    modes.required = True

    data = modes.add_parser("data", help="render full frames of random scenes into npz shards")
    data.add_argument("--out", type=Path, required=True)
    data.add_argument("--frames", type=_positive, required=True, help="frames over all splits")
    data.add_argument("--seed", type=int, default=0, help="train/val seed (the test split is fixed)")
    data.add_argument("--workers", type=_positive, default=2)
    data.add_argument("--shard-size", type=_positive, default=250)
    data.add_argument("--val-fraction", type=float, default=0.03)
    data.add_argument("--test-fraction", type=float, default=0.1)
    data.add_argument("--input-hw", type=_positive, nargs=2, default=None, metavar=("H", "W"),
                      help="the detector's input grid (default 240 320); a model trained or scored on these frames "
                           "must have the same model.input_hw")
    data.add_argument("--full-res-splits", type=_splits, default=("test",), metavar="SPLITS",
                      help="splits whose RGB is rendered at the camera's resolution and resized onto the grid by the "
                           "runtime's code, comma-separated or 'none' (default test; the others render on the grid "
                           "directly, 4x fewer rays); two folders of the same splits and seed at two --input-hw hold "
                           "the same people and boxes only where both render those splits at full resolution")
    data.add_argument("--baseline-splits", type=_splits, default=("test",), metavar="SPLITS",
                      help="splits on which the cheap detectors and HOG run, comma-separated or 'none' (default test)")
    data.add_argument("--lidar-height", action="store_true",
                      help="also store each LiDAR return's height above the local ground on the grid "
                           "(lidar_height_m), for a network trained with model.lidar_height")
    data.add_argument("--distance-range", type=float, nargs=2, default=None, metavar=("NEAR", "FAR"),
                      help="metres from the sensor head at which people are placed (default 2 25, the scene "
                           "sampler's); e.g. 8 25 renders more far people for a refiner's training frames")
    data.add_argument("--night-prob", type=float, default=None, metavar="P",
                      help="share of night scenes (default 0.5)")
    data.add_argument("--posture-weight", action="append", default=[], metavar="NAME=W",
                      help="draw weight of one posture instead of its default (repeatable; names: standing, "
                           "walking, sitting, lying_supine, lying_prone, lying_side, kneeling, arms_raised)")
    data.set_defaults(func=run_data)

    train = modes.add_parser("train", help="train from a YAML config (resumable)")
    train.add_argument("config", type=Path, help="e.g. export/configs/detector_default.yaml")
    train.add_argument("--out", type=Path, default=None, help="output folder (default runs/<config name>)")
    train.add_argument("--resume", action="store_true", help="continue from OUT/state.pt")
    train.add_argument("--data", type=Path, default=None, help="override the config's data_dir")
    train.add_argument("--stop-after", type=_positive, default=None, metavar="N", help="at most N epochs in this call")
    train.set_defaults(func=run_train)

    export = modes.add_parser("export", help="ONNX graphs per modality subset (FP32, INT8) and manifest.yaml")
    export.add_argument("checkpoint", type=Path)
    export.add_argument("--out", type=Path, required=True)
    export.add_argument("--calibration", type=Path, default=None, help="detector data folder for INT8 calibration")
    export.add_argument("--calibration-split", default="val")
    export.add_argument("--calibration-frames", type=_positive, default=64)
    export.add_argument("--no-int8", action="store_true")
    export.add_argument("--subsets", default="all", help="'all' or a comma list such as 'rgb,rgb+lidar'")
    export.add_argument("--activations", default="u8", choices=("u8", "s8"), help="INT8 activation type")
    export.add_argument("--full-range", action="store_true",
                        help="8-bit INT8 weights instead of 7-bit: only for graphs that run on VNNI or ARM cores (on "
                             "x86 without VNNI the full range saturates and loses boxes)")
    export.add_argument("--input-hw", type=_positive, nargs=2, default=None, metavar=("H", "W"),
                        help="trace the graphs at this input instead of the checkpoint's (the same weights, fully "
                             "convolutional); --calibration frames must be of that size")
    export.set_defaults(func=run_export)

    ev = modes.add_parser("eval", help="AP50 and recall per posture, subset, day/night, against the baselines")
    ev.add_argument("--model", type=Path, required=True, help="export folder with manifest.yaml")
    ev.add_argument("--data", type=Path, required=True)
    ev.add_argument("--split", default="test")
    ev.add_argument("--precision", default="int8", choices=("fp32", "int8"))
    ev.add_argument("--out", type=Path, required=True, help="folder for metrics.json and metrics.md")
    ev.add_argument("--subsets", default="all",
                    help="'all' (every exported subset) or a comma list such as 'rgb+lidar,rgb+lidar+ir': score only "
                         "these graphs (the goals of a subset left out read nan)")
    ev.add_argument("--match-iou", type=float, default=0.5,
                    help="overlap a box needs to count as a hit (default 0.5: AP50, issue 9's goals); lower values "
                         "show how much is lost on box precision alone")
    ev.add_argument("--min-visible", type=float, default=None,
                    help="visible share of a person's box below which they are an ignore region (default 0.25, "
                         "issue 9's goals; CityPersons' 'reasonable' subset asks 0.65)")
    ev.add_argument("--box-vote-radius", type=int, default=None,
                    help="box voting window (detector.learned.box_vote_radius; default: the runtime's, 0)")
    ev.add_argument("--flip-average", action="store_true",
                    help="average each graph's head maps with its maps on the mirrored frame (detector.learned."
                         "flip_average): a second run of each graph per frame")
    ev.add_argument("--refiner", type=Path, default=None,
                    help="box refiner export folder (`edgemesh detector refiner-export`): refine the boxes first")
    ev.add_argument("--full-res-data", type=Path, default=None,
                    help="the same frames at the camera's resolution (`edgemesh detector data ... --input-hw 480 "
                         "640`), which the refiner looks at; needed with --refiner")
    ev.add_argument("--refiner-passes", type=int, default=None,
                    help="refinements of each box, each around the last one's (detector.learned.refine_passes; "
                         "default: the runtime's, 2)")
    ev.add_argument("--score-threshold", type=float, default=None,
                    help="operating threshold the recall and precision columns are taken at "
                         "(detector.learned.score_threshold; default: the code's, 0.35; the shipped profiles rescore "
                         "with the refiner and use 0.40); AP50 does not depend on it")
    ev.add_argument("--refiner-score-weight", type=float, default=None,
                    help="mix the refiner's quality into each refined box's score, score^(1-w) x quality^w "
                         "(detector.learned.refiner_score_weight; needs a refiner with the quality read-out; "
                         "default: the runtime's, 0)")
    ev.add_argument("--rescore-min-score", type=float, default=None,
                    help="with --refiner-score-weight: as the runtime, only peaks the detector alone scores at least "
                         "this (or --score-threshold, if lower) can pass the operating threshold; the fainter ones, "
                         "rescored, rank under it (detector.learned.rescore_min_score; default: the code's, 0.35)")
    ev.add_argument("--rescorer", type=Path, default=None,
                    help="box rescorer export folder (`edgemesh detector rescorer-train`): its probability scores "
                         "the refined boxes of the subsets it covers (needs --refiner and --refiner-score-weight)")
    ev.add_argument("--zoom", type=Path, default=None,
                    help="zoom detector export folder (edgemesh/models/detector_zoom): add its far people found on "
                         "full-resolution windows of the horizon band (detector.zoom); needs --full-res-data")
    ev.add_argument("--zoom-score-factor", type=float, default=None,
                    help="added zoom peaks' scores times this (detector.zoom.score_factor; default: the runtime's)")
    ev.add_argument("--zoom-max-grid-height", type=float, default=None,
                    help="added zoom peaks kept where their box is shorter on the main grid (detector.zoom."
                         "max_grid_height_px; default: the runtime's, none)")
    ev.add_argument("--zoom-merge", choices=("fuse", "add"), default=None,
                    help="how zoom peaks join the main graph's (detector.zoom.merge; default: the runtime's, fuse)")
    ev.add_argument("--zoom-fuse-iou", type=float, default=None,
                    help="with fuse: the IoU at which a zoom peak and a main peak are one person "
                         "(detector.zoom.fuse_iou; default: the runtime's)")
    ev.set_defaults(func=run_eval)

    rt = modes.add_parser("refiner-train", help="train the box refiner on full-resolution frames (YAML config)")
    rt.add_argument("config", type=Path, help="e.g. export/configs/box_refiner.yaml")
    rt.add_argument("--out", type=Path, default=None, help="output folder (default runs/<config name>)")
    rt.set_defaults(func=run_refiner_train)

    rx = modes.add_parser("refiner-export", help="the box refiner as one FP32 ONNX graph per subset, with manifest")
    rx.add_argument("checkpoint", type=Path)
    rx.add_argument("--out", type=Path, required=True)
    rx.add_argument("--data", type=Path, default=None, help="full-resolution frames whose val people check parity")
    rx.set_defaults(func=run_refiner_export)

    from edgemesh_export.cli.rescorer import add_parser as add_rescorer_parser

    add_rescorer_parser(modes, _command)

    th = modes.add_parser("threshold", help="precision / recall / F1 per score threshold on the val split: "
                                            "the operating point by F1")
    th.add_argument("--model", type=Path, required=True, help="export folder with manifest.yaml")
    th.add_argument("--data", type=Path, required=True)
    th.add_argument("--split", default="val", help="held-out frames to choose on (not the reported test split)")
    th.add_argument("--precision", default="fp32", choices=("fp32", "int8"))
    th.add_argument("--out", type=Path, help="also write threshold.md here")
    th.set_defaults(func=run_threshold)
    return parser


def _splits(text: str) -> tuple[str, ...]:
    """'train,val' -> ('train', 'val'); 'none' -> ()."""
    names = () if text.strip() == "none" else tuple(t.strip() for t in text.split(",") if t.strip())
    bad = [n for n in names if n not in ("train", "val", "test")]
    if bad:
        raise argparse.ArgumentTypeError(f"expected a comma list of train, val, test (or 'none'), got {text!r}")
    return names


def _scene_config(args: argparse.Namespace):
    """The scene sampler's config with ``--distance-range``, ``--night-prob`` and ``--posture-weight`` applied;
    ValueError naming the option when one is out of range."""
    from edgemesh_export.world.scene_sampler import SceneConfig

    scene = SceneConfig()
    changes: dict = {}
    if args.distance_range is not None:
        near, far = args.distance_range
        if not 0 < near < far:
            raise ValueError(f"--distance-range: expected 0 < NEAR < FAR metres, got {near:g} {far:g}")
        changes["distance_range_m"] = (float(near), float(far))
    if args.night_prob is not None:
        if not 0.0 <= args.night_prob <= 1.0:
            raise ValueError(f"--night-prob: expected a share in [0, 1], got {args.night_prob:g}")
        changes["night_prob"] = float(args.night_prob)
    if args.posture_weight:
        weights = dict(scene.posture_weights)
        for item in args.posture_weight:
            name, sep, value = item.partition("=")
            if not sep or name not in weights:
                raise ValueError(f"--posture-weight: expected NAME=W with NAME one of {', '.join(weights)}, got {item!r}")
            try:
                weight = float(value)
            except ValueError:
                weight = -1.0
            if not weight >= 0.0:
                raise ValueError(f"--posture-weight: expected a weight >= 0 for {name}, got {value!r}")
            weights[name] = weight
        if sum(weights.values()) <= 0:
            raise ValueError("--posture-weight: every posture weighs 0; at least one must be drawn")
        changes["posture_weights"] = weights
    return dataclasses.replace(scene, **changes)


def run_data(args: argparse.Namespace) -> int:
    from edgemesh.errors import ConfigError
    from edgemesh.detect.learned_input import DetectorInputSpec
    from edgemesh_export.detector.config import DetectorNetConfig
    from edgemesh_export.detector.data import DetectorDataConfig, write_detector_data

    spec = DetectorInputSpec()
    if args.input_hw is not None:
        try:
            DetectorNetConfig(input_hw=tuple(args.input_hw))  # the network's constraint on the grid
        except ConfigError as exc:
            print(f"edgemesh detector data: error: --input-hw: {exc}", file=sys.stderr)
            return 2
        spec = dataclasses.replace(spec, input_hw=tuple(args.input_hw))
    try:
        scene = _scene_config(args)
    except ValueError as exc:
        print(f"edgemesh detector data: error: {exc}", file=sys.stderr)
        return 2
    config = DetectorDataConfig(frames=args.frames, seed=args.seed, workers=args.workers, shard_size=args.shard_size,
                                val_fraction=args.val_fraction, test_fraction=args.test_fraction, spec=spec,
                                full_res_splits=args.full_res_splits, baseline_splits=args.baseline_splits,
                                lidar_height=args.lidar_height, scene=scene)
    meta = write_detector_data(args.out, config, _command())
    print(f"detector frames: {args.out} {meta['counts']} in {meta['generation_seconds']['total']:.0f} s")
    return 0


def _train_config(mode: str, load, *load_args):
    """``load(*load_args)``, or None after printing why the config cannot be used."""
    from edgemesh.errors import ConfigError

    try:
        return load(*load_args)
    except (ConfigError, FileNotFoundError, ValueError) as exc:
        print(f"edgemesh detector {mode}: error: {exc}", file=sys.stderr)
        return None


def run_train(args: argparse.Namespace) -> int:
    from edgemesh_export.detector.config import load_detector_train_config
    from edgemesh_export.detector.train import train_detector

    cfg = _train_config("train", load_detector_train_config, args.config, str(args.data) if args.data else None)
    if cfg is None:
        return 2
    out = args.out or Path("runs") / args.config.stem
    print(f"checkpoint: {train_detector(cfg, out, args.resume, _command(), args.stop_after)}")
    return 0


def run_export(args: argparse.Namespace) -> int:
    from edgemesh_export.detector.export import DetectorExportOptions, export_detector

    if not args.no_int8 and args.calibration is None:
        print("edgemesh detector export: error: INT8 needs --calibration DATA_DIR (or pass --no-int8)", file=sys.stderr)
        return 2
    opts = DetectorExportOptions(checkpoint=args.checkpoint, out_dir=args.out, int8=not args.no_int8,
                                 calibration_dir=args.calibration, calibration_split=args.calibration_split,
                                 calibration_frames=args.calibration_frames, subsets=args.subsets,
                                 activations=args.activations, reduce_range=not args.full_range,
                                 input_hw=None if args.input_hw is None else tuple(args.input_hw))
    print(f"detector export: {export_detector(opts, _command())}")
    return 0


def run_eval(args: argparse.Namespace) -> int:
    from edgemesh.detect.learned import LearnedDetectorParams
    from edgemesh.detect.zoom import ZoomParams
    from edgemesh.errors import ConfigError
    from edgemesh.modality import parse_subset
    from edgemesh.runtime.schema import from_mapping
    from edgemesh_export.detector.evaluate import evaluate_export
    from edgemesh_export.detector.metrics import EvalConfig
    from edgemesh_export.detector.report import write_report

    if not 0.0 < args.match_iou <= 1.0:
        raise SystemExit(f"--match-iou: expected a value in (0, 1], got {args.match_iou}")
    cfg = EvalConfig(iou_threshold=args.match_iou)
    if args.min_visible is not None:
        if not 0.0 <= args.min_visible <= 1.0:
            raise SystemExit(f"--min-visible: expected a share in [0, 1], got {args.min_visible}")
        cfg = dataclasses.replace(cfg, min_visible_fraction=args.min_visible)
    flags = {"box_vote_radius": ("--box-vote-radius", args.box_vote_radius),
             "flip_average": ("--flip-average", True if args.flip_average else None),
             "refine_passes": ("--refiner-passes", args.refiner_passes),
             "score_threshold": ("--score-threshold", args.score_threshold),
             "refiner_score_weight": ("--refiner-score-weight", args.refiner_score_weight),
             "rescore_min_score": ("--rescore-min-score", args.rescore_min_score)}
    learned = {}
    for key, (flag, value) in flags.items():
        if value is None:
            continue
        try:  # the runtime config's own checks (types, bounds), as detector.learned in a profile
            from_mapping(LearnedDetectorParams, {key: value}, "detector.learned")
        except ConfigError as e:
            raise SystemExit(f"{flag}: {e}") from None
        learned[key] = value
    params = from_mapping(LearnedDetectorParams, learned, "detector.learned")
    if (args.refiner is None and args.zoom is None) != (args.full_res_data is None):
        raise SystemExit("--full-res-data: expected with --refiner or --zoom, and neither without it")
    if args.rescorer is not None and (args.refiner is None or not params.refiner_score_weight > 0):
        raise SystemExit("--rescorer: expected with --refiner and --refiner-score-weight > 0 (it reads the quality)")
    given = {"score_factor": args.zoom_score_factor, "max_grid_height_px": args.zoom_max_grid_height,
             "merge": args.zoom_merge, "fuse_iou": args.zoom_fuse_iou}
    try:  # the runtime config's own checks (types, bounds), as detector.zoom in a profile
        zoom = from_mapping(ZoomParams, {"enabled": True, **{k: v for k, v in given.items() if v is not None}},
                            "detector.zoom")
    except ConfigError as e:
        raise SystemExit(f"--zoom-*: {e}") from None
    try:
        subsets = None if args.subsets == "all" else [parse_subset(s) for s in args.subsets.split(",") if s.strip()]
    except ValueError as e:
        raise SystemExit(f"--subsets: {e}") from None
    results = evaluate_export(args.model, args.data, args.split, args.precision, params=params,
                              cfg=cfg, refiner_dir=args.refiner, rescorer_dir=args.rescorer,
                              full_res_dir=args.full_res_data, zoom_dir=args.zoom, zoom_params=zoom, subsets=subsets)
    results["command"] = _command()
    json_path, md_path = write_report(results, args.out)
    print(f"detector metrics: {json_path} {md_path}")
    return 0


def run_threshold(args: argparse.Namespace) -> int:
    from edgemesh_export.detector.operating_point import sweep_markdown, threshold_sweep

    result = threshold_sweep(args.model, args.data, args.split, args.precision)
    text = sweep_markdown(result)
    print(text + f"best F1 {result['best']['f1']:.3f} at threshold {result['best']['threshold']:.3f} "
                 f"(runtime default {result['current']:g})")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "threshold.md").write_text(text)
    return 0


def run_refiner_train(args: argparse.Namespace) -> int:
    from edgemesh_export.detector.refiner_train import load_refiner_train_config, train_refiner

    cfg = _train_config("refiner-train", load_refiner_train_config, args.config)
    if cfg is None:
        return 2
    out = args.out or Path("runs") / args.config.stem
    print(f"checkpoint: {train_refiner(cfg, out, _command())}")
    return 0


def run_refiner_export(args: argparse.Namespace) -> int:
    from edgemesh_export.detector.refiner_export import export_refiner

    print(f"box refiner export: {export_refiner(args.checkpoint, args.out, args.data, _command())}")
    return 0
