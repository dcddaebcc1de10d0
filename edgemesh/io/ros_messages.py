"""ROS sensor messages as the runtime's arrays: ``sensor_msgs`` Image, CompressedImage and PointCloud2.

The functions take deserialised messages (any object with the message's fields, e.g. from ``rosbags``)
and return what the frame sources return: RGB (H, W, 3) uint8 in RGB order, IR (H, W) uint8 or uint16,
points (N, 4) float32 x, y, z, intensity (0 where the cloud has no intensity field). A message they
cannot read raises InputError naming the encoding, layout or field that was expected and what came.
"""

from __future__ import annotations

import cv2
import numpy as np

from edgemesh.errors import InputError
from edgemesh.io.ir_image import single_channel_ir
from edgemesh.io.pointcloud import INTENSITY_FIELDS

IMAGE = "sensor_msgs/msg/Image"
COMPRESSED_IMAGE = "sensor_msgs/msg/CompressedImage"
POINT_CLOUD2 = "sensor_msgs/msg/PointCloud2"
IMAGE_TYPES = (IMAGE, COMPRESSED_IMAGE)

# encoding -> (numpy dtype, channels); sensor_msgs/image_encodings.h names
_ENCODINGS = {"rgb8": ("u1", 3), "bgr8": ("u1", 3), "rgba8": ("u1", 4), "bgra8": ("u1", 4), "mono8": ("u1", 1),
              "8uc1": ("u1", 1), "8uc3": ("u1", 3), "mono16": ("u2", 1), "16uc1": ("u2", 1)}
# Bayer mosaics -> OpenCV's demosaic codes (OpenCV names the pattern by the 2x2 block at (1, 1), as cv_bridge maps
# them) and packed YUV 4:2:2 -> its conversions
_BAYER = {"bayer_rggb8": cv2.COLOR_BayerBG2RGB, "bayer_bggr8": cv2.COLOR_BayerRG2RGB,
          "bayer_gbrg8": cv2.COLOR_BayerGR2RGB, "bayer_grbg8": cv2.COLOR_BayerGB2RGB}
_YUV422 = {"yuv422": cv2.COLOR_YUV2RGB_UYVY, "uyvy": cv2.COLOR_YUV2RGB_UYVY, "yuv422_yuy2": cv2.COLOR_YUV2RGB_YUY2,
           "yuyv": cv2.COLOR_YUV2RGB_YUY2}
# sensor_msgs/PointField datatypes
_FIELD_TYPES = {1: "i1", 2: "u1", 3: "i2", 4: "u2", 5: "i4", 6: "u4", 7: "f4", 8: "f8"}


def _bytes(data) -> np.ndarray:
    """A message's ``uint8[]`` field as a flat uint8 array, without a copy where it already is one."""
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data.reshape(-1)).view(np.uint8)
    return np.frombuffer(memoryview(data), dtype=np.uint8)


def ros_type(msgtype: str) -> str:
    """``sensor_msgs/msg/Image`` for ROS 2's name and ROS 1's ``sensor_msgs/Image`` alike."""
    pkg, _, name = msgtype.rpartition("/")
    return f"{pkg.split('/')[0]}/msg/{name}" if pkg else msgtype


def stamp_s(msg) -> float | None:
    """The header's capture time in seconds (ROS 2 ``sec``/``nanosec``, ROS 1 ``secs``/``nsecs``); None when 0."""
    stamp = msg.header.stamp
    sec = getattr(stamp, "sec", getattr(stamp, "secs", 0))
    nsec = getattr(stamp, "nanosec", getattr(stamp, "nsecs", 0))
    t = float(sec) + float(nsec) * 1e-9
    return t if t > 0 else None


def image_array(msg, msgtype: str, colour: bool) -> np.ndarray:
    """An Image or CompressedImage as RGB (``colour``) or single-channel IR."""
    what = "RGB" if colour else "IR"
    if ros_type(msgtype) == COMPRESSED_IMAGE:
        raw = _bytes(msg.data)
        img = cv2.imdecode(raw, cv2.IMREAD_COLOR if colour else cv2.IMREAD_UNCHANGED) if raw.size else None
        if img is None:
            raise InputError(f"{what} CompressedImage: format {msg.format!r} does not decode ({raw.size} bytes)")
        if colour:
            return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
        return single_channel_ir(img, f"{what} CompressedImage ({msg.format})")
    if ros_type(msgtype) != IMAGE:
        raise InputError(f"{what} topic: expected {IMAGE} or {COMPRESSED_IMAGE}, got {msgtype}")
    enc = str(msg.encoding).lower()
    if colour and (enc in _BAYER or enc in _YUV422):
        channels = 1 if enc in _BAYER else 2
        img = _rows(msg, "u1", channels, what)
        return cv2.cvtColor(img[:, :, 0] if channels == 1 else img, _BAYER[enc] if enc in _BAYER else _YUV422[enc])
    if enc not in _ENCODINGS:
        known = sorted(_ENCODINGS) + (sorted(_BAYER) + sorted(_YUV422) if colour else [])
        raise InputError(f"{what} Image: expected an encoding among {known}, got {msg.encoding!r}")
    dtype, channels = _ENCODINGS[enc]
    img = _rows(msg, dtype, channels, what)
    if colour:
        if channels == 1 or img.dtype.itemsize > 1:
            raise InputError(f"RGB Image: expected a colour 8-bit encoding (rgb8, bgr8, ...), got {msg.encoding!r}")
        rgb = img[:, :, :3]
        return np.ascontiguousarray(rgb[:, :, ::-1] if enc.startswith("bgr") else rgb)
    return single_channel_ir(img, f"IR Image ({msg.encoding})")


def _rows(msg, dtype: str, channels: int, what: str) -> np.ndarray:
    """An Image's pixels (H, W, channels) in native byte order, row padding dropped."""
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    item = np.dtype(dtype).itemsize
    data = _bytes(msg.data)
    if step < w * channels * item or data.size < h * step:
        raise InputError(f"{what} Image {w}x{h} {msg.encoding}: expected step >= {w * channels * item} and "
                         f">= {h * step} bytes, got step {step} and {data.size} bytes")
    rows = data[:h * step].reshape(h, step)[:, :w * channels * item]
    img = rows.copy().view((">" if msg.is_bigendian else "<") + dtype).reshape(h, w, channels)
    return img.astype(dtype) if item > 1 else img


def point_cloud_array(msg) -> np.ndarray:
    """A PointCloud2 as (N, 4) float32: x, y, z and the first intensity-like field (0 without one)."""
    fields = {f.name: f for f in msg.fields}
    missing = [n for n in ("x", "y", "z") if n not in fields]
    if missing:
        raise InputError(f"PointCloud2: expected fields x, y, z, got {sorted(fields)}")
    intensity = next((n for n in INTENSITY_FIELDS if n in fields), None)
    order = ">" if msg.is_bigendian else "<"
    names, formats, offsets = [], [], []
    for n in ("x", "y", "z") + ((intensity,) if intensity else ()):
        f = fields[n]
        if int(f.datatype) not in _FIELD_TYPES:
            raise InputError(f"PointCloud2 field {n}: expected a datatype among {sorted(_FIELD_TYPES)}, got {f.datatype}")
        names.append(n)
        formats.append(order + _FIELD_TYPES[int(f.datatype)])
        offsets.append(int(f.offset))
    step, count = int(msg.point_step), int(msg.width) * int(msg.height)
    dtype = np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": step})
    need = max(o + np.dtype(t).itemsize for o, t in zip(offsets, formats))
    data = _bytes(msg.data)
    if step < need or data.size < count * step:
        raise InputError(f"PointCloud2: expected point_step >= {need} and {count} x {step} bytes, got point_step "
                         f"{step} and {data.size} bytes")
    if int(msg.height) > 1 and int(msg.row_step) != int(msg.width) * step:
        rows = data[:int(msg.height) * int(msg.row_step)].reshape(int(msg.height), -1)
        data = np.ascontiguousarray(rows[:, :int(msg.width) * step]).reshape(-1)  # drop row padding
    pts = np.frombuffer(data, dtype=dtype, count=count)
    out = np.zeros((count, 4), np.float32)
    for k, n in enumerate(names):
        out[:, k] = pts[n]
    return out
