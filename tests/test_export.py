"""`edgemesh export`: a small model trained for seconds, exported, held to torch and to FP32.

The builders here (`trained_run`, `exported_dir`) are shared with test_export_*.py through a
module-level cache, so the model is trained and exported once per test session.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import pytest

from edgemesh.body import load_body_model
from edgemesh.modality import all_subsets, subset_name
from edgemesh.runtime.manifest import METADATA_KEY, embedded_metadata, load_manifest, read_embedded, verify_graph
from model_shards import make_samples, write_body_model, write_shards

# A small override of the tiny size: 32x32 crops (4 tokens per modality), dim 64, depth 1.
SMALL_MODEL = dict(size="tiny", crop_hw=[32, 32], patch=16, dim=64, depth=1, heads=2, head_dim=64,
                   head_depth=1, head_heads=2, head_dim_head=32, head_mlp_dim=128)
HELD_OUT = 64  # test-split samples, every sensor available: 32 calibrate + 32 score
CALIBRATION = 32
INT8_BOUND_MM = 5.0  # INT8 vs FP32 MPJPE this test accepts on held-out crops (export refuses a median > 10 mm)
FAST_LATENCY = dict(latency_warmup=1, latency_repeats=3)  # latency is timed, but briefly
_CACHE: dict[str, object] = {}


def write_heldout(folder: Path, body, n: int, seed: int) -> None:
    """A `test` split with every sensor available (so every subset can calibrate)."""
    samples = make_samples(body, n, seed)
    samples["available"][:] = True
    (folder / "test").mkdir(parents=True, exist_ok=True)
    np.savez_compressed(folder / "test" / "shard_0000.npz", **samples)


def trained_run(root: Path) -> dict[str, Path]:
    """Train SMALL_MODEL for two short epochs; returns paths of ckpt, body model, samples."""
    if "run" in _CACHE:
        return _CACHE["run"]
    from edgemesh_export.train.config import TrainConfig
    from edgemesh_export.train.loop import train

    body = write_body_model(root / "body.npz")
    samples = write_shards(root / "samples", body, {"train": 32, "val": 16, "test": 8}, per_shard=32)
    write_heldout(samples, body, HELD_OUT, seed=99)
    cfg = TrainConfig(data_dir=str(samples), model=SMALL_MODEL, phase1_epochs=1, phase2_epochs=1, batch_size=16,
                      warmup_steps=1, body_model=str(root / "body.npz"), max_val_samples=16)
    ckpt = train(cfg, root / "run")
    _CACHE["run"] = {"ckpt": ckpt, "body": root / "body.npz", "samples": samples, "root": root}
    return _CACHE["run"]


def export_options(run: dict[str, Path], out: Path, **overrides):
    from edgemesh_export.exporter.options import ExportLimits, ExportOptions

    kw = dict(checkpoint=run["ckpt"], out_dir=out, int8=True, calibration=str(run["samples"]),
              calibration_count=CALIBRATION, body_model=run["body"], limits=ExportLimits(**FAST_LATENCY))
    kw.update(overrides)
    return ExportOptions(**kw)


def exported_dir(tmp_path_factory) -> Path:
    """All seven subsets, FP32 and INT8, exported once."""
    if "export" not in _CACHE:
        from edgemesh_export.exporter.export import export_checkpoint

        run = trained_run(tmp_path_factory.mktemp("export_run"))
        _CACHE["export"] = export_checkpoint(export_options(run, run["root"] / "onnx"), command="pytest")
    return _CACHE["export"]


@pytest.fixture(scope="session")
def export_dir(tmp_path_factory) -> Path:
    return exported_dir(tmp_path_factory)


@pytest.fixture(scope="session")
def run_paths(tmp_path_factory) -> dict[str, Path]:
    exported_dir(tmp_path_factory)
    return _CACHE["run"]


def test_seven_graphs_per_precision_and_nothing_partial(export_dir):
    manifest = load_manifest(export_dir)
    for precision in ("fp32", "int8"):
        assert [subset_name(s) for s in manifest.subsets("mesh", precision)] == [subset_name(s) for s in all_subsets()]
    files = sorted(["manifest.yaml", "weights.bin", *(g.file for g in manifest.graphs)])
    assert sorted(p.name for p in export_dir.iterdir()) == files
    assert not [p for p in export_dir.parent.iterdir() if ".partial-" in p.name or ".old-" in p.name]


def test_fp32_graphs_match_torch(export_dir, run_paths):
    from edgemesh_export.exporter.crops import generated_crops, subset_feed
    from edgemesh_export.exporter.source import load_source
    from edgemesh_export.exporter.wrapper import torch_runner

    source = load_source(run_paths["ckpt"], run_paths["body"])
    crops = generated_crops(5, (32, 32), source.normalisation, seed=7)  # batch 5: not the traced batch 2
    manifest = load_manifest(export_dir)
    for entry in (g for g in manifest.graphs if g.precision == "fp32"):
        sess = ort.InferenceSession(str(export_dir / entry.file), providers=["CPUExecutionProvider"])
        assert [i.name for i in sess.get_inputs()] == [m.value for m in entry.subset]
        assert [i.shape[0] for i in sess.get_inputs()] == ["batch"] * len(entry.subset)
        feed = subset_feed(crops, entry.subset)
        got = dict(zip([o.name for o in sess.get_outputs()], sess.run(None, feed)))
        want = torch_runner(source.model, entry.subset)(feed)
        assert got["pred_rotmat"].shape == (5, 24, 3, 3) and got["confidences"].shape == (5, 3)
        for key in ("pred_rotmat", "pred_betas", "pred_cam", "confidences"):
            np.testing.assert_allclose(got[key], want[key], atol=1e-4, rtol=0, err_msg=f"{entry.name} {key}")
        assert entry.extra["parity"]["max_abs_rotmat"] <= 1e-4 and entry.extra["parity"]["batches"] == [1, 8]


def test_every_graph_is_simplified_and_still_matches_its_manifest(export_dir):
    manifest = load_manifest(export_dir)
    for entry in manifest.graphs:
        info = entry.extra["simplified"]
        assert info["tool"] == "onnxslim" and 0 < info["nodes_after"] < info["nodes_before"], entry.name
        assert len(onnx.load(str(export_dir / entry.file), load_external_data=False).graph.node) == info["nodes_after"]
    assert "onnxslim" in manifest.raw["created_by"]


def test_absent_modalities_get_zero_confidence(export_dir):
    manifest = load_manifest(export_dir)
    entry = manifest.find("mesh", all_subsets()[3], "fp32")  # rgb+lidar
    sess = ort.InferenceSession(str(export_dir / entry.file), providers=["CPUExecutionProvider"])
    rng = np.random.default_rng(0)
    feed = {m.value: rng.standard_normal((3, s.shape[1], 32, 32)).astype(np.float32)
            for m, s in zip(entry.subset, entry.inputs)}
    conf = sess.run(["confidences"], feed)[0]
    assert np.all(conf[:, 2] == 0) and np.all(conf[:, :2] > 0)


def test_int8_graphs_run_within_bound_and_differ_from_fp32(export_dir):
    manifest = load_manifest(export_dir)
    for entry in (g for g in manifest.graphs if g.precision == "int8"):
        acc = entry.extra["accuracy"]
        assert acc["samples"] == HELD_OUT - CALIBRATION
        assert 0.0 <= acc["mpjpe_vs_fp32_mm"] <= INT8_BOUND_MM, entry.name
        assert 0.0 <= acc["pa_mpjpe_vs_fp32_mm"] <= acc["mpjpe_vs_fp32_mm"] + 1e-6
        assert "mpjpe_delta_mm" in acc and entry.extra["quantisation"]["calibration_samples"] == CALIBRATION
        assert acc["max_abs_rotmat_vs_fp32"] > 0.0  # really quantised, not a copy of the FP32 graph
        lat = entry.extra["latency_ms"]
        assert lat["batch_1"] > 0 and lat["batch_4"] > 0 and lat["cpu_1thread_batch_4"] > 0
        assert set(lat["speedup_vs_fp32"]) >= {"batch_1", "batch_4", "cpu_1thread_batch_1"}
        assert lat["meets_goal_cpu_1thread"] == all(lat["speedup_vs_fp32"][f"cpu_1thread_batch_{b}"] >= 1.8
                                                    for b in (1, 4))


def test_int8_default_quantises_the_conv_stem_and_the_linear_layers_only(export_dir):
    """static_full: Q/DQ feeds only the patch-embedding convs and the blocks' and head's MatMuls (float out)."""
    model = onnx.load(str(export_dir / "mesh_rgb+lidar+ir_int8.onnx"))
    consumers = {}
    for node in model.graph.node:
        for name in node.input:
            consumers.setdefault(name, []).append(node)
    dq = {n.output[0]: n for n in model.graph.node if n.op_type == "DequantizeLinear"}
    assert dq
    for out in dq:
        for node in consumers[out]:  # Shape: the crop's batch size, read after its Q/DQ pair
            assert node.op_type == "Shape" or node.name.startswith(("/model/embed/", "/model/blocks.", "/model/head/")), \
                node.name
    convs = [n for n in model.graph.node if n.op_type == "Conv" and n.input[0] in dq and n.input[1] in dq]
    assert convs and all(n.name.startswith("/model/embed/") for n in convs)
    assert all(dq[n.input[0]].input[2] for n in convs)  # a zero point: U8 activations
    matmuls = [n for n in model.graph.node if n.op_type == "MatMul" and n.input[0] in dq and n.input[1] in dq]
    assert matmuls and all(n.name.startswith(("/model/blocks.", "/model/head/")) for n in matmuls)
    assert not any(n.op_type == "QuantizeLinear" and n.input[0] in {m.output[0] for m in matmuls}
                   for n in model.graph.node)  # MatMul outputs stay float
    assert not any(n.input[0] in dq for n in model.graph.node if "/head/dec" in n.name)  # read-outs float
    assert not any(n.op_type in ("MatMulInteger", "DynamicQuantizeLinear") for n in model.graph.node)  # no dynamic
    assert "Softmax" in {n.op_type for n in model.graph.node}  # attention scores stay float
    entry = load_manifest(export_dir).find("mesh", all_subsets()[-1], "int8")
    assert entry.extra["quantisation"]["mode"] == "static_full"
    assert entry.extra["quantisation"]["quantised_nodes"] == len(convs) + len(matmuls)


def test_graphs_share_one_deduplicated_weights_file(export_dir):
    from edgemesh.runtime.manifest import sha256_file

    manifest = load_manifest(export_dir)
    blob = export_dir / "weights.bin"
    assert manifest.weights == {"files": [{"file": "weights.bin", "sha256": sha256_file(blob), "bytes": blob.stat().st_size}]}
    inline = 0
    for entry in manifest.graphs:
        model = onnx.load(str(export_dir / entry.file), load_external_data=False)
        external = [t for t in model.graph.initializer if t.data_location == onnx.TensorProto.EXTERNAL]
        assert external and all(e.value == "weights.bin" for t in external for e in t.external_data
                                if e.key == "location")
        inline += onnx.load(str(export_dir / entry.file)).ByteSize()  # with the external data read back
    assert blob.stat().st_size < inline / 5  # 14 graphs, one copy of the shared tensors


def test_manifest_facts_embedded_in_every_graph(export_dir, run_paths):
    from edgemesh.runtime.manifest import sha256_file

    manifest = load_manifest(export_dir)
    assert manifest.crop["height"] == 32 and manifest.crop["width"] == 32 and manifest.opset == 17
    assert manifest.source_checkpoint["sha256"] == sha256_file(run_paths["ckpt"])
    assert manifest.body_model["identity"] == load_body_model(run_paths["body"]).identity
    for entry in manifest.graphs:
        embedded = read_embedded(export_dir / entry.file)
        assert embedded == embedded_metadata(entry, manifest.raw)
        assert verify_graph(manifest, entry, embedded) == export_dir / entry.file
        assert entry.inputs[0].shape[0] == "batch" and entry.inputs[0].dtype == "float32"
        assert list(entry.outputs) == ["pred_rotmat", "pred_betas", "pred_cam", "confidences"]
        raw = onnx.load(str(export_dir / entry.file))
        assert any(p.key == METADATA_KEY for p in raw.metadata_props)


def test_cli_parser_imports_nothing_heavy():
    code = ("import sys, argparse; import edgemesh_export.cli.export as e; "
            "e.add_parser(argparse.ArgumentParser().add_subparsers()); "
            "heavy = [m for m in ('torch', 'onnx', 'onnxruntime', 'tqdm') if m in sys.modules]; "
            "assert not heavy, heavy")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_runtime_graph_pool_imports_no_torch():
    code = ("import sys; import edgemesh.runtime.graphs, edgemesh.runtime.manifest; "
            "assert not [m for m in ('torch', 'onnx', 'edgemesh_export') if m in sys.modules]")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_shared_weights_are_split_into_files_under_the_cap(tmp_path, monkeypatch):
    """Past MAX_SHARD_BYTES the shared weights go on in weights_1.bin, ...: every graph still reproduces its
    inline outputs (pack_weights checks that), each file is listed with its hash, and the runtime loads them."""
    from edgemesh.runtime.graphs import GraphPool
    from edgemesh.runtime.manifest import sha256_file
    from edgemesh.modality import parse_subset
    from edgemesh_export.exporter import pack
    from edgemesh_export.exporter.export import export_checkpoint

    run = trained_run(tmp_path)
    monkeypatch.setattr(pack, "MAX_SHARD_BYTES", 256 * 1024)  # above the largest tensor
    opts = export_options(run, tmp_path / "onnx", subsets=(parse_subset("rgb"),), int8=False, calibration=None,
                          calibration_count=None)
    out = export_checkpoint(opts, command="pytest")
    manifest = load_manifest(out)
    files = manifest.weights["files"]
    assert len(files) > 1 and [f["file"] for f in files][:2] == ["weights.bin", "weights_1.bin"]
    for f in files:
        assert (out / f["file"]).stat().st_size == f["bytes"] <= 256 * 1024 and sha256_file(out / f["file"]) == f["sha256"]
    GraphPool(out).graph("rgb", "fp32")  # every file hashed and the graph loaded from them
