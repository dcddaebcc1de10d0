"""`edgemesh export` refusals: each names the problem and leaves no output behind."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pytest
import torch

from edgemesh_export.exporter.errors import ExportError
from edgemesh_export.exporter.options import ExportOptions, parse_subsets
from model_shards import make_samples, write_body_model
from test_export import FAST_LATENCY, export_options, trained_run, write_heldout


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> dict[str, Path]:
    return trained_run(tmp_path_factory.mktemp("export_run_errors"))


def _export(opts: ExportOptions) -> Path:
    from edgemesh_export.exporter.export import export_checkpoint

    return export_checkpoint(opts)


def _assert_nothing_written(out: Path) -> None:
    assert not out.exists()
    assert not [p for p in out.parent.iterdir() if p.name.startswith(f".{out.name}.")]


def _rewrite_checkpoint(src: Path, dst: Path, **changes) -> Path:
    ckpt = torch.load(src, map_location="cpu", weights_only=True)
    for key, value in changes.items():
        ckpt[key] = value
    torch.save(ckpt, dst)
    return dst


def test_checkpoint_of_another_config_is_refused(run, tmp_path):
    ckpt = torch.load(run["ckpt"], map_location="cpu", weights_only=True)
    wider = _rewrite_checkpoint(run["ckpt"], tmp_path / "wider.pt",
                                model_config={**ckpt["model_config"], "dim": 96, "heads": 2})
    out = tmp_path / "out"
    with pytest.raises(ExportError, match=r"weights do not match the stored model config.*other shapes"):
        _export(export_options(run, out, checkpoint=wider))
    _assert_nothing_written(out)
    unknown = _rewrite_checkpoint(run["ckpt"], tmp_path / "unknown.pt",
                                  model_config={**ckpt["model_config"], "depth_of_field": 3})
    with pytest.raises(ExportError, match=r"not this code's model config.*depth_of_field"):
        _export(export_options(run, out, checkpoint=unknown))
    _assert_nothing_written(out)


def test_checkpoint_of_another_body_model_is_refused(run, tmp_path):
    other = write_body_model(tmp_path / "other_body.npz", num_vertices=600)
    out = tmp_path / "out"
    with pytest.raises(ExportError, match=rf"trained on body model .* is {other.identity!r}"):
        _export(export_options(run, out, body_model=tmp_path / "other_body.npz"))
    _assert_nothing_written(out)


def test_unknown_modality_in_subsets_is_refused():
    with pytest.raises(ExportError, match=r"unknown modality 'thermal'.*rgb, lidar, ir"):
        parse_subsets("rgb,rgb+thermal")
    assert [len(s) for s in parse_subsets("all")] == [1, 1, 1, 2, 2, 2, 3]
    assert parse_subsets("lidar+rgb, rgb , rgb+lidar") == parse_subsets("rgb,rgb+lidar")


def test_cli_exit_code_for_unknown_modality(run, capsys):
    from edgemesh_export.cli.export import add_parser

    parser = argparse.ArgumentParser()
    add_parser(parser.add_subparsers())
    args = parser.parse_args(["export", str(run["ckpt"]), "--subsets", "rgb+sonar"])
    assert args.func(args) == 2
    assert "unknown modality 'sonar'" in capsys.readouterr().err


def test_too_few_calibration_samples_is_refused(run, tmp_path):
    with pytest.raises(ExportError, match=r"at least 32 calibration samples.*got 8"):
        _export(export_options(run, tmp_path / "out", calibration_count=8))
    few = tmp_path / "few"
    write_heldout(few, write_body_model(tmp_path / "b.npz"), n=40, seed=3)
    out = tmp_path / "out"
    with pytest.raises(ExportError, match=r"too few held-out samples for subset rgb .* found 40"):
        _export(export_options(run, out, calibration=str(few)))
    _assert_nothing_written(out)


def test_samples_with_unavailable_sensors_do_not_count(run, tmp_path):
    folder = tmp_path / "night"
    samples = make_samples(write_body_model(tmp_path / "b.npz"), 64, seed=4)
    samples["available"][:] = np.array([True, True, False])  # IR never available
    (folder / "test").mkdir(parents=True)
    np.savez_compressed(folder / "test" / "shard_0000.npz", **samples)
    with pytest.raises(ExportError, match=r"subset ir .* found 0"):
        _export(export_options(run, tmp_path / "out", calibration=str(folder)))


def test_calibration_count_draws_from_the_checkpoint_data_dir(run, tmp_path):
    out = _export(export_options(run, tmp_path / "n", calibration="32", calibration_count=None,
                                 subsets=parse_subsets("ir"), measure_latency=False))
    from edgemesh.runtime.manifest import load_manifest

    manifest = load_manifest(out)
    assert manifest.raw["calibration"]["folder"] == str(run["samples"])
    assert manifest.find("mesh", parse_subsets("ir")[0], "int8").extra["quantisation"]["calibration_samples"] == 32
    no_data = _rewrite_checkpoint(run["ckpt"], tmp_path / "no_data.pt", train_config={})
    with pytest.raises(ExportError, match="records no training data_dir"):
        _export(export_options(run, tmp_path / "n2", checkpoint=no_data, calibration="32", calibration_count=None))


@pytest.mark.parametrize("opset", [13, 21])
def test_unsupported_opset_is_refused(run, tmp_path, opset):
    with pytest.raises(ExportError, match=r"--opset: expected an integer in 14\.\.20"):
        export_options(run, tmp_path / "out", opset=opset)


def test_option_combinations_are_not_silently_flipped(run, tmp_path):
    with pytest.raises(ExportError, match="--int8: expected --calibration"):
        export_options(run, tmp_path / "o", calibration=None, calibration_count=None)
    with pytest.raises(ExportError, match="only used with --int8"):
        export_options(run, tmp_path / "o", int8=False)
    with pytest.raises(ExportError, match="activation type"):
        export_options(run, tmp_path / "o", int8_activation="u4")


def test_existing_output_needs_overwrite_and_unseen_modality_is_refused(run, tmp_path):
    out = tmp_path / "exists"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    with pytest.raises(ExportError, match="exists: pass --overwrite"):
        _export(export_options(run, out))
    assert (out / "keep.txt").read_text() == "mine"
    rgb_only = _rewrite_checkpoint(run["ckpt"], tmp_path / "rgb_only.pt", modalities=["rgb"])
    with pytest.raises(ExportError, match=r"rgb\+lidar uses \['lidar'\].*trained on \['rgb'\] only"):
        _export(export_options(run, tmp_path / "o2", checkpoint=rgb_only, subsets=parse_subsets("rgb,rgb+lidar")))


def test_failed_graph_leaves_previous_export_in_place(run, tmp_path):
    from edgemesh_export.exporter.options import ExportLimits

    out = tmp_path / "onnx"
    first = _export(export_options(run, out, int8=False, calibration=None, calibration_count=None,
                                   subsets=parse_subsets("rgb"), measure_latency=False, share_weights=False))
    before = sorted(p.name for p in first.iterdir())
    assert before == ["manifest.yaml", "mesh_rgb_fp32.onnx"]  # self-contained: no weights.bin
    impossible = ExportLimits(parity_max_abs=-1.0)  # no graph can pass
    with pytest.raises(ExportError, match=r"FP32 ONNX vs PyTorch max abs difference .* expected <= -1e\+00"):
        _export(export_options(run, out, int8=False, calibration=None, calibration_count=None, overwrite=True,
                               subsets=parse_subsets("ir"), limits=impossible, measure_latency=False))
    assert sorted(p.name for p in out.iterdir()) == before
    assert not [p for p in tmp_path.iterdir() if ".partial-" in p.name or ".old-" in p.name]


@pytest.mark.parametrize("mode", ["mixed", "static_full", "dynamic"])
def test_int8_accuracy_guard_names_the_graph_and_in_mixed_mode_the_remedy(run, tmp_path, mode):
    from edgemesh_export.exporter.options import ExportLimits

    strict = ExportLimits(int8_max_median_mpjpe_vs_fp32_mm=-1.0, **FAST_LATENCY)  # no INT8 graph can pass
    with pytest.raises(ExportError, match=r"graph mesh-rgb-int8: INT8 vs FP32 median MPJPE") as err:
        _export(export_options(run, tmp_path / mode, int8_mode=mode, subsets=parse_subsets("rgb"),
                               limits=strict, measure_latency=False))
    assert ("--int8-mode dynamic" in str(err.value)) == (mode in ("mixed", "static_full"))
