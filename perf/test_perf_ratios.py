"""Ratios measured in one run: onnxruntime FP32 vs PyTorch eager on the same weights, INT8 vs FP32,
and the ``hmr2`` size (HMR 2.0's ViT-H, random weights) per crop vs edgemesh's default.

Run: pytest perf/test_perf_ratios.py -s -m "slow or not slow"   (hmr2 is ``slow``: CI's short mode leaves it out)

Same weights: the torch model is the manifest's source checkpoint (its sha256 is checked) and the
FP32 graph's outputs must match it. The three engines are timed round-robin in one loop at the
profile's thread count, so machine load hits them alike. Ratios are recorded (``extra_info``) and
printed; the issue's targets for them (perf/perf_targets.py) are judged in the report, not asserted:
what is asserted is that both sides compute the same thing.
"""

from __future__ import annotations

import time
from contextlib import contextmanager

import numpy as np
import pytest

from edgemesh.modality import parse_subset
from perf_helpers import MODELS, REPO, graph_feed, is_short_mode, mesh_stage, perf_config

torch = pytest.importorskip("torch", reason="the torch side needs the export extra (pip install -e '.[export]')")
pytestmark = pytest.mark.skipif(not (MODELS / "manifest.yaml").is_file(), reason=f"no committed graphs in {MODELS}")
PARITY_ATOL = 1e-3  # ORT FP32 against torch on the same weights: float reordering only
ROUNDS = {"short": 2, "full": 40}  # round-robin rounds of (torch, fp32, int8) per case
HMR2_ROUNDS = 2  # hmr2 forwards timed (~250 GFLOPs each: seconds per crop on 2 cores)
HMR2_SUBSET = "rgb"  # HMR 2.0 is an RGB model


@contextmanager
def torch_threads(n: int):
    before = torch.get_num_threads()
    torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def timed_median_ms(fn, rounds: int, warmup: int) -> float:
    times = []
    for i in range(warmup + rounds):
        t0 = time.perf_counter()
        fn()
        if i >= warmup:
            times.append((time.perf_counter() - t0) * 1e3)
    return float(np.median(times))


@pytest.fixture(scope="module")
def default_model():
    """The committed export's source checkpoint as a torch model (eval), after checking its sha256."""
    from edgemesh.body import load_body_model
    from edgemesh.runtime.manifest import sha256_file
    from edgemesh_export.model.checkpoint import load_checkpoint
    from edgemesh_export.model.root_readout import apply_root_readout

    stage = mesh_stage("fp32")
    src = stage.pool.manifest.source_checkpoint
    path = REPO / "export" / "checkpoints" / "default" / "ckpt.pt"
    if not path.is_file():
        pytest.skip(f"no source checkpoint at {path}")
    if sha256_file(path) != src["sha256"]:
        pytest.skip(f"{path} is not the checkpoint the committed graphs came from (sha256 differs from the manifest)")
    model, _ = load_checkpoint(path)
    # The graphs' root-bin decision, so that both engines compute the same thing.
    apply_root_readout(model, str(stage.pool.manifest.raw["model"].get("root_readout", "argmax")), load_body_model())
    return model


def engines(model, subset, batch):
    """name -> zero-argument call for torch eager, ORT FP32 and ORT INT8 on one feed; and the feed."""
    from edgemesh_export.exporter.wrapper import torch_runner

    modalities = parse_subset(subset)
    fp32, int8 = mesh_stage("fp32"), mesh_stage("int8")
    feed = graph_feed(fp32.pool.manifest, modalities, batch)
    torch_run = torch_runner(model, modalities)
    return {"torch": lambda: torch_run(feed), "ort_fp32": lambda: fp32.pool.run(subset, "fp32", feed),
            "ort_int8": lambda: int8.pool.run(subset, "int8", feed)}


@pytest.mark.parametrize("batch", [1, 4])
@pytest.mark.parametrize("subset", ["rgb", "rgb+lidar+ir"])
def test_engines_round_robin(benchmark, request, default_model, subset, batch):
    threads = perf_config().inference.intra_op_threads
    calls = engines(default_model, subset, batch)
    with torch_threads(threads):
        ref, got = calls["torch"](), calls["ort_fp32"]()
        for key in ("pred_rotmat", "pred_betas", "pred_cam"):
            np.testing.assert_allclose(got[key], ref[key], atol=PARITY_ATOL, err_msg=f"ORT FP32 vs torch: {key}")
        times: dict[str, list[float]] = {name: [] for name in calls}

        def one_round():
            for name, fn in calls.items():
                t0 = time.perf_counter()
                fn()
                times[name].append((time.perf_counter() - t0) * 1e3)

        rounds = ROUNDS["short" if is_short_mode(request) else "full"]
        benchmark.pedantic(one_round, rounds=rounds, warmup_rounds=1, iterations=1)
    med = {name: float(np.median(v[-rounds:])) for name, v in times.items()}
    ratios = {"ort_fp32_vs_torch": med["torch"] / med["ort_fp32"], "int8_vs_fp32": med["ort_fp32"] / med["ort_int8"]}
    benchmark.extra_info.update(label=f"engines {subset} batch {batch}", subset=subset, batch=batch, threads=threads,
                                **{f"{k}_ms": v for k, v in med.items()}, **ratios)
    print(f"\n{subset} batch {batch}, {threads} threads: torch {med['torch']:.2f} ms, "
          f"ORT FP32 {med['ort_fp32']:.2f} ms, ORT INT8 {med['ort_int8']:.2f} ms; "
          f"ORT/torch {ratios['ort_fp32_vs_torch']:.2f}x, "
          f"INT8/FP32 {ratios['int8_vs_fp32']:.2f}x")
    assert all(v > 0 for v in med.values())


@pytest.mark.slow
def test_hmr2_per_crop(benchmark, default_model):
    """HMR 2.0-sized model (random weights, torch eager) per crop vs the default: torch eager and ORT INT8."""
    from edgemesh_export.model.cost import forward_gflops, forward_latency_ms
    from edgemesh_export.model.network import build_model
    from edgemesh_export.model.sizes import model_config

    threads = perf_config().inference.intra_op_threads
    with torch_threads(threads):
        t0 = time.perf_counter()
        torch.manual_seed(0)
        hmr2 = build_model(model_config("hmr2")).eval()
        build_s = time.perf_counter() - t0
        hmr2_ms = benchmark.pedantic(forward_latency_ms, (hmr2, HMR2_SUBSET, HMR2_ROUNDS, 0), rounds=1, iterations=1)
        hmr2_gflops = forward_gflops(hmr2, HMR2_SUBSET)
        hmr2 = None  # ~2.5 GB of weights freed before the default is timed
        default_gflops = forward_gflops(default_model, HMR2_SUBSET)
        torch_med = float(np.median(forward_latency_ms(default_model, HMR2_SUBSET, 20, warmup=3)))
        int8_med = timed_median_ms(engines(default_model, HMR2_SUBSET, 1)["ort_int8"], 20, warmup=3)
    hmr2_med = float(np.median(hmr2_ms))
    info = {"hmr2_ms": hmr2_med, "hmr2_gflops": hmr2_gflops, "hmr2_build_s": build_s,
            "default_torch_ms": torch_med, "default_int8_ms": int8_med, "default_gflops": default_gflops,
            "flops_ratio": hmr2_gflops / default_gflops, "time_ratio_vs_int8": hmr2_med / int8_med,
            "time_ratio_torch_vs_torch": hmr2_med / torch_med}
    benchmark.extra_info.update(label=f"hmr2 vs default per {HMR2_SUBSET} crop", threads=threads, **info)
    print(f"\nhmr2 ({hmr2_gflops:.1f} GFLOPs) {hmr2_med:.0f} ms per crop; default ({default_gflops:.2f} GFLOPs) torch "
          f"{torch_med:.2f} ms, ORT INT8 {int8_med:.2f} ms: {info['flops_ratio']:.0f}x fewer FLOPs, "
          f"{info['time_ratio_vs_int8']:.0f}x faster as deployed, "
          f"{info['time_ratio_torch_vs_torch']:.0f}x torch vs torch")
    assert hmr2_gflops > default_gflops
