"""Tampered graphs and manifests are refused (runtime and `edgemesh export --check`)."""

from __future__ import annotations

import argparse
import os
import shutil
from pathlib import Path

import pytest
import yaml

from edgemesh.errors import ManifestError
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import MANIFEST_FILE
from edgemesh_export.exporter.check import check_export_dir
from test_export import exported_dir


@pytest.fixture(scope="module")
def export_dir(tmp_path_factory) -> Path:
    return exported_dir(tmp_path_factory)


@pytest.fixture()
def copy(export_dir, tmp_path) -> Path:
    return Path(shutil.copytree(export_dir, tmp_path / "copy"))


def _edit_manifest(folder: Path, edit) -> None:
    path = folder / MANIFEST_FILE
    raw = yaml.safe_load(path.read_text())
    edit(raw)
    path.write_text(yaml.safe_dump(raw, sort_keys=False))


def _flip_byte(path: Path) -> None:
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0x01  # inside the weights: the file still parses
    path.write_bytes(bytes(data))


def test_check_passes_on_a_fresh_export(export_dir):
    report = check_export_dir(export_dir)
    assert report.ok, report.failures
    text = "\n".join(report.lines)
    assert "mesh-rgb-fp32 vs PyTorch" in text and "mesh-rgb+lidar+ir-int8 vs FP32" in text
    assert sum("ONNX checker ok" in line for line in report.lines) == 14


def test_one_changed_byte_is_refused(copy):
    _flip_byte(copy / "mesh_rgb_fp32.onnx")
    with pytest.raises(ManifestError, match=r"graph mesh-rgb-fp32: sha256 of mesh_rgb_fp32.onnx"):
        GraphPool(copy).graph("rgb", "fp32")
    with pytest.raises(ManifestError, match=r"graph mesh-rgb-fp32: sha256 of mesh_rgb_fp32.onnx"):
        GraphPool(copy, preload=True)  # the parallel preload makes the same checks
    report = check_export_dir(copy)
    assert not report.ok and any("sha256 of mesh_rgb_fp32.onnx" in f for f in report.failures)


def test_changed_shared_weights_are_refused(copy):
    _flip_byte(copy / "weights.bin")
    with pytest.raises(ManifestError, match=r"shared weights: sha256 of weights.bin"):
        GraphPool(copy).graph("rgb+ir", "int8")
    with pytest.raises(ManifestError, match=r"shared weights: sha256 of weights.bin"):
        GraphPool(copy, preload=True)
    report = check_export_dir(copy)
    assert not report.ok and all("weights.bin" in f for f in report.failures)


def test_changed_subset_in_manifest_is_refused(copy):
    def edit(raw):
        raw["graphs"][0]["subset"] = "ir"  # mesh-rgb-fp32 now claims to be the IR graph

    _edit_manifest(copy, edit)
    with pytest.raises(ManifestError, match=r"embedded metadata 'subset' is 'rgb', manifest says 'ir'"):
        GraphPool(copy).graph("ir", "fp32")
    assert not check_export_dir(copy).ok


def test_changed_crop_in_manifest_is_refused(copy):
    _edit_manifest(copy, lambda raw: raw["crop"].update(height=64))
    with pytest.raises(ManifestError, match=r"embedded 'crop' .* differs from the manifest's"):
        GraphPool(copy).graph("rgb+lidar", "int8")
    report = check_export_dir(copy)
    assert len(report.failures) == 14 and all("'crop'" in f for f in report.failures)


def test_changed_source_checkpoint_or_opset_is_refused(copy):
    _edit_manifest(copy, lambda raw: raw.update(opset=18))
    with pytest.raises(ManifestError, match="embedded 'opset' 17 differs"):
        GraphPool(copy).graph("lidar", "fp32")
    _edit_manifest(copy, lambda raw: raw.update(opset=17) or raw["source_checkpoint"].update(sha256="0" * 64))
    with pytest.raises(ManifestError, match="embedded 'source_checkpoint'"):
        GraphPool(copy).graph("lidar", "fp32")


def test_graph_swapped_for_another_with_rehashed_manifest_is_refused(copy):
    shutil.copy(copy / "mesh_ir_int8.onnx", copy / "mesh_rgb_int8.onnx")  # same outputs, other subset

    def edit(raw):
        from edgemesh.runtime.manifest import sha256_file

        for g in raw["graphs"]:
            if g["file"] == "mesh_rgb_int8.onnx":
                g["sha256"] = sha256_file(copy / g["file"])  # an attacker re-hashes

    _edit_manifest(copy, edit)
    with pytest.raises(ManifestError, match=r"embedded metadata 'name' is 'mesh-ir-int8'"):
        GraphPool(copy).graph("rgb", "int8")


def test_cli_check_exit_code_on_a_tampered_folder(copy, capsys):
    from edgemesh_export.cli.export import add_parser

    parser = argparse.ArgumentParser()
    add_parser(parser.add_subparsers())
    _flip_byte(copy / "mesh_lidar+ir_int8.onnx")
    args = parser.parse_args(["export", "--check", str(copy)])
    assert args.func(args) == 1
    out = capsys.readouterr().out
    assert "FAIL  graph mesh-lidar+ir-int8: sha256" in out and "1 problem(s)" in out


def test_the_source_checkpoint_is_found_beside_a_moved_export(export_dir, tmp_path):
    """The manifest names the checkpoint relative to the export folder: moved together (a clone of the
    repository), ``--check`` finds the moved checkpoint and runs the PyTorch parity."""
    from edgemesh.runtime.manifest import load_manifest

    manifest = load_manifest(export_dir)
    rel = Path(manifest.source_checkpoint["file"])
    assert not rel.is_absolute()
    ckpt = (export_dir / rel).resolve()
    assert ckpt.is_file()
    common = Path(os.path.commonpath([ckpt, export_dir.resolve()]))
    moved = Path(shutil.copytree(common, tmp_path / "moved"))
    moved_export = moved / export_dir.resolve().relative_to(common)
    assert (moved_export / rel).resolve() == (moved / ckpt.relative_to(common)).resolve()
    report = check_export_dir(moved_export)
    assert report.ok, report.failures
    assert any("mesh-rgb-fp32 vs PyTorch" in line for line in report.lines)
