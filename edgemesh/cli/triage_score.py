"""``edgemesh triage-score REC...``: run the runtime over recordings with ground truth and score its
triage reports as the DARPA Triage Challenge scores motor alertness (``edgemesh.runtime.triage_score``)."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

from edgemesh.errors import EdgemeshError
from edgemesh.modality import MODALITIES

SCORE_FILE, TABLE_FILE = "triage_score.json", "triage_score.md"


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "triage-score", help="score the runtime's motor-alertness triage on recordings with ground truth",
        description=("Run the runtime over each recording (as `edgemesh run`, frame budget lifted so the result "
                     "does not depend on the machine's speed), match its casualties to the ground truth's within "
                     "2 m and score +1 right, -1 wrong, 0 not_testable or missed (DARPA Triage Challenge); casualties never "
                     "25 % visible and not found are counted as hidden. "
                     "Recordings come from `edgemesh world --out DIR --people N --seed S`."))
    add_runtime_options(parser)
    parser.add_argument("--tolerance-m", type=float, default=2.0, help="largest report-to-casualty distance matched")
    parser.add_argument("--out", type=Path, default=None, help=f"folder for {SCORE_FILE} and {TABLE_FILE}")
    parser.add_argument("--calibrate", action="store_true",
                        help="also score Algorithm 2's strong/mild thresholds over a grid (the tracks' logged rotations "
                             "replayed) and write the best as an alertness section for a runtime config "
                             "(edgemesh/alertness/calibrate.py); calibrate on recordings other than those you judge on")
    parser.add_argument("--box-jitter-px", type=float, default=0.0, metavar="SIGMA",
                        help="move every box of the primary detector by N(0, SIGMA) px per coordinate (seeded by "
                             "--jitter-seed and the recording's place in the list): a change no detector metric sees, "
                             "to measure how far the score moves by itself (edgemesh/runtime/box_jitter.py)")
    parser.add_argument("--jitter-seed", type=int, default=0, help="seed of --box-jitter-px")
    parser.add_argument("--compare", type=Path, default=None, metavar="JSON",
                        help=f"a {SCORE_FILE} from an earlier run on the same recordings: report the paired "
                             "difference per recording and whether it is beyond the score's noise "
                             "(edgemesh/runtime/triage_compare.py)")
    parser.set_defaults(func=run)
    return parser


def add_runtime_options(parser: argparse.ArgumentParser) -> None:
    """The scoring commands' recordings, sensors and runtime: profile, exports, detector settings."""
    parser.add_argument("recordings", type=Path, nargs="+", help="recording folders (with gt.jsonl)")
    for m in MODALITIES:
        parser.add_argument(f"--{m.value}", action="store_true", help=f"use the {m.value} sensor")
    parser.add_argument("--config", default="cpu-2core", help="runtime profile name or YAML path (default cpu-2core)")
    parser.add_argument("--models", type=Path, default=None, help="mesh export folder (default: edgemesh/models/default)")
    parser.add_argument("--detector-models", type=Path, default=None,
                        help="learned detector export folder (detector.learned_models_dir; default: the config's)")
    parser.add_argument("--box-vote-radius", type=int, default=None, help="detector.learned.box_vote_radius")
    refiner = parser.add_mutually_exclusive_group()
    refiner.add_argument("--box-refiner", nargs="?", const="default", default=None, metavar="DIR",
                         help="turn the box refiner on (detector.box_refiner), from DIR or the bundled "
                              "edgemesh/models/box_refiner")
    refiner.add_argument("--no-box-refiner", action="store_true",
                         help="turn the box refiner off (the shipped profiles run it), and the box rescorer with it")
    parser.add_argument("--no-box-rescorer", action="store_true",
                        help="turn the box rescorer off (detector.box_rescorer; cpu-2core runs it on RGB+LiDAR)")


def scoring_config(args: argparse.Namespace):
    """The runtime config the options name, frame budget lifted (results must not depend on the machine's speed)."""
    from edgemesh.runtime.config import load_runtime_config

    config = load_runtime_config(args.config)
    detector = config.detector
    if args.detector_models is not None:
        detector = dataclasses.replace(detector, learned_models_dir=str(args.detector_models))
    if args.box_vote_radius is not None:
        detector = dataclasses.replace(detector, learned=dataclasses.replace(detector.learned,
                                                                               box_vote_radius=args.box_vote_radius))
    if args.box_refiner is not None:
        detector = dataclasses.replace(detector, box_refiner=True,
                                       box_refiner_dir=None if args.box_refiner == "default" else args.box_refiner)
    if args.no_box_refiner:
        detector = dataclasses.replace(detector, box_refiner=False, box_rescorer=False)  # it reads the refiner
    if args.no_box_rescorer:
        detector = dataclasses.replace(detector, box_rescorer=False)
    return dataclasses.replace(config, detector=detector,
                               budget=dataclasses.replace(config.budget, frame_budget_ms=1e9))


def score_recording(path: Path, config, args: argparse.Namespace, sensors, index: int = 0) -> tuple[dict, tuple]:
    from edgemesh.runtime.box_jitter import jitter_primary
    from edgemesh.runtime.pipeline import Pipeline
    from edgemesh.runtime.sources import RecordingSource
    from edgemesh.runtime.triage_score import score_report, truth_casualties

    source = RecordingSource(path, sensors)
    truth_frames = [source.ground_truth(i) for i in range(len(source))]
    if any(t is None for t in truth_frames):
        raise EdgemeshError(f"{path}: expected ground truth (gt.jsonl) for every frame, got none for some")
    pipeline = Pipeline(config, source.calibration, args.models, None, sensors)
    if args.box_jitter_px > 0 and not jitter_primary(pipeline.detection, args.box_jitter_px,
                                                     args.jitter_seed * 100_003 + index):
        raise EdgemeshError(f"--box-jitter-px: expected a primary detector to jitter, got none "
                            f"(detector.kind {config.detector.kind!r}: {'; '.join(pipeline.detection.notes) or 'no boxes'})")
    pipeline.alertness.log = updates = {}  # every track's mesh rotations as alertness took them (--calibrate)
    for frame in source:
        pipeline.process(frame)
    report = pipeline.finish().to_dict()
    truth = truth_casualties(truth_frames)
    scored = score_report(report["casualties"], truth, args.tolerance_m)
    return {"recording": str(path), **scored}, (updates, report["casualties"], truth)  # (row, what --calibrate replays)


def table(rows: list[dict], totals: dict) -> str:
    from edgemesh.runtime.triage_score import confusion

    lines = ["| recording | casualties | right | wrong | not testable | missed | hidden | phantoms | points | oracle points |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows + [totals]:
        lines.append(f"| {Path(r['recording']).name} | {r['casualties_n']} | {r['right']} | {r['wrong']} | {r['abstained']} "
                     f"| {r['missed']} | {r['hidden']} | {len(r['phantom_tracks']) if isinstance(r['phantom_tracks'], list) else r['phantom_tracks']} "
                     f"| {r['points']:+d} | {r['oracle_points']:+d} |")
    conf = confusion([c for r in rows for c in r["casualties"]])
    reported = ["normal", "abnormal", "absent", "not_testable", "missed", "hidden"]
    lines += ["", "Truth (rows) against the runtime's label (columns):", "",
              "| truth | " + " | ".join(reported) + " |", "|---" * (len(reported) + 1) + "|"]
    for truth, counts in conf.items():
        lines.append(f"| {truth} | " + " | ".join(str(counts.get(k, 0)) for k in reported) + " |")
    return "\n".join(lines) + "\n"


def load_baseline(path: Path | None, recordings: list[Path]) -> dict | None:
    """The ``--compare`` document, read and checked against the recordings before they run, so a bad
    baseline fails at once rather than after the run."""
    from edgemesh.runtime.triage_compare import check_same_recordings

    if path is None:
        return None
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise EdgemeshError(f"{path}: expected a {SCORE_FILE} (JSON), got text that does not parse: {exc}") from exc
    check_same_recordings([str(r) for r in recordings], doc, str(path))
    return doc


def run(args: argparse.Namespace) -> int:
    from edgemesh.runtime.triage_compare import compare_scores, comparison_line

    sensors = tuple(m for m in MODALITIES if getattr(args, m.value)) or MODALITIES
    try:
        if args.box_jitter_px < 0:
            raise EdgemeshError(f"--box-jitter-px: expected a sigma of 0 px (off) or more, got {args.box_jitter_px:g}")
        baseline = load_baseline(args.compare, args.recordings)
        config = scoring_config(args)
        rows, replays = [], []
        for i, path in enumerate(args.recordings):
            r, replay = score_recording(path, config, args, sensors, i)
            rows.append(r)
            replays.append(replay)
            print(f"[{i + 1}/{len(args.recordings)}] {path}: {r['points']:+d} points ({r['right']} right, {r['wrong']} wrong, "
                  f"{r['abstained']} not testable, {r['missed']} missed, {r['hidden']} hidden, {len(r['phantom_tracks'])} phantoms)",
                  file=sys.stderr)
    except (EdgemeshError, OSError) as exc:
        print(f"edgemesh triage-score: error: {exc}", file=sys.stderr)
        return 2
    keys = ("casualties_n", "right", "wrong", "abstained", "missed", "hidden", "points", "oracle_points")
    totals = {"recording": "all", **{k: sum(r[k] for r in rows) for k in keys},
              "phantom_tracks": sum(len(r["phantom_tracks"]) for r in rows)}
    text = table(rows, totals)
    print(text, end="")
    doc = {"sensors": [m.value for m in sensors], "config": str(args.config),
           "detector_models": None if args.detector_models is None else str(args.detector_models),
           "tolerance_m": args.tolerance_m, "totals": totals, "recordings": rows}
    if args.box_jitter_px > 0:
        doc["box_jitter"] = {"sigma_px": args.box_jitter_px, "seed": args.jitter_seed}
    if baseline is not None:  # checked against these recordings before the run
        doc["compared"] = compare_scores(doc, baseline, str(args.compare))
        text += "\n" + comparison_line(doc["compared"]) + "\n"
        print("\n" + comparison_line(doc["compared"]))
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / SCORE_FILE).write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
        (args.out / TABLE_FILE).write_text(text, encoding="utf-8")
    if args.calibrate:
        from edgemesh.cli.triage_calibration import calibrate

        return calibrate(replays, config.alertness, args)
    return 0
