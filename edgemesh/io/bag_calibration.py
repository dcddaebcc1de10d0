"""The rig's calibration from a ROS bag's own messages: ``CameraInfo`` for the cameras, ``tf`` for the extrinsics.

- Intrinsics: per camera topic, the ``sensor_msgs/CameraInfo`` topic whose messages carry the image's frame
  id (else the one in the image topic's namespace, ``/cam/image_raw`` -> ``/cam/camera_info``): its K and
  size. The runtime's cameras are pinhole: a non-zero distortion is reported in ``notes`` (use the
  rectified image topic, or a calibration file, for a strongly distorted lens).
- Extrinsics: the ``tf2_msgs/TFMessage`` transforms on ``/tf_static`` and ``/tf``, composed along the tree
  from the LiDAR's frame id (its PointCloud2 header) to the cameras'. The Calibration holds the first of each
  ``/tf`` transform; where one lies between the LiDAR and the RGB camera (an arm camera) the bag source
  follows it frame by frame (``BagRig.path_moves``; each frame's ``T_lidar_to_cam``). Image frame ids are taken as optical frames (REP 103: z forward,
  x right, y down), as the runtime's cameras are.

A camera without CameraInfo, or a frame the tree does not join, is left out of the Calibration: the
pipeline then drops that sensor with the reason, and ``notes`` says which and why.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.body.rotations import quaternion_to_matrix
from edgemesh.io.ros_messages import ros_type
from edgemesh.modality import Modality
from edgemesh.runtime.calibration import Calibration

CAMERA_INFO = "sensor_msgs/msg/CameraInfo"
TF_MESSAGE = "tf2_msgs/msg/TFMessage"
STATIC_TOPIC, DYNAMIC_TOPIC = "/tf_static", "/tf"
TF_SCAN = 200  # /tf messages read for each moving frame's first transform


def _field(msg, *names):
    for n in names:  # ROS 2 lowercase, ROS 1 uppercase
        if hasattr(msg, n):
            return getattr(msg, n)
    raise AttributeError(f"{type(msg).__name__}: none of {names}")


def transform_matrix(t) -> np.ndarray:
    """A geometry_msgs Transform as 4x4 (maps the child frame's points into the parent's)."""
    q = np.array([t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z], np.float64)
    T = np.eye(4)
    T[:3, :3] = quaternion_to_matrix(q)
    T[:3, 3] = [t.translation.x, t.translation.y, t.translation.z]
    return T


class TransformTree:
    """parent <- child transforms by frame id; ``between(a, b)`` maps frame b's points into frame a."""

    def __init__(self) -> None:
        self.parent: dict[str, tuple[str, np.ndarray]] = {}

    def add(self, parent: str, child: str, T_parent_child: np.ndarray) -> None:
        self.parent[child.lstrip("/")] = (parent.lstrip("/"), T_parent_child)

    def _to_root(self, frame: str) -> tuple[str, np.ndarray]:
        frame, T, seen = frame.lstrip("/"), np.eye(4), set()
        while frame in self.parent:
            if frame in seen:
                raise ValueError(f"tf: a loop through {frame}")
            seen.add(frame)
            frame, T_parent = self.parent[frame][0], self.parent[frame][1]
            T = T_parent @ T
        return frame, T

    def path(self, a: str, b: str) -> set[str]:
        """The child frames whose transforms join ``a`` and ``b`` (their chains up to the first common frame)."""
        chains = []
        for frame in (a.lstrip("/"), b.lstrip("/")):
            chain = [frame]
            while chain[-1] in self.parent and len(chain) <= len(self.parent):
                chain.append(self.parent[chain[-1]][0])
            chains.append(chain)
        common = next((f for f in chains[0] if f in chains[1]), None)
        return {f for chain in chains for f in chain[:chain.index(common) if common in chain else len(chain)]}

    def between(self, a: str, b: str) -> np.ndarray | None:
        root_a, T_root_a = self._to_root(a)
        root_b, T_root_b = self._to_root(b)
        return np.linalg.inv(T_root_a) @ T_root_b if root_a == root_b else None


def _first(reader, topic_conns, n: int | None = 1) -> list:
    out = []
    for conn, _, raw in reader.messages(connections=topic_conns):
        out.append(reader.deserialize(raw, conn.msgtype))
        if n is not None and len(out) >= n:
            break
    return out


@dataclass
class BagRig:
    """What a bag says of its rig: the Calibration (at the first transforms), notes on what is missing, the
    transform tree, each sensor's frame id, and the child frames ``/tf`` moves (not in ``/tf_static``)."""

    calibration: Calibration
    notes: list[str]
    tree: TransformTree
    frame_of: dict[Modality, str | None]
    moving: set[str]

    def lidar_to_cam(self) -> np.ndarray | None:
        """The LiDAR-to-RGB-camera transform of the tree as it now stands."""
        a, b = self.frame_of.get(Modality.RGB), self.frame_of.get(Modality.LIDAR)
        return None if a is None or b is None else self.tree.between(a, b)

    def path_moves(self) -> bool:
        """Whether a ``/tf`` (moving) transform lies between the LiDAR and the RGB camera."""
        a, b = self.frame_of.get(Modality.RGB), self.frame_of.get(Modality.LIDAR)
        return a is not None and b is not None and bool(self.tree.path(a, b) & self.moving)


def bag_calibration(reader, topics: dict[Modality, str | None]) -> BagRig:
    """The rig the bag's CameraInfo and tf give the sensors' ``topics`` (module docstring)."""
    conns = {}
    for c in reader.connections:
        conns.setdefault(c.topic, []).append(c)
    types = {t: ros_type(cs[0].msgtype) for t, cs in conns.items()}
    notes: list[str] = []
    frame_of = {}
    for m, topic in topics.items():
        if topic is not None:
            [msg] = _first(reader, conns[topic]) or [None]
            frame_of[m] = msg.header.frame_id.lstrip("/") if msg is not None and msg.header.frame_id else None
    infos = {}
    for t, cs in conns.items():
        first = _first(reader, cs) if types[t] == CAMERA_INFO else []
        if first:
            infos[t] = first[0]
    tree, moving = TransformTree(), set()
    for topic, static in ((DYNAMIC_TOPIC, False), (STATIC_TOPIC, True)):  # static last: it wins
        if types.get(topic) != TF_MESSAGE:
            continue
        for msg in _first(reader, conns[topic], None if static else TF_SCAN):
            for tf in msg.transforms:
                child = tf.child_frame_id.lstrip("/")
                if static or child not in tree.parent:
                    tree.add(tf.header.frame_id, child, transform_matrix(tf.transform))
                (moving.discard if static else moving.add)(child)
    cams = {}
    for m in (Modality.RGB, Modality.IR):
        if topics.get(m) is None:
            continue
        info = _camera_info(infos, topics[m], frame_of.get(m))
        if info is None:
            notes.append(f"{m.value}: no CameraInfo for {topics[m]} (frame {frame_of.get(m)}): not calibrated")
            continue
        topic, msg = info
        d = np.asarray(_field(msg, "d", "D"), np.float64)
        if d.size and np.abs(d).max() > 0:
            notes.append(f"{m.value}: {topic} has {msg.distortion_model} distortion {np.round(d, 4).tolist()}, "
                         "which the runtime's pinhole cameras ignore (use a rectified image topic)")
        cams[m] = (np.asarray(_field(msg, "k", "K"), np.float64).reshape(3, 3), (int(msg.width), int(msg.height)))
    kw: dict = {}
    if Modality.RGB in cams:
        kw.update(K_rgb=cams[Modality.RGB][0], rgb_size=cams[Modality.RGB][1])
    if Modality.IR in cams:
        kw.update(K_ir=cams[Modality.IR][0], ir_size=cams[Modality.IR][1])
    pairs = (("T_lidar_to_cam", Modality.RGB, Modality.LIDAR), ("T_rgb_to_ir", Modality.IR, Modality.RGB))
    for name, to, frm in pairs:
        a, b = frame_of.get(to), frame_of.get(frm)
        if a is None or b is None:
            continue
        T = tree.between(a, b)
        if T is None:
            notes.append(f"{name}: tf does not join {b} to {a}")
        else:
            kw[name] = T
    rig = BagRig(Calibration(**kw, extras={"source": "ROS bag CameraInfo and tf"}), notes, tree, frame_of, moving)
    if rig.path_moves():
        notes.append(f"T_lidar_to_cam: {DYNAMIC_TOPIC} moves {', '.join(sorted(tree.path(frame_of[Modality.RGB], frame_of[Modality.LIDAR]) & moving))}: "
                     "followed frame by frame (the latest transform received)")
    return rig


def _camera_info(infos: dict, image_topic: str, frame: str | None):
    same_frame = [(t, m) for t, m in sorted(infos.items()) if frame and m.header.frame_id.lstrip("/") == frame]
    if same_frame:
        return same_frame[0]
    ns = image_topic.rstrip("/")
    while ns:
        ns = ns.rsplit("/", 1)[0]
        if f"{ns}/camera_info" in infos:
            return f"{ns}/camera_info", infos[f"{ns}/camera_info"]
    return None
