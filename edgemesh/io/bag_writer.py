"""Write ROS bags (``rosbags``' own writers; the ``bag`` extra): sensor messages from arrays, and whole recordings.

``recording_bag`` turns an edgemesh recording into a ROS 2 bag (MCAP; ROS 1 ``.bag`` with ``ros1``) that ROS
tools replay (``ros2 bag play``) and ``edgemesh run`` reads back to the same results: rgb8 Images on
``/camera/image_raw`` (frame ``camera_optical``), PointCloud2 on ``/lidar/points`` (``lidar``), mono8 Images on
``/thermal/image_raw`` (``thermal_optical``), each message stamped with its sensor's recorded time; with the
rig (ROS 2 only) a CameraInfo beside every image and the extrinsics on ``/tf_static``. ``edgemesh bag
from-recording`` runs it; the tests build their bags with the same functions.
"""

from __future__ import annotations

import contextlib
import itertools
from pathlib import Path

import cv2
import numpy as np
from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Writer2
from rosbags.typesys import Stores, get_typestore

from edgemesh.body.rotations import matrix_to_quaternion
from edgemesh.io.bag_calibration import CAMERA_INFO, TF_MESSAGE
from edgemesh.io.ros_messages import IMAGE, POINT_CLOUD2
from edgemesh.modality import Modality

ROS2 = get_typestore(Stores.ROS2_HUMBLE)
ROS1 = get_typestore(Stores.ROS1_NOETIC)


def _header(store, t: float, frame_id: str):
    Header, Time = store.types["std_msgs/msg/Header"], store.types["builtin_interfaces/msg/Time"]
    sec, nsec = int(t), int(round((t - int(t)) * 1e9))
    if store is ROS1:
        return Header(seq=0, stamp=Time(sec=sec, nanosec=nsec), frame_id=frame_id)
    return Header(stamp=Time(sec=sec, nanosec=nsec), frame_id=frame_id)


def image_msg(store, t: float, img: np.ndarray, encoding: str, frame_id: str = "camera_optical"):
    """An Image of ``img`` (H, W[, C]) in ``encoding`` (the array's bytes as they are: pass BGR for bgr8)."""
    img = np.ascontiguousarray(img)
    h, w = img.shape[:2]
    step = img.strides[0]
    return store.types["sensor_msgs/msg/Image"](header=_header(store, t, frame_id), height=h, width=w, encoding=encoding,
                                                 is_bigendian=0, step=step, data=img.reshape(-1).view(np.uint8))


def compressed_msg(store, t: float, img: np.ndarray, fmt: str = "png"):
    ok, buf = cv2.imencode(f".{fmt}", img)
    assert ok
    return store.types["sensor_msgs/msg/CompressedImage"](header=_header(store, t, "camera"), format=fmt,
                                                           data=buf.reshape(-1))


def cloud_msg(store, t: float, points: np.ndarray, pad_bytes: int = 0, with_intensity: bool = True):
    """A PointCloud2 of (N, 4) x, y, z, intensity float32, with ``pad_bytes`` of padding after each point."""
    PointField = store.types["sensor_msgs/msg/PointField"]
    names = ("x", "y", "z", "intensity") if with_intensity else ("x", "y", "z")
    fields = [PointField(name=n, offset=4 * k, datatype=7, count=1) for k, n in enumerate(names)]
    step = 4 * len(names) + pad_bytes
    rows = np.zeros((len(points), step), np.uint8)
    rows[:, :4 * len(names)] = np.ascontiguousarray(points[:, :len(names)], dtype="<f4").view(np.uint8)
    return store.types["sensor_msgs/msg/PointCloud2"](
        header=_header(store, t, "lidar"), height=1, width=len(points), fields=fields, is_bigendian=False,
        point_step=step, row_step=step * len(points), data=rows.reshape(-1), is_dense=True)


@contextlib.contextmanager
def bag_writer(path: Path, ros1: bool = False, storage: StoragePlugin = StoragePlugin.MCAP):
    """``put(topic, msgtype, receive time s, message)`` into a new bag at ``path``, a connection per topic."""
    store = ROS1 if ros1 else ROS2
    writer = Writer1(path) if ros1 else Writer2(path, version=9, storage_plugin=storage)
    with writer:
        conns: dict[str, object] = {}

        def put(topic: str, msgtype: str, t: float, msg) -> None:
            if topic not in conns:
                conns[topic] = writer.add_connection(topic, msgtype, typestore=store)
            raw = store.serialize_ros1(msg, msgtype) if ros1 else store.serialize_cdr(msg, msgtype)
            writer.write(conns[topic], int(round(t * 1e9)), raw)

        yield put


def write_bag(path: Path, messages: list[tuple[str, str, float, object]], ros1: bool = False,
              storage: StoragePlugin = StoragePlugin.MCAP) -> Path:
    """``messages``: (topic, msgtype, receive time s, message), written in receive-time order."""
    with bag_writer(path, ros1, storage) as put:
        for msg in sorted(messages, key=lambda m: m[2]):
            put(*msg)
    return path


TOPICS = {Modality.RGB: ("/camera/image_raw", "camera_optical"), Modality.LIDAR: ("/lidar/points", "lidar"),
          Modality.IR: ("/thermal/image_raw", "thermal_optical")}
INFO_TOPICS = {Modality.RGB: "/camera/camera_info", Modality.IR: "/thermal/camera_info"}


def recording_bag(source, path: Path, frames: int | None = None, ros1: bool = False, t0: float = 0.0,
                  lidar_delay_s: float = 0.0, drop_ir: tuple[int, ...] = (), rig=None,
                  storage: StoragePlugin = StoragePlugin.MCAP, progress=None) -> Path:
    """The first ``frames`` (None: all) frames of a RecordingSource as a bag, written as they are read (module
    docstring), each message stamped and received at its sensor's recorded time plus ``t0`` (the LiDAR
    ``lidar_delay_s`` later still), leaving out the IR of the frames in ``drop_ir``; with ``rig`` (a
    Calibration; ROS 2 only) /tf_static first and a CameraInfo beside each image. ``progress(k)`` after frame k."""
    if rig is not None and ros1:
        raise ValueError("rig messages (CameraInfo, /tf_static) are written to ROS 2 bags only")
    store = ROS1 if ros1 else ROS2
    with bag_writer(path, ros1, storage) as put:
        for k, frame in enumerate(itertools.islice(source, frames)):
            t = {m: t0 + s for m, s in frame.sensor_timestamps_s.items()}
            msgs = []
            if frame.rgb is not None:
                msgs.append((TOPICS[Modality.RGB][0], IMAGE, t[Modality.RGB],
                             image_msg(store, t[Modality.RGB], frame.rgb, "rgb8", TOPICS[Modality.RGB][1])))
            if frame.lidar_points is not None:
                tl = t[Modality.LIDAR] + lidar_delay_s
                msgs.append((TOPICS[Modality.LIDAR][0], POINT_CLOUD2, tl, cloud_msg(store, tl, frame.lidar_points)))
            if frame.ir is not None and k not in drop_ir:
                msgs.append((TOPICS[Modality.IR][0], IMAGE, t[Modality.IR],
                             image_msg(store, t[Modality.IR], frame.ir, "mono8", TOPICS[Modality.IR][1])))
            if rig is not None:
                if k == 0:
                    first = min(m[2] for m in msgs) - 1e-3 if msgs else t0
                    msgs.append(("/tf_static", TF_MESSAGE, first, tf_msg(first, rig_edges(rig))))
                msgs += [(INFO_TOPICS[m], CAMERA_INFO, t[m], info) for m, info in _infos(rig, t).items()]
            for msg in sorted(msgs, key=lambda m: m[2]):
                put(*msg)
            if progress is not None:
                progress(k)
    return path


def _infos(calib, t: dict) -> dict:
    out = {}
    for m, K, size in ((Modality.RGB, calib.K_rgb, calib.rgb_size), (Modality.IR, calib.K_ir, calib.ir_size)):
        if K is not None and m in t:
            out[m] = camera_info_msg(t[m], K, size, TOPICS[m][1])
    return out


def rig_edges(calib, base_from_lidar: np.ndarray | None = None) -> list[tuple[str, str, np.ndarray]]:
    """A Calibration's extrinsics as tf edges: base_link -> lidar, base_link -> camera_optical (so that the
    LiDAR-to-camera transform is the calibration's) and camera_optical -> thermal_optical, those it has."""
    A = np.eye(4) if base_from_lidar is None else base_from_lidar
    edges = [("base_link", TOPICS[Modality.LIDAR][1], A)]
    if calib.T_lidar_to_cam is not None:
        edges.append(("base_link", TOPICS[Modality.RGB][1], A @ np.linalg.inv(calib.T_lidar_to_cam)))
    if calib.T_rgb_to_ir is not None:
        edges.append((TOPICS[Modality.RGB][1], TOPICS[Modality.IR][1], np.linalg.inv(calib.T_rgb_to_ir)))
    return edges


def camera_info_msg(t: float, K: np.ndarray, size: tuple[int, int], frame_id: str, d=(0.0, 0.0, 0.0, 0.0, 0.0)):
    RegionOfInterest = ROS2.types["sensor_msgs/msg/RegionOfInterest"]
    P = np.hstack([K, np.zeros((3, 1))])
    return ROS2.types["sensor_msgs/msg/CameraInfo"](
        header=_header(ROS2, t, frame_id), height=size[1], width=size[0], distortion_model="plumb_bob",
        d=np.asarray(d, np.float64), k=np.asarray(K, np.float64).reshape(-1), r=np.eye(3).reshape(-1), p=P.reshape(-1),
        binning_x=0, binning_y=0, roi=RegionOfInterest(x_offset=0, y_offset=0, height=0, width=0, do_rectify=False))


def tf_msg(t: float, edges: list[tuple[str, str, np.ndarray]]):
    """A TFMessage of (parent, child, T_parent_child 4x4) edges."""
    T_ = ROS2.types["geometry_msgs/msg/TransformStamped"]
    Transform, V3, Q = (ROS2.types[f"geometry_msgs/msg/{n}"] for n in ("Transform", "Vector3", "Quaternion"))
    out = []
    for parent, child, T in edges:
        w, x, y, z = matrix_to_quaternion(T[:3, :3])
        out.append(T_(header=_header(ROS2, t, parent), child_frame_id=child,
                      transform=Transform(translation=V3(x=T[0, 3], y=T[1, 3], z=T[2, 3]), rotation=Q(x=x, y=y, z=z, w=w))))
    return ROS2.types["tf2_msgs/msg/TFMessage"](transforms=out)


def rig_messages(calib, t0: float, base_from_lidar: np.ndarray | None = None) -> list:
    """A Calibration as ROS 2 messages at ``t0`` + 10 ms: /tf_static (``rig_edges``) and one CameraInfo per camera."""
    t = t0 + 0.01
    infos = _infos(calib, {Modality.RGB: t, Modality.IR: t})
    return [("/tf_static", TF_MESSAGE, t, tf_msg(t, rig_edges(calib, base_from_lidar)))] + \
        [(INFO_TOPICS[m], CAMERA_INFO, t, info) for m, info in infos.items()]
