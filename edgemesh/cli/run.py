"""``edgemesh run``: the frame loop over a recording or a sensor folder, with outputs and a summary.

    edgemesh run --rgb --lidar --ir                      # the bundled demo recording
    edgemesh run --rgb --lidar --input REC --out runs/a --overlay --video

Writes to ``--out``: ``frames.jsonl`` (one FrameResult per line), ``triage.json`` and
``triage.csv`` (per casualty), ``alertness_timeline.png``; with ``--overlay`` PNGs in
``overlays/``, with ``--video`` ``overlay.mp4``. Ends with a summary on stdout.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from collections import deque
from pathlib import Path

import cv2
import yaml

from edgemesh.errors import EdgemeshError
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.outputs import VideoSink, overlay_image, timeline_image
from edgemesh.runtime.results import FrameResult, JsonlWriter
from edgemesh.runtime.triage import TriageReport

DEMO_DIR = Path(__file__).resolve().parents[1] / "data" / "demo"
PROGRESS_EVERY = 10  # frames between progress lines when tqdm is not installed


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "run", help="run the runtime over a recording or sensor folder (default: the bundled demo)",
        description=("Detect, reconstruct (SMPL mesh per person), track and triage (motor alertness) every "
                     "frame. --rgb/--lidar/--ir choose the sensors used (none given: all three)."))
    for m in MODALITIES:
        parser.add_argument(f"--{m.value}", action="store_true", help=f"use the {m.value} sensor")
    parser.add_argument("--input", type=Path, default=None,
                        help=f"recording folder, folder of rgb/, lidar/, ir/ files, or ROS bag (.bag, .mcap, ROS 2 "
                             f"bag folder; pip install 'edgemesh[bag]') (default: the demo, {DEMO_DIR})")
    parser.add_argument("--config", default="cpu-2core", help="runtime profile name or YAML path (default cpu-2core)")
    parser.add_argument("--models", type=Path, default=None,
                        help="export folder with manifest.yaml (default: edgemesh/models/default)")
    parser.add_argument("--body-model", type=Path, default=None, help="body model of the graphs (default: bundled)")
    parser.add_argument("--calibration", type=Path, default=None,
                        help="calibration.yaml (default: the input's; a ROS bag needs one)")
    for m in MODALITIES:
        parser.add_argument(f"--{m.value}-topic", default=None, metavar="TOPIC",
                            help=f"ROS bag input: the {m.value} topic (default: the bag's only one of its kind)")
    parser.add_argument("--sync-tolerance", type=float, default=0.05, metavar="S",
                        help="ROS bag input: a sensor's message counts for a frame within this many seconds of it")
    parser.add_argument("--out", type=Path, default=Path("edgemesh-run"), help="output folder (default ./edgemesh-run)")
    parser.add_argument("--overlay", action="store_true", help="write a PNG per frame with the meshes drawn")
    parser.add_argument("--video", action="store_true", help="write overlay.mp4 (mp4v)")
    parser.add_argument("--vertices", action="store_true", help="keep mesh vertices in frames.jsonl")
    parser.add_argument("--max-frames", type=int, default=None, metavar="N", help="stop after N frames")
    parser.add_argument("--rate-hz", type=float, default=10.0, help="frame rate of an untimed sensor folder")
    parser.set_defaults(func=run)
    return parser


def _progress(total: int):
    try:
        from tqdm import tqdm  # optional: not a runtime dependency
    except ModuleNotFoundError:
        return None
    return tqdm(total=total, desc="edgemesh run", unit="frame", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    from edgemesh.runtime.pipeline import Pipeline
    from edgemesh.runtime.sources import open_source

    sensors = tuple(m for m in MODALITIES if getattr(args, m.value)) or MODALITIES
    if args.max_frames is not None and args.max_frames < 1:
        print(f"edgemesh run: error: --max-frames: expected >= 1, got {args.max_frames}", file=sys.stderr)
        return 2
    try:
        topics = {m: getattr(args, f"{m.value}_topic") for m in MODALITIES if getattr(args, f"{m.value}_topic")}
        source = open_source(args.input or DEMO_DIR, sensors, args.rate_hz, args.calibration, topics,
                             args.sync_tolerance)
        calib = source.calibration if args.calibration is None else args.calibration
        pipeline = Pipeline(args.config, calib, args.models, args.body_model, sensors,
                            return_vertices=args.vertices or args.overlay or args.video)
    except (EdgemeshError, OSError) as exc:
        print(f"edgemesh run: error: {exc}", file=sys.stderr)
        return 2
    for note in getattr(source, "notes", ()):
        print(f"edgemesh run: input: {note}", file=sys.stderr)
    if getattr(source, "calibration_from_bag", False):  # keep what was used, to check or to edit and pass back
        _mkdir(args.out)
        (args.out / "calibration.yaml").write_text(yaml.safe_dump(source.calibration.to_dict(), sort_keys=False))
    if not pipeline.mesh.precision_warning:  # a warning is among the notes
        print(f"edgemesh run: mesh graphs: {pipeline.mesh.precision_note}", file=sys.stderr)
    for note in pipeline.notes:
        print(f"edgemesh run: note: {note}", file=sys.stderr)
    total = len(source) if args.max_frames is None else min(len(source), args.max_frames)
    faces = pipeline.body.faces
    video = VideoSink(args.out / "overlay.mp4", getattr(source, "rate_hz", args.rate_hz)) if args.video else None
    bar, start = _progress(total), time.perf_counter()
    taken: deque = deque()  # the frames whose results are still to come (stream() runs one frame behind)

    def frames():
        for k, frame in enumerate(source):
            if k >= total:
                return
            taken.append(frame)
            yield frame

    loop = pipeline.stream(frames()) if pipeline.config.inference.overlap_frames else map(pipeline.process, frames())
    with JsonlWriter(args.out / "frames.jsonl") as writer:
        for k, result in enumerate(loop):
            frame = taken.popleft()
            writer.write(result if args.vertices else _without_vertices(result))
            if args.overlay or video is not None:
                image = overlay_image(frame, result, pipeline.calib, faces, pipeline.box_space)
                if image is not None and args.overlay:
                    cv2.imwrite(str(_mkdir(args.out / "overlays") / f"{frame.frame_index:06d}.png"), image)
                if image is not None and video is not None:
                    video.write(image)
            _tick(bar, k, total, result)
    wall_s = time.perf_counter() - start
    if bar is not None:
        bar.close()
    if video is not None:
        video.close()
    report = pipeline.finish()
    report.write(args.out)
    cv2.imwrite(str(args.out / "alertness_timeline.png"), timeline_image(report.casualties))
    print(summary(report, wall_s, sensors, args))
    return 0


def _mkdir(path: Path) -> Path:
    path.mkdir(parents=True, exist_ok=True)
    return path


def _without_vertices(result: FrameResult) -> FrameResult:
    persons = tuple(dataclasses.replace(p, vertices_cam=None) for p in result.persons)
    return dataclasses.replace(result, persons=persons)


def _tick(bar, k: int, total: int, result: FrameResult) -> None:
    if bar is not None:
        bar.update(1)
        bar.set_postfix(people=len(result.persons), ms=f"{result.stage_times_ms.get('total', 0):.0f}")
    elif (k + 1) % PROGRESS_EVERY == 0 or k + 1 == total:
        print(f"\redgemesh run: frame {k + 1}/{total}, {len(result.persons)} people", end="", file=sys.stderr)
        if k + 1 == total:
            print(file=sys.stderr)


def summary(report: TriageReport, wall_s: float, sensors: tuple[Modality, ...], args: argparse.Namespace) -> str:
    """The end-of-run text: frames, skips with reasons, FPS, time per stage, casualties and alertness."""
    run = report.run
    fps = run["frames"] / wall_s if wall_s > 0 else float("nan")
    lines = [f"edgemesh run: {run['frames']} frames, {run['skipped_frames']} skipped, {fps:.1f} FPS with I/O "
             f"({run['fps']} FPS in the pipeline); sensors {', '.join(m.value for m in sensors)}; config {args.config}"]
    if run["skip_reasons"]:
        lines.append("skip records (count  stage/sensor: reason):")
        lines += [f"  {n:5d}  {reason}" for reason, n in run["skip_reasons"].items()]
    stages = "  ".join(f"{k} {v:.1f}" for k, v in run["mean_stage_ms"].items())
    lines.append(f"mean time per stage (ms, frames where it ran): {stages}")
    if run["graph_subsets"]:
        lines.append("graphs used (person-frames): " + ", ".join(f"{k} {v}" for k, v in run["graph_subsets"].items()))
    if run["detector_runs"]:
        lines.append("detector runs (frames): " + ", ".join(f"{k} {v}" for k, v in run["detector_runs"].items()))
    if run["budget_actions"]:
        lines.append("budget actions: " + ", ".join(f"{k} x{v}" for k, v in run["budget_actions"].items()))
    lines.append(f"casualties: {len(report.casualties)}")
    for c in report.casualties:
        pos = c["mean_position_cam_m"]
        where = "no mesh" if pos is None else "at ({:.1f}, {:.1f}, {:.1f}) m".format(*pos)
        lines.append(f"  #{c['track_id']:<3d} {c['label']:<12s} {c['frames']:4d} frames, "
                     f"{c['first_seen_s']:.1f}-{c['last_seen_s']:.1f} s, {where}: {c['reason']}")
    lines += [f"note: {n}" for n in report.notes]
    lines.append(f"outputs in {args.out}: frames.jsonl, triage.json, triage.csv, alertness_timeline.png"
                 + (", overlays/" if args.overlay else "") + (", overlay.mp4" if args.video else ""))
    return "\n".join(lines)
