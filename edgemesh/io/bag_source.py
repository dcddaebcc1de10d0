"""A frame source over a ROS bag: ROS 1 ``.bag`` files and ROS 2 bags (``metadata.yaml`` folders, sqlite3 or MCAP).

Read with ``rosbags`` (pure Python, Apache-2.0; the optional extra ``edgemesh[bag]``), imported only here.
Each sensor is one topic (``sensor_msgs`` Image or CompressedImage for RGB and IR, PointCloud2 for the
LiDAR, decoded by ``edgemesh.io.ros_messages``). Without topics given, each sensor takes the bag's only
topic of its kind; image topics whose name has a thermal token (``thermal``, ``ir``, ``lwir``, ...) are IR
candidates, the others RGB; more than one candidate is an error that lists them.

Frames follow the first sensor in use of RGB, LiDAR, IR (the reference): one frame per reference message,
at its header stamp. Every other sensor gives the message nearest that stamp within ``sync_tolerance_s``
(a message may serve several frames, e.g. a 10 Hz LiDAR beside a 30 Hz camera); none within it is a skip
record on the frame, as is a message that does not decode. The bag is read once, in order, holding only
the messages a pending frame may still need; a frame waits for a late sensor at most ``max_wait_s`` of bag
time. The rig's calibration comes from an edgemesh ``calibration.yaml`` (docs/recording_format.md) when one
is given, else from the bag's CameraInfo and tf messages (``edgemesh.io.bag_calibration``; ``notes`` says
what it could not find).
"""

from __future__ import annotations

import itertools
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Sequence

import numpy as np

from edgemesh.errors import InputError
from edgemesh.io.bag_calibration import DYNAMIC_TOPIC, bag_calibration, transform_matrix
from edgemesh.io.ros_messages import IMAGE_TYPES, POINT_CLOUD2, image_array, point_cloud_array, ros_type, stamp_s
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.inputs import SensorFrame, SkipRecord

BAG_SUFFIXES = (".bag", ".mcap", ".db3")
TF_HISTORY = 200  # /tf transforms kept per moving frame, to pick each frame's by stamp
THERMAL_TOKENS = ("thermal", "ir", "infrared", "lwir", "flir", "boson", "lepton")


def is_bag(path: Path) -> bool:
    """A ROS 1 bag file, a ROS 2 bag folder (``metadata.yaml``) or a ROS 2 storage file."""
    return (path.is_file() and path.suffix.lower() in BAG_SUFFIXES) or (path / "metadata.yaml").is_file()


def _reader_paths(path: Path) -> list[Path]:
    if path.is_file() and path.suffix.lower() in (".mcap", ".db3") and (path.parent / "metadata.yaml").is_file():
        return [path.parent]  # a storage file inside its bag folder: the folder is the bag
    return [path]


def _thermal(topic: str) -> bool:
    words = [w for part in topic.lower().split("/") for w in part.replace("-", "_").split("_")]
    return any(w in THERMAL_TOKENS for w in words)


def pick_topics(types: dict[str, str], sensors: Sequence[Modality], given: dict[Modality, str]
                ) -> dict[Modality, str | None]:
    """Each sensor's topic from ``types`` (topic -> message type): ``given`` where named (checked), else the
    only topic of its kind, else None (the sensor is absent). Several candidates raise InputError."""
    kinds = {Modality.LIDAR: (POINT_CLOUD2,), Modality.RGB: IMAGE_TYPES, Modality.IR: IMAGE_TYPES}
    out: dict[Modality, str | None] = {}
    for m in sensors:
        if m in given:
            topic = given[m]
            if topic not in types:
                raise InputError(f"{m.value} topic {topic!r}: not in the bag, whose topics are "
                                 f"{', '.join(f'{t} ({v})' for t, v in sorted(types.items()))}")
            if ros_type(types[topic]) not in kinds[m]:
                raise InputError(f"{m.value} topic {topic}: expected {' or '.join(kinds[m])}, got {types[topic]}")
            out[m] = topic
            continue
        found = [t for t, v in sorted(types.items()) if ros_type(v) in kinds[m] and t not in given.values()
                 and (m == Modality.LIDAR or _thermal(t) == (m == Modality.IR))]
        if len(found) > 1:
            raise InputError(f"{m.value}: the bag has several candidate topics ({', '.join(found)}); name one with "
                             f"--{m.value}-topic")
        out[m] = found[0] if found else None
    return out


@dataclass
class _Pending:
    """A message of one sensor: its stamp, the message until a frame asks for its array (decoded once, as a
    message may serve several frames and most of a faster sensor's serve none), then the array or a skip."""

    stamp: float
    msg: object | None
    skip: SkipRecord | None
    received_s: float = 0.0  # the bag's receive time: how long a frame has waited is measured on this clock
    data: object | None = None


class BagSource:
    """SensorFrames of a ROS bag (module docstring); ``topics`` maps each sensor in use to its topic or None."""

    def __init__(self, path: str | Path, sensors: Sequence[Modality] = MODALITIES,
                 calibration: Calibration | str | Path | None = None, topics: dict[Modality, str] | None = None,
                 sync_tolerance_s: float = 0.05, max_wait_s: float = 1.0) -> None:
        try:
            from rosbags.highlevel import AnyReader
        except ImportError:
            raise InputError("reading ROS bags needs the rosbags package: pip install 'edgemesh[bag]'") from None
        self._reader_cls = AnyReader
        self.path = Path(path)
        if not sync_tolerance_s > 0 or not max_wait_s > 0:
            raise InputError(f"sync_tolerance_s and max_wait_s: expected > 0, got {sync_tolerance_s}, {max_wait_s}")
        self.sync_tolerance_s, self.max_wait_s = float(sync_tolerance_s), float(max_wait_s)
        self.notes: list[str] = []
        used = tuple(m for m in MODALITIES if m in set(sensors))
        try:
            reader = AnyReader(_reader_paths(self.path))
            reader.open()
        except Exception as exc:  # rosbags' own errors: not a bag, unknown storage, corrupt index
            raise InputError(f"{self.path}: not a readable ROS bag ({type(exc).__name__}: {exc})") from None
        try:
            types = {c.topic: c.msgtype for c in reader.connections}
            counts = {t: sum(c.msgcount for c in reader.connections if c.topic == t) for t in types}
            duration_s = reader.duration * 1e-9
            self.all_topics = {t: (types[t], counts[t]) for t in types}  # every topic: (type, messages)
            self.topics = pick_topics(types, used, dict(topics or {}))
            self.calibration_from_bag = calibration is None
            self._rig = None  # set where /tf moves the LiDAR against the RGB camera: followed frame by frame
            if calibration is None:  # every camera the bag has: a LiDAR-only run still needs the RGB camera's K
                rig = bag_calibration(reader, {**self._unused_topics(types, used, topics or {}), **self.topics})
                calibration, self.notes = rig.calibration, rig.notes
                self._rig = rig if rig.path_moves() else None
                self._rig_start = dict(rig.tree.parent)  # each pass over the bag starts from the first transforms
                if calibration.K_rgb is None and calibration.K_ir is None:
                    raise InputError(f"{self.path}: no CameraInfo for the cameras in the bag ({'; '.join(self.notes)}); "
                                     "give the rig's calibration.yaml (--calibration)")
        finally:
            reader.close()
        self.calibration = calibration if isinstance(calibration, Calibration) else Calibration.load(Path(calibration))
        self.types = {m: types[t] for m, t in self.topics.items() if t is not None}
        live = [m for m in used if self.topics[m] is not None]
        if not live:
            raise InputError(f"{self.path}: no topic for {', '.join(m.value for m in used)} "
                             f"(topics: {', '.join(f'{t} ({v})' for t, v in sorted(types.items())) or 'none'})")
        self.reference = live[0]
        self.counts = {m: counts[self.topics[m]] for m in live}
        n = self.counts[self.reference]
        self.rate_hz = (n - 1) / duration_s if n > 1 and duration_s > 0 else 10.0

    @staticmethod
    def _unused_topics(types: dict[str, str], used: tuple[Modality, ...], given: dict) -> dict[Modality, str | None]:
        """The topics the sensors not in use would take, where that is unambiguous (for the calibration only)."""
        out = {}
        for m in MODALITIES:
            if m not in used:
                try:
                    out.update(pick_topics(types, (m,), given))
                except InputError:
                    out[m] = None
        return out

    def __len__(self) -> int:
        return self.counts[self.reference]

    def _decode(self, m: Modality, msg) -> object:
        if m == Modality.LIDAR:
            return point_cloud_array(msg)
        return image_array(msg, self.types[m], colour=m == Modality.RGB)

    def _array(self, m: Modality, p: _Pending, topic: str) -> None:
        if p.msg is not None:
            try:
                p.data = self._decode(m, p.msg)
            except InputError as exc:
                p.skip = SkipRecord(m, f"{topic}: {exc}", stage="source")
            p.msg = None

    def _frame(self, k: int, ref: _Pending, near: dict[Modality, _Pending | None],
               T_lidar_to_cam: np.ndarray | None = None) -> SensorFrame:
        data = {m: None for m in MODALITIES}
        stamps: dict[Modality, float] = {}
        for m, p in ((self.reference, ref), *near.items()):
            if p is not None:
                self._array(m, p, self.topics[m])
        skips = [ref.skip] if ref.skip else []
        data[self.reference], stamps[self.reference] = ref.data, ref.stamp
        for m, p in near.items():
            if p is None:
                skips.append(SkipRecord(m, f"no {self.topics[m]} message within {self.sync_tolerance_s:g} s of "
                                           f"the frame's {self.topics[self.reference]} stamp {ref.stamp:.3f} s",
                                        stage="source"))
            elif p.skip:
                skips.append(p.skip)
            else:
                data[m], stamps[m] = p.data, p.stamp
        return SensorFrame(frame_index=k, timestamp_s=ref.stamp, rgb=data[Modality.RGB],
                           lidar_points=data[Modality.LIDAR], ir=data[Modality.IR], sensor_timestamps_s=stamps,
                           source_skips=tuple(skips), T_lidar_to_cam=T_lidar_to_cam)

    def _nearest(self, buf: deque, t: float) -> _Pending | None:
        best = min(buf, key=lambda p: abs(p.stamp - t), default=None)
        return best if best is not None and abs(best.stamp - t) <= self.sync_tolerance_s else None

    def __iter__(self) -> Iterator[SensorFrame]:
        others = [m for m in self.counts if m != self.reference]
        by_topic = {self.topics[m]: m for m in self.counts}
        buffers: dict[Modality, deque] = {m: deque() for m in others}
        last_stamp = {m: float("-inf") for m in others}
        seen = {m: 0 for m in others}
        pending: deque[_Pending] = deque()
        last_ref: float | None = None
        history: dict[str, deque] = {}  # moving child frame -> its /tf transforms (stamp, parent, T)
        count = itertools.count()

        def emit(p: _Pending) -> SensorFrame:
            T = self._lidar_to_cam_at(p.stamp, history) if self._rig is not None else None
            return self._frame(next(count), p, {o: self._nearest(buffers[o], p.stamp) for o in others}, T)

        def ready(p: _Pending, now_s: float) -> bool:  # header stamps and receive times may run on other clocks
            return all(seen[m] >= self.counts[m] or last_stamp[m] > p.stamp + self.sync_tolerance_s
                       or now_s > p.received_s + self.sync_tolerance_s + self.max_wait_s for m in others)

        with self._reader_cls(_reader_paths(self.path)) as reader:
            follow_tf = self._rig is not None
            if follow_tf:
                self._rig.tree.parent = dict(self._rig_start)
            conns = [c for c in reader.connections if c.topic in by_topic or (follow_tf and c.topic == DYNAMIC_TOPIC)]
            for conn, t_ns, raw in reader.messages(connections=conns):
                if conn.topic not in by_topic:  # /tf: the moving transforms, kept by stamp
                    self._follow(reader.deserialize(raw, conn.msgtype), history, t_ns * 1e-9)
                    continue
                m = by_topic[conn.topic]
                item = self._read(reader, conn, raw, m, t_ns * 1e-9)
                if m == self.reference:
                    pending.append(item)
                    last_ref = item.stamp
                else:
                    buffers[m].append(item)
                    seen[m] += 1
                    last_stamp[m] = max(last_stamp[m], item.stamp)
                while pending and ready(pending[0], t_ns * 1e-9):
                    yield emit(pending.popleft())
                oldest = pending[0].stamp if pending else last_ref
                for o in others:  # only what a pending or later frame can still match
                    while oldest is not None and buffers[o] and buffers[o][0].stamp < oldest - self.sync_tolerance_s:
                        buffers[o].popleft()
            while pending:
                yield emit(pending.popleft())

    def _follow(self, msg, history: dict[str, deque], receive_s: float) -> None:
        for tf in msg.transforms:
            child = tf.child_frame_id.lstrip("/")
            if child in self._rig.moving:
                history.setdefault(child, deque(maxlen=TF_HISTORY)).append(
                    (stamp_s(tf) or receive_s, tf.header.frame_id, transform_matrix(tf.transform)))

    def _lidar_to_cam_at(self, t: float, history: dict[str, deque]) -> np.ndarray | None:
        """The tree at ``t``: each moving frame's latest transform stamped at or before it (else its first)."""
        for child, h in history.items():
            _, parent, T = next((e for e in reversed(h) if e[0] <= t), h[0])
            self._rig.tree.add(parent, child, T)
        return self._rig.lidar_to_cam()

    def _read(self, reader, conn, raw: bytes, m: Modality, receive_s: float) -> _Pending:
        """One message with its stamp (the header's, else the bag's receive time), or a skip record."""
        try:
            msg = reader.deserialize(raw, conn.msgtype)
        except Exception as exc:  # a message the bag's own type definition cannot read
            why = f"{conn.topic}: message does not deserialise ({type(exc).__name__}: {exc})"
            return _Pending(receive_s, None, SkipRecord(m, why, stage="source"), receive_s)
        return _Pending(stamp_s(msg) or receive_s, msg, None, receive_s)
