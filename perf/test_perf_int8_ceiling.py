"""What this CPU's INT8 kernels can give at all: one matmul, FP32 against the QDQ form the mesh graphs use.

Run: pytest perf/test_perf_int8_ceiling.py -s

Issue 7's INT8 target (1.8x the FP32 graph) depends on the CPU more than on the graphs: with VNNI or AMX
onnxruntime's integer GEMM outruns FP32's, with AVX2 alone (``vpmaddubsw``) it can be no faster.
Each case builds two one-node ONNX graphs in memory, ``MatMul`` on float weights and the static QDQ pattern
of the exported graphs (``QuantizeLinear -> DequantizeLinear`` on the activation, int8 weights through
``DequantizeLinear``), which onnxruntime fuses into ``MatMulIntegerToFloat`` (checked in the optimised
graph), and times them round-robin on one thread, the profile's thread count for the mesh graphs. The
large square case is the kernel's peak; the token-sized one is the shape of the mesh graphs' MLP matmuls.
``perf/report.py`` prints the peak beside the INT8 target as the ceiling no graph on this CPU can pass.
"""

from __future__ import annotations

import time

import numpy as np
import onnx
import onnxruntime as ort
import pytest
from onnx import TensorProto, helper, numpy_helper

from perf_helpers import is_short_mode
from report_tables import CEILING_CASE, TOKENS_CASE

CASES = {CEILING_CASE: (1024, 1024, 1024), TOKENS_CASE: (48, 192, 768)}  # the kernel's peak; a graph's MLP matmul
ROUNDS = {"short": 3, "full": 30}
X_SCALE, X_ZERO = 4.0 / 255, 128  # activations in [-2, 2) as uint8, the exporter's activation type


def matmul_graph(k: int, n: int, weight: np.ndarray, quantised: bool) -> bytes:
    """y = x @ W, x float [m, k]: float weights, or int8 weights with x through a uint8 Q/DQ pair."""
    x = helper.make_tensor_value_info("x", TensorProto.FLOAT, ["m", k])
    y = helper.make_tensor_value_info("y", TensorProto.FLOAT, ["m", n])
    if not quantised:
        nodes, inits = [helper.make_node("MatMul", ["x", "W"], ["y"])], [numpy_helper.from_array(weight, "W")]
    else:
        w_scale = np.float32(np.abs(weight).max() / 127)
        w_q = np.clip(np.round(weight / w_scale), -127, 127).astype(np.int8)
        inits = [numpy_helper.from_array(w_q, "Wq"), numpy_helper.from_array(np.array(w_scale, np.float32), "ws"),
                 numpy_helper.from_array(np.array(0, np.int8), "wz"),
                 numpy_helper.from_array(np.array(X_SCALE, np.float32), "xs"),
                 numpy_helper.from_array(np.array(X_ZERO, np.uint8), "xz")]
        nodes = [helper.make_node("QuantizeLinear", ["x", "xs", "xz"], ["xq"]),
                 helper.make_node("DequantizeLinear", ["xq", "xs", "xz"], ["xd"]),
                 helper.make_node("DequantizeLinear", ["Wq", "ws", "wz"], ["Wd"]),
                 helper.make_node("MatMul", ["xd", "Wd"], ["y"])]
    graph = helper.make_graph(nodes, "matmul", [x], [y], inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    return model.SerializeToString()


def exact_quantised_product(x: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """What the QDQ graph computes in exact arithmetic: x and W rounded as ``matmul_graph`` rounds them."""
    w_scale = np.abs(weight).max() / 127
    w_q = np.clip(np.round(weight / w_scale), -127, 127)
    x_q = np.clip(np.round(x / X_SCALE) + X_ZERO, 0, 255) - X_ZERO
    return (x_q * X_SCALE) @ (w_q * w_scale)


def session(model: bytes, optimised_path=None) -> ort.InferenceSession:
    options = ort.SessionOptions()
    options.intra_op_num_threads, options.inter_op_num_threads = 1, 1
    if optimised_path is not None:
        options.optimized_model_filepath = str(optimised_path)
    return ort.InferenceSession(model, options, providers=["CPUExecutionProvider"])


@pytest.mark.parametrize("case", list(CASES))
def test_int8_matmul_ceiling(benchmark, request, tmp_path, case):
    m, k, n = CASES[case]
    rng = np.random.default_rng(0)
    weight = (rng.standard_normal((k, n)) / np.sqrt(k)).astype(np.float32)
    x = rng.uniform(-2, 2 - X_SCALE, (m, k)).astype(np.float32)
    fp32 = session(matmul_graph(k, n, weight, quantised=False))
    int8 = session(matmul_graph(k, n, weight, quantised=True), optimised_path=tmp_path / "int8_optimised.onnx")
    fused = [node.op_type for node in onnx.load(tmp_path / "int8_optimised.onnx").graph.node]
    assert "MatMulIntegerToFloat" in fused, f"onnxruntime did not fuse the QDQ matmul into its integer kernel: {fused}"
    ref, got = fp32.run(None, {"x": x})[0], int8.run(None, {"x": x})[0]
    np.testing.assert_allclose(ref, x @ weight, rtol=1e-4, atol=1e-3)
    off = np.abs(got - exact_quantised_product(x, weight)) > 1e-3 * np.abs(ref).max()
    # Without VNNI, u8 x s8 pairs summed in int16 (vpmaddubsw) saturate on a few outputs: recorded, and
    # bounded so that a kernel computing something else fails here.
    assert off.mean() < 0.02, f"{off.mean():.1%} of the integer matmul's outputs differ from the quantised product"

    times: dict[str, list[float]] = {"fp32": [], "int8": []}

    def one_round():
        for name, sess in (("fp32", fp32), ("int8", int8)):
            t0 = time.perf_counter()
            sess.run(None, {"x": x})
            times[name].append((time.perf_counter() - t0) * 1e3)

    rounds = ROUNDS["short" if is_short_mode(request) else "full"]
    benchmark.pedantic(one_round, rounds=rounds, warmup_rounds=2, iterations=1)
    med = {name: float(np.median(v[-rounds:])) for name, v in times.items()}
    ratio = med["fp32"] / med["int8"]
    gflops = 2 * m * k * n / med["fp32"] / 1e6
    benchmark.extra_info.update(label=f"INT8 matmul ceiling, {case}", case=case, fp32_ms=med["fp32"],
                                int8_ms=med["int8"], int8_kernel_vs_fp32=ratio, fp32_gflops=gflops,
                                saturated_share=float(off.mean()))
    print(f"\n{case}: FP32 {med['fp32']:.3f} ms ({gflops:.0f} GFLOP/s), INT8 {med['int8']:.3f} ms: "
          f"INT8 kernel {ratio:.2f}x FP32 on one thread; {off.mean():.2%} of its outputs off the exact "
          "quantised product (u8 x s8 saturation without VNNI)")
    assert ratio > 0
