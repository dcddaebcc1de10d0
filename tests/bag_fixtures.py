"""Small real ROS bags for the tests, written with rosbags' own writers from arrays or a recording's frames."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Writer2
from rosbags.typesys import Stores, get_typestore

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


def write_bag(path: Path, messages: list[tuple[str, str, float, object]], ros1: bool = False,
              storage: StoragePlugin = StoragePlugin.MCAP) -> Path:
    """``messages``: (topic, msgtype, receive time s, message), written in receive-time order."""
    store = ROS1 if ros1 else ROS2
    writer = Writer1(path) if ros1 else Writer2(path, version=9, storage_plugin=storage)
    with writer:
        conns = {}
        for topic, msgtype, _, _ in messages:
            if topic not in conns:
                conns[topic] = writer.add_connection(topic, msgtype, typestore=store)
        for topic, msgtype, t, msg in sorted(messages, key=lambda m: m[2]):
            raw = store.serialize_ros1(msg, msgtype) if ros1 else store.serialize_cdr(msg, msgtype)
            writer.write(conns[topic], int(round(t * 1e9)), raw)
    return path


def recording_bag(source, path: Path, frames: int, ros1: bool = False, t0: float = 0.0, lidar_delay_s: float = 0.0,
                  drop_ir: tuple[int, ...] = (), rig=None) -> Path:
    """The first ``frames`` frames of a RecordingSource as a bag, each message stamped (and received) at its
    sensor's recorded time plus ``t0`` (the LiDAR ``lidar_delay_s`` later still): RGB as rgb8 Images on
    /camera/image_raw, the LiDAR as PointCloud2 on /lidar/points, IR as mono8 on /thermal/image_raw (leaving
    out the frames in ``drop_ir``); with ``rig`` (a Calibration; ROS 2 only) its CameraInfo and /tf_static too."""
    store = ROS1 if ros1 else ROS2
    msgs = []
    for k, frame in zip(range(frames), source):
        t = {m.value: t0 + s for m, s in frame.sensor_timestamps_s.items()}
        if frame.rgb is not None:
            msgs.append(("/camera/image_raw", "sensor_msgs/msg/Image", t["rgb"],
                         image_msg(store, t["rgb"], frame.rgb, "rgb8")))
        if frame.lidar_points is not None:
            tl = t["lidar"] + lidar_delay_s
            msgs.append(("/lidar/points", "sensor_msgs/msg/PointCloud2", tl, cloud_msg(store, tl, frame.lidar_points)))
        if frame.ir is not None and k not in drop_ir:
            msgs.append(("/thermal/image_raw", "sensor_msgs/msg/Image", t["ir"],
                         image_msg(store, t["ir"], frame.ir, "mono8", "thermal_optical")))
    if rig is not None:
        msgs += rig_messages(rig, t0)
    return write_bag(path, msgs, ros1=ros1)


def camera_info_msg(t: float, K: np.ndarray, size: tuple[int, int], frame_id: str, d=(0.0, 0.0, 0.0, 0.0, 0.0)):
    RegionOfInterest = ROS2.types["sensor_msgs/msg/RegionOfInterest"]
    P = np.hstack([K, np.zeros((3, 1))])
    return ROS2.types["sensor_msgs/msg/CameraInfo"](
        header=_header(ROS2, t, frame_id), height=size[1], width=size[0], distortion_model="plumb_bob",
        d=np.asarray(d, np.float64), k=np.asarray(K, np.float64).reshape(-1), r=np.eye(3).reshape(-1), p=P.reshape(-1),
        binning_x=0, binning_y=0, roi=RegionOfInterest(x_offset=0, y_offset=0, height=0, width=0, do_rectify=False))


def tf_msg(t: float, edges: list[tuple[str, str, np.ndarray]]):
    """A TFMessage of (parent, child, T_parent_child 4x4) edges."""
    from edgemesh.body.rotations import matrix_to_quaternion

    T_ = ROS2.types["geometry_msgs/msg/TransformStamped"]
    Transform, V3, Q = (ROS2.types[f"geometry_msgs/msg/{n}"] for n in ("Transform", "Vector3", "Quaternion"))
    out = []
    for parent, child, T in edges:
        w, x, y, z = matrix_to_quaternion(T[:3, :3])
        out.append(T_(header=_header(ROS2, t, parent), child_frame_id=child,
                      transform=Transform(translation=V3(x=T[0, 3], y=T[1, 3], z=T[2, 3]), rotation=Q(x=x, y=y, z=z, w=w))))
    return ROS2.types["tf2_msgs/msg/TFMessage"](transforms=out)


def rig_messages(calib, t0: float, base_from_lidar: np.ndarray | None = None) -> list:
    """A Calibration as a ROS 2 rig: CameraInfo on /camera/camera_info and /thermal/camera_info, and /tf_static
    with base_link -> lidar, base_link -> camera_optical (so that the LiDAR-to-camera transform is the
    calibration's) and camera_optical -> thermal_optical."""
    A = np.eye(4) if base_from_lidar is None else base_from_lidar
    edges = [("base_link", "lidar", A), ("base_link", "camera_optical", A @ np.linalg.inv(calib.T_lidar_to_cam)),
             ("camera_optical", "thermal_optical", np.linalg.inv(calib.T_rgb_to_ir))]
    t = t0 + 0.01
    return [("/tf_static", "tf2_msgs/msg/TFMessage", t, tf_msg(t, edges)),
            ("/camera/camera_info", "sensor_msgs/msg/CameraInfo", t, camera_info_msg(t, calib.K_rgb, calib.rgb_size, "camera_optical")),
            ("/thermal/camera_info", "sensor_msgs/msg/CameraInfo", t, camera_info_msg(t, calib.K_ir, calib.ir_size, "thermal_optical"))]
