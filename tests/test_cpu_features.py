"""inference.precision: auto: INT8 only on CPUs with an integer dot product (edgemesh/runtime/cpu_features.py)."""

from __future__ import annotations

import dataclasses

import pytest

from edgemesh.runtime import cpu_features
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.cpu_features import cpu_flags, int8_dot_product, resolve_precision

# Excerpts of real /proc/cpuinfo texts (first processor; later ones repeat it).
EPYC_AVX2 = """processor\t: 0
vendor_id\t: AuthenticAMD
model name\t: AMD EPYC
flags\t\t: fpu de pse tsc msr pae mce cx8 apic sse sse2 ht syscall nx lm fma sse4_1 sse4_2 avx f16c avx2 bmi2
"""
EPYC_VNNI = EPYC_AVX2.replace("avx2 bmi2", "avx2 bmi2 avx512f avx512bw avx512_vnni")
SAPPHIRE_RAPIDS = EPYC_AVX2.replace("avx2 bmi2", "avx2 avx512f avx512_vnni avx_vnni amx_bf16 amx_int8")
ORIN = """processor\t: 0
BogoMIPS\t: 62.50
Features\t: fp asimd evtstrm aes pmull sha1 sha2 crc32 atomics fphp asimdhp cpuid asimdrdm lrcpc dcpop asimddp uscat
CPU implementer\t: 0x41
"""
A57 = ORIN.replace(" asimddp", "").replace("asimdrdm lrcpc dcpop", "")


def test_flags_come_from_the_first_flags_or_features_line():
    assert "avx2" in cpu_flags(EPYC_AVX2) and "asimddp" in cpu_flags(ORIN)
    assert cpu_flags("processor : 0\n") == set()


@pytest.mark.parametrize("text, machine, expected", [
    (EPYC_AVX2, "x86_64", None), (EPYC_VNNI, "x86_64", "avx512_vnni"), (SAPPHIRE_RAPIDS, "x86_64", "amx_int8"),
    (ORIN, "aarch64", "asimddp"), (A57, "aarch64", None),
    (ORIN, "x86_64", None),  # ARM feature names mean nothing on x86
])
def test_integer_dot_product_per_cpu(text, machine, expected):
    assert int8_dot_product(text, machine) == expected


def test_auto_picks_int8_only_with_a_dot_product():
    assert resolve_precision("auto", "avx512_vnni")[0] == "int8"
    precision, why, warning = resolve_precision("auto", None)
    assert precision == "fp32" and "no integer dot-product" in why and not warning
    assert resolve_precision("fp32", "avx512_vnni") == ("fp32", "fp32 as configured", False)
    assert not resolve_precision("int8", "asimddp").warning
    precision, why, warning = resolve_precision("int8", None)  # asked for: kept, with the warning
    assert precision == "int8" and warning and "saturating" in why


@pytest.mark.parametrize("dot, expected", [(None, "fp32"), ("avx512_vnni", "int8")])
def test_the_mesh_stage_runs_the_resolved_precision(monkeypatch, dot, expected):
    from edgemesh.runtime.manifest import load_manifest
    from edgemesh.runtime.stages.mesh import MeshStage
    from edgemesh.runtime.pipeline import DEFAULT_MODELS_DIR

    monkeypatch.setattr(cpu_features, "this_cpu_int8_dot_product", lambda: dot)
    config = load_runtime_config("cpu-2core")
    assert config.inference.precision == "auto"
    stage = MeshStage(load_manifest(DEFAULT_MODELS_DIR), dataclasses.replace(config.inference, intra_op_threads=1))
    assert stage.precision == expected and expected in stage.precision_note
    assert {name.rsplit("-", 1)[1] for name in stage.pool.loaded} == {expected}


def test_int8_asked_for_without_a_dot_product_is_a_note_of_the_run(monkeypatch):
    from edgemesh.runtime.pipeline import Pipeline
    from edgemesh.runtime.sources import RecordingSource
    from edgemesh.cli.run import DEMO_DIR

    monkeypatch.setattr(cpu_features, "this_cpu_int8_dot_product", lambda: None)
    config = load_runtime_config("cpu-2core")
    source = RecordingSource(DEMO_DIR)
    auto = Pipeline(config, source.calibration)
    assert auto.mesh.precision == "fp32" and not any("mesh graphs" in n for n in auto.notes)
    forced = Pipeline(dataclasses.replace(config, inference=dataclasses.replace(config.inference, precision="int8")),
                      source.calibration)
    assert forced.mesh.precision == "int8"
    assert any(n.startswith("mesh graphs: int8 as configured, but") for n in forced.notes)
    assert any(n.startswith("mesh graphs: int8 as configured, but") for n in forced.finish().notes)


def test_int8_failures_scored_on_a_cpu_without_a_dot_product_say_so():
    from edgemesh.runtime.cpu_features import int8_scoring_caveat

    assert int8_scoring_caveat("avx512_vnni") == ""
    assert "no integer dot-product instruction" in int8_scoring_caveat(None)
