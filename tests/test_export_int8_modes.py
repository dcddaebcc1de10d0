"""INT8 modes of `edgemesh export`: static_full (default, tests/test_export.py), mixed, static QDQ and dynamic."""

from __future__ import annotations

from pathlib import Path

import onnx
import pytest

from edgemesh.modality import Modality
from edgemesh.runtime.manifest import load_manifest
from edgemesh_export.exporter.errors import ExportError
from edgemesh_export.exporter.options import parse_subsets
from test_export import INT8_BOUND_MM, export_options, trained_run


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> dict[str, Path]:
    return trained_run(tmp_path_factory.mktemp("export_run_modes"))


def test_dynamic_mode_quantises_block_and_head_matmuls_only(run, tmp_path):
    from edgemesh_export.exporter.export import export_checkpoint

    out = export_checkpoint(export_options(run, tmp_path / "dyn", int8_mode="dynamic", subsets=parse_subsets("rgb"),
                                           measure_latency=False))
    manifest = load_manifest(out)
    entry = manifest.find("mesh", (Modality.RGB,), "int8")
    q = entry.extra["quantisation"]
    assert q["mode"] == "dynamic" and q["calibration_samples"] == 0
    assert manifest.raw["calibration"]["int8_mode"] == "dynamic"
    graph = onnx.load(str(out / entry.file)).graph
    integer = [n for n in graph.node if n.op_type == "MatMulInteger"]
    assert len(integer) == q["quantised_nodes"] > 0
    assert all(n.name.startswith(("/model/blocks.", "/model/head/")) for n in integer), [n.name for n in integer]
    assert not any(n.op_type in ("QuantizeLinear", "MatMulInteger") and "/head/dec" in n.name for n in graph.node)
    readouts = [n for n in graph.node if n.name.startswith("/model/head/dec")]
    assert readouts and {n.op_type for n in readouts} <= {"Gemm", "MatMul", "Add"}  # read-outs stay float
    acc = entry.extra["accuracy"]
    assert 0.0 < acc["mpjpe_vs_fp32_mm"] <= INT8_BOUND_MM and acc["max_abs_rotmat_vs_fp32"] > 0.0


def test_static_mode_without_pre_processing_quantises_the_same_nodes(run, tmp_path):
    from edgemesh_export.exporter.export import export_checkpoint

    out = export_checkpoint(export_options(run, tmp_path / "nopre", int8_pre_process=False, int8_mode="static",
                                           subsets=parse_subsets("rgb"), measure_latency=False))
    entry = load_manifest(out).find("mesh", (Modality.RGB,), "int8")
    q = entry.extra["quantisation"]
    assert q["mode"] == "static" and q["preprocess"] == "none" and q["quantised_nodes"] == 4  # depth 1: 4 linears
    graph = onnx.load(str(out / entry.file)).graph
    dq = {n.output[0] for n in graph.node if n.op_type == "DequantizeLinear"}
    consumers = [n for n in graph.node if any(i in dq for i in n.input)]
    assert {n.op_type for n in consumers} == {"MatMul"} and len(consumers) == 4
    assert 0.0 < entry.extra["accuracy"]["mpjpe_vs_fp32_mm"] <= INT8_BOUND_MM


def test_mixed_mode_adds_the_calibrated_conv_stem_to_dynamic_matmuls(run, tmp_path):
    from edgemesh_export.exporter.export import export_checkpoint

    out = export_checkpoint(export_options(run, tmp_path / "mixed", int8_mode="mixed", subsets=parse_subsets("rgb"),
                                           measure_latency=False))
    entry = load_manifest(out).find("mesh", (Modality.RGB,), "int8")
    q = entry.extra["quantisation"]
    assert q["mode"] == "mixed" and q["quantised_convs"] > 0 and q["calibration_samples"] > 0
    graph = onnx.load(str(out / entry.file)).graph
    integer = [n for n in graph.node if n.op_type == "MatMulInteger"]
    assert len(integer) == q["quantised_nodes"] - q["quantised_convs"] > 0
    dq = {n.output[0]: n for n in graph.node if n.op_type == "DequantizeLinear"}
    convs = [n for n in graph.node if n.op_type == "Conv"]
    quantised = [n for n in convs if n.input[0] in dq and n.input[1] in dq]  # activation and weight through Q/DQ
    assert len(quantised) == q["quantised_convs"] and all(n.name.startswith("/model/embed/") for n in quantised)
    assert all(dq[n.input[0]].input[2] for n in quantised)  # a zero point: U8 activations
    assert 0.0 < entry.extra["accuracy"]["mpjpe_vs_fp32_mm"] <= INT8_BOUND_MM


def test_unknown_int8_mode_is_refused(run, tmp_path):
    with pytest.raises(ExportError, match=r"int8 mode: expected one of \('static', 'dynamic', 'mixed', 'static_full'\), "
                                          r"got 'qoperator'"):
        export_options(run, tmp_path / "o", int8_mode="qoperator")
