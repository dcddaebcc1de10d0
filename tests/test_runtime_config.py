"""Runtime configs: bundled profiles load, bad configs raise naming the key path."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import onnx
import pytest
import yaml
from onnx import TensorProto, helper

from edgemesh.detect.hog import hog_available
from edgemesh.errors import ConfigError
from edgemesh.runtime.config import (
    REPO_PROFILES_DIR, InferenceConfig, RuntimeConfig, bundled_profiles, load_runtime_config,
    resolve_providers, runtime_config_from_dict,
)
from edgemesh.runtime.schema import describe
from edgemesh.runtime.session import create_session

PROFILES = ("cpu-2core", "jetson-orin-nx", "jetson-agx-orin")


@pytest.mark.parametrize("name", PROFILES)
def test_bundled_profiles_load_by_name_and_path(name):
    by_name = load_runtime_config(name)
    by_path = load_runtime_config(REPO_PROFILES_DIR / f"{name}.yaml")
    assert by_name == by_path
    assert by_name.name == name
    providers = by_name.inference.execution_providers
    assert providers[-1] == "CPUExecutionProvider"
    if name.startswith("jetson"):
        assert providers == ("TensorrtExecutionProvider", "CUDAExecutionProvider", "CPUExecutionProvider")
        assert by_name.budget.frame_budget_ms <= 200.0  # 5 FPS or better (thesis goal 5-10 FPS)


def test_bundled_profiles_found():
    assert set(PROFILES) <= set(bundled_profiles())


def test_unknown_profile_lists_the_known_ones():
    with pytest.raises(ConfigError, match="cpu-2core"):
        load_runtime_config("no-such-profile")


def _raises(data: dict, *fragments: str) -> None:
    with pytest.raises(ConfigError) as info:
        runtime_config_from_dict(data, "test.yaml")
    message = str(info.value)
    for fragment in fragments:
        assert fragment in message, message


def test_unknown_key_names_its_path_and_suggests():
    _raises({"detector": {"lidar_cluster": {"voxel_sise_m": 0.1}}},
            "test.yaml", "detector.lidar_cluster.voxel_sise_m", "unknown key", "voxel_size_m")
    _raises({"bugdet": {}}, "bugdet", "budget")


def test_wrong_type_names_key_expected_and_got():
    _raises({"inference": {"intra_op_threads": "two"}}, "inference.intra_op_threads", "an integer", "'two'")
    _raises({"inference": {"intra_op_threads": True}}, "inference.intra_op_threads", "an integer")
    _raises({"tracker": []}, "tracker", "expected a mapping")
    _raises({"budget": {"drop_order": "ir"}}, "budget.drop_order", "a list")


def test_out_of_range_names_key_and_bound():
    _raises({"budget": {"frame_budget_ms": 0}}, "budget.frame_budget_ms", ">= 1.0", "got 0.0")
    _raises({"tracker": {"position_gain": 1.5}}, "tracker.position_gain", "<= 1.0", "1.5")
    _raises({"inputs": {"max_points": 0}}, "inputs.max_points", ">= 1")


def test_choices_and_cross_field_checks():
    _raises({"detector": {"kind": "yolo"}}, "detector.kind", "'onnx'", "'yolo'")
    _raises({"inference": {"precision": "fp16"}}, "inference.precision", "'int8'")
    _raises({"budget": {"over_budget_policy": "panic"}}, "budget.over_budget_policy", "drop_frames")
    _raises({"inference": {"execution_providers": ["CPUExecutionProvider", "TPUExecutionProvider"]}},
            "execution_providers[1]", "TensorrtExecutionProvider", "TPUExecutionProvider")
    _raises({"detector": {"lidar_cluster": {"lying_min_length_m": 3.0}}}, "detector.lidar_cluster", "lying_min_length_m")
    _raises({"detector": {"fallbacks": ["lidar_cluster", "radar"]}}, "detector", "fallbacks[1]", "'radar'")
    _raises({"budget": {"drop_order": ["ir", "sonar"]}}, "budget", "drop_order", "sonar")
    _raises({"alertness": {"strong_deg": 5.0}}, "alertness", "strong_deg")


def test_hog_refused_where_opencv_lacks_it(monkeypatch):
    import cv2

    monkeypatch.delattr(cv2, "HOGDescriptor", raising=False)  # as in OpenCV 5.x
    assert not hog_available()
    _raises({"detector": {"kind": "hog"}}, "detector", "HOGDescriptor")
    _raises({"detector": {"fallbacks": ["hog"]}}, "detector", "fallbacks[0]", "HOGDescriptor")


def test_bad_yaml_and_missing_file(tmp_path: Path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("inference: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_runtime_config(bad)
    with pytest.raises(ConfigError, match="none exists"):
        load_runtime_config(tmp_path / "missing.yaml")


def test_round_trip_through_yaml(tmp_path: Path):
    config = load_runtime_config("jetson-orin-nx")
    path = tmp_path / "copy.yaml"
    path.write_text(yaml.safe_dump(config.to_dict()))
    assert load_runtime_config(path) == config


def test_resolve_providers_filters_and_keeps_cpu_last():
    preferred = ("TensorrtExecutionProvider", "CUDAExecutionProvider", "CPUExecutionProvider")
    assert resolve_providers(preferred, ["CUDAExecutionProvider", "CPUExecutionProvider"]) == [
        "CUDAExecutionProvider", "CPUExecutionProvider"]
    assert resolve_providers(("CUDAExecutionProvider",), ["CPUExecutionProvider"]) == ["CPUExecutionProvider"]
    assert resolve_providers(preferred)[-1] == "CPUExecutionProvider"


def test_every_field_documented_in_code_and_readme():
    readme = (REPO_PROFILES_DIR / "README.md").read_text()
    for key, _default, doc in describe(RuntimeConfig):
        if key.startswith("alertness."):
            continue  # documented in edgemesh/alertness/motor.py, the section's own dataclass
        assert doc, f"{key} has no trade-off doc line"
        assert f"`{key}`" in readme, f"{key} missing from runtime_configs/README.md"


def test_session_uses_threads_and_resolved_providers():
    x = helper.make_tensor_value_info("x", TensorProto.FLOAT, [2])
    y = helper.make_tensor_value_info("y", TensorProto.FLOAT, [2])
    graph = helper.make_graph([helper.make_node("Relu", ["x"], ["y"])], "relu", [x], [y])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    config = InferenceConfig(execution_providers=("TensorrtExecutionProvider", "CPUExecutionProvider"), intra_op_threads=1)
    session = create_session(model.SerializeToString(), config)
    assert session.get_providers()[-1] == "CPUExecutionProvider"
    out = session.run(None, {"x": np.array([-1.0, 2.0], np.float32)})[0]
    np.testing.assert_array_equal(out, [0.0, 2.0])
    onnx.checker.check_model(model)
