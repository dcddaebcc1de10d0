"""``edgemesh bag``: look into a ROS bag as ``edgemesh run`` will read it, or write a recording as a bag.

    edgemesh bag info BAG [--rgb-topic T] [--lidar-topic T] [--ir-topic T] [--calibration FILE]
    edgemesh bag from-recording REC OUT [--frames N] [--ros1] [--sqlite]

``info`` lists the bag's topics (type, messages, rate), the topic each sensor takes, the frames that make and
the calibration found (CameraInfo, tf) with what is missing. ``from-recording`` writes an edgemesh recording
(e.g. one from ``edgemesh world``) as a ROS 2 bag (MCAP, or sqlite3) with its rig in CameraInfo and
``/tf_static``, or as a ROS 1 bag without them, for ROS tools to replay (``edgemesh.io.bag_writer``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from edgemesh.errors import EdgemeshError
from edgemesh.modality import MODALITIES


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("bag", help="inspect a ROS bag as `edgemesh run` reads it, or write a recording as one",
                                   description=__doc__.split("\n\n")[2])
    modes = parser.add_subparsers(dest="mode", metavar="MODE")
    modes.required = True
    info = modes.add_parser("info", help="topics, the sensors' topics, frames and calibration edgemesh finds")
    info.add_argument("bag", type=Path, help=".bag, .mcap or ROS 2 bag folder")
    for m in MODALITIES:
        info.add_argument(f"--{m.value}-topic", default=None, metavar="TOPIC", help=f"the {m.value} topic to use")
    info.add_argument("--calibration", type=Path, default=None, help="calibration.yaml instead of the bag's own")
    info.set_defaults(func=run_info)
    rec = modes.add_parser("from-recording", help="write an edgemesh recording as a ROS bag")
    rec.add_argument("recording", type=Path, help="edgemesh recording folder (docs/recording_format.md)")
    rec.add_argument("out", type=Path, help="the bag to write: a ROS 2 bag folder, or a .bag file with --ros1")
    rec.add_argument("--frames", type=int, default=None, metavar="N", help="the first N frames (default: all)")
    rec.add_argument("--ros1", action="store_true", help="a ROS 1 .bag (without CameraInfo and tf)")
    rec.add_argument("--sqlite", action="store_true", help="ROS 2 sqlite3 storage instead of MCAP")
    rec.set_defaults(func=run_from_recording)
    return parser


def _fail(exc: Exception) -> int:
    print(f"edgemesh bag: error: {exc}", file=sys.stderr)
    return 2


def run_info(args: argparse.Namespace) -> int:
    from edgemesh.io.bag_source import BagSource

    topics = {m: getattr(args, f"{m.value}_topic") for m in MODALITIES if getattr(args, f"{m.value}_topic")}
    try:
        source = BagSource(args.bag, MODALITIES, args.calibration, topics)
    except EdgemeshError as exc:
        return _fail(exc)
    print(f"{args.bag}: {len(source.all_topics)} topics")
    for topic, (msgtype, count) in sorted(source.all_topics.items()):
        print(f"  {topic}  {msgtype}  {count} messages")
    for m in MODALITIES:
        topic = source.topics.get(m)
        print(f"{m.value}: {topic or '(none)'}" + (f", {source.counts[m]} messages" if topic else ""))
    print(f"frames: {len(source)}, one per {source.reference.value} message, about {source.rate_hz:.1f} Hz")
    calib = source.calibration
    origin = "the bag's CameraInfo and tf" if source.calibration_from_bag else str(args.calibration)
    print(f"calibration from {origin}: rgb K {'yes' if calib.K_rgb is not None else 'no'}, ir K "
          f"{'yes' if calib.K_ir is not None else 'no'}, T_lidar_to_cam {'yes' if calib.T_lidar_to_cam is not None else 'no'}, "
          f"T_rgb_to_ir {'yes' if calib.T_rgb_to_ir is not None else 'no'}")
    for note in source.notes:
        print(f"note: {note}")
    return 0


def run_from_recording(args: argparse.Namespace) -> int:
    try:
        from edgemesh.io.bag_writer import recording_bag
    except ModuleNotFoundError:
        return _fail(EdgemeshError("writing ROS bags needs the rosbags package: pip install 'edgemesh[bag]'"))
    from rosbags.rosbag2 import StoragePlugin

    from edgemesh.runtime.sources import RecordingSource

    if args.frames is not None and args.frames < 1:
        return _fail(EdgemeshError(f"--frames: expected >= 1, got {args.frames}"))
    if args.out.exists():
        return _fail(EdgemeshError(f"{args.out}: exists; expected a new path for the bag"))
    try:
        source = RecordingSource(args.recording)
    except EdgemeshError as exc:
        return _fail(exc)
    total = len(source) if args.frames is None else min(args.frames, len(source))
    try:
        from tqdm import tqdm
        bar = tqdm(total=total, desc="edgemesh bag", unit="frame", file=sys.stderr)
    except ImportError:
        bar = None
    recording_bag(source, args.out, total, ros1=args.ros1, rig=None if args.ros1 else source.calibration,
                  storage=StoragePlugin.SQLITE3 if args.sqlite else StoragePlugin.MCAP,
                  progress=(lambda k: bar.update(1)) if bar is not None else None)
    if bar is not None:
        bar.close()
    print(f"wrote {args.out}: {total} frames of {args.recording}"
          + ("" if args.ros1 else " with its rig in CameraInfo and /tf_static"))
    return 0
