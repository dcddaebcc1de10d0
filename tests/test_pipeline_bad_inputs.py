"""Bad input never stops the loop: each kind becomes a skip record, the frames after it are
processed as before, and the frame budget's actions are reported."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import onnx
import pytest
from onnx import TensorProto, helper

from edgemesh.errors import InputError, ManifestError
from edgemesh.modality import Modality
from edgemesh.runtime import pipeline as pipeline_module
from edgemesh.runtime.budget import BudgetParams
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.pipeline import Pipeline
from pipeline_fixtures import fallback_config, match_ground_truth, replay_index, replayed


def make(recording, graphs, config=None, calibration=None) -> Pipeline:
    return Pipeline(config or fallback_config(), calibration or recording.calibration, graphs[0], body_model=graphs[1])


def _records(result, sensor):
    return [s for s in result.skip_records if s.sensor is sensor]


BAD_INPUTS = {
    # name: (change to a good frame, sensor of the record, words in its reason)
    "nan cloud": (lambda f: dataclasses.replace(f, lidar_points=np.full_like(f.lidar_points, np.nan)),
                  Modality.LIDAR, "non-finite"),
    "float rgb": (lambda f: dataclasses.replace(f, rgb=f.rgb.astype(np.float32)), Modality.RGB, "wrong dtype"),
    "3-channel ir": (lambda f: dataclasses.replace(f, ir=np.repeat(f.ir[..., None], 3, axis=2)), Modality.IR,
                     "wrong shape"),
    "5-column cloud": (lambda f: dataclasses.replace(f, lidar_points=np.zeros((10, 5), np.float32)), Modality.LIDAR,
                       "wrong shape"),
    "small rgb": (lambda f: dataclasses.replace(f, rgb=f.rgb[:100, :100].copy()), Modality.RGB,
                  "differs from the calibration"),
    "rgb not an array": (lambda f: dataclasses.replace(f, rgb="frame.png"), Modality.RGB, "expected a numpy array"),
    "stale ir": (lambda f: dataclasses.replace(f, sensor_timestamps_s={**f.sensor_timestamps_s,
                                                                       Modality.IR: f.sensor_timestamps_s[Modality.IR] + 0.5}),
                 Modality.IR, "stale"),
}


def test_each_bad_input_becomes_a_skip_record_and_the_loop_goes_on(recording, graphs):
    p = make(recording, graphs)
    frames = replayed(recording, 4 + 2 * len(BAD_INPUTS) + 2)

    def track_ids(result, k: int) -> dict[int, int]:
        found = match_ground_truth(result.persons, recording.ground_truth(replay_index(k, len(recording)))["people"])
        return {g: person.track_id for g, person in found.items()}

    for k in range(4):
        result = p.process(frames[k])
    ids_before = track_ids(result, 3)
    assert sorted(ids_before) == [0, 1]
    k = 4
    for name, (change, sensor, words) in BAD_INPUTS.items():
        bad = p.process(change(frames[k]))
        records = _records(bad, sensor)
        assert len(records) == 1 and words in records[0].reason and records[0].stage == "validate", (name, bad.skip_records)
        assert not bad.skipped and sensor not in bad.modalities_present, name  # the other sensors carry on
        good = p.process(frames[k + 1])
        assert good.skip_records == () and len(good.persons) >= 2, name
        k += 2
    back = p.process(dataclasses.replace(frames[k], sensor_timestamps_s={m: t - 1.0 for m, t in
                                                                         frames[k].sensor_timestamps_s.items()}))
    assert back.skipped and "not after the previous frame" in back.skip_records[-1].reason
    empty = p.process(dataclasses.replace(frames[k], rgb=None, lidar_points=None, ir=None))
    assert empty.skipped and empty.skip_records[-1].sensor is None
    wrong = p.process("frame.png")
    assert wrong.skipped and "expected a SensorFrame" in wrong.skip_records[0].reason
    assert track_ids(p.process(frames[k + 1]), k + 1) == ids_before  # the same people, the same ids
    reasons = p.finish().run["skip_reasons"]
    assert any("non-finite" in r for r in reasons) and any("stale" in r for r in reasons)


def test_missing_calibration_parts_drop_those_sensors(recording, graphs, tmp_path):
    calib = recording.calibration
    partial = Calibration(K_rgb=calib.K_rgb, rgb_size=calib.rgb_size)  # no LiDAR transform, no IR camera
    p = make(recording, graphs, calibration=partial)
    for frame in list(recording)[:3]:
        result = p.process(frame)
        assert "no LiDAR->camera transform" in _records(result, Modality.LIDAR)[0].reason
        assert "no intrinsics" in _records(result, Modality.IR)[0].reason
        assert result.modalities_present == (Modality.RGB,) and not result.skipped
    with pytest.raises(InputError, match="expected a YAML file"):
        make(recording, graphs, calibration=tmp_path / "calibration.yaml")


def broken_detector(path: Path) -> Path:
    """An ONNX detector that breaks the output contract: boxes (2, 3) instead of (N, 4)."""
    image = helper.make_tensor_value_info("image", TensorProto.FLOAT, [1, 3, 64, 64])
    boxes = helper.make_tensor_value_info("boxes", TensorProto.FLOAT, [2, 3])
    scores = helper.make_tensor_value_info("scores", TensorProto.FLOAT, [2])
    nodes = [
        helper.make_node("ReduceMean", ["image"], ["m"], keepdims=0),
        helper.make_node("Constant", [], ["b"], value=helper.make_tensor("b", TensorProto.FLOAT, [2, 3], [0.0] * 6)),
        helper.make_node("Add", ["b", "m"], ["boxes"]),
        helper.make_node("Constant", [], ["scores"], value=helper.make_tensor("s", TensorProto.FLOAT, [2], [0.9, 0.8])),
    ]
    graph = helper.make_graph(nodes, "broken", [image], [boxes, scores])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    onnx.checker.check_model(model)
    onnx.save(model, path)
    return path


def test_a_failing_detector_leaves_a_record_and_the_fallbacks_stand_in(recording, graphs, tmp_path):
    config = load_runtime_config("cpu-2core")
    onnx_params = dataclasses.replace(config.detector.onnx, model_path=str(broken_detector(tmp_path / "det.onnx")))
    detector = dataclasses.replace(config.detector, kind="onnx", fallbacks=("lidar_cluster", "ir_warm"), onnx=onnx_params,
                                   fallbacks_between_primary=True)
    p = make(recording, graphs, config=dataclasses.replace(config, detector=detector))
    assert p.detection.primary == "onnx" and p.notes == []
    results = [p.process(f) for f in recording]
    for r in results:
        (record,) = r.skip_records
        assert record.stage == "detect" and record.sensor is Modality.RGB and "expected boxes (N, 4)" in record.reason
    assert len(results[-1].persons) >= 2  # LiDAR clusters and IR warm regions found them


def test_missing_bundled_graphs_say_how_to_make_them(recording, monkeypatch, tmp_path):
    monkeypatch.setattr(pipeline_module, "DEFAULT_MODELS_DIR", tmp_path / "default")
    with pytest.raises(ManifestError, match="edgemesh export"):
        Pipeline("cpu-2core", recording.calibration)


def test_a_body_model_other_than_the_graphs_is_refused(recording, graphs):
    with pytest.raises(ManifestError, match="differs from the one the graphs were trained with"):
        Pipeline("cpu-2core", recording.calibration, graphs[0])  # the bundled body, not the export's


@pytest.mark.parametrize("policy", ["drop_frames", "drop_modality", "detect_less_often"])
def test_frames_over_budget_are_reported_with_the_policy_action(recording, graphs, policy):
    config = fallback_config()
    budget = BudgetParams(frame_budget_ms=1.0, over_budget_policy=policy, overrun_frames=1)
    p = make(recording, graphs, config=dataclasses.replace(config, budget=budget))
    results = [p.process(f) for f in recording]
    actions = [a.action for r in results for a in r.budget_actions]
    assert "over_budget" in actions
    if policy == "drop_frames":
        assert "skip_frames" in actions
        assert any(r.skipped and r.skip_records[0].stage == "budget" for r in results)
    elif policy == "drop_modality":
        assert "drop_modality" in actions
        dropped = [s for r in results for s in r.skip_records if s.stage == "budget"]
        assert dropped and dropped[0].sensor is Modality.IR
        assert Modality.IR not in results[-1].modalities_present
    else:
        assert "detect_every_n" in actions and p.governor.detect_every_n > 1
