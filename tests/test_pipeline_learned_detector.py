"""The learned multimodal detector (issue 9) as the pipeline's primary: its export is found,
the subset of the frame's sensors runs every N frames, the fallbacks in between."""

from __future__ import annotations

import dataclasses

import pytest

from detector_fixtures import tiny_data, tiny_export
from edgemesh.modality import Modality
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.pipeline import Pipeline
from edgemesh.runtime.sources import RecordingSource
from pipeline_fixtures import models, rendered_recording


@pytest.fixture(scope="module")
def detector_export(tmp_path_factory):
    root = tmp_path_factory.mktemp("learned")
    return tiny_export(tiny_data(root / "data"), root / "run", root / "onnx", subsets="rgb,rgb+lidar+ir")


def test_the_learned_detector_runs_on_the_sensors_present_every_n_frames(tmp_path_factory, detector_export):
    recording = RecordingSource(rendered_recording(tmp_path_factory))
    export, body = models(tmp_path_factory)
    config = load_runtime_config("cpu-2core")  # made every 3rd frame, kind onnx with LiDAR/IR fallbacks between
    config = dataclasses.replace(config, detector=dataclasses.replace(
        config.detector, kind="onnx", fallbacks=("lidar_cluster", "ir_warm"), fallbacks_between_primary=True,
        detect_every_n_frames=3, learned_models_dir=str(detector_export)))
    p = Pipeline(config, recording.calibration, export, body_model=body)
    assert p.detection.primary == "onnx" and p.notes == []
    learned = p.detection.detectors["onnx"]
    frames = list(recording)
    no_lidar = dataclasses.replace(frames[3], lidar_points=None, sensor_timestamps_s={
        m: t for m, t in frames[3].sensor_timestamps_s.items() if m is not Modality.LIDAR})
    assert learned.choose(frames[0]) == (Modality.RGB, Modality.LIDAR, Modality.IR)
    assert learned.choose(no_lidar) == (Modality.RGB,)  # rgb+ir was not exported: the largest inside
    ran = []
    for k, frame in enumerate(frames[:3] + [no_lidar] + frames[4:]):
        result = p.process(frame)
        assert result.skip_records == () and not result.skipped, k
        ran.append(result.detectors)
    assert ran == [("onnx",), ("lidar_cluster", "ir_warm"), ("lidar_cluster", "ir_warm"), ("onnx",),
                   ("lidar_cluster", "ir_warm"), ("lidar_cluster", "ir_warm")]
    precision = config.detector.learned_precision or config.inference.precision
    assert {f"detector-rgb+lidar+ir-{precision}", f"detector-rgb-{precision}"} == set(learned.detector.pool.loaded)


@pytest.mark.parametrize("precision, threads", [("int8", 1), ("fp32", None)])
def test_the_learned_detector_takes_its_own_precision_and_threads(tmp_path_factory, detector_export, precision,
                                                                  threads):
    recording = RecordingSource(rendered_recording(tmp_path_factory))
    export, body = models(tmp_path_factory)
    config = load_runtime_config("cpu-2core")
    config = dataclasses.replace(config, detector=dataclasses.replace(
        config.detector, kind="onnx", learned_models_dir=str(detector_export), learned_precision=precision,
        learned_intra_op_threads=threads))
    p = Pipeline(config, recording.calibration, export, body_model=body)
    learned = p.detection.detectors["onnx"]
    assert p.process(recording[0]).detectors == ("onnx",)
    assert set(learned.detector.pool.loaded) == {f"detector-rgb+lidar+ir-{precision}"}
    assert learned.detector.pool.intra_op_threads == (threads or config.inference.intra_op_threads)
