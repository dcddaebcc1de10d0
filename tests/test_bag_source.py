"""ROS bag input: real ROS 1 and ROS 2 bags written with rosbags, read back frame by frame and run end to end."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

pytest.importorskip("rosbags")

from edgemesh.io.bag_writer import (ROS2, camera_info_msg, cloud_msg, compressed_msg, image_msg, recording_bag,  # noqa: E402
                          rig_messages, tf_msg, write_bag)
from edgemesh.errors import InputError  # noqa: E402
from edgemesh.io.bag_source import BagSource, pick_topics  # noqa: E402
from edgemesh.io.ros_messages import image_array, point_cloud_array  # noqa: E402
from edgemesh.body.rotations import axis_angle_to_matrix  # noqa: E402
from edgemesh.modality import MODALITIES, Modality  # noqa: E402
from edgemesh.runtime.calibration import Calibration  # noqa: E402
from edgemesh.runtime.sources import RecordingSource, open_source  # noqa: E402

DEMO = "edgemesh/data/demo"
CALIB = f"{DEMO}/calibration.yaml"
IMG, PC2 = "sensor_msgs/msg/Image", "sensor_msgs/msg/PointCloud2"


@pytest.fixture(scope="module")
def demo():
    return RecordingSource(DEMO)


@pytest.mark.parametrize("ros1", [False, True], ids=["ros2-mcap", "ros1"])
def test_bag_frames_equal_the_recording_they_were_written_from(demo, tmp_path, ros1):
    bag = recording_bag(demo, tmp_path / ("demo.bag" if ros1 else "demo"), 4, ros1=ros1, t0=100.0, drop_ir=(2,))
    source = open_source(bag, MODALITIES, calibration=CALIB)
    assert isinstance(source, BagSource) and len(source) == 4
    assert source.topics == {Modality.RGB: "/camera/image_raw", Modality.LIDAR: "/lidar/points",
                             Modality.IR: "/thermal/image_raw"}
    for frame, truth in zip(source, demo):
        assert frame.timestamp_s == pytest.approx(100.0 + truth.sensor_timestamps_s[Modality.RGB])
        np.testing.assert_array_equal(frame.rgb, truth.rgb)
        np.testing.assert_array_equal(frame.lidar_points, truth.lidar_points)
        assert frame.sensor_timestamps_s[Modality.LIDAR] == pytest.approx(100.0 + truth.sensor_timestamps_s[Modality.LIDAR])
        if frame.frame_index == 2:  # no IR message near this frame: absent, with the reason
            assert frame.ir is None and [s.sensor for s in frame.source_skips] == [Modality.IR]
            assert "no /thermal/image_raw message within 0.05 s" in frame.source_skips[0].reason
        else:
            np.testing.assert_array_equal(frame.ir, truth.ir)
            assert frame.source_skips == ()


def test_the_sensors_asked_for_are_the_ones_read_and_the_first_leads(demo, tmp_path):
    bag = recording_bag(demo, tmp_path / "demo", 3)
    source = BagSource(bag, (Modality.LIDAR, Modality.IR), CALIB)
    assert source.reference == Modality.LIDAR and Modality.RGB not in source.topics
    frames = list(source)
    assert all(f.rgb is None and f.lidar_points is not None and f.ir is not None for f in frames)
    assert frames[0].timestamp_s == pytest.approx(next(iter(demo)).sensor_timestamps_s[Modality.LIDAR])  # the LiDAR leads


def test_a_tighter_tolerance_drops_the_late_sensor_with_its_reason(demo, tmp_path):
    bag = recording_bag(demo, tmp_path / "demo", 3, lidar_delay_s=0.04)  # about 0.03 s after the RGB
    frames = list(BagSource(bag, MODALITIES, CALIB, sync_tolerance_s=0.02))
    assert all(f.lidar_points is None and f.ir is not None for f in frames)
    assert all(s.sensor == Modality.LIDAR and "within 0.02 s" in s.reason for f in frames for s in f.source_skips)


def test_a_camera_faster_than_the_lidar_reuses_the_nearest_sweep(tmp_path):
    pts = [np.full((5, 4), k, np.float32) for k in range(2)]
    rgb = np.zeros((4, 6, 3), np.uint8)
    msgs = [("/cam", IMG, 1.0 + k / 30, image_msg(ROS2, 1.0 + k / 30, rgb + k, "rgb8")) for k in range(6)]
    msgs += [("/points", PC2, 1.0 + k / 10, cloud_msg(ROS2, 1.0 + k / 10, pts[k])) for k in range(2)]
    frames = list(BagSource(write_bag(tmp_path / "b", msgs), (Modality.RGB, Modality.LIDAR), CALIB))
    assert [int(f.rgb[0, 0, 0]) for f in frames] == list(range(6))
    # camera at 0, 33, 67, 100, 133, 167 ms; sweeps at 0 and 100 ms
    got = [None if f.lidar_points is None else int(f.lidar_points[0, 0]) for f in frames]
    assert got == [0, 0, 1, 1, 1, None]  # 67 ms: the 100 ms sweep, 33 ms away; 167 ms: none within 50 ms


def test_messages_in_every_supported_layout_decode(tmp_path):
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 256, (5, 7, 3), dtype=np.uint8)
    ir16 = rng.integers(0, 65536, (5, 7), dtype=np.uint16)
    assert np.array_equal(image_array(image_msg(ROS2, 1.0, rgb[:, :, ::-1], "bgr8"), IMG, colour=True), rgb)
    assert np.array_equal(image_array(image_msg(ROS2, 1.0, ir16, "mono16"), IMG, colour=False), ir16)
    padded = np.zeros((5, 8, 3), np.uint8)
    padded[:, :7] = rgb  # rows padded to a wider step
    msg = image_msg(ROS2, 1.0, padded, "rgb8")
    msg.width = 7
    assert np.array_equal(image_array(msg, IMG, colour=True), rgb)
    comp = compressed_msg(ROS2, 1.0, cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    assert np.array_equal(image_array(comp, "sensor_msgs/msg/CompressedImage", colour=True), rgb)
    comp16 = compressed_msg(ROS2, 1.0, ir16)
    assert np.array_equal(image_array(comp16, "sensor_msgs/msg/CompressedImage", colour=False), ir16)
    pts = rng.normal(size=(9, 4)).astype(np.float32)
    np.testing.assert_array_equal(point_cloud_array(cloud_msg(ROS2, 1.0, pts, pad_bytes=12)), pts)
    no_i = point_cloud_array(cloud_msg(ROS2, 1.0, pts, with_intensity=False))
    np.testing.assert_array_equal(no_i[:, :3], pts[:, :3])
    assert (no_i[:, 3] == 0).all()


def test_bad_messages_name_what_was_expected_and_what_came():
    rgb = np.zeros((4, 6, 3), np.uint8)
    with pytest.raises(InputError, match=r"RGB Image: expected a colour 8-bit encoding.*'mono8'"):
        image_array(image_msg(ROS2, 1.0, rgb[:, :, 0], "mono8"), IMG, colour=True)
    with pytest.raises(InputError, match=r"expected an encoding among .*got '32FC1'"):
        image_array(image_msg(ROS2, 1.0, rgb, "32FC1"), IMG, colour=True)
    short = image_msg(ROS2, 1.0, rgb, "rgb8")
    short.height = 9
    with pytest.raises(InputError, match=r"expected step >= 18 and >= 162 bytes, got step 18 and 72 bytes"):
        image_array(short, IMG, colour=True)
    with pytest.raises(InputError, match=r"IR Image \(rgb8\): expected a single-channel IR image, got 3 differing channels"):
        image_array(image_msg(ROS2, 1.0, np.dstack([rgb[:, :, 0], rgb[:, :, 0] + 1, rgb[:, :, 0]]), "rgb8"), IMG,
                    colour=False)
    cloud = cloud_msg(ROS2, 1.0, np.zeros((3, 4), np.float32))
    cloud.fields = [f for f in cloud.fields if f.name != "z"]
    with pytest.raises(InputError, match=r"expected fields x, y, z, got \['intensity', 'x', 'y'\]"):
        point_cloud_array(cloud)


def test_a_frame_whose_message_does_not_decode_is_kept_with_a_skip(tmp_path):
    rgb = np.zeros((4, 6, 3), np.uint8)
    bad = image_msg(ROS2, 1.1, rgb, "rgb8")
    bad.encoding = "32FC1"
    msgs = [("/cam", IMG, 1.0, image_msg(ROS2, 1.0, rgb, "rgb8")), ("/cam", IMG, 1.1, bad),
            ("/cam", IMG, 1.2, image_msg(ROS2, 1.2, rgb, "rgb8"))]
    frames = list(BagSource(write_bag(tmp_path / "b", msgs), (Modality.RGB,), CALIB))
    assert [f.rgb is None for f in frames] == [False, True, False]
    assert frames[1].source_skips[0].sensor == Modality.RGB and "/cam: RGB Image" in frames[1].source_skips[0].reason


def test_topics_are_picked_by_kind_and_name_or_refused_with_the_candidates():
    types = {"/front/image_raw": IMG, "/flir_boson/image_raw": IMG, "/ouster/points": PC2}
    assert pick_topics(types, MODALITIES, {}) == {Modality.RGB: "/front/image_raw", Modality.LIDAR: "/ouster/points",
                                                  Modality.IR: "/flir_boson/image_raw"}
    two = {**types, "/rear/image_raw": IMG}
    with pytest.raises(InputError, match=r"rgb: the bag has several candidate topics \(/front/image_raw, "
                                         r"/rear/image_raw\); name one with --rgb-topic"):
        pick_topics(two, MODALITIES, {})
    assert pick_topics(two, MODALITIES, {Modality.RGB: "/rear/image_raw"})[Modality.RGB] == "/rear/image_raw"
    with pytest.raises(InputError, match=r"lidar topic /front/image_raw: expected sensor_msgs/msg/PointCloud2, "
                                         r"got sensor_msgs/msg/Image"):
        pick_topics(types, MODALITIES, {Modality.LIDAR: "/front/image_raw"})
    with pytest.raises(InputError, match=r"ir topic '/nope': not in the bag"):
        pick_topics(types, MODALITIES, {Modality.IR: "/nope"})
    assert pick_topics({"/ouster/points": PC2}, MODALITIES, {})[Modality.RGB] is None  # absent, not an error


def test_a_bag_without_camera_info_needs_a_calibration_and_a_junk_file_is_named(demo, tmp_path):
    bag = recording_bag(demo, tmp_path / "demo", 2)
    with pytest.raises(InputError, match=r"no CameraInfo for the cameras in the bag .*--calibration"):
        open_source(bag, MODALITIES)
    junk = tmp_path / "junk.bag"
    junk.write_bytes(b"not a bag at all")
    with pytest.raises(InputError, match=r"junk.bag: not a readable ROS bag"):
        open_source(junk, MODALITIES, calibration=CALIB)


def test_edgemesh_run_on_a_bag_gives_the_recordings_results(demo, tmp_path):
    from edgemesh.cli.main import main

    FRAMES = 8
    bag = tmp_path / "demo"  # the rig in CameraInfo and /tf_static: no --calibration below
    assert main(["bag", "from-recording", DEMO, str(bag), "--frames", str(FRAMES)]) == 0
    for name, extra in (("bag", ["--input", str(bag)]), ("rec", ["--input", DEMO])):
        assert main(["run", "--rgb", "--lidar", "--ir", "--max-frames", str(FRAMES), "--out", str(tmp_path / name),
                     "--config", "cpu-2core", *extra]) == 0
    rows = {n: [json.loads(line) for line in (tmp_path / n / "frames.jsonl").read_text().splitlines()]
            for n in ("bag", "rec")}
    used = Calibration.load(tmp_path / "bag" / "calibration.yaml")  # what the run took from the bag, written out
    np.testing.assert_allclose(used.T_lidar_to_cam, demo.calibration.T_lidar_to_cam, atol=1e-9)
    assert len(rows["bag"]) == len(rows["rec"]) == FRAMES
    assert sum(len(r["persons"]) for r in rows["bag"]) > 0
    for a, b in zip(rows["bag"], rows["rec"]):
        assert a["skipped"] == b["skipped"] and len(a["persons"]) == len(b["persons"])
        for pa, pb in zip(a["persons"], b["persons"]):
            np.testing.assert_allclose(pa["fused_box_xyxy"], pb["fused_box_xyxy"], atol=1e-3)
            np.testing.assert_allclose(pa["joints_cam"], pb["joints_cam"], atol=1e-4)


def test_a_ros2_storage_file_opens_inside_its_folder_or_on_its_own(demo, tmp_path):
    folder = recording_bag(demo, tmp_path / "demo", 2)
    [mcap] = folder.glob("*.mcap")
    bare = tmp_path / "copied.mcap"
    bare.write_bytes(mcap.read_bytes())  # without metadata.yaml beside it
    for path in (folder, mcap, bare):
        frames = list(open_source(path, MODALITIES, calibration=CALIB))
        assert len(frames) == 2 and all(f.source_skips == () for f in frames)


def test_the_calibration_comes_from_camera_info_and_tf_static(demo, tmp_path):
    truth = demo.calibration
    A = np.eye(4)
    A[:3, :3] = axis_angle_to_matrix(np.array([0.1, -0.2, 1.3]))
    A[:3, 3] = [0.3, -0.1, 0.6]  # the LiDAR somewhere on the base: only the sensors' relative poses matter
    bag = recording_bag(demo, tmp_path / "demo", 2, t0=100.0)
    msgs = rig_messages(truth, 100.0, base_from_lidar=A)
    source = BagSource(write_bag(tmp_path / "rig", _messages_of(bag) + msgs), MODALITIES)
    got = source.calibration
    assert source.calibration_from_bag and source.notes == []
    np.testing.assert_allclose(got.K_rgb, truth.K_rgb)
    np.testing.assert_allclose(got.K_ir, truth.K_ir)
    assert got.rgb_size == truth.rgb_size and got.ir_size == truth.ir_size
    np.testing.assert_allclose(got.T_lidar_to_cam, truth.T_lidar_to_cam, atol=1e-9)
    np.testing.assert_allclose(got.T_rgb_to_ir, truth.T_rgb_to_ir, atol=1e-9)


def test_what_the_bag_cannot_calibrate_is_noted_and_left_out(demo, tmp_path):
    truth = demo.calibration
    bag = recording_bag(demo, tmp_path / "demo", 2, t0=100.0)
    only_rgb = [camera_info_msg(100.0, truth.K_rgb, truth.rgb_size, "camera_optical", d=(0.1, 0.0, 0.0, 0.0, 0.0))]
    msgs = _messages_of(bag) + [("/camera/camera_info", "sensor_msgs/msg/CameraInfo", 100.0, only_rgb[0])]
    source = BagSource(write_bag(tmp_path / "rig", msgs), MODALITIES)
    got = source.calibration
    assert got.K_ir is None and got.T_lidar_to_cam is None and got.T_rgb_to_ir is None
    notes = " | ".join(source.notes)
    assert "ir: no CameraInfo for /thermal/image_raw (frame thermal_optical)" in notes
    assert "T_lidar_to_cam: tf does not join lidar to camera_optical" in notes
    assert "plumb_bob distortion [0.1, 0.0, 0.0, 0.0, 0.0]" in notes


def _messages_of(bag):
    """A written bag's messages back as write_bag's (topic, type, time, message) tuples."""
    from rosbags.highlevel import AnyReader

    with AnyReader([bag]) as reader:
        return [(c.topic, c.msgtype, t * 1e-9, reader.deserialize(raw, c.msgtype)) for c, t, raw in reader.messages()]


def test_only_the_messages_a_frame_takes_are_decoded(tmp_path):
    rgb, ir = np.zeros((4, 6, 3), np.uint8), np.zeros((4, 6), np.uint8)
    broken = image_msg(ROS2, 1.033, ir, "mono8", "thermal_optical")
    broken.encoding = "32FC1"  # nearest to no RGB frame: never decoded, never reported
    msgs = [("/cam", IMG, t, image_msg(ROS2, t, rgb, "rgb8")) for t in (1.0, 1.1)]
    msgs += [("/thermal", IMG, t, image_msg(ROS2, t, ir + 1, "mono8", "thermal_optical")) for t in (1.0, 1.067, 1.1)]
    msgs.append(("/thermal", IMG, 1.033, broken))
    frames = list(BagSource(write_bag(tmp_path / "b", msgs), (Modality.RGB, Modality.IR), CALIB))
    assert [f.source_skips for f in frames] == [(), ()] and all(f.ir is not None for f in frames)


def test_raw_camera_encodings_bayer_and_yuv422_become_rgb():
    yy, xx = np.mgrid[0:16, 0:20]
    rgb = np.dstack([xx * 10, yy * 12, 200 - xx * 5]).astype(np.uint8)  # smooth, so demosaicing is near exact
    mosaic = np.zeros((16, 20), np.uint8)  # RGGB: R at (0,0), G at (0,1) and (1,0), B at (1,1)
    mosaic[0::2, 0::2], mosaic[0::2, 1::2] = rgb[0::2, 0::2, 0], rgb[0::2, 1::2, 1]
    mosaic[1::2, 0::2], mosaic[1::2, 1::2] = rgb[1::2, 0::2, 1], rgb[1::2, 1::2, 2]
    got = image_array(image_msg(ROS2, 1.0, mosaic, "bayer_rggb8"), IMG, colour=True)
    inner = (slice(2, -2), slice(2, -2))  # OpenCV's demosaic leaves a border
    assert got.shape == rgb.shape and np.abs(got[inner].astype(int) - rgb[inner]).max() <= 6
    luma = (40 + xx * 8).astype(np.uint8)  # a grey ramp: chroma 128 everywhere
    uyvy = np.dstack([np.full_like(luma, 128), luma])  # U Y V Y: the chroma byte first in each pixel's pair
    yuy2 = np.dstack([luma, np.full_like(luma, 128)])  # Y U Y V
    for packed, encoding in ((uyvy, "yuv422"), (yuy2, "yuv422_yuy2")):
        got = image_array(image_msg(ROS2, 1.0, packed, encoding), IMG, colour=True).astype(int)
        assert np.abs(got - got[:, :, :1]).max() <= 1  # grey: the layout was read right
        assert (np.diff(got[:, :, 0], axis=1) > 0).all()  # and the luma carried over, brighter to the right


def test_an_arm_camera_moving_on_tf_gets_each_frames_transform(demo, tmp_path):
    truth = demo.calibration
    A = np.eye(4)
    A[:3, 3] = [0.2, 0.0, 0.5]  # base_link -> lidar, static
    arm = []
    for k in range(3):  # base_link -> camera_optical, the arm turning 5 deg a frame
        T = A @ np.linalg.inv(truth.T_lidar_to_cam)
        turn = np.eye(4)
        turn[:3, :3] = axis_angle_to_matrix(np.array([0.0, 0.0, np.radians(5.0 * k)]))
        arm.append(turn @ T)
    rgb, pts = np.zeros((480, 640, 3), np.uint8), np.zeros((10, 4), np.float32)
    msgs = [("/tf_static", "tf2_msgs/msg/TFMessage", 0.5, tf_msg(0.5, [("base_link", "lidar", A)])),
            ("/camera/camera_info", "sensor_msgs/msg/CameraInfo", 0.5,
             camera_info_msg(0.5, truth.K_rgb, truth.rgb_size, "camera_optical"))]
    for k in range(3):
        t = 1.0 + 0.1 * k
        msgs += [("/tf", "tf2_msgs/msg/TFMessage", t - 0.01, tf_msg(t - 0.01, [("base_link", "camera_optical", arm[k])])),
                 ("/camera/image_raw", IMG, t, image_msg(ROS2, t, rgb, "rgb8")),
                 ("/lidar/points", PC2, t, cloud_msg(ROS2, t, pts))]
    source = BagSource(write_bag(tmp_path / "arm", msgs), (Modality.RGB, Modality.LIDAR))
    assert any("followed frame by frame" in n and "camera_optical" in n for n in source.notes)
    np.testing.assert_allclose(source.calibration.T_lidar_to_cam, np.linalg.inv(arm[0]) @ A, atol=1e-9)
    for _ in range(2):  # a second pass starts from the first transforms again
        frames = list(source)
        for k, frame in enumerate(frames):
            np.testing.assert_allclose(frame.T_lidar_to_cam, np.linalg.inv(arm[k]) @ A, atol=1e-9)
    static = BagSource(write_bag(tmp_path / "static", rig_messages(truth, 0.0) + msgs[2:4]), (Modality.RGB,))
    assert all(f.T_lidar_to_cam is None for f in static)  # nothing moves: the calibration's transform stands


def test_bag_info_shows_what_edgemesh_run_will_read(demo, tmp_path, capsys):
    from edgemesh.cli.main import main

    assert main(["bag", "from-recording", DEMO, str(tmp_path / "demo"), "--frames", "3"]) == 0
    capsys.readouterr()
    assert main(["bag", "info", str(tmp_path / "demo")]) == 0
    out = capsys.readouterr().out
    assert "/camera/camera_info  sensor_msgs/msg/CameraInfo  3 messages" in out and "/tf_static" in out
    assert "rgb: /camera/image_raw, 3 messages" in out and "frames: 3, one per rgb message" in out
    assert "rgb K yes, ir K yes, T_lidar_to_cam yes, T_rgb_to_ir yes" in out
    assert main(["bag", "from-recording", DEMO, str(tmp_path / "demo")]) == 2  # never over an existing bag
    assert "exists; expected a new path" in capsys.readouterr().err
    assert main(["bag", "from-recording", DEMO, str(tmp_path / "r1.bag"), "--frames", "2", "--ros1"]) == 0
    assert main(["bag", "info", str(tmp_path / "r1.bag")]) == 2  # a ROS 1 bag carries no rig: named
    assert "give the rig's calibration.yaml (--calibration)" in capsys.readouterr().err
    assert main(["bag", "info", str(tmp_path / "r1.bag"), "--calibration", CALIB]) == 0


def test_header_stamps_on_another_clock_than_the_bag_still_sync(tmp_path):
    """Drivers stamping with the sensor's own clock (here 1,000 s behind the recorder's): the frame waits for
    the other sensor by the bag's clock, so nothing is left out for clock skew."""
    rgb, pts = np.zeros((4, 6, 3), np.uint8), np.zeros((3, 4), np.float32)
    msgs = []
    for k in range(3):
        stamp, received = 5.0 + 0.1 * k, 1005.0 + 0.1 * k
        msgs += [("/cam", IMG, received, image_msg(ROS2, stamp, rgb, "rgb8")),
                 ("/points", PC2, received + 0.03, cloud_msg(ROS2, stamp + 0.01, pts))]
    frames = list(BagSource(write_bag(tmp_path / "b", msgs), (Modality.RGB, Modality.LIDAR), CALIB))
    assert [f.timestamp_s for f in frames] == pytest.approx([5.0, 5.1, 5.2])
    assert all(f.lidar_points is not None and f.source_skips == () for f in frames)


def test_a_lidar_only_run_still_takes_the_cameras_calibration_from_the_bag(demo, tmp_path):
    bag = recording_bag(demo, tmp_path / "demo", 2, rig=demo.calibration)
    source = BagSource(bag, (Modality.LIDAR,))
    assert Modality.RGB not in source.topics  # not read ...
    np.testing.assert_allclose(source.calibration.K_rgb, demo.calibration.K_rgb)  # ... but calibrated
    np.testing.assert_allclose(source.calibration.T_lidar_to_cam, demo.calibration.T_lidar_to_cam, atol=1e-9)
    assert all(f.rgb is None and f.lidar_points is not None for f in source)
