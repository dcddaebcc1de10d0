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


def image_msg(store, t: float, img: np.ndarray, encoding: str):
    """An Image of ``img`` (H, W[, C]) in ``encoding`` (the array's bytes as they are: pass BGR for bgr8)."""
    img = np.ascontiguousarray(img)
    h, w = img.shape[:2]
    step = img.strides[0]
    return store.types["sensor_msgs/msg/Image"](header=_header(store, t, "camera"), height=h, width=w, encoding=encoding,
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
                  drop_ir: tuple[int, ...] = ()) -> Path:
    """The first ``frames`` frames of a RecordingSource as a bag, each message stamped (and received) at its
    sensor's recorded time plus ``t0`` (the LiDAR ``lidar_delay_s`` later still): RGB as rgb8 Images on
    /camera/image_raw, the LiDAR as PointCloud2 on /lidar/points, IR as mono8 on /thermal/image_raw (leaving
    out the frames in ``drop_ir``)."""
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
            msgs.append(("/thermal/image_raw", "sensor_msgs/msg/Image", t["ir"], image_msg(store, t["ir"], frame.ir, "mono8")))
    return write_bag(path, msgs, ros1=ros1)
