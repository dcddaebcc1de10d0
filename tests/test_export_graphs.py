"""Runtime GraphPool over an export folder: verified sessions, cached across subset switches."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import onnxruntime as ort
import pytest

from edgemesh.errors import ConfigError, InputError, ManifestError
from edgemesh.modality import Modality
from edgemesh.runtime.graphs import GraphPool
from test_export import exported_dir

CHANNELS = {"rgb": 3, "lidar": 2, "ir": 1}


@pytest.fixture(scope="module")
def export_dir(tmp_path_factory) -> Path:
    return exported_dir(tmp_path_factory)


def _crops(subset: str, batch: int, seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {m: rng.standard_normal((batch, CHANNELS[m], 32, 32)).astype(np.float32) for m in subset.split("+")}


def test_run_matches_a_plain_session(export_dir):
    pool = GraphPool(export_dir, providers=["CPUExecutionProvider"], intra_op_threads=1)
    crops = _crops("rgb+ir", 3)
    out = pool.run("rgb+ir", "fp32", crops)
    plain = ort.InferenceSession(str(export_dir / "mesh_rgb+ir_fp32.onnx"), providers=["CPUExecutionProvider"])
    want = plain.run(None, crops)
    assert list(out) == ["pred_rotmat", "pred_betas", "pred_cam", "confidences"]
    for got, ref in zip(out.values(), want):
        np.testing.assert_array_equal(got, ref)
    assert out["pred_rotmat"].shape == (3, 24, 3, 3)


def test_switching_subsets_reuses_sessions(export_dir):
    pool = GraphPool(export_dir)
    # (subset as the caller names it, precision, the crops it feeds)
    calls = [("rgb", "fp32", "rgb"), ("rgb", "int8", "rgb"), ("rgb+lidar", "fp32", "rgb+lidar"),
             ("rgb", "fp32", "rgb"), (("lidar", "rgb"), "fp32", "rgb+lidar"), ((Modality.RGB,), "int8", "rgb")]
    first_session = {}
    for subset, precision, fed in calls:
        pool.run(subset, precision, _crops(fed, 2))
        loaded = pool.graph(subset, precision)
        assert first_session.setdefault(loaded.entry.name, loaded.session) is loaded.session
    assert pool.sessions_created == 3
    assert sorted(pool.loaded) == ["mesh-rgb+lidar-fp32", "mesh-rgb-fp32", "mesh-rgb-int8"]


def test_preload_creates_every_session_at_start(export_dir):
    pool = GraphPool(export_dir, preload=True)
    assert pool.sessions_created == 14
    # Loaded two at a time, listed in the manifest's order.
    assert pool.loaded == [g.name for g in pool.manifest.graphs if g.task == "mesh"]
    pool.preload([("rgb", "fp32"), (("ir", "lidar"), "int8")])  # already there: nothing is rebuilt
    assert pool.sessions_created == 14
    pool.run("lidar+ir", "int8", _crops("lidar+ir", 1))
    assert pool.sessions_created == 14
    int8_only = GraphPool(export_dir, preload=True, precisions=("int8",))
    assert int8_only.sessions_created == 7 and all(n.endswith("-int8") for n in int8_only.loaded)
    with pytest.raises(ConfigError, match=r"precision: expected one of \('int8',\)"):
        int8_only.run("rgb", "fp32", _crops("rgb", 1))


def test_bad_crops_are_refused_with_what_was_expected(export_dir):
    pool = GraphPool(export_dir)
    good = _crops("rgb+lidar", 2)
    with pytest.raises(InputError, match=r"expected crops \['rgb', 'lidar'\], got \['rgb'\]"):
        pool.run("rgb+lidar", "fp32", {"rgb": good["rgb"]})
    with pytest.raises(InputError, match="rgb: expected a float32 array, got float64"):
        pool.run("rgb+lidar", "fp32", {**good, "rgb": good["rgb"].astype(np.float64)})
    with pytest.raises(InputError, match=r"lidar: expected shape \('batch', 2, 32, 32\), got \(2, 1, 32, 32\)"):
        pool.run("rgb+lidar", "fp32", {**good, "lidar": good["lidar"][:, :1]})
    with pytest.raises(InputError, match="lidar: expected batch 2 like the other crops, got 1"):
        pool.run("rgb+lidar", "fp32", {**good, "lidar": good["lidar"][:1]})
    with pytest.raises(ConfigError, match="precision: expected one of"):
        pool.run("rgb", "fp16", _crops("rgb", 1))
    with pytest.raises(ValueError, match="unknown modality 'sonar'"):
        pool.run("rgb+sonar", "fp32", _crops("rgb", 1))


def test_missing_graph_and_providers_are_named(export_dir, tmp_path):
    with pytest.raises(ConfigError, match="none of \\['NoSuchExecutionProvider'\\] is available"):
        GraphPool(export_dir, providers=["NoSuchExecutionProvider"])
    pool = GraphPool(export_dir, providers=["NoSuchExecutionProvider", "CPUExecutionProvider"])
    assert pool.providers == ["CPUExecutionProvider"]
    with pytest.raises(ManifestError, match="no .*manifest.yaml in"):
        GraphPool(tmp_path)
