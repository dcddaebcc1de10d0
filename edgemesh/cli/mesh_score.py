"""``edgemesh mesh-score REC...``: run the runtime over recordings with ground truth and score the meshes
it reports, per posture group (``edgemesh.runtime.mesh_score``)."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

from edgemesh.cli.triage_score import add_runtime_options, scoring_config
from edgemesh.errors import EdgemeshError
from edgemesh.modality import MODALITIES

SCORE_FILE, TABLE_FILE, SHEET_FILE = "mesh_score.json", "mesh_score.md", "mesh_score_examples.png"
SHEET_MAX = 12  # people on the contact sheet, lying ones first


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "mesh-score", help="score the runtime's meshes (MPJPE, root, lying direction) on recordings with ground truth",
        description=("Run the runtime over each recording (frame budget lifted), match each frame's people to the "
                     "ground truth's by box IoU and report, per posture group, the pelvis-centred MPJPE, the root "
                     "rotation's error and, for lying bodies, the error of their direction over the ground. "
                     "Recordings come from `edgemesh world --out DIR --people N --seed S`."))
    add_runtime_options(parser)
    parser.add_argument("--true-boxes", action="store_true",
                        help="hand the ground truth's RGB boxes in as caller boxes (detection out of the question)")
    lidar_root = parser.add_mutually_exclusive_group()
    lidar_root.add_argument("--lidar-root", action="store_true", help="turn mesh.lidar_root on")
    lidar_root.add_argument("--no-lidar-root", action="store_true", help="turn mesh.lidar_root off")
    parser.add_argument("--out", type=Path, default=None,
                        help=f"folder for {SCORE_FILE}, {TABLE_FILE} and {SHEET_FILE} (reported mesh orange, true green)")
    parser.set_defaults(func=run)
    return parser


def _config(args: argparse.Namespace):
    config = scoring_config(args)
    if args.true_boxes:
        config = dataclasses.replace(config, detector=dataclasses.replace(config.detector, kind="caller", fallbacks=()))
    if args.lidar_root or args.no_lidar_root:
        config = dataclasses.replace(config, mesh=dataclasses.replace(config.mesh, lidar_root=bool(args.lidar_root)))
    return config


def score_recording(path: Path, config, args: argparse.Namespace, sensors) -> tuple[list[dict], list]:
    """Its rows (``mesh_score.score_frames``, with the recording's name) and, with ``--out``, the examples of
    one frame for the contact sheet (the middle frame with a lying person matched, else with anyone)."""
    from edgemesh.runtime.mesh_score import score_frames
    from edgemesh.runtime.pipeline import Pipeline
    from edgemesh.runtime.sources import RecordingSource

    source = RecordingSource(path, sensors)
    truth = [source.ground_truth(i) for i in range(len(source))]
    if any(t is None for t in truth):
        raise EdgemeshError(f"{path}: expected ground truth (gt.jsonl) for every frame, got none for some")
    pipeline = Pipeline(config, source.calibration, args.models, None, sensors, return_vertices=args.out is not None)
    results = []
    for frame, t in zip(source, truth):
        boxes = [p["rgb"]["box_xyxy"] for p in t["people"] if p["rgb"]["box_xyxy"] is not None]
        results.append(pipeline.process(frame, boxes=boxes if args.true_boxes else None))
    rows = [{"recording": path.name, **row} for row in score_frames(results, truth)]
    return rows, [] if args.out is None else _examples(path, source, pipeline, results, truth, rows)


def _examples(path: Path, source, pipeline, results, truth, rows: list[dict]) -> list:
    """The contact sheet's ``Example``s of one frame of a scored recording (none without RGB)."""
    from edgemesh.runtime.mesh_figure import Example, true_vertices
    from edgemesh.runtime.mesh_score import match_people

    frames = sorted({r["frame"] for r in rows if r["group"] == "lying"}) or sorted({r["frame"] for r in rows})
    if not frames:
        return []
    k = next(i for i, t in enumerate(truth) if int(t["frame"]) == frames[len(frames) // 2])
    frame = source[k]
    view = pipeline.views(frame.T_lidar_to_cam).get(pipeline.box_space)
    if frame.rgb is None or view is None:
        return []
    error = {(r["frame"], r["gt_id"]): r["mpjpe_mm"] for r in rows}
    out = []
    for person, gt in match_people(results[k].persons, truth[k]["people"]):
        if person.vertices_cam is None:
            continue
        caption = f"{path.name} f{truth[k]['frame']} {gt['posture']} {error[(int(truth[k]['frame']), int(gt['id']))]:.0f} mm"
        out.append(Example(frame.rgb, view.K, person.vertices_cam, true_vertices(pipeline.body, gt),
                           np.asarray(gt["rgb"]["box_xyxy"], np.float64), caption, pipeline.body.faces))
    return out


def run(args: argparse.Namespace) -> int:
    from edgemesh.runtime.mesh_score import summarise, summary_table

    sensors = tuple(m for m in MODALITIES if getattr(args, m.value)) or MODALITIES
    rows, examples = [], []
    try:
        config = _config(args)
        for i, path in enumerate(args.recordings):
            found, shown = score_recording(path, config, args, sensors)
            rows += found
            examples += shown
            print(f"[{i + 1}/{len(args.recordings)}] {path}: {len(found)} people-frames scored", file=sys.stderr)
    except (EdgemeshError, OSError) as exc:
        print(f"edgemesh mesh-score: error: {exc}", file=sys.stderr)
        return 2
    summary = summarise(rows)
    text = summary_table(summary)
    print(text, end="")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        doc = {"sensors": [m.value for m in sensors], "config": str(args.config), "true_boxes": bool(args.true_boxes),
               "lidar_root": bool(config.mesh.lidar_root), "summary": summary, "rows": rows}
        (args.out / SCORE_FILE).write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
        (args.out / TABLE_FILE).write_text(text, encoding="utf-8")
        if examples:
            import cv2

            from edgemesh.runtime.mesh_figure import contact_sheet

            chosen = sorted(examples, key=lambda e: "lying" not in e.caption)[:SHEET_MAX]
            cv2.imwrite(str(args.out / SHEET_FILE), contact_sheet(chosen))
    return 0
