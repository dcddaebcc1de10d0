"""``edgemesh detector rescorer-train``: candidates of the shipped pipeline, the box rescorer trained and exported.

    edgemesh detector rescorer-train --data GRID_DIR... --full-res-data FULL_RES_DIR... --out DIR [--split val]
        [--profile cpu-2core] [--subsets rgb+lidar] [--candidates NPZ] [--reuse-candidates] [--epochs 40] [--seed 0]

The pipeline's settings (box voting, refiner passes and score weight, thresholds, zoom) are the runtime
profile's ``detector`` block; its model folders are the committed ones unless given.
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

DEFAULT_MODELS = Path(__file__).resolve().parents[3] / "edgemesh" / "models"
FOLDER_FRAME_STRIDE = 1_000_000  # frame ids of the n-th --data folder start at n x this in the candidate table


def add_parser(modes: argparse._SubParsersAction, command) -> None:
    rs = modes.add_parser("rescorer-train", help="the box rescorer: the pipeline's kept boxes on detector frames, "
                                                 "an MLP on their features, one FP32 graph per subset with manifest")
    rs.add_argument("--data", type=Path, nargs="+", required=True,
                    help="detector frame folders on the grid (`edgemesh detector data`)")
    rs.add_argument("--full-res-data", type=Path, nargs="+", required=True,
                    help="the same frames at the camera's resolution (`... --input-hw 480 640`), one per --data")
    rs.add_argument("--split", default="val")
    rs.add_argument("--out", type=Path, required=True, help="export folder")
    rs.add_argument("--profile", default="cpu-2core", help="runtime profile whose detector block sets the pipeline")
    rs.add_argument("--model", type=Path, default=DEFAULT_MODELS / "detector")
    rs.add_argument("--refiner", type=Path, default=DEFAULT_MODELS / "box_refiner")
    rs.add_argument("--zoom", type=Path, default=DEFAULT_MODELS / "detector_zoom",
                    help="zoom detector export, used where the profile turns the zoom on")
    rs.add_argument("--subsets", default="rgb+lidar", help="comma list of subsets with LiDAR to train for")
    rs.add_argument("--candidates", type=Path, default=None,
                    help="where the candidate table is kept (default runs/<out folder name>_candidates.npz)")
    rs.add_argument("--reuse-candidates", action="store_true",
                    help="train on the kept candidate table (from an earlier run on the same frames) instead of "
                         "remaking it")
    rs.add_argument("--rescore-min-score", type=float, default=None,
                    help="the faintest detector score the runtime refines and rescores in the subsets the rescorer "
                         "covers (its manifest's rescore_min_score; default: the profile's detector.learned one); "
                         "the threshold is chosen against the profile's pipeline among those peaks")
    rs.add_argument("--threshold-rule", choices=("false_alarms", "recall"), default=None,
                    help="the operating threshold keeps the profile pipeline's false alarms (default: finds more "
                         "people) or its recall (fewer false alarms) on the held-out frames")
    rs.add_argument("--epochs", type=int, default=None)
    rs.add_argument("--seed", type=int, default=None)
    rs.add_argument("--val-fraction", type=float, default=None,
                    help="share of the frames held out to pick the threshold and report AUC (default 0.2)")
    rs.set_defaults(func=lambda args: run_rescorer_train(args, command()))


def run_rescorer_train(args: argparse.Namespace, command: str) -> int:
    import numpy as np

    from edgemesh.modality import parse_subset, subset_name
    from edgemesh.runtime.config import load_runtime_config
    from edgemesh_export.detector.rescorer_train import (CANDIDATES_FILE, RescorerTrainConfig, candidate_table,
                                                         export_rescorer, train_rescorer)

    detector = load_runtime_config(args.profile).detector
    try:
        subsets = [parse_subset(s) for s in args.subsets.split(",") if s.strip()]
    except ValueError as e:
        raise SystemExit(f"--subsets: {e}") from None
    cfg = RescorerTrainConfig()
    cfg = dataclasses.replace(cfg, **{k: v for k, v in (("epochs", args.epochs), ("seed", args.seed),
                                                    ("val_fraction", args.val_fraction),
                                                    ("threshold_rule", args.threshold_rule)) if v is not None})
    cand_path = args.candidates or Path("runs") / f"{args.out.name}_{CANDIDATES_FILE}"
    if args.reuse_candidates:
        if not cand_path.is_file():
            raise SystemExit(f"--reuse-candidates: expected {cand_path} from an earlier run, found none")
        with np.load(cand_path) as z:
            table = {k: z[k] for k in z.files}
    else:
        if len(args.data) != len(args.full_res_data):
            raise SystemExit(f"--full-res-data: expected one folder per --data folder ({len(args.data)}), "
                             f"got {len(args.full_res_data)}")
        parts = []
        for n, (grid, full) in enumerate(zip(args.data, args.full_res_data)):
            for s in subsets:
                part = candidate_table(args.model, args.refiner, args.zoom if detector.zoom.enabled else None, grid,
                                       full, args.split, s, detector.learned)
                part["frame"] = part["frame"] + n * FOLDER_FRAME_STRIDE  # frames of different folders stay apart
                parts.append(part)
        table = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
        cand_path.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(cand_path, **table)
    floor = detector.learned.rescore_floor if args.rescore_min_score is None else args.rescore_min_score
    if not 0.0 <= floor <= 1.0:
        raise SystemExit(f"--rescore-min-score: expected a score in [0, 1], got {floor}")
    net, metrics = train_rescorer(table, cfg, pipeline_threshold=detector.learned.score_threshold, floor=floor)
    info = {"command": command, "seed": cfg.seed, "config": dataclasses.asdict(cfg),
            "data": {"grid": [str(d) for d in args.data], "full_res": [str(d) for d in args.full_res_data],
                     "split": args.split,
                     "profile": args.profile, "subsets": [subset_name(s) for s in subsets],
                     "detector": str(args.model), "refiner": str(args.refiner),
                     "zoom": str(args.zoom) if detector.zoom.enabled else None}}
    out = export_rescorer(net, subsets, args.out, metrics, info, table["features"])
    print(f"box rescorer export: {out}")
    print("  " + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in metrics.items()))
    return 0
